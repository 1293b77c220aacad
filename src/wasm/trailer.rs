//! `planTrailer`.

use super::{js_error, parse, Obj};
use crate::trailer::request::{plan_request, BodyOverrides, Outcome, Request, SceneSpec};
use crate::trailer::{Configuration, Direction, Objective, ParamSet, Params, PlanRequest, Settings, TrailerProblem, Truck};
use serde::Deserialize;
use tsify::Tsify;
use wasm_bindgen::prelude::*;

#[wasm_bindgen(typescript_custom_section)]
const TS: &'static str = r#"
/** A planned trailer path and its flat-output inversion, sampled uniformly in arc length. */
export interface TrailerResult {
  /** max |δ(s)| (rad), on a fine grid with refined maxima. */
  deltaMax: number;
  /** Trailer path length s_f (m). */
  length: number;
  /** J = λ1 δ_max + λ2 s_f. */
  cost: number;
  /** Where |δ| is largest: arc length (m). */
  sAtMax: number;
  /** δ_max ≤ maxSteer (true without a limit). */
  withinLimit: boolean;
  /** The parameters used (optimised or given); eta has 8 entries. */
  params: { ddkappaA: number; ddkappaB: number; eta: Float64Array };
  /** Arc length along the trailer path (m). */
  s: Float64Array;
  /** Trailer-axle midpoint and trailer heading θ1 (rad, continuous). */
  x: Float64Array; y: Float64Array; theta1: Float64Array;
  /** Truck rear-axle midpoint (the hitch) and truck heading θ0. */
  x0: Float64Array; y0: Float64Array; theta0: Float64Array;
  /** Steering angle δ (rad), hitch angle φ = θ0 − θ1, dδ/ds (rad/m), truck speed per unit trailer speed (signed). */
  delta: Float64Array; phi: Float64Array; ddelta: Float64Array; speedRatio: Float64Array;
  /** Trailer-path curvature κ, dκ/ds, d²κ/ds² in the direction of travel. */
  kappa: Float64Array; dkappa: Float64Array; ddkappa: Float64Array;
  /** The path's end data computed from the configurations (κ, κ̇ from φ and δ; κ̈ = the parameter). */
  ends: { start: TrailerEnd; goal: TrailerEnd };
  /** Present when `optimize` was true. */
  optimizer?: { evaluations: number; runs: number; converged: boolean; startCost: number; cost: number };
  /** Present when `simulate` was true: drift of the open-loop simulation from the plan (m), and the simulated trailer path
   *  (RK4, steps of 0.01 s, at most 20 000 steps; trailer speed 6 s_f τ(1 − τ)/T over T = 1.5 s/m × s_f). */
  simulation?: { maxDrift: number; finalDrift: number; maxHeadingDrift: number; duration: number; x: Float64Array; y: Float64Array };
  /** Smallest signed gap (m) between the truck or trailer body and an obstacle along the path, checked on ≥ 4001
   *  samples ≤ 2 cm apart; negative: the deepest overlap. `null` without obstacles (nothing to be clear of). */
  clearance: number | null;
  /** A body overlaps an obstacle somewhere along the path (then `collision` says where, and `warnings` too). */
  collides: boolean;
  /** The first overlap along the path: obstacle number (from 1), trailer arc length s (m) and which body. */
  collision?: { obstacle: number; s: number; body: "truck" | "trailer" };
  /** Present with obstacles: per result sample, 1 where the truck / trailer body overlaps an obstacle. */
  hits?: { truck: Uint8Array; trailer: Uint8Array };
  warnings: string[];
}
/** Path data at one end. */
export interface TrailerEnd { theta: number; kappa: number; dkappa: number; ddkappa: number; }
"#;

