//! The forward–backward speed profile on a given line (spec §5.2 step 2), for a point mass with
//! the friction circle `ax² + ay² ≤ aMax²`, a start speed `v0` and a free end.
//!
//! Discrete form used here (so that the returned accelerations satisfy the circle **exactly at
//! every node**, invariant I2): on the segment `i → i+1` of length `Δs_i` the acceleration is
//! constant, `ax_i = (v_{i+1}² − v_i²)/(2Δs_i)`, and the node's lateral acceleration is
//! `ay_i = v_i² κ_i`, with κ_i the line's curvature at the node (Menger curvature of three
//! consecutive points). Constraints: `v_i² |κ_i| ≤ aMax`, `v ≤ vMax` and
//! `ax_i² + ay_i² ≤ aMax²`.
//!
//! * forward pass (acceleration): `v_{i+1}² ≤ v_i² + 2Δs_i √(aMax² − (v_i² κ_i)²)` (the spec's formula);
//! * backward pass (braking), node i given `v_{i+1}`: the largest `w = v_i²` with
//!   `w − v_{i+1}² ≤ 2Δs_i √(aMax² − w² κ_i²)`, the root of
//!   `(1 + 4Δs²κ²) w² − 2c w + c² − 4Δs² aMax² = 0`, `c = v_{i+1}²` (the spec mirrors the
//!   forward formula with κ_{i+1}, which can leave node i slightly outside the circle).
//!
//! The time is `T = Σ 2Δs_i/(v_i + v_{i+1})` (constant acceleration per segment).

use crate::error::{Error, Result};

/// A speed profile on a line.
#[derive(Debug, Clone, PartialEq)]
pub struct SpeedProfile {
    /// Speed at the nodes (m/s).
    pub v: Vec<f64>,
    /// Longitudinal acceleration of the segment starting at each node; the last node repeats
    /// the last segment's, reduced if needed to stay on the circle (m/s²).
    pub ax: Vec<f64>,
    /// Lateral acceleration v² κ at the nodes (m/s²).
    pub ay: Vec<f64>,
    /// Curvature of the line at the nodes (1/m).
    pub kappa: Vec<f64>,
    /// Segment lengths (m), one fewer than nodes.
    pub ds: Vec<f64>,
    /// Time at the nodes (s), from 0.
    pub t: Vec<f64>,
}

impl SpeedProfile {
    /// Total time (s).
    pub fn time(&self) -> f64 {
        self.t.last().copied().unwrap_or(0.0)
    }
}

/// Signed Menger curvature of the polyline at each node; the ends copy their neighbours.
pub fn polyline_curvature(x: &[f64], y: &[f64]) -> Vec<f64> {
    let n = x.len();
    let mut k = vec![0.0; n];
    if n < 3 {
        return k;
    }
    for i in 1..n - 1 {
        let (ax, ay) = (x[i] - x[i - 1], y[i] - y[i - 1]);
        let (bx, by) = (x[i + 1] - x[i], y[i + 1] - y[i]);
        let (cx, cy) = (x[i + 1] - x[i - 1], y[i + 1] - y[i - 1]);
        let den = ax.hypot(ay) * bx.hypot(by) * cx.hypot(cy);
        k[i] = if den > 0.0 { 2.0 * (ax * by - ay * bx) / den } else { 0.0 };
    }
    k[0] = k[1];
    k[n - 1] = k[n - 2];
    k
}

