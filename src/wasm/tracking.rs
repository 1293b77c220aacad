//! `simulateTracking`: trajectory tracking by replanning (core: [`crate::tracking`]).

use super::{js_error, parse, Obj};
use crate::error::Error;
use crate::tracking::{
    self, bounds::ConvexBounds, bounds::IterativeBounds, Kick, Method, Model, Noise, Observer, ReferenceSpec, Request,
};
use serde::Deserialize;
use wasm_bindgen::prelude::*;

#[wasm_bindgen(typescript_custom_section)]
const TS: &'static str = r#"
/** The reference of {@link simulateTracking}: a closed uniform quintic B-spline through ≥ 6
 *  control points (parameter u = j + t uses P_j … P_{j+5}, indices mod M; the run starts at
 *  u = 0), re-parametrised to constant `speed` (m/s, > 0); or a circle of `radius` around
 *  `center` (default [0, 0]), run counter-clockwise from its point at angle 0. */
export type TrackingReference =
  | { kind: "bspline"; points: [number, number][]; speed: number }
  | { kind: "circle"; radius: number; speed: number; center?: [number, number] };
/** Process noise added to the state derivative, piecewise constant. Explicit: `values[i]` on
 *  [i·hold, (i+1)·hold), 3 components (ηx, ηy, ηθ) for the unicycle, 4 (ηx, ηz, ηθ0, ηθ1) for
 *  the trailer; zero after the last row. Seeded: "uniform" i.i.d. on [−a, a] refreshed every
 *  `hold`; "const" the bias +a; "sine" a·sin(t_i + φ) (1 rad/s, phases from the seed, sampled
 *  every `hold`); "adversarial" (spec §1.5) position noise of norm hypot(a0, a1) along the left
 *  normal and +a2 (+a3) on the headings, sign flipping every `hold`. The same noise given to
 *  several runs is the same disturbance. */
export type TrackingNoise =
  | { hold: number; values: number[][] }
  | { kind: "uniform" | "const" | "sine" | "adversarial"; amplitude: number[]; hold?: number; seed?: number };
