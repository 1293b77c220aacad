//! The evaluation kernel of the optimiser (indices, constraint violations, collision) and the
//! final dense verification of a maneuver.
//!
//! **Sampling rule (both).** A body point at offset b from the rear axle moves
//! |dc/ds| = |τ + κ b⊥| ≤ 1 + |κ|·|b| per metre of rear-axle travel, and the rear axle moves
//! |p′(u)| ≤ V = n·max‖bₖ₊₁ − bₖ‖ per unit of u (convex hull of the hodograph's control
//! points). With N samples uniform in u and |κ| ≤ κM, no body point moves more than
//! ε = V (1 + κM·r)/(N − 1) between samples (r: the farthest corner), so a body that keeps a
//! separating-axis gap ≥ ε/2 at every sample never touches an obstacle in between. N is
//! chosen from the requested ε; when N hits its cap the achieved ε is used for the margin.

use super::car::Car;
use super::maneuver::PathData;
use crate::collision::{Body, Scene};
use crate::eta::bernstein::Bezier;
use crate::eta::{curvature, EtaSpline};
use crate::geometry::DVec2;
use crate::numeric::quadrature::gauss_legendre_8;

/// Indices and constraint measures of one candidate.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Metrics {
    /// κ_max = max |κ| over the samples of all paths (1/m), spec (2.7).
    pub kappa_max: f64,
    /// κ̇_max = max |dκ/ds| over the samples of all paths (1/m²), spec (2.8).
    pub dkappa_max: f64,
    /// s_tot, the summed arc length of all paths (m, 8-panel Gauss–Legendre), spec (2.9).
    pub length: f64,
    /// Smallest separating-axis gap over the samples (m; < 0: penetration depth).
    pub min_gap: f64,
    /// Obstacle (0-based, as given) at the smallest gap; `None` for the bounds or no obstacle.
    pub gap_obstacle: Option<usize>,
    /// max + mean over samples of (margin − gap)⁺ (m).
    pub collision: f64,
    /// Total number of poses checked.
    pub samples: usize,
    /// Largest body-point displacement between consecutive samples (m).
    pub eps: f64,
}

/// Samples per spline for a body-point step of at most `eps`, capped to `[min_n, max_n]`;
/// returns (N, achieved ε).
pub fn samples_for(bez: &Bezier, car: &Car, eps: f64, min_n: usize, max_n: usize) -> (usize, f64) {
    let c = bez.control_points();
    let n = (c.len() - 1) as f64;
    let v = n * c.windows(2).map(|w| w[0].distance(w[1])).fold(0.0, f64::max);
    let travel = v * (1.0 + car.max_curvature() * car.reach());
    let want = (travel / eps).ceil() as usize + 1;
    let count = want.clamp(min_n, max_n);
    (count, travel / (count - 1) as f64)
}

/// The Bézier form of a path's spline (simplified η³: η₃…η₆ = 0).
pub fn bezier_of(d: &PathData) -> Bezier {
    let a = d.start.derivative_vectors(3, [d.eta[0], 0.0, 0.0, 0.0]);
    let b = d.end.derivative_vectors(3, [d.eta[1], 0.0, 0.0, 0.0]);
    Bezier::hermite(&a[..4], &b[..4])
}

/// Monomial coefficients of p(u) − p(0) for fast Horner evaluation in the optimiser (the
/// verification uses the exact two-sided Taylor evaluation of [`EtaSpline`]).
struct Horner {
    origin: DVec2,
    c: [DVec2; 8],
}

impl Horner {
    fn new(bez: &Bezier) -> Self {
        let m = bez.monomial();
        let mut c = [DVec2::ZERO; 8];
        for (k, v) in m.iter().enumerate().skip(1).take(7) {
            c[k] = *v;
        }
        Self { origin: bez.control_points()[0], c }
    }
    /// p and its first three u-derivatives.
    #[inline]
    fn eval(&self, u: f64) -> [DVec2; 5] {
        let mut d = [DVec2::ZERO; 4];
        for i in (0..8).rev() {
            d[3] = d[3] * u + d[2];
            d[2] = d[2] * u + d[1];
            d[1] = d[1] * u + d[0];
            d[0] = d[0] * u + self.c[i];
        }
        [d[0] + self.origin, d[1], 2.0 * d[2], 6.0 * d[3], DVec2::ZERO]
    }
    #[inline]
    fn speed(&self, u: f64) -> f64 {
        let mut acc = self.c[7] * 7.0;
        for k in (1..7).rev() {
            acc = acc * u + self.c[k] * k as f64;
        }
        acc.length()
    }
}

