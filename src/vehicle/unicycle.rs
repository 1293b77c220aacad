//! The unicycle (spec ch. 4 §1.1, §1.3): state (x, y, θ), inputs (v, ω),
//! `ẋ = v cos θ, ẏ = v sin θ, θ̇ = ω`. The position (x, y) is a flat output with r = 1.

use crate::geometry::{unit, DVec2};

/// The right-hand side of the nominal unicycle at `state = [x, y, θ]` with inputs `(v, ω)`.
pub fn derivative(state: &[f64; 3], v: f64, omega: f64) -> [f64; 3] {
    let (s, c) = state[2].sin_cos();
    [v * c, v * s, omega]
}

/// The inputs of a unicycle that follows a flat output, and their first two derivatives
/// (spec §1.3, φ1 and its derivatives). All zero when `‖ẏ‖` is zero; see [`inputs_from_output`].
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct InputJet {
    /// Linear speed v = ‖ẏ‖.
    pub v: f64,
    /// Angular speed ω = (ẏ × ÿ)/‖ẏ‖².
    pub omega: f64,
    /// v̇ = (ẏ·ÿ)/‖ẏ‖.
    pub dv: f64,
    /// ω̇ = [(ẏ × y⃛)‖ẏ‖² − 2(ẏ × ÿ)(ẏ·ÿ)]/‖ẏ‖⁴.
    pub domega: f64,
    /// v̈ = (ÿ·ÿ + ẏ·y⃛)/‖ẏ‖ − (ẏ·ÿ)²/‖ẏ‖³.
    pub ddv: f64,
}

/// φ1 of the unicycle and its derivatives from the output jet `[y, ẏ, ÿ, y⃛]`.
///
/// `min_speed` is the guard of spec §9: where `‖ẏ‖ < min_speed` the speed is replaced by
/// `min_speed` in every denominator (so ω stays finite), and the second value returned is
/// `true` so the caller can count the event.
pub fn inputs_from_output(jet: &[DVec2; 4], min_speed: f64) -> (InputJet, bool) {
    let (y1, y2, y3) = (jet[1], jet[2], jet[3]);
    let sp = y1.length();
    let clamped = sp < min_speed;
    let s = if clamped { min_speed } else { sp };
    let s2 = s * s;
    let cr = y1.perp_dot(y2);
    let dp = y1.dot(y2);
    let omega = cr / s2;
    let dv = dp / s;
    let domega = (y1.perp_dot(y3) * s2 - 2.0 * cr * dp) / (s2 * s2);
    let ddv = (y2.dot(y2) + y1.dot(y3)) / s - dp * dp / (s2 * s);
    (InputJet { v: sp, omega, dv, domega, ddv }, clamped)
}

/// The output derivatives ψ0..ψ3 of spec §1.3 from the state and the input jet:
/// `Φ0 = (x, y)`, `Φ1 = v u`, `Φ2 = v̇ u + v ω u⊥`, `Φ3 = v̈ u + (2 v̇ ω + v ω̇) u⊥ − v ω² u`
/// with `u = (cos θ, sin θ)`.
pub fn output_from_state(state: &[f64; 3], u: &InputJet) -> [DVec2; 4] {
    let t = unit(state[2]);
    let n = t.perp();
    [
        DVec2::new(state[0], state[1]),
        u.v * t,
        u.dv * t + u.v * u.omega * n,
        (u.ddv - u.v * u.omega * u.omega) * t + (2.0 * u.dv * u.omega + u.v * u.domega) * n,
    ]
}

/// φ0 of the unicycle (forward motion): the pose `(x, y, atan2(ẏ))` on a flat output.
pub fn state_from_output(jet: &[DVec2; 4]) -> [f64; 3] {
    [jet[0].x, jet[0].y, jet[1].y.atan2(jet[1].x)]
}
