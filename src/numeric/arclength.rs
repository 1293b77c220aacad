//! Arc-length reparametrisation of a regular parametric curve p(u), u ∈ [0, 1].
//!
//! The table splits [0, 1] adaptively into panels. On each panel the arc length s(u) is known
//! at the ends to quadrature accuracy (8-point Gauss–Legendre, checked by halving), and in
//! between it is represented by the quintic Hermite interpolant of s, s′ = |p′| and
//! s″ = ⟨p′, p″⟩ / |p′| at the panel ends. A panel is split until the quadrature agrees with
//! a finer computation to `1e-12` of the curve's size (so the length is
//! that accurate) and the interpolant to `1e-10` (so samples placed by arc length are within
//! 10⁻¹⁰ of the curve's size of their target; tightening this to 1e-12 doubles the panels and
//! the build time for no visible gain). Inverting s(u)
//! is then a safeguarded Newton iteration on one quintic, which is what makes sampling at
//! uniform arc length cheap enough to run on every pointer move.
//!
//! **Work limit.** A curve whose speed cannot be integrated to the target anywhere (rounding
//! noise at extreme scales, a speed that overflows) would be split to the full depth on every
//! panel: 8·2²⁴ panels, seconds and gigabytes. The table stops splitting after
//! [`MAX_PANELS`] panels and reports it ([`ArcLengthTable::exhausted`]); callers turn that into
//! an error. Regular curves need a few dozen panels, a cusp costs about 2·24 more.

use super::quadrature::gauss_legendre_8;
use crate::geometry::DVec2;

/// What a curve must provide: the first and second derivative at `u`.
pub trait ParametricSpeed {
    /// `(|p′(u)|, ⟨p′(u), p″(u)⟩ / |p′(u)|)`, i.e. ds/du and d²s/du².
    fn speed_and_rate(&self, u: f64) -> (f64, f64);
    /// `|p′(u)|` alone (called most often; implement it cheaply).
    fn speed(&self, u: f64) -> f64 {
        self.speed_and_rate(u).0
    }
}

/// `(|p′|, ⟨p′, p″⟩ / |p′|)` from the first two derivatives, for [`ParametricSpeed::speed_and_rate`]
/// (at a singular point, |p″| stands in for the rate).
pub fn speed_and_rate_of(d1: DVec2, d2: DVec2) -> (f64, f64) {
    let sp = d1.length();
    (sp, if sp > 0.0 { d1.dot(d2) / sp } else { d2.length() })
}

/// Panels of s(u); see the module documentation.
#[derive(Debug, Clone, PartialEq)]
pub struct ArcLengthTable {
    /// Panel boundaries in u, from 0 to 1.
    u: Vec<f64>,
    /// Quintic coefficients of s on each panel in the local variable t = (u − u_k)/(u_{k+1} − u_k).
    coef: Vec<[f64; 6]>,
    /// The smallest parametric speed seen while building (0 means the curve is not regular).
    min_speed: f64,
    /// True when the accuracy target was met on every panel.
    converged: bool,
    /// True when the table stopped splitting at [`MAX_PANELS`] panels.
    exhausted: bool,
}

const MAX_DEPTH: u32 = 24;
/// Most panels one table builds (about 3.7 MB and 2.6 million speed evaluations). Past it the
/// remaining panels are accepted unsplit and the table is marked [`ArcLengthTable::exhausted`].
pub const MAX_PANELS: usize = 1 << 16;
const INITIAL_PANELS: usize = 8;

#[derive(Clone, Copy)]
struct Tolerance {
    quadrature: f64,
    interpolant: f64,
}

#[derive(Clone, Copy)]
struct Knot {
    u: f64,
    s: f64,
    ds: f64,
    dds: f64,
}

impl ArcLengthTable {
    /// Build the table for a curve whose size (e.g. control-polygon length) is `scale`.
    pub fn new<C: ParametricSpeed + ?Sized>(curve: &C, scale: f64) -> Self {
        let scale = scale.max(f64::MIN_POSITIVE);
        let tol = Tolerance { quadrature: 1e-12 * scale, interpolant: 1e-10 * scale };
        let mut table = Self { u: vec![0.0], coef: Vec::new(), min_speed: f64::INFINITY, converged: true, exhausted: false };
        let knot = |u: f64, s: f64| {
            let (ds, dds) = curve.speed_and_rate(u);
            Knot { u, s, ds, dds }
        };
        let mut left = knot(0.0, 0.0);
        table.min_speed = left.ds;
        for i in 1..=INITIAL_PANELS {
            let ub = i as f64 / INITIAL_PANELS as f64;
            let whole = gauss_legendre_8(left.u, ub, |u| curve.speed(u));
            left = table.refine(curve, left, ub, whole, tol, 0, &knot);
        }
        table
    }

