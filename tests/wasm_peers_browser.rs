//! kinolab against its peers in wasm, in headless Chromium (opt-in benchmark, issue #9; see
//! `wasm_peers/mod.rs`; chromedriver on PATH, options in webdriver.json): `cargo test --release
//! --target wasm32-unknown-unknown --test wasm_peers_browser -- --nocapture`, or
//! `bash scripts/bench-wasm-peers.sh` for Node and Chromium.
#![cfg(target_arch = "wasm32")]

wasm_bindgen_test::wasm_bindgen_test_configure!(run_in_browser);

/// The runtime named in the table.
const RUNTIME: &str = "chromium";

#[path = "wasm_peers/mod.rs"]
mod wasm_peers;
