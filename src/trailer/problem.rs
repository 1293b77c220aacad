//! The trailer path-planning problem of the thesis (spec ch2 §6): an η⁴-spline for the trailer
//! between two configurations at rest, shaped by the free parameters (κ̈_A, κ̈_B, η), judged by
//! the largest steering angle δ_max = max_s |δ(s)| and the path length s_f.

use super::inversion::steering_tan;
use super::model::{Configuration, Direction, Truck};
use super::obstacles::TrailerScene;
use crate::error::{check, Error, Result};
use crate::eta::taylor::TwoSidedTaylor;
use crate::eta::{curvature, EndpointData, EtaSpline};
use crate::path::Path;
use serde::{Deserialize, Serialize};
use std::f64::consts::FRAC_PI_2;

/// The free shaping parameters: κ̈ at both ends (free because the vehicle is at rest there) and
/// η₁ … η₈ of the η⁴-spline.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Params {
    /// κ̈_A = d²κ/ds² of the trailer path at the start (1/m³).
    pub ddkappa_a: f64,
    /// κ̈_B = d²κ/ds² of the trailer path at the goal (1/m³).
    pub ddkappa_b: f64,
    /// η₁ … η₈ of the η⁴-spline (m; odd indices shape the start, even the goal; spec ch2 §2).
    pub eta: [f64; 8],
}

impl Params {
    /// (κ̈_A, κ̈_B, η₁, η₂) with η₃ … η₈ = 0.
    pub const fn simple(ddkappa_a: f64, ddkappa_b: f64, eta1: f64, eta2: f64) -> Self {
        Self { ddkappa_a, ddkappa_b, eta: [eta1, eta2, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0] }
    }
}

/// Which parameters an optimisation varies.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum ParamSet {
    /// κ̈_A, κ̈_B, η₁, η₂ (η₃ … η₈ = 0): the thesis' "heuristic" problems (2.86), (2.88).
    #[default]
    Simple,
    /// All ten: problems (2.84), (2.87).
    Full,
}

/// The weights of J = λ₁ δ_max + λ₂ s_f (δ_max in rad, s_f in m).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Objective {
    /// λ₁: the weight of δ_max (rad), ≥ 0.
    pub steer: f64,
    /// λ₂: the weight of the path length s_f (m), ≥ 0.
    pub length: f64,
}

impl Objective {
    /// λ = (1, 0): minimise δ_max alone, the objective of (2.84) and (2.86).
    pub const STEER: Objective = Objective { steer: 1.0, length: 0.0 };
    /// λ = (0.95, 0.05), the weights of (2.87) and (2.88).
    pub const THESIS_WEIGHTED: Objective = Objective { steer: 0.95, length: 0.05 };
}

/// The thesis' four optimisation problems (2.84), (2.86), (2.87), (2.88).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ThesisProblem {
    /// (2.84): minimise δ_max over all ten parameters.
    P284,
    /// (2.86): minimise δ_max over κ̈_A, κ̈_B, η₁, η₂.
    P286,
    /// (2.87): minimise 0.95 δ_max + 0.05 s_f over all ten parameters.
    P287,
    /// (2.88): minimise 0.95 δ_max + 0.05 s_f over κ̈_A, κ̈_B, η₁, η₂.
    P288,
}

impl ThesisProblem {
    /// The four problems in the thesis' order.
    pub const ALL: [ThesisProblem; 4] = [ThesisProblem::P284, ThesisProblem::P286, ThesisProblem::P287, ThesisProblem::P288];