/// Sampling and margin settings of the kernel.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Sampling {
    /// Requested largest body-point step ε between samples (m).
    pub eps: f64,
    /// Fewest samples per spline.
    pub min_n: usize,
    /// Most samples per spline (when reached, the achieved, larger ε sets the margin).
    pub max_n: usize,
    /// Extra clearance required beyond ε/2 (m).
    pub buffer: f64,
}

/// Evaluate the paths on the optimiser's grid.
pub fn evaluate(car: &Car, scene: &Scene, paths: &[PathData], s: &Sampling) -> Metrics {
    let mut m = Metrics { min_gap: f64::INFINITY, ..Metrics::default() };
    let corners = car.local_corners();
    let radius = (0.5 * car.length()).hypot(0.5 * car.width);
    let mut sum = 0.0;
    let mut worst: f64 = 0.0;
    for d in paths {
        let bez = bezier_of(d);
        let (n, eps) = samples_for(&bez, car, s.eps, s.min_n, s.max_n);
        let margin = 0.5 * eps + s.buffer;
        m.eps = m.eps.max(eps);
        let hp = Horner::new(&bez);
        m.length += (0..8).map(|k| gauss_legendre_8(k as f64 / 8.0, (k + 1) as f64 / 8.0, |u| hp.speed(u))).sum::<f64>();
        let mut f_prev = DVec2::X;
        for j in 0..n {
            let u = j as f64 / (n - 1) as f64;
            let dv = hp.eval(u);
            let (k, dk, _) = curvature(&dv, false);
            m.kappa_max = m.kappa_max.max(k.abs());
            m.dkappa_max = m.dkappa_max.max(dk.abs());
            let sp = dv[1].length();
            let f = if sp > 1e-12 { d.direction * dv[1] / sp } else { f_prev };
            f_prev = f;
            let left = f.perp();
            let p = dv[0];
            let c = corners.map(|b| p + f * b.x + left * b.y);
            let body = Body { corners: c, axes: [f, left], center: 0.5 * (c[0] + c[2]) };
            let (g, who) = scene.gap(&body, radius, margin + 0.1);
            if g < m.min_gap {
                m.min_gap = g;
                m.gap_obstacle = who;
            }
            let v = (margin - g).max(0.0);
            sum += v;
            worst = worst.max(v);
        }
        m.samples += n;
    }
    m.collision = worst + sum / m.samples.max(1) as f64;
    m
}

/// What the dense verification found.
#[derive(Debug, Clone, PartialEq)]
pub struct Verification {
    /// The η³-spline of each path verified so far (all of them unless it stopped early).
    pub splines: Vec<EtaSpline>,
    /// Max |κ| over the verification samples (1/m), spec (2.7).
    pub kappa_max: f64,
    /// Max |dκ/ds| over the verification samples (1/m²), spec (2.8).
    pub dkappa_max: f64,
    /// Summed arc length of the splines (m), spec (2.9).
    pub length: f64,
    /// Smallest separating-axis gap between body and scene (m; < 0: penetration depth;
    /// `+inf` with no obstacles and no bounds). Feasible needs ≥ ε/2.
    pub clearance: f64,
    /// Obstacle (0-based, as given) at the smallest gap; `None` for the bounds or no obstacle.
    pub clearance_obstacle: Option<usize>,
    /// Samples per path.
    pub samples: Vec<usize>,
    /// Largest body-point displacement between verification samples (m).
    pub eps: f64,
    /// Smallest parametric speed |p′(u)| over all splines (m per unit u); near 0: not regular.
    pub min_speed: f64,
    /// `None` when feasible, else why not.
    pub failure: Option<String>,
}

/// Work units of one body placement against `scene` (the deterministic meter of the search's
/// budget): its obstacle pieces plus 4 for the pose itself (the spline evaluation and the
/// body, measured at about four separating-axis tests).
pub fn placement_work(scene: &Scene) -> u64 {
    scene.pieces.len() as u64 + 4
}

