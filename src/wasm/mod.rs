//! The WebAssembly bindings: the only code in the crate that knows wasm-bindgen.
//!
//! Conventions (see DEVELOPERS.md): camelCase functions taking one options object (read with
//! serde-wasm-bindgen; unknown fields are rejected so typos surface), plain result objects with
//! `Float64Array` samples, and errors thrown as JS `Error`s carrying the core's message, with a
//! `kind` property (`"invalid-input"`, `"infeasible"`, `"numerical"`). Each binding converts,
//! calls the core and converts back; nothing here computes.

use crate::error::{Error, ErrorKind};
use js_sys::{Array, Float64Array, Object, Reflect};
use serde::de::DeserializeOwned;
use wasm_bindgen::prelude::*;
use wasm_bindgen::JsCast;

mod agv;
mod dubins;
mod eta;
mod parking;
mod tiles;
mod trailer;
mod velocity;

pub use agv::agv_inversion;
pub use dubins::{dubins_airplane, dubins_path};
pub use eta::{eta3_spline, eta4_spline};
pub use parking::{parking_presets, plan_parking};
pub use tiles::plan_tiles;
pub use trailer::plan_trailer;
pub use velocity::plan_velocity;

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

/// Read an options object, naming the offending field in the message
/// ("options.start.kappa: invalid type: string \"a\", expected f64").
pub(crate) fn parse<T: DeserializeOwned>(options: JsValue) -> Result<T, JsValue> {
    if options.is_undefined() || options.is_null() {
        return Err(js_error(&Error::invalid("an options object is required")));
    }
    let de = serde_wasm_bindgen::Deserializer::from(options);
    serde_path_to_error::deserialize(de).map_err(|e| {
        let path = e.path().to_string();
        let inner = e.into_inner().to_string();
        let inner = inner.strip_prefix("Error: ").unwrap_or(&inner);
        let msg = if path == "." { format!("options: {inner}") } else { format!("options.{path}: {inner}") };
        js_error(&Error::invalid(msg))
    })
}

/// Reject keys of `obj` that are not in `allowed` (serde-wasm-bindgen only reads the fields
/// it knows, so a typo such as `kapa` would otherwise be ignored silently).
pub(crate) fn reject_unknown(obj: &JsValue, path: &str, allowed: &[&str]) -> Result<(), JsValue> {
    if !obj.is_object() {
        return Ok(()); // the typed parse reports the wrong type
    }
    let as_object: &Object = obj.unchecked_ref();
    for key in Object::keys(as_object).iter() {
        let key = key.as_string().unwrap_or_default();
        if !allowed.contains(&key.as_str()) {
            return Err(js_error(&Error::invalid(format!(
                "{path}: unknown field `{key}`, expected one of {}",
                allowed.iter().map(|a| format!("`{a}`")).collect::<Vec<_>>().join(", ")
            ))));
        }
    }
    Ok(())
}

/// Builds a plain JS result object.
pub(crate) struct Obj(Object);

impl Obj {
    pub(crate) fn new() -> Self {
        Obj(Object::new())
    }
    fn set(self, key: &str, value: &JsValue) -> Self {
        // Keys are interned: a cached JS string instead of a UTF-8 decode on every call.
        let _ = Reflect::set(&self.0, &JsValue::from_str(wasm_bindgen::intern(key)), value);
        self
    }
    pub(crate) fn num(self, key: &str, v: f64) -> Self {
        self.set(key, &JsValue::from_f64(v))
    }
    pub(crate) fn bool(self, key: &str, v: bool) -> Self {
        self.set(key, &JsValue::from_bool(v))
    }
    #[allow(dead_code)] // used by planners that report a label (regime, status)
    pub(crate) fn str(self, key: &str, v: &str) -> Self {
        self.set(key, &JsValue::from_str(v))
    }
    pub(crate) fn f64s(self, key: &str, v: &[f64]) -> Self {
        self.set(key, &Float64Array::from(v).into())
    }
    pub(crate) fn strs(self, key: &str, v: &[String]) -> Self {
        let arr: Array = v.iter().map(|s| JsValue::from_str(s)).collect();
        self.set(key, &arr.into())
    }
    /// Any JS value (an array, `null`, …).
    pub(crate) fn val(self, key: &str, v: &JsValue) -> Self {
        self.set(key, v)
    }
    pub(crate) fn obj(self, key: &str, v: Obj) -> Self {
        self.set(key, &v.0.into())
    }
    pub(crate) fn build(self) -> JsValue {
        self.0.into()
    }
}
