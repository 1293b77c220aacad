//! `planTiles`: the hierarchical tile planner with the MPC local planner, and the RRT / T-RRT
//! baselines on the same map (core: [`crate::tiles`], [`crate::sampling`]).

use super::parse;
use super::to_js::{to_js, Samples, Trajectory};
use crate::error::Error;
use crate::tiles::grid::{Cell, Grid};
use crate::tiles::model::{Aircraft, Particle, Vehicle};
use crate::tiles::{self, PlannerKind, Request, SearchMode};
use serde::{Deserialize, Serialize};
use tsify::Tsify;
use wasm_bindgen::prelude::*;

/// The world of {@link planTiles}: `cells` row-major, row 0 at the bottom (y up); cell (col, row)
/// covers [col·cellSize, (col+1)·cellSize] × [row·cellSize, (row+1)·cellSize]. A value 0 is an
/// obstacle, a value > 0 the cell's speed limit (particle) or its cost rate (aircraft).
#[derive(Deserialize, Tsify)]
#[serde(rename_all = "camelCase", deny_unknown_fields)]
struct TilesGrid {
    cols: usize, rows: usize,
    cell_size: f64,
    cells: Vec<f64>,
}

/// Start pose and speed (v defaults to vMin; ignored for the aircraft, which flies at v_cr).
#[derive(Deserialize, Tsify)]
#[serde(deny_unknown_fields)]
struct TilesStart {
    x: f64, y: f64, theta: f64,
    #[tsify(optional)]
    v: Option<f64>,
}

/// A cell: column (0 at the left) and row (0 at the bottom).
#[derive(Deserialize, Tsify)]
#[serde(deny_unknown_fields)]
struct TilesGoal {
    col: usize, row: usize,
}

/// The vehicle model of {@link planTiles}.
#[derive(Deserialize, Tsify, Clone, Copy, PartialEq)]
#[serde(rename_all = "lowercase")]
enum TilesModel {
    Particle,
    Aircraft,
}

/// Vehicle (default particle, fLat 1, fLon 0.25, vMin 0.25; aircraft: v_cr 85 m/s, bank −45°…20°).
#[derive(Deserialize, Tsify, Default)]
#[serde(rename_all = "camelCase", deny_unknown_fields)]
struct TilesVehicle {
    #[tsify(optional)]
    model: Option<TilesModel>,
    #[tsify(optional)]
    f_lat: Option<f64>,
    #[tsify(optional)]
    f_lon: Option<f64>,
    #[tsify(optional)]
    v_min: Option<f64>,
}

/// The planner of {@link planTiles}.
#[derive(Deserialize, Tsify, Clone, Copy)]
#[serde(rename_all = "kebab-case")]
enum TilesPlanner {
    Tiles,
    Rrt,
    TRrt,
}

/// How the tile planner prices the lifted edges of {@link planTiles}.
#[derive(Deserialize, Tsify, Clone, Copy)]
#[serde(rename_all = "lowercase")]
enum TilesPricing {
    /// A kinematic estimate during the search, TILEPLAN on the path found (default, fast).
    Estimate,
    /// TILEPLAN on every edge the search pops (lazy: the estimate orders the queue); slower,
    /// never costlier than the estimate on the presets.
    Exact,
}

/// Options of {@link planTiles}.
#[derive(Deserialize, Tsify)]
#[serde(rename_all = "camelCase", deny_unknown_fields)]
struct TilesOptions {
    grid: TilesGrid,
    start: TilesStart,
    /// Goal cell.
    goal: TilesGoal,
    #[tsify(optional)]
    vehicle: Option<TilesVehicle>,
    /// Planner (default "tiles").
    #[tsify(optional)]
    planner: Option<TilesPlanner>,
    /// Cells traversed per tile, 1 … 6 (default 4). With H = 1 (no look-ahead) a particle tile
    /// ends only in states from which every continuation of the next cell is feasible (slower).
    #[serde(rename = "H")]
    #[tsify(optional)]
    h: Option<usize>,
    /// MPC step (s; default 0.25, aircraft 2).
    #[tsify(optional)]
    dt: Option<f64>,
    /// RRT extension time δ (s; default 1).
    #[tsify(optional)]
    delta: Option<f64>,
    /// RRT seed (default 1).
    #[tsify(optional)]
    seed: Option<f64>,
    /// Budget: lifted vertices expanded (tiles, default 3000) or tree nodes (RRT, default 20000).
    #[tsify(optional)]
    max_nodes: Option<usize>,
    /// Edge pricing of the tile planner (default "estimate").
    #[tsify(optional)]
    pricing: Option<TilesPricing>,
}

