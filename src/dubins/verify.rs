//! Verifiers (spec §5, invariants 1–6). They recompute everything from the segments by exact
//! pose stepping; an `Err` (kind `Numerical`) names the first violated condition.

use std::f64::consts::TAU;

use super::airplane::{Plan, Request, Regime};
use super::segment::chain_end_with;
use super::{shortest_length, DubinsPath, Segment, SegmentKind};
use crate::error::{Error, Result};
use crate::geometry::Pose;

/// Relative position tolerance (times the problem scale).
pub const POSITION_TOL: f64 = 1e-9;
/// Absolute heading tolerance (rad).
pub const HEADING_TOL: f64 = 1e-9;

fn fail(msg: String) -> Result<()> {
    Err(Error::numerical(msg))
}

/// A chain of segments from `start` reaches `goal` (position to `1e-9·scale`, heading to
/// 1e-9 rad modulo 2π), and every arc has radius ≥ `min_radius·(1 − 1e-12)`. `scale` is
/// `max(1, |start|, |goal|, total length, min_radius)`.
pub fn verify_chain(start: Pose, segments: &[Segment], goal: Pose, min_radius: f64) -> Result<()> {
    verify_chain_with(start, start.theta.sin_cos(), segments, goal, goal.theta.sin_cos(), min_radius)
}

/// [`verify_chain`] given `(sin θ, cos θ)` of the start and goal headings (a caller that has
/// them saves their computation). The heading test compares the end heading's sine and cosine,
/// carried along the chain, with the goal's: the chord between the two directions,
/// `2 sin(Δθ/2)`, equals the heading error Δθ to a relative 1e-19 at the tolerance.
pub(crate) fn verify_chain_with(
    start: Pose,
    start_sc: (f64, f64),
    segments: &[Segment],
    goal: Pose,
    (s1, c1): (f64, f64),
    min_radius: f64,
) -> Result<()> {
    let mut total = 0.0;
    for (i, s) in segments.iter().enumerate() {
        if !(s.length.is_finite() && s.length >= 0.0) {
            return fail(format!("segment {i} has an invalid length {}", s.length));
        }
        if s.kind != SegmentKind::S && !(s.radius >= min_radius * (1.0 - 1e-12)) {
            return fail(format!(
                "segment {i} turns with radius {} below the minimum {min_radius}",
                s.radius
            ));
        }
        total += s.length;
    }
    let (end, (sn, cs)) = chain_end_with(start, start_sc, segments);
    let scale = 1f64
        .max(start.position().length())
        .max(goal.position().length())
        .max(total)
        .max(min_radius);
    let perr = (end.position() - goal.position()).length();
    if !(perr <= POSITION_TOL * scale) {
        return fail(format!("the path ends {perr:e} m from the goal (scale {scale:e} m)"));
    }
    let herr = ((sn - s1) * (sn - s1) + (cs - c1) * (cs - c1)).sqrt();
    if !(herr <= HEADING_TOL) {
        return fail(format!("the path ends with a heading error of {herr:e} rad"));
    }
    Ok(())
}

/// A planar Dubins path reaches `goal` with radius ≥ its radius.
pub fn verify_dubins(path: &DubinsPath, goal: Pose) -> Result<()> {
    verify_chain(path.start, &path.segments, goal, path.radius)
}

/// Every condition an airplane path must satisfy for its request:
/// the horizontal path reaches the goal pose with turning radius ≥ ρ; the altitude reaches
/// `goal.z`; `|climb| ≤ ` the rate limit; duration = ground length / v and ground length =
/// Σ segment lengths; the regime agrees with `h` and `Δ`; the duration equals the lower bound
/// `max(Δ, h)/v` except in a gap, where it lies in `[h/v, (Δ + 2πρ)/v]`.
pub fn verify_airplane(req: &Request, path: &Plan) -> Result<()> {
    let rho = req.radius;
    let (s, g) = (req.start.planar(), req.goal.planar());
    verify_chain(s, &path.segments, g, rho)?;
    let lh: f64 = path.segments.iter().map(|x| x.length).sum();
    let ltol = 1e-9 * lh.max(rho);
    if !((lh - path.ground_length).abs() <= ltol) {
        return fail(format!("segment lengths sum to {lh}, not the ground length {}", path.ground_length));
    }
    let t = path.ground_length / req.speed;
    if !((path.duration - t).abs() <= 1e-12 * t.max(1e-300)) && path.duration != t {
        return fail(format!("duration {} differs from ground length / speed = {t}", path.duration));
    }
    let w = req.rate_limit();
    if !(path.climb.abs() <= w * (1.0 + 1e-12)) {
        return fail(format!("climb rate {} exceeds the limit {w}", path.climb));
    }
    let dz = req.goal.z - req.start.z;
    let zend = req.start.z + path.climb * path.duration;
    let zscale = 1f64.max(req.start.z.abs()).max(req.goal.z.abs()).max(lh);
    if !((zend - req.goal.z).abs() <= POSITION_TOL * zscale) {
        return fail(format!("the path ends at altitude {zend}, not {}", req.goal.z));
    }
    // Optimality and classification (recomputed independently of the planner's fields).
    let delta = shortest_length(s, g, rho);
    let h = dz.abs() * (req.speed / w);
    let bound = delta.max(h);
    let btol = 1e-9 * bound.max(rho);
    if !(lh >= bound - btol) {
        return fail(format!("ground length {lh} is below the lower bound max(Δ, h) = {bound}"));
    }
    let expect = if h <= delta {
        Regime::Low
    } else if h >= delta + TAU * rho - 1e-12 * rho.max(delta) {
        Regime::High
    } else if path.regime == Regime::MediumGap {
        Regime::MediumGap
    } else {
        Regime::Medium
    };
    if path.regime != expect {
        return fail(format!(
            "regime {} does not match h = {h}, Δ = {delta} (expected {})",
            path.regime.as_str(),
            expect.as_str()
        ));
    }
    match path.regime {
        Regime::MediumGap => {
            let Some(gap) = path.gap else {
                return fail("a medium-gap path must report its gap".into());
            };
            if !(gap.l_max <= gap.l2 && (gap.l2 - lh).abs() <= ltol) {
                return fail(format!("inconsistent gap ({}, {}) for ground length {lh}", gap.l_max, gap.l2));
            }
            if !(lh <= delta + TAU * rho + btol) {
                return fail(format!("gap path of length {lh} is longer than Δ + 2πρ"));
            }
        }
        _ => {
            if path.gap.is_some() {
                return fail("only a medium-gap path reports a gap".into());
            }
            if !(lh <= bound + btol) {
                return fail(format!("ground length {lh} exceeds the optimum max(Δ, h) = {bound}"));
            }
        }
    }
    Ok(())
}
