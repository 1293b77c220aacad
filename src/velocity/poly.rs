//! Real roots of a real polynomial.
//!
//! Method: **isolation by the roots of the derivative**, recursively. Between two consecutive
//! real critical points a polynomial is monotone, so each such interval holds at most one root,
//! and a sign change brackets it exactly; the root is then found by Newton steps safeguarded by
//! bisection (never leaves the bracket, always converges). Critical points where `|p|` is at
//! rounding level are accepted as (double/touching) roots.
//!
//! Why this and not companion-matrix eigenvalues: it needs no complex arithmetic or eigen
//! solver, it is deterministic and guaranteed to terminate, it cannot "lose" a simple real root
//! (every sign change on a monotone piece is found), and near-double roots — which the MTVP
//! produces near single-bang data — are handled by the touching-root test rather than by a
//! threshold on imaginary parts. Degree here is at most 4, so the recursion is shallow.

/// Evaluates `p(x)` (coefficients in ascending order) and `p'(x)` by Horner's rule.
pub fn eval(c: &[f64], x: f64) -> (f64, f64) {
    let mut p = 0.0;
    let mut dp = 0.0;
    for &ci in c.iter().rev() {
        dp = dp * x + p;
        p = p * x + ci;
    }
    (p, dp)
}

/// `Σ |c_i| |x|^i`: the rounding scale of `p(x)`.
fn magnitude(c: &[f64], x: f64) -> f64 {
    let ax = x.abs();
    c.iter().rev().fold(0.0, |acc, &ci| acc * ax + ci.abs())
}

/// Cauchy bound: every root satisfies `|x| <= 1 + max |c_i / c_n|`.
pub fn cauchy_bound(c: &[f64]) -> f64 {
    let c = trim(c);
    match c.last() {
        None => 0.0,
        Some(&lead) => 1.0 + c[..c.len() - 1].iter().fold(0.0_f64, |m, &ci| m.max((ci / lead).abs())),
    }
}

fn trim(c: &[f64]) -> &[f64] {
    let mut n = c.len();
    while n > 0 && c[n - 1] == 0.0 {
        n -= 1;
    }
    &c[..n]
}

/// All real roots of the polynomial with ascending coefficients `c` in `[lo, hi]`, sorted
/// ascending, each once. Non-finite coefficients give no roots. The zero polynomial gives none.
pub fn real_roots(c: &[f64], lo: f64, hi: f64) -> Vec<f64> {
    let c = trim(c);
    if c.iter().any(|x| !x.is_finite()) || !(lo <= hi) || c.len() < 2 {
        return Vec::new();
    }
    if c.len() == 2 {
        let x = -c[0] / c[1];
        return if x >= lo && x <= hi { vec![x] } else { Vec::new() };
    }
    let d: Vec<f64> = c.iter().enumerate().skip(1).map(|(i, &ci)| ci * i as f64).collect();
    let crit = real_roots(&d, lo, hi);
    let mut pts = Vec::with_capacity(crit.len() + 2);
    pts.push(lo);
    pts.extend(crit.iter().copied().filter(|&x| x > lo && x < hi));
    pts.push(hi);
    let mut roots: Vec<f64> = Vec::new();
    let tol = 1e-13;
    for w in pts.windows(2) {
        let (a, b) = (w[0], w[1]);
        let fa = eval(c, a).0;
        let fb = eval(c, b).0;
        if fa == 0.0 {
            roots.push(a);
        }
        if fa * fb < 0.0 {
            roots.push(bracketed(c, a, b, fa));
        }
    }
    let fl = eval(c, hi).0;
    if fl == 0.0 {
        roots.push(hi);
    }
    // Touching roots at critical points.
    for &x in &crit {
        let (p, _) = eval(c, x);
        if p.abs() <= tol * magnitude(c, x) {
            roots.push(x);
        }
    }
    roots.sort_by(|a, b| a.total_cmp(b));
    let mut out: Vec<f64> = Vec::with_capacity(roots.len());
    for r in roots {
        match out.last() {
            Some(&l) if (r - l).abs() <= 1e-12 * (1.0 + l.abs()) => {}
            _ => out.push(r),
        }
    }
    out
}

/// The single root in `(a, b)` where `p(a)` and `p(b)` have opposite signs and `p` is monotone:
/// Newton steps, replaced by bisection whenever they leave the bracket or do not shrink it.
fn bracketed(c: &[f64], mut a: f64, mut b: f64, fa: f64) -> f64 {
    let sa = fa.signum();
    let mut x = 0.5 * (a + b);
    for _ in 0..200 {
        let (p, dp) = eval(c, x);
        if p == 0.0 {
            return x;
        }
        if p.signum() == sa {
            a = x;
        } else {
            b = x;
        }
        let newton = x - p / dp;
        let next = if dp != 0.0 && newton > a && newton < b { newton } else { 0.5 * (a + b) };
        if (next - x).abs() <= 1e-16 * (1.0 + x.abs()) || (b - a) <= 1e-15 * (1.0 + a.abs().max(b.abs())) {
            return next;
        }
        x = next;
    }
    x
}

/// Sign-change root search of a continuous scalar function on `[lo, hi]`: `n` uniform samples,
/// then bisection in every bracket (and samples where `f` is exactly 0). Points where `f`
/// returns a non-finite value are treated as outside the domain. Used for the 1-D profile
/// families of the bounded solver; always terminates.
pub fn scan_roots(f: &dyn Fn(f64) -> f64, lo: f64, hi: f64, n: usize) -> Vec<f64> {
    let mut out = Vec::new();
    if !(lo.is_finite() && hi.is_finite() && lo <= hi) {
        return out;
    }
    let n = n.max(2);
    let mut prev: Option<(f64, f64)> = None;
    for i in 0..=n {
        let x = if i == n { hi } else { lo + (hi - lo) * i as f64 / n as f64 };
        let fx = f(x);
        if !fx.is_finite() {
            prev = None;
            continue;
        }
        if fx == 0.0 {
            out.push(x);
        }
        if let Some((xp, fp)) = prev {
            if fp * fx < 0.0 {
                out.push(bisect(f, xp, x, fp));
            }
        }
        prev = Some((x, fx));
    }
    out
}

fn bisect(f: &dyn Fn(f64) -> f64, mut a: f64, mut b: f64, fa: f64) -> f64 {
    let sa = fa.signum();
    for _ in 0..200 {
        let m = 0.5 * (a + b);
        if m <= a || m >= b {
            break;
        }
        let fm = f(m);
        if fm == 0.0 {
            return m;
        }
        if !fm.is_finite() {
            break;
        }
        if fm.signum() == sa {
            a = m;
        } else {
            b = m;
        }
    }
    0.5 * (a + b)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn quartic_roots() {
        // (x-1)(x-2)(x-3)(x-4) = x^4 - 10x^3 + 35x^2 - 50x + 24
        let r = real_roots(&[24.0, -50.0, 35.0, -10.0, 1.0], -10.0, 10.0);
        assert_eq!(r.len(), 4);
        for (a, b) in r.iter().zip([1.0, 2.0, 3.0, 4.0]) {
            assert!((a - b).abs() < 1e-12, "{r:?}");
        }
        // double root: (x-1)^2 (x+2) = x^3 - 3x + 2
        let r = real_roots(&[2.0, -3.0, 0.0, 1.0], -10.0, 10.0);
        assert_eq!(r.len(), 2, "{r:?}");
        assert!((r[1] - 1.0).abs() < 1e-7);
        // no real roots
        assert!(real_roots(&[1.0, 0.0, 1.0], -10.0, 10.0).is_empty());
    }
}
