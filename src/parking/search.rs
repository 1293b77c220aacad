//! The η³ multi-optimisation of one direction pattern (§4.3–§4.6): initial guesses for the
//! cusps (from the geometric seeds of [`super::seed`], or the local heuristic guesses of §4.6
//! item 5), a penalised Nelder–Mead (argmin, [`crate::numeric::optim`]) on scaled variables,
//! and the dense verification of the best candidates.
//!
//! **Budget split of one pattern** ([`Effort`]): the guesses are ranked by their penalised
//! objective; short runs go to the best guess of each seed in turn (distinct cusp patterns
//! first; the best guesses of a 2-path pattern's first three groups also get one with a wide
//! simplex, [`Effort::wide_runs`], and a 2-path pattern whose seeds fail a second search from
//! guesses spread over the scene, [`Effort::spread_runs`]), polishes to the best short runs of
//! distinct seeds, and a final run with a small simplex restarts from the best polished optimum.
//! A 2-path winner then gets short runs from its spread guesses with the standard simplex,
//! [`Effort::winner_spread_runs`], while the search is below [`WINNER_SPREAD_SHARE`] of its
//! work cap.
//!
//! **Scaled variables.** κ̇ / κ̇M, ln(η / R), cusp position relative to the start–goal midpoint
//! in units of R (R = start–goal distance + car length), Θ in radians (unbounded, wrapped by
//! the trigonometry), K / κM. **Objective (exact L1 penalty):**
//! J + μ·[(κ_max − 0.99 κM)⁺/κM + (κ̇_max − 0.99 κ̇M)⁺/κ̇M + c/0.05 m], where c is the max + mean
//! clearance shortfall of the sampled bodies (penetration depth, a smooth measure, spec §4.6:
//! the thesis' overlap area has zero gradient outside collisions). The 1 % bound margins and the
//! clearance margin make the penalty optimum, which sits on the constraint boundary, pass the
//! strict verification.

use super::car::Car;
use super::evaluate::{evaluate, placement_work, verify_within, Metrics, Sampling, Verification};
use super::maneuver::{path_data, Config, PathData, Pattern};
use super::seed::{Seed, SeedSettings};
use crate::numeric::{optim, order};
use crate::collision::Scene;
use crate::geometry::{unit, DVec2};
use std::f64::consts::PI;

/// What a progress callback is told.
#[derive(Debug, Clone, PartialEq)]
pub struct Progress {
    /// Rough share of the search done, 0 … 1.
    pub fraction: f64,
    /// Objective evaluations so far.
    pub evaluations: usize,
    /// What is running, e.g. "refining + − +".
    pub stage: String,
}

/// A progress callback: return `false` to stop the search (the best verified maneuver so far
/// is returned, or an error if there is none).
pub type ProgressFn<'p> = dyn FnMut(&Progress) -> bool + 'p;

/// Everything the objective needs.
pub struct Context<'a, 'p> {
    /// The vehicle (κM, κ̇M, body).
    pub car: &'a Car,
    /// Obstacles and bounds, validated.
    pub scene: &'a Scene,
    /// Start configuration q_A (m, m, rad, rad).
    pub start: Config,
    /// Goal configuration q_B (m, m, rad, rad).
    pub goal: Config,
    /// λ1, λ2, λ3 of J = λ1 κ_max + λ2 κ̇_max + λ3 s_tot (spec (2.10)).
    pub weights: [f64; 3],
    /// Sampling and margins of the optimiser's kernel.
    pub sampling: Sampling,
    /// Start–goal midpoint (m, world frame): origin of the scaled cusp positions.
    pub center: DVec2,
    /// R = start–goal distance + car length (m): unit of the scaled cusp positions and η.
    pub scale: f64,
    /// Penalty weight μ = 100 (1 + J_ref) of the exact L1 penalty (J_ref = J at κM, κ̇M, R).
    pub mu: f64,
    /// Objective evaluations so far.
    pub evaluations: usize,
    /// Evaluation cap of the whole search.
    pub limit: usize,
    /// Work units spent so far (body placements × ([`placement_work`]): seed search,
    /// optimisation and verification together).
    pub work: u64,
    /// Work cap of the whole search: the hard, deterministic bound of its run time.
    pub work_limit: u64,
    /// Set when the budget is spent or the progress callback asked to stop.
    pub stopped: bool,
    /// Set when the progress callback asked to stop (a stop [`Context::resume`] keeps).
    pub cancelled: bool,
    /// Progress callback, called every 256 evaluations and every 2²² work units.
    pub progress: Option<&'p mut ProgressFn<'p>>,
    /// Share of the search done before the current stage, and the stage's share.
    pub stage: (f64, f64),
    /// Evaluations at the start of the current stage and its budget.
    pub stage_evals: (usize, usize),
    /// Label of the current stage.
    pub stage_label: String,
    /// Fractions of κM and κ̇M the penalty holds the kernel's κ_max and κ̇_max to (default
    /// 0.99 each: the margin that lets the penalty optimum pass the strict verification;
    /// [`super::polish::repair_bounds`] lowers them where the kernel's grid missed a peak).
    pub bounds: [f64; 2],
}

