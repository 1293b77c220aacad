//! Tests of the velocity planners against the spec's worked examples (§2.6, §3.7), brute force,
//! random boundary conditions and bad inputs.
#![allow(clippy::too_many_arguments, clippy::type_complexity)]

use kinolab::velocity::jerk_only::{self, JerkCase};
use kinolab::velocity::{self, propagate, Kin, Segment, Request};
use kinolab::{ErrorKind, SpeedProfile};
use rand::rngs::SmallRng;
use rand::{Rng, SeedableRng};

fn close(a: f64, b: f64, tol: f64) -> bool {
    (a - b).abs() <= tol * (1.0 + b.abs())
}

fn end_of(v0: f64, a0: f64, segs: &[Segment]) -> Kin {
    propagate(Kin::new(0.0, v0, a0), segs)
}

// ---------------------------------------------------------------- jerk-only (spec §2.6)

#[test]
fn jerk_only_example1() {
    let p = jerk_only::solve(3.25, 0.0, 0.0, 2.25, 1.5, 0.5).unwrap();
    assert!(close(p.tf, 7.0, 1e-10), "tf = {}", p.tf);
    assert!(close(p.t1, 1.0, 1e-9) && close(p.t2, 3.0, 1e-9), "{} {}", p.t1, p.t2);
    assert_eq!(p.u_m, 0.5);
    assert_eq!(p.case, JerkCase::Pjs);
    // The PJDS candidate tf = 3 exists but misses the distance by 1 m.
    let pjds = p.candidates.iter().find(|c| c.case == JerkCase::Pjds).unwrap();
    assert!(close(pjds.tf, 3.0, 1e-12) && !pjds.valid);
    // The spurious quartic root tf = 3 (D = 0) is listed and rejected.
    assert!(p.candidates.iter().any(|c| c.case == JerkCase::Pjs && close(c.tf, 3.0, 1e-9) && !c.valid));
    // Fig. 1.3 shapes.
    let prof = velocity::plan(&Request::jerk_only(3.25, 0.0, 0.0, 2.25, 1.5, 0.5)).unwrap();
    let at = |t: f64| prof.state_at(t);
    assert!(close(at(1.0).a, 0.5, 1e-9) && close(at(3.0).a, -0.5, 1e-9) && close(at(7.0).a, 1.5, 1e-9));
    assert!(close(at(1.0).v, 0.25, 1e-9) && close(at(2.0).v, 0.5, 1e-9) && at(4.0).v.abs() < 1e-9);
    assert!(close(at(1.0).s, 1.0 / 12.0, 1e-9) && close(at(3.0).s, 11.0 / 12.0, 1e-9) && close(at(7.0).s, 3.25, 1e-9));
    assert_eq!(at(0.5).j, 0.5);
    assert_eq!(at(2.0).j, -0.5);
    assert_eq!(at(5.0).j, 0.5);
}

#[test]
fn jerk_only_example2_exact_and_printed() {
    let p = jerk_only::solve(101.0 / 12.0, 1.0, 0.5, 2.75, 0.0, 0.25).unwrap();
    assert!(close(p.tf, 4.0, 1e-9), "tf = {}", p.tf);
    assert_eq!(p.segments.len(), 2);
    assert!(close(p.segments[0].duration, 1.0, 1e-8) && p.segments[0].jerk == 0.25);
    assert!(close(p.segments[1].duration, 3.0, 1e-8) && p.segments[1].jerk == -0.25);
    // NJS has the longer feasible extremal 16.989282 (t1 = 5.413749, t2 = 12.908390).
    let long = p.candidates.iter().find(|c| c.case == JerkCase::Njs && c.valid && c.tf > 10.0).unwrap();
    assert!(close(long.tf, 16.989282, 1e-6) && close(long.t1, 5.413749, 1e-6) && close(long.t2, 12.908390, 1e-6));
    // Printed sf = 8.42 (E7).
    let p = jerk_only::solve(8.42, 1.0, 0.5, 2.75, 0.0, 0.25).unwrap();
    assert!(close(p.tf, 4.001212071, 1e-9), "tf = {}", p.tf);
    assert!(close(p.t1, 1.0000000612, 1e-8) && close(p.t2, 4.000606097, 1e-9));
    assert_eq!(p.u_m, 0.25);
}

#[test]
fn jerk_only_e5_counterexamples() {
    // (jM, sf, v0, vf, a0, af, optimum, thesis PJS-first)
    let cases = [
        (0.25, 0.1, 3.0, -2.5, -1.5, -1.0, 3.873874359, 5.439003655),
        (0.5, 1.2, 2.0, -0.5, -1.5, -0.5, 3.850279, 3.870574),
        (0.25, 0.2, 1.5, -0.5, -1.0, 0.0, 4.771021, 4.946586),
    ];
    for (jm, sf, v0, vf, a0, af, opt, thesis) in cases {
        let p = jerk_only::solve(sf, v0, a0, vf, af, jm).unwrap();
        assert!(close(p.tf, opt, 1e-6), "tf = {} expected {opt}", p.tf);
        assert_eq!(p.case, JerkCase::Njs);
        let first = p.thesis_first_hit().unwrap();
        assert_eq!(first.case, JerkCase::Pjs);
        assert!(close(first.tf, thesis, 1e-6), "first hit {} expected {thesis}", first.tf);
        assert!(first.tf > p.tf + 1e-3);
    }
    let p = jerk_only::solve(0.1, 3.0, -1.5, -2.5, -1.0, 0.25).unwrap();
    assert!(close(p.t1, 0.916321, 1e-5) && close(p.t2, 3.853258, 1e-5));
}

#[test]
fn jerk_only_exact_degenerate() {
    let p = jerk_only::solve(1.0 / 6.0, 0.0, 0.0, 0.5, 1.0, 1.0).unwrap();
    assert!(close(p.tf, 1.0, 1e-12) && p.case == JerkCase::Pjds && p.segments.len() == 1 && p.segments[0].jerk == 1.0);
    let p = jerk_only::solve(1.0 / 3.0, 0.0, 1.0, 0.5, 0.0, 1.0).unwrap();
    assert!(close(p.tf, 1.0, 1e-12) && p.case == JerkCase::Njds && p.segments[0].jerk == -1.0);
    // Near-degenerate values of spec §2.5 (N2).
    let p = jerk_only::solve(1.0 / 6.0 + 1e-6, 0.0, 0.0, 0.5, 1.0, 1.0).unwrap();
    assert!(close(p.tf, 1.0317480, 1e-6), "tf = {}", p.tf);
    let p = jerk_only::solve(1.0 / 6.0 - 1e-6, 0.0, 0.0, 0.5, 1.0, 1.0).unwrap();
    assert!(close(p.tf, 1.0028264, 1e-6), "tf = {}", p.tf);
}

#[test]
fn jerk_only_regression_table() {
    // jM, sf, v0, vf, a0, af, tf, sign, t1, t2, min v
    let rows: [(f64, f64, f64, f64, f64, f64, f64, f64, f64, f64, f64); 12] = [
        (0.3, 2.3, 0.24, 2.2, 1.49, -1.07, 31.717394264, -1.0, 10.738527373, 22.330557839, -6.0541),
        (1.0, 0.97, -0.28, 0.44, -0.99, 0.27, 5.510206909, 1.0, 2.328679461, 4.453782915, -0.7700),
        (1.5, 1.23, 1.26, -0.98, -0.1, 1.43, 5.441180758, 1.0, 0.731913498, 2.942503877, -1.6616),
        (1.0, 8.03, 1.39, 0.3, -0.88, -0.17, 5.712546981, 1.0, 1.987259781, 4.488533272, 0.3000),
        (1.5, 8.77, -0.15, 0.1, 0.92, -0.69, 4.909016659, 1.0, 0.923869175, 3.915044171, -0.1500),
        (0.5, 2.83, -0.72, 0.87, -0.71, 1.17, 13.037963399, 1.0, 3.895818261, 8.534799961, -1.2241),
        (1.0, 7.78, 0.95, 0.87, 1.39, 1.19, 5.954592936, 1.0, 0.177569724, 3.254866193, 0.1620),
        (0.5, 0.97, -0.02, -0.26, 1.22, 0.16, 9.572492823, -1.0, 4.760097816, 8.486344227, -1.2230),
        (1.5, 8.37, 0.4, 1.73, -0.81, -1.43, 4.720166449, 1.0, 1.935977355, 4.502727246, 0.1813),
        (0.5, 7.02, 0.35, 0.37, -0.67, -0.75, 7.878763544, 1.0, 3.326403723, 7.345785494, -0.0989),
        (1.0, 3.47, 0.7, -0.19, 0.02, 0.26, 4.604570139, 1.0, 0.859529485, 3.041814554, -0.2238),
        (1.0, 4.32, 0.61, 2.78, -1.36, -0.52, 6.357250900, -1.0, 0.247517272, 3.846142721, -1.0493),
    ];
    for (jm, sf, v0, vf, a0, af, tf, sign, t1, t2, vmin) in rows {
        let p = jerk_only::solve(sf, v0, a0, vf, af, jm).unwrap();
        assert!(close(p.tf, tf, 1e-8), "tf = {} expected {tf}", p.tf);
        assert_eq!(p.u_m, sign * jm);
        assert!(close(p.t1, t1, 1e-7) && close(p.t2, t2, 1e-7), "{} {} vs {t1} {t2}", p.t1, p.t2);
        let plan = velocity::plan(&Request::jerk_only(sf, v0, a0, vf, af, jm)).unwrap();
        let smp = plan.sample(4001);
        let mv = smp.v.iter().cloned().fold(f64::INFINITY, f64::min);
        assert!((mv - vmin).abs() < 2e-3, "min v {mv} expected {vmin}");
    }
}

