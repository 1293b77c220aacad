//! Race line (spec seed001 §6): the invariants not covered by `tests/raceline.rs` that are cheap
//! to test — I3 (MF forces), I10 (stiffness eigenvalues), I13 (mirror symmetry of the model and
//! of the discretised OCP), I16 (understeer on a steady circle), I17 (MF curve shape), I19
//! (kinematic sanity) — and seeded random closed centre lines, each of which must give a valid
//! lap with every method: inside the track, within the friction circle, its time equal to
//! ∫ ds / v along the driven line. `KINOLAB_LONG=1` runs more random tracks and the bicycle OCP
//! on each.

use kinolab::raceline::{self, fb, model, scp, Method, Plan, Request, Shape, Track, Vehicle};
use rand::rngs::SmallRng;
use rand::{Rng, SeedableRng};

fn long() -> bool {
    std::env::var("KINOLAB_LONG").is_ok_and(|v| v == "1")
}

#[track_caller]
fn rel(got: f64, want: f64, tol: f64) {
    assert!(((got - want) / want).abs() <= tol, "got {got}, want {want} (rel tol {tol:e})");
}

/// I13 at the model level: with κ → −κ, the mirrored state `(−n, −ξ, vx, −vy, −r)` and input
/// `(ax, −δ)` (point mass `(at, −an)`) give the mirrored derivative and the same Sf, for every
/// model; so does the RK4 step (which is what the OCP is built from).
#[test]
fn i13_mirror_symmetry_of_the_models() {
    let mirror = |x: &model::State| [-x[0], -x[1], x[2], -x[3], -x[4]];
    for vehicle in [Vehicle::PointMass, Vehicle::linear_bicycle(), Vehicle::mf_bicycle()] {
        let x: model::State = [1.3, 0.05, 21.0, 0.4, 0.3];
        let u: model::Input = [2.5, if matches!(vehicle, Vehicle::PointMass) { 7.0 } else { 0.08 }];
        let um = [u[0], -u[1]];
        let (d, sf) = vehicle.deriv(&x, &u, 0.02);
        let (dm, sfm) = vehicle.deriv(&mirror(&x), &um, -0.02);
        assert_eq!(sf, sfm);
        for (a, b) in mirror(&d).iter().zip(&dm) {
            assert!((a - b).abs() <= 1e-12 * a.abs().max(1.0), "{vehicle:?}: {d:?} vs {dm:?}");
        }
        let kap = [0.02, 0.021, 0.022];
        let kapm = kap.map(|k| -k);
        let (p, t) = model::rk4(&vehicle, &x, &u, 2.0, &kap);
        let (pm, tm) = model::rk4(&vehicle, &mirror(&x), &um, 2.0, &kapm);
        assert_eq!(t, tm);
        for (a, b) in mirror(&p).iter().zip(&pm) {
            assert!((a - b).abs() <= 1e-12 * a.abs().max(1.0));
        }
    }
}

/// The discretised OCP of the point mass on the ellipse, ds 4, built by hand from the public
/// pieces; `mirror` flips the sign of κ (the mirrored, clockwise track) and of the guess.
fn pm_problem(mirror: bool) -> (scp::Problem, scp::Iterate) {
    let track = Track::new(&Shape::thesis_ellipse(), 5.0).unwrap();
    let nn = (track.length() / 4.0).round() as usize;
    let h = track.length() / nn as f64;
    let sign = if mirror { -1.0 } else { 1.0 };
    let kappa: Vec<f64> = (0..=2 * nn).map(|k| sign * track.kappa(k as f64 * h / 2.0)).collect();
    let nodes = track.sample(h, nn);
    let x: Vec<f64> = nodes.iter().map(|p| p.x).collect();
    let y: Vec<f64> = nodes.iter().map(|p| p.y).collect();
    let k = fb::polyline_curvature(&x, &y);
    let prof = fb::profile(&x, &y, &k, 10.0, 9.5, 100.0).unwrap();
    let xs = (0..=nn).map(|i| [0.0, 0.0, prof.v[i], 0.0, 0.0]).collect();
    let us = (0..nn).map(|i| [prof.ax[i], sign * prof.v[i] * prof.v[i] * k[i]]).collect();
    let (x_lb, x_ub) = scp::state_bounds(5.0, 100.0);
    let (u_lb, u_ub) = scp::input_bounds(&Vehicle::PointMass, 10.0);
    let p = scp::Problem {
        vehicle: Vehicle::PointMass,
        intervals: nn,
        h,
        substeps: 1,
        kappa,
        x0: [0.0, 0.0, 10.0, 0.0, 0.0],
        x_lb,
        x_ub,
        u_lb,
        u_ub,
        a_max: Some(10.0),
        alpha_max: None,
        smoothing: 0.0,
        hessian: false,
    };
    (p, scp::Iterate { x: xs, u: us })
}

