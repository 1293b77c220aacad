//! Benchmarks of the AGV path inversion: the whole inversion of the thesis example (rear
//! spline, forward-path table, exact speed plan) and the sampling a page redraw needs.

use std::hint::black_box;

use criterion::{criterion_group, criterion_main, Criterion};
use kinolab::agv::{self, Request};

fn bench_invert(c: &mut Criterion) {
    let req = Request::thesis_example();
    c.bench_function("agv/invert/thesis", |bn| bn.iter(|| agv::plan(black_box(&req)).map(|i| i.tf())));
    let inv = agv::plan(&req).unwrap();
    c.bench_function("agv/sample-time/400", |bn| bn.iter(|| inv.sample(black_box(400)).map(|s| s.delta[200])));
    c.bench_function("agv/sample-paths/2x200", |bn| {
        bn.iter(|| {
            let r = inv.rear_samples(black_box(200)).unwrap();
            let f = inv.forward_samples(black_box(200)).unwrap();
            r.path.x[100] + f.x[100]
        })
    });
    c.bench_function("agv/steering-extremes", |bn| bn.iter(|| black_box(&inv).steering_extremes().1.delta));
    // What the page calls on every drag: invert + 400 time samples + 2 × 200 path samples.
    c.bench_function("agv/page-call", |bn| {
        bn.iter(|| {
            let inv = agv::plan(black_box(&req)).unwrap();
            let s = inv.sample(400).unwrap();
            let r = inv.rear_samples(200).unwrap();
            let f = inv.forward_samples(200).unwrap();
            let e = inv.steering_extremes();
            s.delta[10] + r.path.x[1] + f.x[1] + e.0.delta
        })
    });
}

criterion_group!(benches, bench_invert);
criterion_main!(benches);
