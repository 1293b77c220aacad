//! Tests of the velocity planners against the spec's worked examples (§2.6, §3.7), brute force,
//! random boundary conditions and bad inputs.

use kinolab::velocity::jerk_only::{self, JerkCase};
use kinolab::velocity::{self, propagate, Kin, Method, Segment, VelocityRequest};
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
    let prof = velocity::plan(&VelocityRequest::jerk_only(3.25, 0.0, 0.0, 2.25, 1.5, 0.5)).unwrap();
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
        let plan = velocity::plan(&VelocityRequest::jerk_only(sf, v0, a0, vf, af, jm)).unwrap();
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
    Problem::from_request(&VelocityRequest::bounded(sf, v0, a0, vf, af, jm, am, vm, vmin)).unwrap()
}

fn check_lp(r: &lp::LpReport, p: &Problem) {
    let e = end_of(p.v0, p.a0, &r.segments);
    assert!((e.s - p.sf).abs() < 1e-7 * (1.0 + p.sf) && (e.v - p.vf).abs() < 1e-7 && (e.a - p.af).abs() < 1e-7, "{e:?}");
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