/// The vehicle of {@link planTrailer}: truck wheelbase `d0` and hitch-to-trailer-axle distance
/// `d1` (m; the hitch is at the truck's rear-axle midpoint), optional steering limit (rad).
#[derive(Deserialize, Tsify)]
#[serde(rename_all = "camelCase", deny_unknown_fields)]
#[tsify(rename = "TrailerTruck")]
struct TruckOptions {
    d0: f64,
    d1: f64,
    #[serde(default)]
    #[tsify(optional)]
    max_steer: Option<f64>,
}

/// A configuration at rest: trailer-axle midpoint (x, y), truck heading `theta0`, trailer
/// heading `theta1`, steering angle `delta` (rad, default 0). |theta0 − theta1| and |delta|
/// must stay below π/2.
#[derive(Deserialize, Tsify)]
#[serde(deny_unknown_fields)]
#[tsify(rename = "TrailerConfig")]
struct ConfigOptions {
    x: f64,
    y: f64,
    theta0: f64,
    theta1: f64,
    #[serde(default)]
    #[tsify(optional)]
    delta: f64,
}

impl From<ConfigOptions> for Configuration {
    fn from(c: ConfigOptions) -> Self {
        Configuration { x: c.x, y: c.y, theta0: c.theta0, theta1: c.theta1, delta: c.delta }
    }
}

/// The free shaping parameters: κ̈ (1/m³) at the start and goal, and η1 … η8 (or η1, η2).
#[derive(Deserialize, Tsify)]
#[serde(rename_all = "camelCase", deny_unknown_fields)]
#[tsify(rename = "TrailerParams")]
struct ParamsOptions {
    ddkappa_a: f64,
    ddkappa_b: f64,
    #[tsify(type = "number[] | Float64Array")]
    eta: Vec<f64>,
}

/// Options of {@link planTrailer}.
#[derive(Deserialize, Tsify)]
#[serde(rename_all = "camelCase", deny_unknown_fields)]
struct TrailerOptions {
    #[tsify(type = "TrailerTruck")]
    truck: TruckOptions,
    #[tsify(type = "TrailerConfig")]
    start: ConfigOptions,
    #[tsify(type = "TrailerConfig")]
    goal: ConfigOptions,
    /// Weights λ1 of δ_max (rad) and λ2 of the length (m) in J = λ1 δ_max + λ2 s_f; default
    /// { steer: 1, length: 0 }.
    #[serde(default)]
    #[tsify(optional, type = "{ steer: number; length: number }")]
    objective: Option<Objective>,
    /// "simple": optimise κ̈A, κ̈B, η1, η2 (η3…η8 = 0; thesis (2.86)/(2.88)); "full": all ten
    /// ((2.84)/(2.87)). Default "simple".
    #[serde(default)]
    #[tsify(optional, type = "\"simple\" | \"full\"")]
    parameters: ParamSet,
    /// "forward": the truck pulls the trailer (default); "backward": it pushes it.
    #[serde(default)]
    #[tsify(optional, type = "\"forward\" | \"backward\"")]
    direction: Direction,
    /// true: minimise J (from `params` if given, else from κ̈ = 0, η = (d, d, 0…)); false:
    /// evaluate `params`. Default false.
    #[serde(default)]
    #[tsify(optional)]
    optimize: bool,
    #[serde(default)]
    #[tsify(optional, type = "TrailerParams")]
    params: Option<ParamsOptions>,
    /// Samples of the result, uniform in arc length, 2 … 1e5 (default 300).
    #[serde(default = "default_samples")]
    #[tsify(optional)]
    samples: usize,
    /// Optimiser budget in cost evaluations (default 4000 simple, 30000 full; at most 30000).
    #[serde(default)]
    #[tsify(optional)]
    max_evaluations: Option<usize>,
    /// Also integrate the model open-loop with the computed inputs and report the drift
    /// (default false).
    #[serde(default)]
    #[tsify(optional)]
    simulate: bool,
    /// Obstacles: simple polygons [[x, y], …] (≥ 3 vertices; non-convex ones are split into
    /// convex pieces), numbered from 1 in messages. The optimiser keeps the truck and trailer
    /// bodies clear of them (by `margin`).
    #[serde(default)]
    #[tsify(optional, type = "[number, number][][]")]
    obstacles: Vec<Vec<[f64; 2]>>,
    /// The body rectangles (m), each field optional: default width 2.2; trailer from 1.4 behind
    /// its axle to max(0.6, d1 − 1.2) ahead of it; truck from 0.9 behind the hitch to 1.1 ahead
    /// of its front axle.
    #[serde(default)]
    #[tsify(optional, type = "TrailerBody")]
    body: Option<BodyOptions>,
    /// Clearance (m) the optimiser aims for between the bodies and the obstacles (default 0.1).
    #[serde(default)]
    #[tsify(optional)]
    margin: Option<f64>,
}

