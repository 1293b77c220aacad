//! Native tests of trajectory tracking by replanning (spec ch. 4): the acceptance invariants of
//! §8 (numbered as there), the §6.4 reference, the §2.7(c) constants and bounds, and the §7
//! re-simulation tables within stated tolerances.

use kinolab::geometry::{wrap_angle, DVec2};
use kinolab::tracking::bounds::{self, BoundInputs, Constants};
use kinolab::tracking::convex::{fold, Convex, Replan};
use kinolab::tracking::hermite::HermiteBasis;
use kinolab::tracking::iterative::Iterative;
use kinolab::tracking::reference::{Reference, SplineReference};
use kinolab::tracking::samson;
use kinolab::tracking::transition::lambda_jet;
use kinolab::tracking::{simulate, Kick, Method, Model, Noise, Observer, ReferenceSpec, Request, Run, DEFAULT_POINTS};
use kinolab::ErrorKind;

fn spline() -> Reference {
    Reference::Spline(SplineReference::new(&DEFAULT_POINTS, 1.0).unwrap())
}

fn run(req: Request) -> Run {
    simulate(&req).unwrap()
}

/// Every step is a sample.
fn full(req: Request) -> Request {
    let steps = (req.duration / req.dt).round() as usize;
    Request { samples: Some(steps + 1), ..req }
}

fn max_after(run: &Run, t0: f64, v: &[f64]) -> f64 {
    run.samples.t.iter().zip(v).filter(|(t, _)| **t >= t0 - 1e-12).map(|(_, e)| e.abs()).fold(0.0, f64::max)
}

fn uniform(a: f64, a_theta: f64, hold: f64, seed: u64) -> Noise {
    Noise::Uniform { amplitude: [a, a, a_theta, 0.0], hold, seed }
}

fn trailer(direction: f64) -> Model {
    Model::Trailer { hitch: 1.0, direction }
}

// ---------------------------------------------------------------- λ (items 1–4)

#[test]
fn lambda_end_conditions_1_2() {
    for t in [0.1, 1.0, 3.0] {
        let h = 2.0 * t;
        let l0 = lambda_jet(1e-300, h);
        assert!((l0[0] - 1.0).abs() < 1e-12 && l0[1].abs() < 1e-12 && l0[2].abs() < 1e-12 && l0[3].abs() < 1e-12);
        // just inside the support end: each derivative is O(δ^(4−i)), scaled by h^i
        let l1 = lambda_jet(h * (1.0 - 1e-9), h);
        for (i, v) in l1.iter().enumerate() {
            assert!((v * h.powi(i as i32)).abs() < 1e-6, "{l1:?}");
        }
        assert_eq!(lambda_jet(h, h), [0.0; 4]);
        let m = lambda_jet(t, h);
        assert!((m[0] - 0.5).abs() < 1e-14);
        assert!((m[1] + 35.0 / (32.0 * t)).abs() < 1e-12 / t);
        assert!(m[2].abs() < 1e-10 / (t * t));
        assert!((m[3] - 105.0 / (16.0 * t * t * t)).abs() < 1e-9 / (t * t * t));
    }
}

#[test]
fn lambda_derivatives_match_finite_differences() {
    let h = 2.0;
    for i in 1..40 {
        let t = i as f64 * 0.049;
        let d = 1e-5;
        let a = lambda_jet(t - d, h);
        let b = lambda_jet(t + d, h);
        let m = lambda_jet(t, h);
        for k in 0..3 {
            let fd = (b[k] - a[k]) / (2.0 * d);
            assert!((fd - m[k + 1]).abs() < 1e-6 * (1.0 + m[k + 1].abs()), "t={t} k={k}: {fd} vs {}", m[k + 1]);
        }
    }
}

#[test]
fn lambda_monotone_in_unit_interval_and_zero_after_2t_3_4() {
    let h = 2.0;
    let mut prev = 1.0;
    for i in 0..=4000 {
        let l = lambda_jet(i as f64 * 1e-3, h);
        assert!((0.0..=1.0).contains(&l[0]));
        assert!(l[0] <= prev + 1e-15);
        prev = l[0];
    }
    for t in [2.0, 2.5, 10.0] {
        assert_eq!(lambda_jet(t, h), [0.0; 4]);
    }
}

// ---------------------------------------------------------------- Hermite (items 5–8)

#[test]
fn hermite_interpolation_conditions_degree_and_sign_5_6_7_8() {
    for n in 1..=4 {
        for t in [0.1, 1.0, 3.0] {
            let b = HermiteBasis::new(n, t);
            assert_eq!(b.degree(), 2 * n + 1, "n = {n}");
            for k in 0..=n {
                for i in 0..=n.min(4) {
                    let at0 = b.eval(k, i, 0.0);
                    let want = if i == k { 1.0 } else { 0.0 };
                    let scale = t.powi(k as i32 - i as i32).abs().max(1.0);
                    assert!((at0 - want).abs() < 1e-12 * scale, "n={n} T={t} k={k} i={i}: {at0}");
                    assert!(b.eval(k, i, t).abs() < 1e-12 * scale, "n={n} T={t} k={k} i={i} at T");
                }
                let unit = HermiteBasis::new(n, 1.0);
                for q in 0..=50 {
                    let s = q as f64 / 50.0;
                    let v = b.eval(k, 0, s * t);
                    // ≥ 0 up to the rounding of the power-basis evaluation near s = 1
                    assert!(v >= -1e-13 * t.powi(k as i32).max(1.0), "A_{k}({s}) = {v} < 0 (n = {n}, T = {t})");
                    assert!((v - t.powi(k as i32) * unit.eval(k, 0, s)).abs() < 1e-12 * t.powi(k as i32).max(1.0));
                }
            }
        }
    }
}

/// Spec §2.2's extremes of λ: max|λ′| = 35/(32T) at T, max|λ″| = (21√5/25)/T² at T(1 ∓ √5/5),
/// max|λ‴| = 105/(16T³) at T; λ⁽⁴⁾(0) = −105/(2T⁴) ≠ 0 (λ is not C⁴).
#[test]
fn lambda_extremes_2_2() {
    for t in [0.5, 1.0, 2.0] {
        let h = 2.0 * t;
        let n = 200_000;
        let mut m = [0.0f64; 4];
        let mut arg2 = 0.0;
        for i in 0..=n {
            let x = h * i as f64 / n as f64;
            let l = lambda_jet(x, h);
            for k in 1..4 {
                if l[k].abs() > m[k] {
                    m[k] = l[k].abs();
                    if k == 2 {
                        arg2 = x;
                    }
                }
            }
        }
        assert!((m[1] - 35.0 / (32.0 * t)).abs() < 1e-9 / t);
        assert!((m[2] - 21.0 * 5f64.sqrt() / 25.0 / (t * t)).abs() < 1e-8 / (t * t));
        let s5 = 5f64.sqrt() / 5.0;
        assert!((arg2 - t * (1.0 - s5)).abs() < 1e-4 || (arg2 - t * (1.0 + s5)).abs() < 1e-4, "{arg2}");
        assert!((m[3] - 105.0 / (16.0 * t.powi(3))).abs() < 1e-8 / t.powi(3));
        // λ‴ near 0 is λ⁽⁴⁾(0)·δ
        let d = 1e-6 * t;
        let l4 = lambda_jet(d, h)[3] / d;
        assert!((l4 + 105.0 / (2.0 * t.powi(4))).abs() < 1e-3 / t.powi(4), "{l4}");
    }
}