/// Budgets of the search.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Effort {
    /// Candidates per pattern (ranked by their initial objective) given a short run.
    pub short_runs: usize,
    /// Short runs of a pattern of h < 3 paths that has no geometric seed, from its heuristic
    /// guesses (polished only if the best is near feasible); 0: such a pattern is not refined
    /// (unless it is of the last h and no pattern of that h has a seed).
    pub unseeded_runs: usize,
    /// Evaluations of each short run.
    pub short_evals: usize,
    /// Extra short runs of a 2-path pattern, from its best-ranked guesses, with a simplex
    /// `wide_factor` times the standard one: a 2-path seed's cusp often lies metres from where
    /// an η³ path can make the turn (the lattice's arcs turn tighter), and the standard simplex
    /// then ends in an infeasible minimum of the penalised objective near it (κ over κM, the
    /// body at the clearance margin). The second and later ones only while no short run is
    /// close to feasible ([`Context::close_to_feasible`]).
    pub wide_runs: usize,
    /// Simplex factor of the `wide_runs` (the standard short runs use 1).
    pub wide_factor: f64,
    /// Short runs (wide simplex) of a 2-path pattern from its best-ranked spread guesses
    /// ([`Context::spread_guesses`]) when none of its seeded candidates verifies (0: none);
    /// the best of them gets one polish.
    pub spread_runs: usize,
    /// Poses of the spread guesses tried (those with a clear body are ranked).
    pub spread_poses: usize,
    /// Short runs (standard simplex) from the best-ranked spread guesses of a 2-path winner,
    /// while the search is below [`WINNER_SPREAD_SHARE`] of its work cap (0: none); the best
    /// gets one polish and the final run, and a cheaper verified maneuver replaces the winner.
    /// In long parallel gaps the seeds' cusp is steeper than the best one, and the seeds'
    /// basin costs 10–15 % more.
    pub winner_spread_runs: usize,
    /// Best short runs polished.
    pub polish_runs: usize,
    /// Evaluations of each polish run.
    pub polish_evals: usize,
    /// Evaluations of the warm re-plan's first polish (the second gets ½×, the third 3×).
    pub warm_evals: usize,
    /// Objective evaluations of the whole search, at most (the budget option).
    pub max_evaluations: usize,
    /// Work units of the whole search, at most: body placements × (obstacle pieces + 4), over
    /// the seed search, the optimisation and the verification. A hard bound, counted, not
    /// timed, so the same request stops at the same point everywhere; the default,
    /// [`MAX_WORK`], is about 2 s of native work on one core (25 ns a unit).
    pub max_work: u64,
    /// The geometric seed search.
    pub seed: SeedSettings,
    /// Also rank the local heuristic guesses of §4.6 item 5 with the seeds (h ≤ 2).
    pub heuristic_guesses: bool,
    /// Evaluations of the final run from the best polished candidate (0: none).
    pub final_evals: usize,
    /// Evaluations of each of the four restarts (simplex 1, 0.4, 0.15, 0.05) from the winning
    /// maneuver, while the search's work stays below 60 % of its cap (so that they never make a
    /// long search longer), until one gains less than 0.2 %: a cheaper verified one replaces
    /// it (0: none).
    pub restart_evals: usize,
    /// A second, finer seed lattice whose seeds join the first one's (distinct cusp patterns).
    pub fine_seed: Option<SeedSettings>,
    /// A number of paths 1 < h < maxPaths none of whose patterns has a seed runs the lattice
    /// again with these settings ([`SeedSettings::tight`]). Its seeds get a probe right after
    /// that h (short runs, polished only if one comes close to feasible): a maneuver found there
    /// ends the search by the thesis' rule before the next h spends its share of the caps. If
    /// the probe finds none, and no maneuver is found otherwise, they get the full refinement at
    /// the end (the last h then leaves [`super::TIGHT_RESERVE`] of the caps for it).
    pub tight_seed: Option<SeedSettings>,
    /// After the winner's restarts, while the search is below the restarts' 60 % of its work
    /// cap (so that they never make a long search longer): seeds of the winner's pattern from
    /// a lattice with these settings ([`SeedSettings::shortest`]) whose cusps are not the
    /// winner's (another basin), and a probe from them (the standard short runs, one polish and
    /// the final run, polished only if a run comes close to feasible; it stops at 0.8 of the
    /// cap); a cheaper verified maneuver replaces the winner. Over the campaign it costs
    /// 0.01–0.07 of the work cap on average (garages the most).
    pub shortest_seed: Option<SeedSettings>,
}

