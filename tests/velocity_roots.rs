//! The fast allocation-free root isolation (`poly::real_roots4`) against the reference
//! implementation (`poly::real_roots_reference`) and against quartics built from known roots,
//! on 2·10⁵ random quartics including (near-)double and quadruple roots.

use kinolab::velocity::poly;
use rand::rngs::SmallRng;
use rand::{Rng, SeedableRng};

/// Ascending coefficients of `lead · Π (x − r_i) · (x² − 2 re x + re² + im²)^k`.
fn from_roots(lead: f64, real: &[f64], complex: &[(f64, f64)]) -> Vec<f64> {
    let mut c = vec![lead];
    let mul = |c: &[f64], f: &[f64]| {
        let mut o = vec![0.0; c.len() + f.len() - 1];
        for (i, a) in c.iter().enumerate() {
            for (j, b) in f.iter().enumerate() {
                o[i + j] += a * b;
            }
        }
        o
    };
    for &r in real {
        c = mul(&c, &[-r, 1.0]);
    }
    for &(re, im) in complex {
        c = mul(&c, &[re * re + im * im, -2.0 * re, 1.0]);
    }
    c
}

fn fast(c: &[f64], lo: f64, hi: f64) -> Vec<f64> {
    let (r, n) = poly::real_roots4(c, lo, hi);
    assert!(n <= 8, "{c:?}");
    r[..n].to_vec()
}

/// Attainable accuracy of a computed root with `k` other roots within 1e-2 (a near-multiple
/// root of multiplicity m = k + 1 is determined only to about (rounding level)^(1/m)).
fn cluster_tol(k: usize) -> f64 {
    [1e-9, 1e-6, 1e-4, 1e-3][k.min(3)]
}

/// `|p(x)| <= 1e-10 Σ|c_i||x|^i`: `x` is a root up to rounding (backward error).
fn backward_ok(c: &[f64], x: f64) -> bool {
    let mag: f64 = c.iter().enumerate().map(|(m, cm)| cm.abs() * x.abs().powi(m as i32)).sum();
    poly::eval(c, x).0.abs() <= 1e-10 * mag
}

/// Every root of `a` has a root of `b` within the attainable accuracy (relative to 1 + |x|):
/// 1e-9 for well-separated roots, looser in clusters, and for ill-conditioned roots (both
/// values with a rounding-level backward error) within 1e-4.
fn covered(c: &[f64], a: &[f64], b: &[f64]) -> bool {
    a.iter().all(|&x| {
        let k = a.iter().filter(|&&y| y != x && (x - y).abs() < 1e-2).count();
        b.iter().any(|&y| {
            let d = (x - y).abs() / (1.0 + x.abs());
            d <= cluster_tol(k) || (d <= 1e-4 && backward_ok(c, x) && backward_ok(c, y))
        })
    })
}

#[test]
fn fast_isolation_matches_the_reference_on_random_quartics() {
    let mut rng = SmallRng::seed_from_u64(0x5eed4);
    let mut count_diff = 0;
    for i in 0..100_000 {
        let scale = 10f64.powi(rng.gen_range(-3..=3));
        let mut c: Vec<f64> = (0..5).map(|_| rng.gen_range(-1.0..1.0) * scale).collect();
        if i % 7 == 0 {
            c[rng.gen_range(0..4)] = 0.0;
        }
        let (lo, hi) = if i % 2 == 0 { (0.0, poly::cauchy_bound(&c)) } else { (-poly::cauchy_bound(&c), poly::cauchy_bound(&c)) };
        let r = poly::real_roots_reference(&c, lo, hi);
        let f = fast(&c, lo, hi);
        // Same roots (both directions); sorted ascending, inside [lo, hi].
        assert!(covered(&c, &r, &f) && covered(&c, &f, &r), "coeffs {c:?}: reference {r:?}, fast {f:?}");
        assert!(f.windows(2).all(|w| w[0] < w[1]) && f.iter().all(|&x| x >= lo && x <= hi), "{c:?}: {f:?}");
        if r.len() != f.len() {
            count_diff += 1;
        }
        // Every simple root with a clear sign change is accurate to rounding.
        for &x in &f {
            let (p, dp) = poly::eval(&c, x);
            let mag: f64 = c.iter().enumerate().map(|(k, ck)| ck.abs() * x.abs().powi(k as i32)).sum();
            assert!(p.abs() <= 1e-12 * mag || (p / dp).abs() <= 1e-9 * (1.0 + x.abs()), "{c:?}: root {x} has p = {p}");
        }
    }
    // Counts can differ only where a touching root sits at the dedup threshold.
    assert!(count_diff <= 10, "{count_diff} root-count differences");
}

