//! Race line (spec seed001 §4.4, §6): reference lap times, invariants I1 I2 I5 I7 I8 I9 I11
//! I18 I20, bad input. Default grids are coarse (ds 2 m for the bicycle, within 0.1 % of the
//! ds 1 m references); `KINOLAB_LONG=1` runs the ds 1 m campaign and 3 laps.

use kinolab::raceline::{self, verify, Method, Request, Shape, Vehicle};
use kinolab::ErrorKind;

fn long() -> bool {
    std::env::var("KINOLAB_LONG").is_ok_and(|v| v == "1")
}

#[track_caller]
fn rel(got: f64, want: f64, tol: f64) {
    assert!(((got - want) / want).abs() <= tol, "got {got}, want {want} (rel tol {tol:e})");
}

fn req(shape: Shape, laps: usize, vehicle: Vehicle, method: Method, ds: f64) -> Request {
    Request { shape, laps, vehicle, method, ds, ..Request::default() }
}

fn ellipse() -> Shape {
    Shape::thesis_ellipse()
}

/// I1, I2, I18 and the time sum on any returned plan (the core checks them too; this is the
/// independent test).
fn invariants(p: &raceline::Plan) {
    let n = p.s.len();
    for i in 0..n {
        assert!(p.n[i].abs() <= p.half_width + 1e-6, "I1 at {i}: n = {}", p.n[i]);
        if !matches!(p.vehicle, Vehicle::Bicycle { tyres: raceline::Tyres::MagicFormula(_), .. }) || p.method != Method::Ocp {
            assert!(p.ax[i].powi(2) + p.ay[i].powi(2) <= p.a_max.powi(2) * (1.0 + 1e-6), "I2 at {i}");
        }
    }
    assert_eq!((p.n[0], p.xi[0], p.vy[0], p.v[0]), (0.0, 0.0, 0.0, p.v0), "I18");
    if p.method == Method::Ocp && matches!(p.vehicle, Vehicle::Bicycle { .. }) {
        assert_eq!(p.r[0], 0.0, "I18");
    }
    let sum: f64 = p.t.windows(2).map(|w| w[1] - w[0]).sum();
    rel(sum, p.time, 1e-12);
    rel(p.lap_times.iter().sum(), p.time, 1e-12);
}

#[test]
fn i20_track_geometry() {
    let t = raceline::Track::new(&ellipse(), 5.0).unwrap();
    assert!((t.length() - 453.963).abs() < 0.01, "{}", t.length());
    let (lo, hi) = t.curvature_range();
    assert!((lo - 0.004986).abs() < 2e-6 && (hi - 0.046914).abs() < 2e-6, "{lo} {hi}");
    let f = raceline::Track::new(&Shape::Flower, 5.0).unwrap();
    assert!((f.length() - 1439.772).abs() < 0.01, "{}", f.length());
    let (lo, hi) = f.curvature_range();
    assert!((lo + 0.01875).abs() < 1e-5 && (hi - 0.01528).abs() < 1e-5, "{lo} {hi}");
    // The start of the ellipse: (45, 0) heading +Y; a lap later the heading has turned by 2π.
    let p = t.at(0.0);
    assert!((p.x - 45.0).abs() < 1e-9 && p.y.abs() < 1e-9 && (p.psi - std::f64::consts::FRAC_PI_2).abs() < 1e-9);
    let q = t.at(t.length() + 1.0);
    let r = t.at(1.0);
    assert!((q.psi - r.psi - std::f64::consts::TAU).abs() < 1e-9 && (q.x - r.x).abs() < 1e-9);
    // The printed 45 × 90 ellipse (spec §2.1): 435.98 m.
    let e90 = raceline::Track::new(&Shape::Ellipse { a: 45.0, b: 90.0 }, 5.0).unwrap();
    assert!((e90.length() - 435.980).abs() < 0.01);
}

