//! Truck and trailer (spec ch2 §1.2, §6, §7 items 18–22): end data from configurations, the
//! thesis' four optima re-evaluated, our optimisation against them, flat-output inversion
//! forward and backward checked by open-loop simulation, and input validation.
//!
//! The η⁴-spline itself (G⁴ endpoint interpolation on 2000 random cases, the §2.6 regression
//! vectors G3 and G4, symmetry, reversal) is tested in `tests/eta.rs`.

use kinolab::eta::EtaSpline;
use kinolab::trailer::*;
use kinolab::{ErrorKind, Path};
use std::f64::consts::{FRAC_PI_2, FRAC_PI_4, PI};

#[track_caller]
fn assert_near(what: &str, got: f64, want: f64, tol: f64) {
    assert!((got - want).abs() <= tol, "{what}: got {got:.7}, want {want:.7} (tol {tol:e})");
}

fn msg<T: std::fmt::Debug>(r: kinolab::Result<T>) -> String {
    r.expect_err("should fail").to_string()
}

#[test]
fn end_data_from_a_configuration() {
    let t = Truck::THESIS;
    // Spec §7 item 18: (φ, δ) = (−π/4, π/12) with d0 = 3, d1 = 4 gives κ = −0.25, κ̇ = 0.188156230327.
    let a = Configuration::THESIS_START.endpoint(&t, Direction::Forward, -0.5);
    assert_near("hitch angle", Configuration::THESIS_START.hitch_angle(), -FRAC_PI_4, 1e-15);
    assert_near("kappa_A", a.kappa, -0.25, 1e-15);
    assert_near("dkappa_A", a.dkappa, 0.188156230327, 1e-12);
    assert_eq!((a.x, a.y, a.theta, a.ddkappa), (18.0, 3.0, 3.0 * FRAC_PI_4, -0.5));
    let b = Configuration::THESIS_GOAL.endpoint(&t, Direction::Forward, 0.0);
    assert_eq!((b.kappa, b.dkappa, b.theta), (0.0, 0.0, PI));
    // Pushing: the path runs against the trailer heading, κ flips sign, κ̇ is sign-free (2.19).
    let r = Configuration::THESIS_START.endpoint(&t, Direction::Backward, 0.0);
    assert_near("backward theta", r.theta, 3.0 * FRAC_PI_4 + PI, 1e-15);
    assert_near("backward kappa", r.kappa, 0.25, 1e-15);
    assert_near("backward dkappa", r.dkappa, 0.188156230327, 1e-12);
    // The printed (θ0, θ1) = (3π/4, π/2) contradicts the thesis' κ_A, κ̇_A (spec §6.1).
    let printed = Configuration { theta0: 3.0 * FRAC_PI_4, theta1: FRAC_PI_2, ..Configuration::THESIS_START };
    let p = printed.endpoint(&t, Direction::Forward, 0.0);
    assert_near("printed kappa", p.kappa, 0.25, 1e-15);
    assert_near("printed dkappa", p.dkappa, -0.0618, 1e-4);
    // Truck rear axle (spec §6.1): (18 − 2√2, 3 + 2√2) at the start, (−4, 0) at the goal.
    let s = Configuration::THESIS_START.truck_axle(&t);
    assert_near("x0 start", s.x, 18.0 - 2.0 * 2f64.sqrt(), 1e-12);
    assert_near("y0 start", s.y, 3.0 + 2.0 * 2f64.sqrt(), 1e-12);
    let g = Configuration::THESIS_GOAL.truck_axle(&t);
    assert_near("x0 goal", g.x, -4.0, 1e-12);
    assert_near("y0 goal", g.y, 0.0, 1e-12);
}

/// The re-evaluated column of spec §6.3: (δ_max, s_f, J).
const REEVALUATED: [(ThesisProblem, f64, f64, f64); 4] = [
    (ThesisProblem::P284, 0.6197, 25.743, 0.6197),
    (ThesisProblem::P286, 0.7314, 24.200, 0.7314),
    (ThesisProblem::P287, 0.6772, 23.887, 1.8377),
    (ThesisProblem::P288, 0.7565, 23.094, 1.8734),
];

