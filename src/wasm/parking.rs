//! `planParking`, `parkingPresets`, `parkingScene`.

use super::parse;
use super::to_js::{to_js, Samples, Trajectory};
use crate::error::check;
use crate::parking::{self, presets, scenes, Car, Config, GoalMode, Plan, Progress, Request, SpeedLimits, WarmStart};
use crate::path::Path;
use serde::{Deserialize, Serialize};
use std::f64::consts::{PI, TAU};
use tsify::Tsify;
use wasm_bindgen::prelude::*;

/// The car. Defaults: the spec's compact car (l = 2.3 m, δM = 0.464 rad, κ̇M = 2.5 1/m²,
/// body 0.6 m behind the rear axle to 0.75 m ahead of the front axle, 1.6 m wide).
#[derive(Deserialize, Serialize, Tsify)]
#[serde(rename_all = "camelCase", deny_unknown_fields)]
struct ParkingCar {
    #[serde(skip_serializing_if = "Option::is_none")]
    wheelbase: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    max_steer: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    max_curvature_rate: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    rear_overhang: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    front_overhang: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    width: Option<f64>,
}

impl ParkingCar {
    /// The car, with `d`'s values where none is given.
    fn or(o: Option<ParkingCar>, d: Car) -> Car {
        let Some(c) = o else { return d };
        Car {
            wheelbase: c.wheelbase.unwrap_or(d.wheelbase),
            max_steer: c.max_steer.unwrap_or(d.max_steer),
            max_curvature_rate: c.max_curvature_rate.unwrap_or(d.max_curvature_rate),
            rear_overhang: c.rear_overhang.unwrap_or(d.rear_overhang),
            front_overhang: c.front_overhang.unwrap_or(d.front_overhang),
            width: c.width.unwrap_or(d.width),
        }
    }
}

impl From<&Car> for ParkingCar {
    fn from(c: &Car) -> Self {
        ParkingCar {
            wheelbase: Some(c.wheelbase),
            max_steer: Some(c.max_steer),
            max_curvature_rate: Some(c.max_curvature_rate),
            rear_overhang: Some(c.rear_overhang),
            front_overhang: Some(c.front_overhang),
            width: Some(c.width),
        }
    }
}

/// A car configuration: rear-axle midpoint (m), heading θ (rad), steering angle δ (rad, default 0).
#[derive(Deserialize, Serialize, Tsify)]
#[serde(deny_unknown_fields)]
struct ParkingConfig {
    x: f64, y: f64, theta: f64,
    #[serde(default)]
    delta: f64,
}

impl From<&Config> for ParkingConfig {
    fn from(c: &Config) -> Self {
        ParkingConfig { x: c.x, y: c.y, theta: c.theta, delta: c.delta }
    }
}

/// Parking-area bounds the whole body must stay inside.
#[derive(Deserialize, Serialize, Tsify)]
#[serde(deny_unknown_fields)]
struct ParkingBounds {
    min: [f64; 2], max: [f64; 2],
}

/// A maneuver to re-optimise from: a previous result's `warmStart`.
#[derive(Deserialize, Serialize, Tsify)]
#[serde(deny_unknown_fields)]
struct ParkingWarmStart {
    directions: Vec<f64>, z: Vec<f64>,
}

/// Speed limits of the timing (defaults 1.5 m/s, 1 m/s², 2 m/s³).
#[derive(Deserialize, Serialize, Tsify)]
#[serde(rename_all = "camelCase", deny_unknown_fields)]
struct ParkingSpeed {
    #[tsify(optional)]
    v_max: Option<f64>,
    #[tsify(optional)]
    a_max: Option<f64>,
    #[tsify(optional)]
    j_max: Option<f64>,
}

/// Budget of the cold search: objective evaluations (default 40000, 100 … 1000000) and/or
/// wall-clock milliseconds (checked every 256 evaluations and every 2²² work units). Whatever
/// the budget, the whole search (seed search, optimisation, verification) also stops at a
/// fixed amount of counted work (8·10⁷ body placements × (obstacle pieces + 4), about 2 s
/// natively), so the same options stop at the same point on every machine. When it is spent
/// the best verified maneuver so far is returned, or an "infeasible" error if there is none.
#[derive(Deserialize, Serialize, Tsify)]
#[serde(rename_all = "camelCase", deny_unknown_fields)]
struct ParkingBudget {
    #[tsify(optional)]
    evaluations: Option<usize>,
    #[tsify(optional)]
    time_ms: Option<f64>,
}

