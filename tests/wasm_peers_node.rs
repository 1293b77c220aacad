//! kinolab against its peers in wasm, in Node.js (opt-in benchmark, issue #9; see
//! `wasm_peers/mod.rs`): `cargo test --release --target wasm32-unknown-unknown --test
//! wasm_peers_node -- --nocapture`, or `bash scripts/bench-wasm-peers.sh` for Node and Chromium.
#![cfg(target_arch = "wasm32")]

/// The runtime named in the table.
const RUNTIME: &str = "node";

#[path = "wasm_peers/mod.rs"]
mod wasm_peers;
