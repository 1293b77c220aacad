//! `simulateTracking`: trajectory tracking by replanning (core: [`crate::tracking`]).

use super::to_js::{to_js, Samples};
use super::parse;
use crate::error::Error;
use crate::tracking::{
    self, bounds::ConvexBounds, Kick, Method, Model, Noise, Observer, ReferenceSpec, Request,
};
use serde::{Deserialize, Serialize};
use tsify::Tsify;
use wasm_bindgen::prelude::*;

/// The reference of {@link simulateTracking}: a closed uniform quintic B-spline through ≥ 6
/// control points (parameter u = j + t uses P_j … P_{j+5}, indices mod M; the run starts at
/// u = 0), re-parametrised to constant `speed` (m/s, > 0); or a circle of `radius` around
/// `center` (default [0, 0]), run counter-clockwise from its point at angle 0.
#[derive(Deserialize, Tsify)]
#[serde(tag = "kind", rename_all = "lowercase", deny_unknown_fields)]
enum TrackingReference {
    Bspline {
        points: Vec<[f64; 2]>,
        speed: f64,
    },
    Circle {
        radius: f64, speed: f64,
        #[tsify(optional)]
        center: Option<[f64; 2]>,
    },
}

/// "unicycle" or "trailer" (a unicycle truck with one trailer hitched at its axle).
#[derive(Deserialize, Tsify, Clone, Copy)]
#[serde(rename_all = "lowercase")]
enum TrackingModel {
    Unicycle,
    Trailer,
}

/// "convex": Method A (unicycle); "iterative": Method B; "samson": Samson's controller
/// (unicycle); "feedforward": the reference's nominal inputs only.
#[derive(Deserialize, Tsify, Clone, Copy)]
#[serde(rename_all = "lowercase")]
enum TrackingMethod {
    Convex,
    Iterative,
    Samson,
    Feedforward,
}

/// Samson's state: "sampled" (the thesis's open-loop observer reset at kT, default) or "continuous".
#[derive(Deserialize, Tsify, Clone, Copy)]
#[serde(rename_all = "lowercase")]
enum TrackingObserver {
    Sampled,
    Continuous,
}

/// A seeded noise: "uniform" i.i.d. on [−a, a] refreshed every `hold`; "const" the bias +a;
/// "sine" a·sin(t_i + φ) (1 rad/s, phases from the seed, sampled every `hold`); "adversarial"
/// (spec §1.5) position noise of norm hypot(a0, a1) along the left normal and +a2 (+a3) on the
/// headings, sign flipping every `hold`.
#[derive(Deserialize, Tsify, Clone, Copy)]
#[serde(rename_all = "lowercase")]
enum TrackingNoiseKind {
    Uniform,
    Const,
    Sine,
    Adversarial,
}

/// Process noise added to the state derivative, piecewise constant. Explicit: `values[i]` on
/// [i·hold, (i+1)·hold), 3 components (ηx, ηy, ηθ) for the unicycle, 4 (ηx, ηz, ηθ0, ηθ1) for
/// the trailer; zero after the last row. Seeded: see {@link TrackingNoiseKind}; `hold` default
/// 0.1 s, `seed` default 1. The same noise given to several runs is the same disturbance.
/// (The TypeScript of [`NoiseOptions`], which reads both shapes so that its messages can say
/// which field is wrong.)
#[derive(Tsify)]
#[serde(untagged)]
#[allow(dead_code)] // declares the TypeScript only
enum TrackingNoise {
    Explicit {
        hold: f64,
        values: Vec<Vec<f64>>,
    },
    Seeded {
        kind: TrackingNoiseKind,
        amplitude: Vec<f64>,
        #[tsify(optional)]
        hold: Option<f64>,
        #[tsify(optional)]
        seed: Option<f64>,
    },
}

#[derive(Deserialize)]
#[serde(rename_all = "camelCase", deny_unknown_fields)]
struct NoiseOptions {
    kind: Option<TrackingNoiseKind>,
    hold: Option<f64>,
    values: Option<Vec<Vec<f64>>>,
    amplitude: Option<Vec<f64>>,
    seed: Option<f64>,
}