impl Default for Effort {
    /// 3 short runs of 500 evaluations (a 2-path pattern three more with a simplex 3× wider,
    /// and where those fail, 2 from the spread guesses of 300 poses, with one polish), 2
    /// polishes of 1 500 and a final run of 1 000 per pattern (none for a pattern of h < 3
    /// without seeds), 3 short runs from the spread guesses of a 2-path winner, up to four
    /// restarts of 1 500 from the winner; seeds from two lattices (and, where nothing is found,
    /// a third at full curvature), then, with work left, the winner's seeds from a fourth
    /// (shortest-path) lattice; at most 40 000 evaluations in all.
    fn default() -> Self {
        Self {
            short_runs: 3,
            unseeded_runs: 0,
            short_evals: 500,
            wide_runs: 3,
            wide_factor: 3.0,
            spread_runs: 2,
            spread_poses: 300,
            winner_spread_runs: 3,
            polish_runs: 2,
            polish_evals: 1500,
            warm_evals: 400,
            max_evaluations: 40_000,
            max_work: MAX_WORK,
            seed: SeedSettings::default(),
            heuristic_guesses: true,
            final_evals: 1000,
            restart_evals: 1500,
            fine_seed: Some(SeedSettings::fine()),
            tight_seed: Some(SeedSettings::tight()),
            shortest_seed: Some(SeedSettings::shortest()),
        }
    }
}

impl Effort {
    /// Evaluations of one pattern's refinement from its guesses: the short runs, the polishes
    /// and the final run (the progress bar's measure of a stage).
    pub fn pattern_evals(&self) -> usize {
        self.short_runs * self.short_evals + self.polish_runs * self.polish_evals + self.final_evals
    }

    /// A long search for reference (tests, benchmarks): finer seed lattice, more seeds, more
    /// and longer runs.
    pub fn exhaustive() -> Self {
        Self {
            short_runs: 10,
            unseeded_runs: 10,
            short_evals: 1500,
            wide_runs: 4,
            wide_factor: 3.0,
            spread_runs: 4,
            spread_poses: 600,
            winner_spread_runs: 6,
            polish_runs: 4,
            polish_evals: 8000,
            warm_evals: 400,
            max_evaluations: 200_000,
            max_work: u64::MAX,
            seed: SeedSettings { cell: 0.35, headings: 96, step: 0.7, max_expansions: 20_000, max_seeds: 8, greed: 1.2, ..SeedSettings::default() },
            heuristic_guesses: true,
            final_evals: 4000,
            restart_evals: 4000,
            fine_seed: Some(SeedSettings { cell: 0.25, headings: 120, step: 0.5, max_expansions: 30_000, max_seeds: 8, greed: 1.1, ..SeedSettings::default() }),
            tight_seed: Some(SeedSettings { max_expansions: 12_000, max_seeds: 8, ..SeedSettings::tight() }),
            shortest_seed: Some(SeedSettings { max_expansions: 40_000, max_seeds: 8, ..SeedSettings::shortest() }),
        }
    }
}

/// Default and largest [`Effort::max_work`] of a default-effort search (work units).
pub const MAX_WORK: u64 = 80_000_000;

/// Share of the work cap below which a 2-path winner's spread guesses are searched
/// ([`Effort::winner_spread_runs`]).
pub const WINNER_SPREAD_SHARE: f64 = 0.3;

/// Work units between two progress reports.
const REPORT_WORK: u64 = 1 << 22;

/// A candidate after optimisation.
#[derive(Debug, Clone)]
pub struct Candidate {
    /// The direction pattern optimised.
    pub pattern: Pattern,
    /// The optimised z (Table 2.1 layout, physical units).
    pub z: Vec<f64>,
    /// Penalised objective at z: J + μ·violation (`f64::MAX` when the search was stopped).
    pub f: f64,
    /// The kernel's indices and constraint measures at z.
    pub metrics: Metrics,
}

