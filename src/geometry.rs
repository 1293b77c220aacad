//! Shared geometric vocabulary: poses and angle helpers.

use serde::{Deserialize, Serialize};
use std::f64::consts::{PI, TAU};

pub use glam::{DVec2, DVec3};

/// A planar pose: position and heading (radians, counter-clockwise from +x).
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Pose {
    /// x coordinate of the reference point (m), world frame.
    pub x: f64,
    /// y coordinate of the reference point (m), world frame.
    pub y: f64,
    /// Heading (rad), counter-clockwise from +x; not wrapped (any real value).
    pub theta: f64,
}

impl Pose {
    /// A pose at `(x, y)` (m) with heading `theta` (rad), taken as given (no wrapping).
    pub const fn new(x: f64, y: f64, theta: f64) -> Self {
        Self { x, y, theta }
    }
    /// The position as a vector.
    pub fn position(&self) -> DVec2 {
        DVec2::new(self.x, self.y)
    }
    /// The unit tangent `(cos θ, sin θ)`.
    pub fn tangent(&self) -> DVec2 {
        unit(self.theta)
    }
    /// The unit normal, 90° to the left of the tangent.
    pub fn normal(&self) -> DVec2 {
        unit(self.theta).perp()
    }
}

/// `(cos θ, sin θ)`.
pub fn unit(theta: f64) -> DVec2 {
    let (s, c) = theta.sin_cos();
    DVec2::new(c, s)
}

/// Wrap an angle to `(-π, π]`.
pub fn wrap_angle(a: f64) -> f64 {
    if (-PI..=PI).contains(&a) && a != -PI {
        return a; // the common case, without a floating-point remainder
    }
    let r = a.rem_euclid(TAU);
    if r > PI {
        r - TAU
    } else {
        r
    }
}

/// Wrap an angle to `[0, 2π)`.
pub fn wrap_2pi(a: f64) -> f64 {
    let r = a.rem_euclid(TAU);
    if r >= TAU {
        0.0
    } else {
        r
    }
}

/// Make a sequence of headings continuous (no jumps of more than π between neighbours).
pub fn unwrap_angles(theta: &mut [f64]) {
    for i in 1..theta.len() {
        let d = wrap_angle(theta[i] - theta[i - 1]);
        theta[i] = theta[i - 1] + d;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn wrapping() {
        assert!((wrap_angle(3.0 * PI) - PI).abs() < 1e-15);
        assert!((wrap_angle(-PI) - PI).abs() < 1e-15);
        assert!((wrap_angle(0.5) - 0.5).abs() < 1e-15);
        assert!((wrap_2pi(-0.5) - (TAU - 0.5)).abs() < 1e-15);
        let mut t = [3.0, -3.0, 3.1];
        unwrap_angles(&mut t);
        assert!((t[1] - (TAU - 3.0)).abs() < 1e-12);
        assert!((t[2] - 3.1).abs() < 1e-12);
    }
}
