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

/// ‖p_f′(u)‖ and its derivative, from the rear spline's derivatives.
struct Speed<'a> {
    rear: &'a EtaSpline,
    l: f64,
}

impl ParametricSpeed for Speed<'_> {
    fn speed_and_rate(&self, u: f64) -> (f64, f64) {
        let d = self.rear.derivatives(u);
        let (kappa, dkappa, _) = curvature(&d, false);
        let sp = d[1].length();
        let w = (1.0 + self.l * self.l * kappa * kappa).sqrt();
        // d‖p′‖/du = ⟨p′, p″⟩/‖p′‖ and dκ/du = κ̇ ‖p′‖.
        let dsp = if sp > 0.0 { d[1].dot(d[2]) / sp } else { 0.0 };
        let rate = dsp * w + sp * self.l * self.l * kappa * dkappa * sp / w;
        (sp * w, rate)
    }
}

impl ForwardPath {
    /// Γf for the rear path `rear` and wheelbase `wheelbase` (> 0, validated by the caller).
    pub fn new(rear: &EtaSpline, wheelbase: f64) -> Self {
        let scale = rear.bezier().polygon_length() + wheelbase;
        let table = ArcLengthTable::new(&Speed { rear, l: wheelbase }, scale);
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
