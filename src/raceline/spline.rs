//! The closed centre line through user points: a periodic cubic spline (C², so the curvature is
//! continuous) in the cumulative chord length, and the checks a drawn track must pass
//! (issue #12: at least 8 points, no self-intersection).

// Row-by-row matrix assembly and fixed-size state vectors read best with explicit indices.
#![allow(clippy::needless_range_loop)]

use crate::error::{check, Error, Result};

/// Fewest points of a centre line.
pub const MIN_POINTS: usize = 8;
/// Most points of a centre line.
pub const MAX_POINTS: usize = 2000;
/// Largest coordinate magnitude (m).
pub const COORD_LIMIT: f64 = 1e5;

/// A periodic cubic spline `p(u)`, `u ∈ [0, U)`, through the points `p_k = p(u_k)` with
/// `u_k` the cumulative chord length (so `U` is the closed polygon's perimeter).
#[derive(Debug, Clone, PartialEq)]
pub struct PeriodicSpline {
    /// Knots u_0 = 0 < … < u_n = U (n + 1 entries, the last closes the loop).
    u: Vec<f64>,
    /// Points, n + 1 entries (the last repeats the first).
    p: Vec<[f64; 2]>,
    /// Second derivatives at the knots, n + 1 entries (periodic).
    m: Vec<[f64; 2]>,
}

impl PeriodicSpline {
    /// Fit the spline through `x[k], y[k]`, closed implicitly. A last point equal to the first
    /// (a closed ring, as track files and GeoJSON write it) is dropped.
    pub fn new(x: &[f64], y: &[f64]) -> Result<Self> {
        if x.len() != y.len() {
            return Err(Error::invalid(format!(
                "track.x and track.y must have the same length (got {} and {})",
                x.len(),
                y.len()
            )));
        }
        let given = x.len();
        let ring = given > MIN_POINTS && x[given - 1] == x[0] && y[given - 1] == y[0];
        let (x, y) = if ring { (&x[..given - 1], &y[..given - 1]) } else { (x, y) };
        let n = x.len();
        if n < MIN_POINTS {
            return Err(Error::invalid(format!("a centre line needs at least {MIN_POINTS} points (got {n})")));
        }
        if n > MAX_POINTS {
            return Err(Error::invalid(format!("a centre line takes at most {MAX_POINTS} points (got {n})")));
        }
        for k in 0..n {
            check::bounded(&format!("track.x[{k}]"), x[k], COORD_LIMIT)?;
            check::bounded(&format!("track.y[{k}]"), y[k], COORD_LIMIT)?;
        }
        let mut p: Vec<[f64; 2]> = (0..n).map(|k| [x[k], y[k]]).collect();
        p.push(p[0]);
        let h: Vec<f64> = (0..n).map(|k| (p[k + 1][0] - p[k][0]).hypot(p[k + 1][1] - p[k][1])).collect();
        let perimeter: f64 = h.iter().sum();
        for (k, hk) in h.iter().enumerate() {
            if !(*hk > 1e-6 * perimeter) {
                return Err(Error::invalid(format!(
                    "centre-line points {k} and {} coincide (at ({}, {}))",
                    (k + 1) % n,
                    p[k][0],
                    p[k][1]
                )));
            }
        }
        let mut u = Vec::with_capacity(n + 1);
        u.push(0.0);
        for hk in &h {
            let last = u[u.len() - 1];
            u.push(last + hk);
        }
        // Periodic system for the second derivatives M_k (k = 0..n−1):
        // h_{k−1} M_{k−1} + 2 (h_{k−1} + h_k) M_k + h_k M_{k+1} = 6 (d_k − d_{k−1}), d_k = Δp_k / h_k.
        let prev = |k: usize| if k == 0 { n - 1 } else { k - 1 };
        let mut m = vec![[0.0; 2]; n + 1];
        for c in 0..2 {
            let d: Vec<f64> = (0..n).map(|k| (p[k + 1][c] - p[k][c]) / h[k]).collect();
            let sub: Vec<f64> = (0..n).map(|k| h[prev(k)]).collect();
            let diag: Vec<f64> = (0..n).map(|k| 2.0 * (h[prev(k)] + h[k])).collect();
            let sup: Vec<f64> = h.clone();
            let rhs: Vec<f64> = (0..n).map(|k| 6.0 * (d[k] - d[prev(k)])).collect();
            let sol = cyclic_tridiagonal(&sub, &diag, &sup, &rhs);
            for k in 0..n {
                m[k][c] = sol[k];
            }
            m[n][c] = sol[0];
        }
        Ok(Self { u, p, m })
    }

