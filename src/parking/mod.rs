//! Autonomous parking: multi-optimised maneuvers of 1–3 η³-spline paths with cusps among
//! convex obstacles (thesis §2.1; spec `ch2_eta_splines_parking_trailer.md` §1.1, §4, §5).
//!
//! | file | piece |
//! |---|---|
//! | [`car`] | the car: wheelbase, δM → κM, κ̇M, body rectangle |
//! | [`maneuver`] | direction patterns, the z layout of Table 2.1, the interpolation data (§4.3) |
//! | [`evaluate`] | the optimiser's kernel and the final dense verification |
//! | [`seed`] | the geometric seed search: a hybrid A* per direction pattern (cusps, pattern) |
//! | [`search`] | guesses, scaled penalised optimisation (argmin Nelder–Mead) of one pattern |
//! | [`polish`] | shortest seeds first; the curvature repair of near misses |
//! | [`timing`] | velocity profiles per path (stopping at cusps) and δ(t) |
//! | [`scenes`] | scene builders: parallel, perpendicular, garage, three-point turn |
//! | [`presets`] | the thesis' examples on placeholder geometry and the scene families |
//!
//! Entry point: [`plan`] with a [`Request`]. Only maneuvers that pass the dense verification
//! are returned; otherwise the error says what blocked the search.
//!
//! **Backward paths (spec §9.4).** The thesis' occupancy span uses the tangent angle arg p′ as
//! the car heading on every path; on a backward path the heading is arg p′ + π, which is what
//! is used here (the body is not symmetric about the rear axle).

pub mod car;
pub mod evaluate;
pub mod maneuver;
pub mod polish;
pub mod presets;
pub mod scenes;
pub mod search;
pub mod seed;
pub mod timing;

pub use car::Car;
pub use maneuver::{Config, GoalMode, PathData, Pattern, Prefer};
pub use crate::collision::Scene;
pub use search::{Effort, Progress};
pub use seed::SeedSettings;
pub use timing::{SpeedLimits, Timing};

use crate::error::{check, Error, Result};
use crate::eta::EtaSpline;
use crate::geometry::{wrap_angle, DVec2};
use evaluate::{Sampling, Verification};
use search::{Candidate, Context, ProgressFn};
use seed::SeedSearch;
use std::f64::consts::PI;

/// Largest distance between start and goal (m).
pub const MAX_DISTANCE: f64 = 200.0;

/// Largest number of paths a request may ask for.
pub const MAX_PATHS: usize = 3;

/// A previous result to start from: its direction pattern and z (Table 2.1 layout).
#[derive(Debug, Clone, PartialEq)]
pub struct WarmStart {
    /// Direction σᵢ of each path (+1 forward, −1 backward, alternating), one per path (h ≤ 3).
    pub directions: Vec<f64>,
    /// The optimiser's vector z ∈ R^{8h−4} in the Table 2.1 layout (see [`maneuver`]).
    pub z: Vec<f64>,
}

/// A parking request.
#[derive(Debug, Clone, PartialEq)]
pub struct Request {
    /// The vehicle: wheelbase, steering and curvature-rate bounds, body (default [`Car::default`]).
    pub car: Car,
    /// Obstacle polygons (convex or simple; non-convex ones are split).
    pub obstacles: Vec<Vec<[f64; 2]>>,
    /// Optional parking-area bounds (min corner, max corner) the body must stay inside.
    pub bounds: Option<([f64; 2], [f64; 2])>,
    /// Start configuration q_A = (x, y, θ, δ) (m, m, rad, rad), rear-axle midpoint; |δ| ≤ δM.
    pub start: Config,
    /// Goal configuration q_B = (x, y, θ, δ) (m, m, rad, rad); within [`MAX_DISTANCE`] of the start.
    pub goal: Config,
    /// Direction the last path must have (spec §4.2; default [`GoalMode::Any`]).
    pub goal_mode: GoalMode,
    /// λ1, λ2, λ3 ≥ 0 (not all zero) of J = λ1 κ_max + λ2 κ̇_max + λ3 s_tot.
    pub weights: [f64; 3],
    /// Fewest paths first (the thesis' rule, default) or the lowest J over every h.
    pub prefer: Prefer,
    /// 1 … 3.
    pub max_paths: usize,
    /// A previous result to re-plan from (skips the cold search when it still fits).
    pub warm_start: Option<WarmStart>,
    /// Velocity, acceleration and jerk bounds used to time the maneuver ([`timing`]).
    pub speed: SpeedLimits,
    /// Body-point step of the optimiser's sampling (m).
    pub eps: f64,
    /// Body-point step of the verification (m); the verification also uses ≥ 10× the
    /// optimiser's samples.
    pub verify_eps: f64,
    /// Budgets of the search (evaluations, work units, seeds); default [`Effort::default`].
    pub effort: Effort,
}