#[test]
fn thesis_optima_re_evaluated_with_the_corrected_heading() {
    for (p, delta_max, length, cost) in REEVALUATED {
        let problem = p.problem();
        let e = problem.evaluate(&p.reported(), REPORT_GRID).unwrap();
        assert_near(&format!("{} delta_max", p.name()), e.delta_max, delta_max, 1e-4);
        assert_near(&format!("{} s_f", p.name()), e.length, length, 1e-3);
        assert_near(&format!("{} J", p.name()), e.cost, cost, 1e-4);
        // A 50× denser grid changes δ_max by less than 1e-7: the parabolic refinement works.
        let dense = problem.evaluate(&p.reported(), 200_001).unwrap();
        assert_near(&format!("{} dense delta_max", p.name()), dense.delta_max, e.delta_max, 1e-7);
        // δ(0) = π/12 and δ(s_f) = 0 (spec §6.3), the hitch angle −π/4 → 0.
        let sp = problem.spline(&p.reported()).unwrap();
        let inv = invert(&sp, &problem.truck, Direction::Forward, 501).unwrap();
        assert_near("delta(0)", inv.delta[0], PI / 12.0, 1e-9);
        assert_near("delta(s_f)", inv.delta[500], 0.0, 1e-9);
        assert_near("phi(0)", inv.phi[0], -FRAC_PI_4, 1e-12);
        assert_near("phi(s_f)", inv.phi[500], 0.0, 1e-12);
        let sampled = inv.delta.iter().fold(0.0_f64, |m, d| m.max(d.abs()));
        assert!(sampled <= e.delta_max + 1e-9 && sampled > e.delta_max - 1e-3);
    }
    // With the printed heading θ_A = π/2 the reported (2.86) optimum is far off (spec §6.1).
    let mut printed = ThesisProblem::P286.problem();
    printed.start.theta0 = 3.0 * FRAC_PI_4;
    printed.start.theta1 = FRAC_PI_2;
    let e = printed.evaluate(&ThesisProblem::P286.reported(), REPORT_GRID).unwrap();
    assert!(e.delta_max > 0.69 && e.length > 26.0, "{e:?}");
}

#[test]
fn our_optimisation_is_no_worse_than_the_thesis_on_each_problem() {
    for (p, delta_max, _, cost) in REEVALUATED {
        let problem = p.problem();
        let settings = Settings::for_params(problem.params);
        let (params, report) = optimize(&problem, None, settings).unwrap();
        let e = problem.evaluate(&params, 200_001).unwrap();
        let name = p.name();
        // From the naive start (κ̈ = 0, η = (d, d, 0…)), with the default budget.
        assert!(report.evaluations <= settings.max_evaluations + 50, "{name}: {report:?}");
        assert!(report.cost < report.start_cost - 0.1, "{name}: {report:?}");
        assert!(e.delta_max <= delta_max, "{name}: δ_max {} > thesis {delta_max}", e.delta_max);
        assert!(e.cost <= cost, "{name}: J {} > thesis {cost}", e.cost);
        // The optimiser samples δ on 401 points (parabolic refinement): within 1e-4 of a dense grid.
        assert_near(&format!("{name} optimiser cost vs dense"), report.cost, e.cost, 1e-4);
        if p.params() == ParamSet::Simple {
            assert_eq!(&params.eta[2..], &[0.0; 6], "{name}: η3…η8 stay 0");
        }
        // The boundary data are still met: δ(0) = π/12, δ(s_f) = 0.
        let sp = problem.spline(&params).unwrap();
        let inv = invert(&sp, &problem.truck, Direction::Forward, 101).unwrap();
        assert_near("delta(0)", inv.delta[0], PI / 12.0, 1e-9);
        assert_near("delta(s_f)", inv.delta[100], 0.0, 1e-9);
        println!("{name}: δ_max {:.5} s_f {:.3} J {:.5} ({} evaluations, {} runs)", e.delta_max, e.length, e.cost, report.evaluations, report.runs);
    }
    // Specific values of the 4-parameter problems (spec §6.3 re-optimisation: (2.86) δ_max =
    // 0.72942 from the naive start, (2.88) J = 1.87289).
    let (q, _) = optimize(&ThesisProblem::P286.problem(), None, Settings::for_params(ParamSet::Simple)).unwrap();
    let e = ThesisProblem::P286.problem().evaluate(&q, REPORT_GRID).unwrap();
    assert_near("(2.86) delta_max", e.delta_max, 0.7294, 3e-4);
    let (q2, _) = optimize(&ThesisProblem::P286.problem(), None, Settings::for_params(ParamSet::Simple)).unwrap();
    assert_eq!(q, q2, "the optimiser is deterministic");
    let (q, _) = optimize(&ThesisProblem::P288.problem(), None, Settings::for_params(ParamSet::Simple)).unwrap();
    let e = ThesisProblem::P288.problem().evaluate(&q, REPORT_GRID).unwrap();
    assert_near("(2.88) J", e.cost, 1.8729, 3e-4);
}

