//! Benchmarks of the tile planner: one tile solve (one MPC horizon search + closed loop) and a
//! whole plan on the 24×24 maze preset. `cargo bench --bench tiles`.
use criterion::{criterion_group, criterion_main, Criterion};
use kinolab::tiles::grid::{Cell, Grid};
use kinolab::tiles::lifted::Tile;
use kinolab::tiles::target::Resolution;
use kinolab::tiles::tileplan::{Planner, Settings};
use kinolab::tiles::{self, presets, Request};

fn bench(c: &mut Criterion) {
    let p = presets::lanes();
    let g = Grid::new(p.cols, p.rows, p.cell_size, p.cells.clone()).unwrap();
    let s = Settings { dt: 0.25, margin: 2, wall_margin: 0.02, resolution: Resolution::default(), passes: 2 };
    let tile = Tile { entry: Some(Cell::new(2, 8)), cells: (3..7).map(|c| Cell::new(c, 8)).collect() };
    let mut tp = Planner::new(&g, p.vehicle, s);
    let x0 = [12.0, 34.0, 0.0, 1.2];
    tp.plan_tile(&tile, &x0, false).unwrap();
    c.bench_function("tiles: one tile (TILEPLAN, cached target sets)", |b| b.iter(|| tp.plan_tile(&tile, &x0, false).unwrap()));
    let m = presets::maze();
    let r = Request::from_preset(&m).unwrap();
    let mut group = c.benchmark_group("tiles");
    group.sample_size(10);
    group.bench_function("whole plan, 24×24 maze, H = 4", |b| b.iter(|| tiles::plan(&r).unwrap()));
    group.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
