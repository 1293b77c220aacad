//! The tile planner on scenes: the page's presets (www/demos/tiles/main.js) planned natively with
//! the options the page sends, the page's end-to-end edit (block the channel's middle cell and
//! re-plan), randomised seeded grids, and the relations T2–T5 of spec §5.3 with their numbers.
//! `KINOLAB_LONG=1` runs the long campaigns (more grids, 20 RRT trials per δ, every H).

use kinolab::tiles::grid::{Cell, Grid};
use kinolab::tiles::model::{self, Vehicle};
use kinolab::tiles::{self, geometric_channel, presets, Plan, PlannerKind, Request, SearchMode};

fn long() -> bool {
    std::env::var("KINOLAB_LONG").is_ok_and(|v| v == "1")
}

/// A seeded LCG in [0, 1).
struct Lcg(u64);
impl Lcg {
    fn next(&mut self) -> f64 {
        self.0 = self.0.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
        (self.0 >> 11) as f64 / (1u64 << 53) as f64
    }
    fn below(&mut self, n: usize) -> usize {
        ((self.next() * n as f64) as usize).min(n - 1)
    }
}

/// Every check of a successful tile plan, independent of the planner's own verification:
/// the channel is a 4-connected sequence of free cells from the start cell to the goal; the
/// densely sampled trajectory (≥ 20 samples per MPC step) stays inside the current tile's
/// first cell and so inside the channel, within each cell's speed limit and the friction
/// ellipse, and ends in the goal cell; the cost is the sum of the tile costs and (particle)
/// the travel time.
fn check(r: &Request, plan: &Plan, what: &str) {
    assert!(plan.success, "{what}: {:?}", plan.reason);
    let g = &r.grid;
    let d = g.cell_size();
    let tol = 1e-3 * d;
    let ch = &plan.channel;
    assert_eq!(ch.first(), g.cell_at(r.start[0], r.start[1]).as_ref(), "{what}: channel starts off the start cell");
    assert_eq!(ch.last(), Some(&r.goal), "{what}: channel ends off the goal");
    for w in ch.windows(2) {
        assert!(Grid::dir(w[0], w[1]).is_some(), "{what}: channel cells {:?} {:?} not 4-adjacent", w[0], w[1]);
    }
    assert!(ch.iter().all(|&c| g.is_free(c)), "{what}: channel crosses an obstacle");
    assert_eq!(plan.tiles.len(), ch.len() - 1, "{what}: one tile per channel cell but the goal");
    let sum: f64 = plan.tiles.iter().map(|t| t.cost).sum();
    assert!((plan.cost - sum).abs() <= 1e-9 * sum.max(1.0), "{what}: cost {} vs Σ tile costs {sum}", plan.cost);
    let tr = &plan.trajectory;
    let n = tr.t.len();
    assert!(n >= 1 && [&tr.x, &tr.y, &tr.theta, &tr.v, &plan.inputs.a, &plan.inputs.omega].iter().all(|s| s.len() == n));
    if let Vehicle::Particle(_) = r.vehicle {
        assert!((plan.cost - tr.t[n - 1]).abs() <= 1e-9 * plan.cost.max(1.0), "{what}: cost {} is not the travel time {}", plan.cost, tr.t[n - 1]);
    }
    let dt = r.dt.unwrap_or(if matches!(r.vehicle, Vehicle::Aircraft(_)) { 2.0 } else { 0.25 });
    let mut k = 0;
    for (i, tile) in plan.tiles.iter().enumerate() {
        assert_eq!(tile.tile.cells[0], ch[i]);
        assert!(tile.t1 > tile.t0, "{what}: tile {i} takes no time");
        let [x0, x1, y0, y1] = g.cell_box(ch[i]);
        while k < n && tr.t[k] <= tile.t1 + 1e-12 {
            let (x, y, v) = (tr.x[k], tr.y[k], tr.v[k]);
            assert!([tr.t[k], x, y, tr.theta[k], v, plan.inputs.a[k], plan.inputs.omega[k]].iter().all(|z| z.is_finite()));
            assert!(x >= x0 - tol && x <= x1 + tol && y >= y0 - tol && y <= y1 + tol, "{what}: sample {k} ({x}, {y}) outside tile {i}'s cell {:?}", ch[i]);
            if k > 0 {
                assert!(tr.t[k] - tr.t[k - 1] <= dt / 20.0 + 1e-9, "{what}: samples {} s apart", tr.t[k] - tr.t[k - 1]);
            }
            if let Vehicle::Particle(p) = r.vehicle {
                assert!(v <= g.value(ch[i]) + 1e-3 && v >= p.v_min - 1e-3, "{what}: speed {v} in cell {:?} (limit {})", ch[i], g.value(ch[i]));
                let e = model::ellipse(&p, v, &[plan.inputs.a[k], plan.inputs.omega[k]]);
                assert!(e <= 1.0 + 1e-9, "{what}: friction ellipse {e} at sample {k}");
            }
            k += 1;
        }
    }
    assert_eq!(k, n, "{what}: samples after the last tile");
    let [gx0, gx1, gy0, gy1] = g.cell_box(r.goal);
    let (xe, ye) = (tr.x[n - 1], tr.y[n - 1]);
    assert!(xe >= gx0 - tol && xe <= gx1 + tol && ye >= gy0 - tol && ye <= gy1 + tol, "{what}: ends at ({xe}, {ye}), off the goal cell");
}

