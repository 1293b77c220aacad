//! The geometric seed search (issue #14): where to put the cusps, and which direction pattern
//! can work at all, before the η³ multi-optimisation refines a maneuver.
//!
//! The thesis leaves the number of paths, the pattern and the initial z to "offline look-up
//! tables built with stochastic global multi-objective optimisation" (spec §4.5). Here they come
//! from a curvature-bounded geometric search on the same car body and obstacles, run per
//! direction pattern: a **hybrid A\*** over (x, y, heading) cells with the pattern's segment
//! index in the state.
//!
//! * **Motion primitives.** From a node on path k (direction σₖ) the car drives `step` metres
//!   with a constant steering curvature c ∈ {−κₐ, −κₐ/2, 0, κₐ/2, κₐ}, κₐ = `curvature_fraction`·κM
//!   (a margin: the η³ path that replaces the arcs needs room for its curvature transitions).
//!   The exact arc is used: dθ = c·ds with ds = σₖ·step signed along the heading. A primitive
//!   blocked part-way is cut before its first colliding placement when at least 30 % of it is
//!   clear: the car drives up to an obstacle (a kerb, a garage jamb) and can reverse or turn
//!   there, between two lattice steps (what finds seeds out of tight garages).
//! * **Cusps.** A node on path k < h − 1 reached by a motion may switch to path k + 1 at the
//!   same pose (cost `cusp_penalty`): the direction reverses there.
//! * **Collision.** The car body is placed every ≤ 0.4 m of body-point travel along each
//!   primitive (0.25 m along the final Dubins connection) and must keep the separating-axis gap
//!   ≥ `margin` (the shared [`crate::collision`]). A seed may graze an obstacle between
//!   placements: it is only a seed, the refined maneuver is verified densely.
//! * **From the tight end.** The search runs from the end pose (start or goal) with the smaller
//!   clearance, towards the other one: leaving a garage or a bay is easier to find than entering
//!   it, and the analytic expansion then lands in open space. Searching from the goal is the
//!   time-reversed maneuver: paths in reverse order, each driven in the opposite direction, the
//!   same curves and car headings; the seed is turned back before it is returned.
//! * **Goal: analytic expansion.** Expanding a node of the last path, the Dubins words from it
//!   to the goal (radius 1/κₐ, driven in the last direction: a backward path is a forward Dubins
//!   path of the reversed car) are tried shortest first; a collision-free one ends the search.
//!   So the seed reaches the goal pose exactly, or (the goal region) ends within 1.5 cells and
//!   0.2 rad of it.
//! * **Cost and heuristic.** Path length (curved primitives cost 20 % more, which prefers the
//!   straighter seeds the η³ paths fit best) plus the cusp penalties; heuristic: the larger of
//!   the straight-line distance and the heading change still to make over κₐ (both lower bounds
//!   of the length on any path, so a cusp never makes a node look worse), weighted by `greed` ≥ 1
//!   (a weighted A*: seeds need not be optimal, the refinement optimises).
//!
//! The default search adds the seeds of a second, finer lattice ([`SeedSettings::fine`]) to a
//! pattern that has seeds (distinct cusp patterns only). A number of paths none of whose
//! patterns has a seed gets a third lattice at full curvature ([`SeedSettings::tight`]).
//!
//! Several distinct solutions (different cusp cells) are collected, best first, until
//! `max_seeds` or 1.5× the expansions of the first one. Everything is capped by
//! `max_expansions`, so an infeasible pattern costs a bounded time.

use super::car::Car;
use super::maneuver::{Config, Pattern};
use crate::collision::Scene;
use crate::dubins;
use crate::geometry::{unit, wrap_2pi, DVec2, Pose};
use crate::path::Path;
use std::cmp::Reverse;
use std::collections::hash_map::Entry;
use std::collections::{BinaryHeap, HashMap};
use std::f64::consts::{PI, TAU};

/// Settings of the seed search.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SeedSettings {
    /// Position cell size (m).
    pub cell: f64,
    /// Heading cells per turn.
    pub headings: usize,
    /// Length of one motion primitive (m).
    pub step: f64,
    /// κₐ / κM of the primitives and of the analytic Dubins expansion.
    pub curvature_fraction: f64,
    /// Required gap between body and obstacles along the seed (m).
    pub margin: f64,
    /// Cost of a cusp, in metres of path.
    pub cusp_penalty: f64,
    /// Cost of a steering change between consecutive primitives, in metres per κₐ of
    /// curvature change (default 0). A positive one prefers seeds of few constant-curvature
    /// pieces, but it also makes them detour (in tight garages the cusps land metres further
    /// out): the refined maneuvers cost 5–15 % more than from the shortest seeds.
    pub steer_penalty: f64,
    /// Heuristic weight (≥ 1).
    pub greed: f64,
    /// Largest number of node expansions per pattern.
    pub max_expansions: usize,
    /// Largest number of seeds per pattern.
    pub max_seeds: usize,
}

