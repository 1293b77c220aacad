//! Tests of the Dubins car / Dubins airplane core against the spec (seed003) and independent
//! computations.

// Spec tables are quoted verbatim (6-digit values such as 0.785398 are data, not π/4).
#![allow(clippy::approx_constant, clippy::type_complexity)]

use std::f64::consts::{PI, TAU};

use kinolab::dubins::{
    self, airplane, all_words, prescribed_length, short_ccc_tpq, shortest, verify_airplane,
    verify_chain, verify_dubins, word_tpq, HelixStyle, MediumMode,
    Method, Pose3, Regime, Segment, SegmentKind, Word, WordParams,
};
use kinolab::error::ErrorKind;
use kinolab::geometry::{wrap_angle, DVec2, Pose};
use kinolab::path::Path;
use rand::rngs::SmallRng;
use rand::{Rng, SeedableRng};

// ---------------------------------------------------------------------------------------------
// Independent helpers (written without the library's stepping formulas).

/// Exact arc stepping by rotating about the turning centre.
fn step_rot(p: (f64, f64, f64), kind: SegmentKind, len: f64, r: f64) -> (f64, f64, f64) {
    let (x, y, th) = p;
    match kind {
        SegmentKind::S => (x + len * th.cos(), y + len * th.sin(), th),
        _ => {
            let sg = if kind == SegmentKind::L { 1.0 } else { -1.0 };
            let cx = x - sg * r * th.sin();
            let cy = y + sg * r * th.cos();
            let a = sg * len / r;
            let (s, c) = a.sin_cos();
            let (dx, dy) = (x - cx, y - cy);
            (cx + c * dx - s * dy, cy + s * dx + c * dy, th + a)
        }
    }
}

/// Classical RK4 on ẋ = cos θ, ẏ = sin θ, θ̇ = κ with piecewise-constant κ.
fn rk4(p: (f64, f64, f64), kappa: f64, len: f64, steps: usize) -> (f64, f64, f64) {
    let h = len / steps as f64;
    let f = |th: f64| (th.cos(), th.sin(), kappa);
    let (mut x, mut y, mut th) = p;
    for _ in 0..steps {
        let k1 = f(th);
        let k2 = f(th + 0.5 * h * k1.2);
        let k3 = f(th + 0.5 * h * k2.2);
        let k4 = f(th + h * k3.2);
        x += h / 6.0 * (k1.0 + 2.0 * k2.0 + 2.0 * k3.0 + k4.0);
        y += h / 6.0 * (k1.1 + 2.0 * k2.1 + 2.0 * k3.1 + k4.1);
        th += h / 6.0 * (k1.2 + 2.0 * k2.2 + 2.0 * k3.2 + k4.2);
    }
    (x, y, th)
}

fn kappa_of(s: &Segment) -> f64 {
    match s.kind {
        SegmentKind::S => 0.0,
        SegmentKind::L => 1.0 / s.radius,
        SegmentKind::R => -1.0 / s.radius,
    }
}

fn end_rot(start: Pose, segs: &[Segment]) -> (f64, f64, f64) {
    segs.iter().fold((start.x, start.y, start.theta), |p, s| step_rot(p, s.kind, s.length, s.radius))
}

fn pose_err(a: (f64, f64, f64), g: Pose) -> (f64, f64) {
    ((a.0 - g.x).hypot(a.1 - g.y), wrap_angle(a.2 - g.theta).abs())
}

fn segs_of(word: Word, tpq: [f64; 3], r: f64) -> Vec<Segment> {
    word.kinds()
        .iter()
        .zip(tpq)
        .map(|(&k, t)| if k == SegmentKind::S { Segment::straight(t * r) } else { Segment::arc(k, t * r, r) })
        .collect()
}

fn rand_pose(rng: &mut SmallRng, a: f64) -> Pose {
    Pose::new(rng.gen_range(-a..a), rng.gen_range(-a..a), rng.gen_range(-PI..PI))
}

fn close(a: f64, b: f64, tol: f64) -> bool {
    (a - b).abs() <= tol
}

macro_rules! assert_close {
    ($a:expr, $b:expr, $tol:expr) => {{
        let (a, b, t): (f64, f64, f64) = ($a, $b, $tol);
        assert!((a - b).abs() <= t, "{} = {a} but expected {b} (±{t})", stringify!($a));
    }};
    ($a:expr, $b:expr, $tol:expr, $($ctx:tt)+) => {{
        let (a, b, t): (f64, f64, f64) = ($a, $b, $tol);
        assert!((a - b).abs() <= t, "{} = {a} but expected {b} (±{t}): {}", stringify!($a), format!($($ctx)+));
    }};
}

fn req(goal: Pose3) -> airplane::Request {
    airplane::Request::new(Pose3::new(0.0, 0.0, 0.0, 0.0), goal, 1.0, 1.0, 1.0)
}

// ---------------------------------------------------------------------------------------------
// The six words.

#[test]
fn words_reach_goal_exact_stepping() {
    let mut rng = SmallRng::seed_from_u64(1);
    let mut checked = 0usize;
    let mut short_checked = 0usize;
    for _ in 0..12_000 {
        let r = 10f64.powf(rng.gen_range(-1.0..2.0));
        let scale = r * rng.gen_range(0.1..8.0);
        let a = rand_pose(&mut rng, scale);
        let b = rand_pose(&mut rng, scale);
        let n = WordParams::new(a, b, r);
        let tol = 1e-9 * scale.max(r).max(1.0);
        for w in Word::ALL {
            for short in [false, true] {
                let tpq = if short { short_ccc_tpq(w, &n) } else { word_tpq(w, &n) };
                let Some(tpq) = tpq else { continue };
                assert!(tpq.iter().all(|t| t.is_finite() && *t >= 0.0));
                if w.is_ccc() || short {
                    assert!(tpq[1] <= TAU);
                }
                let (pe, he) = pose_err(end_rot(a, &segs_of(w, tpq, r)), b);
                assert!(pe <= tol && he <= 1e-9, "{w} short={short} {a:?}->{b:?} r={r}: {pe:e} {he:e}");
                if short {
                    short_checked += 1;
                } else {
                    checked += 1;
                }
            }
        }
    }
    assert!(checked > 40_000, "{checked}");
    assert!(short_checked > 1_000, "{short_checked}");
}

#[test]
fn words_reach_goal_rk4() {
    let mut rng = SmallRng::seed_from_u64(2);
    for _ in 0..150 {
        let a = rand_pose(&mut rng, 4.0);
        let b = rand_pose(&mut rng, 4.0);
        for p in all_words(a, b, 1.0).unwrap() {
            let mut q = (a.x, a.y, a.theta);
            for s in &p.segments {
                let steps = ((s.length / 0.01).ceil() as usize).max(1);
                q = rk4(q, kappa_of(s), s.length, steps);
            }
            let (pe, he) = pose_err(q, b);
            assert!(pe < 1e-9 && he < 1e-9, "{} {pe:e} {he:e}", p.word);
        }
    }
}

