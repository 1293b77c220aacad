//! TILEPLAN by MPC (spec §1.3, §1.5, §3.3): cross the first cell j1 of a tile under the convex
//! state constraint "stay in cell(j1)" (7) and the terminal condition ξ(Hp) ∈ X̂1 (8).
//!
//! 1. Speed bounds by the backward recursion; an empty interval means A = ∞ at once (inv. 6).
//! 2. Effective target sets Ĉ_F … Ĉ_1 (witness search, memoised on the tile shape and radii),
//!    then the convex inner box X̂1 = box(Ĉ_1) × [v_1, v̄_1] on the edge j1|j2.
//! 3. Horizon: from the lower bound N_lb (straight line at full acceleration, capped at v_max),
//!    the first N whose solve (two sequential-convex passes, LTV) has zero terminal slacks is
//!    N_min; execution uses Hp = N_min + margin, shrinking by one per step (Q4, design).
//! 4. Receding horizon: solve, apply the first input (clipped to the true friction ellipse) to
//!    the nonlinear model with RK4 sub-steps, re-linearise about the shifted plan, repeat until
//!    the exit line is crossed (found by bisection); with Hp = 0 the last input is held.
//! 5. Verify: inside cell(j1) up to t1 (to τ = 1e-3 d), crossed through the planned edge, ξ1 in
//!    Ĉ_1 and the speed range. A = t1 (minimum time) or c_{j1}·t1 (aircraft workspace cost).

use super::grid::{Cell, Edge, Grid, Turn};
use super::lifted::Tile;
use super::model::{clip_input, ellipse, rk4, Input, State, Vehicle};
use super::mpc::{self, MpcStatus, Terminal};
use super::speed::{aircraft_curvature, speed_bounds, SpeedBounds};
use super::target::{backward, InnerBox, Resolution, TargetSet};
use std::collections::HashMap;
use std::f64::consts::TAU;
use std::rc::Rc;

/// Sub-steps of the nonlinear integration per MPC step (≥ 20, the sampling density).
pub const SUB_STEPS: usize = 20;
/// Terminal slack accepted as zero.
pub const SLACK_TOL: f64 = 1e-6;
/// Largest horizon (steps).
pub const MAX_HORIZON: usize = 120;
/// The horizons tried when searching N_min, as steps above the lower bound N_lb.
pub const HORIZON_STEPS: [usize; 9] = [0, 1, 2, 3, 5, 7, 10, 14, 19];

/// Settings of the local planner.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Settings {
    /// MPC step Δt.
    pub dt: f64,
    /// Steps added to N_min for execution (default 2).
    pub margin: usize,
    /// Shrink of the side walls of the cell box, as a fraction of d (default 0.02).
    pub wall_margin: f64,
    /// Witness-search resolution.
    pub resolution: Resolution,
    /// Sequential-convex passes when searching N_min (default 2).
    pub passes: usize,
}

/// Why a tile is infeasible.
#[derive(Debug, Clone, PartialEq)]
pub enum Infeasible {
    /// The speed recursion gave v_k > v̄_k on edge k.
    SpeedInterval(usize),
    /// Ĉ_k is empty on edge k.
    EmptyTarget(usize),
    /// A U-turn or non-adjacent cells.
    Shape,
    /// No horizon up to the cap gave zero terminal slacks.
    NoHorizon,
    /// The closed loop lost feasibility (solver failure or slacks) after some steps.
    ClosedLoop(String),
    /// The executed trajectory failed its check.
    Check(String),
}

impl std::fmt::Display for Infeasible {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Infeasible::SpeedInterval(k) => write!(f, "empty speed interval on edge {k}"),
            Infeasible::EmptyTarget(k) => write!(f, "empty effective target set on edge {k}"),
            Infeasible::Shape => write!(f, "the cells do not form a tile"),
            Infeasible::NoHorizon => write!(f, "MPC infeasible for every horizon"),
            Infeasible::ClosedLoop(s) => write!(f, "closed loop: {s}"),
            Infeasible::Check(s) => write!(f, "check failed: {s}"),
        }
    }
}

/// Dense samples of the executed trajectory.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Samples {
    /// Time from the tile's start.
    pub t: Vec<f64>,
    /// States.
    pub x: Vec<State>,
    /// Inputs applied at each sample (the input of the step it starts).
    pub u: Vec<Input>,
}

/// A feasible tile.
#[derive(Debug, Clone, PartialEq)]
pub struct Outcome {
    /// Time t1 to cross j1.
    pub t1: f64,
    /// Transition cost A.
    pub cost: f64,
    /// State ξ1 on the edge j1|j2.
    pub end: State,
    /// MPC solves made.
    pub solves: usize,
    /// N_min found.
    pub n_min: usize,
    /// Largest dynamics residual over the solves used.
    pub residual: f64,
    /// Largest ellipse value with v̂ over the solves used.
    pub mpc_ellipse: f64,
    /// Whether any solve was AlmostSolved.
    pub almost: bool,
    /// The inner box X̂1 (tangential and world-heading ranges, speed range).
    pub terminal: Terminal,
    /// Dense samples (only when recorded).
    pub samples: Samples,
    /// The MPC predictions of each step (positions), only when recorded.
    pub predictions: Vec<Vec<(f64, f64)>>,
}