/// Brute force for the jerk-only problem, independent of the quartic: for a given tf and jerk
/// sign the acceleration and velocity conditions fix t1, t2; the remaining distance mismatch
/// (by propagation) is continuous in tf where the switch times are ordered. A sign change
/// between two grid points means a feasible duration in between.
fn jerk_only_mismatch(tf: f64, u: f64, sf: f64, v0: f64, a0: f64, vf: f64, af: f64) -> Option<f64> {
    let da = af - a0;
    let d = u * tf - da;
    if d.abs() < 1e-9 {
        return None;
    }
    let t2 = (0.75 * u * tf * tf - 0.5 * (3.0 * af - a0) * tf + da * da / (4.0 * u) + (vf - v0)) / d;
    let t1 = t2 - tf / 2.0 + da / (2.0 * u);
    if t1 < 0.0 || t2 < t1 || t2 > tf {
        return None;
    }
    let segs = [Segment { duration: t1, jerk: u }, Segment { duration: t2 - t1, jerk: -u }, Segment { duration: tf - t2, jerk: u }];
    let e = end_of(v0, a0, &segs);
    assert!((e.v - vf).abs() < 1e-6 * (1.0 + vf.abs() + u.abs() * tf * tf) && (e.a - af).abs() < 1e-6 * (1.0 + u.abs() * tf));
    Some(e.s - sf)
}

fn brute_force_shorter(tf_opt: f64, sf: f64, v0: f64, a0: f64, vf: f64, af: f64, jm: f64) -> Option<f64> {
    let n = 3000;
    for u in [jm, -jm] {
        let mut prev: Option<(f64, f64)> = None;
        for i in 1..=n {
            let t = tf_opt * (1.0 - 1e-6) * i as f64 / n as f64;
            let m = jerk_only_mismatch(t, u, sf, v0, a0, vf, af);
            if let (Some((tp, mp)), Some(mc)) = (prev, m) {
                if mp * mc <= 0.0 {
                    return Some(0.5 * (tp + t));
                }
            }
            prev = m.map(|mc| (t, mc));
        }
    }
    // Single bangs.
    for u in [jm, -jm] {
        let t = (af - a0) / u;
        if t > 0.0 && t < tf_opt * (1.0 - 1e-6) {
            let e = end_of(v0, a0, &[Segment { duration: t, jerk: u }]);
            if (e.s - sf).abs() < 1e-9 && (e.v - vf).abs() < 1e-9 {
                return Some(t);
            }
        }
    }
    None
}

#[test]
fn brute_force_detects_a_non_minimal_time() {
    // Sanity check of the brute force itself: it must find the optimum 3.8739 below the
    // thesis answer 5.4390 of the E5 counter-example.
    let t = brute_force_shorter(5.439003655, 0.1, 3.0, -1.5, -2.5, -1.0, 0.25).unwrap();
    assert!((t - 3.873874359).abs() < 5e-3, "{t}");
}

#[test]
fn jerk_only_random_and_brute_force() {
    let mut rng = SmallRng::seed_from_u64(7);
    let mut n = 0;
    while n < 1500 {
        let jm = rng.gen_range(0.2..3.0);
        let sf = rng.gen_range(0.05..10.0);
        let v0 = rng.gen_range(-3.0..3.0);
        let vf = rng.gen_range(-3.0..3.0);
        let a0 = rng.gen_range(-2.0..2.0);
        let af = rng.gen_range(-2.0..2.0);
        n += 1;
        let p = jerk_only::solve(sf, v0, a0, vf, af, jm).unwrap_or_else(|e| panic!("{e} for {:?}", (sf, v0, a0, vf, af, jm)));
        let e = end_of(v0, a0, &p.segments);
        let tf: f64 = p.segments.iter().map(|g| g.duration).sum();
        assert!(close(tf, p.tf, 1e-12));
        assert!((e.s - sf).abs() < 1e-7 * (1.0 + sf + v0.abs() * tf + jm * tf.powi(3)), "s {} vs {sf}", e.s);
        assert!((e.v - vf).abs() < 1e-7 * (1.0 + vf.abs() + jm * tf * tf), "v {} vs {vf}", e.v);
        assert!((e.a - af).abs() < 1e-7 * (1.0 + af.abs() + jm * tf));
        assert!(p.segments.iter().all(|g| g.jerk.abs() == jm && g.duration > 0.0));
        // Minimality against the brute force.
        if n % 5 == 0 {
            let shorter = brute_force_shorter(p.tf, sf, v0, a0, vf, af, jm);
            assert!(shorter.is_none(), "shorter time {shorter:?} feasible than {} for {:?}", p.tf, (sf, v0, a0, vf, af, jm));
        }
    }
}

// ---------------------------------------------------------------- bounded (spec §3.7, §3.6, §4.5)

use kinolab::velocity::bounded;

fn check_bounded(plan: &bounded::BoundedPlan, sf: f64, v0: f64, a0: f64, vf: f64, af: f64, jm: f64, am: f64, vm: f64, vmin: f64) {
    let e = end_of(v0, a0, &plan.segments);
    let tf = plan.tf;
    assert!((e.s - sf).abs() <= 1e-8 * (1.0 + sf + vm * tf), "s {} vs {sf}", e.s);
    assert!((e.v - vf).abs() <= 1e-8 * (1.0 + vm + am * tf), "v {} vs {vf}", e.v);
    assert!((e.a - af).abs() <= 1e-8 * (1.0 + am + jm * tf), "a {} vs {af}", e.a);
    let prof = velocity::VelocityProfile::new(Kin::new(0.0, v0, a0), plan.segments.clone());
    let smp = prof.sample_uniform(2001);
    for i in 0..smp.t.len() {
        assert!(smp.v[i] <= vm * (1.0 + 1e-9) + 1e-12 && smp.v[i] >= vmin - 1e-9 * vm, "v = {} outside [{vmin}, {vm}]", smp.v[i]);
        assert!(smp.a[i].abs() <= am * (1.0 + 1e-9), "a = {}", smp.a[i]);
        assert!(smp.j[i].abs() <= jm * (1.0 + 1e-12));
    }
    for g in &plan.segments {
        assert!(g.duration > 0.0);
        assert!(g.jerk == 0.0 || (g.jerk.abs() - jm).abs() <= 1e-12 * jm);
    }
}

