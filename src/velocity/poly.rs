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

/// The real cube root of `x` to within one unit in the last place of [`f64::cbrt`] (a guess
/// from the exponent bits, two Halley steps, one Newton step; zero, subnormal, infinite and
/// NaN arguments go to [`f64::cbrt`]). Written here because the hot path takes one per call
/// (the time scale) and one per quartic resolvent, and the portable `cbrt` (compiler-builtins'
/// port of musl, also the `libm` crate's) costs about four times as many instructions.
pub fn cbrt(x: f64) -> f64 {
    if !x.is_normal() {
        return x.cbrt();
    }
    let ax = x.abs();
    // Exponent (and mantissa, roughly) divided by 3 in the bit pattern: within 4 % of the root.
    let mut y = f64::from_bits(ax.to_bits() / 3 + 0x2A9F_7893_782D_A1CE);
    for _ in 0..2 {
        let y3 = y * y * y;
        y *= (y3 + 2.0 * ax) / (2.0 * y3 + ax);
    }
    y -= (y * y * y - ax) / (3.0 * y * y);
    y.copysign(x)
}

/// Evaluates `p(x)` (coefficients in ascending order) and `p'(x)` by Horner's rule.
pub fn eval(c: &[f64], x: f64) -> (f64, f64) {
    match c.len() {
        5 => eval_slice(&<[f64; 5]>::try_from(c).unwrap_or([0.0; 5]), x),
        4 => eval_slice(&<[f64; 4]>::try_from(c).unwrap_or([0.0; 4]), x),
        _ => eval_slice(c, x),
    }
}

#[inline(always)]
fn eval_slice(c: &[f64], x: f64) -> (f64, f64) {
    let mut p = 0.0;
    let mut dp = 0.0;
    for &ci in c.iter().rev() {
        dp = dp * x + p;
        p = p * x + ci;
    }
    (p, dp)
}

/// `p(x)`, `p'(x)`, `p''(x)` and the rounding scale `Σ |c_i| |x|^i` in one Horner pass.
#[inline]
fn eval_mag(c: &[f64], x: f64) -> (f64, f64, f64, f64) {
    // Fixed-length copies let the compiler unroll the Horner loop for the common degrees.
    match c.len() {
        5 => eval_mag_n::<5>(c.try_into().unwrap_or([0.0; 5]), x),
        4 => eval_mag_n::<4>(c.try_into().unwrap_or([0.0; 4]), x),
        _ => eval_mag_slice(c, x),
    }
}

#[inline(always)]
fn eval_mag_n<const N: usize>(c: [f64; N], x: f64) -> (f64, f64, f64, f64) {
    eval_mag_slice(&c, x)
}

#[inline(always)]
fn eval_mag_slice(c: &[f64], x: f64) -> (f64, f64, f64, f64) {
    let ax = x.abs();
    let (mut p, mut dp, mut h, mut m) = (0.0, 0.0, 0.0, 0.0);
    for &ci in c.iter().rev() {
        h = h * x + dp;
        dp = dp * x + p;
        p = p * x + ci;
        m = m * ax + ci.abs();
    }
    (p, dp, 2.0 * h, m)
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
    let (r, n) = real_roots4(c, lo, hi);
    match n {
        usize::MAX => real_roots_reference(c, lo, hi),
        n => r[..n].to_vec(),
    }
}

/// Allocation-free [`real_roots`] for degree <= 4 (after trimming zero leading coefficients):
/// the roots are `r[..n]` (`n` can exceed the degree only for touching roots counted next to
/// nearby simple ones, as in the reference). For a higher degree it returns `n = usize::MAX` (use [`real_roots`]).
///
/// Same isolation as the reference (roots of the derivative, recursively; one evaluation per
/// isolating point; touching roots at critical points; quadratics in closed form), but the root
/// on each monotone piece is found by Halley steps from the regula-falsi point of the bracket,
/// safeguarded by bisection whenever a step leaves the bracket or fails to halve the previous
/// step; it stops when `|p|` reaches its rounding level and ends with a compensated-Horner
/// Newton correction (see `refine`).
pub fn real_roots4(c: &[f64], lo: f64, hi: f64) -> ([f64; 8], usize) {
    let c = trim(c);
    let mut out = [0.0; 8];
    if c.len() > 5 {
        return (out, usize::MAX);
    }
    if c.iter().any(|x| !x.is_finite()) || !(lo <= hi) || c.len() < 2 {
        return (out, 0);
    }
    let n = iso(c, lo, hi, &mut out, true);
    (out, n)
}