/// The forward–backward profile on the line through `(x_i, y_i)`, starting at `v0`, with
/// curvature `kappa` at the nodes (e.g. [`polyline_curvature`]).
pub fn profile(x: &[f64], y: &[f64], kappa: &[f64], v0: f64, a_max: f64, v_max: f64) -> Result<SpeedProfile> {
    let n = x.len();
    if n < 2 || y.len() != n || kappa.len() != n {
        return Err(Error::invalid("a speed profile needs at least two points"));
    }
    let ds: Vec<f64> = (0..n - 1).map(|i| (x[i + 1] - x[i]).hypot(y[i + 1] - y[i])).collect();
    let lim: Vec<f64> = kappa
        .iter()
        .map(|k| if k.abs() > 0.0 { (a_max / k.abs()).sqrt().min(v_max) } else { v_max })
        .collect();
    if v0 > lim[0] * (1.0 + 1e-12) {
        return Err(Error::infeasible(format!(
            "v0 = {v0} m/s is above the cornering limit {:.3} m/s at the start",
            lim[0]
        )));
    }
    let mut v2: Vec<f64> = lim.iter().map(|l| l * l).collect();
    v2[0] = v0 * v0;
    let a2 = a_max * a_max;
    for i in 0..n - 1 {
        let lat = v2[i] * kappa[i];
        let along = (a2 - lat * lat).max(0.0).sqrt();
        v2[i + 1] = v2[i + 1].min(v2[i] + 2.0 * ds[i] * along);
    }
    for i in (0..n - 1).rev() {
        let c = v2[i + 1];
        if v2[i] - c <= 2.0 * ds[i] * (a2 - v2[i] * v2[i] * kappa[i] * kappa[i]).max(0.0).sqrt() {
            continue;
        }
        let q = 4.0 * ds[i] * ds[i];
        let a = 1.0 + q * kappa[i] * kappa[i];
        let disc = (c * c - a * (c * c - q * a2)).max(0.0);
        let w = (c + disc.sqrt()) / a;
        if i == 0 && w < v2[0] * (1.0 - 1e-9) {
            return Err(Error::infeasible(format!(
                "the car cannot brake from v0 = {v0} m/s in time for the first bend (at most {:.3} m/s)",
                w.sqrt()
            )));
        }
        v2[i] = w.min(v2[i]);
    }
    let v: Vec<f64> = v2.iter().map(|w| w.max(0.0).sqrt()).collect();
    let mut ax: Vec<f64> = (0..n - 1).map(|i| (v2[i + 1] - v2[i]) / (2.0 * ds[i])).collect();
    let ay: Vec<f64> = (0..n).map(|i| v2[i] * kappa[i]).collect();
    let last = ax.last().copied().unwrap_or(0.0);
    let room = (a2 - ay[n - 1] * ay[n - 1]).max(0.0).sqrt();
    ax.push(last.clamp(-room, room));
    let mut t = Vec::with_capacity(n);
    t.push(0.0);
    for i in 0..n - 1 {
        let dt = 2.0 * ds[i] / (v[i] + v[i + 1]);
        t.push(t[i] + dt);
    }
    Ok(SpeedProfile { v, ax, ay, kappa: kappa.to_vec(), ds, t })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn straight_line_is_bang_bang_and_on_the_circle() {
        let x: Vec<f64> = (0..=100).map(|i| i as f64).collect();
        let y = vec![0.0; 101];
        let k = polyline_curvature(&x, &y);
        let p = profile(&x, &y, &k, 10.0, 10.0, 100.0).unwrap();
        // v² = 100 + 20 s: v(100) = sqrt(2100)
        assert!((p.v[100] - 2100f64.sqrt()).abs() < 1e-9);
        assert!(p.ax.iter().all(|a| (a - 10.0).abs() < 1e-9));
        let t_exact = (2100f64.sqrt() - 10.0) / 10.0;
        assert!((p.time() - t_exact).abs() < 1e-9);
    }

    #[test]
    fn circle_stays_on_the_friction_circle() {
        let r = 50.0;
        let n = 400;
        let x: Vec<f64> = (0..n).map(|i| r * (i as f64 * 0.01).cos()).collect();
        let y: Vec<f64> = (0..n).map(|i| r * (i as f64 * 0.01).sin()).collect();
        let k = polyline_curvature(&x, &y);
        let p = profile(&x, &y, &k, 5.0, 10.0, 100.0).unwrap();
        for i in 0..n {
            assert!(p.ax[i].powi(2) + p.ay[i].powi(2) <= 100.0 * (1.0 + 1e-12));
        }
        assert!((p.v[n - 1] - (10.0 * r).sqrt()).abs() < 0.01);
    }
}
