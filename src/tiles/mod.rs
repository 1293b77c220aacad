//! # Hierarchical tile planning with an MPC local planner (TILEPLAN)
//!
//! Cowlagi & Tsiotras, spec `seed002_mpc_tile_planner.md`. A uniform square grid of cells
//! ([`grid`]) gives the cell-adjacency graph; a discrete planner searches the **lifted graph** of
//! H-histories ([`lifted`]), and the cost of a lifted edge (a tile of H + 2 cells) is returned by
//! **TILEPLAN** ([`tileplan`]): an MPC ([`mpc`], clarabel) that crosses the first cell of the
//! tile and ends in a convex inner approximation of the **effective target set** ([`target`],
//! witness search on curvature-bounded paths with the speed and curvature bounds of
//! [`speed`]), applying each first input to the nonlinear model ([`model`]). The executed
//! trajectory is the concatenation of the tiles' first-cell pieces.
//!
//! The search is a weighted A* ([`HEURISTIC_WEIGHT`]) with a direction-aware heuristic on the
//! whole history ([`cost_to_go`]). By default it prices tiles with a kinematic estimate behind the
//! exact feasibility screens (speed recursion, effective target sets), and the closed-loop
//! TILEPLAN then executes the tiles of the path found, banning a tile that fails and searching
//! again; the paper's pricing of every tile by TILEPLAN is [`SearchMode::Exact`] (see
//! [`SearchMode`] for why it is not the default).
//!
//! H = 1 (invariant 4: the lifted graph is the edge graph of G) has no look-ahead: the paper's
//! target set of such a tile is the whole exit edge, and the greedy MPC then leaves cells in
//! states the next cell cannot be crossed from (no path on an open grid even with exact
//! pricing). For the particle a tile without look-ahead therefore ends in the states from
//! which every continuation is feasible ([`tileplan::Planner::with_goal`], design, conservative:
//! on the page's lanes H = 1 costs 52.3 s against 39.4 s at H = 4). The aircraft keeps the
//! paper's set; on its preset H = 1 finds no path (the lane's corner, T5).
//!
//! The baselines are kinodynamic RRT and T-RRT from [`crate::sampling`], on the same world
//! ([`rrt_system`]).
//!
//! | piece | file | spec |
//! |---|---|---|
//! | grid, edges, local frames | `grid.rs` | §1.1, §3.4 |
//! | lifted search (Dijkstra/A*, state labels, goal truncation) | `lifted.rs` | §1.2, §1.4 |
//! | speed recursion, curvature (15) | `speed.rs` | §3.5 |
//! | effective target sets, oracles, inner box | `target.rs` | §3.4, §3.6, §3.7 |
//! | particle and aircraft models, exact discretisation | `model.rs` | §2.2, §2.3, §3.3 |
//! | one MPC solve | `mpc.rs` | §3.3, §4.1, §4.4 |
//! | TILEPLAN closed loop | `tileplan.rs` | §1.3, §3.3 |
//! | RRT / T-RRT world | `rrt_system.rs` | §5.1 |
//! | presets | `presets.rs` | §5.3 |

pub mod grid;
pub mod lifted;
pub mod model;
pub mod mpc;
pub mod presets;
pub mod rrt_system;
pub mod speed;
pub mod target;
pub mod tileplan;

use crate::error::{check, Error, Result};
use crate::sampling::{self, TRrt, Variant};
use grid::{Cell, Grid};
use lifted::{Budget, SearchStatus, Tile};
use model::{State, Vehicle};
use rrt_system::{CostMap, GridSystem};
use std::collections::HashSet;
use crate::trajectory::{Trajectory, TrajectoryPoint};
use tileplan::{Counters, Planner as TilePlanner, Settings};

/// Largest H.
pub const MAX_H: usize = 6;
/// Largest node budget.
pub const MAX_NODES: usize = 200_000;

