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
//! With one plateau the distance miss is a polynomial of degree 4 in the unknown (durations
//! are linear in it except the plateau, which is quadratic; the distance is cubic in the
//! durations with the plateau entering as `v·t + a·t²/2`). Its coefficients are written out in
//! closed form ([`miss_plateau_first`], [`miss_plateau_second`], derived from the propagation
//! (1.8) of the four pieces and checked against it symbolically and in the tests); with both
//! plateaus the miss is a quadratic in `t2` ([`miss_plateaus_both`]). The real roots on each
//! sub-interval come from [`super::poly::quartic_roots`] (Ferrari, polished), or the safeguarded
//! isolation [`super::poly::real_roots4`] where the closed form declines (near-multiple roots,
//! a negligible leading coefficient); no miss is sampled. Only if a coefficient is not finite
//! is the dense sign-change scan plus bisection ([`super::poly::scan_roots`]) used instead.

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

/// The miss times `aMax²` of the family "plateau at `a1 = σ·aMax`" as a polynomial in its
/// unknown `a2` (ascending coefficients; normalised units, `jMax = 1`). With
/// `t2 = (Δv − (2aMax² − 2a2² − a0² + af²)/(2σ)) / (σ·aMax)` from the velocity condition and
/// the pieces `σ(a1 − a0)`, `t2`, `σ(a1 − a2)`, `σ(af − a2)` propagated by (1.8):
///
/// ```text
/// aMax²·(s(tf) − sf) = σaM/2·a2⁴ − aM²·a2³ + (σaM(aM² − af²)/2 + aM·vf)·a2² + aM²(af² − 2σvf)·a2
///   + σaM/24·(−3a0⁴ + 8σa0³aM − 6a0²aM² + 12σa0²v0 − 24a0·aM·v0 + 3af⁴ − 8σaf³aM − 6af²aM²
///             − 12σaf²vf + 24af·aM·vf + 12σaM²(v0 + vf) − 24σaM·sf + 12(vf² − v0²))
/// ```
pub(crate) fn miss_plateau_first(p: &Problem, sigma: f64) -> [f64; 5] {
    let (v0, a0, vf, af, am, sf) = (p.v0, p.a0, p.vf, p.af, p.a_max, p.sf);
    let (a02, af2, am2) = (a0 * a0, af * af, am * am);
    let c0 = am * sigma / 24.0
        * (-3.0 * a02 * a02 + 8.0 * sigma * a02 * a0 * am - 6.0 * a02 * am2 + 12.0 * sigma * a02 * v0 - 24.0 * a0 * am * v0
            + 3.0 * af2 * af2
            - 8.0 * sigma * af2 * af * am
            - 6.0 * af2 * am2
            - 12.0 * sigma * af2 * vf
            + 24.0 * af * am * vf
            + 12.0 * sigma * am2 * (v0 + vf)
            - 24.0 * sigma * am * sf
            + 12.0 * (vf - v0) * (vf + v0));
    [c0, am2 * (af2 - 2.0 * sigma * vf), sigma * am * (am2 - af2) / 2.0 + am * vf, -am2, sigma * am / 2.0]
}

/// The miss times `aMax²` of the family "plateau at `a2 = −σ·aMax`" as a polynomial in its
/// unknown `a1` (the time reversal of [`miss_plateau_first`]): with
/// `t6 = (Δv − (2a1² − 2aMax² − a0² + af²)/(2σ)) / (−σ·aMax)` and the pieces `σ(a1 − a0)`,
/// `σa1 + aM`, `t6`, `σaf + aM`:
///
/// ```text
/// aMax²·(s(tf) − sf) = σaM/2·a1⁴ + aM²·a1³ + (σaM(aM² − a0²)/2 + aM·v0)·a1² + aM²(2σv0 − a0²)·a1
///   − σaM/24·(−3a0⁴ − 8σa0³aM + 6a0²aM² + 12σa0²v0 + 24a0·aM·v0 + 3af⁴ + 8σaf³aM + 6af²aM²
///             − 12σaf²vf − 24af·aM·vf − 12σaM²(v0 + vf) + 24σaM·sf + 12(vf² − v0²))
/// ```
pub(crate) fn miss_plateau_second(p: &Problem, sigma: f64) -> [f64; 5] {
    let (v0, a0, vf, af, am, sf) = (p.v0, p.a0, p.vf, p.af, p.a_max, p.sf);
    let (a02, af2, am2) = (a0 * a0, af * af, am * am);
    let c0 = -am * sigma / 24.0
        * (-3.0 * a02 * a02 - 8.0 * sigma * a02 * a0 * am + 6.0 * a02 * am2 + 12.0 * sigma * a02 * v0 + 24.0 * a0 * am * v0
            + 3.0 * af2 * af2
            + 8.0 * sigma * af2 * af * am
            + 6.0 * af2 * am2
            - 12.0 * sigma * af2 * vf
            - 24.0 * af * am * vf
            - 12.0 * sigma * am2 * (v0 + vf)
            + 24.0 * sigma * am * sf
            + 12.0 * (vf - v0) * (vf + v0));
    [c0, am2 * (2.0 * sigma * v0 - a02), sigma * am * (am2 - a02) / 2.0 + am * v0, am2, sigma * am / 2.0]
}

