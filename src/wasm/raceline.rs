//! `raceLine`: minimum-lap-time race line (core: [`crate::raceline`]).

use super::to_js::{to_js, Samples};
use super::{js_error, parse};
use crate::error::{check, Error};
use crate::raceline::{self, Method, Progress, Request, Shape, Vehicle};
use serde::de::IgnoredAny;
use serde::{Deserialize, Serialize};
use tsify::Tsify;
use wasm_bindgen::prelude::*;
use wasm_bindgen::JsCast;

/// A track of {@link raceLine}: the thesis ellipse (semi-axes `a` along x, default 45 m, and
/// `b` along y, default 95 m), the thesis flower (ρ = 200 − 40 cos 4t), or any closed
/// counter-clockwise centre line through at least 8 points (closed implicitly; a last point
/// equal to the first is dropped; the start is the first point). `width` is the full track
/// width (m), default 10.
#[derive(Deserialize, Tsify)]
#[serde(tag = "kind", rename_all = "lowercase", deny_unknown_fields)]
enum RaceTrack {
    Ellipse {
        #[tsify(optional)]
        a: Option<f64>,
        #[tsify(optional)]
        b: Option<f64>,
        #[tsify(optional)]
        width: Option<f64>,
    },
    Flower {
        #[tsify(optional)]
        width: Option<f64>,
    },
    Centerline {
        x: Vec<f64>, y: Vec<f64>,
        width: f64,
    },
}

/// The vehicle model of {@link raceLine}.
#[derive(Deserialize, Tsify, Clone, Copy)]
#[serde(rename_all = "kebab-case")]
enum RaceModel {
    PointMass,
    Bicycle,
}

/// The tyres of the bicycle.
#[derive(Deserialize, Tsify, Clone, Copy)]
#[serde(rename_all = "kebab-case")]
enum RaceTyres {
    Linear,
    MagicFormula,
}

/// "ocp": the full optimal control problem by SCP; "min-curvature": the minimum-curvature line
/// with a forward–backward speed profile; "centerline": the centre line with that profile.
#[derive(Deserialize, Tsify, Clone, Copy)]
#[serde(rename_all = "kebab-case")]
enum RaceMethod {
    Ocp,
    MinCurvature,
    Centerline,
}

/// Options of {@link raceLine}.
#[derive(Deserialize, Tsify)]
#[serde(rename_all = "camelCase", deny_unknown_fields)]
struct RaceLineOptions {
    track: RaceTrack,
    /// Laps, 1 … 5 (default 1). Fixed start on the centre line, aligned, at v0; free end.
    #[tsify(optional)]
    laps: Option<usize>,
    /// Vehicle model (default "bicycle").
    #[tsify(optional)]
    model: Option<RaceModel>,
    /// Tyres of the bicycle (default "linear"; "magic-formula" is experimental).
    #[tsify(optional)]
    tyres: Option<RaceTyres>,
    /// Start speed (m/s), default 10 (15 for Magic Formula tyres).
    #[tsify(optional)]
    v0: Option<f64>,
    /// Grid spacing along the centre line (m), ≥ 0.25, default 2.
    #[tsify(optional)]
    ds: Option<f64>,
    /// Friction-circle radius (m/s²), default 10 (Magic Formula: the bound on |ax| only).
    #[tsify(optional)]
    a_max: Option<f64>,
    /// Default "ocp".
    #[tsify(optional)]
    method: Option<RaceMethod>,
    /// SCP iteration budget, 1 … 500 (default 60; Magic Formula: 160 in all, of which the linear
    /// warm start takes at most half).
    #[tsify(optional)]
    max_iterations: Option<usize>,
    /// Called after every SCP iteration; if it throws, the solve stops with an Error. (Read
    /// separately, being a function, see [`race_line`]: declared here so that the strict parse
    /// accepts the key.)
    #[tsify(optional, type = "(p: RaceLineProgress) => void")]
    #[allow(dead_code)]
    on_progress: Option<IgnoredAny>,
}

/// Reported after every SCP iteration of {@link raceLine}.
#[derive(Serialize, Tsify)]
struct RaceLineProgress {
    /// Iteration number, from 1.
    iteration: usize,
    /// Time of the current iterate (s).
    time: f64,
    /// Its dynamics defect Σ‖x_{i+1} − Φ_i‖₁.
    defect: f64,
}

/// The result of {@link raceLine}: samples at the grid nodes s_i = i·h (h ≈ ds). Inputs
/// (`ax`, `delta`) and `ay` belong to the interval starting at the node (the last node repeats
/// the last interval's).
#[derive(Serialize, Tsify)]
#[serde(rename_all = "camelCase")]
struct RaceLineResult {
    /// Total time (s) = the sum of the time steps.
    time: f64,
    /// Time of each lap (s).
    lap_times: Samples,
    /// Centre-line arc length (m).
    s: Samples,
    /// Time (s).
    t: Samples,
    /// Position (m).
    x: Samples, y: Samples,
    /// Lateral offset from the centre line, left positive (m), |n| ≤ width/2.
    n: Samples,
    /// Speed (m/s; vx for the bicycle).
    v: Samples,
    /// Longitudinal and lateral acceleration (m/s²).
    ax: Samples, ay: Samples,
    /// Steering angle (rad); steady-state L κ + Kus ay for the point mass and the FB lines.
    delta: Samples,
    /// Heading (rad), continuous.
    psi: Samples,
    /// SCP iterations (min-curvature: 1 QP; centerline: 0).
    iterations: usize,
    /// Final dynamics defect (0 for the FB methods).
    defect: f64,
    /// "converged", "max-iterations" or "stalled".
    #[tsify(type = "\"converged\" | \"max-iterations\" | \"stalled\"")]
    status: &'static str,
    /// Length of one lap of the centre line (m).
    track_length: f64,
    /// The stopping test that ended the solve, in words (e.g. "defect ≤ 1e-6 and the accepted
    /// step changed the merit by < 1e-7 (relative)"; "the iteration budget ran out").
    reason: String,
}

