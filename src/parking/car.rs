//! The car-like vehicle (spec §1.1, §5.0): rear-axle reference point, wheelbase, steering
//! limit, curvature-rate bound and the body rectangle.

use crate::collision::Body;
use crate::error::{check, Error, Result};
use crate::geometry::DVec2;

/// A car-like vehicle. The reference point is the midpoint of the rear axle.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Car {
    /// Wheelbase l (m): rear axle to front axle.
    pub wheelbase: f64,
    /// Maximum steering angle δM (rad), 0 < δM < π/2.
    pub max_steer: f64,
    /// Bound κ̇M on |dκ/ds| (1/m²), the steering-rate smoothness bound.
    pub max_curvature_rate: f64,
    /// Body behind the rear axle (m).
    pub rear_overhang: f64,
    /// Body ahead of the front axle (m).
    pub front_overhang: f64,
    /// Body width (m).
    pub width: f64,
}

impl Default for Car {
    /// The spec's compact car (§5.0): l = 2.3 m, δM = 0.464 rad, κ̇M = 2.5 m⁻², body from
    /// 0.60 m behind the rear axle to 0.75 m ahead of the front axle, 1.60 m wide. The body is a
    /// placeholder: the thesis gives none.
    fn default() -> Self {
        Self { wheelbase: 2.3, max_steer: 0.464, max_curvature_rate: 2.5, rear_overhang: 0.6, front_overhang: 0.75, width: 1.6 }
    }
}

/// Largest accepted size of a car dimension (m).
const MAX_SIZE: f64 = 100.0;
/// Smallest accepted wheelbase and width (m): below that the sampling rules of the search
/// (body-point steps ∝ 1 + κM·reach) would explode.
const MIN_SIZE: f64 = 0.1;

impl Car {
    /// The mid-size car of the scene families (issue #14): 4.4 m × 1.8 m, wheelbase 2.6 m,
    /// overhangs 0.9 m, δM = 0.55 rad (κM = 0.236 1/m, turning radius 4.24 m), κ̇M = 2.5 1/m².
    pub fn midsize() -> Self {
        Self { wheelbase: 2.6, max_steer: 0.55, max_curvature_rate: 2.5, rear_overhang: 0.9, front_overhang: 0.9, width: 1.8 }
    }

    /// Checks every field ("car.width must be > 0 (got -1)"); degenerate cars (a wheelbase or
    /// width under 0.1 m, a steering limit under 0.05 rad, κ̇M under 0.001) are rejected up front.
    pub fn validate(&self) -> Result<()> {
        let range = |name: &str, v: f64, lo: f64, hi: f64, unit: &str| -> Result<f64> {
            if !(lo..=hi).contains(&v) {
                return Err(Error::invalid(format!("{name} must be between {lo} and {hi}{unit} (got {v})")));
            }
            Ok(v)
        };
        let l = check::positive("car.wheelbase", self.wheelbase)?;
        range("car.wheelbase", l, MIN_SIZE, MAX_SIZE, " m")?;
        let d = check::positive("car.maxSteer", self.max_steer)?;
        if d >= 1.5 {
            return Err(Error::invalid(format!("car.maxSteer must be < 1.5 rad (got {d})")));
        }
        range("car.maxSteer", d, 0.05, 1.5, " rad")?;
        let r = check::positive("car.maxCurvatureRate", self.max_curvature_rate)?;
        range("car.maxCurvatureRate", r, 1e-3, 1e3, " 1/m²")?;
        check::bounded("car.rearOverhang", check::non_negative("car.rearOverhang", self.rear_overhang)?, MAX_SIZE)?;
        check::bounded("car.frontOverhang", check::non_negative("car.frontOverhang", self.front_overhang)?, MAX_SIZE)?;
        let w = check::positive("car.width", self.width)?;
        range("car.width", w, MIN_SIZE, MAX_SIZE, " m")?;
        Ok(())
    }

    /// κM = tan(δM) / l.
    pub fn max_curvature(&self) -> f64 {
        self.max_steer.tan() / self.wheelbase
    }

    /// Body length (m).
    pub fn length(&self) -> f64 {
        self.rear_overhang + self.wheelbase + self.front_overhang
    }

    /// The body corners in the car frame (x forward, y left), counter-clockwise from rear right.
    pub fn local_corners(&self) -> [DVec2; 4] {
        let (xr, xf, w) = (-self.rear_overhang, self.wheelbase + self.front_overhang, 0.5 * self.width);
        [DVec2::new(xr, -w), DVec2::new(xf, -w), DVec2::new(xf, w), DVec2::new(xr, w)]
    }

    /// Distance from the rear axle to the farthest body point (a corner): a point of the body
    /// at offset b moves |dc/ds| = |τ + κ b⊥| ≤ 1 + |κ|·|b| per metre of rear-axle travel.
    pub fn reach(&self) -> f64 {
        self.local_corners().iter().map(|c| c.length()).fold(0.0, f64::max)
    }

    /// Steering angle that produces curvature `kappa` when driving in `direction` (+1/−1):
    /// δ = σ·atan(l κ) (spec §1.1).
    pub fn steer_of(&self, kappa: f64, direction: f64) -> f64 {
        direction * (self.wheelbase * kappa).atan()
    }

    /// Curvature of the path travelled in `direction` with steering `delta`: κ = σ·tan δ / l.
    pub fn curvature_of(&self, delta: f64, direction: f64) -> f64 {
        direction * delta.tan() / self.wheelbase
    }

    /// Body rectangle at a rear-axle position `p` with unit forward axis `f`.
    pub fn body(&self, p: DVec2, f: DVec2) -> Body {
        Body::rect(p, f, -self.rear_overhang, self.wheelbase + self.front_overhang, 0.5 * self.width)
    }
}
