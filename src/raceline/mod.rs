//! Minimum-lap-time race line of a car on a closed track (spec `seed001_racecar_min_time.md`,
//! issue #12): the thesis' bicycle with linear or Magic Formula tyres, and a point mass, driven
//! N laps from a fixed start (§3.1: on the centre line, aligned, `vx = v0`, `vy = r = 0`) to a
//! free end, in the spatial (Frenet) formulation of §2.3.
//!
//! | method | what | spec |
//! |---|---|---|
//! | [`Method::Centerline`] | forward–backward speed profile on the centre line | §5.2 |
//! | [`Method::MinCurvature`] | minimum-curvature line (clarabel QP) + forward–backward profile | §5.2 |
//! | [`Method::Ocp`] | the full OCP by sequential convex programming on clarabel | §5.3, §5.4 |
//!
//! The MF car ([`Vehicle::mf_bicycle`]) is **experimental**: it is warm-started from the optimum
//! of a linear bicycle with the MF tyres' slip stiffness and a friction circle inside the MF
//! friction ellipse, then refined by an SQP (spec §5.4): the same subproblems with slip bounds
//! instead of the g-g circle, plus the Lagrangian Hessian (per-interval blocks, made positive
//! semidefinite, [`hessian`]) and a second-order correction (see [`scp`]), with a steering
//! smoothing weight of 0.1. On the ellipse at ds 4 it converges (by the stated test) in about 60
//! iterations at 18.2607 s (IPOPT, ds 2: 18.256 s; the first-order SCP it replaced stopped at
//! its budget at 18.2768 s). On the flower it gets to 42.815 s at ds 4 (IPOPT, ds 2: 42.806 s)
//! but then creeps, where the MF tyres near their peak and near the friction-ellipse limits make
//! the quadratic model poor beyond small steps: it stops on the stall test
//! ([`Status::Stalled`]) or at the budget ([`Status::MaxIterations`]) with a valid lap (defect ≤
//! [`verify::MAX_DEFECT`], slip and friction-ellipse bounds held) and the reason in
//! [`Plan::reason`]. The point mass runs the same SQP, where it converges in 6–17 iterations.
//!
//! Pieces: [`track`] (centre lines by arc length), [`spline`] (closed spline through points),
//! [`model`] (Frenet dynamics, tyres), [`fb`] (speed profile), [`mincurv`] (QP), [`scp`]
//! (SCP), [`conic`] (the clarabel call), [`verify`] (the invariants every plan is checked against, time-domain
//! re-simulation).
//!
//! ```
//! use kinolab::raceline::{self, Method, Request};
//! let plan = raceline::plan(&Request { method: Method::MinCurvature, ..Request::default() }).unwrap();
//! assert!((plan.time - 18.25).abs() < 0.1); // spec §4.4: 18.253 s
//! ```

// `!(x > 0.0)` is the deliberate NaN-rejecting form throughout this family.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

pub mod conic;
pub mod fb;
pub mod hessian;
pub mod mincurv;
pub mod model;
pub mod scp;
pub mod spline;
pub mod track;
pub mod verify;

pub use model::{Chassis, LinearTyres, MagicFormula, Tyres, Vehicle};
pub use scp::{Progress, Status};
pub use track::{Shape, Track};

use crate::error::{check, Error, Result};
use model::{Input, State, V, VY, XI};
use scp::{Iterate, Problem};

/// Most laps.
pub const MAX_LAPS: usize = 5;
/// Most intervals of one problem (a guard on time and memory).
pub const MAX_INTERVALS: usize = 4000;
/// Most SCP iterations.
pub const MAX_ITERATIONS: usize = 500;
/// Smallest grid spacing (m).
pub const MIN_DS: f64 = 0.25;
/// Largest acceleration bound (m/s²).
pub const MAX_A: f64 = 100.0;
/// Largest speed (m/s).
pub const MAX_V: f64 = 200.0;
/// Target of the stiffness guard (I10): RK4 substeps are chosen so that `h_sub |λ| / vx ≤ 2`
/// at the lowest speed of the initial guess; a solution above [`STIFFNESS_LIMIT`] is refused.
pub const STIFFNESS_TARGET: f64 = 2.0;
/// The spec's I10 limit `ds |λmax| / vx ≤ 2.5`.
pub const STIFFNESS_LIMIT: f64 = 2.5;