    /// Add the panels covering [left.u, ub] and return the knot at ub; `whole` is the
    /// Gauss–Legendre estimate over [left.u, ub] (computed by the caller, reused here).
    #[allow(clippy::too_many_arguments)]
    fn refine<C: ParametricSpeed + ?Sized>(
        &mut self,
        curve: &C,
        left: Knot,
        ub: f64,
        whole: f64,
        tol: Tolerance,
        depth: u32,
        knot: &impl Fn(f64, f64) -> Knot,
    ) -> Knot {
        let speed = |u: f64| curve.speed(u);
        let um = 0.5 * (left.u + ub);
        let first = gauss_legendre_8(left.u, um, speed);
        let second = gauss_legendre_8(um, ub, speed);
        let right = knot(ub, left.s + first + second);
        let mid = knot(um, left.s + first);
        self.min_speed = self.min_speed.min(right.ds).min(mid.ds);
        let coef = hermite5(left, right);
        let predicted_mid = eval5(&coef, 0.5);
        let quad_ok = (whole - (first + second)).abs() <= tol.quadrature;
        let interp_ok = (predicted_mid - mid.s).abs() <= tol.interpolant;
        let budget_left = self.coef.len() < MAX_PANELS;
        if !budget_left {
            self.exhausted = true;
        }
        if (quad_ok && interp_ok) || depth >= MAX_DEPTH || !budget_left {
            if !(quad_ok && interp_ok) {
                self.converged = false;
            }
            self.u.push(ub);
            self.coef.push(coef);
            return right;
        }
        let mid = self.refine(curve, left, um, first, tol, depth + 1, knot);
        self.refine(curve, mid, ub, second, tol, depth + 1, knot)
    }

    /// Total arc length.
    pub fn length(&self) -> f64 {
        self.coef.last().map_or(0.0, |c| c.iter().sum())
    }

    /// The smallest parametric speed |p′| met while building the table.
    pub fn min_speed(&self) -> f64 {
        self.min_speed
    }

    /// Whether every panel met the accuracy target (false only for curves that are not
    /// regular, where |p′| vanishes).
    pub fn converged(&self) -> bool {
        self.converged
    }

    /// Whether the table stopped splitting at [`MAX_PANELS`] panels (its length is then not
    /// to be trusted).
    pub fn exhausted(&self) -> bool {
        self.exhausted
    }

    /// Number of panels.
    pub fn panels(&self) -> usize {
        self.coef.len()
    }

    /// s(u).
    pub fn s_of_u(&self, u: f64) -> f64 {
        let u = u.clamp(0.0, 1.0);
        let k = self.panel_of_u(u);
        let (a, b) = (self.u[k], self.u[k + 1]);
        eval5(&self.coef[k], (u - a) / (b - a))
    }

    fn panel_of_u(&self, u: f64) -> usize {
        let k = self.u.partition_point(|&x| x <= u);
        k.saturating_sub(1).min(self.coef.len() - 1)
    }

    /// The panel containing arc length `s`, searching forward from `hint`.
    fn panel_of_s(&self, s: f64, hint: usize) -> usize {
        let mut k = hint.min(self.coef.len() - 1);
        // Walk back if needed (rare), then forward.
        while k > 0 && self.coef[k][0] > s {
            k -= 1;
        }
        while k + 1 < self.coef.len() && self.coef[k + 1][0] <= s {
            k += 1;
        }
        k
    }

    /// u(s), with `hint` the panel index of a nearby earlier query (0 if none). Returns
    /// `(u, panel)`; pass the panel back as the next hint when marching forward.
    pub fn u_of_s(&self, s: f64, hint: usize) -> (f64, usize) {
        self.invert(s, hint, None)
    }

    /// As [`u_of_s`](Self::u_of_s), starting Newton's iteration from `guess` (e.g. the previous
    /// sample's u plus Δs / |p′|), which saves most iterations when marching along the curve.
    pub fn u_of_s_near(&self, s: f64, hint: usize, guess: f64) -> (f64, usize) {
        self.invert(s, hint, Some(guess))
    }

