//! One MPC solve of problem (10) on clarabel, sparse layout (spec §4.1, §4.4).
//!
//! Decision vector z = [ξ_1 … ξ_N (4N) | u_0 … u_{N−1} (2N) | σ (4)], the current state ξ_0 is
//! data. Rows, in cone order:
//! * Zero (4N): ξ_{k+1} − A_k ξ_k − B_k u_k = c_k (LTV: step k linearised about (ξ̂_k, û_k));
//! * Nonneg: the (shrunk) cell box at k = 1…N−1; the speed box of cell j1 (particle) or a = 0 and
//!   the turn-rate box (aircraft); the soft terminal rows (exit line crossed within the last step, tangential range, heading
//!   range, speed range, each relaxed by its slack); slack signs;
//! * SOC(3) per step (particle): ‖(v̂_k ω_k / f_lat, a_k / f_lon)‖ ≤ 1, v̂ frozen.
//!
//! Objective ℓ = ρ_a a² + ρ_ω ω², Λ = −w_v v_N, W·σ. P is upper-triangular (diagonal here).

use super::grid::Edge;
use super::model::{linearize, Input, State, Vehicle};
use clarabel::algebra::CscMatrix;
use clarabel::solver::{
    DefaultSettingsBuilder, DefaultSolver, IPSolver, NonnegativeConeT, SecondOrderConeT, SolverStatus, SupportedConeT, ZeroConeT,
};

/// Weight ρ_a on a².
pub const RHO_A: f64 = 1.0;
/// Weight ρ_ω on ω².
pub const RHO_W: f64 = 0.1;
/// Weight w_v of the terminal speed reward.
pub const W_V: f64 = 1.0;
/// Weight W on the terminal slacks.
pub const W_SLACK: f64 = 1e3;
/// The cone of the friction ellipse is ‖·‖ ≤ 1 − this: an interior-point solution meets its
/// cone only to the solver's tolerance (an AlmostSolved step left 1 + 1.3e-6 on the maze), so
/// invariant 15 (≤ 1 + 1e-6) holds with room.
pub const ELLIPSE_MARGIN: f64 = 1e-5;

/// The terminal set X̂1 as rows: the exit edge line, a tangential range, a world-heading range
/// and a speed range.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Terminal {
    /// The exit edge j1|j2.
    pub edge: Edge,
    /// Tangential range on the edge.
    pub s_lo: f64,
    /// Tangential range on the edge.
    pub s_hi: f64,
    /// World heading range (unwrapped near the current heading).
    pub h_lo: f64,
    /// World heading range.
    pub h_hi: f64,
    /// Speed range [v_1, v̄_1].
    pub v_lo: f64,
    /// Speed range.
    pub v_hi: f64,
}

/// One MPC problem.
#[derive(Debug, Clone)]
pub struct Problem<'a> {
    /// The vehicle.
    pub vehicle: &'a Vehicle,
    /// Current state ξ_0.
    pub x0: State,
    /// Linearisation points (ξ̂_k, û_k), k = 0 … N−1 (length N sets the horizon).
    pub lin: &'a [(State, Input)],
    /// Step Δt.
    pub dt: f64,
    /// Position box [x_min, x_max, y_min, y_max] at k = 1 … N.
    pub cell: [f64; 4],
    /// Speed range in the cell (particle).
    pub v_range: (f64, f64),
    /// Terminal set.
    pub terminal: Terminal,
}

/// Solver outcome classes.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum MpcStatus {
    /// clarabel: Solved.
    Solved,
    /// clarabel: AlmostSolved (accepted).
    AlmostSolved,
    /// Anything else (infeasible, max iterations, numerical error, setup error).
    Failed,
}

/// The solution of one MPC problem.
#[derive(Debug, Clone, PartialEq)]
pub struct Solution {
    /// Status.
    pub status: MpcStatus,
    /// Predicted states ξ_0 … ξ_N.
    pub xs: Vec<State>,
    /// Inputs u_0 … u_{N−1}.
    pub us: Vec<Input>,
    /// Largest terminal slack.
    pub slack: f64,
    /// Dynamics residual ‖ξ_{k+1} − A_d ξ_k − B_d u_k − c_d‖∞ (invariant 14).
    pub residual: f64,
    /// Largest friction-ellipse value with the frozen v̂ (invariant 15; 0 for the aircraft).
    pub ellipse: f64,
    /// Interior-point iterations.
    pub iterations: u32,
    /// Size: variables, rows, cones.
    pub size: (usize, usize, usize),
}

struct Rows {
    ri: Vec<usize>,
    ci: Vec<usize>,
    vv: Vec<f64>,
    b: Vec<f64>,
}