#[test]
fn steering_bound_is_honoured_when_it_can_be() {
    // (2.88) trades steering for length; a bound δM = 0.74 below its optimum 0.757 (and above
    // the least reachable 0.729 of (2.86)) forces a longer path with δ_max ≤ δM.
    let free = ThesisProblem::P288.problem();
    let (p_free, _) = optimize(&free, None, Settings::for_params(ParamSet::Simple)).unwrap();
    let e_free = free.evaluate(&p_free, REPORT_GRID).unwrap();
    let bounded = TrailerProblem { max_steer: Some(0.74), ..free };
    let (p, _) = optimize(&bounded, None, Settings::for_params(ParamSet::Simple)).unwrap();
    let e = bounded.evaluate(&p, REPORT_GRID).unwrap();
    assert!(e.delta_max <= 0.74 + 1e-4, "{e:?}");
    assert!(e.length > e_free.length + 0.1, "{} vs {}", e.length, e_free.length);
    // A bound below what any path of (2.86) reaches (≈ 0.729) is reported, not hidden.
    let tight = TrailerProblem { max_steer: Some(0.5), ..ThesisProblem::P286.problem() };
    let (p, _) = optimize(&tight, None, Settings::for_params(ParamSet::Simple)).unwrap();
    let e = tight.evaluate(&p, REPORT_GRID).unwrap();
    assert!(!e.within_limit && e.delta_max > 0.7, "{e:?}");
}

#[test]
fn steering_rate_matches_the_spec_formula_and_finite_differences() {
    let t = Truck::THESIS;
    let (d0, d1) = (t.d0, t.d1);
    // The spec's sympy form of dδ/ds (forward) at a few (κ, κ̇, κ̈).
    for &(k, dk, ddk) in &[(0.1, -0.05, 0.02), (-0.3, 0.2, -0.4), (0.0, 0.0, 1.0), (0.25, 0.7, 0.0)] {
        let w: f64 = 1.0 + d1 * d1 * k * k;
        let spec = d0 * w.sqrt() * (dk * w * w + d1 * w * (ddk - d1 * k * k * dk) - 3.0 * d1.powi(3) * k * dk * dk)
            / (w.powi(3) + d0 * d0 * (w * k + d1 * dk).powi(2));
        let inv = invert_point(&t, Direction::Forward, k, dk, ddk);
        assert_near("dδ/ds vs spec", inv.ddelta_ds, spec, 1e-14);
        assert_near("φ", inv.phi, (d1 * k).atan(), 1e-15);
        assert_near("v/v1", inv.speed_ratio, w.sqrt(), 1e-15);
        let back = invert_point(&t, Direction::Backward, k, dk, ddk);
        assert_near("backward v/v1", back.speed_ratio, -w.sqrt(), 1e-15);
        assert_near("backward φ", back.phi, -(d1 * k).atan(), 1e-15);
    }
    // Along a path, both directions: dδ/ds against central differences of δ(s).
    let problem = ThesisProblem::P286.problem();
    let sp = problem.spline(&ThesisProblem::P286.reported()).unwrap();
    for dir in [Direction::Forward, Direction::Backward] {
        let n = 20_001;
        let inv = invert(&sp, &t, dir, n).unwrap();
        let h = inv.s[1] - inv.s[0];
        for i in (100..n - 100).step_by(997) {
            let fd = (inv.delta[i + 1] - inv.delta[i - 1]) / (2.0 * h);
            assert_near(&format!("{dir:?} dδ/ds at s = {:.2}", inv.s[i]), inv.ddelta_ds[i], fd, 1e-5);
        }
    }
}

#[test]
fn inversion_geometry_along_the_path() {
    let problem = ThesisProblem::P284.problem();
    let sp = problem.spline(&ThesisProblem::P284.reported()).unwrap();
    let t = problem.truck;
    let inv = invert(&sp, &t, Direction::Forward, 2001).unwrap();
    let mut max_phi = 0.0_f64;
    for i in 0..inv.s.len() {
        assert_near("θ0 − θ1 = φ", inv.theta0[i] - inv.theta1[i], inv.phi[i], 1e-12);
        assert_near("x0", inv.x0[i], inv.x[i] + t.d1 * inv.theta1[i].cos(), 1e-12);
        assert_near("y0", inv.y0[i], inv.y[i] + t.d1 * inv.theta1[i].sin(), 1e-12);
        assert!(inv.phi[i].abs() < FRAC_PI_2 && inv.delta[i].abs() < FRAC_PI_2);
        max_phi = max_phi.max(inv.phi[i].abs());
        if i > 0 {
            assert!((inv.theta1[i] - inv.theta1[i - 1]).abs() < 0.05, "θ1 is continuous");
        }
    }
    // Spec §6.3 "other properties" of the (2.84) optimum: max |θ0 − θ1| = 0.90 rad, trailer
    // y range [0, 9.28], truck rear-axle x range [−4.00, 15.17] and y range [−1.44, 10.66].
    assert_near("max |φ|", max_phi, 0.90, 0.005);
    let range = |v: &[f64]| (v.iter().cloned().fold(f64::INFINITY, f64::min), v.iter().cloned().fold(f64::NEG_INFINITY, f64::max));
    let (ylo, yhi) = range(&inv.y);
    assert_near("trailer y min", ylo, 0.0, 0.005);
    assert_near("trailer y max", yhi, 9.28, 0.005);
    let (x0lo, x0hi) = range(&inv.x0);
    assert_near("truck x min", x0lo, -4.00, 0.005);
    assert_near("truck x max", x0hi, 15.17, 0.005);
    let (y0lo, y0hi) = range(&inv.y0);
    assert_near("truck y min", y0lo, -1.44, 0.005);
    assert_near("truck y max", y0hi, 10.66, 0.005);
}

