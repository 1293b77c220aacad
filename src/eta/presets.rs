//! Recommended η choices (spec §3.4–§3.5).

use super::endpoint::EndpointData;
use super::spline::EtaOrder;

/// η = (d, d, 0, …), d the chord length: the thesis' default (Ch. 3, citing its refs.).
pub fn chord(order: EtaOrder, start: &EndpointData, end: &EndpointData) -> Vec<f64> {
    let d = start.position().distance(end.position());
    let mut eta = vec![0.0; order.eta_len()];
    eta[0] = d;
    eta[1] = d;
    eta
}

/// The arc-length-consistent η for a target curve of length `s_len` (spec §3.5):
/// η₁ = η₂ = S, η₃ = η₄ = 0, η₅ = −S³κ_A², η₆ = −S³κ_B², η₇ = −3S⁴κ_Aκ̇_A, η₈ = −3S⁴κ_Bκ̇_B.
/// It makes the spline's first derivatives those of a unit-speed curve scaled by S, and
/// approximates circular arcs to 1e-7 of the radius over a quarter turn.
pub fn arc_length_consistent(order: EtaOrder, s_len: f64, start: &EndpointData, end: &EndpointData) -> Vec<f64> {
    let s3 = s_len * s_len * s_len;
    let mut eta = vec![s_len, s_len, 0.0, 0.0, -s3 * start.kappa * start.kappa, -s3 * end.kappa * end.kappa];
    if order == EtaOrder::Eta4 {
        let s4 = s3 * s_len;
        eta.push(-3.0 * s4 * start.kappa * start.dkappa);
        eta.push(-3.0 * s4 * end.kappa * end.dkappa);
    }
    eta
}