    /// The period U (closed polygon perimeter).
    pub fn period(&self) -> f64 {
        self.u[self.u.len() - 1]
    }

    /// Number of points.
    pub fn points(&self) -> usize {
        self.p.len() - 1
    }

    /// `(p, p′, p″)` at `u` (taken modulo the period).
    pub fn eval(&self, u: f64) -> [[f64; 2]; 3] {
        let per = self.period();
        let u = u.rem_euclid(per);
        let k = self.u.partition_point(|&x| x <= u).saturating_sub(1).min(self.points() - 1);
        let h = self.u[k + 1] - self.u[k];
        let t = u - self.u[k];
        let a = h - t;
        let mut out = [[0.0; 2]; 3];
        for c in 0..2 {
            let (m0, m1, p0, p1) = (self.m[k][c], self.m[k + 1][c], self.p[k][c], self.p[k + 1][c]);
            let c0 = p0 / h - m0 * h / 6.0;
            let c1 = p1 / h - m1 * h / 6.0;
            out[0][c] = m0 * a * a * a / (6.0 * h) + m1 * t * t * t / (6.0 * h) + c0 * a + c1 * t;
            out[1][c] = -m0 * a * a / (2.0 * h) + m1 * t * t / (2.0 * h) - c0 + c1;
            out[2][c] = m0 * a / h + m1 * t / h;
        }
        out
    }
}

/// Solve the cyclic tridiagonal system `sub_k x_{k−1} + diag_k x_k + sup_k x_{k+1} = rhs_k`
/// (indices modulo n) by the Sherman–Morrison reduction to two tridiagonal solves. The spline
/// system is strictly diagonally dominant, so no pivoting is needed.
fn cyclic_tridiagonal(sub: &[f64], diag: &[f64], sup: &[f64], rhs: &[f64]) -> Vec<f64> {
    let n = diag.len();
    let alpha = sub[0]; // row 0, column n−1
    let beta = sup[n - 1]; // row n−1, column 0
    let gamma = -diag[0];
    let mut b = diag.to_vec();
    b[0] -= gamma;
    b[n - 1] -= alpha * beta / gamma;
    let x = tridiagonal(sub, &b, sup, rhs);
    let mut uvec = vec![0.0; n];
    uvec[0] = gamma;
    uvec[n - 1] = beta;
    let z = tridiagonal(sub, &b, sup, &uvec);
    let fact = (x[0] + alpha * x[n - 1] / gamma) / (1.0 + z[0] + alpha * z[n - 1] / gamma);
    x.iter().zip(&z).map(|(xi, zi)| xi - fact * zi).collect()
}

/// Thomas algorithm (the corner entries of `sub[0]`, `sup[n−1]` are ignored).
fn tridiagonal(sub: &[f64], diag: &[f64], sup: &[f64], rhs: &[f64]) -> Vec<f64> {
    let n = diag.len();
    let mut c = vec![0.0; n];
    let mut d = vec![0.0; n];
    c[0] = sup[0] / diag[0];
    d[0] = rhs[0] / diag[0];
    for k in 1..n {
        let den = diag[k] - sub[k] * c[k - 1];
        c[k] = if k + 1 < n { sup[k] / den } else { 0.0 };
        d[k] = (rhs[k] - sub[k] * d[k - 1]) / den;
    }
    let mut x = vec![0.0; n];
    x[n - 1] = d[n - 1];
    for k in (0..n - 1).rev() {
        x[k] = d[k] - c[k] * x[k + 1];
    }
    x
}

