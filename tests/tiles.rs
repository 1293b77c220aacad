//! The tile planner (spec seed002): invariants 1–26 of §6 and relations of §5.3, on the
//! presets and on small grids.

use kinolab::sampling::{self, System};
use kinolab::tiles::grid::{Cell, Grid, Turn};
use kinolab::tiles::lifted::{self, Budget, SearchStatus, Tile};
use kinolab::tiles::model::{self, Aircraft, Particle, Vehicle};
use kinolab::tiles::rrt_system::{CostMap, GridSystem};
use kinolab::tiles::target::{self, Resolution, TargetSet};
use kinolab::tiles::tileplan::{Infeasible, Planner as TilePlanner, Settings};
use kinolab::tiles::{self, presets, speed, Plan, PlannerKind, Request};

fn plan_preset(p: &presets::Preset, h: usize) -> Plan {
    let mut r = Request::from_preset(p).unwrap();
    r.h = h;
    tiles::plan(&r).unwrap()
}

/// Invariants 14, 15, 19–22, 24 on an executed plan.
fn check_plan(p: &presets::Preset, plan: &Plan) {
    assert!(plan.success, "{}: {:?}", p.name, plan.reason);
    let g = Grid::new(p.cols, p.rows, p.cell_size, p.cells.clone()).unwrap();
    let d = p.cell_size;
    let tol = 1e-3 * d;
    let tr = &plan.trajectory;
    // 22: cost = Σ tile costs, t1 > 0, total time = Σ t1.
    let sum: f64 = plan.tiles.iter().map(|t| t.cost).sum();
    assert!((plan.cost - sum).abs() <= 1e-9 * sum.max(1.0), "cost {} vs Σ {}", plan.cost, sum);
    let total: f64 = plan.tiles.iter().map(|t| t.t1 - t.t0).sum();
    assert!((tr.t.last().unwrap() - total).abs() < 1e-9 * total.max(1.0));
    let mut last_t1 = 0.0;
    for (i, t) in plan.tiles.iter().enumerate() {
        assert!(t.t1 > t.t0 && (t.t0 - last_t1).abs() < 1e-9, "tile {i} times");
        last_t1 = t.t1;
        if let Vehicle::Particle(_) = p.vehicle {
            assert!((t.cost - (t.t1 - t.t0)).abs() < 1e-9, "A = t1");
        }
        // 14, 15.
        assert!(t.residual <= 1e-6, "tile {i}: dynamics residual {}", t.residual);
        assert!(t.mpc_ellipse <= 1.0 + 1e-6, "tile {i}: MPC ellipse {}", t.mpc_ellipse);
        // 21: leaves j1 through the planned edge: the end state lies on the edge j1|j2.
        let j1 = t.tile.cells[0];
        let j2 = t.tile.cells[1];
        let e = kinolab::tiles::grid::Edge::between(&g, j1, j2).unwrap();
        assert!(e.normal_coord(t.end[0], t.end[1]).abs() < 1e-9, "tile {i} ends off the exit line");
        let s = e.tangential(t.end[0], t.end[1]);
        assert!(s >= -tol && s <= d + tol, "tile {i} exits outside the edge: s = {s}");
        assert_eq!(plan.channel[i], j1);
        assert_eq!(plan.channel[i + 1], j2);
    }
    // 19, 24: dense samples (≥ 20 per MPC step) inside the current tile's j1, within its speed
    // limit; the friction ellipse with the true speed (20).
    assert_eq!(tr.t.len(), tr.x.len());
    let mut k = 0;
    for (i, tile) in plan.tiles.iter().enumerate() {
        let j1 = tile.tile.cells[0];
        let [x0, x1, y0, y1] = g.cell_box(j1);
        let mut n = 0;
        while k < tr.t.len() && tr.t[k] <= tile.t1 + 1e-12 {
            let (x, y, v) = (tr.x[k], tr.y[k], tr.v[k]);
            assert!(x >= x0 - tol && x <= x1 + tol && y >= y0 - tol && y <= y1 + tol, "tile {i} sample {k} ({x}, {y}) outside cell {j1:?}");
            if let Vehicle::Particle(pp) = p.vehicle {
                assert!(v <= g.value(j1) + tol && v >= pp.v_min - tol, "speed {v} in cell {j1:?}");
                let u = [plan.inputs.a[k], plan.inputs.omega[k]];
                let e = model::ellipse(&pp, v, &u);
                assert!(e <= 1.0 + 1e-9, "friction ellipse {e} at sample {k}");
            }
            k += 1;
            n += 1;
        }
        assert!(n as f64 >= 20.0 * (tile.t1 - tile.t0) / p.dt - 21.0, "tile {i}: only {n} samples");
    }
    assert_eq!(k, tr.t.len());
    let gx = g.cell_box(p.goal);
    let (xe, ye) = (*tr.x.last().unwrap(), *tr.y.last().unwrap());
    assert!(xe >= gx[0] - tol && xe <= gx[1] + tol && ye >= gx[2] - tol && ye <= gx[3] + tol, "ends off the goal cell");
}

#[test]
fn presets_plan_and_satisfy_the_closed_loop_invariants() {
    for p in presets::all() {
        let plan = plan_preset(&p, 4);
        check_plan(&p, &plan);
        assert!(plan.stats.counters.solves > 0);
    }
}