impl Rows {
    fn row(&mut self, entries: &[(usize, f64)], rhs: f64) {
        let r = self.b.len();
        for &(c, v) in entries {
            if v != 0.0 {
                self.ri.push(r);
                self.ci.push(c);
                self.vv.push(v);
            }
        }
        self.b.push(rhs);
    }
}

/// The frozen speeds v̂_k of the ellipse: the larger of the linearisation speeds at both ends of
/// the step (option (b) of §3.3, LTV).
fn vhat(p: &Problem) -> Vec<f64> {
    let n = p.lin.len();
    (0..n)
        .map(|k| {
            let a = p.lin[k].0[3];
            let b = p.lin.get(k + 1).map_or(a + p.lin[k].1[0] * p.dt, |l| l.0[3]);
            a.max(b).max(0.0)
        })
        .collect()
}

/// Builds and solves problem (10).
pub fn solve(p: &Problem) -> Solution {
    let n = p.lin.len();
    let ix = |k: usize, i: usize| (k - 1) * 4 + i; // ξ_k, k ≥ 1
    let iu = |k: usize, i: usize| 4 * n + 2 * k + i;
    let is = |i: usize| 6 * n + i;
    let nvar = 6 * n + 4;
    let mut rows = Rows { ri: Vec::new(), ci: Vec::new(), vv: Vec::new(), b: Vec::new() };
    let lins: Vec<_> = p.lin.iter().map(|(x, u)| linearize(x, u, p.dt)).collect();
    // Dynamics.
    for (k, l) in lins.iter().enumerate() {
        for i in 0..4 {
            let mut e = vec![(ix(k + 1, i), 1.0), (iu(k, 0), -l.bd[i][0]), (iu(k, 1), -l.bd[i][1])];
            let mut rhs = l.cd[i];
            if k == 0 {
                rhs += (0..4).map(|j| l.ad[i][j] * p.x0[j]).sum::<f64>();
            } else {
                for j in 0..4 {
                    e.push((ix(k, j), -l.ad[i][j]));
                }
            }
            rows.row(&e, rhs);
        }
    }
    let m_eq = rows.b.len();
    let [x0, x1, y0, y1] = p.cell;
    for k in 1..n {
        rows.row(&[(ix(k, 0), 1.0)], x1);
        rows.row(&[(ix(k, 0), -1.0)], -x0);
        rows.row(&[(ix(k, 1), 1.0)], y1);
        rows.row(&[(ix(k, 1), -1.0)], -y0);
    }
    match p.vehicle {
        Vehicle::Particle(_) => {
            for k in 1..=n {
                rows.row(&[(ix(k, 3), 1.0)], p.v_range.1);
                rows.row(&[(ix(k, 3), -1.0)], -p.v_range.0);
            }
        }
        Vehicle::Aircraft(ac) => {
            let (wl, wh) = ac.omega_range();
            for k in 0..n {
                rows.row(&[(iu(k, 0), 1.0)], 0.0);
                rows.row(&[(iu(k, 0), -1.0)], 0.0);
                rows.row(&[(iu(k, 1), 1.0)], wh);
                rows.row(&[(iu(k, 1), -1.0)], -wl);
            }
        }
    }
    // Terminal rows on ξ_N.
    let t = &p.terminal;
    let (nx, ny) = t.edge.dir.unit();
    let (tx, ty) = t.edge.tangent();
    let (ox, oy) = t.edge.origin;
    let n_o = nx * ox + ny * oy;
    let t_o = tx * ox + ty * oy;
    // ξ_N has just crossed the exit line: 0 ≤ n·(p_N − o) ≤ v̄·Δt (the crossing lies in the
    // last step, so that some integer horizon always fits the arrival time).
    let reach = t.v_hi.max(p.x0[3]) * p.dt;
    rows.row(&[(ix(n, 0), nx), (ix(n, 1), ny), (is(0), -1.0)], n_o + reach);
    rows.row(&[(ix(n, 0), -nx), (ix(n, 1), -ny), (is(0), -1.0)], -n_o);
    // Tangential, heading and speed ranges at both ends of the last step: the crossing lies
    // between them, and each quantity is monotone over one step of the linear model.
    for kk in [n - 1, n] {
        if kk == 0 {
            continue;
        }
        rows.row(&[(ix(kk, 0), tx), (ix(kk, 1), ty), (is(1), -1.0)], t.s_hi + t_o);
        rows.row(&[(ix(kk, 0), -tx), (ix(kk, 1), -ty), (is(1), -1.0)], -(t.s_lo + t_o));
        rows.row(&[(ix(kk, 2), 1.0), (is(2), -1.0)], t.h_hi);
        rows.row(&[(ix(kk, 2), -1.0), (is(2), -1.0)], -t.h_lo);
        if let Vehicle::Particle(_) = p.vehicle {
            rows.row(&[(ix(kk, 3), 1.0), (is(3), -1.0)], t.v_hi);
            rows.row(&[(ix(kk, 3), -1.0), (is(3), -1.0)], -t.v_lo);
        }
    }
    for i in 0..4 {
        rows.row(&[(is(i), -1.0)], 0.0);
    }
    let m_nn = rows.b.len() - m_eq;
    let mut cones: Vec<SupportedConeT<f64>> = vec![ZeroConeT(m_eq), NonnegativeConeT(m_nn)];
    let vh = vhat(p);
    if let Vehicle::Particle(pp) = p.vehicle {
        for (k, &v) in vh.iter().enumerate() {
            rows.row(&[], 1.0 - ELLIPSE_MARGIN);
            rows.row(&[(iu(k, 1), -v / pp.f_lat)], 0.0);
            rows.row(&[(iu(k, 0), -1.0 / pp.f_lon)], 0.0);
            cones.push(SecondOrderConeT(3));
        }
    }
    let m = rows.b.len();
    let ncones = cones.len();
    let a = CscMatrix::new_from_triplets(m, nvar, rows.ri, rows.ci, rows.vv);
    let (rho_a, rho_w) = match p.vehicle {
        Vehicle::Particle(_) => (RHO_A, RHO_W),
        Vehicle::Aircraft(_) => (RHO_A, RHO_W * 1e3),
    };
    let (mut pr, mut pc, mut pv) = (Vec::new(), Vec::new(), Vec::new());
    for k in 0..n {
        for (i, w) in [(0, rho_a), (1, rho_w)] {
            pr.push(iu(k, i));
            pc.push(iu(k, i));
            pv.push(2.0 * w);
        }
    }
    let pm = CscMatrix::new_from_triplets(nvar, nvar, pr, pc, pv);
    let mut q = vec![0.0; nvar];
    if let Vehicle::Particle(_) = p.vehicle {
        q[ix(n, 3)] = -W_V;
    }
    for i in 0..4 {
        q[is(i)] = W_SLACK;
    }
    let failed = |size| Solution {
        status: MpcStatus::Failed,
        xs: Vec::new(),
        us: Vec::new(),
        slack: f64::INFINITY,
        residual: f64::INFINITY,
        ellipse: f64::INFINITY,
        iterations: 0,
        size,
    };
    let size = (nvar, m, ncones);
    let Ok(settings) = DefaultSettingsBuilder::default().verbose(false).max_iter(100).build() else {
        return failed(size);
    };
    let Ok(mut solver) = DefaultSolver::new(&pm, &q, &a, &rows.b, &cones, settings) else {
        return failed(size);
    };
    solver.solve();
    let sol = &solver.solution;
    let status = match sol.status {
        SolverStatus::Solved => MpcStatus::Solved,
        SolverStatus::AlmostSolved => MpcStatus::AlmostSolved,
        _ => MpcStatus::Failed,
    };
    if status == MpcStatus::Failed || sol.x.iter().any(|v| !v.is_finite()) {
        let mut f = failed(size);
        f.iterations = sol.iterations;
        return f;
    }
    let z = &sol.x;
    let mut xs = vec![p.x0];
    let mut us = Vec::with_capacity(n);
    for k in 0..n {
        xs.push([z[ix(k + 1, 0)], z[ix(k + 1, 1)], z[ix(k + 1, 2)], z[ix(k + 1, 3)]]);
        us.push([z[iu(k, 0)], z[iu(k, 1)]]);
    }
    let slack = (0..4).map(|i| z[is(i)].max(0.0)).fold(0.0, f64::max);
    let mut residual: f64 = 0.0;
    for (k, l) in lins.iter().enumerate() {
        for i in 0..4 {
            let pred: f64 = (0..4).map(|j| l.ad[i][j] * xs[k][j]).sum::<f64>() + l.bd[i][0] * us[k][0] + l.bd[i][1] * us[k][1] + l.cd[i];
            residual = residual.max((xs[k + 1][i] - pred).abs());
        }
    }
    let ellipse = match p.vehicle {
        Vehicle::Particle(pp) => us
            .iter()
            .zip(&vh)
            .map(|(u, &v)| (v * u[1] / pp.f_lat).powi(2) + (u[0] / pp.f_lon).powi(2))
            .fold(0.0, f64::max),
        Vehicle::Aircraft(_) => 0.0,
    };
    Solution { status, xs, us, slack, residual, ellipse, iterations: sol.iterations, size }
}
