//! The checks every plan passes before it is returned (spec §6), and the time-domain
//! re-simulation of invariant I11.
//!
//! * I1 track limits `|n_i| ≤ w` at every node (1e−6 m);
//! * I2 friction circle `ax_i² + ay_i² ≤ aMax² (1 + 1e−6)` (point mass, linear bicycle, FB);
//! * I3/I4 for the MF car: `|α| ≤ 0.175 + 1e−4`, `ax` inside the friction-ellipse range;
//! * I18 start: `n_0 = ξ_0 = vy_0 = 0`, `v_0 = v0` exactly, and `r_0 = 0` for the bicycle's OCP
//!   (the point mass has no yaw state; the FB lines start on the centre line's curvature);
//! * times: `t_0 = 0`, increasing, `t_N = time`, lap times summing to `time`;
//! * every number finite; the SCP's defect at most [`MAX_DEFECT`].

use super::model::{State, Tyres, Vehicle};
use super::track::Track;
use super::{Method, Plan};
use crate::error::{Error, Result};

/// Largest defect of a returned OCP solution (a non-converged MF iterate may be returned with
/// status `max-iterations` if it is at least this consistent).
pub const MAX_DEFECT: f64 = 1e-3;

/// Check a plan (see the module documentation); a failure is a `numerical` error.
pub fn check_plan(p: &Plan, track: &Track) -> Result<()> {
    let fail = |what: String| Err(Error::numerical(format!("the computed race line failed its check: {what}")));
    let n = p.s.len();
    let arrays: [(&str, &Vec<f64>); 17] = [
        ("s", &p.s),
        ("t", &p.t),
        ("x", &p.x),
        ("y", &p.y),
        ("n", &p.n),
        ("v", &p.v),
        ("ax", &p.ax),
        ("ay", &p.ay),
        ("delta", &p.delta),
        ("psi", &p.psi),
        ("xi", &p.xi),
        ("vy", &p.vy),
        ("r", &p.r),
        ("alphaF", &p.alpha_f),
        ("alphaR", &p.alpha_r),
        ("lapTimes", &p.lap_times),
        ("s", &p.s),
    ];
    for (name, a) in arrays {
        if name != "lapTimes" && a.len() != n {
            return fail(format!("{name} has {} samples, not {n}", a.len()));
        }
        if let Some(i) = a.iter().position(|v| !v.is_finite()) {
            return fail(format!("{name}[{i}] is not finite"));
        }
    }
    if !p.time.is_finite() || p.time <= 0.0 || !p.defect.is_finite() {
        return fail("the time or the defect is not finite".into());
    }
    let w = track.half_width();
    if let Some(i) = p.n.iter().position(|v| v.abs() > w + 1e-6) {
        return fail(format!("n[{i}] = {} leaves the track (half-width {w})", p.n[i]));
    }
    let mf = matches!(p.vehicle, Vehicle::Bicycle { tyres: Tyres::MagicFormula(_), .. }) && p.method == Method::Ocp;
    if mf {
        if let Vehicle::Bicycle { chassis, tyres: Tyres::MagicFormula(m) } = p.vehicle {
            let (lo, hi) = m.ax_range(&chassis);
            if let Some(i) = p.ax.iter().position(|a| *a < lo - 1e-9 || *a > hi + 1e-9) {
                return fail(format!("ax[{i}] = {} is outside the friction-ellipse range [{lo:.3}, {hi:.3}]", p.ax[i]));
            }
            for (name, a) in [("alphaF", &p.alpha_f), ("alphaR", &p.alpha_r)] {
                if let Some(i) = a.iter().position(|v| v.abs() > m.alpha_max + 1e-4) {
                    return fail(format!("{name}[{i}] = {} exceeds the slip bound {}", a[i], m.alpha_max));
                }
            }
        }
    } else {
        let a2 = p.a_max * p.a_max * (1.0 + 1e-6);
        if let Some(i) = (0..n).position(|i| p.ax[i] * p.ax[i] + p.ay[i] * p.ay[i] > a2) {
            return fail(format!("|a| = {} > aMax = {} at node {i}", p.ax[i].hypot(p.ay[i]), p.a_max));
        }
    }
    if p.n[0] != 0.0 || p.xi[0].abs() > 1e-12 || p.vy[0] != 0.0 || (p.method == Method::Ocp && matches!(p.vehicle, Vehicle::Bicycle { .. }) && p.r[0] != 0.0) || p.v[0] != p.v0 {
        return fail("the start is not on the centre line, aligned, at v0 with vy = r = 0".into());
    }
    if p.t[0] != 0.0 || p.t.windows(2).any(|w| !(w[1] > w[0])) || (p.t[n - 1] - p.time).abs() > 1e-9 * p.time {
        return fail("the times do not increase from 0 to the lap time".into());
    }
    let laps: f64 = p.lap_times.iter().sum();
    if (laps - p.time).abs() > 1e-9 * p.time {
        return fail("the lap times do not add up to the total time".into());
    }
    if p.defect > MAX_DEFECT {
        return fail(format!(
            "the dynamics defect {:.2e} is above {MAX_DEFECT:e} after {} SCP iterations ({}: {}); raise maxIterations or use a larger ds",
            p.defect,
            p.iterations,
            p.status.as_str(),
            p.reason
        ));
    }
    Ok(())
}