#[test]
fn t1_costs_vary_little_with_h() {
    for p in [presets::lanes(), presets::maze()] {
        let costs: Vec<f64> = (4..=6).map(|h| plan_preset(&p, h)).map(|pl| {
            assert!(pl.success, "{}: {:?}", p.name, pl.reason);
            pl.cost
        }).collect();
        let (lo, hi) = costs.iter().fold((f64::INFINITY, 0.0f64), |(a, b), &c| (a.min(c), b.max(c)));
        eprintln!("T1 {}: H = 4, 5, 6 → {costs:?}", p.name);
        assert!(hi <= 1.05 * lo, "{}: costs {costs:?} vary by more than 5 %", p.name);
    }
}

#[test]
fn aircraft_channel_is_reported_with_the_geometric_one() {
    // T5 on the preset (tests/tiles_scenes.rs has every H): the geometric channel turns in the
    // lane's corner cell (1, 2), the H-cost channel goes round it; both join start and goal.
    let p = presets::aircraft();
    let plan = plan_preset(&p, 4);
    check_plan(&p, &plan);
    let g = &plan.stats.geometric_channel;
    assert_eq!(g.first(), plan.channel.first());
    assert_eq!(g.last(), plan.channel.last());
    assert!(g.contains(&Cell::new(1, 2)) && !plan.channel.contains(&Cell::new(1, 2)), "geometric {g:?}, H-cost {:?}", plan.channel);
    assert!(plan.stats.geometric_cost > 0.0 && plan.cost > plan.stats.geometric_cost);
}

#[test]
fn bad_input_is_an_error_and_no_path_is_a_plan() {
    let p = presets::maze();
    let mut r = Request::from_preset(&p).unwrap();
    r.h = 0;
    assert!(tiles::plan(&r).unwrap_err().message().contains("H must be between 1 and 6 (got 0)"));
    let mut r = Request::from_preset(&p).unwrap();
    r.start = [2.0, 2.0, 0.0, 1.0]; // the border wall
    assert!(tiles::plan(&r).unwrap_err().message().contains("is in an obstacle"));
    let mut r = Request::from_preset(&p).unwrap();
    r.start[2] = f64::NAN;
    assert!(tiles::plan(&r).unwrap_err().message().contains("start.theta must be finite"));
    assert!(Grid::new(3, 3, 1.0, vec![1.0; 8]).unwrap_err().message().contains("must have cols·rows = 3·3 = 9 values (got 8)"));
    // A goal walled off: success = false with a reason.
    let mut cells = vec![1.0; 25];
    for r in 0..5 {
        cells[r * 5 + 2] = 0.0;
    }
    let g = Grid::new(5, 5, 4.0, cells).unwrap();
    let plan = tiles::plan(&Request::new(g, [2.0, 2.0, 0.0, 0.5], Cell::new(4, 4))).unwrap();
    assert!(!plan.success && plan.reason.unwrap().contains("cannot be reached"));
}

#[test]
fn invariant_18_exact_discretisation() {
    let x = [1.0, 2.0, 0.7, 1.3];
    let u = [0.1, 0.2];
    let dt = 0.25;
    let l = model::linearize(&x, &u, dt);
    // The linearised continuous system ξ̇ = Aξ + B1u + B2 from ξ̂ with constant û: since A² = 0,
    // ξ(Δt) = ξ̂ + Δt(Aξ̂ + B1û + B2) + Δt²/2 A(B1û) exactly; here Aξ̂ + B1û + B2 = f(ξ̂, û).
    let f = model::f(&x, &u);
    let (c, s) = (x[2].cos(), x[2].sin());
    let ab1u = [-x[3] * s * u[1] + c * u[0], x[3] * c * u[1] + s * u[0], 0.0, 0.0];
    for i in 0..4 {
        let want = x[i] + dt * f[i] + dt * dt / 2.0 * ab1u[i];
        let got: f64 = (0..4).map(|j| l.ad[i][j] * x[j]).sum::<f64>() + l.bd[i][0] * u[0] + l.bd[i][1] * u[1] + l.cd[i];
        assert!((got - want).abs() < 1e-14, "row {i}: {got} vs {want}");
    }
}

// ---- RRT baselines (25, 26) ----

#[test]
fn invariants_25_26_rrt_tree_and_cost() {
    let p = presets::maze();
    let g = Grid::new(p.cols, p.rows, p.cell_size, p.cells.clone()).unwrap();
    let sys = GridSystem::new(&g, p.vehicle, p.goal, CostMap::InverseSpeed);
    let cfg = sampling::Config { delta: 1.0, seed: 3, max_nodes: 6000, max_iterations: 60_000, ..sampling::Config::default() };
    let out = sampling::run(&sys, p.start, &cfg);
    let again = sampling::run(&sys, p.start, &cfg);
    assert_eq!(out, again, "RRT must be deterministic given its seed (invariant 5)");
    for (i, n) in out.nodes.iter().enumerate().skip(1) {
        let parent = &out.nodes[n.parent.unwrap()];
        assert!(n.duration > 0.0 && n.duration <= cfg.delta + 1e-12);
        // Re-integrate the edge densely: valid all along, and the same end state.
        let u = n.input.unwrap();
        let xs = sys.integrate(&parent.state, &u, n.duration, 200);
        for x in &xs[1..] {
            assert!(sys.valid(x, 1e-6), "node {i}: edge leaves the free space or the speed zone at {x:?}");
        }
        let end = xs.last().unwrap();
        assert!((end[0] - n.state[0]).hypot(end[1] - n.state[1]) < 1e-6, "node {i}: end state mismatch");
        if let Vehicle::Particle(pp) = p.vehicle {
            let vmax = parent.state[3].max(n.state[3]);
            assert!(model::ellipse(&pp, vmax, &u) <= 1.0 + 1e-9, "node {i}: input outside the friction ellipse");
        }
    }
    if out.status == sampling::Status::Reached {
        let full = out.path.len() - 2;
        let last = out.nodes[*out.path.last().unwrap()].duration;
        assert!((out.cost - (full as f64 * cfg.delta + last)).abs() < 1e-9, "cost {} edges {full}", out.cost);
    }
    let _ = sys.cost(&p.start);
}

