#!/usr/bin/env bash
# Run every kinolab test suite: native cargo tests (and each benchmark once, in test mode), the
# wasm-bindgen-test suites in Node and in headless Chromium, and the browser end-to-end tests.
# Installs what is missing first. Exits non-zero if any suite fails or runs no test.
set -uo pipefail
cd "$(dirname "$0")/.."

bold() { printf '\033[1m%s\033[0m\n' "$*"; }
bash scripts/setup.sh --browser || { bold "[test] setup failed"; exit 1; }

# Every temporary file of the run (headless Chromium's profile and scoped directories, which
# wasm-bindgen-test-runner leaves behind, the e2e tests' copied sites, the logs) goes under one
# directory that is removed on exit, so that repeated runs do not fill the disk.
run_tmp=$(mktemp -d "${TMPDIR:-/tmp}/kinolab-test.XXXXXX")
trap 'rm -rf "$run_tmp"' EXIT
export TMPDIR="$run_tmp"
log_dir="$run_tmp/logs"
mkdir -p "$log_dir"
declare -a summary=()
failed=0

# run_suite NAME KIND COMMAND...: KIND says how to count passed tests in the output
# (cargo: "test result: ok. N passed"; node: "# pass N").
run_suite() {
  local name=$1 kind=$2; shift 2
  local log="$log_dir/$name.log"
  bold "[test] $name: $*"
  "$@" 2>&1 | tee "$log"
  local rc=${PIPESTATUS[0]} passed=0
  if [ "$kind" = cargo ]; then
    passed=$(grep -Eo 'test result: [a-zA-Z]+\. [0-9]+ passed' "$log" | awk '{s += $4} END {print s + 0}')
    # criterion benchmarks in test mode print "Success" per benchmark
    passed=$((passed + $(grep -c '^Success$' "$log" || true)))
  else
    passed=$(grep -Eo '^# pass [0-9]+' "$log" | awk '{s += $3} END {print s + 0}')
  fi
  if [ "$rc" -ne 0 ]; then
    summary+=("FAIL  $name (exit $rc, $passed passed)"); failed=1
  elif [ "$passed" -eq 0 ]; then
    summary+=("FAIL  $name (ran no test)"); failed=1
  else
    summary+=("ok    $name ($passed passed)")
  fi
}

run_suite native cargo cargo test --all-targets
bold "[test] building the release wasm and pkg/"
if bash scripts/build.sh; then
  run_suite wasm-node cargo cargo test --target wasm32-unknown-unknown --test wasm_node
  run_suite wasm-chromium cargo cargo test --target wasm32-unknown-unknown --test wasm_browser
  # The seeded fuzz campaign over every export of pkg/ (issue #10; KINOLAB_FUZZ=N for N times more).
  run_suite fuzz node node --test tests/fuzz/
  run_suite e2e node node --test --test-concurrency=1 tests/e2e/
else
  summary+=("FAIL  build (wasm / pkg)"); failed=1
fi

bold "[test] summary"
printf '  %s\n' "${summary[@]}"
exit $failed