/// I13 on the whole SCP: the mirrored problem gives the same lap time and the mirrored line.
#[test]
fn i13_mirrored_track_same_time() {
    let (p, g) = pm_problem(false);
    let (pm, gm) = pm_problem(true);
    let a = scp::solve(&p, g, 60, &mut |_| true).unwrap();
    let b = scp::solve(&pm, gm, 60, &mut |_| true).unwrap();
    let (ta, tb): (f64, f64) = (a.dt.iter().sum(), b.dt.iter().sum());
    eprintln!("I13: T = {ta} and {tb} (mirrored), {} / {} iterations", a.iterations, b.iterations);
    assert_eq!(a.status, scp::Status::Converged);
    assert_eq!(b.status, scp::Status::Converged);
    rel(tb, ta, 1e-6);
    rel(ta, 18.062, 1e-3);
    let dn = a.iterate.x.iter().zip(&b.iterate.x).map(|(x, y)| (x[0] + y[0]).abs()).fold(0.0, f64::max);
    assert!(dn < 1e-3, "n changes sign: {dn}");
}

/// I10 (§4.5 table): |λ| of the linear car's (vy, r) subsystem is 17.1 /s at 10 m/s and 13.6 /s
/// at 13 m/s; at ds 4 with RK4 the guard's substeps keep the ellipse away from the bogus 17.40 s.
#[test]
fn i10_stiffness_guard() {
    let v = Vehicle::linear_bicycle();
    assert!((v.lateral_eigenvalue(10.0) - 17.1).abs() < 0.05);
    assert!((v.lateral_eigenvalue(13.0) - 13.6).abs() < 0.05);
    assert_eq!(Vehicle::PointMass.lateral_eigenvalue(10.0), 0.0);
    let p = raceline::plan(&Request { ds: 4.0, ..Request::default() }).unwrap();
    eprintln!("I10: ellipse ds 4: T = {}", p.time);
    rel(p.time, 18.058, 3e-3);
}

/// I16: the steady circle of the linear bicycle (atan slip, cos δ; §1.2) needs
/// δ = L/R + Kus·ay within 0.5 % for ay ≤ 8 m/s² (R = 50 and 100 m).
#[test]
fn i16_understeer_on_a_steady_circle() {
    let v = Vehicle::linear_bicycle();
    let kus = v.understeer_gradient();
    assert!((kus - 3.051e-3).abs() < 1e-6 && kus > 0.0);
    let l = v.wheelbase();
    for radius in [50.0f64, 100.0] {
        for ay_target in [2.0f64, 5.0, 8.0] {
            // The CG moves on the circle at speed V with r = V/R; ay = r·vx.
            let speed = (ay_target * radius).sqrt();
            // Unknowns vy, δ (vx from V): dvy/dt = 0 and dr/dt = 0 (Newton, numeric Jacobian).
            let res = |z: [f64; 2]| {
                let vx = (speed * speed - z[0] * z[0]).sqrt();
                let x: model::State = [0.0, 0.0, vx, z[0], speed / radius];
                let f = v.forces(&x, &[0.0, z[1]]);
                let c = z[1].cos();
                [(f[1] + f[0] * c) / 1550.0 - x[4] * vx, (1.33 * f[0] * c - 1.43 * f[1]) / 2800.0]
            };
            let mut z = [0.0, l / radius];
            for _ in 0..30 {
                let r0 = res(z);
                let mut j = [[0.0; 2]; 2];
                for k in 0..2 {
                    let mut zp = z;
                    zp[k] += 1e-7;
                    let rp = res(zp);
                    for i in 0..2 {
                        j[i][k] = (rp[i] - r0[i]) / 1e-7;
                    }
                }
                let det = j[0][0] * j[1][1] - j[0][1] * j[1][0];
                z[0] -= (j[1][1] * r0[0] - j[0][1] * r0[1]) / det;
                z[1] -= (j[0][0] * r0[1] - j[1][0] * r0[0]) / det;
            }
            let r = res(z);
            assert!(r[0].abs() < 1e-9 && r[1].abs() < 1e-9, "steady state not found: {r:?}");
            let vx = (speed * speed - z[0] * z[0]).sqrt();
            let ay = speed / radius * vx;
            let predicted = l / radius + kus * ay;
            eprintln!("I16: R = {radius}, ay = {ay:.2}: δ = {:.6}, L/R + Kus ay = {predicted:.6}", z[1]);
            rel(z[1], predicted, 5e-3);
        }
    }
}