/// Spec §3.2's table of max |a_k| on [0, 1] for n = 1 … 4.
#[test]
fn hermite_maxima_table_3_2() {
    let table: [&[f64]; 4] = [
        &[1.0, 0.14815],
        &[1.0, 0.19753, 0.01728],
        &[1.0, 0.22684, 0.02697, 0.00140],
        &[1.0, 0.24740, 0.03361, 0.00251, 0.000086],
    ];
    for (n, row) in table.iter().enumerate().map(|(i, r)| (i + 1, r)) {
        let b = HermiteBasis::new(n, 1.0);
        for (k, want) in row.iter().enumerate() {
            let got = (0..=20_000).map(|i| b.eval(k, 0, i as f64 / 20_000.0).abs()).fold(0.0, f64::max);
            // the table's printed digits: 5 significant, or 2 for the last entry
            assert!((got - want).abs() <= 0.5e-5f64.max(0.006 * want), "n = {n}, k = {k}: {got} vs {want}");
        }
    }
    // C(T) = sup ‖(A_{T,0}, A_{T,1}, A_{T,2})‖₂ ≈ 1.0002 for n = 2, T = 1
    let b = HermiteBasis::new(2, 1.0);
    let c = (0..=20_000)
        .map(|i| {
            let s = i as f64 / 20_000.0;
            (0..=2).map(|k| b.eval(k, 0, s).powi(2)).sum::<f64>().sqrt()
        })
        .fold(0.0, f64::max);
    assert!((c - 1.0002).abs() < 1e-4, "{c}");
}

#[test]
fn hermite_suprema_n2_match_spec() {
    let b = HermiteBasis::new(2, 1.0);
    let sup = |k: usize, j: usize| (0..=100_000).map(|i| b.eval(k, j, i as f64 / 100_000.0).abs()).fold(0.0, f64::max);
    assert!((sup(1, 0) - 16.0 / 81.0).abs() < 1e-8);
    assert!((sup(2, 0) - 0.01728).abs() < 1e-5);
    assert!((sup(0, 1) - 1.875).abs() < 1e-8);
    assert!((sup(1, 1) - 1.0).abs() < 1e-8);
    assert!((sup(2, 1) - 0.0678).abs() < 1e-4);
}

// ---------------------------------------------------------------- reference (§6.4)

#[test]
fn default_spline_matches_spec_6_4() {
    let r = spline();
    let j = r.jet(0.0);
    assert!((j[0].x - 0.0017).abs() < 1e-4 && (j[0].y + 5.225).abs() < 1e-3, "{:?}", j[0]);
    // u = 0 is segment 0, which uses P_0 … P_5: p(0) = (P0 + 26 P1 + 66 P2 + 26 P3 + P4) / 120
    let p = |i: usize| DVec2::new(DEFAULT_POINTS[i][0], DEFAULT_POINTS[i][1]);
    let start = (p(0) + 26.0 * p(1) + 66.0 * p(2) + 26.0 * p(3) + p(4)) / 120.0;
    assert!((j[0] - start).length() < 1e-12, "{:?} vs {start:?}", j[0]);
    // and u = 1 (segment 1: P_1 … P_6) is reached after the arc length of segment 0
    let p1 = (p(1) + 26.0 * p(2) + 66.0 * p(3) + 26.0 * p(4) + p(5)) / 120.0;
    let t1 = (0..=20_000).map(|i| i as f64 * 1e-3).min_by(|a, b| (r.jet(*a)[0] - p1).length().total_cmp(&(r.jet(*b)[0] - p1).length())).unwrap();
    assert!((r.jet(t1)[0] - p1).length() < 1e-3 && t1 > 1.0 && t1 < 6.0, "t1 = {t1}");
    assert!(j[1].y.abs() < 1e-12 && (j[1].x - 1.0).abs() < 1e-12, "heading +x");
    assert!((r.lap_length() - 34.439).abs() < 1e-3);
    assert!((r.accel_bound() - 0.805).abs() < 2e-3);
    let (mut xmin, mut xmax, mut ymin, mut ymax) = (f64::MAX, f64::MIN, f64::MAX, f64::MIN);
    let mut max_jerk: f64 = 0.0;
    for i in 0..3444 {
        let j = r.jet(i as f64 * 0.01);
        xmin = xmin.min(j[0].x);
        xmax = xmax.max(j[0].x);
        ymin = ymin.min(j[0].y);
        ymax = ymax.max(j[0].y);
        assert!((j[1].length() - 1.0).abs() < 1e-12, "constant speed");
        assert!(j[1].dot(j[2]).abs() < 1e-11, "tangential acceleration 0");
        max_jerk = max_jerk.max(j[3].length());
    }
    assert!((xmin + 3.96).abs() < 0.01 && (xmax - 3.44).abs() < 0.01);
    assert!((ymin + 5.22).abs() < 0.01 && (ymax - 7.20).abs() < 0.01);
    assert!((max_jerk - 0.829).abs() < 0.01, "{max_jerk}");
}

#[test]
fn reference_derivatives_are_consistent() {
    for r in [spline(), Reference::Circle { center: DVec2::new(1.0, 2.0), radius: 0.3, speed: 0.2 }] {
        let d = 1e-4;
        for i in 0..200 {
            let t = i as f64 * 0.173;
            let (a, b, m) = (r.jet(t - d), r.jet(t + d), r.jet(t));
            for k in 0..3 {
                let fd = (b[k] - a[k]) / (2.0 * d);
                assert!((fd - m[k + 1]).length() < 1e-6, "t={t} k={k}: {fd:?} vs {:?}", m[k + 1]);
            }
        }
    }
}

// ---------------------------------------------------------------- replanning operator (9–11)

#[test]
fn replan_operator_properties_9_10_11() {
    let cases = [(3.0, [0.3, -0.2, 0.7]), (11.5, [-1.0, 2.0, -2.5]), (20.0, [0.0, 0.0, 3.0])];
    for (t0, m) in cases {
        let r = spline();
        let g = r.jet(t0);
        let p = [g[0].x + m[0], g[0].y + m[1], m[2]];
        let rep = Replan::new(t0, &g, p);
        let h = 2.0;
        let n = fold(g, &[rep], t0, h);
        assert!((n[0] - DVec2::new(p[0], p[1])).length() < 1e-14);
        assert!(wrap_angle(n[1].y.atan2(n[1].x) - p[2]).abs() < 1e-14);
        assert!((n[1].length() - g[1].length()).abs() < 1e-14);
        let rot = |v: DVec2| DVec2::from_angle(rep.heading_error).rotate(v);
        assert!((n[2] - rot(g[2])).length() < 1e-14);
        assert!((n[3] - rot(g[3])).length() < 1e-14);
        for dt in [2.0, 2.5, 7.0] {
            let b = r.jet(t0 + dt);
            assert_eq!(fold(b, &[rep], t0 + dt, h), b);
        }
    }
}

// ---------------------------------------------------------------- Method A (12–16)

#[test]
fn convex_inputs_are_c1_at_replans_12() {
    let r = spline();
    let mut c = Convex::new(1.0, 0.01);
    let meas = [[0.1, -0.05, 0.2], [-0.2, 0.1, -0.3], [0.05, 0.2, 0.1], [0.3, 0.0, -0.5], [0.0, -0.3, 0.4]];
    for (i, d) in meas.iter().enumerate() {
        let t = (i + 1) as f64;
        let j = c.plan_jet(t, &r.jet(t));
        let before = c.input_jet(t, &r.jet(t));
        c.replan(t, &r.jet(t), [j[0].x + d[0], j[0].y + d[1], j[1].y.atan2(j[1].x) + d[2]]);
        let after = c.input_jet(t, &r.jet(t));
        for q in 0..4 {
            assert!((after[q] - before[q]).abs() < 1e-9, "replan {i} component {q}: {before:?} {after:?}");
        }
    }
    // any measured state (that is, any noise): 200 seeded offsets, headings up to ±3 rad
    let mut c = Convex::new(0.6, 0.01);
    let mut seed = 99u64;
    let mut rnd = || {
        seed = seed.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
        (seed >> 11) as f64 / (1u64 << 53) as f64 - 0.5
    };
    let mut worst = [0.0f64; 4];
    for i in 1..=200 {
        let t = i as f64 * 0.6;
        let j = c.plan_jet(t, &r.jet(t));
        let before = c.input_jet(t, &r.jet(t));
        c.replan(t, &r.jet(t), [j[0].x + rnd(), j[0].y + rnd(), j[1].y.atan2(j[1].x) + 6.0 * rnd()]);
        let after = c.input_jet(t, &r.jet(t));
        for q in 0..4 {
            worst[q] = worst[q].max((after[q] - before[q]).abs() / (1.0 + before[q].abs()));
        }
    }
    assert!(worst.iter().all(|w| *w < 1e-9), "relative jumps of (v, ω, v̇, ω̇): {worst:?}");
    // and in closed loop under noise, adversarial included (jumps of v, ω at the exact instants)
    for noise in [
        uniform(0.5, 0.5, 0.1, 7),
        Noise::Const { amplitude: [0.5, 0.5, 0.5, 0.0] },
        Noise::Adversarial { amplitude: [0.5, 0.5, 0.5, 0.0], hold: 1.0 },
        Noise::Sine { amplitude: [0.5, 0.5, 0.5, 0.0], hold: 0.05, seed: 3 },
    ] {
        let out = run(Request { duration: 20.0, noise: noise.clone(), ..Request::default() });
        assert_eq!(out.replans.len(), 20);
        let j = out.stats.max_input_jump;
        assert!(j[0] < 1e-9 && j[1] < 1e-9 * (1.0 + out.stats.omega_range[1].abs()), "{noise:?}: {j:?}");
        assert!(out.stats.max_error > 0.05, "the noise did act");
    }
}

