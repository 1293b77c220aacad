//! wasm-bindgen-test suite run in headless Chromium (chromedriver on PATH; options in
//! webdriver.json): `cargo test --target wasm32-unknown-unknown --test wasm_browser`.
#![cfg(target_arch = "wasm32")]

wasm_bindgen_test::wasm_bindgen_test_configure!(run_in_browser);

#[path = "wasm_common/mod.rs"]
mod wasm_common;