/// How the lifted search prices a tile.
///
/// The paper prices every H-history with TILEPLAN itself (§1.4, [`SearchMode::Exact`]). One
/// closed-loop TILEPLAN takes 10–40 MPC solves. Priced lazily (only the edges the search pops),
/// the page's presets need 434–734 solves (lanes 468, maze 434, aircraft 734; 1.8–2.6× the time
/// of the estimate), but an open grid, where very many channels tie, pops ≈ 380 edges (the
/// page's "empty": 7500 solves, near the work guard [`MAX_SOLVES`]). The default is therefore
/// the cheap [`SearchMode::Fast`] pricing (spec §7 "performance guards"), with the closed-loop
/// TILEPLAN run on the tiles of the path found, so every executed trajectory is still the MPC's
/// and is checked; exact pricing is the option (`pricing: "exact"` in the binding), never
/// costlier on the presets (maze 32.026 s against 33.757 s).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SearchMode {
    /// Closed-loop TILEPLAN prices every lifted edge the search relies on (the paper, §1.4:
    /// "the transition cost of an H-history is assigned by solving" TILEPLAN), lazily
    /// ([`lifted::search`]): an expansion pushes its successor edges at the price of
    /// [`tileplan::Planner::estimate`], and TILEPLAN (memoised) runs only on the edges popped,
    /// so the edges never reached are never solved. The state labels of the search are the
    /// executed states, so the path found is executed exactly as priced. Capped by
    /// [`MAX_SOLVES`].
    Exact,
    /// The §7 "fast search" guard: the search prices tiles with a single open-loop MPC
    /// ([`tileplan::Planner::plan_tile_open_loop`]: t1 where the N_min prediction crosses the
    /// exit line), then the closed-loop TILEPLAN executes the tiles of the path found; a tile
    /// that fails there is banned and the search repeated (at most [`MAX_RESEARCH`] times).
    OpenLoop,
    /// Like [`SearchMode::OpenLoop`] with the kinematic surrogate
    /// [`tileplan::Planner::estimate`] in place of the MPC (no solves during the search; the
    /// default).
    Fast,
}

/// Largest number of MPC solves of one tile-planner request (the work guard: about 2 s
/// natively). Running out is reported like an exhausted search budget.
pub const MAX_SOLVES: usize = 12_000;

/// Weight of the heuristic (weighted A*): the path found costs at most this factor more than
/// the cheapest one under the search's pricing. An open grid has very many channels of nearly
/// equal cost (and 3^(H−1) histories per cell pair), which plain A* would all expand.
pub const HEURISTIC_WEIGHT: f64 = 1.25;

/// Largest number of repeated searches in [`SearchMode::Fast`].
pub const MAX_RESEARCH: usize = 10;

/// Which planner.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum PlannerKind {
    /// The hierarchical tile planner (default).
    Tiles,
    /// Kinodynamic RRT.
    Rrt,
    /// T-RRT with the "go fast" cost map.
    TRrt,
}

/// A planning request. Defaults: H = 4, Δt = 0.25 s (particle) or 2 s (aircraft), δ = 1,
/// seed 1, node budget 3000 lifted expansions (tiles) or 20 000 tree nodes (RRT), fast search.
#[derive(Debug, Clone, PartialEq)]
pub struct Request {
    /// The world.
    pub grid: Grid,
    /// Start state (x, y, θ, v); v is ignored for the aircraft (v = v_cr).
    pub start: State,
    /// Goal cell.
    pub goal: Cell,
    /// The vehicle.
    pub vehicle: Vehicle,
    /// Which planner.
    pub planner: PlannerKind,
    /// Cells traversed per tile, 1 … 6.
    pub h: usize,
    /// MPC step (None: the vehicle's default).
    pub dt: Option<f64>,
    /// RRT extension time δ.
    pub delta: f64,
    /// RRT seed.
    pub seed: u64,
    /// Budget: lifted expansions (tiles) or tree nodes (RRT); None: the default.
    pub max_nodes: Option<usize>,
    /// How the search prices tiles (default [`SearchMode::Fast`]).
    pub search: SearchMode,
}

impl Request {
    /// A request with the defaults on a grid.
    pub fn new(grid: Grid, start: State, goal: Cell) -> Self {
        Self {
            grid,
            start,
            goal,
            vehicle: Vehicle::default(),
            planner: PlannerKind::Tiles,
            h: 4,
            dt: None,
            delta: 1.0,
            seed: 1,
            max_nodes: None,
            search: SearchMode::Fast,
        }
    }

    /// The request of a preset.
    pub fn from_preset(p: &presets::Preset) -> Result<Self> {
        let grid = Grid::new(p.cols, p.rows, p.cell_size, p.cells.clone())?;
        let mut r = Self::new(grid, p.start, p.goal);
        r.vehicle = p.vehicle;
        r.dt = Some(p.dt);
        Ok(r)
    }
}