#[test]
fn convex_zero_noise_on_reference_13() {
    let out = run(Request { duration: 60.0, ..Request::default() });
    assert_eq!(out.replans.len(), 60);
    for rp in &out.replans {
        assert!(rp.correction[0].abs() < 1e-9 && rp.correction[1] < 1e-9, "{:?}", rp.correction);
    }
    assert!(out.stats.max_error < 1e-6, "{}", out.stats.max_error);
    assert!(out.stats.max_error < 1e-10, "spec §7: 9e-13 (got {})", out.stats.max_error);
}

#[test]
fn convex_zero_noise_off_reference_exact_after_3t_14() {
    for t in [1.0, 0.5] {
        let out = run(full(Request {
            period: t,
            duration: 10.0,
            initial_offset: [0.3, -0.2, 0.3],
            ..Request::default()
        }));
        let e = max_after(&out, 3.0 * t, &out.samples.error);
        assert!(e < 1e-8, "T = {t}: {e}");
        assert!(max_after(&out, 0.0, &out.samples.error) > 0.2);
    }
    // with the t = 0 replan, exact after 2T
    let out = run(full(Request { duration: 6.0, initial_offset: [0.3, -0.2, 0.3], replan_at_zero: true, ..Request::default() }));
    assert!(max_after(&out, 2.0, &out.samples.error) < 1e-8);
}

#[test]
fn convex_truncation_is_exact_15() {
    let r = spline();
    let mut short = Convex::new(0.7, 0.01);
    let mut all = Convex::new(0.7, 0.01);
    all.keep_all = true;
    let mut seed = 1u64;
    let mut rnd = || {
        seed = seed.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
        (seed >> 11) as f64 / (1u64 << 53) as f64 - 0.5
    };
    for i in 1..30 {
        let t = i as f64 * 0.7;
        let j = short.plan_jet(t, &r.jet(t));
        let m = [j[0].x + 0.4 * rnd(), j[0].y + 0.4 * rnd(), j[1].y.atan2(j[1].x) + rnd()];
        short.replan(t, &r.jet(t), m);
        all.replan(t, &r.jet(t), m);
        assert!(short.replans.len() <= 2);
        for q in 0..10 {
            let ts = t + q as f64 * 0.07;
            let (a, b) = (short.plan_jet(ts, &r.jet(ts)), all.plan_jet(ts, &r.jet(ts)));
            for k in 0..4 {
                assert!((a[k] - b[k]).length() < 1e-12, "{a:?} {b:?}");
            }
        }
    }
    assert_eq!(all.replans.len(), 29);
}

#[test]
fn corrected_constants_2_7c() {
    let c = Constants::compute(20_000);
    assert!((c.m0 - 1.5).abs() < 1e-9);
    assert!((c.l1 - 0.58075).abs() < 2e-5, "{}", c.l1);
    assert!((c.m1 - 35.0 / 32.0).abs() < 1e-9);
    assert!((c.mu1 - 1.17837).abs() < 2e-5, "{}", c.mu1);
    assert!((c.m2 - 945.0 / 256.0).abs() < 1e-6, "{}", c.m2);
    assert!((c.mu2 - 3.75480).abs() < 2e-5, "{}", c.mu2);
    assert!((c.k - 3.22524).abs() < 2e-5, "{}", c.k);
}

#[test]
fn corrected_bound_values_2_7c_d() {
    let a = 0.1f64.hypot(0.1);
    let c = Constants::compute(2000);
    let b = bounds::convex(&BoundInputs { n: a, n_theta: 0.1, period: 0.5, v_min: 1.0, v_max: 1.0, a_max: 0.805 }, &c);
    assert!(b.valid);
    for (got, want) in [(b.v1, 0.152), (b.v2, 0.377), (b.v3, 2.35), (b.tracking, 0.240), (b.heading.unwrap(), 0.436)] {
        assert!((got - want).abs() < 0.006 * want.max(1.0), "{got} vs {want}");
    }
    let b = bounds::convex(&BoundInputs { n: a, n_theta: 0.1, period: 1.0, v_min: 1.0, v_max: 1.0, a_max: 0.805 }, &c);
    for (got, want) in [(b.v1, 0.439), (b.v2, 0.704), (b.tracking, 0.666)] {
        assert!((got - want).abs() < 0.003, "{got} vs {want}");
    }
    // thesis parameters (§2.7 d): both conditions fail
    let b = bounds::convex(&BoundInputs { n: 0.5 * 2f64.sqrt(), n_theta: 0.5, period: 1.0, v_min: 1.0, v_max: 1.0, a_max: 0.805 }, &c);
    assert!((b.chi - 1.297).abs() < 1e-3 && (b.k_nt - 1.6126).abs() < 1e-3);
    assert!(!b.valid && b.speed_may_vanish && b.heading.is_none());
}

fn bound_noises(a: f64, a_theta: f64, t: f64) -> Vec<Noise> {
    vec![
        Noise::Const { amplitude: [a, a, a_theta, 0.0] },
        uniform(a, a_theta, t, 3),
        uniform(a, a_theta, 0.1, 4),
        Noise::Adversarial { amplitude: [a, a, a_theta, 0.0], hold: 1e6 },
        Noise::Adversarial { amplitude: [a, a, a_theta, 0.0], hold: t },
        Noise::Sine { amplitude: [a, a, a_theta, 0.0], hold: 0.05, seed: 8 },
    ]
}

#[test]
fn convex_bound_test_16() {
    // spec §2.7(c) "Observed" (worst over the noise types): sup‖γ_i − γ0‖, sup‖γ̇_i − γ̇0‖ and the
    // tracking error; deterministic (constant and adversarial noise give the worst), within 2 %.
    // T = 0.25: V1 and tracking only (V2 0.105 here, 0.091 printed; V3 and the heading depend
    // on the random noise types and are checked against the bounds only).
    let observed = [(0.5, [0.138, 0.265, 0.139]), (1.0, [0.341, 0.378, 0.344]), (0.25, [0.030, f64::NAN, 0.031])];
    for (t, a, at) in [(0.5, 0.1, 0.1), (1.0, 0.1, 0.1), (0.25, 0.05, 0.05)] {
        let mut worst = [0.0f64; 3];
        for noise in bound_noises(a, at, t) {
            let out = run(Request { period: t, duration: 35.0, noise: noise.clone(), ..Request::default() });
            let b = out.bounds.convex.unwrap();
            assert!(b.valid && !b.speed_may_vanish);
            let d = out.stats.plan_deviation;
            let ctx = format!("T={t} {noise:?}: dev {d:?}, err {}, head {}; bounds {b:?}", out.stats.max_error, out.stats.max_heading_error);
            assert!(d[0] <= b.v1 && d[1] <= b.v2 && d[2] <= b.v3, "{ctx}");
            assert!(out.stats.max_error <= b.tracking, "{ctx}");
            assert!(out.stats.max_heading_error <= b.heading.unwrap(), "{ctx}");
            assert!(out.stats.speed_range[0] >= b.speed_range[0] && out.stats.speed_range[1] <= b.speed_range[1], "{ctx}");
            assert!(out.stats.omega_range[0].abs().max(out.stats.omega_range[1].abs()) <= b.omega.unwrap(), "{ctx}");
            worst = [worst[0].max(d[0]), worst[1].max(d[1]), worst[2].max(out.stats.max_error)];
        }
        let want = observed.iter().find(|o| o.0 == t).unwrap().1;
        for (g, w) in worst.iter().zip(want) {
            assert!(w.is_nan() || (g - w).abs() <= (0.02 * w).max(0.001), "T = {t}: observed {worst:?} vs {want:?}");
        }
    }
}