impl Default for SeedSettings {
    fn default() -> Self {
        Self {
            cell: 0.5,
            headings: 72,
            step: 1.0,
            curvature_fraction: 0.95,
            margin: 0.06,
            cusp_penalty: 2.0,
            steer_penalty: 0.0,
            greed: 1.4,
            max_expansions: 12_000,
            max_seeds: 4,
        }
    }
}

impl SeedSettings {
    /// The second, finer lattice of the default search (shorter primitives, more headings, a
    /// less greedy search): its seeds place the cusps where the coarse lattice cannot.
    pub fn fine() -> Self {
        Self { cell: 0.35, headings: 96, step: 0.7, max_expansions: 8_000, max_seeds: 4, greed: 1.2, ..Self::default() }
    }

    /// A nearly shortest-path lattice (0.25 m cells, 128 headings, 0.5 m primitives, heuristic
    /// weight 1.05, a small cusp penalty, 4 cm margin: the settings of the campaign's reference
    /// lattice, with a tenth of its expansions), for the winner's pattern when the search has
    /// work left ([`super::search::Effort::shortest_seed`]). Its cusps lie where the greedy
    /// lattices' do not: over the campaign's 526 planned variations its probe lowered J in 27
    /// (by 0.2–7.9 %, median 3.4 %; 14 garages, 10 parallel gaps, 3 bays).
    pub fn shortest() -> Self {
        Self { cell: 0.25, headings: 128, step: 0.5, margin: 0.04, cusp_penalty: 0.5, greed: 1.05, max_expansions: 12_000, max_seeds: 4, ..Self::default() }
    }

    /// The lattice at full curvature (κₐ = κM) with half the margin and a quarter of the
    /// expansions, for a number of paths none of whose patterns has a seed: a car with a large
    /// turning radius (5.5 m) enters a bay only 0.7 m wider than itself at nearly full lock,
    /// which an η³ maneuver can do (its curvature reaches κM) and the 0.95 κM lattice cannot.
    pub fn tight() -> Self {
        Self { curvature_fraction: 1.0, margin: 0.03, max_expansions: 3_000, ..Self::default() }
    }
}

/// A geometric maneuver for one pattern: the cusp poses and the length of each path.
#[derive(Debug, Clone, PartialEq)]
pub struct Seed {
    /// Cusp poses: rear-axle position and car heading.
    pub cusps: Vec<(DVec2, f64)>,
    /// Length of each path of the geometric maneuver (m).
    pub lengths: Vec<f64>,
    /// At each cusp, the steering curvature (heading change per signed metre, tan δ / l) of
    /// the primitive arriving there and of the one leaving it.
    pub cusp_curvatures: Vec<(f64, f64)>,
    /// Search cost (length with the curvature surcharge, plus cusp penalties).
    pub cost: f64,
}

impl Seed {
    /// Total geometric length of the seed (m): comparable between lattices, unlike
    /// [`Seed::cost`] (which holds each lattice's penalties). J is mostly length, so the
    /// shortest seed is the best predictor of the cheapest refined maneuver.
    pub fn length(&self) -> f64 {
        self.lengths.iter().sum()
    }

    /// Some cusp of the two seeds is more than 1 m or 0.3 rad apart (another cusp pattern).
    pub fn distinct_from(&self, o: &Seed) -> bool {
        o.cusps.iter().zip(&self.cusps).any(|(a, b)| a.0.distance(b.0) > 1.0 || (a.1 - b.1).abs() > 0.3)
    }
}

/// A map keyed by lattice cell ([`SeedSearch::key`]).
type CellMap<V> = HashMap<u64, V>;

#[derive(Clone, Copy)]
struct Node {
    pos: DVec2,
    heading: f64,
    seg: usize,
    g: f64,
    parent: u32,
    /// Length driven on the current path so far.
    seg_len: f64,
    /// This node is a cusp (the first node of path `seg`).
    cusp: bool,
    /// Steering curvature of the primitive that reached this node (a cusp keeps its parent's).
    c: f64,
}