/** Options of {@link simulateTracking}. */
export interface TrackingOptions {
  /** "unicycle" or "trailer" (a unicycle truck with one trailer hitched at its axle). */
  model: "unicycle" | "trailer";
  reference: TrackingReference;
  /** "convex": Method A (unicycle); "iterative": Method B; "samson": Samson's controller
   *  (unicycle); "feedforward": the reference's nominal inputs only. */
  method: "convex" | "iterative" | "samson" | "feedforward";
  /** Measurement / replanning period T (s), > 0, a multiple of dt. */
  period: number;
  /** Simulated time (s), > 0; duration / dt ≤ 200000 steps. */
  duration: number;
  /** RK4 step (s), default 0.005. */
  dt?: number;
  /** Method B's smoothness l ∈ {0, 1, 2} (inputs C^{l−1}); default 1 (unicycle), 0 (trailer, the only value there). */
  smoothness?: number;
  /** Samson's gains [k1, k2, k3] > 0, default [2, 2, 2]. */
  gains?: [number, number, number];
  /** Samson's state: "sampled" (the thesis's open-loop observer reset at kT, default) or "continuous". */
  observer?: "sampled" | "continuous";
  /** Trailer hitch length d (m), default 1. */
  hitch?: number;
  /** Trailer: 1 pulling (default), −1 pushing. */
  direction?: 1 | -1;
  noise?: TrackingNoise;
  /** Start offset from the reference's start pose (m, m, rad); default 0. */
  initialOffset?: { x: number; y: number; theta: number };
  /** Instant displacements of the vehicle at time t (rounded to the step). */
  kicks?: { t: number; dx: number; dy: number; dtheta: number }[];
  /** Input delay (s), 0 … 10, rounded to a multiple of dt; default 0. */
  delay?: number;
  /** Number of output samples, 2 … 20001 (default: every step, decimated to about 4001). */
  samples?: number;
}
/** Method A's corrected bounds (spec §2.7(c)); `null` where they do not apply. */
export interface TrackingConvexBounds {
  /** χ = (83/32) T N_θ, the printed Corollary 1's condition (reference only: its bounds are wrong). */
  chi: number;
  /** K N_θ T (K = 3.22524): the bounds hold when < 1 (`valid`). */
  kNT: number; valid: boolean;
  /** sup ‖γ_i − γ0‖, ‖γ̇_i − γ̇0‖, ‖γ̈_i − γ̈0‖ bounds (null when not valid). */
  v1: number | null; v2: number | null; v3: number | null;
  /** Position error at a replanning instant; tracking-error bound V1 + Ep; heading-error bound. */
  ep: number | null; tracking: number | null; heading: number | null;
  /** Input bounds: v ∈ [speedMin, speedMax], |ω| ≤ omega. */
  speedMin: number | null; speedMax: number | null; omega: number | null;
  /** V2 ≥ V_m: the planned speed may reach 0. */
  speedMayVanish: boolean;
}
/** Method B's bounds (unicycle, l = 1; spec §3.5). */
export interface TrackingIterativeBounds {
  /** A-priori speed bound v̄ (null when 0.9375 N_θ T ≥ 1). */
  speed: number | null;
  /** Tracking bound with the a-priori v̄, and with the run's observed max v (method "iterative"). */
  trackingAPriori: number | null; trackingAPosteriori: number | null;
  /** Theorem 4's generic (loose) bound. */
  generic: number | null;
}
/** The result of {@link simulateTracking}. Sample arrays share the time base `t`. */
export interface TrackingResult {
  t: Float64Array;
  /** Output position (robot, or trailer-axle midpoint) and heading (θ, or trailer θ1; unwrapped). */
  x: Float64Array; y: Float64Array; theta: Float64Array;
  /** Applied inputs. */
  v: Float64Array; omega: Float64Array;
  /** The reference y_d(t) and its heading arg(σ ẏ_d). */
  reference: { x: Float64Array; y: Float64Array; theta: Float64Array };
  /** ‖(x, y) − y_d‖ (m) and wrap(θ − arg(σ ẏ_d)) (rad). */
  error: Float64Array; headingError: Float64Array;
  /** Trailer only: truck heading θ0, trailer heading θ1, hitch (truck axle) position. */
  theta0?: Float64Array; theta1?: Float64Array; hitchX?: Float64Array; hitchY?: Float64Array;
  /** Measurement instants kT. */
  replanTimes: Float64Array;
  /** The measured poses there (ghosts): x, y and heading (θ or θ1). */
  ghosts: { x: Float64Array; y: Float64Array; theta: Float64Array };
  /** The replanned curve of each measurement over its active horizon (2T for convex, T for
   *  iterative): `points` per replan, concatenated in `x`, `y` (empty for samson / feedforward). */
  plans: { points: number; x: Float64Array; y: Float64Array };
  /** Over every step: max and rms ‖e‖, max |e_θ|. */
  maxError: number; rmsError: number; maxHeadingError: number;
  /** Largest |u(kT⁺) − u(kT⁻)| at the measurement instants. */
  maxInputJump: { v: number; omega: number };
  /** Applied input ranges. */
  inputRange: { vMin: number; vMax: number; omegaMin: number; omegaMax: number };
  /** sup of ‖γ_i − γ0‖, ‖γ̇_i − γ̇0‖, ‖γ̈_i − γ̈0‖ (convex) or of y_p − y_d (iterative); 0 otherwise. */
  planDeviation: { position: number; velocity: number; acceleration: number };
  /** The bound panel: noise bounds N, N_θ, reference V_m, V_M, A_M; method bounds (unicycle only). */
  bounds: { n: number; nTheta: number; period: number; vMin: number; vMax: number; aMax: number;
            convex: TrackingConvexBounds | null; iterative: TrackingIterativeBounds | null };
  /** Guards of spec §9, in steps: planned speed below 1 % of the reference speed (ω clamped),
   *  Samson |θ̃| > 1.4 clamped, trailer |θ0 − θ1| > 1.4 (jack-knife), replans not starting at the
   *  measured state; a non-finite or diverging state stops the run at `stoppedAt`. */
  guards: { lowSpeed: number; headingClamp: number; jackknife: number; planMismatch: number;
            nonFinite: boolean; stoppedAt: number | null };
  /** The smoothness l used; integration steps done. */
  smoothness: number; steps: number;
}
"#;

#[derive(Deserialize, Clone, Copy)]
#[serde(rename_all = "lowercase")]
enum ModelName {
    Unicycle,
    Trailer,
}

#[derive(Deserialize, Clone, Copy)]
#[serde(rename_all = "lowercase")]
enum RefKind {
    Bspline,
    Circle,
}

#[derive(Deserialize)]
#[serde(rename_all = "camelCase", deny_unknown_fields)]
struct RefOptions {
    kind: RefKind,
    #[serde(default)]
    points: Option<Vec<[f64; 2]>>,
    speed: f64,
    #[serde(default)]
    radius: Option<f64>,
    #[serde(default)]
    center: Option<[f64; 2]>,
}

#[derive(Deserialize, Clone, Copy)]
#[serde(rename_all = "lowercase")]
enum MethodName {
    Convex,
    Iterative,
    Samson,
    Feedforward,
}

#[derive(Deserialize, Clone, Copy)]
#[serde(rename_all = "lowercase")]
enum ObserverName {
    Sampled,
    Continuous,
}

#[derive(Deserialize, Clone, Copy)]
#[serde(rename_all = "lowercase")]
enum NoiseKind {
    Uniform,
    Const,
    Sine,
    Adversarial,
}