/// Independent CSC construction: tangent lines between the start and goal circles.
fn csc_lengths(a: Pose, b: Pose, r: f64) -> Vec<f64> {
    let m = |x: f64| x.rem_euclid(TAU);
    let centre = |p: Pose, left: bool| {
        let sg = if left { 1.0 } else { -1.0 };
        DVec2::new(p.x - sg * r * p.theta.sin(), p.y + sg * r * p.theta.cos())
    };
    let mut out = vec![];
    for (l0, l1) in [(true, true), (false, false), (true, false), (false, true)] {
        let c0 = centre(a, l0);
        let c1 = centre(b, l1);
        let v = c1 - c0;
        let dd = v.length();
        let ang = v.y.atan2(v.x);
        let (straight, psi) = if l0 == l1 {
            (dd, ang)
        } else {
            if dd < 2.0 * r {
                continue;
            }
            let s = (dd * dd - 4.0 * r * r).sqrt();
            let off = (2.0 * r).atan2(s);
            (s, if l0 { ang + off } else { ang - off })
        };
        let arc = |from: f64, to: f64, left: bool| if left { m(to - from) } else { m(from - to) };
        out.push(r * (arc(a.theta, psi, l0) + arc(psi, b.theta, l1)) + straight);
    }
    out
}

#[test]
fn shortest_is_minimum_and_matches_independent_csc() {
    let mut rng = SmallRng::seed_from_u64(3);
    for _ in 0..20_000 {
        let r = rng.gen_range(0.5..3.0);
        let a = rand_pose(&mut rng, 6.0);
        let b = rand_pose(&mut rng, 6.0);
        let best = shortest(a, b, r).unwrap();
        let words = all_words(a, b, r).unwrap();
        for w in &words {
            assert!(best.length() <= w.length() + 1e-12);
        }
        assert!(best.length() >= (b.position() - a.position()).length() - 1e-12);
        verify_dubins(&best, b).unwrap();
        // min over independent CSC and the library's CCC
        let csc = csc_lengths(a, b, r).into_iter().fold(f64::INFINITY, f64::min);
        let ccc = words.iter().filter(|w| w.word.is_ccc()).map(|w| w.length()).fold(f64::INFINITY, f64::min);
        // arcs within 1e-10 of 2π are snapped to 0 by the library; allow 2π·r·1e-10 slack.
        let expect = csc.min(ccc);
        let ok = close(best.length(), expect, 1e-9) || close(best.length() + TAU * r, expect, 1e-6);
        assert!(ok, "{a:?} {b:?} {r}: {} vs {expect}", best.length());
    }
}

#[test]
fn dubins_path_trait_sampling() {
    let a = Pose::new(1.0, 2.0, 0.3);
    let b = Pose::new(-4.0, 7.0, -2.0);
    let p = shortest(a, b, 2.0).unwrap();
    let s = p.sample_uniform(500);
    assert_eq!(s.len(), 500);
    let last = s.point(499);
    assert!((last.x - b.x).hypot(last.y - b.y) < 1e-9);
    assert!(wrap_angle(last.theta - b.theta).abs() < 1e-9);
    assert!(close(s.x[0], a.x, 1e-15) && close(s.theta[0], a.theta, 1e-15));
    let ds = p.length() / 499.0;
    for i in 1..500 {
        // θ continuous, |κ| = 1/R or 0, dκ = 0, steps of length ds
        assert!((s.theta[i] - s.theta[i - 1]).abs() <= ds / 2.0 + 1e-12);
        assert!(close(s.kappa[i].abs(), 0.5, 1e-15) || s.kappa[i] == 0.0);
        assert_eq!(s.dkappa[i], 0.0);
        let d = (s.x[i] - s.x[i - 1]).hypot(s.y[i] - s.y[i - 1]);
        assert!(d <= ds + 1e-12 && d >= ds * 0.99);
    }
    // coincident poses: zero-length path
    let z = shortest(a, a, 1.0).unwrap();
    assert_eq!(z.length(), 0.0);
    assert_eq!(z.point_at(3.0).x, a.x);
}

#[test]
fn spec_shortest_words() {
    // spec §4.2: Δ, word, (t, p, q)
    let cases: [(f64, f64, f64, f64, Word, [f64; 3]); 6] = [
        (4.0, 4.0, PI / 2.0, 5.813437, Word::LSL, [0.785398, 4.242641, 0.785398]),
        (0.0, 3.0, PI, 4.141593, Word::LSL, [PI / 2.0, 1.0, PI / 2.0]),
        (4.0, 0.0, 0.0, 4.0, Word::LSL, [0.0, 4.0, 0.0]),
        (0.5, 0.0, PI / 2.0, 6.720853, Word::LRL, [0.823867, 5.716621, 0.180365]),
        (1.0, 0.5, 0.3, 7.388543, Word::RSR, [5.885200, 1.405358, 0.097986]),
        (-3.0, 0.0, PI, 6.837116, Word::LSR, [3.871320, 2.236068, 0.729728]),
    ];
    for (x, y, th, len, word, tpq) in cases {
        let p = shortest(Pose::new(0.0, 0.0, 0.0), Pose::new(x, y, th), 1.0).unwrap();
        assert_close!(p.length(), len, 1e-6, "{x} {y} {th}");
        assert_eq!(p.word, word);
        for (a, b) in p.params().iter().zip(tpq) {
            assert_close!(*a, b, 1e-6);
        }
    }
    // §4.4 case 2: the best CSC is LSL 392.749, RSL infeasible; LRL wins.
    let (s, g) = ned(0.0, 0.0, -70.0, 100.0, 100.0, -70.0);
    let w = all_words(s, g, 40.0).unwrap();
    let csc_best = w.iter().filter(|p| !p.word.is_ccc()).min_by(|a, b| a.length().total_cmp(&b.length())).unwrap();
    assert_eq!(csc_best.word, Word::LSL);
    assert_close!(csc_best.length(), 392.749, 1e-3);
    assert!(w.iter().all(|p| p.word != Word::RSL));
}

// ---------------------------------------------------------------------------------------------
// Prescribed length.

#[test]
fn prescribed_length_random() {
    let mut rng = SmallRng::seed_from_u64(4);
    let mut found = 0;
    for _ in 0..300 {
        let a = rand_pose(&mut rng, 5.0);
        let b = rand_pose(&mut rng, 5.0);
        let r = rng.gen_range(0.5..2.0);
        let d = shortest(a, b, r).unwrap().length();
        let ell = d + rng.gen_range(0.0..1.2) * TAU * r;
        match prescribed_length(a, b, r, ell).unwrap() {
            Some(p) => {
                found += 1;
                verify_chain(a, &p.segments, b, r).unwrap();
                let total: f64 = p.segments.iter().map(|s| s.length).sum();
                assert!(total >= ell - 1e-12 && total <= ell + 1e-9 * ell.max(r), "{total} vs {ell}");
                assert_close!(total, p.length, 1e-12);
            }
            None => {
                // only possible in a gap: no word or loop is exactly ell
                assert!(ell > d && ell < d + TAU * r);
            }
        }
    }
    assert!(found > 270, "{found}");
    // below Δ: none; at Δ: the shortest path
    let (a, b) = (Pose::new(0.0, 0.0, 0.0), Pose::new(4.0, 0.0, 0.0));
    assert!(prescribed_length(a, b, 1.0, 3.9).unwrap().is_none());
    assert_close!(prescribed_length(a, b, 1.0, 4.0).unwrap().unwrap().length, 4.0, 1e-12);
    let l = prescribed_length(a, b, 1.0, 30.0).unwrap().unwrap();
    assert_close!(l.length, 30.0, 1e-9);
    verify_chain(a, &l.segments, b, 1.0).unwrap();
}

