//! The full spatial OCP by sequential convex programming on clarabel (spec §5.3, and §5.4 for
//! the Magic Formula car).
//!
//! Discretisation (spec §4.4): N intervals of length h in s, states at the nodes, inputs
//! piecewise constant, RK4 per interval ([`rk4`], with `m` substeps for the stiffness guard
//! I10), `Δt_i` by RK4 quadrature of Sf. Fixed start `x_0 = x0` (§3.1), free end.
//!
//! Convex subproblem at the iterate `(x̄, ū)`, in scaled steps `w = D⁻¹δz` (scales D: n w,
//! ξ 0.2, v 20, vy 1, r 1, ax aMax, δ 0.1, an aMax):
//!
//! ```text
//! minimise   Σ ∇Δt_iᵀ δz_i + λ Σ 1ᵀ(ν⁺_i + ν⁻_i) + λ Σ σ_k + ½ ε ‖w‖² (+ steering smoothing)
//! s.t.       x̄_{i+1} + δx_{i+1} = Φ_i + A_i δx_i + B_i δu_i + ν⁺_i − ν⁻_i,   δx_0 = 0
//!            max(lb − z̄, −Δ D) ≤ δz ≤ min(ub − z̄, Δ D)       (bounds ∩ box trust region)
//!            ‖(āx + δax, āy + ∇ayᵀδz)‖ ≤ aMax + σ            (g-g circle, linear bicycle)
//!            ‖(āt + δat, ān + δan)‖ ≤ aMax                   (friction circle, point mass: exact)
//!            |ᾱ + ∇αᵀδz| ≤ αmax + σ                          (slip bounds, MF)
//! ```
//! Once the defect is below [`HARD_DEFECT`] the slacks ν are dropped and the linearised dynamics
//! are imposed exactly (a smaller KKT system); if that subproblem is infeasible it is re-solved
//! with the slacks. Jacobians by central differences of the RK4 map. Merit
//! `φ = Σ Δt_i + λ Σ ‖x_{i+1} − Φ_i‖₁ + λ Σ max(0, violation) (+ smoothing)`, ratio
//! ρ = actual / predicted reduction: accept if ρ > 0, double Δ (cap 4) if ρ > 0.25, halve it if
//! ρ ≤ 0 (λ = 5, Δ₀ = 1, ε = 1e−4, as the spec's prototype).
//!
//! **SQP mode** ([`Problem::hessian`], the MF car, spec §5.4): the subproblem's objective gets
//! `½ wᵀHw`, H block-diagonal with one block per interval, the Lagrangian Hessian
//! `∇²(Δt_i − y_iᵀΦ_i + μ_iᵀα_i)` by central differences ([`lagrangian_block`]) made positive
//! semidefinite ([`super::hessian::abs_psd`]), y and μ the duals of the last accepted
//! subproblem (zero at the start); the predicted reduction then includes `½ wᵀHw`. When a step
//! achieves less than half the predicted reduction, a **second-order correction** is tried: the
//! same subproblem with the constraint values shifted by the nonlinear residual at the trial
//! point, `A(d − w) = −c(z̄ + w)`, and the better of the two points is kept (against the
//! Maratos effect of the L1 merit). The proximal weight is then the plain ε, and the trust
//! region on ax shrinks towards the friction-ellipse limits ([`ax_trust`]).
//!
//! **Convergence test** (the plan reports which one stopped it, [`Solution::reason`]):
//! converged when the defect `Σ ‖x_{i+1} − Φ_i‖₁ ≤ 1e−6` and one of
//! * the largest scaled step of an accepted iteration is below `1e−4` ([`STEP_TOL`]);
//! * an accepted step changed the merit by less than `1e−7` (relative, [`COST_RTOL`]);
//! * the merit improved by less than `1e−7` (relative) over the last 5 iterations;
//! * the convex model predicts no decrease, or the trust radius Δ fell below 1e−6.
//!
//! Stalled (the last accepted iterate is returned, and it is a valid lap if its defect passes
//! the plan's check, at most 1e−3) when Δ fell below 1e−6 with a larger defect, or when the
//! merit improved by less than `1e−5` (relative) over the last 20 iterations ([`STALL_WINDOW`]):
//! the SCP, a first-order method with a trust region, creeps where few constraints are active
//! (the MF car, spec §5.4). Otherwise the budget stops it ([`Status::MaxIterations`]). Every
//! accepted subproblem must be clarabel `Solved`/`AlmostSolved` (I21).

// Row-by-row matrix assembly and fixed-size state vectors read best with explicit indices.
#![allow(clippy::needless_range_loop)]

use super::hessian::{self, Block};
use super::model::{rk4, Input, State, Tyres, Vehicle, N, R, V, VY, XI};
use crate::error::{Error, Result};
use clarabel::algebra::CscMatrix;
use clarabel::solver::{NonnegativeConeT, SecondOrderConeT, SupportedConeT, ZeroConeT};

