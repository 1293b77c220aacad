//! Derivative-free minimisation shared by the planners: the Nelder–Mead simplex of the `argmin`
//! crate behind one helper, with restarts from the best point and an evaluation budget.
//!
//! Deterministic: no random numbers; the same function and start give the same bits.
//!
//! * [`nelder_mead`] — one argmin run from a given simplex, at most `max_iters` iterations
//!   (and, optionally, a hard cap on evaluations: the run stops at the cap and returns the best
//!   point evaluated so far, so a caller with a frame budget is never overrun).
//! * [`minimize`] — runs from a fresh axis-aligned simplex around the best point (edges
//!   `steps × 1, ½, ¼, 1, …`) until a run meets the tolerance and no longer improves, or the
//!   budget is spent.

use crate::error::{Error, Result};
use argmin::core::{CostFunction, Executor, State};
use argmin::solver::neldermead::NelderMead;
use std::cell::RefCell;

/// Settings of [`minimize`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Settings {
    /// Largest number of cost evaluations, all runs together.
    pub max_evaluations: usize,
    /// Largest number of runs after the first.
    pub restarts: usize,
    /// A run stops when the standard deviation of the simplex costs falls below this.
    pub sd_tolerance: f64,
    /// A run "improves" when it lowers the best cost by more than this.
    pub improvement: f64,
    /// Stop exactly at `max_evaluations` (the best point so far is returned); otherwise a run
    /// may overrun it by up to one shrink step (n evaluations).
    pub hard_budget: bool,
}

impl Default for Settings {
    fn default() -> Self {
        Self { max_evaluations: 4_000, restarts: 6, sd_tolerance: 1e-10, improvement: 1e-9, hard_budget: true }
    }
}

/// Result of [`minimize`].
#[derive(Debug, Clone, PartialEq)]
pub struct Minimum {
    /// The best point found.
    pub x: Vec<f64>,
    /// Its cost.
    pub f: f64,
    /// Cost evaluations used.
    pub evaluations: usize,
    /// Nelder–Mead runs.
    pub runs: usize,
    /// True when the last run met the tolerance without improving; false when the budget ran out.
    pub converged: bool,
}

/// Result of one [`nelder_mead`] run.
#[derive(Debug, Clone, PartialEq)]
pub struct Run {
    /// The best point (argmin's best state; with a hard cap, the best evaluated point).
    pub x: Vec<f64>,
    /// Its cost.
    pub f: f64,
    /// Iterations done.
    pub iterations: u64,
    /// Cost evaluations done.
    pub evaluations: usize,
    /// The simplex met the tolerance before `max_iters`.
    pub met_tolerance: bool,
}

/// (evaluations, best point, best cost)
type Track = (usize, Vec<f64>, f64);

struct Wrapped<'a, F: FnMut(&[f64]) -> f64 + ?Sized> {
    f: &'a RefCell<&'a mut F>,
    track: &'a RefCell<Track>,
    cap: Option<usize>,
}

impl<F: FnMut(&[f64]) -> f64 + ?Sized> CostFunction for Wrapped<'_, F> {
    type Param = Vec<f64>;
    type Output = f64;
    fn cost(&self, x: &Self::Param) -> std::result::Result<f64, argmin::core::Error> {
        let mut t = self.track.borrow_mut();
        if self.cap.is_some_and(|c| t.0 >= c) {
            return Err(argmin::core::Error::msg("evaluation budget spent"));
        }
        t.0 += 1;
        let v = (self.f.borrow_mut())(x);
        let v = if v.is_nan() { f64::MAX } else { v };
        if v < t.2 {
            t.1.clone_from(x);
            t.2 = v;
        }
        Ok(v)
    }
}

/// One Nelder–Mead run of argmin from `simplex` (n + 1 points of dimension n), at most
/// `max_iters` iterations, stopping when the standard deviation of the simplex costs is below
/// `sd_tolerance`. With `max_evaluations`, the run is cut at that many evaluations (it must
/// allow at least the n + 1 of the initial simplex) and the best evaluated point is returned.
/// A NaN cost counts as `f64::MAX`.
pub fn nelder_mead<F: FnMut(&[f64]) -> f64>(
    f: &mut F,
    simplex: Vec<Vec<f64>>,
    sd_tolerance: f64,
    max_iters: u64,
    max_evaluations: Option<usize>,
) -> Result<Run> {
    // One copy of argmin's machinery for every cost (the wasm module had one per caller, 13 KB
    // each); the indirect call per evaluation is negligible next to a cost evaluation.
    nelder_mead_dyn(f, simplex, sd_tolerance, max_iters, max_evaluations)
}

