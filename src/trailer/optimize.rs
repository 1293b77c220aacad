//! The thesis' optimisation problems (2.84), (2.86), (2.87), (2.88): minimise
//! J = λ₁ δ_max + λ₂ s_f over (κ̈_A, κ̈_B, η₁, η₂) or over all ten parameters.
//!
//! δ_max is a maximum over the path, so J is not smooth; the thesis "reduces the minimax to a
//! standard minimisation by a sweeping discretisation over u" and uses local optimisation. We
//! do the same with the Nelder–Mead simplex of the `argmin` crate ([`crate::numeric::optim`]) (derivative-free, robust to
//! the kinks of a max; deterministic: no random restarts), restarted from the best point with
//! a fresh simplex while that still improves.
//!
//! Scaled variables (spec §6.3: "the 10-parameter problems are badly scaled, the optimal η₅
//! and η₇ are in the thousands"). With d the chord between the trailer positions:
//! * η₁ = d·e^{z₁}, η₂ = d·e^{z₂}: positive by construction, relative steps;
//! * η₃ … η₈ = d^k·z, k = 2, 2, 3, 3, 4, 4 the derivative order whose tangential component the
//!   η fixes (η₃ = ⟨p″(0), τ_A⟩ scales as length², …), so every z is O(0.1) at the optima;
//! * κ̈ = z/d (a heuristic scale: the thesis optima have |κ̈| ≈ 1–3 / d).

use super::obstacles::TrailerScene;
use super::problem::{ParamSet, Params, TrailerProblem};
use crate::error::{check, Result};
use crate::numeric::optim;
use std::cell::Cell;

/// Largest accepted optimiser budget: the default of the ten-parameter problem. One cost
/// evaluation takes about 0.2–0.8 ms in Chromium, so no request searches much longer than the
/// default "full" run (the former limit, 10⁶ evaluations, allowed minutes; issue #10).
pub const MAX_EVALUATIONS: usize = 30_000;

/// Budget and stopping rule of [`optimize`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Settings {
    /// Largest number of cost evaluations, all runs together.
    pub max_evaluations: usize,
    /// Largest number of Nelder–Mead runs after the first.
    pub restarts: usize,
    /// A run stops when the standard deviation of the simplex costs falls below this.
    pub tolerance: f64,
}

impl Settings {
    /// The default budget for a parameter set: 4 000 evaluations for the 4 simple parameters,
    /// 30 000 for all ten (spec §6.3: 10³–10⁴ evaluations for the 4-parameter problems).
    pub fn for_params(params: ParamSet) -> Self {
        match params {
            ParamSet::Simple => Settings { max_evaluations: 4_000, restarts: 6, tolerance: 1e-10 },
            ParamSet::Full => Settings { max_evaluations: 30_000, restarts: 8, tolerance: 1e-10 },
        }
    }
}

/// How an optimisation went.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Report {
    /// The cost (penalised J, on the optimiser's grid) at the starting point.
    pub start_cost: f64,
    /// The cost at the returned point.
    pub cost: f64,
    /// Cost evaluations used.
    pub evaluations: usize,
    /// Nelder–Mead runs (the first one and the restarts).
    pub runs: usize,
    /// True when the last run met the tolerance and a restart no longer improved the cost;
    /// false when the evaluation budget ran out first.
    pub converged: bool,
}

/// Maps scaled variables z to parameters around a fixed base (the entries not optimised).
#[derive(Clone, Copy)]
struct Scaling {
    params: ParamSet,
    d: f64,
    base: Params,
}

const ORDER: [i32; 6] = [2, 2, 3, 3, 4, 4];

impl Scaling {
    fn params_of(&self, z: &[f64]) -> Params {
        let mut p = self.base;
        p.ddkappa_a = z[0] / self.d;
        p.ddkappa_b = z[1] / self.d;
        p.eta[0] = self.d * z[2].exp();
        p.eta[1] = self.d * z[3].exp();
        if self.params == ParamSet::Full {
            for k in 0..6 {
                p.eta[k + 2] = z[k + 4] * self.d.powi(ORDER[k]);
            }
        }
        p
    }
    fn z_of(&self, p: &Params) -> Vec<f64> {
        let mut z = vec![p.ddkappa_a * self.d, p.ddkappa_b * self.d, (p.eta[0] / self.d).ln(), (p.eta[1] / self.d).ln()];
        if self.params == ParamSet::Full {
            z.extend(ORDER.iter().zip(&p.eta[2..]).map(|(&k, e)| e / self.d.powi(k)));
        }
        z
    }
    /// Initial simplex edge per variable.
    fn steps(&self) -> Vec<f64> {
        let mut s = vec![1.0, 1.0, 0.25, 0.25];
        if self.params == ParamSet::Full {
            s.extend_from_slice(&[0.1, 0.1, 0.1, 0.1, 0.05, 0.05]);
        }
        s
    }
}

struct Cost<'a> {
    problem: &'a TrailerProblem,
    scene: Option<&'a TrailerScene>,
    scaling: Scaling,
    evaluations: &'a Cell<usize>,
}

impl Cost<'_> {
    fn eval(&self, z: &[f64]) -> f64 {
        self.evaluations.set(self.evaluations.get() + 1);
        if z.iter().any(|v| !v.is_finite() || v.abs() > 50.0) {
            return 1e6;
        }
        self.problem.penalised_cost_in(&self.scaling.params_of(z), self.scene)
    }
}

