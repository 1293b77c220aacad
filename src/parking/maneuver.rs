//! Direction patterns, the z layout of Table 2.1 and the interpolation data of each path
//! (spec §4.2–§4.3).
//!
//! With h paths and σᵢ = ±1 the direction of path i (alternating), z ∈ R^{8h−4} is
//!
//! | block | entries | contents |
//! |---|---|---|
//! | κ̇ | 2h | (start, end) κ̇ of spline 1, of spline 2, … |
//! | η | 2h | (η_a, η_b) of spline 1, of spline 2, … |
//! | cusp positions | 2(h−1) | (X₁, Y₁), (X₂, Y₂), … |
//! | cusp tangents | h−1 | Θ₁, … (the tangent of spline i at its end, not the car heading) |
//! | cusp curvatures | h−1 | K₁, … (the curvature of spline i at its end) |
//!
//! Each spline is parameterised in its own direction of travel: its tangent is the car heading
//! on a forward path and the heading + π on a backward one, and κ = σ tan δ / l. At cusp i the
//! end of spline i is (Xᵢ, Yᵢ, Θᵢ, Kᵢ) and the start of spline i+1 is (Xᵢ, Yᵢ, Θᵢ + π, −Kᵢ):
//! the steering angle is held during the stop, so the curvature flips sign.

use super::car::Car;
use crate::eta::EndpointData;
use std::f64::consts::PI;

/// A car configuration q = (x, y, θ, δ): rear-axle midpoint, heading, steering angle.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Config {
    /// Rear-axle midpoint x (m), world frame.
    pub x: f64,
    /// Rear-axle midpoint y (m), world frame.
    pub y: f64,
    /// Heading θ (rad): direction of the car's nose, counter-clockwise from +x (spec (2.2)).
    pub theta: f64,
    /// Steering angle δ (rad), |δ| ≤ δM; > 0 steers left (κ = tan δ / l when driving forward).
    pub delta: f64,
}

impl Config {
    /// The configuration (x, y, θ, δ) (m, m, rad, rad).
    pub const fn new(x: f64, y: f64, theta: f64, delta: f64) -> Self {
        Self { x, y, theta, delta }
    }
}

/// Which direction the last path must have (the goal modality of §4.2).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum GoalMode {
    /// The last move is forward ("front parking").
    Forward,
    /// The last move is backward.
    Backward,
    /// Either.
    #[default]
    Any,
}

/// Which verified maneuver the cold search returns.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Prefer {
    /// The thesis' rule (§4.2): try h = 1, 2, … and stop at the first h with a maneuver; the
    /// lowest J among the patterns of that h.
    #[default]
    FewestPaths,
    /// The lowest J over every h up to `maxPaths`: a maneuver with one more cusp can cost much
    /// less (in garages wider than the car by about 1 m, "+ − +" often costs 0.5–0.65× the
    /// "− +"). The search then also refines the patterns of more paths (slower).
    LowestCost,
}

impl GoalMode {
    /// Whether a last path with direction `last` (+1 forward, −1 backward) satisfies the mode.
    pub fn allows(self, last: f64) -> bool {
        match self {
            GoalMode::Forward => last > 0.0,
            GoalMode::Backward => last < 0.0,
            GoalMode::Any => true,
        }
    }
}

/// h paths with alternating directions, the first one `first` (+1 forward, −1 backward).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Pattern {
    /// Number of paths h (1 … [`super::MAX_PATHS`]); h − 1 cusps.
    pub h: usize,
    /// Direction σ₁ of the first path: +1 forward, −1 backward.
    pub first: i8,
}

impl Pattern {
    /// h paths starting in direction `first` (any negative value means −1, else +1).
    pub fn new(h: usize, first: i8) -> Self {
        Self { h, first: if first < 0 { -1 } else { 1 } }
    }
    /// σᵢ for path i (0-based).
    pub fn direction(&self, i: usize) -> f64 {
        let s = if i % 2 == 0 { self.first } else { -self.first };
        s as f64
    }
    /// σᵢ for every path, in order.
    pub fn directions(&self) -> Vec<f64> {
        (0..self.h).map(|i| self.direction(i)).collect()
    }
    /// σ_h, the direction of the last path.
    pub fn last(&self) -> f64 {
        self.direction(self.h - 1)
    }
    /// dim Z = 8h − 4.
    pub fn dim(&self) -> usize {
        8 * self.h - 4
    }
    /// "+ − +" style label.
    pub fn label(&self) -> String {
        self.directions().iter().map(|d| if *d > 0.0 { "+" } else { "−" }).collect::<Vec<_>>().join(" ")
    }
    /// Index in z (Table 2.1) of κ̇ at the start (`end = false`) or end of path i.
    pub fn dk(&self, i: usize, end: bool) -> usize {
        2 * i + end as usize
    }
    /// Index in z of η_a (`end = false`) or η_b of path i.
    pub fn eta(&self, i: usize, end: bool) -> usize {
        2 * self.h + 2 * i + end as usize
    }
    /// Index in z of cusp c's X (Y follows).
    pub fn cusp_pos(&self, c: usize) -> usize {
        4 * self.h + 2 * c
    }
    /// Index in z of cusp c's tangent angle Θ.
    pub fn cusp_theta(&self, c: usize) -> usize {
        6 * self.h - 2 + c
    }
    /// Index in z of cusp c's curvature K.
    pub fn cusp_kappa(&self, c: usize) -> usize {
        7 * self.h - 3 + c
    }
}

/// The interpolation data of one path: start and end of its spline, and (η_a, η_b).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PathData {
    /// σᵢ: +1 forward, −1 backward.
    pub direction: f64,
    /// Spline start (x, y, tangent angle, κ, κ̇, κ̈ = 0), in the spline's direction of travel:
    /// tangent = car heading (+ π when backward), κ = σ tan δ / l.
    pub start: EndpointData,
    /// Spline end, same conventions as `start`.
    pub end: EndpointData,
    /// (η_a, η_b) = (η₁, η₂) of the simplified η³-spline (m), > 0 (η₃ … η₆ = 0).
    pub eta: [f64; 2],
}

/// The data of every path for the vector z (§4.3).
pub fn path_data(car: &Car, start: &Config, goal: &Config, pattern: &Pattern, z: &[f64]) -> Vec<PathData> {
    let h = pattern.h;
    let l = car.wheelbase;
    (0..h)
        .map(|i| {
            let sigma = pattern.direction(i);
            let back = if sigma < 0.0 { PI } else { 0.0 };
            let mut a = if i == 0 {
                EndpointData::new(start.x, start.y, start.theta + back, sigma * start.delta.tan() / l, 0.0, 0.0)
            } else {
                let p = pattern.cusp_pos(i - 1);
                EndpointData::new(z[p], z[p + 1], z[pattern.cusp_theta(i - 1)] + PI, -z[pattern.cusp_kappa(i - 1)], 0.0, 0.0)
            };
            let mut b = if i + 1 == h {
                EndpointData::new(goal.x, goal.y, goal.theta + back, sigma * goal.delta.tan() / l, 0.0, 0.0)
            } else {
                let p = pattern.cusp_pos(i);
                EndpointData::new(z[p], z[p + 1], z[pattern.cusp_theta(i)], z[pattern.cusp_kappa(i)], 0.0, 0.0)
            };
            a.dkappa = z[pattern.dk(i, false)];
            b.dkappa = z[pattern.dk(i, true)];
            PathData { direction: sigma, start: a, end: b, eta: [z[pattern.eta(i, false)], z[pattern.eta(i, true)]] }
        })
        .collect()
}