#[test]
fn rrt_and_trrt_plans_through_the_api() {
    let p = presets::lanes();
    for kind in [PlannerKind::Rrt, PlannerKind::TRrt] {
        let mut r = Request::from_preset(&p).unwrap();
        r.planner = kind;
        r.seed = 5;
        r.max_nodes = Some(8000);
        let plan = tiles::plan(&r).unwrap();
        let tree = plan.tree.as_ref().unwrap();
        assert_eq!(tree.x.len(), plan.stats.nodes);
        assert_eq!(tree.parent[0], -1);
        if plan.success {
            assert!(plan.cost > 0.0);
            assert!((plan.trajectory.t.last().unwrap() - plan.cost).abs() < 1e-9);
            assert_eq!(plan.channel.last(), Some(&p.goal));
        } else {
            assert!(plan.reason.is_some());
        }
    }
}
// ---- Discrete / graph (invariants 1–6) ----

fn open_grid(cols: usize, rows: usize, v: f64) -> Grid {
    Grid::new(cols, rows, 4.0, vec![v; cols * rows]).unwrap()
}

/// Plain Dijkstra on cells with vertex costs c_j counted on departure (independent oracle).
fn dijkstra_vertex_costs(g: &Grid, cost: &[f64], s: Cell, t: Cell) -> Option<f64> {
    let n = g.len();
    let mut dist = vec![f64::INFINITY; n];
    let mut done = vec![false; n];
    dist[g.index(s)] = 0.0;
    loop {
        let mut best = None;
        for i in 0..n {
            if !done[i] && dist[i].is_finite() && best.map_or(true, |b: usize| dist[i] < dist[b]) {
                best = Some(i);
            }
        }
        let i = best?;
        if i == g.index(t) {
            return Some(dist[i]);
        }
        done[i] = true;
        for nb in g.free_neighbors(g.cell(i)) {
            let j = g.index(nb);
            let d = dist[i] + cost[i];
            if d < dist[j] {
                dist[j] = d;
            }
        }
    }
}

#[test]
fn invariant_4_h1_reduces_to_dijkstra_on_random_grids() {
    let mut seed = 7u64;
    let mut rnd = || {
        seed = seed.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
        (seed >> 33) as f64 / (1u64 << 31) as f64
    };
    let mut checked = 0;
    let mut lazy_saved = 0;
    for _ in 0..60 {
        let (cols, rows) = (9, 7);
        let cells: Vec<f64> = (0..cols * rows).map(|_| if rnd() < 0.25 { 0.0 } else { 0.5 + 3.0 * rnd() }).collect();
        let g = Grid::new(cols, rows, 1.0, cells.clone()).unwrap();
        let free: Vec<usize> = (0..g.len()).filter(|&i| cells[i] > 0.0).collect();
        if free.len() < 2 {
            continue;
        }
        let s = g.cell(free[(rnd() * free.len() as f64) as usize % free.len()]);
        let t = g.cell(free[(rnd() * free.len() as f64) as usize % free.len()]);
        let want = dijkstra_vertex_costs(&g, &cells, s, t);
        let got = lifted::search(&g, s, t, 1, (), Budget::default(), |tile, _| Some((g.value(tile.cells[0]), ())), lifted::eager(), |_, _| 0.0);
        match want {
            Some(w) => {
                assert_eq!(got.status, SearchStatus::Found);
                assert!((got.cost - w).abs() <= 1e-12 * w.max(1.0), "lifted {} vs dijkstra {w}", got.cost);
                // Invariant 3: cost = Σ tile costs; channel is a 4-connected free path.
                let sum: f64 = got.tile_costs.iter().sum();
                assert_eq!(sum, got.cost);
                assert_eq!(got.channel.first(), Some(&s));
                assert_eq!(got.channel.last(), Some(&t));
                for w in got.channel.windows(2) {
                    assert!(Grid::dir(w[0], w[1]).is_some() && g.is_free(w[1]));
                }
                // Lazy pricing with a lower-bound estimate (half the price): the same optimal
                // cost at H = 1 and H = 2, with no more exact evaluations than the eager search.
                for h in [1, 2] {
                    let price = |tile: &lifted::Tile, _: &()| Some((g.value(tile.cells[0]), ()));
                    let eager = lifted::search(&g, s, t, h, (), Budget::default(), price, lifted::eager(), |_, _| 0.0);
                    let est = |tile: &lifted::Tile, _: &()| Some(0.5 * g.value(tile.cells[0]));
                    let lazy = lifted::search(&g, s, t, h, (), Budget::default(), price, Some(est), |_, _| 0.0);
                    assert_eq!(lazy.status, SearchStatus::Found);
                    assert!((lazy.cost - eager.cost).abs() <= 1e-12 * w.max(1.0), "H = {h}: lazy {} vs eager {}", lazy.cost, eager.cost);
                    assert_eq!(lazy.tile_costs.iter().sum::<f64>(), lazy.cost);
                    assert!(lazy.evaluated <= eager.evaluated, "H = {h}: lazy evaluated {} vs eager {}", lazy.evaluated, eager.evaluated);
                    lazy_saved += eager.evaluated - lazy.evaluated;
                }
                checked += 1;
            }
            None => assert_eq!(got.status, SearchStatus::NoPath),
        }
    }
    assert!(checked > 30, "only {checked} connected cases");
    assert!(lazy_saved > 0, "lazy pricing never saved an evaluation");
}