/// The inputs of the executed trajectory, one per sample of [`Plan::trajectory`], each held
/// from its sample to the next.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Inputs {
    /// Acceleration input (m/s²).
    pub a: Vec<f64>,
    /// Turn-rate input (rad/s).
    pub omega: Vec<f64>,
}

/// The executed trajectory while it is built: the motion and its inputs, sample by sample.
#[derive(Default)]
struct Run {
    trajectory: Trajectory,
    inputs: Inputs,
}

impl Run {
    fn push(&mut self, t: f64, x: &State, u: &[f64; 2]) {
        self.trajectory.push(TrajectoryPoint { t, x: x[0], y: x[1], theta: x[2], v: x[3] });
        self.inputs.a.push(u[0]);
        self.inputs.omega.push(u[1]);
    }
}

/// One executed tile.
#[derive(Debug, Clone, PartialEq)]
pub struct TileRecord {
    /// The tile.
    pub tile: Tile,
    /// Start and end time on the trajectory.
    pub t0: f64,
    /// End time.
    pub t1: f64,
    /// Transition cost A.
    pub cost: f64,
    /// N_min of the MPC.
    pub n_min: usize,
    /// MPC solves.
    pub solves: usize,
    /// Largest dynamics residual of the MPC solves (invariant 14).
    pub residual: f64,
    /// Largest friction-ellipse value with the frozen speed (invariant 15).
    pub mpc_ellipse: f64,
    /// Whether a solve was only AlmostSolved.
    pub almost: bool,
    /// The state on leaving j1.
    pub end: State,
    /// The inner target box X̂1.
    pub terminal: mpc::Terminal,
    /// The MPC predictions (positions) of each step.
    pub predictions: Vec<Vec<(f64, f64)>>,
}

/// The RRT tree, for drawing.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct TreeDraw {
    /// Node positions.
    pub x: Vec<f64>,
    /// Node positions.
    pub y: Vec<f64>,
    /// Parent index (−1 for the root).
    pub parent: Vec<i64>,
}

/// Counters and diagnostics.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Stats {
    /// Lifted vertices expanded.
    pub expanded: usize,
    /// Tiles evaluated during the search.
    pub evaluated: usize,
    /// The local planner's counters.
    pub counters: Counters,
    /// j1 of every expanded lifted vertex, in order (the search animation).
    pub order: Vec<Cell>,
    /// The channel of the single-edge Dijkstra without vehicle constraints (Fig. 5, black).
    pub geometric_channel: Vec<Cell>,
    /// Its cost (cell-crossing time d/v_max, or c_j·d/v_cr for the aircraft).
    pub geometric_cost: f64,
    /// RRT: tree nodes, iterations, invalid and rejected extensions.
    pub nodes: usize,
    /// RRT iterations.
    pub iterations: usize,
    /// RRT extensions rejected as invalid.
    pub invalid: usize,
    /// T-RRT transition-test rejections.
    pub rejected: usize,
}

/// The result of [`plan`].
#[derive(Debug, Clone, PartialEq)]
pub struct Plan {
    /// Whether the goal cell was reached.
    pub success: bool,
    /// Why not, when not.
    pub reason: Option<String>,
    /// Travel time (particle, RRT) or the integrated workspace cost (aircraft).
    pub cost: f64,
    /// The cells crossed, start to goal.
    pub channel: Vec<Cell>,
    /// The executed trajectory, densely sampled (≥ 20 sub-steps per MPC step or per δ): the
    /// vehicle's position, heading (continuous) and speed.
    pub trajectory: Trajectory,
    /// The inputs held from each sample of `trajectory`.
    pub inputs: Inputs,
    /// The executed tiles (tile planner).
    pub tiles: Vec<TileRecord>,
    /// Diagnostics.
    pub stats: Stats,
    /// The RRT tree (RRT planners).
    pub tree: Option<TreeDraw>,
}

