//! The AGV model (spec §4.1, thesis (3.1)–(3.11)): a tricycle whose single front wheel is
//! both steered and driven.
//!
//! `(x, y)` is the rear-axle midpoint, `θ` the heading, `l` the wheelbase (rear axle to the
//! front wheel), `v` the **front-wheel** speed and `δ` the steering angle:
//!
//! ```text
//! ẋ = v cos θ cos δ,   ẏ = v sin θ cos δ,   θ̇ = (v / l) sin δ          (3.1)
//! v_r = v cos δ                                                          (3.2)
//! κ = tan δ / l,       κ′ = dκ/ds = δ̇ / (l v cos³ δ)                    (3.8)–(3.11)
//! ```
//!
//! κ′ is the derivative with respect to the **rear** arc length. The front wheel moves with
//! speed `v` in the direction `θ + δ`, which is why the forward path is `p + l τ` ([`super::forward`]).

use crate::geometry::Pose;

/// Curvature of the rear path produced by the steering angle `delta`: `tan δ / l`.
pub fn curvature_of_steering(delta: f64, wheelbase: f64) -> f64 {
    delta.tan() / wheelbase
}

/// The steering angle that follows curvature `kappa`: `atan(l κ)`, always in (−π/2, π/2).
/// Equal to `arg τ_f − arg τ` (front minus rear tangent), with no angle wrapping needed.
pub fn steering_of_curvature(kappa: f64, wheelbase: f64) -> f64 {
    (wheelbase * kappa).atan()
}

/// dκ/ds (rear arc length) produced by the steering rate `delta_rate` at front speed `v`:
/// `δ̇ / (l v cos³ δ)`. At `v = 0` the value is free (0/0) when `δ̇ = 0`; this returns 0 there,
/// the default of the spec (§4.4 step 1). `v = 0` with `δ̇ ≠ 0` is forbidden and validated
/// before this is called.
pub fn dcurvature_of_steering_rate(delta: f64, delta_rate: f64, v: f64, wheelbase: f64) -> f64 {
    if v == 0.0 {
        return 0.0;
    }
    let c = delta.cos();
    delta_rate / (wheelbase * v * c * c * c)
}

/// The steering rate that follows `dκ/ds` (rear arc length) at front speed `v`:
/// `δ̇ = l v cos³ δ · dκ/ds`.
pub fn steering_rate(delta: f64, dkappa: f64, v: f64, wheelbase: f64) -> f64 {
    let c = delta.cos();
    wheelbase * v * c * c * c * dkappa
}

/// The right-hand side of (3.1): `(ẋ, ẏ, θ̇)` at heading `theta` for the inputs `v`, `delta`.
pub fn rates(theta: f64, v: f64, delta: f64, wheelbase: f64) -> [f64; 3] {
    let (sd, cd) = delta.sin_cos();
    let (st, ct) = theta.sin_cos();
    [v * ct * cd, v * st * cd, v * sd / wheelbase]
}

/// Integrates (3.1) open loop from `start` over `[0, tf]` with `steps` classical Runge–Kutta
/// steps, the inputs given by `inputs(t) = (v, δ)`. Returns the pose at every step (`steps + 1`
/// poses, the first one `start`).
pub fn integrate(start: Pose, wheelbase: f64, tf: f64, steps: usize, inputs: impl Fn(f64) -> (f64, f64)) -> Vec<Pose> {
    let steps = steps.max(1);
    let h = tf / steps as f64;
    let f = |t: f64, s: [f64; 3]| {
        let (v, d) = inputs(t);
        rates(s[2], v, d, wheelbase)
    };
    let add = |s: [f64; 3], k: [f64; 3], c: f64| [s[0] + c * k[0], s[1] + c * k[1], s[2] + c * k[2]];
    let mut out = Vec::with_capacity(steps + 1);
    let mut s = [start.x, start.y, start.theta];
    out.push(start);
    for i in 0..steps {
        let t = i as f64 * h;
        let k1 = f(t, s);
        let k2 = f(t + h / 2.0, add(s, k1, h / 2.0));
        let k3 = f(t + h / 2.0, add(s, k2, h / 2.0));
        let k4 = f(t + h, add(s, k3, h));
        for j in 0..3 {
            s[j] += h / 6.0 * (k1[j] + 2.0 * k2[j] + 2.0 * k3[j] + k4[j]);
        }
        out.push(Pose::new(s[0], s[1], s[2]));
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn steering_and_curvature_are_inverse() {
        let l = 1.1;
        for &k in &[-2.0, -0.3, 0.0, 0.18931, 5.0] {
            let d = steering_of_curvature(k, l);
            assert!((curvature_of_steering(d, l) - k).abs() < 1e-12 * (1.0 + k.abs()));
            let dk = 0.07;
            let rate = steering_rate(d, dk, 2.5, l);
            assert!((dcurvature_of_steering_rate(d, rate, 2.5, l) - dk).abs() < 1e-14);
        }
    }

    #[test]
    fn constant_steering_drives_a_circle() {
        // δ = atan(l/R) gives a circle of radius R for the rear axle: after half a turn the
        // heading is π and the position (0, 2R).
        let (l, r, v) = (1.1, 4.0, 2.0);
        let d = steering_of_curvature(1.0 / r, l);
        let tf = std::f64::consts::PI * r / (v * d.cos());
        let poses = integrate(Pose::new(0.0, 0.0, 0.0), l, tf, 2000, |_| (v, d));
        let end = poses.last().unwrap();
        assert!((end.theta - std::f64::consts::PI).abs() < 1e-10, "{end:?}");
        assert!(end.x.abs() < 1e-10 && (end.y - 2.0 * r).abs() < 1e-10, "{end:?}");
    }
}
