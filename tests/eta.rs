//! η³ / η⁴ splines: the spec's regression vectors (ch2 §2.6), endpoint interpolation on random
//! data, the special cases of §3 and input validation.

use kinolab::eta::{presets, EndpointData, EtaOrder, EtaSpline};
use kinolab::geometry::{unit, wrap_angle, DVec2};
use kinolab::{ErrorKind, Path};
use rand::rngs::SmallRng;
use rand::{Rng, SeedableRng};
use std::f64::consts::PI;

fn close(a: f64, b: f64, tol: f64) -> bool {
    (a - b).abs() <= tol * b.abs().max(1.0)
}

#[track_caller]
fn assert_close(what: &str, got: f64, want: f64, tol: f64) {
    assert!(close(got, want, tol), "{what}: got {got:.15}, want {want:.15} (tol {tol:e})");
}

#[track_caller]
fn assert_angle(what: &str, got: f64, want: f64, tol: f64) {
    assert!(wrap_angle(got - want).abs() <= tol, "{what}: got {got}, want {want}");
}

struct Sample {
    u: f64,
    x: f64,
    y: f64,
    theta: f64,
    kappa: f64,
    dkappa: f64,
    ddkappa: Option<f64>,
    speed: Option<f64>,
}

fn check_golden(sp: &EtaSpline, alpha: &[f64], beta: &[f64], samples: &[Sample], length: f64) {
    let c = sp.coefficients();
    assert_eq!(c.len(), alpha.len());
    for k in 0..alpha.len() {
        assert_close(&format!("alpha[{k}]"), c[k].x, alpha[k], 1e-9);
        assert_close(&format!("beta[{k}]"), c[k].y, beta[k], 1e-9);
    }
    for s in samples {
        let p = sp.at_u(s.u);
        assert_close(&format!("x({})", s.u), p.x, s.x, 1e-9);
        assert_close(&format!("y({})", s.u), p.y, s.y, 1e-9);
        assert_angle(&format!("theta({})", s.u), p.theta, s.theta, 1e-9);
        assert_close(&format!("kappa({})", s.u), p.kappa, s.kappa, 1e-8);
        assert_close(&format!("dkappa({})", s.u), p.dkappa, s.dkappa, 1e-8);
        if let Some(dd) = s.ddkappa {
            assert_close(&format!("ddkappa({})", s.u), p.ddkappa, dd, 1e-8);
        }
        if let Some(v) = s.speed {
            assert_close(&format!("|p'|({})", s.u), p.speed, v, 1e-9);
        }
    }
    assert_close("length", sp.length(), length, 1e-10);
}

#[test]
fn golden_g1_eta3_general() {
    let a = EndpointData::new(1.0, 2.0, 0.3, 0.1, -0.05, 0.0);
    let b = EndpointData::new(8.0, 5.0, 1.2, -0.2, 0.02, 0.0);
    let sp = EtaSpline::eta3(a, b, &[6.0, 7.0, 1.0, -2.0, 3.0, -4.0]).unwrap();
    check_golden(
        &sp,
        &[1.0, 5.73201893475364, -0.0542681274276082, 0.920948554554812, 112.806170886375, -293.396198654739, 257.032813179415, -76.0414847729308],
        &[2.0, 1.77312123996804, 1.86736578375676, -1.28524463035774, -55.6974057214783, 150.679974815967, -134.62658390643, 40.2887724185748],
        &[
            Sample { u: 0.25, x: 2.656243124416, y: 2.439080359117, theta: 0.1399440913819, kappa: -0.1319333892719, dkappa: 0.1110460314259, ddkappa: None, speed: Some(8.658297106807) },
            Sample { u: 0.5, x: 5.271379083417, y: 2.631623503517, theta: 0.09815622770099, kappa: 0.08984792104734, dkappa: 0.1037258358841, ddkappa: None, speed: Some(11.01487025417) },
            Sample { u: 0.75, x: 7.321303439641, y: 3.389341028284, theta: 0.8524378258905, kappa: 0.652129316194, dkappa: -0.09522490045567, ddkappa: None, speed: Some(7.046224102615) },
        ],
        8.337140595373,
    );
}