fn validate(r: &Request) -> Result<(Settings, usize)> {
    let g = &r.grid;
    check::count("H", r.h, 1, MAX_H)?;
    let names = ["start.x", "start.y", "start.theta", "start.v"];
    for (n, v) in names.iter().zip(r.start) {
        check::bounded(n, v, 1e9)?;
    }
    let Some(sc) = g.cell_at(r.start[0], r.start[1]) else {
        return Err(Error::invalid(format!("start ({}, {}) is outside the grid", r.start[0], r.start[1])));
    };
    if !g.is_free(sc) {
        return Err(Error::invalid(format!("start ({}, {}) is in an obstacle (cell {}, {})", r.start[0], r.start[1], sc.col, sc.row)));
    }
    if !g.contains(r.goal) {
        return Err(Error::invalid(format!("goal cell ({}, {}) is outside the {}×{} grid", r.goal.col, r.goal.row, g.cols(), g.rows())));
    }
    if !g.is_free(r.goal) {
        return Err(Error::invalid(format!("goal cell ({}, {}) is an obstacle", r.goal.col, r.goal.row)));
    }
    let default_dt = match r.vehicle {
        Vehicle::Particle(p) => {
            check::positive("vehicle.fLat", p.f_lat)?;
            check::bounded("vehicle.fLat", p.f_lat, 1e6)?;
            check::positive("vehicle.fLon", p.f_lon)?;
            check::bounded("vehicle.fLon", p.f_lon, 1e6)?;
            check::positive("vehicle.vMin", p.v_min)?;
            check::non_negative("vehicle.epsilon", p.eps)?;
            if p.eps >= 1.0 {
                return Err(Error::invalid(format!("vehicle.epsilon must be < 1 (got {})", p.eps)));
            }
            let vmax = g.value(sc);
            if r.start[3] < p.v_min || r.start[3] > vmax {
                return Err(Error::invalid(format!(
                    "start.v must lie in [vMin, speed limit of the start cell] = [{}, {}] (got {})",
                    p.v_min, vmax, r.start[3]
                )));
            }
            if p.v_min >= g.max_value() {
                return Err(Error::invalid(format!("vehicle.vMin ({}) must be below the largest speed limit ({})", p.v_min, g.max_value())));
            }
            0.25
        }
        Vehicle::Aircraft(a) => {
            check::positive("vehicle.vCruise", a.v_cr)?;
            check::bounded("vehicle.vCruise", a.v_cr, 1e4)?;
            check::positive("vehicle.g", a.g)?;
            if !(a.phi_min.is_finite() && a.phi_min < 0.0 && a.phi_min > -1.5) {
                return Err(Error::invalid(format!("vehicle.phiMin must lie in (−1.5, 0) rad (got {})", a.phi_min)));
            }
            if !(a.phi_max.is_finite() && a.phi_max > 0.0 && a.phi_max < 1.5) {
                return Err(Error::invalid(format!("vehicle.phiMax must lie in (0, 1.5) rad (got {})", a.phi_max)));
            }
            2.0
        }
    };
    let dt = match r.dt {
        Some(dt) => {
            check::positive("dt", dt)?;
            check::bounded("dt", dt, 1e4)?
        }
        None => default_dt,
    };
    check::positive("delta", r.delta)?;
    check::bounded("delta", r.delta, 1e4)?;
    let default_nodes = if r.planner == PlannerKind::Tiles { 3000 } else { 20_000 };
    let margin = if matches!(r.vehicle, Vehicle::Aircraft(_)) { 2 } else { 1 };
    let nodes = check::count("maxNodes", r.max_nodes.unwrap_or(default_nodes), 1, MAX_NODES)?;
    let settings = Settings { dt, margin, wall_margin: 0.02, resolution: target::Resolution::default(), passes: 2 };
    Ok((settings, nodes))
}

/// Plain Dijkstra on the cell graph with the cost of crossing each departed cell
/// (d / v_max for the particle, c_j·d / v_cr for the aircraft): the "geometric" channel.
pub fn geometric_channel(grid: &Grid, vehicle: &Vehicle, start: Cell, goal: Cell) -> Option<(Vec<Cell>, f64)> {
    let d = grid.cell_size();
    let cost = |c: Cell| match vehicle {
        Vehicle::Particle(_) => d / grid.value(c),
        Vehicle::Aircraft(a) => grid.value(c) * d / a.v_cr,
    };
    let r = lifted::search(grid, start, goal, 1, (), Budget { max_expansions: usize::MAX, max_evaluations: usize::MAX }, |t, _| Some((cost(t.cells[0]), ())), lifted::eager(), |_, _: &[Cell]| 0.0);
    (r.status == SearchStatus::Found).then_some((r.channel, r.cost))
}