/// A cell as [col, row].
fn pair(c: &Cell) -> [usize; 2] {
    [c.col, c.row]
}

fn pairs(cs: &[Cell]) -> Vec<[usize; 2]> {
    cs.iter().map(pair).collect()
}

fn request(o: TilesOptions) -> Result<Request, Error> {
    let grid = Grid::new(o.grid.cols, o.grid.rows, o.grid.cell_size, o.grid.cells)?;
    let vo = o.vehicle.unwrap_or_default();
    let vehicle = match vo.model.unwrap_or(TilesModel::Particle) {
        TilesModel::Particle => {
            let d = Particle::default();
            Vehicle::Particle(Particle {
                f_lat: vo.f_lat.unwrap_or(d.f_lat),
                f_lon: vo.f_lon.unwrap_or(d.f_lon),
                v_min: vo.v_min.unwrap_or(d.v_min),
                ..d
            })
        }
        TilesModel::Aircraft => Vehicle::Aircraft(Aircraft::default()),
    };
    let v = match (o.start.v, vehicle) {
        (Some(v), _) => v,
        (None, Vehicle::Particle(p)) => p.v_min,
        (None, Vehicle::Aircraft(a)) => a.v_cr,
    };
    let mut r = Request::new(grid, [o.start.x, o.start.y, o.start.theta, v], Cell::new(o.goal.col, o.goal.row));
    r.vehicle = vehicle;
    r.planner = match o.planner.unwrap_or(TilesPlanner::Tiles) {
        TilesPlanner::Tiles => PlannerKind::Tiles,
        TilesPlanner::Rrt => PlannerKind::Rrt,
        TilesPlanner::TRrt => PlannerKind::TRrt,
    };
    if let Some(h) = o.h {
        r.h = h;
    }
    r.dt = o.dt;
    if let Some(d) = o.delta {
        r.delta = d;
    }
    if let Some(s) = o.seed {
        if !(s.is_finite() && s >= 0.0 && s.fract() == 0.0 && s <= 9_007_199_254_740_991.0) {
            return Err(Error::invalid(format!("seed must be a non-negative integer (got {s})")));
        }
        r.seed = s as u64;
    }
    r.max_nodes = o.max_nodes;
    r.search = match o.pricing.unwrap_or(TilesPricing::Estimate) {
        TilesPricing::Estimate => SearchMode::Fast,
        TilesPricing::Exact => SearchMode::Exact,
    };
    Ok(r)
}

/// The state on leaving j1.
#[derive(Serialize, Tsify)]
struct TileEnd {
    x: f64, y: f64, theta: f64, v: f64,
}

/// The target box X̂1: tangential range on the exit edge and world-heading range.
#[derive(Serialize, Tsify)]
#[serde(rename_all = "camelCase")]
struct TileTarget {
    s_lo: f64, s_hi: f64, h_lo: f64, h_hi: f64, v_lo: f64, v_hi: f64,
}

/// One executed tile.
#[derive(Serialize, Tsify)]
#[serde(rename_all = "camelCase")]
struct TileRecord {
    /// j0 (null for the start tile) and j1 … j_L as [col, row].
    entry: Option<[usize; 2]>,
    cells: Vec<[usize; 2]>,
    t0: f64, t1: f64, cost: f64,
    n_min: usize, solves: usize,
    end: TileEnd,
    target: TileTarget,
    /// The MPC predictions of each step: flat [x0, y0, x1, y1, …] per step.
    predictions: Vec<Samples>,
}

/// Search statistics of {@link planTiles}.
#[derive(Serialize, Tsify)]
#[serde(rename_all = "camelCase")]
struct TilesStats {
    expanded: usize, evaluated: usize, solves: usize,
    iterations: u64,
    target_sets: usize, speed_rejects: usize, target_rejects: usize,
    /// TILEPLAN calls answered from the outcome memo.
    memo_hits: usize,
    /// j1 of every expanded lifted vertex, flat [col, row, col, row, …] (the search animation).
    order: Samples,
    /// The single-edge Dijkstra channel without vehicle constraints, and its cost.
    geometric_channel: Vec<[usize; 2]>,
    geometric_cost: f64,
    nodes: usize, rrt_iterations: usize, invalid: usize, rejected: usize,
}