#[test]
fn invariants_1_2_tiles_are_distinct_adjacent_and_overlap() {
    // H = 3 on an open grid with a state-free cost: check every evaluated tile.
    let g = open_grid(6, 5, 2.0);
    let h = 3;
    let mut seen = Vec::new();
    let res = lifted::search(
        &g,
        Cell::new(0, 0),
        Cell::new(5, 4),
        h,
        (),
        Budget::default(),
        |tile, _| {
            seen.push(tile.clone());
            Some((1.0 + 0.1 * tile.cells[0].col as f64, ()))
        },
        lifted::eager(),
        |_, _| 0.0,
    );
    assert_eq!(res.status, SearchStatus::Found);
    for t in &seen {
        let mut all: Vec<Cell> = t.entry.into_iter().collect();
        all.extend(&t.cells);
        // Length H + 2 (H + 1 for a start tile), shorter only when truncated at the goal.
        let full = if t.entry.is_some() { h + 2 } else { h + 1 };
        assert!(all.len() == full || t.cells.last() == Some(&Cell::new(5, 4)), "{t:?}");
        for i in 0..all.len() {
            assert!(g.is_free(all[i]));
            for j in 0..i {
                assert_ne!(all[i], all[j], "repeated cell in {t:?}");
            }
        }
        for w in all.windows(2) {
            assert!(Grid::dir(w[0], w[1]).is_some(), "non-adjacent cells in {t:?}");
        }
    }
    // Along the path, consecutive tiles overlap in all but one cell (lifted edges, inv. 2).
    for w in res.tiles.windows(2) {
        let (a, b) = (&w[0], &w[1]);
        assert_eq!(b.entry, Some(a.cells[0]));
        assert_eq!(&b.cells[..a.cells.len() - 1], &a.cells[1..]);
    }
    assert_eq!(res.tiles.len(), res.channel.len() - 1);
}

#[test]
fn invariant_5_search_is_deterministic() {
    let p = presets::maze();
    let r = Request::from_preset(&p).unwrap();
    let a = tiles::plan(&r).unwrap();
    let b = tiles::plan(&r).unwrap();
    assert!(a.success);
    assert_eq!(a, b);
}

#[test]
fn invariant_6_empty_speed_interval_rejects_without_mpc() {
    // v_min above the speed limit of a middle cell.
    let mut cells = vec![2.0; 6];
    cells[3] = 0.3;
    let g = Grid::new(6, 1, 4.0, cells).unwrap();
    let vehicle = Vehicle::Particle(Particle { v_min: 0.5, ..Particle::default() });
    let settings = Settings { dt: 0.25, margin: 2, wall_margin: 0.02, resolution: Resolution::default(), passes: 2 };
    let mut tp = TilePlanner::new(&g, vehicle, settings);
    let tile = Tile { entry: Some(Cell::new(0, 0)), cells: (1..5).map(|c| Cell::new(c, 0)).collect() };
    let r = tp.plan_tile(&tile, &[4.0, 2.0, 0.0, 1.0], false);
    assert!(matches!(r, Err(Infeasible::SpeedInterval(_))), "{r:?}");
    assert_eq!(tp.counters.solves, 0);
    assert_eq!(tp.counters.speed_rejects, 1);
}