fn nelder_mead_dyn(
    f: &mut dyn FnMut(&[f64]) -> f64,
    simplex: Vec<Vec<f64>>,
    sd_tolerance: f64,
    max_iters: u64,
    max_evaluations: Option<usize>,
) -> Result<Run> {
    let n1 = simplex.len();
    if n1 < 2 || simplex.iter().any(|p| p.len() + 1 != n1) {
        return Err(Error::numerical(format!("optimiser set-up failed: a simplex of dimension n needs n + 1 points (got {n1})")));
    }
    if max_evaluations.is_some_and(|c| c < n1) {
        return Err(Error::numerical("optimiser set-up failed: the evaluation budget is smaller than the simplex"));
    }
    let track = RefCell::new((0, simplex[0].clone(), f64::INFINITY));
    let fcell = RefCell::new(f);
    let solver = NelderMead::new(simplex)
        .with_sd_tolerance(sd_tolerance)
        .map_err(|e| Error::numerical(format!("optimiser set-up failed: {e}")))?;
    let cost = Wrapped { f: &fcell, track: &track, cap: max_evaluations };
    let res = Executor::new(cost, solver).configure(|state| state.max_iters(max_iters)).timer(false).run();
    let res = res.map(|r| {
        let state = r.state();
        let best = state.get_best_param().cloned().map(|p| (p, state.get_best_cost()));
        (best, state.get_termination_status().terminated(), state.get_iter())
    });
    let (evaluations, tx, tf) = track.into_inner();
    match res {
        Ok((best, terminated, iterations)) => {
            let (x, f) = match (max_evaluations, best) {
                (None, Some(b)) => b,
                _ => (tx, tf),
            };
            Ok(Run { x, f, iterations, evaluations, met_tolerance: terminated && iterations < max_iters })
        }
        // The only error the cost raises is the spent budget: the best point evaluated stands.
        Err(_) if max_evaluations.is_some_and(|c| evaluations >= c) => {
            Ok(Run { x: tx, f: tf, iterations: 0, evaluations, met_tolerance: false })
        }
        Err(e) => Err(Error::numerical(format!("the optimiser failed: {e}"))),
    }
}

/// Minimise `f` from `x0` (whose cost `f0` the caller knows; it is not re-evaluated) with
/// argmin's Nelder–Mead, restarted from the best point with a fresh simplex of edges
/// `steps[i] × (1, ½, ¼)[restart mod 3]` along each coordinate. Stops when a restart (not the
/// first run) meets the tolerance without improving by more than `settings.improvement`, after
/// `settings.restarts` restarts, or when fewer than 2(n + 1) evaluations remain. Each run gets
/// at most (remaining evaluations)/2 iterations.
pub fn minimize<F: FnMut(&[f64]) -> f64>(f: &mut F, x0: &[f64], f0: f64, steps: &[f64], settings: Settings) -> Result<Minimum> {
    let n = x0.len();
    let mut x = x0.to_vec();
    let mut best = f0;
    let mut used = 0usize;
    let mut runs = 0;
    let mut converged = false;
    for restart in 0..=settings.restarts {
        if used + 2 * (n + 1) >= settings.max_evaluations {
            break;
        }
        let shrink = [1.0, 0.5, 0.25][restart % 3];
        let mut simplex = vec![x.clone()];
        for (i, s) in steps.iter().enumerate().take(n) {
            let mut v = x.clone();
            v[i] += s * shrink;
            simplex.push(v);
        }
        let left = settings.max_evaluations - used;
        let iters = (left / 2).max(1) as u64;
        let run = nelder_mead(f, simplex, settings.sd_tolerance, iters, settings.hard_budget.then_some(left))?;
        used += run.evaluations;
        runs += 1;
        let improved = run.f < best - settings.improvement;
        if run.f < best {
            best = run.f;
            x = run.x;
        }
        if !improved && run.met_tolerance && restart > 0 {
            converged = true;
            break;
        }
    }
    Ok(Minimum { x, f: best, evaluations: used, runs, converged })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rosenbrock_4d_deterministic_and_within_budget() {
        let mut f = |x: &[f64]| (0..3).map(|i| 100.0 * (x[i + 1] - x[i] * x[i]).powi(2) + (1.0 - x[i]).powi(2)).sum::<f64>();
        let x0 = [-1.2, 1.0, -1.2, 1.0];
        let f0 = f(&x0);
        let s = Settings { max_evaluations: 20_000, restarts: 20, sd_tolerance: 1e-14, ..Settings::default() };
        let m = minimize(&mut f, &x0, f0, &[0.5; 4], s).unwrap();
        assert!(m.f < 1e-8, "{m:?}");
        assert!(m.x.iter().all(|v| (v - 1.0).abs() < 1e-3), "{m:?}");
        assert!(m.evaluations <= 20_000);
        let m2 = minimize(&mut f, &x0, f0, &[0.5; 4], s).unwrap();
        assert_eq!(m, m2);
        // A hard budget is honoured exactly.
        let s = Settings { max_evaluations: 137, ..s };
        let m = minimize(&mut f, &x0, f0, &[0.5; 4], s).unwrap();
        assert!(m.evaluations <= 137 && m.f < f0, "{m:?}");
    }
}