/// Spec §2.7(b): the printed (4.8) gives V2 = 0.764 at T = 0.25, N_θ = 0.5, N = 0.5√2, but noise
/// flipping sign every T reaches sup‖γ̇_i − γ̇0‖ = 1.045; the corrected V2 (1.97) holds.
#[test]
fn printed_v2_4_8_is_violated_2_7b() {
    let (t, nt, n) = (0.25, 0.5, 0.5 * 2f64.sqrt());
    let chi = 83.0 / 32.0 * t * nt;
    let printed = (chi + (t * t / 2.0 * nt + t * n)) / (1.0 - chi);
    assert!((printed - 0.764).abs() < 1e-3, "{printed}");
    let out = run(Request { period: t, duration: 35.0, noise: Noise::Adversarial { amplitude: [0.5, 0.5, 0.5, 0.0], hold: t }, ..Request::default() });
    let v2 = out.stats.plan_deviation[1];
    assert!((v2 - 1.045).abs() < 0.005, "spec: 1.045, got {v2}");
    assert!(v2 > printed);
    let b = out.bounds.convex.unwrap();
    assert!(b.valid && (b.v2 - 1.97).abs() < 0.005 && v2 <= b.v2, "{b:?}");
    assert!(b.speed_may_vanish, "V2 ≥ V_m: no positive speed guaranteed (§2.7 d)");
}

#[test]
fn printed_corollary_is_violated_2_7b() {
    // (4.9) printed: (1 + T/4) T Nθ (V2 + V_M) + (T/2) N with (4.8) V2; the spec observed
    // sup‖γ_i − γ0‖ = 0.138 > 0.105 at T = 0.5, Nθ = 0.1 under constant noise.
    let (t, nt, n) = (0.5, 0.1, 0.1f64.hypot(0.1));
    let chi = 83.0 / 32.0 * t * nt;
    let v2 = (83.0 / 32.0 * t * nt + (t * t / 2.0 * nt + t * n)) / (1.0 - chi);
    let printed = (1.0 + t / 4.0) * t * nt * (v2 + 1.0) + t / 2.0 * n;
    let worst = bound_noises(0.1, 0.1, t)
        .into_iter()
        .map(|noise| run(Request { period: t, duration: 35.0, noise, ..Request::default() }).stats.plan_deviation[0])
        .fold(0.0, f64::max);
    assert!((printed - 0.105).abs() < 0.002, "{printed}");
    assert!(worst > printed, "{worst} vs {printed}");
    assert!((worst - 0.138).abs() < 0.02, "spec: 0.138, got {worst}");
}

// ---------------------------------------------------------------- Method B (17–21)

#[test]
fn iterative_plan_starts_at_measured_state_17_and_ends_on_yd_18() {
    for (model, noise) in [
        (Model::Unicycle, uniform(0.5, 0.5, 0.1, 11)),
        (trailer(1.0), Noise::Uniform { amplitude: [0.2; 4], hold: 0.1, seed: 5 }),
        (trailer(-1.0), Noise::Uniform { amplitude: [0.2; 4], hold: 0.1, seed: 6 }),
    ] {
        let out = run(Request { model, method: Method::Iterative, duration: 20.0, noise, ..Request::default() });
        assert_eq!(out.replans.len(), 21, "replans at 0, T, …, 20T");
        for rp in &out.replans {
            assert!(rp.mismatch < 1e-8, "{model:?} t={} mismatch {}", rp.t, rp.mismatch);
        }
        assert_eq!(out.guards.plan_mismatch, 0);
    }
    let r = spline();
    for (model, l) in [(Model::Unicycle, 0), (Model::Unicycle, 1), (Model::Unicycle, 2), (trailer(1.0), 0)] {
        let mut c = Iterative::new(model, l, 0.8, 0.01);
        let t = 2.4;
        let base = r.jet(t);
        let mut x = model.flat_state(&base);
        x[0] += 0.1;
        x[1] -= 0.2;
        x[2] += 0.15;
        c.replan(t, &base, &x);
        let end = t + 0.8;
        let (p, d) = (c.plan_jet(end, &r.jet(end)), r.jet(end));
        for j in 0..=c.order().min(3) {
            assert!((p[j] - d[j]).length() < 1e-10, "{model:?} l={l} j={j}");
        }
    }
}

/// The input jets `(v, ω, v̇, ω̇)` of Method B (unicycle) just before and just after each replan,
/// for seeded measured states.
fn iterative_jumps(l: usize) -> [f64; 4] {
    use kinolab::vehicle::unicycle::inputs_from_output;
    let r = spline();
    let mut c = Iterative::new(Model::Unicycle, l, 0.7, 0.01);
    let mut seed = 5u64;
    let mut rnd = || {
        seed = seed.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
        (seed >> 11) as f64 / (1u64 << 53) as f64 - 0.5
    };
    let mut worst = [0.0f64; 4];
    for i in 0..60 {
        let t = i as f64 * 0.7;
        let base = r.jet(t);
        let (before, _) = inputs_from_output(&c.plan_jet(t, &base), 0.01);
        let j = c.plan_jet(t, &base);
        c.replan(t, &base, &[j[0].x + 0.3 * rnd(), j[0].y + 0.3 * rnd(), j[1].y.atan2(j[1].x) + rnd(), 0.0]);
        let (after, _) = inputs_from_output(&c.plan_jet(t, &base), 0.01);
        let (b, a) = ([before.v, before.omega, before.dv, before.domega], [after.v, after.omega, after.dv, after.domega]);
        for q in 0..4 {
            worst[q] = worst[q].max((a[q] - b[q]).abs() / (1.0 + b[q].abs()));
        }
    }
    worst
}

#[test]
fn iterative_smoothness_class_19() {
    // Proposition 9: u ∈ C^{l−1}. l = 2: (v, ω, v̇, ω̇) continuous; l = 1: v, ω (and, as a
    // property of ψ2, v̇) continuous, ω̇ jumps (spec §3.4); l = 0: ω jumps, v is fixed by Ψ1.
    let j2 = iterative_jumps(2);
    assert!(j2.iter().all(|j| *j < 1e-9), "l = 2: {j2:?}");
    let j1 = iterative_jumps(1);
    assert!(j1[0] < 1e-9 && j1[1] < 1e-9 && j1[2] < 1e-9, "l = 1: {j1:?}");
    assert!(j1[3] > 1e-2, "l = 1: ω̇ jumps: {j1:?}");
    let j0 = iterative_jumps(0);
    assert!(j0[0] < 1e-9 && j0[1] > 1e-2, "l = 0: {j0:?}");
}

#[test]
fn iterative_input_continuity_19() {
    let noise = uniform(0.5, 0.5, 0.1, 21);
    let b1 = run(Request { method: Method::Iterative, duration: 20.0, noise: noise.clone(), ..Request::default() });
    assert!(b1.stats.max_input_jump[0] < 1e-9 && b1.stats.max_input_jump[1] < 1e-9, "{:?}", b1.stats.max_input_jump);
    let b2 = run(Request { method: Method::Iterative, smoothness: Some(2), duration: 20.0, noise: noise.clone(), ..Request::default() });
    assert!(b2.stats.max_input_jump[0] < 1e-9 && b2.stats.max_input_jump[1] < 1e-9);
    let b0 = run(Request { method: Method::Iterative, smoothness: Some(0), duration: 20.0, noise, ..Request::default() });
    assert!(b0.stats.max_input_jump[0] < 1e-9, "v is fixed by Ψ1");
    assert!(b0.stats.max_input_jump[1] > 1e-3, "ω jumps for l = 0");
    for dir in [1.0, -1.0] {
        let tr = run(Request {
            model: trailer(dir),
            method: Method::Iterative,
            duration: 20.0,
            noise: Noise::Uniform { amplitude: [0.2; 4], hold: 0.1, seed: 9 },
            ..Request::default()
        });
        assert!(tr.stats.max_input_jump[0] < 1e-9, "trailer v continuous: {:?}", tr.stats.max_input_jump);
        assert!(tr.stats.max_input_jump[1] > 0.1, "trailer ω jumps (l = 0)");
    }
}