#[test]
fn h1_tiles_end_where_every_continuation_is_feasible() {
    // A tile without look-ahead (H = 1) on an open 5×5 grid at 2.5: its X̂1 on the edge j1|j2
    // is the intersection over the continuations j3 of j2 (straight, left, right), so its
    // speed range is capped by the turn speed √(f_lat √(1 − ε²) d/2) = 1.4107 of the
    // turning continuations, not the paper's min(v^max) = 2.5; in a corridor one cell wide
    // (only the straight continuation) the cap is the straight one's.
    let settings = Settings { dt: 0.25, margin: 1, wall_margin: 0.02, resolution: Resolution::default(), passes: 2 };
    let v_turn = (0.99f64.sqrt() * 2.0).sqrt();
    assert!((speed::turn_speed(1.0, 0.1, 4.0) - v_turn).abs() < 1e-12);
    let open = Grid::new(5, 5, 4.0, vec![2.5; 25]).unwrap();
    let tile = Tile { entry: Some(Cell::new(0, 2)), cells: vec![Cell::new(1, 2), Cell::new(2, 2)] };
    let x0 = [4.0, 10.0, 0.0, 1.0];
    let mut tp = TilePlanner::new(&open, Vehicle::default(), settings).with_goal(Cell::new(4, 4));
    let o = tp.plan_tile(&tile, &x0, true).unwrap();
    assert!((o.terminal.v_hi - v_turn).abs() < 1e-12, "v̄_1 = {}", o.terminal.v_hi);
    assert!(o.end[3] <= v_turn + 1e-3, "exit speed {}", o.end[3]);
    // The same tile ending at the goal keeps the paper's whole edge and speed range.
    let mut tp = TilePlanner::new(&open, Vehicle::default(), settings).with_goal(Cell::new(2, 2));
    let o = tp.plan_tile(&tile, &x0, true).unwrap();
    assert_eq!(o.terminal.v_hi, 2.5);
    // A corridor (row 2 only): the straight continuation alone, v̄ from its recursion.
    let mut cells = vec![0.0; 25];
    for k in 0..5 {
        cells[2 * 5 + k] = 2.5;
    }
    let corridor = Grid::new(5, 5, 4.0, cells).unwrap();
    let mut tp = TilePlanner::new(&corridor, Vehicle::default(), settings).with_goal(Cell::new(4, 2));
    let o = tp.plan_tile(&tile, &x0, true).unwrap();
    assert_eq!(o.terminal.v_hi, 2.5);
    // A dead end (j2 has no continuation) is infeasible before any MPC.
    let mut cells = vec![0.0; 25];
    for k in 0..3 {
        cells[2 * 5 + k] = 2.5;
    }
    cells[4 * 5 + 4] = 2.5;
    let dead = Grid::new(5, 5, 4.0, cells).unwrap();
    let mut tp = TilePlanner::new(&dead, Vehicle::default(), settings).with_goal(Cell::new(4, 4));
    assert!(matches!(tp.plan_tile(&tile, &x0, false), Err(Infeasible::EmptyTarget(1))));
    assert_eq!(tp.counters.solves, 0);
}

// ---- Effective target sets (7–13) ----

#[test]
fn invariant_7_oracles_reproduce_the_spec_tables() {
    let d = 4.0;
    for (r, w, want) in [(2.0, 3.5, 41.41), (4.0, 0.5, 82.82), (4.0, 2.0, 60.00), (4.0, 3.5, 28.96), (12.25, 0.5, 53.72), (12.25, 2.0, 37.08), (12.25, 3.5, 16.43)] {
        let got = target::oracle_type1_hi(d, r, w).to_degrees();
        assert!((got - want).abs() < 0.01, "type 1 r {r} w {w}: {got} vs {want}");
    }
    assert!((target::oracle_type1_hi(d, 2.0, 0.5).to_degrees() - 90.0).abs() < 1e-6);
    for (r, w, want) in [(2.0, 0.5, -41.41), (4.0, 0.5, -0.45), (4.0, 2.0, -7.42), (4.0, 3.5, -23.13), (6.25, 0.5, 16.02), (6.25, 2.0, 5.60), (6.25, 3.5, -11.69)] {
        let got = target::oracle_type2_lo(d, r, w).to_degrees();
        assert!((got - want).abs() < 0.01, "type 2 r {r} w {w}: {got} vs {want}");
    }
}

#[test]
fn invariant_7_witness_sets_lie_inside_the_oracles_within_1_5_degrees() {
    let d = 4.0;
    let res = Resolution::default();
    let full = TargetSet::full(d, res.n_w);
    for r in [2.0, 4.0, 6.25, 12.25] {
        let s1 = target::backward(d, 1.0 / r, Turn::Straight, &full, res);
        let s2 = target::backward(d, 1.0 / r, Turn::Left, &full, res);
        for i in 0..res.n_w {
            let w = s1.w(i);
            let o1 = target::oracle_type1_hi(d, r, w);
            assert!(s1.has(i), "type 1 r {r} w {w}: empty");
            let hi = s1.hi[i];
            assert!(hi <= o1 + 1e-6, "type 1 r {r} w {w}: {} outside oracle {}", hi.to_degrees(), o1.to_degrees());
            assert!(hi >= o1 - 1.5f64.to_radians(), "type 1 r {r} w {w}: {} vs oracle {}", hi.to_degrees(), o1.to_degrees());
            let o2 = target::oracle_type2_lo(d, r, w);
            if o2.is_nan() {
                assert!(!s2.has(i), "type 2 r {r} w {w}: oracle empty, witness {}", s2.lo[i].to_degrees());
                continue;
            }
            if s2.has(i) {
                assert!(s2.lo[i] >= o2 - 1e-6, "type 2 r {r} w {w}: {} outside oracle {}", s2.lo[i].to_degrees(), o2.to_degrees());
                assert!(s2.lo[i] <= o2 + 1.5f64.to_radians(), "type 2 r {r} w {w}: {} vs oracle {}", s2.lo[i].to_degrees(), o2.to_degrees());
            } else {
                // Only at the corner w = d (the entry point lies on the exit line: degenerate), or
                // where the oracle's interval is shorter than the coarse heading step.
                assert!(w == d || o2 > 80f64.to_radians(), "type 2 r {r} w {w}: empty, oracle {}", o2.to_degrees());
            }
        }
    }
}