impl<'a, 'p> Context<'a, 'p> {
    /// A context with unlimited evaluation and work caps, no progress callback, centre and
    /// scale R from the start and goal, and μ = 100 (1 + J_ref).
    pub fn new(car: &'a Car, scene: &'a Scene, start: Config, goal: Config, weights: [f64; 3], sampling: Sampling) -> Self {
        let a = DVec2::new(start.x, start.y);
        let b = DVec2::new(goal.x, goal.y);
        let scale = a.distance(b) + car.length();
        let j_ref = weights[0] * car.max_curvature() + weights[1] * car.max_curvature_rate + weights[2] * scale;
        Self {
            car,
            scene,
            start,
            goal,
            weights,
            sampling,
            center: 0.5 * (a + b),
            scale,
            mu: 100.0 * (1.0 + j_ref),
            evaluations: 0,
            limit: usize::MAX,
            work: 0,
            work_limit: u64::MAX,
            stopped: false,
            cancelled: false,
            progress: None,
            stage: (0.0, 1.0),
            stage_evals: (0, 1),
            stage_label: String::new(),
            bounds: [0.99, 0.99],
        }
    }

    /// Start a stage of the search: `share` of the whole starting at `done`, with about
    /// `budget` evaluations; reports progress.
    pub fn begin_stage(&mut self, label: String, done: f64, share: f64, budget: usize) {
        self.stage = (done, share);
        self.stage_evals = (self.evaluations, budget.max(1));
        self.stage_label = label;
        self.report();
    }

    /// Call the progress callback; a `false` answer stops the search.
    pub fn report(&mut self) {
        let p = Progress {
            fraction: self.fraction(),
            evaluations: self.evaluations,
            stage: self.stage_label.clone(),
        };
        if let Some(cb) = self.progress.as_mut() {
            if !cb(&p) {
                self.stopped = true;
                self.cancelled = true;
            }
        }
    }

    /// The progress bar's position: the current stage's start plus its share times the part of
    /// its budget spent.
    pub fn fraction(&self) -> f64 {
        let in_stage = (self.evaluations - self.stage_evals.0) as f64 / self.stage_evals.1 as f64;
        (self.stage.0 + self.stage.1 * in_stage.min(1.0)).clamp(0.0, 1.0)
    }

    /// The interpolation data of each path of pattern `p` for z ([`path_data`]).
    pub fn paths(&self, p: &Pattern, z: &[f64]) -> Vec<PathData> {
        path_data(self.car, &self.start, &self.goal, p, z)
    }

    /// The weighted index J = λ1 κ_max + λ2 κ̇_max + λ3 s_tot.
    pub fn cost(&self, kappa_max: f64, dkappa_max: f64, length: f64) -> f64 {
        self.weights[0] * kappa_max + self.weights[1] * dkappa_max + self.weights[2] * length
    }

    /// Count `units` of work; stops the search when the work cap is reached, and reports
    /// progress every 2²² units (a long evaluation-free stretch still reports).
    pub fn charge(&mut self, units: u64) {
        let before = self.work;
        self.work = self.work.saturating_add(units);
        if self.work / REPORT_WORK != before / REPORT_WORK && self.progress.is_some() {
            self.report();
        }
        if self.work >= self.work_limit {
            self.stopped = true;
        }
    }

    /// Set the caps of the next stage (evaluations and work, each at most the whole search's):
    /// a stage stopped by its own caps resumes under the new ones; a cancel stays a stop.
    pub fn resume(&mut self, evaluations: usize, work: u64) {
        self.limit = evaluations;
        self.work_limit = work;
        self.stopped = self.cancelled || self.evaluations >= evaluations || self.work >= work;
    }

    /// Work units left before the cap.
    pub fn work_left(&self) -> u64 {
        self.work_limit.saturating_sub(self.work)
    }

    /// The kernel's metrics of z (counts one evaluation and its work).
    pub fn metrics(&mut self, p: &Pattern, z: &[f64]) -> Metrics {
        self.evaluations += 1;
        if self.evaluations % 256 == 0 && self.progress.is_some() {
            self.report();
        }
        if self.evaluations >= self.limit {
            self.stopped = true;
        }
        let m = evaluate(self.car, self.scene, &self.paths(p, z), &self.sampling);
        self.charge(m.samples as u64 * placement_work(self.scene));
        m
    }

    /// Penalised objective of z (`f64::MAX` once the search is stopped).
    pub fn penalised(&mut self, p: &Pattern, z: &[f64]) -> (f64, Metrics) {
        if self.stopped {
            return (f64::MAX, Metrics { kappa_max: f64::MAX, min_gap: f64::MIN, ..Metrics::default() });
        }
        let m = self.metrics(p, z);
        let km = self.car.max_curvature();
        let dkm = self.car.max_curvature_rate;
        let viol = (m.kappa_max - self.bounds[0] * km).max(0.0) / km + (m.dkappa_max - self.bounds[1] * dkm).max(0.0) / dkm + m.collision / 0.05;
        let j = self.cost(m.kappa_max, m.dkappa_max, m.length);
        let f = j + self.mu * viol;
        (if f.is_finite() { f } else { f64::MAX }, m)
    }