impl Default for Request {
    fn default() -> Self {
        Self {
            car: Car::default(),
            obstacles: Vec::new(),
            bounds: None,
            start: Config::default(),
            goal: Config::default(),
            goal_mode: GoalMode::Any,
            weights: [0.5, 0.2, 0.3],
            prefer: Prefer::FewestPaths,
            max_paths: MAX_PATHS,
            warm_start: None,
            speed: SpeedLimits::default(),
            eps: 0.2,
            verify_eps: 0.02,
            effort: Effort::default(),
        }
    }
}

/// Share of the cold search's caps (evaluations, work) kept for the patterns of the last h
/// (maxPaths): the patterns of fewer paths, tried first, may not starve it (a 2-path pattern's
/// near misses and their curvature repair on a denser grid can take most of the cap).
pub const LAST_H_RESERVE: f64 = 0.3;

/// Share of the caps that the last h leaves for the refinement of full-curvature seeds
/// ([`Effort::tight_seed`]) when a smaller h has them and nothing has been found yet (it takes
/// about a quarter of the cap).
pub const TIGHT_RESERVE: f64 = 0.3;

/// Verification grid density relative to the optimiser's.
pub const VERIFY_FACTOR: usize = 10;

/// One pattern tried by the search.
#[derive(Debug, Clone, PartialEq)]
pub struct Attempt {
    /// The pattern, e.g. "+ − +".
    pub sequence: String,
    /// A verified maneuver was found for it.
    pub feasible: bool,
    /// J of that maneuver; `None` when there is none.
    pub cost: Option<f64>,
    /// Why it was rejected (empty when feasible).
    pub reason: String,
}

/// A verified maneuver.
#[derive(Debug, Clone, PartialEq)]
pub struct Plan {
    /// Number of paths h and the direction of the first (directions alternate at the cusps).
    pub pattern: Pattern,
    /// The optimal z (Table 2.1 layout).
    pub z: Vec<f64>,
    /// Interpolation data (endpoints, η) of each path, in driving order.
    pub paths: Vec<PathData>,
    /// The verified simplified η³-spline of each path (§4.3), in driving order.
    pub splines: Vec<EtaSpline>,
    /// κ_max = max |κ| over all paths (1/m) on the verification grid, ≤ κM (spec (2.7), (2.12)).
    pub kappa_max: f64,
    /// κ̇_max = max |dκ/ds| over all paths (1/m²) on the verification grid, ≤ κ̇M
    /// (spec (2.8), (2.13)).
    pub dkappa_max: f64,
    /// s_tot, the summed arc length of all paths (m) (spec (2.9)).
    pub total_length: f64,
    /// J = λ1 κ_max + λ2 κ̇_max + λ3 s_tot.
    pub cost: f64,
    /// Smallest separating-axis gap between the body and the scene on the verification grid
    /// (m); `None` when the scene has no obstacles and no bounds.
    pub clearance: Option<f64>,
    /// Number of verification samples of each path (uniform in the spline parameter u).
    pub verify_samples: Vec<usize>,
    /// Largest body-point step of the verification grid (m).
    pub verify_eps: f64,
    /// Objective evaluations the search spent (all patterns).
    pub evaluations: usize,
    /// Work units spent (see [`Effort::max_work`]); never more than the cap.
    pub work: u64,
    /// Whether the result came from the request's warm start rather than the cold search.
    pub warm_started: bool,
    /// Every pattern the search tried, in order, with its verdict.
    pub attempts: Vec<Attempt>,
    /// The maneuver in time: minimum-time profile per path, stopping at cusps ([`timing`]).
    pub timing: Timing,
}

impl Plan {
    /// A warm start from this result.
    pub fn warm_start(&self) -> WarmStart {
        WarmStart { directions: self.pattern.directions(), z: self.z.clone() }
    }
    /// The cusp configurations (x, y, car heading, steering held).
    pub fn cusps(&self, car: &Car) -> Vec<Config> {
        self.paths
            .windows(2)
            .map(|w| {
                let e = w[0].end;
                let heading = e.theta + if w[0].direction < 0.0 { std::f64::consts::PI } else { 0.0 };
                Config::new(e.x, e.y, crate::geometry::wrap_angle(heading), car.steer_of(e.kappa, w[0].direction))
            })
            .collect()
    }
}

fn check_config(name: &str, c: &Config, car: &Car) -> Result<()> {
    check::bounded(&format!("{name}.x"), c.x, crate::collision::COORD_LIMIT)?;
    check::bounded(&format!("{name}.y"), c.y, crate::collision::COORD_LIMIT)?;
    check::bounded(&format!("{name}.theta"), c.theta, 1e3)?;
    check::finite(&format!("{name}.delta"), c.delta)?;
    if c.delta.abs() > car.max_steer {
        return Err(Error::invalid(format!(
            "{name}.delta must be within ±maxSteer = ±{} rad (got {})",
            car.max_steer, c.delta
        )));
    }
    Ok(())
}

