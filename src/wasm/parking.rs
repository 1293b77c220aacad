//! `planParking`, `parkingPresets`.

use super::{js_error, parse, Obj};
use crate::parking::{self, presets, scenes, Car, Config, GoalMode, Maneuver, Progress, Request, SpeedLimits, WarmStart};
use crate::path::Path;
use js_sys::Array;
use serde::Deserialize;
use std::f64::consts::PI;
use wasm_bindgen::prelude::*;

#[wasm_bindgen(typescript_custom_section)]
const TS: &'static str = r#"
/** A car configuration: rear-axle midpoint (m), heading θ (rad), steering angle δ (rad, default 0). */
export interface ParkingConfig { x: number; y: number; theta: number; delta?: number; }
/** The car. Defaults: the spec's compact car (l = 2.3 m, δM = 0.464 rad, κ̇M = 2.5 1/m²,
 *  body 0.6 m behind the rear axle to 0.75 m ahead of the front axle, 1.6 m wide). */
export interface ParkingCar {
  wheelbase?: number; maxSteer?: number; maxCurvatureRate?: number;
  rearOverhang?: number; frontOverhang?: number; width?: number;
}
/** Options of {@link planParking}. */
export interface ParkingOptions {
  car?: ParkingCar;
  /** Obstacle polygons [[x, y], …]; convex, or simple polygons (split into triangles). */
  obstacles?: [number, number][][];
  /** Optional parking-area bounds the whole body must stay inside. */
  bounds?: { min: [number, number]; max: [number, number] };
  start: ParkingConfig; goal: ParkingConfig;
  /** Direction of the last move (default "any"). */
  goalMode?: "forward" | "backward" | "any";
  /** [λ1, λ2, λ3] ≥ 0 of J = λ1·max|κ| + λ2·max|κ̇| + λ3·length (default [0.5, 0.2, 0.3]). */
  weights?: [number, number, number];
  /** 1 … 3 (default 3). */
  maxPaths?: number;
  /** A previous result's `warmStart`: re-optimise from it (fast, for dragging). */
  warmStart?: { directions: number[]; z: number[] };
  /** Speed limits of the timing (defaults 1.5 m/s, 1 m/s², 2 m/s³). */
  speed?: { vMax?: number; aMax?: number; jMax?: number };
  /** Samples per path in the result, uniform in arc length (default 200, 2 … 10000). */
  samples?: number;
  /** Body-point step of the optimiser's sampling (m, default 0.2) and of the verification (default 0.02). */
  eps?: number; verifyEps?: number;
  /** Budget of the cold search: objective evaluations (default 40000, 100 … 1000000) and/or
   *  wall-clock milliseconds (checked every 256 evaluations and every 2²² work units). Whatever
   *  the budget, the whole search (seed search, optimisation, verification) also stops at a
   *  fixed amount of counted work (8·10⁷ body placements × (obstacle pieces + 4), about 2 s
   *  natively), so the same options stop at the same point on every machine. When it is spent
   *  the best verified maneuver so far is returned, or an "infeasible" error if there is none. */
  budget?: { evaluations?: number; timeMs?: number };
}
/** What {@link planParking}'s progress callback receives (every 256 evaluations and at each
 *  stage). Return `false` from the callback to stop the search. */
