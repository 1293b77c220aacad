//! The C³ transition polynomial λ of thesis eq. (4.4) (spec §2.2): with h = 2T and s = t/h,
//! `λ(t) = 1 − 35 s⁴ + 84 s⁵ − 70 s⁶ + 20 s⁷` on [0, h], and 0 beyond. It is the reversed C³
//! smoothstep: λ(0) = 1, λ(h) = 0, and the first three derivatives vanish at both ends.

/// `[λ, λ′, λ″, λ‴]` at `t ≥ 0` for the transition time `h` (= 2T); zero for `t ≥ h`, and
/// `[1, 0, 0, 0]` for `t ≤ 0`.
pub fn lambda_jet(t: f64, h: f64) -> [f64; 4] {
    if t <= 0.0 {
        return [1.0, 0.0, 0.0, 0.0];
    }
    if t >= h {
        return [0.0; 4];
    }
    let s = t / h;
    let r = 1.0 - s;
    let s2 = s * s;
    let l0 = 1.0 - s2 * s2 * (35.0 - s * (84.0 - s * (70.0 - 20.0 * s)));
    let l1 = -140.0 * s2 * s * r * r * r / h;
    let l2 = -420.0 * s2 * r * r * (1.0 - 2.0 * s) / (h * h);
    let l3 = -840.0 * s * r * (1.0 - 5.0 * s + 5.0 * s2) / (h * h * h);
    [l0, l1, l2, l3]
}
