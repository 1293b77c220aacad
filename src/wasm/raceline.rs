//! `raceLine`: minimum-lap-time race line (core: [`crate::raceline`]).

use super::{js_error, parse, Obj};
use crate::error::{check, Error};
use crate::raceline::{self, Method, Progress, Request, Shape, Vehicle};
use serde::de::IgnoredAny;
use serde::Deserialize;
use wasm_bindgen::prelude::*;
use wasm_bindgen::JsCast;

#[wasm_bindgen(typescript_custom_section)]
const TS: &'static str = r#"
/** A track of {@link raceLine}: the thesis ellipse (semi-axes `a` along x, default 45 m, and
 *  `b` along y, default 95 m), the thesis flower (ρ = 200 − 40 cos 4t), or any closed
 *  counter-clockwise centre line through at least 8 points (closed implicitly: do not repeat
 *  the first point; the start is the first point). `width` is the full track width (m),
 *  default 10. */
export type RaceTrack =
  | { kind: "ellipse"; a?: number; b?: number; width?: number }
  | { kind: "flower"; width?: number }
  | { kind: "centerline"; x: number[]; y: number[]; width: number };
/** Reported after every SCP iteration of {@link raceLine}. */
export interface RaceLineProgress {
  /** Iteration number, from 1. */
  iteration: number;
  /** Time of the current iterate (s). */
  time: number;
  /** Its dynamics defect Σ‖x_{i+1} − Φ_i‖₁. */
  defect: number;
}
/** Options of {@link raceLine}. */
export interface RaceLineOptions {
  track: RaceTrack;
  /** Laps, 1 … 5 (default 1). Fixed start on the centre line, aligned, at v0; free end. */
  laps?: number;
  /** Vehicle model (default "bicycle"). */
  model?: "point-mass" | "bicycle";
  /** Tyres of the bicycle (default "linear"; "magic-formula" is experimental). */
  tyres?: "linear" | "magic-formula";
  /** Start speed (m/s), default 10 (15 for Magic Formula tyres). */
  v0?: number;
  /** Grid spacing along the centre line (m), ≥ 0.25, default 2. */
  ds?: number;
  /** Friction-circle radius (m/s²), default 10 (Magic Formula: the bound on |ax| only). */
  aMax?: number;
  /** "ocp" (default): the full optimal control problem by SCP; "min-curvature": the
   *  minimum-curvature line with a forward–backward speed profile; "centerline": the centre
   *  line with that profile. */
  method?: "ocp" | "min-curvature" | "centerline";
  /** SCP iteration budget, 1 … 500 (default 60; Magic Formula: 160 in all, of which the linear
   *  warm start takes at most half). */
  maxIterations?: number;
  /** Called after every SCP iteration; if it throws, the solve stops with an Error. */
  onProgress?: (p: RaceLineProgress) => void;
}
/** The result of {@link raceLine}: samples at the grid nodes s_i = i·h (h ≈ ds). Inputs
 *  (`ax`, `delta`) and `ay` belong to the interval starting at the node (the last node repeats
 *  the last interval's). */
export interface RaceLineResult {
  /** Total time (s) = the sum of the time steps. */
  time: number;
  /** Time of each lap (s). */
  lapTimes: Float64Array;
  /** Centre-line arc length (m) and time (s). */
  s: Float64Array; t: Float64Array;
  /** Position (m). */
  x: Float64Array; y: Float64Array;
  /** Lateral offset from the centre line, left positive (m), |n| ≤ width/2. */
  n: Float64Array;
  /** Speed (m/s; vx for the bicycle). */
  v: Float64Array;
  /** Longitudinal and lateral acceleration (m/s²). */
  ax: Float64Array; ay: Float64Array;
  /** Steering angle (rad); steady-state L κ + Kus ay for the point mass and the FB lines. */
  delta: Float64Array;
  /** Heading (rad), continuous. */
  psi: Float64Array;
  /** SCP iterations (min-curvature: 1 QP; centerline: 0). */
  iterations: number;
  /** Final dynamics defect (0 for the FB methods). */
  defect: number;
  /** "converged", "max-iterations" or "stalled". */
  status: "converged" | "max-iterations" | "stalled";
  /** Length of one lap of the centre line (m). */
  trackLength: number;
  /** The stopping test that ended the solve, in words (e.g. "defect ≤ 1e-6 and the accepted
   *  step changed the merit by < 1e-7 (relative)"; "the iteration budget ran out"). */
  reason: string;
}
"#;

