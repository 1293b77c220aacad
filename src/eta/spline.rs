//! The η³- and η⁴-spline: construction, evaluation, arc length and sampling.

use super::bernstein::{Bezier, Derivatives};
use super::taylor::TwoSidedTaylor;
use super::endpoint::EndpointData;
use crate::error::{check, Error, Result};
use crate::geometry::{wrap_angle, DVec2};
use crate::numeric::arclength::ArcLengthTable;
use crate::path::{Path, PathPoint, PathSamples};

/// Which η-spline: η³ (G³, degree 7, six η) or η⁴ (G⁴, degree 9, eight η).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum EtaOrder {
    /// η³-spline: G³, degree 7, six η parameters.
    Eta3,
    /// η⁴-spline: G⁴, degree 9, eight η parameters (interpolates κ̈ too).
    Eta4,
}

impl EtaOrder {
    /// m: the order of geometric continuity (3 or 4).
    pub fn m(self) -> usize {
        match self {
            EtaOrder::Eta3 => 3,
            EtaOrder::Eta4 => 4,
        }
    }
    /// The polynomial degree 2m + 1.
    pub fn degree(self) -> usize {
        2 * self.m() + 1
    }
    /// The number of η parameters, 2m.
    pub fn eta_len(self) -> usize {
        2 * self.m()
    }
    fn name(self) -> &'static str {
        match self {
            EtaOrder::Eta3 => "η³",
            EtaOrder::Eta4 => "η⁴",
        }
    }
}

/// Largest accepted number of samples in one call: 10⁵ samples take about 0.1 s in Chromium
/// (10⁶ took several seconds, over the ~2 s budget of a call; issue #10).
pub const MAX_SAMPLES: usize = 100_000;

/// Largest accepted size of an η-spline (m): the length of its control polygon, and each end
/// coordinate. It keeps the curvature formulas, which raise |p′| to the 9th power, and the
/// arc-length integrand finite (|p′| ≤ 9·size ⇒ |p′|⁹ < 10³⁰⁰); a curve of 10³⁰ m is far beyond
/// any vehicle anyway.
pub const MAX_SIZE: f64 = 1e30;

/// A point of an η-spline with everything the spline knows there.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct SplinePoint {
    /// The curve parameter u ∈ [0, 1].
    pub u: f64,
    /// x coordinate (m).
    pub x: f64,
    /// y coordinate (m).
    pub y: f64,
    /// Tangent angle, wrapped to within π of the start heading.
    pub theta: f64,
    /// Signed curvature κ (1/m), positive turning left.
    pub kappa: f64,
    /// Curvature derivative dκ/ds (1/m²).
    pub dkappa: f64,
    /// d²κ/ds² (computed for η⁴-splines; 0 for η³).
    pub ddkappa: f64,
    /// Parametric speed |p′(u)|.
    pub speed: f64,
}

/// Samples of an η-spline uniform in arc length: the path samples plus κ̈ and u.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct EtaSamples {
    /// The samples, uniform in arc length (θ unwrapped).
    pub path: PathSamples,
    /// d²κ/ds² at each sample (1/m³); 0 for η³-splines.
    pub ddkappa: Vec<f64>,
    /// The curve parameter u ∈ [0, 1] of each sample.
    pub u: Vec<f64>,
}

/// An η³- or η⁴-spline (spec ch. 2 §2): the polynomial curve of degree 2m + 1 that
/// interpolates position, heading, κ, κ̇ (and κ̈ for η⁴) at both ends, shaped by η.
#[derive(Debug, Clone, PartialEq)]
pub struct EtaSpline {
    order: EtaOrder,
    start: EndpointData,
    end: EndpointData,
    eta: [f64; 8],
    curve: Bezier,
    local: TwoSidedTaylor,
    table: ArcLengthTable,
}