/// Exact-penalty weight λ on defects and violations.
pub const PENALTY: f64 = 5.0;
/// Proximal weight ε on the scaled step.
pub const PROX: f64 = 1e-4;
/// Proximal weight of the MF car's subproblems: `max(ε, MF_PROX/Δ)`.
pub const MF_PROX: f64 = 0.1;
/// Step (in scaled variables) of the central differences of the Lagrangian Hessian.
pub const HESSIAN_STEP: f64 = 1e-3;
/// Converged defect.
pub const DEFECT_TOL: f64 = 1e-6;
/// Below this defect the subproblem imposes the linearised dynamics exactly.
pub const HARD_DEFECT: f64 = 1e-4;
/// Converged scaled step.
pub const STEP_TOL: f64 = 1e-4;
/// Converged (with the defect below [`DEFECT_TOL`]) when the merit improved by at most
/// [`CONVERGED_RTOL`] (relative) over the last [`CONVERGED_WINDOW`] iterations.
pub const CONVERGED_WINDOW: usize = 5;
/// See [`CONVERGED_WINDOW`].
pub const CONVERGED_RTOL: f64 = 1e-7;
/// Converged (with the defect below [`DEFECT_TOL`]) when an accepted step changed the merit by
/// less than this (relative): about 4 µs on a 40 s lap. (A tighter 1e−9 let the flower run 37
/// iterations where the lap time had settled to 1e−9 after 9.)
pub const COST_RTOL: f64 = 1e-7;
/// Stalled when the merit improved by at most [`STALL_RTOL`] (relative) over the last
/// [`STALL_WINDOW`] iterations: the last accepted iterate is returned (a valid lap if its
/// defect passes the plan's check).
pub const STALL_WINDOW: usize = 20;
/// See [`STALL_WINDOW`].
pub const STALL_RTOL: f64 = 1e-5;

/// Why the SCP stopped.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Status {
    /// The convergence test passed.
    Converged,
    /// The iteration budget ran out; the last accepted iterate is returned.
    MaxIterations,
    /// The trust region collapsed before the test passed.
    Stalled,
}

impl Status {
    /// `"converged"`, `"max-iterations"`, `"stalled"`.
    pub fn as_str(&self) -> &'static str {
        match self {
            Status::Converged => "converged",
            Status::MaxIterations => "max-iterations",
            Status::Stalled => "stalled",
        }
    }
}

/// Reported after every SCP iteration.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Progress {
    /// Iteration number (1-based; one convex subproblem each).
    pub iteration: usize,
    /// Lap time Σ Δt of the current (accepted) iterate (s).
    pub time: f64,
    /// Its defect Σ ‖x_{i+1} − Φ_i‖₁.
    pub defect: f64,
    /// Trust radius after the iteration.
    pub trust_radius: f64,
    /// Whether this iteration's step was accepted.
    pub accepted: bool,
    /// Interior-point iterations of this iteration's subproblem.
    pub solver_iterations: u32,
}

/// The discretised problem.
#[derive(Debug, Clone)]
pub struct Problem {
    /// Vehicle model.
    pub vehicle: Vehicle,
    /// Number of intervals.
    pub intervals: usize,
    /// Interval length (m).
    pub h: f64,
    /// RK4 substeps per interval.
    pub substeps: usize,
    /// κ at spacing h/(2·substeps), `intervals·2·substeps + 1` values.
    pub kappa: Vec<f64>,
    /// Fixed start state.
    pub x0: State,
    /// State bounds (first nx entries used).
    pub x_lb: State,
    /// Upper state bounds.
    pub x_ub: State,
    /// Input bounds.
    pub u_lb: Input,
    /// Upper input bounds.
    pub u_ub: Input,
    /// Friction-circle radius (point mass and linear bicycle), `None` for MF.
    pub a_max: Option<f64>,
    /// Slip bound (MF), `None` otherwise.
    pub alpha_max: Option<f64>,
    /// Steering smoothing weight w in `w Σ (Δδ)²/h` (bicycle).
    pub smoothing: f64,
    /// Add the (positive-semidefinite part of the) Lagrangian Hessian to the subproblems:
    /// an SQP instead of a first-order SCP (spec §5.4; see [`super::hessian`]).
    pub hessian: bool,
}

/// A trajectory of the discretised problem.
#[derive(Debug, Clone, PartialEq)]
pub struct Iterate {
    /// States at the nodes (N + 1).
    pub x: Vec<State>,
    /// Inputs per interval (N).
    pub u: Vec<Input>,
}

/// The SCP's answer.
#[derive(Debug, Clone)]
pub struct Solution {
    /// The last accepted iterate.
    pub iterate: Iterate,
    /// Time steps Δt_i.
    pub dt: Vec<f64>,
    /// Defect Σ ‖x_{i+1} − Φ_i‖₁.
    pub defect: f64,
    /// Number of convex subproblems solved.
    pub iterations: usize,
    /// Why it stopped.
    pub status: Status,
    /// The test that stopped it, in words.
    pub reason: &'static str,
    /// Every iteration's report.
    pub history: Vec<Progress>,
}

impl Problem {
    fn nx(&self) -> usize {
        self.vehicle.nx()
    }

    fn kap(&self, i: usize) -> &[f64] {
        let m2 = 2 * self.substeps;
        &self.kappa[i * m2..=(i + 1) * m2]
    }

