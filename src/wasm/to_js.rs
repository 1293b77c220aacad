//! Results to JavaScript: a binding's result struct becomes a plain JS object through one serde
//! `Serializer` (`tape.rs`: written in wasm memory, rebuilt by `glue.js` in one call), so that
//! a result is declared once (a `#[derive(Serialize, Tsify)]` struct whose doc comments become
//! its TypeScript) instead of being built key by key.
//!
//! The mapping is the one of the API conventions (DEVELOPERS.md):
//! - a struct or a map is a plain object (keys sent once per instance); a field skipped by
//!   `skip_serializing_if` is absent;
//! - a number is a JS number, and `null` when it is not finite (a result never holds NaN or
//!   ±Infinity: "no value" is `null`); `None` and `()` are `null`;
//! - [`Samples`] (a `Vec<f64>` of samples) is a `Float64Array`, [`Flags`] a `Uint8Array`; other
//!   sequences and tuples are arrays;
//! - a unit enum variant is its (serde-renamed) name as a string; a variant with data is
//!   `{ name: data }` (serde's external tagging).

use js_sys::Reflect;
use serde::ser::{self, Serialize};
use std::fmt;
use tsify::Tsify;
use wasm_bindgen::prelude::*;

/// The newtype name by which [`Samples`] tells this serializer to build a `Float64Array`.
pub(super) const SAMPLES: &str = "\u{1}kinolab::Samples";

/// Sampled values of a result, delivered to JavaScript as a `Float64Array`.
#[derive(Debug, Clone, Default, PartialEq, Tsify)]
#[tsify(type = "Float64Array")]
pub(crate) struct Samples(pub(crate) Vec<f64>);

impl From<Vec<f64>> for Samples {
    fn from(v: Vec<f64>) -> Self {
        Samples(v)
    }
}

impl From<&[f64]> for Samples {
    fn from(v: &[f64]) -> Self {
        Samples(v.to_vec())
    }
}

impl FromIterator<f64> for Samples {
    fn from_iter<I: IntoIterator<Item = f64>>(iter: I) -> Self {
        Samples(iter.into_iter().collect())
    }
}

impl Serialize for Samples {
    fn serialize<S: ser::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        // Any other serializer sees a list of numbers.
        s.serialize_newtype_struct(SAMPLES, &self.0)
    }
}

/// Per-sample flags (1 or 0), delivered to JavaScript as a `Uint8Array`.
#[derive(Debug, Clone, Default, PartialEq, Tsify)]
#[tsify(type = "Uint8Array")]
pub(crate) struct Flags(pub(crate) Vec<u8>);

impl From<&[bool]> for Flags {
    fn from(v: &[bool]) -> Self {
        Flags(v.iter().map(|&b| u8::from(b)).collect())
    }
}

impl Serialize for Flags {
    fn serialize<S: ser::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        s.serialize_bytes(&self.0)
    }
}

/// `value` as a plain JS value (see the module documentation).
pub(crate) fn to_js<T: Serialize + ?Sized>(value: &T) -> Result<JsValue, JsValue> {
    super::tape::encode(value).map_err(|e| {
        let err = js_sys::Error::new(&format!("the result could not be converted ({})", e.0));
        let _ = Reflect::set(&err, &"kind".into(), &"numerical".into());
        err.into()
    })
}

/// Why a value could not be converted (a bug in a result type, never user input).
#[derive(Debug)]
pub(crate) struct SerError(pub(super) String);

impl fmt::Display for SerError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for SerError {}

impl ser::Error for SerError {
    fn custom<T: fmt::Display>(msg: T) -> Self {
        SerError(msg.to_string())
    }
}

/// A trajectory sampled in time (`kinolab::Trajectory`): the planner's reference point (each
/// result says which), its body heading (rad, continuous) and signed speed (m/s, negative
/// while reversing). Times are non-decreasing.
#[derive(serde::Serialize, Tsify)]
pub(crate) struct Trajectory {
    t: Samples,
    x: Samples,
    y: Samples,
    theta: Samples,
    v: Samples,
}

impl From<&crate::trajectory::Trajectory> for Trajectory {
    fn from(tr: &crate::trajectory::Trajectory) -> Self {
        Trajectory {
            t: tr.t.as_slice().into(),
            x: tr.x.as_slice().into(),
            y: tr.y.as_slice().into(),
            theta: tr.theta.as_slice().into(),
            v: tr.v.as_slice().into(),
        }
    }
}

/// One constant-jerk piece of a speed profile (`planVelocity`, `agvInversion`).
#[derive(serde::Serialize, Tsify)]
pub(super) struct VelocitySegment {
    /// Duration (s).
    pub(super) duration: f64,
    /// Constant jerk (m/s³).
    pub(super) jerk: f64,
}

/// The pieces of a speed profile as the results carry them.
pub(super) fn segments(segs: &[crate::velocity::Segment]) -> Vec<VelocitySegment> {
    segs.iter().map(|g| VelocitySegment { duration: g.duration, jerk: g.jerk }).collect()
}