/// Roots of `c` (trimmed, finite, degree 1..=4) in `[lo, hi]` into `out`, sorted, deduplicated.
/// `top`: the caller's polynomial (its roots get the compensated final correction); the
/// derivatives' roots only isolate and are accurate to working precision already.
fn iso(c: &[f64], lo: f64, hi: f64, out: &mut [f64; 8], top: bool) -> usize {
    let n = c.len();
    if n == 2 {
        let x = -c[0] / c[1];
        if x >= lo && x <= hi {
            out[0] = x;
            return 1;
        }
        return 0;
    }
    if n == 3 {
        return quadratic(c, lo, hi, out);
    }
    let mut d = [0.0; 4];
    for i in 1..n {
        d[i - 1] = c[i] * i as f64;
    }
    let mut crit = [0.0; 8];
    // The derivative's leading coefficient is (n-1)·c[n-1] != 0 (finite unless overflow; a
    // non-finite derivative gives no critical points, as in the reference).
    let nc = if d[..n - 1].iter().all(|x| x.is_finite()) { iso(&d[..n - 1], lo, hi, &mut crit, false) } else { 0 };
    // Isolating points and their values, each evaluated once.
    let mut pts = [0.0; 10];
    let mut vals = [0.0; 10];
    let mut np = 0;
    pts[np] = lo;
    np += 1;
    for &x in &crit[..nc] {
        if x > lo && x < hi {
            pts[np] = x;
            np += 1;
        }
    }
    pts[np] = hi;
    np += 1;
    for i in 0..np {
        vals[i] = eval(c, pts[i]).0;
    }
    let mut roots = [0.0; 32];
    let mut nr = 0;
    for i in 0..np - 1 {
        let (a, b, fa, fb) = (pts[i], pts[i + 1], vals[i], vals[i + 1]);
        if fa == 0.0 {
            roots[nr] = a;
            nr += 1;
        }
        if fa * fb < 0.0 {
            roots[nr] = bracketed(c, a, b, fa, fb, top);
            nr += 1;
        }
    }
    if vals[np - 1] == 0.0 {
        roots[nr] = hi;
        nr += 1;
    }
    // Touching roots at critical points (tolerance as in the reference).
    let tol = 1e-13;
    for &x in &crit[..nc] {
        let p = if x > lo && x < hi {
            // Already evaluated as an isolating point.
            match pts[1..np - 1].iter().position(|&q| q == x) {
                Some(k) => vals[k + 1],
                None => eval(c, x).0,
            }
        } else {
            eval(c, x).0
        };
        if p.abs() <= tol * magnitude(c, x) {
            roots[nr] = x;
            nr += 1;
        }
    }
    sort_dedup(&mut roots[..nr], out)
}

/// Roots of a quadratic in `[lo, hi]` in closed form (the cancellation-free formula), plus the
/// touching root at the vertex and exact zeros at the ends, as the isolation would report them.
/// Closed form matters here: at a double root Newton converges only linearly.
fn quadratic(c: &[f64], lo: f64, hi: f64, out: &mut [f64; 8]) -> usize {
    let (c0, c1, c2) = (c[0], c[1], c[2]);
    let mut roots = [0.0; 6];
    let mut nr = 0;
    let mut push = |x: f64, roots: &mut [f64; 6]| {
        let x = if x < lo && lo - x <= 1e-14 * (1.0 + lo.abs()) {
            lo
        } else if x > hi && x - hi <= 1e-14 * (1.0 + hi.abs()) {
            hi
        } else {
            x
        };
        if x >= lo && x <= hi && x.is_finite() {
            roots[nr] = x;
            nr += 1;
        }
    };
    let disc = c1 * c1 - 4.0 * c2 * c0;
    if disc >= 0.0 {
        let q = -0.5 * (c1 + disc.sqrt().copysign(c1));
        if q != 0.0 {
            push(q / c2, &mut roots);
            push(c0 / q, &mut roots);
        } else {
            push(0.0, &mut roots); // c1 = c0 = 0: double root at 0
        }
    }
    let vertex = -c1 / (2.0 * c2);
    if vertex >= lo && vertex <= hi && eval(c, vertex).0.abs() <= 1e-13 * magnitude(c, vertex) {
        push(vertex, &mut roots);
    }
    if eval(c, lo).0 == 0.0 {
        push(lo, &mut roots);
    }
    if eval(c, hi).0 == 0.0 {
        push(hi, &mut roots);
    }
    sort_dedup(&mut roots[..nr], out)
}