    fn scales(&self) -> (State, Input) {
        let w = self.x_ub[N].max(1e-3);
        match self.vehicle {
            Vehicle::PointMass => {
                let a = self.a_max.unwrap_or(10.0);
                ([w, 0.2, 20.0, 1.0, 1.0], [a, a])
            }
            Vehicle::Bicycle { .. } => ([w, 0.2, 20.0, 1.0, 1.0], [self.u_ub[0].abs().max(self.u_lb[0].abs()).max(1.0), 0.1]),
        }
    }

    /// Φ_i and Δt_i.
    pub fn step(&self, i: usize, x: &State, u: &Input) -> (State, f64) {
        rk4(&self.vehicle, x, u, self.h, self.kap(i))
    }

    /// The soft constraints at node `node` with input `u`: values (ay for the circle; αf, αr).
    fn soft(&self, x: &State, u: &Input) -> [f64; 2] {
        match (self.a_max, self.alpha_max) {
            (_, Some(_)) => self.vehicle.slip(x, u),
            (Some(_), None) => [self.vehicle.ay(x, u), 0.0],
            _ => [0.0; 2],
        }
    }

    fn has_circle_cone(&self) -> bool {
        self.a_max.is_some()
    }

    fn circle_soft(&self) -> bool {
        self.a_max.is_some() && matches!(self.vehicle, Vehicle::Bicycle { .. })
    }

    /// Violation of the nonlinear path constraints at (x, u).
    fn violation(&self, x: &State, u: &Input) -> f64 {
        let mut v = 0.0;
        if let Some(a) = self.a_max {
            let ay = self.vehicle.ay(x, u);
            v += (u[0].hypot(ay) - a).max(0.0);
        }
        if let Some(am) = self.alpha_max {
            for al in self.vehicle.slip(x, u) {
                v += (al.abs() - am).max(0.0);
            }
        }
        v
    }

    fn smoothing_cost(&self, it: &Iterate) -> f64 {
        if self.smoothing <= 0.0 || !matches!(self.vehicle, Vehicle::Bicycle { .. }) {
            return 0.0;
        }
        it.u.windows(2).map(|p| (p[1][1] - p[0][1]).powi(2)).sum::<f64>() * self.smoothing / self.h
    }

    /// `(Σ Δt, defect, violation, Δt per interval)`; `None` when a step leaves the model's
    /// domain (backwards motion, non-finite numbers).
    pub fn evaluate(&self, it: &Iterate) -> Option<(f64, f64, f64, Vec<f64>)> {
        let nx = self.nx();
        let mut t = 0.0;
        let mut defect = 0.0;
        let mut viol = 0.0;
        let mut dts = Vec::with_capacity(self.intervals);
        for i in 0..self.intervals {
            let (phi, dt) = self.step(i, &it.x[i], &it.u[i]);
            if !(dt > 0.0) || !dt.is_finite() {
                return None;
            }
            t += dt;
            dts.push(dt);
            for c in 0..nx {
                let d = (it.x[i + 1][c] - phi[c]).abs();
                if !d.is_finite() {
                    return None;
                }
                defect += d;
            }
            viol += self.violation(&it.x[i], &it.u[i]);
        }
        viol += self.violation(&it.x[self.intervals], &it.u[self.intervals - 1]);
        Some((t, defect, viol, dts))
    }

    fn merit(&self, it: &Iterate) -> Option<(f64, f64, f64)> {
        let (t, d, v, _) = self.evaluate(it)?;
        Some((t + PENALTY * (d + v) + self.smoothing_cost(it), t, d))
    }
}

/// Linearisation of one interval: Φ, Δt, and the Jacobians with respect to (x, u) in
/// scaled variables (columns multiplied by the scales).
struct Lin {
    phi: State,
    dt: f64,
    /// d(Φ_c)/d(w_j), j over nx states then 2 inputs.
    jac: [[f64; 7]; 5],
    /// dΔt/dw_j.
    gdt: [f64; 7],
}

fn perturb(x: &State, u: &Input, nx: usize, j: usize, d: f64) -> (State, Input) {
    let (mut x, mut u) = (*x, *u);
    if j < nx {
        x[j] += d;
    } else {
        u[j - nx] += d;
    }
    (x, u)
}

fn linearise(p: &Problem, i: usize, x: &State, u: &Input, sx: &State, su: &Input) -> Option<Lin> {
    let nx = p.nx();
    let (phi, dt) = p.step(i, x, u);
    if !dt.is_finite() {
        return None;
    }
    let mut jac = [[0.0; 7]; 5];
    let mut gdt = [0.0; 7];
    for j in 0..nx + 2 {
        let scale = if j < nx { sx[j] } else { su[j - nx] };
        let e = 1e-6 * scale;
        let (xp, up) = perturb(x, u, nx, j, e);
        let (xm, um) = perturb(x, u, nx, j, -e);
        let (fp, tp) = p.step(i, &xp, &up);
        let (fm, tm) = p.step(i, &xm, &um);
        for c in 0..nx {
            jac[c][j] = (fp[c] - fm[c]) / (2.0 * e) * scale;
        }
        gdt[j] = (tp - tm) / (2.0 * e) * scale;
    }
    if gdt.iter().chain(jac.iter().flatten()).any(|v| !v.is_finite()) {
        return None;
    }
    Some(Lin { phi, dt, jac, gdt })
}

