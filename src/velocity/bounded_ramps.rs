//! Bounded profiles **without a cruise** (normalised units, `jMax = 1`).
//!
//! Acceleration goes `a0 → a1 → a2 → af` with jerk `σ, −σ, σ` (`σ = ±1`), i.e. up to a peak
//! `a1` on the `σ` side, down to a trough `a2`, back to `af`, optionally holding an
//! acceleration plateau at `a1 = σ·aMax` (duration `t2`) and/or at `a2 = −σ·aMax` (`t6`):
//!
//! ```text
//! jerk:  σ (a0→a1) | 0 (t2, a = a1) | −σ (a1→a2) | 0 (t6, a = a2) | σ (a2→af)
//! ```
//!
//! The acceleration condition holds by construction. The velocity condition
//! `Δv = (2a1² − 2a2² − a0² + af²)/(2σ) + a1 t2 + a2 t6` is solved for one unknown, leaving
//! the distance condition as a 1-D equation in the remaining unknown:
//! * no plateau: exactly the jerk-only extremals (all real roots of both quartics, see
//!   [`super::jerk_only`]),
//! * plateau at `a1` only: 1-D in `a2` on the exact sub-intervals where `t2 >= 0`,
//! * plateau at `a2` only: 1-D in `a1` on the exact sub-intervals where `t6 >= 0`,
//! * both plateaus: the distance is quadratic in `t2`, solved in closed form.
//!
//! With one plateau the distance miss is a polynomial of degree <= 4 in the unknown (durations
//! are linear in it except the plateau, which is quadratic; the distance is cubic in the
//! durations with the plateau entering as `v·t + a·t²/2`), so it is interpolated exactly at five
//! Chebyshev–Lobatto points of each sub-interval and its real roots are isolated by
//! [`super::poly::real_roots4`] (touching roots included). The interpolant is checked at two
//! more points; if it does not reproduce the miss (rounding trouble), the safeguarded dense
//! sign-change scan plus bisection ([`super::poly::scan_roots`]) is used instead.

use super::optimum::Family;
use super::{poly, propagate, Problem, Segment};

/// Samples per sub-interval of the 1-D scans.
const SCAN: usize = 160;

/// The five pieces of the family, or `None` if a ramp would have negative duration.
fn build(p: &Problem, sigma: f64, a1: f64, t2: f64, a2: f64, t6: f64) -> Option<[Segment; 5]> {
    let d1 = sigma * (a1 - p.a0);
    let d3 = sigma * (a1 - a2);
    let d5 = sigma * (p.af - a2);
    let eps = -1e-12 * (1.0 + p.a_max);
    if !(d1 >= eps && d3 >= eps && d5 >= eps && t2 >= eps && t6 >= eps) {
        return None;
    }
    Some([
        Segment { duration: d1.max(0.0), jerk: sigma },
        Segment { duration: t2.max(0.0), jerk: 0.0 },
        Segment { duration: d3.max(0.0), jerk: -sigma },
        Segment { duration: t6.max(0.0), jerk: 0.0 },
        Segment { duration: d5.max(0.0), jerk: sigma },
    ])
}

fn miss(p: &Problem, segs: Option<[Segment; 5]>) -> f64 {
    match segs {
        Some(s) => propagate(p.start(), &s).s - p.sf,
        None => f64::NAN,
    }
}

/// Intervals of `[lo, hi]` where `|x| >= r` (r may be <= 0 meaning everywhere).
fn outside(lo: f64, hi: f64, r2: f64) -> ([(f64, f64); 2], usize) {
    let mut v = [(0.0, 0.0); 2];
    if r2 <= 0.0 {
        v[0] = (lo, hi);
        return (v, 1);
    }
    let r = r2.sqrt();
    let mut n = 0;
    if lo <= -r {
        v[n] = (lo, hi.min(-r));
        n += 1;
    }
    if hi >= r {
        v[n] = (lo.max(r), hi);
        n += 1;
    }
    (v, n)
}

/// Maximum number of roots returned by [`roots_1d`].
const MAX_ROOTS: usize = 16;