/// Counters over all tiles evaluated.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Counters {
    /// Tiles evaluated.
    pub tiles: usize,
    /// Tiles rejected by the speed recursion (no MPC, invariant 6).
    pub speed_rejects: usize,
    /// Tiles rejected because an effective target set was empty.
    pub target_rejects: usize,
    /// MPC solves.
    pub solves: usize,
    /// Interior-point iterations.
    pub iterations: u64,
    /// Target sets computed (cache misses).
    pub target_sets: usize,
    /// TILEPLAN calls answered from the memo.
    pub memo_hits: usize,
}

type Key = (Vec<Turn>, Vec<u64>);

/// What one TILEPLAN call depends on: j0, j1, j2, the content of Ĉ_1, the speed range on edge
/// 1, the initial state (bits) and the mode. Siblings in the lifted graph (same j0 … j_H, other
/// j_{H+1}) usually share Ĉ_1, so their MPC runs are shared.
type MemoKey = (Option<Cell>, Cell, Cell, u64, [u64; 2], [u64; 4], bool);

/// Largest number of memoised TILEPLAN outcomes.
pub const MAX_MEMO: usize = 200_000;

fn set_hash(s: &TargetSet) -> u64 {
    use std::hash::{Hash, Hasher};
    let mut h = std::collections::hash_map::DefaultHasher::new();
    for v in s.lo.iter().chain(&s.hi) {
        v.to_bits().hash(&mut h);
    }
    h.finish()
}

/// The local planner with its caches.
pub struct Planner<'g> {
    grid: &'g Grid,
    vehicle: Vehicle,
    settings: Settings,
    cache: HashMap<Key, Rc<TargetSet>>,
    memo: HashMap<MemoKey, std::result::Result<Outcome, Infeasible>>,
    goal: Option<Cell>,
    /// Counters.
    pub counters: Counters,
}

fn unwrap_near(a: f64, near: f64) -> f64 {
    a + TAU * ((near - a) / TAU).round()
}

impl<'g> Planner<'g> {
    /// A planner for a grid and vehicle.
    pub fn new(grid: &'g Grid, vehicle: Vehicle, settings: Settings) -> Self {
        Self { grid, vehicle, settings, cache: HashMap::new(), memo: HashMap::new(), goal: None, counters: Counters::default() }
    }

    /// The goal cell of the search: a tile that ends there needs no continuation (see
    /// [`Planner::continuable`]).
    pub fn with_goal(mut self, goal: Cell) -> Self {
        self.goal = Some(goal);
        self
    }

    /// The speed limit (particle) or the constant speed (aircraft) in a cell.
    pub fn vmax(&self, c: Cell) -> f64 {
        match self.vehicle {
            Vehicle::Particle(_) => self.grid.value(c),
            Vehicle::Aircraft(a) => a.v_cr,
        }
    }

    /// Speed and curvature bounds of a tile (spec §3.5), with edges k = 0 … F.
    pub fn bounds(&self, tile: &Tile) -> std::result::Result<(SpeedBounds, Vec<Edge>), Infeasible> {
        let cells = &tile.cells;
        if cells.len() < 2 {
            return Err(Infeasible::Shape);
        }
        let c0 = tile.entry.unwrap_or(cells[0]);
        let all: Vec<Cell> = std::iter::once(c0).chain(cells.iter().copied()).collect();
        let l = all.len() - 1;
        let mut edges = Vec::with_capacity(l);
        for k in 0..l {
            if k == 0 && tile.entry.is_none() {
                // No entry edge: a placeholder with the direction of the first move.
                let e = Edge::between(self.grid, all[1], all[2]).ok_or(Infeasible::Shape)?;
                edges.push(e);
                continue;
            }
            edges.push(Edge::between(self.grid, all[k], all[k + 1]).ok_or(Infeasible::Shape)?);
        }
        let mut parallel = vec![false; l];
        for k in 1..l.saturating_sub(1) {
            match Turn::between(edges[k].dir, edges[k + 1].dir) {
                Some(t) => parallel[k] = t == Turn::Straight,
                None => return Err(Infeasible::Shape),
            }
        }
        if tile.entry.is_some() && l >= 2 && Turn::between(edges[0].dir, edges[1].dir).is_none() {
            return Err(Infeasible::Shape);
        }
        let d = self.grid.cell_size();
        let sb = match self.vehicle {
            Vehicle::Particle(p) => {
                let mut vmax: Vec<f64> = all.iter().map(|&c| self.grid.value(c)).collect();
                if tile.entry.is_none() {
                    vmax[0] = vmax[1];
                }
                speed_bounds(&vmax, &parallel, p.v_min, p.f_lat, p.f_lon, p.eps, d).map_err(Infeasible::SpeedInterval)?
            }
            Vehicle::Aircraft(a) => {
                let k = aircraft_curvature(a.g, a.phi_min, a.phi_max, a.v_cr);
                let f = l - 1;
                let mut kappa = vec![k; f + 1];
                kappa[0] = 0.0;
                kappa[f] = 0.0;
                SpeedBounds { upper: vec![a.v_cr; f + 1], lower: vec![a.v_cr; f + 1], kappa }
            }
        };
        Ok((sb, edges))
    }