fn validate(r: &Request) -> Result<Scene> {
    r.car.validate()?;
    check_config("start", &r.start, &r.car)?;
    check_config("goal", &r.goal, &r.car)?;
    for (i, w) in r.weights.iter().enumerate() {
        check::bounded(&format!("weights[{i}]"), check::non_negative(&format!("weights[{i}]"), *w)?, 1e6)?;
    }
    if r.weights.iter().sum::<f64>() <= 0.0 {
        return Err(Error::invalid("weights: at least one of λ1, λ2, λ3 must be > 0"));
    }
    check::count("maxPaths", r.max_paths, 1, MAX_PATHS)?;
    let eps = check::positive("eps", r.eps)?;
    let veps = check::positive("verifyEps", r.verify_eps)?;
    if !(1e-3..=1.0).contains(&eps) || !(1e-4..=eps).contains(&veps) {
        return Err(Error::invalid(format!(
            "eps must be in [0.001, 1] m and verifyEps in [0.0001, eps] (got eps = {eps}, verifyEps = {veps})"
        )));
    }
    for (n, v) in [("speed.vMax", r.speed.v_max), ("speed.aMax", r.speed.a_max), ("speed.jMax", r.speed.j_max)] {
        check::bounded(n, check::positive(n, v)?, 1e3)?;
    }
    let a = DVec2::new(r.start.x, r.start.y);
    let b = DVec2::new(r.goal.x, r.goal.y);
    if a.distance(b) > MAX_DISTANCE {
        return Err(Error::invalid(format!(
            "the start and goal are {:.0} m apart: a parking maneuver is planned within {MAX_DISTANCE} m",
            a.distance(b)
        )));
    }
    if a.distance(b) < 1e-6 && crate::geometry::wrap_angle(r.start.theta - r.goal.theta).abs() < 1e-9 {
        return Err(Error::invalid("the start and goal configurations coincide: there is nothing to plan"));
    }
    Scene::new(&r.obstacles, r.bounds)
}

fn pose_gap(car: &Car, scene: &Scene, c: &Config) -> (f64, Option<usize>) {
    let body = car.body(DVec2::new(c.x, c.y), crate::geometry::unit(c.theta));
    scene.gap(&body, (0.5 * car.length()).hypot(0.5 * car.width), f64::INFINITY)
}

fn blocked(which: &str, who: Option<usize>, max_paths: usize) -> Error {
    let what = match who {
        Some(k) => format!("overlaps obstacle {}", k + 1),
        None => "leaves the parking-area bounds".to_string(),
    };
    let paths = if max_paths == 1 { "1 path".to_string() } else { format!("{max_paths} paths or fewer") };
    Error::infeasible(format!("no collision-free maneuver with {paths}: the {which} pose {what}"))
}

fn finish(ctx: &Context, r: &Request, c: &Candidate, v: Verification, warm: bool, attempts: Vec<Attempt>) -> Result<Plan> {
    let paths = ctx.paths(&c.pattern, &c.z);
    let directions = c.pattern.directions();
    let timing = timing::time_paths(&r.car, &v.splines, &directions, &r.speed, 0.04, r.start.theta)?;
    Ok(Plan {
        pattern: c.pattern,
        z: c.z.clone(),
        paths,
        cost: ctx.cost(v.kappa_max, v.dkappa_max, v.length),
        kappa_max: v.kappa_max,
        dkappa_max: v.dkappa_max,
        total_length: v.length,
        clearance: v.clearance.is_finite().then_some(v.clearance),
        verify_samples: v.samples,
        verify_eps: v.eps,
        splines: v.splines,
        evaluations: ctx.evaluations,
        work: ctx.work,
        warm_started: warm,
        attempts,
        timing,
    })
}

/// Plan a parking maneuver: warm start (if given and still compatible), else the cold search
/// over every pattern of h = 1 … maxPaths paths allowed by the goal mode, seeded by the
/// geometric search ([`seed`]); the first h with a verified maneuver wins, and among its
/// patterns the lowest J (the thesis' sequence search, spec §4.2), or with
/// [`Prefer::LowestCost`] the lowest J over every h.
pub fn plan(r: &Request) -> Result<Plan> {
    plan_with_progress(r, None)
}

