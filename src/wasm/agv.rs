//! `agvInversion`: time-optimal dynamic path inversion of an AGV (core: [`crate::agv`]).

use super::{js_error, parse, Obj};
use crate::agv::{self, AgvRequest, AgvState, SteeringExtreme};
use js_sys::Array;
use serde::Deserialize;
use tsify::Tsify;
use wasm_bindgen::prelude::*;

#[wasm_bindgen(typescript_custom_section)]
const TS: &'static str = r#"
/** An extreme steering angle: value (rad), curve parameter u and time (s). */
export interface AgvSteeringExtreme { delta: number; u: number; t: number }
/** The result of {@link agvInversion}. Time arrays have `samples` entries from t = 0 to tf. */
export interface AgvInversionResult {
  /** Minimum time (s). */
  tf: number;
  /** Length sf of the forward (front-wheel) path Γf (m): the distance of the speed plan. */
  forwardLength: number;
  /** Length of the rear path Γ (m). */
  rearLength: number;
  /** The rear-axle path Γ, uniform in its arc length `s`: position, heading, κ (1/m), dκ/ds (1/m²), u. */
  rear: { s: Float64Array; x: Float64Array; y: Float64Array; theta: Float64Array;
          kappa: Float64Array; dkappa: Float64Array; u: Float64Array };
  /** The forward path Γf, uniform in its arc length: position, heading (= rear heading + δ), u. */
  forward: { s: Float64Array; x: Float64Array; y: Float64Array; theta: Float64Array; u: Float64Array };
  /** Time (s). */
  t: Float64Array;
  /** Distance along Γf (m), front-wheel speed (m/s), acceleration (m/s²), jerk (m/s³). */
  s: Float64Array; v: Float64Array; a: Float64Array; j: Float64Array;
  /** Steering angle δ (rad) and rate δ̇ (rad/s). */
  delta: Float64Array; deltaRate: Float64Array;
  /** Rear-axle speed v cos δ (m/s). */
  vRear: Float64Array;
  /** Rear-axle pose (heading continuous) and the curvature of Γ there, and the curve parameter. */
  x: Float64Array; y: Float64Array; theta: Float64Array; kappa: Float64Array; u: Float64Array;
  /** The speed plan's constant-jerk pieces. */
  segments: { duration: number; jerk: number }[];
  /** Smallest and largest steering angle along the path. */
  deltaMin: AgvSteeringExtreme; deltaMax: AgvSteeringExtreme;
  /** Times inside (0, tf) where the AGV stops (v = 0). */
  stops: Float64Array;
  /** max |κ| and max |dκ/ds| of Γ over its samples. */
  kappaMax: number; dkappaMax: number;
  /** With `simulate: true`: the open-loop poses (about `samples` of them) and the errors (m, rad). */
  openLoop?: { x: Float64Array; y: Float64Array; theta: Float64Array;
               finalPositionError: number; finalHeadingError: number; maxDeviation: number };
  /** Human-readable warnings (stops, steering near ±π/2). */
  warnings: string[];
}
"#;

/// The extended state of the AGV at one end. (x, y) is the rear-axle midpoint, `theta` the
/// heading (rad), `v` the front-wheel speed (m/s, 0 … vMax), `a` its rate (m/s², |a| ≤ aMax),
/// `delta` the steering angle (rad, |δ| < π/2) and `deltaRate` its rate (rad/s; must be 0 when
/// v = 0). `v`, `a`, `delta`, `deltaRate` default to 0.
#[derive(Deserialize, Tsify)]
#[serde(rename_all = "camelCase", deny_unknown_fields)]
#[tsify(rename = "AgvEnd")]
struct EndOptions {
    x: f64,
    y: f64,
    theta: f64,
    #[serde(default)]
    #[tsify(optional)]
    v: f64,
    #[serde(default)]
    #[tsify(optional)]
    a: f64,
    #[serde(default)]
    #[tsify(optional)]
    delta: f64,
    #[serde(default)]
    #[tsify(optional)]
    delta_rate: f64,
}

impl From<EndOptions> for AgvState {
    fn from(e: EndOptions) -> Self {
        AgvState::new(e.x, e.y, e.theta, e.v, e.a, e.delta, e.delta_rate)
    }
}