/// The heuristic of the lifted search, direction-aware: `to_go[4·cell + dir]` is the cheapest
/// cost from entering `cell` travelling along `dir` to the goal, when each cell is crossed as
/// fast as [`tileplan::Planner::estimate`] could (see [`cell_crossing`]), turns included.
pub fn cost_to_go(grid: &Grid, vehicle: &Vehicle, goal: Cell) -> Vec<f64> {
    use grid::Dir;
    use std::cmp::Reverse;
    let cross = cell_crossing(grid, vehicle);
    let dir_index = |d: Dir| Dir::ALL.iter().position(|&x| x == d).unwrap_or(0);
    let mut dist = vec![f64::INFINITY; 4 * grid.len()];
    let mut heap = std::collections::BinaryHeap::new();
    if grid.is_free(goal) {
        for a in 0..4 {
            dist[4 * grid.index(goal) + a] = 0.0;
            heap.push((Reverse(0u64), 4 * grid.index(goal) + a));
        }
    }
    // Non-negative f64 bit patterns order like the numbers. State (n, b): entering n along b;
    // its predecessors are (c, a) with n = c + b, a not opposite to b.
    while let Some((Reverse(bits), s)) = heap.pop() {
        let dn = f64::from_bits(bits);
        if dn > dist[s] {
            continue;
        }
        let (n, b) = (grid.cell(s / 4), Dir::ALL[s % 4]);
        let Some(c) = grid.step(n, b.left().left()) else { continue };
        if !grid.is_free(c) || c == goal {
            continue;
        }
        for a in Dir::ALL {
            if a == b.left().left() {
                continue;
            }
            let i = 4 * grid.index(c) + dir_index(a);
            let nd = dn + cross(c, Some(a), b);
            if nd < dist[i] {
                dist[i] = nd;
                heap.push((Reverse(nd.to_bits()), i));
            }
        }
    }
    dist
}

/// The lower bound of [`cost_to_go`] for crossing one cell entered along `a` (`None`: the start
/// cell, free) and left along `b`: straight across (length d) at the cell's speed limit, or a
/// quarter turn (length πd/4) at the speed limit capped by the turn speed √(f_lat·d/2) of the
/// kinematic estimate (particle); the same lengths at v_cr weighted by the cell cost (aircraft).
pub fn cell_crossing<'a>(grid: &'a Grid, vehicle: &'a Vehicle) -> impl Fn(Cell, Option<grid::Dir>, grid::Dir) -> f64 + 'a {
    let d = grid.cell_size();
    let quarter = std::f64::consts::FRAC_PI_4 * d;
    move |c: Cell, a: Option<grid::Dir>, b: grid::Dir| {
        let Some(a) = a else { return 0.0 };
        let turn = a != b;
        let len = if turn { quarter } else { d };
        match vehicle {
            Vehicle::Particle(p) => {
                let v = grid.value(c);
                len / if turn { v.min((p.f_lat * d / 2.0).sqrt()) } else { v }
            }
            Vehicle::Aircraft(ac) => grid.value(c) * len / ac.v_cr,
        }
    }
}

fn failure(reason: String, stats: Stats) -> Plan {
    Plan {
        success: false,
        reason: Some(reason),
        cost: 0.0,
        channel: Vec::new(),
        trajectory: Trajectory::default(),
        inputs: Inputs::default(),
        tiles: Vec::new(),
        stats,
        tree: None,
    }
}

/// Plans from the start state to the goal cell with the requested planner. Bad input is an
/// error; "no path" is a plan with `success = false` and the reason.
pub fn plan(r: &Request) -> Result<Plan> {
    let (settings, nodes) = validate(r)?;
    let grid = &r.grid;
    let start_cell = grid.cell_at(r.start[0], r.start[1]).ok_or_else(|| Error::invalid("start is outside the grid"))?;
    let mut start = r.start;
    if let Vehicle::Aircraft(a) = r.vehicle {
        start[3] = a.v_cr;
    }
    let mut stats = Stats::default();
    if let Some((ch, c)) = geometric_channel(grid, &r.vehicle, start_cell, r.goal) {
        stats.geometric_channel = ch;
        stats.geometric_cost = c;
    } else {
        return Ok(failure("the goal cell cannot be reached from the start cell through free cells".into(), stats));
    }
    match r.planner {
        PlannerKind::Tiles => plan_tiles(r, settings, nodes, start, start_cell, stats),
        PlannerKind::Rrt | PlannerKind::TRrt => plan_rrt(r, nodes, start, stats),
    }
}