/// Gradient of the soft-constraint values at (x, u) in scaled variables.
fn soft_grad(p: &Problem, x: &State, u: &Input, sx: &State, su: &Input) -> ([f64; 2], [[f64; 7]; 2]) {
    let nx = p.nx();
    let val = p.soft(x, u);
    let mut g = [[0.0; 7]; 2];
    for j in 0..nx + 2 {
        let scale = if j < nx { sx[j] } else { su[j - nx] };
        let e = 1e-6 * scale;
        let (xp, up) = perturb(x, u, nx, j, e);
        let (xm, um) = perturb(x, u, nx, j, -e);
        let a = p.soft(&xp, &up);
        let b = p.soft(&xm, &um);
        for k in 0..2 {
            g[k][j] = (a[k] - b[k]) / (2.0 * e) * scale;
        }
    }
    (val, g)
}

/// The PSD approximation ([`hessian::abs_psd`]) of interval i's Lagrangian Hessian block `∇²(Δt_i − yᵀΦ_i + μᵀα_i)` in scaled
/// variables (spec §5.4), `y` the duals of the interval's dynamics rows, `mu` the net duals of
/// the slip rows at node i.
#[allow(clippy::too_many_arguments)]
fn lagrangian_block(p: &Problem, i: usize, x: &State, u: &Input, sx: &State, su: &Input, y: &State, mu: [f64; 2]) -> Option<Block> {
    let nx = p.nx();
    let slip = p.alpha_max.is_some() && (mu[0] != 0.0 || mu[1] != 0.0);
    let mut f = |z: &[f64; hessian::MAX]| {
        let (mut xx, mut uu) = (*x, *u);
        for j in 0..nx {
            xx[j] += sx[j] * z[j];
        }
        for j in 0..2 {
            uu[j] += su[j] * z[nx + j];
        }
        let (phi, dt) = p.step(i, &xx, &uu);
        let mut v = dt;
        for c in 0..nx {
            v -= y[c] * phi[c];
        }
        if slip {
            let a = p.vehicle.slip(&xx, &uu);
            v += mu[0] * a[0] + mu[1] * a[1];
        }
        v
    };
    hessian::central(nx + 2, HESSIAN_STEP, &mut f).map(|h| hessian::abs_psd(&h, nx + 2))
}

struct Triplets {
    r: Vec<usize>,
    c: Vec<usize>,
    v: Vec<f64>,
}

impl Triplets {
    /// Store an entry, zero or not: the pattern must not depend on the values, so that the
    /// cached clarabel solver can be refilled (see [`super::conic::Cache`]).
    fn push(&mut self, r: usize, c: usize, v: f64) {
        self.r.push(r);
        self.c.push(c);
        self.v.push(v);
    }
}

/// The first state column a soft row (ay, slip angles) depends on: neither ay nor the slip
/// angles depend on n or ξ, so those columns are left out of the pattern.
const SOFT_FIRST: usize = 2;