#[test]
fn bounded_thesis_examples() {
    // (sf, v0, a0, vf, af, jM, aM, vM, tf)
    let cases = [
        (2.0, 0.0, 0.0, 0.0, 0.0, 0.5, 0.5, 0.65, 4.6 + 0.505 / 0.65),
        (2.0, 0.0, 0.0, 1.0, 0.25, 0.5, 0.6, 1.5, 3.498603),
        (13.0 / 6.0, 1.0, -0.5, 0.5, 0.5, 0.5, 0.5, 1.0, 4.0),
        (2.167, 1.0, -0.5, 0.5, 0.5, 0.5, 0.5, 1.0, 4.000444),
    ];
    for (sf, v0, a0, vf, af, jm, am, vm, tf) in cases {
        for vmin in [-vm, 0.0] {
            let p = bounded::solve(sf, v0, a0, vf, af, jm, am, vm, vmin).unwrap();
            assert!(close(p.tf, tf, 2e-6), "tf = {} expected {tf} ({})", p.tf, p.family);
            check_bounded(&p, sf, v0, a0, vf, af, jm, am, vm, vmin);
        }
    }
    // Ex1 shape: 7-piece S-curve with the cruise at 0.65 on [2.3, 3.077].
    let p = bounded::solve(2.0, 0.0, 0.0, 0.0, 0.0, 0.5, 0.5, 0.65, -0.65).unwrap();
    let d: Vec<f64> = p.segments.iter().map(|g| g.duration).collect();
    let j: Vec<f64> = p.segments.iter().map(|g| g.jerk).collect();
    assert_eq!(j, vec![0.5, 0.0, -0.5, 0.0, -0.5, 0.0, 0.5]);
    for (a, b) in d.iter().zip([1.0, 0.3, 1.0, 0.505 / 0.65, 1.0, 0.3, 1.0]) {
        assert!(close(*a, b, 1e-9), "{d:?}");
    }
    // Ex2 switch times 1.2, 1.573095, 2.885849, 3.498603.
    let p = bounded::solve(2.0, 0.0, 0.0, 1.0, 0.25, 0.5, 0.6, 1.5, -1.5).unwrap();
    let mut t = 0.0;
    let sw: Vec<f64> = p.segments.iter().map(|g| { t += g.duration; t }).collect();
    for (a, b) in sw.iter().zip([1.2, 1.573095, 2.885849, 3.498603]) {
        assert!((a - b).abs() < 2e-6, "{sw:?}");
    }
    // Ex3 with sf = 13/6: jerk +,-,+ for 1, 1, 2 s.
    let p = bounded::solve(13.0 / 6.0, 1.0, -0.5, 0.5, 0.5, 0.5, 0.5, 1.0, 0.0).unwrap();
    assert_eq!(p.segments.len(), 3);
    for (g, (d, j)) in p.segments.iter().zip([(1.0, 0.5), (1.0, -0.5), (2.0, 0.5)]) {
        assert!(close(g.duration, d, 1e-8) && g.jerk == j, "{:?}", p.segments);
    }
}

#[test]
fn bounded_agv_and_pathological_cases() {
    // AGV of Ch. 3: continuous optimum 7 + (sf − 49/6)/3 with a full stop at t = 2.
    let sf = 19.117523;
    let p = bounded::solve(sf, 1.0, -1.0, 3.0, 0.0, 0.5, 1.0, 3.0, 0.0).unwrap();
    assert!(close(p.tf, 7.0 + (sf - 49.0 / 6.0) / 3.0, 1e-9), "tf = {}", p.tf);
    check_bounded(&p, sf, 1.0, -1.0, 3.0, 0.0, 0.5, 1.0, 3.0, 0.0);
    let prof = velocity::VelocityProfile::new(Kin::new(0.0, 1.0, -1.0), p.segments.clone());
    assert!(prof.state_at(2.0).v.abs() < 1e-9 && close(prof.state_at(7.0).s, 49.0 / 6.0, 1e-9));
    // §3.6 case 1: you cannot stop within 1 m: tf = 1 (pure cruise).
    let p = bounded::solve(1.0, 1.0, 0.0, 1.0, 0.0, 1.0, 1.0, 1.0, -1.0).unwrap();
    assert!(close(p.tf, 1.0, 1e-12));
    // §3.6 case 2 (blocked intervals): 2.531348 with either velocity floor.
    let c2 = (3.455320447589241, 1.091406311711255, 0.1529089077889767, 2.1468243611942213, 1.0948366812546666, 0.5719518305339967, 1.177710902989223, 2.4597964023876493);
    for vmin in [-c2.7, 0.0] {
        let p = bounded::solve(c2.0, c2.1, c2.2, c2.3, c2.4, c2.5, c2.6, c2.7, vmin).unwrap();
        assert!(close(p.tf, 2.531348, 1e-6), "tf = {}", p.tf);
        check_bounded(&p, c2.0, c2.1, c2.2, c2.3, c2.4, c2.5, c2.6, c2.7, vmin);
    }
    // §3.6 case 3: window [2.203202, 2.209067]: the optimum is the jerk-only one.
    let p = bounded::solve(2.87, 1.0, 0.0, 2.0, 1.0, 0.5, 1.2, 2.5, 0.0).unwrap();
    let j = jerk_only::solve(2.87, 1.0, 0.0, 2.0, 1.0, 0.5).unwrap();
    assert!(close(p.tf, 2.203202, 1e-6) && close(p.tf, j.tf, 1e-10), "tf = {}", p.tf);
}

/// Random bounded problem whose boundary states pass the necessary checks.
fn random_bounded(rng: &mut SmallRng, vmin_zero: bool) -> (f64, f64, f64, f64, f64, f64, f64, f64, f64) {
    loop {
        let jm = rng.gen_range(0.3..3.0);
        let am = rng.gen_range(0.3..2.0);
        let vm = rng.gen_range(0.5..3.0);
        let vmin = if vmin_zero { 0.0 } else { -vm };
        let sf = rng.gen_range(0.05..8.0);
        let v0 = rng.gen_range(vmin..vm);
        let vf = rng.gen_range(vmin..vm);
        let a0: f64 = rng.gen_range(-am..am);
        let af: f64 = rng.gen_range(-am..am);
        let peak0 = v0 + a0 * a0.abs() / (2.0 * jm);
        let pre = vf - af * af.abs() / (2.0 * jm);
        if peak0 < vm && peak0 > vmin && pre < vm && pre > vmin {
            return (sf, v0, a0, vf, af, jm, am, vm, vmin);
        }
    }
}

#[test]
fn bounded_random_valid_and_symmetric() {
    let mut rng = SmallRng::seed_from_u64(11);
    let mut infeasible = 0;
    for i in 0..1500 {
        let vmin_zero = i % 3 == 0;
        let (sf, v0, a0, vf, af, jm, am, vm, vmin) = random_bounded(&mut rng, vmin_zero);
        let args = (sf, v0, a0, vf, af, jm, am, vm, vmin);
        let p = match bounded::solve(sf, v0, a0, vf, af, jm, am, vm, vmin) {
            Ok(p) => p,
            Err(e) => {
                assert!(vmin_zero && e.kind() == ErrorKind::Infeasible, "{e} for {args:?}");
                assert!(e.message().contains("too short"), "{e}");
                infeasible += 1;
                continue;
            }
        };
        check_bounded(&p, sf, v0, a0, vf, af, jm, am, vm, vmin);
        // Lower bound: the jerk-only optimum; equal when it respects the bounds.
        let j = jerk_only::solve(sf, v0, a0, vf, af, jm).unwrap();
        assert!(p.tf >= j.tf * (1.0 - 1e-9), "bounded {} < jerk-only {} for {args:?}", p.tf, j.tf);
        let jp = velocity::VelocityProfile::new(Kin::new(0.0, v0, a0), j.segments.clone());
        let js = jp.sample_uniform(3001);
        let inside = js.v.iter().all(|&v| v < vm * (1.0 - 1e-6) && v > vmin + 1e-6 * vm) && js.a.iter().all(|&a| a.abs() < am * (1.0 - 1e-6));
        if inside {
            assert!(close(p.tf, j.tf, 1e-9), "jerk-only profile is admissible but bounded gave {} vs {} for {args:?}", p.tf, j.tf);
        }
        // Time reversal maps the problem onto (vf, −af) → (v0, −a0) with the same optimum.
        let r = bounded::solve(sf, vf, -af, v0, -a0, jm, am, vm, vmin).unwrap();
        assert!(close(r.tf, p.tf, 1e-7), "reversal {} vs {} for {args:?}", r.tf, p.tf);
        // Loosening the bounds never makes it slower.
        let l = bounded::solve(sf, v0, a0, vf, af, jm, am * 1.5, vm * 1.5, vmin * 1.5).unwrap();
        assert!(l.tf <= p.tf * (1.0 + 1e-9), "looser bounds slower: {} vs {} for {args:?}", l.tf, p.tf);
    }
    eprintln!("infeasible: {infeasible}");
    assert!(infeasible < 300, "{infeasible} infeasible");
}

// ---------------------------------------------------------------- LP teaching mode (spec §3.5-§3.7)

use kinolab::velocity::lp::{self, LpOptions, Search};
use kinolab::velocity::Problem;

fn lp_problem(sf: f64, v0: f64, a0: f64, vf: f64, af: f64, jm: f64, am: f64, vm: f64, vmin: f64) -> Problem {
    Problem::from_request(&Request::bounded(sf, v0, a0, vf, af, jm, am, vm, vmin)).unwrap()
}