/// The direction of the last move.
#[derive(Deserialize, Serialize, Tsify)]
#[serde(rename_all = "lowercase")]
enum ParkingGoalMode {
    Forward,
    Backward,
    Any,
}

/// Which verified maneuver the cold search returns: "fewestPaths" (the thesis' rule, default:
/// the first number of paths with a maneuver, then the lowest J) or "lowestCost" (the lowest J
/// over every number of paths up to `maxPaths`; slower, and a maneuver with one more cusp can
/// cost much less).
#[derive(Deserialize, Serialize, Tsify)]
#[serde(rename_all = "camelCase")]
enum ParkingPrefer {
    FewestPaths,
    LowestCost,
}

/// Options of {@link planParking}.
#[derive(Deserialize, Serialize, Tsify)]
#[serde(rename_all = "camelCase", deny_unknown_fields)]
struct ParkingOptions {
    #[serde(skip_serializing_if = "Option::is_none")]
    car: Option<ParkingCar>,
    /// Obstacle polygons [[x, y], …]; convex, or simple polygons (split into triangles).
    #[serde(default)]
    obstacles: Vec<Vec<[f64; 2]>>,
    /// Optional parking-area bounds the whole body must stay inside.
    #[serde(skip_serializing_if = "Option::is_none")]
    bounds: Option<ParkingBounds>,
    start: ParkingConfig, goal: ParkingConfig,
    /// Direction of the last move (default "any").
    #[serde(skip_serializing_if = "Option::is_none")]
    goal_mode: Option<ParkingGoalMode>,
    /// [λ1, λ2, λ3] ≥ 0 of J = λ1·max|κ| + λ2·max|κ̇| + λ3·length (default [0.5, 0.2, 0.3]).
    #[serde(skip_serializing_if = "Option::is_none")]
    weights: Option<[f64; 3]>,
    /// Fewest paths first (default "fewestPaths") or the lowest J ("lowestCost").
    #[serde(skip_serializing_if = "Option::is_none")]
    prefer: Option<ParkingPrefer>,
    /// 1 … 3 (default 3).
    #[serde(skip_serializing_if = "Option::is_none")]
    max_paths: Option<usize>,
    /// A previous result's `warmStart`: re-optimise from it (fast, for dragging).
    #[serde(skip_serializing_if = "Option::is_none")]
    warm_start: Option<ParkingWarmStart>,
    #[serde(skip_serializing_if = "Option::is_none")]
    speed: Option<ParkingSpeed>,
    /// Samples per path in the result, uniform in arc length (default 200, 2 … 10000).
    #[serde(skip_serializing_if = "Option::is_none")]
    samples: Option<usize>,
    /// Body-point step of the optimiser's sampling (m, default 0.2).
    #[serde(skip_serializing_if = "Option::is_none")]
    eps: Option<f64>,
    /// Body-point step of the verification (m, default 0.02).
    #[serde(skip_serializing_if = "Option::is_none")]
    verify_eps: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    budget: Option<ParkingBudget>,
}

fn request(o: ParkingOptions) -> Request {
    let ds = SpeedLimits::default();
    let speed = match o.speed {
        None => ds,
        Some(s) => SpeedLimits { v_max: s.v_max.unwrap_or(ds.v_max), a_max: s.a_max.unwrap_or(ds.a_max), j_max: s.j_max.unwrap_or(ds.j_max) },
    };
    let cfg = |c: ParkingConfig| Config::new(c.x, c.y, c.theta, c.delta);
    let def = Request::default();
    Request {
        car: ParkingCar::or(o.car, Car::default()),
        obstacles: o.obstacles,
        bounds: o.bounds.map(|b| (b.min, b.max)),
        start: cfg(o.start),
        goal: cfg(o.goal),
        goal_mode: match o.goal_mode {
            Some(ParkingGoalMode::Forward) => GoalMode::Forward,
            Some(ParkingGoalMode::Backward) => GoalMode::Backward,
            Some(ParkingGoalMode::Any) | None => GoalMode::Any,
        },
        weights: o.weights.unwrap_or(def.weights),
        prefer: match o.prefer {
            Some(ParkingPrefer::LowestCost) => parking::Prefer::LowestCost,
            Some(ParkingPrefer::FewestPaths) | None => parking::Prefer::FewestPaths,
        },
        max_paths: o.max_paths.unwrap_or(def.max_paths),
        warm_start: o.warm_start.map(|w| WarmStart { directions: w.directions, z: w.z }),
        speed,
        eps: o.eps.unwrap_or(def.eps),
        verify_eps: o.verify_eps.unwrap_or(def.verify_eps),
        effort: parking::Effort {
            max_evaluations: o.budget.as_ref().and_then(|b| b.evaluations).unwrap_or(def.effort.max_evaluations),
            ..def.effort
        },
    }
}