/// How the line is found.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Method {
    /// The full OCP by SCP.
    Ocp,
    /// Minimum-curvature line + forward–backward speed profile.
    MinCurvature,
    /// The centre line + forward–backward speed profile.
    Centerline,
}

/// Where the SCP starts.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum InitialGuess {
    /// The centre line with the FB profile at 0.95 aMax (spec §5.3).
    Centerline,
    /// The minimum-curvature line with its FB profile at 0.95 aMax.
    MinCurvature,
}

/// A race-line request.
#[derive(Debug, Clone, PartialEq)]
pub struct Request {
    /// Centre line (default: the thesis ellipse 45 × 95).
    pub shape: Shape,
    /// Half-width w (m), default 5 (the thesis' 10 m wide track).
    pub half_width: f64,
    /// Laps, 1 … [`MAX_LAPS`], default 1.
    pub laps: usize,
    /// Vehicle, default the linear-tyre bicycle.
    pub vehicle: Vehicle,
    /// Start speed (m/s); default 10, or 15 for the MF car (the thesis).
    pub v0: Option<f64>,
    /// Grid spacing (m), default 2 (rounded so that a lap has a whole number of intervals).
    pub ds: f64,
    /// Friction-circle radius aMax (m/s²), default 10; for the MF car only the bound on |ax|.
    pub a_max: f64,
    /// Top speed (m/s), default 100 (the thesis' bound on vx).
    pub v_max: f64,
    /// Method, default [`Method::Ocp`].
    pub method: Method,
    /// SCP iteration budget, 1 … [`MAX_ITERATIONS`]; default 60, or 160 for the MF car (of which
    /// the linear warm start takes at most half, and at most 60).
    pub max_iterations: Option<usize>,
    /// SCP initial guess, default [`InitialGuess::Centerline`].
    pub initial: InitialGuess,
    /// Steering smoothing weight `w Σ(Δδ)²/h`; default 0 (linear), 0.1 (MF; the spec's prototype
    /// used 0.01, §4.4: with the SQP, 0.1 lets the ellipse at ds 4 converge in 60 iterations, at
    /// 18.26068 s, where 0.01 stalls after 94 at 18.26070 s — the penalty fixes δ where the front
    /// tyre's D ≈ 0 leaves it without effect).
    pub steer_smoothing: Option<f64>,
}

impl Default for Request {
    fn default() -> Self {
        Self {
            shape: Shape::thesis_ellipse(),
            half_width: 5.0,
            laps: 1,
            vehicle: Vehicle::linear_bicycle(),
            v0: None,
            ds: 2.0,
            a_max: 10.0,
            v_max: 100.0,
            method: Method::Ocp,
            max_iterations: None,
            initial: InitialGuess::Centerline,
            steer_smoothing: None,
        }
    }
}

/// A race line: samples at the N + 1 grid nodes `s_i = i·h` (arc length of the centre line).
/// Inputs (`ax`, `delta`) and `ay` belong to the interval starting at the node; the last node
/// repeats the last interval's input.
#[derive(Debug, Clone, PartialEq)]
pub struct Plan {
    /// The method used.
    pub method: Method,
    /// Why the solver stopped (FB methods: always converged).
    pub status: Status,
    /// The stopping test, in words (see [`scp`]'s convergence test).
    pub reason: String,
    /// Total time Σ Δt_i (s).
    pub time: f64,
    /// Time of each lap (s).
    pub lap_times: Vec<f64>,
    /// Centre-line arc length (m).
    pub s: Vec<f64>,
    /// Time (s), `t_0 = 0`, `t_N = time`.
    pub t: Vec<f64>,
    /// Position (m).
    pub x: Vec<f64>,
    /// Position (m).
    pub y: Vec<f64>,
    /// Lateral offset n, left positive (m).
    pub n: Vec<f64>,
    /// Speed: vx for the bicycle, v for the point mass and the FB lines (m/s).
    pub v: Vec<f64>,
    /// Longitudinal acceleration (m/s²).
    pub ax: Vec<f64>,
    /// Lateral acceleration (m/s²).
    pub ay: Vec<f64>,
    /// Steering angle (rad): the bicycle's input; for the point mass and the FB lines the
    /// steady-state `L κ + Kus ay` (spec §5.2).
    pub delta: Vec<f64>,
    /// Heading ψ (rad), continuous.
    pub psi: Vec<f64>,
    /// Heading error ξ = ψ − ψt (rad).
    pub xi: Vec<f64>,
    /// Lateral velocity vy (m/s; 0 for the point mass and FB lines).
    pub vy: Vec<f64>,
    /// Yaw rate r (rad/s).
    pub r: Vec<f64>,
    /// Slip angles (rad; 0 where the model has none).
    pub alpha_f: Vec<f64>,
    /// Rear slip angle (rad).
    pub alpha_r: Vec<f64>,
    /// SCP iterations (QP solves for the minimum-curvature line: 1; centre line: 0).
    pub iterations: usize,
    /// Final defect Σ ‖x_{i+1} − Φ_i‖₁ (0 for the FB methods).
    pub defect: f64,
    /// One lap of the centre line (m).
    pub track_length: f64,
    /// The centre line's curvature range (1/m).
    pub curvature_range: (f64, f64),
    /// Length of the driven line (m).
    pub path_length: f64,
    /// The SCP's per-iteration reports.
    pub history: Vec<Progress>,
    /// Half-width used (m).
    pub half_width: f64,
    /// Start speed used (m/s).
    pub v0: f64,
    /// The vehicle.
    pub vehicle: Vehicle,
    /// Friction-circle radius used (m/s²).
    pub a_max: f64,
}

