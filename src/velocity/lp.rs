//! The thesis' discretised method (spec §3.3–§3.6) as a **teaching mode**: zero-order-hold jerk,
//! exact discretisation, one feasibility LP per horizon, solved with Clarabel in the sparse
//! form, and a search over the horizon that always terminates.
//!
//! * LP (sparse, spec §3.5): variables `z = [u_0..u_{N−1}, x_1..x_N, ε]`; dynamics
//!   `x_{k+1} = Ad x_k + Bd u_k` as equalities; bounds on `u_k` (all k) and on `v_k`, `a_k` at
//!   **k = 1..N−1** (corrected indexing, E8: the state at k = 0 is given, the one at N is fixed);
//!   terminal conditions relaxed to `|x_N − xf| <= ε`, minimise `ε` (the "ε-LP": always
//!   solvable, feasible iff `ε* ≈ 0`).
//! * Every "feasible" answer is verified: jerks clipped to the bound, minimum-norm terminal
//!   correction, exact re-simulation, bounds re-checked at the samples.
//! * Searches (never the thesis' doubling from k = 1 alone, which can loop forever, E9/E12):
//!   - **fixed Ts** (`ts` given): `k` from the jerk-only lower bound `⌈tf_J/Ts⌉`, gallop
//!     `k_lo, k_lo+1, k_lo+3, k_lo+7, …` up to `k_max`, then bisection;
//!   - **fixed N** (default, `steps` = 100): `Ts = tf/N`, fine gallop `tf_J (1 + 1e-4·2^i)`,
//!     then bisection on `tf` to 1e-6 relative (spec N3);
//!   - **thesis doubling** (`Search::ThesisDoubling`, fixed Ts): `k = 1, 2, 4, …` capped at
//!     `k_max`, kept to demonstrate E9.
//!
//!   Each search stops after `max_lp_calls` LPs and reports every call in [`LpReport::calls`].
//! * Prop. 2's sufficient conditions are evaluated and reported ([`Prop2`]); only (1.37)–(1.38)
//!   (states inside the bounds) are hard errors.
//!
//! Work is done in normalised units (`sf = 1`, `jMax = 1`).

use super::{bounded, jerk_only, residual, Kin, Problem, Segment, Request};
use crate::error::{check, Error, Result};
use clarabel::algebra::CscMatrix;
use clarabel::solver::{DefaultSettingsBuilder, DefaultSolver, IPSolver, NonnegativeConeT, SolverStatus, ZeroConeT};

/// Largest number of steps of one LP (one LP costs about `N` times a constant: sparse
/// interior point). What one call may spend in total is [`LpOptions::max_work`].
pub const MAX_STEPS: usize = 2_000;
/// Default work budget of one search ([`LpOptions::max_work`]): the sum of the steps of all
/// its LPs. Measured cost: about 0.35 ms per step and LP in Chromium (N = 1000: 0.34 s per LP),
/// so 6,000 keeps one call within about 2 s there (e.g. N = 100: ~13 LPs, 0.5 s; N = 400:
/// ~13 LPs, 1.8 s). When the next LP would exceed it the search stops: with a feasible horizon
/// found it returns it (with a warning that the bisection did not converge), without one it is
/// an error that says to use fewer steps.
pub const MAX_WORK: usize = 6_000;
/// Default number of steps of the fixed-N search.
pub const DEFAULT_STEPS: usize = 100;
/// Threshold on the optimal ε (normalised units) for "feasible".
pub const TOL_EPS: f64 = 1e-7;

/// How the horizon is searched.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Search {
    /// Fixed number of steps, bisection on `tf` (recommended).
    FixedSteps,
    /// Fixed `Ts`, gallop in `k` from the jerk-only lower bound, then bisection.
    FixedTs,
    /// The thesis' doubling `k = 1, 2, 4, …` then bisection (fixed `Ts`, capped at `k_max`).
    ThesisDoubling,
}

