//! `agvInversion`: time-optimal dynamic path inversion of an AGV (core: [`crate::agv`]).

use super::parse;
use super::to_js::{segments, to_js, Samples, VelocitySegment};
use crate::agv::{self, Request, AgvState, SteeringExtreme};
use serde::{Deserialize, Serialize};
use tsify::Tsify;
use wasm_bindgen::prelude::*;

/// The extended state of the AGV at one end. (x, y) is the rear-axle midpoint, `theta` the
/// heading (rad), `v` the front-wheel speed (m/s, 0 … vMax), `a` its rate (m/s², |a| ≤ aMax),
/// `delta` the steering angle (rad, |δ| < π/2) and `deltaRate` its rate (rad/s; must be 0 when
/// v = 0). `v`, `a`, `delta`, `deltaRate` default to 0.
#[derive(Deserialize, Tsify)]
#[serde(rename_all = "camelCase", deny_unknown_fields)]
#[tsify(rename = "AgvEnd")]
struct EndOptions {
    x: f64, y: f64, theta: f64,
    #[serde(default)]
    v: f64,
    #[serde(default)]
    a: f64,
    #[serde(default)]
    delta: f64,
    #[serde(default)]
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
    #[tsify(optional)]
    eta: Option<Vec<f64>>,
    /// dκ/ds of the rear path (1/m²) at [start, end], used only at an end where v = 0: there it
    /// is free (κ′ = δ̇/(l v cos³δ) is 0/0). Default [0, 0].
    #[serde(default)]
    rest_dkappa: [f64; 2],
    /// Number of time samples, 2 … 1e5 (default 400).
    #[serde(default = "default_samples")]
    samples: usize,
    /// Number of samples of each path (uniform in its arc length), 2 … 1e5 (default 200).
    #[serde(default = "default_path_samples")]
    path_samples: usize,
    /// Also integrate the model open loop with the computed v(t), δ(t) (4000 RK4 steps) and
    /// report the deviation (default false).
    #[serde(default)]
    simulate: bool,
}

const OPEN_LOOP_STEPS: usize = 4000;

/// An extreme steering angle: value (rad), curve parameter u and time (s).
#[derive(Serialize, Tsify)]
struct AgvSteeringExtreme {
    delta: f64, u: f64, t: f64,
}

impl From<SteeringExtreme> for AgvSteeringExtreme {
    fn from(e: SteeringExtreme) -> Self {
        AgvSteeringExtreme { delta: e.delta, u: e.u, t: e.t }
    }
}

/// The rear-axle path Γ, uniform in its arc length `s`: position, heading, κ (1/m), dκ/ds (1/m²), u.
#[derive(Serialize, Tsify)]
struct AgvRearPath {
    s: Samples, x: Samples, y: Samples, theta: Samples, kappa: Samples, dkappa: Samples, u: Samples,
}

/// The forward path Γf, uniform in its arc length: position, heading (= rear heading + δ), u.
#[derive(Serialize, Tsify)]
struct AgvForwardPath {
    s: Samples, x: Samples, y: Samples, theta: Samples, u: Samples,
}

/// The open-loop poses (about `samples` of them) and the errors (m, rad).
#[derive(Serialize, Tsify)]
#[serde(rename_all = "camelCase")]
struct AgvOpenLoop {
    x: Samples, y: Samples, theta: Samples,
    final_position_error: f64, final_heading_error: f64, max_deviation: f64,
}

