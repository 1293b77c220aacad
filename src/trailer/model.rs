//! The truck-and-trailer model with on-axle hitching (spec ch2 §1.2, thesis (2.15)–(2.20)).

use crate::error::{check, Error, Result};
use crate::eta::EndpointData;
use crate::geometry::{wrap_angle, DVec2};
use serde::{Deserialize, Serialize};
use std::f64::consts::FRAC_PI_2;

/// Largest accepted magnitude of a coordinate or a length (m).
pub const MAX_MAGNITUDE: f64 = 1e6;

/// The vehicle: truck wheelbase `d0` (rear to front axle) and `d1`, the distance from the
/// trailer axle to the hitch, which sits at the midpoint of the truck's rear axle.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Truck {
    /// Truck wheelbase d0 (m), rear to front axle, > 0.
    pub d0: f64,
    /// Distance d1 (m) from the trailer axle to the hitch (the truck's rear-axle midpoint), > 0.
    pub d1: f64,
}

impl Truck {
    /// The thesis vehicle of §2.2.3: d0 = 3 m, d1 = 4 m.
    pub const THESIS: Truck = Truck { d0: 3.0, d1: 4.0 };

    /// Both lengths finite, > 0 and at most [`MAX_MAGNITUDE`].
    pub fn validate(&self) -> Result<()> {
        check::positive("truck.d0 (the truck wheelbase)", self.d0)?;
        check::positive("truck.d1 (the hitch-to-trailer-axle distance)", self.d1)?;
        check::bounded("truck.d0", self.d0, MAX_MAGNITUDE)?;
        check::bounded("truck.d1", self.d1, MAX_MAGNITUDE)?;
        Ok(())
    }
}

/// The direction of travel along the trailer path: the truck pulls the trailer (`Forward`,
/// v > 0) or pushes it (`Backward`, v < 0).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Direction {
    #[default]
    /// The truck pulls the trailer (v > 0).
    Forward,
    /// The truck pushes the trailer (v < 0).
    Backward,
}

impl Direction {
    /// sgn(v): +1 forward, −1 backward.
    pub fn sign(self) -> f64 {
        match self {
            Direction::Forward => 1.0,
            Direction::Backward => -1.0,
        }
    }
}

/// A configuration of the vehicle at rest: the trailer-axle midpoint (x, y), the truck and
/// trailer headings θ0, θ1 and the steering angle δ (all radians).
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Configuration {
    /// Trailer-axle midpoint x1 (m).
    pub x: f64,
    /// Trailer-axle midpoint y1 (m).
    pub y: f64,
    /// Truck heading θ0 (rad), counter-clockwise from +x.
    pub theta0: f64,
    /// Trailer heading θ1 (rad), counter-clockwise from +x.
    pub theta1: f64,
    /// Steering angle δ (rad), positive to the left; |δ| < π/2.
    pub delta: f64,
}

impl Configuration {
    /// The start of the thesis example (§2.2.3) **with the corrected headings** (spec §0 item 1,
    /// §9 item 1): the thesis prints (θ0, θ1) = (3π/4, π/2), which contradicts its own κ_A =
    /// −0.25 and κ̇_A = 0.1882; trailer θ1 = 3π/4, truck θ0 = π/2 reproduces all its results.
    pub const THESIS_START: Configuration =
        Configuration { x: 18.0, y: 3.0, theta0: FRAC_PI_2, theta1: 3.0 * std::f64::consts::FRAC_PI_4, delta: std::f64::consts::PI / 12.0 };
    /// The goal of the thesis example: (0, 0), both headings π, straight wheels.
    pub const THESIS_GOAL: Configuration =
        Configuration { x: 0.0, y: 0.0, theta0: std::f64::consts::PI, theta1: std::f64::consts::PI, delta: 0.0 };

    /// The hitch angle φ = θ0 − θ1, wrapped to (−π, π].
    pub fn hitch_angle(&self) -> f64 {
        wrap_angle(self.theta0 - self.theta1)
    }

