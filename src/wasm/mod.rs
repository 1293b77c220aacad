//! The WebAssembly bindings: the only code in the crate that knows wasm-bindgen.
//!
//! Conventions (see DEVELOPERS.md): camelCase functions taking one options object (read by the
//! one strict parser, [`parse`]: copied as JSON through a catching call, parsed by serde_json
//! into a struct declared once with `deny_unknown_fields`), plain result objects with
//! `Float64Array` samples, and errors thrown as JS `Error`s carrying the core's message, with a
//! `kind` property (`"invalid-input"`, `"infeasible"`, `"numerical"`). Each binding converts,
//! calls the core and converts back; nothing here computes.

use crate::error::{Error, ErrorKind};
use js_sys::Reflect;
use wasm_bindgen::prelude::*;

mod agv;
mod bench;
mod dubins;
mod eta;
mod fast;
mod parking;
mod parse;
mod tracking;
mod raceline;
mod tiles;
mod tape;
mod to_js;
mod trailer;
mod velocity;

pub use agv::agv_inversion;
pub use bench::bench_core;
pub use dubins::{dubins_airplane, dubins_path};
pub use eta::{eta3_spline, eta4_spline};
pub use fast::{fast_label, fast_memory};
pub use parking::{parking_presets, parking_scene, plan_parking};
pub use tracking::simulate_tracking;
pub use raceline::race_line;
pub use tiles::plan_tiles;
pub use trailer::plan_trailer;
pub use velocity::plan_velocity;

pub(crate) use parse::parse;

/// Runs when the module is instantiated: a panic (which would be a bug: the core returns
/// errors) is reported on the console with its message instead of an opaque trap.
#[wasm_bindgen(start)]
pub fn start() {
    console_error_panic_hook::set_once();
}

/// The crate version, e.g. `"0.1.0"`.
#[wasm_bindgen]
pub fn version() -> String {
    env!("CARGO_PKG_VERSION").to_string()
}

/// A core error as a thrown JS `Error`.
pub(crate) fn js_error(e: &Error) -> JsValue {
    let err = js_sys::Error::new(e.message());
    let kind = match e.kind() {
        ErrorKind::InvalidInput => "invalid-input",
        ErrorKind::Infeasible => "infeasible",
        ErrorKind::Numerical => "numerical",
    };
    let _ = Reflect::set(&err, &"kind".into(), &kind.into());
    err.into()
}

/// A core error thrown as a JS `Error`, so that bindings can use `?` on core results.
impl From<Error> for JsValue {
    fn from(e: Error) -> Self {
        js_error(&e)
    }
}