/// Plan without progress reports.
pub fn plan(req: &Request) -> Result<Plan> {
    plan_with_progress(req, &mut |_| true)
}

/// Plan, calling `progress` after every SCP iteration; it returns `false` to cancel (the plan
/// then fails with an error saying so).
pub fn plan_with_progress(req: &Request, progress: &mut dyn FnMut(&Progress) -> bool) -> Result<Plan> {
    let ctx = Context::new(req)?;
    let plan = match req.method {
        Method::Centerline => ctx.fb_plan(&vec![0.0; ctx.nodes.len()], Method::Centerline, 0)?,
        Method::MinCurvature => {
            let (n, _) = mincurv::solve(&ctx.nodes, ctx.track.half_width())?;
            ctx.fb_plan(&n, Method::MinCurvature, 1)?
        }
        Method::Ocp => ctx.ocp(req, progress)?,
    };
    verify::check_plan(&plan, &ctx.track)?;
    Ok(plan)
}

/// Validated request data shared by the methods.
struct Context {
    track: Track,
    laps: usize,
    per_lap: usize,
    h: f64,
    /// Centre-line nodes s_i = i h, i = 0..=N.
    nodes: Vec<track::TrackPoint>,
    v0: f64,
    a_max: f64,
    v_max: f64,
    vehicle: Vehicle,
}

impl Context {
    fn new(req: &Request) -> Result<Self> {
        let track = Track::new(&req.shape, req.half_width)?;
        let laps = check::count("laps", req.laps, 1, MAX_LAPS)?;
        check::positive("ds", req.ds)?;
        if req.ds < MIN_DS {
            return Err(Error::invalid(format!("ds must be >= {MIN_DS} m (got {})", req.ds)));
        }
        let a_max = check::positive("aMax", req.a_max)?;
        check::bounded("aMax", a_max, MAX_A)?;
        let v_max = check::positive("vMax", req.v_max)?;
        check::bounded("vMax", v_max, MAX_V)?;
        let default_v0 = match req.vehicle {
            Vehicle::Bicycle { tyres: Tyres::MagicFormula(_), .. } => 15.0,
            _ => 10.0,
        };
        let v0 = check::positive("v0", req.v0.unwrap_or(default_v0))?;
        if v0 < 0.5 || v0 > v_max {
            return Err(Error::invalid(format!("v0 must be between 0.5 m/s and vMax = {v_max} m/s (got {v0})")));
        }
        let per_lap = (track.length() / req.ds).round().max(8.0);
        if per_lap * laps as f64 > MAX_INTERVALS as f64 {
            return Err(Error::invalid(format!(
                "ds = {} m gives {} intervals for {laps} lap(s), more than the {MAX_INTERVALS} allowed; use a larger ds",
                req.ds,
                per_lap as usize * laps
            )));
        }
        let per_lap = per_lap as usize;
        let h = track.length() / per_lap as f64;
        let nodes = track.sample(h, per_lap * laps);
        Ok(Self { track, laps, per_lap, h, nodes, v0, a_max, v_max, vehicle: req.vehicle })
    }

    fn intervals(&self) -> usize {
        self.per_lap * self.laps
    }

    fn lap_times(&self, t: &[f64]) -> Vec<f64> {
        (0..self.laps).map(|k| t[(k + 1) * self.per_lap] - t[k * self.per_lap]).collect()
    }