/// Real roots in `[l, h]` of the miss `f`, a polynomial of degree <= 4 there (see the module
/// doc): exact interpolation at the Chebyshev–Lobatto points `x = cos(kπ/4)` of the interval
/// mapped to `[-1, 1]`, checked at `x = ±1/2`, roots by [`poly::quartic_roots`] (or
/// [`poly::real_roots4`] where the closed form declines or the degree drops). Falls back to the
/// dense scan when a sample is not finite or the check fails.
fn roots_1d(f: &dyn Fn(f64) -> f64, l: f64, h: f64) -> ([f64; MAX_ROOTS], usize) {
    let mut out = [0.0; MAX_ROOTS];
    if !(l.is_finite() && h.is_finite() && l <= h) {
        return (out, 0);
    }
    if l == h {
        // A single point (e.g. where a sub-interval shrinks to the root of t2 = 0).
        if f(l) == 0.0 {
            out[0] = l;
            return (out, 1);
        }
        return (out, 0);
    }
    let mid = 0.5 * (l + h);
    let half = 0.5 * (h - l);
    let r = std::f64::consts::FRAC_1_SQRT_2;
    let xs = [1.0, r, 0.0, -r, -1.0];
    let mut fs = [0.0; 5];
    let mut ok = half > 0.0;
    for k in 0..5 {
        fs[k] = f(mid + half * xs[k]);
        ok &= fs[k].is_finite();
    }
    if ok {
        // Chebyshev coefficients by the discrete cosine transform on the Lobatto points
        // (end samples and the last coefficient halved), then the monomial form in x.
        // cos(π m / 4) for m = 0..8 (exact table instead of 25 cosine calls).
        let cos8 = [1.0, r, 0.0, -r, -1.0, -r, 0.0, r];
        let mut ch = [0.0; 5];
        for (k, chk) in ch.iter_mut().enumerate() {
            let mut acc = 0.0;
            for (j, fj) in fs.iter().enumerate() {
                let w = if j == 0 || j == 4 { 0.5 } else { 1.0 };
                acc += w * fj * cos8[(j * k) % 8];
            }
            *chk = acc / 2.0 * if k == 0 || k == 4 { 0.5 } else { 1.0 };
        }
        // T0 = 1, T1 = x, T2 = 2x² − 1, T3 = 4x³ − 3x, T4 = 8x⁴ − 8x² + 1.
        let c = [ch[0] - ch[2] + ch[4], ch[1] - 3.0 * ch[3], 2.0 * ch[2] - 8.0 * ch[4], 4.0 * ch[3], 8.0 * ch[4]];
        let scale = fs.iter().fold(0.0_f64, |m, x| m.max(x.abs()));
        if scale == 0.0 && [0.5, -0.5].iter().all(|&x| f(mid + half * x) == 0.0) {
            // The miss vanishes identically: every point solves; offer the ends and the middle.
            out[..3].copy_from_slice(&[l, mid, h]);
            return (out, 3);
        }
        let fit_ok = [0.5, -0.5].iter().all(|&x| {
            let fx = f(mid + half * x);
            fx.is_finite() && (poly::eval(&c, x).0 - fx).abs() <= 1e-9 * (scale + 1e-12)
        });
        if fit_ok {
            if poly::excludes(&c, -1.0, 1.0) {
                return (out, 0);
            }
            // A quartic in closed form (roots kept on [-1, 1]); near-multiple roots, a lower
            // degree or rounding trouble: the safeguarded isolation.
            if let Some((xr, n)) = poly::quartic_roots(&c).filter(|_| c[4].abs() > 1e-9 * scale) {
                let mut m = 0;
                for &x in &xr[..n] {
                    if (-1.0..=1.0).contains(&x) {
                        out[m] = (mid + half * x).clamp(l, h);
                        m += 1;
                    }
                }
                return (out, m);
            }
            let (xr, n) = poly::real_roots4(&c, -1.0, 1.0);
            let n = n.min(MAX_ROOTS);
            for i in 0..n {
                out[i] = (mid + half * xr[i]).clamp(l, h);
            }
            return (out, n);
        }
    }
    let v = poly::scan_roots(f, l, h, SCAN);
    let n = v.len().min(MAX_ROOTS);
    out[..n].copy_from_slice(&v[..n]);
    (out, n)
}