fn default_samples() -> usize {
    400
}
fn default_path_samples() -> usize {
    200
}

/// Options of {@link agvInversion}.
#[derive(Deserialize, Tsify)]
#[serde(rename_all = "camelCase", deny_unknown_fields)]
struct AgvOptions {
    #[tsify(type = "AgvEnd")]
    start: EndOptions,
    #[tsify(type = "AgvEnd")]
    end: EndOptions,
    /// Rear axle to front wheel (m), > 0.
    wheelbase: f64,
    /// Bound on the front-wheel speed: 0 ≤ v ≤ vMax.
    v_max: f64,
    /// Bound on its rate: |v̇| ≤ aMax.
    a_max: f64,
    /// Bound on its second rate: |v̈| ≤ jMax.
    j_max: f64,
    /// η of the rear η³-spline: [η1, η2] (η3 … η6 = 0) or [η1 … η6]. Default [d, d], d = the
    /// distance between the two positions (the thesis' choice).
    #[serde(default)]
    #[tsify(optional)]
    eta: Option<Vec<f64>>,
    /// dκ/ds of the rear path (1/m²) at [start, end], used only at an end where v = 0: there it
    /// is free (κ′ = δ̇/(l v cos³δ) is 0/0). Default [0, 0].
    #[serde(default)]
    #[tsify(optional)]
    rest_dkappa: [f64; 2],
    /// Number of time samples, 2 … 1e5 (default 400).
    #[serde(default = "default_samples")]
    #[tsify(optional)]
    samples: usize,
    /// Number of samples of each path (uniform in its arc length), 2 … 1e5 (default 200).
    #[serde(default = "default_path_samples")]
    #[tsify(optional)]
    path_samples: usize,
    /// Also integrate the model open loop with the computed v(t), δ(t) (4000 RK4 steps) and
    /// report the deviation (default false).
    #[serde(default)]
    #[tsify(optional)]
    simulate: bool,
}

const OPEN_LOOP_STEPS: usize = 4000;

fn extreme(e: &SteeringExtreme) -> Obj {
    Obj::new().num("delta", e.delta).num("u", e.u).num("t", e.t)
}

