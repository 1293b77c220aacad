//! The WebAssembly bindings: the only code in the crate that knows wasm-bindgen.
//!
//! Conventions (see DEVELOPERS.md): camelCase functions taking one options object (read by the
//! one strict parser, [`parse`]: copied as JSON through a catching call, parsed by serde_json
//! into a struct declared once with `deny_unknown_fields`), plain result objects with
//! `Float64Array` samples, and errors thrown as JS `Error`s carrying the core's message, with a
//! `kind` property (`"invalid-input"`, `"infeasible"`, `"numerical"`). Each binding converts,
//! calls the core and converts back; nothing here computes.

// A build with only some families (see the features in Cargo.toml) leaves shared helpers unused.
#![cfg_attr(
    not(all(
        feature = "eta", feature = "velocity", feature = "agv", feature = "parking", feature = "trailer",
        feature = "dubins", feature = "tracking", feature = "raceline", feature = "tiles"
    )),
    allow(dead_code, unused_imports, unused_variables)
)]

use crate::error::{Error, ErrorKind};
use js_sys::Reflect;
use wasm_bindgen::prelude::*;

#[cfg(feature = "agv")]
mod agv;
mod bench;
#[cfg(feature = "dubins")]
mod dubins;
#[cfg(feature = "eta")]
mod eta;
mod fast;
#[cfg(feature = "parking")]
mod parking;
mod parse;
#[cfg(feature = "tracking")]
mod tracking;
#[cfg(feature = "raceline")]
mod raceline;
#[cfg(feature = "tiles")]
mod tiles;
mod tape;
mod to_js;
#[cfg(feature = "trailer")]
mod trailer;
#[cfg(feature = "velocity")]
mod velocity;

#[cfg(feature = "agv")]
pub use agv::agv_inversion;
pub use bench::bench_core;
#[cfg(feature = "dubins")]
pub use dubins::{dubins_airplane, dubins_path};
#[cfg(feature = "eta")]
pub use eta::{eta3_spline, eta4_spline};
pub use fast::{fast_label, fast_memory};
#[cfg(feature = "parking")]
pub use parking::{parking_presets, parking_scene, plan_parking};
#[cfg(feature = "tracking")]
pub use tracking::simulate_tracking;
#[cfg(feature = "raceline")]
pub use raceline::race_line;
#[cfg(feature = "tiles")]
pub use tiles::plan_tiles;
#[cfg(feature = "trailer")]
pub use trailer::plan_trailer;
#[cfg(feature = "velocity")]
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