    /// The effective target sets Ĉ_1 … Ĉ_F of a tile (index k; entry 0 unused), memoised.
    pub fn target_sets(&mut self, tile: &Tile) -> std::result::Result<Vec<Rc<TargetSet>>, Infeasible> {
        let (sb, edges) = self.bounds(tile)?;
        let f = edges.len() - 1;
        let d = self.grid.cell_size();
        let res = self.settings.resolution;
        let full = Rc::new(TargetSet::full(d, res.n_w));
        let mut sets: Vec<Rc<TargetSet>> = (0..=f).map(|_| full.clone()).collect();
        for k in (1..f).rev() {
            let turns: Vec<Turn> =
                (k..f).map(|i| Turn::between(edges[i].dir, edges[i + 1].dir).unwrap_or(Turn::Straight)).collect();
            let radii: Vec<u64> = (k..f).map(|i| sb.kappa[i].to_bits()).collect();
            let key = (turns.clone(), radii);
            let set = match self.cache.get(&key) {
                Some(s) => s.clone(),
                None => {
                    let s = Rc::new(backward(d, sb.kappa[k], turns[0], &sets[k + 1], res));
                    self.counters.target_sets += 1;
                    self.cache.insert(key, s.clone());
                    s
                }
            };
            if set.is_empty() {
                return Err(Infeasible::EmptyTarget(k));
            }
            sets[k] = set;
        }
        Ok(sets)
    }

    /// TILEPLAN from the state `x0` (on the entry edge, or anywhere in j1 for a start tile).
    /// `record` keeps the dense samples and the MPC predictions. Deterministic; outcomes without
    /// recording are memoised (a recorded run reproduces the memoised one bit for bit).
    pub fn plan_tile(&mut self, tile: &Tile, x0: &State, record: bool) -> std::result::Result<Outcome, Infeasible> {
        self.run(tile, x0, record, false)
    }

    /// The open-loop variant of the §7 "fast search" guard: the cost of a tile from the single
    /// MPC solve that finds N_min (t1 and ξ1 where the predicted trajectory crosses the exit
    /// line), behind the same screens; the closed loop is then run on the final path only.
    pub fn plan_tile_open_loop(&mut self, tile: &Tile, x0: &State) -> std::result::Result<Outcome, Infeasible> {
        self.run(tile, x0, false, true)
    }

    /// The feasibility screens every tile passes first (speed recursion, non-empty target sets),
    /// counted: the speed bounds, the edges and the effective target sets.
    #[allow(clippy::type_complexity)]
    fn screen(&mut self, tile: &Tile) -> std::result::Result<(SpeedBounds, Vec<Edge>, Vec<Rc<TargetSet>>), Infeasible> {
        self.counters.tiles += 1;
        let (sb, edges) = self.bounds(tile).inspect_err(|e| {
            if matches!(e, Infeasible::SpeedInterval(_)) {
                self.counters.speed_rejects += 1;
            }
        })?;
        let sets = self.target_sets(tile).inspect_err(|_| self.counters.target_rejects += 1)?;
        if sets.len() == 2 && self.goal != tile.cells.get(1).copied() && matches!(self.vehicle, Vehicle::Particle(_)) {
            let (sb, sets) = self.continuable(tile, sb, sets).inspect_err(|_| self.counters.target_rejects += 1)?;
            return Ok((sb, edges, sets));
        }
        Ok((sb, edges, sets))
    }