    /// z (physical) → scaled variables x: κ̇ / κ̇M, ln(η / R), cusp position relative to
    /// `center` in units of R, Θ unchanged (rad), K / κM.
    pub fn to_x(&self, p: &Pattern, z: &[f64]) -> Vec<f64> {
        let mut x = z.to_vec();
        let (km, dkm, r) = (self.car.max_curvature(), self.car.max_curvature_rate, self.scale);
        for i in 0..p.h {
            for end in [false, true] {
                x[p.dk(i, end)] = z[p.dk(i, end)] / dkm;
                x[p.eta(i, end)] = (z[p.eta(i, end)].max(1e-9) / r).ln();
            }
        }
        for c in 0..p.h - 1 {
            let k = p.cusp_pos(c);
            x[k] = (z[k] - self.center.x) / r;
            x[k + 1] = (z[k + 1] - self.center.y) / r;
            x[p.cusp_kappa(c)] = z[p.cusp_kappa(c)] / km;
        }
        x
    }

    /// Scaled variables x → z (physical), the inverse of [`Context::to_x`], with ln(η / R)
    /// clamped to [−6.9, 3] (η between 10⁻³ R and 20 R).
    pub fn to_z(&self, p: &Pattern, x: &[f64]) -> Vec<f64> {
        let mut z = x.to_vec();
        let (km, dkm, r) = (self.car.max_curvature(), self.car.max_curvature_rate, self.scale);
        for i in 0..p.h {
            for end in [false, true] {
                z[p.dk(i, end)] = x[p.dk(i, end)] * dkm;
                // η between 10⁻³ R and 20 R keeps the spline representable.
                z[p.eta(i, end)] = r * x[p.eta(i, end)].clamp(-6.9, 3.0).exp();
            }
        }
        for c in 0..p.h - 1 {
            let k = p.cusp_pos(c);
            z[k] = self.center.x + r * x[k];
            z[k + 1] = self.center.y + r * x[k + 1];
            z[p.cusp_kappa(c)] = x[p.cusp_kappa(c)] * km;
        }
        z
    }

    fn steps(&self, p: &Pattern, factor: f64) -> Vec<f64> {
        let mut s = vec![0.0; p.dim()];
        for i in 0..p.h {
            for end in [false, true] {
                s[p.dk(i, end)] = 0.05 * factor;
                s[p.eta(i, end)] = 0.3 * factor;
            }
        }
        for c in 0..p.h - 1 {
            let k = p.cusp_pos(c);
            s[k] = 0.06 * factor;
            s[k + 1] = 0.06 * factor;
            s[p.cusp_theta(c)] = 0.25 * factor;
            s[p.cusp_kappa(c)] = 0.3 * factor;
        }
        s
    }

    /// Nelder–Mead from z with simplex steps scaled by `factor`.
    pub fn optimise(&mut self, p: &Pattern, z: &[f64], factor: f64, budget: usize) -> Candidate {
        let x0 = self.to_x(p, z);
        let steps = self.steps(p, factor);
        let f0 = self.penalised(p, &self.to_z(p, &x0)).0;
        let settings = optim::Settings { max_evaluations: budget, restarts: 12, sd_tolerance: 1e-9, improvement: 1e-9, hard_budget: true };
        let mut f = |x: &[f64]| {
            let z = self.to_z(p, x);
            self.penalised(p, &z).0
        };
        let x = optim::minimize(&mut f, &x0, f0, &steps, settings).map_or(x0, |m| m.x);
        let z = self.to_z(p, &x);
        let (f, metrics) = self.penalised(p, &z);
        Candidate { pattern: *p, z, f, metrics }
    }