/// Run the SCP from `guess` (which must start at `x0` and lie within the bounds).
pub fn solve(
    p: &Problem,
    guess: Iterate,
    max_iterations: usize,
    progress: &mut dyn FnMut(&Progress) -> bool,
) -> Result<Solution> {
    let nx = p.nx();
    let nu = 2;
    let nn = p.intervals;
    let (sx, su) = p.scales();
    let mut cur = guess;
    cur.x[0] = p.x0;
    clamp(p, &mut cur);
    let Some((mut phi_cur, mut t_cur, mut d_cur)) = p.merit(&cur) else {
        return Err(Error::numerical("the initial guess leaves the model's domain"));
    };
    let mut delta = 1.0;
    let mut history = Vec::new();
    let mut status = Status::MaxIterations;
    let mut reason = "";
    let mut merits: Vec<f64> = vec![phi_cur];
    let mut failures = 0;
    let mut iterations = 0;
    let blk = nx + nu;
    let nw = nn * blk + nx;
    let xcol = |i: usize, c: usize| i * blk + c;
    let ucol = |i: usize, j: usize| i * blk + nx + j;
    let circle_soft = p.circle_soft();
    let slip = p.alpha_max.is_some();
    // Soft items: one per node for the circle (bicycle), two per node for the slips (MF).
    let n_soft = if slip { 2 * (nn + 1) } else if circle_soft { nn + 1 } else { 0 };
    // Once the iterate is nearly consistent the dynamics are imposed exactly (no defect
    // slacks: a KKT system about 40 % smaller); a subproblem that is then infeasible is
    // re-solved with the slacks.
    let mut force_soft = false;
    let mut lins: Option<Vec<Lin>> = None;
    let mut softs: Vec<([f64; 2], [[f64; 7]; 2])> = Vec::new();
    // SQP (p.hessian): the multipliers of the last accepted subproblem and the Hessian blocks.
    let mut mult_y: Vec<State> = vec![[0.0; 5]; nn];
    let mut mult_mu: Vec<[f64; 2]> = vec![[0.0; 2]; nn];
    let mut hess: Option<Vec<Block>> = None;
    let mut cache = super::conic::Cache::default();
    while iterations < max_iterations {
        if lins.is_none() {
            let mut v = Vec::with_capacity(nn);
            for i in 0..nn {
                match linearise(p, i, &cur.x[i], &cur.u[i], &sx, &su) {
                    Some(l) => v.push(l),
                    None => return Err(Error::numerical("the linearisation failed (non-finite derivatives)")),
                }
            }
            softs.clear();
            if circle_soft || slip {
                for k in 0..=nn {
                    let ui = k.min(nn - 1);
                    softs.push(soft_grad(p, &cur.x[k], &cur.u[ui], &sx, &su));
                }
            }
            if p.hessian {
                let mut hb = Vec::with_capacity(nn);
                for i in 0..nn {
                    match lagrangian_block(p, i, &cur.x[i], &cur.u[i], &sx, &su, &mult_y[i], mult_mu[i]) {
                        Some(b) => hb.push(b),
                        None => return Err(Error::numerical("the Lagrangian Hessian failed (non-finite values)")),
                    }
                }
                hess = Some(hb);
            }
            lins = Some(v);
        }
        let Some(lin) = lins.as_ref() else { break };
        iterations += 1;
        let soft = force_soft || d_cur > HARD_DEFECT;
        let nd = if soft { nn * nx } else { 0 };
        let nvar = nw + 2 * nd + n_soft;
        let col_np = |i: usize, c: usize| nw + i * nx + c;
        let col_nm = |i: usize, c: usize| nw + nd + i * nx + c;
        let col_sig = |k: usize| nw + 2 * nd + k;
        // ---- the convex subproblem ----
        let mut q = vec![0.0; nvar];
        // MF car: a proximal weight that grows as the trust region shrinks, so that the step
        // follows the (scaled) gradient instead of jumping to a corner of the box in every
        // variable (the LP's bang-bang step, which the MF dynamics' curvature rejects).
        let prox = if slip && !p.hessian { PROX.max(MF_PROX / delta) } else { PROX };
        let mut pdiag = vec![prox; nw];
        let mut poff: Vec<(usize, usize, f64)> = Vec::new();
        for i in 0..nn {
            for j in 0..nx {
                q[xcol(i, j)] += lin[i].gdt[j];
            }
            for j in 0..nu {
                q[ucol(i, j)] += lin[i].gdt[nx + j];
            }
        }
        for v in q.iter_mut().skip(nw) {
            *v = PENALTY;
        }
        if p.smoothing > 0.0 && matches!(p.vehicle, Vehicle::Bicycle { .. }) {
            let c = p.smoothing / p.h;
            let a = su[1];
            for i in 0..nn.saturating_sub(1) {
                let d = cur.u[i + 1][1] - cur.u[i][1];
                pdiag[ucol(i, 1)] += 2.0 * c * a * a;
                pdiag[ucol(i + 1, 1)] += 2.0 * c * a * a;
                poff.push((ucol(i, 1), ucol(i + 1, 1), -2.0 * c * a * a));
                q[ucol(i + 1, 1)] += 2.0 * c * a * d;
                q[ucol(i, 1)] -= 2.0 * c * a * d;
            }
        }
        let mut pt = Triplets { r: Vec::new(), c: Vec::new(), v: Vec::new() };
        if let Some(hb) = hess.as_ref() {
            // Upper triangles of the interval blocks (columns i·blk … i·blk + blk − 1), the
            // proximal and smoothing diagonal folded in; the last node's states: diagonal only.
            for i in 0..nn {
                for a in 0..blk {
                    for c in a..blk {
                        let extra = if a == c { pdiag[i * blk + a] } else { 0.0 };
                        pt.push(i * blk + a, i * blk + c, hb[i][a][c] + extra);
                    }
                }
            }
            for c in 0..nx {
                pt.push(xcol(nn, c), xcol(nn, c), pdiag[xcol(nn, c)]);
            }
        } else {
            for (j, v) in pdiag.iter().enumerate() {
                pt.push(j, j, *v);
            }
        }
        for (r, c, v) in poff {
            pt.push(r, c, v);
        }
        let pm = CscMatrix::new_from_triplets(nvar, nvar, pt.r, pt.c, pt.v);
        let mut at = Triplets { r: Vec::new(), c: Vec::new(), v: Vec::new() };
        let mut b = Vec::new();
        let mut row = 0;
        // Zero cone: start and dynamics.
        for c in 0..nx {
            at.push(row, xcol(0, c), 1.0);
            b.push(0.0);
            row += 1;
        }
        for i in 0..nn {
            for c in 0..nx {
                at.push(row, xcol(i + 1, c), sx[c]);
                for j in 0..nx {
                    at.push(row, xcol(i, j), -lin[i].jac[c][j]);
                }
                for j in 0..nu {
                    at.push(row, ucol(i, j), -lin[i].jac[c][nx + j]);
                }
                if soft {
                    at.push(row, col_np(i, c), -1.0);
                    at.push(row, col_nm(i, c), 1.0);
                }
                b.push(lin[i].phi[c] - cur.x[i + 1][c]);
                row += 1;
            }
        }
        let n_zero = row;
        // Nonnegative cone: box (bounds ∩ trust region), slacks ≥ 0, slip rows.
        let box_row = |at: &mut Triplets, b: &mut Vec<f64>, row: &mut usize, col: usize, value: f64, lb: f64, ub: f64, s: f64, tr: f64| {
            let lo = ((lb - value) / s).max(-delta * tr).min(0.0);
            let hi = ((ub - value) / s).min(delta * tr).max(0.0);
            at.push(*row, col, 1.0);
            b.push(hi);
            *row += 1;
            at.push(*row, col, -1.0);
            b.push(-lo);
            *row += 1;
        };
        for i in 0..=nn {
            for c in 0..nx {
                box_row(&mut at, &mut b, &mut row, xcol(i, c), cur.x[i][c], p.x_lb[c], p.x_ub[c], sx[c], 1.0);
            }
            if i < nn {
                for j in 0..nu {
                    let tr = if j == 0 { ax_trust(p, cur.u[i][0]) } else { 1.0 };
                    box_row(&mut at, &mut b, &mut row, ucol(i, j), cur.u[i][j], p.u_lb[j], p.u_ub[j], su[j], tr);
                }
            }
        }
        for col in nw..nvar {
            at.push(row, col, -1.0);
            b.push(0.0);
            row += 1;
        }
        let slip_row0 = row;
        if slip {
            let am = p.alpha_max.unwrap_or(0.175);
            for k in 0..=nn {
                let ui = k.min(nn - 1);
                let (val, g) = &softs[k];
                for a in 0..2 {
                    for sgn in [1.0, -1.0] {
                        // sgn (val + g·w) ≤ am + σ
                        for j in SOFT_FIRST..nx {
                            at.push(row, xcol(k, j), sgn * g[a][j]);
                        }
                        for j in 0..nu {
                            at.push(row, ucol(ui, j), sgn * g[a][nx + j]);
                        }
                        at.push(row, col_sig(2 * k + a), -1.0);
                        b.push(am - sgn * val[a]);
                        row += 1;
                    }
                }
            }
        }
        let n_nonneg = row - n_zero;
        // Second-order cones: the friction circle at every node.
        let mut n_soc = 0;
        if p.has_circle_cone() {
            let amax = p.a_max.unwrap_or(10.0);
            for k in 0..=nn {
                let ui = k.min(nn - 1);
                if matches!(p.vehicle, Vehicle::PointMass) && k == nn {
                    break; // the last node repeats the last input: the same cone
                }
                // s0 = amax + σ
                if circle_soft {
                    at.push(row, col_sig(k), -1.0);
                }
                b.push(amax);
                row += 1;
                // s1 = ū0 + su0 w
                at.push(row, ucol(ui, 0), -su[0]);
                b.push(cur.u[ui][0]);
                row += 1;
                // s2 = ay
                if circle_soft {
                    let (val, g) = &softs[k];
                    for j in SOFT_FIRST..nx {
                        at.push(row, xcol(k, j), -g[0][j]);
                    }
                    for j in 0..nu {
                        at.push(row, ucol(ui, j), -g[0][nx + j]);
                    }
                    b.push(val[0]);
                } else {
                    at.push(row, ucol(ui, 1), -su[1]);
                    b.push(cur.u[ui][1]);
                }
                row += 1;
                n_soc += 1;
            }
        }
        let a = CscMatrix::new_from_triplets(row, nvar, at.r, at.c, at.v);
        let mut cones: Vec<SupportedConeT<f64>> = vec![ZeroConeT(n_zero), NonnegativeConeT(n_nonneg)];
        cones.extend((0..n_soc).map(|_| SecondOrderConeT(3)));
        let q_soc = if p.hessian { q.clone() } else { Vec::new() };
        let b_soc = if p.hessian { b.clone() } else { Vec::new() };
        let sol = cache.solve(u64::from(soft), &pm, q, &a, b, &cones, "the SCP subproblem")?;
        let solved = super::conic::solved(sol);
        let mut accepted = false;
        if !solved && !soft {
            force_soft = true; // the exact linearised dynamics do not fit the trust region
        } else if !solved {
            failures += 1;
            if failures >= 4 {
                return Err(Error::numerical(format!(
                    "the SCP subproblem failed {failures} times in a row ({:?})",
                    sol.status
                )));
            }
            delta *= 0.5;
        } else {
            failures = 0;
            let w = sol.x.clone();
            let mut duals = if p.hessian { Some(sol.z.clone()) } else { None };
            // Model value (without the proximal term) and the trial point.
            let mut model = 0.0;
            for i in 0..nn {
                model += lin[i].dt;
                for j in 0..nx {
                    model += lin[i].gdt[j] * w[xcol(i, j)];
                }
                for j in 0..nu {
                    model += lin[i].gdt[nx + j] * w[ucol(i, j)];
                }
            }
            model += PENALTY * w[nw..].iter().map(|v| v.max(0.0)).sum::<f64>();
            if let Some(hb) = hess.as_ref() {
                // The quadratic model of the Lagrangian (without the proximal term).
                for i in 0..nn {
                    let wi = &w[i * blk..(i + 1) * blk];
                    let mut q2 = 0.0;
                    for a in 0..blk {
                        for c in 0..blk {
                            q2 += wi[a] * hb[i][a][c] * wi[c];
                        }
                    }
                    model += 0.5 * q2;
                }
            }
            let (mut trial, mut step) = apply_step(p, &cur, &w, &sx, &su);
            model += p.smoothing_cost(&trial);
            let pred = phi_cur - model;
            let mut cand = p.merit(&trial);
            // SQP: a second-order correction against the Maratos effect (the L1 merit rejects
            // or barely accepts a good step because the dynamics' curvature leaves a defect
            // of the order of the step squared): re-solve the subproblem with the constraint
            // values shifted by the nonlinear residual at the trial point,
            // `A (d − w) = −c(z̄ + w)` (Nocedal & Wright §15.6), and keep the better point.
            let poor = match cand {
                Some((phi_new, _, _)) => phi_cur - phi_new < 0.5 * pred,
                None => true,
            };
            if p.hessian && pred > 1e-12 * phi_cur.abs().max(1.0) && poor {
                let aw = mat_vec(&a, &w);
                let mut b2 = b_soc;
                for i in 0..nn {
                    let (phi_t, _) = p.step(i, &trial.x[i], &trial.u[i]);
                    for c in 0..nx {
                        let r = nx + i * nx + c;
                        b2[r] = aw[r] - (trial.x[i + 1][c] - phi_t[c]);
                    }
                }
                if slip {
                    for k in 0..=nn {
                        let ui = k.min(nn - 1);
                        let (val, g) = &softs[k];
                        let al = p.vehicle.slip(&trial.x[k], &trial.u[ui]);
                        for a2 in 0..2 {
                            let mut lin_a = val[a2];
                            for j in SOFT_FIRST..nx {
                                lin_a += g[a2][j] * w[xcol(k, j)];
                            }
                            for j in 0..nu {
                                lin_a += g[a2][nx + j] * w[ucol(ui, j)];
                            }
                            for (si, sgn) in [1.0, -1.0].into_iter().enumerate() {
                                let r = slip_row0 + 4 * k + 2 * a2 + si;
                                b2[r] -= sgn * (al[a2] - lin_a);
                            }
                        }
                    }
                }
                let sol2 = cache.solve(u64::from(soft), &pm, q_soc, &a, b2, &cones, "the SCP correction subproblem")?;
                if super::conic::solved(sol2) {
                    let w2 = sol2.x.clone();
                    let z2 = sol2.z.clone();
                    let (trial2, step2) = apply_step(p, &cur, &w2, &sx, &su);
                    let cand2 = p.merit(&trial2);
                    if let Some((phi2, _, _)) = cand2 {
                        if cand.map_or(true, |(phi1, _, _)| phi2 < phi1) {
                            trial = trial2;
                            step = step2;
                            cand = cand2;
                            duals = Some(z2);
                        }
                    }
                }
            }
            match cand {
                Some((phi_new, t_new, d_new)) if pred > 1e-12 * phi_cur.abs().max(1.0) && phi_new < phi_cur => {
                    let rho = (phi_cur - phi_new) / pred;
                    accepted = true;
                    let dphi = phi_cur - phi_new;
                    cur = trial;
                    phi_cur = phi_new;
                    t_cur = t_new;
                    d_cur = d_new;
                    lins = None;
                    force_soft = false;
                    if let Some(z) = duals {
                        for i in 0..nn {
                            for c in 0..nx {
                                mult_y[i][c] = z.get(nx + i * nx + c).copied().unwrap_or(0.0);
                            }
                            if slip {
                                for a in 0..2 {
                                    let r = slip_row0 + 4 * i + 2 * a;
                                    mult_mu[i][a] = z.get(r).copied().unwrap_or(0.0) - z.get(r + 1).copied().unwrap_or(0.0);
                                }
                            }
                        }
                    }
                    // (MF: expand only on a very good ratio; its proximal weight falls as Δ
                    // grows, and expanding on every fair step alternated accept and reject.)
                    if rho > if slip && !p.hessian { 0.75 } else { 0.25 } {
                        delta = (2.0 * delta).min(4.0);
                    }
                    if d_cur <= DEFECT_TOL && step < STEP_TOL {
                        status = Status::Converged;
                        reason = "defect ≤ 1e-6 and the largest scaled step < 1e-4";
                    } else if d_cur <= DEFECT_TOL && dphi < COST_RTOL * phi_cur {
                        status = Status::Converged;
                        reason = "defect ≤ 1e-6 and the accepted step changed the merit by < 1e-7 (relative)";
                    }
                }
                _ => {
                    if pred <= 1e-12 * phi_cur.abs().max(1.0) && d_cur <= DEFECT_TOL {
                        status = Status::Converged;
                        reason = "defect ≤ 1e-6 and the convex model predicts no further decrease";
                    }
                    delta *= 0.5;
                }
            }
        }
        let report = Progress {
            iteration: iterations,
            time: t_cur,
            defect: d_cur,
            trust_radius: delta,
            accepted,
            solver_iterations: cache.last_iterations,
        };
        history.push(report);
        merits.push(phi_cur);
        if !progress(&report) {
            return Err(Error::invalid("the solve was cancelled by the progress callback"));
        }
        if status == Status::Converged {
            break;
        }
        if delta < 1e-6 {
            status = if d_cur <= DEFECT_TOL { Status::Converged } else { Status::Stalled };
            reason = if d_cur <= DEFECT_TOL {
                "defect ≤ 1e-6 and the trust region collapsed (no better point nearby)"
            } else {
                "the trust region collapsed with the defect above 1e-6"
            };
            break;
        }
        // Cost-change tests over a window of iterations (the merit never increases).
        if merits.len() > CONVERGED_WINDOW
            && d_cur <= DEFECT_TOL
            && merits[merits.len() - 1 - CONVERGED_WINDOW] - phi_cur <= CONVERGED_RTOL * phi_cur
        {
            status = Status::Converged;
            reason = "defect ≤ 1e-6 and the merit improved by < 1e-7 (relative) over 5 iterations";
            break;
        }
        if merits.len() > STALL_WINDOW && merits[merits.len() - 1 - STALL_WINDOW] - phi_cur <= STALL_RTOL * phi_cur {
            status = Status::Stalled;
            reason = "the merit improved by < 1e-5 (relative) over 20 iterations";
            break;
        }
    }
    if status == Status::MaxIterations {
        reason = "the iteration budget ran out";
    }
    let Some((_, defect, _, dt)) = p.evaluate(&cur) else {
        return Err(Error::numerical("the final iterate leaves the model's domain"));
    };
    Ok(Solution { iterate: cur, dt, defect, iterations, status, reason, history })
}

