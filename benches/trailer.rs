//! Truck and trailer: η⁴ build + 1000 samples, inversion, evaluation, open-loop check, and
//! each thesis optimisation from the naive start (`cargo bench --bench trailer`).

use criterion::{criterion_group, criterion_main, Criterion};
use kinolab::trailer::{invert, optimize, simulate, Direction, Settings, ThesisProblem, OPT_GRID, REPORT_GRID};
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

criterion_group!(benches, eta4, optimisations);
criterion_main!(benches);
