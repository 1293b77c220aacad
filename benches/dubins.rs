//! Benchmarks of the Dubins core: the shortest Dubins path and airplane queries per regime.

use std::f64::consts::PI;
use std::hint::black_box;

use criterion::{criterion_group, criterion_main, Criterion};
use kinolab::dubins::{airplane, shortest, HelixStyle, MediumMode, Pose3};
use kinolab::geometry::Pose;

fn bench_shortest(c: &mut Criterion) {
    let a = Pose::new(0.0, 0.0, 0.3);
    let b = Pose::new(4.0, -2.5, 2.0);
    c.bench_function("dubins/shortest", |bn| {
        bn.iter(|| shortest(black_box(a), black_box(b), black_box(1.0)).map(|p| p.length()))
    });
}

fn req(goal: Pose3, helix: HelixStyle, medium: MediumMode) -> airplane::Request {
    let mut r = airplane::Request::new(Pose3::new(0.0, 0.0, 0.0, 0.0), goal, 1.0, 1.0, 1.0);
    r.helix = helix;
    r.medium = medium;
    r
}

fn bench_airplane(c: &mut Criterion) {
    use HelixStyle::*;
    use MediumMode::*;
    // spec §4.2 cases: 1 (low), 2 (medium), 13 (medium-gap), 7 (high)
    let cases = [
        ("low", req(Pose3::new(4.0, 4.0, 3.0, PI / 2.0), Single, Smoothest)),
        ("medium-smoothest", req(Pose3::new(4.0, 4.0, 7.0, PI / 2.0), Single, Smoothest)),
        ("medium-first", req(Pose3::new(4.0, 4.0, 7.0, PI / 2.0), Single, First)),
        ("medium-gap", req(Pose3::new(2.0, 0.0, 3.0, 0.0), Single, Smoothest)),
        ("high-single", req(Pose3::new(0.0, 3.0, 30.0, PI), Single, Smoothest)),
        ("high-owen", req(Pose3::new(0.0, 3.0, 30.0, PI), Owen, Smoothest)),
    ];
    // A drag step in the medium case: prefer the previous family, start at its parameter.
    let prev = airplane::plan(&cases[1].1).unwrap();
    let mut warm = req(Pose3::new(4.0, 4.0, 7.01, PI / 2.0), Single, Smoothest);
    if let kinolab::dubins::Method::Prescribed(f) = prev.method {
        warm.prefer = Some(f);
    }
    warm.warm_start = prev.family_parameter;
    let cases: Vec<_> = cases.into_iter().chain([("medium-warm-start", warm)]).collect();
    for (name, r) in cases {
        c.bench_function(&format!("dubins/airplane/{name}"), |bn| {
            bn.iter(|| airplane::plan(black_box(&r)).map(|p| p.duration))
        });
    }
}

criterion_group!(benches, bench_shortest, bench_airplane);
criterion_main!(benches);