/// The page's "empty" preset: 12×12 cells of side 4 at 2.5, start (2, 2, 0, 1), goal (10, 10).
fn page_empty() -> Request {
    let g = Grid::new(12, 12, 4.0, vec![2.5; 144]).unwrap();
    Request::new(g, [2.0, 2.0, 0.0, 1.0], Cell::new(10, 10))
}

/// The request the page sends for a core preset (identical worlds; the page leaves dt unset for
/// the particle, sets dt 2 and maxNodes 3000 for the aircraft, H 4 by default).
fn page_preset(p: &presets::Preset) -> Request {
    let mut r = Request::from_preset(p).unwrap();
    r.dt = if matches!(p.vehicle, Vehicle::Aircraft(_)) { Some(2.0) } else { None };
    if matches!(p.vehicle, Vehicle::Aircraft(_)) {
        r.max_nodes = Some(3000);
    }
    r
}

#[test]
fn the_page_presets_plan_with_the_page_options() {
    let mut scenes: Vec<(String, Request)> = vec![("empty".into(), page_empty())];
    for p in presets::all() {
        scenes.push((p.name.into(), page_preset(&p)));
    }
    // H = 1 included: a tile without look-ahead ends in the states from which every
    // continuation of j2 is feasible (tileplan::Planner::continuable); with the paper's whole
    // exit edge the page's "empty" and "lanes" found no path at H = 1, even with exact pricing.
    let hs: Vec<usize> = if long() { (1..=6).collect() } else { vec![1, 4] };
    for (name, r0) in &scenes {
        for &h in &hs {
            let mut r = r0.clone();
            r.h = h;
            let plan = tiles::plan(&r).unwrap();
            if h == 1 && matches!(r.vehicle, Vehicle::Aircraft(_)) {
                // The aircraft without look-ahead flies into the lane's corner it cannot turn in
                // (T5): no path, reported as such.
                assert!(!plan.success && plan.reason.as_deref().is_some_and(|m| m.contains("failed")), "aircraft H = 1: {:?}", plan.reason);
                continue;
            }
            eprintln!("page {name} H = {h}: cost {:.3}, {} cells, {} expanded, {} MPC solves", plan.cost, plan.channel.len(), plan.stats.expanded, plan.stats.counters.solves);
            check(&r, &plan, &format!("page {name}, H = {h}"));
        }
    }
}

