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
    pub x: f64,
    pub y: f64,
    /// Tangent angle (rad), continuous along the path (not wrapped).
    pub theta: f64,
    /// Signed curvature κ = dθ/ds (1/m), positive turning left.
    pub kappa: f64,
    /// dκ/ds (1/m²).
    pub dkappa: f64,
}

impl PathPoint {
    pub fn pose(&self) -> Pose {
        Pose::new(self.x, self.y, self.theta)
    }
}

/// Samples of a path, one vector per quantity (structure of arrays, as the page wants them).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct PathSamples {
    pub s: Vec<f64>,
    pub x: Vec<f64>,
    pub y: Vec<f64>,
    pub theta: Vec<f64>,
    pub kappa: Vec<f64>,
    pub dkappa: Vec<f64>,
}

impl PathSamples {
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
    pub fn push(&mut self, p: PathPoint) {
        self.s.push(p.s);
        self.x.push(p.x);
        self.y.push(p.y);
        self.theta.push(p.theta);
        self.kappa.push(p.kappa);
        self.dkappa.push(p.dkappa);
    }
    pub fn len(&self) -> usize {
        self.s.len()
    }
    pub fn is_empty(&self) -> bool {
        self.s.is_empty()
    }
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
