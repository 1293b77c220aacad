//! A path: a planar curve parametrised by arc length.
//!
//! Splines, Dubins paths and race lines are all paths. The page draws any of them and plots
//! κ(s) and κ̇(s) from one [`PathSamples`] record.

use crate::geometry::Pose;

/// One point of a path, at arc length `s`.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct PathPoint {
    /// Arc length from the start (m).
    pub s: f64,
    /// x coordinate (m), world frame.
    pub x: f64,
    /// y coordinate (m), world frame.
    pub y: f64,
    /// Tangent angle (rad), continuous along the path (not wrapped).
    pub theta: f64,
    /// Signed curvature κ = dθ/ds (1/m), positive turning left.
    pub kappa: f64,
    /// dκ/ds (1/m²).
    pub dkappa: f64,
}

impl PathPoint {
    /// The pose `(x, y, θ)` of this point.
    pub fn pose(&self) -> Pose {
        Pose::new(self.x, self.y, self.theta)
    }
}

/// Samples of a path, one vector per quantity (structure of arrays, as the page wants them).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct PathSamples {
    /// Arc lengths from the start (m), increasing.
    pub s: Vec<f64>,
    /// x coordinates (m).
    pub x: Vec<f64>,
    /// y coordinates (m).
    pub y: Vec<f64>,
    /// Tangent angles (rad), unwrapped (continuous) by [`Path::sample_uniform`].
    pub theta: Vec<f64>,
    /// Signed curvatures κ (1/m), positive turning left.
    pub kappa: Vec<f64>,
    /// Curvature derivatives dκ/ds (1/m²).
    pub dkappa: Vec<f64>,
}

impl PathSamples {
    /// Empty samples with room for `n` points in every vector.
    pub fn with_capacity(n: usize) -> Self {
        Self {
            s: Vec::with_capacity(n),
            x: Vec::with_capacity(n),
            y: Vec::with_capacity(n),
            theta: Vec::with_capacity(n),
            kappa: Vec::with_capacity(n),
            dkappa: Vec::with_capacity(n),
        }
    }
    /// Append one point (to every vector).
    pub fn push(&mut self, p: PathPoint) {
        self.s.push(p.s);
        self.x.push(p.x);
        self.y.push(p.y);
        self.theta.push(p.theta);
        self.kappa.push(p.kappa);
        self.dkappa.push(p.dkappa);
    }
    /// Number of points.
    pub fn len(&self) -> usize {
        self.s.len()
    }
    /// Whether there are no points.
    pub fn is_empty(&self) -> bool {
        self.s.is_empty()
    }
    /// Point `i` reassembled from the vectors.
    ///
    /// Panics if `i >= self.len()` (an internal index, never user input).
    pub fn point(&self, i: usize) -> PathPoint {
        PathPoint {
            s: self.s[i],
            x: self.x[i],
            y: self.y[i],
            theta: self.theta[i],
            kappa: self.kappa[i],
            dkappa: self.dkappa[i],
        }
    }
}

/// Anything with a length and a pose and curvature at every arc length.
pub trait Path {
    /// Total arc length (m).
    fn length(&self) -> f64;

    /// The point at arc length `s`, clamped to `[0, length]`.
    fn point_at(&self, s: f64) -> PathPoint;

    /// `n >= 2` points uniformly spaced in arc length, from the start to the end.
    /// Implementations may override this with a faster marching scheme.
    fn sample_uniform(&self, n: usize) -> PathSamples {
        let n = n.max(2);
        let len = self.length();
        let mut out = PathSamples::with_capacity(n);
        for i in 0..n {
            let s = if i + 1 == n { len } else { len * i as f64 / (n - 1) as f64 };
            out.push(self.point_at(s));
        }
        crate::geometry::unwrap_angles(&mut out.theta);
        out
    }
}