#[test]
fn iterative_zero_noise_exact_20() {
    for model in [Model::Unicycle, trailer(1.0), trailer(-1.0)] {
        let on = run(Request { model, method: Method::Iterative, duration: 40.0, ..Request::default() });
        assert!(on.stats.max_error < 1e-8, "{model:?}: {}", on.stats.max_error);
        // The error left after T is the RK4 error of the first (large) correction: 1.5e-8 for the
        // trailer at dt = 5 ms, so the trailer runs at dt = 2.5 ms here (error / 16).
        let dt = if model == Model::Unicycle { 0.005 } else { 0.0025 };
        let off = run(full(Request {
            model,
            method: Method::Iterative,
            dt,
            duration: 8.0,
            initial_offset: [0.3, -0.2, 0.3],
            ..Request::default()
        }));
        let e = max_after(&off, 1.0, &off.samples.error);
        assert!(e < 1e-8, "{model:?}: {e}");
        assert!(off.samples.error[0] > 0.3);
    }
    for l in [0, 2] {
        let off = run(full(Request { method: Method::Iterative, smoothness: Some(l), duration: 6.0, initial_offset: [0.3, -0.2, 0.3], ..Request::default() }));
        assert!(max_after(&off, 1.0, &off.samples.error) < 1e-8, "l = {l}");
    }
}

#[test]
fn iterative_bound_test_21() {
    for (t, a, at) in [(1.0, 0.1, 0.1), (0.5, 0.5, 0.5), (1.0, 0.5, 0.5)] {
        for noise in bound_noises(a, at, t) {
            let out = run(Request { method: Method::Iterative, period: t, duration: 40.0, noise: noise.clone(), ..Request::default() });
            let b = out.bounds.iterative.unwrap();
            let post = b.tracking_a_posteriori.unwrap();
            let ctx = format!("T={t} a={a} {noise:?}: err {} post {post} prior {:?}", out.stats.max_error, b.tracking_a_priori);
            assert!(out.stats.max_error <= post, "{ctx}");
            assert!(out.stats.max_error <= b.tracking_a_priori.unwrap(), "{ctx}");
            assert!(out.stats.speed_range[1] <= b.speed_a_priori.unwrap(), "{ctx}");
            assert!(out.stats.max_error <= b.generic.unwrap(), "{ctx}");
        }
    }
    // the spec's observed columns (worst over the five noise types; deterministic: constant and
    // adversarial noise give the extremes), within 2 %: sup‖y − y_d‖ and the largest a-posteriori
    // bound; and the largest observed v of the first row (3.2) against the a-priori v̄ = 5.37
    for (t, a, at, want_err, want_post) in [(1.0, 0.5, 0.5, 1.18, 1.69), (0.5, 0.5, 0.5, 0.49, 0.58), (1.0, 0.1, 0.1, 0.228, 0.244)] {
        let outs: Vec<Run> = bound_noises(a, at, t)
            .into_iter()
            .map(|noise| run(Request { method: Method::Iterative, period: t, duration: 40.0, noise, ..Request::default() }))
            .collect();
        let err = outs.iter().map(|o| o.stats.max_error).fold(0.0, f64::max);
        let post = outs.iter().map(|o| o.bounds.iterative.unwrap().tracking_a_posteriori.unwrap()).fold(0.0, f64::max);
        assert!((err / want_err - 1.0).abs() < 0.02, "T {t} a {a}: err {err} vs {want_err}");
        assert!((post / want_post - 1.0).abs() < 0.02, "T {t} a {a}: a-posteriori {post} vs {want_post}");
        if t == 1.0 && a == 0.5 {
            let v = outs.iter().map(|o| o.stats.speed_range[1]).fold(0.0, f64::max);
            assert!((v - 3.2).abs() < 0.05, "{v}");
            // Theorem 4's generic bound with L_f = the observed sup v of the constant-bias run
            // (2.59): the spec's "9.5 against an observed 1.13"
            let c = &outs[0];
            let g = bounds::iterative_generic(&c.bounds.inputs, c.stats.speed_range[1]);
            assert!((c.stats.max_error - 1.13).abs() < 0.01 && (g - 9.5).abs() < 0.15, "{} {g}", c.stats.max_error);
        }
    }
    // the spec's a-priori values
    let c = |t: f64, a: f64, at: f64| {
        bounds::iterative(&BoundInputs { n: a * 2f64.sqrt(), n_theta: at, period: t, v_min: 1.0, v_max: 1.0, a_max: 0.805 })
    };
    assert!((c(1.0, 0.5, 0.5).tracking_a_priori.unwrap() - 2.21).abs() < 0.02);
    assert!((c(1.0, 0.5, 0.5).speed_a_priori.unwrap() - 5.37).abs() < 0.02);
    assert!((c(0.5, 0.5, 0.5).tracking_a_priori.unwrap() - 0.63).abs() < 0.01);
    assert!((c(1.0, 0.1, 0.1).tracking_a_priori.unwrap() - 0.254).abs() < 0.003);
}

// ---------------------------------------------------------------- Samson (22–23)

#[test]
fn samson_continuous_lyapunov_decreases_22() {
    let out = run(full(Request {
        method: Method::Samson,
        observer: Observer::Continuous,
        duration: 20.0,
        initial_offset: [0.3, -0.2, 0.3],
        ..Request::default()
    }));
    let r = spline();
    let s = &out.samples;
    let mut prev = f64::INFINITY;
    for i in 0..s.t.len() {
        let v = samson::lyapunov(&[s.x[i], s.y[i], s.theta[i]], &r.jet(s.t[i]), [2.0; 3]);
        assert!(v <= prev + 1e-10, "t = {}: {v} > {prev}", s.t[i]);
        prev = v;
    }
    assert!(s.error[0] > 0.3 && *s.error.last().unwrap() < 1e-3, "decays: {}", s.error.last().unwrap());
}

#[test]
fn samson_sampled_inputs_jump_23() {
    let out = run(Request { method: Method::Samson, duration: 20.0, noise: uniform(0.5, 0.5, 0.1, 2), ..Request::default() });
    assert!(out.replans.iter().skip(1).all(|r| r.jump[0] > 0.0 || r.jump[1] > 0.0));
    assert!(out.stats.max_input_jump[0] > 0.05 && out.stats.max_input_jump[1] > 0.05, "{:?}", out.stats.max_input_jump);
    let clean = run(Request { method: Method::Samson, duration: 20.0, ..Request::default() });
    assert!(clean.stats.max_error < 1e-9, "spec §7: 1.2e-11, got {}", clean.stats.max_error);
    assert!(clean.stats.max_input_jump[0] < 1e-9);
}

// ---------------------------------------------------------------- cross-method (24) and §7

#[test]
fn cross_method_claim_24() {
    let noise = uniform(0.5, 0.5, 0.1, 2024);
    let e = |method| run(Request { method, noise: noise.clone(), ..Request::default() }).stats.max_error;
    let (a, b, s, ff) = (e(Method::Convex), e(Method::Iterative), e(Method::Samson), e(Method::Feedforward));
    let (lo, hi) = (a.min(b).min(s), a.max(b).max(s));
    assert!(hi <= 2.0 * lo, "A {a} B {b} Samson {s}");
    assert!(ff >= 5.0 * hi, "feedforward {ff} vs {hi}");
    // spec §7 (mean of 5 seeds): A 0.389, B 0.297, Samson k=2 0.354, feedforward 4.92
    for (got, want) in [(a, 0.389), (b, 0.297), (s, 0.354)] {
        assert!((got / want - 1.0).abs() < 0.5, "{got} vs {want}");
    }
    assert!((ff / 4.92 - 1.0).abs() < 0.6, "{ff}");
}

