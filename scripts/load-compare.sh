#!/usr/bin/env bash
# Compares two builds of aad-server under the same plan load, in one run, alternating:
#   scripts/load-compare.sh OLD_BIN_DIR NEW_BIN_DIR DATA_DIR [ROUNDS]
# Each BIN_DIR holds aad-server and aad-client (release builds); DATA_DIR holds aad.sqlite (for
# example from `aad-ingest generate`). Prints one JSON line per measurement: the build, the
# transport, `aad-client load` output (8 in flight, 20,000 requests after 2,000 of warm-up),
# and the latencies of the first plans after /readyz said ready.
# The assets are the repository's; AAD_OLD_ASSETS may name the old build's.
set -euo pipefail
old=$1 new=$2 data=$3 rounds=${4:-3}
repo="$(cd "$(dirname "$0")/.." && pwd)"
assets="$repo/assets"
http=127.0.0.1:18080 grpc=127.0.0.1:15051
requests="$data/requests.json"
[ -f "$requests" ] || "$new/aad-server" --assets-dir "$assets" --data-dir "$data" requests --count 500 --mode paper > "$requests"
first=$(mktemp)
python3 -c "import json,sys; json.dump(json.load(open(sys.argv[1]))[0], open(sys.argv[2],'w'))" "$requests" "$first"

serve() { # build dir, assets dir
  AAD_ASSETS_DIR="$2" "$1/aad-server" --data-dir "$data" --seed-entries 0 \
    --http-addr "$http" --grpc-addr "$grpc" 2>/dev/null &
  pid=$!
  until curl -sf "http://$http/readyz" > /dev/null; do sleep 0.05; done
}

for round in $(seq "$rounds"); do
  for build in old new; do
    dir=$old; a=${AAD_OLD_ASSETS:-$assets}
    if [ $build = new ]; then dir=$new; a=$assets; fi
    serve "$dir" "$a"
    # The first plan after ready: the README's example (mode verified; the database's first
    # scene when it was generated from seed 0), then the first of the load requests (paper).
    f=$("$dir/aad-client" --http "http://$http" load --requests "$repo/examples/plan-request.json" --count 1 --concurrency 1 --max-seconds 30)
    echo "{\"round\": $round, \"build\": \"$build\", \"first_plan_verified\": $f}"
    f=$("$dir/aad-client" --http "http://$http" load --requests "$first" --count 1 --concurrency 1 --max-seconds 30)
    echo "{\"round\": $round, \"build\": \"$build\", \"first_plan\": $f}"
    for t in http grpc; do
      url="http://$http"; [ $t = grpc ] && url="http://$grpc"
      "$dir/aad-client" --$t "$url" load --requests "$requests" --count 2000 --concurrency 8 --max-seconds 60 > /dev/null
      r=$("$dir/aad-client" --$t "$url" load --requests "$requests" --count 20000 --concurrency 8 --max-seconds 60)
      echo "{\"round\": $round, \"build\": \"$build\", \"transport\": \"$t\", \"load\": $r}"
    done
    kill -TERM $pid; wait $pid || true
  done
done
rm -f "$first"