#[test]
fn forward_inversion_reproduces_the_path_in_open_loop_simulation() {
    for p in ThesisProblem::ALL {
        let problem = p.problem();
        let sp = problem.spline(&p.reported()).unwrap();
        let sim = simulate(&sp, &problem.truck, Direction::Forward, 20.0, 0.01).unwrap();
        assert_eq!(sim.steps, 2000);
        assert!(sim.max_drift <= 1e-4, "{}: drift {:e} m", p.name(), sim.max_drift);
        assert!(sim.max_heading_drift <= 1e-4, "{}: heading drift {:e}", p.name(), sim.max_heading_drift);
        let (xe, ye) = (*sim.x.last().unwrap(), *sim.y.last().unwrap());
        assert!(xe.hypot(ye) <= 1e-4, "ends at the goal");
    }
}

#[test]
fn backward_inversion_retraces_the_forward_path() {
    // Push the trailer from the thesis goal back to its start: the reversal identity (spec §3.3)
    // gives the same geometric path, and the vehicle passes through the same configurations,
    // so δ_backward(s) = δ_forward(s_f − s).
    let fwd = ThesisProblem::P286.problem();
    let pf = ThesisProblem::P286.reported();
    let back = TrailerProblem { start: fwd.goal, goal: fwd.start, direction: Direction::Backward, ..fwd };
    let e = &pf.eta;
    let pb = Params {
        ddkappa_a: -pf.ddkappa_b,
        ddkappa_b: -pf.ddkappa_a,
        eta: [e[1], e[0], -e[3], -e[2], e[5], e[4], -e[7], -e[6]],
    };
    let sf = fwd.spline(&pf).unwrap();
    let sb = back.spline(&pb).unwrap();
    assert_near("same length", sb.length(), sf.length(), 1e-9);
    let n = 401;
    let inv_f = invert(&sf, &fwd.truck, Direction::Forward, n).unwrap();
    let inv_b = invert(&sb, &back.truck, Direction::Backward, n).unwrap();
    for i in 0..n {
        let j = n - 1 - i;
        assert_near("x", inv_b.x[i], inv_f.x[j], 1e-9);
        assert_near("y", inv_b.y[i], inv_f.y[j], 1e-9);
        assert_near("θ1", kinolab::geometry::wrap_angle(inv_b.theta1[i] - inv_f.theta1[j]), 0.0, 1e-9);
        assert_near("θ0", kinolab::geometry::wrap_angle(inv_b.theta0[i] - inv_f.theta0[j]), 0.0, 1e-9);
        assert_near("δ", inv_b.delta[i], inv_f.delta[j], 1e-8);
        assert!(inv_b.speed_ratio[i] < 0.0);
    }
    let eb = back.evaluate(&pb, REPORT_GRID).unwrap();
    assert_near("backward δ_max", eb.delta_max, 0.7314, 1e-4);
    // Open loop, pushing is unstable (spec §1.2), but over this 24 m manoeuvre the drift stays
    // small with exact inputs (measured 5e-9 m; pulling: 1.5e-10 m).
    let sim = simulate(&sb, &back.truck, Direction::Backward, 20.0, 0.01).unwrap();
    println!("open-loop drift over 24.2 m: pushing {:e} m, pulling {:e} m", sim.max_drift, simulate(&sf, &fwd.truck, Direction::Forward, 20.0, 0.01).unwrap().max_drift);
    assert!(sim.max_drift <= 1e-6, "backward drift {:e} m", sim.max_drift);
    let sim_f = simulate(&sf, &fwd.truck, Direction::Forward, 20.0, 0.01).unwrap();
    assert!(sim.max_drift > sim_f.max_drift, "pushing drifts more than pulling");
}

#[test]
fn plan_evaluates_or_optimises() {
    let problem = ThesisProblem::P286.problem();
    let eval = plan(&Request { problem, optimize: false, params: Some(ThesisProblem::P286.reported()), samples: 300, settings: None }).unwrap();
    assert!(eval.report.is_none());
    assert_eq!(eval.samples.s.len(), 300);
    assert_near("delta_max", eval.evaluation.delta_max, 0.7314, 1e-4);
    assert_near("start kappa", eval.start.kappa, -0.25, 1e-15);
    assert_near("last s", *eval.samples.s.last().unwrap(), eval.evaluation.length, 1e-12);
    let opt = plan(&Request { problem, optimize: true, params: None, samples: 300, settings: None }).unwrap();
    let r = opt.report.unwrap();
    assert!(opt.evaluation.delta_max < 0.7300 && r.converged && r.runs >= 2, "{r:?}");
    // Without params and without optimising: the naive start η = (d, d), κ̈ = 0, which gives
    // the base case of the shape families only when η = 10 (spec §6.2): check that instead.
    let base = plan(&Request { problem, optimize: false, params: Some(Params::simple(0.0, 0.0, 10.0, 10.0)), samples: 2001, settings: None }).unwrap();
    assert_near("base s_f", base.evaluation.length, 19.50, 0.005);
    assert_near("base δ_max", base.evaluation.delta_max, 1.407, 0.0005);
    let ymax = base.samples.y.iter().cloned().fold(f64::NEG_INFINITY, f64::max);
    assert_near("base y_max", ymax, 4.71, 0.005);
}