#[test]
fn exact_pricing_costs_no_more_than_the_estimate_on_the_page_presets() {
    // SearchMode::Exact (lazy: the estimate orders the queue, the closed-loop TILEPLAN prices the
    // popped edges) against the default estimate pricing, H = 4: every plan checked, the exact
    // plan re-executed bit for bit (plan() errors otherwise), its cost ≤ the estimate's. The
    // open "empty" grid (ties between many channels: ≈ 380 edges priced, 7500 solves) only with
    // KINOLAB_LONG=1.
    let mut scenes: Vec<(String, Request)> = if long() { vec![("empty".into(), page_empty())] } else { Vec::new() };
    for p in presets::all() {
        scenes.push((p.name.into(), page_preset(&p)));
    }
    let mut cheaper = 0;
    for (name, r) in &scenes {
        let fast = tiles::plan(r).unwrap();
        check(r, &fast, name);
        let mut re = r.clone();
        re.search = SearchMode::Exact;
        let exact = tiles::plan(&re).unwrap();
        check(&re, &exact, &format!("{name}, exact"));
        eprintln!(
            "pricing {name}: estimate {:.3} s ({} solves), exact {:.3} s ({} solves, {} of {} expansions' edges priced)",
            fast.cost, fast.stats.counters.solves, exact.cost, exact.stats.counters.solves, exact.stats.evaluated, exact.stats.expanded
        );
        assert!(exact.cost <= fast.cost + 1e-9, "{name}: exact {} above the estimate's {}", exact.cost, fast.cost);
        assert!(exact.stats.counters.solves < tiles::MAX_SOLVES);
        cheaper += usize::from(exact.cost < 0.99 * fast.cost);
    }
    assert!(cheaper >= 1, "exact pricing found no cheaper plan on any preset");
}

#[test]
fn empty_preset_blocking_the_channel_middle_re_routes() {
    // The page's end-to-end edit: paint the middle cell of the channel as an obstacle, re-plan.
    let r = page_empty();
    let first = tiles::plan(&r).unwrap();
    check(&r, &first, "empty");
    let mid = first.channel[first.channel.len() / 2];
    let mut cells = r.grid.values().to_vec();
    cells[r.grid.index(mid)] = 0.0;
    let mut r2 = r.clone();
    r2.grid = Grid::new(12, 12, 4.0, cells).unwrap();
    let second = tiles::plan(&r2).unwrap();
    check(&r2, &second, "empty with the middle cell blocked");
    assert!(!second.channel.contains(&mid));
    let [x0, x1, y0, y1] = r.grid.cell_box(mid);
    let tr = &second.trajectory;
    for i in 0..tr.t.len() {
        let inside = tr.x[i] > x0 + 1e-3 && tr.x[i] < x1 - 1e-3 && tr.y[i] > y0 + 1e-3 && tr.y[i] < y1 - 1e-3;
        assert!(!inside, "sample {i} lies in the painted obstacle {mid:?}");
    }
}

/// A random world: `cols × rows` cells of side 4, a fifth of them obstacles, speed limits drawn
/// from the paper's {1.25, 2, 2.5, 3.5}; the start at the centre of a free cell at a low speed
/// (≤ 1, radius ≤ 1 and a braking distance ≤ 2: the clearance a cell centre gives), heading
/// within ±20° of the first move of a plain cell path; the goal a reachable free cell.
fn random_request(rng: &mut Lcg) -> Option<Request> {
    let (cols, rows) = (5 + rng.below(6), 5 + rng.below(6));
    let zones = [1.25, 2.0, 2.5, 3.5];
    let cells: Vec<f64> = (0..cols * rows).map(|_| if rng.next() < 0.2 { 0.0 } else { zones[rng.below(4)] }).collect();
    let g = Grid::new(cols, rows, 4.0, cells).unwrap();
    let free: Vec<usize> = (0..g.len()).filter(|&i| g.is_free(g.cell(i))).collect();
    if free.len() < 2 {
        return None;
    }
    let s = g.cell(free[rng.below(free.len())]);
    let t = g.cell(free[rng.below(free.len())]);
    if s == t {
        return None;
    }
    let vehicle = Vehicle::default();
    let (ch, _) = geometric_channel(&g, &vehicle, s, t)?;
    let dir = Grid::dir(ch[0], ch[1])?;
    let (cx, cy) = g.center(s);
    let theta = dir.heading() + (rng.next() - 0.5) * 40f64.to_radians();
    let v = 0.25 + 0.75 * rng.next();
    let mut r = Request::new(g, [cx, cy, theta, v], t);
    r.h = 3 + rng.below(4);
    Some(r)
}