/// Body dimensions of {@link TrailerOptions.body} (m).
#[derive(Deserialize, Default, Tsify)]
#[serde(rename_all = "camelCase", deny_unknown_fields)]
#[tsify(rename = "TrailerBody")]
struct BodyOptions {
    #[tsify(optional)]
    width: Option<f64>,
    #[tsify(optional)]
    trailer_rear: Option<f64>,
    #[tsify(optional)]
    trailer_front: Option<f64>,
    #[tsify(optional)]
    truck_rear: Option<f64>,
    #[tsify(optional)]
    truck_front: Option<f64>,
}

fn default_samples() -> usize {
    300
}

fn to_params(p: ParamsOptions) -> Result<Params, JsValue> {
    let mut eta = [0.0; 8];
    match p.eta.len() {
        2 | 8 => eta[..p.eta.len()].copy_from_slice(&p.eta),
        n => {
            return Err(js_error(&crate::Error::invalid(format!(
                "params.eta must hold 8 values η1 … η8 (or just η1, η2), got {n}"
            ))))
        }
    }
    Ok(Params { ddkappa_a: p.ddkappa_a, ddkappa_b: p.ddkappa_b, eta })
}

/// Plan a trailer path between two truck-and-trailer configurations at rest: an η⁴-spline for
/// the trailer axle, inverted into headings, hitch angle and steering (Lini 2012, §2.2), and
/// optionally optimised for the least maximum steering angle (and length).
///
/// ```js
/// // Thesis problem (2.86): minimise max |δ| over κ̈A, κ̈B, η1, η2.
/// const r = planTrailer({
///   truck: { d0: 3, d1: 4 },
///   start: { x: 18, y: 3, theta0: Math.PI / 2, theta1: 3 * Math.PI / 4, delta: Math.PI / 12 },
///   goal: { x: 0, y: 0, theta0: Math.PI, theta1: Math.PI, delta: 0 },
///   objective: { steer: 1, length: 0 }, parameters: "simple", optimize: true,
/// });
/// r.deltaMax; // ≈ 0.7294 (the thesis reports 0.7309)
/// ```
/// With `obstacles` the optimiser keeps the truck and trailer bodies clear of them; the result
/// reports `clearance` and `collides` from a dense check, and a path that still overlaps an
/// obstacle carries a warning naming it ("the trailer hits obstacle 1 at s = 9.87 m …").
///
/// Throws an `Error` with a readable message on bad input (non-positive d0, a jack-knifed
/// configuration, |δ| ≥ π/2, a path with a cusp, …); `err.kind` tells invalid input from an
/// infeasible request.
#[wasm_bindgen(js_name = planTrailer, unchecked_return_type = "TrailerResult")]
pub fn plan_trailer(#[wasm_bindgen(unchecked_param_type = "TrailerOptions")] options: JsValue) -> Result<JsValue, JsValue> {
    let o: TrailerOptions = parse(options)?;
    let problem = TrailerProblem {
        truck: Truck { d0: o.truck.d0, d1: o.truck.d1 },
        start: o.start.into(),
        goal: o.goal.into(),
        direction: o.direction,
        objective: o.objective.unwrap_or(Objective::STEER),
        params: o.parameters,
        max_steer: o.truck.max_steer,
    };
    let params = o.params.map(to_params).transpose()?;
    let settings = o.max_evaluations.map(|n| Settings { max_evaluations: n, ..Settings::for_params(o.parameters) });
    let body = o.body.map(|b| BodyOverrides {
        width: b.width,
        trailer_rear: b.trailer_rear,
        trailer_front: b.trailer_front,
        truck_rear: b.truck_rear,
        truck_front: b.truck_front,
    });
    let req = Request {
        plan: PlanRequest { problem, optimize: o.optimize, params, samples: o.samples, settings },
        scene: SceneSpec { obstacles: o.obstacles, body, margin: o.margin },
        simulate: o.simulate,
    };
    Ok(result(&plan_request(&req)?))
}