// ---------------------------------------------------------------------------------------------
// Airplane: spec §4.2 normalised cases.

#[test]
fn spec_normalised_cases() {
    use Regime::*;
    #[rustfmt::skip]
    let cases: [(f64, f64, f64, f64, Regime, f64, f64); 21] = [
        (4.0, 4.0, 3.0, PI / 2.0, Low, 5.813437, 0.516046),
        (4.0, 4.0, 7.0, PI / 2.0, Medium, 7.0, 1.0),
        (4.0, 4.0, 12.0, PI / 2.0, Medium, 12.0, 1.0),
        (4.0, 4.0, -12.0, PI / 2.0, Medium, 12.0, -1.0),
        (0.0, 3.0, 2.0, PI, Low, 4.141593, 0.482906),
        (0.0, 3.0, 7.0, PI, Medium, 7.0, 1.0),
        (0.0, 3.0, 30.0, PI, High, 30.0, 1.0),
        (4.0, 0.0, 2.0, 0.0, Low, 4.0, 0.5),
        (4.0, 0.0, 6.0, 0.0, Medium, 6.0, 1.0),
        (4.0, 0.0, 4.0 + TAU, 0.0, High, 10.283185, 1.0),
        (4.0, 0.0, 20.0, 0.0, High, 20.0, 1.0),
        (2.0, 0.0, 2.05, 0.0, Medium, 2.05, 1.0),
        (2.0, 0.0, 3.0, 0.0, MediumGap, 8.283185, 0.362180),
        (3.0, 0.0, 5.0, 0.0, MediumGap, 9.174122, 0.545011),
        (3.0, 0.0, 9.2, 0.0, Medium, 9.2, 1.0),
        (0.0, 0.0, 1.0, 0.0, MediumGap, TAU, 0.159155),
        (0.0, 0.0, 6.0, 0.0, MediumGap, TAU, 0.954930),
        (0.0, 0.0, 20.0, 0.0, High, 20.0, 1.0),
        (0.5, 0.0, 4.0, PI / 2.0, Low, 6.720853, 0.595163),
        (1.0, 0.5, 3.0, 0.3, Low, 7.388543, 0.406034),
        (-3.0, 0.0, 5.0, PI, Low, 6.837116, 0.731303),
    ];
    for (i, &(x, y, z, th, regime, t, zdot)) in cases.iter().enumerate() {
        for helix in [HelixStyle::Single, HelixStyle::Owen] {
            for medium in [MediumMode::Smoothest, MediumMode::First] {
                let mut r = req(Pose3::new(x, y, z, th));
                r.helix = helix;
                r.medium = medium;
                let p = airplane::plan(&r).unwrap();
                let c = i + 1;
                assert_eq!(p.regime, regime, "case {c}");
                assert_close!(p.duration, t, 1e-6, "case {c}");
                assert_close!(p.climb, zdot, 1e-6, "case {c}");
                verify_airplane(&r, &p).unwrap();
            }
        }
    }
    // case 13: the gap is (2π/3, 2 + 2π); case 14: L₂ is the long LRL L2.2935 R4.5871 L2.2935
    let p = airplane::plan(&req(Pose3::new(2.0, 0.0, 3.0, 0.0))).unwrap();
    let g = p.gap.unwrap();
    assert_close!(g.l_max, TAU / 3.0, 1e-9);
    assert_close!(g.l2, 2.0 + TAU, 1e-9);
    assert_eq!(p.method, Method::GapLoop);
    let p = airplane::plan(&req(Pose3::new(3.0, 0.0, 5.0, 0.0))).unwrap();
    assert_eq!(p.method, Method::GapWord(Word::LRL));
    for (s, e) in p.segments.iter().zip([2.2935, 4.5871, 2.2935]) {
        assert_close!(s.length, e, 1e-4);
    }
}

#[test]
fn spec_helix_cases() {
    // (goal, paper r, Owen k, Owen R) from spec §4.2 cases 7, 10, 11, 18
    let cases = [
        (Pose3::new(0.0, 3.0, 30.0, PI), 4.115493, 4, 1.027619),
        (Pose3::new(4.0, 0.0, 4.0 + TAU, 0.0), 1.0, 1, 1.0),
        (Pose3::new(4.0, 0.0, 20.0, 0.0), 2.546479, 2, 1.273240),
        (Pose3::new(0.0, 0.0, 20.0, 0.0), 3.183099, 3, 1.061033),
    ];
    for (g, r_paper, k, r_owen) in cases {
        let mut q = req(g);
        let p = airplane::plan(&q).unwrap();
        assert_eq!(p.method, Method::HelixSingle);
        assert_eq!(p.helix_turns, 1);
        assert_close!(p.helix_radius.unwrap(), r_paper, 1e-6);
        let helix = p.segments.last().unwrap();
        assert_close!(helix.length, TAU * r_paper, 1e-5);
        q.helix = HelixStyle::Owen;
        let p = airplane::plan(&q).unwrap();
        assert_eq!(p.method, Method::HelixOwen);
        assert_eq!(p.helix_turns, k);
        assert_close!(p.helix_radius.unwrap(), r_owen, 1e-6);
        // climbing: the helix comes first and spans k turns
        assert_close!(p.segments[0].length, TAU * k as f64 * r_owen, 1e-5);
        // descending: the helix is last
        q.goal.z = -g.z;
        let p = airplane::plan(&q).unwrap();
        assert_close!(p.segments.last().unwrap().length, TAU * k as f64 * r_owen, 1e-5);
        assert!(p.climb < 0.0);
    }
}

