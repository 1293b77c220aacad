//! Tests of the AGV dynamic path inversion (spec §4, invariants §5 "TOPI"): the thesis example
//! (§4.5) with the spec's corrected numbers, the endpoint and consistency invariants, an
//! open-loop integration of the model with the computed inputs, random cases and bad input.
// Native only (rand is a native dev-dependency); the wasm side is tests/wasm_common/agv.rs.
#![cfg(not(target_arch = "wasm32"))]

use kinolab::agv::{self, Request, AgvState};
use kinolab::numeric::quadrature::gauss_legendre_8;
use kinolab::ErrorKind;
use rand::rngs::SmallRng;
use rand::{Rng, SeedableRng};

#[track_caller]
fn near(got: f64, want: f64, tol: f64) {
    assert!((got - want).abs() <= tol, "got {got}, want {want} (tol {tol:e})");
}

fn thesis() -> agv::Plan {
    agv::plan(&Request::thesis_example()).expect("the thesis example is feasible")
}

/// A general case: curved ends, non-zero steering rates, moving at both ends.
fn general() -> Request {
    Request {
        start: AgvState::new(1.0, -2.0, 0.4, 0.8, 0.3, 0.15, -0.05),
        end: AgvState::new(12.0, 5.0, 1.3, 1.5, -0.2, -0.1, 0.08),
        wheelbase: 1.3,
        v_max: 2.5,
        a_max: 0.8,
        j_max: 0.6,
        eta: vec![13.0, 12.0],
        rest_dkappa: [0.0, 0.0],
    }
}

// ---- thesis example (spec §4.5) -------------------------------------------------------------

#[test]
fn thesis_rear_path_is_the_closed_form_eta3_spline() {
    let inv = thesis();
    let c = inv.rear().coefficients();
    let alpha = [0.0, 17.888544, 0.0, 0.0, -66.099034, 158.637681, -132.198067, 37.770876];
    let beta = [0.0, 0.0, 0.0, 0.0, 280.0, -672.0, 560.0, -160.0];
    for k in 0..8 {
        near(c[k].x, alpha[k], 1e-6);
        near(c[k].y, beta[k], 1e-9);
    }
    near(inv.rear_length(), 18.968681, 1e-6);
}

#[test]
fn thesis_forward_path_length_and_endpoints() {
    let inv = thesis();
    // Spec: sf = 19.117523 m (thesis 19.12).
    near(inv.forward_length(), 19.117523, 1e-6);
    assert!(inv.forward_length() > inv.rear_length());
    let f = inv.forward_samples(101).unwrap();
    near(f.x[0], 1.1, 1e-12);
    near(f.y[0], 0.0, 1e-12);
    near(f.x[100], 17.1, 1e-9);
    near(f.y[100], 8.0, 1e-9);
    near(f.s[100], inv.forward_length(), 0.0);
}

#[test]
fn thesis_minimum_time_and_speed_profile() {
    let inv = thesis();
    let sf = inv.forward_length();
    // The continuous optimum 7 + (sf − 49/6)/3 = 10.650285 s (thesis: 10.64 s, below this bound; E11).
    near(inv.tf(), 7.0 + (sf - 49.0 / 6.0) / 3.0, 1e-9);
    near(inv.tf(), 10.650285, 1e-6);
    // Fig. 3.8: full stop at t = 2, then a = 1 on [4, 5], cruise at vM from t = 7.
    let stops = inv.stops();
    assert_eq!(stops.len(), 1, "{stops:?}");
    near(stops[0], 2.0, 1e-9);
    let at = |t: f64| inv.state_at(t);
    near(at(2.0).v, 0.0, 1e-9);
    near(at(4.5).a, 1.0, 1e-9);
    near(at(7.0).v, 3.0, 1e-9);
    near(at(9.0).a, 0.0, 1e-9);
    // sref = 8.1667 m: the distance covered when the cruise begins at t = 7.
    near(at(7.0).s, 49.0 / 6.0, 1e-9);
    near(at(inv.tf()).s, sf, 1e-9);
}