/// Options of the LP teaching mode.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LpOptions {
    /// How the horizon is searched (default [`Search::FixedSteps`]).
    pub search: Search,
    /// Sampling time (s) for the fixed-Ts searches.
    pub ts: f64,
    /// Number of steps for the fixed-N search.
    pub steps: usize,
    /// Largest `k` tried by the fixed-Ts searches (default `min(20·k_lo + 1000, MAX_STEPS)`).
    pub k_max: Option<usize>,
    /// Budget of LP solves.
    pub max_lp_calls: usize,
    /// Work budget: the sum of the steps of all LPs of the search (default [`MAX_WORK`]).
    pub max_work: usize,
    /// Tighten the velocity bounds by `jMax·Ts²/8` so that they also hold between samples.
    pub tighten: bool,
}

impl Default for LpOptions {
    fn default() -> Self {
        Self { search: Search::FixedSteps, ts: 0.01, steps: DEFAULT_STEPS, k_max: None, max_lp_calls: 80, max_work: MAX_WORK, tighten: false }
    }
}

impl LpOptions {
    /// `ts` given → fixed-Ts search; otherwise fixed-N with `steps` (default 100).
    pub fn from_request(r: &Request) -> Result<Self> {
        let mut o = Self::default();
        if let Some(ts) = r.ts {
            o.ts = check::positive("ts", ts)?;
            check::bounded("ts", ts, super::INPUT_LIMIT)?;
            o.search = Search::FixedTs;
        } else if let Some(n) = r.steps {
            o.steps = check::count("steps", n, 2, MAX_STEPS)?;
        }
        Ok(o)
    }
}

/// One LP solve, for display.
#[derive(Debug, Clone, PartialEq)]
pub struct LpCall {
    /// Horizon `N·Ts` (s).
    pub tf: f64,
    /// Number of steps `N` (`kf` in the spec) of this LP.
    pub steps: usize,
    /// Sampling time `Ts` (s) of this LP.
    pub ts: f64,
    /// How the LP ended (shown as "Solved", "PrimalInfeasible", ...).
    pub status: LpStatus,
    /// Interior-point iterations Clarabel took (0 when not run).
    pub iterations: u32,
    /// Optimal terminal slack ε (normalised units; NaN when not solved).
    pub epsilon: f64,
    /// The verdict after verification.
    pub feasible: bool,
}

/// How one LP of the search ended.
#[derive(Debug, Clone, PartialEq)]
pub enum LpStatus {
    /// Not solved: no steps or a sampling time that is not positive and finite.
    NotRun,
    /// Clarabel rejected its settings (the detail is Clarabel's).
    SettingsError(String),
    /// Clarabel could not set the problem up (the detail is Clarabel's).
    SetupError(String),
    /// Clarabel's own status.
    Solver(SolverStatus),
    /// Clarabel solved it, but the jerk sequence failed the exact verification.
    VerificationFailed(SolverStatus),
}

impl std::fmt::Display for LpStatus {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            LpStatus::NotRun => f.write_str("NotRun"),
            LpStatus::SettingsError(e) => write!(f, "SettingsError({e})"),
            LpStatus::SetupError(e) => write!(f, "SetupError({e})"),
            LpStatus::Solver(s) => write!(f, "{s:?}"),
            LpStatus::VerificationFailed(s) => write!(f, "{s:?} (verification failed)"),
        }
    }
}

/// Prop. 2 (sufficient conditions for existence), evaluated on the request.
#[derive(Debug, Clone, PartialEq)]
pub struct Prop2 {
    /// All conditions hold: a solution of the continuous problem is guaranteed.
    pub holds: bool,
    /// Each condition that fails, in words.
    pub failed: Vec<String>,
    /// The reference distance `sref` (m) of condition (1.43) (NaN when not applicable).
    pub sref: f64,
}

