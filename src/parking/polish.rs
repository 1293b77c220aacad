//! Refinements of the search that decide which basin the η³ multi-optimisation ends in and
//! whether its optimum passes the verification (issue #14: the default search was 5–10 %
//! costlier than a long reference search, or found nothing where one exists).
//!
//! * **Shortest seeds first.** J = λ1 κ_max + λ2 κ̇_max + λ3 s_tot is mostly length, so the
//!   geometric seeds of a pattern are sorted shortest first ([`by_length`]) and their short
//!   runs take turns with the best-ranked guesses by the unrefined penalised objective
//!   ([`seeds_first`]; that objective is mostly penalty, a poor predictor on its own: a new
//!   lattice's shorter seeds never got a run).
//! * **Curvature repair.** The kernel samples each path 16–400 times; a curvature peak between
//!   two samples can exceed κM by a few per cent on the verification grid although the kernel
//!   holds κ_max at 0.99 κM. [`repair_bounds`] tightens the kernel's bound by the overshoot the
//!   verification measured and polishes again on a denser grid (on the usual one the lowered
//!   bound need not bind: the peak stays between the samples), instead of giving up on a
//!   collision-free maneuver.

use super::evaluate::Verification;
use super::search::{Candidate, Context};
use super::seed::Seed;
use super::{Request, VERIFY_FACTOR};

/// Sort seeds by their geometric length, shortest first (stable: ties keep their order).
pub fn by_length(seeds: &mut Vec<Seed>) {
    crate::numeric::order::sort_by_key(seeds, |s| s.length());
}

/// Reorder `order` (indices of the best guess of each group, best ranked first) to take turns
/// between two predictors of the refined J: every group by rank (the unrefined penalised
/// objective) and the groups of geometric seeds in seed order (`group(k) < seed_groups`,
/// shortest first), each group once, the best-ranked one first.
pub fn seeds_first(order: &mut Vec<usize>, group: impl Fn(usize) -> usize, seed_groups: usize) {
    let mut by_seed: Vec<usize> = order.iter().copied().filter(|&k| group(k) < seed_groups).collect();
    crate::numeric::order::sort_by_key(&mut by_seed, |&k| group(k) as f64);
    let mut by_rank = std::mem::take(order).into_iter();
    let mut by_seed = by_seed.into_iter();
    let n = by_rank.len();
    while order.len() < n {
        for source in [&mut by_rank, &mut by_seed] {
            if let Some(k) = source.find(|k| !order.contains(k)) {
                order.push(k);
            }
        }
    }
}

/// Whether a verification failed only on κ or κ̇ (every path verified, regular, the body clear
/// by the verification's margin) by at most 30 %.
fn curvature_only(ctx: &Context, c: &Candidate, v: &Verification) -> bool {
    let km = ctx.car.max_curvature();
    let dkm = ctx.car.max_curvature_rate;
    v.failure.is_some()
        && v.splines.len() == c.pattern.h
        && v.splines.iter().all(|s| s.is_regular())
        && v.clearance >= 0.5 * v.eps
        && (v.kappa_max > km || v.dkappa_max > dkm)
        && v.kappa_max <= 1.3 * km
        && v.dkappa_max <= 1.3 * dkm
}

/// Repair a candidate whose verification failed only on κ or κ̇: up to two polishes (simplex
/// factor 0.15, `budget` evaluations each) on a kernel grid 4× denser, with the kernel's bound
/// lowered by the measured overshoot (bound × κM / κ_verified, likewise for κ̇). The bounds and
/// the grid are restored afterwards.
/// Returns the first repaired candidate that verifies.
pub fn repair_bounds(ctx: &mut Context, r: &Request, c: &Candidate, v: &Verification, budget: usize) -> Option<(Candidate, Verification)> {
    let km = ctx.car.max_curvature();
    let dkm = ctx.car.max_curvature_rate;
    let saved = ctx.bounds;
    // The kernel's samples missed the peak the verification found: the repair polishes on a
    // grid 4× denser (the verification's ε is 10× finer than the kernel's).
    let sampling = ctx.sampling;
    ctx.sampling.eps = sampling.eps / 4.0;
    ctx.sampling.min_n = 4 * sampling.min_n;
    let (mut c, mut v) = (c.clone(), v.clone());
    let mut found = None;
    for _ in 0..2 {
        if ctx.stopped || !curvature_only(ctx, &c, &v) {
            break;
        }
        if v.kappa_max > km {
            ctx.bounds[0] = ctx.bounds[0].min(saved[0] * km / v.kappa_max);
        }
        if v.dkappa_max > dkm {
            ctx.bounds[1] = ctx.bounds[1].min(saved[1] * dkm / v.dkappa_max);
        }
        c = ctx.optimise(&c.pattern, &c.z, 0.15, budget.max(2 * c.z.len() + 2));
        v = ctx.verify(&c, VERIFY_FACTOR, r.verify_eps);
        if v.failure.is_none() {
            found = Some((c, v));
            break;
        }
    }
    ctx.bounds = saved;
    ctx.sampling = sampling;
    found
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::DVec2;

    #[test]
    fn short_runs_take_turns_between_rank_and_seed_length() {
        // Best guesses of groups 4 (a heuristic guess), 2, 5, 0, 1 in rank order; groups 0–2
        // are seeds (shortest first). Turns: best ranked (4), shortest seed (0), next ranked
        // (2), next seed not yet taken (1), then the rest by rank (5).
        let groups = [4usize, 2, 5, 0, 1];
        let mut order: Vec<usize> = (0..5).collect();
        seeds_first(&mut order, |k| groups[k], 3);
        assert_eq!(order.iter().map(|&k| groups[k]).collect::<Vec<_>>(), vec![4, 0, 2, 1, 5]);
        // Without seeds the rank order stands.
        let mut order: Vec<usize> = (0..5).collect();
        seeds_first(&mut order, |k| groups[k], 0);
        assert_eq!(order, vec![0, 1, 2, 3, 4]);
    }

    #[test]
    fn seeds_sort_by_geometric_length_not_search_cost() {
        let seed = |lengths: Vec<f64>, cost: f64| Seed { cusps: vec![(DVec2::ZERO, 0.0)], lengths, cusp_curvatures: vec![(0.0, 0.0)], cost };
        let mut s = vec![seed(vec![6.0, 3.0], 11.0), seed(vec![4.0, 2.0, 1.0], 14.0), seed(vec![5.0, 2.5], 9.5)];
        by_length(&mut s);
        assert_eq!(s.iter().map(|x| x.length()).collect::<Vec<_>>(), vec![7.0, 7.5, 9.0]);
    }
}