#[test]
fn invariant_8_every_stored_sample_has_a_witness_path() {
    let d = 4.0;
    let res = Resolution::default();
    let full = TargetSet::full(d, res.n_w);
    // A two-cell chain: straight then left, r = 4.
    let k = 0.25;
    let c2 = target::backward(d, k, Turn::Left, &full, res);
    let c1 = target::backward(d, k, Turn::Straight, &c2, res);
    for (set, next, turn) in [(&c2, &full, Turn::Left), (&c1, &c2, Turn::Straight)] {
        for i in 0..res.n_w {
            if !set.has(i) {
                continue;
            }
            for a in [set.lo[i], set.hi[i], 0.5 * (set.lo[i] + set.hi[i])] {
                let wit = target::witness(d, k, turn, next, set.w(i), a);
                let Some(wit) = wit else { panic!("no witness at w {} α {}", set.w(i), a) };
                assert!(wit.pieces.iter().all(|p| p.kappa.abs() <= k + 1e-12 && p.length >= 0.0));
                assert!(next.contains(wit.s_exit, wit.a_exit, 0.0));
                // Re-simulate densely: stays in the square.
                let (mut x, mut y, mut h) = (0.0, set.w(i), a);
                for p in &wit.pieces {
                    let n = 200;
                    for _ in 0..n {
                        let ds = p.length / n as f64;
                        if p.kappa == 0.0 {
                            x += ds * h.cos();
                            y += ds * h.sin();
                        } else {
                            let h2 = h + p.kappa * ds;
                            x += (h2.sin() - h.sin()) / p.kappa;
                            y -= (h2.cos() - h.cos()) / p.kappa;
                            h = h2;
                        }
                        assert!((-1e-9..=d + 1e-9).contains(&x) && (-1e-9..=d + 1e-9).contains(&y), "witness leaves the cell: ({x}, {y})");
                    }
                }
            }
        }
    }
}

#[test]
fn invariant_9_monotone_in_radius_and_target() {
    let d = 4.0;
    let res = Resolution::default();
    let full = TargetSet::full(d, res.n_w);
    for turn in [Turn::Straight, Turn::Left, Turn::Right] {
        let small = target::backward(d, 1.0 / 3.0, turn, &full, res);
        let large = target::backward(d, 1.0 / 8.0, turn, &full, res);
        for i in 0..res.n_w {
            if large.has(i) {
                assert!(small.has(i), "{turn:?} w {}: larger radius gives a larger set", large.w(i));
                assert!(large.lo[i] >= small.lo[i] - 1e-2 && large.hi[i] <= small.hi[i] + 1e-2, "{turn:?} i {i}");
            }
        }
        // Shrinking the next set never enlarges this one.
        let mut shrunk = full.clone();
        for i in 0..res.n_w {
            shrunk.lo[i] = -0.3;
            shrunk.hi[i] = 0.3;
        }
        let a = target::backward(d, 1.0 / 4.0, turn, &full, res);
        let b = target::backward(d, 1.0 / 4.0, turn, &shrunk, res);
        for i in 0..res.n_w {
            if b.has(i) {
                assert!(a.has(i) && b.lo[i] >= a.lo[i] - 1e-2 && b.hi[i] <= a.hi[i] + 1e-2, "{turn:?} i {i}");
            }
        }
    }
}

#[test]
fn invariant_10_mirror_symmetry() {
    let d = 4.0;
    let res = Resolution::default();
    let full = TargetSet::full(d, res.n_w);
    let s = target::backward(d, 1.0 / 5.0, Turn::Straight, &full, res);
    let l = target::backward(d, 1.0 / 5.0, Turn::Left, &full, res);
    let r = target::backward(d, 1.0 / 5.0, Turn::Right, &full, res);
    let n = res.n_w;
    let tol = 0.6f64.to_radians();
    for i in 0..n {
        let j = n - 1 - i;
        assert_eq!(s.has(i), s.has(j));
        if s.has(i) {
            assert!((s.lo[i] + s.hi[j]).abs() < tol && (s.hi[i] + s.lo[j]).abs() < tol, "straight i {i}");
        }
        assert_eq!(l.has(i), r.has(j), "left/right i {i}");
        if l.has(i) {
            assert!((l.lo[i] + r.hi[j]).abs() < tol && (l.hi[i] + r.lo[j]).abs() < tol, "left/right i {i}");
        }
    }
}

#[test]
fn invariant_11_final_set_is_the_whole_edge() {
    let f = TargetSet::full(4.0, 17);
    for i in 0..17 {
        assert!(f.has(i));
        assert!((f.lo[i] + std::f64::consts::FRAC_PI_2).abs() < 1e-3 && (f.hi[i] - std::f64::consts::FRAC_PI_2).abs() < 1e-3);
    }
    assert!(f.contains(0.0, 1.5, 0.0) && f.contains(4.0, -1.5, 0.0) && !f.contains(2.0, 1.6, 0.0));
}