#[test]
fn golden_g2_simplified_eta3_parking() {
    let a = EndpointData::new(7.0, -6.0, 3.0 * PI / 4.0 + PI, 0.0, 0.1, 0.0);
    let b = EndpointData::new(12.0, -8.0, PI / 2.0, 0.15, -0.3, 0.0);
    let sp = EtaSpline::eta3(a, b, &[5.0, 4.0]).unwrap();
    // The simplified spline is the full one with η3…η6 = 0.
    let full = EtaSpline::eta3(a, b, &[5.0, 4.0, 0.0, 0.0, 0.0, 0.0]).unwrap();
    assert_eq!(sp.coefficients(), full.coefficients());
    check_golden(
        &sp,
        &[7.0, 3.53553390593274, 0.0, 1.47313912747197, 89.1967653714574, -225.662139468195, 191.628222876534, -55.1715218132006],
        &[-6.0, -3.53553390593274, 0.0, 1.47313912747197, -65.1818783912331, 173.739808997859, -154.613335896309, 46.1178000681446],
        &[
            Sample { u: 0.25, x: 8.078369788654, y: -6.980747197184, theta: -0.6707559204633, kappa: 0.08380959060402, dkappa: -0.03959281317219, ddkappa: None, speed: None },
            Sample { u: 0.5, x: 10.03792878952, y: -8.283660990649, theta: -0.4970683093715, kappa: 0.1006638728139, dkappa: 0.06751694804197, ddkappa: None, speed: None },
            Sample { u: 0.75, x: 11.68605904669, y: -8.786721307867, theta: 0.3006890835836, kappa: 2.14540499181, dkappa: 6.571363925019, ddkappa: None, speed: None },
        ],
        6.48390847124,
    );
    // The thesis' printed simplified coefficient list (spec §2.2), evaluated directly.
    let (xa, ya, ta, ka, dka) = (a.x, a.y, a.theta, a.kappa, a.dkappa);
    let (xb, yb, tb, kb, dkb) = (b.x, b.y, b.theta, b.kappa, b.dkappa);
    let (ea, eb) = (5.0_f64, 4.0_f64);
    let (dx, dy) = (xb - xa, yb - ya);
    let (ca, sa, cb, sb) = (ta.cos(), ta.sin(), tb.cos(), tb.sin());
    let alpha7 = -20.0 * dx + 10.0 * ea * ca - (2.0 * ka + ea * dka / 6.0) * ea * ea * sa + 10.0 * eb * cb
        + (2.0 * kb - eb * dkb / 6.0) * eb * eb * sb;
    let beta4 = 35.0 * dy - 20.0 * ea * sa - (5.0 * ka + 2.0 / 3.0 * ea * dka) * ea * ea * ca - 15.0 * eb * sb
        + (2.5 * kb - eb * dkb / 6.0) * eb * eb * cb;
    let c = sp.coefficients();
    assert_close("thesis alpha7", c[7].x, alpha7, 1e-12);
    assert_close("thesis beta4", c[4].y, beta4, 1e-12);
}

#[test]
fn golden_g3_eta4_thesis_optimum() {
    let dk = ((PI / 12.0).tan() / 3.0 + (PI / 4.0).sin() / 4.0) / (4.0 * (PI / 4.0).cos().powi(3));
    assert_close("kappa-dot_A", dk, 0.188156230327, 1e-11);
    let a = EndpointData::new(18.0, 3.0, 3.0 * PI / 4.0, -0.25, dk, -0.0353);
    let b = EndpointData::new(0.0, 0.0, PI, 0.0, 0.0, -0.0825);
    let sp = EtaSpline::eta4(a, b, &[30.33, 17.31, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]).unwrap();
    check_golden(
        &sp,
        &[18.0, -21.446548673388, 81.3092276579822, -618.684999295033, 2048.81674256877, -3607.01328431056, 3641.44945513557, -2106.6715137683, 642.791878079716, -78.5509573947548],
        &[3.0, 21.446548673388, 81.3092276579822, -618.684999295033, 2048.81674256877, -5380.26518713009, 9107.76361499425, -8665.58930213687, 4229.23780774473, -827.034453077129],
        &[
            Sample { u: 0.25, x: 13.30390623492, y: 8.281583627638, theta: 2.716620944394, kappa: 0.2489325789036, dkappa: 0.08624440924332, ddkappa: Some(0.0218928735885), speed: None },
            Sample { u: 0.5, x: 8.397051412031, y: 6.14676423372, theta: -2.211485937962, kappa: 0.0586045768448, dkappa: -0.03615420206709, ddkappa: Some(0.0129825648213), speed: None },
            Sample { u: 0.75, x: 4.287918922814, y: 0.883302517112, theta: -2.517989981429, kappa: -0.199968377277, dkappa: -0.06664734895542, ddkappa: Some(0.02154759379435), speed: None },
        ],
        24.19977336496,
    );
    // Headings along the samples are unwrapped: θ(0.5) ≡ 4.0717 continuing from 3π/4.
    let s = sp.sample(201).unwrap();
    assert!(s.path.theta.windows(2).all(|w| (w[1] - w[0]).abs() < 0.2));
    assert!((sp.at_u(0.5).theta - 4.0717).abs() < 1e-4);
}