    /// The line at offsets `n` with its FB profile (at `a_max`).
    fn line(&self, n: &[f64], a_max: f64) -> Result<(Vec<f64>, Vec<f64>, fb::SpeedProfile)> {
        let (x, y): (Vec<f64>, Vec<f64>) = self.nodes.iter().zip(n).map(|(p, ni)| {
            let q = p.offset(*ni);
            (q[0], q[1])
        }).unzip();
        let kappa = fb::polyline_curvature(&x, &y);
        let prof = fb::profile(&x, &y, &kappa, self.v0, a_max, self.v_max)?;
        Ok((x, y, prof))
    }

    fn fb_plan(&self, n: &[f64], method: Method, iterations: usize) -> Result<Plan> {
        let (x, y, prof) = self.line(n, self.a_max)?;
        let nn = x.len();
        let mut psi = line_heading(&x, &y, self.nodes[0].psi);
        // The start is on the centre line and aligned with it (§3.1; n_0 = n_1 = 0).
        psi[0] = self.nodes[0].psi;
        let xi: Vec<f64> = psi.iter().zip(&self.nodes).map(|(p, q)| p - q.psi).collect();
        let kus = self.vehicle.understeer_gradient();
        let l = self.vehicle.wheelbase();
        let delta: Vec<f64> = (0..nn).map(|i| l * prof.kappa[i] + kus * prof.ay[i]).collect();
        let r: Vec<f64> = (0..nn).map(|i| prof.v[i] * prof.kappa[i]).collect();
        let t = prof.t.clone();
        Ok(Plan {
            method,
            status: Status::Converged,
            reason: match method {
                Method::Centerline => "the forward–backward profile is exact on a given line".into(),
                _ => "the QP was solved; the forward–backward profile is exact on its line".into(),
            },
            time: prof.time(),
            lap_times: self.lap_times(&t),
            s: (0..nn).map(|i| i as f64 * self.h).collect(),
            t,
            x,
            y,
            n: n.to_vec(),
            v: prof.v.clone(),
            ax: prof.ax.clone(),
            ay: prof.ay.clone(),
            delta,
            psi,
            xi,
            vy: vec![0.0; nn],
            r,
            alpha_f: vec![0.0; nn],
            alpha_r: vec![0.0; nn],
            iterations,
            defect: 0.0,
            track_length: self.track.length(),
            curvature_range: self.track.curvature_range(),
            path_length: prof.ds.iter().sum(),
            history: Vec::new(),
            half_width: self.track.half_width(),
            v0: self.v0,
            vehicle: self.vehicle,
            a_max: self.a_max,
        })
    }

    /// The SCP initial guess along the line `n` (spec §5.3): FB at 0.95 aMax, heading error
    /// from the line, r = v κ, δ = L κ + Kus ay, ax = Δ(v²)/(2Δs).
    fn guess(&self, vehicle: &Vehicle, n: &[f64], a_max: f64) -> Result<Iterate> {
        let (x, y, prof) = self.line(n, 0.95 * a_max)?;
        let psi = line_heading(&x, &y, self.nodes[0].psi);
        let nn = self.intervals();
        let kus = vehicle.understeer_gradient();
        let l = vehicle.wheelbase();
        let mut xs: Vec<State> = Vec::with_capacity(nn + 1);
        let mut us: Vec<Input> = Vec::with_capacity(nn);
        for i in 0..=nn {
            let v = prof.v[i];
            let k = prof.kappa[i];
            let xi = psi[i] - self.nodes[i].psi;
            match vehicle {
                Vehicle::PointMass => {
                    xs.push([n[i], xi, v, 0.0, 0.0]);
                    if i < nn {
                        us.push([prof.ax[i], v * v * k]);
                    }
                }
                Vehicle::Bicycle { .. } => {
                    xs.push([n[i], xi, v, 0.0, v * k]);
                    if i < nn {
                        us.push([prof.ax[i], l * k + kus * v * v * k]);
                    }
                }
            }
        }
        Ok(Iterate { x: xs, u: us })
    }