#[test]
fn thesis_steering_extremes_and_range() {
    let inv = thesis();
    let (lo, hi) = inv.steering_extremes();
    // Spec: δmax = +0.20530 rad at t = 5.645 s, δmin = −0.20530 at t = 9.212 s (max |κ| = 0.18931 at
    // u = 0.2423 and 0.7577).
    near(hi.delta, 0.20530, 5e-6);
    near(lo.delta, -0.20530, 5e-6);
    near(hi.u, 0.2423, 1e-4);
    near(lo.u, 0.7577, 1e-4);
    // The spec prints 9.212 s for the minimum; the golden-section search on κ(u) and a dense
    // time grid (10⁵ samples) both put it at 9.2134 s (the maximum: 5.6456 s, spec 5.645).
    near(hi.t, 5.6456, 1e-4);
    near(lo.t, 9.2134, 1e-4);
    near((hi.delta.tan() / 1.1).abs(), 0.18931, 1e-5);
    let smp = inv.sample(4001).unwrap();
    let max = smp.delta.iter().cloned().fold(f64::NEG_INFINITY, f64::max);
    let min = smp.delta.iter().cloned().fold(f64::INFINITY, f64::min);
    assert!(max <= hi.delta + 1e-12 && max > hi.delta - 1e-5, "{max}");
    assert!(min >= lo.delta - 1e-12 && min < lo.delta + 1e-5, "{min}");
    // δ̇ range −0.155 … +0.215 rad/s (spec, analytic v).
    let rmax = smp.delta_rate.iter().cloned().fold(f64::NEG_INFINITY, f64::max);
    let rmin = smp.delta_rate.iter().cloned().fold(f64::INFINITY, f64::min);
    near(rmax, 0.215, 1e-3);
    near(rmin, -0.155, 1e-3);
    // One zero crossing of δ, at t ≈ 7.46 s.
    let crossings: Vec<f64> = (1..smp.trajectory.t.len())
        .filter(|&i| smp.delta[i - 1] > 1e-9 && smp.delta[i] <= 1e-9)
        .map(|i| smp.trajectory.t[i])
        .collect();
    assert_eq!(crossings.len(), 1, "{crossings:?}");
    near(crossings[0], 7.46, 0.01);
    near(smp.delta[0], 0.0, 1e-12);
    near(*smp.delta.last().unwrap(), 0.0, 1e-9);
}

#[test]
fn thesis_open_loop_simulation_reproduces_the_path() {
    let inv = thesis();
    let ol = inv.open_loop(20_000).unwrap();
    // Spec: final pose within 1e-5 m (2e-7 m measured), within 1e-4 m of Γ all along.
    assert!(ol.final_position_error < 1e-5, "{}", ol.final_position_error);
    assert!(ol.final_heading_error < 1e-6, "{}", ol.final_heading_error);
    assert!(ol.max_deviation < 1e-4, "{}", ol.max_deviation);
    assert_eq!(ol.poses.len(), 20_001);
}

// ---- invariants -----------------------------------------------------------------------------

#[test]
fn endpoint_states_are_met() {
    let req = general();
    let inv = agv::plan(&req).unwrap();
    let (a, b) = (inv.state_at(0.0), inv.state_at(inv.tf()));
    for (p, e) in [(a, req.start), (b, req.end)] {
        near(p.x, e.x, 1e-9);
        near(p.y, e.y, 1e-9);
        near(p.theta, e.theta, 1e-9);
        near(p.v, e.v, 1e-9);
        near(p.a, e.a, 1e-9);
        near(p.delta, e.delta, 1e-9);
        near(p.delta_rate, e.delta_rate, 1e-8);
        near(p.v_rear, e.v * e.delta.cos(), 1e-9);
    }
    // Γf starts and ends one wheelbase ahead along the end headings.
    let f = inv.forward_samples(50).unwrap();
    near(f.x[0], req.start.x + 1.3 * req.start.theta.cos(), 1e-9);
    near(f.y[0], req.start.y + 1.3 * req.start.theta.sin(), 1e-9);
    near(f.x[49], req.end.x + 1.3 * req.end.theta.cos(), 1e-9);
    near(f.y[49], req.end.y + 1.3 * req.end.theta.sin(), 1e-9);
    // Γf's heading leads Γ's by δ at the ends.
    near(f.theta[0], req.start.theta + req.start.delta, 1e-9);
    near(f.theta[49], req.end.theta + req.end.delta, 1e-9);
}

#[test]
fn two_forward_length_formulas_agree() {
    for req in [Request::thesis_example(), general()] {
        let inv = agv::plan(&req).unwrap();
        // ‖p_f′‖ from p_f′ = p′ + l dτ/du, integrated on 400 Gauss panels, against the table
        // built on ‖p′‖ √(1 + l²κ²).
        let n = 400;
        let direct: f64 = (0..n)
            .map(|i| gauss_legendre_8(i as f64 / n as f64, (i + 1) as f64 / n as f64, |u| inv.forward().speed_direct(inv.rear(), u)))
            .sum();
        near(inv.forward_length(), direct, 1e-9);
    }
}