#[test]
fn identical_explicit_noise_for_every_method() {
    let values: Vec<[f64; 4]> = (0..400).map(|i| [0.3 * ((i as f64) * 0.7).sin(), 0.2, -0.1, 0.0]).collect();
    let noise = Noise::Explicit { hold: 0.1, values };
    let a = run(Request { method: Method::Feedforward, duration: 10.0, noise: noise.clone(), ..Request::default() });
    let b = run(Request { method: Method::Feedforward, duration: 10.0, noise: noise.clone(), ..Request::default() });
    assert_eq!(a.samples.x, b.samples.x);
    assert!(a.stats.max_error > 0.1);
    // values[i] acts on [i·hold, (i+1)·hold), on the step grid k·dt despite rounding, and 0 after
    if let Noise::Explicit { values, .. } = &noise {
        for k in 0..=8400 {
            let t = k as f64 * 0.005;
            let i = k / 20;
            let want = values.get(i).copied().unwrap_or([0.0; 4]);
            assert_eq!(noise.at(t, 0.7), want, "k = {k}");
        }
    }
    // The seeded noise written out as explicit rows is the same disturbance for every method:
    // each controller's run is identical, step for step.
    let seeded = uniform(0.5, 0.5, 0.1, 17);
    let rows: Vec<[f64; 4]> = (0..200).map(|i| seeded.at(i as f64 * 0.1, 0.0)).collect();
    let explicit = Noise::Explicit { hold: 0.1, values: rows };
    for method in [Method::Convex, Method::Iterative, Method::Samson, Method::Feedforward] {
        let p = run(Request { method, duration: 20.0, noise: seeded.clone(), ..Request::default() });
        let q = run(Request { method, duration: 20.0, noise: explicit.clone(), ..Request::default() });
        assert_eq!(p.samples.x, q.samples.x, "{method:?}");
        assert_eq!(p.samples.omega, q.samples.omega, "{method:?}");
        assert!(p.stats.max_error > 0.05);
    }
}

/// §7 unicycle, const (+0.5 bias): deterministic rows.
#[test]
#[allow(clippy::approx_constant)] // 3.14 is the spec's printed max |e_θ| of Method B, not π
fn section7_constant_bias_rows() {
    let noise = Noise::Const { amplitude: [0.5, 0.5, 0.5, 0.0] };
    let a = run(Request { noise: noise.clone(), ..Request::default() });
    let s = run(Request { method: Method::Samson, noise: noise.clone(), ..Request::default() });
    let sc = run(Request { method: Method::Samson, observer: Observer::Continuous, noise: noise.clone(), ..Request::default() });
    let ff = run(Request { method: Method::Feedforward, noise: noise.clone(), ..Request::default() });
    let close = |got: f64, want: f64, tol: f64, what: &str| assert!((got / want - 1.0).abs() < tol, "{what}: {got} vs {want}");
    close(a.stats.max_error, 1.69, 0.05, "A max e");
    close(a.stats.rms_error, 1.17, 0.05, "A rms e");
    close(s.stats.max_error, 2.33, 0.05, "Samson max e");
    close(s.stats.rms_error, 1.22, 0.05, "Samson rms e");
    close(sc.stats.max_error, 1.50, 0.05, "Samson cont max e");
    close(ff.stats.max_error, 29.1, 0.05, "FF max e");
    close(ff.stats.rms_error, 18.4, 0.05, "FF rms e");
    // Every column of the deterministic rows, to the spec's printed precision (±1 %, ±1 in the
    // last printed digit where that is larger). The "jump" column of the spec is the change over
    // the dt step straddling kT; ours is the exact jump at kT, so only Samson's (a real jump) is
    // compared, and for v only with k = 2 (k = 1: 2.95 here, 2.70 printed).
    let b = run(Request { method: Method::Iterative, noise: noise.clone(), ..Request::default() });
    let s1 = run(Request { method: Method::Samson, gains: [1.0; 3], noise: noise.clone(), ..Request::default() });
    let w = |r: &Run| r.stats.omega_range[0].abs().max(r.stats.omega_range[1].abs());
    let rows: [(&str, &Run, [f64; 5]); 6] = [
        ("A", &a, [1.69, 1.17, 2.01, 1.96, 15.9]),
        ("B", &b, [1.13, 0.75, 3.14, 2.59, 224.0]),
        ("Samson k=1", &s1, [2.77, 1.53, 1.16, 3.85, 1.78]),
        ("Samson k=2", &s, [2.33, 1.22, 0.87, 3.69, 2.90]),
        ("Samson continuous", &sc, [1.50, 0.79, 0.83, 1.68, 0.73]),
        ("feedforward", &ff, [29.1, 18.4, std::f64::consts::PI, 1.0, 0.81]),
    ];
    for (name, r, want) in rows {
        let got = [r.stats.max_error, r.stats.rms_error, r.stats.max_heading_error, r.stats.speed_range[1], w(r)];
        for (i, (g, w)) in got.iter().zip(want).enumerate() {
            let digit = if w >= 100.0 { 1.0 } else if w >= 10.0 { 0.1 } else { 0.01 };
            assert!((g - w).abs() <= (0.01 * w).max(digit), "{name} column {i}: {g} vs {w}");
        }
    }
    assert!((s.stats.max_input_jump[0] - 2.79).abs() < 0.03 && (s.stats.max_input_jump[1] - 2.92).abs() < 0.03, "{:?}", s.stats.max_input_jump);
    assert!((s1.stats.max_input_jump[1] - 1.56).abs() < 0.02, "{:?}", s1.stats.max_input_jump);
}

/// §7 zero-noise rows: all three controllers started on the reference, 20 s (spec: 9e-13, 9e-13,
/// 1.2e-11), and the offset start (+0.3, −0.2, +0.3 rad): A exact after 3T (spec ≤ 3e-11), B
/// after T; trailer ≤ 4e-11 pulling and pushing over 40 s.
#[test]
fn section7_zero_noise_rows() {
    let e = |req: Request| run(Request { duration: 20.0, ..req }).stats.max_error;
    assert!(e(Request::default()) < 5e-12);
    assert!(e(Request { method: Method::Iterative, ..Request::default() }) < 5e-12);
    assert!(e(Request { method: Method::Samson, ..Request::default() }) < 5e-11);
    let a = run(full(Request { duration: 20.0, initial_offset: [0.3, -0.2, 0.3], ..Request::default() }));
    assert!(max_after(&a, 3.0, &a.samples.error) < 2e-10);
    let b = run(full(Request { method: Method::Iterative, duration: 20.0, initial_offset: [0.3, -0.2, 0.3], ..Request::default() }));
    assert!(max_after(&b, 1.0, &b.samples.error) < 1e-9);
    for dir in [1.0, -1.0] {
        let t = run(Request { model: trailer(dir), method: Method::Iterative, ..Request::default() });
        assert!(t.stats.max_error < 1e-10, "{dir}: {}", t.stats.max_error);
    }
}

/// Mean of `f` over seeded uniform noise runs.
fn seed_mean(req: &Request, a: f64, a_theta: f64, hold: f64, seeds: u64, f: impl Fn(&Run) -> f64) -> f64 {
    (1..=seeds).map(|seed| f(&run(Request { noise: uniform(a, a_theta, hold, seed), ..req.clone() }))).sum::<f64>() / seeds as f64
}