    /// Initial guesses (§4.6 item 5): cusp poses reached from the start by a short move in the
    /// first direction and poses from which a short move in the last direction reaches the
    /// goal; κ̇ = 0, K = 0, η = the chord of each spline.
    pub fn guesses(&self, p: &Pattern) -> Vec<Vec<f64>> {
        let len = self.car.length();
        let ps = DVec2::new(self.start.x, self.start.y);
        let pg = DVec2::new(self.goal.x, self.goal.y);
        let near_start = |sigma: f64| -> Vec<(DVec2, f64)> {
            let mut v = Vec::new();
            for d in [0.15, 0.3, 0.6, 1.2, 2.0] {
                for phi in [-0.5, -0.25, 0.0, 0.25, 0.5] {
                    v.push((ps + sigma * d * len * unit(self.start.theta + phi), self.start.theta + 2.0 * phi));
                }
            }
            v
        };
        let near_goal = |sigma: f64| -> Vec<(DVec2, f64)> {
            let mut v = Vec::new();
            for d in [0.15, 0.3, 0.6, 1.2, 2.0] {
                for phi in [-0.5, -0.25, 0.0, 0.25, 0.5] {
                    v.push((pg - sigma * d * len * unit(self.goal.theta - phi), self.goal.theta - 2.0 * phi));
                }
            }
            v
        };
        let cusp_sets: Vec<Vec<(DVec2, f64)>> = match p.h {
            1 => vec![vec![]],
            2 => near_start(p.direction(0)).into_iter().chain(near_goal(p.direction(1))).map(|c| vec![c]).collect(),
            _ => {
                let a = near_start(p.direction(0));
                let b = near_goal(p.last());
                let mut v = Vec::new();
                for ca in &a {
                    for cb in &b {
                        let mut cs = vec![*ca];
                        // Further cusps (h > 3) are spread between the two.
                        for k in 1..p.h - 2 {
                            let t = k as f64 / (p.h - 2) as f64;
                            cs.push((ca.0.lerp(cb.0, t), ca.1 + t * (cb.1 - ca.1)));
                        }
                        cs.push(*cb);
                        v.push(cs);
                    }
                }
                v
            }
        };
        cusp_sets.iter().map(|cusps| self.cusps_z(p, cusps)).collect()
    }

    /// The z of a set of cusp poses (rear axle, car heading): Θ from the heading (+π after a
    /// backward path), κ̇ = 0, K = 0, η = the chord of each spline (at least 0.3 car lengths).
    fn cusps_z(&self, p: &Pattern, cusps: &[(DVec2, f64)]) -> Vec<f64> {
        let mut z = vec![0.0; p.dim()];
        for (c, (pos, heading)) in cusps.iter().enumerate() {
            let k = p.cusp_pos(c);
            z[k] = pos.x;
            z[k + 1] = pos.y;
            z[p.cusp_theta(c)] = heading + if p.direction(c) < 0.0 { PI } else { 0.0 };
        }
        let mut pts = vec![DVec2::new(self.start.x, self.start.y)];
        pts.extend(cusps.iter().map(|c| c.0));
        pts.push(DVec2::new(self.goal.x, self.goal.y));
        for i in 0..p.h {
            let chord = pts[i].distance(pts[i + 1]).max(0.3 * self.car.length());
            z[p.eta(i, false)] = chord;
            z[p.eta(i, true)] = chord;
        }
        z
    }

    /// The z of a geometric seed (§4.6 item 5 with the seed's cusps): Θ from the car heading
    /// at each cusp (+π after a backward path), κ̇ = 0, K = 0 or (`seed_curvature`) the
    /// steering the seed holds at the cusp (the mean of the primitives arriving and leaving,
    /// K = σ·tan δ / l), and η of each path its seed length (`by_length`) or its chord (the
    /// thesis' heuristic), at least 0.3 car lengths.
    pub fn seed_z(&self, p: &Pattern, seed: &Seed, by_length: bool, seed_curvature: bool) -> Vec<f64> {
        let cusps = &seed.cusps[..seed.cusps.len().min(p.h - 1)];
        let mut z = self.cusps_z(p, cusps);
        if seed_curvature {
            let km = self.car.max_curvature();
            for c in 0..cusps.len() {
                let (arrive, leave) = seed.cusp_curvatures.get(c).copied().unwrap_or((0.0, 0.0));
                z[p.cusp_kappa(c)] = (p.direction(c) * 0.5 * (arrive + leave)).clamp(-0.95 * km, 0.95 * km);
            }
        }
        if by_length {
            let min = 0.3 * self.car.length();
            for (i, len) in seed.lengths.iter().enumerate().take(p.h) {
                z[p.eta(i, false)] = len.max(min);
                z[p.eta(i, true)] = len.max(min);
            }
        }
        z
    }

    /// Optimise one pattern from its geometric seeds (and, with `effort.heuristic_guesses`
    /// and h ≤ 2, the local heuristic guesses); returns the polished candidates, best first.
    /// The guesses of one seed form one group (its cusp pattern), each heuristic guess its own.
    pub fn search_seeded(&mut self, p: &Pattern, seeds: &[Seed], effort: &Effort) -> Vec<Candidate> {
        self.search_seeds(p, seeds, effort, seeds.is_empty())
    }

