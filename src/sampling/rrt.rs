//! Kinodynamic RRT and T-RRT (spec seed002 §5.1).
//!
//! Each iteration draws a target state (the goal region with probability `goal_bias`), finds
//! the nearest tree node (spatial hash on positions, exact under the metric), draws
//! `inputs_per_extension` random admissible inputs (1 in the paper), integrates each for δ and
//! keeps the end closest to the target. T-RRT adds the transition test of Jaillet et al. on the
//! system's cost map: downhill moves are accepted, uphill ones with probability
//! exp(−Δc / (K·T)), where the temperature T falls after an accepted uphill move and rises by
//! the factor α after `n_fail_max` consecutive rejections. The run stops when an extension
//! enters the goal, or when a budget runs out.

use super::{Rng, System};

/// T-RRT parameters.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TRrt {
    /// Initial temperature T0 (default 1e-2).
    pub t0: f64,
    /// Temperature factor α > 1 (default 2).
    pub alpha: f64,
    /// Rejections before the temperature rises (default 10).
    pub n_fail_max: usize,
}

impl Default for TRrt {
    fn default() -> Self {
        Self { t0: 1e-2, alpha: 2.0, n_fail_max: 10 }
    }
}

/// Which planner.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Variant {
    /// Standard kinodynamic RRT.
    Rrt,
    /// Transition-based RRT on the system's cost map.
    TRrt(TRrt),
}

/// Settings of one run.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Config {
    /// Integration time δ of one extension.
    pub delta: f64,
    /// Random inputs tried per extension (default 1, as in the paper).
    pub inputs_per_extension: usize,
    /// Probability of steering towards the goal region (default 0.05).
    pub goal_bias: f64,
    /// Seed.
    pub seed: u64,
    /// Largest tree size.
    pub max_nodes: usize,
    /// Largest number of iterations.
    pub max_iterations: usize,
    /// RRT or T-RRT.
    pub variant: Variant,
}

impl Default for Config {
    fn default() -> Self {
        Self {
            delta: 1.0,
            inputs_per_extension: 1,
            goal_bias: 0.05,
            seed: 1,
            max_nodes: 20_000,
            max_iterations: 100_000,
            variant: Variant::Rrt,
        }
    }
}

/// A tree node.
#[derive(Debug, Clone, PartialEq)]
pub struct Node<S, U> {
    /// The state.
    pub state: S,
    /// The parent (None for the root).
    pub parent: Option<usize>,
    /// The input held from the parent.
    pub input: Option<U>,
    /// Integration time from the parent (δ, or less on the last edge).
    pub duration: f64,
}

/// How a run ended.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Status {
    /// The goal region was entered.
    Reached,
    /// The node budget ran out.
    NodeBudget,
    /// The iteration budget ran out.
    IterationBudget,
}

/// The outcome of a run.
#[derive(Debug, Clone, PartialEq)]
pub struct Outcome<S, U> {
    /// How it ended.
    pub status: Status,
    /// The whole tree.
    pub nodes: Vec<Node<S, U>>,
    /// Node indices from the root to the goal node (empty when not reached).
    pub path: Vec<usize>,
    /// Travel time of the path: Σ durations = (edges − 1)·δ + the last, partial edge (inv. 26).
    pub cost: f64,
    /// Iterations made.
    pub iterations: usize,
    /// Extensions rejected as invalid (collision or speed limit).
    pub invalid: usize,
    /// Extensions rejected by the T-RRT transition test.
    pub rejected: usize,
}

struct Index {
    x0: f64,
    y0: f64,
    size: f64,
    nx: usize,
    ny: usize,
    buckets: Vec<Vec<usize>>,
}

