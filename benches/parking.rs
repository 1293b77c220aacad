//! Benchmarks of the parking planner: one objective evaluation, a warm-started re-plan after a
//! small drag, and the full cold search per preset.

use std::hint::black_box;
use std::time::Duration;

use criterion::{criterion_group, criterion_main, Criterion};
use kinolab::parking::{self, evaluate, presets, scenes, search::Context, Car, Scene};

fn bench_evaluation(c: &mut Criterion) {
    let p = presets::thesis_garage();
    let r = &p.request;
    let m = parking::plan(r).unwrap();
    let scene = Scene::new(&r.obstacles, r.bounds).unwrap();
    let s = evaluate::Sampling { eps: r.eps, min_n: 16, max_n: 400, buffer: 0.5 * r.verify_eps };
    let mut ctx = Context::new(&r.car, &scene, r.start, r.goal, r.weights, s);
    let z = m.z.clone();
    c.bench_function("parking/objective (thesis garage, 2 paths)", |b| b.iter(|| ctx.penalised(&m.pattern, black_box(&z)).0));
}

/// The presets and the three-point turn between kerbs 8 m apart.
fn cases() -> Vec<(String, parking::Request)> {
    let mut v: Vec<(String, parking::Request)> = presets::all().into_iter().map(|p| (p.id.to_string(), p.request)).collect();
    if let Ok(r) = scenes::build(&Car::midsize(), scenes::Family::ThreePointTurn { street: 8.0 }, 0.0) {
        v.push(("three-point-turn-8m".to_string(), r));
    }
    v
}

fn bench_warm(c: &mut Criterion) {
    let mut g = c.benchmark_group("parking/warm re-plan after a 0.2 m drag");
    g.sample_size(20).measurement_time(Duration::from_secs(4));
    for (id, request) in cases() {
        let m = parking::plan(&request).unwrap();
        let mut r = request.clone();
        r.start.x += 0.2;
        r.warm_start = Some(m.warm_start());
        g.bench_function(&id, |b| b.iter(|| parking::plan(black_box(&r)).map(|m| m.cost)));
    }
    g.finish();
}

fn bench_cold(c: &mut Criterion) {
    let mut g = c.benchmark_group("parking/cold search");
    g.sample_size(10).measurement_time(Duration::from_secs(8));
    for (id, request) in cases() {
        g.bench_function(&id, |b| b.iter(|| parking::plan(black_box(&request)).map(|m| m.cost)));
    }
    g.finish();
}

criterion_group!(benches, bench_evaluation, bench_warm, bench_cold);
criterion_main!(benches);
