//! Tracks (spec §2.1): a closed, counter-clockwise centre line `c(s)` parametrised by **arc
//! length** (spec §2.3: the Frenet model needs true arc length and the signed curvature κ), and
//! a half-width `w` (the car's lateral offset must satisfy `|n| ≤ w`).
//!
//! * Ellipse `(a cos t, b sin t)`; the thesis' results use `b = 95` (Appendix A), not the 90 of
//!   eq. (2.20) (spec §8.1). Start at `t = 0`: `(a, 0)` heading +Y.
//! * Flower `ρ(t) = 200 − 40 cos 4t` (eq. 2.21 with `sin(4t − π/2) = −cos 4t`), start `(160, 0)`
//!   heading +Y (spec §8.10).
//! * Any closed centre line through points: a periodic cubic spline ([`PeriodicSpline`]), start
//!   at the first point.
//!
//! Curvature is signed, `κ = (x′y″ − y′x″)/|c′|³` (spec §2.1 FIX 1), heading `ψt = atan2(y′, x′)`
//! unwrapped (FIX 3). The arc-length map uses the shared [`ArcLengthTable`].

// Row-by-row matrix assembly and fixed-size state vectors read best with explicit indices.
#![allow(clippy::needless_range_loop)]

use super::spline::{first_self_intersection, PeriodicSpline};
use crate::error::{check, Error, Result};
use crate::numeric::arclength::{ArcLengthTable, ParametricSpeed};
use std::f64::consts::{PI, TAU};

/// Largest half-width (m).
pub const MAX_HALF_WIDTH: f64 = 1000.0;
/// Largest ellipse semi-axis (m).
pub const MAX_AXIS: f64 = 1e4;
/// The tightest bend allowed relative to the half-width: `w·|κ| ≤ BEND_LIMIT` (the inner edge
/// `1 − n κ` of the Frenet frame must stay away from 0).
pub const BEND_LIMIT: f64 = 0.95;

/// The shape of a track's centre line.
#[derive(Debug, Clone, PartialEq)]
pub enum Shape {
    /// `(a cos t, b sin t)`, semi-axes `a` (along x) and `b` (along y), in metres.
    Ellipse {
        /// Semi-axis along x (m).
        a: f64,
        /// Semi-axis along y (m).
        b: f64,
    },
    /// The thesis' flower `ρ = 200 − 40 cos 4t` (m).
    Flower,
    /// A closed counter-clockwise curve through the points (closed implicitly; a last point
    /// equal to the first is dropped).
    Centerline {
        /// x of the points (m).
        x: Vec<f64>,
        /// y of the points (m).
        y: Vec<f64>,
    },
}

impl Shape {
    /// The thesis ellipse 45 × 95 m.
    pub fn thesis_ellipse() -> Self {
        Shape::Ellipse { a: 45.0, b: 95.0 }
    }
}

/// The analytic or spline curve, parameter `t ∈ [0, period)`.
#[derive(Debug, Clone, PartialEq)]
enum Curve {
    Ellipse { a: f64, b: f64 },
    Flower,
    Spline(PeriodicSpline),
}

impl Curve {
    fn period(&self) -> f64 {
        match self {
            Curve::Ellipse { .. } | Curve::Flower => TAU,
            Curve::Spline(s) => s.period(),
        }
    }

    /// `(c, c′, c″)` at parameter `t`.
    fn eval(&self, t: f64) -> [[f64; 2]; 3] {
        match self {
            Curve::Ellipse { a, b } => {
                let (s, c) = t.sin_cos();
                [[a * c, b * s], [-a * s, b * c], [-a * c, -b * s]]
            }
            Curve::Flower => {
                let (s, c) = t.sin_cos();
                let (s4, c4) = (4.0 * t).sin_cos();
                let r = 200.0 - 40.0 * c4;
                let r1 = 160.0 * s4;
                let r2 = 640.0 * c4;
                [
                    [r * c, r * s],
                    [r1 * c - r * s, r1 * s + r * c],
                    [r2 * c - 2.0 * r1 * s - r * c, r2 * s + 2.0 * r1 * c - r * s],
                ]
            }
            Curve::Spline(sp) => sp.eval(t),
        }
    }
}

struct Unit<'a>(&'a Curve);

impl ParametricSpeed for Unit<'_> {
    fn speed_and_rate(&self, u: f64) -> (f64, f64) {
        let per = self.0.period();
        let [_, d1, d2] = self.0.eval(u * per);
        let sp = d1[0].hypot(d1[1]);
        (sp * per, (d1[0] * d2[0] + d1[1] * d2[1]) / sp * per * per)
    }
    fn speed(&self, u: f64) -> f64 {
        let per = self.0.period();
        let [_, d1, _] = self.0.eval(u * per);
        d1[0].hypot(d1[1]) * per
    }
}

