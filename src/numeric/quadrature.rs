//! Gauss–Legendre quadrature.

/// Nodes (on [-1, 1], positive half) and weights of the 8-point Gauss–Legendre rule,
/// exact for polynomials of degree ≤ 15.
const GL8_X: [f64; 4] = [
    0.183_434_642_495_649_8,
    0.525_532_409_916_329,
    0.796_666_477_413_626_7,
    0.960_289_856_497_536_3,
];
const GL8_W: [f64; 4] = [
    0.362_683_783_378_362,
    0.313_706_645_877_887_3,
    0.222_381_034_453_374_5,
    0.101_228_536_290_376_3,
];

/// ∫ₐᵇ f by the 8-point Gauss–Legendre rule.
#[inline]
pub fn gauss_legendre_8(a: f64, b: f64, mut f: impl FnMut(f64) -> f64) -> f64 {
    let m = 0.5 * (a + b);
    let h = 0.5 * (b - a);
    let mut acc = 0.0;
    for k in 0..4 {
        let dx = h * GL8_X[k];
        acc += GL8_W[k] * (f(m - dx) + f(m + dx));
    }
    acc * h
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn exact_for_degree_15() {
        // ∫₀¹ x^k dx = 1/(k+1) for k ≤ 15.
        for k in 0..=15 {
            let v = gauss_legendre_8(0.0, 1.0, |x| x.powi(k));
            assert!((v - 1.0 / (k as f64 + 1.0)).abs() < 1e-15, "k = {k}: {v}");
        }
        // and not for degree 16 (the rule is really 8-point).
        let v = gauss_legendre_8(0.0, 1.0, |x| x.powi(16));
        assert!((v - 1.0 / 17.0).abs() > 1e-12);
    }
}