#[test]
fn golden_g4_eta4_general() {
    let a = EndpointData::new(1.0, 2.0, 0.3, 0.1, -0.05, 0.02);
    let b = EndpointData::new(8.0, 5.0, 1.2, -0.2, 0.02, -0.01);
    let sp = EtaSpline::eta4(a, b, &[6.0, 7.0, 1.0, -2.0, 3.0, -4.0, 5.0, -6.0]).unwrap();
    check_golden(
        &sp,
        &[1.0, 5.73201893475364, -0.0542681274276082, 0.920948554554812, -0.127373633022948, 434.165779447125, -1523.87965403406, 2030.6594934503, -1216.24474461649, 275.827800024273],
        &[2.0, 1.77312123996804, 1.86736578375676, -1.28524463035774, 1.11673586196034, -223.142607494405, 792.522329500671, -1066.36388977488, 643.078205489908, -146.566015976617],
        &[Sample { u: 0.5, x: 5.36895859706, y: 2.567291994123, theta: 0.04208051521976, kappa: 0.08645160506706, dkappa: 0.1147265653902, ddkappa: Some(0.09611356132176), speed: None }],
        8.505728709107,
    );
}

fn random_end(rng: &mut SmallRng, large_kappa: bool) -> EndpointData {
    let ks = if large_kappa { 50.0 } else { 1.0 };
    EndpointData::new(
        rng.gen_range(-10.0..10.0),
        rng.gen_range(-10.0..10.0),
        rng.gen_range(-PI..PI),
        rng.gen_range(-ks..ks),
        rng.gen_range(-2.5 * ks..2.5 * ks),
        rng.gen_range(-3.0..3.0),
    )
}

/// Random η: η1, η2 from 10⁻³ to 10³ chord lengths (log-uniform); the higher η at each end
/// scaled like that end's speed to the power of their derivative order (η3 ~ η1², η5 ~ η1³…),
/// which is how they scale for any fixed curve shape.
fn random_eta(rng: &mut SmallRng, order: EtaOrder, chord: f64) -> Vec<f64> {
    let d = chord.max(0.1);
    let v = [d * 10f64.powf(rng.gen_range(-3.0..3.0)), d * 10f64.powf(rng.gen_range(-3.0..3.0))];
    let mut eta = v.to_vec();
    for i in 2..order.eta_len() {
        let k = (i / 2 + 1) as i32; // derivative order: 2,2,3,3,4,4
        eta.push(rng.gen_range(-1.0..1.0) * v[i % 2].powi(k) / d.powi(k - 1) * 10f64.powf(rng.gen_range(-1.0..1.0)));
    }
    eta
}

fn check_endpoints(sp: &EtaSpline, a: &EndpointData, b: &EndpointData, ctx: &str) {
    let g4 = sp.order() == EtaOrder::Eta4;
    for (u, e) in [(0.0, a), (1.0, b)] {
        let p = sp.at_u(u);
        assert!(close(p.x, e.x, 1e-12) && close(p.y, e.y, 1e-12), "{ctx}: position at u={u}");
        assert!(wrap_angle(p.theta - e.theta).abs() <= 1e-9, "{ctx}: heading at u={u}: {} vs {}", p.theta, e.theta);
        assert!(close(p.kappa, e.kappa, 1e-9), "{ctx}: kappa at u={u}: {} vs {}", p.kappa, e.kappa);
        assert!(close(p.dkappa, e.dkappa, 1e-9), "{ctx}: dkappa at u={u}: {} vs {}", p.dkappa, e.dkappa);
        if g4 {
            assert!(close(p.ddkappa, e.ddkappa, 1e-7), "{ctx}: ddkappa at u={u}: {} vs {}", p.ddkappa, e.ddkappa);
        }
    }
}