/// Sorts `roots` and writes them to `out` without near-duplicates (the reference's rule).
fn sort_dedup(roots: &mut [f64], out: &mut [f64; 8]) -> usize {
    for i in 1..roots.len() {
        let mut j = i;
        while j > 0 && roots[j - 1].total_cmp(&roots[j]).is_gt() {
            roots.swap(j - 1, j);
            j -= 1;
        }
    }
    let mut m = 0;
    for &r in roots.iter() {
        if m > 0 && (r - out[m - 1]).abs() <= 1e-12 * (1.0 + out[m - 1].abs()) {
            continue;
        }
        if m == out.len() {
            break;
        }
        out[m] = r;
        m += 1;
    }
    m
}

/// The single root in `(a, b)` where `p(a)`, `p(b)` have opposite signs and `p` is monotone.
fn bracketed(c: &[f64], mut a: f64, mut b: f64, fa: f64, fb: f64, top: bool) -> f64 {
    let (a0, b0) = (a, b);
    let sa = fa.signum();
    // Regula-falsi start (inside the bracket, else the midpoint).
    let mut x = a - fa * (b - a) / (fb - fa);
    if !(x > a && x < b) {
        x = 0.5 * (a + b);
    }
    let mut prev_step = b - a;
    for _ in 0..200 {
        let (p, dp, ddp, m) = eval_mag(c, x);
        if p == 0.0 {
            return x;
        }
        // |p(x)| at the rounding level of its evaluation: x is a root to working precision
        // (further steps would only chase rounding noise); polish it and stop.
        if p.abs() <= 4.0 * f64::EPSILON * m {
            return if top { refine(c, x, dp).clamp(a0, b0) } else { x };
        }
        if p.signum() == sa {
            a = x;
        } else {
            b = x;
        }
        // Halley's step (cubic convergence; Newton's when the correction term is unusable).
        let den = 2.0 * dp * dp - p * ddp;
        let newton = if den != 0.0 && den.is_finite() && den.signum() == (dp * dp).signum() { x - 2.0 * p * dp / den } else { x - p / dp };
        let step = (newton - x).abs();
        let next = if dp != 0.0 && newton > a && newton < b && step <= 0.5 * prev_step {
            prev_step = step;
            newton
        } else {
            let m = 0.5 * (a + b);
            prev_step = (m - x).abs();
            m
        };
        if (next - x).abs() <= 1e-16 * (1.0 + x.abs()) || (b - a) <= 1e-15 * (1.0 + a.abs().max(b.abs())) {
            return if top { refine(c, next, dp).clamp(a0, b0) } else { next };
        }
        x = next;
    }
    x
}

/// Error-free product `a·b = p + e` (Dekker/Veltkamp split, no FMA needed).
fn two_prod(a: f64, b: f64) -> (f64, f64) {
    const SPLIT: f64 = 134_217_729.0; // 2^27 + 1
    let p = a * b;
    let split = |x: f64| {
        let t = SPLIT * x;
        let hi = t - (t - x);
        (hi, x - hi)
    };
    let (ah, al) = split(a);
    let (bh, bl) = split(b);
    (p, ((ah * bh - p) + ah * bl + al * bh) + al * bl)
}

/// Compensated Horner: `p(x)` as accurately as if computed in twice the working precision.
fn eval_compensated(c: &[f64], x: f64) -> f64 {
    let mut s = 0.0;
    let mut err = 0.0;
    for &ci in c.iter().rev() {
        let (p, pe) = two_prod(s, x);
        let t = p + ci;
        let bb = t - p;
        let se = (p - (t - bb)) + (ci - bb);
        s = t;
        err = err * x + (pe + se);
    }
    s + err
}