fn plan_tiles(r: &Request, settings: Settings, nodes: usize, start: State, start_cell: Cell, mut stats: Stats) -> Result<Plan> {
    let grid = &r.grid;
    let mut tp = TilePlanner::new(grid, r.vehicle, settings).with_goal(r.goal);
    let to_go = cost_to_go(grid, &r.vehicle, r.goal);
    // Along the history j0, j1 … j_L: the cells j1 … j_{L−1} crossed (turns known), then the
    // cost to go from entering j_L.
    let cross = cell_crossing(grid, &r.vehicle);
    let dir_index = |d: grid::Dir| grid::Dir::ALL.iter().position(|&x| x == d).unwrap_or(0);
    let heuristic = |e: Option<Cell>, h: &[Cell]| {
        let Some(&last) = h.last() else { return 0.0 };
        let n = h.len() - 1;
        let mut sum = 0.0;
        for i in 0..n {
            let prev = if i == 0 { e } else { Some(h[i - 1]) };
            let a = prev.and_then(|p| Grid::dir(p, h[i]));
            let Some(b) = Grid::dir(h[i], h[i + 1]) else { return 0.0 };
            sum += cross(h[i], a, b);
        }
        let prev = if n == 0 { e } else { Some(h[n - 1]) };
        let to = match prev.and_then(|p| Grid::dir(p, last)) {
            Some(a) => to_go.get(4 * grid.index(last) + dir_index(a)).copied().unwrap_or(0.0),
            None => (0..4).filter_map(|a| to_go.get(4 * grid.index(last) + a)).copied().fold(f64::INFINITY, f64::min),
        };
        HEURISTIC_WEIGHT * if to.is_finite() {
            sum + to
        } else {
            sum
        }
    };
    let budget = Budget { max_expansions: nodes, max_evaluations: nodes.saturating_mul(3) };
    let mut banned: HashSet<Tile> = HashSet::new();
    let mut failures: Vec<String> = Vec::new();
    let mut attempt = 0;
    let (res, mut traj, records, cost) = loop {
        let mode = r.search;
        let res = {
            let tpc = std::cell::RefCell::new(&mut tp);
            let price = |tile: &Tile, x: &State| {
                let mut tp = tpc.borrow_mut();
                if banned.contains(tile) || tp.counters.solves >= MAX_SOLVES {
                    return None;
                }
                match mode {
                    SearchMode::Exact => tp.plan_tile(tile, x, false).ok().map(|o| (o.cost, o.end)),
                    SearchMode::OpenLoop => tp.plan_tile_open_loop(tile, x).ok().map(|o| (o.cost, o.end)),
                    SearchMode::Fast => tp.estimate(tile, x).ok(),
                }
            };
            // Exact: lazy pricing, the estimate orders the queue and TILEPLAN prices the popped edges.
            let estimate = (mode == SearchMode::Exact).then_some(|tile: &Tile, x: &State| {
                if banned.contains(tile) {
                    return None;
                }
                tpc.borrow_mut().estimate(tile, x).ok().map(|(a, _)| a)
            });
            lifted::search(grid, start_cell, r.goal, r.h, start, budget, price, estimate, heuristic)
        };
        stats.expanded += res.expanded;
        stats.evaluated += res.evaluated;
        if stats.order.len() < lifted::MAX_ORDER {
            stats.order.extend(res.order.iter().take(lifted::MAX_ORDER - stats.order.len()));
        }
        let why = |s: &str, failures: &[String]| if failures.is_empty() { s.to_string() } else { format!("{s}; tiles failing in execution: {}", failures.join("; ")) };
        match res.status {
            SearchStatus::Found => {}
            SearchStatus::NoPath if tp.counters.solves >= MAX_SOLVES => {
                stats.counters = tp.counters;
                return Ok(failure(
                    why(&format!("work budget exhausted ({MAX_SOLVES} MPC solves, {} lifted vertices expanded, {} tiles evaluated)", stats.expanded, stats.evaluated), &failures),
                    stats,
                ));
            }
            SearchStatus::NoPath => {
                stats.counters = tp.counters;
                return Ok(failure(
                    why(&format!(
                        "no feasible tile sequence to the goal (H = {}: {} lifted vertices expanded, {} tiles evaluated, {} rejected by the speed bounds, {} by empty target sets)",
                        r.h, stats.expanded, stats.evaluated, tp.counters.speed_rejects, tp.counters.target_rejects
                    ), &failures),
                    stats,
                ));
            }
            SearchStatus::BudgetExhausted => {
                stats.counters = tp.counters;
                return Ok(failure(
                    why(&format!("search budget exhausted ({} lifted vertices expanded, {} tiles evaluated; raise maxNodes)", res.expanded, res.evaluated), &failures),
                    stats,
                ));
            }
        }
        // Execute the tiles along the path with the closed-loop TILEPLAN, recording.
        let mut traj = Run::default();
        let mut records = Vec::new();
        let mut x = start;
        let mut t = 0.0;
        let mut cost = 0.0;
        let mut failed = None;
        for (i, tile) in res.tiles.iter().enumerate() {
            let o = match tp.plan_tile(tile, &x, true) {
                Ok(o) => o,
                Err(e) => {
                    failed = Some((i, e, x));
                    break;
                }
            };
            if mode == SearchMode::Exact && (o.cost.to_bits() != res.tile_costs[i].to_bits() || o.end != res.labels[i + 1]) {
                return Err(Error::numerical(format!("tile {i} is not reproducible on re-execution")));
            }
            let skip = usize::from(i > 0);
            for k in skip..o.samples.t.len() {
                let u = o.samples.u.get(k).copied().unwrap_or([0.0, 0.0]);
                traj.push(t + o.samples.t[k], &o.samples.x[k], &u);
            }
            records.push(TileRecord {
                tile: tile.clone(),
                t0: t,
                t1: t + o.t1,
                cost: o.cost,
                n_min: o.n_min,
                solves: o.solves,
                residual: o.residual,
                mpc_ellipse: o.mpc_ellipse,
                almost: o.almost,
                end: o.end,
                terminal: o.terminal,
                predictions: o.predictions,
            });
            t += o.t1;
            cost += o.cost;
            x = o.end;
        }
        match failed {
            None => break (res, traj, records, cost),
            Some((i, e, x)) => {
                if mode == SearchMode::Exact {
                    return Err(Error::numerical(format!("tile {i} failed on re-execution: {e}")));
                }
                let c = res.tiles[i].cells[0];
                failures.push(format!("cell ({}, {}) from ({:.3}, {:.3}, {:.3} rad, v {:.3}): {e}", c.col, c.row, x[0], x[1], x[2], x[3]));
                banned.insert(res.tiles[i].clone());
                attempt += 1;
                if attempt > MAX_RESEARCH {
                    stats.counters = tp.counters;
                    return Ok(failure(why("the closed-loop TILEPLAN failed on every path found", &failures), stats));
                }
            }
        }
    };
    stats.counters = tp.counters;
    if res.tiles.is_empty() {
        traj.push(0.0, &start, &[0.0, 0.0]);
    }
    verify_trajectory(grid, &r.vehicle, &traj, &res.channel, r.goal)?;
    Ok(Plan { success: true, reason: None, cost, channel: res.channel, trajectory: traj.trajectory, inputs: traj.inputs, tiles: records, stats, tree: None })
}