#[test]
fn g3_interpolation_on_random_data_including_extreme_eta_and_large_kappa() {
    let mut rng = SmallRng::seed_from_u64(7);
    for case in 0..4000 {
        let large = case % 4 == 3;
        let a = random_end(&mut rng, large);
        let b = random_end(&mut rng, large);
        let eta = random_eta(&mut rng, EtaOrder::Eta3, a.position().distance(b.position()));
        let sp = EtaSpline::eta3(a, b, &eta).unwrap();
        check_endpoints(&sp, &a, &b, &format!("eta3 case {case} {a:?} {b:?} {eta:?}"));
        // η semantics: |p′(0)| = η1, |p′(1)| = η2, ⟨p″(0), τA⟩ = η3, ⟨p‴(1), τB⟩ = η6.
        let d0 = sp.derivatives(0.0);
        let d1 = sp.derivatives(1.0);
        let (ta, tb) = (unit(a.theta), unit(b.theta));
        assert!(close(d0[1].length(), eta[0], 1e-12));
        assert!(close(d1[1].length(), eta[1], 1e-12));
        assert!(close(d0[2].dot(ta), eta[2], 1e-9 * (1.0 + eta[0] * eta[0])));
        assert!(close(d1[3].dot(tb), eta[5], 1e-9 * (1.0 + eta[1].powi(3))));
    }
}

#[test]
fn two_sided_taylor_evaluation_equals_the_bernstein_form() {
    // The spline is evaluated from its endpoint Taylor expansions (exact endpoint data at any η
    // scale); in the interior that must be the same curve as de Casteljau on the Bernstein
    // control points, for all derivatives used (p … p⁗), on η³ and η⁴ splines.
    let mut rng = SmallRng::seed_from_u64(11);
    for case in 0..1000 {
        let order = if case % 2 == 0 { EtaOrder::Eta3 } else { EtaOrder::Eta4 };
        let a = random_end(&mut rng, false);
        let b = random_end(&mut rng, false);
        let chord = a.position().distance(b.position());
        let eta: Vec<f64> = (0..order.eta_len())
            .map(|i| if i < 2 { chord * rng.gen_range(0.3..3.0) } else { rng.gen_range(-1.0..1.0) * chord.powi(1 + i as i32 / 2) })
            .collect();
        let sp = EtaSpline::new(order, a, b, &eta).unwrap();
        let scale = sp.bezier().polygon_length();
        for &u in &[0.0, 0.07, 0.31, 0.5, 0.5000001, 0.74, 0.93, 1.0] {
            let t = sp.derivatives(u);
            let d = sp.bezier().eval(u, 4);
            for k in 0..=4 {
                let err = (t[k] - d[k]).length();
                // the k-th derivative of a degree-n curve is up to n!/(n−k)! times the polygon scale
                let tol = 1e-11 * scale * (1..=k).map(|j| (order.degree() + 1 - j) as f64).product::<f64>();
                assert!(err <= tol, "case {case} u {u} derivative {k}: |Δ| = {err:e} > {tol:e}");
            }
        }
    }
}

#[test]
fn g4_interpolation_on_random_data() {
    let mut rng = SmallRng::seed_from_u64(11);
    for case in 0..2000 {
        let a = random_end(&mut rng, false);
        let b = random_end(&mut rng, false);
        let chord = a.position().distance(b.position());
        let eta = random_eta(&mut rng, EtaOrder::Eta4, chord);
        let sp = EtaSpline::eta4(a, b, &eta).unwrap();
        check_endpoints(&sp, &a, &b, &format!("eta4 case {case}"));
    }
}