    /// Check the numbers and reachability: |φ| < π/2 (no jack-knife) and |δ| < π/2.
    /// `which` names the configuration in messages ("start", "goal").
    pub fn validate(&self, which: &str) -> Result<()> {
        for (name, v) in [("x", self.x), ("y", self.y), ("theta0", self.theta0), ("theta1", self.theta1), ("delta", self.delta)] {
            check::named(|| format!("{which}.{name}"), |n| check::bounded(n, v, MAX_MAGNITUDE))?;
        }
        let phi = self.hitch_angle();
        if phi.abs() >= FRAC_PI_2 {
            return Err(Error::invalid(format!(
                "the {which} hitch angle θ0 − θ1 must lie strictly between −90° and 90° (got {:.1}°): the trailer is jack-knifed",
                phi.to_degrees()
            )));
        }
        if self.delta.abs() >= FRAC_PI_2 {
            return Err(Error::invalid(format!(
                "the {which} steering angle must lie strictly between −90° and 90° (got {:.1}°)",
                self.delta.to_degrees()
            )));
        }
        Ok(())
    }

    /// The truck's rear-axle midpoint (x0, y0) = (x1, y1) + d1 (cos θ1, sin θ1).
    pub fn truck_axle(&self, truck: &Truck) -> DVec2 {
        DVec2::new(self.x + truck.d1 * self.theta1.cos(), self.y + truck.d1 * self.theta1.sin())
    }

    /// The trailer-path data at this configuration at rest, for travel in `dir`:
    /// tangent = θ1 (forward) or θ1 + π (backward), κ = sgn(v) tan φ / d1 (2.18),
    /// κ̇ = (tan δ / d0 − sin φ / d1) / (d1 cos³ φ) (2.19, sign-free), and κ̈ = `ddkappa`, which
    /// is free because the vehicle is at rest (the δ̇/|v| term of (2.20) is undetermined).
    pub fn endpoint(&self, truck: &Truck, dir: Direction, ddkappa: f64) -> EndpointData {
        let (kappa, dkappa) = path_curvature(truck, dir, self.hitch_angle(), self.delta);
        let theta = match dir {
            Direction::Forward => self.theta1,
            Direction::Backward => self.theta1 + std::f64::consts::PI,
        };
        EndpointData::new(self.x, self.y, theta, kappa, dkappa, ddkappa)
    }
}

/// (κ, κ̇) of the trailer path from the hitch angle φ and the steering angle δ, (2.18)–(2.19).
pub fn path_curvature(truck: &Truck, dir: Direction, phi: f64, delta: f64) -> (f64, f64) {
    let c = phi.cos();
    let kappa = dir.sign() * phi.tan() / truck.d1;
    let dkappa = (delta.tan() / truck.d0 - phi.sin() / truck.d1) / (truck.d1 * c * c * c);
    (kappa, dkappa)
}

/// The state integrated by the simulator: trailer-axle midpoint and the two headings.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct TrailerState {
    /// Trailer-axle midpoint x1 (m).
    pub x1: f64,
    /// Trailer-axle midpoint y1 (m).
    pub y1: f64,
    /// Truck heading θ0 (rad).
    pub theta0: f64,
    /// Trailer heading θ1 (rad).
    pub theta1: f64,
}

impl TrailerState {
    /// The right-hand side of (2.15) for truck speed `v` and steering `delta`.
    pub fn rate(&self, truck: &Truck, v: f64, delta: f64) -> TrailerState {
        let phi = self.theta0 - self.theta1;
        let along = v * phi.cos();
        TrailerState {
            x1: along * self.theta1.cos(),
            y1: along * self.theta1.sin(),
            theta0: v / truck.d0 * delta.tan(),
            theta1: v / truck.d1 * phi.sin(),
        }
    }

    pub(crate) fn axpy(&self, h: f64, k: &TrailerState) -> TrailerState {
        TrailerState {
            x1: self.x1 + h * k.x1,
            y1: self.y1 + h * k.y1,
            theta0: self.theta0 + h * k.theta0,
            theta1: self.theta1 + h * k.theta1,
        }
    }
}