/// Invariant 24 on the concatenated trajectory: inside the union of the channel's cells, within
/// each cell's speed limit, finite, ending on the goal cell's boundary or inside it.
fn verify_trajectory(grid: &Grid, vehicle: &Vehicle, run: &Run, channel: &[Cell], goal: Cell) -> Result<()> {
    let (tr, u) = (&run.trajectory, &run.inputs);
    tr.check("the executed trajectory", std::f64::consts::PI)?;
    let d = grid.cell_size();
    let tol = 1e-3 * d;
    let in_box = |c: &Cell, x: f64, y: f64| {
        let [x0, x1, y0, y1] = grid.cell_box(*c);
        x >= x0 - tol && x <= x1 + tol && y >= y0 - tol && y <= y1 + tol
    };
    for i in 0..tr.t.len() {
        let (x, y, v) = (tr.x[i], tr.y[i], tr.v[i]);
        if ![tr.t[i], x, y, tr.theta[i], v, u.a[i], u.omega[i]].iter().all(|z| z.is_finite()) {
            return Err(Error::numerical("the trajectory contains a non-finite value"));
        }
        let cells: Vec<&Cell> = channel.iter().filter(|c| in_box(c, x, y)).collect();
        if cells.is_empty() {
            return Err(Error::numerical(format!("the trajectory leaves the channel at t = {:.3}", tr.t[i])));
        }
        if let Vehicle::Particle(_) = vehicle {
            let limit = cells.iter().map(|c| grid.value(**c)).fold(0.0, f64::max);
            if v > limit + 1e-3 {
                return Err(Error::numerical(format!("speed {v:.4} above the limit {limit} at t = {:.3}", tr.t[i])));
            }
        }
    }
    if let (Some(&x), Some(&y)) = (tr.x.last(), tr.y.last()) {
        if !in_box(&goal, x, y) {
            return Err(Error::numerical("the trajectory does not end at the goal cell"));
        }
    }
    Ok(())
}