/// Start offset from the reference's start pose (m, m, rad).
#[derive(Deserialize, Tsify)]
#[serde(deny_unknown_fields)]
struct TrackingOffset {
    x: f64, y: f64, theta: f64,
}

/// An instant displacement of the vehicle at time t (rounded to the step).
#[derive(Deserialize, Tsify)]
#[serde(deny_unknown_fields)]
struct TrackingKick {
    t: f64, dx: f64, dy: f64, dtheta: f64,
}

/// Options of {@link simulateTracking}.
#[derive(Deserialize, Tsify)]
#[serde(rename_all = "camelCase", deny_unknown_fields)]
struct TrackingOptions {
    model: TrackingModel,
    reference: TrackingReference,
    method: TrackingMethod,
    /// Measurement / replanning period T (s), > 0, a multiple of dt.
    period: f64,
    /// Simulated time (s), > 0; duration / dt ≤ 100000 steps.
    duration: f64,
    /// RK4 step (s), default 0.005.
    #[tsify(optional)]
    dt: Option<f64>,
    /// Method B's smoothness l ∈ {0, 1, 2} (inputs C^{l−1}); default 1 (unicycle), 0 (trailer, the only value there).
    #[tsify(optional)]
    smoothness: Option<usize>,
    /// Samson's gains [k1, k2, k3] > 0, default [2, 2, 2].
    #[tsify(optional)]
    gains: Option<[f64; 3]>,
    /// Default "sampled".
    #[tsify(optional)]
    observer: Option<TrackingObserver>,
    /// Trailer hitch length d (m), default 1.
    #[tsify(optional)]
    hitch: Option<f64>,
    /// Trailer: 1 pulling (default), −1 pushing.
    #[tsify(optional, type = "1 | -1")]
    direction: Option<f64>,
    #[tsify(optional, type = "TrackingNoise")]
    noise: Option<NoiseOptions>,
    /// Default 0.
    #[tsify(optional)]
    initial_offset: Option<TrackingOffset>,
    #[tsify(optional)]
    kicks: Option<Vec<TrackingKick>>,
    /// Input delay (s), 0 … 10, rounded to a multiple of dt; default 0.
    #[tsify(optional)]
    delay: Option<f64>,
    /// Number of output samples, 2 … 20001 (default: every step, decimated to about 4001).
    #[tsify(optional)]
    samples: Option<usize>,
}

fn components(model: TrackingModel) -> (usize, &'static str) {
    match model {
        TrackingModel::Unicycle => (3, "(ηx, ηy, ηθ) for the unicycle"),
        TrackingModel::Trailer => (4, "(ηx, ηz, ηθ0, ηθ1) for the trailer"),
    }
}

fn to_row(v: &[f64], name: &str, model: TrackingModel) -> Result<[f64; 4], Error> {
    let (n, what) = components(model);
    if v.len() != n {
        return Err(Error::invalid(format!("{name} must have {n} components {what} (got {})", v.len())));
    }
    let mut row = [0.0; 4];
    row[..n].copy_from_slice(v);
    Ok(row)
}