/// RRT / T-RRT tree: node positions, parent index (−1 for the root).
#[derive(Serialize, Tsify)]
struct TilesTree {
    x: Samples, y: Samples, parent: Samples,
}

/// The result of {@link planTiles}.
#[derive(Serialize, Tsify)]
struct TilesResult {
    success: bool,
    /// Why not, when `success` is false; null otherwise.
    reason: Option<String>,
    /// Travel time (s), or the integrated workspace cost (aircraft).
    cost: f64,
    /// The cells crossed, start to goal.
    channel: Vec<[usize; 2]>,
    /// The executed trajectory, densely sampled (≥ 20 sub-steps per MPC step or per δ).
    #[serde(flatten)]
    trajectory: Trajectory,
    /// The inputs held from each sample: acceleration (m/s²) and turn rate (rad/s).
    a: Samples, omega: Samples,
    tiles: Vec<TileRecord>,
    stats: TilesStats,
    /// The RRT / T-RRT tree; null for tiles.
    tree: Option<TilesTree>,
}

/// Plan on a grid of cells with obstacles and speed limits: the hierarchical tile planner
/// (lifted search over H-histories, MPC local planner on clarabel, TILEPLAN), or kinodynamic
/// RRT / T-RRT on the same map and vehicle. No path is `success: false` with a reason; bad
/// input (wrong cell count, start in an obstacle, NaN, H < 1, …) throws an `Error`.
///
/// ```js
/// const r = planTiles({ grid: { cols: 6, rows: 1, cellSize: 4, cells: [2, 2, 2, 2, 2, 2] },
///                       start: { x: 2, y: 2, theta: 0, v: 1 }, goal: { col: 5, row: 0 } });
/// r.success; r.cost; r.channel;   // true, travel time (s), [[0, 0], [1, 0], …, [5, 0]]
/// ```
#[wasm_bindgen(js_name = planTiles, unchecked_return_type = "TilesResult")]
pub fn plan_tiles(#[wasm_bindgen(unchecked_param_type = "TilesOptions")] options: JsValue) -> Result<JsValue, JsValue> {
    let p = tiles::plan(&request(parse(options)?)?)?;
    let tiles = p
        .tiles
        .iter()
        .map(|t| {
            let term = &t.terminal;
            TileRecord {
                entry: t.tile.entry.as_ref().map(pair),
                cells: pairs(&t.tile.cells),
                t0: t.t0,
                t1: t.t1,
                cost: t.cost,
                n_min: t.n_min,
                solves: t.solves,
                end: TileEnd { x: t.end[0], y: t.end[1], theta: t.end[2], v: t.end[3] },
                target: TileTarget { s_lo: term.s_lo, s_hi: term.s_hi, h_lo: term.h_lo, h_hi: term.h_hi, v_lo: term.v_lo, v_hi: term.v_hi },
                predictions: t.predictions.iter().map(|pr| pr.iter().flat_map(|&(x, y)| [x, y]).collect()).collect(),
            }
        })
        .collect();
    let (s, c) = (&p.stats, &p.stats.counters);
    let stats = TilesStats {
        expanded: s.expanded,
        evaluated: s.evaluated,
        solves: c.solves,
        iterations: c.iterations,
        target_sets: c.target_sets,
        speed_rejects: c.speed_rejects,
        target_rejects: c.target_rejects,
        memo_hits: c.memo_hits,
        order: s.order.iter().flat_map(|c| [c.col as f64, c.row as f64]).collect(),
        geometric_channel: pairs(&s.geometric_channel),
        geometric_cost: s.geometric_cost,
        nodes: s.nodes,
        rrt_iterations: s.iterations,
        invalid: s.invalid,
        rejected: s.rejected,
    };
    to_js(&TilesResult {
        success: p.success,
        reason: p.reason,
        cost: p.cost,
        channel: pairs(&p.channel),
        trajectory: (&p.trajectory).into(),
        a: p.inputs.a.into(),
        omega: p.inputs.omega.into(),
        tiles,
        stats,
        tree: p.tree.map(|t| TilesTree { x: t.x.into(), y: t.y.into(), parent: t.parent.iter().map(|&q| q as f64).collect() }),
    })
}