/// As [`plan`], reporting progress of the cold search to `progress` every 256 objective
/// evaluations and every 2²² work units (and at each stage); the search stops when it returns
/// `false`. Whatever the callback does, the search stops at `effort.max_work` work units.
pub fn plan_with_progress<'p>(r: &Request, progress: Option<&'p mut ProgressFn<'p>>) -> Result<Plan> {
    let scene = validate(r)?;
    let car = &r.car;
    let (g, who) = pose_gap(car, &scene, &r.start);
    if g <= 0.0 {
        return Err(blocked("start", who, r.max_paths));
    }
    let (g, who) = pose_gap(car, &scene, &r.goal);
    if g <= 0.0 {
        return Err(blocked("goal", who, r.max_paths));
    }
    let sampling = Sampling { eps: r.eps, min_n: 16, max_n: 400, buffer: 0.5 * r.verify_eps };
    let mut ctx = Context::new(car, &scene, r.start, r.goal, r.weights, sampling);
    ctx.limit = r.effort.max_evaluations;
    ctx.work_limit = r.effort.max_work;
    ctx.progress = progress;
    let mut attempts = Vec::new();

    if let Some(w) = &r.warm_start {
        if let Some(p) = warm_pattern(w, r)? {
            // A short polish from the previous optimum first (the usual case while dragging);
            // if that does not verify (usually a near miss: the penalty optimum sits on a bound),
            // a shorter one with a smaller simplex from there, then a longer run with a wider
            // simplex before the full search.
            let w1 = r.effort.warm_evals;
            let mut z = w.z.clone();
            let mut why = String::new();
            for (stage, (factor, budget)) in [(0.2, w1), (0.1, w1 / 2), (0.5, 3 * w1)].into_iter().enumerate() {
                let mut c = ctx.optimise(&p, &z, factor, budget);
                let mut v = ctx.verify(&c, VERIFY_FACTOR, r.verify_eps);
                // Over κM or κ̇M only (the drag moved a curvature peak between the kernel's
                // samples): the curvature repair, still warm, once the cheap short polish has
                // had its turn (its dense grid makes an evaluation ~4× dearer).
                if stage >= 1 {
                    if let Some((rc, rv)) = polish::repair_bounds(&mut ctx, r, &c, &v, w1) {
                        (c, v) = (rc, rv);
                    }
                }
                match v.failure {
                    None => {
                        let cost = ctx.cost(v.kappa_max, v.dkappa_max, v.length);
                        attempts.push(Attempt { sequence: p.label(), feasible: true, cost: Some(cost), reason: String::new() });
                        return finish(&ctx, r, &c, v, true, attempts);
                    }
                    Some(w) => why = w,
                }
                z = c.z;
            }
            attempts.push(Attempt { sequence: format!("{} (warm start)", p.label()), feasible: false, cost: None, reason: why });
        }
    }

    cold_search(&mut ctx, r, attempts)
}

/// Share of the work cap below which the restarts from the winner may run (see
/// [`search::Effort::restart_evals`]).
const RESTART_SHARE: f64 = 0.6;

/// Share of the progress bar kept for the restarts from the winner (they take up to about a
/// quarter of a cold search).
const RESTART_PROGRESS: f64 = 0.15;