/// The geometric search of one request.
pub struct SeedSearch<'a> {
    car: &'a Car,
    scene: &'a Scene,
    start: Config,
    goal: Config,
    /// The settings (a caller may change them between patterns).
    pub s: SeedSettings,
    /// Region the rear axle must stay in (min, max).
    lo: DVec2,
    hi: DVec2,
    kappa: f64,
    /// Node expansions used so far (all patterns).
    pub expansions: usize,
    /// Work units used so far (body placements × (obstacle pieces + 4), as the search's meter).
    pub work: std::cell::Cell<u64>,
    /// The search stops when `work` reaches this.
    pub work_limit: u64,
}

impl<'a> SeedSearch<'a> {
    /// A search for the request's car, scene, start and goal.
    pub fn new(car: &'a Car, scene: &'a Scene, start: Config, goal: Config, s: SeedSettings) -> Self {
        let a = DVec2::new(start.x, start.y);
        let b = DVec2::new(goal.x, goal.y);
        // Room around start and goal: a car length and 2.5 turning radii (6 … 25 m).
        let pad = DVec2::splat((car.length() + 2.5 / car.max_curvature()).clamp(6.0, 25.0));
        let (mut lo, mut hi) = (a.min(b) - pad, a.max(b) + pad);
        if let Some(bd) = &scene.bounds {
            lo = lo.max(bd.min);
            hi = hi.min(bd.max);
        }
        Self {
            car,
            scene,
            start,
            goal,
            s,
            lo,
            hi,
            kappa: s.curvature_fraction * car.max_curvature(),
            expansions: 0,
            work: std::cell::Cell::new(0),
            work_limit: u64::MAX,
        }
    }

    fn key(&self, n: &Node) -> u64 {
        let ix = ((n.pos.x - self.lo.x) / self.s.cell).floor() as i64 as u64 & 0xFFFF;
        let iy = ((n.pos.y - self.lo.y) / self.s.cell).floor() as i64 as u64 & 0xFFFF;
        let h = self.s.headings as f64;
        let ih = ((wrap_2pi(n.heading) / TAU * h).round() as u64) % self.s.headings as u64;
        (ix << 40) | (iy << 24) | (ih << 8) | n.seg as u64
    }

    /// Is the body clear (gap ≥ margin) at this pose?
    fn clear(&self, p: DVec2, heading: f64) -> bool {
        self.clear_along(p, unit(heading))
    }

    /// As [`SeedSearch::clear`], with the unit heading vector given.
    fn clear_along(&self, p: DVec2, f: DVec2) -> bool {
        self.work.set(self.work.get() + super::evaluate::placement_work(self.scene));
        let b = self.car.body(p, f);
        self.scene.gap(&b, b.radius(), self.s.margin + 0.05).0 >= self.s.margin
    }

    /// Pose after driving the signed distance `ds` with steering curvature `c`.
    fn drive(p: DVec2, heading: f64, c: f64, ds: f64) -> (DVec2, f64) {
        let (q, h, _) = Self::drive_from(p, heading, unit(heading), c, ds);
        (q, h)
    }

    /// As [`SeedSearch::drive`] with the unit heading vector `u0` = (cos, sin) of `heading`
    /// given; also returns the unit heading vector at the end (the same bits as `unit`).
    fn drive_from(p: DVec2, heading: f64, u0: DVec2, c: f64, ds: f64) -> (DVec2, f64, DVec2) {
        if c.abs() < 1e-12 {
            (p + u0 * ds, heading, u0)
        } else {
            let h2 = heading + c * ds;
            let (s2, c2) = h2.sin_cos();
            (p + DVec2::new(s2 - u0.y, u0.x - c2) / c, h2, DVec2::new(c2, s2))
        }
    }

    /// The collision-free shortest Dubins connection from a pose to the goal in `direction`, if
    /// any: its length. The body is checked coarse to fine (every 8th placement first), so a
    /// blocked connection is usually rejected after a few placements.
    fn connect(&self, p: DVec2, heading: f64, direction: f64) -> Option<f64> {
        let back = if direction < 0.0 { PI } else { 0.0 };
        let a = Pose::new(p.x, p.y, heading + back);
        let b = Pose::new(self.goal.x, self.goal.y, self.goal.theta + back);
        let w = dubins::shortest(a, b, 1.0 / self.kappa).ok()?;
        let spacing = 0.25 / (1.0 + self.kappa * self.car.reach());
        let len = w.length();
        let n = (len / spacing).ceil().max(1.0) as usize;
        for phase in [0usize, 4, 2, 6, 1, 3, 5, 7] {
            let mut k = phase.max(1);
            if phase == 0 {
                k = 8;
            }
            while k < n {
                let q = w.point_at(len * k as f64 / n as f64);
                if !self.clear(DVec2::new(q.x, q.y), q.theta + back) {
                    return None;
                }
                k += 8;
            }
        }
        Some(len)
    }