/// Verify the paths on a grid at least `factor` times denser than the optimiser's, with the
/// exact (two-sided Taylor) evaluation of the η-spline: κ, κ̇ bounds, regularity and a
/// certified gap (≥ ε/2 at every sample).
pub fn verify(car: &Car, scene: &Scene, paths: &[PathData], opt: &Sampling, factor: usize, eps: f64) -> Verification {
    verify_within(car, scene, paths, opt, factor, eps, u64::MAX).0
}

/// As [`verify`], spending at most `max_work` work units ([`placement_work`] per sample): when
/// they run out the verification stops and fails ("the budget ran out"). Returns the work used.
pub fn verify_within(car: &Car, scene: &Scene, paths: &[PathData], opt: &Sampling, factor: usize, eps: f64, max_work: u64) -> (Verification, u64) {
    let per = placement_work(scene);
    let mut used = 0u64;
    let mut v = Verification {
        splines: Vec::new(),
        kappa_max: 0.0,
        dkappa_max: 0.0,
        length: 0.0,
        clearance: f64::INFINITY,
        clearance_obstacle: None,
        samples: Vec::new(),
        eps: 0.0,
        min_speed: f64::INFINITY,
        failure: None,
    };
    let radius = (0.5 * car.length()).hypot(0.5 * car.width);
    for (i, d) in paths.iter().enumerate() {
        let sp = match EtaSpline::eta3(d.start, d.end, &d.eta) {
            Ok(s) => s,
            Err(e) => {
                v.failure = Some(format!("path {} is not a valid η³-spline: {}", i + 1, e.message()));
                return (v, used);
            }
        };
        let bez = sp.bezier();
        let (n_opt, _) = samples_for(bez, car, opt.eps, opt.min_n, opt.max_n);
        let (n_eps, _) = samples_for(bez, car, eps, 2, 200_000);
        let n = (factor * n_opt).max(n_eps).min(200_000);
        let (_, achieved) = samples_for(bez, car, f64::INFINITY, n, n);
        v.eps = v.eps.max(achieved);
        v.min_speed = v.min_speed.min(sp.min_speed());
        if !sp.is_regular() {
            v.failure = Some(format!("path {} is not regular (its parametric speed vanishes)", i + 1));
        }
        use crate::path::Path;
        v.length += sp.length();
        let mut f_prev = DVec2::X;
        for j in 0..n {
            used += per;
            if used > max_work {
                v.failure = Some("the search's budget ran out during its verification".to_string());
                return (v, used);
            }
            let u = j as f64 / (n - 1) as f64;
            let p = sp.at_u(u);
            v.kappa_max = v.kappa_max.max(p.kappa.abs());
            v.dkappa_max = v.dkappa_max.max(p.dkappa.abs());
            let dv = sp.derivatives(u);
            let s = dv[1].length();
            let f = if s > 1e-12 { d.direction * dv[1] / s } else { f_prev };
            f_prev = f;
            let body = car.body(DVec2::new(p.x, p.y), f);
            let (g, who) = scene.gap(&body, radius, f64::INFINITY);
            if g < v.clearance {
                v.clearance = g;
                v.clearance_obstacle = who;
            }
        }
        v.samples.push(n);
        v.splines.push(sp);
    }
    let km = car.max_curvature();
    let dkm = car.max_curvature_rate;
    if v.failure.is_none() {
        if v.clearance < 0.5 * v.eps {
            v.failure = Some(match v.clearance_obstacle {
                Some(k) if v.clearance < 0.0 => format!("collides with obstacle {} by {:.3} m", k + 1, -v.clearance),
                Some(k) => format!("passes obstacle {} closer ({:.4} m) than the verification step allows", k + 1, v.clearance),
                None => "leaves the parking-area bounds".to_string(),
            });
        } else if v.kappa_max > km * (1.0 + 1e-9) {
            v.failure = Some(format!("max |κ| = {:.5} 1/m exceeds κM = {:.5}", v.kappa_max, km));
        } else if v.dkappa_max > dkm * (1.0 + 1e-9) {
            v.failure = Some(format!("max |κ̇| = {:.4} 1/m² exceeds κ̇M = {:.4}", v.dkappa_max, dkm));
        }
    }
    (v, used)
}
