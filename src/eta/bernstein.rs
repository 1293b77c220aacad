//! A planar Bézier curve of degree ≤ 9 and its evaluation by de Casteljau's algorithm.
//!
//! η-splines are two-point Hermite interpolants; in Bernstein form their first m + 1 control
//! points depend only on the start data and the last m + 1 only on the end data (spec §2.5),
//! and de Casteljau evaluation keeps the endpoint κ̇ / κ̈ accurate to ~1e-12 where the monomial
//! form loses four or five digits (spec §2.4).

use crate::geometry::DVec2;
use crate::numeric::arclength::ParametricSpeed;

/// Largest supported degree (η⁴-splines are of degree 9).
pub const MAX_DEGREE: usize = 9;

/// A Bézier curve p(u) = Σ bᵢ Bᵢⁿ(u), u ∈ [0, 1].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Bezier {
    degree: usize,
    ctrl: [DVec2; MAX_DEGREE + 1],
    /// Control points of the hodograph p′ (degree − 1), kept for fast speed evaluation.
    hodo: [DVec2; MAX_DEGREE],
}

/// p(u) and its derivatives up to the 4th: `d[k]` = dᵏp/duᵏ.
pub type Derivatives = [DVec2; 5];

fn binomial(n: usize, k: usize) -> f64 {
    (0..k).fold(1.0, |acc, i| acc * (n - i) as f64 / (i + 1) as f64)
}

/// n! / (n − j)!
fn falling(n: usize, j: usize) -> f64 {
    (0..j).fold(1.0, |acc, i| acc * (n - i) as f64)
}

impl Bezier {
    /// The curve of degree `n` whose derivatives at u = 0 are `start[0..=m]` and at u = 1 are
    /// `end[0..=m]` (k-th entry = k-th derivative; m + 1 entries each, 2m + 1 = n).
    pub fn hermite(start: &[DVec2], end: &[DVec2]) -> Self {
        let m = start.len() - 1;
        debug_assert_eq!(start.len(), end.len());
        let n = 2 * m + 1;
        debug_assert!(n <= MAX_DEGREE);
        let mut ctrl = [DVec2::ZERO; MAX_DEGREE + 1];
        for k in 0..=m {
            let mut a = DVec2::ZERO;
            let mut b = DVec2::ZERO;
            for j in 0..=k {
                let w = binomial(k, j) / falling(n, j);
                a += w * start[j];
                let sign = if j % 2 == 0 { 1.0 } else { -1.0 };
                b += (sign * w) * end[j];
            }
            ctrl[k] = a;
            ctrl[n - k] = b;
        }
        Self::from_control_points(&ctrl[..=n])
    }

    /// The curve with these control points (2 ≤ len ≤ 10).
    pub fn from_control_points(points: &[DVec2]) -> Self {
        let degree = points.len() - 1;
        let mut ctrl = [DVec2::ZERO; MAX_DEGREE + 1];
        ctrl[..=degree].copy_from_slice(points);
        let mut hodo = [DVec2::ZERO; MAX_DEGREE];
        for i in 0..degree {
            hodo[i] = degree as f64 * (ctrl[i + 1] - ctrl[i]);
        }
        Self { degree, ctrl, hodo }
    }

    /// The polynomial degree n (the number of control points minus one).
    pub fn degree(&self) -> usize {
        self.degree
    }

    /// The control points b₀ … bₙ.
    pub fn control_points(&self) -> &[DVec2] {
        &self.ctrl[..=self.degree]
    }