#[test]
fn random_grids_plan_wherever_a_cell_path_exists() {
    let count = if long() { 150 } else { 10 };
    let mut rng = Lcg(2026);
    let mut done = 0;
    let mut costs = Vec::new();
    while done < count {
        let Some(r) = random_request(&mut rng) else { continue };
        let plan = tiles::plan(&r).unwrap();
        let what = format!("random grid {done}: {}×{}, H = {}, start {:?}, goal {:?}, cells {:?}", r.grid.cols(), r.grid.rows(), r.h, r.start, r.goal, r.grid.values());
        check(&r, &plan, &what);
        // Not faster than the cells allow: every cell between the start and the goal takes at
        // least d/2 (a corner cut) at its speed limit.
        let lb: f64 = plan.channel[1..plan.channel.len() - 1].iter().map(|&c| 0.5 * r.grid.cell_size() / r.grid.value(c)).sum();
        assert!(plan.cost >= lb, "{what}: cost {} below the bound {lb}", plan.cost);
        costs.push(plan.cost);
        done += 1;
    }
    eprintln!("random grids: {done} plans, costs {costs:.2?}");
}

// ---- T2–T5 (spec §5.3) ----

struct RrtRun {
    success: bool,
    cost: f64,
    mean_speed: f64,
    length: f64,
    shortcut: bool,
}

/// Length of the planar path and the time-averaged speed of a trajectory.
fn length_and_speed(tr: &kinolab::Trajectory) -> (f64, f64) {
    let n = tr.t.len();
    if n < 2 {
        return (0.0, 0.0);
    }
    let len = (1..n).map(|i| (tr.x[i] - tr.x[i - 1]).hypot(tr.y[i] - tr.y[i - 1])).sum();
    (len, (1..n).map(|i| tr.v[i] * (tr.t[i] - tr.t[i - 1])).sum::<f64>() / tr.t[n - 1])
}

fn rrt_runs(p: &presets::Preset, kind: PlannerKind, deltas: &[f64], seeds: u64, nodes: usize, shortcut: impl Fn(&Cell) -> bool) -> Vec<(f64, RrtRun)> {
    let mut out = Vec::new();
    for &delta in deltas {
        for seed in 1..=seeds {
            let mut r = Request::from_preset(p).unwrap();
            r.planner = kind;
            r.delta = delta;
            r.seed = seed;
            r.max_nodes = Some(nodes);
            let pl = tiles::plan(&r).unwrap();
            let (length, mean_speed) = if pl.success { length_and_speed(&pl.trajectory) } else { (0.0, 0.0) };
            out.push((delta, RrtRun { success: pl.success, cost: pl.cost, mean_speed, length, shortcut: pl.channel.iter().any(&shortcut) }));
        }
    }
    out
}

fn mean(v: &[f64]) -> f64 {
    v.iter().sum::<f64>() / v.len().max(1) as f64
}

fn maze_shortcut(c: &Cell) -> bool {
    (c.col == 11 || c.col == 12) && c.row == 8
}