#[derive(Deserialize)]
#[serde(tag = "kind", rename_all = "lowercase", deny_unknown_fields)]
enum TrackOptions {
    Ellipse {
        #[serde(default)]
        a: Option<f64>,
        #[serde(default)]
        b: Option<f64>,
        #[serde(default)]
        width: Option<f64>,
    },
    Flower {
        #[serde(default)]
        width: Option<f64>,
    },
    Centerline {
        x: Vec<f64>,
        y: Vec<f64>,
        width: f64,
    },
}

#[derive(Deserialize, Clone, Copy)]
#[serde(rename_all = "kebab-case")]
enum ModelName {
    PointMass,
    Bicycle,
}

#[derive(Deserialize, Clone, Copy)]
#[serde(rename_all = "kebab-case")]
enum TyreName {
    Linear,
    MagicFormula,
}

#[derive(Deserialize, Clone, Copy)]
#[serde(rename_all = "kebab-case")]
enum MethodName {
    Ocp,
    MinCurvature,
    Centerline,
}

#[derive(Deserialize)]
#[serde(rename_all = "camelCase", deny_unknown_fields)]
struct Options {
    track: TrackOptions,
    #[serde(default)]
    laps: Option<usize>,
    #[serde(default)]
    model: Option<ModelName>,
    #[serde(default)]
    tyres: Option<TyreName>,
    #[serde(default)]
    v0: Option<f64>,
    #[serde(default)]
    ds: Option<f64>,
    #[serde(default)]
    a_max: Option<f64>,
    #[serde(default)]
    method: Option<MethodName>,
    #[serde(default)]
    max_iterations: Option<usize>,
    /// Read separately (a function), see [`race_line`].
    #[serde(default)]
    #[allow(dead_code)]
    on_progress: Option<IgnoredAny>,
}

fn request(o: Options) -> Result<Request, Error> {
    let (shape, width) = match o.track {
        TrackOptions::Ellipse { a, b, width } => (Shape::Ellipse { a: a.unwrap_or(45.0), b: b.unwrap_or(95.0) }, width),
        TrackOptions::Flower { width } => (Shape::Flower, width),
        TrackOptions::Centerline { x, y, width } => (Shape::Centerline { x, y }, Some(width)),
    };
    let width = check::positive("track.width", width.unwrap_or(10.0))?;
    let vehicle = match (o.model.unwrap_or(ModelName::Bicycle), o.tyres) {
        (ModelName::PointMass, None) => Vehicle::PointMass,
        (ModelName::PointMass, Some(_)) => {
            return Err(Error::invalid("tyres apply to the bicycle only (model is \"point-mass\")"))
        }
        (ModelName::Bicycle, None | Some(TyreName::Linear)) => Vehicle::linear_bicycle(),
        (ModelName::Bicycle, Some(TyreName::MagicFormula)) => Vehicle::mf_bicycle(),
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
        method: match o.method.unwrap_or(MethodName::Ocp) {
            MethodName::Ocp => Method::Ocp,
            MethodName::MinCurvature => Method::MinCurvature,
            MethodName::Centerline => Method::Centerline,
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
    let o: Options = parse(options)?;
    let req = request(o).map_err(|e| js_error(&e))?;
    let mut thrown: Option<JsValue> = None;
    let mut report = |p: &Progress| -> bool {
        let Some(f) = &callback else { return true };
        let arg = Obj::new().num("iteration", p.iteration as f64).num("time", p.time).num("defect", p.defect).build();
        match f.call1(&JsValue::NULL, &arg) {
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
        return Err(js_error(&Error::invalid(format!("onProgress threw: {msg}"))));
    }
    let p = result.map_err(|e| js_error(&e))?;
    Ok(Obj::new()
        .num("time", p.time)
        .f64s("lapTimes", &p.lap_times)
        .f64s("s", &p.s)
        .f64s("t", &p.t)
        .f64s("x", &p.x)
        .f64s("y", &p.y)
        .f64s("n", &p.n)
        .f64s("v", &p.v)
        .f64s("ax", &p.ax)
        .f64s("ay", &p.ay)
        .f64s("delta", &p.delta)
        .f64s("psi", &p.psi)
        .num("iterations", p.iterations as f64)
        .num("defect", p.defect)
        .str("status", p.status.as_str())
        .num("trackLength", p.track_length)
        .str("reason", &p.reason)
        .build())
}