fn check_lp(r: &lp::LpReport, p: &Problem) {
    let e = end_of(p.v0, p.a0, &r.segments);
    assert!((e.s - p.sf).abs() < 1e-7 * (1.0 + p.sf) && (e.v - p.vf).abs() < 1e-7 && (e.a - p.af).abs() < 1e-7, "{e:?} vs {p:?}");
    assert!(r.terminal_error <= 1e-8);
    assert_eq!(r.segments.len(), r.steps);
    let mut k = Kin::new(0.0, p.v0, p.a0);
    for g in &r.segments {
        assert!(g.jerk.abs() <= p.j_max * (1.0 + 1e-12) && close(g.duration, r.ts, 1e-12));
        k = k.step(g.duration, g.jerk);
        assert!(k.v <= p.v_max + 1e-6 && k.v >= p.v_min - 1e-6 && k.a.abs() <= p.a_max + 1e-6, "{k:?}");
    }
    assert!(r.tf >= r.lower_bound * (1.0 - 1e-9));
    assert!(r.calls.iter().filter(|c| c.feasible).count() >= 1);
    assert!(r.calls.last().is_some());
}

#[test]
fn lp_fixed_steps_table() {
    // (problem, N=100 tf of the spec, continuous optimum)
    let c2 = (3.455320447589241, 1.091406311711255, 0.1529089077889767, 2.1468243611942213, 1.0948366812546666, 0.5719518305339967, 1.177710902989223, 2.4597964023876493);
    let cases = [
        (lp_problem(2.0, 0.0, 0.0, 0.0, 0.0, 0.5, 0.5, 0.65, -0.65), 5.377485, 5.376923),
        (lp_problem(2.0, 0.0, 0.0, 1.0, 0.25, 0.5, 0.6, 1.5, -1.5), 3.498784, 3.498603),
        (lp_problem(2.167, 1.0, -0.5, 0.5, 0.5, 0.5, 0.5, 1.0, -1.0), 4.000451, 4.000444),
        (lp_problem(19.117523, 1.0, -1.0, 3.0, 0.0, 0.5, 1.0, 3.0, 0.0), 10.650747, 10.650285),
        (lp_problem(1.0, 1.0, 0.0, 1.0, 0.0, 1.0, 1.0, 1.0, -1.0), 1.0, 1.0),
        (lp_problem(c2.0, c2.1, c2.2, c2.3, c2.4, c2.5, c2.6, c2.7, 0.0), 2.531376, 2.531348),
        (lp_problem(2.87, 1.0, 0.0, 2.0, 1.0, 0.5, 1.2, 2.5, 0.0), 2.203206, 2.203202),
    ];
    for (p, tf100, opt) in cases {
        let r = lp::solve_problem(&p, &LpOptions::default()).unwrap();
        check_lp(&r, &p);
        assert!((r.tf - tf100).abs() <= 3e-6 * tf100, "N=100 tf {} expected {tf100}", r.tf);
        assert!(r.tf >= opt * (1.0 - 1e-7));
        let exact = bounded::solve_detailed(&p).unwrap();
        assert!(close(exact.tf, opt, 1e-6), "exact {} vs {opt}", exact.tf);
        assert!(r.tf >= exact.tf * (1.0 - 1e-7), "LP {} below the exact optimum {}", r.tf, exact.tf);
        assert!(r.calls.len() <= 40, "{} LP calls", r.calls.len());
    }
}

// ---------------------------------------------------------------- added for issue 3 (velocity-ui)
// The issue's test list, checked against the tests above: §3.7 discrete k* at the stated Ts,
// the §3.6 pathological searches (thesis doubling, gallop, windows narrower than Ts), the N = 200
// column of the §3.6 table, the §5 invariants incl. metamorphic ones on 10⁴ random cases,
// exact vs LP (N = 200) on ≥ 500 random feasible cases, bad-input messages, and the teaching
// helpers (first hit vs global minimum, corner-keeping samples).

fn ts_options(ts: f64, search: Search) -> LpOptions {
    // The thesis' examples need up to ~15,000 steps over all LPs (k* = 1066 for the AGV at
    // Ts = 0.01): natively fine, above the browser-sized default budget.
    LpOptions { search, ts, max_work: usize::MAX, ..LpOptions::default() }
}

#[test]
fn lp_fixed_ts_thesis_examples() {
    // (problem, Ts, k*) of spec §3.7 and §4.5 (thesis MTC values, HiGHS/Clarabel agree).
    let ex1 = lp_problem(2.0, 0.0, 0.0, 0.0, 0.0, 0.5, 0.5, 0.65, -0.65);
    let ex2 = lp_problem(2.0, 0.0, 0.0, 1.0, 0.25, 0.5, 0.6, 1.5, -1.5);
    let ex3 = lp_problem(13.0 / 6.0, 1.0, -0.5, 0.5, 0.5, 0.5, 0.5, 1.0, -1.0);
    let ex3p = lp_problem(2.167, 1.0, -0.5, 0.5, 0.5, 0.5, 0.5, 1.0, -1.0);
    let agv = lp_problem(19.117523, 1.0, -1.0, 3.0, 0.0, 0.5, 1.0, 3.0, 0.0);
    let cases = [
        (&ex1, 0.05, 108),
        (&ex1, 0.01, 538),
        (&ex2, 0.05, 70),
        (&ex2, 0.01, 350),
        (&ex3, 0.05, 80),
        (&ex3, 0.01, 400),
        (&ex3p, 0.05, 81),
        (&ex3p, 0.01, 401),
        (&agv, 0.01, 1066),
    ];
    for (p, ts, k) in cases {
        let r = lp::solve_problem(p, &ts_options(ts, Search::FixedTs)).unwrap();
        check_lp(&r, p);
        assert_eq!(r.steps, k, "Ts = {ts}: k* = {} expected {k}", r.steps);
        assert!(close(r.ts, ts, 1e-12) && close(r.tf, k as f64 * ts, 1e-12));
        // k* − 1 was tried and found infeasible, or lies below the jerk-only lower bound
        // (minimal within the bracket, §5 items 3-4).
        let below = ((k - 1) as f64) * ts < r.lower_bound;
        assert!(below || r.calls.iter().any(|c| c.steps == k - 1 && !c.feasible), "k* − 1 not probed: {:?}", r.calls.iter().map(|c| c.steps).collect::<Vec<_>>());
        assert!(r.tf >= r.lower_bound);
    }
    // The thesis' 10.64 s for the AGV is below the continuous optimum 10.650285 (E11).
    let exact = bounded::solve_detailed(&agv).unwrap();
    assert!(exact.tf > 10.64 + 0.01 && close(exact.tf, 10.650285, 1e-6));
}

#[test]
fn lp_pathological_searches_terminate() {
    // §3.6 case 1: feasible k only {100..103} at Ts = 0.01; doubling from k = 1 visits 64, 128,
    // … and would never terminate: capped at k_max it reports "no feasible horizon".
    // Spec erratum: this needs vMin = 0. With |v| <= vM the vehicle may stop, back up and come
    // again, so long horizons are feasible and the doubling finds k = 1024 (then bisects to 524).
    let c1 = lp_problem(1.0, 1.0, 0.0, 1.0, 0.0, 1.0, 1.0, 1.0, 0.0);
    let sym = lp::solve_problem(&lp_problem(1.0, 1.0, 0.0, 1.0, 0.0, 1.0, 1.0, 1.0, -1.0), &ts_options(0.01, Search::ThesisDoubling)).unwrap();
    assert_eq!(sym.steps, 524);
    let e = lp::solve_problem(&c1, &LpOptions { k_max: Some(2000), ..ts_options(0.01, Search::ThesisDoubling) }).unwrap_err();
    assert_eq!(e.kind(), ErrorKind::Infeasible);
    assert!(e.message().contains("no feasible horizon") && e.message().contains("doubling"), "{e}");
    // Mode A from the jerk-only lower bound 0.971359 (k_lo = 98) probes 98, 99, 100.
    let r = lp::solve_problem(&c1, &ts_options(0.01, Search::FixedTs)).unwrap();
    assert!(close(r.lower_bound, 0.971359, 1e-6), "{}", r.lower_bound);
    // (The spec says "probes 98, 99, 100"; its own gallop k_lo, k_lo+1, k_lo+3 gives 98, 99, 101
    // and the bisection then settles 100.)
    assert_eq!(r.calls.iter().map(|c| c.steps).collect::<Vec<_>>(), vec![98, 99, 101, 100]);
    assert_eq!(r.steps, 100);
    check_lp(&r, &c1);
    // §3.6 case 3: the window [2.2032, 2.2091] is narrower than Ts = 0.01: no mode-A variant
    // finds a horizon; mode B (N = 200) does; Ts = 0.005 has the single k = 441.
    let c3 = lp_problem(2.87, 1.0, 0.0, 2.0, 1.0, 0.5, 1.2, 2.5, 0.0);
    for search in [Search::FixedTs, Search::ThesisDoubling] {
        let e = lp::solve_problem(&c3, &LpOptions { k_max: Some(600), ..ts_options(0.01, search) }).unwrap_err();
        assert_eq!(e.kind(), ErrorKind::Infeasible);
        assert!(e.message().contains("narrower than ts"), "{e}");
    }
    let n3 = c3.normalized();
    let tsn = 0.005 / c3.time_scale();
    assert!(lp::feasibility_lp(&n3, 441, tsn, false).1.is_some());
    assert!(lp::feasibility_lp(&n3, 440, tsn, false).1.is_none() && lp::feasibility_lp(&n3, 442, tsn, false).1.is_none());
    // §3.6 case 2 with 0 <= v: only the window [2.531348, 2.537150]: nothing at Ts = 0.01.
    let c2 = (3.455320447589241, 1.091406311711255, 0.1529089077889767, 2.1468243611942213, 1.0948366812546666, 0.5719518305339967, 1.177710902989223, 2.4597964023876493);
    let p2 = lp_problem(c2.0, c2.1, c2.2, c2.3, c2.4, c2.5, c2.6, c2.7, 0.0);
    assert!(lp::solve_problem(&p2, &LpOptions { k_max: Some(800), ..ts_options(0.01, Search::FixedTs) }).is_err());
}

