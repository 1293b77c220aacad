//! kinolab against its peers, side by side in one run on the same seeded random inputs
//! (`benches/common/peer_inputs.rs`, 20,000 per set): the exact velocity planner against
//! rsruckig (jerk only; jerk, acceleration and velocity bounds; rest to rest) and
//! `dubins::shortest` against dubins_paths. One iteration solves the whole set, so the time per
//! call is the reported time divided by 20,000 (criterion also prints it as a throughput).
//!
//! `kinolab` is the hot path [`kinolab::velocity::optimum`] (the profile on the stack);
//! `kinolab-plan` is the public [`kinolab::velocity::plan`] (validation and the profile with its
//! knots; the teaching table is built only when the request asks for it, which these do not).

use std::hint::black_box;
use std::time::Duration;

use criterion::{criterion_group, criterion_main, Criterion, Throughput};
use kinolab::dubins::shortest;
use kinolab::velocity::{self, optimum};

#[path = "common/peer_inputs.rs"]
mod peer_inputs;
use peer_inputs::{dubins_paths_length, Ruckig1, N_BENCH};

fn configure<'a>(c: &'a mut Criterion, name: &str) -> criterion::BenchmarkGroup<'a, criterion::measurement::WallTime> {
    let mut g = c.benchmark_group(name);
    g.sample_size(10).warm_up_time(Duration::from_millis(500)).measurement_time(Duration::from_secs(3));
    g.throughput(Throughput::Elements(N_BENCH as u64));
    g
}

fn bench_velocity(c: &mut Criterion) {
    for (name, set) in peer_inputs::velocity_sets(N_BENCH) {
        let mut g = configure(c, &format!("peers/velocity/{name}"));
        g.bench_function("kinolab", |b| {
            b.iter(|| set.iter().map(|r| optimum(black_box(r)).map_or(0.0, |o| o.tf)).sum::<f64>())
        });
        g.bench_function("rsruckig", |b| {
            let mut peer = Ruckig1::new();
            b.iter(|| set.iter().map(|r| peer.duration(black_box(r)).unwrap_or(0.0)).sum::<f64>())
        });
        g.bench_function("kinolab-plan", |b| {
            b.iter(|| set.iter().map(|r| velocity::plan(black_box(r)).map_or(0.0, |p| p.tf)).sum::<f64>())
        });
        g.finish();
    }
}

fn bench_dubins(c: &mut Criterion) {
    let set = peer_inputs::dubins(N_BENCH);
    let mut g = configure(c, "peers/dubins/shortest");
    g.bench_function("kinolab", |b| {
        b.iter(|| set.iter().map(|&(p, q, r)| shortest(black_box(p), q, r).map_or(0.0, |d| d.length())).sum::<f64>())
    });
    g.bench_function("dubins_paths", |b| {
        b.iter(|| set.iter().map(|&(p, q, r)| dubins_paths_length(black_box(p), q, r).unwrap_or(0.0)).sum::<f64>())
    });
    g.finish();
}

criterion_group!(benches, bench_velocity, bench_dubins);
criterion_main!(benches);