/// Result of the LP teaching mode.
#[derive(Debug, Clone, PartialEq)]
pub struct LpReport {
    /// Duration found `N·Ts` (s).
    pub tf: f64,
    /// Sampling time `Ts` (s) of the returned profile.
    pub ts: f64,
    /// Number of steps `N` of the returned profile.
    pub steps: usize,
    /// The steps `(Ts, u_k)` in physical units.
    pub segments: Vec<Segment>,
    /// Every LP solved, in order.
    pub calls: Vec<LpCall>,
    /// The jerk-only optimum (s): a lower bound of every discrete solution.
    pub lower_bound: f64,
    /// Prop. 2 (spec §3.2, (1.37)–(1.43)) evaluated on the request.
    pub prop2: Prop2,
    /// Normalised terminal residual of the verified profile.
    pub terminal_error: f64,
    /// Largest velocity overshoot between samples (m/s; 0 when within bounds).
    pub inter_sample_overshoot: f64,
    /// Remarks (Prop. 2 not satisfied, budget exhausted, ...).
    pub warnings: Vec<String>,
}

/// Runs the LP teaching mode on validated data.
pub fn solve_problem(p: &Problem, o: &LpOptions) -> Result<LpReport> {
    if !p.is_jerk_only() {
        hard_bounds(p)?;
    }
    let prop2 = prop2(p);
    let mut warnings = Vec::new();
    if !prop2.holds {
        warnings.push(format!("existence not guaranteed (Prop. 2 fails: {})", prop2.failed.join("; ")));
    }
    let n = p.normalized();
    let t_scale = p.time_scale();
    let lower_n = jerk_only::best(&n).ok_or_else(|| Error::numerical("the jerk-only lower bound of the LP search failed"))?.tf;
    // The continuous optimum: where the fixed-N search starts (not a bound: the LP checks the
    // velocity only at the samples and can be slightly faster).
    let exact_n = super::optimum::solve(p).map_or(lower_n, |o| o.tf / t_scale);
    let lower = lower_n * t_scale;
    let mut calls: Vec<LpCall> = Vec::new();
    let max_calls = o.max_lp_calls.max(1);
    // Stop before the next LP (of `next` steps) would exceed the call or the work budget.
    let spent = |calls: &Vec<LpCall>, next: usize| calls.len() >= max_calls || calls.iter().map(|c| c.steps).sum::<usize>() + next > o.max_work;
    let run = |steps: usize, ts_n: f64, calls: &mut Vec<LpCall>| -> Option<Vec<f64>> {
        let (call, u) = feasibility_lp(&n, steps, ts_n, o.tighten);
        calls.push(LpCall { tf: call.tf * t_scale, ts: call.ts * t_scale, ..call });
        u
    };
    let found: Option<(usize, f64, Vec<f64>)> = match o.search {
        Search::FixedSteps => {
            let steps = o.steps.clamp(2, MAX_STEPS);
            let mut lo = 0.0;
            let mut hi: Option<(f64, Vec<f64>)> = None;
            if let Some(u) = run(steps, lower_n / steps as f64, &mut calls) {
                hi = Some((lower_n, u));
            } else {
                lo = lower_n;
                // Gallop from the continuous optimum (the LP optimum is within ~1e-4 of it),
                // upwards while infeasible, downwards (to the lower bound) while feasible.
                let t_e = exact_n.max(lower_n);
                for i in 0..=40 {
                    if spent(&calls, steps) {
                        break;
                    }
                    let t = t_e * (1.0 + 1e-5 * (2f64.powi(i) - 1.0));
                    if let Some(u) = run(steps, t / steps as f64, &mut calls) {
                        hi = Some((t, u));
                        break;
                    }
                    lo = t;
                }
                if lo == lower_n {
                    if let Some((h0, _)) = hi {
                        // Feasible at the continuous optimum already (sampled bounds): go down.
                        for i in 0..=40 {
                            let t = h0 * (1.0 - 1e-5 * 2f64.powi(i));
                            if t <= lower_n || spent(&calls, steps) {
                                break;
                            }
                            match run(steps, t / steps as f64, &mut calls) {
                                Some(u) => hi = Some((t, u)),
                                None => {
                                    lo = t;
                                    break;
                                }
                            }
                        }
                    }
                }
            }
            match hi {
                None => None,
                Some((mut h, mut hu)) => {
                    while h - lo > 1e-6 * h && !spent(&calls, steps) {
                        let m = 0.5 * (lo + h);
                        match run(steps, m / steps as f64, &mut calls) {
                            Some(u) => {
                                h = m;
                                hu = u;
                            }
                            None => lo = m,
                        }
                    }
                    if h - lo > 1e-6 * h {
                        warnings.push("LP budget exhausted before the bisection converged".into());
                    }
                    Some((steps, h / steps as f64, hu))
                }
            }
        }
        Search::FixedTs | Search::ThesisDoubling => {
            let ts_n = o.ts / t_scale;
            let need = (lower_n / ts_n - 1e-9).ceil();
            if need > MAX_STEPS as f64 {
                return Err(Error::invalid(format!(
                    "ts = {} is too small for this problem: it needs at least {need} steps (the limit is {MAX_STEPS}); use a larger ts or the fixed-steps mode",
                    o.ts
                )));
            }
            let k_lo = (need as usize).max(1);
            let k_max = o.k_max.unwrap_or(20 * k_lo + 1000).min(MAX_STEPS);
            let mut last_bad = if o.search == Search::FixedTs { k_lo - 1 } else { 0 };
            let mut good: Option<(usize, Vec<f64>)> = None;
            let mut exhausted = false;
            let mut i = 0u32;
            loop {
                let k = match o.search {
                    Search::FixedTs => k_lo + (1usize << i.min(40)) - 1,
                    _ => 1usize << i.min(40),
                };
                if k > k_max {
                    break;
                }
                if spent(&calls, k) {
                    exhausted = true;
                    break;
                }
                if let Some(u) = run(k, ts_n, &mut calls) {
                    good = Some((k, u));
                    break;
                }
                last_bad = k;
                i += 1;
            }
            match good {
                None if exhausted => {
                    return Err(Error::invalid(format!(
                        "the LP search ran out of its work budget ({} steps over all LPs, {} LPs tried up to k = {last_bad}) before finding a feasible horizon at ts = {}; use a larger ts or the fixed-steps mode with fewer steps",
                        o.max_work,
                        calls.len(),
                        o.ts
                    )));
                }
                None => {
                    let kind = if o.search == Search::ThesisDoubling { "the thesis' doubling" } else { "the gallop" };
                    return Err(Error::infeasible(format!(
                        "no feasible horizon: {kind} tried {} LPs at ts = {} up to k = {} (tf = {:.6} s) and found none; the feasible duration window may be narrower than ts (errata E9/E12): try a smaller ts or the fixed-steps mode{}",
                        calls.len(),
                        o.ts,
                        last_bad,
                        last_bad as f64 * o.ts,
                        if prop2.holds { "" } else { "; note that Prop. 2 does not guarantee a solution here" }
                    )));
                }
                Some((mut h, mut hu)) => {
                    let mut l = last_bad;
                    while h - l > 1 && !spent(&calls, (h + l) / 2) {
                        let m = (h + l) / 2;
                        match run(m, ts_n, &mut calls) {
                            Some(u) => {
                                h = m;
                                hu = u;
                            }
                            None => l = m,
                        }
                    }
                    if h - l > 1 {
                        warnings.push("LP budget exhausted before the bisection converged".into());
                    }
                    Some((h, ts_n, hu))
                }
            }
        }
    };
    let Some((steps, ts_n, u)) = found else {
        let last = calls.last().map_or_else(String::new, |c| c.status.to_string());
        if spent(&calls, o.steps) {
            return Err(Error::invalid(format!(
                "the LP search ran out of its work budget ({} steps over all LPs, {} LPs of {} steps) before finding a feasible horizon; use fewer steps (or the exact method)",
                o.max_work,
                calls.len(),
                o.steps
            )));
        }
        return Err(Error::infeasible(format!(
            "no feasible horizon: {} LPs with {} steps up to tf = {:.6} s found none (last status {last}){}",
            calls.len(),
            o.steps,
            calls.iter().map(|c| c.tf).fold(0.0, f64::max),
            if prop2.holds { "" } else { "; Prop. 2 does not guarantee a solution here" }
        )));
    };
    let steps_n: Vec<Segment> = u.iter().map(|&x| Segment { duration: ts_n, jerk: x }).collect();
    let end = super::propagate(n.start(), &steps_n);
    let terminal_error = residual(&n, end, ts_n * steps as f64);
    let segments = p.denormalize(&steps_n);
    let ts = ts_n * t_scale;
    // Inter-sample velocity overshoot (physical units).
    let mut over = 0.0_f64;
    let mut k = p.start();
    for g in &segments {
        if g.jerk != 0.0 {
            let t = -k.a / g.jerk;
            if t > 0.0 && t < g.duration {
                let v = k.step(t, g.jerk).v;
                over = over.max(v - p.v_max).max(p.v_min - v);
            }
        }
        k = k.step(g.duration, g.jerk);
    }
    if over > 0.0 {
        warnings.push(format!("velocity exceeds its bound between samples by up to {over:.3e} m/s (at most jMax·Ts²/8)"));
    }
    Ok(LpReport {
        tf: ts * steps as f64,
        ts,
        steps,
        segments,
        calls,
        lower_bound: lower,
        prop2,
        terminal_error,
        inter_sample_overshoot: over.max(0.0),
        warnings,
    })
}

