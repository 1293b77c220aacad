//! Truck and trailer: η⁴ build + 1000 samples, inversion, evaluation, open-loop check, and
//! each thesis optimisation from the naive start, and the (2.86) problem among an obstacle
//! (`cargo bench --bench trailer`).

use criterion::{criterion_group, criterion_main, Criterion};
use kinolab::trailer::{
    invert, optimize, plan_in, simulate, BodyDims, Direction, Request, Settings, ThesisProblem, TrailerScene, OPT_GRID,
    REPORT_GRID,
};
use std::hint::black_box;
use std::time::Duration;

fn eta4(c: &mut Criterion) {
    let problem = ThesisProblem::P284.problem();
    let p = ThesisProblem::P284.reported();
    c.bench_function("eta4 build + 1000 samples (thesis (2.84) optimum)", |b| {
        b.iter(|| {
            let sp = problem.spline(black_box(&p)).unwrap();
            black_box(sp.sample(1000).unwrap());
        })
    });
    let sp = problem.spline(&p).unwrap();
    c.bench_function("trailer inversion, 1000 samples", |b| {
        b.iter(|| black_box(invert(&sp, &problem.truck, Direction::Forward, 1000).unwrap()))
    });
    c.bench_function("trailer evaluate (4001-point δ_max)", |b| b.iter(|| black_box(problem.evaluate(&p, REPORT_GRID).unwrap())));
    c.bench_function("trailer evaluate (401-point δ_max)", |b| b.iter(|| black_box(problem.evaluate(&p, OPT_GRID).unwrap())));
    c.bench_function("trailer open-loop RK4 check (2000 steps)", |b| {
        b.iter(|| black_box(simulate(&sp, &problem.truck, Direction::Forward, 20.0, 0.01).unwrap()))
    });
}

fn optimisations(c: &mut Criterion) {
    let mut g = c.benchmark_group("thesis optimisation from the naive start");
    g.sample_size(10).measurement_time(Duration::from_secs(8));
    for p in ThesisProblem::ALL {
        let problem = p.problem();
        let settings = Settings::for_params(problem.params);
        g.bench_function(p.name(), |b| b.iter(|| black_box(optimize(&problem, None, settings).unwrap())));
    }
    g.finish();
}

/// The thesis (2.86) problem with a 2 m box on its optimum's path halfway along it.
fn obstacles(c: &mut Criterion) {
    let problem = ThesisProblem::P286.problem();
    let block = vec![vec![[7.97, 5.87], [9.97, 5.87], [9.97, 7.87], [7.97, 7.87]]];
    let scene = TrailerScene::new(&block, BodyDims::default_for(&problem.truck), &problem.truck, 0.1).unwrap();
    let params = Some(ThesisProblem::P286.reported());
    c.bench_function("trailer evaluate + dense collision check (1 obstacle)", |b| {
        b.iter(|| black_box(plan_in(&Request { problem, optimize: false, params, samples: 300, settings: None }, Some(&scene)).unwrap()))
    });
    let mut g = c.benchmark_group("trailer optimisation among obstacles");
    g.sample_size(10).measurement_time(Duration::from_secs(8));
    g.bench_function("(2.86) with a box on the thesis path (3 starts)", |b| {
        b.iter(|| black_box(plan_in(&Request { problem, optimize: true, params: None, samples: 300, settings: None }, Some(&scene)).unwrap()))
    });
    g.finish();
}

criterion_group!(benches, eta4, optimisations, obstacles);
criterion_main!(benches);
