//! Benchmarks of the velocity planners: the jerk-only MTVP, the exact bounded solver, and one
//! LP of the teaching mode at N = 200 (plus the whole fixed-N search, for scale).

use std::hint::black_box;

use criterion::{criterion_group, criterion_main, Criterion};
use kinolab::velocity::{self, bounded, jerk_only, lp, Problem, Request};

fn bench_jerk_only(c: &mut Criterion) {
    // Thesis Example 1 and the E5 counter-example (both quartics have feasible roots).
    c.bench_function("velocity/jerk-only/example1", |b| {
        b.iter(|| jerk_only::solve(black_box(3.25), black_box(0.0), 0.0, 2.25, 1.5, 0.5).map(|p| p.tf))
    });
    c.bench_function("velocity/jerk-only/e5-counterexample", |b| {
        b.iter(|| jerk_only::solve(black_box(0.1), black_box(3.0), -1.5, -2.5, -1.0, 0.25).map(|p| p.tf))
    });
}

fn bench_bounded(c: &mut Criterion) {
    // Thesis Ch. 1 Ex. 1 (7-piece S-curve with a cruise), Ex. 2 (acceleration plateau), the AGV.
    let cases = [
        ("ex1-cruise", (2.0, 0.0, 0.0, 0.0, 0.0, 0.5, 0.5, 0.65, -0.65)),
        ("ex2-plateau", (2.0, 0.0, 0.0, 1.0, 0.25, 0.5, 0.6, 1.5, -1.5)),
        ("agv", (19.117523, 1.0, -1.0, 3.0, 0.0, 0.5, 1.0, 3.0, 0.0)),
    ];
    for (name, (sf, v0, a0, vf, af, jm, am, vm, vmin)) in cases {
        c.bench_function(&format!("velocity/bounded/{name}"), |b| {
            b.iter(|| bounded::solve(black_box(sf), black_box(v0), a0, vf, af, jm, am, vm, vmin).map(|p| p.tf))
        });
    }
    // Through the public entry point (validation + profile construction).
    let req = Request::bounded(2.0, 0.0, 0.0, 0.0, 0.0, 0.5, 0.5, 0.65, -0.65);
    c.bench_function("velocity/plan/exact-bounded", |b| b.iter(|| velocity::plan(black_box(&req)).map(|p| p.tf)));
}

fn bench_lp(c: &mut Criterion) {
    let mut g = c.benchmark_group("velocity/lp");
    g.sample_size(20);
    let p = Problem::from_request(&Request::bounded(2.0, 0.0, 0.0, 0.0, 0.0, 0.5, 0.5, 0.65, -0.65)).unwrap();
    let n = p.normalized();
    // One feasibility ε-LP with N = 200 steps just above the optimum (feasible).
    let ts = 5.3772 / p.time_scale() / 200.0;
    g.bench_function("one-lp-n200", |b| b.iter(|| lp::feasibility_lp(black_box(&n), 200, black_box(ts), false).0.feasible));
    // The whole fixed-N search (gallop + bisection, ~20-30 LPs).
    let o = lp::LpOptions { steps: 200, ..lp::LpOptions::default() };
    g.bench_function("search-n200-ex1", |b| b.iter(|| lp::solve_problem(black_box(&p), &o).map(|r| r.tf)));
    g.finish();
}

criterion_group!(benches, bench_jerk_only, bench_bounded, bench_lp);
criterion_main!(benches);