#[derive(Deserialize)]
#[serde(rename_all = "camelCase", deny_unknown_fields)]
struct NoiseOptions {
    #[serde(default)]
    kind: Option<NoiseKind>,
    #[serde(default)]
    hold: Option<f64>,
    #[serde(default)]
    values: Option<Vec<Vec<f64>>>,
    #[serde(default)]
    amplitude: Option<Vec<f64>>,
    #[serde(default)]
    seed: Option<f64>,
}

#[derive(Deserialize)]
#[serde(rename_all = "camelCase", deny_unknown_fields)]
struct Offset {
    x: f64,
    y: f64,
    theta: f64,
}

#[derive(Deserialize)]
#[serde(rename_all = "camelCase", deny_unknown_fields)]
struct KickOptions {
    t: f64,
    dx: f64,
    dy: f64,
    dtheta: f64,
}

#[derive(Deserialize)]
#[serde(rename_all = "camelCase", deny_unknown_fields)]
struct Options {
    model: ModelName,
    reference: RefOptions,
    method: MethodName,
    period: f64,
    duration: f64,
    #[serde(default)]
    dt: Option<f64>,
    #[serde(default)]
    smoothness: Option<usize>,
    #[serde(default)]
    gains: Option<[f64; 3]>,
    #[serde(default)]
    observer: Option<ObserverName>,
    #[serde(default)]
    hitch: Option<f64>,
    #[serde(default)]
    direction: Option<f64>,
    #[serde(default)]
    noise: Option<NoiseOptions>,
    #[serde(default)]
    initial_offset: Option<Offset>,
    #[serde(default)]
    kicks: Option<Vec<KickOptions>>,
    #[serde(default)]
    delay: Option<f64>,
    #[serde(default)]
    samples: Option<usize>,
}

fn reference(r: RefOptions) -> Result<ReferenceSpec, Error> {
    match r.kind {
        RefKind::Bspline => {
            if r.radius.is_some() || r.center.is_some() {
                return Err(Error::invalid("reference: `radius` and `center` belong to kind \"circle\", not \"bspline\""));
            }
            let points = r.points.ok_or_else(|| Error::invalid("reference.points is required for kind \"bspline\""))?;
            Ok(ReferenceSpec::Spline { points, speed: r.speed })
        }
        RefKind::Circle => {
            if r.points.is_some() {
                return Err(Error::invalid("reference: `points` belong to kind \"bspline\", not \"circle\""));
            }
            let radius = r.radius.ok_or_else(|| Error::invalid("reference.radius is required for kind \"circle\""))?;
            Ok(ReferenceSpec::Circle { radius, speed: r.speed, center: r.center.unwrap_or([0.0, 0.0]) })
        }
    }
}

fn components(model: ModelName) -> (usize, &'static str) {
    match model {
        ModelName::Unicycle => (3, "(ηx, ηy, ηθ) for the unicycle"),
        ModelName::Trailer => (4, "(ηx, ηz, ηθ0, ηθ1) for the trailer"),
    }
}

fn to_row(v: &[f64], name: &str, model: ModelName) -> Result<[f64; 4], Error> {
    let (n, what) = components(model);
    if v.len() != n {
        return Err(Error::invalid(format!("{name} must have {n} components {what} (got {})", v.len())));
    }
    let mut row = [0.0; 4];
    row[..n].copy_from_slice(v);
    Ok(row)
}

fn noise(o: NoiseOptions, model: ModelName) -> Result<Noise, Error> {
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
        NoiseKind::Uniform => Noise::Uniform { amplitude, hold, seed },
        NoiseKind::Const => Noise::Const { amplitude },
        NoiseKind::Sine => Noise::Sine { amplitude, hold, seed },
        NoiseKind::Adversarial => Noise::Adversarial { amplitude, hold },
    })
}

