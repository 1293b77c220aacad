//! Benchmarks of the race line (spec seed001 §5): the full OCP by SCP on the thesis ellipse
//! and flower (linear bicycle, 1 lap, ds 2 m; the point mass, ds 4 m) and the live pair
//! minimum-curvature line + forward–backward profile the page runs on every drag.

use std::hint::black_box;

use criterion::{criterion_group, criterion_main, Criterion};
use kinolab::raceline::{self, Method, Request, Shape, Vehicle};

fn bench_raceline(c: &mut Criterion) {
    let mut g = c.benchmark_group("raceline");
    g.sample_size(10);
    for (name, shape) in [("ellipse", Shape::thesis_ellipse()), ("flower", Shape::Flower)] {
        let mc = Request { shape: shape.clone(), method: Method::MinCurvature, ..Request::default() };
        g.bench_function(format!("min-curvature+fb/{name}/ds2"), |b| b.iter(|| raceline::plan(black_box(&mc)).map(|p| p.time)));
        let fb = Request { shape: shape.clone(), method: Method::Centerline, ..Request::default() };
        g.bench_function(format!("centerline+fb/{name}/ds2"), |b| b.iter(|| raceline::plan(black_box(&fb)).map(|p| p.time)));
    }
    let ocp = Request::default();
    g.bench_function("ocp/bicycle/ellipse/ds2", |b| b.iter(|| raceline::plan(black_box(&ocp)).map(|p| p.time)));
    let ocp1 = Request { ds: 1.0, ..Request::default() };
    g.bench_function("ocp/bicycle/ellipse/ds1", |b| b.iter(|| raceline::plan(black_box(&ocp1)).map(|p| p.time)));
    let pm = Request { vehicle: Vehicle::PointMass, ds: 4.0, ..Request::default() };
    g.bench_function("ocp/point-mass/ellipse/ds4", |b| b.iter(|| raceline::plan(black_box(&pm)).map(|p| p.time)));
    let fl = Request { shape: Shape::Flower, ..Request::default() };
    g.bench_function("ocp/bicycle/flower/ds2", |b| b.iter(|| raceline::plan(black_box(&fl)).map(|p| p.time)));
    g.finish();
}

criterion_group!(benches, bench_raceline);
criterion_main!(benches);
