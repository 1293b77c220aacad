//! The reference trajectory γ0 (spec §5.1, §6.4): a closed uniform periodic quintic B-spline
//! through user control points, re-parametrised to constant speed, or a circle. Both give the
//! jet `[γ0, γ̇0, γ̈0, γ⃛0]` at any time t.
//!
//! The spline's parameter u = j + τ, τ ∈ [0, 1), uses control points P_j … P_{j+5} (indices
//! mod M) with the matrix M5 of §6.4; the run starts at u = 0. Arc length s(u) is tabulated
//! with 8-point Gauss–Legendre on 32 sub-intervals per segment; s(u) = V t mod L is inverted by
//! Newton steps on the *exact* s(u) (table knot plus Gauss–Legendre on the remainder), which is
//! what §5.1 asks for: with an interpolated inverse, position and derivatives disagree by
//! ~1e-5 and zero-noise tracking drifts.

use crate::error::{check, Error, Result};
use crate::geometry::DVec2;
use crate::numeric::quadrature::gauss_legendre_8;

/// Position and its first three time derivatives.
pub type Jet = [DVec2; 4];

/// The largest number of control points accepted.
pub const MAX_POINTS: usize = 256;
/// The smallest number of control points of the closed quintic spline.
pub const MIN_POINTS: usize = 6;
/// Largest coordinate / radius / speed magnitude accepted.
pub const MAX_COORD: f64 = 1e5;
const SUB: usize = 32;

/// The quintic uniform B-spline basis in power form, 120 × M5 of spec §6.4 (row i: coefficient
/// of τ^i, column: control point j … j+5).
const M5: [[f64; 6]; 6] = [
    [1.0, 26.0, 66.0, 26.0, 1.0, 0.0],
    [-5.0, -50.0, 0.0, 50.0, 5.0, 0.0],
    [10.0, 20.0, -60.0, 20.0, 10.0, 0.0],
    [-10.0, 20.0, 0.0, -20.0, 10.0, 0.0],
    [5.0, -20.0, 30.0, -20.0, 5.0, 0.0],
    [-1.0, 5.0, -10.0, 10.0, -5.0, 1.0],
];

/// A closed, constant-speed reference.
#[derive(Debug, Clone)]
pub enum Reference {
    /// γ0 = c + R (cos wt, sin wt), w = V/R: counter-clockwise from the point at angle 0.
    Circle {
        /// Centre.
        center: DVec2,
        /// Radius (> 0).
        radius: f64,
        /// Speed V (> 0).
        speed: f64,
    },
    /// The periodic quintic spline, re-parametrised by arc length.
    Spline(SplineReference),
}

/// A uniform periodic quintic B-spline p(u), u ∈ [0, M), with its arc-length table.
#[derive(Debug, Clone)]
pub struct SplineReference {
    /// Power-basis coefficients of each segment: p(j + τ) = Σ coef[j][i] τ^i.
    coef: Vec<[DVec2; 6]>,
    /// s at u = k / SUB, k = 0 … M·SUB.
    knots: Vec<f64>,
    speed: f64,
    length: f64,
    max_curvature: f64,
}

impl SplineReference {
    /// Build from control points (M ≥ 6) and the constant speed V > 0.
    pub fn new(points: &[[f64; 2]], speed: f64) -> Result<Self> {
        check::count("reference.points (number of control points)", points.len(), MIN_POINTS, MAX_POINTS)?;
        for (i, p) in points.iter().enumerate() {
            check::named(|| format!("reference.points[{i}][0]"), |n| check::bounded(n, p[0], MAX_COORD))?;
            check::named(|| format!("reference.points[{i}][1]"), |n| check::bounded(n, p[1], MAX_COORD))?;
        }
        check::positive("reference.speed", speed)?;
        check::bounded("reference.speed", speed, MAX_COORD)?;
        let m = points.len();
        let pts: Vec<DVec2> = points.iter().map(|p| DVec2::new(p[0], p[1])).collect();
        let coef: Vec<[DVec2; 6]> = (0..m)
            .map(|j| {
                let mut c = [DVec2::ZERO; 6];
                for (i, row) in M5.iter().enumerate() {
                    for (k, w) in row.iter().enumerate() {
                        c[i] += pts[(j + k) % m] * (*w / 120.0);
                    }
                }
                c
            })
            .collect();
        let scale = pts.iter().fold(0.0f64, |a, p| a.max(p.length())).max(1e-300);
        let mut r = Self { coef, knots: Vec::with_capacity(m * SUB + 1), speed, length: 0.0, max_curvature: 0.0 };
        let mut s = 0.0;
        r.knots.push(0.0);
        let mut min_speed = f64::INFINITY;
        let mut max_k: f64 = 0.0;
        for k in 0..m * SUB {
            let (a, b) = (k as f64 / SUB as f64, (k + 1) as f64 / SUB as f64);
            s += gauss_legendre_8(a, b, |u| r.speed_at(u));
            r.knots.push(s);
            for q in 0..4 {
                let d = r.derivs(a + (b - a) * q as f64 / 4.0);
                let sp = d[1].length();
                min_speed = min_speed.min(sp);
                if sp > 0.0 {
                    max_k = max_k.max(d[1].perp_dot(d[2]).abs() / (sp * sp * sp));
                }
            }
        }
        if min_speed.is_nan() || min_speed <= 1e-9 * scale {
            return Err(Error::invalid(
                "reference.points: the spline through these control points has a cusp or a point where it stops (zero parametric speed); move the control points apart",
            ));
        }
        r.length = s;
        r.max_curvature = max_k;
        Ok(r)
    }