/// I17: at ax = 0, Fy(α)/D rises monotonically to 1 at α* = 0.1974 (front), 0.1785 (rear).
#[test]
fn i17_magic_formula_curve_shape() {
    let mf = raceline::MagicFormula::default();
    let l = mf.loads(&raceline::Chassis::default(), 0.0);
    for (axle, c, e, want) in [(0, mf.c_f, mf.e_f, 0.1974), (1, mf.c_r, mf.e_r, 0.1785)] {
        let f = |a: f64| raceline::MagicFormula::force(l.d[axle], l.b[axle], c, e, a) / l.d[axle];
        let mut prev = 0.0;
        let mut peak = (0.0, 0.0);
        for k in 1..=6000 {
            let a = k as f64 * 1e-4;
            let v = f(a);
            if v > peak.1 {
                peak = (a, v);
            }
            if a < want - 1e-3 {
                assert!(v > prev, "not rising at α = {a}");
            }
            prev = v;
        }
        assert!((peak.0 - want).abs() < 5e-4 && (peak.1 - 1.0).abs() < 1e-7, "axle {axle}: peak {peak:?}");
        // Table of §1.5: MF(0.175)/D.
        let at = f(0.175);
        assert!((at - [0.9969, 0.9999][axle]).abs() < 1e-4, "{at}");
    }
}

/// A seeded random closed centre line: a star-shaped curve `ρ(θ) = R (1 + Σ a_k cos(kθ + φ_k))`
/// through 12 … 24 points, mean radius 80 … 200 m.
fn random_track(rng: &mut SmallRng) -> (Shape, f64) {
    let count = rng.gen_range(12..=24);
    let radius = rng.gen_range(80.0..200.0);
    let harmonics: Vec<(f64, f64)> = (2..=4).map(|_| (rng.gen_range(0.0..0.09), rng.gen_range(0.0..std::f64::consts::TAU))).collect();
    let (x, y) = (0..count)
        .map(|i| {
            let t = i as f64 * std::f64::consts::TAU / count as f64;
            let rho = radius * (1.0 + harmonics.iter().enumerate().map(|(k, (a, p))| a * ((k + 2) as f64 * t + p).cos()).sum::<f64>());
            (rho * t.cos(), rho * t.sin())
        })
        .unzip();
    (Shape::Centerline { x, y }, rng.gen_range(3.0..6.0))
}