fn noise(o: NoiseOptions, model: TrackingModel) -> Result<Noise, Error> {
    let Some(kind) = o.kind else {
        if o.amplitude.is_some() || o.seed.is_some() {
            return Err(Error::invalid("noise: `amplitude` and `seed` need a `kind` (\"uniform\", \"const\", \"sine\" or \"adversarial\")"));
        }
        let values = o.values.ok_or_else(|| Error::invalid("noise needs either `values` (with `hold`) or a `kind`"))?;
        let hold = o.hold.ok_or_else(|| Error::invalid("noise.hold is required with noise.values"))?;
        if values.len() > tracking::MAX_ROWS {
            return Err(Error::invalid(format!("noise.values has {} rows; at most {} are accepted", values.len(), tracking::MAX_ROWS)));
        }
        let rows = values
            .iter()
            .enumerate()
            .map(|(i, v)| to_row(v, &format!("noise.values[{i}]"), model))
            .collect::<Result<Vec<_>, _>>()?;
        return Ok(Noise::Explicit { hold, values: rows });
    };
    if o.values.is_some() {
        return Err(Error::invalid("noise: `values` cannot be combined with a `kind`"));
    }
    let amp = o.amplitude.ok_or_else(|| Error::invalid("noise.amplitude is required with noise.kind"))?;
    let amplitude = to_row(&amp, "noise.amplitude", model)?;
    let seed = match o.seed {
        None => 1,
        Some(s) if s.is_finite() && s >= 0.0 && s.fract() == 0.0 && s <= 9_007_199_254_740_991.0 => s as u64,
        Some(s) => return Err(Error::invalid(format!("noise.seed must be a non-negative integer (got {s})"))),
    };
    let hold = o.hold.unwrap_or(0.1);
    Ok(match kind {
        TrackingNoiseKind::Uniform => Noise::Uniform { amplitude, hold, seed },
        TrackingNoiseKind::Const => Noise::Const { amplitude },
        TrackingNoiseKind::Sine => Noise::Sine { amplitude, hold, seed },
        TrackingNoiseKind::Adversarial => Noise::Adversarial { amplitude, hold },
    })
}

fn request(o: TrackingOptions) -> Result<Request, Error> {
    let model = match o.model {
        TrackingModel::Unicycle => {
            if o.hitch.is_some() || o.direction.is_some() {
                return Err(Error::invalid("`hitch` and `direction` apply to model \"trailer\" only"));
            }
            Model::Unicycle
        }
        TrackingModel::Trailer => Model::Trailer { hitch: o.hitch.unwrap_or(1.0), direction: o.direction.unwrap_or(1.0) },
    };
    let method = match o.method {
        TrackingMethod::Convex => Method::Convex,
        TrackingMethod::Iterative => Method::Iterative,
        TrackingMethod::Samson => Method::Samson,
        TrackingMethod::Feedforward => Method::Feedforward,
    };
    let defaults = Request::default();
    Ok(Request {
        model,
        reference: match o.reference {
            TrackingReference::Bspline { points, speed } => ReferenceSpec::Spline { points, speed },
            TrackingReference::Circle { radius, speed, center } => ReferenceSpec::Circle { radius, speed, center: center.unwrap_or([0.0, 0.0]) },
        },
        method,
        period: o.period,
        duration: o.duration,
        dt: o.dt.unwrap_or(defaults.dt),
        smoothness: o.smoothness,
        gains: o.gains.unwrap_or(defaults.gains),
        observer: match o.observer {
            None | Some(TrackingObserver::Sampled) => Observer::Sampled,
            Some(TrackingObserver::Continuous) => Observer::Continuous,
        },
        noise: match o.noise {
            Some(n) => noise(n, o.model)?,
            None => Noise::None,
        },
        initial_offset: o.initial_offset.map_or([0.0; 3], |p| [p.x, p.y, p.theta]),
        kicks: o
            .kicks
            .unwrap_or_default()
            .into_iter()
            .map(|k| Kick { t: k.t, dx: k.dx, dy: k.dy, dtheta: k.dtheta })
            .collect(),
        delay: o.delay.unwrap_or(0.0),
        samples: o.samples,
        ..defaults
    })
}