    /// u(s) on its panel, Newton's iteration started from `guess` in u when given.
    fn invert(&self, s: f64, hint: usize, guess: Option<f64>) -> (f64, usize) {
        if s <= 0.0 {
            return (0.0, 0);
        }
        if s >= self.length() {
            return (1.0, self.coef.len() - 1);
        }
        let k = self.panel_of_s(s, hint);
        let (a, b) = (self.u[k], self.u[k + 1]);
        let t = solve_monotone5(&self.coef[k], s, guess.map(|g| (g - a) / (b - a)));
        (a + t * (b - a), k)
    }
}

/// Quintic Hermite interpolant of s on [left.u, right.u], in t ∈ [0, 1].
fn hermite5(l: Knot, r: Knot) -> [f64; 6] {
    let h = r.u - l.u;
    let c0 = l.s;
    let c1 = h * l.ds;
    let c2 = 0.5 * h * h * l.dds;
    let a = r.s - c0 - c1 - c2;
    let b = h * r.ds - c1 - 2.0 * c2;
    let c = h * h * r.dds - 2.0 * c2;
    let c3 = 10.0 * a - 4.0 * b + 0.5 * c;
    let c4 = -15.0 * a + 7.0 * b - c;
    let c5 = 6.0 * a - 3.0 * b + 0.5 * c;
    [c0, c1, c2, c3, c4, c5]
}

#[inline]
fn eval5(c: &[f64; 6], t: f64) -> f64 {
    ((((c[5] * t + c[4]) * t + c[3]) * t + c[2]) * t + c[1]) * t + c[0]
}

#[inline]
fn deriv5(c: &[f64; 6], t: f64) -> f64 {
    (((5.0 * c[5] * t + 4.0 * c[4]) * t + 3.0 * c[3]) * t + 2.0 * c[2]) * t + c[1]
}

/// Solve eval5(c, t) = target for t ∈ [0, 1], where eval5(c, 0) ≤ target ≤ eval5(c, 1):
/// Newton's method kept inside a bisection bracket.
fn solve_monotone5(c: &[f64; 6], target: f64, guess: Option<f64>) -> f64 {
    let (mut lo, mut hi) = (0.0_f64, 1.0_f64);
    let total = eval5(c, 1.0) - c[0];
    let mut t = match guess {
        Some(g) if (0.0..=1.0).contains(&g) => g,
        _ if total > 0.0 => ((target - c[0]) / total).clamp(0.0, 1.0),
        _ => 0.5,
    };
    for _ in 0..100 {
        let f = eval5(c, t) - target;
        if f.abs() <= 2.0 * f64::EPSILON * target.abs() {
            return t; // s(t) equals the target to rounding
        }
        if f > 0.0 {
            hi = t;
        } else {
            lo = t;
        }
        let d = deriv5(c, t);
        // A Newton step, kept inside the bracket [lo, hi] (inclusive: a converged step may
        // land exactly on an end); otherwise bisect.
        let mut next = if d > 0.0 { t - f / d } else { f64::NAN };
        if !(next >= lo && next <= hi) {
            next = 0.5 * (lo + hi);
        }
        if (next - t).abs() <= 4.0 * f64::EPSILON || hi - lo <= 4.0 * f64::EPSILON {
            return next;
        }
        t = next;
    }
    t
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A unit circle traversed with non-uniform speed: p(u) = (cos φ, sin φ), φ = 2π(u + 0.3u²)/1.3.
    struct Warped;
    impl ParametricSpeed for Warped {
        fn speed_and_rate(&self, u: f64) -> (f64, f64) {
            let k = 2.0 * std::f64::consts::PI / 1.3;
            (k * (1.0 + 0.6 * u), k * 0.6)
        }
    }

    #[test]
    fn warped_circle() {
        let t = ArcLengthTable::new(&Warped, 7.0);
        assert!(t.converged());
        let two_pi = 2.0 * std::f64::consts::PI;
        assert!((t.length() - two_pi).abs() < 1e-12, "{}", t.length());
        let mut hint = 0;
        for i in 0..=100 {
            let s = two_pi * i as f64 / 100.0;
            let (u, k) = t.u_of_s(s, hint);
            hint = k;
            let exact = two_pi * (u + 0.3 * u * u) / 1.3;
            assert!((exact - s).abs() < 1e-11, "s = {s}: got {exact}");
            assert!((t.s_of_u(u) - s).abs() < 1e-11);
        }
    }
}