/// The cold search, the thesis' sequence search (spec §4.2): for h = 1, 2, … maxPaths, the
/// patterns of h paths allowed by the goal mode get their geometric seeds ([`seed`]) and are
/// refined by the η³ multi-optimisation; the first h with a verified maneuver wins, and among
/// its patterns the lowest J ([`Prefer::LowestCost`]: every h is searched, the lowest J wins).
fn cold_search(ctx: &mut Context, r: &Request, mut attempts: Vec<Attempt>) -> Result<Plan> {
    let mut patterns = Vec::new();
    for h in 1..=r.max_paths {
        for first in [1i8, -1] {
            let p = Pattern::new(h, first);
            if r.goal_mode.allows(p.last()) {
                patterns.push(p);
            }
        }
    }
    let e = &r.effort;
    let per_pattern = e.pattern_evals();
    let mut seeder = SeedSearch::new(ctx.car, ctx.scene, r.start, r.goal, e.seed);
    let mut best: Option<(Candidate, Verification, f64)> = None;
    let mut last_reason = String::new();
    let n = patterns.len().max(1) as f64;
    // Progress: the patterns share [0, bar], the restarts from the winner the rest (from
    // wherever the winning h ends).
    let bar = if e.restart_evals > 0 { 1.0 - RESTART_PROGRESS } else { 1.0 };
    let mut done = 0usize;
    let caps = (ctx.limit, ctx.work_limit);
    // Some h was cut short by its share of the caps.
    let mut cut = false;
    // The full-curvature seeds of each 1 < h < maxPaths none of whose patterns had a seed:
    // probed right after that h (`tight_h`: the last h that has them), fully refined only if
    // nothing else is found.
    let mut tight_seeds: Vec<Vec<(Pattern, Vec<seed::Seed>)>> = Vec::new();
    let mut tight_h = None;
    // What a probe that found nothing spent (work, evaluations): the gates of the winner's
    // spread guesses and restarts leave it out, so that it costs the later winner nothing.
    let mut probe = (0u64, 0usize);
    for h in 1..=r.max_paths {
        // The patterns of fewer paths leave the last h its reserve of the caps.
        let share = if h < r.max_paths {
            1.0 - LAST_H_RESERVE
        } else if best.is_none() && !tight_seeds.is_empty() {
            1.0 - TIGHT_RESERVE
        } else {
            1.0
        };
        ctx.resume((caps.0 as f64 * share) as usize, (caps.1 as f64 * share) as u64);
        if (best.is_some() && r.prefer == Prefer::FewestPaths) || ctx.cancelled {
            break;
        }
        if ctx.stopped {
            cut = true;
            continue;
        }
        // The geometric seeds of this h's patterns first (a 1-path pattern gets a quarter of
        // the expansions, a 2-path one two thirds: seeds that exist are found well within
        // them, on every campaign variation), then their refinement.
        let mut seeded: Vec<(Pattern, Vec<seed::Seed>)> = Vec::new();
        for p in patterns.iter().filter(|p| p.h == h) {
            ctx.begin_stage(format!("seed search {}", p.label()), bar * done as f64 / n, 0.0, 1);
            if ctx.stopped {
                break;
            }
            seeder.s.max_expansions = match h {
                1 => e.seed.max_expansions / 4,
                2 => e.seed.max_expansions * 2 / 3,
                _ => e.seed.max_expansions,
            };
            let before = seeder.work.get();
            seeder.work_limit = before.saturating_add(ctx.work_left());
            let mut seeds = seeder.search(p);
            ctx.charge(seeder.work.get() - before);
            // The finer lattice adds its distinct cusp patterns to a pattern that has seeds.
            if let (Some(fine), false) = (e.fine_seed, seeds.is_empty()) {
                for s in lattice_seeds(ctx, r, fine, p) {
                    if seeds.iter().all(|o| o.distinct_from(&s)) {
                        seeds.push(s);
                    }
                }
            }
            polish::by_length(&mut seeds);
            seeded.push((*p, seeds));
        }
        // No pattern of this h has a seed: the full-curvature lattice (a large car's bay, see
        // SeedSettings::tight); its seeds wait for the end, in case nothing else is found.
        let unseeded = !seeded.is_empty() && seeded.iter().all(|(_, s)| s.is_empty());
        if let (Some(tight), true) = (e.tight_seed, unseeded && h > 1 && h < r.max_paths && best.is_none() && !ctx.stopped) {
            let mut group = Vec::new();
            for (p, _) in &seeded {
                let mut seeds = lattice_seeds(ctx, r, tight, p);
                if !seeds.is_empty() {
                    polish::by_length(&mut seeds);
                    group.push((*p, seeds));
                }
            }
            if !group.is_empty() {
                tight_seeds.push(group);
                tight_h = Some(h);
            }
        }
        for (p, seeds) in &seeded {
            done += 1;
            if ctx.stopped {
                break;
            }
            ctx.begin_stage(format!("refining {}", p.label()), bar * (done - 1) as f64 / n, bar / n, per_pattern);
            // Patterns without a geometric seed: where the curvature-bounded lattice finds no
            // maneuver, the η³ refinement from local guesses rarely does (never on the campaign's
            // variations), so they get `unseeded_runs` short runs from the heuristic guesses
            // (default none); the last h (maxPaths) gets the full heuristic search as a last
            // resort when none of its patterns has a seed (for h = 3 they are 625).
            let last_resort = h == r.max_paths && best.is_none() && seeded.iter().all(|(_, s)| s.is_empty());
            let cands = if !seeds.is_empty() {
                ctx.search_seeded(p, seeds, e)
            } else if last_resort {
                ctx.search_pattern(p, e)
            } else if h < 3 && e.unseeded_runs > 0 {
                ctx.search_pattern(p, &Effort { short_runs: e.unseeded_runs, ..*e })
            } else {
                attempts.push(Attempt {
                    sequence: p.label(),
                    feasible: false,
                    cost: None,
                    reason: "the geometric search found no collision-free maneuver of this pattern".to_string(),
                });
                continue;
            };
            // The candidates in turn, then the near-miss polishes of the best one if it is close
            // to feasible. Seeds whose refinement still does not verify while no pattern of this
            // h has a maneuver yet: the heuristic guesses next (h = 3 has none among the seeded
            // ones), with their near-miss polishes. (The seeded near misses first: they are
            // cheaper than the heuristic search and usually in the better basin.)
            let fallback = !seeds.is_empty() && h == 3 && best.is_none();
            let (mut found, reason) = verify_first(ctx, r, p, cands);
            // A 2-path pattern whose seeds all end in infeasible minima (wide garages: the
            // lattice turns tighter than a κ̇-bounded spline can): the spread guesses.
            if found.is_none() && h == 2 && e.spread_runs > 0 && !ctx.stopped {
                let cands = ctx.search_spread(p, e, 0, e.spread_runs);
                if let (Some(f), _) = verify_first(ctx, r, p, cands) {
                    found = Some(f);
                }
            }
            if found.is_none() && fallback && !ctx.stopped {
                let cands = ctx.search_pattern(p, e);
                // If these fail too, the seeded near miss's reason stands (it is the closer one).
                if let (Some(f), _) = verify_first(ctx, r, p, cands) {
                    found = Some(f);
                }
            }
            match found {
                Some((c, v)) => {
                    let cost = ctx.cost(v.kappa_max, v.dkappa_max, v.length);
                    attempts.push(Attempt { sequence: p.label(), feasible: true, cost: Some(cost), reason: String::new() });
                    if best.as_ref().map_or(true, |(_, _, bc)| cost < *bc) {
                        best = Some((c, v, cost));
                    }
                }
                None => {
                    last_reason = format!("best candidate {} {}", p.label(), reason);
                    attempts.push(Attempt { sequence: p.label(), feasible: false, cost: None, reason });
                }
            }
        }
        // This h's full-curvature seeds, if it has them and nothing is found yet: a probe now
        // (a maneuver of this h ends the search by the thesis' rule, before the next h's
        // search spends its share of the caps), their full refinement only at the end.
        if let (Some(group), true, false) = (tight_seeds.last(), tight_h == Some(h), best.is_some() || ctx.stopped) {
            let before = (ctx.work, ctx.evaluations);
            tight_refinement(ctx, r, std::slice::from_ref(group), &mut best, &mut attempts, &mut last_reason, true);
            if best.is_none() {
                probe = (ctx.work - before.0, ctx.evaluations - before.1);
            }
        }
        cut |= ctx.stopped;
    }
    ctx.resume(caps.0, caps.1);
    // Nothing found: the full-curvature seeds get their full refinement.
    if best.is_none() {
        tight_refinement(ctx, r, &tight_seeds, &mut best, &mut attempts, &mut last_reason, false);
    }
    // A 2-path winner: its spread guesses with the standard simplex too, while the search is
    // below WINNER_SPREAD_SHARE of the work cap (and within RESTART_SHARE while they run). The
    // seeds' cusp in a long parallel gap is steeper than the best one; a cusp nearly parallel
    // to the kerb, which only a guess away from the seeds reaches, costs 10–15 % less.
    // Progress: the spread guesses take a third of what the patterns left, the restarts the rest.
    let mut at = bar * done as f64 / n;
    if let Some((c, v, cost)) = &mut best {
        let p = c.pattern;
        if p.h == 2 && e.winner_spread_runs > 0 && ((ctx.work - probe.0) as f64) < search::WINNER_SPREAD_SHARE * caps.1 as f64 {
            let share = (1.0 - at) / 3.0;
            let budget = e.winner_spread_runs * e.short_evals + e.polish_evals + e.final_evals;
            ctx.begin_stage(format!("spread guesses {}", p.label()), at, share, budget);
            at += share;
            ctx.resume(caps.0, (caps.1 as f64 * RESTART_SHARE) as u64);
            let cands = ctx.search_spread(&p, e, e.winner_spread_runs, 0);
            keep_cheaper(ctx, r, &p, cands, (c, v, cost), &mut attempts);
            ctx.resume(caps.0, caps.1);
        }
    }
    // Nelder–Mead stalls in 12–18 dimensions: restarts from the winner, the first with the
    // full simplex (it can leave a poor local minimum), then shrinking ones, while the budget
    // lasts; a cheaper verified maneuver replaces the winner.
    if let (Some((c, v, cost)), true) = (&mut best, e.restart_evals > 0) {
        ctx.begin_stage(format!("restarts {}", c.pattern.label()), at, 1.0 - at, 4 * e.restart_evals);
        let mut z = c.z.clone();
        let mut f = c.f;
        for factor in [1.0, 0.4, 0.15, 0.05] {
            // Only within RESTART_SHARE of the work cap, at the search's cost per evaluation so
            // far: the restarts refine, they must not make a long search longer.
            let work = (ctx.work - probe.0) as f64;
            let per = work / (ctx.evaluations - probe.1).max(1) as f64;
            if ctx.stopped || work + per * e.restart_evals as f64 > RESTART_SHARE * ctx.work_limit as f64 {
                break;
            }
            let n = ctx.optimise(&c.pattern, &z, factor, e.restart_evals);
            // A restart that gains less than 0.2 % ends the ladder.
            let stalled = n.f > f * (1.0 - 2e-3);
            f = f.min(n.f);
            let nv = ctx.verify(&n, VERIFY_FACTOR, r.verify_eps);
            if nv.failure.is_none() {
                let nc = ctx.cost(nv.kappa_max, nv.dkappa_max, nv.length);
                if nc < *cost {
                    (*c, *v, *cost) = (n.clone(), nv, nc);
                    report_cost(&mut attempts, &c.pattern, nc);
                }
            }
            if stalled {
                break;
            }
            z = n.z;
        }
    }
    // Work left: the winner's pattern gets the seeds of the shortest-path lattice, and a probe
    // from them (cusps where the greedy lattices put none).
    let work_left = !ctx.stopped && (ctx.work as f64) < RESTART_SHARE * caps.1 as f64;
    if let (Some((c, v, cost)), Some(s), true) = (&mut best, e.shortest_seed, work_left) {
        let p = c.pattern;
        // Only seeds of another cusp pattern than the winner's (whose basin is refined).
        let winner: Vec<(DVec2, f64)> = (0..p.h.saturating_sub(1))
            .map(|k| (DVec2::new(c.z[p.cusp_pos(k)], c.z[p.cusp_pos(k) + 1]), c.z[p.cusp_theta(k)] - if p.direction(k) < 0.0 { PI } else { 0.0 }))
            .collect();
        // (A 1-path winner has no cusp to move: no lattice.)
        let mut seeds = if winner.is_empty() { Vec::new() } else { lattice_seeds(ctx, r, s, &p) };
        seeds.retain(|sd| sd.cusps.iter().zip(&winner).any(|(a, b)| a.0.distance(b.0) > 1.0 || wrap_angle(a.1 - b.1).abs() > 0.3));
        if !seeds.is_empty() {
            ctx.begin_stage(format!("shortest-path seeds {}", p.label()), ctx.fraction(), 0.0, per_pattern);
            // Within SHORTEST_CAP of the work cap: a probe cut short finds nothing.
            ctx.resume(caps.0, (caps.1 as f64 * SHORTEST_CAP) as u64);
            let cands = ctx.probe_seeded(&p, &seeds, &Effort { wide_runs: 0, polish_runs: 1, heuristic_guesses: false, ..*e });
            keep_cheaper(ctx, r, &p, cands, (c, v, cost), &mut attempts);
            ctx.resume(caps.0, caps.1);
        }
    }
    if let Some((c, v, _)) = best {
        return finish(ctx, r, &c, v, false, attempts);
    }
    let paths = if r.max_paths == 1 { "1 path".to_string() } else { format!("{} paths or fewer", r.max_paths) };
    if ctx.stopped || cut {
        return Err(Error::infeasible(format!(
            "the search was stopped (its budget spent or cancelled) before a collision-free maneuver with {paths} was found"
        )));
    }
    if last_reason.is_empty() {
        last_reason = "the geometric search found no collision-free path for any pattern".to_string();
    }
    Err(Error::infeasible(format!(
        "no collision-free maneuver with {paths} was found ({last_reason}); try moving the start, more paths, or removing an obstacle"
    )))
}