/// Method A's corrected bounds (spec §2.7(c)); `null` where they do not apply.
#[derive(Serialize, Tsify)]
#[serde(rename_all = "camelCase")]
struct TrackingConvexBounds {
    /// χ = (83/32) T N_θ, the printed Corollary 1's condition (reference only: its bounds are wrong).
    chi: f64,
    /// K N_θ T (K = 3.22524): the bounds hold when < 1 (`valid`).
    #[serde(rename = "kNT")]
    k_nt: f64,
    valid: bool,
    /// sup ‖γ_i − γ0‖ bound (null when not valid).
    v1: Option<f64>,
    /// sup ‖γ̇_i − γ̇0‖ bound (null when not valid).
    v2: Option<f64>,
    /// sup ‖γ̈_i − γ̈0‖ bound (null when not valid).
    v3: Option<f64>,
    /// Position error at a replanning instant.
    ep: Option<f64>,
    /// Tracking-error bound V1 + Ep.
    tracking: Option<f64>,
    /// Heading-error bound.
    heading: Option<f64>,
    /// Input bounds: v ∈ [speedMin, speedMax], |ω| ≤ omega.
    speed_min: Option<f64>, speed_max: Option<f64>, omega: Option<f64>,
    /// V2 ≥ V_m: the planned speed may reach 0.
    speed_may_vanish: bool,
}

impl From<&ConvexBounds> for TrackingConvexBounds {
    fn from(b: &ConvexBounds) -> Self {
        TrackingConvexBounds {
            chi: b.chi,
            k_nt: b.k_nt,
            valid: b.valid,
            v1: Some(b.v1),
            v2: Some(b.v2),
            v3: Some(b.v3),
            ep: Some(b.ep),
            tracking: Some(b.tracking),
            heading: b.heading,
            speed_min: Some(b.speed_range[0]),
            speed_max: Some(b.speed_range[1]),
            omega: b.omega,
            speed_may_vanish: b.speed_may_vanish,
        }
    }
}

/// Method B's bounds (unicycle, l = 1; spec §3.5).
#[derive(Serialize, Tsify)]
#[serde(rename_all = "camelCase")]
struct TrackingIterativeBounds {
    /// A-priori speed bound v̄ (null when 0.9375 N_θ T ≥ 1).
    speed: Option<f64>,
    /// Tracking bound with the a-priori v̄.
    tracking_a_priori: Option<f64>,
    /// Tracking bound with the run's observed max v (method "iterative").
    tracking_a_posteriori: Option<f64>,
    /// Theorem 4's generic (loose) bound.
    generic: Option<f64>,
}

/// The bound panel: noise bounds N, N_θ, reference V_m, V_M, A_M; method bounds (unicycle only).
#[derive(Serialize, Tsify)]
#[serde(rename_all = "camelCase")]
struct TrackingBounds {
    n: f64, n_theta: f64, period: f64, v_min: f64, v_max: f64, a_max: f64,
    #[tsify(type = "TrackingConvexBounds | null")]
    convex: Option<TrackingConvexBounds>,
    #[tsify(type = "TrackingIterativeBounds | null")]
    iterative: Option<TrackingIterativeBounds>,
}

/// Guards of spec §9, in steps: planned speed below 1 % of the reference speed (ω clamped),
/// Samson |θ̃| > 1.4 clamped, trailer |θ0 − θ1| > 1.4 (jack-knife), replans not starting at the
/// measured state; a non-finite or diverging state stops the run at `stoppedAt`.
#[derive(Serialize, Tsify)]
#[serde(rename_all = "camelCase")]
struct TrackingGuards {
    low_speed: usize, heading_clamp: usize, jackknife: usize, plan_mismatch: usize,
    non_finite: bool,
    stopped_at: Option<f64>,
}

/// x, y and a heading, sampled.
#[derive(Serialize, Tsify)]
struct TrackingPoses {
    x: Samples, y: Samples, theta: Samples,
}

/// The replanned curves: `points` per replan, concatenated in `x`, `y` (16 per replan, fewer
/// beyond 4096 replans so that there are at most 65536 in all, and none beyond 32768 replans).
#[derive(Serialize, Tsify)]
struct TrackingPlans {
    points: usize,
    x: Samples, y: Samples,
}

/// Largest |u(kT⁺) − u(kT⁻)|.
#[derive(Serialize, Tsify)]
struct TrackingInputJump {
    v: f64, omega: f64,
}

/// Applied input ranges.
#[derive(Serialize, Tsify)]
#[serde(rename_all = "camelCase")]
struct TrackingInputRange {
    v_min: f64, v_max: f64, omega_min: f64, omega_max: f64,
}