impl EtaSpline {
    /// An η³-spline. `eta` holds η₁ … η₆, or only η₁, η₂ (the "simplified" spline of the
    /// parking chapter, η₃ … η₆ = 0). `ddkappa` of the end data is ignored.
    pub fn eta3(start: EndpointData, end: EndpointData, eta: &[f64]) -> Result<Self> {
        Self::new(EtaOrder::Eta3, start, end, eta)
    }

    /// An η⁴-spline. `eta` holds η₁ … η₈, or only η₁, η₂ (η₃ … η₈ = 0).
    pub fn eta4(start: EndpointData, end: EndpointData, eta: &[f64]) -> Result<Self> {
        Self::new(EtaOrder::Eta4, start, end, eta)
    }

    /// An η-spline of either order; see [`EtaSpline::eta3`] and [`EtaSpline::eta4`].
    pub fn new(order: EtaOrder, mut start: EndpointData, mut end: EndpointData, eta: &[f64]) -> Result<Self> {
        let m = order.m();
        if order == EtaOrder::Eta3 {
            start.ddkappa = 0.0;
            end.ddkappa = 0.0;
        }
        start.validate("start")?;
        end.validate("end")?;
        for (which, p) in [("start", &start), ("end", &end)] {
            check::named(|| format!("{which}.x"), |n| check::bounded(n, p.x, MAX_SIZE))?;
            check::named(|| format!("{which}.y"), |n| check::bounded(n, p.y, MAX_SIZE))?;
        }
        if eta.len() != 2 && eta.len() != order.eta_len() {
            return Err(Error::invalid(format!(
                "eta must hold {n} values η1 … η{n}, or just η1, η2, for an {} spline (got {})",
                order.name(),
                eta.len(),
                n = order.eta_len()
            )));
        }
        let mut e = [0.0; 8];
        for (i, &v) in eta.iter().enumerate() {
            e[i] = check::named(|| format!("η{}", i + 1), |n| check::finite(n, v))?;
        }
        check::positive("η1", e[0])?;
        check::positive("η2", e[1])?;

        let a = start.derivative_vectors(m, [e[0], e[2], e[4], e[6]]);
        let b = end.derivative_vectors(m, [e[1], e[3], e[5], e[7]]);
        let curve = Bezier::hermite(&a[..=m], &b[..=m]);
        let scale = curve.polygon_length();
        if scale.is_nan() || scale > MAX_SIZE || curve.control_points().iter().any(|p| !p.is_finite()) {
            return Err(Error::invalid(format!(
                "the spline is too large to represent in floating point (its control polygon is {scale:.3e} m long, the limit is {MAX_SIZE:e} m): reduce η, the curvature data or the coordinates",
            )));
        }
        let local = TwoSidedTaylor::new(&a[..=m], &b[..=m]);
        let table = ArcLengthTable::new(&local, scale);
        if table.exhausted() {
            return Err(Error::numerical(format!(
                "the {} spline's arc length could not be computed within the work limit ({} panels): its η are too extreme for its size",
                order.name(),
                crate::numeric::arclength::MAX_PANELS
            )));
        }
        if !table.length().is_finite() {
            return Err(Error::numerical("the spline's arc length could not be computed"));
        }
        let spline = Self { order, start, end, eta: e, curve, local, table };
        spline.verify_ends()?;
        Ok(spline)
    }