#[test]
fn fast_isolation_finds_known_roots_including_near_double_ones() {
    let mut rng = SmallRng::seed_from_u64(0xd0b1e);
    for i in 0..100_000 {
        let lead = rng.gen_range(0.1..10.0) * if rng.gen_bool(0.5) { 1.0 } else { -1.0 };
        let r = |rng: &mut SmallRng| rng.gen_range(-5.0..5.0);
        let (real, complex): (Vec<f64>, Vec<(f64, f64)>) = match i % 6 {
            0 => ((0..4).map(|_| r(&mut rng)).collect(), vec![]),
            1 => ((0..2).map(|_| r(&mut rng)).collect(), vec![(r(&mut rng), rng.gen_range(0.01..3.0))]),
            2 => (vec![], vec![(r(&mut rng), rng.gen_range(0.01..3.0)), (r(&mut rng), rng.gen_range(0.01..3.0))]),
            3 => {
                // Near-double root: x0 and x0 + δ, δ down to 1e-6.
                let x0 = r(&mut rng);
                let d = 10f64.powf(rng.gen_range(-6.0..-1.0));
                (vec![x0, x0 + d, r(&mut rng), r(&mut rng)], vec![])
            }
            4 => {
                // Exact double root plus two simple ones.
                let x0 = r(&mut rng);
                (vec![x0, x0, r(&mut rng), r(&mut rng)], vec![])
            }
            _ => {
                // Near-double complex pair (tiny imaginary part) next to simple roots.
                let im = 10f64.powf(rng.gen_range(-7.0..-2.0));
                (vec![r(&mut rng), r(&mut rng)], vec![(r(&mut rng), im)])
            }
        };
        let c = from_roots(lead, &real, &complex);
        let (lo, hi) = (-6.0, 6.0);
        let f = fast(&c, lo, hi);
        let reference = poly::real_roots_reference(&c, lo, hi);
        assert!(covered(&c, &reference, &f) && covered(&c, &f, &reference), "{c:?}: reference {reference:?}, fast {f:?}");
        // Every true real root is found: simple well-separated ones to 1e-9, clustered ones
        // (near-multiple roots) to their attainable accuracy.
        assert_every_root_found(i, &c, lead, &real, &complex, &f);
        // No invented roots: each found root is near a true real root (or a near-real pair).
        for &y in &f {
            let cnt = real.iter().filter(|&&x| (x - y).abs() < 1e-2).count()
                + 2 * complex.iter().filter(|&&(re, im)| (y - re).abs() < 1e-2 && im < 1e-2).count();
            let t = cluster_tol(cnt.saturating_sub(1)).max(1e-4);
            let near_real = real.iter().any(|&x| (x - y).abs() <= t * (1.0 + x.abs()));
            let near_pair = complex.iter().any(|&(re, im)| im < 1e-3 && (re - y).abs() <= 1e-3);
            // Or a tiny backward error: |p(y)| (factored form, accurate) at rounding level of
            // Σ|c_i||y|^i, as inside a tight cluster of roots.
            let py = lead.abs()
                * real.iter().map(|&x| (y - x).abs()).product::<f64>()
                * complex.iter().map(|&(re, im)| (y - re).powi(2) + im * im).product::<f64>();
            let mag: f64 = c.iter().enumerate().map(|(m, cm)| cm.abs() * y.abs().powi(m as i32)).sum();
            let backward = py <= 1e-12 * mag;
            assert!(near_real || near_pair || backward, "case {i}: spurious root {y} of {real:?}+{complex:?}");
        }
    }
}

#[test]
fn fast_isolation_edge_cases() {
    // Quadruple root (x-1)^4, degenerate inputs, linear/quadratic, out-of-range roots.
    let f = fast(&[1.0, -4.0, 6.0, -4.0, 1.0], -10.0, 10.0);
    assert!(!f.is_empty() && f.iter().all(|x| (x - 1.0).abs() < 1e-3), "{f:?}");
    assert_eq!(fast(&[0.0, 0.0, 0.0], -1.0, 1.0), Vec::<f64>::new());
    assert_eq!(fast(&[1.0, f64::NAN, 1.0], -1.0, 1.0), Vec::<f64>::new());
    assert_eq!(fast(&[-2.0, 1.0], -1.0, 1.0), Vec::<f64>::new());
    assert_eq!(fast(&[-0.5, 1.0], -1.0, 1.0), vec![0.5]);
    let q = fast(&[-2.0, 0.0, 1.0, 0.0, 0.0], -10.0, 10.0);
    assert_eq!(q.len(), 2);
    assert!((q[0] + 2f64.sqrt()).abs() < 1e-15 && (q[1] - 2f64.sqrt()).abs() < 1e-15, "{q:?}");
    assert_eq!(poly::real_roots4(&[1.0; 6], -1.0, 1.0).1, usize::MAX);
    // Fujiwara's bound really bounds the roots and is below Cauchy's for large coefficients.
    let c = from_roots(1.0, &[100.0, -3.0, 0.5, 7.0], &[]);
    assert!(poly::fujiwara_bound(&c) >= 100.0 && poly::fujiwara_bound(&c) < poly::cauchy_bound(&c), "{}", poly::fujiwara_bound(&c));
    assert_eq!(fast(&c, 0.0, poly::fujiwara_bound(&c)).len(), 3);
}