/// The miss of the family "plateaus at both peaks" as a quadratic in the first plateau `t2`
/// (ascending coefficients), the second being `t6 = t2 − c` (velocity condition): the pieces
/// `σ(σaM − a0)`, `t2`, `2aM`, `t2 − c`, `σaf + aM` propagated by (1.8) give
///
/// ```text
/// s(tf) − sf = σaM·t2² + (2v0 + σ(3aM² − a0²))·t2
///   − (−2a0³ + 3a0²af − af³ − 6af·aM·c − 24aM·v0 + 6c·v0 + 6sf)/6
///   − σ(4a0²aM − a0²c + 2a0v0 − 2af·v0 − 4aM³ − aM²c + aM·c²)/2
/// ```
pub(crate) fn miss_plateaus_both(p: &Problem, sigma: f64, c: f64) -> [f64; 3] {
    let (v0, a0, af, am, sf) = (p.v0, p.a0, p.af, p.a_max, p.sf);
    let a02 = a0 * a0;
    let even = -(-2.0 * a02 * a0 + 3.0 * a02 * af - af * af * af - 6.0 * af * am * c - 24.0 * am * v0 + 6.0 * c * v0 + 6.0 * sf) / 6.0;
    let odd = -(4.0 * a02 * am - a02 * c + 2.0 * a0 * v0 - 2.0 * af * v0 - 4.0 * am * am * am - am * am * c + am * c * c) / 2.0;
    [even + sigma * odd, 2.0 * v0 + sigma * (3.0 * am * am - a02), sigma * am]
}

/// The coefficients of `P(m + h·y)` in `y` (ascending) from those of `P(x)`: a Taylor shift
/// ([`poly::taylor_shift`]), then the scaling by powers of `h`.
fn shifted(c: &[f64; 5], m: f64, h: f64) -> [f64; 5] {
    let mut b = *c;
    poly::taylor_shift(&mut b, m);
    let mut hk = 1.0;
    for bk in &mut b {
        *bk *= hk;
        hk *= h;
    }
    b
}

/// Real roots in `[l, h]` of the miss `f`, a multiple of the quartic `c` there (see the module
/// doc): `c` mapped to `[-1, 1]` ([`shifted`]), roots by [`poly::quartic_roots`] (or
/// [`poly::real_roots4`] where the closed form declines or the degree drops). Falls back to the
/// dense scan of `f` when a coefficient is not finite.
fn roots_1d(c: &[f64; 5], f: &dyn Fn(f64) -> f64, l: f64, h: f64) -> ([f64; MAX_ROOTS], usize) {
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
    let c = shifted(c, mid, half);
    if half > 0.0 && c.iter().all(|x| x.is_finite()) {
        let scale = c.iter().fold(0.0_f64, |m, x| m + x.abs());
        if scale == 0.0 {
            // The miss vanishes identically: every point solves; offer the ends and the middle.
            out[..3].copy_from_slice(&[l, mid, h]);
            return (out, 3);
        }
        // No root on [-1, 1] when the constant term dominates: `|p(x)| >= |c0| − Σ_{k>=1} |c_k|`
        // there. The margin (1e-8 of `Σ|c_k|`) keeps the miss far from zero on the whole
        // interval (no touching root in the sense of the isolation, no root of the closed form
        // rounding into it), so the answer is the one of the tests below; about ten flops
        // against the forty of [`poly::excludes`], and it decides most sub-intervals.
        let c0 = c[0].abs();
        if c0 - (scale - c0) > 1e-8 * scale || poly::excludes(&c, -1.0, 1.0) {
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
        let first = miss_plateau_first(p, sigma);
        let tf_of = |a2: f64| sigma * (a1 - a0) + t2_of(a2) + sigma * (a1 - a2) + sigma * (af - a2);
        for &(l, h) in &iv[..ni] {
            if tf_of((sigma * am).clamp(l, h)) > cutoff() {
                continue;
            }
            let mf = |a2: f64| miss(p, build(p, sigma, a1, t2_of(a2), a2, 0.0));
            let (roots, nr) = roots_1d(&first, &mf, l, h);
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
        let second = miss_plateau_second(p, sigma);
        let tf_of = |a1: f64| sigma * (a1 - a0) + sigma * (a1 - a2) + t6_of(a1) + sigma * (af - a2);
        for &(l, h) in &iv[..ni] {
            if tf_of((-sigma * am).clamp(l, h)) > cutoff() {
                continue;
            }
            let mf = |a1: f64| miss(p, build(p, sigma, a1, 0.0, a2, t6_of(a1)));
            let (roots, nr) = roots_1d(&second, &mf, l, h);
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
        // The quadratic in t2 shifted to x = t2 − base.
        let [q0, q1, q2] = miss_plateaus_both(p, sigma, c);
        let coeffs = [q0 + (q1 + q2 * base) * base, q1 + 2.0 * q2 * base, q2];
        if coeffs.iter().all(|x| x.is_finite()) {
            let bound = poly::cauchy_bound(&coeffs).max(1.0);
            // A quadratic: the isolation solves it in closed form, for less than the
            // exclusion test would cost (which could only confirm that it has no root).
            let (xs, nx) = poly::real_roots4(&coeffs, 0.0, bound);
            for &x in &xs[..nx.min(xs.len())] {
                if let Some(s) = build(p, sigma, sigma * am, base + x, -sigma * am, base + x - c) {
                    f(Family::PlateauBoth, &s);
                }
            }
        }
    }
}