    /// A tile without look-ahead (H = 1: the tile ends on the edge j1|j2, and j2 is not the
    /// goal). The paper's X_1 = X_H is then the whole edge with every heading and every speed up
    /// to min(v^max_{j1}, v^max_{j2}) (§3.1): nothing in the tile keeps ξ1 a state from which
    /// the next cell j2 can be crossed, and the MPC, rewarded for speed (Λ = −w_v v), leaves j1
    /// as fast as it can. With one state label per lifted vertex the search cannot fall back
    /// on a slower arrival, so on open grids every branch ends trapped (the exact pricing finds
    /// no path on the page's "empty" preset). [DESIGN] X̂1 of such a tile is therefore the
    /// intersection, over every continuation j3 of j2, of Ĉ_1 and the speed interval of the
    /// H = 2 tile (j0, j1, j2, j3): ξ1 can continue whichever cell the search takes next. When
    /// j2 is a dead end the tile is infeasible; when the intersection is empty, the paper's set
    /// stays. Particle only: the aircraft flies at constant speed (what traps the particle is
    /// its speed growing cell by cell), and with r_min ≈ d the intersection of its turning
    /// continuations is a sliver that a one-cell MPC cannot reach.
    #[allow(clippy::type_complexity)]
    fn continuable(&mut self, tile: &Tile, mut sb: SpeedBounds, sets: Vec<Rc<TargetSet>>) -> std::result::Result<(SpeedBounds, Vec<Rc<TargetSet>>), Infeasible> {
        let (j1, j2) = (tile.cells[0], tile.cells[1]);
        let next: Vec<Cell> = self.grid.free_neighbors(j2).filter(|&c| c != j1 && Some(c) != tile.entry).collect();
        let mut lo = sets[1].lo.clone();
        let mut hi = sets[1].hi.clone();
        let (mut v_lo, mut v_hi) = (sb.lower[1], sb.upper[1]);
        let mut any = false;
        for j3 in next {
            let t2 = Tile { entry: tile.entry, cells: vec![j1, j2, j3] };
            let Ok((sb2, _)) = self.bounds(&t2) else { continue };
            let Ok(s2) = self.target_sets(&t2) else { continue };
            any = true;
            for i in 0..lo.len() {
                if s2[1].has(i) && lo[i] <= hi[i] {
                    lo[i] = lo[i].max(s2[1].lo[i]);
                    hi[i] = hi[i].min(s2[1].hi[i]);
                } else {
                    (lo[i], hi[i]) = (f64::NAN, f64::NAN);
                }
            }
            v_lo = v_lo.max(sb2.lower[1]);
            v_hi = v_hi.min(sb2.upper[1]);
        }
        if !any {
            return Err(Infeasible::EmptyTarget(1));
        }
        let d = sets[1].d;
        let set = TargetSet { d, lo, hi };
        if set.is_empty() || v_lo > v_hi {
            return Ok((sb, sets));
        }
        sb.lower[1] = v_lo;
        sb.upper[1] = v_hi;
        Ok((sb, vec![sets[0].clone(), Rc::new(set)]))
    }

    fn run(&mut self, tile: &Tile, x0: &State, record: bool, open_loop: bool) -> std::result::Result<Outcome, Infeasible> {
        let (sb, edges, sets) = self.screen(tile)?;
        let key: MemoKey = (
            tile.entry,
            tile.cells[0],
            tile.cells[1],
            set_hash(&sets[1]),
            [sb.lower[1].to_bits(), sb.upper[1].to_bits()],
            x0.map(f64::to_bits),
            open_loop,
        );
        if !record {
            if let Some(o) = self.memo.get(&key) {
                self.counters.memo_hits += 1;
                return o.clone();
            }
        }
        let out = self.solve_tile(tile, x0, &sb, &edges, &sets, record, open_loop);
        if !record && self.memo.len() < MAX_MEMO {
            self.memo.insert(key, out.clone());
        }
        out
    }

