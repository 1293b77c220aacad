//! Refinements of the search that decide which basin the η³ multi-optimisation ends in and
//! whether its optimum passes the verification (issue #14: the default search was 5–10 %
//! costlier than a long reference search, or found nothing where one exists).
//!
//! * **Shortest seeds first.** J = λ1 κ_max + λ2 κ̇_max + λ3 s_tot is mostly length, so the
//!   geometric seeds of a pattern are refined shortest first ([`by_length`], [`seeds_first`]),
//!   not in the order of their unrefined penalised objective (mostly penalty, a poor predictor).
//! * **Curvature repair.** The kernel samples each path 16–400 times; a curvature peak between
//!   two samples can exceed κM by a few per cent on the verification grid although the kernel
//!   holds κ_max at 0.99 κM. [`repair_bounds`] tightens the kernel's bound by the overshoot the
//!   verification measured and polishes again, instead of giving up on a collision-free
//!   maneuver.

use super::evaluate::Verification;
use super::search::{Candidate, Context};
use super::seed::Seed;
use super::{Request, VERIFY_FACTOR};

/// Sort seeds by their geometric length, shortest first (stable: ties keep their order).
pub fn by_length(seeds: &mut [Seed]) {
    seeds.sort_by(|a, b| a.length().total_cmp(&b.length()));
}

/// Reorder `order` (indices of the best guess of each group, best ranked first) so that the
/// groups of geometric seeds (`group(k) < seed_groups`) come first in seed order; the other
/// groups keep their rank order after them.
pub fn seeds_first(order: &mut [usize], group: impl Fn(usize) -> usize, seed_groups: usize) {
    order.sort_by_key(|&k| {
        let g = group(k);
        if g < seed_groups {
            (0, g)
        } else {
            (1, 0)
        }
    });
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
/// factor 0.15, half the polish budget each) with the kernel's bound lowered by the measured
/// overshoot (bound × κM / κ_verified, likewise for κ̇). The bounds are restored afterwards.
/// Returns the first repaired candidate that verifies.
pub fn repair_bounds(ctx: &mut Context, r: &Request, c: &Candidate, v: &Verification) -> Option<(Candidate, Verification)> {
    let km = ctx.car.max_curvature();
    let dkm = ctx.car.max_curvature_rate;
    let saved = ctx.bounds;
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
        c = ctx.optimise(&c.pattern, &c.z.clone(), 0.15, (r.effort.polish_evals / 2).max(2 * c.z.len() + 2));
        v = ctx.verify(&c, VERIFY_FACTOR, r.verify_eps);
        if v.failure.is_none() {
            found = Some((c, v));
            break;
        }
    }
    ctx.bounds = saved;
    found
}