    /// The thesis' equation number, e.g. "(2.86)".
    pub fn name(self) -> &'static str {
        match self {
            ThesisProblem::P284 => "(2.84)",
            ThesisProblem::P286 => "(2.86)",
            ThesisProblem::P287 => "(2.87)",
            ThesisProblem::P288 => "(2.88)",
        }
    }
    /// The problem's objective weights.
    pub fn objective(self) -> Objective {
        match self {
            ThesisProblem::P284 | ThesisProblem::P286 => Objective::STEER,
            ThesisProblem::P287 | ThesisProblem::P288 => Objective::THESIS_WEIGHTED,
        }
    }
    /// The parameters the problem varies.
    pub fn params(self) -> ParamSet {
        match self {
            ThesisProblem::P284 | ThesisProblem::P287 => ParamSet::Full,
            ThesisProblem::P286 | ThesisProblem::P288 => ParamSet::Simple,
        }
    }
    /// The optimum the thesis reports (§2.2.3; spec §6.3 table).
    pub fn reported(self) -> Params {
        match self {
            ThesisProblem::P284 => Params {
                ddkappa_a: -0.0783,
                ddkappa_b: -0.124,
                eta: [35.14, 22.73, 70.40, -0.5326, -1367.0, -17.42, 7013.0, 214.6],
            },
            ThesisProblem::P286 => Params::simple(-0.0353, -0.0825, 30.33, 17.31),
            ThesisProblem::P287 => Params {
                ddkappa_a: -0.0642,
                ddkappa_b: -0.1401,
                eta: [28.14, 23.18, 19.28, 1.054, -737.7, -18.08, 885.3, 346.3],
            },
            ThesisProblem::P288 => Params::simple(-0.0341, -0.1069, 26.05, 15.78),
        }
    }
    /// The thesis example as a problem of this kind.
    pub fn problem(self) -> TrailerProblem {
        TrailerProblem {
            truck: Truck::THESIS,
            start: Configuration::THESIS_START,
            goal: Configuration::THESIS_GOAL,
            direction: Direction::Forward,
            objective: self.objective(),
            params: self.params(),
            max_steer: None,
        }
    }
}

/// Steering samples per spline used inside the optimiser (uniform in u, maxima refined by a
/// parabola through the three samples around each local maximum).
/// (Odd, for Simpson's rule.)
pub const OPT_GRID: usize = 401;
/// Steering samples used to report δ_max.
pub const REPORT_GRID: usize = 4001;

/// A trailer path-planning problem: vehicle, configurations at rest, direction, objective,
/// which parameters vary, and an optional steering bound δM.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TrailerProblem {
    /// The vehicle.
    pub truck: Truck,
    /// The start configuration, at rest.
    pub start: Configuration,
    /// The goal configuration, at rest.
    pub goal: Configuration,
    /// Pulling (forward) or pushing (backward) along the trailer path.
    pub direction: Direction,
    /// The weights of J = λ₁ δ_max + λ₂ s_f.
    pub objective: Objective,
    /// Which parameters the optimiser varies.
    pub params: ParamSet,
    /// δM (rad), 0 < δM < π/2.
    pub max_steer: Option<f64>,
}

/// The quality of one parameter set.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Evaluation {
    /// max |δ(s)| over the path (rad).
    pub delta_max: f64,
    /// The curve parameter where |δ| is largest.
    pub u_at_max: f64,
    /// Trailer path length s_f (m).
    pub length: f64,
    /// λ₁ δ_max + λ₂ s_f.
    pub cost: f64,
    /// Smallest parametric speed |p′(u)| of the spline.
    pub min_speed: f64,
    /// δ_max ≤ δM (true without a bound).
    pub within_limit: bool,
}

impl TrailerProblem {
    /// Check every input; the configurations must be reachable (|φ|, |δ| < π/2).
    pub fn validate(&self) -> Result<()> {
        self.truck.validate()?;
        self.start.validate("start")?;
        self.goal.validate("goal")?;
        let o = self.objective;
        check::non_negative("objective.steer", o.steer)?;
        check::non_negative("objective.length", o.length)?;
        check::bounded("objective.steer", o.steer, 1e6)?;
        check::bounded("objective.length", o.length, 1e6)?;
        if o.steer + o.length <= 0.0 {
            return Err(Error::invalid("the objective weights steer and length must not both be 0"));
        }
        if let Some(m) = self.max_steer {
            check::positive("truck.maxSteer", m)?;
            if m >= FRAC_PI_2 {
                return Err(Error::invalid(format!("truck.maxSteer must be below π/2 = 1.5708 rad (got {})", check::show(m))));
            }
        }
        if self.start.truck_axle(&self.truck).distance(self.goal.truck_axle(&self.truck)) == 0.0
            && (self.start.x, self.start.y) == (self.goal.x, self.goal.y)
        {
            return Err(Error::invalid("the start and goal trailer positions coincide: move one of them"));
        }
        Ok(())
    }

    /// Distance between the trailer-axle positions: the length scale of the problem.
    pub fn chord(&self) -> f64 {
        (self.goal.x - self.start.x).hypot(self.goal.y - self.start.y)
    }

    /// The end data of the trailer path for the free κ̈ values.
    pub fn ends(&self, ddkappa_a: f64, ddkappa_b: f64) -> (EndpointData, EndpointData) {
        (
            self.start.endpoint(&self.truck, self.direction, ddkappa_a),
            self.goal.endpoint(&self.truck, self.direction, ddkappa_b),
        )
    }