    /// The curve must reproduce the end data it was built from (heading, κ, κ̇, and κ̈ for η⁴)
    /// when evaluated in floating point. It does to ~1e-12 for any sensible η, but not when the
    /// end speed η1 or η2 is so small that p′ underflows (η = 5e-324 gives the heading of a
    /// rounded denormal vector) or the derivatives so large that the curvature formulas
    /// overflow: such a spline is an error, never a result with the wrong end data.
    fn verify_ends(&self) -> Result<()> {
        for (which, u, d, eta) in [("start", 0.0, &self.start, self.eta[0]), ("end", 1.0, &self.end, self.eta[1])] {
            let p = self.at_u(u);
            let scale_k = d.kappa.abs().max(1.0);
            let scale_dk = d.dkappa.abs().max(d.kappa * d.kappa).max(1.0);
            let scale_ddk = d.ddkappa.abs().max((d.kappa * d.dkappa).abs()).max(d.kappa.abs().powi(3)).max(1.0);
            let checks = [
                ("heading", wrap_angle(p.theta - d.theta).abs(), 1e-8, true),
                ("curvature", (p.kappa - d.kappa).abs() / scale_k, 1e-8, true),
                ("dκ/ds", (p.dkappa - d.dkappa).abs() / scale_dk, 1e-6, true),
                ("d²κ/ds²", (p.ddkappa - d.ddkappa).abs() / scale_ddk, 1e-5, self.order == EtaOrder::Eta4),
            ];
            for (what, err, tol, applies) in checks {
                if applies && (err.is_nan() || err > tol) {
                    let i = if u == 0.0 { 1 } else { 2 };
                    return Err(Error::numerical(format!(
                        "the {} spline cannot reproduce its {which} {what} in floating point (off by {err:.2e}): η{i} = {eta:e} is too extreme for this geometry; change η",
                        self.order.name()
                    )));
                }
            }
        }
        Ok(())
    }

    /// Which spline this is (η³ or η⁴).
    pub fn order(&self) -> EtaOrder {
        self.order
    }
    /// The data interpolated at u = 0.
    pub fn start(&self) -> &EndpointData {
        &self.start
    }
    /// The data interpolated at u = 1.
    pub fn end(&self) -> &EndpointData {
        &self.end
    }
    /// η₁ … η₂ₘ.
    pub fn eta(&self) -> &[f64] {
        &self.eta[..self.order.eta_len()]
    }
    /// The Bézier (Bernstein) form of the curve.
    pub fn bezier(&self) -> &Bezier {
        &self.curve
    }
    /// Monomial coefficients (α_k, β_k) of p(u) = Σ (α_k, β_k) uᵏ.
    pub fn coefficients(&self) -> Vec<DVec2> {
        self.curve.monomial()
    }
    /// The smallest parametric speed |p′(u)| found; near zero means a cusp or loop, where κ is
    /// unbounded.
    pub fn min_speed(&self) -> f64 {
        self.table.min_speed()
    }
    /// True when |p′(u)| stays clear of zero, so κ is bounded along the curve.
    pub fn is_regular(&self) -> bool {
        self.table.converged() && self.table.min_speed() > 1e-9 * self.curve.polygon_length()
    }

    /// Remarks for a person: the curve is not regular (its parametric speed nearly vanishes).
    pub fn warnings(&self) -> Vec<String> {
        if self.is_regular() {
            return Vec::new();
        }
        vec!["the curve is not regular: its parametric speed nearly vanishes (a cusp or a loop), so the curvature is unbounded there; change η".to_string()]
    }

    /// Number of panels of the arc-length table (a measure of how hard the curve is to integrate).
    pub fn arc_length_panels(&self) -> usize {
        self.table.panels()
    }

    /// p(u) and its derivatives with respect to u up to the 4th.
    pub fn derivatives(&self, u: f64) -> Derivatives {
        self.local.eval(u.clamp(0.0, 1.0), 4)
    }

    /// Everything at the curve parameter u ∈ [0, 1].
    pub fn at_u(&self, u: f64) -> SplinePoint {
        let u = if u.is_nan() { 0.0 } else { u.clamp(0.0, 1.0) };
        let order = self.order.m();
        let d = self.local.eval(u, order);
        let (kappa, dkappa, ddkappa) = curvature(&d, order >= 4);
        let raw = d[1].y.atan2(d[1].x);
        SplinePoint {
            u,
            x: d[0].x,
            y: d[0].y,
            theta: self.start.theta + wrap_angle(raw - self.start.theta),
            kappa,
            dkappa,
            ddkappa,
            speed: d[1].length(),
        }
    }

