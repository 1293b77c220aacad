//! Benchmarks of the tile planner against kinodynamic RRT and T-RRT on the same scenes (the
//! page's presets: "empty", "lanes", "maze"), plus one tile solve (the horizon search and the
//! closed loop of one TILEPLAN call). `cargo bench --bench tiles`.
//!
//! Every planner gets the page's defaults (H = 4, Δt = 0.25 s; RRT δ = 1, seed 1, 20 000 nodes).
use criterion::{criterion_group, criterion_main, Criterion};
use kinolab::tiles::grid::{Cell, Grid};
use kinolab::tiles::lifted::Tile;
use kinolab::tiles::target::Resolution;
use kinolab::tiles::tileplan::{Planner, Settings};
use kinolab::tiles::{self, presets, PlannerKind, Request, SearchMode};
use std::time::Duration;

fn scenes() -> Vec<(&'static str, Request)> {
    let empty = Request::new(Grid::new(12, 12, 4.0, vec![2.5; 144]).unwrap(), [2.0, 2.0, 0.0, 1.0], Cell::new(10, 10));
    let mut out = vec![("empty", empty)];
    for p in [presets::lanes(), presets::maze()] {
        let mut r = Request::from_preset(&p).unwrap();
        r.dt = None;
        out.push((p.name, r));
    }
    out
}

fn bench(c: &mut Criterion) {
    let p = presets::lanes();
    let g = Grid::new(p.cols, p.rows, p.cell_size, p.cells.clone()).unwrap();
    let s = Settings { dt: 0.25, margin: 1, wall_margin: 0.02, resolution: Resolution::default(), passes: 2 };
    let tile = Tile { entry: Some(Cell::new(8, 2)), cells: (9..13).map(|c| Cell::new(c, 2)).collect() };
    let x0 = [36.0, 10.0, 0.0, 1.2];
    let mut group = c.benchmark_group("tiles");
    group.sample_size(10).warm_up_time(Duration::from_millis(500)).measurement_time(Duration::from_secs(3));
    // A fresh planner each time (the outcome memo would answer a repeated call).
    group.bench_function("one tile (TILEPLAN, lanes straight, target sets cached)", |b| {
        let mut tp = Planner::new(&g, p.vehicle, s);
        tp.target_sets(&tile).unwrap();
        b.iter(|| tp.plan_tile(&tile, &x0, true).unwrap())
    });
    for (name, r) in scenes() {
        for kind in [PlannerKind::Tiles, PlannerKind::Rrt, PlannerKind::TRrt] {
            let mut r = r.clone();
            r.planner = kind;
            let label = match kind {
                PlannerKind::Tiles => "tiles H=4",
                PlannerKind::Rrt => "rrt",
                PlannerKind::TRrt => "t-rrt",
            };
            group.bench_function(format!("whole plan, {name}, {label}"), |b| b.iter(|| tiles::plan(&r).unwrap()));
        }
        if name == "empty" {
            continue; // exact pricing prices ≈ 380 edges there (ties between many channels)
        }
        let mut r = r.clone();
        r.search = SearchMode::Exact;
        group.bench_function(format!("whole plan, {name}, tiles H=4 exact pricing"), |b| b.iter(|| tiles::plan(&r).unwrap()));
    }
    group.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
