//! The forward path Γf (spec §4.4 step 3, thesis (3.12)–(3.13)): the curve traced by the
//! front wheel when the rear axle follows Γ,
//!
//! ```text
//! p_f(u) = p(u) + l τ(u),   τ = p′ / ‖p′‖
//! p_f′(u) = ‖p′‖ (τ + l κ n)   ⇒   ‖p_f′(u)‖ = ‖p′(u)‖ √(1 + l² κ(u)²)
//! ```
//!
//! so Γf is regular wherever Γ is, and its tangent leads Γ's by `atan(l κ)` = δ. Its arc length
//! `S_f(u)` (the distance the driven wheel covers, i.e. the `s` of the velocity plan) is tabulated
//! with the shared adaptive table of [`crate::numeric::arclength`], which also inverts it.

use crate::eta::{curvature, EtaSpline};
use crate::geometry::DVec2;
use crate::numeric::arclength::{ArcLengthTable, ParametricSpeed};

/// Γf of a rear path and a wheelbase, with its arc-length table.
#[derive(Debug, Clone, PartialEq)]
pub struct ForwardPath {
    wheelbase: f64,
    table: ArcLengthTable,
}

/// ‖p_f′(u)‖ and its derivative, for the arc-length table. The table evaluates the integrand
/// thousands of times, so p′, p″, p‴ come from the monomial coefficients of the rear curve
/// expanded about u = 0 (for u ≤ ½) and about u = 1 (for u > ½), by Horner, rather than from
/// the spline's general derivative evaluation; positions and curvature for output still come
/// from the spline.
struct Speed {
    l: f64,
    degree: usize,
    /// Coefficients of p about u = 0 and about u = 1 (in powers of u − 1).
    c0: [DVec2; 10],
    c1: [DVec2; 10],
}

impl Speed {
    fn new(rear: &EtaSpline, l: f64) -> Self {
        let m = rear.coefficients();
        let degree = m.len() - 1;
        let mut c0 = [DVec2::ZERO; 10];
        let mut c1 = [DVec2::ZERO; 10];
        c0[..m.len()].copy_from_slice(&m);
        // Taylor shift to u = 1: b_k = Σ_{j ≥ k} C(j, k) c_j.
        for (k, b) in c1.iter_mut().enumerate().take(degree + 1) {
            let mut binom = 1.0; // C(k, k)
            for (j, mj) in m.iter().enumerate().skip(k) {
                *b += binom * *mj;
                binom = binom * (j + 1) as f64 / (j + 1 - k) as f64;
            }
        }
        Self { l, degree, c0, c1 }
    }

    /// p′, p″, p‴ at u.
    #[inline]
    fn derivs(&self, u: f64) -> (DVec2, DVec2, DVec2) {
        let (x, c) = if u <= 0.5 { (u, &self.c0) } else { (u - 1.0, &self.c1) };
        let n = self.degree;
        let (mut d1, mut d2, mut d3) = (DVec2::ZERO, DVec2::ZERO, DVec2::ZERO);
        for k in (1..=n).rev() {
            let kf = k as f64;
            d1 = d1 * x + c[k] * kf;
            if k >= 2 {
                d2 = d2 * x + c[k] * (kf * (kf - 1.0));
            }
            if k >= 3 {
                d3 = d3 * x + c[k] * (kf * (kf - 1.0) * (kf - 2.0));
            }
        }
        (d1, d2, d3)
    }
}

impl ParametricSpeed for Speed {
    fn speed_and_rate(&self, u: f64) -> (f64, f64) {
        let (d1, d2, d3) = self.derivs(u);
        let d = [DVec2::ZERO, d1, d2, d3, DVec2::ZERO];
        let (kappa, dkappa, _) = curvature(&d, false);
        let sp = d1.length();
        let w = (1.0 + self.l * self.l * kappa * kappa).sqrt();
        // d‖p′‖/du = ⟨p′, p″⟩/‖p′‖ and dκ/du = κ̇ ‖p′‖.
        let dsp = if sp > 0.0 { d1.dot(d2) / sp } else { 0.0 };
        let rate = dsp * w + sp * self.l * self.l * kappa * dkappa * sp / w;
        (sp * w, rate)
    }

    #[inline]
    fn speed(&self, u: f64) -> f64 {
        let (d1, d2, _) = self.derivs(u);
        let dd = d1.length_squared().max(f64::MIN_POSITIVE);
        // l κ ‖p′‖ = l (p′ × p″) / ‖p′‖²
        let lk_sp = self.l * d1.perp_dot(d2) / dd;
        (dd + lk_sp * lk_sp).sqrt()
    }
}

impl ForwardPath {
    /// Γf for the rear path `rear` and wheelbase `wheelbase` (> 0, validated by the caller).
    pub fn new(rear: &EtaSpline, wheelbase: f64) -> Self {
        let scale = rear.bezier().polygon_length() + wheelbase;
        let table = ArcLengthTable::new(&Speed::new(rear, wheelbase), scale);
        Self { wheelbase, table }
    }

    /// Length sf of Γf (m): the distance the front wheel travels.
    pub fn length(&self) -> f64 {
        self.table.length()
    }

    /// Whether the arc-length table met its accuracy target everywhere.
    pub fn converged(&self) -> bool {
        self.table.converged()
    }

    /// Number of panels of the arc-length table.
    pub fn panels(&self) -> usize {
        self.table.panels()
    }

    /// The curve parameter u at forward arc length `s`; `hint` as in
    /// [`ArcLengthTable::u_of_s`] (pass 0 when not marching).
    pub fn u_at(&self, s: f64, hint: usize) -> (f64, usize) {
        self.table.u_of_s(s, hint)
    }

    /// Forward arc length at the curve parameter u.
    pub fn s_at(&self, u: f64) -> f64 {
        self.table.s_of_u(u)
    }

    /// The front-wheel position p(u) + l τ(u) and the heading of Γf there, given the rear
    /// derivatives at u.
    pub fn point(&self, rear: &EtaSpline, u: f64) -> (DVec2, f64) {
        let d = rear.derivatives(u);
        let tau = d[1].normalize_or_zero();
        let (kappa, _, _) = curvature(&d, false);
        let rear_heading = tau.y.atan2(tau.x);
        (d[0] + self.wheelbase * tau, rear_heading + (self.wheelbase * kappa).atan())
    }

    /// ‖p_f′(u)‖ computed directly from p_f′ = p′ + l dτ/du (no use of the identity), for checks.
    pub fn speed_direct(&self, rear: &EtaSpline, u: f64) -> f64 {
        let d = rear.derivatives(u);
        let sp = d[1].length();
        // dτ/du = (p″ − ⟨p″, τ⟩ τ) / ‖p′‖.
        let tau = d[1] / sp;
        let dtau = (d[2] - d[2].dot(tau) * tau) / sp;
        (d[1] + self.wheelbase * dtau).length()
    }
}
