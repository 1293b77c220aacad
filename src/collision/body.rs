//! An oriented rectangle: the body of a car, a truck or a trailer placed in the plane.

use crate::geometry::DVec2;

/// A rectangle placed in the plane (corners counter-clockwise, its two edge directions).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Body {
    /// Corners, counter-clockwise.
    pub corners: [DVec2; 4],
    /// Unit forward and left axes (the rectangle's edge normals).
    pub axes: [DVec2; 2],
    /// Centre of the rectangle.
    pub center: DVec2,
}

impl Body {
    /// The rectangle at reference point `p` with unit forward axis `f`, from `back` to `front`
    /// along `f` (metres, `back` < `front`, usually `back` ≤ 0) and ±`half_width` across.
    pub fn rect(p: DVec2, f: DVec2, back: f64, front: f64, half_width: f64) -> Self {
        let left = f.perp();
        let c = [
            p + f * back - left * half_width,
            p + f * front - left * half_width,
            p + f * front + left * half_width,
            p + f * back + left * half_width,
        ];
        Self { corners: c, axes: [f, left], center: 0.5 * (c[0] + c[2]) }
    }

    /// Radius of the circle about [`Body::center`] through the corners (broad phase).
    pub fn radius(&self) -> f64 {
        self.center.distance(self.corners[0])
    }
}