fn result(r: &Outcome) -> JsValue {
    let (plan, e, sm) = (&r.plan, &r.plan.evaluation, &r.plan.samples);
    let end = |d: &crate::eta::EndpointData| {
        Obj::new().num("theta", d.theta).num("kappa", d.kappa).num("dkappa", d.dkappa).num("ddkappa", d.ddkappa)
    };
    let mut out = Obj::new()
        .num("deltaMax", e.delta_max)
        .num("length", e.length)
        .num("cost", e.cost)
        .num("sAtMax", r.s_at_max)
        .bool("withinLimit", e.within_limit)
        .obj(
            "params",
            Obj::new().num("ddkappaA", plan.params.ddkappa_a).num("ddkappaB", plan.params.ddkappa_b).f64s("eta", &plan.params.eta),
        )
        .f64s("s", &sm.s)
        .f64s("x", &sm.x)
        .f64s("y", &sm.y)
        .f64s("theta1", &sm.theta1)
        .f64s("x0", &sm.x0)
        .f64s("y0", &sm.y0)
        .f64s("theta0", &sm.theta0)
        .f64s("delta", &sm.delta)
        .f64s("phi", &sm.phi)
        .f64s("ddelta", &sm.ddelta_ds)
        .f64s("speedRatio", &sm.speed_ratio)
        .f64s("kappa", &sm.kappa)
        .f64s("dkappa", &sm.dkappa)
        .f64s("ddkappa", &sm.ddkappa)
        .obj("ends", Obj::new().obj("start", end(&plan.start)).obj("goal", end(&plan.end)));
    if let Some(rep) = &plan.report {
        out = out.obj(
            "optimizer",
            Obj::new()
                .num("evaluations", rep.evaluations as f64)
                .num("runs", rep.runs as f64)
                .bool("converged", rep.converged)
                .num("startCost", rep.start_cost)
                .num("cost", rep.cost),
        );
    }
    if let Some(sim) = &r.simulation {
        out = out.obj(
            "simulation",
            Obj::new()
                .num("maxDrift", sim.max_drift)
                .num("finalDrift", sim.final_drift)
                .num("maxHeadingDrift", sim.max_heading_drift)
                .num("duration", sim.duration)
                .f64s("x", &sim.x)
                .f64s("y", &sim.y),
        );
    }
    match (&plan.clearance, &r.hits) {
        (Some(c), Some((truck, trailer))) => {
            out = out.num("clearance", c.clearance).bool("collides", c.collides);
            if let Some((s, k, body)) = c.first_hit {
                out = out.obj("collision", Obj::new().num("obstacle", (k + 1) as f64).num("s", s).str("body", body.name()));
            }
            let bytes = |f: &[bool]| js_sys::Uint8Array::from(f.iter().map(|&b| u8::from(b)).collect::<Vec<u8>>().as_slice());
            out = out.obj("hits", Obj::new().val("truck", &bytes(truck).into()).val("trailer", &bytes(trailer).into()));
        }
        _ => out = out.val("clearance", &JsValue::NULL).bool("collides", false),
    }
    out.strs("warnings", &r.warnings).build()
}