export interface ParkingProgress { fraction: number; evaluations: number; stage: string; }
/** One path of a maneuver. `theta` is the car heading (the path tangent + π on a backward path). */
export interface ParkingPath {
  /** +1 forward, −1 backward. */
  direction: number;
  /** [ηa, ηb] of its simplified η³-spline. */
  eta: Float64Array;
  length: number;
  s: Float64Array; x: Float64Array; y: Float64Array; theta: Float64Array;
  /** Curvature along the direction of travel (1/m) and dκ/ds (1/m²). */
  kappa: Float64Array; dkappa: Float64Array;
  /** Steering angle δ = direction·atan(l κ) (rad). */
  delta: Float64Array;
}
/** A verified parking maneuver. */
export interface ParkingResult {
  paths: ParkingPath[];
  /** Where the car stops and reverses: pose and the steering held. */
  cusps: ParkingConfig[];
  /** e.g. "− + −". */
  sequence: string;
  directions: number[];
  kappaMax: number; dkappaMax: number; totalLength: number;
  /** J = λ1 κMax + λ2 dkappaMax + λ3 totalLength. */
  cost: number;
  /** Smallest gap between body and obstacles on the verification grid (m); `null` when the
   *  scene has no obstacles and no bounds (nothing to hit). */
  clearance: number | null;
  /** κM = tan δM / l and κ̇M. */
  kappaBound: number; dkappaBound: number;
  /** The optimal z (thesis Table 2.1 layout: κ̇ ends, η, cusp positions, cusp tangents, cusp curvatures). */
  z: Float64Array;
  /** Pass back as `warmStart` to re-plan from this result. */
  warmStart: { directions: number[]; z: number[] };
  warmStarted: boolean;
  /** Objective evaluations spent. */
  evaluations: number;
  /** Patterns tried by the search; `cost` is `null` for a pattern without a verified maneuver. */
  attempts: { sequence: string; feasible: boolean; cost: number | null; reason: string }[];
  /** Verification samples per path and the largest body-point step between them (m). */
  verifySamples: number[]; verifyEps: number;
  /** Time samples (every 40 ms): the car stops (v = 0) at each cusp. v < 0 backward. */
  timing: {
    t: Float64Array; v: Float64Array; s: Float64Array; x: Float64Array; y: Float64Array;
    theta: Float64Array; delta: Float64Array; path: Float64Array; durations: Float64Array;
  };
  duration: number;
}
/** A shipped scene: its id, a name, a note (what is placeholder) and its {@link ParkingOptions}. */
export interface ParkingPreset { id: string; name: string; note: string; options: ParkingOptions; }
/** Options of {@link parkingScene}: a scene family with its sizes (m) for a car (default: the
 *  mid-size car of the families, 4.4 m × 1.8 m, wheelbase 2.6 m, overhangs 0.9 m, δM 0.55 rad).
 *  `gap`: parallel gap bumper to bumper (default 1.7 car lengths); `bay`: perpendicular bay
 *  width (default car width + 0.8); `width`: garage inside width (default car width + 0.8);
 *  `street`: street width of the garage (default 6) or of the three-point turn (default 10);
 *  `startOffset`: moves the start along the street (defaults 0, −6, −6, 0). */
export interface ParkingSceneOptions {
  family: "parallel" | "perpendicular" | "garage" | "three-point-turn";
  car?: ParkingCar; gap?: number; bay?: number; width?: number; street?: number; startOffset?: number;
}
"#;