/// One point of the centre line at arc length `s`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TrackPoint {
    /// Position (m).
    pub x: f64,
    /// Position (m).
    pub y: f64,
    /// Tangent angle ψt (rad), continuous over laps (increases by 2π per lap).
    pub psi: f64,
    /// Signed curvature κ (1/m), positive turning left.
    pub kappa: f64,
}

impl TrackPoint {
    /// The point at lateral offset `n` (left positive): `c + n·N`, `N = (−sin ψt, cos ψt)`.
    pub fn offset(&self, n: f64) -> [f64; 2] {
        let (s, c) = self.psi.sin_cos();
        [self.x - n * s, self.y + n * c]
    }
}

/// A closed track: centre line by arc length, half-width, curvature range.
#[derive(Debug, Clone)]
pub struct Track {
    curve: Curve,
    table: ArcLengthTable,
    half_width: f64,
    length: f64,
    kappa_min: f64,
    kappa_max: f64,
}

/// Samples per lap used for the curvature range and the geometric checks.
const CHECK_SAMPLES: usize = 4096;

impl Track {
    /// Build and validate a track of the given shape and half-width `w` (m).
    pub fn new(shape: &Shape, half_width: f64) -> Result<Self> {
        check::positive("track half-width", half_width)?;
        check::bounded("track half-width", half_width, MAX_HALF_WIDTH)?;
        let curve = match shape {
            Shape::Ellipse { a, b } => {
                check::positive("track.a", *a)?;
                check::positive("track.b", *b)?;
                check::bounded("track.a", *a, MAX_AXIS)?;
                check::bounded("track.b", *b, MAX_AXIS)?;
                Curve::Ellipse { a: *a, b: *b }
            }
            Shape::Flower => Curve::Flower,
            Shape::Centerline { x, y } => Curve::Spline(PeriodicSpline::new(x, y)?),
        };
        let scale = match &curve {
            Curve::Ellipse { a, b } => a + b,
            Curve::Flower => 400.0,
            Curve::Spline(s) => s.period(),
        };
        let table = ArcLengthTable::new(&Unit(&curve), scale);
        if !table.converged() || !(table.min_speed() > 0.0) {
            return Err(Error::invalid("the centre line is not a regular curve (it has a cusp)"));
        }
        let length = table.length();
        let mut t = Self { curve, table, half_width, length, kappa_min: f64::INFINITY, kappa_max: f64::NEG_INFINITY };
        t.validate()?;
        Ok(t)
    }

    fn validate(&mut self) -> Result<()> {
        let n = match &self.curve {
            Curve::Spline(s) => CHECK_SAMPLES.max(16 * s.points()),
            _ => CHECK_SAMPLES,
        };
        let mut pts = Vec::with_capacity(n);
        let mut turn = 0.0;
        let mut prev_psi: Option<f64> = None;
        let mut tightest = (0.0f64, [0.0, 0.0]);
        for k in 0..n {
            let u = k as f64 / n as f64;
            let [p, d1, d2] = self.curve.eval(u * self.curve.period());
            let sp = d1[0].hypot(d1[1]);
            let kappa = (d1[0] * d2[1] - d1[1] * d2[0]) / (sp * sp * sp);
            self.kappa_min = self.kappa_min.min(kappa);
            self.kappa_max = self.kappa_max.max(kappa);
            if kappa.abs() > tightest.0 {
                tightest = (kappa.abs(), p);
            }
            let psi = d1[1].atan2(d1[0]);
            if let Some(q) = prev_psi {
                turn += wrap(psi - q);
            }
            prev_psi = Some(psi);
            pts.push(p);
        }
        if let Some(q) = prev_psi {
            let [_, d1, _] = self.curve.eval(0.0);
            turn += wrap(d1[1].atan2(d1[0]) - q);
        }
        if let Some(c) = first_self_intersection(&pts) {
            return Err(Error::invalid(format!("the centre line crosses itself near ({:.1}, {:.1})", c[0], c[1])));
        }
        if turn < 0.0 {
            return Err(Error::invalid(
                "the centre line runs clockwise; give its points counter-clockwise (reverse their order)",
            ));
        }
        if !(self.kappa_min.is_finite() && self.kappa_max.is_finite()) {
            return Err(Error::invalid("the centre line's curvature is not finite"));
        }
        if tightest.0 * self.half_width > BEND_LIMIT {
            return Err(Error::invalid(format!(
                "the bend near ({:.1}, {:.1}) has radius {:.2} m, too tight for the half-width {} m (the radius must be at least {:.2} m; widen the bend or narrow the track)",
                tightest.1[0],
                tightest.1[1],
                1.0 / tightest.0,
                self.half_width,
                self.half_width / BEND_LIMIT
            )));
        }
        Ok(())
    }