    fn problem(&self, vehicle: Vehicle, guess: &Iterate, smoothing: f64, circle: f64) -> Result<Problem> {
        let nn = self.intervals();
        // Stiffness guard (I10): substeps from the lowest speed of the guess and v0.
        let v_low = guess.x.iter().map(|x| x[V]).fold(self.v0, f64::min).max(0.5) * 0.9;
        let lam = vehicle.lateral_eigenvalue(v_low);
        let substeps = ((self.h * lam / v_low) / STIFFNESS_TARGET).ceil().clamp(1.0, 8.0) as usize;
        let m2 = 2 * substeps;
        let kappa: Vec<f64> = (0..=nn * m2).map(|k| self.track.kappa(k as f64 * self.h / m2 as f64)).collect();
        let mut x0 = [0.0; 5];
        x0[V] = self.v0;
        let (x_lb, x_ub) = scp::state_bounds(self.track.half_width(), self.v_max);
        let (u_lb, u_ub) = scp::input_bounds(&vehicle, circle);
        let (a_max, alpha_max) = match vehicle {
            Vehicle::Bicycle { tyres: Tyres::MagicFormula(mf), .. } => (None, Some(mf.alpha_max)),
            _ => (Some(circle), None),
        };
        Ok(Problem {
            vehicle,
            intervals: nn,
            h: self.h,
            substeps,
            kappa,
            x0,
            x_lb,
            x_ub,
            u_lb,
            u_ub,
            a_max,
            alpha_max,
            smoothing,
            // SQP for the MF car and the point mass (6–17 iterations instead of 21–104 on the
            // seeded random tracks at ds 4); the linear bicycle converges faster without it
            // (8 against 11 iterations on the ellipse at ds 2).
            hessian: alpha_max.is_some() || matches!(vehicle, Vehicle::PointMass),
        })
    }

    fn ocp(&self, req: &Request, progress: &mut dyn FnMut(&Progress) -> bool) -> Result<Plan> {
        let budget = |default: usize| -> Result<usize> {
            check::count("maxIterations", req.max_iterations.unwrap_or(default), 1, MAX_ITERATIONS)
        };
        let n0 = match req.initial {
            InitialGuess::Centerline => vec![0.0; self.nodes.len()],
            InitialGuess::MinCurvature => mincurv::solve(&self.nodes, self.track.half_width())?.0,
        };
        let mf = matches!(self.vehicle, Vehicle::Bicycle { tyres: Tyres::MagicFormula(_), .. });
        let smoothing = check::non_negative("steerSmoothing", req.steer_smoothing.unwrap_or(if mf { 0.1 } else { 0.0 }))?;
        let total = budget(if mf { 160 } else { 60 })?;
        let mut history = Vec::new();
        let mut iterations = 0;
        let guess = if let Vehicle::Bicycle { chassis, tyres: Tyres::MagicFormula(m) } = self.vehicle {
            // Warm start (spec §5.4): a linear bicycle's optimum, then the MF refinement. The
            // linear car has the MF tyres' slip stiffness at α = 0 (BCD) and a friction circle
            // of radius min(aMax, the MF car's largest ax) — inside the MF friction ellipse —
            // so that the MF dynamics start nearly consistent (the thesis car's optimum, on a
            // 10 m/s² circle, has a defect of about 40 under MF tyres and the SCP then crawls).
            let lin_vehicle = Vehicle::Bicycle { chassis, tyres: Tyres::Linear(LinearTyres { cf: m.bcd_f, cr: m.bcd_r }) };
            let circle = m.ax_range(&chassis).1.min(self.a_max);
            let g = self.guess(&lin_vehicle, &n0, circle)?;
            let p = self.problem(lin_vehicle, &g, 0.0, circle)?;
            let sol = scp::solve(&p, g, (total / 2).clamp(1, 60), progress)?;
            iterations += sol.iterations;
            history.extend(sol.history.iter().copied());
            sol.iterate
        } else {
            self.guess(&self.vehicle, &n0, self.a_max)?
        };
        let p = self.problem(self.vehicle, &guess, smoothing, self.a_max)?;
        let offset = iterations;
        let mut report = |pr: &Progress| progress(&Progress { iteration: pr.iteration + offset, ..*pr });
        let sol = scp::solve(&p, guess, total.saturating_sub(offset).max(1), &mut report)?;
        iterations += sol.iterations;
        history.extend(sol.history.iter().map(|pr| Progress { iteration: pr.iteration + offset, ..*pr }));
        self.ocp_plan(&p, sol, iterations, history)
    }

