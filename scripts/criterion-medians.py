#!/usr/bin/env python3
"""Prints the median of every criterion benchmark under target/criterion (after `cargo bench`)."""
import json
import pathlib
import sys

root = pathlib.Path(sys.argv[1] if len(sys.argv) > 1 else "target/criterion")
rows = []
for est in sorted(root.glob("**/new/estimates.json")):
    name = str(est.parent.parent.relative_to(root))
    median_ns = json.loads(est.read_text())["median"]["point_estimate"]
    rows.append((name, median_ns))
for name, ns in rows:
    if ns >= 1e6:
        print(f"{name:45s} {ns / 1e6:10.3f} ms")
    elif ns >= 1e3:
        print(f"{name:45s} {ns / 1e3:10.3f} µs")
    else:
        print(f"{name:45s} {ns:10.1f} ns")
