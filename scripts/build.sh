#!/usr/bin/env bash
# Build the release wasm and generate pkg/ (kinolab.js, kinolab_bg.wasm, kinolab.d.ts), then
# optimise the wasm with wasm-opt from npm's binaryen (Debian's binaryen corrupts wasm-bindgen
# output; see ../shared/PITFALLS.md). `scripts/setup.sh` installs both.
set -euo pipefail
cd "$(dirname "$0")/.."
cargo build --lib --release --target wasm32-unknown-unknown
wasm-bindgen --target web --out-dir pkg --out-name kinolab \
  "${CARGO_TARGET_DIR:-target}/wasm32-unknown-unknown/release/kinolab.wasm"
raw=$(stat -c %s pkg/kinolab_bg.wasm)
wasm_opt=node_modules/binaryen/bin/wasm-opt
if [ ! -f "$wasm_opt" ]; then
  echo "[build] $wasm_opt is missing: run bash scripts/setup.sh" >&2
  exit 1
fi
# The features rustc enables by default for wasm32-unknown-unknown.
node "$wasm_opt" -O3 --enable-bulk-memory --enable-nontrapping-float-to-int --enable-sign-ext \
  --enable-mutable-globals --enable-reference-types --enable-multivalue \
  pkg/kinolab_bg.wasm -o pkg/kinolab_bg.wasm
size=$(stat -c %s pkg/kinolab_bg.wasm)
gz=$(gzip -9 -c pkg/kinolab_bg.wasm | wc -c)
printf '\033[1m[build]\033[0m pkg/kinolab_bg.wasm: %s bytes (%s before wasm-opt), %s bytes gzipped\n' "$size" "$raw" "$gz"