#[test]
fn shape_families_match_the_spec_reproduction() {
    // Spec §6.2 with θ_A = 3π/4: κ̈_A family y_max 6.07 (κ̈_A = −3) → 4.01 (+3), s_f 21.1 → 19.0;
    // η1 family y_max 3.54 (η1 = 4) → 7.04 (η1 = 25).
    let problem = ThesisProblem::P286.problem();
    let ymax = |p: Params| {
        let sp = problem.spline(&p).unwrap();
        let s = sp.sample(4001).unwrap();
        (s.path.y.iter().cloned().fold(f64::NEG_INFINITY, f64::max), sp.length())
    };
    let (y, l) = ymax(Params::simple(-3.0, 0.0, 10.0, 10.0));
    assert_near("κ̈A = −3 y_max", y, 6.07, 0.005);
    assert_near("κ̈A = −3 s_f", l, 21.1, 0.05);
    let (y, l) = ymax(Params::simple(3.0, 0.0, 10.0, 10.0));
    assert_near("κ̈A = 3 y_max", y, 4.01, 0.005);
    assert_near("κ̈A = 3 s_f", l, 19.0, 0.05);
    assert_near("η1 = 4 y_max", ymax(Params::simple(0.0, 0.0, 4.0, 10.0)).0, 3.54, 0.005);
    assert_near("η1 = 25 y_max", ymax(Params::simple(0.0, 0.0, 25.0, 10.0)).0, 7.04, 0.005);
}