#[test]
fn centerline_spline_through_ellipse_points_matches_the_ellipse() {
    let k = 64;
    let (x, y): (Vec<f64>, Vec<f64>) = (0..k)
        .map(|i| {
            let t = i as f64 * std::f64::consts::TAU / k as f64;
            (45.0 * t.cos(), 95.0 * t.sin())
        })
        .unzip();
    let t = raceline::Track::new(&Shape::Centerline { x, y }, 5.0).unwrap();
    rel(t.length(), 453.963, 2e-4);
    let (lo, hi) = t.curvature_range();
    rel(hi, 0.046914, 0.02);
    rel(lo, 0.004986, 0.05);
}

#[test]
fn bad_tracks_get_clear_errors() {
    let err = |shape: Shape, w: f64| raceline::Track::new(&shape, w).unwrap_err();
    let e = err(Shape::Centerline { x: vec![0.0; 5], y: vec![0.0; 5] }, 5.0);
    assert_eq!(e.message(), "a centre line needs at least 8 points (got 5)");
    // A figure eight crosses itself.
    let (x, y): (Vec<f64>, Vec<f64>) = (0..16)
        .map(|i| {
            let t = i as f64 * std::f64::consts::TAU / 16.0;
            (100.0 * t.sin(), 50.0 * (2.0 * t).sin())
        })
        .unzip();
    let e = err(Shape::Centerline { x, y }, 2.0);
    assert!(e.message().contains("crosses itself"), "{}", e.message());
    // A small circle (radius 10) with half-width 10.
    let (x, y): (Vec<f64>, Vec<f64>) = (0..12)
        .map(|i| {
            let t = i as f64 * std::f64::consts::TAU / 12.0;
            (10.0 * t.cos(), 10.0 * t.sin())
        })
        .unzip();
    let e = err(Shape::Centerline { x: x.clone(), y: y.clone() }, 10.0);
    assert!(e.message().contains("too tight for the half-width 10 m"), "{}", e.message());
    // Clockwise.
    let xr: Vec<f64> = x.iter().rev().copied().collect();
    let yr: Vec<f64> = y.iter().rev().copied().collect();
    let e = err(Shape::Centerline { x: xr, y: yr }, 2.0);
    assert!(e.message().contains("clockwise"), "{}", e.message());
    // A closed ring (the last point repeats the first) is the same track.
    let (mut xc, mut yc) = (x.clone(), y.clone());
    xc.push(x[0]);
    yc.push(y[0]);
    let ring = raceline::Track::new(&Shape::Centerline { x: xc, y: yc }, 2.0).unwrap();
    let open = raceline::Track::new(&Shape::Centerline { x: x.clone(), y: y.clone() }, 2.0).unwrap();
    assert_eq!(ring.length(), open.length());
    // Any other repeated point is an error.
    let (mut xd, mut yd) = (x.clone(), y.clone());
    xd.insert(4, x[4]);
    yd.insert(4, y[4]);
    let e = err(Shape::Centerline { x: xd, y: yd }, 2.0);
    assert!(e.message().starts_with("centre-line points 4 and 5 coincide"), "{}", e.message());
    let mut xn = x.clone();
    xn[3] = f64::NAN;
    let e = err(Shape::Centerline { x: xn, y: y.clone() }, 2.0);
    assert_eq!(e.message(), "track.x[3] must be finite (got NaN)");
    assert_eq!(e.kind(), ErrorKind::InvalidInput);
    let e = err(ellipse(), -1.0);
    assert!(e.message().contains("half-width must be > 0"));
    let e = raceline::plan(&Request { laps: 0, ..Request::default() }).unwrap_err();
    assert_eq!(e.message(), "laps must be between 1 and 5 (got 0)");
    let e = raceline::plan(&Request { ds: 0.01, ..Request::default() }).unwrap_err();
    assert!(e.message().contains("ds must be >= 0.25"));
}

/// Spec §4.4 QSS baselines: centre line + FB 18.711 / 48.425 s, minimum curvature + FB
/// 18.253 / 44.013 s (ds 1 m). The discrete curvature differs from the prototype's, hence 0.3 %.
#[test]
fn quasi_steady_baselines() {
    for (shape, centre, mincurv, path) in [(ellipse(), 18.711, 18.253, 439.5), (Shape::Flower, 48.425, 44.013, 1388.9)] {
        let c = raceline::plan(&req(shape.clone(), 1, Vehicle::PointMass, Method::Centerline, 1.0)).unwrap();
        invariants(&c);
        rel(c.time, centre, 3e-3);
        let m = raceline::plan(&req(shape, 1, Vehicle::PointMass, Method::MinCurvature, 1.0)).unwrap();
        invariants(&m);
        rel(m.time, mincurv, 3e-3);
        rel(m.path_length, path, 2e-3);
        assert!(m.time < c.time);
    }
}