#[test]
fn steering_is_the_angle_between_forward_and_rear_tangents() {
    let req = general();
    let inv = agv::plan(&req).unwrap();
    let l = req.wheelbase;
    // arg τf − arg τ from finite differences of the front-wheel position, against atan(l κ).
    let front = |u: f64| {
        let d = inv.rear().derivatives(u);
        d[0] + l * d[1].normalize()
    };
    for i in 1..40 {
        let u = i as f64 / 40.0;
        let h = 1e-5;
        let tf = (front(u + h) - front(u - h)) / (2.0 * h);
        let d = inv.rear().derivatives(u);
        let angle = d[1].perp_dot(tf).atan2(d[1].dot(tf));
        let p = inv.rear().at_u(u);
        near(angle, (l * p.kappa).atan(), 1e-8);
        assert!(angle.abs() < std::f64::consts::FRAC_PI_2);
    }
}

#[test]
fn steering_rate_is_the_time_derivative_of_steering() {
    let inv = agv::plan(&general()).unwrap();
    let tf = inv.tf();
    let h = 1e-5;
    for i in 1..50 {
        let t = tf * i as f64 / 50.0;
        let fd = (inv.state_at(t + h).delta - inv.state_at(t - h).delta) / (2.0 * h);
        let p = inv.state_at(t);
        near(p.delta_rate, fd, 1e-7);
        // and δ is atan(l κ) of the rear curvature at u(t), and κ = tan δ / l.
        near(p.delta, (1.3 * p.kappa).atan(), 1e-15);
    }
}

#[test]
fn speed_plan_respects_the_bounds_and_covers_the_forward_path() {
    let req = general();
    let inv = agv::plan(&req).unwrap();
    let smp = inv.sample(2001).unwrap();
    for i in 0..smp.trajectory.t.len() {
        assert!(smp.v[i] >= -1e-9 && smp.v[i] <= req.v_max + 1e-9, "v = {}", smp.v[i]);
        assert!(smp.a[i].abs() <= req.a_max + 1e-9, "a = {}", smp.a[i]);
        assert!(smp.j[i].abs() <= req.j_max + 1e-12, "j = {}", smp.j[i]);
        assert!(smp.trajectory.v[i] <= smp.v[i] + 1e-15);
    }
    near(*smp.s.last().unwrap(), inv.forward_length(), 1e-9);
    assert!(smp.s.windows(2).all(|w| w[1] >= w[0] - 1e-12));
}

#[test]
fn open_loop_simulation_reproduces_a_general_path() {
    let inv = agv::plan(&general()).unwrap();
    let ol = inv.open_loop(20_000).unwrap();
    assert!(ol.final_position_error < 1e-6, "{}", ol.final_position_error);
    assert!(ol.final_heading_error < 1e-6, "{}", ol.final_heading_error);
    assert!(ol.max_deviation < 1e-6, "{}", ol.max_deviation);
}

#[test]
fn mirror_image_mirrors_the_steering() {
    // Reflecting the problem in the x axis negates y, θ, δ, δ̇ and keeps tf and the lengths.
    let req = general();
    let m = |s: AgvState| AgvState { y: -s.y, theta: -s.theta, delta: -s.delta, delta_rate: -s.delta_rate, ..s };
    let mirrored = Request { start: m(req.start), end: m(req.end), ..req.clone() };
    let (a, b) = (agv::plan(&req).unwrap(), agv::plan(&mirrored).unwrap());
    near(b.tf(), a.tf(), 1e-9 * a.tf());
    near(b.forward_length(), a.forward_length(), 1e-10);
    for i in 0..=20 {
        let t = a.tf() * i as f64 / 20.0;
        let (p, q) = (a.state_at(t), b.state_at(t));
        near(q.delta, -p.delta, 1e-9);
        near(q.y, -p.y, 1e-8);
    }
}