/// The lap's own checks, recomputed from the returned samples: I1 (|n| ≤ w), I2 (the friction
/// circle), I18 (the start), I19 (v² grows at most by 2 aMax Δs), and the time: the sum of the
/// returned steps, and (within 0.5 %) the trapezoid ∫ ds / v along the driven line.
fn valid_lap(p: &Plan, tol19: f64) {
    let n = p.s.len();
    for i in 0..n {
        assert!(p.n[i].abs() <= p.half_width + 1e-6, "I1 at {i}");
        assert!(p.ax[i].powi(2) + p.ay[i].powi(2) <= p.a_max.powi(2) * (1.0 + 1e-6), "I2 at {i}");
    }
    assert_eq!((p.n[0], p.vy[0], p.v[0]), (0.0, 0.0, p.v0), "I18");
    assert!(p.xi[0].abs() < 1e-12);
    let mut integral = 0.0;
    for i in 0..n - 1 {
        let ds = (p.x[i + 1] - p.x[i]).hypot(p.y[i + 1] - p.y[i]);
        let (va, vb) = (p.v[i].hypot(p.vy[i]), p.v[i + 1].hypot(p.vy[i + 1]));
        integral += 2.0 * ds / (va + vb);
        let gain = p.v[i + 1].powi(2) - p.v[i].powi(2);
        assert!(gain <= 2.0 * p.a_max * ds * (1.0 + tol19) + 1e-9, "I19 at {i}: {gain} > 2 aMax Δs = {}", 2.0 * p.a_max * ds);
    }
    let sum: f64 = p.t.windows(2).map(|w| w[1] - w[0]).sum();
    rel(sum, p.time, 1e-12);
    rel(integral, p.time, 5e-3);
}

/// Seeded random centre lines (2 by default, 12 with `KINOLAB_LONG=1`; the point mass at ds 4): every method returns a
/// valid lap (or the track is rejected up front with an invalid-input error, e.g. a bend too
/// tight for the width); the OCP is never slower than the centre line, and not slower than the
/// minimum-curvature line (0.1 % slack for a local solver, spec I15).
#[test]
fn random_centre_lines_give_valid_laps() {
    let mut rng = SmallRng::seed_from_u64(12);
    let want = if long() { 12 } else { 2 };
    let (mut done, mut rejected) = (0, 0);
    while done < want {
        let (shape, w) = random_track(&mut rng);
        let track = match Track::new(&shape, w) {
            Ok(t) => t,
            Err(e) => {
                assert_eq!(e.kind(), kinolab::ErrorKind::InvalidInput, "{}", e.message());
                rejected += 1;
                assert!(rejected < 20, "too many random tracks rejected");
                continue;
            }
        };
        // The default budget (60 iterations) at ds 4: the point mass's SQP takes 6–17.
        let base = Request { shape, half_width: w, vehicle: Vehicle::PointMass, ds: 4.0, ..Request::default() };
        let c = raceline::plan(&Request { method: Method::Centerline, ..base.clone() }).unwrap();
        valid_lap(&c, 1e-9);
        let m = raceline::plan(&Request { method: Method::MinCurvature, ..base.clone() }).unwrap();
        valid_lap(&m, 1e-9);
        let o = raceline::plan(&base).unwrap();
        valid_lap(&o, 0.02);
        eprintln!(
            "track {done}: L = {:.1} m, κ ∈ [{:.4}, {:.4}], w {w:.2}: centre {:.3} s, min-curv {:.3} s, OCP {:.3} s ({} it, {:?}: {})",
            track.length(),
            track.curvature_range().0,
            track.curvature_range().1,
            c.time,
            m.time,
            o.time,
            o.iterations,
            o.status,
            o.reason
        );
        assert!(o.time <= c.time && o.time <= m.time * 1.001, "I5: {} {} {}", o.time, m.time, c.time);
        assert!(o.defect <= 1e-3);
        assert_eq!(o.status, raceline::Status::Converged, "{}", o.reason);
        if long() {
            let b = raceline::plan(&Request { vehicle: Vehicle::linear_bicycle(), ds: 2.0, max_iterations: Some(100), ..base.clone() }).unwrap();
            valid_lap(&b, 0.05);
            eprintln!("  bicycle: {:.3} s ({} it, {:?})", b.time, b.iterations, b.status);
            assert!((b.time - o.time).abs() <= 5e-3 * o.time, "I8 (the point mass at ds 4): {} vs {}", b.time, o.time);
        }
        done += 1;
    }
}