    #[allow(clippy::too_many_arguments)]
    fn solve_tile(
        &mut self,
        tile: &Tile,
        x0: &State,
        sb: &SpeedBounds,
        edges: &[Edge],
        sets: &[Rc<TargetSet>],
        record: bool,
        open_loop: bool,
    ) -> std::result::Result<Outcome, Infeasible> {
        let grid = self.grid;
        let d = grid.cell_size();
        let j1 = tile.cells[0];
        let exit = edges[1];
        let c1 = &sets[1];
        let hn = unwrap_near(exit.dir.heading(), x0[2]);
        let v_cell = self.vmax(j1);
        // Candidate inner boxes X̂1: the largest one, then small ones near where the vehicle
        // heads (a state-aware fallback when the largest box is out of reach).
        // For the particle the largest box is clipped to ±25° around the exit normal (still an inner set): wide
        // heading windows let the closed loop weave into states the next tile cannot recover.
        let clip = match self.vehicle {
            Vehicle::Particle(_) => 25f64.to_radians(),
            Vehicle::Aircraft(_) => std::f64::consts::FRAC_PI_2,
        };
        let mut boxes: Vec<InnerBox> = c1
            .inner_box()
            .map(|b| InnerBox { a_lo: b.a_lo.max(-clip).min(b.a_hi), a_hi: b.a_hi.min(clip).max(b.a_lo), ..b })
            .into_iter()
            .collect();
        boxes.extend(c1.local_boxes(exit.tangential(x0[0], x0[1]), x0[2] - hn, 2));
        // Last fallbacks (invariant 23): boxes around where a witness path (§3.6 family, the
        // curvature bound (15) at the speed bound of j1) from x0 leaves j1 into Ĉ_1. The boxes
        // above are centred on x0's projection onto the exit edge and its heading, which for a
        // turn cell entered near a wall at the turn speed are out of reach, although Ĉ_1 holds
        // reachable states.
        if let (Some(_), Vehicle::Particle(p)) = (tile.entry, self.vehicle) {
            let entry = edges[0];
            let turn = Turn::between(entry.dir, exit.dir).unwrap_or(Turn::Straight);
            let v = x0[3].max(sb.upper[1]);
            let kappa = super::speed::curvature_bound(v.max(1e-9), p.f_lat, p.eps);
            let w = entry.tangential(x0[0], x0[1]).clamp(0.0, d);
            let a = x0[2] - unwrap_near(entry.dir.heading(), x0[2]);
            let exits = super::target::witness_exits(d, kappa, turn, c1, w, a);
            let mut seen = 0;
            for (s, ae) in exits {
                if let Some(b) = c1.local_boxes(s, ae, 1).into_iter().next() {
                    if !boxes.contains(&b) {
                        boxes.push(b);
                        seen += 1;
                    }
                }
                if seen >= 2 {
                    break;
                }
            }
        }
        if boxes.is_empty() {
            return Err(Infeasible::EmptyTarget(1));
        }
        let to_terminal = |bx: &InnerBox| {
            // Shrink the box a little inwards (robustness against plant mismatch).
            let ds = (0.1 * (bx.s_hi - bx.s_lo)).min(0.02 * d);
            let da = (0.1 * (bx.a_hi - bx.a_lo)).min(0.01);
            Terminal {
                edge: exit,
                s_lo: bx.s_lo + ds,
                s_hi: bx.s_hi - ds,
                h_lo: hn + bx.a_lo + da,
                h_hi: hn + bx.a_hi - da,
                v_lo: sb.lower[1],
                v_hi: sb.upper[1],
            }
        };
        let slot = std::cell::Cell::new(to_terminal(&boxes[0]));
        let terminal = slot.get();
        // Cell box of j1: side walls shrunk, entry and exit sides exact.
        let [mut x0b, mut x1b, mut y0b, mut y1b] = grid.cell_box(j1);
        let m = self.settings.wall_margin * d;
        let entry_dir = tile.entry.and_then(|e| Grid::dir(e, j1));
        use super::grid::Dir;
        let keep = |side: Dir| side == exit.dir || entry_dir.map(|e| e == side.left().left()).unwrap_or(false);
        if !keep(Dir::West) {
            x0b += m;
        }
        if !keep(Dir::East) {
            x1b -= m;
        }
        if !keep(Dir::South) {
            y0b += m;
        }
        if !keep(Dir::North) {
            y1b -= m;
        }
        let cell = [x0b, x1b, y0b, y1b];
        let (v_min, a_max) = match self.vehicle {
            Vehicle::Particle(p) => (p.v_min, p.f_lon),
            Vehicle::Aircraft(a) => (a.v_cr, 0.0),
        };
        let mut x = *x0;
        if let Vehicle::Aircraft(a) = self.vehicle {
            x[3] = a.v_cr;
        }
        let dt = self.settings.dt;
        // Lower bound on the steps: straight line, full acceleration, capped at v_max.
        let dist = (-exit.normal_coord(x[0], x[1])).max(0.0);
        let t_lb = {
            let v0 = x[3].min(v_cell);
            if a_max <= 0.0 {
                dist / v0.max(1e-9)
            } else {
                let t_acc = ((v_cell - v0) / a_max).max(0.0);
                let s_acc = v0 * t_acc + 0.5 * a_max * t_acc * t_acc;
                if s_acc >= dist {
                    (-v0 + (v0 * v0 + 2.0 * a_max * dist).sqrt()) / a_max
                } else {
                    t_acc + (dist - s_acc) / v_cell
                }
            }
        };
        let n_lb = ((t_lb / dt - 1e-9).ceil() as usize).max(1);
        let vehicle = self.vehicle;
        let mut out = Outcome {
            t1: 0.0,
            cost: 0.0,
            end: x,
            solves: 0,
            n_min: 0,
            residual: 0.0,
            mpc_ellipse: 0.0,
            almost: false,
            terminal,
            samples: Samples::default(),
            predictions: Vec::new(),
        };
        let v_range = (v_min, v_cell);
        let solve = |xs: &State, lin: &[(State, Input)], out: &mut Outcome, counters: &mut Counters| {
            let prob = mpc::Problem { vehicle: &vehicle, x0: *xs, lin, dt, cell, v_range, terminal: slot.get() };
            let s = mpc::solve(&prob);
            out.solves += 1;
            counters.solves += 1;
            counters.iterations += s.iterations as u64;
            s
        };
        // The first linearisation: about the current state (LTI), or, when the vehicle heads more
        // than 60° away from the exit normal (a start pose facing away), about a heading that
        // turns uniformly towards the exit normal over the horizon, so that the first convex pass
        // is not linearised 90°–180° away from where the plan goes.
        let lti = |xs: &State, n: usize| -> Vec<(State, Input)> {
            let err = unwrap_near(hn, xs[2]) - xs[2];
            if err.abs() <= std::f64::consts::FRAC_PI_3 || n == 0 {
                return vec![(*xs, [0.0, 0.0]); n];
            }
            let w = err / (n as f64 * dt);
            (0..n)
                .map(|k| {
                    let mut s = *xs;
                    s[2] += err * k as f64 / n as f64;
                    (s, [0.0, w])
                })
                .collect()
        };
        let shift = |s: &mpc::Solution, n: usize| -> Vec<(State, Input)> {
            (0..n)
                .map(|k| {
                    let i = (k + 1).min(s.us.len().saturating_sub(1));
                    (s.xs[(k + 1).min(s.xs.len() - 1)], s.us[i])
                })
                .collect()
        };
        let passes = self.settings.passes.max(1);
        // Two (or more) sequential-convex passes from the LTI point about the current state.
        let scp = |xs: &State, n: usize, out: &mut Outcome, counters: &mut Counters| -> Option<mpc::Solution> {
            let mut lin = lti(xs, n);
            let mut last = None;
            for _ in 0..passes {
                let s = solve(xs, &lin, out, counters);
                if s.status == MpcStatus::Failed {
                    return None;
                }
                lin = (0..n).map(|k| (s.xs[k], s.us[k])).collect();
                last = Some(s);
            }
            last
        };
        let mut n_min = None;
        'boxes: for bx in &boxes {
            slot.set(to_terminal(bx));
            for extra in HORIZON_STEPS {
                let n = n_lb + extra;
                if n > MAX_HORIZON {
                    break;
                }
                if let Some(s) = scp(&x, n, &mut out, &mut self.counters) {
                    if s.slack <= SLACK_TOL {
                        n_min = Some((n, s));
                        break 'boxes;
                    }
                }
            }
        }
        let (n_min, first) = n_min.ok_or(Infeasible::NoHorizon)?;
        out.terminal = slot.get();
        out.n_min = n_min;
        if open_loop {
            return open_loop_outcome(out, &first, &exit, c1, sb, vehicle, grid.value(j1), dt, d);
        }
        // Closed loop.
        let mut hp = n_min + self.settings.margin;
        let mut t = 0.0;
        let mut plan: Option<mpc::Solution> = None;
        let max_steps = n_min + self.settings.margin + 12;
        let tol = 1e-3 * d;
        let [cx0, cx1, cy0, cy1] = grid.cell_box(j1);
        let inside = |p: &State| p[0] >= cx0 - tol && p[0] <= cx1 + tol && p[1] >= cy0 - tol && p[1] <= cy1 + tol;
        if record {
            out.samples.t.push(0.0);
            out.samples.x.push(x);
        }
        let mut u_last: Input = [0.0, 0.0];
        let mut crossed = false;
        for step in 0..max_steps {
            let u = if hp > 0 {
                let try_lin = plan.as_ref().map(|p| shift(p, hp));
                let mut sol = None;
                // The least-slack solve so far (soft terminal set, spec §4.1): when no horizon
                // reaches X̂1 exactly, its first input is applied all the same, and the exit
                // check below decides (ξ1 must lie in Ĉ_1 itself).
                let mut best: Option<(usize, mpc::Solution)> = None;
                let keep = |c: usize, s: mpc::Solution, best: &mut Option<(usize, mpc::Solution)>| {
                    if best.as_ref().map_or(true, |(_, b)| s.slack < b.slack) {
                        *best = Some((c, s));
                    }
                };
                if let Some(lin) = try_lin {
                    let s = solve(&x, &lin, &mut out, &mut self.counters);
                    if s.status != MpcStatus::Failed {
                        if s.slack <= 1e-4 {
                            sol = Some(s);
                        } else {
                            keep(hp, s, &mut best);
                        }
                    }
                }
                if sol.is_none() {
                    // Ahead of or behind the plan (plant mismatch): re-time the arrival.
                    let cands = [hp as i64, hp as i64 - 1, hp as i64 + 1, hp as i64 - 2, hp as i64 + 2, hp as i64 + 3];
                    for &c in cands.iter().filter(|&&c| c >= 1) {
                        let r = scp(&x, c as usize, &mut out, &mut self.counters);
                        if let Some(s) = r {
                            if s.slack <= 1e-4 {
                                hp = c as usize;
                                sol = Some(s);
                                break;
                            }
                            keep(c as usize, s, &mut best);
                        }
                    }
                }
                if sol.is_none() {
                    if let Some((c, s)) = best {
                        hp = c;
                        sol = Some(s);
                    }
                }
                let Some(s) = sol else {
                    return Err(Infeasible::ClosedLoop(format!("no MPC solve succeeded at step {step}")));
                };
                out.residual = out.residual.max(s.residual);
                out.mpc_ellipse = out.mpc_ellipse.max(s.ellipse);
                out.almost |= s.status == MpcStatus::AlmostSolved;
                if record && out.predictions.len() < 200 {
                    out.predictions.push(s.xs.iter().map(|p| (p[0], p[1])).collect());
                }
                let u = s.us[0];
                plan = Some(s);
                hp -= 1;
                u
            } else {
                u_last
            };
            let u = match vehicle {
                Vehicle::Particle(p) => clip_input(&p, x[3], &u, dt),
                Vehicle::Aircraft(a) => {
                    let (wl, wh) = a.omega_range();
                    [0.0, u[1].clamp(wl, wh)]
                }
            };
            u_last = u;
            // Integrate with sub-steps, stop at the exit crossing.
            let h = dt / SUB_STEPS as f64;
            for _ in 0..SUB_STEPS {
                let next = rk4(&x, &u, h);
                if exit.normal_coord(next[0], next[1]) >= 0.0 {
                    // Bisection on the crossing time within this sub-step.
                    let (mut lo, mut hi) = (0.0, h);
                    for _ in 0..50 {
                        let mid = 0.5 * (lo + hi);
                        let p = rk4(&x, &u, mid);
                        if exit.normal_coord(p[0], p[1]) >= 0.0 {
                            hi = mid;
                        } else {
                            lo = mid;
                        }
                    }
                    let mut p = rk4(&x, &u, hi);
                    // Snap onto the line (the bisection leaves < 1e-12).
                    let nc = exit.normal_coord(p[0], p[1]);
                    let (nx, ny) = exit.dir.unit();
                    p[0] -= nc * nx;
                    p[1] -= nc * ny;
                    x = p;
                    t += hi;
                    crossed = true;
                } else {
                    x = next;
                    t += h;
                }
                if !inside(&x) {
                    return Err(Infeasible::Check(format!("left cell ({}, {}) through a wrong side", j1.col, j1.row)));
                }
                if record {
                    out.samples.t.push(t);
                    out.samples.x.push(x);
                    out.samples.u.push(u);
                }
                if crossed {
                    break;
                }
            }
            if crossed {
                break;
            }
        }
        if !crossed {
            return Err(Infeasible::ClosedLoop("did not reach the exit edge".into()));
        }
        if record {
            out.samples.u.push(u_last);
        }
        // Verify the exit state.
        let s = exit.tangential(x[0], x[1]);
        let alpha = x[2] - unwrap_near(exit.dir.heading(), x[2]);
        if !(s >= -tol && s <= d + tol) {
            return Err(Infeasible::Check("crossed the exit line outside the edge".into()));
        }
        if !c1.contains(s, alpha, 2e-3) {
            return Err(Infeasible::Check(format!(
                "exit state (s = {s:.4}, α = {:.2}°) outside the effective target set",
                alpha.to_degrees()
            )));
        }
        if let Vehicle::Particle(p) = vehicle {
            if x[3] > sb.upper[1] + 1e-3 || x[3] < sb.lower[1] - 1e-3 {
                return Err(Infeasible::Check(format!("exit speed {:.4} outside [{:.4}, {:.4}]", x[3], sb.lower[1], sb.upper[1])));
            }
            let _ = ellipse(&p, x[3], &u_last);
        }
        if t.is_nan() || t <= 0.0 {
            return Err(Infeasible::Check("zero crossing time".into()));
        }
        out.t1 = t;
        out.end = x;
        out.cost = match vehicle {
            Vehicle::Particle(_) => t,
            Vehicle::Aircraft(_) => grid.value(j1) * t,
        };
        Ok(out)
    }

    /// The fast surrogate of TILEPLAN used by the search in [`SearchMode::Fast`](super::SearchMode):
    /// the same feasibility screens (speed recursion, non-empty target sets), and the time of a
    /// kinematic crossing of j1 (length d straight, πd/4 through a turn, the distance to the
    /// target box's centre for a start tile) at the largest acceleration f_lon, capped by the
    /// edge speed bound and, in a turn, by √(f_lat·d/2). Returns (A, the state on edge j1|j2).
    pub fn estimate(&mut self, tile: &Tile, x0: &State) -> std::result::Result<(f64, State), Infeasible> {
        let (sb, edges, sets) = self.screen(tile)?;
        let bx = sets[1].inner_box().ok_or(Infeasible::EmptyTarget(1))?;
        let d = self.grid.cell_size();
        let j1 = tile.cells[0];
        let exit = edges[1];
        let (ex, ey) = exit.point(0.5 * (bx.s_lo + bx.s_hi));
        let turn = match tile.entry {
            Some(e) => Grid::dir(e, j1) != Some(exit.dir),
            None => false,
        };
        let len = match tile.entry {
            None => (ex - x0[0]).hypot(ey - x0[1]),
            Some(_) if turn => std::f64::consts::FRAC_PI_4 * d,
            Some(_) => d,
        };
        let heading = exit.dir.heading() + 0.5 * (bx.a_lo + bx.a_hi);
        match self.vehicle {
            Vehicle::Aircraft(a) => {
                let t = len / a.v_cr;
                Ok((self.grid.value(j1) * t, [ex, ey, heading, a.v_cr]))
            }
            Vehicle::Particle(p) => {
                let mut cap = self.grid.value(j1).min(sb.upper[1]);
                if turn {
                    cap = cap.min((p.f_lat * d / 2.0).sqrt());
                }
                let acc = p.f_lon;
                let v_in = x0[3];
                let (t, v_out) = if v_in > cap {
                    let v_end = (v_in * v_in - 2.0 * acc * len).max(0.0).sqrt();
                    if v_end > cap + 1e-9 {
                        return Err(Infeasible::Check("cannot slow down to the edge speed bound".into()));
                    }
                    let t_dec = (v_in - cap) / acc;
                    let s_dec = 0.5 * (v_in + cap) * t_dec;
                    (t_dec + (len - s_dec).max(0.0) / cap, cap)
                } else {
                    let t_acc = (cap - v_in) / acc;
                    let s_acc = 0.5 * (v_in + cap) * t_acc;
                    if s_acc >= len {
                        let v = (v_in * v_in + 2.0 * acc * len).sqrt();
                        ((v - v_in) / acc, v)
                    } else {
                        (t_acc + (len - s_acc) / cap, cap)
                    }
                };
                // Look ahead along the tile: leave j1 slowly enough to brake at f_lon over the
                // straight cells before each later turn (to its turn speed) and each slower cell.
                let mut v_ahead = f64::INFINITY;
                let cells = &tile.cells;
                for m in 1..cells.len() {
                    let straight_before = (m - 1) as f64 * d;
                    let mut limit = self.grid.value(cells[m]);
                    if let (Some(a), Some(b)) = (Grid::dir(cells[m - 1], cells[m]), cells.get(m + 1).and_then(|&n| Grid::dir(cells[m], n))) {
                        if a != b {
                            limit = limit.min((p.f_lat * d / 2.0).sqrt());
                        }
                    }
                    v_ahead = v_ahead.min((limit * limit + 2.0 * acc * straight_before).sqrt());
                    if let (Some(a), Some(b)) = (Grid::dir(cells[m - 1], cells[m]), cells.get(m + 1).and_then(|&n| Grid::dir(cells[m], n))) {
                        if a != b {
                            break;
                        }
                    }
                }
                let (t, v_out) = if v_out > v_ahead {
                    // Brake at the end of j1 from the cruise speed to v_ahead (still ≥ what it
                    // takes: the time of the straight-line profile below the cap).
                    let v_peak = v_out;
                    let s_brake = (v_peak * v_peak - v_ahead * v_ahead) / (2.0 * acc);
                    if s_brake > len {
                        let v_max_in = (v_ahead * v_ahead + 2.0 * acc * len).sqrt();
                        if v_in > v_max_in + 1e-9 {
                            return Err(Infeasible::Check("cannot slow down for the turn ahead".into()));
                        }
                    }
                    (t + (v_peak - v_ahead) / acc - s_brake / v_peak.max(1e-9), v_ahead)
                } else {
                    (t, v_out)
                };
                let v_out = v_out.max(sb.lower[1]);
                if !(t.is_finite() && t > 0.0) {
                    return Err(Infeasible::Check("no crossing time".into()));
                }
                Ok((t, [ex, ey, heading, v_out]))
            }
        }
    }
}