    /// Length of one lap (m).
    pub fn length(&self) -> f64 {
        self.length
    }

    /// Half-width w (m).
    pub fn half_width(&self) -> f64 {
        self.half_width
    }

    /// Smallest and largest signed curvature over the lap (1/m), from 4096+ samples.
    pub fn curvature_range(&self) -> (f64, f64) {
        (self.kappa_min, self.kappa_max)
    }

    /// The centre line at arc length `s` (any real; laps repeat, ψt continues by 2π per lap).
    pub fn at(&self, s: f64) -> TrackPoint {
        let lap = (s / self.length).floor();
        let sm = (s - lap * self.length).clamp(0.0, self.length);
        let (u, _) = self.table.u_of_s(sm, 0);
        let [p, d1, d2] = self.curve.eval(u * self.curve.period());
        let sp = d1[0].hypot(d1[1]);
        let kappa = (d1[0] * d2[1] - d1[1] * d2[0]) / (sp * sp * sp);
        // The continuous heading: the branch of atan2 nearest to a coarse estimate of the
        // turning since the start of the lap (a simple closed curve turns by 2π per lap).
        let guess = self.psi_start() + self.turn_estimate(u);
        let mut psi = d1[1].atan2(d1[0]);
        psi += TAU * ((guess - psi) / TAU).round();
        TrackPoint { x: p[0], y: p[1], psi: psi + TAU * lap, kappa }
    }

    fn psi_start(&self) -> f64 {
        let [_, d1, _] = self.curve.eval(0.0);
        d1[1].atan2(d1[0])
    }

    /// A coarse estimate of the heading change from the start to parameter fraction `u`
    /// (accurate to well under π, which is all the branch choice needs): the turning of the
    /// polygon through 256 samples per lap.
    fn turn_estimate(&self, u: f64) -> f64 {
        const K: usize = 256;
        let per = self.curve.period();
        let mut acc = 0.0;
        let mut prev = self.psi_start();
        let steps = (u * K as f64).ceil() as usize;
        for k in 1..=steps.max(1) {
            let uk = (k as f64 / K as f64).min(u);
            let [_, d1, _] = self.curve.eval(uk * per);
            let psi = d1[1].atan2(d1[0]);
            acc += wrap(psi - prev);
            prev = psi;
        }
        acc
    }

    /// Samples of the centre line at `s_k = k·h`, k = 0..=count (continuous heading),
    /// computed by marching (cheaper than calling [`at`](Self::at) repeatedly).
    pub fn sample(&self, h: f64, count: usize) -> Vec<TrackPoint> {
        let mut out = Vec::with_capacity(count + 1);
        let per = self.curve.period();
        let mut hint = 0usize;
        let mut prev_psi = self.psi_start();
        let mut prev_u = 0.0;
        for k in 0..=count {
            let s = k as f64 * h;
            let lap = (s / self.length).floor();
            let sm = (s - lap * self.length).clamp(0.0, self.length);
            if sm < prev_u {
                hint = 0;
            }
            let (u, panel) = self.table.u_of_s(sm, hint);
            hint = panel;
            prev_u = sm;
            let [p, d1, d2] = self.curve.eval(u * per);
            let sp = d1[0].hypot(d1[1]);
            let kappa = (d1[0] * d2[1] - d1[1] * d2[0]) / (sp * sp * sp);
            let raw = d1[1].atan2(d1[0]);
            let psi = prev_psi + wrap(raw - prev_psi);
            prev_psi = psi;
            out.push(TrackPoint { x: p[0], y: p[1], psi, kappa });
        }
        out
    }

    /// Signed curvature alone at arc length `s` (the dynamics' hot path).
    pub fn kappa(&self, s: f64) -> f64 {
        let lap = (s / self.length).floor();
        let sm = (s - lap * self.length).clamp(0.0, self.length);
        let (u, _) = self.table.u_of_s(sm, 0);
        let [_, d1, d2] = self.curve.eval(u * self.curve.period());
        let sp = d1[0].hypot(d1[1]);
        (d1[0] * d2[1] - d1[1] * d2[0]) / (sp * sp * sp)
    }
}

/// Wrap an angle to (−π, π].
fn wrap(a: f64) -> f64 {
    let w = (a + PI).rem_euclid(TAU) - PI;
    if w <= -PI {
        w + TAU
    } else {
        w
    }
}
