//! `planTrailer`.

use super::to_js::{to_js, Flags, Samples};
use super::{js_error, parse};
use crate::trailer::request::{plan_scene, BodyOverrides, ScenePlan, SceneRequest, SceneSpec};
use crate::trailer::{Configuration, Direction, Objective, ParamSet, Params, Request, Settings, TrailerProblem, Truck};
use serde::{Deserialize, Serialize};
use tsify::Tsify;
use wasm_bindgen::prelude::*;

/// The vehicle of {@link planTrailer}: truck wheelbase `d0` and hitch-to-trailer-axle distance
/// `d1` (m; the hitch is at the truck's rear-axle midpoint), optional steering limit (rad).
#[derive(Deserialize, Tsify)]
#[serde(rename_all = "camelCase", deny_unknown_fields)]
struct TrailerTruck {
    d0: f64, d1: f64,
    #[tsify(optional)]
    max_steer: Option<f64>,
}

/// A configuration at rest: trailer-axle midpoint (x, y), truck heading `theta0`, trailer
/// heading `theta1`, steering angle `delta` (rad, default 0). |theta0 − theta1| and |delta|
/// must stay below π/2.
#[derive(Deserialize, Tsify)]
#[serde(deny_unknown_fields)]
struct TrailerConfig {
    x: f64, y: f64, theta0: f64, theta1: f64,
    #[serde(default)]
    delta: f64,
}

impl From<TrailerConfig> for Configuration {
    fn from(c: TrailerConfig) -> Self {
        Configuration { x: c.x, y: c.y, theta0: c.theta0, theta1: c.theta1, delta: c.delta }
    }
}

/// The free shaping parameters: κ̈ (1/m³) at the start and goal, and η1 … η8 (or η1, η2).
#[derive(Deserialize, Tsify)]
#[serde(rename_all = "camelCase", deny_unknown_fields)]
struct TrailerParams {
    ddkappa_a: f64, ddkappa_b: f64,
    #[tsify(type = "number[] | Float64Array")]
    eta: Vec<f64>,
}

/// Options of {@link planTrailer}.
#[derive(Deserialize, Tsify)]
#[serde(rename_all = "camelCase", deny_unknown_fields)]
struct TrailerOptions {
    truck: TrailerTruck,
    start: TrailerConfig, goal: TrailerConfig,
    /// Weights λ1 of δ_max (rad) and λ2 of the length (m) in J = λ1 δ_max + λ2 s_f; default
    /// { steer: 1, length: 0 }.
    #[tsify(optional, type = "{ steer: number; length: number }")]
    objective: Option<Objective>,
    /// "simple": optimise κ̈A, κ̈B, η1, η2 (η3…η8 = 0; thesis (2.86)/(2.88)); "full": all ten
    /// ((2.84)/(2.87)). Default "simple".
    #[serde(default)]
    #[tsify(type = "\"simple\" | \"full\"")]
    parameters: ParamSet,
    /// "forward": the truck pulls the trailer (default); "backward": it pushes it.
    #[serde(default)]
    #[tsify(type = "\"forward\" | \"backward\"")]
    direction: Direction,
    /// true: minimise J (from `params` if given, else from κ̈ = 0, η = (d, d, 0…)); false:
    /// evaluate `params`. Default false.
    #[serde(default)]
    optimize: bool,
    #[tsify(optional)]
    params: Option<TrailerParams>,
    /// Samples of the result, uniform in arc length, 2 … 1e5 (default 300).
    #[serde(default = "default_samples")]
    samples: usize,
    /// Optimiser budget in cost evaluations (default 4000 simple, 30000 full; at most 30000).
    #[tsify(optional)]
    max_evaluations: Option<usize>,
    /// Also integrate the model open-loop with the computed inputs and report the drift
    /// (default false).
    #[serde(default)]
    simulate: bool,
    /// Obstacles: simple polygons [[x, y], …] (≥ 3 vertices; non-convex ones are split into
    /// convex pieces), numbered from 1 in messages. The optimiser keeps the truck and trailer
    /// bodies clear of them (by `margin`).
    #[serde(default)]
    obstacles: Vec<Vec<[f64; 2]>>,
    /// The body rectangles (m), each field optional: default width 2.2; trailer from 1.4 behind
    /// its axle to max(0.6, d1 − 1.2) ahead of it; truck from 0.9 behind the hitch to 1.1 ahead
    /// of its front axle.
    #[tsify(optional)]
    body: Option<TrailerBody>,
    /// Clearance (m) the optimiser aims for between the bodies and the obstacles (default 0.1).
    #[tsify(optional)]
    margin: Option<f64>,
}