    fn ocp_plan(&self, p: &Problem, sol: scp::Solution, iterations: usize, history: Vec<Progress>) -> Result<Plan> {
        let nn = self.intervals();
        let it = &sol.iterate;
        // The stiffness guard at the solution (I10).
        if let Vehicle::Bicycle { .. } = p.vehicle {
            let v_low = it.x.iter().map(|x| x[V]).fold(f64::INFINITY, f64::min);
            let ratio = p.h / p.substeps as f64 * p.vehicle.lateral_eigenvalue(v_low) / v_low;
            if ratio > STIFFNESS_LIMIT {
                return Err(Error::numerical(format!(
                    "the stiffness guard failed: h·|λ|/vx = {ratio:.2} > {STIFFNESS_LIMIT} at vx = {v_low:.2} m/s; use a smaller ds"
                )));
            }
        }
        let mut t = Vec::with_capacity(nn + 1);
        t.push(0.0);
        for dt in &sol.dt {
            let last = t[t.len() - 1];
            t.push(last + dt);
        }
        let time = sol.dt.iter().sum::<f64>();
        let mut plan = Plan {
            method: Method::Ocp,
            status: sol.status,
            reason: sol.reason.to_string(),
            time,
            lap_times: self.lap_times(&t),
            s: (0..=nn).map(|i| i as f64 * self.h).collect(),
            t,
            x: Vec::with_capacity(nn + 1),
            y: Vec::with_capacity(nn + 1),
            n: Vec::with_capacity(nn + 1),
            v: Vec::with_capacity(nn + 1),
            ax: Vec::with_capacity(nn + 1),
            ay: Vec::with_capacity(nn + 1),
            delta: Vec::with_capacity(nn + 1),
            psi: Vec::with_capacity(nn + 1),
            xi: Vec::with_capacity(nn + 1),
            vy: Vec::with_capacity(nn + 1),
            r: Vec::with_capacity(nn + 1),
            alpha_f: Vec::with_capacity(nn + 1),
            alpha_r: Vec::with_capacity(nn + 1),
            iterations,
            defect: sol.defect,
            track_length: self.track.length(),
            curvature_range: self.track.curvature_range(),
            path_length: 0.0,
            history,
            half_width: self.track.half_width(),
            v0: self.v0,
            vehicle: p.vehicle,
            a_max: self.a_max,
        };
        let l = p.vehicle.wheelbase();
        let kus = p.vehicle.understeer_gradient();
        for i in 0..=nn {
            let x = &it.x[i];
            let u = &it.u[i.min(nn - 1)];
            let node = &self.nodes[i];
            let q = node.offset(x[model::N]);
            plan.x.push(q[0]);
            plan.y.push(q[1]);
            plan.n.push(x[model::N]);
            plan.v.push(x[V]);
            plan.xi.push(x[XI]);
            plan.psi.push(node.psi + x[XI]);
            let ay = p.vehicle.ay(x, u);
            plan.ay.push(ay);
            plan.ax.push(u[0]);
            match p.vehicle {
                Vehicle::PointMass => {
                    plan.delta.push(l * u[1] / (x[V] * x[V]) + kus * u[1]);
                    plan.vy.push(0.0);
                    plan.r.push(u[1] / x[V]);
                    plan.alpha_f.push(0.0);
                    plan.alpha_r.push(0.0);
                }
                Vehicle::Bicycle { .. } => {
                    plan.delta.push(u[1]);
                    plan.vy.push(x[VY]);
                    plan.r.push(x[model::R]);
                    let a = p.vehicle.slip(x, u);
                    plan.alpha_f.push(a[0]);
                    plan.alpha_r.push(a[1]);
                }
            }
        }
        plan.path_length = plan.x.windows(2).zip(plan.y.windows(2)).map(|(a, b)| (a[1] - a[0]).hypot(b[1] - b[0])).sum();
        Ok(plan)
    }
}

/// Heading of a polyline at its nodes (central differences), continuous, starting on the
/// branch of `psi0`.
fn line_heading(x: &[f64], y: &[f64], psi0: f64) -> Vec<f64> {
    let n = x.len();
    let mut out = Vec::with_capacity(n);
    let mut prev = psi0;
    for i in 0..n {
        let (a, b) = (i.saturating_sub(1), (i + 1).min(n - 1));
        let raw = (y[b] - y[a]).atan2(x[b] - x[a]);
        let psi = prev + (raw - prev + std::f64::consts::PI).rem_euclid(std::f64::consts::TAU) - std::f64::consts::PI;
        out.push(psi);
        prev = psi;
    }
    out
}