#[test]
fn straight_line_for_any_eta() {
    let mut rng = SmallRng::seed_from_u64(3);
    for _ in 0..200 {
        let pa = DVec2::new(rng.gen_range(-5.0..5.0), rng.gen_range(-5.0..5.0));
        let pb = DVec2::new(rng.gen_range(-5.0..5.0), rng.gen_range(-5.0..5.0));
        let th = (pb - pa).y.atan2((pb - pa).x);
        let a = EndpointData::pose(pa.x, pa.y, th);
        let b = EndpointData::pose(pb.x, pb.y, th);
        let d = pa.distance(pb);
        let eta: Vec<f64> = (0..6).map(|i| if i < 2 { d * rng.gen_range(0.2..3.0) } else { d * rng.gen_range(-3.0..3.0) }).collect();
        let sp = EtaSpline::eta3(a, b, &eta).unwrap();
        let n = unit(th).perp();
        for i in 0..=50 {
            let p = sp.at_u(i as f64 / 50.0);
            let lateral = (DVec2::new(p.x, p.y) - pa).dot(n);
            assert!(lateral.abs() < 1e-9 * (1.0 + d), "lateral deviation {lateral}");
        }
    }
    // With the natural η = (d, d, 0, 0, 0, 0) the segment is traversed monotonically and its
    // length is the chord.
    let a = EndpointData::pose(1.0, 1.0, PI / 6.0);
    let b = EndpointData::pose(1.0 + 8.0 * (PI / 6.0).cos(), 1.0 + 8.0 * (PI / 6.0).sin(), PI / 6.0);
    let sp = EtaSpline::eta3(a, b, &presets::chord(EtaOrder::Eta3, &a, &b)).unwrap();
    assert_close("segment length", sp.length(), 8.0, 1e-12);
    let s = sp.sample(9).unwrap();
    for i in 0..9 {
        assert_close("x along segment", s.path.x[i], 1.0 + i as f64 * (PI / 6.0).cos(), 1e-9);
        assert!(s.path.kappa[i].abs() < 1e-9);
    }
}

/// An arc of radius 5 and swept angle φ, approximated with the arc-length-consistent η.
fn circle_errors(order: EtaOrder, phi: f64) -> (f64, f64, f64) {
    let r = 5.0;
    let k = 1.0 / r;
    let a = EndpointData::new(r, 0.0, PI / 2.0, k, 0.0, 0.0);
    let b = EndpointData::new(r * phi.cos(), r * phi.sin(), PI / 2.0 + phi, k, 0.0, 0.0);
    let sp = EtaSpline::new(order, a, b, &presets::arc_length_consistent(order, r * phi, &a, &b)).unwrap();
    let (mut radial, mut curv) = (0.0_f64, 0.0_f64);
    for i in 0..=2000 {
        let p = sp.at_u(i as f64 / 2000.0);
        radial = radial.max((DVec2::new(p.x, p.y).length() - r).abs());
        curv = curv.max((p.kappa - k).abs());
    }
    (radial, curv, sp.length())
}

#[test]
fn circle_arc_recipe_matches_spec_table() {
    // Spec §3.5 table: max radial error and max |κ − 1/R|.
    let (r, c, len) = circle_errors(EtaOrder::Eta3, PI / 4.0);
    assert!(r < 7.5e-8 && c < 1.5e-7, "π/4 η³: {r:e} {c:e}");
    assert_close("π/4 length", len, 3.92699, 2e-6);
    let (r, c, len) = circle_errors(EtaOrder::Eta3, PI / 2.0);
    assert!(r < 1.9e-5 && c < 9.5e-6, "π/2 η³: {r:e} {c:e}");
    assert!(r > 1.0e-5, "the table's error is real: {r:e}");
    assert_close("π/2 length", len, 7.85397, 2e-6);
    let (r, _, _) = circle_errors(EtaOrder::Eta4, PI / 2.0);
    assert!(r < 2e-7, "π/2 η⁴: {r:e}");
    let (r, c, len) = circle_errors(EtaOrder::Eta3, PI);
    assert!(r < 4.2e-3 && c < 5.1e-4, "π η³: {r:e} {c:e}");
    assert_close("π length", len, 15.7032, 1e-5);
}

#[test]
fn symmetry_about_the_chord_midpoint() {
    let mut rng = SmallRng::seed_from_u64(5);
    for _ in 0..300 {
        let th = rng.gen_range(-PI..PI);
        let (k, dk) = (rng.gen_range(-1.0..1.0), rng.gen_range(-2.0..2.0));
        let a = EndpointData::new(rng.gen_range(-5.0..5.0), rng.gen_range(-5.0..5.0), th, k, dk, 0.0);
        let b = EndpointData::new(rng.gen_range(-5.0..5.0), rng.gen_range(-5.0..5.0), th, -k, dk, 0.0);
        let (v, w, z) = (rng.gen_range(1.0..10.0), rng.gen_range(-10.0..10.0), rng.gen_range(-10.0..10.0));
        let sp = EtaSpline::eta3(a, b, &[v, v, w, -w, z, z]).unwrap();
        for i in 0..=20 {
            let u = i as f64 / 20.0;
            let (p, q) = (sp.at_u(u), sp.at_u(1.0 - u));
            assert!((p.x + q.x - a.x - b.x).abs() < 1e-10 && (p.y + q.y - a.y - b.y).abs() < 1e-10);
        }
    }
}