/// §4.4 on the thesis ellipse, linear bicycle: 1 lap 18.058 s, 2 laps 35.261 s (ds 1; the
/// default ds 2 within 0.2 %); I7 additivity (lap 2 17.15 s, T(2) − T(1) = 17.20 ± 0.05 s);
/// I5 method ordering; I11 time-domain re-simulation; the point mass: I8 (≤ 0.2 % from the
/// bicycle), I9 (|T(4) − T(2)|/T ≤ 0.1 %), I12 (FB on the OCP path within 0.5 %).
#[test]
fn ellipse_reference_times_and_invariants() {
    let ds = if long() { 1.0 } else { 2.0 };
    let p = raceline::plan(&req(ellipse(), 1, Vehicle::linear_bicycle(), Method::Ocp, ds)).unwrap();
    invariants(&p);
    eprintln!("ellipse 1 lap: T = {} in {} iterations, defect {:e}, status {:?}", p.time, p.iterations, p.defect, p.status);
    assert_eq!(p.status, raceline::Status::Converged);
    assert!(p.defect <= 1e-6);
    rel(p.time, 18.058, 2e-3);
    // I5 method ordering (spec 18.06 < 18.25 < 18.71).
    let m = raceline::plan(&req(ellipse(), 1, Vehicle::linear_bicycle(), Method::MinCurvature, ds)).unwrap();
    let c = raceline::plan(&req(ellipse(), 1, Vehicle::linear_bicycle(), Method::Centerline, ds)).unwrap();
    assert!(p.time <= m.time && m.time <= c.time, "{} {} {}", p.time, m.time, c.time);
    // I11 time-domain re-simulation (spec: 18.059 vs 18.058 s, deviation 0.117 m).
    let sim = verify::resimulate(&p, 8);
    eprintln!("I11: finish {} vs {}, max deviation {} m, final {} m", sim.finish_time, p.time, sim.max_deviation, sim.final_deviation);
    rel(sim.finish_time, p.time, 1e-3);
    assert!(sim.max_deviation <= 0.2, "{}", sim.max_deviation);
    // Shape (§4.4): corner minima ≈ 13 m/s, |a| on the circle almost everywhere, apexes at the
    // inner edge.
    let vmin = p.v.iter().skip(20).fold(f64::INFINITY, |a, b| a.min(*b));
    assert!((12.5..13.5).contains(&vmin), "{vmin}");
    let on = p.ax.iter().zip(&p.ay).filter(|(a, b)| a.hypot(**b) >= 9.99).count();
    assert!(on as f64 >= 0.9 * p.ax.len() as f64, "{on} of {}", p.ax.len());
    assert!(p.n.iter().any(|n| *n > 4.999));

    // Two laps.
    let two = raceline::plan(&req(ellipse(), 2, Vehicle::linear_bicycle(), Method::Ocp, ds)).unwrap();
    invariants(&two);
    eprintln!("ellipse 2 laps: T = {} laps {:?} in {} iterations", two.time, two.lap_times, two.iterations);
    assert_eq!(two.status, raceline::Status::Converged);
    rel(two.time, 35.261, 2e-3);
    assert_eq!(two.lap_times.len(), 2);
    assert!((two.lap_times[0] - 18.112).abs() < 0.03 && (two.lap_times[1] - 17.151).abs() < 0.03, "{:?}", two.lap_times);
    assert!((two.time - p.time - 17.20).abs() < 0.05, "T(2) − T(1) = {}", two.time - p.time);

    // The point mass.
    let pm2 = raceline::plan(&req(ellipse(), 1, Vehicle::PointMass, Method::Ocp, 2.0)).unwrap();
    invariants(&pm2);
    assert_eq!(pm2.status, raceline::Status::Converged);
    rel(pm2.time, 18.059, 2e-3);
    let pm4 = raceline::plan(&req(ellipse(), 1, Vehicle::PointMass, Method::Ocp, 4.0)).unwrap();
    eprintln!("point mass: T(2) = {}, T(4) = {}, {} / {} iterations", pm2.time, pm4.time, pm2.iterations, pm4.iterations);
    rel(pm4.time, pm2.time, 1e-3);
    rel(pm2.time, p.time, 2e-3);
    if ds == 2.0 {
        let dn = pm2.n.iter().zip(&p.n).map(|(a, b)| (a - b).abs()).fold(0.0, f64::max);
        assert!(dn < 0.5, "the same line to within 0.5 m: {dn}");
    }
    let k = raceline::fb::polyline_curvature(&pm2.x, &pm2.y);
    let fb = raceline::fb::profile(&pm2.x, &pm2.y, &k, 10.0, 10.0, 100.0).unwrap();
    eprintln!("I12: FB on the OCP path {} vs {}", fb.time(), pm2.time);
    rel(fb.time(), pm2.time, 5e-3);
}

