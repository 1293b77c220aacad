//! The H-cost shortest-path problem solved on the lifted graph G_H (spec §1.2, §1.4).
//!
//! * Lifted vertex: an H-history `(j0, j1, …, j_H)` of pairwise-distinct, successively adjacent
//!   free cells; `j0` may be the virtual start predecessor ⊥ (the vehicle starts inside `j1`).
//!   A vertex is *truncated* when it reaches the goal cell early, and is never extended past it.
//! * Lifted edge `(j0…j_H) → (j1…j_{H+1})`: a **tile** `(j0, …, j_{H+1})` (H + 2 cells; shorter
//!   when truncated at the goal). Its cost is the transition cost A of crossing `j1` returned by
//!   the local planner, evaluated lazily when the edge is first relaxed.
//! * Each vertex carries a **state label** (the vehicle state on the edge `j0|j1`): the cost of
//!   a tile depends on it. Relaxation overwrites cost-to-come and label together, as in Dijkstra
//!   (a label-setting heuristic when costs depend on the state, spec §8 Q3; exact when they do
//!   not, which is what invariant 4 checks with H = 1).
//! * A* with a caller-supplied heuristic on the history `j1 … j_H` of a vertex (so that vertices
//!   sharing `j1` but heading elsewhere are ordered by where they go); the search ends when a
//!   vertex whose `j1` is the goal is popped. Budgets on expansions and on tile evaluations bound the work.

use super::grid::{Cell, Grid};
use std::cmp::Ordering;
use std::collections::{BinaryHeap, HashMap};

/// A tile handed to the local planner: `entry` = j0 (`None` for ⊥), `cells` = j1 … j_L.
/// The vehicle crosses `cells[0]` and must be able to continue to the edge
/// `cells[L−2] | cells[L−1]`; when `cells` ends at the goal the tile is truncated.
#[derive(Debug, Clone, PartialEq, Eq, Hash)]
pub struct Tile {
    /// The cell j0 before the entry edge (`None`: the start, inside `cells[0]`).
    pub entry: Option<Cell>,
    /// The cells j1 … j_L (at least 2).
    pub cells: Vec<Cell>,
}

/// Work limits of one search.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Budget {
    /// Largest number of lifted vertices expanded.
    pub max_expansions: usize,
    /// Largest number of tile evaluations (calls of the local planner).
    pub max_evaluations: usize,
}

impl Default for Budget {
    fn default() -> Self {
        Self { max_expansions: 20_000, max_evaluations: 60_000 }
    }
}

/// How a search ended.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SearchStatus {
    /// A vertex with j1 = goal was popped.
    Found,
    /// Every reachable vertex was expanded without reaching the goal.
    NoPath,
    /// A budget ran out first.
    BudgetExhausted,
}

/// The outcome of a lifted search.
#[derive(Debug, Clone, PartialEq)]
pub struct SearchResult<L> {
    /// How the search ended.
    pub status: SearchStatus,
    /// Total cost of the path found (sum of the tile costs; 0 when start = goal).
    pub cost: f64,
    /// The cell channel j_s … j_g (empty when not found).
    pub channel: Vec<Cell>,
    /// The tiles along the path, in order (one per cell of the channel but the goal).
    pub tiles: Vec<Tile>,
    /// The tile costs along the path.
    pub tile_costs: Vec<f64>,
    /// The state labels along the path: the start label, then the label after each tile.
    pub labels: Vec<L>,
    /// Number of lifted vertices expanded.
    pub expanded: usize,
    /// Number of tiles evaluated.
    pub evaluated: usize,
    /// The cell j1 of every expanded vertex, in order (capped at [`MAX_ORDER`]).
    pub order: Vec<Cell>,
}

/// No estimate: [`search`] prices every edge exactly when it is generated.
pub fn eager<L>() -> Option<fn(&Tile, &L) -> Option<f64>> {
    None
}

/// Cap on the recorded expansion order.
pub const MAX_ORDER: usize = 100_000;
const BOTTOM: u32 = u32::MAX;

struct Vertex<L> {
    key: Vec<u32>,
    g: f64,
    label: L,
    parent: Option<usize>,
    tile_cost: f64,
    closed: bool,
}

#[derive(PartialEq)]
struct Entry {
    f: f64,
    g: f64,
    seq: usize,
    /// A vertex (exact cost-to-come) or, with lazy pricing, a pending edge (estimated).
    id: Item,
}

/// What a heap entry stands for.
#[derive(PartialEq, Clone, Copy)]
enum Item {
    /// A vertex whose cost-to-come and label are exact: expanded when popped.
    Vertex(usize),
    /// A lifted edge priced by the estimate only: priced exactly when popped.
    Pending(usize),
}