#[test]
fn reversal_identity() {
    let mut rng = SmallRng::seed_from_u64(9);
    for _ in 0..300 {
        let a = random_end(&mut rng, false);
        let b = random_end(&mut rng, false);
        let e: Vec<f64> = (0..6).map(|i| if i < 2 { rng.gen_range(1.0..15.0) } else { rng.gen_range(-10.0..10.0) }).collect();
        let fwd = EtaSpline::eta3(a, b, &e).unwrap();
        let ra = EndpointData::new(b.x, b.y, b.theta + PI, -b.kappa, b.dkappa, 0.0);
        let rb = EndpointData::new(a.x, a.y, a.theta + PI, -a.kappa, a.dkappa, 0.0);
        let rev = EtaSpline::eta3(ra, rb, &[e[1], e[0], -e[3], -e[2], e[5], e[4]]).unwrap();
        for i in 0..=20 {
            let u = i as f64 / 20.0;
            let (p, q) = (fwd.at_u(1.0 - u), rev.at_u(u));
            assert!((p.x - q.x).abs() < 1e-9 && (p.y - q.y).abs() < 1e-9);
            assert!((p.kappa + q.kappa).abs() < 1e-8 * (1.0 + p.kappa.abs()));
        }
        assert_close("reversed length", rev.length(), fwd.length(), 1e-11);
    }
}

#[test]
fn sampling_is_uniform_in_arc_length() {
    let a = EndpointData::new(1.0, 2.0, 0.3, 0.1, -0.05, 0.0);
    let b = EndpointData::new(8.0, 5.0, 1.2, -0.2, 0.02, 0.0);
    let sp = EtaSpline::eta3(a, b, &[6.0, 7.0, 1.0, -2.0, 3.0, -4.0]).unwrap();
    // Independent arc length: a polyline of 200 000 points.
    let n = 200_000;
    let mut cum = vec![0.0; n + 1];
    let mut prev = sp.at_u(0.0);
    for i in 1..=n {
        let p = sp.at_u(i as f64 / n as f64);
        cum[i] = cum[i - 1] + (p.x - prev.x).hypot(p.y - prev.y);
        prev = p;
    }
    assert_close("length vs polyline", sp.length(), cum[n], 1e-9);
    let samples = sp.sample(200).unwrap();
    assert_eq!(samples.path.len(), 200);
    assert_eq!(samples.path.s[199], sp.length());
    for i in 0..200 {
        let u = samples.u[i];
        let k = ((u * n as f64).round() as usize).min(n);
        // s at the nearest polyline vertex, corrected to first order.
        let s_poly = cum[k] + (u - k as f64 / n as f64) * sp.at_u(u).speed;
        assert!((s_poly - samples.path.s[i]).abs() < 1e-8, "sample {i}: {s_poly} vs {}", samples.path.s[i]);
        assert!((sp.s_at(u) - samples.path.s[i]).abs() < 1e-11);
    }
    // The last sample is the end pose, the first the start pose.
    assert_eq!((samples.path.x[0], samples.path.y[0]), (a.x, a.y));
    assert!((samples.path.x[199] - b.x).abs() < 1e-12 && (samples.path.y[199] - b.y).abs() < 1e-12);
    assert_close("end heading", samples.path.theta[199], b.theta, 1e-9);
    // point_at agrees with the sampled points.
    let p = sp.point_at(samples.path.s[77]);
    assert!((p.x - samples.path.x[77]).abs() < 1e-12 && (p.kappa - samples.path.kappa[77]).abs() < 1e-9);
}

#[test]
fn an_irregular_spline_is_flagged_but_stays_finite() {
    // A straight segment with η pulling backwards: the parametric speed vanishes twice.
    let a = EndpointData::pose(0.0, 0.0, 0.0);
    let b = EndpointData::pose(1.0, 0.0, 0.0);
    let mut found = false;
    for &w in &[-30.0, -40.0, -60.0, -80.0] {
        let sp = EtaSpline::eta3(a, b, &[1.0, 1.0, w, -w, 0.0, 0.0]).unwrap();
        let s = sp.sample(500).unwrap();
        assert!(s.path.kappa.iter().chain(&s.path.dkappa).chain(&s.path.theta).all(|v| v.is_finite()));
        found |= sp.min_speed() < 1e-3 * sp.length() || !sp.is_regular();
    }
    assert!(found, "a backtracking segment must come near zero speed");
    let good = EtaSpline::eta3(a, b, &[1.0, 1.0, 0.0, 0.0, 0.0, 0.0]).unwrap();
    assert!(good.is_regular());
}

