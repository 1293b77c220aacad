//! Truck and trailer: η⁴-spline trailer paths, flatness-based steering, optimised paths
//! (spec `shared/spec/ch2_eta_splines_parking_trailer.md` §1.2, §6; thesis §2.2).
//!
//! The trailer-axle midpoint is a flat output of the on-axle-hitched truck and trailer: any G⁴
//! path for it (an η⁴-spline between two configurations at rest) determines the headings, the
//! truck speed and a C¹ steering angle ([`inversion`]). The thesis shapes the path to minimise
//! the largest steering angle, optionally with the length ([`mod@optimize`]); an open-loop
//! simulation of the model checks the inversion ([`mod@simulate`]).
//!
//! **Erratum followed** (spec §0 item 1): the thesis prints the initial configuration as
//! (θ0, θ1) = (3π/4, π/2); the reading that matches its own κ_A = −0.25, κ̇_A = 0.1882 and all
//! four reported optima is trailer θ1 = 3π/4, truck θ0 = π/2 ([`Configuration::THESIS_START`]).
//!
//! ```
//! use kinolab::trailer::{ThesisProblem, REPORT_GRID};
//! let problem = ThesisProblem::P286.problem();
//! let e = problem.evaluate(&ThesisProblem::P286.reported(), REPORT_GRID).unwrap();
//! assert!((e.delta_max - 0.7314).abs() < 5e-4);
//! assert!((e.length - 24.200).abs() < 0.01);
//! ```
//!
//! Files: `model.rs` (vehicle, configurations, (2.15), end data (2.18)–(2.19)), `inversion.rs`
//! (flat-output inversion forward and backward), `problem.rs` (parameters, δ_max and s_f, the
//! thesis problems), `optimize.rs` (Nelder–Mead on scaled variables), `simulate.rs` (RK4 check).

pub mod inversion;
pub mod model;
pub mod obstacles;
pub mod optimize;
pub mod problem;
pub mod request;
pub mod simulate;

pub use inversion::{invert, invert_point, steering_tan, Inverse, TrailerSamples};
pub use model::{path_curvature, Configuration, Direction, TrailerState, Truck};
pub use obstacles::{BodyDims, BodyPart, Clearance, TrailerScene, DEFAULT_MARGIN};
pub use optimize::{optimize, optimize_in, Report, Settings, MAX_EVALUATIONS};
pub use problem::{Evaluation, Objective, ParamSet, Params, ThesisProblem, TrailerProblem, OPT_GRID, REPORT_GRID};
pub use request::{plan_scene, BodyOverrides, ScenePlan, SceneRequest, SceneSpec};
pub use simulate::{simulate, Simulation};

use crate::error::{check, Result};
use crate::eta::{EndpointData, MAX_SAMPLES};

/// A planning request: the problem, and either parameters to evaluate or a request to optimise
/// (from `params` if given, else from the naive start).
#[derive(Debug, Clone, PartialEq)]
pub struct Request {
    /// The vehicle, the two configurations, the direction and the objective.
    pub problem: TrailerProblem,
    /// Optimise the η parameters (`true`) or only evaluate `params` (`false`).
    pub optimize: bool,
    /// The path parameters to evaluate, or the optimiser's start (`None`: the naive start).
    pub params: Option<Params>,
    /// Samples of the result, uniform in arc length.
    pub samples: usize,
    /// Optimiser budget (defaults per parameter set).
    pub settings: Option<Settings>,
}

/// A planned trailer path with its inversion.
#[derive(Debug, Clone, PartialEq)]
pub struct Plan {
    /// The path parameters of the result (given or optimised).
    pub params: Params,
    /// δ_max, s_f and the objective value of `params`.
    pub evaluation: Evaluation,
    /// The end data of the trailer path (κ, κ̇ computed from the configurations).
    pub start: EndpointData,
    /// The end data of the trailer path at the goal.
    pub end: EndpointData,
    /// The trailer-path samples with the inversion: headings, truck speed, steering.
    pub samples: TrailerSamples,
    /// Present when the request optimised.
    pub report: Option<Report>,
    /// Present with a scene ([`plan_in`]): the dense collision check of the bodies along the
    /// path ([`TrailerScene::verify`] on ≥ 4001 samples, ≤ 2 cm apart up to 2 km).
    pub clearance: Option<Clearance>,
}

/// Evaluate or optimise, then invert the resulting trailer path.
pub fn plan(req: &Request) -> Result<Plan> {
    plan_in(req, None)
}

/// As [`plan`], among obstacles: the optimiser penalises collisions, and the result carries
/// the dense collision check ([`Plan::clearance`]). A path that still collides is returned
/// (so that it can be shown), with `clearance.collides` set and
/// [`Clearance::message`] naming the obstacle and where along the path it is hit.
pub fn plan_in(req: &Request, scene: Option<&TrailerScene>) -> Result<Plan> {
    let problem = &req.problem;
    problem.validate()?;
    check::count("samples", req.samples, 2, MAX_SAMPLES)?;
    let (params, report) = if req.optimize {
        let settings = req.settings.unwrap_or_else(|| Settings::for_params(problem.params));
        let (p, r) = optimize_in(problem, scene, req.params, settings)?;
        (p, Some(r))
    } else {
        (req.params.unwrap_or_else(|| problem.naive_params()), None)
    };
    let evaluation = problem.evaluate(&params, REPORT_GRID)?;
    let spline = problem.spline(&params)?;
    let samples = invert(&spline, &problem.truck, problem.direction, req.samples)?;
    let clearance = match scene {
        Some(sc) => {
            let dense = invert(&spline, &problem.truck, problem.direction, TrailerScene::verify_samples(evaluation.length))?;
            Some(sc.verify(&dense))
        }
        None => None,
    };
    Ok(Plan { params, evaluation, start: *spline.start(), end: *spline.end(), samples, report, clearance })
}