/// What {@link planParking}'s progress callback receives (every 256 evaluations and at each
/// stage). Return `false` from the callback to stop the search.
#[derive(Serialize, Tsify)]
struct ParkingProgress {
    fraction: f64,
    evaluations: usize,
    stage: String,
}

/// One path of a maneuver. `theta` is the car heading (the path tangent + π on a backward path).
#[derive(Serialize, Tsify)]
struct ParkingPath {
    /// +1 forward, −1 backward.
    direction: f64,
    /// [ηa, ηb] of its simplified η³-spline.
    eta: Samples,
    length: f64,
    s: Samples, x: Samples, y: Samples, theta: Samples,
    /// Curvature along the direction of travel (1/m) and dκ/ds (1/m²).
    kappa: Samples, dkappa: Samples,
    /// Steering angle δ = direction·atan(l κ) (rad).
    delta: Samples,
}

/// A pattern tried by the search; `cost` is `null` for a pattern without a verified maneuver.
#[derive(Serialize, Tsify)]
struct ParkingAttempt {
    sequence: String,
    feasible: bool,
    cost: Option<f64>,
    reason: String,
}

/// Time samples (every 40 ms): the car stops (v = 0) at each cusp. v < 0 backward.
#[derive(Serialize, Tsify)]
struct ParkingTiming {
    /// The rear-axle midpoint.
    #[serde(flatten)]
    trajectory: Trajectory,
    s: Samples, delta: Samples,
    /// Index of the path each sample is on.
    path: Samples,
    /// Duration of each path (s).
    durations: Samples,
}

/// A verified parking maneuver.
#[derive(Serialize, Tsify)]
#[serde(rename_all = "camelCase")]
struct ParkingResult {
    paths: Vec<ParkingPath>,
    /// Where the car stops and reverses: pose and the steering held.
    cusps: Vec<ParkingConfig>,
    /// e.g. "− + −".
    sequence: String,
    directions: Vec<f64>,
    kappa_max: f64, dkappa_max: f64, total_length: f64,
    /// J = λ1 κMax + λ2 dkappaMax + λ3 totalLength.
    cost: f64,
    /// Smallest gap between body and obstacles on the verification grid (m); `null` when the
    /// scene has no obstacles and no bounds (nothing to hit).
    clearance: Option<f64>,
    /// κM = tan δM / l and κ̇M.
    kappa_bound: f64, dkappa_bound: f64,
    /// The optimal z (thesis Table 2.1 layout: κ̇ ends, η, cusp positions, cusp tangents, cusp curvatures).
    z: Samples,
    /// Pass back as `warmStart` to re-plan from this result.
    warm_start: ParkingWarmStart,
    warm_started: bool,
    /// Objective evaluations spent.
    evaluations: usize,
    /// Patterns tried by the search.
    attempts: Vec<ParkingAttempt>,
    /// Verification samples per path and the largest body-point step between them (m).
    verify_samples: Vec<usize>,
    verify_eps: f64,
    timing: ParkingTiming,
    duration: f64,
}

fn result(m: &Plan, r: &Request, samples: usize) -> Result<JsValue, JsValue> {
    let mut paths = Vec::with_capacity(m.paths.len());
    // Car headings continuous over the whole maneuver, starting at the start heading as given.
    let mut heading = r.start.theta;
    for (sp, d) in m.splines.iter().zip(&m.paths) {
        let p = sp.sample(samples)?.path;
        let back = if d.direction < 0.0 { PI } else { 0.0 };
        let first = p.theta.first().map_or(heading, |t| t + back);
        let shift = back + TAU * ((heading - first) / TAU).round();
        let theta: Vec<f64> = p.theta.iter().map(|t| t + shift).collect();
        heading = theta.last().copied().unwrap_or(heading);
        paths.push(ParkingPath {
            direction: d.direction,
            eta: d.eta.as_slice().into(),
            length: sp.length(),
            delta: p.kappa.iter().map(|k| r.car.steer_of(*k, d.direction)).collect(),
            s: p.s.into(), x: p.x.into(), y: p.y.into(), theta: theta.into(), kappa: p.kappa.into(),
            dkappa: p.dkappa.into(),
        });
    }
    let t = &m.timing;
    let directions = m.pattern.directions();
    to_js(&ParkingResult {
        paths,
        cusps: m.cusps(&r.car).iter().map(ParkingConfig::from).collect(),
        sequence: m.pattern.label(),
        kappa_max: m.kappa_max,
        dkappa_max: m.dkappa_max,
        total_length: m.total_length,
        cost: m.cost,
        clearance: m.clearance,
        kappa_bound: r.car.max_curvature(),
        dkappa_bound: r.car.max_curvature_rate,
        z: m.z.as_slice().into(),
        warm_start: ParkingWarmStart { directions: directions.clone(), z: m.z.clone() },
        directions,
        warm_started: m.warm_started,
        evaluations: m.evaluations,
        attempts: m
            .attempts
            .iter()
            .map(|a| ParkingAttempt { sequence: a.sequence.clone(), feasible: a.feasible, cost: a.cost, reason: a.reason.clone() })
            .collect(),
        verify_samples: m.verify_samples.clone(),
        verify_eps: m.verify_eps,
        timing: ParkingTiming {
            trajectory: (&t.trajectory).into(),
            s: t.s.as_slice().into(),
            delta: t.delta.as_slice().into(),
            path: t.path.iter().map(|&i| i as f64).collect(),
            durations: t.durations.as_slice().into(),
        },
        duration: t.trajectory.duration(),
    })
}

