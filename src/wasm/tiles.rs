//! `planTiles`: the hierarchical tile planner with the MPC local planner, and the RRT / T-RRT
//! baselines on the same map (core: [`crate::tiles`], [`crate::sampling`]).

use super::{js_error, parse, Obj};
use crate::error::Error;
use crate::tiles::grid::{Cell, Grid};
use crate::tiles::model::{Aircraft, Particle, Vehicle};
use crate::tiles::{self, PlannerKind, Request};
use js_sys::Array;
use serde::Deserialize;
use wasm_bindgen::prelude::*;

#[wasm_bindgen(typescript_custom_section)]
const TS: &'static str = r#"
/** Options of {@link planTiles}. */
export interface TilesOptions {
  /** The world: `cells` row-major, row 0 at the bottom (y up); cell (col, row) covers
   *  [col·cellSize, (col+1)·cellSize] × [row·cellSize, (row+1)·cellSize]. A value 0 is an
   *  obstacle, a value > 0 the cell's speed limit (particle) or its cost rate (aircraft). */
  grid: { cols: number; rows: number; cellSize: number; cells: number[] };
  /** Start pose and speed (v defaults to vMin; ignored for the aircraft, which flies at v_cr). */
  start: { x: number; y: number; theta: number; v?: number };
  /** Goal cell. */
  goal: { col: number; row: number };
  /** Vehicle (default particle, fLat 1, fLon 0.25, vMin 0.25; aircraft: v_cr 85 m/s, bank −45°…20°). */
  vehicle?: { model?: "particle" | "aircraft"; fLat?: number; fLon?: number; vMin?: number };
  /** Planner (default "tiles"). */
  planner?: "tiles" | "rrt" | "t-rrt";
  /** Cells traversed per tile, 1 … 6 (default 4). With H = 1 (no look-ahead) a particle tile
   * ends only in states from which every continuation of the next cell is feasible (slower). */
  H?: number;
  /** MPC step (s; default 0.25, aircraft 2). */
  dt?: number;
  /** RRT extension time δ (s; default 1). */
  delta?: number;
  /** RRT seed (default 1). */
  seed?: number;
  /** Budget: lifted vertices expanded (tiles, default 3000) or tree nodes (RRT, default 20000). */
  maxNodes?: number;
}
/** One executed tile. */
export interface TileRecord {
  /** j0 (null for the start tile) and j1 … j_L as [col, row]. */
  entry: [number, number] | null; cells: [number, number][];
  t0: number; t1: number; cost: number; nMin: number; solves: number;
  /** The state on leaving j1. */
  end: { x: number; y: number; theta: number; v: number };
  /** The target box X̂1: tangential range on the exit edge and world-heading range. */
  target: { sLo: number; sHi: number; hLo: number; hHi: number; vLo: number; vHi: number };
  /** The MPC predictions of each step: flat [x0, y0, x1, y1, …] per step. */
  predictions: Float64Array[];
}
/** The result of {@link planTiles}. */
export interface TilesResult {
  success: boolean;
  /** Why not, when `success` is false; null otherwise. */
  reason: string | null;
  /** Travel time (s), or the integrated workspace cost (aircraft). */
  cost: number;
  /** The cells crossed, start to goal. */
  channel: [number, number][];
  /** The executed trajectory, densely sampled (≥ 20 sub-steps per MPC step or per δ). */
  t: Float64Array; x: Float64Array; y: Float64Array; theta: Float64Array; v: Float64Array;
  a: Float64Array; omega: Float64Array;
  tiles: TileRecord[];
  stats: {
    expanded: number; evaluated: number; solves: number; iterations: number; targetSets: number;
    speedRejects: number; targetRejects: number;
    /** TILEPLAN calls answered from the outcome memo. */
    memoHits: number;
    /** j1 of every expanded lifted vertex, flat [col, row, col, row, …] (the search animation). */
    order: Float64Array;
    /** The single-edge Dijkstra channel without vehicle constraints, and its cost. */
    geometricChannel: [number, number][]; geometricCost: number;
    nodes: number; rrtIterations: number; invalid: number; rejected: number;
  };
  /** RRT / T-RRT tree (node positions, parent index, −1 for the root); null for tiles. */
  tree: { x: Float64Array; y: Float64Array; parent: Float64Array } | null;
}
"#;

#[derive(Deserialize)]
#[serde(rename_all = "camelCase", deny_unknown_fields)]
struct GridOptions {
    cols: usize,
    rows: usize,
    cell_size: f64,
    cells: Vec<f64>,
}

#[derive(Deserialize)]
#[serde(rename_all = "camelCase", deny_unknown_fields)]
struct StartOptions {
    x: f64,
    y: f64,
    theta: f64,
    #[serde(default)]
    v: Option<f64>,
}

#[derive(Deserialize)]
#[serde(rename_all = "camelCase", deny_unknown_fields)]
struct GoalOptions {
    col: usize,
    row: usize,
}

#[derive(Deserialize, Clone, Copy, PartialEq)]
#[serde(rename_all = "lowercase")]
enum Model {
    Particle,
    Aircraft,
}

#[derive(Deserialize)]
#[serde(rename_all = "camelCase", deny_unknown_fields)]
struct VehicleOptions {
    #[serde(default)]
    model: Option<Model>,
    #[serde(default)]
    f_lat: Option<f64>,
    #[serde(default)]
    f_lon: Option<f64>,
    #[serde(default)]
    v_min: Option<f64>,
}

#[derive(Deserialize, Clone, Copy)]
#[serde(rename_all = "kebab-case")]
enum PlannerOption {
    Tiles,
    Rrt,
    TRrt,
}