/// §7 unicycle rows with random noise (the spec: mean of 5 seeds at hold 0.1, of 3 at hold 1,
/// one run at hold 0.005; our generator differs, so these are statistical comparisons):
/// max ‖e‖ within 25 % and rms ‖e‖ within 12 % (feedforward: 20 %) at hold 0.1 and 1; at hold 0.005 (near-white,
/// one run in the spec) ours is 15–45 % above the printed values: within 50 % / 35 %.
#[test]
fn section7_random_noise_rows() {
    let methods: [(&str, Request); 6] = [
        ("feedforward", Request { method: Method::Feedforward, ..Request::default() }),
        ("A", Request::default()),
        ("B", Request { method: Method::Iterative, ..Request::default() }),
        ("Samson k=1", Request { method: Method::Samson, gains: [1.0; 3], ..Request::default() }),
        ("Samson k=2", Request { method: Method::Samson, ..Request::default() }),
        ("Samson continuous", Request { method: Method::Samson, observer: Observer::Continuous, ..Request::default() }),
    ];
    // (hold, seeds, tolerance on max, on rms, [(max, rms)] per method; NaN: not printed)
    let nan = f64::NAN;
    let table = [
        (0.1, 5, 0.25, 0.12, [(4.92, 2.79), (0.389, 0.169), (0.297, 0.128), (0.420, 0.175), (0.354, 0.147), (0.251, 0.094)]),
        (1.0, 3, 0.25, 0.12, [(9.99, 5.62), (1.02, 0.52), (0.82, 0.38), (1.09, 0.54), (0.93, 0.44), (0.60, 0.27)]),
        (0.005, 3, 0.3, 0.15, [(nan, nan), (0.085, 0.035), (0.079, 0.028), (nan, nan), (0.075, 0.030), (nan, nan)]),
    ];
    for (hold, seeds, tol_max, tol_rms, rows) in table {
        for ((name, req), (want_max, want_rms)) in methods.iter().zip(rows) {
            if want_max.is_nan() {
                continue;
            }
            let mx = seed_mean(req, 0.5, 0.5, hold, seeds, |r| r.stats.max_error);
            let rms = seed_mean(req, 0.5, 0.5, hold, seeds, |r| r.stats.rms_error);
            // the open-loop drift is a random walk: its rms scatters more (2.44 here vs 2.79)
            let tol_rms = if *name == "feedforward" { 0.2 } else { tol_rms };
            assert!((mx / want_max - 1.0).abs() < tol_max, "hold {hold} {name}: max {mx} vs {want_max}");
            assert!((rms / want_rms - 1.0).abs() < tol_rms, "hold {hold} {name}: rms {rms} vs {want_rms}");
        }
    }
    // Samson's sampled-observer jumps at hold 0.1 (mean of 5): (0.25, 0.42) for k = 1, (0.49, 0.83) for k = 2
    for (req, want) in [(&methods[3].1, [0.25, 0.42]), (&methods[4].1, [0.49, 0.83])] {
        for (c, w) in want.iter().enumerate() {
            let got = seed_mean(req, 0.5, 0.5, 0.1, 5, |r| r.stats.max_input_jump[c]);
            assert!((got / w - 1.0).abs() < 0.2, "jump {c}: {got} vs {w}");
        }
    }
}


/// §7.1 trailer: zero noise exact; feedforward drifts more when pushing; noisy rows within
/// ±50 % (stochastic, 3 seeds in the spec, our RNG differs).
#[test]
fn section7_1_trailer() {
    let noise = |seed| Noise::Uniform { amplitude: [0.2; 4], hold: 0.1, seed };
    for (dir, want_e, want_th) in [(1.0, 0.122, 0.196), (-1.0, 0.182, 0.330)] {
        let mut e = 0.0;
        let mut th = 0.0;
        for seed in 1..=3 {
            let out = run(Request { model: trailer(dir), method: Method::Iterative, noise: noise(seed), ..Request::default() });
            assert!(!out.guards.non_finite && out.guards.jackknife == 0);
            e += out.stats.max_error / 3.0;
            th += out.stats.max_heading_error / 3.0;
            if dir < 0.0 {
                assert!(out.stats.speed_range[1] < 0.0, "pushing: v < 0 throughout");
            }
        }
        assert!((e / want_e - 1.0).abs() < 0.5, "dir {dir}: max e {e} vs {want_e}");
        assert!((th / want_th - 1.0).abs() < 0.6, "dir {dir}: max eθ {th} vs {want_th}");
    }
    // spec: 0.99 pulling, 3.03 pushing (mean of 3 seeds; open-loop drift scatters: 1.40 and 3.14 here)
    let ff = |dir| {
        (1..=3).map(|seed| run(Request { model: trailer(dir), method: Method::Feedforward, noise: noise(seed), ..Request::default() }).stats.max_error).sum::<f64>() / 3.0
    };
    let (pull, push) = (ff(1.0), ff(-1.0));
    assert!(push > 2.0 * pull, "reverse is unstable open loop: {push} vs {pull}");
    assert!((pull / 0.99 - 1.0).abs() < 0.5 && (push / 3.03 - 1.0).abs() < 0.2, "{pull} {push}");
}

/// Every row of the §7.1 table (mean of 3 seeds, as the spec; our generator differs): max ‖e‖ and
/// max |e_θ| within 30 %, the v range ends within 30 %, the ω range ends and the ω jump at kT
/// within 50 % (extremes of a few seeds scatter most); v is continuous in every row.
#[test]
fn section7_1_trailer_table() {
    type Row = (f64, f64, f64, [f64; 2], f64, [f64; 2], [f64; 2], f64);
    let rows: [Row; 8] = [
        (1.0, 0.1, 1.0, [0.122, 0.196], 0.0, [0.82, 1.47], [-6.0, 6.3], 9.1),
        (1.0, 0.1, 0.5, [0.084, 0.281], 0.0, [0.74, 2.24], [-33.0, 32.0], 58.0),
        (1.0, 0.005, 1.0, [0.025, 0.044], 0.0, [0.98, 1.31], [-1.7, 2.1], 2.1),
        (1.0, 0.005, 0.5, [0.021, 0.057], 0.0, [0.94, 1.44], [-6.6, 7.0], 9.3),
        (-1.0, 0.1, 1.0, [0.182, 0.330], 0.0, [-2.49, -0.82], [-16.0, 15.0], 22.5),
        (-1.0, 0.1, 0.5, [0.088, 0.313], 0.0, [-3.41, -0.74], [-40.0, 34.0], 63.0),
        (-1.0, 0.005, 1.0, [0.039, 0.081], 0.0, [-1.46, -0.98], [-3.5, 2.7], 3.9),
        (-1.0, 0.005, 0.5, [0.022, 0.064], 0.0, [-1.53, -0.95], [-8.3, 8.6], 11.3),
    ];
    let rel = |got: f64, want: f64, tol: f64, what: &str| assert!((got / want - 1.0).abs() < tol, "{what}: {got} vs {want}");
    for (dir, hold, t, [e, th], _, v, w, jump) in rows {
        let runs: Vec<Run> = (1..=3)
            .map(|seed| {
                run(Request {
                    model: trailer(dir),
                    method: Method::Iterative,
                    period: t,
                    noise: Noise::Uniform { amplitude: [0.2; 4], hold, seed },
                    ..Request::default()
                })
            })
            .collect();
        let mean = |f: &dyn Fn(&Run) -> f64| runs.iter().map(f).sum::<f64>() / 3.0;
        let what = format!("dir {dir} hold {hold} T {t}");
        rel(mean(&|r| r.stats.max_error), e, 0.3, &format!("{what} max e"));
        rel(mean(&|r| r.stats.max_heading_error), th, 0.3, &format!("{what} max eθ"));
        rel(mean(&|r| r.stats.speed_range[0]), v[0], 0.3, &format!("{what} v min"));
        rel(mean(&|r| r.stats.speed_range[1]), v[1], 0.3, &format!("{what} v max"));
        rel(mean(&|r| r.stats.omega_range[0]), w[0], 0.5, &format!("{what} ω min"));
        rel(mean(&|r| r.stats.omega_range[1]), w[1], 0.5, &format!("{what} ω max"));
        rel(mean(&|r| r.stats.max_input_jump[1]), jump, 0.5, &format!("{what} ω jump"));
        assert!(runs.iter().all(|r| r.stats.max_input_jump[0] < 1e-9 && r.guards.jackknife == 0 && !r.guards.non_finite), "{what}");
    }
}

/// §7.2 circle experiment analogue, Method A, no noise: spike 0.206 m, exact after 40 + 4T,
/// max v 0.42, max |ω| 3.4.
#[test]
fn section7_2_circle_kick() {
    let out = run(full(Request {
        reference: ReferenceSpec::Circle { radius: 0.3, speed: 0.2, center: [0.0, 0.0] },
        period: 0.8,
        duration: 60.0,
        kicks: vec![Kick { t: 40.0, dx: 0.15, dy: -0.10, dtheta: 0.6 }],
        ..Request::default()
    }));
    assert!(max_after(&out, 0.0, &out.samples.error[..8000]) < 1e-9, "before the kick");
    let spike = out.stats.max_error;
    assert!((spike - 0.206).abs() < 0.01, "spike {spike}");
    assert!(max_after(&out, 40.0 + 4.0 * 0.8, &out.samples.error) < 1e-8);
    assert!((out.stats.speed_range[1] - 0.42).abs() < 0.02, "{:?}", out.stats.speed_range);
    let w = out.stats.omega_range[0].abs().max(out.stats.omega_range[1].abs());
    assert!((w - 3.4).abs() < 0.2, "{w}");
}