#[test]
fn spec_medium_sample_solutions() {
    let plan = |g: Pose3, m: MediumMode| {
        let mut q = req(g);
        q.medium = m;
        let p = airplane::plan(&q).unwrap();
        verify_airplane(&q, &p).unwrap();
        let (pe, he) = pose_err(end_rot(q.start.planar(), &p.segments), q.goal.planar());
        assert!(pe < 1e-9 && he < 1e-9);
        p
    };
    let lens = |p: &airplane::Plan| p.segments.iter().map(|s| s.length).collect::<Vec<_>>();
    // case 2, first found: F1-L φ = 2.0852: L2.0852 R2.0725 S1.2841 L1.5582, ∫κ² 5.7159
    let p = plan(Pose3::new(4.0, 4.0, 7.0, PI / 2.0), MediumMode::First);
    assert_eq!(p.method, Method::Prescribed(dubins::Family::F1L));
    for (a, b) in lens(&p).iter().zip([2.0852, 2.0725, 1.2841, 1.5582]) {
        assert_close!(*a, b, 1e-4);
    }
    assert_close!(p.bending, 5.7159, 1e-4);
    // case 2, smoothest: an F4 path (R, large L, R) bends far less than the spec's elastica
    // (4.9585), so that elastica is not the global minimiser of ∫κ².
    let p = plan(Pose3::new(4.0, 4.0, 7.0, PI / 2.0), MediumMode::Smoothest);
    assert!(matches!(p.method, Method::Prescribed(dubins::Family::F4 { .. })));
    assert!(p.bending < 1.3, "{}", p.bending);
    // case 6, smoothest: F3 with R = 1.6329: R0.4675 L6.0650 R0.4675, ∫κ² 2.6252
    let p = plan(Pose3::new(0.0, 3.0, 7.0, PI), MediumMode::Smoothest);
    assert_eq!(p.method, Method::Prescribed(dubins::Family::F3));
    for (a, b) in lens(&p).iter().zip([0.4675, 6.0650, 0.4675]) {
        assert_close!(*a, b, 1e-4);
    }
    assert_close!(p.segments[0].radius, 1.6329, 1e-4);
    assert_close!(p.bending, 2.6252, 1e-4);
    // case 9 and case 15: F1 (L or its mirror R) with the spec's segment lengths
    let p = plan(Pose3::new(4.0, 0.0, 6.0, 0.0), MediumMode::First);
    for (a, b) in lens(&p).iter().zip([1.4997, 2.8994, 0.2012, 1.3998]) {
        assert_close!(*a, b, 1e-4);
    }
    let p = plan(Pose3::new(3.0, 0.0, 9.2, 0.0), MediumMode::First);
    for (a, b) in lens(&p).iter().zip([2.3042, 4.4542, 0.2917, 2.1500]) {
        assert_close!(*a, b, 1e-4);
    }
    // case 12 (inside [2, 2π/3]): only the short-CCC side reaches it
    let p = plan(Pose3::new(2.0, 0.0, 2.05, 0.0), MediumMode::Smoothest);
    assert_close!(p.ground_length, 2.05, 1e-9);
}

#[test]
fn spec_dimensional_scaling_example() {
    // §4.2: case 13 with ρ = 50 m, v = 20 m/s, w = 4 m/s: z = 30 m, T = 20.7080 s.
    let r = airplane::Request::new(Pose3::new(0.0, 0.0, 0.0, 0.0), Pose3::new(100.0, 0.0, 30.0, 0.0), 50.0, 20.0, 4.0);
    let p = airplane::plan(&r).unwrap();
    assert_eq!(p.regime, Regime::MediumGap);
    assert_close!(p.duration, 20.7080, 1e-4);
}

// ---------------------------------------------------------------------------------------------
// Gap law (§4.3).

#[test]
fn spec_gap_law_straight_ahead() {
    let table = [(1.0, 1.010721, 7.283185), (2.0, 2.094395, 8.283185), (3.0, 3.392248, 9.174122), (3.9, 5.386884, 7.179486)];
    for (d, lmax, l2) in table {
        assert_close!(4.0 * (d / 4.0f64).asin(), lmax, 1e-6);
        let plan = |z: f64| airplane::plan(&req(Pose3::new(d, 0.0, z, 0.0))).unwrap();
        // inside the gap (several heights): medium-gap, T = L₂, climb unsaturated
        for f in [0.02, 0.3, 0.6, 0.98] {
            let z = lmax + f * (l2 - lmax);
            let p = plan(z);
            assert_eq!(p.regime, Regime::MediumGap, "d={d} z={z}");
            assert_close!(p.duration, l2, 1e-6, "d={d} z={z}");
            let g = p.gap.unwrap();
            assert_close!(g.l_max, lmax, 1e-6);
            assert_close!(g.l2, l2, 1e-6);
            assert!(p.climb < 1.0);
        }
        // just below L_max and just above L₂: exact
        for z in [lmax - 1e-3, l2 + 1e-3] {
            let p = plan(z);
            assert_eq!(p.regime, if z > d + TAU { Regime::High } else { Regime::Medium }, "d={d} z={z}");
            assert_close!(p.duration, z, 1e-8);
        }
    }
    // d ≥ 4: no gap anywhere in the medium range
    for i in 1..60 {
        let z = 4.5 + TAU * i as f64 / 60.0;
        let p = airplane::plan(&req(Pose3::new(4.5, 0.0, z, 0.0))).unwrap();
        assert_eq!(p.regime, Regime::Medium, "z={z}");
    }
}

#[test]
fn spec_staircase_d2_monotone() {
    let mut prev = 0.0;
    for i in 0..=240 {
        let z = 12.0 * i as f64 / 240.0;
        let t = airplane::plan(&req(Pose3::new(2.0, 0.0, z, 0.0))).unwrap().duration;
        let expect = if z <= 2.0 {
            2.0
        } else if z <= 2.094395 {
            z
        } else if z <= 8.283185 {
            8.283185
        } else {
            z
        };
        assert_close!(t, expect, 1e-5, "z={z}");
        assert!(t >= prev - 1e-12);
        prev = t;
        // symmetric in the sign of Δz
        let tn = airplane::plan(&req(Pose3::new(2.0, 0.0, -z, 0.0))).unwrap().duration;
        assert_close!(tn, t, 1e-9);
    }
}

// ---------------------------------------------------------------------------------------------
// Beard / Owen examples (§4.4): R = 40 m, γ̄ = 10°, NED input.

/// NED (n, e, χ°) → planar pose (x = n, y = −e, θ = −χ), for start and goal.
fn ned(n0: f64, e0: f64, chi0: f64, n1: f64, e1: f64, chi1: f64) -> (Pose, Pose) {
    (Pose::new(n0, -e0, -chi0.to_radians()), Pose::new(n1, -e1, -chi1.to_radians()))
}