/// sup of ‖γ_i − γ0‖, ‖γ̇_i − γ̇0‖, ‖γ̈_i − γ̈0‖ (convex) or of y_p − y_d (iterative); 0 otherwise.
#[derive(Serialize, Tsify)]
struct TrackingPlanDeviation {
    position: f64, velocity: f64, acceleration: f64,
}

/// The result of {@link simulateTracking}. Sample arrays share the time base `t`.
#[derive(Serialize, Tsify)]
#[serde(rename_all = "camelCase")]
struct TrackingResult {
    t: Samples,
    /// Output position (robot, or trailer-axle midpoint).
    x: Samples, y: Samples,
    /// Output heading (θ, or trailer θ1; unwrapped).
    theta: Samples,
    /// Applied speed.
    v: Samples,
    /// Applied turn rate.
    omega: Samples,
    /// The reference y_d(t) and its heading arg(σ ẏ_d).
    reference: TrackingPoses,
    /// ‖(x, y) − y_d‖ (m).
    error: Samples,
    /// wrap(θ − arg(σ ẏ_d)) (rad).
    heading_error: Samples,
    /// Trailer only: truck heading θ0.
    #[serde(skip_serializing_if = "Option::is_none")]
    #[tsify(optional)]
    theta0: Option<Samples>,
    /// Trailer only: trailer heading θ1.
    #[serde(skip_serializing_if = "Option::is_none")]
    #[tsify(optional)]
    theta1: Option<Samples>,
    /// Trailer only: hitch (truck axle) position.
    #[serde(skip_serializing_if = "Option::is_none")]
    #[tsify(optional)]
    hitch_x: Option<Samples>,
    #[serde(skip_serializing_if = "Option::is_none")]
    #[tsify(optional)]
    hitch_y: Option<Samples>,
    /// Measurement instants kT.
    replan_times: Samples,
    /// The measured poses there (ghosts): x, y and heading (θ or θ1).
    ghosts: TrackingPoses,
    /// The replanned curve of each measurement over its active horizon (2T for convex, T for
    /// iterative), empty for samson / feedforward.
    plans: TrackingPlans,
    /// Over every step: max ‖e‖.
    max_error: f64,
    /// Over every step: rms ‖e‖.
    rms_error: f64,
    /// Over every step: max |e_θ|.
    max_heading_error: f64,
    /// Largest |u(kT⁺) − u(kT⁻)| at the measurement instants.
    max_input_jump: TrackingInputJump,
    input_range: TrackingInputRange,
    plan_deviation: TrackingPlanDeviation,
    bounds: TrackingBounds,
    guards: TrackingGuards,
    /// The smoothness l used.
    smoothness: usize,
    /// Integration steps done.
    steps: usize,
}

