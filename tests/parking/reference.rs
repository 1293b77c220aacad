//! An independent reference for the parking campaign (issue #14): not the default search with
//! a larger budget, but two other ways of finding the cusps, both refined by the same η³
//! multi-optimisation and accepted only by the same dense verification.
//!
//! * **A shortest-path lattice.** The hybrid-A* lattice of `parking::seed` run as a (nearly)
//!   optimal search instead of the default's greedy one: a finer lattice (0.25 m cells, 128
//!   headings, 0.5 m primitives), heuristic weight 1.05 instead of 1.4, no steering-change
//!   penalty, a small cusp penalty (pure length is the dominant term of J), two curvature
//!   levels of the arcs (0.95 κM and 0.7 κM: the second prefers wider, smoother turns), and up
//!   to 10 distinct cusp patterns each.
//! * **Random multistart** (the thesis' "stochastic global optimisation", spec §4.5): cusp
//!   poses drawn uniformly (seeded) around start and goal where the body is clear, ranked by
//!   the penalised objective of their initial z, the best distinct ones optimised.
//!
//! The default search's fourth lattice (`SeedSettings::shortest`, used only with work left)
//! has the first lattice's settings with a tenth of its expansions; the random multistart and
//! the long runs below are the reference's own.
//!
//! Every start gets three Nelder–Mead runs with shrinking simplexes (3 000 + 2 500 + 1 500
//! evaluations), far more than the default's per-candidate budget. Deterministic.

use kinolab::geometry::{unit, DVec2};
use kinolab::parking::evaluate::Sampling;
use kinolab::parking::search::{Candidate, Context};
use kinolab::parking::seed::{SeedSearch, SeedSettings};
use kinolab::parking::{Pattern, Request, Scene, VERIFY_FACTOR};
use rand::{rngs::SmallRng, Rng, SeedableRng};
use std::f64::consts::{PI, TAU};

/// The best verified maneuver the reference finds: fewest paths first (the thesis' rule), then
/// the lowest J among the patterns of that h.
#[derive(Debug, Clone, PartialEq)]
pub struct Best {
    /// Pattern label, e.g. "+ − +".
    pub label: String,
    /// Number of paths.
    pub h: usize,
    /// J of the verified maneuver.
    pub cost: f64,
}

/// Version of the reference written into the campaign's cache files: change it when the
/// reference changes, so stale results are recomputed.
pub const VERSION: &str = "ref-v1";

/// Lattice settings of the reference (curvature fraction given).
fn lattice(curvature_fraction: f64) -> SeedSettings {
    SeedSettings {
        cell: 0.25,
        headings: 128,
        step: 0.5,
        curvature_fraction,
        margin: 0.04,
        cusp_penalty: 0.5,
        steer_penalty: 0.0,
        greed: 1.05,
        max_expansions: 120_000,
        max_seeds: 10,
    }
}

/// Random cusp poses (rear axle, car heading) with a clear body, around start and goal.
fn random_poses(ctx: &Context, rng: &mut SmallRng, n: usize) -> Vec<(DVec2, f64)> {
    let a = DVec2::new(ctx.start.x, ctx.start.y);
    let b = DVec2::new(ctx.goal.x, ctx.goal.y);
    let pad = DVec2::splat(ctx.car.length() + 3.0);
    let (lo, hi) = (a.min(b) - pad, a.max(b) + pad);
    let mut v = Vec::new();
    let mut tries = 0;
    while v.len() < n && tries < 200 * n {
        tries += 1;
        let p = DVec2::new(rng.gen_range(lo.x..hi.x), rng.gen_range(lo.y..hi.y));
        let th = rng.gen_range(0.0..TAU);
        let body = ctx.car.body(p, unit(th));
        if ctx.scene.gap(&body, body.radius(), 1.0).0 > 0.05 {
            v.push((p, th));
        }
    }
    v
}

/// z of a set of cusp poses: Θ from the heading (+π after a backward path), K = 0, κ̇ = 0,
/// η = chord (at least 0.3 car lengths).
fn z_of(ctx: &Context, p: &Pattern, cusps: &[(DVec2, f64)]) -> Vec<f64> {
    let mut z = vec![0.0; p.dim()];
    let mut pts = vec![DVec2::new(ctx.start.x, ctx.start.y)];
    for (c, (pos, th)) in cusps.iter().enumerate() {
        let k = p.cusp_pos(c);
        z[k] = pos.x;
        z[k + 1] = pos.y;
        z[p.cusp_theta(c)] = th + if p.direction(c) < 0.0 { PI } else { 0.0 };
        pts.push(*pos);
    }
    pts.push(DVec2::new(ctx.goal.x, ctx.goal.y));
    for i in 0..p.h {
        let chord = pts[i].distance(pts[i + 1]).max(0.3 * ctx.car.length());
        z[p.eta(i, false)] = chord;
        z[p.eta(i, true)] = chord;
    }
    z
}

fn cusps_of(p: &Pattern, z: &[f64]) -> Vec<(DVec2, f64)> {
    (0..p.h - 1).map(|c| (DVec2::new(z[p.cusp_pos(c)], z[p.cusp_pos(c) + 1]), z[p.cusp_theta(c)])).collect()
}

fn distinct(a: &[(DVec2, f64)], b: &[(DVec2, f64)]) -> bool {
    a.iter().zip(b).any(|(x, y)| x.0.distance(y.0) > 1.0 || kinolab::geometry::wrap_angle(x.1 - y.1).abs() > 0.3)
}