/// The trial point `cur + D w` (start fixed, clamped to the bounds) and the largest scaled step.
fn apply_step(p: &Problem, cur: &Iterate, w: &[f64], sx: &State, su: &Input) -> (Iterate, f64) {
    let nx = p.nx();
    let blk = nx + 2;
    let mut trial = cur.clone();
    let mut step = 0.0f64;
    for i in 0..=p.intervals {
        for c in 0..nx {
            trial.x[i][c] += sx[c] * w[i * blk + c];
            step = step.max(w[i * blk + c].abs());
        }
        if i < p.intervals {
            for j in 0..2 {
                trial.u[i][j] += su[j] * w[i * blk + nx + j];
                step = step.max(w[i * blk + nx + j].abs());
            }
        }
    }
    trial.x[0] = p.x0;
    clamp(p, &mut trial);
    (trial, step)
}

/// `A w` for a CSC matrix.
fn mat_vec(a: &CscMatrix<f64>, w: &[f64]) -> Vec<f64> {
    let mut out = vec![0.0; a.m];
    for (j, wj) in w.iter().enumerate().take(a.n) {
        for k in a.colptr[j]..a.colptr[j + 1] {
            out[a.rowval[k]] += a.nzval[k] * wj;
        }
    }
    out
}

/// The MF car's trust-region factor on ax: near the friction-ellipse limits the peak force
/// `D = μ Fz √(1 − (Fx/Fxmax)²)` and `B = BCD/(C D)` change violently with ax (the square root's
/// slope grows without bound), so the step in ax is limited in proportion to
/// `√(1 − (Fx/Fxmax)²)` of the more used axle (1 at ax = 0, about 0.03 at the limits).
fn ax_trust(p: &Problem, ax: f64) -> f64 {
    let Vehicle::Bicycle { chassis, tyres: Tyres::MagicFormula(mf) } = p.vehicle else { return 1.0 };
    let l = mf.loads(&chassis, ax);
    let radicand = (1.0 - l.usage[0].max(l.usage[1])).max(0.0);
    (radicand.sqrt() / 0.5).clamp(0.03, 1.0)
}