#[test]
fn exclusion_test_never_hides_a_root() {
    // `poly::excludes` may only say "no root" where the isolation finds none (touching roots
    // included), on random and on root-built polynomials of degree 2..4 and random intervals;
    // and it does rule out the easy cases (it is a shortcut, not a no-op).
    let mut rng = SmallRng::seed_from_u64(0xe8c1);
    let mut excluded = 0;
    for i in 0..100_000 {
        let r = |rng: &mut SmallRng| rng.gen_range(-5.0..5.0);
        let c: Vec<f64> = match i % 3 {
            0 => (0..rng.gen_range(3..=5)).map(|_| r(&mut rng)).collect(),
            1 => from_roots(rng.gen_range(0.1..10.0), &[r(&mut rng), r(&mut rng)], &[(r(&mut rng), 10f64.powf(rng.gen_range(-7.0..0.5)))]),
            _ => {
                let x0 = r(&mut rng);
                from_roots(-1.0, &[x0, x0 + 10f64.powf(rng.gen_range(-9.0..-1.0)), r(&mut rng)], &[])
            }
        };
        let (a, b) = (r(&mut rng), r(&mut rng));
        let (lo, hi) = (a.min(b), a.max(b));
        if poly::excludes(&c, lo, hi) {
            excluded += 1;
            assert!(fast(&c, lo, hi).is_empty(), "{c:?} on [{lo}, {hi}]: {:?}", fast(&c, lo, hi));
            assert!(poly::real_roots_reference(&c, lo, hi).is_empty(), "{c:?} on [{lo}, {hi}]");
        }
    }
    assert!(excluded > 20_000, "{excluded}");
    // A root at an end of the interval is never excluded; a root just outside can be.
    assert!(!poly::excludes(&[-1.0, 0.0, 1.0], 1.0, 2.0) && !poly::excludes(&[-1.0, 0.0, 1.0], -3.0, -1.0));
    assert!(poly::excludes(&[-1.0, 0.0, 1.0], 1.001, 2.0) && poly::excludes(&[-1.0, 0.0, 1.0], -0.999, 0.999));
}

#[test]
fn closed_form_quartic_finds_the_roots_the_isolation_finds() {
    // `poly::quartic_roots` (Ferrari + Newton) on random quartics (against the isolation, where
    // its roots are separated) and on root-built ones (against the true roots: near-double real
    // roots, near-real complex pairs, double roots): every root is found to its attainable
    // accuracy, every closed-form root is a root up to rounding, and near-multiple roots are
    // declined (left to the isolation).
    let mut rng = SmallRng::seed_from_u64(0xfe77a);
    // Declined per kind: generic ones rarely, exact double roots always, near-real pairs
    // (imaginary part log-uniform in [1e-7, 3]) where the pair is a touching root.
    let mut declined = [0; 5];
    for i in 0..100_000 {
        let r = |rng: &mut SmallRng| rng.gen_range(-5.0..5.0);
        let lead = rng.gen_range(0.1..10.0) * if rng.gen_bool(0.5) { 1.0 } else { -1.0 };
        let (real, complex): (Vec<f64>, Vec<(f64, f64)>) = match i % 5 {
            0 => (vec![], vec![]),
            1 => ((0..4).map(|_| r(&mut rng)).collect(), vec![]),
            2 => {
                let x0 = r(&mut rng);
                let d = 10f64.powf(rng.gen_range(-6.0..-1.0));
                (vec![x0, x0 + d, r(&mut rng), r(&mut rng)], vec![])
            }
            3 => (vec![r(&mut rng), r(&mut rng)], vec![(r(&mut rng), 10f64.powf(rng.gen_range(-7.0..0.5)))]),
            _ => {
                let x0 = r(&mut rng);
                (vec![x0, x0, r(&mut rng), r(&mut rng)], vec![])
            }
        };
        let c: Vec<f64> = if i % 5 == 0 { (0..4).map(|_| r(&mut rng)).chain([lead]).collect() } else { from_roots(lead, &real, &complex) };
        let c5: [f64; 5] = c.as_slice().try_into().unwrap();
        let Some((cr, n)) = poly::quartic_roots(&c5) else {
            declined[i % 5] += 1;
            continue;
        };
        let closed = cr[..n].to_vec();
        assert!(closed.windows(2).all(|w| w[0] <= w[1]), "{c:?}: {closed:?}");
        for &y in &closed {
            let mag: f64 = c.iter().enumerate().map(|(m, cm)| cm.abs() * y.abs().powi(m as i32)).sum();
            let (p, dp) = poly::eval(&c, y);
            assert!(p.abs() <= 1e-12 * mag || (p / dp).abs() <= 1e-9 * (1.0 + y.abs()), "case {i}: {c:?}: closed-form root {y} has p = {p:e}, p' = {dp:e}");
        }
        if i % 5 == 0 {
            let b = poly::fujiwara_bound(&c);
            let iso = fast(&c, -b, b);
            if iso.windows(2).all(|w| w[1] - w[0] > 1e-2) {
                assert!(covered(&c, &iso, &closed) && covered(&c, &closed, &iso), "case {i}: {c:?}: isolation {iso:?}, closed form {closed:?}");
            }
            continue;
        }
        assert_every_root_found(i, &c, lead, &real, &complex, &closed);
    }
    assert!(declined[0] < 200 && declined[1] < 200 && declined[3] < 10_000, "declined {declined:?}");
    assert!(declined[4] > 19_000, "exact double roots are declined: {declined:?}");
    // Degenerate inputs: no closed form.
    assert!(poly::quartic_roots(&[1.0, 0.0, 0.0, 0.0, 0.0]).is_none());
    assert!(poly::quartic_roots(&[1.0, f64::NAN, 0.0, 0.0, 1.0]).is_none());
    let (q, n) = poly::quartic_roots(&from_roots(1.0, &[1.0, 2.0, 3.0, 4.0], &[]).try_into().unwrap()).unwrap();
    assert_eq!(n, 4);
    for (a, b) in q.iter().zip([1.0, 2.0, 3.0, 4.0]) {
        assert!((a - b).abs() < 1e-13, "{q:?}");
    }
}