#[test]
fn spec_beard_cases() {
    use Regime::*;
    // (start n,e,d,χ; goal n,e,d,χ; Δ; word; h; class; paper r; Owen k; Owen R)
    #[rustfmt::skip]
    let cases: [([f64; 4], [f64; 4], f64, Word, f64, Regime, f64, u32, f64); 16] = [
        ([0.0, 0.0, -100.0, 0.0], [0.0, 200.0, -125.0, 270.0], 353.420, Word::RSR, 141.782, Low, 0.0, 0, 0.0),
        ([0.0, 0.0, -100.0, -70.0], [100.0, 100.0, -125.0, -70.0], 329.199, Word::LRL, 141.782, Low, 0.0, 0, 0.0),
        ([0.0, 0.0, -100.0, 70.0], [100.0, -100.0, -125.0, 70.0], 329.199, Word::LRL, 141.782, Low, 0.0, 0, 0.0),
        ([0.0, 0.0, -100.0, 70.0], [100.0, -100.0, -125.0, -135.0], 210.443, Word::LSL, 141.782, Low, 0.0, 0, 0.0),
        ([0.0, 0.0, -100.0, 0.0], [0.0, 200.0, -250.0, 270.0], 353.420, Word::RSR, 850.692, High, 79.143, 1, 63.683),
        ([0.0, 0.0, -100.0, -70.0], [100.0, 100.0, -350.0, -70.0], 329.199, Word::LRL, 1417.820, High, 173.260, 4, 42.064),
        ([0.0, 0.0, -350.0, 70.0], [100.0, -100.0, -100.0, 70.0], 329.199, Word::LRL, 1417.820, High, 173.260, 4, 42.064),
        ([0.0, 0.0, -350.0, 70.0], [100.0, -100.0, -100.0, -135.0], 210.443, Word::LSL, 1417.820, High, 192.160, 4, 47.477),
        ([0.0, 0.0, -100.0, 0.0], [0.0, 200.0, -200.0, 270.0], 353.420, Word::RSR, 567.128, Medium, 0.0, 0, 0.0),
        ([0.0, 0.0, -100.0, 0.0], [100.0, 100.0, -200.0, -90.0], 252.425, Word::RSL, 567.128, High, 50.087, 1, 43.762),
        ([0.0, 0.0, -100.0, 0.0], [100.0, -100.0, -200.0, 90.0], 252.425, Word::LSR, 567.128, High, 50.087, 1, 43.762),
        ([0.0, 0.0, -100.0, 0.0], [100.0, -100.0, -200.0, -90.0], 147.685, Word::LSL, 567.128, High, 66.757, 1, 66.106),
        ([0.0, 0.0, -200.0, 0.0], [100.0, 100.0, -100.0, 90.0], 147.685, Word::RSR, 567.128, High, 66.757, 1, 66.106),
        ([0.0, 0.0, -200.0, 0.0], [100.0, 100.0, -100.0, -90.0], 252.425, Word::RSL, 567.128, High, 50.087, 1, 43.762),
        ([0.0, 0.0, -200.0, 70.0], [100.0, -100.0, -100.0, 90.0], 345.498, Word::LSR, 567.128, Medium, 0.0, 0, 0.0),
        ([0.0, 0.0, -150.0, 0.0], [100.0, -100.0, -100.0, -90.0], 147.685, Word::LSL, 283.564, Medium, 0.0, 0, 0.0),
    ];
    let smax = 10f64.to_radians().tan();
    for (i, (a, b, delta, word, h, regime, r_paper, k, r_owen)) in cases.iter().enumerate() {
        let c = i + 1;
        let start = Pose3::new(a[0], -a[1], -a[2], -a[3].to_radians());
        let goal = Pose3::new(b[0], -b[1], -b[2], -b[3].to_radians());
        let mut q = airplane::Request::new(start, goal, 40.0, 1.0, smax);
        let p = airplane::plan(&q).unwrap();
        assert_close!(p.shortest_length, *delta, 1e-3, "case {c}");
        // Cases 2, 3, 6, 7 are symmetric: RLR and LRL tie exactly (as do LSL and RSR), and the
        // fixed tie-break order picks RLR. Check that the spec's word is *a* shortest word.
        let words = all_words(start.planar(), goal.planar(), 40.0).unwrap();
        let wl = words.iter().find(|w| w.word == *word).unwrap().length();
        assert_close!(wl, p.shortest_length, 1e-9, "case {c}");
        if ![2, 3, 6, 7].contains(&c) {
            assert_eq!(p.shortest_word, *word, "case {c}");
        }
        assert_close!(p.required_length, *h, 1e-3, "case {c}");
        assert_eq!(p.regime, *regime, "case {c}");
        assert_close!(p.ground_length, delta.max(*h), 1e-3, "case {c}");
        verify_airplane(&q, &p).unwrap();
        // the fixed-wing view: √(Lh² + Δz²)
        let fw = p.fixed_wing(15.0).unwrap();
        let dz = goal.z - start.z;
        assert_close!(fw.length_3d, p.ground_length.hypot(dz), 1e-9);
        assert_close!(fw.duration, fw.length_3d / 15.0, 1e-12);
        assert_close!(fw.flight_path_angle.tan() * p.ground_length, dz, 1e-9);
        if *regime == High {
            assert_close!(p.helix_radius.unwrap(), *r_paper, 1e-3, "case {c}");
            q.helix = HelixStyle::Owen;
            let p = airplane::plan(&q).unwrap();
            assert_eq!(p.method, Method::HelixOwen, "case {c}");
            assert_eq!(p.helix_turns, *k, "case {c}");
            assert_close!(p.helix_radius.unwrap(), *r_owen, 1e-3, "case {c}");
        }
    }
}

// ---------------------------------------------------------------------------------------------
// Random airplane queries.

fn random_request(rng: &mut SmallRng) -> airplane::Request {
    let rho = 10f64.powf(rng.gen_range(-1.0..2.0));
    let v = rng.gen_range(5.0..40.0);
    let w = rng.gen_range(0.5..10.0);
    let a = rho * [0.5, 1.0, 2.0, 4.0, 8.0][rng.gen_range(0..5)];
    let s = rand_pose(rng, a);
    let g = rand_pose(rng, a);
    let delta = shortest(s, g, rho).unwrap().length();
    // required horizontal length spread over the low, medium and high ranges
    let hreq = rng.gen_range(0.0..(delta + 3.0 * PI * rho));
    let sink = if rng.gen_bool(0.3) { Some(rng.gen_range(0.5..10.0)) } else { None };
    let up = rng.gen_bool(0.5);
    let lim = if up { w } else { sink.unwrap_or(w) };
    let dz = hreq * lim / v * if up { 1.0 } else { -1.0 };
    let z0 = rng.gen_range(-100.0..100.0);
    airplane::Request {
        start: Pose3::new(s.x, s.y, z0, s.theta),
        goal: Pose3::new(g.x, g.y, z0 + dz, g.theta),
        radius: rho,
        speed: v,
        climb_rate: w,
        sink_rate: sink,
        helix: if rng.gen_bool(0.5) { HelixStyle::Single } else { HelixStyle::Owen },
        medium: MediumMode::First,
        prefer: None,
        warm_start: None,
    }
}

fn check_random(q: &airplane::Request, p: &airplane::Plan) {
    verify_airplane(q, p).unwrap_or_else(|e| panic!("{q:?}: {e}"));
    let delta = shortest(q.start.planar(), q.goal.planar(), q.radius).unwrap().length();
    let h = (q.goal.z - q.start.z).abs() * q.speed / q.rate_limit();
    let lb = delta.max(h) / q.speed;
    match p.gap {
        None => assert!(close(p.duration, lb, 1e-9 * lb.max(q.radius / q.speed)), "{q:?}"),
        Some(g) => {
            assert_eq!(p.regime, Regime::MediumGap);
            assert!(p.duration >= g.l2 / q.speed * (1.0 - 1e-12));
            assert!(p.duration > lb);
            assert!(g.l2 <= delta + TAU * q.radius + 1e-9 * q.radius);
            // the gap law of spec §2.7: L_max < h < L₂ = min(word lengths > L_max, Δ + 2πρ)
            assert!(g.l_max < h && h < g.l2, "{q:?}: {g:?}");
            let words = all_words(q.start.planar(), q.goal.planar(), q.radius).unwrap();
            let law = words
                .iter()
                .map(|w| w.length())
                .filter(|&l| l > g.l_max + 1e-9 * q.radius)
                .fold(delta + TAU * q.radius, f64::min);
            assert!(close(g.l2, law, 1e-7 * q.radius), "{q:?}: {g:?} vs law {law}");
        }
    }
    assert!(p.climb.abs() <= q.rate_limit() * (1.0 + 1e-12));
}