/// Plan a parking maneuver of 1–3 η³-spline paths with cusps among convex obstacles
/// (thesis §2.1): the h = 1, 2, 3 sequence search over both first directions allowed by
/// `goalMode`, each pattern optimised for J = λ1·max|κ| + λ2·max|κ̇| + λ3·length under
/// |κ| ≤ κM, |κ̇| ≤ κ̇M and no collision of the car body, then verified on a dense grid.
/// With `warmStart` (a previous result's `warmStart`) only that pattern is re-optimised from
/// it, falling back to the full search if it no longer verifies.
///
/// ```js
/// const r = planParking({
///   obstacles: [[[-3.2, -1.7], [-2.8, -1.7], [-2.8, 1.7], [-3.2, 1.7]]],
///   start: { x: 7, y: -6, theta: 3 * Math.PI / 4 },
///   goal: { x: 0.7, y: 0, theta: Math.PI },
///   goalMode: "forward", weights: [0.5, 0.2, 0.3],
/// });
/// r.sequence; // "− +"
/// const again = planParking({ ...opts, warmStart: r.warmStart });
/// ```
/// `onProgress` (optional) is called during the cold search with a {@link ParkingProgress};
/// returning `false` (or throwing) stops it.
///
/// Throws an `Error` with a readable message (kind "invalid-input" or "infeasible", e.g. "no
/// collision-free maneuver with 3 paths or fewer: the goal pose overlaps obstacle 2").
#[wasm_bindgen(js_name = planParking, unchecked_return_type = "ParkingResult")]
pub fn plan_parking(
    #[wasm_bindgen(unchecked_param_type = "ParkingOptions")] options: JsValue,
    #[wasm_bindgen(unchecked_param_type = "(p: ParkingProgress) => boolean | void")] on_progress: Option<js_sys::Function>,
) -> Result<JsValue, JsValue> {
    let o: ParkingOptions = parse(options)?;
    let samples = check::count("samples", o.samples.unwrap_or(200), 2, 10_000)?;
    let time_ms = o.budget.as_ref().and_then(|b| b.time_ms);
    if let Some(n) = o.budget.as_ref().and_then(|b| b.evaluations) {
        check::count("budget.evaluations", n, 100, 1_000_000)?;
    }
    if let Some(t) = time_ms {
        check::bounded("budget.timeMs", check::positive("budget.timeMs", t)?, 1e7)?;
    }
    let r = request(o);
    let t0 = js_sys::Date::now();
    let mut cb = |p: &Progress| -> bool {
        if time_ms.is_some_and(|t| js_sys::Date::now() - t0 > t) {
            return false;
        }
        let Some(f) = &on_progress else { return true };
        let arg = ParkingProgress { fraction: p.fraction, evaluations: p.evaluations, stage: p.stage.clone() };
        // A throwing callback (caught here) stops the search too.
        match to_js(&arg).and_then(|arg| f.call1(&JsValue::NULL, &arg)) {
            Ok(v) => v.as_bool() != Some(false),
            Err(_) => false,
        }
    };
    let progress: Option<&mut parking::search::ProgressFn> = if on_progress.is_some() || time_ms.is_some() { Some(&mut cb) } else { None };
    let m = parking::plan_with_progress(&r, progress)?;
    result(&m, &r, samples)
}

/// A shipped scene: its id, a name, a note (what is placeholder) and its {@link ParkingOptions}.
#[derive(Serialize, Tsify)]
struct ParkingPreset {
    id: &'static str, name: &'static str, note: &'static str,
    options: ParkingOptions,
}