#[test]
fn bad_input_gives_clear_errors() {
    let a = EndpointData::pose(0.0, 0.0, 0.0);
    let b = EndpointData::pose(5.0, 1.0, 0.5);
    let msg = |r: kinolab::Result<EtaSpline>| r.unwrap_err().to_string();
    assert_eq!(msg(EtaSpline::eta3(a, b, &[0.0, 1.0, 0.0, 0.0, 0.0, 0.0])), "η1 must be > 0 (got 0)");
    assert_eq!(msg(EtaSpline::eta3(a, b, &[1.0, -2.0])), "η2 must be > 0 (got -2)");
    assert_eq!(msg(EtaSpline::eta3(a, b, &[1.0, 1.0, f64::NAN, 0.0, 0.0, 0.0])), "η3 must be finite (got NaN)");
    assert_eq!(
        msg(EtaSpline::eta3(a, b, &[1.0, 1.0, 0.0])),
        "an η³ spline takes 6 η parameters (or just η1, η2), got 3"
    );
    let mut bad = a;
    bad.x = f64::INFINITY;
    assert_eq!(msg(EtaSpline::eta3(bad, b, &[1.0, 1.0])), "start.x must be finite (got inf)");
    let mut bad = b;
    bad.kappa = f64::NEG_INFINITY;
    assert_eq!(msg(EtaSpline::eta4(a, bad, &[1.0, 1.0])), "end.kappa must be finite (got -inf)");
    let e = EtaSpline::eta3(a, b, &[1e200, 1e200, 0.0, 0.0, 1e200, 0.0]).unwrap_err();
    assert_eq!(e.kind(), ErrorKind::InvalidInput);
    assert!(e.to_string().contains("too large"), "{e}");
    let sp = EtaSpline::eta3(a, b, &[5.0, 5.0]).unwrap();
    assert_eq!(sp.sample(1).unwrap_err().to_string(), "samples must be between 2 and 100000 (got 1)");
    assert!(sp.sample(2_000_000).is_err());
    // Huge but representable values still give a finite result.
    let big = EtaSpline::eta3(EndpointData::pose(-1e6, 0.0, 0.0), EndpointData::pose(1e6, 1e6, 1.0), &[1e6, 1e6]).unwrap();
    assert!(big.length().is_finite() && big.sample(10).unwrap().path.kappa.iter().all(|k| k.is_finite()));
}

/// Issue #10 repros: inputs whose cost used to explode (12–20 s, 1.5–2.2 GB in Chromium: the
/// arc-length table split every panel to full depth because |p′| overflowed) now give a clear
/// error or a verified result, with the table's work bounded.
#[test]
fn huge_coordinates_and_eta_are_rejected_or_bounded() {
    use kinolab::numeric::arclength::MAX_PANELS;
    let g1 = (EndpointData::new(1.0, 2.0, 0.3, 0.1, -0.05, 0.0), EndpointData::new(8.0, 5.0, 1.2, -0.2, 0.02, 0.0));
    let readme = (EndpointData::pose(0.0, 0.0, 0.0), EndpointData::new(12.0, 5.0, 0.6, -0.1, 0.0, 0.0));
    let eta4 = (EndpointData::new(18.0, 3.0, 2.356, -0.25, 0.0, 0.0), EndpointData::pose(0.0, 0.0, PI));
    let mut cases: Vec<(EtaOrder, EndpointData, EndpointData, Vec<f64>)> = Vec::new();
    for y in [-4e153, 4e153, -1e150, -1e40, 1e31] {
        for eta in [vec![13.0, 13.0], vec![1e153, 1e153], vec![13.0, 4e153], vec![1e40, 1e40, 0.0, 0.0, 0.0, 0.0]] {
            let mut b = readme.1;
            b.y = y;
            cases.push((EtaOrder::Eta3, readme.0, b, eta));
        }
    }
    for eta2 in [3.8e39, 1e34, 1e50, 1e100] {
        cases.push((EtaOrder::Eta4, eta4.0, eta4.1, vec![30.33, eta2]));
        cases.push((EtaOrder::Eta4, eta4.1, eta4.0, vec![eta2, 30.33]));
        cases.push((EtaOrder::Eta4, g1.0, g1.1, vec![6.0, eta2, 1.0, -2.0, 3.0, -4.0, 5.0, -6.0]));
    }
    for (order, a, b, eta) in cases {
        let ctx = format!("{order:?} {a:?} {b:?} {eta:?}");
        match EtaSpline::new(order, a, b, &eta) {
            Ok(sp) => {
                assert!(sp.arc_length_panels() <= MAX_PANELS + 200, "{ctx}: {} panels", sp.arc_length_panels());
                assert!(sp.length().is_finite(), "{ctx}");
                check_endpoints(&sp, &sp.start().clone(), &sp.end().clone(), &ctx);
            }
            Err(e) => {
                assert!(matches!(e.kind(), ErrorKind::InvalidInput | ErrorKind::Numerical), "{ctx}: {e}");
                assert!(e.to_string().len() < 300, "{ctx}: {e}");
            }
        }
    }
    // The two: rejected as too large, naming the limit.
    let mut b = readme.1;
    b.y = -4e153;
    let e = EtaSpline::eta3(readme.0, b, &[1e153, 1e153]).unwrap_err();
    assert_eq!(e.kind(), ErrorKind::InvalidInput);
    assert!(e.to_string().starts_with("end.y is too large in magnitude"), "{e}");
    let e = EtaSpline::eta4(eta4.1, eta4.0, &[3.8e39, 30.33]).unwrap_err();
    assert_eq!(e.kind(), ErrorKind::InvalidInput);
    assert!(e.to_string().contains("too large to represent"), "{e}");
    // The η of the README example with η2 = 3.8e39 is rejected too (the curve is 10³⁸ m long).
    assert!(EtaSpline::eta4(eta4.0, eta4.1, &[30.33, 3.8e39]).is_err());
}