#[test]
fn bad_input_gives_clear_errors() {
    let ok = ThesisProblem::P286.problem();
    let p = ThesisProblem::P286.reported();
    let with = |f: &dyn Fn(&mut TrailerProblem)| {
        let mut q = ok;
        f(&mut q);
        q
    };
    let cases: Vec<(TrailerProblem, &str)> = vec![
        (with(&|q| q.truck.d0 = 0.0), "truck.d0 (the truck wheelbase) must be > 0 (got 0)"),
        (with(&|q| q.truck.d1 = f64::NAN), "truck.d1 (the hitch-to-trailer-axle distance) must be finite (got NaN)"),
        (with(&|q| q.start.x = f64::INFINITY), "start.x must be finite (got inf)"),
        (with(&|q| q.goal.y = 1e300), "goal.y is too large in magnitude"),
        (with(&|q| q.start.theta0 = q.start.theta1 + 1.7), "the start hitch angle θ0 − θ1 must lie strictly between −90° and 90° (got 97.4°): the trailer is jack-knifed"),
        (with(&|q| q.goal.theta0 = q.goal.theta1 - FRAC_PI_2), "the goal hitch angle"),
        (with(&|q| q.start.delta = FRAC_PI_2), "the start steering angle must lie strictly between −90° and 90° (got 90.0°)"),
        (with(&|q| q.objective = Objective { steer: 0.0, length: 0.0 }), "the objective weights steer and length must not both be 0"),
        (with(&|q| q.objective.length = -1.0), "objective.length must be >= 0 (got -1)"),
        (with(&|q| q.max_steer = Some(1.6)), "truck.maxSteer must be below π/2"),
        (with(&|q| q.max_steer = Some(0.0)), "truck.maxSteer must be > 0 (got 0)"),
        (with(&|q| { q.goal.x = q.start.x; q.goal.y = q.start.y; q.goal.theta1 = q.start.theta1; }), "the start and goal trailer positions coincide"),
    ];
    for (q, want) in &cases {
        let m = msg(q.validate());
        assert!(m.contains(want), "message {m:?} should contain {want:?}");
        let m2 = msg(plan(&Request { problem: *q, optimize: true, params: None, samples: 10, settings: None }));
        assert_eq!(m, m2);
    }
    // Parameters.
    let bad_eta = Params { eta: [0.0, 10.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0], ..p };
    assert_eq!(msg(ok.evaluate(&bad_eta, 100)), "η1 must be > 0 (got 0)");
    let nan = Params { ddkappa_b: f64::NAN, ..p };
    assert_eq!(msg(ok.evaluate(&nan, 100)), "params.ddkappaB must be finite (got NaN)");
    assert_eq!(msg(optimize(&ok, Some(nan), Settings::for_params(ParamSet::Simple))), "params.ddkappaB must be finite (got NaN)");
    // A path that backtracks (a cusp): on a straight line, a large negative η3 makes the
    // spline run back on itself, which the trailer could only follow by jack-knifing.
    let line = TrailerProblem {
        start: Configuration { x: 0.0, y: 0.0, theta0: 0.0, theta1: 0.0, delta: 0.0 },
        goal: Configuration { x: 10.0, y: 0.0, theta0: 0.0, theta1: 0.0, delta: 0.0 },
        ..ok
    };
    let cusp = Params { eta: [10.0, 10.0, -400.0, 0.0, 0.0, 0.0, 0.0, 0.0], ..Params::simple(0.0, 0.0, 10.0, 10.0) };
    let err = line.evaluate(&cusp, 1000).expect_err("cusped path");
    assert_eq!(err.kind(), ErrorKind::Infeasible);
    assert!(err.to_string().starts_with("the trailer path has a cusp near s = "), "{err}");
    assert!(err.to_string().contains("jack-knife"), "{err}");
    assert!(line.evaluate(&Params::simple(0.0, 0.0, 10.0, 10.0), 1000).is_ok());
    // A regular path whose curvature needs a hitch angle arctan(d1 κ) within 1e-6 rad of 90°.
    let sharp = TrailerProblem {
        truck: Truck { d0: 3.0, d1: 1e6 },
        start: Configuration { x: 0.0, y: 0.0, theta0: 0.0, theta1: 0.0, delta: 0.0 },
        goal: Configuration { x: 1.0, y: 1.0, theta0: 0.0, theta1: 0.0, delta: 0.0 },
        ..ok
    };
    let err = sharp.evaluate(&Params::simple(0.0, 0.0, 1.5, 1.5), 1000).expect_err("jack-knife");
    assert_eq!(err.kind(), ErrorKind::Infeasible);
    assert!(err.to_string().starts_with("the trailer path turns too sharply near s = "), "{err}");
    let fine = TrailerProblem { truck: Truck { d0: 3.0, d1: 4.0 }, ..sharp };
    assert!(fine.evaluate(&Params::simple(0.0, 0.0, 1.5, 1.5), 1000).is_ok());
    assert_eq!(msg(plan(&Request { problem: ok, optimize: false, params: Some(p), samples: 1, settings: None })), "samples must be between 2 and 100000 (got 1)");
    // Simulation settings.
    let sp: EtaSpline = ok.spline(&p).unwrap();
    assert_eq!(msg(simulate(&sp, &ok.truck, Direction::Forward, -1.0, 0.01)), "duration must be > 0 (got -1)");
    assert!(msg(simulate(&sp, &ok.truck, Direction::Forward, 1e9, 1e-3)).contains("too large"));
    // An unusable optimisation start is rejected with the reason, not silently replaced.
    let line_full = TrailerProblem { params: ParamSet::Full, ..line };
    assert!(msg(optimize(&line_full, Some(cusp), Settings::for_params(ParamSet::Full))).contains("jack-knife"));
}

// ---- obstacles --------------------------------------------------------------------------------

/// A square of half-side `h` centred on (cx, cy), counter-clockwise.
fn square(cx: f64, cy: f64, h: f64) -> Vec<[f64; 2]> {
    vec![[cx - h, cy - h], [cx + h, cy - h], [cx + h, cy + h], [cx - h, cy + h]]
}

/// The body rectangles at one sample, built independently of the core (default dimensions:
/// 2.2 m wide; trailer −1.4 … max(0.6, d1 − 1.2); truck −0.9 … d0 + 1.1).
fn corners(t: &Truck, x: f64, y: f64, th1: f64, th0: f64) -> [[[f64; 2]; 4]; 2] {
    let rect = |px: f64, py: f64, th: f64, back: f64, front: f64| {
        let (c, s, w) = (th.cos(), th.sin(), 1.1);
        [[back, -w], [front, -w], [front, w], [back, w]].map(|[a, b]| [px + a * c - b * s, py + a * s + b * c])
    };
    let (x0, y0) = (x + t.d1 * th1.cos(), y + t.d1 * th1.sin());
    [rect(x, y, th1, -1.4, (t.d1 - 1.2).max(0.6)), rect(x0, y0, th0, -0.9, t.d0 + 1.1)]
}

fn inside(p: [f64; 2], poly: &[[f64; 2]]) -> bool {
    // Crossing-number test.
    let mut odd = false;
    for k in 0..poly.len() {
        let (a, b) = (poly[k], poly[(k + 1) % poly.len()]);
        if (a[1] > p[1]) != (b[1] > p[1]) && p[0] < a[0] + (p[1] - a[1]) * (b[0] - a[0]) / (b[1] - a[1]) {
            odd = !odd;
        }
    }
    odd
}