#[test]
fn lp_fixed_steps_n200_table() {
    // The N = 200 column of the spec §3.6 table (bisection tolerance 1e-6).
    let c2 = (3.455320447589241, 1.091406311711255, 0.1529089077889767, 2.1468243611942213, 1.0948366812546666, 0.5719518305339967, 1.177710902989223, 2.4597964023876493);
    let cases = [
        (lp_problem(2.0, 0.0, 0.0, 0.0, 0.0, 0.5, 0.5, 0.65, -0.65), 5.377008),
        (lp_problem(2.0, 0.0, 0.0, 1.0, 0.25, 0.5, 0.6, 1.5, -1.5), 3.498631),
        (lp_problem(2.167, 1.0, -0.5, 0.5, 0.5, 0.5, 0.5, 1.0, -1.0), 4.000448),
        (lp_problem(19.117523, 1.0, -1.0, 3.0, 0.0, 0.5, 1.0, 3.0, 0.0), 10.650314),
        (lp_problem(1.0, 1.0, 0.0, 1.0, 0.0, 1.0, 1.0, 1.0, -1.0), 1.0),
        (lp_problem(c2.0, c2.1, c2.2, c2.3, c2.4, c2.5, c2.6, c2.7, 0.0), 2.531356),
        (lp_problem(2.87, 1.0, 0.0, 2.0, 1.0, 0.5, 1.2, 2.5, 0.0), 2.203204),
    ];
    for (p, tf200) in cases {
        let r = lp::solve_problem(&p, &LpOptions { steps: 200, ..LpOptions::default() }).unwrap();
        check_lp(&r, &p);
        assert_eq!(r.steps, 200);
        assert!((r.tf - tf200).abs() <= 3e-6 * tf200, "N=200 tf {} expected {tf200}", r.tf);
    }
}

/// Random jerk-only data (the ranges of the spec's random table, widened).
fn random_jerk_only(rng: &mut SmallRng) -> (f64, f64, f64, f64, f64, f64) {
    (rng.gen_range(0.05..10.0), rng.gen_range(-3.0..3.0), rng.gen_range(-2.0..2.0), rng.gen_range(-3.0..3.0), rng.gen_range(-2.0..2.0), rng.gen_range(0.2..3.0))
}

#[test]
fn jerk_only_invariants_and_metamorphic_10k() {
    let mut rng = SmallRng::seed_from_u64(2026);
    let mut worst = 0.0_f64;
    for _ in 0..10_000 {
        let (sf, v0, a0, vf, af, jm) = random_jerk_only(&mut rng);
        let args = (sf, v0, a0, vf, af, jm);
        let p = jerk_only::solve(sf, v0, a0, vf, af, jm).unwrap_or_else(|e| panic!("{e} for {args:?}"));
        // §5.1: ordering, bang-bang jerk.
        assert!(p.tf > 0.0 && p.t1 >= -1e-9 * p.tf && p.t1 <= p.t2 + 1e-9 * p.tf && p.t2 <= p.tf * (1.0 + 1e-9), "{args:?}");
        assert!(p.segments.iter().all(|g| g.jerk.abs() == jm));
        // §5.2: terminal residuals (normalised by the magnitudes involved).
        let e = end_of(v0, a0, &p.segments);
        let tf = p.tf;
        assert!((e.s - sf).abs() <= 1e-9 * (sf + v0.abs() * tf + a0.abs() * tf * tf + jm * tf.powi(3)), "s for {args:?}");
        assert!((e.v - vf).abs() <= 1e-9 * (v0.abs() + vf.abs() + a0.abs() * tf + jm * tf * tf), "v for {args:?}");
        assert!((e.a - af).abs() <= 1e-9 * (a0.abs() + af.abs() + jm * tf), "a for {args:?}");
        // §5.3: a continuous, v C¹ at the switches (pieces meet: evaluate both sides).
        let prof = velocity::VelocityProfile::new(Kin::new(0.0, v0, a0), p.segments.clone());
        for t in prof.switch_times() {
            let (l, r) = (prof.state_at(t * (1.0 - 1e-12)), prof.state_at(t));
            assert!((l.a - r.a).abs() < 1e-9 * (1.0 + jm * tf) && (l.v - r.v).abs() < 1e-9 * (1.0 + jm * tf * tf));
        }
        // §5.5: the minimum over every valid candidate; the first hit is never shorter.
        for c in p.candidates.iter().filter(|c| c.valid) {
            assert!(c.tf >= p.tf * (1.0 - 1e-9), "candidate {} < {} for {args:?}", c.tf, p.tf);
        }
        assert!(p.thesis_first_hit().unwrap().tf >= p.tf * (1.0 - 1e-9));
        // §5.7 metamorphic: time reversal, time scaling, space scaling.
        let r = jerk_only::solve(sf, vf, -af, v0, -a0, jm).unwrap();
        let lam: f64 = rng.gen_range(0.5..2.0);
        let ts = jerk_only::solve(sf, v0 / lam, a0 / (lam * lam), vf / lam, af / (lam * lam), jm / lam.powi(3)).unwrap();
        let mu: f64 = rng.gen_range(0.3..3.0);
        let ss = jerk_only::solve(mu * sf, mu * v0, mu * a0, mu * vf, mu * af, mu * jm).unwrap();
        for (got, want, what) in [(r.tf, tf, "reversal"), (ts.tf, lam * tf, "time scaling"), (ss.tf, tf, "space scaling")] {
            let rel = (got - want).abs() / want;
            worst = worst.max(rel);
            assert!(rel <= 1e-8, "{what}: {got} vs {want} for {args:?} (λ = {lam}, μ = {mu})");
        }
    }
    eprintln!("worst metamorphic relative error: {worst:e}");
}

#[test]
fn jerk_only_minimal_against_the_lp() {
    // §5.4: at Ts = tf/80 the jerk-only LP (no v/a rows) is infeasible with 79 steps and
    // feasible with 81 (k = 80 is the knife edge tf itself).
    let mut rng = SmallRng::seed_from_u64(99);
    for _ in 0..40 {
        let (sf, v0, a0, vf, af, jm) = random_jerk_only(&mut rng);
        let p = Problem::from_request(&Request::jerk_only(sf, v0, a0, vf, af, jm)).unwrap();
        let j = jerk_only::solve_problem(&p).unwrap();
        let n = p.normalized();
        let ts = j.tf / p.time_scale() / 80.0;
        let args = (sf, v0, a0, vf, af, jm);
        assert!(lp::feasibility_lp(&n, 79, ts, false).1.is_none(), "79 steps feasible for {args:?}");
        assert!(lp::feasibility_lp(&n, 81, ts, false).1.is_some(), "81 steps infeasible for {args:?}");
    }
}