fn plan_rrt(r: &Request, nodes: usize, start: State, mut stats: Stats) -> Result<Plan> {
    let grid = &r.grid;
    let sys = GridSystem::new(grid, r.vehicle, r.goal, CostMap::InverseSpeed);
    if !sys.valid(&start, 0.0) {
        return Err(Error::invalid("start state is not valid (speed above the start cell's limit)"));
    }
    let cfg = sampling::Config {
        delta: r.delta,
        seed: r.seed,
        max_nodes: nodes,
        max_iterations: nodes.saturating_mul(5),
        variant: if r.planner == PlannerKind::TRrt { Variant::TRrt(TRrt::default()) } else { Variant::Rrt },
        ..sampling::Config::default()
    };
    let out = sampling::run(&sys, start, &cfg);
    stats.nodes = out.nodes.len();
    stats.iterations = out.iterations;
    stats.invalid = out.invalid;
    stats.rejected = out.rejected;
    let tree = TreeDraw {
        x: out.nodes.iter().map(|n| n.state[0]).collect(),
        y: out.nodes.iter().map(|n| n.state[1]).collect(),
        parent: out.nodes.iter().map(|n| n.parent.map_or(-1, |p| p as i64)).collect(),
    };
    if out.status != sampling::Status::Reached {
        let mut p = failure(
            format!("the tree did not reach the goal cell ({} nodes, {} iterations; raise maxNodes)", out.nodes.len(), out.iterations),
            stats,
        );
        p.tree = Some(tree);
        return Ok(p);
    }
    // Dense re-integration of the path edges, and the channel.
    let mut traj = Run::default();
    let mut t = 0.0;
    traj.push(0.0, &start, &[0.0, 0.0]);
    let mut channel: Vec<Cell> = Vec::new();
    let push_cell = |x: f64, y: f64, ch: &mut Vec<Cell>| {
        if let Some(c) = grid.cell_at(x, y) {
            if ch.last() != Some(&c) {
                ch.push(c);
            }
        }
    };
    push_cell(start[0], start[1], &mut channel);
    for w in out.path.windows(2) {
        let (a, b) = (&out.nodes[w[0]], &out.nodes[w[1]]);
        let u = b.input.unwrap_or([0.0, 0.0]);
        if let Some(last) = traj.inputs.a.last_mut() {
            *last = u[0];
        }
        if let Some(last) = traj.inputs.omega.last_mut() {
            *last = u[1];
        }
        let n = sys.sub_steps(r.delta);
        let steps = ((b.duration / r.delta) * n as f64).round().max(1.0) as usize;
        let xs = sys.integrate(&a.state, &u, b.duration, steps);
        let h = b.duration / steps as f64;
        for (k, x) in xs.iter().enumerate().skip(1) {
            traj.push(t + k as f64 * h, x, &u);
            push_cell(x[0], x[1], &mut channel);
        }
        t += b.duration;
    }
    Ok(Plan { success: true, reason: None, cost: out.cost, channel, trajectory: traj.trajectory, inputs: traj.inputs, tiles: Vec::new(), stats, tree: Some(tree) })
}