/// §4.4: flower 1 lap 42.275 s (ds 1; the default ds 4 with RK4 substeps, I10, within 0.2 %).
#[test]
fn ocp_linear_flower_one_lap() {
    let ds = if long() { 1.0 } else { 4.0 };
    let p = raceline::plan(&req(Shape::Flower, 1, Vehicle::linear_bicycle(), Method::Ocp, ds)).unwrap();
    invariants(&p);
    eprintln!("flower 1 lap: T = {} in {} iterations, defect {:e}", p.time, p.iterations, p.defect);
    assert_eq!(p.status, raceline::Status::Converged);
    rel(p.time, 42.275, 2e-3);
    let m = raceline::plan(&req(Shape::Flower, 1, Vehicle::linear_bicycle(), Method::MinCurvature, ds)).unwrap();
    assert!(p.time < m.time, "I5");
    let sim = verify::resimulate(&p, 8);
    rel(sim.finish_time, p.time, 1e-3);
    assert!(sim.max_deviation <= 0.2, "{}", sim.max_deviation);
}

/// §4.4: 3 laps 52.464 s (long campaign only).
#[test]
fn ocp_linear_ellipse_three_laps_long() {
    if !long() {
        return;
    }
    let p = raceline::plan(&req(ellipse(), 3, Vehicle::linear_bicycle(), Method::Ocp, 1.0)).unwrap();
    invariants(&p);
    eprintln!("ellipse 3 laps: T = {} laps {:?} in {} iterations, defect {:e}, {:?}", p.time, p.lap_times, p.iterations, p.defect, p.status);
    assert_eq!(p.status, raceline::Status::Converged);
    rel(p.time, 52.464, 2e-3);
    let two = raceline::plan(&req(ellipse(), 2, Vehicle::linear_bicycle(), Method::Ocp, 1.0)).unwrap();
    eprintln!("ellipse 2 laps: T = {}; T(3) − T(2) = {}", two.time, p.time - two.time);
    assert!((p.time - two.time - 17.20).abs() < 0.05, "I7");
}

/// I9 for the bicycle (long campaign): |T(1) − T(0.5)|/T ≤ 0.1 %.
#[test]
fn bicycle_grid_convergence_long() {
    if !long() {
        return;
    }
    let a = raceline::plan(&req(ellipse(), 1, Vehicle::linear_bicycle(), Method::Ocp, 1.0)).unwrap();
    let b = raceline::plan(&req(ellipse(), 1, Vehicle::linear_bicycle(), Method::Ocp, 0.5)).unwrap();
    eprintln!("I9: T(1) = {}, T(0.5) = {}", a.time, b.time);
    rel(a.time, b.time, 1e-3);
}