#[test]
fn exact_vs_lp_n200_on_random_feasible_cases() {
    // ≥ 500 random feasible bounded cases: the LP (N = 200) is never below the exact optimum,
    // and above it by at most the discretisation error, and the exact profile never violates a
    // bound or misses the target (check_bounded, 1e-8). The full LP search costs ~20 LPs per
    // case, so it runs on every tenth case; the others check the two LPs that decide it.
    let mut rng = SmallRng::seed_from_u64(500);
    let (mut n, mut full, mut lp_failed, mut worst, mut within_one_step) = (0, 0, 0, 0.0_f64, 0);
    while n < 500 {
        let vmin_zero = rng.gen_bool(0.3);
        let (sf, v0, a0, vf, af, jm, am, vm, vmin) = random_bounded(&mut rng, vmin_zero);
        let args = (sf, v0, a0, vf, af, jm, am, vm, vmin);
        let Ok(exact) = bounded::solve(sf, v0, a0, vf, af, jm, am, vm, vmin) else { continue };
        n += 1;
        check_bounded(&exact, sf, v0, a0, vf, af, jm, am, vm, vmin);
        let p = lp_problem(sf, v0, a0, vf, af, jm, am, vm, vmin);
        // With the velocity bounds tightened by jMax·Ts²/8 the LP profile respects them between
        // samples too, so it is a continuous competitor and can never be faster. (Without the
        // tightening it checks v only at the samples and can beat the continuous optimum by
        // ~1e-6 relative: that is the inter-sample overshoot of spec §3.3, not a solver bug.)
        // Every case: the N = 200 LP (tightened) is infeasible just below the exact optimum and
        // at the jerk-only lower bound (when that is shorter), and feasible one step above it.
        let nz = p.normalized();
        let tn = exact.tf / p.time_scale();
        let lp_at = |t: f64| lp::feasibility_lp(&nz, 200, t / 200.0, true).1.is_some();
        assert!(!lp_at(tn * (1.0 - 1e-6)), "LP feasible below the exact optimum {} for {args:?}", exact.tf);
        let tj = jerk_only::solve_problem(&p).unwrap().tf / p.time_scale();
        if tj < tn * (1.0 - 1e-6) {
            assert!(!lp_at(tj), "LP feasible at the jerk-only bound for {args:?}");
        }
        if lp_at(tn * (1.0 + 1.0 / 200.0)) {
            within_one_step += 1;
        }
        // Every tenth case: the full LP mode (gallop + bisection on tf).
        if n % 10 != 0 {
            continue;
        }
        full += 1;
        match lp::solve_problem(&p, &LpOptions { steps: 200, tighten: true, ..LpOptions::default() }) {
            Ok(r) => {
                // Terminal state to 1e-6 relative (spec §5, constrained item 2, raw-IPM level: the
                // minimum-norm correction is re-clipped to |u| <= jMax, so 1e-9 is not always
                // reached), jerk bound exact, state bounds at the samples (tightened).
                let e = end_of(v0, a0, &r.segments);
                let sc = 1.0 + sf + vm.max(v0.abs()) * r.tf;
                assert!((e.s - sf).abs() <= 1e-6 * sc && (e.v - vf).abs() <= 1e-6 * sc && (e.a - af).abs() <= 1e-6 * sc, "{e:?} for {args:?}");
                let mut k = Kin::new(0.0, v0, a0);
                for g in &r.segments {
                    assert!(g.jerk.abs() <= jm * (1.0 + 1e-12));
                    k = k.step(g.duration, g.jerk);
                    assert!(k.v <= vm * (1.0 + 1e-6) && k.v >= vmin - 1e-6 * vm && k.a.abs() <= am * (1.0 + 1e-6), "{k:?} for {args:?}");
                }
                assert!(r.tf >= exact.tf * (1.0 - 1e-7), "LP {} beats exact {} for {args:?}", r.tf, exact.tf);
                let excess = (r.tf - exact.tf) / (exact.tf / 200.0);
                worst = worst.max(excess);
                assert!(excess <= 4.0, "LP {} exceeds exact {} by {excess:.2} steps for {args:?}", r.tf, exact.tf);
            }
            Err(e) => {
                // The LP's sampled search can miss a feasible window narrower than its gallop
                // step (spec §3.6, §7.7); that is an LP limitation, never an exact-solver one.
                assert_eq!(e.kind(), ErrorKind::Infeasible, "{e} for {args:?}");
                lp_failed += 1;
            }
        }
    }
    eprintln!("exact vs LP: {within_one_step} of {n} feasible one step above the optimum; full LP mode on {full}: worst excess {worst:.3} steps, nothing found in {lp_failed}");
    assert!(within_one_step >= 490, "only {within_one_step} of {n} LPs feasible one step above the exact optimum");
    assert!(lp_failed <= 1, "{lp_failed} LP failures");
}

#[test]
fn bad_inputs_give_precise_errors() {
    let ok = Request::bounded(2.0, 0.0, 0.0, 0.0, 0.0, 0.5, 0.5, 0.65, -0.65);
    let msg = |r: Request| velocity::plan(&r).expect_err("must fail").message().to_string();
    let kind = |r: Request| velocity::plan(&r).expect_err("must fail").kind();
    assert_eq!(msg(Request { distance: f64::NAN, ..ok }), "distance must be finite (got NaN)");
    assert_eq!(msg(Request { distance: -1.0, ..ok }), "distance must be > 0 (got -1)");
    assert_eq!(msg(Request { j_max: 0.0, ..ok }), "jMax must be > 0 (got 0)");
    assert_eq!(msg(Request { a_max: Some(-1.0), ..ok }), "aMax must be > 0 (got -1)");
    assert_eq!(msg(Request { v_max: Some(f64::INFINITY), ..ok }), "vMax must be finite (got inf)");
    assert_eq!(msg(Request { v0: f64::NEG_INFINITY, ..ok }), "initial velocity v0 must be finite (got -inf)");
    assert!(msg(Request { af: 1e300, ..ok }).contains("final acceleration af is too large"));
    assert!(msg(Request { a_max: None, ..ok }).contains("vMax needs aMax"));
    assert_eq!(msg(Request { v_min: Some(1.0), ..ok }), "vMin must be < vMax (got vMin = 1, vMax = 0.65)");
    // Boundary values outside the bounds: infeasible, naming the bound.
    assert_eq!(msg(Request { v0: 2.0, ..ok }), "initial velocity v0 = 2 is above vMax = 0.65");
    assert_eq!(msg(Request { vf: -0.1, v_min: Some(0.0), ..ok }), "final velocity vf = -0.1 is below vMin = 0");
    assert_eq!(msg(Request { a0: 0.7, ..ok }), "initial acceleration a0 = 0.7 exceeds aMax = 0.5 in magnitude");
    assert_eq!(kind(Request { af: -0.6, ..ok }), ErrorKind::Infeasible);
    // LP options.
    assert_eq!(msg(ok.with_lp(None, Some(1))), "steps must be between 2 and 2000 (got 1)");
    assert_eq!(msg(ok.with_lp(Some(0.0), None)), "ts must be > 0 (got 0)");
    assert!(msg(ok.with_lp(Some(1e-6), None)).contains("ts = 0.000001 is too small") || msg(ok.with_lp(Some(1e-6), None)).contains("too small"));
    // The same boundary violation through the LP mode.
    assert_eq!(msg(Request { v0: 2.0, ..ok }.with_lp(None, None)), "initial velocity v0 = 2 is above vMax = 0.65");
}

#[test]
fn fuzzed_inputs_never_panic() {
    // Wide magnitudes: jerk-only always has a solution (N1); bounded either solves (and then
    // is verified) or explains itself. Nothing panics.
    let mut rng = SmallRng::seed_from_u64(31337);
    let wide = |rng: &mut SmallRng| -> f64 { let m = 10f64.powf(rng.gen_range(-4.0..4.0)); if rng.gen_bool(0.5) { m } else { -m } };
    let mut ok = 0;
    let mut inaccurate = 0;
    for i in 0..3000 {
        let (sf, v0, a0, vf, af, jm) = (wide(&mut rng).abs(), wide(&mut rng), wide(&mut rng), wide(&mut rng), wide(&mut rng), wide(&mut rng).abs());
        let args = (sf, v0, a0, vf, af, jm);
        // Issue 10: a profile whose end state cannot be represented accurately (pieces of
        // ~1e6 s when |af − a0|/jMax is huge against the time scale) is a `numerical` error,
        // never a wrong answer; every returned profile reaches the target.
        let req = Request::jerk_only(sf, v0, a0, vf, af, jm);
        let j = match velocity::plan(&req) {
            Ok(j) => j,
            Err(e) => {
                assert!(e.kind() == ErrorKind::Numerical && e.message().contains("badly conditioned"), "{e} for {args:?}");
                let ratio = (af - a0).abs() / jm / (sf / jm).cbrt();
                assert!(ratio > 1e3, "numerical error on well-conditioned data (ratio {ratio:.1e}) {args:?}");
                inaccurate += 1;
                continue;
            }
        };
        assert!(j.tf > 0.0 && j.tf.is_finite());
        let p = velocity::Problem::from_request(&req).unwrap();
        assert!(velocity::optimum::check_terminal(&p, &j.segments).is_ok(), "{args:?}");
        let (am, vm) = (wide(&mut rng).abs(), wide(&mut rng).abs());
        let req = Request::bounded(sf, v0, a0, vf, af, jm, am, vm, if i % 2 == 0 { -vm } else { 0.0 });
        match velocity::plan(&req) {
            Ok(b) => {
                ok += 1;
                assert!(b.tf >= j.tf * (1.0 - 1e-9));
            }
            Err(e) => assert!(!e.message().is_empty()),
        }
    }
    eprintln!("bounded fuzz: {ok} of 3000 solved; jerk-only: {inaccurate} badly conditioned");
    assert!(inaccurate < 800, "{inaccurate} numerical errors");
}