/// A lifted edge waiting for its exact price: from vertex `from` along tile key `tile` to the
/// successor key `to`.
struct Pending {
    from: usize,
    to: Vec<u32>,
    tile: Vec<u32>,
}
impl Eq for Entry {}
impl Ord for Entry {
    fn cmp(&self, o: &Self) -> Ordering {
        // Min-heap on f; ties go to the larger cost-to-come (deeper along one of many equally
        // good channels, as on an open grid), then to the later insertion (deterministic).
        o.f.total_cmp(&self.f).then_with(|| self.g.total_cmp(&o.g)).then_with(|| self.seq.cmp(&o.seq))
    }
}
impl PartialOrd for Entry {
    fn partial_cmp(&self, o: &Self) -> Option<Ordering> {
        Some(self.cmp(o))
    }
}

fn tile_of(grid: &Grid, key: &[u32]) -> Tile {
    let entry = key.first().filter(|&&j| j != BOTTOM).map(|&j| grid.cell(j as usize));
    Tile { entry, cells: key.iter().skip(1).map(|&j| grid.cell(j as usize)).collect() }
}

/// The cell j0 (`None` for ⊥) and the cells j1 … j_H of a vertex key.
fn history(grid: &Grid, key: &[u32]) -> (Option<Cell>, Vec<Cell>) {
    let entry = key.first().filter(|&&j| j != BOTTOM).map(|&j| grid.cell(j as usize));
    (entry, key.iter().skip(1).map(|&j| grid.cell(j as usize)).collect())
}