    /// p(u) and its derivatives up to order `order` (≤ 4); higher entries are zero.
    ///
    /// For u > ½ the recursion runs from the other end (control points reversed, t = 1 − u), so
    /// each end is evaluated without rounding from the far control points: at u = 1 the result
    /// depends on the last m + 1 control points only, as it does mathematically.
    pub fn eval(&self, u: f64, order: usize) -> Derivatives {
        let n = self.degree;
        let r = order.min(n).min(4);
        let mut pts = self.ctrl;
        let reversed = u > 0.5;
        let t = if reversed {
            pts[..=n].reverse();
            1.0 - u
        } else {
            u
        };
        // Reduce the control polygon to r + 1 points by n − r de Casteljau steps.
        for level in (r + 1..=n).rev() {
            for i in 0..level {
                pts[i] = pts[i].lerp(pts[i + 1], t);
            }
        }
        let mut out = [DVec2::ZERO; 5];
        // With k + 1 points left, the k-th derivative is n!/(n−k)! times their k-th forward
        // difference; one more de Casteljau step leaves k points for the (k−1)-th.
        for k in (0..=r).rev() {
            let mut diff = [DVec2::ZERO; 5];
            diff[..=k].copy_from_slice(&pts[..=k]);
            for level in (1..=k).rev() {
                for i in 0..level {
                    diff[i] = diff[i + 1] - diff[i];
                }
            }
            let sign = if reversed && k % 2 == 1 { -1.0 } else { 1.0 };
            out[k] = (sign * falling(n, k)) * diff[0];
            for i in 0..k {
                pts[i] = pts[i].lerp(pts[i + 1], t);
            }
        }
        out
    }

    /// p′(u) by de Casteljau on the hodograph (from the nearer end, as in [`Bezier::eval`]).
    #[inline]
    pub fn derivative(&self, u: f64) -> DVec2 {
        let m = self.degree - 1;
        let mut h = self.hodo;
        let t = if u > 0.5 {
            h[..=m].reverse();
            1.0 - u
        } else {
            u
        };
        for level in (1..=m).rev() {
            for i in 0..level {
                h[i] = h[i].lerp(h[i + 1], t);
            }
        }
        h[0]
    }

    /// Monomial (power-basis) coefficients: p(u) = Σ aₖ uᵏ. For reporting and for comparison
    /// with published coefficient lists; evaluation uses the Bernstein form.
    pub fn monomial(&self) -> Vec<DVec2> {
        let n = self.degree;
        (0..=n)
            .map(|k| {
                let mut acc = DVec2::ZERO;
                for i in 0..=k {
                    let sign = if (k - i) % 2 == 0 { 1.0 } else { -1.0 };
                    acc += (sign * binomial(k, i)) * self.ctrl[i];
                }
                binomial(n, k) * acc
            })
            .collect()
    }

    /// Length of the control polygon (an upper bound of the arc length).
    pub fn polygon_length(&self) -> f64 {
        self.control_points().windows(2).map(|w| w[0].distance(w[1])).sum()
    }
}

impl ParametricSpeed for Bezier {
    fn speed_and_rate(&self, u: f64) -> (f64, f64) {
        let d = self.eval(u, 2);
        crate::numeric::arclength::speed_and_rate_of(d[1], d[2])
    }
    #[inline]
    fn speed(&self, u: f64) -> f64 {
        self.derivative(u).length()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn derivatives_match_monomial_form() {
        let pts: Vec<DVec2> = (0..8).map(|i| DVec2::new((i * i) as f64 * 0.3 - 1.0, (i as f64).sin())).collect();
        let b = Bezier::from_control_points(&pts);
        let a = b.monomial();
        for &u in &[0.0, 0.13, 0.5, 0.77, 1.0] {
            let d = b.eval(u, 4);
            #[allow(clippy::needless_range_loop)]
            for k in 0..=4 {
                // k-th derivative of Σ a_i u^i.
                let mut m = DVec2::ZERO;
                for (i, ai) in a.iter().enumerate().skip(k) {
                    m += falling(i, k) * u.powi((i - k) as i32) * *ai;
                }
                assert!((d[k] - m).length() < 1e-9 * (1.0 + m.length()), "u={u} k={k}: {:?} vs {m:?}", d[k]);
            }
            assert!((b.derivative(u) - d[1]).length() < 1e-12);
        }
    }
}