#[test]
fn teaching_first_hit_samples_and_flags() {
    // E5b: the first hit (PJS 5.439004) is not the global minimum (NJS 3.873874).
    let p = jerk_only::solve(0.1, 3.0, -1.5, -2.5, -1.0, 0.25).unwrap();
    let (b, f) = (p.best_index().unwrap(), p.first_hit_index().unwrap());
    assert_ne!(b, f);
    assert!(close(p.candidates[b].tf, 3.873874359, 1e-8) && close(p.candidates[f].tf, 5.439003655, 1e-8));
    assert_eq!(velocity::case_name(p.candidates[f].case), "PJS");
    // Example 1: the spurious root tf = 3 has D = uM·tf − Δa = 0.5·3 − 1.5 = 0.
    let p1 = jerk_only::solve(3.25, 0.0, 0.0, 2.25, 1.5, 0.5).unwrap();
    let spurious = p1.candidates.iter().find(|c| c.case == JerkCase::Pjs && close(c.tf, 3.0, 1e-9)).unwrap();
    assert!(jerk_only::JerkPlan::denominator(spurious, 0.5, 0.0, 1.5).abs() < 1e-9);
    assert_eq!(p1.best_index(), p1.first_hit_index());
    assert!(!p1.ill_conditioned());
    // N2 near-degenerate data are flagged; the exact single bang is not a near miss.
    assert!(jerk_only::solve(1.0 / 6.0 + 1e-6, 0.0, 0.0, 0.5, 1.0, 1.0).unwrap().ill_conditioned());
    // Samples keep the corners: Example 1 has switches at 1 and 3, each twice with both jerks.
    let plan = velocity::plan(&Request::jerk_only(3.25, 0.0, 0.0, 2.25, 1.5, 0.5)).unwrap();
    let sw = plan.profile.switch_times();
    assert!(sw.len() == 2 && close(sw[0], 1.0, 1e-12) && close(sw[1], 3.0, 1e-12), "{sw:?}");
    let s = plan.profile.sample_with_knots(8); // uniform step 1: t = 0, 1, …, 7
    let want = [0.0, 1.0, 1.0, 2.0, 3.0, 3.0, 4.0, 5.0, 6.0, 7.0];
    assert!(s.t.len() == want.len() && s.t.iter().zip(want).all(|(a, b)| close(*a, b, 1e-12)), "{:?}", s.t);
    assert_eq!(s.j, vec![0.5, 0.5, -0.5, -0.5, -0.5, 0.5, 0.5, 0.5, 0.5, 0.5]);
    assert!(close(s.v[3], 0.5, 1e-12) && close(s.a[2], 0.5, 1e-12) && close(s.s[9], 3.25, 1e-12));
    assert_eq!((plan.family, plan.family.as_str()), (velocity::Family::Pjs, "PJS"));
    let b = velocity::plan(&Request::bounded(2.0, 0.0, 0.0, 0.0, 0.0, 0.5, 0.5, 0.65, -0.65)).unwrap();
    let sw = b.profile.switch_times();
    assert_eq!(sw.len(), 6);
    let s = b.profile.sample_with_knots(300);
    assert!(s.t.len() <= 300 + 12 && s.t.len() >= 300 + 6, "{}", s.t.len());
    assert!(s.t.windows(2).all(|w| w[0] <= w[1]));
    assert!(s.v.iter().all(|&v| v <= 0.65 * (1.0 + 1e-12)) && s.a.iter().all(|&a| a.abs() <= 0.5 * (1.0 + 1e-12)));
}

// ---------------------------------------------------------------- issue 10 (fuzz campaign repros)

#[test]
fn issue10_wrong_end_state_is_a_numerical_error() {
    // Returned a profile ending at s = −58 (instead of 1.4166) with only a warning. Reaching
    // af = 156301 at jMax = 0.547 takes ≥ 2.9e5 s, over which |s| grows to ~1e15 m: no f64
    // profile ends within 1e-8 of the data's scale, so it is a `numerical` error naming that.
    let r = Request::jerk_only(1.4165985794282738, -0.32715147361159325, 1.2545006331056356, -3.989149013068527, 156301.81397572032, 0.5472735459046436);
    let e = velocity::plan(&r).expect_err("must not return a wrong profile");
    assert_eq!(e.kind(), ErrorKind::Numerical);
    assert!(e.message().contains("badly conditioned") && e.message().contains("misses the target by"), "{e}");
    assert!(velocity::optimum(&r).is_err() && jerk_only::solve(r.distance, r.v0, r.a0, r.vf, r.af, r.j_max).is_err());
    // jMax = 5e-7 with the Example 1 data ended at s = 3.2461: the pieces last ~1e7 s at
    // ~1e7 m/s, so one ulp of a duration moves the end by ~1e-2 m: not representable either.
    let r = Request::jerk_only(3.25, 0.0, 0.0, 2.25, 1.5, 5e-7);
    let e = velocity::plan(&r).expect_err("must not return a wrong profile");
    assert_eq!(e.kind(), ErrorKind::Numerical);
    // A thousand times the jerk is well conditioned and exact.
    let p = velocity::plan(&Request::jerk_only(3.25, 0.0, 0.0, 2.25, 1.5, 5e-4)).unwrap();
    let end = end_of(0.0, 0.0, &p.segments);
    assert!((end.s - 3.25).abs() < 1e-8 && (end.v - 2.25).abs() < 1e-9 && (end.a - 1.5).abs() < 1e-12, "{end:?}");
}

#[test]
fn issue10_every_returned_profile_reaches_its_target() {
    // Log-uniform magnitudes 1e-6..1e6, both problems: a result is within the documented
    // end-state tolerance (`optimum::terminal_tolerance`) or an error; never a miss.
    let mut rng = SmallRng::seed_from_u64(10);
    let wide = |rng: &mut SmallRng| -> f64 { let m = 10f64.powf(rng.gen_range(-6.0..6.0)); if rng.gen_bool(0.5) { m } else { -m } };
    let (mut solved, mut numerical) = (0, 0);
    for i in 0..4000 {
        let (sf, v0, a0, vf, af, jm) = (wide(&mut rng).abs(), wide(&mut rng), wide(&mut rng), wide(&mut rng), wide(&mut rng), wide(&mut rng).abs());
        let req = if i % 2 == 0 {
            Request::jerk_only(sf, v0, a0, vf, af, jm)
        } else {
            let (am, vm) = (wide(&mut rng).abs().max(a0.abs()).max(af.abs()), wide(&mut rng).abs().max(v0.abs()).max(vf.abs()));
            Request::bounded(sf, v0, a0, vf, af, jm, am, vm, -vm)
        };
        match velocity::plan(&req) {
            Ok(p) => {
                let prob = velocity::Problem::from_request(&req).unwrap();
                assert!(velocity::optimum::check_terminal(&prob, &p.segments).is_ok(), "{req:?}");
                assert!(p.tf.is_finite() && p.segments.iter().all(|g| g.duration.is_finite() && g.jerk.is_finite()));
                solved += 1;
            }
            Err(e) => {
                assert!(!e.message().is_empty() && e.message().len() < 600, "{e}");
                if e.kind() == ErrorKind::Numerical {
                    numerical += 1;
                }
            }
        }
    }
    eprintln!("{solved} of 4000 solved, {numerical} numerical errors");
    assert!(solved > 1500, "{solved}");
}