/// Every true real root of `c` (= `lead` · Π over `real` and the `complex` pairs) is in
/// `found`: simple well-separated ones to their forward error bound (rounding level ·
/// Σ|c_i||x|^i / |p'(x)|, with p'(x) from the factored form, exact), clustered ones (near-multiple
/// roots) to their attainable accuracy.
fn assert_every_root_found(i: usize, c: &[f64], lead: f64, real: &[f64], complex: &[(f64, f64)], found: &[f64]) {
    for (k, &x) in real.iter().enumerate() {
        let near = real.iter().enumerate().filter(|&(m, &y)| m != k && (x - y).abs() < 1e-2).count()
            + 2 * complex.iter().filter(|&&(re, im)| (x - re).abs() < 1e-2 && im < 1e-2).count();
        let mag: f64 = c.iter().enumerate().map(|(m, cm)| cm.abs() * x.abs().powi(m as i32)).sum();
        let dp = lead.abs()
            * real.iter().enumerate().filter(|&(m, _)| m != k).map(|(_, &y)| (x - y).abs()).product::<f64>()
            * complex.iter().map(|&(re, im)| (x - re).powi(2) + im * im).product::<f64>();
        let tol = cluster_tol(near).max(1e3 * f64::EPSILON * mag / dp / (1.0 + x.abs()));
        assert!(found.iter().any(|y| (x - y).abs() <= tol * (1.0 + x.abs())), "case {i}: root {x} of {real:?}+{complex:?} missed: {found:?}");
    }
}

/// The hot path's cube root agrees with `f64::cbrt` to one unit in the last place over 60
/// binades of both signs, and exactly on the special values.
#[test]
fn cbrt_within_one_ulp_of_std() {
    let mut state: u64 = 0x9e37_79b9_7f4a_7c15;
    let mut worst = 0u64;
    for i in 0..200_000 {
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        let m = 1.0 + (state >> 11) as f64 / (1u64 << 53) as f64;
        let x = m * 2f64.powi((state % 121) as i32 - 60) * if i % 2 == 0 { 1.0 } else { -1.0 };
        let (a, b) = (poly::cbrt(x), x.cbrt());
        worst = worst.max(a.to_bits().abs_diff(b.to_bits()));
    }
    assert!(worst <= 1, "largest difference {worst} ulp");
    assert_eq!(poly::cbrt(27.0), 3.0);
    assert_eq!(poly::cbrt(-8.0), -2.0);
    for x in [0.0, -0.0, f64::INFINITY, f64::NEG_INFINITY, 5e-324] {
        assert_eq!(poly::cbrt(x).to_bits(), x.cbrt().to_bits(), "{x}");
    }
    assert!(poly::cbrt(f64::NAN).is_nan());
}