impl Index {
    fn new(b: [f64; 4]) -> Self {
        let w = (b[1] - b[0]).max(1e-9);
        let h = (b[3] - b[2]).max(1e-9);
        let size = (w.max(h) / 48.0).max(1e-9);
        let nx = ((w / size).ceil() as usize).clamp(1, 64);
        let ny = ((h / size).ceil() as usize).clamp(1, 64);
        Self { x0: b[0], y0: b[2], size, nx, ny, buckets: vec![Vec::new(); nx * ny] }
    }
    fn cell(&self, p: (f64, f64)) -> (usize, usize) {
        let cx = ((p.0 - self.x0) / self.size).floor().clamp(0.0, (self.nx - 1) as f64) as usize;
        let cy = ((p.1 - self.y0) / self.size).floor().clamp(0.0, (self.ny - 1) as f64) as usize;
        (cx, cy)
    }
    fn insert(&mut self, p: (f64, f64), id: usize) {
        let (cx, cy) = self.cell(p);
        self.buckets[cy * self.nx + cx].push(id);
    }
    /// Exact nearest under `dist` (which must dominate the Euclidean distance of positions).
    fn nearest(&self, p: (f64, f64), dist: impl Fn(usize) -> f64) -> Option<usize> {
        let (cx, cy) = self.cell(p);
        let mut best: Option<(f64, usize)> = None;
        let rmax = self.nx.max(self.ny);
        for r in 0..=rmax {
            let (xa, xb) = (cx.saturating_sub(r), (cx + r).min(self.nx - 1));
            let (ya, yb) = (cy.saturating_sub(r), (cy + r).min(self.ny - 1));
            for by in ya..=yb {
                for bx in xa..=xb {
                    if bx.abs_diff(cx) != r && by.abs_diff(cy) != r {
                        continue;
                    }
                    for &id in &self.buckets[by * self.nx + bx] {
                        let d = dist(id);
                        if best.map_or(true, |(bd, bi)| d < bd || (d == bd && id < bi)) {
                            best = Some((d, id));
                        }
                    }
                }
            }
            // Anything in ring r+1 or beyond is at least r·size away in position (points
            // outside the bounds are clamped to border buckets, which only makes this safer).
            if let Some((bd, _)) = best {
                if bd <= r as f64 * self.size {
                    break;
                }
            }
        }
        best.map(|(_, i)| i)
    }
}

/// Runs RRT or T-RRT from `start`.
pub fn run<S: System>(sys: &S, start: S::State, cfg: &Config) -> Outcome<S::State, S::Input> {
    let mut rng = Rng::new(cfg.seed);
    let mut nodes = vec![Node { state: start.clone(), parent: None, input: None, duration: 0.0 }];
    let mut index = Index::new(sys.bounds());
    index.insert(sys.position(&start), 0);
    let mut out = Outcome {
        status: Status::IterationBudget,
        nodes: Vec::new(),
        path: Vec::new(),
        cost: 0.0,
        iterations: 0,
        invalid: 0,
        rejected: 0,
    };
    let (mut temp, mut n_fail) = (0.0, 0usize);
    let k_norm = sys.cost(&start).abs().max(1e-9);
    if let Variant::TRrt(t) = cfg.variant {
        temp = t.t0;
    }
    let mut goal_node = None;
    for it in 0..cfg.max_iterations {
        out.iterations = it + 1;
        if nodes.len() >= cfg.max_nodes {
            out.status = Status::NodeBudget;
            break;
        }
        let target = if rng.uniform() < cfg.goal_bias { sys.sample_goal(&mut rng) } else { sys.sample_state(&mut rng) };
        let Some(near) = index.nearest(sys.position(&target), |i| sys.distance(&nodes[i].state, &target)) else { break };
        let mut best: Option<(f64, S::Input, super::Extension<S::State>)> = None;
        for _ in 0..cfg.inputs_per_extension.max(1) {
            let u = sys.sample_input(&mut rng, &nodes[near].state);
            match sys.propagate(&nodes[near].state, &u, cfg.delta) {
                Some(e) => {
                    let d = if e.goal { -1.0 } else { sys.distance(&e.end, &target) };
                    if best.as_ref().map_or(true, |(bd, _, _)| d < *bd) {
                        best = Some((d, u, e));
                    }
                }
                None => out.invalid += 1,
            }
        }
        let Some((_, u, e)) = best else { continue };
        if let Variant::TRrt(t) = cfg.variant {
            let (ci, cj) = (sys.cost(&nodes[near].state), sys.cost(&e.end));
            if cj > ci && !e.goal {
                let p = (-(cj - ci) / (k_norm * temp)).exp();
                if rng.uniform() < p {
                    temp /= t.alpha;
                    n_fail = 0;
                } else {
                    if n_fail > t.n_fail_max {
                        temp *= t.alpha;
                        n_fail = 0;
                    } else {
                        n_fail += 1;
                    }
                    out.rejected += 1;
                    continue;
                }
            }
        }
        let id = nodes.len();
        index.insert(sys.position(&e.end), id);
        let goal = e.goal;
        nodes.push(Node { state: e.end, parent: Some(near), input: Some(u), duration: e.duration });
        if goal {
            goal_node = Some(id);
            out.status = Status::Reached;
            break;
        }
    }
    if let Some(g) = goal_node {
        let mut p = vec![g];
        while let Some(q) = nodes[*p.last().unwrap_or(&0)].parent {
            p.push(q);
        }
        p.reverse();
        out.cost = p.iter().map(|&i| nodes[i].duration).sum();
        out.path = p;
    }
    out.nodes = nodes;
    out
}
