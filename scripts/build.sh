#!/usr/bin/env bash
# Build the release wasm and generate pkg/ (kinolab.js, kinolab_bg.wasm, kinolab.d.ts).
set -euo pipefail
cd "$(dirname "$0")/.."
cargo build --lib --release --target wasm32-unknown-unknown
wasm-bindgen --target web --out-dir pkg --out-name kinolab \
  "${CARGO_TARGET_DIR:-target}/wasm32-unknown-unknown/release/kinolab.wasm"
printf '\033[1m[build]\033[0m pkg/kinolab_bg.wasm: %s bytes\n' "$(stat -c %s pkg/kinolab_bg.wasm)"