    /// `n` samples (2 ≤ n ≤ [`MAX_SAMPLES`] = 10⁵) uniform in arc length, from the start to the end; the
    /// heading is continuous and starts at the start heading.
    pub fn sample(&self, n: usize) -> Result<EtaSamples> {
        check::count("samples", n, 2, MAX_SAMPLES)?;
        let len = self.length();
        let mut out = EtaSamples {
            path: PathSamples::with_capacity(n),
            ddkappa: Vec::with_capacity(n),
            u: Vec::with_capacity(n),
        };
        let mut hint = 0;
        let mut prev_theta = self.start.theta;
        let (mut prev_u, mut prev_s, mut prev_speed) = (0.0, 0.0, 0.0);
        for i in 0..n {
            let s = if i + 1 == n { len } else { len * i as f64 / (n - 1) as f64 };
            // Newton from the previous sample's u advanced by Δs / |p′|: about two steps.
            let guess = if prev_speed > 0.0 { prev_u + (s - prev_s) / prev_speed } else { -1.0 };
            let (u, k) = self.table.u_of_s_near(s, hint, guess);
            hint = k;
            let p = self.at_u(u);
            (prev_u, prev_s, prev_speed) = (u, s, p.speed);
            let theta = prev_theta + wrap_angle(p.theta - prev_theta);
            prev_theta = theta;
            out.path.push(PathPoint { s, x: p.x, y: p.y, theta, kappa: p.kappa, dkappa: p.dkappa });
            out.ddkappa.push(p.ddkappa);
            out.u.push(u);
        }
        Ok(out)
    }

    /// The curve parameter at arc length `s`.
    pub fn u_at(&self, s: f64) -> f64 {
        self.table.u_of_s(s, 0).0
    }

    /// Arc length from the start to the curve parameter `u`.
    pub fn s_at(&self, u: f64) -> f64 {
        self.table.s_of_u(u)
    }
}

impl Path for EtaSpline {
    fn length(&self) -> f64 {
        self.table.length()
    }
    fn point_at(&self, s: f64) -> PathPoint {
        let s = if s.is_nan() { 0.0 } else { s.clamp(0.0, self.length()) };
        let p = self.at_u(self.u_at(s));
        PathPoint { s, x: p.x, y: p.y, theta: p.theta, kappa: p.kappa, dkappa: p.dkappa }
    }
    fn sample_uniform(&self, n: usize) -> PathSamples {
        self.sample(n.clamp(2, MAX_SAMPLES)).map(|s| s.path).unwrap_or_default()
    }
}

/// κ, κ̇ = dκ/ds and (if `second`) κ̈ = d²κ/ds² from the parametric derivatives (spec §1.3,
/// with the corrected D^{9/2} of (2.35)). Where |p′| vanishes the squared speed is clamped to
/// the smallest normal float, so the values are huge but finite.
pub fn curvature(d: &Derivatives, second: bool) -> (f64, f64, f64) {
    let (d1, d2, d3, d4) = (d[1], d[2], d[3], d[4]);
    let dd = d1.length_squared().max(f64::MIN_POSITIVE);
    let n = d1.perp_dot(d2);
    let dn = d1.perp_dot(d3);
    let p = d1.dot(d2);
    let sq = dd.sqrt();
    let kappa = n / (dd * sq);
    let dkappa = (dn * dd - 3.0 * n * p) / (dd * dd * dd);
    let ddkappa = if second {
        let ddn = d1.perp_dot(d4) + d2.perp_dot(d3);
        let dp = d2.length_squared() + d1.dot(d3);
        (ddn * dd * dd - 7.0 * dn * p * dd - 3.0 * n * dp * dd + 18.0 * n * p * p) / (dd.powi(4) * sq)
    } else {
        0.0
    };
    (finite_or_zero(kappa), finite_or_zero(dkappa), finite_or_zero(ddkappa))
}

fn finite_or_zero(v: f64) -> f64 {
    if v.is_finite() {
        v
    } else {
        0.0
    }
}