    /// The naive start of the optimisation: κ̈ = 0, η = (d, d, 0, …), d the chord.
    pub fn naive_params(&self) -> Params {
        let d = self.chord();
        Params::simple(0.0, 0.0, d, d)
    }

    /// The trailer path for these parameters.
    pub fn spline(&self, p: &Params) -> Result<EtaSpline> {
        check::finite("params.ddkappaA", p.ddkappa_a)?;
        check::finite("params.ddkappaB", p.ddkappa_b)?;
        let (a, b) = self.ends(p.ddkappa_a, p.ddkappa_b);
        EtaSpline::eta4(a, b, &p.eta)
    }

    /// δ_max, s_f and the cost of a parameter set, with δ sampled on `grid` points uniform in u
    /// and each local maximum refined by a parabola. Fails when the path is not regular (a cusp
    /// (the tangent reverses between samples) or turns so sharply that the hitch angle reaches
    /// 90°: a jack-knife).
    pub fn evaluate(&self, p: &Params, grid: usize) -> Result<Evaluation> {
        let sp = self.spline(p)?;
        let scan = scan_steering(&sp, &self.truck, self.direction, grid.max(3));
        if !sp.is_regular() || sp.min_speed() <= 1e-9 * sp.length() || scan.reversal.is_some() {
            let at = scan.reversal.map_or(String::new(), |u| format!(" near s = {:.2} m", sp.s_at(u)));
            return Err(Error::infeasible(format!(
                "the trailer path has a cusp{at} (it reverses its direction): the hitch angle would reach ±90° there (jack-knife); change η or κ̈"
            )));
        }
        if scan.max_d1_kappa > JACKKNIFE_D1_KAPPA {
            return Err(Error::infeasible(format!(
                "the trailer path turns too sharply near s = {:.2} m: the hitch angle reaches 90° (jack-knife); change η or κ̈",
                sp.s_at(scan.u_at_max_kappa)
            )));
        }
        let delta_max = scan.max_tan.atan();
        let length = sp.length();
        let within_limit = self.max_steer.map_or(true, |m| delta_max <= m);
        Ok(Evaluation {
            delta_max,
            u_at_max: scan.u_at_max,
            length,
            cost: self.objective.steer * delta_max + self.objective.length * length,
            min_speed: sp.min_speed(),
            within_limit,
        })
    }

    /// The optimiser's cost: J plus a penalty on exceeding δM; a large value when the
    /// parameters give no usable path.
    ///
    /// Computed on the spline's two-sided Taylor form directly (no arc-length table): δ on [`OPT_GRID`] points
    /// uniform in u with parabolic refinement of the maxima, and s_f by Simpson's rule on the
    /// same points (|p′| is smooth, so the rule is accurate to ~1e-10 relative). This is 5–10×
    /// cheaper than [`TrailerProblem::evaluate`] and agrees with it to the sampling accuracy.
    ///
    /// With a scene, a penalty on the bodies'
    /// penetration below the scene's margin: 100 (λ₁ + λ₂) × (the worst shortfall + the mean
    /// shortfall over every second grid point), in metres. Zero once the path is clear by the
    /// margin, so it leaves obstacle-free optima unchanged.
    pub(crate) fn penalised_cost_in(&self, p: &Params, scene: Option<&TrailerScene>) -> f64 {
        let bad = 1e6;
        let scene = scene.filter(|s| !s.is_empty());
        let (sigma, offset) = match self.direction {
            Direction::Forward => (1.0, 0.0),
            Direction::Backward => (-1.0, std::f64::consts::PI),
        };
        let (mut worst, mut total, mut checked) = (0.0_f64, 0.0, 0usize);
        if !(p.ddkappa_a.is_finite() && p.ddkappa_b.is_finite() && p.eta.iter().all(|e| e.is_finite()))
            || p.eta[0] <= 0.0
            || p.eta[1] <= 0.0
        {
            return bad;
        }
        let (a, b) = self.ends(p.ddkappa_a, p.ddkappa_b);
        let da = a.derivative_vectors(4, [p.eta[0], p.eta[2], p.eta[4], p.eta[6]]);
        let db = b.derivative_vectors(4, [p.eta[1], p.eta[3], p.eta[5], p.eta[7]]);
        let curve = TwoSidedTaylor::new(&da, &db);
        let n = OPT_GRID;
        let h = 1.0 / (n - 1) as f64;
        let mut length = 0.0;
        let mut min_speed = f64::INFINITY;
        let (truck, dir) = (self.truck, self.direction);
        let mut prev = da[1];
        let mut reversed = false;
        let g_max = max_refined(n, h, |i| {
            let d = curve.eval(i as f64 * h, 3);
            reversed |= prev.dot(d[1]) < 0.0;
            prev = d[1];
            let speed = d[1].length();
            min_speed = min_speed.min(speed);
            length += speed * if i == 0 || i == n - 1 { 1.0 } else if i % 2 == 1 { 4.0 } else { 2.0 };
            let (k, dk, _) = curvature(&d, false);
            if let Some(sc) = scene {
                if i % 2 == 0 {
                    let theta1 = d[1].y.atan2(d[1].x) - offset;
                    let theta0 = theta1 + sigma * (truck.d1 * k).atan();
                    let short = (sc.margin - sc.gap(d[0], theta1, theta0, sc.margin).0).max(0.0);
                    worst = worst.max(short);
                    total += short;
                    checked += 1;
                }
            }
            steering_tan(&truck, dir, k, dk).abs()
        })
        .0;
        let length = length * h / 3.0;
        if reversed || !(g_max.is_finite() && length.is_finite()) || min_speed <= 1e-9 * length {
            return bad;
        }
        let delta_max = g_max.atan();
        let excess = self.max_steer.map_or(0.0, |m| (delta_max - m).max(0.0));
        let o = self.objective;
        let collision = if checked > 0 { worst + total / checked as f64 } else { 0.0 };
        o.steer * delta_max + o.length * length + 100.0 * (o.steer + o.length) * (excess + collision)
    }
}