#[test]
fn random_requests_never_panic_and_meet_the_invariants() {
    let mut rng = SmallRng::seed_from_u64(3);
    let (mut ok, mut err) = (0, 0);
    for _ in 0..300 {
        let v_max = rng.gen_range(0.5..4.0);
        let a_max = rng.gen_range(0.3..2.0);
        let j_max = rng.gen_range(0.2..2.0);
        // Boundary states from which the bounds can be kept: a decelerating start must be able to
        // cut the deceleration before v < 0 (v ≥ a²/2j), an accelerating one before v > vMax; the
        // end mirrored. Other states are rejected by the planner as infeasible (tested elsewhere).
        let state = |rng: &mut SmallRng, x: f64, y: f64, at_end: bool| loop {
            let v = if rng.gen_bool(0.2) { 0.0 } else { rng.gen_range(0.0..v_max) };
            let a = rng.gen_range(-a_max..a_max);
            let room = if (a < 0.0) != at_end { v } else { v_max - v };
            if a * a / (2.0 * j_max) > room {
                continue;
            }
            let rate = if v == 0.0 { 0.0 } else { rng.gen_range(-0.2..0.2) };
            break AgvState::new(x, y, rng.gen_range(-3.0..3.0), v, a, rng.gen_range(-0.6..0.6), rate);
        };
        let (x0, y0) = (rng.gen_range(-5.0..5.0), rng.gen_range(-5.0..5.0));
        let start = state(&mut rng, x0, y0, false);
        let (x1, y1) = (rng.gen_range(5.0..25.0), rng.gen_range(-10.0..10.0));
        let end = state(&mut rng, x1, y1, true);
        let d = (end.x - start.x).hypot(end.y - start.y);
        let req = Request {
            start,
            end,
            wheelbase: rng.gen_range(0.5..3.0),
            v_max,
            a_max,
            j_max,
            eta: vec![d * rng.gen_range(0.5..1.5), d * rng.gen_range(0.5..1.5)],
            rest_dkappa: [rng.gen_range(-0.1..0.1), rng.gen_range(-0.1..0.1)],
        };
        match agv::plan(&req) {
            Ok(inv) => {
                ok += 1;
                let (a, b) = (inv.state_at(0.0), inv.state_at(inv.tf()));
                near(a.delta, start.delta, 1e-9);
                near(b.delta, end.delta, 1e-9);
                near(b.x, end.x, 1e-8 * (1.0 + end.x.abs()));
                near(b.y, end.y, 1e-8 * (1.0 + end.y.abs()));
                if end.v > 0.0 {
                    near(b.delta_rate, end.delta_rate, 1e-7);
                }
                assert!(inv.forward_length() >= inv.rear_length() * (1.0 - 1e-12));
                let smp = inv.sample(300).unwrap();
                assert!(smp.delta.iter().all(|d| d.abs() < std::f64::consts::FRAC_PI_2));
                assert!(smp.v.iter().all(|&v| v >= -1e-9 && v <= v_max + 1e-9));
            }
            Err(e) => {
                err += 1;
                if std::env::var("AGV_DEBUG").is_ok() {
                    eprintln!("{:?}: {}", e.kind(), e.message());
                }
                assert!(!e.message().is_empty());
                assert!(matches!(e.kind(), ErrorKind::Infeasible | ErrorKind::InvalidInput), "{e}");
            }
        }
    }
    assert!(ok >= 280, "only {ok} of 300 random requests were solvable ({err} errors)");
}

// ---- bad input ------------------------------------------------------------------------------

#[test]
fn bad_input_gives_a_clear_error() {
    let base = Request::thesis_example();
    let with = |f: &dyn Fn(&mut Request)| {
        let mut r = base.clone();
        f(&mut r);
        r
    };
    let cases: Vec<(Request, &str)> = vec![
        (with(&|r| r.wheelbase = 0.0), "wheelbase must be > 0 (got 0)"),
        (with(&|r| r.wheelbase = f64::NAN), "wheelbase must be finite (got NaN)"),
        (with(&|r| r.v_max = -1.0), "vMax must be > 0 (got -1)"),
        (with(&|r| r.j_max = f64::INFINITY), "jMax must be finite (got inf)"),
        (with(&|r| r.start.x = f64::NAN), "start.x must be finite (got NaN)"),
        (with(&|r| r.end.delta = 1.6), "end.delta must lie strictly between -π/2 and π/2 (got 1.6)"),
        (with(&|r| r.start.v = 3.5), "start.v must be in [0, vMax] = [0, 3] (got 3.5)"),
        (with(&|r| r.end.v = -0.1), "end.v must be in [0, vMax] = [0, 3] (got -0.1)"),
        (with(&|r| r.start.a = -1.5), "|start.a| must be <= aMax = 1 (got -1.5)"),
        (with(&|r| { r.end.v = 0.0; r.end.delta_rate = 0.1 }), "end: a steering rate (deltaRate = 0.1) at standstill"),
        (with(&|r| r.eta = vec![1.0, 2.0, 3.0]), "eta takes 2 values [η1, η2] or 6 values [η1 … η6] (got 3)"),
        (with(&|r| r.eta = vec![-1.0, 2.0]), "η1 must be > 0 (got -1)"),
        (with(&|r| r.start.y = 1e300), "start.y is too large in magnitude"),
        // Issue #10: extreme numbers are shown in exponent form, so messages stay short.
        (with(&|r| r.start.y = -1e300), "start.y is too large in magnitude (got -1e300, the limit is 1e9)"),
        (with(&|r| r.a_max = 5e-324), "|start.a| must be <= aMax = 5e-324 (got -1)"),
        (with(&|r| r.v_max = 3e-282), "start.v must be in [0, vMax] = [0, 3e-282] (got 1): the AGV does not reverse"),
    ];
    for (req, want) in cases {
        let e = agv::plan(&req).expect_err(want);
        assert_eq!(e.kind(), ErrorKind::InvalidInput, "{want}");
        assert!(e.message().contains(want), "message {:?} should contain {want:?}", e.message());
    }
    // Sampling counts are checked too.
    let inv = thesis();
    assert!(inv.sample(1).unwrap_err().message().contains("samples must be between 2 and 100000 (got 1)"));
    assert!(inv.forward_samples(1_000_000).is_err());
}

