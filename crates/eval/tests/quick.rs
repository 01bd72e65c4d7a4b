//! The quick variant of the evaluation (issue 8), run by CI through the real binary: both
//! conditions, small databases built by the ingest pipeline into real SQLite files, 300 test
//! scenes, every mode. Checks the output for sanity — every run classified, the counts adding up
//! to 300, the files readable — not for a success rate.

#![allow(clippy::unwrap_used)]

use std::path::{Path, PathBuf};
use std::process::Command;

const BIN: &str = env!("CARGO_BIN_EXE_aad-eval");
const SCENES: usize = 300;

fn dir(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("aad-eval-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn eval(args: &[&str]) -> (bool, serde_json::Value, String) {
    let out = Command::new(BIN)
        .env(
            "AAD_ASSETS_DIR",
            concat!(env!("CARGO_MANIFEST_DIR"), "/../../assets"),
        )
        .args(args)
        .output()
        .unwrap();
    let stdout = String::from_utf8_lossy(&out.stdout).to_string();
    let stderr = String::from_utf8_lossy(&out.stderr).to_string();
    let v = serde_json::from_str(&stdout)
        .unwrap_or_else(|e| panic!("stdout is not JSON ({e}): {stdout}\nstderr: {stderr}"));
    (out.status.success(), v, stderr)
}

/// The summary CSV's rows as (size, mode, k, counts).
fn rows(out: &Path, prefix: &str) -> Vec<(u64, String, String, [usize; 4])> {
    let text = std::fs::read_to_string(out.join(format!("{prefix}.csv"))).unwrap();
    let mut lines = text.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    let col = |name: &str| header.iter().position(|h| *h == name).unwrap();
    let (size, mode, k) = (col("size"), col("mode"), col("k"));
    let counts = [
        col("success"),
        col("bump_obstacle"),
        col("bump_goal"),
        col("no_usable_sample"),
    ];
    lines
        .map(|l| {
            let f: Vec<&str> = l.split(',').collect();
            (
                f[size].parse().unwrap(),
                f[mode].to_string(),
                f[k].to_string(),
                counts.map(|c| f[c].parse().unwrap()),
            )
        })
        .collect()
}

fn check_sweep(condition: &str, sizes: &[u64]) {
    let data = dir(&format!("data-{condition}"));
    let out = dir(&format!("out-{condition}"));
    let (ok, v, stderr) = eval(&[
        "sweep",
        "--condition",
        condition,
        "--quick",
        "--data-dir",
        data.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
    ]);
    println!("condition {condition}:\n{stderr}");
    assert!(ok, "{v}\n{stderr}");
    assert_eq!(v["checked"], true, "{v}");
    assert_eq!(v["test_scenes"], SCENES, "{v}");
    let prefix = format!("quick-condition-{condition}");
    // The database was built by the ingest pipeline, in a real SQLite file.
    let db = data.join(format!("c{condition}-s0.sqlite"));
    let st = store::Store::open(&db).unwrap();
    assert_eq!(st.entry_count().unwrap(), *sizes.last().unwrap());
    // Every size and mode, each adding up to the number of test scenes.
    let summary = rows(&out, &prefix);
    let modes = ["paper", "swept", "verified"];
    assert_eq!(summary.len(), sizes.len() * modes.len());
    for (i, (size, mode, k, counts)) in summary.iter().enumerate() {
        assert_eq!(*size, sizes[i / modes.len()]);
        assert_eq!(mode, modes[i % modes.len()]);
        // Small databases skip the k-NN step, as the paper does.
        assert_eq!(k, "all");
        assert_eq!(
            counts.iter().sum::<usize>(),
            SCENES,
            "{size} {mode}: {counts:?}"
        );
    }
    // Every run classified once.
    let runs = std::fs::read_to_string(out.join(format!("{prefix}-runs.csv"))).unwrap();
    let outcomes = ["success", "bump_obstacle", "bump_goal", "no_usable_sample"];
    let mut n = 0;
    let header: Vec<&str> = runs.lines().next().unwrap().split(',').collect();
    let column = |name: &str| header.iter().position(|h| *h == name).unwrap();
    let (outcome, contacts) = (column("outcome"), column("contacts"));
    for l in runs.lines().skip(1) {
        let f: Vec<&str> = l.split(',').collect();
        assert!(outcomes.contains(&f[outcome]), "{l}");
        // A run with a trajectory that touched something names the contact.
        if f[outcome].starts_with("bump") {
            assert!(!f[contacts].is_empty(), "{l}");
        }
        n += 1;
    }
    assert_eq!(n, summary.len() * SCENES);
    let birrt = std::fs::read_to_string(out.join(format!("{prefix}-birrt.csv"))).unwrap();
    assert_eq!(birrt.lines().count(), SCENES + 1);
    // The plots and the tables.
    for m in modes.iter().chain(&["time"]) {
        let png = std::fs::read(out.join(format!("{prefix}-{m}.png"))).unwrap();
        assert!(png.starts_with(b"\x89PNG\r\n\x1a\n"), "{m}");
    }
    let md = std::fs::read_to_string(out.join(format!("{prefix}.md"))).unwrap();
    assert!(md.contains(&format!("**Condition {condition}, mode `verified`**")));
    // `check` re-reads the output, and fails when a count no longer adds up.
    let args = |o: &Path| {
        vec![
            "check".to_string(),
            "--condition".into(),
            condition.into(),
            "--quick".into(),
            "--out".into(),
            o.to_str().unwrap().into(),
        ]
    };
    let a = args(&out);
    let (ok, v, _) = eval(&a.iter().map(String::as_str).collect::<Vec<_>>());
    assert!(ok, "{v}");
    let first: Vec<(u64, [usize; 4])> = summary
        .iter()
        .filter(|r| r.1 == "paper")
        .map(|r| (r.0, r.3))
        .collect();
    let csv = out.join(format!("{prefix}.csv"));
    let text = std::fs::read_to_string(&csv).unwrap();
    let mut lines: Vec<String> = text.lines().map(str::to_string).collect();
    let mut f: Vec<String> = lines[1].split(',').map(str::to_string).collect();
    f[5] = (f[5].parse::<usize>().unwrap() + 1).to_string();
    lines[1] = f.join(",");
    std::fs::write(&csv, lines.join("\n") + "\n").unwrap();
    let (ok, v, _) = eval(&a.iter().map(String::as_str).collect::<Vec<_>>());
    assert!(!ok);
    assert!(
        v["error"].as_str().unwrap().contains("do not add up"),
        "{v}"
    );
    // The database is reused: a second sweep builds nothing and gives the same counts.
    let out2 = dir(&format!("out2-{condition}"));
    let (ok, v, stderr) = eval(&[
        "sweep",
        "--condition",
        condition,
        "--quick",
        "--modes",
        "paper",
        "--data-dir",
        data.to_str().unwrap(),
        "--out",
        out2.to_str().unwrap(),
    ]);
    assert!(ok, "{v}");
    assert!(stderr.contains("(0 new, 0 s)"), "{stderr}");
    let again = rows(&out2, &prefix);
    assert_eq!(
        again.iter().map(|r| (r.0, r.3)).collect::<Vec<_>>(),
        first,
        "same seeds, same counts"
    );
}

#[test]
fn the_quick_evaluation_of_both_conditions_classifies_every_run() {
    check_sweep("1", &[10, 20, 40]);
    check_sweep("2", &[20, 40, 80]);
}

#[test]
fn bad_settings_are_refused_naming_the_setting() {
    let out = dir("bad");
    for (args, field) in [
        (vec!["--condition", "3"], "--condition"),
        (vec!["--condition", "1", "--sizes", "20,10"], "sizes"),
        (vec!["--condition", "1", "--sizes", "0"], "sizes"),
        (vec!["--condition", "1", "--sizes", "10:5:1"], "sizes"),
        (vec!["--condition", "1", "--sizes", "ten"], "sizes"),
        (
            vec!["--condition", "1", "--sizes", "10", "--scenes", "0"],
            "scenes",
        ),
        (
            vec!["--condition", "1", "--sizes", "10", "--test-seed", "5"],
            "test_seed",
        ),
    ] {
        let mut a = vec!["sweep", "--out", out.to_str().unwrap(), "--data-dir"];
        a.push(out.to_str().unwrap());
        a.extend(args.iter().copied());
        let (ok, v, _) = eval(&a);
        assert!(!ok, "{args:?}");
        let msg = v["error"].as_str().unwrap();
        assert!(msg.contains(field), "{args:?}: {msg}");
    }
}