/// Searches the lifted graph of H-histories from the start cell to the goal cell.
///
/// `cost(tile, label)` is the local planner: `Some((A, label′))` for a feasible tile, `None` for
/// A = ∞. `heuristic(j0, &[j1, …, j_H])` is a lower bound of the cost still to go from the
/// entry of `j1` along that history (0 for Dijkstra; j0 is `None` at the start). `h` ≥ 1 is the
/// number of cells traversed per tile.
///
/// Lazy pricing (lazy weighted A*, Cohen, Phillips & Likhachev 2014): with an
/// `estimate(tile, label)` (a cheap price, `None` for a tile its screens reject), an expansion
/// pushes each successor edge at g + estimate without calling `cost`; the exact `cost` is called
/// only when such a pending edge is popped, and the successor re-enters the queue at its exact
/// g. Vertices are expanded (and the goal accepted) only with exact costs and labels, so the
/// path found is priced exactly; `cost` runs on the popped edges only (`evaluated` counts them),
/// not on every generated one. Without `estimate` ([`eager`]) every edge is priced exactly
/// when generated.
/// When the estimate is a lower bound of `cost` the result is the eager search's.
#[allow(clippy::too_many_arguments)]
pub fn search<L: Clone>(
    grid: &Grid,
    start: Cell,
    goal: Cell,
    h: usize,
    start_label: L,
    budget: Budget,
    mut cost: impl FnMut(&Tile, &L) -> Option<(f64, L)>,
    mut estimate: Option<impl FnMut(&Tile, &L) -> Option<f64>>,
    heuristic: impl Fn(Option<Cell>, &[Cell]) -> f64,
) -> SearchResult<L> {
    let mut out = SearchResult {
        status: SearchStatus::NoPath,
        cost: 0.0,
        channel: Vec::new(),
        tiles: Vec::new(),
        tile_costs: Vec::new(),
        labels: Vec::new(),
        expanded: 0,
        evaluated: 0,
        order: Vec::new(),
    };
    if !grid.is_free(start) || !grid.is_free(goal) {
        return out;
    }
    if start == goal {
        out.status = SearchStatus::Found;
        out.channel = vec![start];
        out.labels = vec![start_label];
        return out;
    }
    let h = h.max(1);
    let gi = grid.index(goal) as u32;
    let mut verts: Vec<Vertex<L>> = Vec::new();
    let mut index: HashMap<Vec<u32>, usize> = HashMap::new();
    let mut heap = BinaryHeap::new();
    let mut seq = 0usize;

    // Start vertices (⊥, j_s, j2, …, j_H): every self-avoiding continuation, truncated at the goal.
    let mut stack: Vec<Vec<u32>> = vec![vec![BOTTOM, grid.index(start) as u32]];
    while let Some(k) = stack.pop() {
        let last = *k.last().unwrap_or(&BOTTOM);
        if k.len() == h + 1 || last == gi {
            let id = verts.len();
            index.insert(k.clone(), id);
            let (e, hist) = history(grid, &k);
            let f = heuristic(e, &hist);
            verts.push(Vertex { key: k, g: 0.0, label: start_label.clone(), parent: None, tile_cost: 0.0, closed: false });
            heap.push(Entry { f, g: 0.0, seq, id: Item::Vertex(id) });
            seq += 1;
            continue;
        }
        for n in grid.free_neighbors(grid.cell(last as usize)) {
            let ni = grid.index(n) as u32;
            if !k.contains(&ni) {
                let mut k2 = k.clone();
                k2.push(ni);
                stack.push(k2);
            }
        }
    }

    let mut pending: Vec<Pending> = Vec::new();
    let mut found: Option<usize> = None;
    // Prices the edge `from` → `skey` (tile `tkey`) exactly and relaxes the successor.
    let mut relax = |verts: &mut Vec<Vertex<L>>,
                     index: &mut HashMap<Vec<u32>, usize>,
                     heap: &mut BinaryHeap<Entry>,
                     seq: &mut usize,
                     out: &mut SearchResult<L>,
                     from: usize,
                     skey: Vec<u32>,
                     tkey: &[u32]| {
        if let Some(&sid) = index.get(&skey) {
            if verts[sid].closed {
                return;
            }
        }
        out.evaluated += 1;
        let tile = tile_of(grid, tkey);
        let Some((a, label)) = cost(&tile, &verts[from].label) else { return };
        if !(a.is_finite() && a >= 0.0) {
            return;
        }
        let g = verts[from].g + a;
        let (e, hist) = history(grid, &skey);
        let sid = match index.get(&skey) {
            Some(&sid) => {
                if g >= verts[sid].g {
                    return;
                }
                verts[sid].g = g;
                verts[sid].label = label;
                verts[sid].parent = Some(from);
                verts[sid].tile_cost = a;
                sid
            }
            None => {
                let sid = verts.len();
                index.insert(skey.clone(), sid);
                verts.push(Vertex { key: skey, g, label, parent: Some(from), tile_cost: a, closed: false });
                sid
            }
        };
        heap.push(Entry { f: g + heuristic(e, &hist), g, seq: *seq, id: Item::Vertex(sid) });
        *seq += 1;
    };
    while let Some(Entry { id: item, .. }) = heap.pop() {
        let id = match item {
            Item::Vertex(id) => id,
            Item::Pending(p) => {
                if out.evaluated >= budget.max_evaluations {
                    out.status = SearchStatus::BudgetExhausted;
                    break;
                }
                let Pending { from, to, tile } = std::mem::replace(&mut pending[p], Pending { from: 0, to: Vec::new(), tile: Vec::new() });
                relax(&mut verts, &mut index, &mut heap, &mut seq, &mut out, from, to, &tile);
                continue;
            }
        };
        if verts[id].closed {
            continue;
        }
        verts[id].closed = true;
        let key = verts[id].key.clone();
        let j1 = key[1];
        if out.order.len() < MAX_ORDER {
            out.order.push(grid.cell(j1 as usize));
        }
        if j1 == gi {
            found = Some(id);
            break;
        }
        if out.expanded >= budget.max_expansions {
            out.status = SearchStatus::BudgetExhausted;
            break;
        }
        out.expanded += 1;
        let last = *key.last().unwrap_or(&BOTTOM);
        // Successor keys and their tiles.
        let mut succ: Vec<(Vec<u32>, Vec<u32>)> = Vec::new();
        if last == gi {
            succ.push((key[1..].to_vec(), key.clone()));
        } else {
            for n in grid.free_neighbors(grid.cell(last as usize)) {
                let ni = grid.index(n) as u32;
                if key.contains(&ni) {
                    continue;
                }
                let mut s = key[1..].to_vec();
                s.push(ni);
                let mut t = key.clone();
                t.push(ni);
                succ.push((s, t));
            }
        }
        for (skey, tkey) in succ {
            if let Some(&sid) = index.get(&skey) {
                if verts[sid].closed {
                    continue;
                }
            }
            if let Some(est) = estimate.as_mut() {
                // Lazy: the estimate orders the edge; its exact price waits until it is popped.
                let Some(a) = est(&tile_of(grid, &tkey), &verts[id].label) else { continue };
                if !(a.is_finite() && a >= 0.0) {
                    continue;
                }
                let g = verts[id].g + a;
                let (e, hist) = history(grid, &skey);
                heap.push(Entry { f: g + heuristic(e, &hist), g, seq, id: Item::Pending(pending.len()) });
                seq += 1;
                pending.push(Pending { from: id, to: skey, tile: tkey });
                continue;
            }
            if out.evaluated >= budget.max_evaluations {
                out.status = SearchStatus::BudgetExhausted;
                break;
            }
            relax(&mut verts, &mut index, &mut heap, &mut seq, &mut out, id, skey, &tkey);
        }
        if out.status == SearchStatus::BudgetExhausted {
            break;
        }
    }
    let Some(goal_id) = found else { return out };
    // Reconstruct: vertices from the start to the goal vertex.
    let mut chain = vec![goal_id];
    while let Some(p) = verts[*chain.last().unwrap_or(&goal_id)].parent {
        chain.push(p);
    }
    chain.reverse();
    out.status = SearchStatus::Found;
    out.cost = verts[goal_id].g;
    for (i, &v) in chain.iter().enumerate() {
        out.channel.push(grid.cell(verts[v].key[1] as usize));
        out.labels.push(verts[v].label.clone());
        if let Some(&next) = chain.get(i + 1) {
            let key = &verts[v].key;
            let mut t = key.clone();
            if key.last() != Some(&gi) {
                if let Some(&l) = verts[next].key.last() {
                    t.push(l);
                }
            }
            out.tiles.push(tile_of(grid, &t));
            out.tile_costs.push(verts[next].tile_cost);
        }
    }
    out
}