/// Calls `f` on every candidate of the family with at least one plateau (unverified: the
/// caller checks bounds and residuals), on the stack. The plateau-free members are the
/// jerk-only extremals ([`super::jerk_only::visit`]), which the caller visits first.
///
/// `cutoff()` is the duration to beat (the best verified candidate so far, with the tie
/// margin): a sub-interval whose least possible duration exceeds it is skipped without its
/// root search. On every sub-interval the duration is a convex quadratic of the unknown
/// (`t2` or `t6` is `C + x²/aMax`, the ramps are linear in it), so its minimum is at the end
/// nearest the vertex (`a2 = σ·aMax`, resp. `a1 = −σ·aMax`); with both plateaus it grows with
/// `t2`.
pub(crate) fn visit_plateaus(p: &Problem, cutoff: &dyn Fn() -> f64, f: &mut dyn FnMut(Family, &[Segment])) {
    let dv = p.vf - p.v0;
    let (a0, af, am) = (p.a0, p.af, p.a_max);
    if !am.is_finite() {
        return;
    }
    for sigma in [1.0, -1.0] {
        // Plateau at a1 = σ aMax; unknown a2, t2 from the velocity condition.
        let a1 = sigma * am;
        let t2_of = |a2: f64| (dv - (2.0 * am * am - 2.0 * a2 * a2 - a0 * a0 + af * af) / (2.0 * sigma)) / (sigma * am);
        let m = am * am - sigma * dv + (af * af - a0 * a0) / 2.0;
        let (lo, hi) = if sigma > 0.0 { (-am, af.min(am)) } else { (af.max(-am), am) };
        let (iv, ni) = outside(lo, hi, m);
        let tf_of = |a2: f64| sigma * (a1 - a0) + t2_of(a2) + sigma * (a1 - a2) + sigma * (af - a2);
        for &(l, h) in &iv[..ni] {
            if tf_of((sigma * am).clamp(l, h)) > cutoff() {
                continue;
            }
            let mf = |a2: f64| miss(p, build(p, sigma, a1, t2_of(a2), a2, 0.0));
            let (roots, nr) = roots_1d(&mf, l, h);
            for &a2 in &roots[..nr] {
                if let Some(s) = build(p, sigma, a1, t2_of(a2), a2, 0.0) {
                    f(Family::PlateauFirst, &s);
                }
            }
        }
        // Plateau at a2 = −σ aMax; unknown a1, t6 from the velocity condition.
        let a2 = -sigma * am;
        let t6_of = |a1: f64| (dv - (2.0 * a1 * a1 - 2.0 * am * am - a0 * a0 + af * af) / (2.0 * sigma)) / (-sigma * am);
        let m2 = am * am + sigma * dv + (a0 * a0 - af * af) / 2.0;
        let (lo, hi) = if sigma > 0.0 { (a0.max(-am), am) } else { (-am, a0.min(am)) };
        let (iv, ni) = outside(lo, hi, m2);
        let tf_of = |a1: f64| sigma * (a1 - a0) + sigma * (a1 - a2) + t6_of(a1) + sigma * (af - a2);
        for &(l, h) in &iv[..ni] {
            if tf_of((-sigma * am).clamp(l, h)) > cutoff() {
                continue;
            }
            let mf = |a1: f64| miss(p, build(p, sigma, a1, 0.0, a2, t6_of(a1)));
            let (roots, nr) = roots_1d(&mf, l, h);
            for &a1 in &roots[..nr] {
                if let Some(s) = build(p, sigma, a1, 0.0, a2, t6_of(a1)) {
                    f(Family::PlateauSecond, &s);
                }
            }
        }
        // Both plateaus: t6 = t2 − c; distance quadratic in t2.
        let cc = (af * af - a0 * a0) / (2.0 * sigma);
        let c = sigma * (dv - cc) / am;
        let base = c.max(0.0);
        if sigma * (sigma * am - a0) + base + 2.0 * am + (base - c) + sigma * (af + sigma * am) > cutoff() {
            continue;
        }
        let g = |x: f64| miss(p, build(p, sigma, sigma * am, base + x, -sigma * am, base + x - c));
        let (f0, f1, f2) = (g(0.0), g(1.0), g(2.0));
        if f0.is_finite() && f1.is_finite() && f2.is_finite() {
            let qa = (f2 - 2.0 * f1 + f0) / 2.0;
            let qb = f1 - f0 - qa;
            let coeffs = [f0, qb, qa];
            let bound = poly::cauchy_bound(&coeffs).max(1.0);
            let (xs, nx) = if poly::excludes(&coeffs, 0.0, bound) { ([0.0; 8], 0) } else { poly::real_roots4(&coeffs, 0.0, bound) };
            for &x in &xs[..nx.min(xs.len())] {
                if let Some(s) = build(p, sigma, sigma * am, base + x, -sigma * am, base + x - c) {
                    f(Family::PlateauBoth, &s);
                }
            }
        }
    }
}