#[test]
fn t2_t4_rrt_on_the_maze_costs_more_and_some_runs_miss_the_shortcut() {
    let p = presets::maze();
    let r = Request::from_preset(&p).unwrap();
    let tiles_plan = tiles::plan(&r).unwrap();
    check(&r, &tiles_plan, "maze");
    assert!(tiles_plan.channel.iter().any(maze_shortcut), "the tile planner takes the short-cut");
    let seeds = if long() { 20 } else { 6 };
    // The page's RRT budget (20 000 nodes): the runs that miss the short-cut take the detour.
    let runs = rrt_runs(&p, PlannerKind::Rrt, &[0.5, 1.0, 1.5], seeds, 20_000, maze_shortcut);
    let ok: Vec<&RrtRun> = runs.iter().map(|(_, r)| r).filter(|r| r.success).collect();
    assert!(ok.len() * 4 >= runs.len() * 3, "only {} of {} RRT runs reached the goal", ok.len(), runs.len());
    let costs: Vec<f64> = ok.iter().map(|r| r.cost).collect();
    let m = mean(&costs);
    let (lo, hi) = costs.iter().fold((f64::INFINITY, 0.0f64), |(a, b), &c| (a.min(c), b.max(c)));
    for delta in [0.5, 1.0, 1.5] {
        let c: Vec<f64> = runs.iter().filter(|(d, r)| *d == delta && r.success).map(|(_, r)| r.cost).collect();
        let (l, h) = c.iter().fold((f64::INFINITY, 0.0f64), |(a, b), &x| (a.min(x), b.max(x)));
        eprintln!("T2 maze δ = {delta}: RRT max {h:.2}, min {l:.2}, mean {:.2} over {} runs", mean(&c), c.len());
    }
    eprintln!("T2 maze: tiles {:.3}, RRT mean {m:.2} (+{:.0} %), min {lo:.2}, max {hi:.2}", tiles_plan.cost, 100.0 * (m / tiles_plan.cost - 1.0));
    // T2: the mean RRT cost at least 15 % above the tile planner.
    assert!(m >= 1.15 * tiles_plan.cost, "T2: RRT mean {m} vs tiles {}", tiles_plan.cost);
    // No RRT run beats the tile planner by more than the MPC's margin steps (one step per cell).
    assert!(lo >= tiles_plan.cost - 0.25 * tiles_plan.channel.len() as f64, "an RRT run at {lo}");
    // T4: a share of the runs (the spec's target ≥ 20 %) miss the short-cut, whose mouth lies
    // beside the start (row 8), not ahead of it (row 9); they form a second, higher cluster:
    // 6 of the 18 runs of the default set (33 %), costs 77–155 s against 35–57 s.
    let miss: Vec<f64> = ok.iter().filter(|r| !r.shortcut).map(|r| r.cost).collect();
    let take: Vec<f64> = ok.iter().filter(|r| r.shortcut).map(|r| r.cost).collect();
    eprintln!("T4 maze: {} of {} runs miss the short-cut, costs {miss:.2?}; the others' mean {:.2}", miss.len(), ok.len(), mean(&take));
    assert!(miss.len() * 5 >= ok.len(), "T4: only {} of {} RRT runs missed the short-cut", miss.len(), ok.len());
    let take_max = take.iter().fold(0.0f64, |a, &b| a.max(b));
    let cluster = miss.iter().all(|&c| c > 1.5 * mean(&take) && c > take_max);
    assert!(cluster, "T4: the runs missing the short-cut ({miss:?}) are not a higher cluster (others' mean {}, max {take_max})", mean(&take));
}

/// A cell of the lanes preset above the direct lane between the walls (the long way round).
fn lanes_detour(c: &Cell) -> bool {
    (8..=15).contains(&c.col) && c.row >= 5
}

