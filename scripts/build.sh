#!/usr/bin/env bash
# Build the release wasm, generate pkg/ (kinolab.js, kinolab_bg.wasm, kinolab.d.ts, plus
# package.json and node.js so that pkg/ is an npm package Node can import without a bundler),
# and write dist/: the playground (gallery, every demo, embed.js), pkg/ and the vendored npm JS,
# self-contained: copy it to any static server, under any sub-path; it works offline.
set -euo pipefail
cd "$(dirname "$0")/.."
cargo build --lib --release --target wasm32-unknown-unknown
rm -rf pkg/snippets
wasm-bindgen --target web --out-dir pkg --out-name kinolab \
  "${CARGO_TARGET_DIR:-target}/wasm32-unknown-unknown/release/kinolab.wasm"
raw=$(stat -c %s pkg/kinolab_bg.wasm)
# Optimise with wasm-opt from npm's binaryen (Debian's binaryen corrupts wasm-bindgen output; see
# ../shared/PITFALLS.md); scripts/setup.sh installs it.
wasm_opt=node_modules/binaryen/bin/wasm-opt
if [ ! -f "$wasm_opt" ]; then
  echo "[build] $wasm_opt is missing: run bash scripts/setup.sh" >&2
  exit 1
fi
# -O3, with the features rustc enables by default for wasm32-unknown-unknown.
opt() {
  node "$wasm_opt" -O3 --enable-bulk-memory --enable-nontrapping-float-to-int --enable-sign-ext \
    --enable-mutable-globals --enable-reference-types --enable-multivalue "$1" -o "$1"
}
opt pkg/kinolab_bg.wasm
size=$(stat -c %s pkg/kinolab_bg.wasm)
gz=$(gzip -9 -c pkg/kinolab_bg.wasm | wc -c)
printf '\033[1m[build]\033[0m pkg/kinolab_bg.wasm: %s bytes (%s before wasm-opt), %s bytes gzipped\n' "$size" "$raw" "$gz"

# The JS layer above the raw exports (what pages and users import).
cp js/index.js js/fast.js js/index.d.ts pkg/

# ---- one module per demo family ------------------------------------------------------------------
# pkg/ above holds every family (the npm package, the tests, the benchmark page). Each demo page
# loads only its own family's module, pkg/family/<feature>/ (the same JS layer over a wasm built
# with only that family's bindings; see the features in Cargo.toml and www/lib/kinolab.js), a
# fraction of the whole. KINOLAB_SPLIT=0 skips them (a quicker build; each family's entry then
# forwards to the whole module).
# The features of Cargo.toml, one per family.
families="eta velocity agv parking trailer dubins tracking raceline tiles"
rm -rf pkg/family
if [ "${KINOLAB_SPLIT:-1}" != 0 ]; then
  target="${CARGO_TARGET_DIR:-target}/wasm32-unknown-unknown/release/kinolab.wasm"
  for family in $families; do
    out="pkg/family/$family"
    cargo build --quiet --lib --release --target wasm32-unknown-unknown --no-default-features --features "$family"
    wasm-bindgen --target web --out-dir "$out" --out-name kinolab --no-typescript "$target"
    opt "$out/kinolab_bg.wasm"
    cp js/index.js js/fast.js "$out/"
    printf '\033[1m[build]\033[0m %s: %s bytes, %s bytes gzipped\n' "$out/kinolab_bg.wasm" \
      "$(stat -c %s "$out/kinolab_bg.wasm")" "$(gzip -9 -c "$out/kinolab_bg.wasm" | wc -c)"
  done
  # Leave target/'s kinolab.wasm as the whole module (what the wasm tests and `cargo build` expect).
  cargo build --quiet --lib --release --target wasm32-unknown-unknown
else
  # Each family's entry forwards to the whole module, so that the pages load it without a 404.
  for family in $families; do
    mkdir -p "pkg/family/$family"
    echo "export * from '../../index.js';" > "pkg/family/$family/index.js"
  done
fi

# ---- pkg/ as an npm package ---------------------------------------------------------------------
version=$(sed -n 's/^version *= *"\(.*\)"/\1/p' Cargo.toml | head -n 1)
cat > pkg/node.js <<'EOF'
// Node entry of the kinolab package: instantiates the wasm from the package's own file (wasm-bindgen's
// `--target web` init would fetch it, which Node cannot do for a file), then re-exports the API.
import { readFileSync } from 'node:fs';
import { load } from './index.js';

await load(readFileSync(new URL('./kinolab_bg.wasm', import.meta.url)));

export * from './index.js';
EOF
cat > pkg/package.json <<EOF
{
  "name": "kinolab",
  "version": "${version}",
  "description": "Optimal motion planning (velocity profiles, η-splines, parking, truck-trailer, AGV, Dubins airplane) in WebAssembly.",
  "type": "module",
  "main": "./node.js",
  "module": "./index.js",
  "types": "./index.d.ts",
  "exports": {
    ".": {
      "types": "./index.d.ts",
      "node": "./node.js",
      "default": "./index.js"
    },
    "./web": { "types": "./kinolab.d.ts", "default": "./kinolab.js" },
    "./kinolab_bg.wasm": "./kinolab_bg.wasm",
    "./package.json": "./package.json"
  },
  "files": ["index.js", "fast.js", "index.d.ts", "kinolab.js", "kinolab_bg.wasm", "kinolab.d.ts", "kinolab_bg.wasm.d.ts", "node.js", "snippets", "README.md"],
  "sideEffects": ["./node.js"]
}
EOF

# ---- dist/ ----------------------------------------------------------------------------------------
if [ ! -f node_modules/uplot/dist/uPlot.esm.js ]; then
  echo "[build] node_modules/uplot is missing: run 'npm ci --no-audit --no-fund' first" >&2
  exit 1
fi
rm -rf dist
mkdir -p dist/pkg dist/vendor/uplot
cp -r www/. dist/
cp pkg/*.js pkg/*.d.ts pkg/kinolab_bg.wasm pkg/package.json dist/pkg/
cp -r pkg/snippets dist/pkg/
[ -d pkg/family ] && cp -r pkg/family dist/pkg/
[ -f pkg/README.md ] && cp pkg/README.md dist/pkg/
cp -r node_modules/uplot/dist dist/vendor/uplot/dist
cp node_modules/uplot/LICENSE dist/vendor/uplot/ 2>/dev/null || true
printf '\033[1m[build]\033[0m dist/: %s files, %s\n' "$(find dist -type f | wc -l)" "$(du -sh dist | cut -f1)"