/// |d1 κ| above which the hitch angle arctan(d1 κ) is within 1e-6 rad of 90°: a jack-knife.
const JACKKNIFE_D1_KAPPA: f64 = 1e6;

struct Scan {
    max_tan: f64,
    u_at_max: f64,
    max_d1_kappa: f64,
    u_at_max_kappa: f64,
    /// Where consecutive samples' tangents point more than 90° apart (a cusp).
    reversal: Option<f64>,
}

/// max |tan δ| over `n` samples uniform in u (parabolic refinement), the largest |d1 κ|, and
/// the first tangent reversal between neighbouring samples.
fn scan_steering(sp: &EtaSpline, truck: &Truck, dir: Direction, n: usize) -> Scan {
    let h = 1.0 / (n - 1) as f64;
    let mut prev_tangent: Option<crate::geometry::DVec2> = None;
    let mut reversal = None;
    let (mut max_d1_kappa, mut u_at_max_kappa) = (0.0_f64, 0.0);
    let (max_tan, u_at_max) = max_refined(n, h, |i| {
        let u = i as f64 * h;
        let d = sp.derivatives(u);
        if let Some(t) = prev_tangent {
            if reversal.is_none() && t.dot(d[1]) < 0.0 {
                reversal = Some(u);
            }
        }
        prev_tangent = Some(d[1]);
        let (k, dk, _) = curvature(&d, false);
        if (truck.d1 * k).abs() > max_d1_kappa {
            max_d1_kappa = (truck.d1 * k).abs();
            u_at_max_kappa = u;
        }
        steering_tan(truck, dir, k, dk).abs()
    });
    Scan { max_tan, u_at_max, max_d1_kappa, u_at_max_kappa, reversal }
}

/// The largest of f(0), …, f(n − 1) (each called once, in order), with every interior local
/// maximum refined by the parabola through it and its neighbours; returns (max, position / (n − 1)).
fn max_refined(n: usize, h: f64, mut f: impl FnMut(usize) -> f64) -> (f64, f64) {
    let (mut prev, mut cur) = (f(0), f(1));
    let (mut best, mut best_u) = if prev >= cur { (prev, 0.0) } else { (cur, h) };
    for i in 1..n - 1 {
        let next = f(i + 1);
        if cur >= prev && cur >= next {
            let den = prev - 2.0 * cur + next;
            let (t, v) = if den < 0.0 {
                let t = (0.5 * (prev - next) / den).clamp(-1.0, 1.0);
                (t, cur - 0.25 * (prev - next) * t)
            } else {
                (0.0, cur)
            };
            if v > best {
                best = v;
                best_u = (i as f64 + t) * h;
            }
        }
        if next > best {
            best = next;
            best_u = (i + 1) as f64 * h;
        }
        prev = cur;
        cur = next;
    }
    (best, best_u)
}
