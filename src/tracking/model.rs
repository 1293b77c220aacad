//! The plant of a tracking run (spec §1): the unicycle or the truck–trailer, wrapped so the
//! simulation and the controllers see one state type `[f64; 4]` (the unicycle uses three).

use super::reference::Jet;
use crate::geometry::{wrap_angle, DVec2};
use crate::vehicle::{one_trailer, unicycle};

/// The vehicle being controlled.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Model {
    /// The unicycle (4.1); state (x, y, θ).
    Unicycle,
    /// A unicycle truck with one trailer (§4.2.6); state (x, z, θ0, θ1) with (x, z) the
    /// trailer-axle midpoint.
    Trailer {
        /// Hitch length d > 0 (trailer axle to hitch), 1 m in the thesis.
        hitch: f64,
        /// σ = +1 pulling (forward), −1 pushing (reverse).
        direction: f64,
    },
}

/// The inputs applied at one instant, with the guards that fired while computing them.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Input {
    /// Linear speed v.
    pub v: f64,
    /// Angular speed ω.
    pub omega: f64,
    /// The planned speed was below the guard ε and was clamped in the denominators (§9).
    pub low_speed: bool,
    /// Samson's |θ̃| exceeded the clamp (§9).
    pub heading_clamp: bool,
}

impl Model {
    /// State dimension: 3 or 4.
    pub fn dim(&self) -> usize {
        match self {
            Model::Unicycle => 3,
            Model::Trailer { .. } => 4,
        }
    }

    /// Nominal state derivative plus the noise η.
    pub fn derivative(&self, x: &[f64; 4], u: &Input, eta: &[f64; 4]) -> [f64; 4] {
        match *self {
            Model::Unicycle => {
                let d = unicycle::derivative(&[x[0], x[1], x[2]], u.v, u.omega);
                [d[0] + eta[0], d[1] + eta[1], d[2] + eta[2], 0.0]
            }
            Model::Trailer { hitch, .. } => {
                let d = one_trailer::derivative(x, u.v, u.omega, hitch);
                [d[0] + eta[0], d[1] + eta[1], d[2] + eta[2], d[3] + eta[3]]
            }
        }
    }

    /// The inputs that make the flat output follow `jet` (φ1), guarded by `min_speed`.
    pub fn flat_input(&self, jet: &Jet, min_speed: f64) -> Input {
        match *self {
            Model::Unicycle => {
                let (u, low) = unicycle::inputs_from_output(jet, min_speed);
                Input { v: u.v, omega: u.omega, low_speed: low, heading_clamp: false }
            }
            Model::Trailer { hitch, direction } => {
                let (_, u, low) = one_trailer::flat_inverse(jet, direction, hitch, min_speed);
                Input { v: u.v, omega: u.omega, low_speed: low, heading_clamp: false }
            }
        }
    }

    /// φ0: the state on the flat output `jet`.
    pub fn flat_state(&self, jet: &Jet) -> [f64; 4] {
        match *self {
            Model::Unicycle => {
                let s = unicycle::state_from_output(jet);
                [s[0], s[1], s[2], 0.0]
            }
            Model::Trailer { hitch, direction } => one_trailer::flat_inverse(jet, direction, hitch, 0.0).0,
        }
    }

    /// The output position (robot position, or trailer-axle midpoint).
    pub fn position(&self, x: &[f64; 4]) -> DVec2 {
        DVec2::new(x[0], x[1])
    }

    /// The heading compared with arg(σ ẏ_d): θ (unicycle) or θ1 (trailer).
    pub fn heading(&self, x: &[f64; 4]) -> f64 {
        match self {
            Model::Unicycle => x[2],
            Model::Trailer { .. } => x[3],
        }
    }

    /// σ: +1 except for the pushing trailer.
    pub fn direction(&self) -> f64 {
        match self {
            Model::Unicycle => 1.0,
            Model::Trailer { direction, .. } => *direction,
        }
    }

    /// The reference heading arg(σ ẏ_d).
    pub fn reference_heading(&self, jet: &Jet) -> f64 {
        let s = self.direction();
        (s * jet[1].y).atan2(s * jet[1].x)
    }

    /// The largest difference between two states: position distance and wrapped angle
    /// differences.
    pub fn state_distance(&self, a: &[f64; 4], b: &[f64; 4]) -> f64 {
        let p = (a[0] - b[0]).hypot(a[1] - b[1]);
        let mut d = p.max(wrap_angle(a[2] - b[2]).abs());
        if self.dim() == 4 {
            d = d.max(wrap_angle(a[3] - b[3]).abs());
        }
        d
    }

    /// |θ0 − θ1| wrapped (0 for the unicycle).
    pub fn hitch_angle(&self, x: &[f64; 4]) -> f64 {
        match self {
            Model::Unicycle => 0.0,
            Model::Trailer { .. } => wrap_angle(x[2] - x[3]).abs(),
        }
    }
}