/// The starts of one pattern: lattice seeds and random multistart, best initial objective
/// first, at most `keep` of each source with distinct cusps.
fn starts(ctx: &mut Context, r: &Request, p: &Pattern, rng: &mut SmallRng) -> Vec<Vec<f64>> {
    let mut out: Vec<Vec<f64>> = Vec::new();
    let pick = |ctx: &mut Context, zs: Vec<Vec<f64>>, keep: usize, out: &mut Vec<Vec<f64>>| {
        let mut ranked: Vec<(f64, Vec<f64>)> = zs.into_iter().map(|z| (ctx.penalised(p, &z).0, z)).collect();
        ranked.sort_by(|a, b| a.0.total_cmp(&b.0));
        let mut kept: Vec<Vec<f64>> = Vec::new();
        for (_, z) in ranked {
            if kept.len() >= keep {
                break;
            }
            if p.h == 1 || kept.iter().all(|k| distinct(&cusps_of(p, k), &cusps_of(p, &z))) {
                kept.push(z);
            }
        }
        out.extend(kept);
    };
    if p.h == 1 {
        // No cusp: the chord guess with a few η scalings.
        let base = z_of(ctx, p, &[]);
        let zs = [0.5, 1.0, 1.5, 2.5].iter().map(|f| base.iter().map(|v| v * f).collect()).collect();
        pick(ctx, zs, 4, &mut out);
        return out;
    }
    // The shortest-path lattice, two curvature levels.
    for cf in [0.95, 0.7] {
        let mut s = SeedSearch::new(ctx.car, ctx.scene, r.start, r.goal, lattice(cf));
        let seeds = s.search(p);
        let mut zs = Vec::new();
        for sd in &seeds {
            for (by_length, k) in [(true, false), (true, true), (false, false), (false, true)] {
                zs.push(ctx.seed_z(p, sd, by_length, k));
            }
        }
        if std::env::var("KINOLAB_REF_DEBUG").is_ok() {
            println!("    ref lattice {cf}: {} seeds, starts {}..", seeds.len(), out.len());
        }
        pick(ctx, zs, 6, &mut out);
    }
    // Random multistart.
    let n = if p.h == 2 { 600 } else { 120 };
    let poses = random_poses(ctx, rng, n);
    let mut zs = Vec::new();
    if p.h == 2 {
        for c in &poses {
            zs.push(z_of(ctx, p, &[*c]));
        }
    } else {
        for (i, a) in poses.iter().enumerate() {
            for b in poses.iter().skip(i % 7).step_by(7) {
                zs.push(z_of(ctx, p, &[*a, *b]));
            }
        }
    }
    pick(ctx, zs, 8, &mut out);
    out
}

/// Refine one start: three runs with shrinking simplexes; the verified candidates.
fn refine(ctx: &mut Context, r: &Request, p: &Pattern, z: &[f64]) -> Option<f64> {
    let mut c: Candidate = ctx.optimise(p, z, 1.0, 3000);
    let mut best: Option<f64> = None;
    for (factor, evals) in [(0.4, 2500), (0.15, 1500), (0.05, 1000)] {
        let v = ctx.verify(&c, VERIFY_FACTOR, r.verify_eps);
        if v.failure.is_none() {
            let j = ctx.cost(v.kappa_max, v.dkappa_max, v.length);
            best = Some(best.map_or(j, |b: f64| b.min(j)));
        }
        let km = ctx.car.max_curvature();
        if c.metrics.kappa_max > 1.3 * km || c.metrics.min_gap < -0.3 {
            break;
        }
        c = ctx.optimise(p, &c.z.clone(), factor, evals);
    }
    let v = ctx.verify(&c, VERIFY_FACTOR, r.verify_eps);
    if v.failure.is_none() {
        let j = ctx.cost(v.kappa_max, v.dkappa_max, v.length);
        best = Some(best.map_or(j, |b: f64| b.min(j)));
    }
    best
}

/// The reference search of a request (deterministic); `None` when it finds no maneuver.
pub fn reference(r: &Request) -> Option<Best> {
    let scene = Scene::new(&r.obstacles, r.bounds).ok()?;
    let sampling = Sampling { eps: r.eps, min_n: 16, max_n: 400, buffer: 0.5 * r.verify_eps };
    let mut ctx = Context::new(&r.car, &scene, r.start, r.goal, r.weights, sampling);
    let mut rng = SmallRng::seed_from_u64(14);
    for h in 1..=r.max_paths {
        let mut best: Option<Best> = None;
        for first in [1i8, -1] {
            let p = Pattern::new(h, first);
            if !r.goal_mode.allows(p.last()) {
                continue;
            }
            for (i, z) in starts(&mut ctx, r, &p, &mut rng).into_iter().enumerate() {
                let found = refine(&mut ctx, r, &p, &z);
                if std::env::var("KINOLAB_REF_DEBUG").is_ok() {
                    println!("    ref {} start {i} cusps {:?}: {found:?}", p.label(), cusps_of(&p, &z));
                }
                if let Some(j) = found {
                    if best.as_ref().map_or(true, |b| j < b.cost) {
                        best = Some(Best { label: p.label(), h, cost: j });
                    }
                }
            }
        }
        if best.is_some() {
            return best;
        }
    }
    None
}