/// Body dimensions of {@link TrailerOptions.body} (m).
#[derive(Deserialize, Default, Tsify)]
#[serde(rename_all = "camelCase", deny_unknown_fields)]
struct TrailerBody {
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

fn to_params(p: TrailerParams) -> Result<Params, JsValue> {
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
        start: o.start.into(), goal: o.goal.into(),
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
    let req = SceneRequest {
        plan: Request { problem, optimize: o.optimize, params, samples: o.samples, settings },
        scene: SceneSpec { obstacles: o.obstacles, body, margin: o.margin },
        simulate: o.simulate,
    };
    result(&plan_scene(&req)?)
}

/// Path data at one end.
#[derive(Serialize, Tsify)]
struct TrailerEnd {
    theta: f64, kappa: f64, dkappa: f64, ddkappa: f64,
}

impl From<&crate::eta::EndpointData> for TrailerEnd {
    fn from(d: &crate::eta::EndpointData) -> Self {
        TrailerEnd { theta: d.theta, kappa: d.kappa, dkappa: d.dkappa, ddkappa: d.ddkappa }
    }
}

/// The path's end data.
#[derive(Serialize, Tsify)]
struct TrailerEnds {
    start: TrailerEnd, goal: TrailerEnd,
}

/// The parameters used (optimised or given); eta has 8 entries.
#[derive(Serialize, Tsify)]
#[serde(rename_all = "camelCase")]
struct TrailerParamsUsed {
    ddkappa_a: f64, ddkappa_b: f64,
    eta: Samples,
}

/// The optimiser's report.
#[derive(Serialize, Tsify)]
#[serde(rename_all = "camelCase")]
struct TrailerOptimizerReport {
    evaluations: usize, runs: usize,
    converged: bool,
    start_cost: f64, cost: f64,
}

/// Drift of the open-loop simulation from the plan (m), and the simulated trailer path (RK4,
/// steps of 0.01 s, at most 20 000 steps; trailer speed 6 s_f τ(1 − τ)/T over T = 1.5 s/m × s_f).
#[derive(Serialize, Tsify)]
#[serde(rename_all = "camelCase")]
struct TrailerSimulation {
    max_drift: f64, final_drift: f64, max_heading_drift: f64, duration: f64,
    x: Samples, y: Samples,
}

/// The first overlap along the path: obstacle number (from 1), trailer arc length s (m) and
/// which body.
#[derive(Serialize, Tsify)]
struct TrailerCollision {
    obstacle: usize,
    s: f64,
    #[tsify(type = "\"truck\" | \"trailer\"")]
    body: &'static str,
}

/// Per result sample, 1 where the truck / trailer body overlaps an obstacle.
#[derive(Serialize, Tsify)]
struct TrailerHits {
    truck: Flags, trailer: Flags,
}

/// A planned trailer path and its flat-output inversion, sampled uniformly in arc length.
#[derive(Serialize, Tsify)]
#[serde(rename_all = "camelCase")]
struct TrailerResult {
    /// max |δ(s)| (rad), on a fine grid with refined maxima.
    delta_max: f64,
    /// Trailer path length s_f (m).
    length: f64,
    /// J = λ1 δ_max + λ2 s_f.
    cost: f64,
    /// Where |δ| is largest: arc length (m).
    s_at_max: f64,
    /// δ_max ≤ maxSteer (true without a limit).
    within_limit: bool,
    params: TrailerParamsUsed,
    /// Arc length along the trailer path (m).
    s: Samples,
    /// Trailer-axle midpoint.
    x: Samples, y: Samples,
    /// Trailer heading θ1 (rad, continuous).
    theta1: Samples,
    /// Truck rear-axle midpoint (the hitch).
    x0: Samples, y0: Samples,
    /// Truck heading θ0 (rad, continuous).
    theta0: Samples,
    /// Steering angle δ (rad).
    delta: Samples,
    /// Hitch angle φ = θ0 − θ1 (rad).
    phi: Samples,
    /// dδ/ds (rad/m).
    ddelta: Samples,
    /// Truck speed per unit trailer speed (signed).
    speed_ratio: Samples,
    /// Trailer-path curvature κ in the direction of travel (1/m).
    kappa: Samples,
    /// dκ/ds (1/m²).
    dkappa: Samples,
    /// d²κ/ds² (1/m³).
    ddkappa: Samples,
    /// The path's end data computed from the configurations (κ, κ̇ from φ and δ; κ̈ = the parameter).
    ends: TrailerEnds,
    /// Present when `optimize` was true.
    #[serde(skip_serializing_if = "Option::is_none")]
    #[tsify(optional)]
    optimizer: Option<TrailerOptimizerReport>,
    /// Present when `simulate` was true.
    #[serde(skip_serializing_if = "Option::is_none")]
    #[tsify(optional)]
    simulation: Option<TrailerSimulation>,
    /// Smallest signed gap (m) between the truck or trailer body and an obstacle along the path,
    /// checked on ≥ 4001 samples ≤ 2 cm apart (on paths up to 2 km); negative: the deepest
    /// overlap. `null` without obstacles (nothing to be clear of).
    clearance: Option<f64>,
    /// A body overlaps an obstacle somewhere along the path (then `collision` says where, and
    /// `warnings` too).
    collides: bool,
    /// The first overlap along the path.
    #[serde(skip_serializing_if = "Option::is_none")]
    #[tsify(optional)]
    collision: Option<TrailerCollision>,
    /// Present with obstacles.
    #[serde(skip_serializing_if = "Option::is_none")]
    #[tsify(optional)]
    hits: Option<TrailerHits>,
    warnings: Vec<String>,
}

fn result(r: &ScenePlan) -> Result<JsValue, JsValue> {
    let (plan, e, sm) = (&r.plan, &r.plan.evaluation, &r.plan.samples);
    let checked = plan.clearance.as_ref().zip(r.hits.as_ref());
    to_js(&TrailerResult {
        delta_max: e.delta_max,
        length: e.length,
        cost: e.cost,
        s_at_max: r.s_at_max,
        within_limit: e.within_limit,
        params: TrailerParamsUsed {
            ddkappa_a: plan.params.ddkappa_a,
            ddkappa_b: plan.params.ddkappa_b,
            eta: plan.params.eta.as_slice().into(),
        },
        s: sm.s.as_slice().into(),
        x: sm.x.as_slice().into(),
        y: sm.y.as_slice().into(),
        theta1: sm.theta1.as_slice().into(),
        x0: sm.x0.as_slice().into(),
        y0: sm.y0.as_slice().into(),
        theta0: sm.theta0.as_slice().into(),
        delta: sm.delta.as_slice().into(),
        phi: sm.phi.as_slice().into(),
        ddelta: sm.ddelta_ds.as_slice().into(),
        speed_ratio: sm.speed_ratio.as_slice().into(),
        kappa: sm.kappa.as_slice().into(),
        dkappa: sm.dkappa.as_slice().into(),
        ddkappa: sm.ddkappa.as_slice().into(),
        ends: TrailerEnds { start: (&plan.start).into(), goal: (&plan.end).into() },
        optimizer: plan.report.as_ref().map(|rep| TrailerOptimizerReport {
            evaluations: rep.evaluations,
            runs: rep.runs,
            converged: rep.converged,
            start_cost: rep.start_cost,
            cost: rep.cost,
        }),
        simulation: r.simulation.as_ref().map(|sim| TrailerSimulation {
            max_drift: sim.max_drift,
            final_drift: sim.final_drift,
            max_heading_drift: sim.max_heading_drift,
            duration: sim.duration,
            x: sim.x.as_slice().into(),
            y: sim.y.as_slice().into(),
        }),
        clearance: checked.map(|(c, _)| c.clearance),
        collides: checked.is_some_and(|(c, _)| c.collides),
        collision: checked
            .and_then(|(c, _)| c.first_hit)
            .map(|(s, k, body)| TrailerCollision { obstacle: k + 1, s, body: body.name() }),
        hits: checked.map(|(_, (truck, trailer))| TrailerHits { truck: truck.as_slice().into(), trailer: trailer.as_slice().into() }),
        warnings: r.warnings.clone(),
    })
}
