//! One call of the trailer planner with everything a page asks for: the plan, optionally among
//! obstacles, optionally checked by an open-loop simulation, with the warnings a person should
//! read. The binding (`planTrailer`) only converts to and from this.

use super::{plan_in, simulate, BodyDims, Direction, Plan, Request, Simulation, TrailerScene, DEFAULT_MARGIN};
use crate::error::Result;

/// Body dimensions given by the caller; each missing one takes [`BodyDims::default_for`].
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct BodyOverrides {
    /// Width of both bodies (m).
    pub width: Option<f64>,
    /// Trailer box length behind the trailer axle (m).
    pub trailer_rear: Option<f64>,
    /// Trailer box length ahead of the trailer axle (m).
    pub trailer_front: Option<f64>,
    /// Truck box length behind the hitch (m).
    pub truck_rear: Option<f64>,
    /// Truck box length ahead of the truck's front axle (m).
    pub truck_front: Option<f64>,
}

/// The obstacle scene of a request. With no obstacles, no margin and no body the request is
/// planned without a scene (no clearance is computed).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct SceneSpec {
    /// Convex polygons, each a list of (x, y) vertices (m).
    pub obstacles: Vec<Vec<[f64; 2]>>,
    /// `None`: the defaults, and no scene unless there are obstacles or a margin.
    pub body: Option<BodyOverrides>,
    /// Clearance kept from the obstacles by the optimiser (m), default [`DEFAULT_MARGIN`].
    pub margin: Option<f64>,
}

/// A planning request as the playground makes it.
#[derive(Debug, Clone, PartialEq)]
pub struct SceneRequest {
    /// The problem and what to do with it.
    pub plan: Request,
    /// Obstacles, bodies and margin.
    pub scene: SceneSpec,
    /// Also drive the model open loop with the computed inputs and report the drift.
    pub simulate: bool,
}

/// The result of [`plan_scene`].
#[derive(Debug, Clone, PartialEq)]
pub struct ScenePlan {
    /// The planned path and its inversion.
    pub plan: Plan,
    /// Trailer arc length (m) where |δ| is largest.
    pub s_at_max: f64,
    /// With [`SceneRequest::simulate`].
    pub simulation: Option<Simulation>,
    /// With a scene: per result sample, whether the truck / the trailer body overlaps an obstacle.
    pub hits: Option<(Vec<bool>, Vec<bool>)>,
    /// Remarks for a person: the steering limit exceeded, pushing is unstable, the optimiser
    /// stopped at its budget, a body hits an obstacle.
    pub warnings: Vec<String>,
}

/// Mean speed (m/s) and RK4 step (s) of the open-loop check (spec §7 item 20); the step grows
/// only for paths over 130 m, so that the check stays below [`MAX_SIMULATION_STEPS`].
const SIMULATION_SPEED: f64 = 1.0 / 1.5;
const SIMULATION_DT: f64 = 0.01;
const MAX_SIMULATION_STEPS: f64 = 20_000.0;

/// Plan (evaluate or optimise) a trailer path, among the request's obstacles, and collect what
/// a person should know about it.
pub fn plan_scene(req: &SceneRequest) -> Result<ScenePlan> {
    let problem = &req.plan.problem;
    let scene = scene(req)?;
    let plan = plan_in(&req.plan, scene.as_ref())?;
    let e = &plan.evaluation;
    let mut warnings = Vec::new();
    if let (false, Some(m)) = (e.within_limit, problem.max_steer) {
        warnings.push(format!(
            "the largest steering angle {:.4} rad ({:.1}°) exceeds the limit {:.4} rad ({:.1}°)",
            e.delta_max,
            e.delta_max.to_degrees(),
            m,
            m.to_degrees()
        ));
    }
    if problem.direction == Direction::Backward {
        warnings.push(
            "pushing a trailer is open-loop unstable: the computed inputs track the path exactly only without disturbances".to_string(),
        );
    }
    if let Some(r) = plan.report.as_ref().filter(|r| !r.converged) {
        warnings.push(format!(
            "the optimiser stopped at its budget of {} evaluations; running it again continues from here",
            r.evaluations
        ));
    }
    let spline = problem.spline(&plan.params)?;
    let s_at_max = spline.s_at(e.u_at_max);
    let simulation = if req.simulate {
        let duration = (e.length / SIMULATION_SPEED).max(1.0);
        let dt = (duration / MAX_SIMULATION_STEPS).max(SIMULATION_DT);
        Some(simulate(&spline, &problem.truck, problem.direction, duration, dt)?)
    } else {
        None
    };
    let hits = match (&plan.clearance, &scene) {
        (Some(c), Some(sc)) => {
            if let Some(m) = c.message() {
                warnings.push(m);
            }
            Some(sc.flags(&plan.samples))
        }
        _ => None,
    };
    Ok(ScenePlan { plan, s_at_max, simulation, hits, warnings })
}

fn scene(req: &SceneRequest) -> Result<Option<TrailerScene>> {
    let s = &req.scene;
    if s.obstacles.is_empty() && s.margin.is_none() && s.body.is_none() {
        return Ok(None);
    }
    let truck = &req.plan.problem.truck;
    let d = BodyDims::default_for(truck);
    let b = s.body.unwrap_or_default();
    let dims = BodyDims {
        width: b.width.unwrap_or(d.width),
        trailer_rear: b.trailer_rear.unwrap_or(d.trailer_rear),
        trailer_front: b.trailer_front.unwrap_or(d.trailer_front),
        truck_rear: b.truck_rear.unwrap_or(d.truck_rear),
        truck_front: b.truck_front.unwrap_or(d.truck_front),
    };
    Ok(Some(TrailerScene::new(&s.obstacles, dims, truck, s.margin.unwrap_or(DEFAULT_MARGIN))?))
}
