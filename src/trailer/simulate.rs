//! Open-loop check of the inversion: integrate the vehicle model (2.15) with RK4, driven by the
//! truck speed and steering that the inversion computes for the planned trailer path, and
//! report how far the simulated trailer drifts from the plan (spec §7 item 20).
//!
//! The trailer speed is v1(t) = 6 s_f τ(1 − τ) / T with τ = t/T (so s(t) = s_f (3τ² − 2τ³)):
//! C¹ in time and zero at both ends, as the flatness argument requires (the vehicle starts and
//! stops at rest). Pulling is stable; pushing (backward) is not, so a backward run drifts
//! more and more with the duration (spec §1.2).

use super::inversion::invert_point;
use super::model::{Direction, TrailerState, Truck};
use crate::error::{check, Result};
use crate::eta::{curvature, EtaSpline};
use crate::geometry::DVec2;
use crate::path::Path;

/// The result of [`simulate`].
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Simulation {
    /// Largest distance between the simulated trailer axle and the planned point at the same
    /// arc length (m).
    pub max_drift: f64,
    /// The distance at the end (m).
    pub final_drift: f64,
    /// Largest |θ1 error| and |θ0 error| (rad).
    pub max_heading_drift: f64,
    /// Duration T (s) and RK4 steps.
    pub duration: f64,
    /// Number of RK4 steps taken.
    pub steps: usize,
    /// The simulated trailer-axle path, every `stride`-th step (for drawing).
    pub x: Vec<f64>,
    /// y coordinates of the simulated trailer axle (m), same stride as `x`.
    pub y: Vec<f64>,
}

/// Simulate the motion along `spline` in direction `dir` over `duration` seconds with RK4
/// steps of at most `dt` seconds.
pub fn simulate(spline: &EtaSpline, truck: &Truck, dir: Direction, duration: f64, dt: f64) -> Result<Simulation> {
    check::positive("duration", duration)?;
    check::positive("dt", dt)?;
    let steps = (duration / dt).ceil();
    check::bounded("duration / dt (the number of steps)", steps, 1e7)?;
    let steps = steps as usize;
    let h = duration / steps as f64;
    let len = spline.length();
    let offset = match dir {
        Direction::Forward => 0.0,
        Direction::Backward => std::f64::consts::PI,
    };
    let s_of = |t: f64| {
        let tau = (t / duration).clamp(0.0, 1.0);
        len * tau * tau * (3.0 - 2.0 * tau)
    };
    let v1_of = |t: f64| {
        let tau = (t / duration).clamp(0.0, 1.0);
        6.0 * len * tau * (1.0 - tau) / duration
    };
    // Truck speed and steering at time t.
    let input = |t: f64| {
        let u = spline.u_at(s_of(t));
        let (k, dk, ddk) = curvature(&spline.derivatives(u), true);
        let inv = invert_point(truck, dir, k, dk, ddk);
        (inv.speed_ratio * v1_of(t), inv.delta)
    };
    // The planned state at time t.
    let planned = |t: f64| {
        let u = spline.u_at(s_of(t));
        let p = spline.at_u(u);
        let inv = invert_point(truck, dir, p.kappa, p.dkappa, p.ddkappa);
        let theta1 = p.theta - offset;
        TrailerState { x1: p.x, y1: p.y, theta0: theta1 + inv.phi, theta1 }
    };
    let mut x = planned(0.0);
    let stride = (steps / 400).max(1);
    let mut out = Simulation { duration, steps, ..Default::default() };
    out.x.push(x.x1);
    out.y.push(x.y1);
    let mut prev_theta1 = x.theta1;
    for i in 0..steps {
        let t = i as f64 * h;
        let (va, da) = input(t);
        let (vm, dm) = input(t + 0.5 * h);
        let (vb, db) = input(t + h);
        let k1 = x.rate(truck, va, da);
        let k2 = x.axpy(0.5 * h, &k1).rate(truck, vm, dm);
        let k3 = x.axpy(0.5 * h, &k2).rate(truck, vm, dm);
        let k4 = x.axpy(h, &k3).rate(truck, vb, db);
        x = TrailerState {
            x1: x.x1 + h / 6.0 * (k1.x1 + 2.0 * k2.x1 + 2.0 * k3.x1 + k4.x1),
            y1: x.y1 + h / 6.0 * (k1.y1 + 2.0 * k2.y1 + 2.0 * k3.y1 + k4.y1),
            theta0: x.theta0 + h / 6.0 * (k1.theta0 + 2.0 * k2.theta0 + 2.0 * k3.theta0 + k4.theta0),
            theta1: x.theta1 + h / 6.0 * (k1.theta1 + 2.0 * k2.theta1 + 2.0 * k3.theta1 + k4.theta1),
        };
        let mut want = planned(t + h);
        // The plan's headings are wrapped near the start heading; follow the simulation's turns.
        let turn = crate::geometry::wrap_angle(want.theta1 - prev_theta1);
        let shift = prev_theta1 + turn - want.theta1;
        want.theta1 += shift;
        want.theta0 += shift;
        prev_theta1 = want.theta1;
        let drift = DVec2::new(x.x1 - want.x1, x.y1 - want.y1).length();
        out.max_drift = out.max_drift.max(drift);
        out.final_drift = drift;
        let hd = crate::geometry::wrap_angle(x.theta1 - want.theta1).abs().max(crate::geometry::wrap_angle(x.theta0 - want.theta0).abs());
        out.max_heading_drift = out.max_heading_drift.max(hd);
        if (i + 1) % stride == 0 || i + 1 == steps {
            out.x.push(x.x1);
            out.y.push(x.y1);
        }
        if !drift.is_finite() {
            break;
        }
    }
    Ok(out)
}