#[test]
fn random_airplane_queries_1e5() {
    let mut rng = SmallRng::seed_from_u64(5);
    let mut counts = [0usize; 4];
    let mut owen = 0usize;
    for _ in 0..100_000 {
        let q = random_request(&mut rng);
        let p = airplane::plan(&q).unwrap_or_else(|e| panic!("{q:?}: {e}"));
        check_random(&q, &p);
        counts[p.regime as usize] += 1;
        if p.method == Method::HelixOwen {
            owen += 1;
        }
    }
    eprintln!("regimes low/medium/gap/high: {counts:?}, owen helices {owen}");
    assert!(counts.iter().all(|&c| c > 1000), "{counts:?}");
    // Owen's radius search fails in a few per cent of high cases (jumps of L(R)); those fall
    // back to k − 1 turns or to the single circle (and still pass the checks above).
    assert!(owen as f64 > 0.9 * counts[3] as f64 / 2.0, "{owen}");
}

#[test]
fn random_airplane_queries_smoothest() {
    let mut rng = SmallRng::seed_from_u64(6);
    for _ in 0..5_000 {
        let mut q = random_request(&mut rng);
        let fast = airplane::plan(&q).unwrap();
        q.medium = MediumMode::Smoothest;
        let p = airplane::plan(&q).unwrap();
        check_random(&q, &p);
        assert_eq!(p.regime, fast.regime);
        // the smoothest candidate bends no more than the first one found
        if p.regime == Regime::Medium {
            assert!(p.bending <= fast.bending * (1.0 + 1e-12) + 1e-15);
        }
        // the sampler hits both ends
        let s = p.sample(50);
        s.trajectory.check("airplane", f64::INFINITY).unwrap(); // coarse samples of a helix turn far
        let n = s.trajectory.t.len() - 1;
        assert_close!(s.trajectory.t[n], p.duration, 1e-12);
        assert_close!(s.z[0], q.start.z, 1e-12);
        assert_close!(s.z[n], q.goal.z, 1e-9 * q.goal.z.abs().max(1.0));
        assert!((s.trajectory.x[n] - q.goal.x).hypot(s.trajectory.y[n] - q.goal.y) <= 1e-8 * q.radius.max(1.0) * 10.0);
    }
}

#[test]
fn invariants_reversal_rotation_scaling() {
    let mut rng = SmallRng::seed_from_u64(7);
    for _ in 0..400 {
        let mut q = random_request(&mut rng);
        q.sink_rate = None;
        let p = airplane::plan(&q).unwrap();
        // reversal: rev(x,y,z,θ) = (x,y,z,θ+π), B → A
        let rev = |a: Pose3| Pose3::new(a.x, a.y, a.z, a.theta + PI);
        let mut r = q;
        r.start = rev(q.goal);
        r.goal = rev(q.start);
        let pr = airplane::plan(&r).unwrap();
        assert_close!(pr.duration, p.duration, 1e-6 * p.duration.max(1.0));
        // rigid motion: rotate by ψ about the origin, translate, shift z
        let psi: f64 = rng.gen_range(-PI..PI);
        let (sn, cs) = psi.sin_cos();
        let tf = |a: Pose3| Pose3::new(cs * a.x - sn * a.y + 3.0, sn * a.x + cs * a.y - 7.0, a.z + 11.0, a.theta + psi);
        let mut m = q;
        m.start = tf(q.start);
        m.goal = tf(q.goal);
        let pm = airplane::plan(&m).unwrap();
        assert_close!(pm.duration, p.duration, 1e-6 * p.duration.max(1.0));
        // scaling: T(ρ, v, w; q) = (ρ/v)·T(1, 1, 1; q̃)
        let rho = q.radius;
        let n = |a: Pose3| Pose3::new(a.x / rho, a.y / rho, a.z * q.speed / (q.climb_rate * rho), a.theta);
        let mut u = airplane::Request::new(n(q.start), n(q.goal), 1.0, 1.0, 1.0);
        u.helix = q.helix;
        u.medium = q.medium;
        let pu = airplane::plan(&u).unwrap();
        assert_close!(pu.duration * rho / q.speed, p.duration, 1e-6 * p.duration.max(1.0));
        // gap regime survives every transformation (same planar geometry)
        if p.regime == Regime::MediumGap || pr.regime == Regime::MediumGap {
            assert_eq!(pm.regime, p.regime);
        }
    }
}

// ---------------------------------------------------------------------------------------------
// Bad input.

fn err_msg<T: std::fmt::Debug>(r: kinolab::Result<T>) -> (ErrorKind, String) {
    let e = r.unwrap_err();
    (e.kind(), e.message().to_string())
}

#[test]
fn bad_input_messages() {
    let a = Pose::new(0.0, 0.0, 0.0);
    let b = Pose::new(1.0, 2.0, 0.5);
    assert_eq!(err_msg(shortest(a, b, -1.0)), (ErrorKind::InvalidInput, "radius must be > 0 (got -1)".into()));
    assert_eq!(err_msg(shortest(a, b, 0.0)).1, "radius must be > 0 (got 0)");
    assert_eq!(err_msg(shortest(a, b, f64::NAN)).1, "radius must be finite (got NaN)");
    assert_eq!(err_msg(shortest(Pose::new(f64::INFINITY, 0.0, 0.0), b, 1.0)).1, "start.x must be finite (got inf)");
    assert_eq!(err_msg(shortest(a, Pose::new(0.0, 0.0, f64::NAN), 1.0)).1, "goal.theta must be finite (got NaN)");
    assert!(err_msg(shortest(a, Pose::new(1e12, 0.0, 0.0), 1.0)).1.starts_with("goal.x is too large"));
    assert!(err_msg(shortest(a, Pose::new(1e8, 0.0, 0.0), 1e-3)).1.starts_with("start and goal are too far apart"));
    assert_eq!(err_msg(prescribed_length(a, b, 1.0, -2.0)).1, "length must be >= 0 (got -2)");

    let base = req(Pose3::new(3.0, 1.0, 2.0, 0.0));
    let bad = |f: &dyn Fn(&mut airplane::Request)| {
        let mut q = base;
        f(&mut q);
        err_msg(airplane::plan(&q))
    };
    assert_eq!(bad(&|q| q.climb_rate = 0.0).1, "climb rate must be > 0 (got 0)");
    assert_eq!(bad(&|q| q.climb_rate = f64::NAN).1, "climb rate must be finite (got NaN)");
    assert_eq!(bad(&|q| q.sink_rate = Some(-3.0)).1, "sink rate must be > 0 (got -3)");
    assert_eq!(bad(&|q| q.speed = -1.0).1, "speed must be > 0 (got -1)");
    assert_eq!(bad(&|q| q.speed = f64::INFINITY).1, "speed must be finite (got inf)");
    assert_eq!(bad(&|q| q.radius = -1.0).1, "radius must be > 0 (got -1)");
    assert_eq!(bad(&|q| q.goal.z = f64::NEG_INFINITY).1, "goal.z must be finite (got -inf)");
    assert!(bad(&|q| q.climb_rate = 1e-300).1.starts_with("the altitude change of 2 m needs"));
    assert!(bad(&|q| q.speed = 1e12).1.starts_with("speed is too large"));
    let (kind, _) = bad(&|q| q.start.theta = f64::NAN);
    assert_eq!(kind, ErrorKind::InvalidInput);
    // a sink rate only matters when descending
    let mut q = base;
    q.sink_rate = Some(0.01);
    assert!(airplane::plan(&q).is_ok());
    q.goal.z = -2.0;
    let p = airplane::plan(&q).unwrap();
    assert!(p.climb >= -0.01 * (1.0 + 1e-12));
    assert_eq!(p.regime, Regime::High);
    // fixed-wing airspeed
    assert_eq!(err_msg(p.fixed_wing(0.0)).1, "airspeed must be > 0 (got 0)");
}