#[test]
fn infeasible_speed_plan_is_explained() {
    // Arriving at 2 m/s with zero acceleration from 0 over a path this short needs more
    // acceleration than aMax allows within the jerk bound: no profile exists.
    let req = Request {
        start: AgvState::new(0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0),
        end: AgvState::new(1.0, 0.0, 0.0, 2.0, 0.0, 0.0, 0.0),
        wheelbase: 1.0,
        v_max: 3.0,
        a_max: 1.0,
        j_max: 0.5,
        eta: vec![1.0, 1.0],
        rest_dkappa: [0.0, 0.0],
    };
    let e = agv::plan(&req).expect_err("too short to reach 2 m/s");
    assert_eq!(e.kind(), ErrorKind::Infeasible);
    assert!(e.message().starts_with("no speed profile along the forward path (length sf = 1.0000 m): "), "{}", e.message());
    // The speed planner's names are this problem's: its vf is end.v.
    assert!(e.message().contains("end.v") || e.message().contains("start.v"), "{}", e.message());
    assert!(!e.message().contains("vf") && !e.message().contains("v0"), "{}", e.message());
    assert!(e.message().chars().count() < 300, "{}", e.message());
}

/// Issue #10 (fuzz): a huge steering rate at one end made the rear path swing wildly, and the
/// last sample missed the end heading by up to 0.2 rad (the speed plan ends at sf to 1e-10 of
/// 1e8 m, and κ changes fast there); it was returned anyway. Now every inversion is verified
/// (end poses to 1e-8 rad, speeds) and its last sample is the end state.
#[test]
fn extreme_steering_rates_end_at_the_requested_state_or_fail() {
    let mut ok = 0;
    for which in [0, 1] {
        for rate in [1e3, 1e4, 1e5, 1e6, 1e7, -1e5, 1e9] {
            let mut req = Request::thesis_example();
            if which == 0 {
                req.start.delta_rate = rate;
            } else {
                req.end.delta_rate = rate;
            }
            match agv::plan(&req) {
                Ok(inv) => {
                    ok += 1;
                    inv.verify().expect("verified");
                    let s = inv.sample(50).unwrap();
                    let n = s.trajectory.t.len() - 1;
                    assert!(wrap(s.trajectory.theta[n] - req.end.theta).abs() <= 1e-8, "rate {rate}: end heading {}", s.trajectory.theta[n]);
                    assert!((s.trajectory.x[n] - req.end.x).hypot(s.trajectory.y[n] - req.end.y) <= 1e-9 * inv.forward_length().max(20.0), "rate {rate}");
                    assert!((s.v[n] - req.end.v).abs() <= 1e-6 * req.v_max, "rate {rate}");
                    assert!((s.s[n] - inv.forward_length()).abs() <= 1e-9 * inv.forward_length(), "rate {rate}");
                    assert!(s.s.windows(2).all(|w| w[1] >= w[0]), "rate {rate}: s decreases");
                }
                Err(e) => {
                    assert!(matches!(e.kind(), ErrorKind::InvalidInput | ErrorKind::Numerical | ErrorKind::Infeasible));
                    assert!(e.message().chars().count() < 300, "{}", e.message());
                    let m = e.message();
                    assert!(["deltaRate", "sf", "heading", "η"].iter().any(|w| m.contains(w)), "{m}");
                }
            }
        }
    }
    assert!(ok >= 8, "most of these are feasible ({ok})");
}