/// Conditions (1.37)–(1.38): both boundary states inside the bounds (necessary).
fn hard_bounds(p: &Problem) -> Result<()> {
    bounded::check_boundary(p)
}

/// Prop. 2 (spec §3.2, cleaned), in physical units.
pub fn prop2(p: &Problem) -> Prop2 {
    if p.is_jerk_only() {
        return Prop2 { holds: true, failed: vec![], sref: f64::NAN };
    }
    let j = p.j_max;
    let mut failed = Vec::new();
    if p.a0 >= 0.0 && p.v0 + p.a0 * p.a0 / (2.0 * j) > p.v_max {
        failed.push("(1.39) v0 + a0²/(2jMax) <= vMax".to_string());
    }
    if p.a0 < 0.0 && p.v0 - p.a0 * p.a0 / (2.0 * j) < 0.0 {
        failed.push("(1.40) v0 − a0²/(2jMax) >= 0".to_string());
    }
    if p.af >= 0.0 && p.vf - p.af * p.af / (2.0 * j) < 0.0 {
        failed.push("(1.41) vf − af²/(2jMax) >= 0".to_string());
    }
    if p.af < 0.0 && p.vf + p.af * p.af / (2.0 * j) > p.v_max {
        failed.push("(1.42) vf + af²/(2jMax) <= vMax".to_string());
    }
    // sref in four steps.
    let d1 = p.a0.abs() / j;
    let k1 = Kin::new(0.0, p.v0, p.a0).step(d1, -p.a0.signum() * j);
    let (s1, v1) = (k1.s, k1.v);
    let d2 = p.af.abs() / j;
    let v2 = p.vf - p.af.signum() * p.af * p.af / (2.0 * j);
    let s2 = Kin::new(0.0, v2, 0.0).step(d2, p.af.signum() * j).s;
    let dv = (v1 - v2).abs();
    let sc = if (j * dv).sqrt() <= p.a_max {
        (v1 + v2) * (dv / j).sqrt()
    } else {
        0.5 * (v1 * v1 - v2 * v2).abs() / p.a_max + 0.5 * p.a_max * (v1 + v2) / j
    };
    let sref = s1 + sc + s2;
    if p.sf < sref {
        failed.push(format!("(1.43) sf >= sref = {sref:.6}"));
    }
    if p.v_min > 0.0 {
        failed.push("Prop. 2 assumes vMin <= 0".to_string());
    }
    Prop2 { holds: failed.is_empty(), failed, sref }
}

