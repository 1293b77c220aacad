//! The baseline: the Morin–Samson tracking law for a unicycle following a reference unicycle
//! (spec §4.1, Springer Handbook of Robotics ch. 34 §34.4.2, reconstructed), fed either by the
//! thesis's discontinuous open-loop observer (reset to the measurement at every kT and
//! integrated with the nominal model in between, §4.3) or by the true state at every instant.
//!
//! Errors in the reference frame: `(x̃1, x̃2) = R(−θ_r)(p − p_r)`, `θ̃ = wrap(θ − θ_r)`,
//! `z3 = tan θ̃`;
//! `w1 = −k1|u_r1|(x̃1 + x̃2 z3)`, `w2 = −k2 u_r1 x̃2 − k3|u_r1| z3`,
//! `v = (u_r1 + w1)/cos θ̃`, `ω = u_r2 + w2 cos²θ̃`.
//! With `V = x̃1² + x̃2² + z3²/k2`, `V̇ = −2k1|u_r1|(x̃1 + x̃2 z3)² − 2(k3/k2)|u_r1| z3² ≤ 0`.

use super::model::Input;
use super::reference::Jet;
use crate::geometry::{wrap_angle, DVec2};

/// The |θ̃| clamp of spec §4.1 (the law is undefined at π/2).
pub const HEADING_CLAMP: f64 = 1.4;

/// Which state the law sees.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Observer {
    /// The thesis's observer: measured at kT, open-loop nominal prediction in between.
    #[default]
    Sampled,
    /// The true state at every instant (an idealised reference, not in the thesis).
    Continuous,
}

/// The errors `(x̃1, x̃2, θ̃)` of a pose with respect to the reference (unclamped θ̃).
pub fn errors(pose: &[f64; 3], r: &Jet) -> (f64, f64, f64) {
    let theta_r = r[1].y.atan2(r[1].x);
    let d = DVec2::new(pose[0], pose[1]) - r[0];
    let (s, c) = theta_r.sin_cos();
    (c * d.x + s * d.y, -s * d.x + c * d.y, wrap_angle(pose[2] - theta_r))
}

/// The Lyapunov function `V = x̃1² + x̃2² + tan²θ̃ / k2` (invariant 22).
pub fn lyapunov(pose: &[f64; 3], r: &Jet, gains: [f64; 3]) -> f64 {
    let (x1, x2, th) = errors(pose, r);
    x1 * x1 + x2 * x2 + th.tan().powi(2) / gains[1]
}

/// The control law at the (observed) pose, for the reference jet `r`.
pub fn law(pose: &[f64; 3], r: &Jet, gains: [f64; 3], min_speed: f64) -> Input {
    let (x1, x2, raw) = errors(pose, r);
    let clamp = raw.abs() > HEADING_CLAMP;
    let th = raw.clamp(-HEADING_CLAMP, HEADING_CLAMP);
    let ur1 = r[1].length();
    let low = ur1 < min_speed;
    let ur2 = r[1].perp_dot(r[2]) / ur1.max(min_speed).powi(2);
    let z3 = th.tan();
    let [k1, k2, k3] = gains;
    let w1 = -k1 * ur1.abs() * (x1 + x2 * z3);
    let w2 = -k2 * ur1 * x2 - k3 * ur1.abs() * z3;
    let c = th.cos();
    Input { v: (ur1 + w1) / c, omega: ur2 + w2 * c * c, low_speed: low, heading_clamp: clamp }
}
