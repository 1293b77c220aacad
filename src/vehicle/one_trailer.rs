//! A unicycle truck with one trailer hitched at the truck's axle midpoint (spec ch. 4 §1.2,
//! thesis §4.2.6). State `[x, z, θ0, θ1]`: (x, z) the trailer-axle midpoint, θ0 the truck
//! heading, θ1 the trailer heading; inputs (v, ω) of the truck; `d` the hitch length.
//!
//! ```text
//! ẋ = v cos θ1 cos(θ0 − θ1)   ż = v sin θ1 cos(θ0 − θ1)   θ̇0 = ω   θ̇1 = (v/d) sin(θ0 − θ1)
//! ```
//! The trailer axle midpoint is a flat output with r = 2; σ = sign(v cos Δ) is +1 pulling and
//! −1 pushing (reverse). The maps below are the [D] derivation of spec §1.3.

use crate::geometry::{unit, DVec2};

/// The right-hand side of the nominal truck–trailer at `state` with inputs `(v, ω)`.
pub fn derivative(state: &[f64; 4], v: f64, omega: f64, d: f64) -> [f64; 4] {
    let delta = state[2] - state[3];
    let (s1, c1) = state[3].sin_cos();
    let (sd, cd) = delta.sin_cos();
    [v * c1 * cd, v * s1 * cd, omega, v / d * sd]
}

/// The inputs of the truck (v, ω, v̇) that make the trailer follow a flat output.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct InputJet {
    /// Truck speed `v = σ ‖ẏ‖ √(1 + d²κ²)`.
    pub v: f64,
    /// Truck angular speed `ω = θ̇1 + σ d κ̇/(1 + d²κ²)`.
    pub omega: f64,
    /// `v̇`.
    pub dv: f64,
}

/// φ0 and φ1 of spec §1.3 from the output jet `[y, ẏ, ÿ, y⃛]` and the direction σ = ±1:
/// the state `[x, z, θ0, θ1]` and the inputs. `min_speed` guards ‖ẏ‖ as in
/// [`super::unicycle::inputs_from_output`]; the flag is `true` when it was used.
pub fn flat_inverse(jet: &[DVec2; 4], sigma: f64, d: f64, min_speed: f64) -> ([f64; 4], InputJet, bool) {
    let (y1, y2, y3) = (jet[1], jet[2], jet[3]);
    let raw = y1.length();
    let clamped = raw < min_speed;
    let sp = if clamped { min_speed } else { raw };
    let cr = y1.perp_dot(y2);
    let dp = y1.dot(y2);
    let kappa = cr / (sp * sp * sp);
    let theta1 = (sigma * y1.y).atan2(sigma * y1.x);
    let dtheta1 = cr / (sp * sp);
    let delta = (sigma * d * kappa).atan();
    let root = (1.0 + d * d * kappa * kappa).sqrt();
    let v = sigma * raw * root;
    let dkappa = (y1.perp_dot(y3) * sp * sp - 3.0 * cr * dp) / sp.powi(5);
    let omega = dtheta1 + sigma * d * dkappa / (root * root);
    let dv = sigma * ((dp / sp) * root + raw * d * d * kappa * dkappa / root);
    ([jet[0].x, jet[0].y, theta1 + delta, theta1], InputJet { v, omega, dv }, clamped)
}

/// The output derivatives Φ0, Φ1, Φ2 of spec §1.3 from the state and the inputs (v, v̇, ω):
/// `Φ1 = v1 (cos θ1, sin θ1)` with `v1 = v cos Δ`, and
/// `Φ2 = v̇1 (cos θ1, sin θ1) + v1 θ̇1 (−sin θ1, cos θ1)` with `θ̇1 = (v/d) sin Δ`,
/// `v̇1 = v̇ cos Δ − v sin Δ (ω − θ̇1)`.
pub fn output_from_state(state: &[f64; 4], u: &InputJet, d: f64) -> [DVec2; 3] {
    let delta = state[2] - state[3];
    let (sd, cd) = delta.sin_cos();
    let t = unit(state[3]);
    let v1 = u.v * cd;
    let dtheta1 = u.v / d * sd;
    let dv1 = u.dv * cd - u.v * sd * (u.omega - dtheta1);
    [DVec2::new(state[0], state[1]), v1 * t, dv1 * t + v1 * dtheta1 * t.perp()]
}

/// The position of the hitch (the truck's axle midpoint): the trailer axle plus `d` along θ1.
pub fn hitch(state: &[f64; 4], d: f64) -> DVec2 {
    DVec2::new(state[0], state[1]) + d * unit(state[3])
}