/// Keep an iterate inside the bounds (removes the solver's tolerance-level excursions).
fn clamp(p: &Problem, it: &mut Iterate) {
    let nx = p.nx();
    for x in &mut it.x {
        for c in 0..nx {
            x[c] = x[c].clamp(p.x_lb[c], p.x_ub[c]);
        }
    }
    for u in &mut it.u {
        for j in 0..2 {
            u[j] = u[j].clamp(p.u_lb[j], p.u_ub[j]);
        }
    }
}

/// The state bounds of spec §5.3: |n| ≤ w, |ξ| ≤ 1, 0.5 ≤ v ≤ vMax, |vy| ≤ 20, |r| ≤ 5.
pub fn state_bounds(half_width: f64, v_max: f64) -> (State, State) {
    let mut lb = [0.0; 5];
    let mut ub = [0.0; 5];
    lb[N] = -half_width;
    ub[N] = half_width;
    lb[XI] = -1.0;
    ub[XI] = 1.0;
    lb[V] = 0.5;
    ub[V] = v_max;
    lb[VY] = -20.0;
    ub[VY] = 20.0;
    lb[R] = -5.0;
    ub[R] = 5.0;
    (lb, ub)
}

/// Input bounds: point mass `|at|, |an| ≤ aMax`; bicycle `ax` in ±aMax (MF: also inside the
/// friction-ellipse range), `|δ| ≤ 1`.
pub fn input_bounds(vehicle: &Vehicle, a_max: f64) -> (Input, Input) {
    match vehicle {
        Vehicle::PointMass => ([-a_max, -a_max], [a_max, a_max]),
        Vehicle::Bicycle { chassis, tyres } => {
            let (lo, hi) = match tyres {
                Tyres::Linear(_) => (-a_max, a_max),
                Tyres::MagicFormula(mf) => {
                    let (lo, hi) = mf.ax_range(chassis);
                    (lo.max(-a_max), hi.min(a_max))
                }
            };
            ([lo, -1.0], [hi, 1.0])
        }
    }
}