/// The experimental MF car (an SQP, spec §5.4) runs on the ellipse (spec §4.4: 18.255 s, ds 1;
/// 18.256 s, ds 2) and satisfies its own limits: slip bounds, |Fy| ≤ D, D ≥ 0,
/// (Fx/Fxmax)² ≤ 1, the friction-ellipse ax range (I3, I4). The default run is coarse (ds 4,
/// 100 iterations in all); the long one runs ds 2 and the flower, where the thesis found no
/// optimum (spec: 42.806 s, IPOPT at ds 2).
#[test]
fn mf_bicycle_runs() {
    let mut cases = vec![(ellipse(), if long() { 2.0 } else { 4.0 }, if long() { 160 } else { 100 }, 18.256)];
    if long() {
        cases.push((Shape::Flower, 4.0, 160, 42.806));
    }
    for (shape, ds, budget, spec) in cases {
        let r = Request { max_iterations: Some(budget), ..req(shape, 1, Vehicle::mf_bicycle(), Method::Ocp, ds) };
        let p = raceline::plan(&r).unwrap();
        invariants(&p);
        eprintln!("MF: T = {} in {} iterations, defect {:e}, {:?}: {}", p.time, p.iterations, p.defect, p.status, p.reason);
        // It stops with a stated reason and a valid lap (the plan's own check: defect ≤ 1e−3).
        assert!(!p.reason.is_empty());
        assert!(p.defect <= 1e-3);
        assert_eq!(p.v0, 15.0);
        assert!(p.iterations <= budget);
        assert!(p.alpha_f.iter().chain(&p.alpha_r).all(|a| a.abs() <= 0.175 + 1e-4));
        assert!(p.ax.iter().all(|a| (-9.579..=8.347).contains(a)));
        let (mf, chassis) = (raceline::MagicFormula::default(), raceline::Chassis::default());
        for i in 0..p.s.len() {
            let x = [p.n[i], p.xi[i], p.v[i], p.vy[i], p.r[i]];
            let f = p.vehicle.forces(&x, &[p.ax[i], p.delta[i]]);
            let l = mf.loads(&chassis, p.ax[i]);
            for ((fy, d), usage) in f.iter().zip(l.d).zip(l.usage) {
                assert!(d >= 0.0 && usage <= 1.0, "I3 at {i}");
                assert!(fy.abs() <= d * (1.0 + 1e-12), "I3 at {i}: |Fy| = {} > D = {d}", fy.abs());
            }
        }
        // Within 0.15 % of the spec's IPOPT time (the SQP: ellipse ds 4 18.2607 s, +0.03 %;
        // flower ds 4 about 42.815 s, +0.02 %; the first-order SCP it replaced stopped 0.23 % and
        // 0.42 % above), and not below it by more than the grid allows.
        assert!(p.time > spec * 0.999 && p.time < spec * 1.0015, "{}", p.time);
        assert!(p.defect <= 1e-4, "{}", p.defect);
        // The ellipse converges by the stated test (ds 4: 60 iterations, 18.26068 s; ds 2: 44,
        // 18.25503 s against IPOPT's 18.256 s); the flower stalls near 42.815 s (ds 4).
        if spec < 20.0 {
            assert_eq!(p.status, raceline::Status::Converged, "{}", p.reason);
        }
    }
}

#[test]
fn mf_tyre_facts() {
    let mf = raceline::MagicFormula::default();
    let c = raceline::Chassis::default();
    let l = mf.loads(&c, 0.0);
    assert!((l.fz[0] - 7875.5).abs() < 0.1 && (l.fz[1] - 7324.8).abs() < 0.1);
    assert!((l.b[0] - 7.81).abs() < 0.01 && (l.b[1] - 8.08).abs() < 0.01);
    let zero = raceline::MagicFormula { radicand_min: 0.0, ..mf };
    let (lo, hi) = zero.ax_range(&c);
    assert!((lo + 9.579).abs() < 1e-3 && (hi - 8.347).abs() < 1e-3, "{lo} {hi}");
    // I16: understeer gradient of the linear car.
    let k = Vehicle::linear_bicycle().understeer_gradient();
    assert!((k - 3.051e-3).abs() < 1e-6, "{k}");
    // §4.5 eigenvalues: |λ| = 17.1 at 10 m/s.
    assert!((Vehicle::linear_bicycle().lateral_eigenvalue(10.0) - 17.1).abs() < 0.05);
}

