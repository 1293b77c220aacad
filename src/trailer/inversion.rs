//! Flat-output inversion (spec ch2 §1.2, thesis (2.21)–(2.26) and (2.85)): from the trailer
//! path to the trailer and truck headings, the hitch angle, the truck speed and the steering.
//!
//! With W := 1 + d1²κ² and σ = sgn(v) (+1 pulling, −1 pushing), κ, κ̇, κ̈ the trailer path's
//! curvature and its arc-length derivatives *in the direction of travel*:
//!
//! ```text
//! θ1 = arg(dp/ds) − (0 | π),    φ = θ0 − θ1 = σ arctan(d1 κ)
//! v  = σ |v1| √W                (v1 the trailer speed)
//! tan δ = d0 ( σ κ / √W + d1 κ̇ / W^{3/2} )                                  (2.85, σ = +1)
//! dδ/ds = d0 [ σ κ̇ W + d1 κ̈ W − 3 d1³ κ κ̇² ] / ( W^{5/2} (1 + tan²δ) )
//! ```
//!
//! The backward (σ = −1) rows are derived, not in the thesis (spec §1.2); dδ/ds is the
//! derivative of the tan δ line (it equals the spec's sympy form for σ = +1, see the tests).

use super::model::{Direction, Truck};
use crate::error::Result;
use crate::eta::EtaSpline;

/// The inputs and headings at one point of the trailer path.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Inverse {
    /// Hitch angle φ = θ0 − θ1.
    pub phi: f64,
    /// Steering angle δ.
    pub delta: f64,
    /// dδ/ds along the trailer path (rad/m); the time rate is this times the trailer speed.
    pub ddelta_ds: f64,
    /// v / |v1|: the truck speed per unit trailer speed, signed (negative pushing).
    pub speed_ratio: f64,
}

/// tan δ from (κ, κ̇): (2.85) and its backward counterpart.
#[inline]
pub fn steering_tan(truck: &Truck, dir: Direction, kappa: f64, dkappa: f64) -> f64 {
    let w = 1.0 + truck.d1 * truck.d1 * kappa * kappa;
    let sw = w.sqrt();
    truck.d0 * (dir.sign() * kappa / sw + truck.d1 * dkappa / (w * sw))
}

/// Everything the inversion gives at a point with trailer-path curvature data (κ, κ̇, κ̈).
pub fn invert_point(truck: &Truck, dir: Direction, kappa: f64, dkappa: f64, ddkappa: f64) -> Inverse {
    let (d0, d1) = (truck.d0, truck.d1);
    let sigma = dir.sign();
    let w = 1.0 + d1 * d1 * kappa * kappa;
    let sw = w.sqrt();
    let g = steering_tan(truck, dir, kappa, dkappa);
    let dg = d0 * (sigma * dkappa * w + d1 * ddkappa * w - 3.0 * d1 * d1 * d1 * kappa * dkappa * dkappa) / (w * w * sw);
    Inverse { phi: sigma * (d1 * kappa).atan(), delta: g.atan(), ddelta_ds: dg / (1.0 + g * g), speed_ratio: sigma * sw }
}

/// Samples of the inverted motion, uniform in the trailer path's arc length.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct TrailerSamples {
    /// Arc length along the trailer path (m).
    pub s: Vec<f64>,
    /// The spline parameter u at each sample.
    pub u: Vec<f64>,
    /// Trailer-axle midpoint.
    pub x: Vec<f64>,
    /// Trailer-axle midpoint y1 (m).
    pub y: Vec<f64>,
    /// Trailer heading θ1 (continuous).
    pub theta1: Vec<f64>,
    /// Truck rear-axle midpoint (the hitch).
    pub x0: Vec<f64>,
    /// Truck rear-axle midpoint y0 (m).
    pub y0: Vec<f64>,
    /// Truck heading θ0 (continuous).
    pub theta0: Vec<f64>,
    /// Hitch angle φ = θ0 − θ1.
    pub phi: Vec<f64>,
    /// Steering angle δ.
    pub delta: Vec<f64>,
    /// dδ/ds (rad/m).
    pub ddelta_ds: Vec<f64>,
    /// v / |v1|.
    pub speed_ratio: Vec<f64>,
    /// Trailer-path curvature data in the direction of travel.
    pub kappa: Vec<f64>,
    /// dκ/ds in the direction of travel (1/m²).
    pub dkappa: Vec<f64>,
    /// d²κ/ds² in the direction of travel (1/m³).
    pub ddkappa: Vec<f64>,
}

/// Invert the trailer path `spline` (an η⁴-spline followed from start to end in direction
/// `dir`) at `n` points uniform in arc length.
pub fn invert(spline: &EtaSpline, truck: &Truck, dir: Direction, n: usize) -> Result<TrailerSamples> {
    let smp = spline.sample(n)?;
    let p = &smp.path;
    let offset = match dir {
        Direction::Forward => 0.0,
        Direction::Backward => std::f64::consts::PI,
    };
    let mut out = TrailerSamples::default();
    for i in 0..p.len() {
        let inv = invert_point(truck, dir, p.kappa[i], p.dkappa[i], smp.ddkappa[i]);
        let theta1 = p.theta[i] - offset;
        let theta0 = theta1 + inv.phi;
        out.s.push(p.s[i]);
        out.u.push(smp.u[i]);
        out.x.push(p.x[i]);
        out.y.push(p.y[i]);
        out.theta1.push(theta1);
        out.x0.push(p.x[i] + truck.d1 * theta1.cos());
        out.y0.push(p.y[i] + truck.d1 * theta1.sin());
        out.theta0.push(theta0);
        out.phi.push(inv.phi);
        out.delta.push(inv.delta);
        out.ddelta_ds.push(inv.ddelta_ds);
        out.speed_ratio.push(inv.speed_ratio);
        out.kappa.push(p.kappa[i]);
        out.dkappa.push(p.dkappa[i]);
        out.ddkappa.push(smp.ddkappa[i]);
    }
    Ok(out)
}
