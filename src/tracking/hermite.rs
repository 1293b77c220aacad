//! The two-point Hermite basis of thesis (4.43)–(4.47) (spec §3.2), used by Method B to
//! blend the measured output jet into the desired one within one period.
//!
//! `A_{T,k}` is the polynomial of minimum degree with `A^(i)(0) = δ_ik` and `A^(i)(T) = 0` for
//! `i = 0..n`. We implement the cleaned closed form
//! `A_{T,k}(t) = (t^k/k!) (1 − t/T)^{n+1} Σ_{i=0}^{n−k} C(n+i, i) (t/T)^i = T^k a_k(t/T)`.
//! Its degree is **2n + 1** (the thesis prints 2(r+l+1), which is the number of conditions:
//! erratum 17 of the spec).

/// Highest supported n = r + l.
pub const MAX_N: usize = 4;
/// Highest time derivative evaluated.
pub const MAX_DERIV: usize = 4;
const DEG: usize = 2 * MAX_N + 2; // number of coefficients of the largest basis polynomial

/// The basis for one n and T: power coefficients of `a_k^(j)(s)` in s.
#[derive(Debug, Clone)]
pub struct HermiteBasis {
    n: usize,
    period: f64,
    /// coef[k][j][m]: coefficient of s^m of the j-th derivative (in s) of a_k.
    coef: Vec<[[f64; DEG]; MAX_DERIV + 1]>,
}

fn binom(n: usize, k: usize) -> f64 {
    (0..k).fold(1.0, |acc, i| acc * (n - i) as f64 / (i + 1) as f64)
}

impl HermiteBasis {
    /// The basis of order `n` (1 ≤ n ≤ [`MAX_N`]; clamped into that range) for period `period`.
    pub fn new(n: usize, period: f64) -> Self {
        let n = n.clamp(1, MAX_N);
        let mut coef = Vec::with_capacity(n + 1);
        for k in 0..=n {
            // (1 − s)^{n+1}
            let mut one_minus = [0.0; DEG];
            for (m, c) in one_minus.iter_mut().enumerate().take(n + 2) {
                *c = binom(n + 1, m) * if m % 2 == 0 { 1.0 } else { -1.0 };
            }
            // Σ C(n+i, i) s^i
            let mut sum = [0.0; DEG];
            for (i, c) in sum.iter_mut().enumerate().take(n - k + 1) {
                *c = binom(n + i, i);
            }
            let fact: f64 = (1..=k).map(|i| i as f64).product();
            let mut p = [0.0; DEG];
            for (a, ca) in one_minus.iter().enumerate() {
                for (b, cb) in sum.iter().enumerate() {
                    if a + b + k < DEG {
                        p[a + b + k] += ca * cb / fact;
                    }
                }
            }
            let mut derivs = [[0.0; DEG]; MAX_DERIV + 1];
            derivs[0] = p;
            for j in 1..=MAX_DERIV {
                for m in 0..DEG - 1 {
                    derivs[j][m] = derivs[j - 1][m + 1] * (m + 1) as f64;
                }
            }
            coef.push(derivs);
        }
        Self { n, period, coef }
    }

    /// n = r + l.
    pub fn order(&self) -> usize {
        self.n
    }

    /// The degree of the basis polynomials (2n + 1), read from the coefficients.
    pub fn degree(&self) -> usize {
        (0..=self.n)
            .map(|k| self.coef[k][0].iter().rposition(|c| c.abs() > 1e-12).unwrap_or(0))
            .max()
            .unwrap_or(0)
    }

    /// `A_{T,k}^{(j)}(t)` for t ∈ [0, T] (k ≤ n, j ≤ [`MAX_DERIV`]; 0 outside those ranges).
    pub fn eval(&self, k: usize, j: usize, t: f64) -> f64 {
        if k > self.n || j > MAX_DERIV {
            return 0.0;
        }
        let s = t / self.period;
        let c = &self.coef[k][j];
        let mut acc = 0.0;
        for m in (0..DEG).rev() {
            acc = acc * s + c[m];
        }
        // d^j/dt^j [T^k a_k(t/T)] = T^{k−j} a_k^{(j)}(s)
        acc * self.period.powi(k as i32 - j as i32)
    }
}