fn request(o: RaceLineOptions) -> Result<Request, Error> {
    let (shape, width) = match o.track {
        RaceTrack::Ellipse { a, b, width } => (Shape::Ellipse { a: a.unwrap_or(45.0), b: b.unwrap_or(95.0) }, width),
        RaceTrack::Flower { width } => (Shape::Flower, width),
        RaceTrack::Centerline { x, y, width } => (Shape::Centerline { x, y }, Some(width)),
    };
    let width = check::positive("track.width", width.unwrap_or(10.0))?;
    let vehicle = match (o.model.unwrap_or(RaceModel::Bicycle), o.tyres) {
        (RaceModel::PointMass, None) => Vehicle::PointMass,
        (RaceModel::PointMass, Some(_)) => {
            return Err(Error::invalid("tyres apply to the bicycle only (model is \"point-mass\")"))
        }
        (RaceModel::Bicycle, None | Some(RaceTyres::Linear)) => Vehicle::linear_bicycle(),
        (RaceModel::Bicycle, Some(RaceTyres::MagicFormula)) => Vehicle::mf_bicycle(),
    };
    let d = Request::default();
    Ok(Request {
        shape,
        half_width: 0.5 * width,
        laps: o.laps.unwrap_or(d.laps),
        vehicle,
        v0: o.v0,
        ds: o.ds.unwrap_or(d.ds),
        a_max: o.a_max.unwrap_or(d.a_max),
        method: match o.method.unwrap_or(RaceMethod::Ocp) {
            RaceMethod::Ocp => Method::Ocp,
            RaceMethod::MinCurvature => Method::MinCurvature,
            RaceMethod::Centerline => Method::Centerline,
        },
        max_iterations: o.max_iterations,
        ..d
    })
}

/// Minimum-lap-time race line of the thesis' car on a closed track (spec seed001): the full
/// optimal control problem by sequential convex programming, or the quasi-steady baselines.
///
/// ```js
/// const r = raceLine({ track: { kind: "ellipse" }, ds: 2 });
/// r.time;        // ≈ 18.06 s (thesis 18.039 s, spec reproduction 18.058 s at ds 1)
/// r.trackLength; // 453.963 m
/// ```
#[wasm_bindgen(js_name = raceLine, unchecked_return_type = "RaceLineResult")]
pub fn race_line(#[wasm_bindgen(unchecked_param_type = "RaceLineOptions")] options: JsValue) -> Result<JsValue, JsValue> {
    // The callback is a function, so it is read with a catching Reflect.get; the options
    // struct declares the key (ignoring its value) so that the strict parse accepts it.
    let callback = if options.is_object() {
        match js_sys::Reflect::get(&options, &JsValue::from_str("onProgress")) {
            Ok(v) if v.is_undefined() || v.is_null() => None,
            Ok(v) => match v.dyn_into::<js_sys::Function>() {
                Ok(f) => Some(f),
                Err(_) => return Err(js_error(&Error::invalid("options.onProgress must be a function"))),
            },
            Err(_) => return Err(js_error(&Error::invalid("options.onProgress could not be read"))),
        }
    } else {
        None
    };
    let req = request(parse(options)?)?;
    let mut thrown: Option<JsValue> = None;
    let mut report = |p: &Progress| -> bool {
        let Some(f) = &callback else { return true };
        let arg = RaceLineProgress { iteration: p.iteration, time: p.time, defect: p.defect };
        match to_js(&arg).and_then(|arg| f.call1(&JsValue::NULL, &arg)) {
            Ok(_) => true,
            Err(e) => {
                thrown = Some(e);
                false
            }
        }
    };
    let result = raceline::plan_with_progress(&req, &mut report);
    if let Some(e) = thrown {
        let msg = e
            .dyn_ref::<js_sys::Error>()
            .map(|err| String::from(err.message()))
            .unwrap_or_else(|| "a non-Error value".to_string());
        return Err(Error::invalid(format!("onProgress threw: {msg}")).into());
    }
    let p = result?;
    to_js(&RaceLineResult {
        time: p.time,
        lap_times: p.lap_times.into(), s: p.s.into(), t: p.t.into(), x: p.x.into(), y: p.y.into(), n: p.n.into(),
        v: p.v.into(), ax: p.ax.into(), ay: p.ay.into(), delta: p.delta.into(), psi: p.psi.into(),
        iterations: p.iterations,
        defect: p.defect,
        status: p.status.as_str(),
        track_length: p.track_length,
        reason: p.reason,
    })
}
