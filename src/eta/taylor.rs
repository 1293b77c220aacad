//! Evaluation of an η-spline from its two endpoint Taylor expansions.
//!
//! A polynomial curve of degree n is exactly its Taylor polynomial about u = 0 and, equally,
//! about u = 1. For an η-spline the first m + 1 Taylor coefficients at each end *are* the
//! endpoint derivative vectors that the η parameters fix (spec §2.1), so writing them in
//! directly, and evaluating u ≤ ½ about the start and u > ½ about the end (Horner in t ≤ ½),
//! reproduces the endpoint data to the last bit however the η scale: control points (Bernstein
//! form) carry the endpoint κ̇ only in their differences, which loses digits when η₁ or η₂ is
//! 10⁻³ of the chord. The higher coefficients come from the Bernstein form (spec §2.5).

use super::bernstein::{Bezier, Derivatives};
use crate::geometry::DVec2;
use crate::numeric::arclength::ParametricSpeed;

const FACT: [f64; 10] = [1.0, 1.0, 2.0, 6.0, 24.0, 120.0, 720.0, 5040.0, 40320.0, 362880.0];

#[derive(Debug, Clone, PartialEq)]
pub(crate) struct TwoSidedTaylor {
    degree: usize,
    origin_a: DVec2,
    /// p(u) = origin_a + Σ ca[k] uᵏ.
    ca: [DVec2; 10],
    origin_b: DVec2,
    /// p(u) = origin_b + Σ cb[k] wᵏ with w = 1 − u.
    cb: [DVec2; 10],
    /// Coefficients of dp/du about each end: da[k] = (k + 1)·ca[k + 1], likewise db.
    da: [DVec2; 9],
    db: [DVec2; 9],
}

impl TwoSidedTaylor {
    /// From the derivative vectors p, p′, …, p⁽ᵐ⁾ at u = 0 (`a`) and u = 1 (`b`).
    pub(crate) fn new(a: &[DVec2], b: &[DVec2]) -> Self {
        let m = a.len() - 1;
        let n = 2 * m + 1;
        let (pa, pb) = (a[0], b[0]);
        let shifted = |d: &[DVec2], by: DVec2| {
            let mut v = d.to_vec();
            v[0] -= by;
            v
        };
        // About the start: monomial coefficients of the curve written relative to p_A.
        let near_a = Bezier::hermite(&shifted(a, pa), &shifted(b, pa));
        let mut ca = [DVec2::ZERO; 10];
        ca[..=n].copy_from_slice(&near_a.monomial());
        // About the end: the reversed curve q(w) = p(1 − w) relative to p_B, whose derivatives
        // are q⁽ᵏ⁾(0) = (−1)ᵏ p⁽ᵏ⁾(1) and q⁽ᵏ⁾(1) = (−1)ᵏ p⁽ᵏ⁾(0).
        let mut cb = [DVec2::ZERO; 10];
        let flip = |d: &[DVec2]| -> Vec<DVec2> {
            d.iter().enumerate().map(|(k, v)| if k % 2 == 1 { -*v } else { *v }).collect()
        };
        let q = Bezier::hermite(&flip(&shifted(b, pb)), &flip(&shifted(a, pb)));
        cb[..=n].copy_from_slice(&q.monomial());
        // The first m + 1 coefficients at each end are the data themselves.
        ca[0] = DVec2::ZERO;
        cb[0] = DVec2::ZERO;
        for k in 1..=m {
            ca[k] = a[k] / FACT[k];
            let sign = if k % 2 == 1 { -1.0 } else { 1.0 };
            cb[k] = (sign / FACT[k]) * b[k];
        }
        let deriv = |c: &[DVec2; 10]| std::array::from_fn(|k| c[k + 1] * (k + 1) as f64);
        let (da, db) = (deriv(&ca), deriv(&cb));
        Self { degree: n, origin_a: pa, ca, origin_b: pb, cb, da, db }
    }

    /// p(u) and its u-derivatives up to order `order` (≤ 4).
    #[inline]
    pub(crate) fn eval(&self, u: f64, order: usize) -> Derivatives {
        match order {
            0 | 1 => self.eval_up_to::<1>(u),
            2 => self.eval_up_to::<2>(u),
            3 => self.eval_up_to::<3>(u),
            _ => self.eval_up_to::<4>(u),
        }
    }

    /// `eval` with the derivative order fixed at compile time, so the Horner loops unroll.
    #[inline]
    fn eval_up_to<const R: usize>(&self, u: f64) -> Derivatives {
        let (t, c, origin, reversed) =
            if u <= 0.5 { (u, &self.ca, self.origin_a, false) } else { (1.0 - u, &self.cb, self.origin_b, true) };
        // Horner with derivatives: d[k] ends as the k-th Taylor coefficient at t.
        let mut d = [DVec2::ZERO; 5];
        for &ci in c[..=self.degree.min(9)].iter().rev() {
            for k in (1..=R).rev() {
                d[k] = d[k] * t + d[k - 1];
            }
            d[0] = d[0] * t + ci;
        }
        for (k, dk) in d.iter_mut().enumerate().take(R + 1).skip(1) {
            let sign = if reversed && k % 2 == 1 { -1.0 } else { 1.0 };
            *dk *= sign * FACT[k];
        }
        d[0] += origin;
        d
    }
}

impl ParametricSpeed for TwoSidedTaylor {
    fn speed_and_rate(&self, u: f64) -> (f64, f64) {
        let d = self.eval(u, 2);
        crate::numeric::arclength::speed_and_rate_of(d[1], d[2])
    }
    #[inline]
    fn speed(&self, u: f64) -> f64 {
        // |p′|: Horner on the derivative's coefficients k·c_k (the sign flip of the reversed
        // side does not change the length).
        let (t, d) = if u <= 0.5 { (u, &self.da) } else { (1.0 - u, &self.db) };
        let mut acc = DVec2::ZERO;
        for &dk in d[..self.degree.min(9)].iter().rev() {
            acc = acc * t + dk;
        }
        acc.length()
    }
}
