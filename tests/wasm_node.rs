//! wasm-bindgen-test suite run in Node.js: `cargo test --target wasm32-unknown-unknown --test wasm_node`.
#![cfg(target_arch = "wasm32")]

#[path = "wasm_common/mod.rs"]
mod wasm_common;