/// The result of [`resimulate`].
#[derive(Debug, Clone, PartialEq)]
pub struct Resimulation {
    /// Time at which the simulated car crosses the finish normal (s).
    pub finish_time: f64,
    /// Largest distance between the simulated position at the plan's node times and the plan's
    /// nodes (m).
    pub max_deviation: f64,
    /// Distance at the final time (m).
    pub final_deviation: f64,
}

/// Invariant I11: simulate the **time-domain** model (§1.2: global `X, Y, ψ, vx, vy, r`; the
/// point mass: `X, Y, ψ, v`) open loop, with the plan's inputs held constant on each
/// `[t_i, t_{i+1})` (RK4, `substeps` steps per interval), from the plan's start, and compare.
pub fn resimulate(p: &Plan, substeps: usize) -> Resimulation {
    let n = p.s.len();
    let m = substeps.max(1);
    // Global state: X, Y, ψ, vx, vy, r.
    let mut g: [f64; 6] = [p.x[0], p.y[0], p.psi[0], p.v[0], p.vy[0], p.r[0]];
    let vehicle = p.vehicle;
    let rhs = |g: &[f64; 6], u: [f64; 2]| -> [f64; 6] {
        let (s, c) = g[2].sin_cos();
        match vehicle {
            Vehicle::PointMass => {
                let v = g[3];
                [v * c, v * s, u[1] / v, u[0], 0.0, 0.0]
            }
            Vehicle::Bicycle { chassis, .. } => {
                let x: State = [0.0, 0.0, g[3], g[4], g[5]];
                let f = vehicle.forces(&x, &u);
                let cd = u[1].cos();
                [
                    g[3] * c - g[4] * s,
                    g[3] * s + g[4] * c,
                    g[5],
                    u[0],
                    (f[1] + f[0] * cd) / chassis.m - g[5] * g[3],
                    (chassis.lf * f[0] * cd - chassis.lr * f[1]) / chassis.jz,
                ]
            }
        }
    };
    let mut max_dev = 0.0f64;
    for i in 0..n - 1 {
        let u = match vehicle {
            Vehicle::PointMass => [p.ax[i], p.ay[i]],
            Vehicle::Bicycle { .. } => [p.ax[i], p.delta[i]],
        };
        let dt = (p.t[i + 1] - p.t[i]) / m as f64;
        for _ in 0..m {
            let add = |a: &[f64; 6], k: &[f64; 6], h: f64| {
                let mut b = *a;
                for j in 0..6 {
                    b[j] += h * k[j];
                }
                b
            };
            let k1 = rhs(&g, u);
            let k2 = rhs(&add(&g, &k1, 0.5 * dt), u);
            let k3 = rhs(&add(&g, &k2, 0.5 * dt), u);
            let k4 = rhs(&add(&g, &k3, dt), u);
            for j in 0..6 {
                g[j] += dt / 6.0 * (k1[j] + 2.0 * k2[j] + 2.0 * k3[j] + k4[j]);
            }
        }
        max_dev = max_dev.max((g[0] - p.x[i + 1]).hypot(g[1] - p.y[i + 1]));
    }
    let final_dev = (g[0] - p.x[n - 1]).hypot(g[1] - p.y[n - 1]);
    // Finish normal: the line through the plan's last point along the track normal; the
    // simulated car is `d` ahead of it along the track tangent at the finish.
    let psi_t = p.psi[n - 1] - p.xi[n - 1];
    let d = (g[0] - p.x[n - 1]) * psi_t.cos() + (g[1] - p.y[n - 1]) * psi_t.sin();
    let speed = g[3].hypot(g[4]).max(1e-9);
    let along = (g[2] - psi_t).cos().max(1e-9);
    let finish_time = p.time - d / (speed * along);
    Resimulation { finish_time, max_deviation: max_dev, final_deviation: final_dev }
}