#[derive(Deserialize)]
#[serde(rename_all = "camelCase", deny_unknown_fields)]
struct Options {
    grid: GridOptions,
    start: StartOptions,
    goal: GoalOptions,
    #[serde(default)]
    vehicle: Option<VehicleOptions>,
    #[serde(default)]
    planner: Option<PlannerOption>,
    #[serde(default, rename = "H")]
    h: Option<usize>,
    #[serde(default)]
    dt: Option<f64>,
    #[serde(default)]
    delta: Option<f64>,
    #[serde(default)]
    seed: Option<f64>,
    #[serde(default)]
    max_nodes: Option<usize>,
}

fn cell_pair(c: &Cell) -> JsValue {
    let a = Array::new();
    a.push(&JsValue::from_f64(c.col as f64));
    a.push(&JsValue::from_f64(c.row as f64));
    a.into()
}

fn cells(cs: &[Cell]) -> JsValue {
    cs.iter().map(cell_pair).collect::<Array>().into()
}

fn request(o: Options) -> Result<Request, Error> {
    let grid = Grid::new(o.grid.cols, o.grid.rows, o.grid.cell_size, o.grid.cells)?;
    let vo = o.vehicle.unwrap_or(VehicleOptions { model: None, f_lat: None, f_lon: None, v_min: None });
    let vehicle = match vo.model.unwrap_or(Model::Particle) {
        Model::Particle => {
            let d = Particle::default();
            Vehicle::Particle(Particle {
                f_lat: vo.f_lat.unwrap_or(d.f_lat),
                f_lon: vo.f_lon.unwrap_or(d.f_lon),
                v_min: vo.v_min.unwrap_or(d.v_min),
                ..d
            })
        }
        Model::Aircraft => Vehicle::Aircraft(Aircraft::default()),
    };
    let v = match (o.start.v, vehicle) {
        (Some(v), _) => v,
        (None, Vehicle::Particle(p)) => p.v_min,
        (None, Vehicle::Aircraft(a)) => a.v_cr,
    };
    let mut r = Request::new(grid, [o.start.x, o.start.y, o.start.theta, v], Cell::new(o.goal.col, o.goal.row));
    r.vehicle = vehicle;
    r.planner = match o.planner.unwrap_or(PlannerOption::Tiles) {
        PlannerOption::Tiles => PlannerKind::Tiles,
        PlannerOption::Rrt => PlannerKind::Rrt,
        PlannerOption::TRrt => PlannerKind::TRrt,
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
    Ok(r)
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
    let o: Options = parse(options)?;
    let req = request(o).map_err(|e| js_error(&e))?;
    let p = tiles::plan(&req).map_err(|e| js_error(&e))?;
    let tr = &p.trajectory;
    let tiles_arr = Array::new();
    for t in &p.tiles {
        let preds = Array::new();
        for pr in &t.predictions {
            let flat: Vec<f64> = pr.iter().flat_map(|&(x, y)| [x, y]).collect();
            preds.push(&js_sys::Float64Array::from(flat.as_slice()).into());
        }
        let term = &t.terminal;
        let rec = Obj::new()
            .val("entry", &t.tile.entry.as_ref().map_or(JsValue::NULL, cell_pair))
            .val("cells", &cells(&t.tile.cells))
            .num("t0", t.t0)
            .num("t1", t.t1)
            .num("cost", t.cost)
            .num("nMin", t.n_min as f64)
            .num("solves", t.solves as f64)
            .obj("end", Obj::new().num("x", t.end[0]).num("y", t.end[1]).num("theta", t.end[2]).num("v", t.end[3]))
            .obj(
                "target",
                Obj::new().num("sLo", term.s_lo).num("sHi", term.s_hi).num("hLo", term.h_lo).num("hHi", term.h_hi).num("vLo", term.v_lo).num("vHi", term.v_hi),
            )
            .val("predictions", &preds.into());
        tiles_arr.push(&rec.build());
    }
    let s = &p.stats;
    let order: Vec<f64> = s.order.iter().flat_map(|c| [c.col as f64, c.row as f64]).collect();
    let stats = Obj::new()
        .num("expanded", s.expanded as f64)
        .num("evaluated", s.evaluated as f64)
        .num("solves", s.counters.solves as f64)
        .num("iterations", s.counters.iterations as f64)
        .num("targetSets", s.counters.target_sets as f64)
        .num("speedRejects", s.counters.speed_rejects as f64)
        .num("targetRejects", s.counters.target_rejects as f64)
        .num("memoHits", s.counters.memo_hits as f64)
        .f64s("order", &order)
        .val("geometricChannel", &cells(&s.geometric_channel))
        .num("geometricCost", s.geometric_cost)
        .num("nodes", s.nodes as f64)
        .num("rrtIterations", s.iterations as f64)
        .num("invalid", s.invalid as f64)
        .num("rejected", s.rejected as f64);
    let tree = match &p.tree {
        Some(t) => {
            let parent: Vec<f64> = t.parent.iter().map(|&q| q as f64).collect();
            Obj::new().f64s("x", &t.x).f64s("y", &t.y).f64s("parent", &parent).build()
        }
        None => JsValue::NULL,
    };
    Ok(Obj::new()
        .bool("success", p.success)
        .val("reason", &p.reason.as_deref().map_or(JsValue::NULL, JsValue::from_str))
        .num("cost", p.cost)
        .val("channel", &cells(&p.channel))
        .f64s("t", &tr.t)
        .f64s("x", &tr.x)
        .f64s("y", &tr.y)
        .f64s("theta", &tr.theta)
        .f64s("v", &tr.v)
        .f64s("a", &tr.a)
        .f64s("omega", &tr.omega)
        .val("tiles", &tiles_arr.into())
        .obj("stats", stats)
        .val("tree", &tree)
        .build())
}
