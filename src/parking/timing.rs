//! Time along a maneuver: each path driven with the minimum-time velocity planner from rest to
//! rest (v = a = 0 at every cusp, spec §1.1 Prop. 3), the steering δ = σ·atan(l κ) along it.

use super::car::Car;
use crate::error::Result;
use crate::eta::EtaSpline;
use crate::path::Path;
use crate::profile::SpeedProfile;
use crate::velocity::{plan, VelocityRequest};
use std::f64::consts::PI;

/// Speed limits of the maneuver's timing.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SpeedLimits {
    /// |v| ≤ vMax (m/s).
    pub v_max: f64,
    /// |a| ≤ aMax (m/s²).
    pub a_max: f64,
    /// |j| ≤ jMax (m/s³).
    pub j_max: f64,
}

impl Default for SpeedLimits {
    /// Walking-pace parking: 1.5 m/s, 1 m/s², 2 m/s³.
    fn default() -> Self {
        Self { v_max: 1.5, a_max: 1.0, j_max: 2.0 }
    }
}

/// Time samples of the whole maneuver.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Timing {
    /// Duration of each path (s); the car stops between them.
    pub durations: Vec<f64>,
    /// Time since the start of the maneuver (s), increasing; one entry per sample.
    pub t: Vec<f64>,
    /// Signed speed of the rear axle (m/s): < 0 on backward paths.
    pub v: Vec<f64>,
    /// Distance travelled since the start (m).
    pub s: Vec<f64>,
    /// Rear-axle midpoint x (m), world frame.
    pub x: Vec<f64>,
    /// Rear-axle midpoint y (m), world frame.
    pub y: Vec<f64>,
    /// Car heading (rad), continuous.
    pub theta: Vec<f64>,
    /// Steering angle (rad).
    pub delta: Vec<f64>,
    /// Index of the path each sample is on.
    pub path: Vec<usize>,
}

/// Time the paths, sampling every `dt` seconds (and at each path's end). The heading is
/// continuous and starts within π of `start_theta` (the start heading as given).
pub fn time_paths(car: &Car, splines: &[EtaSpline], directions: &[f64], limits: &SpeedLimits, dt: f64, start_theta: f64) -> Result<Timing> {
    let mut out = Timing::default();
    let (mut t0, mut s0) = (0.0, 0.0);
    let mut prev_theta: Option<f64> = Some(start_theta);
    for (i, (sp, &sigma)) in splines.iter().zip(directions).enumerate() {
        let len = sp.length();
        let req = VelocityRequest::bounded(len, 0.0, 0.0, 0.0, 0.0, limits.j_max, limits.a_max, limits.v_max, 0.0);
        let prof = plan(&req)?;
        let tf = prof.duration();
        out.durations.push(tf);
        let n = ((tf / dt).ceil() as usize).clamp(2, 100_000) + 1;
        for k in 0..n {
            if i > 0 && k == 0 {
                continue; // the cusp sample is the previous path's last one
            }
            let t = if k + 1 == n { tf } else { tf * k as f64 / (n - 1) as f64 };
            let st = prof.state_at(t);
            let p = sp.point_at(st.s);
            let heading = p.theta + if sigma < 0.0 { PI } else { 0.0 };
            let heading = match prev_theta {
                Some(q) => q + crate::geometry::wrap_angle(heading - q),
                None => heading,
            };
            prev_theta = Some(heading);
            out.t.push(t0 + t);
            out.v.push(sigma * st.v);
            out.s.push(s0 + st.s);
            out.x.push(p.x);
            out.y.push(p.y);
            out.theta.push(heading);
            out.delta.push(car.steer_of(p.kappa, sigma));
            out.path.push(i);
        }
        t0 += tf;
        s0 += len;
    }
    Ok(out)
}