#[test]
fn degenerate_inputs_do_not_panic() {
    let o = Pose3::new(0.0, 0.0, 0.0, 0.0);
    // identical poses
    let p = airplane::plan(&req(o)).unwrap();
    assert_eq!(p.duration, 0.0);
    assert_eq!(p.regime, Regime::Low);
    assert_eq!(p.sample(10).trajectory.x.len(), 10);
    // same planar pose, tiny altitude change: one unit circle
    let p = airplane::plan(&req(Pose3::new(0.0, 0.0, 1e-9, 0.0))).unwrap();
    assert_eq!(p.regime, Regime::MediumGap);
    assert_close!(p.ground_length, TAU, 1e-12);
    // headings differing by 2πk are the same pose
    let p = airplane::plan(&req(Pose3::new(0.0, 0.0, 0.0, 4.0 * TAU))).unwrap();
    assert_close!(p.ground_length, 0.0, 1e-9);
    // extreme but accepted sizes
    let mut rng = SmallRng::seed_from_u64(8);
    for _ in 0..300 {
        let s = 10f64.powf(rng.gen_range(-6.0..8.0));
        let mut q = airplane::Request::new(
            Pose3::new(rng.gen_range(-1.0..1.0) * s, rng.gen_range(-1.0..1.0) * s, 0.0, rng.gen_range(-10.0..10.0)),
            Pose3::new(rng.gen_range(-1.0..1.0) * s, rng.gen_range(-1.0..1.0) * s, rng.gen_range(-1.0..1.0) * s, 1.0),
            s * 10f64.powf(rng.gen_range(-2.0..1.0)),
            10f64.powf(rng.gen_range(-3.0..3.0)),
            10f64.powf(rng.gen_range(-3.0..3.0)),
        );
        q.helix = HelixStyle::Owen;
        match airplane::plan(&q) {
            Ok(p) => verify_airplane(&q, &p).unwrap(),
            Err(e) => assert_eq!(e.kind(), ErrorKind::InvalidInput, "{q:?}: {e}"),
        }
    }
    let _ = dubins::MAX_RELATIVE_SIZE;
}

#[test]
fn medium_prefer_keeps_the_previous_family() {
    // spec §4.2 case 2: the smoothest exact path is an F4 path; F1-L also reaches h exactly.
    let g = Pose3::new(4.0, 4.0, 7.0, PI / 2.0);
    let smooth = airplane::plan(&req(g)).unwrap();
    assert!(matches!(smooth.method, Method::Prescribed(dubins::Family::F4 { .. })));
    let mut q = req(g);
    q.prefer = Some("F1-L".parse().unwrap());
    let p = airplane::plan(&q).unwrap();
    verify_airplane(&q, &p).unwrap();
    assert_eq!(p.method, Method::Prescribed(dubins::Family::F1L));
    assert_close!(p.ground_length, 7.0, 1e-9);
    assert_close!(p.bending, 5.7159, 1e-4);
    assert!(p.bending > smooth.bending);
    // A preferred family without an exact candidate falls back to the smoothest one.
    q.prefer = Some(dubins::Family::Loop);
    assert_eq!(airplane::plan(&q).unwrap(), smooth);
    // Outside the medium case the preference is ignored.
    let mut lo = req(Pose3::new(4.0, 4.0, 3.0, PI / 2.0));
    lo.prefer = Some(dubins::Family::F3);
    assert_eq!(airplane::plan(&lo).unwrap().method, Method::Shortest);
    // Warm start: dragging the altitude from 7 to 7.3 in small steps keeps F1-L, each step
    // starting from the previous parameter; the result equals a cold F1-L query's length.
    let mut q = req(g);
    q.prefer = Some(dubins::Family::F1L);
    let mut prev = airplane::plan(&q).unwrap();
    assert_close!(prev.family_parameter.unwrap(), 2.0852, 1e-4);
    for i in 1..=30 {
        q.goal.z = 7.0 + 0.01 * f64::from(i);
        q.warm_start = prev.family_parameter;
        let p = airplane::plan(&q).unwrap();
        verify_airplane(&q, &p).unwrap();
        assert_eq!(p.method, Method::Prescribed(dubins::Family::F1L));
        assert_close!(p.ground_length, q.goal.z, 1e-9);
        // the parameter moves a little (continuity), not to another branch
        assert!((p.family_parameter.unwrap() - prev.family_parameter.unwrap()).abs() < 0.05);
        prev = p;
    }
    // A warm start outside the family's domain, or for a family without a solution, falls back.
    q.warm_start = Some(-5.0);
    assert_eq!(airplane::plan(&q).unwrap().method, Method::Prescribed(dubins::Family::F1L));
    q.prefer = Some(dubins::Family::Loop);
    q.warm_start = Some(1.0);
    q.goal.z = 7.0;
    assert_eq!(airplane::plan(&q).unwrap(), smooth);
    // Labels round-trip; unknown labels are explained.
    for f in ["shortest", "F1-L", "F1-R", "F2-L", "F2-R", "F3", "F4-LRL+", "F4-RLR-", "loop"] {
        assert_eq!(f.parse::<dubins::Family>().unwrap().label(), f);
    }
    let e = "F9".parse::<dubins::Family>().unwrap_err();
    assert!(e.message().starts_with("unknown family `F9`"), "{}", e.message());
}