/// Final Newton corrections of a converged root with the residual evaluated by compensated
/// Horner, so that the result is (nearly always) the correctly rounded root, independent of
/// the path the bracketed iteration took. `dp` is the derivative near the root.
fn refine(c: &[f64], mut x: f64, dp: f64) -> f64 {
    if !(dp != 0.0 && dp.is_finite()) {
        return x;
    }
    for _ in 0..2 {
        let dx = eval_compensated(c, x) / dp;
        // Only ever a rounding-level correction; anything larger means the root is ill-posed
        // (near-multiple), where the bracketed value is kept.
        if !(dx.abs() <= 8.0 * f64::EPSILON * (1.0 + x.abs())) || dx == 0.0 {
            break;
        }
        x -= dx;
    }
    x
}

/// `true` when `p` (ascending coefficients, degree <= 4) certainly has **no root in `[lo, hi]`,
/// not even a touching one** in the sense of [`real_roots4`] (`|p(x)| <= 1e-13 Σ|c_i||x|^i` at a
/// critical point): a cheap test (about 30 flops) that lets callers skip the isolation.
///
/// Descartes' rule of signs after the Möbius map `x = lo + (hi − lo)/(1 + y)`, `y ∈ [0, ∞)`:
/// `R(y) = (1 + y)^n p(lo + (hi − lo)/(1 + y))`. If every coefficient of `R` exceeds `tol` times
/// the same coefficient of the transform of `|c|` with the shift `|lo|` (which has no
/// cancellation, bounds the rounding error of `R`, and dominates `Σ|c_i||x|^i` on the interval),
/// then `p(x) > tol·Σ|c_i||x|^i > 0` on `[lo, hi]` (likewise with all signs negative). `false`
/// means "maybe": the caller isolates as usual, so the answer never changes.
pub fn excludes(c: &[f64], lo: f64, hi: f64) -> bool {
    const TOL: f64 = 1e-12;
    let n = c.len();
    if !((1..=5).contains(&n) && lo <= hi && lo.is_finite() && hi.is_finite()) {
        return false;
    }
    // Degree 4 throughout (zero leading coefficients only make the test more conservative:
    // they multiply `R` by powers of `1 + y`).
    let mut r = [0.0; 5];
    r[..n].copy_from_slice(c);
    let mut m = r.map(f64::abs);
    taylor_shift(&mut r, lo);
    taylor_shift(&mut m, lo.abs());
    let w = hi - lo;
    let mut s = 1.0;
    for i in 0..5 {
        r[i] *= s;
        m[i] *= s;
        s *= w;
    }
    r.reverse();
    m.reverse();
    taylor_shift(&mut r, 1.0);
    taylor_shift(&mut m, 1.0);
    let mut pos = true;
    let mut neg = true;
    for k in 0..5 {
        pos &= r[k] > TOL * m[k];
        neg &= r[k] < -TOL * m[k];
    }
    (pos || neg) && m.iter().all(|x| x.is_finite())
}

/// Coefficients of `p(x + s)` from those of `p(x)` (degree 4, in place).
#[inline(always)]
pub(crate) fn taylor_shift(a: &mut [f64; 5], s: f64) {
    for i in 0..4 {
        for j in (i..4).rev() {
            a[j] += s * a[j + 1];
        }
    }
}

/// Real roots of a **cubic** `x³ + a x² + b x + c` in closed form (Cardano when one root is
/// real, the trigonometric form when three are), each polished by one Newton step: `r[..n]`,
/// unsorted. Used for the resolvent of [`quartic_roots`].
fn cubic_monic(a: f64, b: f64, c: f64) -> ([f64; 3], usize) {
    let mut r = [0.0; 3];
    // x = w − a/3: w³ + P w + Q = 0.
    let a3 = a / 3.0;
    let pp = b - a * a3;
    let qq = (2.0 * a3 * a3 - b) * a3 + c;
    let disc = 0.25 * qq * qq + pp * pp * pp / 27.0;
    let n = if disc > 0.0 {
        // One real root: u = cbrt(−Q/2 − sign(Q)·√Δ) (no cancellation), w = u − P/(3u).
        let u = cbrt(-0.5 * qq - disc.sqrt().copysign(qq));
        r[0] = if u != 0.0 { u - pp / (3.0 * u) } else { 0.0 } - a3;
        1
    } else if pp < 0.0 {
        // Three real roots: w = 2√(−P/3) cos((θ − 2πk)/3), cos θ = (3Q/(2P))·√(−3/P).
        let m = (-pp / 3.0).sqrt();
        let cos_t = (-0.5 * qq / (m * m * m)).clamp(-1.0, 1.0);
        let t = cos_t.acos() / 3.0;
        let (sn, cs) = t.sin_cos();
        // cos(t − 2π/3) and cos(t + 2π/3) from cos t and sin t.
        let h = 0.5 * 3f64.sqrt();
        r[0] = 2.0 * m * cs - a3;
        r[1] = 2.0 * m * (-0.5 * cs + h * sn) - a3;
        r[2] = 2.0 * m * (-0.5 * cs - h * sn) - a3;
        3
    } else {
        // P = Q = 0: a triple root.
        r[0] = -a3;
        1
    };
    // One Newton step, kept only if it shrinks |f| (at a near-double root f' ≈ 0 and the
    // step would be noise over noise).
    let f = |x: f64| ((x + a) * x + b) * x + c;
    for x in &mut r[..n] {
        let fx = f(*x);
        let df = (3.0 * *x + 2.0 * a) * *x + b;
        if df != 0.0 && fx != 0.0 {
            let y = *x - fx / df;
            if f(y).abs() < fx.abs() {
                *x = y;
            }
        }
    }
    (r, n)
}