#[derive(Deserialize)]
#[serde(rename_all = "camelCase", deny_unknown_fields)]
struct CarOptions {
    wheelbase: Option<f64>,
    max_steer: Option<f64>,
    max_curvature_rate: Option<f64>,
    rear_overhang: Option<f64>,
    front_overhang: Option<f64>,
    width: Option<f64>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct ConfigOptions {
    x: f64,
    y: f64,
    theta: f64,
    #[serde(default)]
    delta: f64,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct BoundsOptions {
    min: [f64; 2],
    max: [f64; 2],
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct WarmOptions {
    directions: Vec<f64>,
    z: Vec<f64>,
}

#[derive(Deserialize)]
#[serde(rename_all = "camelCase", deny_unknown_fields)]
struct SpeedOptions {
    v_max: Option<f64>,
    a_max: Option<f64>,
    j_max: Option<f64>,
}

#[derive(Deserialize)]
#[serde(rename_all = "camelCase", deny_unknown_fields)]
struct BudgetOptions {
    evaluations: Option<usize>,
    time_ms: Option<f64>,
}

#[derive(Deserialize)]
#[serde(rename_all = "lowercase")]
enum ModeOption {
    Forward,
    Backward,
    Any,
}

#[derive(Deserialize)]
#[serde(rename_all = "camelCase", deny_unknown_fields)]
struct ParkingOptions {
    car: Option<CarOptions>,
    #[serde(default)]
    obstacles: Vec<Vec<[f64; 2]>>,
    bounds: Option<BoundsOptions>,
    start: ConfigOptions,
    goal: ConfigOptions,
    goal_mode: Option<ModeOption>,
    weights: Option<[f64; 3]>,
    max_paths: Option<usize>,
    warm_start: Option<WarmOptions>,
    speed: Option<SpeedOptions>,
    samples: Option<usize>,
    eps: Option<f64>,
    verify_eps: Option<f64>,
    budget: Option<BudgetOptions>,
}

fn car_of(o: Option<CarOptions>, d: Car) -> Car {
    match o {
        None => d,
        Some(c) => Car {
            wheelbase: c.wheelbase.unwrap_or(d.wheelbase),
            max_steer: c.max_steer.unwrap_or(d.max_steer),
            max_curvature_rate: c.max_curvature_rate.unwrap_or(d.max_curvature_rate),
            rear_overhang: c.rear_overhang.unwrap_or(d.rear_overhang),
            front_overhang: c.front_overhang.unwrap_or(d.front_overhang),
            width: c.width.unwrap_or(d.width),
        },
    }
}

fn request(o: ParkingOptions) -> Request {
    let car = car_of(o.car, Car::default());
    let ds = SpeedLimits::default();
    let speed = match o.speed {
        None => ds,
        Some(s) => SpeedLimits { v_max: s.v_max.unwrap_or(ds.v_max), a_max: s.a_max.unwrap_or(ds.a_max), j_max: s.j_max.unwrap_or(ds.j_max) },
    };
    let cfg = |c: ConfigOptions| Config::new(c.x, c.y, c.theta, c.delta);
    let def = Request::default();
    Request {
        car,
        obstacles: o.obstacles,
        bounds: o.bounds.map(|b| (b.min, b.max)),
        start: cfg(o.start),
        goal: cfg(o.goal),
        goal_mode: match o.goal_mode {
            Some(ModeOption::Forward) => GoalMode::Forward,
            Some(ModeOption::Backward) => GoalMode::Backward,
            Some(ModeOption::Any) | None => GoalMode::Any,
        },
        weights: o.weights.unwrap_or(def.weights),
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

fn nums(v: &[f64]) -> JsValue {
    v.iter().map(|x| JsValue::from_f64(*x)).collect::<Array>().into()
}

fn result(m: &Maneuver, r: &Request, samples: usize) -> Result<JsValue, JsValue> {
    let paths = Array::new();
    // Car headings continuous over the whole maneuver, starting at the start heading as given.
    let mut heading = r.start.theta;
    for (sp, d) in m.splines.iter().zip(&m.paths) {
        let s = sp.sample(samples).map_err(|e| js_error(&e))?;
        let p = s.path;
        let back = if d.direction < 0.0 { PI } else { 0.0 };
        let first = p.theta.first().map_or(heading, |t| t + back);
        let shift = back + std::f64::consts::TAU * ((heading - first) / std::f64::consts::TAU).round();
        let theta: Vec<f64> = p.theta.iter().map(|t| t + shift).collect();
        heading = theta.last().copied().unwrap_or(heading);
        let delta: Vec<f64> = p.kappa.iter().map(|k| r.car.steer_of(*k, d.direction)).collect();
        paths.push(
            &Obj::new()
                .num("direction", d.direction)
                .f64s("eta", &d.eta)
                .num("length", sp.length())
                .f64s("s", &p.s)
                .f64s("x", &p.x)
                .f64s("y", &p.y)
                .f64s("theta", &theta)
                .f64s("kappa", &p.kappa)
                .f64s("dkappa", &p.dkappa)
                .f64s("delta", &delta)
                .build(),
        );
    }
    let cusps: Array = m
        .cusps(&r.car)
        .iter()
        .map(|c| Obj::new().num("x", c.x).num("y", c.y).num("theta", c.theta).num("delta", c.delta).build())
        .collect();
    let attempts: Array = m
        .attempts
        .iter()
        .map(|a| {
            let o = Obj::new().str("sequence", &a.sequence).bool("feasible", a.feasible);
            let o = match a.cost {
                Some(c) => o.num("cost", c),
                None => o.val("cost", &JsValue::NULL),
            };
            o.str("reason", &a.reason).build()
        })
        .collect();
    let t = &m.timing;
    let path_idx: Vec<f64> = t.path.iter().map(|&i| i as f64).collect();
    let timing = Obj::new()
        .f64s("t", &t.t)
        .f64s("v", &t.v)
        .f64s("s", &t.s)
        .f64s("x", &t.x)
        .f64s("y", &t.y)
        .f64s("theta", &t.theta)
        .f64s("delta", &t.delta)
        .f64s("path", &path_idx)
        .f64s("durations", &t.durations);
    let dirs = m.pattern.directions();
    let warm = Obj::new().set("directions", &nums(&dirs)).set("z", &nums(&m.z));
    let verify: Vec<f64> = m.verify_samples.iter().map(|&n| n as f64).collect();
    Ok(Obj::new()
        .set("paths", &paths.into())
        .set("cusps", &cusps.into())
        .str("sequence", &m.pattern.label())
        .set("directions", &nums(&dirs))
        .num("kappaMax", m.kappa_max)
        .num("dkappaMax", m.dkappa_max)
        .num("totalLength", m.total_length)
        .num("cost", m.cost)
        .val("clearance", &m.clearance.map_or(JsValue::NULL, JsValue::from_f64))
        .num("kappaBound", r.car.max_curvature())
        .num("dkappaBound", r.car.max_curvature_rate)
        .f64s("z", &m.z)
        .obj("warmStart", warm)
        .bool("warmStarted", m.warm_started)
        .num("evaluations", m.evaluations as f64)
        .set("attempts", &attempts.into())
        .set("verifySamples", &nums(&verify))
        .num("verifyEps", m.verify_eps)
        .obj("timing", timing)
        .num("duration", t.t.last().copied().unwrap_or(0.0))
        .build())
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
    let samples = o.samples.unwrap_or(200);
    crate::error::check::count("samples", samples, 2, 10_000).map_err(|e| js_error(&e))?;
    let time_ms = o.budget.as_ref().and_then(|b| b.time_ms);
    if let Some(b) = &o.budget {
        if let Some(n) = b.evaluations {
            crate::error::check::count("budget.evaluations", n, 100, 1_000_000).map_err(|e| js_error(&e))?;
        }
        if let Some(t) = b.time_ms {
            crate::error::check::bounded("budget.timeMs", crate::error::check::positive("budget.timeMs", t).map_err(|e| js_error(&e))?, 1e7)
                .map_err(|e| js_error(&e))?;
        }
    }
    let r = request(o);
    let t0 = js_sys::Date::now();
    let mut cb = |p: &Progress| -> bool {
        if time_ms.is_some_and(|t| js_sys::Date::now() - t0 > t) {
            return false;
        }
        match &on_progress {
            None => true,
            Some(f) => {
                let arg = Obj::new().num("fraction", p.fraction).num("evaluations", p.evaluations as f64).str("stage", &p.stage).build();
                // A throwing callback (caught here) stops the search too.
                match f.call1(&JsValue::NULL, &arg) {
                    Ok(v) => v.as_bool() != Some(false),
                    Err(_) => false,
                }
            }
        }
    };
    let progress: Option<&mut parking::search::ProgressFn> = if on_progress.is_some() || time_ms.is_some() { Some(&mut cb) } else { None };
    let m = parking::plan_with_progress(&r, progress).map_err(|e| js_error(&e))?;
    result(&m, &r, samples)
}

fn config_obj(c: &Config) -> Obj {
    Obj::new().num("x", c.x).num("y", c.y).num("theta", c.theta).num("delta", c.delta)
}

fn preset_obj(p: &presets::Preset) -> JsValue {
    let r = &p.request;
        let obstacles: Array = r
            .obstacles
            .iter()
            .map(|o| -> JsValue { o.iter().map(|v| nums(v)).collect::<Array>().into() })
            .collect();
        let c = &r.car;
        let car = Obj::new()
            .num("wheelbase", c.wheelbase)
            .num("maxSteer", c.max_steer)
            .num("maxCurvatureRate", c.max_curvature_rate)
            .num("rearOverhang", c.rear_overhang)
            .num("frontOverhang", c.front_overhang)
            .num("width", c.width);
        let mode = match r.goal_mode {
            GoalMode::Forward => "forward",
            GoalMode::Backward => "backward",
            GoalMode::Any => "any",
        };
        let options = Obj::new()
            .obj("car", car)
            .set("obstacles", &obstacles.into())
            .obj("start", config_obj(&r.start))
            .obj("goal", config_obj(&r.goal))
            .str("goalMode", mode)
            .set("weights", &nums(&r.weights))
            .num("maxPaths", r.max_paths as f64);
        Obj::new().str("id", p.id).str("name", p.name).str("note", p.note).obj("options", options).build()
}

/// The shipped scenes (the thesis' two examples with placeholder obstacles, three hand-drawn
/// scenes, and the four scene families of {@link parkingScene} at their default sizes), each
/// with ready-to-use {@link ParkingOptions}.
#[wasm_bindgen(js_name = parkingPresets, unchecked_return_type = "ParkingPreset[]")]
pub fn parking_presets() -> JsValue {
    presets::all().iter().map(preset_obj).collect::<Array>().into()
}

#[derive(Deserialize)]
#[serde(rename_all = "kebab-case")]
enum FamilyOption {
    Parallel,
    Perpendicular,
    Garage,
    ThreePointTurn,
}

#[derive(Deserialize)]
#[serde(rename_all = "camelCase", deny_unknown_fields)]
struct SceneOptions {
    family: FamilyOption,
    car: Option<CarOptions>,
    gap: Option<f64>,
    bay: Option<f64>,
    width: Option<f64>,
    street: Option<f64>,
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
    let o: SceneOptions = parse(options)?;
    let car = car_of(o.car, Car::midsize());
    let family = match o.family {
        FamilyOption::Parallel => scenes::Family::Parallel { gap: o.gap.unwrap_or(1.7 * car.length()) },
        FamilyOption::Perpendicular => scenes::Family::Perpendicular { bay: o.bay.unwrap_or(car.width + 0.8) },
        FamilyOption::Garage => scenes::Family::Garage { width: o.width.unwrap_or(car.width + 0.8), street: o.street.unwrap_or(6.0) },
        FamilyOption::ThreePointTurn => scenes::Family::ThreePointTurn { street: o.street.unwrap_or(10.0) },
    };
    let offset = o.start_offset.unwrap_or(match family {
        scenes::Family::Perpendicular { .. } | scenes::Family::Garage { .. } => -6.0,
        _ => 0.0,
    });
    let p = presets::family_for(&car, family, offset).map_err(|e| js_error(&e))?;
    Ok(preset_obj(&p))
}