#[test]
fn invariants_12_13_speed_and_curvature_bounds() {
    // Cells c0..c5 with limits; cells c2, c4 crossed straight, c3 a turn.
    let vmax = [3.5, 3.5, 2.0, 2.5, 3.5, 1.25];
    let parallel = [false, true, false, true, false];
    let (f_lat, f_lon, eps, d, vmin) = (1.0, 0.25, 0.1, 4.0, 0.25);
    let b = speed::speed_bounds(&vmax, &parallel, vmin, f_lat, f_lon, eps, d).unwrap();
    let f = vmax.len() - 2;
    for k in 1..=f {
        assert!(b.upper[k] <= vmax[k].min(vmax[k + 1]) + 1e-12, "edge {k}");
        assert!(b.lower[k] >= vmin - 1e-12);
    }
    for (k, &par) in parallel.iter().enumerate().take(f).skip(1) {
        if !par {
            assert!(b.upper[k] <= b.upper[k + 1] + 1e-12, "adjacent edges {k}");
        } else {
            assert!(b.upper[k] <= (b.upper[k + 1].powi(2) + 2.0 * eps * f_lon * d).sqrt() + 1e-12);
        }
        let v = b.upper[k].max(b.upper[k + 1]);
        assert!((b.kappa[k] - f_lat * (1.0 - eps * eps).sqrt() / (v * v)).abs() < 1e-15);
    }
    assert!((speed::curvature_bound(2.0, 1.0, 0.0) - 0.25).abs() < 1e-15);
    let a = Aircraft::default();
    let k = speed::aircraft_curvature(a.g, a.phi_min, a.phi_max, a.v_cr);
    assert!((k - 4.9419e-4).abs() < 1e-7, "{k}");
    assert!((1.0 / k - 2023.5).abs() < 0.5);
}

#[test]
fn corridor_plan_numbers() {
    // The wasm tests' corridor: six cells in a row, H = 3.
    let g = Grid::new(6, 1, 4.0, vec![2.0; 6]).unwrap();
    let mut r = Request::new(g, [2.0, 2.0, 0.0, 1.0], Cell::new(5, 0));
    r.h = 3;
    let plan = tiles::plan(&r).unwrap();
    assert!(plan.success, "{:?}", plan.reason);
    assert_eq!(plan.tiles.len(), 5);
    assert_eq!(plan.channel.len(), 6);
    assert!((plan.trajectory.x.last().unwrap() - 20.0).abs() < 1e-9);
    assert!(plan.trajectory.y.iter().all(|&y| (0.0..=4.0).contains(&y)));
    // Lower bound: 18 units from v = 1 at f_lon = 0.25 up to 2: 4 s to accelerate over 6 units,
    // then 12 units at 2 → 10 s; the MPC is within a few steps of it.
    eprintln!("corridor cost {}", plan.cost);
    assert!(plan.cost >= 10.0 - 1e-9 && plan.cost < 14.0, "cost {}", plan.cost);
}

#[test]
fn invariants_16_17_one_mpc_solve_stays_in_the_cell_and_ends_in_the_terminal_set() {
    // One MPC solve of a straight crossing of cell (0, 0) (side 4, limit 2) towards the edge
    // x = 4, from (1, 2) at v = 1 heading 0.2 rad, into X̂1 = s ∈ [1, 3], heading ±0.3 rad,
    // v ∈ [0.5, 2]: the first horizon N whose terminal slacks vanish.
    use kinolab::tiles::grid::Edge;
    use kinolab::tiles::mpc::{self, MpcStatus, Problem, Terminal};
    let g = Grid::new(3, 1, 4.0, vec![2.0; 3]).unwrap();
    let edge = Edge::between(&g, Cell::new(0, 0), Cell::new(1, 0)).unwrap();
    let vehicle = Vehicle::default();
    let x0 = [1.0, 2.0, 0.2, 1.0];
    let (dt, cell, v_range) = (0.25, [0.08, 3.92, 0.08, 3.92], (0.25, 2.0));
    let terminal = Terminal { edge, s_lo: 1.0, s_hi: 3.0, h_lo: -0.3, h_hi: 0.3, v_lo: 0.5, v_hi: 2.0 };
    let mut solved = None;
    for n in 4..=20 {
        let lin: Vec<([f64; 4], [f64; 2])> = (0..n).map(|k| ([x0[0] + k as f64 * dt * x0[3], x0[1], 0.0, x0[3]], [0.0, 0.0])).collect();
        let s = mpc::solve(&Problem { vehicle: &vehicle, x0, lin: &lin, dt, cell, v_range, terminal });
        if matches!(s.status, MpcStatus::Solved | MpcStatus::AlmostSolved) && s.slack <= 1e-6 {
            solved = Some((n, s));
            break;
        }
    }
    let (n, s) = solved.expect("some horizon reaches X̂1");
    eprintln!("MPC: N = {n}, ξ_N = {:?}, residual {:e}", s.xs[n], s.residual);
    // 3 units at v ≤ 1 + 0.25 t take t ≥ 2.29 s (t + t²/8 = 3): N ≥ 10 at Δt = 0.25; the
    // minimum-time crossing is not much longer.
    assert!((10..=11).contains(&n), "N = {n}");
    assert_eq!(s.xs.len(), n + 1);
    assert!(s.residual <= 1e-6);
    // 16: predicted positions in the shrunk box before the last step, speeds in [v_min, v_max].
    let tau = 1e-6;
    for (k, x) in s.xs.iter().enumerate().skip(1) {
        assert!(x[3] >= v_range.0 - tau && x[3] <= v_range.1 + tau, "k = {k}: v = {}", x[3]);
        if k < n {
            assert!(x[0] >= cell[0] - tau && x[0] <= cell[1] + tau && x[1] >= cell[2] - tau && x[1] <= cell[3] + tau, "k = {k}: ({}, {}) outside the box", x[0], x[1]);
        }
    }
    // 17: zero slacks, so ξ_N has crossed the exit line within the last step and ξ_{N−1}, ξ_N
    // satisfy every row of X̂1 (tangential, heading, speed).
    let xn = s.xs[n];
    let nc = edge.normal_coord(xn[0], xn[1]);
    assert!(nc >= -tau && nc <= terminal.v_hi.max(x0[3]) * dt + tau, "normal coordinate {nc}");
    assert!(edge.normal_coord(s.xs[n - 1][0], s.xs[n - 1][1]) < 0.0, "crossed before the last step");
    for x in [s.xs[n - 1], xn] {
        let sv = edge.tangential(x[0], x[1]);
        assert!(sv >= 1.0 - tau && sv <= 3.0 + tau, "s = {sv}");
        assert!(x[2] >= -0.3 - tau && x[2] <= 0.3 + tau, "heading {}", x[2]);
        assert!(x[3] >= 0.5 - tau && x[3] <= 2.0 + tau, "speed {}", x[3]);
    }
}