/// Share of the work cap at which the probe from the shortest-path seeds
/// ([`Effort::shortest_seed`]) stops: it starts below the restarts' share, and never takes a
/// search to its cap.
const SHORTEST_CAP: f64 = 0.8;

/// The seeds of pattern `p` from a lattice with settings `s`, within the work left (charged).
fn lattice_seeds(ctx: &mut Context, r: &Request, s: seed::SeedSettings, p: &Pattern) -> Vec<seed::Seed> {
    let mut lattice = SeedSearch::new(ctx.car, ctx.scene, r.start, r.goal, s);
    lattice.work_limit = ctx.work_left();
    let seeds = lattice.search(p);
    ctx.charge(lattice.work.get());
    seeds
}

/// The full-curvature seeds ([`Effort::tight_seed`]) of one or more h, fewest paths first, while
/// no maneuver of fewer paths is found: their full refinement, or as a `probe` short runs that
/// are polished only if one comes close to feasible. The cheapest verified maneuver wins.
fn tight_refinement(
    ctx: &mut Context,
    r: &Request,
    tight_seeds: &[Vec<(Pattern, Vec<seed::Seed>)>],
    best: &mut Option<(Candidate, Verification, f64)>,
    attempts: &mut [Attempt],
    last_reason: &mut String,
    probe: bool,
) {
    let e = &r.effort;
    let per_pattern = e.pattern_evals();
    let at = ctx.fraction();
    for group in tight_seeds {
        for (p, seeds) in group {
            if ctx.stopped || best.as_ref().is_some_and(|(w, _, _)| w.pattern.h < p.h) {
                return;
            }
            ctx.begin_stage(format!("refining {} (full-curvature seeds)", p.label()), at, 0.0, per_pattern);
            let cands = if probe { ctx.probe_seeded(p, seeds, e) } else { ctx.search_seeded(p, seeds, e) };
            let (found, reason) = verify_first(ctx, r, p, cands);
            let attempt = attempts.iter_mut().rev().find(|a| a.sequence == p.label());
            match found {
                Some((c, v)) => {
                    let cost = ctx.cost(v.kappa_max, v.dkappa_max, v.length);
                    if let Some(a) = attempt {
                        (a.feasible, a.cost, a.reason) = (true, Some(cost), String::new());
                    }
                    if best.as_ref().map_or(true, |(_, _, bc)| cost < *bc) {
                        *best = Some((c, v, cost));
                    }
                }
                None => {
                    if best.is_none() {
                        *last_reason = format!("best candidate {} {}", p.label(), reason);
                    }
                    if let Some(a) = attempt {
                        a.reason = reason;
                    }
                }
            }
        }
    }
}

