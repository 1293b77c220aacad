//! `benchCore`: times the core work of an export inside wasm, without the JS conversions, so a
//! benchmark can tell the cost of the boundary (a full call minus this) from the planning.

use super::parse::clip;
#[cfg(feature = "dubins")]
use super::dubins;
#[cfg(feature = "eta")]
use super::eta;
#[cfg(feature = "velocity")]
use super::velocity;
use crate::error::Error;
#[cfg(feature = "eta")]
use crate::eta::EtaOrder;
use js_sys::{Function, Reflect};
use wasm_bindgen::prelude::*;
use wasm_bindgen::JsCast;

/// `performance.now()` in ms (Node and browsers), read with catching calls only.
fn now() -> f64 {
    let perf = Reflect::get(&js_sys::global(), &JsValue::from_str("performance")).unwrap_or(JsValue::UNDEFINED);
    let f = Reflect::get(&perf, &JsValue::from_str("now")).unwrap_or(JsValue::UNDEFINED);
    match f.dyn_ref::<Function>() {
        Some(f) => f.call0(&perf).ok().and_then(|v| v.as_f64()).unwrap_or_else(js_sys::Date::now),
        None => js_sys::Date::now(),
    }
}

fn time(mut f: impl FnMut() -> Result<(), Error>, iterations: u32) -> Result<f64, JsValue> {
    f()?; // warm up, and report an error before timing
    let t0 = now();
    for _ in 0..iterations {
        f()?;
    }
    Ok((now() - t0) * 1000.0 / f64::from(iterations.max(1)))
}

/// Microseconds per call of the core work behind export `name` (`"eta3Spline"`,
/// `"eta4Spline"`, `"planVelocity"`, `"dubinsPath"`, `"dubinsAirplane"`) on `options`, averaged
/// over `iterations` calls (1 … 1e6) after one warm-up call. The options are read once.
///
/// ```js
/// const core = benchCore("dubinsPath", opts, 10000);   // µs in the core
/// // a full dubinsPath(opts) call minus `core` is the cost of the JS boundary
/// ```
#[wasm_bindgen(js_name = benchCore)]
pub fn bench_core(
    #[wasm_bindgen(unchecked_param_type = "string")] name: JsValue,
    options: JsValue,
    #[wasm_bindgen(unchecked_param_type = "number")] iterations: JsValue,
) -> Result<f64, JsValue> {
    // Plain JsValues: the generated glue of a `&str` or `u32` parameter would coerce (or
    // mis-read) whatever a caller passes.
    let Some(name) = name.as_string() else {
        return Err(Error::invalid(format!(
            "benchCore(name, options, iterations): name (the first argument) must be a string such as \"dubinsPath\" (got {})",
            super::parse::js_type(&name)
        ))
        .into());
    };
    let iterations = match iterations.as_f64() {
        Some(n) if n.fract() == 0.0 && (1.0..=1e6).contains(&n) => n as u32,
        _ => {
            return Err(Error::invalid(format!(
                "benchCore(name, options, iterations): iterations (the third argument) must be a whole number between 1 and 1000000 (got {})",
                iterations.as_f64().map_or_else(|| super::parse::js_type(&iterations).to_string(), crate::error::check::show)
            ))
            .into())
        }
    };
    let name = name.as_str();
    match name {
        #[cfg(feature = "eta")]
        "eta3Spline" => time(eta::core(EtaOrder::Eta3, options)?, iterations),
        #[cfg(feature = "eta")]
        "eta4Spline" => time(eta::core(EtaOrder::Eta4, options)?, iterations),
        #[cfg(feature = "velocity")]
        "planVelocity" => time(velocity::core(options)?, iterations),
        #[cfg(feature = "dubins")]
        "dubinsPath" => time(dubins::path_core(options)?, iterations),
        #[cfg(feature = "dubins")]
        "dubinsAirplane" => time(dubins::airplane_core(options)?, iterations),
        _ => Err(Error::invalid(format!(
            "benchCore times eta3Spline, eta4Spline, planVelocity, dubinsPath or dubinsAirplane of this build (got {})",
            clip(name, 40)
        ))
        .into()),
    }
}
