//! Benchmarks of the η-spline core: building one spline and sampling it uniformly in arc
//! length (the work the η³ demo does on every pointer move).

use std::hint::black_box;

use criterion::{criterion_group, criterion_main, Criterion};
use kinolab::eta::{EndpointData, EtaSpline};

fn bench_eta(c: &mut Criterion) {
    let a = EndpointData::new(1.0, 2.0, 0.3, 0.1, -0.05, 0.0);
    let b = EndpointData::new(8.0, 5.0, 1.2, -0.2, 0.02, 0.0);
    let eta3 = [6.0, 7.0, 1.0, -2.0, 3.0, -4.0];
    c.bench_function("eta3/build", |bn| {
        bn.iter(|| EtaSpline::eta3(black_box(a), black_box(b), black_box(&eta3)).map(|s| s.min_speed()))
    });
    c.bench_function("eta3/build+1000 samples", |bn| {
        bn.iter(|| {
            let sp = EtaSpline::eta3(black_box(a), black_box(b), black_box(&eta3)).unwrap();
            sp.sample(1000).map(|s| s.path.len())
        })
    });
    let a4 = EndpointData::new(0.0, 0.0, 2.356, 0.1, -0.02, 0.01);
    let b4 = EndpointData::new(-12.0, 14.0, 1.2, -0.05, 0.01, -0.02);
    let eta4 = [15.0, 15.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0];
    c.bench_function("eta4/build+1000 samples", |bn| {
        bn.iter(|| {
            let sp = EtaSpline::eta4(black_box(a4), black_box(b4), black_box(&eta4)).unwrap();
            sp.sample(1000).map(|s| s.path.len())
        })
    });
}

criterion_group!(benches, bench_eta);
criterion_main!(benches);