/// The first of `cands` that verifies replaces the winner `(c, v, cost)` of the same pattern
/// `p` if it is cheaper.
fn keep_cheaper(ctx: &mut Context, r: &Request, p: &Pattern, cands: Vec<Candidate>, (c, v, cost): (&mut Candidate, &mut Verification, &mut f64), attempts: &mut [Attempt]) {
    if let (Some((nc, nv)), _) = verify_first(ctx, r, p, cands) {
        let ncost = ctx.cost(nv.kappa_max, nv.dkappa_max, nv.length);
        if ncost < *cost {
            (*c, *v, *cost) = (nc, nv, ncost);
            report_cost(attempts, p, ncost);
        }
    }
}

/// A cheaper maneuver of pattern `p` replaced the winner: its attempt reports the cost returned.
fn report_cost(attempts: &mut [Attempt], p: &Pattern, cost: f64) {
    if let Some(a) = attempts.iter_mut().rev().find(|a| a.feasible && a.sequence == p.label()) {
        a.cost = Some(cost);
    }
}

/// The first candidate that passes the dense verification; if none does, the best one, if it
/// is a close miss ([`Context::close_to_feasible`]: penalty optima sit on the constraint
/// boundary), gets its near-miss repairs: a collision-free one over κM or κ̇M by a few per cent
/// gets the kernel's bound tightened by the measured overshoot (cheap), then up to three
/// polishes (simplex 0.3, 0.15, 0.3) while it stays close. Only close misses: over the
/// campaign's 200 variations no miss more than 10 % over κM was ever repaired, and each such
/// attempt took 15–25 % of the search's work cap. Otherwise the last reason.
fn verify_first(ctx: &mut Context, r: &Request, p: &Pattern, cands: Vec<Candidate>) -> (Option<(Candidate, Verification)>, String) {
    let mut reason = String::from("no candidate");
    let first = cands.first().cloned();
    let mut first_v = None;
    for c in cands {
        let v = ctx.verify(&c, VERIFY_FACTOR, r.verify_eps);
        match &v.failure {
            None => return (Some((c, v)), reason),
            Some(why) => reason = why.clone(),
        }
        first_v.get_or_insert(v);
    }
    let (Some(mut c), Some(v)) = (first, first_v) else { return (None, reason) };
    if !ctx.close_to_feasible(&c) {
        return (None, reason);
    }
    if let Some(found) = polish::repair_bounds(ctx, r, &c, &v, r.effort.polish_evals / 2) {
        return (Some(found), reason);
    }
    for factor in [0.3, 0.15, 0.3] {
        if ctx.stopped || !ctx.close_to_feasible(&c) {
            break;
        }
        c = ctx.optimise(p, &c.z, factor, r.effort.polish_evals);
        let v = ctx.verify(&c, VERIFY_FACTOR, r.verify_eps);
        match &v.failure {
            None => return (Some((c, v)), reason),
            Some(why) => reason = why.clone(),
        }
    }
    (None, reason)
}