/// The result of {@link agvInversion}. Time arrays have `samples` entries from t = 0 to tf.
#[derive(Serialize, Tsify)]
#[serde(rename_all = "camelCase")]
struct AgvInversionResult {
    /// Minimum time (s).
    tf: f64,
    /// Length sf of the forward (front-wheel) path Γf (m): the distance of the speed plan.
    forward_length: f64,
    /// Length of the rear path Γ (m).
    rear_length: f64,
    rear: AgvRearPath,
    forward: AgvForwardPath,
    /// Time (s).
    t: Samples,
    /// Distance along Γf (m).
    s: Samples,
    /// Front-wheel speed (m/s), acceleration (m/s²), jerk (m/s³).
    v: Samples, a: Samples, j: Samples,
    /// Steering angle δ (rad) and rate δ̇ (rad/s).
    delta: Samples, delta_rate: Samples,
    /// Rear-axle speed v cos δ (m/s).
    v_rear: Samples,
    /// Rear-axle pose (heading continuous) and the curvature of Γ there, and the curve parameter.
    x: Samples, y: Samples, theta: Samples, kappa: Samples, u: Samples,
    /// The speed plan's constant-jerk pieces.
    segments: Vec<VelocitySegment>,
    /// Smallest and largest steering angle along the path.
    delta_min: AgvSteeringExtreme, delta_max: AgvSteeringExtreme,
    /// Times inside (0, tf) where the AGV stops (v = 0).
    stops: Samples,
    /// max |κ| and max |dκ/ds| of Γ over its samples.
    kappa_max: f64, dkappa_max: f64,
    /// With `simulate: true`.
    #[serde(skip_serializing_if = "Option::is_none")]
    #[tsify(optional)]
    open_loop: Option<AgvOpenLoop>,
    /// Human-readable warnings (stops, steering near ±π/2).
    warnings: Vec<String>,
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
    let eta = o.eta.unwrap_or_else(|| Request::chord_eta(&start, &end));
    let req = Request {
        start,
        end,
        wheelbase: o.wheelbase,
        v_max: o.v_max,
        a_max: o.a_max,
        j_max: o.j_max,
        eta,
        rest_dkappa: o.rest_dkappa,
    };
    let inv = agv::plan(&req)?;
    let smp = inv.sample(o.samples)?;
    let rear = inv.rear_samples(o.path_samples)?;
    let fwd = inv.forward_samples(o.path_samples)?;
    let (dmin, dmax) = inv.steering_extremes();
    let stops = inv.stops();
    let rp = rear.path;
    let max_abs = |v: &[f64]| v.iter().fold(0.0_f64, |m, x| m.max(x.abs()));

    let warnings = agv::remarks(&stops, (dmin, dmax));
    let open_loop = if o.simulate {
        let ol = inv.open_loop(OPEN_LOOP_STEPS)?;
        let stride = (OPEN_LOOP_STEPS / o.samples.max(1)).max(1);
        let pick = |f: fn(&crate::geometry::Pose) -> f64| -> Samples {
            let mut v: Vec<f64> = ol.poses.iter().step_by(stride).map(f).collect();
            // always end on the last simulated pose (no panic path: an empty run gives [])
            if let Some(last) = ol.poses.last().filter(|_| (ol.poses.len() - 1) % stride != 0) {
                v.push(f(last));
            }
            v.into()
        };
        Some(AgvOpenLoop {
            x: pick(|p| p.x),
            y: pick(|p| p.y),
            theta: pick(|p| p.theta),
            final_position_error: ol.final_position_error,
            final_heading_error: ol.final_heading_error,
            max_deviation: ol.max_deviation,
        })
    } else {
        None
    };
    to_js(&AgvInversionResult {
        tf: inv.tf(),
        forward_length: inv.forward_length(),
        rear_length: inv.rear_length(),
        kappa_max: max_abs(&rp.kappa),
        dkappa_max: max_abs(&rp.dkappa),
        rear: AgvRearPath {
            s: rp.s.into(), x: rp.x.into(), y: rp.y.into(), theta: rp.theta.into(), kappa: rp.kappa.into(),
            dkappa: rp.dkappa.into(), u: rear.u.into(),
        },
        forward: AgvForwardPath { s: fwd.s.into(), x: fwd.x.into(), y: fwd.y.into(), theta: fwd.theta.into(), u: fwd.u.into() },
        t: smp.trajectory.t.into(), s: smp.s.into(), v: smp.v.into(), a: smp.a.into(), j: smp.j.into(),
        delta: smp.delta.into(), delta_rate: smp.delta_rate.into(), v_rear: smp.trajectory.v.into(),
        x: smp.trajectory.x.into(), y: smp.trajectory.y.into(), theta: smp.trajectory.theta.into(),
        kappa: smp.kappa.into(), u: smp.u.into(),
        segments: segments(&inv.plan().segments),
        delta_min: dmin.into(), delta_max: dmax.into(), stops: stops.into(),
        open_loop,
        warnings,
    })
}