/// The outcome of the open-loop variant: t1 and ξ1 where the predicted trajectory of the N_min
/// solve crosses the exit line (linear interpolation within the crossing step), checked against
/// Ĉ_1 and the speed bounds like the closed loop.
#[allow(clippy::too_many_arguments)]
fn open_loop_outcome(
    mut out: Outcome,
    s: &mpc::Solution,
    exit: &Edge,
    c1: &TargetSet,
    sb: &SpeedBounds,
    vehicle: Vehicle,
    cell_value: f64,
    dt: f64,
    d: f64,
) -> std::result::Result<Outcome, Infeasible> {
    let nc = |p: &State| exit.normal_coord(p[0], p[1]);
    let k = (1..s.xs.len()).find(|&k| nc(&s.xs[k]) >= 0.0).ok_or_else(|| Infeasible::Check("the prediction does not reach the exit line".into()))?;
    let (a, b) = (s.xs[k - 1], s.xs[k]);
    let (na, nb) = (nc(&a), nc(&b));
    let f = if nb - na > 0.0 { (-na / (nb - na)).clamp(0.0, 1.0) } else { 1.0 };
    let mut x: State = [0.0; 4];
    for i in 0..4 {
        x[i] = a[i] + f * (b[i] - a[i]);
    }
    let n = nc(&x);
    let (nx, ny) = exit.dir.unit();
    x[0] -= n * nx;
    x[1] -= n * ny;
    let t = (k as f64 - 1.0 + f) * dt;
    let tol = 1e-3 * d;
    let sv = exit.tangential(x[0], x[1]);
    let alpha = x[2] - unwrap_near(exit.dir.heading(), x[2]);
    if !(sv >= -tol && sv <= d + tol && c1.contains(sv, alpha, 2e-3)) {
        return Err(Infeasible::Check("the predicted exit state lies outside the effective target set".into()));
    }
    if let Vehicle::Particle(_) = vehicle {
        x[3] = x[3].clamp(sb.lower[1], sb.upper[1]);
    }
    if !(t.is_finite() && t > 0.0) {
        return Err(Infeasible::Check("zero crossing time".into()));
    }
    out.residual = s.residual;
    out.mpc_ellipse = s.ellipse;
    out.almost = s.status == MpcStatus::AlmostSolved;
    out.t1 = t;
    out.end = x;
    out.cost = match vehicle {
        Vehicle::Particle(_) => t,
        Vehicle::Aircraft(_) => cell_value * t,
    };
    Ok(out)
}