/// The pattern of a warm start, or `None` when it no longer fits the request.
fn warm_pattern(w: &WarmStart, r: &Request) -> Result<Option<Pattern>> {
    let h = w.directions.len();
    if h == 0 || h > MAX_PATHS {
        return Err(Error::invalid(format!("warmStart.directions must have 1 to {MAX_PATHS} entries (got {h})")));
    }
    for (i, d) in w.directions.iter().enumerate() {
        if *d != 1.0 && *d != -1.0 {
            return Err(Error::invalid(format!("warmStart.directions[{i}] must be +1 or -1 (got {d})")));
        }
        if i > 0 && w.directions[i - 1] == *d {
            return Err(Error::invalid("warmStart.directions must alternate (+1, -1, …)"));
        }
    }
    let p = Pattern::new(h, if w.directions[0] > 0.0 { 1 } else { -1 });
    if w.z.len() != p.dim() {
        return Err(Error::invalid(format!("warmStart.z must have 8h − 4 = {} entries (got {})", p.dim(), w.z.len())));
    }
    for (i, v) in w.z.iter().enumerate() {
        check::bounded(&format!("warmStart.z[{i}]"), *v, 1e6)?;
    }
    for i in 0..h {
        for end in [false, true] {
            let k = p.eta(i, end);
            if w.z[k] <= 0.0 {
                return Err(Error::invalid(format!("warmStart.z[{k}] is an η and must be > 0 (got {})", w.z[k])));
            }
        }
    }
    if h > r.max_paths || !r.goal_mode.allows(p.last()) {
        return Ok(None);
    }
    Ok(Some(p))
}
