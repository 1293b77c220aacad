//! Benchmarks of trajectory tracking by replanning: a 40 s unicycle run (8000 RK4 steps at
//! dt = 5 ms) on the §6.4 spline at the thesis's noise level, for each method (what the page
//! re-simulates on every control-point drag), and the trailer pushing with Method B.

use std::hint::black_box;

use criterion::{criterion_group, criterion_main, Criterion};
use kinolab::tracking::{simulate, Method, Model, Noise, Request};

fn bench_runs(c: &mut Criterion) {
    let noise = Noise::Uniform { amplitude: [0.5, 0.5, 0.5, 0.0], hold: 0.1, seed: 1 };
    for (name, method) in [
        ("convex", Method::Convex),
        ("iterative", Method::Iterative),
        ("samson", Method::Samson),
        ("feedforward", Method::Feedforward),
    ] {
        let req = Request { method, noise: noise.clone(), samples: Some(2001), ..Request::default() };
        c.bench_function(&format!("tracking/unicycle-40s/{name}"), |b| {
            b.iter(|| simulate(black_box(&req)).map(|r| r.stats.max_error))
        });
    }
    let req = Request {
        model: Model::Trailer { hitch: 1.0, direction: -1.0 },
        method: Method::Iterative,
        noise: Noise::Uniform { amplitude: [0.2; 4], hold: 0.1, seed: 1 },
        samples: Some(2001),
        ..Request::default()
    };
    c.bench_function("tracking/trailer-push-40s/iterative", |b| b.iter(|| simulate(black_box(&req)).map(|r| r.stats.max_error)));
}

criterion_group!(benches, bench_runs);
criterion_main!(benches);