#[test]
fn issue10_lp_steps_are_limited_and_budgeted() {
    let ok = Request::bounded(2.0, 0.0, 0.0, 0.0, 0.0, 0.5, 0.5, 0.65, -0.65);
    // steps: 20000 (documented before, > 40 s in Chromium) is now outside the range.
    let e = velocity::plan(&ok.with_lp(None, Some(20_000))).unwrap_err();
    assert_eq!(e.message(), "steps must be between 2 and 2000 (got 20000)");
    // At the limit the search stops at its work budget, 6000 steps over all LPs: three LPs of
    // 2000 steps (the lower bound, the continuous optimum, just above it), then says so.
    let r = velocity::plan(&ok.with_lp(None, Some(2_000))).unwrap();
    let rep = r.lp.as_ref().unwrap();
    assert_eq!(rep.calls.iter().map(|c| c.steps).collect::<Vec<_>>(), vec![2000, 2000, 2000]);
    assert!(rep.warnings.iter().any(|w| w == "LP budget exhausted before the bisection converged"), "{:?}", rep.warnings);
    assert!(r.tf >= 5.376923 && r.tf < 5.376923 * (1.0 + 2e-5), "{}", r.tf);
    // Without a feasible horizon within the budget: a clear error. With the fixed-Ts search at
    // Ts = 0.002 the AGV example needs k ≥ 5000 > 2000 steps: rejected up front.
    let agv = Request::bounded(19.117523, 1.0, -1.0, 3.0, 0.0, 0.5, 1.0, 3.0, 0.0);
    let e = velocity::plan(&agv.with_lp(Some(0.002), None)).unwrap_err();
    assert!(e.message().contains("too small for this problem") && e.message().contains("the limit is 2000"), "{e}");
    // At Ts = 0.01 (k* = 1066 natively, tests above) the gallop 991, 992, 994, … spends the
    // budget before it finds a feasible k.
    let e = velocity::plan(&agv.with_lp(Some(0.01), None)).unwrap_err();
    assert_eq!(e.kind(), ErrorKind::InvalidInput);
    assert!(e.message().starts_with("the LP search ran out of its work budget (6000 steps over all LPs"), "{e}");
    // N = 400 (the page's largest) converges within the budget, near the continuous optimum.
    let r = velocity::plan(&ok.with_lp(None, Some(400))).unwrap();
    let rep = r.lp.unwrap();
    assert!(rep.calls.iter().map(|c| c.steps).sum::<usize>() <= lp::MAX_WORK);
    assert!(rep.warnings.iter().all(|w| !w.contains("budget")), "{:?}", rep.warnings);
    assert!((r.tf - 5.376923).abs() < 1e-4 * 5.376923, "{}", r.tf);
}

#[test]
fn issue10_samples_span_exactly_zero_to_tf() {
    // The fuzz contract of planVelocity: `t` starts at exactly 0 and ends at exactly tf, even
    // when a piece boundary lies within rounding distance of an end (a first piece of 1e-15 s
    // once made the samples start at its boundary).
    for segs in [
        vec![Segment { duration: 1e-15, jerk: 1.0 }, Segment { duration: 1.0, jerk: -1.0 }, Segment { duration: 2.0, jerk: 1.0 }],
        vec![Segment { duration: 1.0, jerk: 1.0 }, Segment { duration: 2.0, jerk: -1.0 }, Segment { duration: 1e-15, jerk: 1.0 }],
        vec![Segment { duration: 0.5, jerk: 1.0 }, Segment { duration: 0.5, jerk: -1.0 }],
    ] {
        let prof = velocity::VelocityProfile::new(Kin::new(0.0, 0.3, -0.2), segs.clone());
        let tf: f64 = segs.iter().map(|g| g.duration).sum();
        for n in [2, 3, 7, 500] {
            let smp = prof.sample_with_knots(n);
            assert_eq!(smp.t[0], 0.0, "{segs:?} n = {n}");
            assert_eq!(*smp.t.last().unwrap(), tf, "{segs:?} n = {n}");
            assert!(smp.t.windows(2).all(|w| w[0] <= w[1]));
            // The last sample is the propagated end state, bit for bit.
            let e = prof.end();
            assert_eq!((*smp.s.last().unwrap(), *smp.v.last().unwrap(), *smp.a.last().unwrap()), (e.s, e.v, e.a));
        }
    }
}

#[test]
fn issue10_returned_profiles_end_on_target_in_user_units() {
    // A profile that reverses (or not) either reaches (distance, vf, af) to within
    // `optimum::user_tolerance` (1e-7 of max(1, distance, tf, |v0|, |vf|)) or is a `numerical`
    // error: the fuzz contract, natively, on badly scaled data.
    let mut rng = SmallRng::seed_from_u64(0x105);
    let wide = |rng: &mut SmallRng| -> f64 { let m = 10f64.powf(rng.gen_range(-5.0..5.0)); if rng.gen_bool(0.5) { m } else { -m } };
    let (mut ok, mut numerical) = (0, 0);
    for _ in 0..3000 {
        let (sf, v0, a0, vf, af, jm) = (wide(&mut rng).abs(), wide(&mut rng), wide(&mut rng), wide(&mut rng), wide(&mut rng), wide(&mut rng).abs());
        match velocity::plan(&Request::jerk_only(sf, v0, a0, vf, af, jm)) {
            Ok(p) => {
                let smp = p.profile.sample_with_knots(50);
                let scale = 1f64.max(sf).max(p.tf).max(v0.abs()).max(vf.abs());
                let (s, v, a) = (*smp.s.last().unwrap(), *smp.v.last().unwrap(), *smp.a.last().unwrap());
                assert!((s - sf).abs() <= 1e-7 * scale, "s {s} vs {sf} for {:?}", (sf, v0, a0, vf, af, jm));
                assert!((v - vf).abs() <= 1e-7 * scale.max(vf.abs()) && (a - af).abs() <= 1e-7 * scale.max(af.abs()), "{:?}", (sf, v0, a0, vf, af, jm));
                assert_eq!(*smp.t.last().unwrap(), p.tf);
                ok += 1;
            }
            Err(e) => {
                assert_eq!(e.kind(), ErrorKind::Numerical, "{e}");
                assert!(e.message().len() < 300 && e.message().contains("badly conditioned"), "{e}");
                numerical += 1;
            }
        }
    }
    assert!(ok > 2000, "{ok} solved, {numerical} numerical errors");
}

#[test]
fn min_velocity_is_exact_and_the_warnings_say_when_the_vehicle_reverses() {
    // The exact minimum over the pieces against 20,001 samples of random jerk-only plans: never
    // above the sampled minimum, and within the sampling error below it.
    let mut rng = SmallRng::seed_from_u64(17);
    let mut checked = 0;
    for _ in 0..300 {
        let req = Request::jerk_only(rng.gen_range(0.05..5.0), rng.gen_range(-3.0..3.0), rng.gen_range(-2.0..2.0), rng.gen_range(-3.0..3.0), rng.gen_range(-2.0..2.0), rng.gen_range(0.2..2.0));
        let Ok(p) = velocity::plan(&req) else { continue };
        let exact = p.profile.min_velocity();
        let n = 20_001;
        let sampled = (0..n).map(|i| p.profile.state_at(p.tf * i as f64 / (n - 1) as f64).v).fold(f64::INFINITY, f64::min);
        let step = p.tf / (n - 1) as f64;
        let a_max = p.profile.segments().iter().map(|g| g.jerk.abs()).fold(0.0, f64::max) * p.tf + req.a0.abs();
        assert!(exact <= sampled + 1e-12 && sampled - exact <= a_max * step + 1e-9, "exact {exact} sampled {sampled} for {req:?}");
        let reverses = p.warnings().iter().any(|w| w.contains("reverses"));
        assert_eq!(reverses, exact < -1e-9 * (1.0 + req.v0.abs() + req.vf.abs()), "{req:?}: {:?}", p.warnings());
        checked += 1;
    }
    assert!(checked > 250, "{checked}");
    // Spec E5: v goes from 3 to −2.5, so it reverses.
    let e5 = velocity::plan(&Request::jerk_only(0.1, 3.0, -1.5, -2.5, -1.0, 0.25)).unwrap();
    assert!(e5.warnings().iter().any(|w| w.contains("reverses")) && e5.profile.min_velocity() <= -2.5);
    let ex1 = velocity::plan(&Request::jerk_only(3.25, 0.0, 0.0, 2.25, 1.5, 0.5)).unwrap();
    // Example 1 touches v = 0 at t = 4 (a minimum inside a piece) without reversing.
    assert!(ex1.warnings().is_empty() && ex1.profile.min_velocity().abs() < 1e-12, "{:?} {}", ex1.warnings(), ex1.profile.min_velocity());
}

#[test]
fn an_lp_profile_that_touches_zero_does_not_warn_of_reversing() {
    // Example 1 touches v = 0 at t = 4; its LP solution dips below 0 by no more than the
    // solver's accuracy there, which is no reversal. E5 does reverse, in the LP as well.
    let ex1 = velocity::plan(&Request::jerk_only(3.25, 0.0, 0.0, 2.25, 1.5, 0.5).with_lp(None, Some(100))).unwrap();
    assert!(ex1.profile.min_velocity() > -1e-6, "{}", ex1.profile.min_velocity());
    assert!(ex1.warnings().iter().all(|w| !w.contains("reverses")), "{:?}", ex1.warnings());
    let e5 = velocity::plan(&Request::jerk_only(0.1, 3.0, -1.5, -2.5, -1.0, 0.25).with_lp(None, Some(100))).unwrap();
    assert!(e5.warnings().iter().any(|w| w.contains("reverses")), "{:?}", e5.warnings());
}