/// Real roots of `y² + s y + t` into `out` (`n` counts them); with a negative discriminant,
/// the real part `−s/2` of the complex pair into `pairs` (a near-real pair is a touching root
/// of the quartic to be tested by the caller).
fn quadratic_monic(s: f64, t: f64, out: &mut [f64; 4], n: &mut usize, pairs: &mut [f64; 2], np: &mut usize) {
    let disc = s * s - 4.0 * t;
    if !(disc >= 0.0) {
        if disc < 0.0 {
            pairs[*np] = -0.5 * s;
            *np += 1;
        }
        return;
    }
    let q = -0.5 * (s + disc.sqrt().copysign(s));
    if q != 0.0 {
        out[*n] = q;
        out[*n + 1] = t / q;
        *n += 2;
    } else {
        out[*n] = 0.0;
        *n += 1;
    }
}

/// Real roots of the **quartic** with ascending coefficients `c` (`c[4] ≠ 0`) in closed form:
/// Ferrari's factorisation into two quadratics through the largest root of the resolvent
/// cubic ([`cubic_monic`]), then Newton steps on `c` itself (plain Horner, a step kept only
/// while it shrinks `|p|`). Returns `r[..n]` sorted ascending, or `None` (then use
/// [`real_roots4`]) when the coefficients are not finite or the leading one vanishes, and
/// wherever the closed form can be inaccurate: two roots within `1e-6` relative, or a complex
/// pair whose real part is a touching root (`|p| <= 1e-10 Σ|c_i||x|^i`). These near-multiple
/// roots are rare and exactly where the isolation's touching-root test is needed.
pub fn quartic_roots(c: &[f64; 5]) -> Option<([f64; 4], usize)> {
    let lead = c[4];
    if !(lead != 0.0 && c.iter().all(|x| x.is_finite())) {
        return None;
    }
    let (a, b, cc, d) = (c[3] / lead, c[2] / lead, c[1] / lead, c[0] / lead);
    // x = y − a/4: y⁴ + p y² + q y + r.
    let s = 0.25 * a;
    let s2 = s * s;
    let p = b - 6.0 * s2;
    let q = cc - 2.0 * b * s + 8.0 * s2 * s;
    let r = d - cc * s + b * s2 - 3.0 * s2 * s2;
    let mut ys = [0.0; 4];
    let mut n = 0;
    let (mut pairs, mut np) = ([0.0; 2], 0);
    // The square of the roots' scale (from p and r); q negligible against its cube: y⁴ + p y² + r.
    let rho2 = p.abs() + r.abs().sqrt();
    if q * q <= 1e-28 * rho2 * rho2 * rho2 {
        // Biquadratic: z² + p z + r with z = y².
        let mut zs = [0.0; 4];
        let mut nz = 0;
        let (mut zp, mut nzp) = ([0.0; 2], 0);
        quadratic_monic(p, r, &mut zs, &mut nz, &mut zp, &mut nzp);
        if nzp > 0 && zp[0] > 0.0 {
            // A near-real pair of z is a near-double root at ±√Re z: tested below.
            let y = zp[0].sqrt();
            pairs = [y, -y];
            np = 2;
        }
        for &z in &zs[..nz] {
            if z >= -1e-12 * rho2 {
                let y = z.max(0.0).sqrt();
                ys[n] = y;
                ys[n + 1] = -y;
                n += 2;
            }
        }
    } else {
        // Resolvent m³ + p m² + (p²/4 − r) m − q²/8 = 0: its largest root is > 0.
        let (ms, nm) = cubic_monic(p, 0.25 * p * p - r, -0.125 * q * q);
        let m = ms[..nm].iter().fold(f64::NEG_INFINITY, |x, &y| x.max(y));
        if !(m > 0.0 && m.is_finite()) {
            return None;
        }
        let w = (2.0 * m).sqrt();
        let h = 0.5 * p + m;
        let k = 0.5 * q / w;
        quadratic_monic(-w, h + k, &mut ys, &mut n, &mut pairs, &mut np);
        quadratic_monic(w, h - k, &mut ys, &mut n, &mut pairs, &mut np);
    }
    // A complex pair whose real part is a root up to rounding (a touching root in the sense
    // of the isolation, with a wider margin): a near-multiple root, left to the isolation.
    for &y in &pairs[..np] {
        let x = y - s;
        if eval_slice(c, x).0.abs() <= 1e-10 * magnitude(c, x) {
            return None;
        }
    }
    let mut out = [0.0; 4];
    for (o, &y) in out.iter_mut().zip(&ys[..n]) {
        let mut x = y - s;
        let (mut f, mut df) = eval_slice(c, x);
        for _ in 0..2 {
            if f == 0.0 || df == 0.0 {
                break;
            }
            let xn = x - f / df;
            let (fnew, dfn) = eval_slice(c, xn);
            if !(fnew.abs() < f.abs()) {
                break;
            }
            (x, f, df) = (xn, fnew, dfn);
        }
        *o = x;
    }
    let v = &mut out[..n];
    for i in 1..n {
        let mut j = i;
        while j > 0 && v[j - 1] > v[j] {
            v.swap(j - 1, j);
            j -= 1;
        }
    }
    // Two roots that (nearly) coincide: a near-multiple root, where the factorisation can
    // lose a neighbour; left to the isolation.
    if v.windows(2).any(|w| w[1] - w[0] <= 1e-6 * (1.0 + w[0].abs())) {
        return None;
    }
    Some((out, n))
}