/// The first crossing of two non-adjacent segments of the closed polyline `pts` (the last
/// point connects to the first), if any: returns the crossing point. Sort-and-sweep on the
/// segments' x-ranges, so a typical track costs O(n log n).
pub fn first_self_intersection(pts: &[[f64; 2]]) -> Option<[f64; 2]> {
    let n = pts.len();
    if n < 4 {
        return None;
    }
    let seg = |k: usize| (pts[k], pts[(k + 1) % n]);
    let mut order: Vec<usize> = (0..n).collect();
    let lo = |k: usize| {
        let (a, b) = seg(k);
        a[0].min(b[0])
    };
    order.sort_by(|&i, &j| lo(i).total_cmp(&lo(j)));
    for (oi, &i) in order.iter().enumerate() {
        let (a, b) = seg(i);
        let hi_i = a[0].max(b[0]);
        for &j in &order[oi + 1..] {
            if lo(j) > hi_i {
                break;
            }
            let adjacent = (i + 1) % n == j || (j + 1) % n == i || i == j;
            if adjacent {
                continue;
            }
            let (c, d) = seg(j);
            if let Some(x) = crossing(a, b, c, d) {
                return Some(x);
            }
        }
    }
    None
}

/// The intersection point of segments ab and cd, if they cross (touching counts).
fn crossing(a: [f64; 2], b: [f64; 2], c: [f64; 2], d: [f64; 2]) -> Option<[f64; 2]> {
    let r = [b[0] - a[0], b[1] - a[1]];
    let s = [d[0] - c[0], d[1] - c[1]];
    let den = r[0] * s[1] - r[1] * s[0];
    if den.abs() < 1e-300 {
        return None; // parallel; a collinear overlap is caught by the neighbouring segments
    }
    let q = [c[0] - a[0], c[1] - a[1]];
    let t = (q[0] * s[1] - q[1] * s[0]) / den;
    let u = (q[0] * r[1] - q[1] * r[0]) / den;
    if (0.0..=1.0).contains(&t) && (0.0..=1.0).contains(&u) {
        Some([a[0] + t * r[0], a[1] + t * r[1]])
    } else {
        None
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn spline_interpolates_and_is_periodic() {
        let n = 12;
        let x: Vec<f64> = (0..n).map(|k| 10.0 * (k as f64 * std::f64::consts::TAU / n as f64).cos()).collect();
        let y: Vec<f64> = (0..n).map(|k| 10.0 * (k as f64 * std::f64::consts::TAU / n as f64).sin()).collect();
        let s = PeriodicSpline::new(&x, &y).unwrap();
        for k in 0..n {
            let [p, _, _] = s.eval(s.u[k]);
            assert!((p[0] - x[k]).abs() < 1e-12 && (p[1] - y[k]).abs() < 1e-12);
        }
        let a = s.eval(0.0);
        let b = s.eval(s.period() - 1e-12);
        for i in 0..3 {
            for c in 0..2 {
                assert!((a[i][c] - b[i][c]).abs() < 1e-6, "derivative {i} not periodic");
            }
        }
        // A circle through 12 points: curvature close to 1/10.
        let [_, d1, d2] = s.eval(1.0);
        let k = (d1[0] * d2[1] - d1[1] * d2[0]) / (d1[0].hypot(d1[1])).powi(3);
        assert!((k - 0.1).abs() < 0.003, "{k}");
    }

    #[test]
    fn crossing_is_found() {
        let bow = [[0.0, 0.0], [1.0, 1.0], [1.0, 0.0], [0.0, 1.0]];
        let x = first_self_intersection(&bow).unwrap();
        assert!((x[0] - 0.5).abs() < 1e-12 && (x[1] - 0.5).abs() < 1e-12);
        let square = [[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]];
        assert!(first_self_intersection(&square).is_none());
    }
}