/// I14 similarity (point mass, exact on a similar grid): lengths × 4, v0 × 2 → T × 2;
/// I15 monotonicity: a wider track or a larger aMax never makes the lap slower.
#[test]
fn similarity_and_monotonicity() {
    let base = Request { vehicle: Vehicle::PointMass, ds: 4.0, ..Request::default() };
    let a = raceline::plan(&base).unwrap();
    let big = Request { shape: Shape::Ellipse { a: 180.0, b: 380.0 }, half_width: 20.0, ds: 16.0, v0: Some(20.0), ..base.clone() };
    let b = raceline::plan(&big).unwrap();
    eprintln!("I14: T = {} and {} (ratio {})", a.time, b.time, b.time / a.time);
    rel(b.time / a.time, 2.0, 1e-4);
    let wide = raceline::plan(&Request { half_width: 6.0, ..base.clone() }).unwrap();
    assert!(wide.time <= a.time * (1.0 + 1e-3), "wider: {} vs {}", wide.time, a.time);
    for m in [Method::Centerline, Method::MinCurvature] {
        let lo = raceline::plan(&Request { method: m, ..base.clone() }).unwrap();
        let hi = raceline::plan(&Request { method: m, a_max: 12.0, ..base.clone() }).unwrap();
        assert!(hi.time < lo.time);
    }
}

/// Not a test of speed (benches/raceline.rs is): with KINOLAB_TIMING=1, print how long the
/// reference cases take in the test profile.
#[test]
fn timing_report() {
    if std::env::var("KINOLAB_TIMING").is_err() {
        return;
    }
    for (name, r) in [
        ("bicycle ellipse ds2", req(ellipse(), 1, Vehicle::linear_bicycle(), Method::Ocp, 2.0)),
        ("bicycle flower ds4", req(Shape::Flower, 1, Vehicle::linear_bicycle(), Method::Ocp, 4.0)),
        ("point mass ellipse ds4", req(ellipse(), 1, Vehicle::PointMass, Method::Ocp, 4.0)),
        ("MF ellipse ds4", req(ellipse(), 1, Vehicle::mf_bicycle(), Method::Ocp, 4.0)),
        ("min-curvature flower ds2", req(Shape::Flower, 1, Vehicle::linear_bicycle(), Method::MinCurvature, 2.0)),
    ] {
        if r.method == Method::MinCurvature {
            let t = raceline::Track::new(&r.shape, 5.0).unwrap();
            let nodes = t.sample(t.length() / 720.0, 720);
            let t0 = std::time::Instant::now();
            let (_, it) = raceline::mincurv::solve(&nodes, 5.0).unwrap();
            eprintln!("  min-curvature QP alone: {:.4} s, {it} clarabel iterations", t0.elapsed().as_secs_f64());
        }
        let t0 = std::time::Instant::now();
        let p = raceline::plan(&r).unwrap();
        eprintln!("{name}: {:.3} s wall, T = {:.4}, {} iterations, {:?}", t0.elapsed().as_secs_f64(), p.time, p.iterations, p.status);
    }
}

/// Not a test (like `timing_report`): with `KINOLAB_DIAG=mf-ellipse|mf-flower|flower|ellipse`,
/// print the SCP's per-iteration history of that case (time, defect, trust radius, accepted).
#[test]
fn diag_history() {
    let Ok(which) = std::env::var("KINOLAB_DIAG") else { return };
    let (shape, ds, veh, budget) = match which.as_str() {
        "mf-ellipse" => (ellipse(), 4.0, Vehicle::mf_bicycle(), 160),
        "mf-flower" => (Shape::Flower, 4.0, Vehicle::mf_bicycle(), 160),
        "flower" => (Shape::Flower, 2.0, Vehicle::linear_bicycle(), 60),
        _ => (ellipse(), 2.0, Vehicle::linear_bicycle(), 60),
    };
    let t0 = std::time::Instant::now();
    let r = Request { max_iterations: Some(budget), ..req(shape, 1, veh, Method::Ocp, ds) };
    let p = raceline::plan(&r).unwrap();
    for h in &p.history {
        eprintln!("{:4} T {:.6} d {:.2e} Δ {:.2e} {}", h.iteration, h.time, h.defect, h.trust_radius, h.accepted);
    }
    eprintln!("{which}: {:.2} s, T = {}, {} it, {:?}", t0.elapsed().as_secs_f64(), p.time, p.iterations, p.status);
}