fn wrap(a: f64) -> f64 {
    kinolab::geometry::wrap_angle(a)
}

#[test]
fn extreme_inputs_never_panic() {
    let base = general();
    let with = |f: &dyn Fn(&mut Request)| {
        let mut r = base.clone();
        f(&mut r);
        r
    };
    let cases = [
        // The same pose at both ends (η = chord heuristic would be 1e-3 m: a tiny loop).
        with(&|r| { r.end = AgvState { theta: r.start.theta, ..r.start }; r.eta = Request::chord_eta(&r.start, &r.end) }),
        with(&|r| { r.start.delta = std::f64::consts::FRAC_PI_2 - 1e-6; r.end.delta = -(std::f64::consts::FRAC_PI_2 - 1e-6) }),
        with(&|r| r.wheelbase = 1e-9),
        with(&|r| r.wheelbase = 1e6),
        with(&|r| r.eta = vec![1e6, 1e6]),
        with(&|r| r.eta = vec![1e-6, 1e-6]),
        with(&|r| { r.end.x = 1e8; r.end.y = -1e8 }),
        with(&|r| { r.j_max = 1e-9; r.a_max = 1e-9; r.start.a = 0.0; r.end.a = 0.0 }),
        with(&|r| { r.start.v = 0.0; r.start.a = 0.0; r.start.delta_rate = 0.0; r.end.v = 0.0; r.end.a = 0.0; r.end.delta_rate = 0.0 }),
        with(&|r| r.eta = vec![13.0, 12.0, 1e3, -1e3, 1e4, -1e4]),
    ];
    for req in &cases {
        match agv::plan(req) {
            Ok(inv) => {
                // Whatever was accepted samples to finite numbers and meets the end pose.
                let s = inv.sample(50).unwrap();
                assert!(inv.tf().is_finite() && inv.tf() > 0.0);
                assert!(s.delta.iter().chain(&s.trajectory.x).chain(&s.trajectory.y).all(|v| v.is_finite()), "{req:?}");
                let e = inv.state_at(inv.tf());
                assert!((e.x - req.end.x).abs() <= 1e-6 * (1.0 + req.end.x.abs()), "{req:?}: {}", e.x);
                let _ = inv.steering_extremes();
                let _ = inv.stops();
            }
            Err(e) => {
                if std::env::var("AGV_DEBUG").is_ok() {
                    eprintln!("{:?}: {}", e.kind(), e.message());
                }
                assert!(!e.message().is_empty())
            }
        }
    }
}

#[test]
fn curvature_derivative_is_free_at_standstill() {
    // At an end with v = 0 (and δ̇ = 0) dκ/ds is a free path parameter: it shapes Γ there but
    // δ(0) = δA and δ̇(0) = 0 regardless; with v > 0 it is ignored.
    let mut req = general();
    req.start = AgvState { v: 0.0, a: 0.0, delta_rate: 0.0, ..req.start };
    let mut bent = req.clone();
    bent.rest_dkappa = [0.05, 0.7];
    let (a, b) = (agv::plan(&req).unwrap(), agv::plan(&bent).unwrap());
    near(a.rear().at_u(0.0).dkappa, 0.0, 1e-12);
    near(b.rear().at_u(0.0).dkappa, 0.05, 1e-9);
    assert!((a.forward_length() - b.forward_length()).abs() > 1e-6);
    for inv in [&a, &b] {
        let p = inv.state_at(0.0);
        near(p.delta, req.start.delta, 1e-9);
        near(p.delta_rate, 0.0, 0.0);
        // The end moves (v > 0): its κ′ follows δ̇, not rest_dkappa[1].
        near(inv.state_at(inv.tf()).delta_rate, req.end.delta_rate, 1e-8);
    }
}

#[test]
fn the_thesis_example_warns_of_its_stop_at_two_seconds() {
    // Spec §4.4 "Subtlety": the planned speed touches 0 at t = 2 s; δ stays below 1.2 rad.
    let w = thesis().warnings();
    assert_eq!(w.len(), 1, "{w:?}");
    assert!(w[0].starts_with("the AGV comes to a stop at t = 2.000 s"), "{w:?}");
}