    /// `[p, p′, p″, p‴]` at parameter u (wrapped to [0, M)).
    fn derivs(&self, u: f64) -> [DVec2; 4] {
        let m = self.coef.len();
        let u = u.rem_euclid(m as f64);
        let j = (u.floor() as usize).min(m - 1);
        let t = u - j as f64;
        let c = &self.coef[j];
        let p = ((((c[5] * t + c[4]) * t + c[3]) * t + c[2]) * t + c[1]) * t + c[0];
        let d1 = (((c[5] * (5.0 * t) + c[4] * 4.0) * t + c[3] * 3.0) * t + c[2] * 2.0) * t + c[1];
        let d2 = ((c[5] * (20.0 * t) + c[4] * 12.0) * t + c[3] * 6.0) * t + c[2] * 2.0;
        let d3 = (c[5] * (60.0 * t) + c[4] * 24.0) * t + c[3] * 6.0;
        [p, d1, d2, d3]
    }

    /// |p′(u)| alone (the arc-length integrand: the hot path of [`Self::locate`]).
    fn speed_at(&self, u: f64) -> f64 {
        let m = self.coef.len();
        let u = u.rem_euclid(m as f64);
        let j = (u.floor() as usize).min(m - 1);
        let t = u - j as f64;
        let c = &self.coef[j];
        ((((c[5] * (5.0 * t) + c[4] * 4.0) * t + c[3] * 3.0) * t + c[2] * 2.0) * t + c[1]).length()
    }

    /// The parameter u with s(u) = s, s ∈ [0, L), by Newton steps on the exact arc length.
    /// Newton converges quadratically from the linear guess (error ~1e-3): once a step is
    /// below 1e-9 the next error is ~1e-18, so that step is the last.
    fn locate(&self, s: f64) -> f64 {
        let n = self.knots.len() - 1;
        let k = match self.knots.binary_search_by(|x| x.total_cmp(&s)) {
            Ok(i) => i.min(n - 1),
            Err(i) => i.saturating_sub(1).min(n - 1),
        };
        let (s0, s1) = (self.knots[k], self.knots[k + 1]);
        let u0 = k as f64 / SUB as f64;
        let h = 1.0 / SUB as f64;
        let mut u = u0 + h * ((s - s0) / (s1 - s0)).clamp(0.0, 1.0);
        for _ in 0..8 {
            let f = s0 + gauss_legendre_8(u0, u, |w| self.speed_at(w)) - s;
            let step = f / self.speed_at(u);
            u = (u - step).clamp(u0, u0 + h);
            if step.abs() < 1e-9 {
                break;
            }
        }
        u
    }

    /// Lap length L.
    pub fn length(&self) -> f64 {
        self.length
    }
}

impl Reference {
    /// The constant speed V.
    pub fn speed(&self) -> f64 {
        match self {
            Reference::Circle { speed, .. } => *speed,
            Reference::Spline(s) => s.speed,
        }
    }

    /// The length of one lap.
    pub fn lap_length(&self) -> f64 {
        match self {
            Reference::Circle { radius, .. } => std::f64::consts::TAU * radius,
            Reference::Spline(s) => s.length,
        }
    }

    /// A_M = sup ‖γ̈0‖ = V² max|κ| (for the spline: max over 128 samples per segment, so a
    /// slight under-estimate, ~1e-4 relative).
    pub fn accel_bound(&self) -> f64 {
        match self {
            Reference::Circle { radius, speed, .. } => speed * speed / radius,
            Reference::Spline(s) => s.speed * s.speed * s.max_curvature,
        }
    }

    /// The jet `[γ0, γ̇0, γ̈0, γ⃛0]` at time t (spec §5.1).
    pub fn jet(&self, t: f64) -> Jet {
        match self {
            Reference::Circle { center, radius, speed } => {
                let w = speed / radius;
                let (s, c) = (w * t).sin_cos();
                let e = DVec2::new(c, s);
                let n = DVec2::new(-s, c);
                [*center + *radius * e, (radius * w) * n, (-radius * w * w) * e, (-radius * w * w * w) * n]
            }
            Reference::Spline(sp) => {
                let s = (sp.speed * t).rem_euclid(sp.length);
                let u = sp.locate(s);
                let [p, d1, d2, d3] = sp.derivs(u);
                let a = d1.dot(d1);
                let b = d1.dot(d2);
                let c = d2.dot(d2) + d1.dot(d3);
                let g = 1.0 / a.sqrt();
                let g3 = g * g * g;
                let g1 = -b * g3;
                let g2 = -c * g3 + 3.0 * b * b * g3 * g * g;
                let v = sp.speed;
                let du = v * g;
                let ddu = v * v * g * g1;
                let dddu = v * v * v * g * (g1 * g1 + g * g2);
                [p, d1 * du, d2 * (du * du) + d1 * ddu, d3 * (du * du * du) + d2 * (3.0 * du * ddu) + d1 * dddu]
            }
        }
    }
}
