#!/usr/bin/env bash
# kinolab against its peers in wasm, side by side in one module and one run (issue #9): the exact
# velocity planner against rsruckig (jerk-only, bounded, rest-to-rest) and dubins::shortest against
# dubins_paths, on the seeded inputs of the native benchmark (benches/common/peer_inputs.rs,
# 20,000 per set), in Node and in headless Chromium (chromedriver on PATH, webdriver.json). Built
# with the release profile, as the playground is. The minimum times / lengths are asserted equal;
# the timings are only printed (tests/wasm_peers/mod.rs says how they are taken).
#
#   bash scripts/bench-wasm-peers.sh          # Node and Chromium, once each
#   bash scripts/bench-wasm-peers.sh 3        # three runs each (compare the rows)
#   KINOLAB_PEERS_SUITES=wasm_peers_node bash scripts/bench-wasm-peers.sh
#
# Not part of scripts/test.sh. Exits non-zero if a suite fails (e.g. a minimum time disagrees).
set -uo pipefail
cd "$(dirname "$0")/.."

runs=${1:-1}
suites=${KINOLAB_PEERS_SUITES:-wasm_peers_node wasm_peers_browser}
# Headless Chromium's profile and the runner's scratch files go under one directory removed on exit.
run_tmp=$(mktemp -d "${TMPDIR:-/tmp}/kinolab-peers.XXXXXX")
trap 'rm -rf "$run_tmp"' EXIT
export TMPDIR="$run_tmp"
# The browser run takes longer than the runner's default timeout (20 s).
export WASM_BINDGEN_TEST_TIMEOUT=${WASM_BINDGEN_TEST_TIMEOUT:-600}

failed=0
for suite in $suites; do
  for ((i = 1; i <= runs; i++)); do
    echo "[bench-wasm-peers] $suite, run $i of $runs" >&2
    if ! cargo test --release --target wasm32-unknown-unknown --test "$suite" -- --nocapture >"$run_tmp/$suite.$i.log" 2>&1; then
      cat "$run_tmp/$suite.$i.log" >&2
      echo "[bench-wasm-peers] $suite failed" >&2
      failed=1
    fi
  done
done

echo
echo "kinolab vs peers in wasm (kinolab: velocity::plan / velocity::optimum; dubins::shortest)."
echo "µs/call: every batch's fastest round, summed. ratio: median over rounds and batches of kinolab's"
echo "time / the peer's on the same batch (load-robust); last ratio: of the µs/call."
echo "| runtime | set | inputs | kinolab µs/call | peer µs/call | ratio kinolab / peer | ratio of µs/call | max rel. difference |"
echo "|---|---|---|---|---|---|---|---|"
cat "$run_tmp"/*.log 2>/dev/null | grep -o '^| \(node\|chromium\) |.*' || true
exit $failed