    /// A lower bound of the remaining length, valid on every path of the pattern (so switching
    /// paths never makes a node look worse): the straight-line distance, and the heading change
    /// still to make divided by κₐ (|dθ/ds| ≤ κₐ whichever the direction), plus the remaining
    /// cusp penalties.
    fn heuristic(&self, p: DVec2, heading: f64, seg: usize, pattern: &Pattern) -> f64 {
        let g = DVec2::new(self.goal.x, self.goal.y);
        let rest = (pattern.h - 1 - seg) as f64 * self.s.cusp_penalty;
        let turn = crate::geometry::wrap_angle(heading - self.goal.theta).abs() / self.kappa;
        let mut h = p.distance(g).max(turn);
        if seg + 1 == pattern.h {
            // On the last path the rest is driven in one direction: the Dubins length (radius
            // 1/κₐ, of the reversed car on a backward path) is a lower bound without obstacles.
            let back = if pattern.last() < 0.0 { PI } else { 0.0 };
            let d = dubins::shortest_length(
                Pose::new(p.x, p.y, heading + back),
                Pose::new(self.goal.x, self.goal.y, self.goal.theta + back),
                1.0 / self.kappa,
            );
            if d.is_finite() {
                h = h.max(d);
            }
        }
        h + rest
    }

    /// Seeds for one pattern, best first (empty: no geometric maneuver found within the
    /// budget), searched from the tighter end pose (see the module notes).
    pub fn search(&mut self, pattern: &Pattern) -> Vec<Seed> {
        let gap = |c: &Config| {
            let b = self.car.body(DVec2::new(c.x, c.y), unit(c.theta));
            self.scene.gap(&b, b.radius(), 10.0).0
        };
        if gap(&self.goal) >= gap(&self.start) {
            return self.search_forward(pattern);
        }
        // The time-reversed problem: from the goal to the start, paths reversed, directions negated.
        let rev = Pattern::new(pattern.h, if pattern.last() > 0.0 { -1 } else { 1 });
        std::mem::swap(&mut self.start, &mut self.goal);
        let seeds = self.search_forward(&rev);
        std::mem::swap(&mut self.start, &mut self.goal);
        seeds
            .into_iter()
            .map(|s| Seed {
                cusps: s.cusps.into_iter().rev().collect(),
                lengths: s.lengths.into_iter().rev().collect(),
                // Driven backwards in time, a primitive's steering curvature is unchanged (the
                // heading change per signed metre), arriving and leaving swap.
                cusp_curvatures: s.cusp_curvatures.into_iter().rev().map(|(a, l)| (l, a)).collect(),
                cost: s.cost,
            })
            .collect()
    }