fn request(o: Options) -> Result<Request, Error> {
    let model = match o.model {
        ModelName::Unicycle => {
            if o.hitch.is_some() || o.direction.is_some() {
                return Err(Error::invalid("`hitch` and `direction` apply to model \"trailer\" only"));
            }
            Model::Unicycle
        }
        ModelName::Trailer => Model::Trailer { hitch: o.hitch.unwrap_or(1.0), direction: o.direction.unwrap_or(1.0) },
    };
    let method = match o.method {
        MethodName::Convex => Method::Convex,
        MethodName::Iterative => Method::Iterative,
        MethodName::Samson => Method::Samson,
        MethodName::Feedforward => Method::Feedforward,
    };
    let defaults = Request::default();
    Ok(Request {
        model,
        reference: reference(o.reference)?,
        method,
        period: o.period,
        duration: o.duration,
        dt: o.dt.unwrap_or(defaults.dt),
        smoothness: o.smoothness,
        gains: o.gains.unwrap_or(defaults.gains),
        observer: match o.observer {
            None | Some(ObserverName::Sampled) => Observer::Sampled,
            Some(ObserverName::Continuous) => Observer::Continuous,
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

/// A number, or `null` where the bound does not apply (the core's `None` or +∞: results never
/// carry infinities).
fn or_null(o: Obj, key: &str, v: Option<f64>) -> Obj {
    match v {
        Some(x) if x.is_finite() => o.num(key, x),
        _ => o.val(key, &JsValue::NULL),
    }
}

fn convex_bounds(b: &ConvexBounds) -> Obj {
    let mut o = Obj::new().num("chi", b.chi).num("kNT", b.k_nt).bool("valid", b.valid).bool("speedMayVanish", b.speed_may_vanish);
    for (k, v) in [
        ("v1", Some(b.v1)),
        ("v2", Some(b.v2)),
        ("v3", Some(b.v3)),
        ("ep", Some(b.ep)),
        ("tracking", Some(b.tracking)),
        ("heading", b.heading),
        ("speedMin", Some(b.speed_range[0])),
        ("speedMax", Some(b.speed_range[1])),
        ("omega", b.omega),
    ] {
        o = or_null(o, k, v);
    }
    o
}

fn iterative_bounds(b: &IterativeBounds) -> Obj {
    let o = or_null(Obj::new(), "speed", b.speed_a_priori);
    let o = or_null(o, "trackingAPriori", b.tracking_a_priori);
    let o = or_null(o, "trackingAPosteriori", b.tracking_a_posteriori);
    or_null(o, "generic", b.generic)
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
    let o: Options = parse(options)?;
    let is_trailer = matches!(o.model, ModelName::Trailer);
    let req = request(o).map_err(|e| js_error(&e))?;
    let run = tracking::simulate(&req).map_err(|e| js_error(&e))?;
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
    let mut bounds = Obj::new()
        .num("n", b.inputs.n)
        .num("nTheta", b.inputs.n_theta)
        .num("period", b.inputs.period)
        .num("vMin", b.inputs.v_min)
        .num("vMax", b.inputs.v_max)
        .num("aMax", b.inputs.a_max);
    bounds = match &b.convex {
        Some(c) => bounds.obj("convex", convex_bounds(c)),
        None => bounds.val("convex", &JsValue::NULL),
    };
    bounds = match &b.iterative {
        Some(i) => bounds.obj("iterative", iterative_bounds(i)),
        None => bounds.val("iterative", &JsValue::NULL),
    };
    let g = &run.guards;
    let guards = or_null(
        Obj::new()
            .num("lowSpeed", g.low_speed as f64)
            .num("headingClamp", g.heading_clamp as f64)
            .num("jackknife", g.jackknife as f64)
            .num("planMismatch", g.plan_mismatch as f64)
            .bool("nonFinite", g.non_finite),
        "stoppedAt",
        g.stopped_at,
    );
    let mut out = Obj::new()
        .f64s("t", &s.t)
        .f64s("x", &s.x)
        .f64s("y", &s.y)
        .f64s("theta", &s.theta)
        .f64s("v", &s.v)
        .f64s("omega", &s.omega)
        .obj("reference", Obj::new().f64s("x", &s.ref_x).f64s("y", &s.ref_y).f64s("theta", &s.ref_theta))
        .f64s("error", &s.error)
        .f64s("headingError", &s.heading_error)
        .f64s("replanTimes", &times)
        .obj("ghosts", Obj::new().f64s("x", &gx).f64s("y", &gy).f64s("theta", &gt))
        .obj("plans", Obj::new().num("points", points as f64).f64s("x", &px).f64s("y", &py))
        .num("maxError", st.max_error)
        .num("rmsError", st.rms_error)
        .num("maxHeadingError", st.max_heading_error)
        .obj("maxInputJump", Obj::new().num("v", st.max_input_jump[0]).num("omega", st.max_input_jump[1]))
        .obj(
            "inputRange",
            Obj::new()
                .num("vMin", st.speed_range[0])
                .num("vMax", st.speed_range[1])
                .num("omegaMin", st.omega_range[0])
                .num("omegaMax", st.omega_range[1]),
        )
        .obj(
            "planDeviation",
            Obj::new()
                .num("position", st.plan_deviation[0])
                .num("velocity", st.plan_deviation[1])
                .num("acceleration", st.plan_deviation[2]),
        )
        .obj("bounds", bounds)
        .obj("guards", guards)
        .num("smoothness", run.smoothness as f64)
        .num("steps", st.steps as f64);
    if let Some(tr) = &s.trailer {
        out = out.f64s("theta0", &tr.theta0).f64s("theta1", &tr.theta1).f64s("hitchX", &tr.hitch_x).f64s("hitchY", &tr.hitch_y);
    }
    Ok(out.build())
}