#[test]
fn t3_trrt_on_the_lanes_is_faster_but_takes_longer() {
    // The paper (§V, Fig. 3(c)): along the T-RRT path "the vehicle achieves higher speeds but the
    // travel time is 5.2 % higher" than the proposed planner's, because (14) forces lower
    // curvature at higher speeds, "thus producing longer geometric paths". Measured here as the
    // time-averaged speed, the travel time and the path length, means over seeded T-RRT runs
    // (2 per δ ∈ {0.5, 1, 1.5}; 20 with KINOLAB_LONG=1) against the tile planner.
    let p = presets::lanes();
    let r = Request::from_preset(&p).unwrap();
    let tp = tiles::plan(&r).unwrap();
    check(&r, &tp, "lanes");
    assert!(!tp.channel.iter().any(lanes_detour), "the tile planner takes the direct lane: {:?}", tp.channel);
    let (tiles_len, tiles_speed) = length_and_speed(&tp.trajectory);
    let seeds = if long() { 20 } else { 2 };
    let deltas = [0.5, 1.0, 1.5];
    let runs = rrt_runs(&p, PlannerKind::TRrt, &deltas, seeds, 20_000, lanes_detour);
    let ok: Vec<&RrtRun> = runs.iter().map(|(_, r)| r).filter(|r| r.success).collect();
    assert!(ok.len() * 4 >= runs.len() * 3, "only {} of {} T-RRT runs reached the goal", ok.len(), runs.len());
    let cost = mean(&ok.iter().map(|r| r.cost).collect::<Vec<_>>());
    let speed = mean(&ok.iter().map(|r| r.mean_speed).collect::<Vec<_>>());
    let len = mean(&ok.iter().map(|r| r.length).collect::<Vec<_>>());
    let detours = ok.iter().filter(|r| r.shortcut).count();
    // Plain RRT on the same seeds, for the share of runs going round.
    let rrt = rrt_runs(&p, PlannerKind::Rrt, &deltas, seeds, 20_000, lanes_detour);
    let rrt_ok: Vec<&RrtRun> = rrt.iter().map(|(_, r)| r).filter(|r| r.success).collect();
    let rrt_detours = rrt_ok.iter().filter(|r| r.shortcut).count();
    eprintln!(
        "T3 lanes: tiles {:.3} s, {tiles_len:.1} long, mean speed {tiles_speed:.3}; T-RRT mean {cost:.2} s (+{:.1} %), {len:.1} long (+{:.0} %), mean speed {speed:.3} (+{:.0} %) over {} runs, {detours} round the fast lane; RRT {rrt_detours} of {} round",
        tp.cost,
        100.0 * (cost / tp.cost - 1.0),
        100.0 * (len / tiles_len - 1.0),
        100.0 * (speed / tiles_speed - 1.0),
        ok.len(),
        rrt_ok.len()
    );
    assert!(speed > tiles_speed, "T3: T-RRT mean speed {speed} vs tiles {tiles_speed}");
    assert!(cost > tp.cost, "T3: T-RRT mean time {cost} vs tiles {}", tp.cost);
    assert!(len > tiles_len, "T3: T-RRT mean length {len} vs tiles {tiles_len}");
    // The cost map's doing: T-RRT goes round more often than RRT on the same seeds.
    assert!(detours * rrt_ok.len() > rrt_detours * ok.len(), "T-RRT {detours}/{} vs RRT {rrt_detours}/{} round the fast lane", ok.len(), rrt_ok.len());
}

#[test]
fn t5_aircraft_channel_differs_from_the_geometric_one() {
    // The page's aircraft preset: 2 km cells (r_min = 2023 m ≈ d), cost 6 but for a cheap
    // L-shaped lane one cell wide, south along column 1 from the start, then east along row 2.
    let p = presets::aircraft();
    let r = page_preset(&p);
    let geo = geometric_channel(&r.grid, &r.vehicle, Cell::new(1, 11), r.goal).unwrap().0;
    // The geometric channel is the L with its corner cell (1, 2) …
    let corner = [Cell::new(1, 3), Cell::new(1, 2), Cell::new(2, 2)];
    assert!(geo.windows(3).any(|w| w == corner), "the geometric channel {geo:?} takes the corner");
    // … a quarter turn inside one cell, which needs r ≤ d/2 = 1000 m: the H-cost channel
    // differs from it and avoids the corner cell, at every H of the page's table.
    for h in [4, 5, 6] {
        let mut r = r.clone();
        r.h = h;
        let plan = tiles::plan(&r).unwrap();
        check(&r, &plan, &format!("aircraft, H = {h}"));
        assert_eq!(plan.stats.geometric_channel, geo);
        eprintln!("T5 H = {h}: geometric channel {:?} (cost {:.1}); H-cost channel {:?} (cost {:.1})", geo.iter().map(|c| (c.col, c.row)).collect::<Vec<_>>(), plan.stats.geometric_cost, plan.channel.iter().map(|c| (c.col, c.row)).collect::<Vec<_>>(), plan.cost);
        assert_ne!(plan.channel, geo);
        assert!(!plan.channel.contains(&Cell::new(1, 2)), "H = {h}: the H-cost channel {:?} crosses the corner cell", plan.channel);
        assert!(plan.cost > plan.stats.geometric_cost, "H = {h}: cost {} below the geometric bound {}", plan.cost, plan.stats.geometric_cost);
    }
}