    /// The search from `start` to `goal` for `pattern`.
    fn search_forward(&mut self, pattern: &Pattern) -> Vec<Seed> {
        let s = self.s;
        let mut nodes: Vec<Node> = Vec::new();
        let mut best_g: CellMap<f64> = CellMap::default();
        let mut open: BinaryHeap<(Reverse<u64>, u32)> = BinaryHeap::new();
        let mut seeds: Vec<Seed> = Vec::new();
        let root = Node {
            pos: DVec2::new(self.start.x, self.start.y),
            heading: self.start.theta,
            seg: 0,
            g: 0.0,
            parent: u32::MAX,
            seg_len: 0.0,
            cusp: false,
            c: 0.0,
        };
        nodes.push(root);
        open.push((Reverse(0), 0));
        let curv = [-1.0, -0.5, 0.0, 0.5, 1.0].map(|f| f * self.kappa);
        let sub = ((s.step * (1.0 + self.kappa * self.car.reach())) / 0.4).ceil().max(1.0) as usize;
        let mut used = 0usize;
        let mut limit = s.max_expansions;
        let mut closed: CellMap<()> = CellMap::default();
        while let Some((_, idx)) = open.pop() {
            if used >= limit || seeds.len() >= s.max_seeds || self.work.get() >= self.work_limit {
                break;
            }
            let n = nodes[idx as usize];
            let key = self.key(&n);
            if closed.insert(key, ()).is_some() {
                continue;
            }
            used += 1;
            let sigma = pattern.direction(n.seg);
            // Analytic expansion, more often near the goal (every ⌈d / 3 m⌉-th expansion).
            let d = n.pos.distance(DVec2::new(self.goal.x, self.goal.y));
            let every = ((d / 3.0) as usize).max(1);
            // Or a node already close to the goal pose (the classic hybrid A* goal region): the
            // η³ path that replaces the seed's last path ends exactly at the goal anyway.
            let near = d <= 1.5 * s.cell && crate::geometry::wrap_angle(n.heading - self.goal.theta).abs() <= 0.2 && n.seg_len > 0.0;
            if n.seg + 1 == pattern.h && (used % every == 0 || n.cusp || near) {
                let hit = self.connect(n.pos, n.heading, sigma).or(near.then_some(d));
                if let Some(len) = hit {
                    let seed = self.reconstruct(&nodes, idx, len, pattern);
                    let distinct = seeds.iter().all(|o| o.distinct_from(&seed));
                    if seeds.is_empty() {
                        limit = limit.min(used + used / 2 + 200);
                    }
                    if seeds.is_empty() || distinct {
                        seeds.push(seed);
                    }
                }
            }
            // Switch direction at this pose.
            if n.seg + 1 < pattern.h && n.seg_len >= 0.5 * s.step {
                let m = Node { seg: n.seg + 1, g: n.g + s.cusp_penalty, parent: idx, seg_len: 0.0, cusp: true, ..n };
                self.push(&mut nodes, &mut best_g, &mut open, m, pattern);
            }
            let u0 = unit(n.heading);
            for &c in &curv {
                // The clear placements along the primitive; a blocked one is cut short before the
                // first collision if at least 30 % of it is clear (the car can drive up to an
                // obstacle and reverse there, or start a turn between two lattice steps).
                let mut free = sub;
                for k in 1..=sub {
                    let (p, _, f) = Self::drive_from(n.pos, n.heading, u0, c, sigma * s.step * k as f64 / sub as f64);
                    if !self.clear_along(p, f) {
                        free = k - 1;
                        break;
                    }
                }
                let len = s.step * free as f64 / sub as f64;
                if len < 0.3 * s.step {
                    continue;
                }
                let (p, h) = Self::drive(n.pos, n.heading, c, sigma * len);
                if p.x < self.lo.x || p.y < self.lo.y || p.x > self.hi.x || p.y > self.hi.y {
                    continue;
                }
                let cost = len * (1.0 + 0.2 * c.abs() / self.kappa) + s.steer_penalty * (c - n.c).abs() / self.kappa;
                let m = Node { pos: p, heading: h, seg: n.seg, g: n.g + cost, parent: idx, seg_len: n.seg_len + len, cusp: false, c };
                self.push(&mut nodes, &mut best_g, &mut open, m, pattern);
            }
            if nodes.len() > 4_000_000 {
                break;
            }
        }
        self.expansions += used;
        crate::numeric::order::sort_by_key(&mut seeds, |s| s.cost);
        seeds
    }

    fn push(&self, nodes: &mut Vec<Node>, best_g: &mut CellMap<f64>, open: &mut BinaryHeap<(Reverse<u64>, u32)>, m: Node, p: &Pattern) {
        match best_g.entry(self.key(&m)) {
            Entry::Occupied(e) if *e.get() <= m.g => return,
            Entry::Occupied(mut e) => {
                e.insert(m.g);
            }
            Entry::Vacant(e) => {
                e.insert(m.g);
            }
        }
        let f = m.g + self.s.greed * self.heuristic(m.pos, m.heading, m.seg, p);
        nodes.push(m);
        open.push((Reverse(f.max(0.0).to_bits()), (nodes.len() - 1) as u32));
    }

    fn reconstruct(&self, nodes: &[Node], idx: u32, last_len: f64, pattern: &Pattern) -> Seed {
        let mut cusps = Vec::new();
        let mut curvatures = Vec::new();
        let mut lengths = vec![0.0; pattern.h];
        let mut i = idx;
        let total = nodes[idx as usize].g + last_len;
        lengths[pattern.h - 1] += last_len;
        // The steering curvature leaving the node visited before (its child on the path); the
        // last path ends on the Dubins connection, whose first arc is not recorded: 0.
        let mut leaving = 0.0;
        while i != u32::MAX {
            let n = nodes[i as usize];
            if n.cusp {
                cusps.push((n.pos, n.heading));
                curvatures.push((n.c, leaving));
            }
            leaving = n.c;
            if n.parent != u32::MAX {
                let p = nodes[n.parent as usize];
                if !n.cusp {
                    lengths[n.seg] += n.seg_len - p.seg_len;
                }
            }
            i = n.parent;
        }
        cusps.reverse();
        curvatures.reverse();
        Seed { cusps, lengths, cusp_curvatures: curvatures, cost: total }
    }
}