/// Fujiwara's bound: every complex root satisfies
/// `|x| <= 2 max(|c_{n-1}/c_n|, |c_{n-2}/c_n|^{1/2}, ..., |c_0/(2 c_n)|^{1/n})`;
/// much tighter than [`cauchy_bound`] when the coefficients are large.
pub fn fujiwara_bound(c: &[f64]) -> f64 {
    let c = trim(c);
    let n = c.len();
    if n < 2 {
        return 0.0;
    }
    let deg = n - 1;
    let lead = c[deg];
    let mut m = 0.0_f64;
    for k in 1..=deg {
        let mut r = (c[deg - k] / lead).abs();
        if k == deg {
            r /= 2.0;
        }
        let root = match k {
            1 => r,
            2 => r.sqrt(),
            3 => r.cbrt(),
            4 => r.sqrt().sqrt(),
            _ => r.powf(1.0 / k as f64),
        };
        m = m.max(root);
    }
    2.0 * m
}

/// The original allocation-based version of [`real_roots`] (any degree), kept as the reference
/// the fast fixed-array path is tested against (`tests/velocity_roots.rs`) and as the
/// fallback for degree > 4. Non-finite coefficients give no roots. The zero polynomial gives none.
pub fn real_roots_reference(c: &[f64], lo: f64, hi: f64) -> Vec<f64> {
    let c = trim(c);
    if c.iter().any(|x| !x.is_finite()) || !(lo <= hi) || c.len() < 2 {
        return Vec::new();
    }
    if c.len() == 2 {
        let x = -c[0] / c[1];
        return if x >= lo && x <= hi { vec![x] } else { Vec::new() };
    }
    let d: Vec<f64> = c.iter().enumerate().skip(1).map(|(i, &ci)| ci * i as f64).collect();
    let crit = real_roots_reference(&d, lo, hi);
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
            roots.push(bracketed_reference(c, a, b, fa));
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
fn bracketed_reference(c: &[f64], mut a: f64, mut b: f64, fa: f64) -> f64 {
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