    /// As [`Context::search_seeded`], but a pattern whose short runs all stay far from feasible
    /// is not polished (a cheap probe of seeds that may not lead anywhere).
    pub fn probe_seeded(&mut self, p: &Pattern, seeds: &[Seed], effort: &Effort) -> Vec<Candidate> {
        self.search_seeds(p, seeds, effort, true)
    }

    fn search_seeds(&mut self, p: &Pattern, seeds: &[Seed], effort: &Effort, give_up: bool) -> Vec<Candidate> {
        let mut guesses: Vec<(usize, Vec<f64>)> = Vec::new();
        for (g, s) in seeds.iter().enumerate() {
            for k in [false, true] {
                guesses.push((g, self.seed_z(p, s, true, k)));
                guesses.push((g, self.seed_z(p, s, false, k)));
            }
        }
        if effort.heuristic_guesses && p.h <= 2 {
            guesses.extend(self.guesses(p).into_iter().enumerate().map(|(k, z)| (seeds.len() + k, z)));
        }
        self.optimise_guesses(p, guesses, effort, give_up, seeds.len())
    }

    /// Cusp guesses spread over the whole scene for a 1-cusp pattern (the thesis' stochastic
    /// multistart, spec §4.5, made deterministic): `n` poses of a Halton sequence in (x, y, θ)
    /// over the start–goal box padded by a car length + 3 m, each kept where the car body is
    /// clear of every obstacle by 5 cm; κ̇ = 0, K = 0, η = the chords. Where the cusps of the
    /// geometric seeds lie in a basin with no feasible η³ maneuver (wide garages: the lattice
    /// turns tighter than a κ̇-bounded spline), these reach the other basins.
    pub fn spread_guesses(&mut self, p: &Pattern, n: usize) -> Vec<Vec<f64>> {
        if p.h != 2 {
            return Vec::new();
        }
        let a = DVec2::new(self.start.x, self.start.y);
        let b = DVec2::new(self.goal.x, self.goal.y);
        let pad = DVec2::splat(self.car.length() + 3.0);
        let (lo, hi) = (a.min(b) - pad, a.max(b) + pad);
        let per = placement_work(self.scene);
        let mut out = Vec::new();
        for i in 1..=n as u64 {
            let q = DVec2::new(lo.x + (hi.x - lo.x) * halton(i, 2), lo.y + (hi.y - lo.y) * halton(i, 3));
            let th = 2.0 * PI * halton(i, 5);
            let body = self.car.body(q, unit(th));
            self.charge(per);
            if self.scene.gap(&body, body.radius(), 1.0).0 > 0.05 {
                out.push(self.cusps_z(p, &[(q, th)]));
            }
        }
        out
    }

    /// Optimise a 2-path pattern from its spread guesses: `short` short runs with the standard
    /// simplex and `wide` with the wide one ([`Effort::spread_runs`] when its seeds fail,
    /// [`Effort::winner_spread_runs`] after it won) from the best-ranked ones, then one polish
    /// and the final run; best first.
    pub fn search_spread(&mut self, p: &Pattern, effort: &Effort, short: usize, wide: usize) -> Vec<Candidate> {
        let guesses = self.spread_guesses(p, effort.spread_poses).into_iter().enumerate().collect();
        let e = Effort { short_runs: short, wide_runs: wide, polish_runs: 1, ..*effort };
        self.optimise_guesses(p, guesses, &e, true, 0)
    }

    /// Optimise one pattern from its heuristic guesses; returns the polished candidates, best first.
    pub fn search_pattern(&mut self, p: &Pattern, effort: &Effort) -> Vec<Candidate> {
        let guesses = self.guesses(p).into_iter().enumerate().collect();
        self.optimise_guesses(p, guesses, effort, true, 0)
    }