/// Minimise the problem's objective over its parameter set, starting from `start` (or, if
/// `None`, from the naive κ̈ = 0, η = (d, d, 0, …); for the full set the 4 simple parameters
/// are optimised first and the result is the start of the full run). Entries outside the
/// parameter set keep their values from `start` (zero for the naive start).
pub fn optimize(problem: &TrailerProblem, start: Option<Params>, settings: Settings) -> Result<(Params, Report)> {
    optimize_in(problem, None, start, settings)
}

/// As [`optimize`], with obstacles: the cost adds the scene's collision penalty
/// (100 (λ₁ + λ₂) × the worst plus the mean shortfall of the bodies' clearance below the
/// margin, in m). A blocked path can go round an obstacle on either
/// side and the penalty has a local minimum on each, so without a `start`, when the naive start
/// or its result is not clear of the obstacles by the margin, the optimisation also runs
/// from two more starts (three in all: η = (d, d), (1.5 d, 0.5 d), (0.5 d, 1.5 d) (κ̈ = 0)),
/// each with the full budget, and keeps the best. The result may still collide (a local
/// optimum, or a pose overlapping an obstacle); check it with [`TrailerScene::verify`].
pub fn optimize_in(
    problem: &TrailerProblem,
    scene: Option<&TrailerScene>,
    start: Option<Params>,
    settings: Settings,
) -> Result<(Params, Report)> {
    problem.validate()?;
    check::count("maxEvaluations (the optimiser budget)", settings.max_evaluations, 1, MAX_EVALUATIONS)?;
    let evaluations = Cell::new(0);
    let scene = scene.filter(|s| !s.is_empty());
    let naive = problem.naive_params();
    let (first, others) = match (start, scene) {
        (Some(p), _) => (p, vec![]),
        (None, None) => (naive, vec![]),
        (None, Some(_)) => {
            let d = problem.chord();
            (naive, vec![Params::simple(0.0, 0.0, 1.5 * d, 0.5 * d), Params::simple(0.0, 0.0, 0.5 * d, 1.5 * d)])
        }
    };
    let (mut params, mut report) = optimize_from(problem, scene, first, start.is_none(), settings, &evaluations)?;
    // The other starts only when the obstacles matter: their penalty is on at the first start
    // or at its result.
    let penalised = |p: &Params, cost: f64| cost > problem.penalised_cost_in(p, None);
    let clear = !penalised(&first, report.start_cost) && !penalised(&params, report.cost);
    for st in others.into_iter().filter(|_| !clear) {
        if problem.evaluate(&st, super::problem::OPT_GRID).is_err() {
            continue;
        }
        let (p, r) = optimize_from(problem, scene, st, true, settings, &evaluations)?;
        if r.cost < report.cost {
            params = p;
            report = Report { start_cost: report.start_cost, runs: report.runs + r.runs, ..r };
        } else {
            report.runs += r.runs;
        }
    }
    report.evaluations = evaluations.get();
    Ok((params, report))
}

/// One optimisation from `start` (`fresh`: not given by the caller, so the full set first
/// optimises the 4 simple parameters).
fn optimize_from(
    problem: &TrailerProblem,
    scene: Option<&TrailerScene>,
    start: Params,
    fresh: bool,
    settings: Settings,
    evaluations: &Cell<usize>,
) -> Result<(Params, Report)> {
    let d = problem.chord().max(1e-3);
    let used_before = evaluations.get();
    let mut start_params = start;
    if problem.params == ParamSet::Simple {
        start_params.eta[2..].iter_mut().for_each(|e| *e = 0.0);
    }
    // Reject unusable starts up front with the reason.
    problem.evaluate(&start_params, super::problem::OPT_GRID)?;
    let start_cost = problem.penalised_cost_in(&start_params, scene);

    let mut budget = settings.max_evaluations;
    let mut params = start_params;
    let mut runs = 0;
    if problem.params == ParamSet::Full && fresh {
        // A quarter of the budget on the 4 simple parameters first.
        let simple = TrailerProblem { params: ParamSet::Simple, ..*problem };
        let first = Settings { max_evaluations: budget / 4, ..Settings::for_params(ParamSet::Simple) };
        let (p, (r, _)) = run_restarts(&simple, scene, params, d, first, evaluations)?;
        params = p;
        runs += r;
        budget = budget.saturating_sub(evaluations.get() - used_before);
    }
    let rest = Settings { max_evaluations: budget, ..settings };
    let (p, (r, converged)) = run_restarts(problem, scene, params, d, rest, evaluations)?;
    params = p;
    runs += r;
    let cost = problem.penalised_cost_in(&params, scene);
    Ok((params, Report { start_cost, cost, evaluations: evaluations.get() - used_before, runs, converged }))
}

/// Nelder–Mead from `params`, restarted from the best point until a run no longer improves the
/// cost by more than 1e-9 or the budget is spent. Returns the best parameters, the number of
/// runs and whether it converged.
fn run_restarts(
    problem: &TrailerProblem,
    scene: Option<&TrailerScene>,
    params: Params,
    d: f64,
    settings: Settings,
    evaluations: &Cell<usize>,
) -> Result<(Params, (usize, bool))> {
    let scaling = Scaling { params: problem.params, d, base: params };
    let z0 = scaling.z_of(&params);
    let best = problem.penalised_cost_in(&params, scene);
    let cost = Cost { problem, scene, scaling, evaluations };
    let mut f = |z: &[f64]| cost.eval(z);
    let opt = optim::Settings {
        max_evaluations: settings.max_evaluations,
        restarts: settings.restarts,
        sd_tolerance: settings.tolerance,
        improvement: 1e-9,
        hard_budget: false,
    };
    let m = optim::minimize(&mut f, &z0, best, &scaling.steps(), opt)?;
    let (z, runs, converged) = (m.x, m.runs, m.converged);
    Ok((scaling.params_of(&z), (runs, converged)))
}