fn cross(a: [f64; 2], b: [f64; 2], c: [f64; 2], d: [f64; 2]) -> bool {
    let o = |p: [f64; 2], q: [f64; 2], r: [f64; 2]| (q[0] - p[0]) * (r[1] - p[1]) - (q[1] - p[1]) * (r[0] - p[0]);
    o(a, b, c) * o(a, b, d) <= 0.0 && o(c, d, a) * o(c, d, b) <= 0.0
}

/// Independent dense check: does any body rectangle overlap any obstacle at any of `n` samples?
/// (A corner inside the other polygon, or two edges crossing.) Returns the first (s, obstacle).
fn first_overlap(problem: &TrailerProblem, params: &Params, obstacles: &[Vec<[f64; 2]>], n: usize) -> Option<(f64, usize)> {
    let sp = problem.spline(params).unwrap();
    let sm = invert(&sp, &problem.truck, problem.direction, n).unwrap();
    for i in 0..n {
        for body in corners(&problem.truck, sm.x[i], sm.y[i], sm.theta1[i], sm.theta0[i]) {
            for (k, ob) in obstacles.iter().enumerate() {
                let hit = body.iter().any(|c| inside(*c, ob))
                    || ob.iter().any(|v| inside(*v, &body))
                    || (0..4).any(|e| (0..ob.len()).any(|f| cross(body[e], body[(e + 1) % 4], ob[f], ob[(f + 1) % ob.len()])));
                if hit {
                    return Some((sm.s[i], k));
                }
            }
        }
    }
    None
}

/// A 2 m square on the thesis (2.86) optimum's trailer path, halfway along it.
fn blocking_obstacle() -> Vec<[f64; 2]> {
    let p = ThesisProblem::P286;
    let sp = p.problem().spline(&p.reported()).unwrap();
    let sm = invert(&sp, &Truck::THESIS, Direction::Forward, 201).unwrap();
    square(sm.x[100], sm.y[100], 1.0)
}

#[test]
fn obstacle_on_the_thesis_path_is_avoided() {
    let problem = ThesisProblem::P286.problem();
    let obstacles = vec![blocking_obstacle()];
    let scene = TrailerScene::new(&obstacles, BodyDims::default_for(&problem.truck), &problem.truck, 0.1).unwrap();
    // The thesis optimum goes straight through it: the core and the independent check agree.
    let reported = ThesisProblem::P286.reported();
    let blocked = plan_in(&Request { problem, optimize: false, params: Some(reported), samples: 100, settings: None }, Some(&scene)).unwrap();
    let c = blocked.clearance.as_ref().unwrap();
    assert!(c.collides && c.clearance < -0.5, "clearance {}", c.clearance);
    let message = c.message().unwrap();
    assert!(message.contains("hits obstacle 1 at s = "), "{message}");
    let (s_hit, k) = first_overlap(&problem, &reported, &obstacles, 5000).expect("the thesis optimum hits the obstacle");
    assert_eq!(k, 0);
    let (s_core, _, _) = c.first_hit.unwrap();
    assert!((s_hit - s_core).abs() < 0.05, "first hit at s = {s_core} (core) vs {s_hit} (independent)");

    // Optimised among the obstacle: clear on the core's check and on the independent one with
    // 20 001 samples (50× the optimiser's 401-point grid), and still meeting the end data.
    let opt = plan_in(&Request { problem, optimize: true, params: None, samples: 300, settings: None }, Some(&scene)).unwrap();
    let c = opt.clearance.as_ref().unwrap();
    assert!(!c.collides && c.clearance > 0.05, "clearance {} ({:?})", c.clearance, c.message());
    assert_eq!(first_overlap(&problem, &opt.params, &obstacles, 20_001), None);
    let sp = problem.spline(&opt.params).unwrap();
    let (a, b) = problem.ends(opt.params.ddkappa_a, opt.params.ddkappa_b);
    for (u, want) in [(0.0, a), (1.0, b)] {
        let d = sp.derivatives(u);
        let (k, dk, _) = kinolab::eta::curvature(&d, false);
        assert_near("end x", d[0].x, want.x, 1e-9);
        assert_near("end y", d[0].y, want.y, 1e-9);
        assert_near("end heading", kinolab::geometry::wrap_angle(d[1].y.atan2(d[1].x) - want.theta), 0.0, 1e-9);
        assert_near("end kappa", k, want.kappa, 1e-7);
        assert_near("end dkappa", dk, want.dkappa, 1e-6);
    }
    // A usable path (the detour costs steering: the thesis optimum has δ_max = 0.7314).
    assert!(opt.evaluation.delta_max > 0.7 && opt.evaluation.delta_max < 0.9, "δ_max {}", opt.evaluation.delta_max);
}

