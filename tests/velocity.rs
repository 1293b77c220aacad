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
