//! Exact pose stepping along arcs and straight lines (spec §3.1), and sampling of a chain of
//! segments.

use super::{Segment, SegmentKind};
use crate::geometry::Pose;
use crate::path::PathPoint;

/// The pose after travelling `s` metres (may be negative: backwards) along a segment of kind
/// `kind` and radius `radius`, from `p`. The heading is not wrapped.
pub fn advance(p: Pose, kind: SegmentKind, s: f64, radius: f64) -> Pose {
    match kind {
        SegmentKind::S => {
            let (sn, cs) = p.theta.sin_cos();
            Pose::new(p.x + s * cs, p.y + s * sn, p.theta)
        }
        _ => {
            let sigma = kind.sign();
            let th1 = p.theta + sigma * s / radius;
            let (s0, c0) = p.theta.sin_cos();
            let (s1, c1) = th1.sin_cos();
            Pose::new(p.x + sigma * radius * (s1 - s0), p.y - sigma * radius * (c1 - c0), th1)
        }
    }
}

/// The pose at the end of a segment.
pub(crate) fn segment_end(p: Pose, seg: &Segment) -> Pose {
    advance(p, seg.kind, seg.length, seg.radius)
}

/// The end pose of a chain of segments (heading not wrapped). The sine and cosine of the
/// heading are carried along the chain (one `sin_cos` per arc, of its turn, and the addition
/// formulas; none for a straight piece) instead of recomputed at both ends of every piece.
pub(crate) fn chain_end(start: Pose, segs: &[Segment]) -> Pose {
    chain_end_with(start, start.theta.sin_cos(), segs).0
}

/// [`chain_end`] given `(sin θ, cos θ)` of the start heading; also returns those of the end
/// heading.
pub(crate) fn chain_end_with(start: Pose, (mut sn, mut cs): (f64, f64), segs: &[Segment]) -> (Pose, (f64, f64)) {
    let mut p = start;
    for g in segs {
        match g.kind {
            SegmentKind::S => p = Pose::new(p.x + g.length * cs, p.y + g.length * sn, p.theta),
            _ => {
                let sigma = g.kind.sign();
                let turn = sigma * g.length / g.radius;
                let (st, ct) = turn.sin_cos();
                let (s1, c1) = (sn * ct + cs * st, cs * ct - sn * st);
                p = Pose::new(p.x + sigma * g.radius * (s1 - sn), p.y - sigma * g.radius * (c1 - cs), p.theta + turn);
                (sn, cs) = (s1, c1);
            }
        }
    }
    (p, (sn, cs))
}

/// The point at arc length `s` (clamped to `[0, total]`) of a chain starting at `start`.
/// θ is continuous (unwrapped), κ is the segment's signed curvature, dκ/ds = 0.
pub fn point_on_chain(start: Pose, segs: &[Segment], s: f64) -> PathPoint {
    let total: f64 = segs.iter().map(|g| g.length).sum();
    let s = if s.is_nan() { 0.0 } else { s.clamp(0.0, total) };
    let mut p = start;
    let mut acc = 0.0;
    let mut kappa = segs.first().map_or(0.0, |g| g.kappa());
    for (i, g) in segs.iter().enumerate() {
        let last = i + 1 == segs.len();
        if s <= acc + g.length || last {
            let local = (s - acc).clamp(0.0, g.length);
            let q = advance(p, g.kind, local, g.radius);
            return PathPoint { s, x: q.x, y: q.y, theta: q.theta, kappa: g.kappa(), dkappa: 0.0 };
        }
        p = segment_end(p, g);
        acc += g.length;
        kappa = g.kappa();
    }
    PathPoint { s, x: p.x, y: p.y, theta: p.theta, kappa, dkappa: 0.0 }
}