/// Invert a path for an AGV (a tricycle with a steered, driven front wheel; thesis ch. 3):
/// build the G³ rear path (η³-spline) between the two extended states, its forward path Γf,
/// the minimum-time front-wheel speed profile along Γf under the jerk, acceleration and
/// velocity bounds (0 ≤ v ≤ vMax), and the steering δ(t) = atan(l κ), δ̇(t) = l v cos³δ dκ/ds.
///
/// ```js
/// const r = agvInversion({
///   start: { x: 0, y: 0, theta: 0, v: 1, a: -1, delta: 0, deltaRate: 0 },
///   end: { x: 16, y: 8, theta: 0, v: 3, a: 0, delta: 0, deltaRate: 0 },
///   wheelbase: 1.1, vMax: 3, aMax: 1, jMax: 0.5,
///   eta: [Math.hypot(16, 8), Math.hypot(16, 8)],
/// });
/// r.forwardLength;    // 19.1175 m
/// r.tf;               // 10.650285 s
/// r.deltaMax.delta;   // 0.2053 rad, at r.deltaMax.t = 5.65 s
/// r.stops;            // [2]: the AGV stops at t = 2 s before speeding up
/// ```
/// Throws an `Error` with a readable message on bad input (|δ| ≥ π/2, v outside [0, vMax],
/// a steering rate at standstill, …) or when no speed profile exists (`kind: "infeasible"`).
#[wasm_bindgen(js_name = agvInversion, unchecked_return_type = "AgvInversionResult")]
pub fn agv_inversion(#[wasm_bindgen(unchecked_param_type = "AgvOptions")] options: JsValue) -> Result<JsValue, JsValue> {
    let o: AgvOptions = parse(options)?;
    let (start, end): (AgvState, AgvState) = (o.start.into(), o.end.into());
    let eta = o.eta.unwrap_or_else(|| AgvRequest::chord_eta(&start, &end));
    let req = AgvRequest {
        start,
        end,
        wheelbase: o.wheelbase,
        v_max: o.v_max,
        a_max: o.a_max,
        j_max: o.j_max,
        eta,
        rest_dkappa: o.rest_dkappa,
    };
    let inv = agv::invert(&req).map_err(|e| js_error(&e))?;
    let smp = inv.sample(o.samples).map_err(|e| js_error(&e))?;
    let rear = inv.rear_samples(o.path_samples).map_err(|e| js_error(&e))?;
    let fwd = inv.forward_samples(o.path_samples).map_err(|e| js_error(&e))?;
    let (dmin, dmax) = inv.steering_extremes();
    let stops = inv.stops();
    let rp = &rear.path;
    let max_abs = |v: &[f64]| v.iter().fold(0.0_f64, |m, x| m.max(x.abs()));

    let mut warnings = Vec::new();
    if !stops.is_empty() {
        let ts: Vec<String> = stops.iter().map(|t| format!("{t:.3} s")).collect();
        warnings.push(format!(
            "the AGV comes to a stop at t = {} (v = 0): the steering stays defined there, since it depends on the distance travelled, and δ̇ = 0",
            ts.join(", ")
        ));
    }
    let big = dmin.delta.abs().max(dmax.delta.abs());
    if big > 1.2 {
        warnings.push(format!("the steering angle reaches {big:.3} rad, close to ±π/2: the path is very tight for this wheelbase"));
    }

    let segments: Array = inv
        .plan()
        .segments
        .iter()
        .map(|g| Obj::new().num("duration", g.duration).num("jerk", g.jerk).build())
        .collect();

    let mut out = Obj::new()
        .num("tf", inv.tf())
        .num("forwardLength", inv.forward_length())
        .num("rearLength", inv.rear_length())
        .obj(
            "rear",
            Obj::new()
                .f64s("s", &rp.s)
                .f64s("x", &rp.x)
                .f64s("y", &rp.y)
                .f64s("theta", &rp.theta)
                .f64s("kappa", &rp.kappa)
                .f64s("dkappa", &rp.dkappa)
                .f64s("u", &rear.u),
        )
        .obj(
            "forward",
            Obj::new().f64s("s", &fwd.s).f64s("x", &fwd.x).f64s("y", &fwd.y).f64s("theta", &fwd.theta).f64s("u", &fwd.u),
        )
        .f64s("t", &smp.t)
        .f64s("s", &smp.s)
        .f64s("v", &smp.v)
        .f64s("a", &smp.a)
        .f64s("j", &smp.j)
        .f64s("delta", &smp.delta)
        .f64s("deltaRate", &smp.delta_rate)
        .f64s("vRear", &smp.v_rear)
        .f64s("x", &smp.x)
        .f64s("y", &smp.y)
        .f64s("theta", &smp.theta)
        .f64s("kappa", &smp.kappa)
        .f64s("u", &smp.u)
        .set("segments", &segments.into())
        .obj("deltaMin", extreme(&dmin))
        .obj("deltaMax", extreme(&dmax))
        .f64s("stops", &stops)
        .num("kappaMax", max_abs(&rp.kappa))
        .num("dkappaMax", max_abs(&rp.dkappa));
    if o.simulate {
        let ol = inv.open_loop(OPEN_LOOP_STEPS).map_err(|e| js_error(&e))?;
        let stride = (OPEN_LOOP_STEPS / o.samples.max(1)).max(1);
        let pick = |f: fn(&crate::geometry::Pose) -> f64| -> Vec<f64> {
            let mut v: Vec<f64> = ol.poses.iter().step_by(stride).map(f).collect();
            // always end on the last simulated pose (no panic path: an empty run gives [])
            if let Some(last) = ol.poses.last().filter(|_| (ol.poses.len() - 1) % stride != 0) {
                v.push(f(last));
            }
            v
        };
        out = out.obj(
            "openLoop",
            Obj::new()
                .f64s("x", &pick(|p| p.x))
                .f64s("y", &pick(|p| p.y))
                .f64s("theta", &pick(|p| p.theta))
                .num("finalPositionError", ol.final_position_error)
                .num("finalHeadingError", ol.final_heading_error)
                .num("maxDeviation", ol.max_deviation),
        );
    }
    Ok(out.strs("warnings", &warnings).build())
}