/// One ε-LP at `steps` steps of `ts` (normalised units). Returns the call record (normalised
/// times) and, when feasible and verified, the jerk sequence.
#[allow(clippy::needless_range_loop)] // row-by-row assembly reads best with explicit indices
pub fn feasibility_lp(n: &Problem, steps: usize, ts: f64, tighten: bool) -> (LpCall, Option<Vec<f64>>) {
    let mut call = LpCall { tf: ts * steps as f64, steps, ts, status: LpStatus::NotRun, iterations: 0, epsilon: f64::NAN, feasible: false };
    if steps == 0 || !(ts > 0.0) || !ts.is_finite() {
        return (call, None);
    }
    let nn = steps;
    let nvar = 4 * nn + 1;
    let iu = |k: usize| k;
    let ix = |k: usize, c: usize| nn + 3 * (k - 1) + c; // k = 1..=N
    let ie = 4 * nn;
    let ad = [[1.0, ts, ts * ts / 2.0], [0.0, 1.0, ts], [0.0, 0.0, 1.0]];
    let bd = [ts * ts * ts / 6.0, ts * ts / 2.0, ts];
    let x0 = [0.0, n.v0, n.a0];
    let xf = [n.sf, n.vf, n.af];
    let (mut ri, mut ci, mut vv, mut b) = (Vec::new(), Vec::new(), Vec::new(), Vec::new());
    let mut row = 0usize;
    // Dynamics (zero cone).
    for k in 0..nn {
        for c in 0..3 {
            ri.push(row);
            ci.push(ix(k + 1, c));
            vv.push(1.0);
            ri.push(row);
            ci.push(iu(k));
            vv.push(-bd[c]);
            if k == 0 {
                b.push((0..3).map(|d| ad[c][d] * x0[d]).sum());
            } else {
                for d in 0..3 {
                    if ad[c][d] != 0.0 {
                        ri.push(row);
                        ci.push(ix(k, d));
                        vv.push(-ad[c][d]);
                    }
                }
                b.push(0.0);
            }
            row += 1;
        }
    }
    let m_eq = row;
    let le = |ri: &mut Vec<usize>, ci: &mut Vec<usize>, vv: &mut Vec<f64>, b: &mut Vec<f64>, row: &mut usize, col: usize, coef: f64, rhs: f64| {
        ri.push(*row);
        ci.push(col);
        vv.push(coef);
        b.push(rhs);
        *row += 1;
    };
    // Terminal |x_N − xf| <= ε.
    for c in 0..3 {
        le(&mut ri, &mut ci, &mut vv, &mut b, &mut row, ix(nn, c), 1.0, xf[c]);
        ri.push(row - 1);
        ci.push(ie);
        vv.push(-1.0);
        le(&mut ri, &mut ci, &mut vv, &mut b, &mut row, ix(nn, c), -1.0, -xf[c]);
        ri.push(row - 1);
        ci.push(ie);
        vv.push(-1.0);
    }
    // Jerk bounds.
    for k in 0..nn {
        le(&mut ri, &mut ci, &mut vv, &mut b, &mut row, iu(k), 1.0, n.j_max);
        le(&mut ri, &mut ci, &mut vv, &mut b, &mut row, iu(k), -1.0, n.j_max);
    }
    // State bounds at k = 1..N−1 (E8).
    let margin = if tighten { n.j_max * ts * ts / 8.0 } else { 0.0 };
    for k in 1..nn {
        if n.v_max.is_finite() {
            le(&mut ri, &mut ci, &mut vv, &mut b, &mut row, ix(k, 1), 1.0, n.v_max - margin);
        }
        if n.v_min.is_finite() {
            le(&mut ri, &mut ci, &mut vv, &mut b, &mut row, ix(k, 1), -1.0, -(n.v_min + margin));
        }
        if n.a_max.is_finite() {
            le(&mut ri, &mut ci, &mut vv, &mut b, &mut row, ix(k, 2), 1.0, n.a_max);
            le(&mut ri, &mut ci, &mut vv, &mut b, &mut row, ix(k, 2), -1.0, n.a_max);
        }
    }
    let m = row;
    let a = CscMatrix::new_from_triplets(m, nvar, ri, ci, vv);
    let pm = CscMatrix::<f64>::zeros((nvar, nvar));
    let mut q = vec![0.0; nvar];
    q[ie] = 1.0;
    let cones = [ZeroConeT(m_eq), NonnegativeConeT(m - m_eq)];
    let settings = match DefaultSettingsBuilder::default().verbose(false).max_iter(200).build() {
        Ok(s) => s,
        Err(e) => {
            call.status = LpStatus::SettingsError(format!("{e:?}"));
            return (call, None);
        }
    };
    let mut solver = match DefaultSolver::new(&pm, &q, &a, &b, &cones, settings) {
        Ok(s) => s,
        Err(e) => {
            call.status = LpStatus::SetupError(format!("{e:?}"));
            return (call, None);
        }
    };
    solver.solve();
    let sol = &solver.solution;
    call.status = LpStatus::Solver(sol.status);
    call.iterations = sol.iterations;
    if !matches!(sol.status, SolverStatus::Solved | SolverStatus::AlmostSolved) {
        return (call, None);
    }
    call.epsilon = sol.x[ie];
    if !(call.epsilon <= TOL_EPS) {
        return (call, None);
    }
    let u: Vec<f64> = sol.x[..nn].to_vec();
    match verify_and_correct(n, u, ts) {
        Some(u) => {
            call.feasible = true;
            (call, Some(u))
        }
        None => {
            call.status = LpStatus::VerificationFailed(sol.status);
            (call, None)
        }
    }
}