#[test]
fn warm_start_random_matches_cold_queries() {
    // Random medium queries, then a small altitude step warm-started from the result: the same
    // regime and ground length as a cold query of the stepped request, and a verified path.
    let mut rng = SmallRng::seed_from_u64(0x6172_6d73);
    let (mut medium, mut kept) = (0, 0);
    for _ in 0..3000 {
        let mut q = random_request(&mut rng);
        q.medium = MediumMode::Smoothest;
        let p = airplane::plan(&q).unwrap();
        let Method::Prescribed(fam) = p.method else { continue };
        medium += 1;
        let step = rng.gen_range(-0.02..0.02) * q.radius * q.rate_limit() / q.speed;
        q.goal.z += step;
        let cold = airplane::plan(&q).unwrap();
        q.prefer = Some(fam);
        q.warm_start = p.family_parameter;
        let warm = airplane::plan(&q).unwrap();
        verify_airplane(&q, &warm).unwrap();
        assert_eq!(warm.regime, cold.regime, "{q:?}");
        // both are exact to the prescribed-length tolerance 1e-9·max(ℓ, ρ) (never shorter)
        let tol = 1e-9 * cold.ground_length.max(q.radius);
        assert_close!(warm.ground_length, cold.ground_length, tol);
        if warm.method == Method::Prescribed(fam) {
            kept += 1;
        }
    }
    assert!(medium > 300, "{medium} medium queries");
    // the shape survives almost every small step
    assert!(kept as f64 >= 0.95 * medium as f64, "kept the family in {kept} of {medium}");
}

#[test]
fn gap_prefers_the_loop_on_ties() {
    // Goal 2ρ straight ahead, h = 3ρ (spec §4.2 case 13, dimensional, ρ = 80 m): the loop and
    // the flat F1 family have the same length (2 + 2π)ρ; the path must be the whole loop, one
    // arc, not a pre-turn plus the rest of the loop.
    let mut q = airplane::Request::new(
        Pose3::new(0.0, 0.0, 100.0, 0.0),
        Pose3::new(160.0, 0.0, 124.0, 0.0),
        80.0,
        20.0,
        2.0,
    );
    for helix in [HelixStyle::Single, HelixStyle::Owen] {
        q.helix = helix;
        let p = airplane::plan(&q).unwrap();
        assert_eq!(p.regime, Regime::MediumGap);
        assert_eq!(p.method, Method::GapLoop);
        assert_close!(p.ground_length, (2.0 + TAU) * 80.0, 1e-9);
        assert_close!(p.segments[0].length, TAU * 80.0, 1e-9);
    }
}

#[test]
fn issue10_tiny_airspeed_and_speed_are_rejected() {
    // `airspeed: 5e-324` gave fixedWing.duration = Infinity.
    let q = airplane::Request::new(Pose3::new(0.0, 0.0, 0.0, 0.0), Pose3::new(4.0, 4.0, 3.0, std::f64::consts::FRAC_PI_2), 1.0, 1.0, 1.0);
    let p = airplane::plan(&q).unwrap();
    let (kind, msg) = err_msg(p.fixed_wing(5e-324));
    assert_eq!(kind, ErrorKind::InvalidInput);
    assert_eq!(msg, "airspeed must be at least 1e-9 m/s (got 5e-324)");
    // The smallest accepted airspeed gives finite numbers.
    let fw = p.fixed_wing(kinolab::dubins::MIN_SPEED).unwrap();
    assert!(fw.duration.is_finite() && (fw.duration - fw.length_3d / 1e-9).abs() <= 1e-6 * fw.duration);
    // The same for the horizontal speed of the request.
    let mut q2 = q;
    q2.speed = 5e-324;
    assert_eq!(err_msg(airplane::plan(&q2)).1, "speed must be at least 1e-9 m/s (got 5e-324)");
}

#[test]
fn issue10_tiny_radii_are_rejected_and_small_ones_are_exact() {
    // A radius of 5e-324 between equal or near points gave κ = ±Infinity samples and missed the
    // goal heading (the arc lengths t·ρ were denormal); it was returned anyway.
    let start = Pose::new(0.0, 0.0, 0.0);
    for goal in [Pose::new(0.0, 0.0, 2.0), Pose::new(1e-13, 0.0, -1.0), start] {
        for r in [5e-324, 1e-300, 1e-12, 9.99e-7] {
            let (kind, msg) = err_msg(shortest(start, goal, r));
            assert_eq!(kind, ErrorKind::InvalidInput);
            assert!(msg.starts_with("radius must be at least 1e-6 m (got "), "{msg}");
            assert_eq!(err_msg(all_words(start, goal, r)).0, ErrorKind::InvalidInput);
            let q = airplane::Request::new(Pose3::new(0.0, 0.0, 0.0, 0.0), Pose3::new(goal.x, goal.y, 0.0, goal.theta), r, 1.0, 1.0);
            assert!(err_msg(airplane::plan(&q)).1.starts_with("radius must be at least"));
        }
        // The smallest accepted radius: the goal is met, every sample is finite.
        let p = shortest(start, goal, dubins::MIN_RADIUS).unwrap();
        verify_dubins(&p, goal).unwrap();
        let s = p.sample_uniform(50);
        assert!(s.kappa.iter().chain(&s.theta).chain(&s.x).all(|v| v.is_finite()));
        assert!(wrap_angle(s.theta[49] - goal.theta).abs() <= 1e-9, "{}", s.theta[49]);
        assert!(s.kappa.iter().all(|k| k.abs() <= 1e6 * (1.0 + 1e-12)));
    }
}

#[test]
fn issue10_sample_counts_are_capped() {
    // 10⁶ samples took 3–12 s in wasm on a loaded machine: the cap is 10⁵.
    assert_eq!(dubins::MAX_SAMPLES, 100_000);
    let q = airplane::Request::new(Pose3::new(0.0, 0.0, 0.0, 0.0), Pose3::new(400.0, 300.0, 250.0, PI), 80.0, 20.0, 2.0);
    let p = airplane::plan(&q).unwrap();
    assert_eq!(p.sample(10_000_000).trajectory.t.len(), dubins::MAX_SAMPLES);
}

#[test]
fn the_verifier_rejects_a_wrong_end_and_accepts_whole_turns() {
    let (a, b) = (Pose::new(1.0, -2.0, 0.3), Pose::new(6.0, 4.0, -2.0));
    let p = dubins::shortest(a, b, 1.5).unwrap();
    verify_chain(a, &p.segments, b, 1.5).unwrap();
    // The goal heading given modulo 2π (twice, either way) is the same goal.
    for k in [-2.0, -1.0, 1.0, 2.0] {
        verify_chain(a, &p.segments, Pose::new(b.x, b.y, b.theta + k * std::f64::consts::TAU), 1.5).unwrap();
    }
    // Off by 1e-7 rad, or 1e-6 m, or with a radius below the minimum: rejected, by name.
    let e = verify_chain(a, &p.segments, Pose::new(b.x, b.y, b.theta + 1e-7), 1.5).unwrap_err();
    assert!(e.message().contains("heading error of 1.0"), "{}", e.message());
    let e = verify_chain(a, &p.segments, Pose::new(b.x + 1e-6, b.y, b.theta), 1.5).unwrap_err();
    assert!(e.message().contains("from the goal"), "{}", e.message());
    assert!(verify_chain(a, &p.segments, b, 1.6).unwrap_err().message().contains("below the minimum"));
}