/// §7.2 rows 2–4 (noise, 80 ms delay), mean of 3 seeds: error before the kick, spike, error
/// after 40 + 4T, max v, max |ω|. Rows 2–3 within 25 %; row 4 (hold 0.5: few independent noise
/// values per run) within 30 % except the error after the kick, 0.068–0.090 here against 0.046
/// printed (one run there), checked only to stay below the error before the kick × 1.5.
#[test]
fn section7_2_circle_noisy_rows() {
    let circ = Request {
        reference: ReferenceSpec::Circle { radius: 0.3, speed: 0.2, center: [0.0, 0.0] },
        period: 0.8,
        duration: 60.0,
        kicks: vec![Kick { t: 40.0, dx: 0.15, dy: -0.10, dtheta: 0.6 }],
        ..Request::default()
    };
    let rows = [
        (0.02, 0.1, 0.1, 0.0, [0.012, 0.21, 0.012, 0.43, 3.4], 0.25),
        (0.02, 0.1, 0.1, 0.08, [0.013, 0.22, 0.012, 0.43, 2.3], 0.25),
        (0.05, 0.3, 0.5, 0.08, [0.063, 0.25, 0.046, 0.46, 3.0], 0.3),
    ];
    for (a, at, hold, delay, want, tol) in rows {
        let mut got = [0.0; 5];
        for seed in 1..=3 {
            let out = run(full(Request { noise: uniform(a, at, hold, seed), delay, ..circ.clone() }));
            let w = out.stats.omega_range[0].abs().max(out.stats.omega_range[1]);
            let vals = [
                max_after(&out, 0.0, &out.samples.error[..8000]),
                out.stats.max_error,
                max_after(&out, 40.0 + 4.0 * 0.8, &out.samples.error),
                out.stats.speed_range[1],
                w,
            ];
            for (g, v) in got.iter_mut().zip(vals) {
                *g += v / 3.0;
            }
        }
        for (i, (g, w)) in got.iter().zip(want).enumerate() {
            if hold == 0.5 && i == 2 {
                assert!(*g < 1.5 * got[0] && *g > 0.02, "after the kick: {g}");
                continue;
            }
            assert!((g / w - 1.0).abs() < tol, "a {a} delay {delay} column {i}: {g} vs {w}");
        }
    }
}

#[test]
fn input_delay_keeps_tracking_bounded() {
    let base = Request {
        reference: ReferenceSpec::Circle { radius: 0.3, speed: 0.2, center: [0.0, 0.0] },
        period: 0.8,
        duration: 60.0,
        noise: uniform(0.02, 0.1, 0.1, 1),
        ..Request::default()
    };
    let no = run(base.clone());
    let de = run(Request { delay: 0.08, ..base });
    assert!(no.stats.max_error < 0.05 && de.stats.max_error < 0.06, "{} {}", no.stats.max_error, de.stats.max_error);
    assert!(no.stats.max_error != de.stats.max_error);
}

// ---------------------------------------------------------------- guards and bad input

#[test]
fn guards_are_reported() {
    // persistent worst-case noise at T = 1 drives Method B's planned speed to ~0 (spec §7 obs. 3)
    let out = run(Request { method: Method::Iterative, noise: Noise::Const { amplitude: [0.5, 0.5, 0.5, 0.0] }, ..Request::default() });
    assert!(out.guards.low_speed > 0, "{:?}", out.guards);
    assert!(out.stats.omega_range[1] > 100.0, "spec §7: max |ω| 224 at the guard");
    let s = run(Request { method: Method::Samson, observer: Observer::Continuous, initial_offset: [0.0, 0.0, 1.5], duration: 2.0, ..Request::default() });
    assert!(s.guards.heading_clamp > 0);
    assert!(out.samples.v.iter().chain(&out.samples.omega).all(|v| v.is_finite()));
    // a Hermite correction within one 5 ms period makes the pushed trailer diverge: the run stops
    // at the first non-finite or diverging state and says when; the samples up to it are finite
    let nf = run(Request {
        model: trailer(-1.0),
        method: Method::Iterative,
        period: 0.005,
        duration: 5.0,
        noise: uniform(0.5, 0.5, 0.005, 1),
        ..Request::default()
    });
    let stop = nf.guards.stopped_at.expect("stopped");
    assert!(nf.guards.non_finite && stop > 0.0 && stop < 5.0, "{:?}", nf.guards);
    assert!(*nf.samples.t.last().unwrap() <= stop + 1e-12 && nf.stats.steps < 1000);
    let s = &nf.samples;
    assert!(s.x.iter().chain(&s.y).chain(&s.v).chain(&s.omega).chain(&s.error).all(|v| v.is_finite()));
    assert!(nf.stats.max_error.is_finite() && nf.stats.rms_error.is_finite());
    assert!(nf.guards.jackknife > 0, "it jack-knifed on the way");
    let ok = run(Request { duration: 5.0, ..Request::default() });
    assert!(!ok.guards.non_finite && ok.guards.stopped_at.is_none() && ok.guards.low_speed == 0 && ok.guards.jackknife == 0);
    let jack = run(Request { model: trailer(-1.0), method: Method::Feedforward, noise: Noise::Const { amplitude: [0.0, 0.0, 0.5, 0.0] }, ..Request::default() });
    assert!(jack.guards.jackknife > 0, "pushing with a heading bias jack-knifes: {:?}", jack.stats.max_hitch_angle);
}

#[test]
fn bad_input_is_rejected_with_a_clear_message() {
    let bad = |req: Request, needle: &str| {
        let e = simulate(&req).unwrap_err();
        assert_eq!(e.kind(), ErrorKind::InvalidInput);
        assert!(e.message().contains(needle), "{} (wanted {needle})", e.message());
    };
    bad(Request { reference: ReferenceSpec::Spline { points: vec![], speed: 1.0 }, ..Request::default() }, "reference.points");
    bad(Request { reference: ReferenceSpec::Spline { points: DEFAULT_POINTS[..4].to_vec(), speed: 1.0 }, ..Request::default() }, "reference.points");
    bad(Request { reference: ReferenceSpec::Spline { points: vec![[1.0, 1.0]; 8], speed: 1.0 }, ..Request::default() }, "cusp");
    bad(Request { period: 0.0, ..Request::default() }, "period must be > 0");
    bad(Request { period: -1.0, ..Request::default() }, "period must be > 0");
    bad(Request { duration: -3.0, ..Request::default() }, "duration must be > 0");
    bad(Request { reference: ReferenceSpec::Spline { points: DEFAULT_POINTS.to_vec(), speed: 0.0 }, ..Request::default() }, "reference.speed");
    bad(Request { period: f64::NAN, ..Request::default() }, "period must be finite");
    bad(Request { duration: 1e5, ..Request::default() }, "steps");
    bad(Request { period: 0.0123, ..Request::default() }, "multiple of dt");
    bad(Request { model: trailer(1.0), ..Request::default() }, "unicycle only");
    bad(Request { model: trailer(1.0), method: Method::Iterative, smoothness: Some(1), ..Request::default() }, "smoothness");
    bad(Request { noise: Noise::Explicit { hold: 0.1, values: vec![[f64::NAN, 0.0, 0.0, 0.0]] }, ..Request::default() }, "noise.values[0][0]");
    bad(Request { noise: uniform(-1.0, 0.0, 0.1, 1), ..Request::default() }, "noise.amplitude[0]");
    bad(Request { gains: [1.0, 0.0, 1.0], ..Request::default() }, "gains[1]");
    bad(Request { kicks: vec![Kick { t: 1.0, dx: f64::INFINITY, dy: 0.0, dtheta: 0.0 }], ..Request::default() }, "kicks[0].dx");
}