impl From<&presets::Preset> for ParkingPreset {
    fn from(p: &presets::Preset) -> Self {
        let r = &p.request;
        let options = ParkingOptions {
            car: Some((&r.car).into()),
            obstacles: r.obstacles.clone(),
            start: (&r.start).into(),
            goal: (&r.goal).into(),
            goal_mode: Some(match r.goal_mode {
                GoalMode::Forward => ParkingGoalMode::Forward,
                GoalMode::Backward => ParkingGoalMode::Backward,
                GoalMode::Any => ParkingGoalMode::Any,
            }),
            weights: Some(r.weights),
            prefer: None,
            max_paths: Some(r.max_paths),
            bounds: None, warm_start: None, speed: None, samples: None, eps: None, verify_eps: None,
            budget: None,
        };
        ParkingPreset { id: p.id, name: p.name, note: p.note, options }
    }
}

/// The shipped scenes (the thesis' two examples with placeholder obstacles, three hand-drawn
/// scenes, and the four scene families of {@link parkingScene} at their default sizes), each
/// with ready-to-use {@link ParkingOptions}.
#[wasm_bindgen(js_name = parkingPresets, unchecked_return_type = "ParkingPreset[]")]
pub fn parking_presets() -> JsValue {
    // Fixed data: the conversion fails only on a bug in a result type (the tests would show it).
    to_js(&presets::all().iter().map(ParkingPreset::from).collect::<Vec<_>>()).unwrap_or(JsValue::NULL)
}

/// A scene family of {@link parkingScene}.
#[derive(Deserialize, Tsify)]
#[serde(rename_all = "kebab-case")]
enum ParkingFamily {
    Parallel,
    Perpendicular,
    Garage,
    ThreePointTurn,
}

/// Options of {@link parkingScene}: a scene family with its sizes (m) for a car (default: the
/// mid-size car of the families, 4.4 m × 1.8 m, wheelbase 2.6 m, overhangs 0.9 m, δM 0.55 rad).
#[derive(Deserialize, Tsify)]
#[serde(rename_all = "camelCase", deny_unknown_fields)]
struct ParkingSceneOptions {
    family: ParkingFamily,
    #[tsify(optional)]
    car: Option<ParkingCar>,
    /// Parallel: the gap bumper to bumper (default 1.7 car lengths).
    #[tsify(optional)]
    gap: Option<f64>,
    /// Perpendicular: the bay width (default car width + 0.8).
    #[tsify(optional)]
    bay: Option<f64>,
    /// Garage: its inside width (default car width + 0.8).
    #[tsify(optional)]
    width: Option<f64>,
    /// The street width of the garage (default 6) or of the three-point turn (default 10).
    #[tsify(optional)]
    street: Option<f64>,
    /// Moves the start along the street (defaults 0, −6, −6, 0).
    #[tsify(optional)]
    start_offset: Option<f64>,
}

/// A scene of one of the four families (parallel, perpendicular, garage, three-point turn) built
/// for a car and sizes, as a {@link ParkingPreset} whose `options` go to {@link planParking}.
///
/// ```js
/// const s = parkingScene({ family: "parallel", gap: 8.0 });
/// planParking(s.options).sequence; // e.g. "+ − +"
/// ```
#[wasm_bindgen(js_name = parkingScene, unchecked_return_type = "ParkingPreset")]
pub fn parking_scene(#[wasm_bindgen(unchecked_param_type = "ParkingSceneOptions")] options: JsValue) -> Result<JsValue, JsValue> {
    let o: ParkingSceneOptions = parse(options)?;
    let car = ParkingCar::or(o.car, Car::midsize());
    let family = match o.family {
        ParkingFamily::Parallel => scenes::Family::Parallel { gap: o.gap.unwrap_or(1.7 * car.length()) },
        ParkingFamily::Perpendicular => scenes::Family::Perpendicular { bay: o.bay.unwrap_or(car.width + 0.8) },
        ParkingFamily::Garage => scenes::Family::Garage { width: o.width.unwrap_or(car.width + 0.8), street: o.street.unwrap_or(6.0) },
        ParkingFamily::ThreePointTurn => scenes::Family::ThreePointTurn { street: o.street.unwrap_or(10.0) },
    };
    let offset = o.start_offset.unwrap_or(match family {
        scenes::Family::Perpendicular { .. } | scenes::Family::Garage { .. } => -6.0,
        _ => 0.0,
    });
    to_js(&ParkingPreset::from(&presets::family_for(&car, family, offset)?))
}