#[test]
fn invariant_23_recursive_feasibility_along_random_tile_chains() {
    // Random self-avoiding walks on an open 10×10 grid of side 4 with speed limits from
    // {2, 2.5, 3.5}, H = 3: the closed-loop TILEPLAN of each tile starts where the previous one
    // left its first cell. Every tile after a feasible one whose screens pass (speed recursion,
    // target sets) is a recursive-feasibility check; the spec asks ≥ 99 % of ≥ 200 (the default
    // run makes ≥ 60 checks; KINOLAB_LONG=1 ≥ 1000). Exceptions are printed.
    //
    // Measured: the default run 63 of 63; KINOLAB_LONG=1 1004 of 1006 (99.8 %). The exceptions
    // used to start the next tile at the turn-speed cap (v ≈ 1.405) about 22° off the exit normal
    // near a side wall, where neither the largest box of Ĉ_1 (clipped to ±25°) nor the boxes
    // around x0's projection were reachable; X̂1 now falls back to boxes around witness exits
    // from x0 (tileplan.rs). The two left start at v ≈ 2.1.
    let long = std::env::var("KINOLAB_LONG").is_ok_and(|v| v == "1");
    let want = if long { 1000 } else { 60 };
    let settings = Settings { dt: 0.25, margin: 1, wall_margin: 0.02, resolution: Resolution::default(), passes: 2 };
    let h = 3;
    let mut seed = 23u64;
    let mut rnd = move || {
        seed = seed.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
        (seed >> 33) as f64 / (1u64 << 31) as f64
    };
    let (mut checks, mut failures, mut chains) = (0, Vec::new(), 0);
    while checks < want {
        chains += 1;
        assert!(chains < 200, "only {checks} checks in {chains} chains");
        let zones = [2.0, 2.5, 3.5];
        let cells: Vec<f64> = (0..100).map(|_| zones[(rnd() * 3.0) as usize % 3]).collect();
        let g = Grid::new(10, 10, 4.0, cells).unwrap();
        let mut walk = vec![Cell::new(1 + (rnd() * 8.0) as usize % 8, 1 + (rnd() * 8.0) as usize % 8)];
        while walk.len() < 14 {
            let last = *walk.last().unwrap();
            let next: Vec<Cell> = g.free_neighbors(last).filter(|c| !walk.contains(c)).collect();
            if next.is_empty() {
                break;
            }
            walk.push(next[(rnd() * next.len() as f64) as usize % next.len()]);
        }
        if walk.len() < h + 3 {
            continue;
        }
        let mut tp = TilePlanner::new(&g, Vehicle::default(), settings);
        let dir = Grid::dir(walk[0], walk[1]).unwrap();
        let (cx, cy) = g.center(walk[0]);
        let mut x = [cx, cy, dir.heading(), 0.5];
        let mut prev_ok = false;
        for i in 0..walk.len() - h - 1 {
            let tile = Tile { entry: (i > 0).then(|| walk[i - 1]), cells: walk[i..=i + h].to_vec() };
            if tp.bounds(&tile).is_err() || tp.target_sets(&tile).is_err() {
                break;
            }
            let r = tp.plan_tile(&tile, &x, false);
            if prev_ok {
                checks += 1;
                if let Err(e) = &r {
                    failures.push(format!("chain {chains} tile {i} from {x:?}: {e}"));
                }
            }
            match r {
                Ok(o) => {
                    x = o.end;
                    prev_ok = true;
                }
                Err(_) => break,
            }
        }
    }
    eprintln!("invariant 23: {} of {checks} next-tile MPCs feasible over {chains} chains; exceptions {failures:?}", checks - failures.len());
    assert!(100 * (checks - failures.len()) >= 99 * checks, "{} of {checks} failed: {failures:?}", failures.len());
}
