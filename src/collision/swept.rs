//! Dense swept checks: the smallest signed gap of a body along a sequence of placements.
//!
//! Sampling rule (the caller's): if no body point moves more than ε between consecutive
//! placements, a gap ≥ ε/2 at every placement certifies that the swept body never touches the
//! scene in between (the gap is 1-Lipschitz in the displacement of the body's points).

use super::body::Body;
use super::scene::Scene;

/// Where a swept body comes closest to the scene.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SweptGap {
    /// Smallest signed gap (m; < 0: the deepest penetration), capped at the cutoff.
    pub gap: f64,
    /// Index of the placement where it occurs.
    pub index: usize,
    /// Obstacle (0-based, as given) at that placement; `None` for the bounds or no obstacle.
    pub obstacle: Option<usize>,
}

/// The smallest gap of the bodies to the scene; pieces farther than `cutoff` are skipped (they
/// count as `cutoff`). Stops early, returning that placement, as soon as a gap falls below
/// `stop` (use `f64::NEG_INFINITY` to scan everything). `None` for an empty sequence.
pub fn min_gap(scene: &Scene, bodies: impl IntoIterator<Item = Body>, cutoff: f64, stop: f64) -> Option<SweptGap> {
    let mut best: Option<SweptGap> = None;
    for (index, b) in bodies.into_iter().enumerate() {
        let (gap, obstacle) = scene.gap(&b, b.radius(), cutoff);
        if best.map_or(true, |m| gap < m.gap) {
            best = Some(SweptGap { gap, index, obstacle });
        }
        if gap < stop {
            break;
        }
    }
    best
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::DVec2;

    #[test]
    fn a_box_sliding_past_a_wall() {
        let s = Scene::new(&[vec![[0.0, 2.0], [1.0, 2.0], [1.0, 3.0], [0.0, 3.0]]], None).unwrap();
        // A 1 × 1 box moving along y = 0 … 3 in steps of 0.5: its top edge is at y + 0.5; at
        // y = 2.5 it covers the wall exactly (penetration 1), at y = 3 by half.
        let bodies = (0..7).map(|k| Body::rect(DVec2::new(0.5, 0.5 * k as f64), DVec2::X, -0.5, 0.5, 0.5));
        let m = min_gap(&s, bodies.clone(), f64::INFINITY, f64::NEG_INFINITY).unwrap();
        assert_eq!(m.index, 5);
        assert!((m.gap + 1.0).abs() < 1e-12, "{m:?}");
        assert_eq!(m.obstacle, Some(0));
        // Early stop at the first overlap (y + 0.5 > 2).
        let m = min_gap(&s, bodies, f64::INFINITY, 0.0).unwrap();
        assert_eq!(m.index, 4);
    }
}