/// Simulate trajectory tracking by replanning (thesis ch. 4): a unicycle or a truck–trailer
/// follows a closed constant-speed reference under piecewise-constant process noise, its
/// state measured every `period` seconds, controlled by Method A (recursive convex
/// replanning), Method B (iterative output replanning with Hermite corrections), Samson's
/// controller (sampled or continuous observer) or the feedforward alone. RK4 at dt = 5 ms.
///
/// ```js
/// const r = simulateTracking({
///   model: "unicycle", method: "convex", period: 1, duration: 40,
///   reference: { kind: "bspline", speed: 1, points: [[-4,-2],[-3,-5],[0,-5.5],[3,-5],[4.2,-2],
///     [2,0.5],[2.5,3.5],[4,6.5],[1,8],[-1.5,6],[-4,7],[-4.5,3.5],[-2,1]] },
///   noise: { kind: "const", amplitude: [0.5, 0.5, 0.5] },
/// });
/// r.maxError;            // ≈ 1.69 m (spec §7, constant bias)
/// r.maxInputJump.omega;  // < 1e-9: Method A's inputs are continuous
/// ```
/// Throws an `Error` with a readable message on bad input (too few control points, period,
/// speed or duration ≤ 0, NaN, a noise row of the wrong length, too many steps, …).
#[wasm_bindgen(js_name = simulateTracking, unchecked_return_type = "TrackingResult")]
pub fn simulate_tracking(#[wasm_bindgen(unchecked_param_type = "TrackingOptions")] options: JsValue) -> Result<JsValue, JsValue> {
    let o: TrackingOptions = parse(options)?;
    let is_trailer = matches!(o.model, TrackingModel::Trailer);
    let run = tracking::simulate(&request(o)?)?;
    let s = &run.samples;
    let times: Vec<f64> = run.replans.iter().map(|r| r.t).collect();
    let hidx = if is_trailer { 3 } else { 2 };
    let gx: Vec<f64> = run.replans.iter().map(|r| r.measured[0]).collect();
    let gy: Vec<f64> = run.replans.iter().map(|r| r.measured[1]).collect();
    let gt: Vec<f64> = run.replans.iter().map(|r| r.measured[hidx]).collect();
    let points = run.replans.first().map_or(0, |r| r.curve.len());
    let px: Vec<f64> = run.replans.iter().flat_map(|r| r.curve.iter().map(|p| p[0])).collect();
    let py: Vec<f64> = run.replans.iter().flat_map(|r| r.curve.iter().map(|p| p[1])).collect();
    let st = &run.stats;
    let b = &run.bounds;
    let g = &run.guards;
    let tr = s.trailer.as_ref();
    to_js(&TrackingResult {
        t: s.t.as_slice().into(),
        x: s.x.as_slice().into(),
        y: s.y.as_slice().into(),
        theta: s.theta.as_slice().into(),
        v: s.v.as_slice().into(),
        omega: s.omega.as_slice().into(),
        reference: TrackingPoses { x: s.ref_x.as_slice().into(), y: s.ref_y.as_slice().into(), theta: s.ref_theta.as_slice().into() },
        error: s.error.as_slice().into(),
        heading_error: s.heading_error.as_slice().into(),
        theta0: tr.map(|t| t.theta0.as_slice().into()),
        theta1: tr.map(|t| t.theta1.as_slice().into()),
        hitch_x: tr.map(|t| t.hitch_x.as_slice().into()),
        hitch_y: tr.map(|t| t.hitch_y.as_slice().into()),
        replan_times: times.into(),
        ghosts: TrackingPoses { x: gx.into(), y: gy.into(), theta: gt.into() },
        plans: TrackingPlans { points, x: px.into(), y: py.into() },
        max_error: st.max_error,
        rms_error: st.rms_error,
        max_heading_error: st.max_heading_error,
        max_input_jump: TrackingInputJump { v: st.max_input_jump[0], omega: st.max_input_jump[1] },
        input_range: TrackingInputRange {
            v_min: st.speed_range[0],
            v_max: st.speed_range[1],
            omega_min: st.omega_range[0],
            omega_max: st.omega_range[1],
        },
        plan_deviation: TrackingPlanDeviation {
            position: st.plan_deviation[0],
            velocity: st.plan_deviation[1],
            acceleration: st.plan_deviation[2],
        },
        bounds: TrackingBounds {
            n: b.inputs.n,
            n_theta: b.inputs.n_theta,
            period: b.inputs.period,
            v_min: b.inputs.v_min,
            v_max: b.inputs.v_max,
            a_max: b.inputs.a_max,
            convex: b.convex.as_ref().map(TrackingConvexBounds::from),
            iterative: b.iterative.as_ref().map(|i| TrackingIterativeBounds {
                speed: i.speed_a_priori,
                tracking_a_priori: i.tracking_a_priori,
                tracking_a_posteriori: i.tracking_a_posteriori,
                generic: i.generic,
            }),
        },
        guards: TrackingGuards {
            low_speed: g.low_speed,
            heading_clamp: g.heading_clamp,
            jackknife: g.jackknife,
            plan_mismatch: g.plan_mismatch,
            non_finite: g.non_finite,
            stopped_at: g.stopped_at,
        },
        smoothness: run.smoothness,
        steps: st.steps,
    })
}