    /// Successive refinement of the guesses (groups: guesses of one seed): rank them by their
    /// penalised objective, give a short run to the best guess of each group in turn (the
    /// distinct cusp patterns first, taking turns between all groups by rank and the
    /// `seed_groups` groups of geometric seeds in their given order, shortest first
    /// ([`super::polish::seeds_first`]); then the next best guesses). Polish the best short runs
    /// of distinct groups, and give the best polished one a final run (a restart from its
    /// optimum with a smaller simplex). Without a geometric seed (`give_up`), a pattern whose
    /// short runs stay far from feasible is not polished.
    fn optimise_guesses(&mut self, p: &Pattern, guesses: Vec<(usize, Vec<f64>)>, effort: &Effort, give_up: bool, seed_groups: usize) -> Vec<Candidate> {
        let mut ranked: Vec<(f64, usize, Vec<f64>)> = guesses
            .into_iter()
            .map(|(g, z)| {
                let f = self.penalised(p, &z).0;
                (f, g, z)
            })
            .collect();
        order::sort_by_key(&mut ranked, |r| r.0);
        // The best guess of each group first, then the rest in rank order.
        let mut order: Vec<usize> = Vec::new();
        let mut seen: Vec<usize> = Vec::new();
        for (k, (_, g, _)) in ranked.iter().enumerate() {
            if !seen.contains(g) {
                seen.push(*g);
                order.push(k);
            }
        }
        super::polish::seeds_first(&mut order, |k| ranked[k].1, seed_groups);
        let rest: Vec<usize> = (0..ranked.len()).filter(|k| !order.contains(k)).collect();
        order.extend(rest);
        let mut short: Vec<(usize, Candidate)> = order
            .iter()
            .take(effort.short_runs)
            .map(|&k| (ranked[k].1, self.optimise(p, &ranked[k].2, 1.0, effort.short_evals)))
            .collect();
        // A 2-path pattern's best-ranked guesses also get runs with a wide simplex.
        // After the first, only while no short run is close to feasible.
        let wide = if p.h == 2 { effort.wide_runs } else { 0 };
        for (i, &k) in order.iter().take(wide).enumerate() {
            if i > 0 && short.iter().any(|(_, c)| self.close_to_feasible(c)) {
                break;
            }
            short.push((ranked[k].1, self.optimise(p, &ranked[k].2, effort.wide_factor, effort.short_evals)));
        }
        order::sort_by_key(&mut short, |s| s.1.f);
        // A pattern without seeds whose best short run is still far from feasible (κ 30 % over
        // the bound or 0.3 m of penetration) is not worth polishing: report it as it is.
        let km = self.car.max_curvature();
        if let (Some((_, b)), true) = (short.first(), give_up) {
            if b.metrics.kappa_max > 1.3 * km || b.metrics.min_gap < -0.3 {
                return short.into_iter().take(1).map(|(_, c)| c).collect();
            }
        }
        // Polish the best short runs, one per group while there are groups left.
        let mut picks: Vec<usize> = Vec::new();
        let mut groups: Vec<usize> = Vec::new();
        for (k, (g, _)) in short.iter().enumerate() {
            if picks.len() < effort.polish_runs && !groups.contains(g) {
                groups.push(*g);
                picks.push(k);
            }
        }
        for k in 0..short.len() {
            if picks.len() < effort.polish_runs && !picks.contains(&k) {
                picks.push(k);
            }
        }
        let mut polished: Vec<Candidate> = picks.iter().map(|&k| self.optimise(p, &short[k].1.z, 0.5, effort.polish_evals)).collect();
        order::sort_by_key(&mut polished, |c| c.f);
        if effort.final_evals > 0 {
            if let Some(b) = polished.first() {
                let c = self.optimise(p, &b.z.clone(), 0.15, effort.final_evals);
                if c.f <= polished[0].f {
                    polished.insert(0, c);
                }
            }
        }
        polished
    }

    /// Whether a candidate's kernel metrics are close to feasible: κ within 10 % of κM and at
    /// most 5 cm of penetration (such a near miss usually verifies after a polish).
    pub fn close_to_feasible(&self, c: &Candidate) -> bool {
        c.metrics.kappa_max <= 1.1 * self.car.max_curvature() && c.metrics.min_gap >= -0.05
    }

    /// Dense verification of a candidate, within the work left (it fails when that runs out).
    pub fn verify(&mut self, c: &Candidate, factor: usize, eps: f64) -> Verification {
        let (v, used) = verify_within(self.car, self.scene, &self.paths(&c.pattern, &c.z), &self.sampling, factor, eps, self.work_left());
        self.charge(used);
        v
    }
}

/// The `i`-th element of the van der Corput sequence in `base` (one coordinate of a Halton
/// sequence), in [0, 1).
fn halton(mut i: u64, base: u64) -> f64 {
    let (mut f, mut x) = (1.0, 0.0);
    while i > 0 {
        f /= base as f64;
        x += f * (i % base) as f64;
        i /= base;
    }
    x
}

#[cfg(test)]
mod tests {
    use super::halton;

    #[test]
    fn halton_is_the_radical_inverse() {
        assert_eq!([halton(1, 2), halton(2, 2), halton(3, 2), halton(6, 2)], [0.5, 0.25, 0.75, 0.375]);
        assert!((halton(1, 3) - 1.0 / 3.0).abs() < 1e-15 && (halton(5, 3) - 7.0 / 9.0).abs() < 1e-15);
        assert_eq!(halton(0, 5), 0.0);
    }
}