/// Clips the jerks, removes the terminal error by a minimum-norm correction (three rounds),
/// re-simulates exactly and checks the bounds at the samples.
fn verify_and_correct(n: &Problem, mut u: Vec<f64>, ts: f64) -> Option<Vec<f64>> {
    let nn = u.len();
    let tf = ts * nn as f64;
    // Columns of Heq: effect of u_j on x_N.
    let h: Vec<[f64; 3]> = (0..nn)
        .map(|jx| {
            let t = (nn - 1 - jx) as f64 * ts;
            [ts * ts * ts / 6.0 + ts * ts / 2.0 * t + ts * t * t / 2.0, ts * ts / 2.0 + ts * t, ts]
        })
        .collect();
    let sim = |u: &[f64]| u.iter().fold(n.start(), |k, &x| k.step(ts, x));
    for x in u.iter_mut() {
        *x = x.clamp(-n.j_max, n.j_max);
    }
    for _ in 0..3 {
        let e = sim(&u);
        let r = [n.sf - e.s, n.vf - e.v, n.af - e.a];
        // G = H Hᵀ, solve G y = r, Δu = Hᵀ y.
        let mut g = [[0.0; 3]; 3];
        for col in &h {
            for (i, gi) in g.iter_mut().enumerate() {
                for (j, gij) in gi.iter_mut().enumerate() {
                    *gij += col[i] * col[j];
                }
            }
        }
        let y = jerk_only::solve3(g, r)?;
        for (x, col) in u.iter_mut().zip(&h) {
            *x = (*x + col[0] * y[0] + col[1] * y[1] + col[2] * y[2]).clamp(-n.j_max, n.j_max);
        }
    }
    let e = sim(&u);
    if residual(n, e, tf) > 1e-8 {
        return None;
    }
    let vscale = [n.v_max, n.v_min, n.v0, n.vf].iter().filter(|x| x.is_finite()).fold(1e-300_f64, |m, x| m.max(x.abs()));
    let mut k = n.start();
    for &x in &u[..nn - 1] {
        k = k.step(ts, x);
        if k.v > n.v_max + 1e-7 * vscale || k.v < n.v_min - 1e-7 * vscale || k.a.abs() > n.a_max * (1.0 + 1e-7) {
            return None;
        }
    }
    Some(u)
}