#[test]
fn an_obstacle_off_the_path_changes_nothing() {
    let problem = ThesisProblem::P286.problem();
    let far = vec![square(40.0, 40.0, 2.0)];
    let scene = TrailerScene::new(&far, BodyDims::default_for(&problem.truck), &problem.truck, 0.1).unwrap();
    let req = Request { problem, optimize: true, params: None, samples: 200, settings: None };
    let with = plan_in(&req, Some(&scene)).unwrap();
    let without = plan(&req).unwrap();
    assert_eq!(with.params, without.params);
    assert_eq!(with.evaluation, without.evaluation);
    let c = with.clearance.unwrap();
    assert!(!c.collides && c.clearance > 20.0, "{}", c.clearance);
    assert!(without.clearance.is_none());
}

#[test]
fn a_pose_inside_an_obstacle_is_reported_by_name() {
    let problem = ThesisProblem::P286.problem();
    // Obstacle 2 covers the goal trailer: no path can avoid it; the result says so.
    let obstacles = vec![square(40.0, 40.0, 1.0), square(0.0, 0.0, 0.8)];
    let scene = TrailerScene::new(&obstacles, BodyDims::default_for(&problem.truck), &problem.truck, 0.1).unwrap();
    let settings = Some(Settings { max_evaluations: 400, ..Settings::for_params(ParamSet::Simple) });
    let r = plan_in(&Request { problem, optimize: true, params: None, samples: 50, settings }, Some(&scene)).unwrap();
    let c = r.clearance.unwrap();
    assert!(c.collides);
    let (s, k, body) = c.first_hit.unwrap();
    assert_eq!(k, 1);
    let m = c.message().unwrap();
    assert!(m.starts_with(&format!("the {} hits obstacle 2 at s = {s:.2} m", body.name())), "{m}");
}

#[test]
fn bad_obstacles_give_clear_errors() {
    let t = Truck::THESIS;
    let dims = BodyDims::default_for(&t);
    let scene = |o: Vec<Vec<[f64; 2]>>| TrailerScene::new(&o, dims, &t, 0.1).map(|_| ());
    assert_eq!(msg(scene(vec![square(0.0, 0.0, 1.0), vec![[0.0, 0.0], [1.0, 0.0]]])), "obstacle 2 must have between 3 and 200 vertices (got 2)");
    let e = msg(scene(vec![vec![[0.0, 0.0], [f64::NAN, 0.0], [1.0, 1.0]]]));
    assert!(e.contains("obstacle 1, vertex 2 x"), "{e}");
    assert_eq!(msg(scene(vec![vec![[0.0, 0.0], [1.0, 1.0], [2.0, 2.0]]])), "obstacle 1 has no area (its vertices are collinear or repeated)");
    assert_eq!(msg(scene(vec![vec![[0.0, 0.0], [1.0, 1.0], [1.0, 0.0], [0.0, 1.0]]])), "obstacle 1 intersects itself: give a simple polygon");
    // Non-convex simple polygons are supported (split into convex pieces).
    let l = vec![[0.0, 0.0], [2.0, 0.0], [2.0, 1.0], [1.0, 1.0], [1.0, 2.0], [0.0, 2.0]];
    assert!(scene(vec![l]).is_ok());
    let bad = BodyDims { width: -1.0, ..dims };
    assert_eq!(msg(TrailerScene::new(&[], bad, &t, 0.1).map(|_| ())), "body.width must be > 0 (got -1)");
    let bad = BodyDims { truck_rear: f64::NAN, ..dims };
    assert!(msg(TrailerScene::new(&[], bad, &t, 0.1).map(|_| ())).contains("body.truckRear"));
}

/// Issue #10: the optimiser budget is bounded (it used to accept 10⁶ evaluations, minutes of
/// work in one call), and extreme samples counts are refused before any work.
#[test]
fn optimiser_budget_and_samples_are_bounded() {
    let problem = ThesisProblem::P286.problem();
    let over = Settings { max_evaluations: MAX_EVALUATIONS + 1, ..Settings::for_params(ParamSet::Simple) };
    let err = optimize(&problem, None, over).unwrap_err();
    assert_eq!(err.kind(), ErrorKind::InvalidInput);
    assert_eq!(err.to_string(), "maxEvaluations (the optimiser budget) must be between 1 and 30000 (got 30001)");
    assert!(MAX_EVALUATIONS >= Settings::for_params(ParamSet::Full).max_evaluations);
    let req = Request { problem, optimize: false, params: None, samples: 1_000_000, settings: None };
    assert_eq!(plan(&req).unwrap_err().to_string(), "samples must be between 2 and 100000 (got 1000000)");
    // 1e5 samples are fine, and reach the goal.
    let r = plan(&Request { samples: 100_000, ..req }).unwrap();
    assert_eq!(r.samples.x.len(), 100_000);
    assert!((r.samples.x[99_999] - problem.goal.x).abs() < 1e-9 && (r.samples.y[99_999] - problem.goal.y).abs() < 1e-9);
}
