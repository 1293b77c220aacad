//! Time along a maneuver: each path driven with the minimum-time velocity planner from rest to
//! rest (v = a = 0 at every cusp, spec §1.1 Prop. 3), the steering δ = σ·atan(l κ) along it.

use super::car::Car;
use crate::error::Result;
use crate::eta::EtaSpline;
use crate::path::Path;
use crate::profile::SpeedProfile;
use crate::trajectory::Trajectory;
use crate::velocity::{plan_exact, Request};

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

/// The maneuver in time: the rear-axle midpoint's [`Trajectory`] (body heading, signed speed:
/// `v < 0` on backward paths) and what parking keeps beside it.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Timing {
    /// Duration of each path (s); the car stops between them.
    pub durations: Vec<f64>,
    /// The rear-axle midpoint in time; the heading is continuous.
    pub trajectory: Trajectory,
    /// Distance travelled since the start (m), one entry per sample.
    pub s: Vec<f64>,
    /// Steering angle (rad).
    pub delta: Vec<f64>,
    /// Index of the path each sample is on.
    pub path: Vec<usize>,
}

/// Time the paths, sampling every `dt` seconds (and at each path's end). The heading is
/// continuous and starts within π of `start_theta` (the start heading as given).
pub fn time_paths(car: &Car, splines: &[EtaSpline], directions: &[f64], limits: &SpeedLimits, dt: f64, start_theta: f64) -> Result<Timing> {
    let mut out = Timing::default();
    let mut s0 = 0.0;
    for (i, (sp, &sigma)) in splines.iter().zip(directions).enumerate() {
        let len = sp.length();
        let req = Request::bounded(len, 0.0, 0.0, 0.0, 0.0, limits.j_max, limits.a_max, limits.v_max, 0.0);
        let prof = plan_exact(&req)?;
        let tf = prof.duration();
        out.durations.push(tf);
        let n = ((tf / dt).ceil() as usize).clamp(2, 100_000) + 1;
        // Each path continues the last: the cusp sample is the previous path's last one.
        let (s, delta, path) = (&mut out.s, &mut out.delta, &mut out.path);
        out.trajectory.drive(sp, &prof, sigma, n, start_theta, |p, st| {
            s.push(s0 + st.s);
            delta.push(car.steer_of(p.kappa, sigma));
            path.push(i);
        });
        s0 += len;
    }
    out.trajectory.check("the parking maneuver", std::f64::consts::PI)?;
    Ok(out)
}