/// Issue #10 repro: η = 5e-324 made p′ at that end a denormal vector, whose direction is not
/// the end heading; the spline was returned (flagged irregular) with wrong end headings. Now
/// every returned spline reproduces its end data, or the call is a `numerical` error.
#[test]
fn denormal_eta_never_gives_wrong_end_data() {
    let ends = [
        (EndpointData::pose(0.0, 0.0, 0.0), EndpointData::new(12.0, 5.0, 0.6, -0.1, 0.0, 0.0)),
        (EndpointData::new(1.0, 2.0, 0.3, 0.1, -0.05, 0.02), EndpointData::new(8.0, 5.0, 1.2, -0.2, 0.02, -0.01)),
        (EndpointData::new(18.0, 3.0, 2.356, -0.25, 0.0, 0.0), EndpointData::pose(0.0, 0.0, PI)),
    ];
    let mut rejected = 0;
    for order in [EtaOrder::Eta3, EtaOrder::Eta4] {
        for (a, b) in ends {
            for eta in [[5e-324, 13.0], [13.0, 5e-324], [5e-324, 5e-324], [1e-300, 13.0], [1e-160, 1e-160], [1e-9, 13.0]] {
                let ctx = format!("{order:?} {a:?} {b:?} {eta:?}");
                match EtaSpline::new(order, a, b, &eta) {
                    Ok(sp) => {
                        let mut want = (a, b);
                        if order == EtaOrder::Eta3 {
                            want.0.ddkappa = 0.0;
                            want.1.ddkappa = 0.0;
                        }
                        check_endpoints(&sp, &want.0, &want.1, &ctx);
                        let s = sp.sample(50).unwrap();
                        assert_angle(&ctx, s.path.theta[0], a.theta, 1e-8);
                        assert_angle(&ctx, s.path.theta[49], b.theta, 1e-8);
                    }
                    Err(e) => {
                        assert_eq!(e.kind(), ErrorKind::Numerical, "{ctx}: {e}");
                        assert!(e.to_string().contains("cannot reproduce its"), "{ctx}: {e}");
                        rejected += 1;
                    }
                }
            }
        }
    }
    assert!(rejected >= 6, "the denormal cases with a heading off the axes must be rejected ({rejected})");
    // The README pose with η1 = 5e-324: the start heading 0 is exact, κ = 0 too; it is returned.
    let sp = EtaSpline::eta3(ends[0].0, ends[0].1, &[5e-324, 13.0]).unwrap();
    assert!(!sp.is_regular());
    let e = EtaSpline::eta3(ends[0].0, ends[0].1, &[13.0, 5e-324]).unwrap_err();
    assert_eq!(e.to_string(), "the η³ spline cannot reproduce its end heading in floating point (off by 1.85e-1): η2 = 5e-324 is too extreme for this geometry; change η");
}
