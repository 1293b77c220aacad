//! Effective target configuration sets Ĉ_k (spec §3.4, §3.6, §3.7) by witness search.
//!
//! Every set lives on one edge, in that edge's coordinates: the tangential coordinate
//! s ∈ [0, d] (from the edge's right end, along the normal turned left) and the heading α
//! relative to the edge normal, α ∈ (−π/2, π/2). A set is stored as one closed interval
//! [α_lo(w), α_hi(w)] (or nothing) at `n_w` uniform samples w of the edge.
//!
//! Ĉ_F on the final edge is the whole edge with every inward-crossing heading (invariant 11).
//! Ĉ_k is found from Ĉ_{k+1} through the cell c_{k+1}, in the cell's local frame (origin at the
//! entry edge's right end, x along the entry normal, y along the entry edge), by trying a small
//! family of curvature-bounded paths from (0, w, α): one arc of curvature ±1/r to a heading, or
//! two such arcs, then a straight line; each is simulated in closed form and accepted when it
//! stays in the square [0, d]² and crosses the exit line inside Ĉ_{k+1} (membership tested
//! conservatively: the tighter of the two neighbouring samples). Every accepted (w, α) has a
//! witness path, so the result is an *inner* approximation (invariant 8). Per w, the feasible
//! headings are scanned coarsely, the longest feasible run is kept (Q14: gaps are treated
//! conservatively) and both ends are refined by bisection.
//!
//! Exits in the local frame: straight (Type 1) x = d with s′ = y, α′ = h; left turn (Type 2)
//! y = d with s′ = d − x, α′ = h − π/2; right turn y = 0 with s′ = x, α′ = h + π/2.

use super::grid::Turn;
use std::f64::consts::{FRAC_PI_2, PI, TAU};

/// Headings closer than this to ±π/2 count as tangent to the edge (not crossing).
pub const HEADING_MARGIN: f64 = 1e-4;

/// Resolution of the witness search.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Resolution {
    /// Samples of the entry edge (≥ 2).
    pub n_w: usize,
    /// Coarse heading samples over (−π/2, π/2) before the bisection (≥ 3).
    pub n_alpha: usize,
    /// Bisection steps at each end of a heading interval.
    pub bisection: usize,
}

impl Default for Resolution {
    fn default() -> Self {
        Self { n_w: 9, n_alpha: 13, bisection: 7 }
    }
}

/// A target set on an edge of length d: heading intervals at uniform samples.
#[derive(Debug, Clone, PartialEq)]
pub struct TargetSet {
    /// Edge length d.
    pub d: f64,
    /// Lower heading bound α_lo(w_i) (relative to the edge normal), NaN when empty.
    pub lo: Vec<f64>,
    /// Upper heading bound α_hi(w_i), NaN when empty.
    pub hi: Vec<f64>,
}

impl TargetSet {
    /// The whole edge with all crossing headings (Ĉ_F, invariant 11).
    pub fn full(d: f64, n_w: usize) -> Self {
        let n = n_w.max(2);
        Self { d, lo: vec![-FRAC_PI_2 + HEADING_MARGIN; n], hi: vec![FRAC_PI_2 - HEADING_MARGIN; n] }
    }

    /// The sample positions w_i.
    pub fn w(&self, i: usize) -> f64 {
        self.d * i as f64 / (self.lo.len() - 1) as f64
    }

    /// Whether sample i is non-empty.
    pub fn has(&self, i: usize) -> bool {
        self.lo.get(i).zip(self.hi.get(i)).is_some_and(|(l, h)| l <= h)
    }

    /// Whether the set is empty.
    pub fn is_empty(&self) -> bool {
        !(0..self.lo.len()).any(|i| self.has(i))
    }

    /// Conservative membership: (s, α) must lie inside the intervals of both neighbouring samples.
    pub fn contains(&self, s: f64, alpha: f64, tol: f64) -> bool {
        let n = self.lo.len();
        if !(s.is_finite() && alpha.is_finite()) || s < -tol * self.d || s > self.d * (1.0 + tol) {
            return false;
        }
        let u = (s / self.d).clamp(0.0, 1.0) * (n - 1) as f64;
        let i0 = (u.floor() as usize).min(n - 1);
        let i1 = (u.ceil() as usize).min(n - 1);
        let ids: &[usize] = if (u - u.round()).abs() < 1e-9 { &[u.round() as usize] } else { &[i0, i1] };
        ids.iter().all(|&i| self.has(i) && alpha >= self.lo[i] - tol && alpha <= self.hi[i] + tol)
    }

    /// The largest-area box [s_a, s_b] × [α_a, α_b] inside the set (§3.7 "simplest"), over
    /// contiguous runs of non-empty samples; `None` when the set is empty.
    pub fn inner_box(&self) -> Option<InnerBox> {
        let n = self.lo.len();
        let mut best: Option<(f64, InnerBox)> = None;
        for i in 0..n {
            let (mut lo, mut hi) = (f64::NEG_INFINITY, f64::INFINITY);
            for j in i..n {
                if !self.has(j) {
                    break;
                }
                lo = lo.max(self.lo[j]);
                hi = hi.min(self.hi[j]);
                if lo > hi {
                    break;
                }
                // Width counts a sample's share so that a single sample still scores.
                let width = self.w(j) - self.w(i) + 1e-3 * self.d;
                let area = width * (hi - lo + 1e-3);
                if best.as_ref().map_or(true, |(a, _)| area > *a) {
                    best = Some((area, InnerBox { s_lo: self.w(i), s_hi: self.w(j), a_lo: lo, a_hi: hi }));
                }
            }
        }
        best.map(|(_, b)| b)
    }
}

impl TargetSet {
    /// Up to `count` small boxes (three samples wide) around the samples nearest to `s`,
    /// each with its heading range moved as close to `alpha` as the set allows.
    pub fn local_boxes(&self, s: f64, alpha: f64, count: usize) -> Vec<InnerBox> {
        let n = self.lo.len();
        let mut order: Vec<usize> = (0..n).filter(|&i| self.has(i)).collect();
        order.sort_by(|&a, &b| (self.w(a) - s).abs().total_cmp(&(self.w(b) - s).abs()));
        let mut out = Vec::new();
        for i in order {
            let (a, b) = (i.saturating_sub(1), (i + 1).min(n - 1));
            if !(a..=b).all(|j| self.has(j)) {
                continue;
            }
            let lo = (a..=b).map(|j| self.lo[j]).fold(f64::NEG_INFINITY, f64::max);
            let hi = (a..=b).map(|j| self.hi[j]).fold(f64::INFINITY, f64::min);
            if lo > hi {
                continue;
            }
            // A heading window of at most 20° containing the clamp of alpha.
            let c = alpha.clamp(lo, hi);
            let half = 10f64.to_radians();
            let (l, h) = ((c - half).max(lo), (c + half).min(hi));
            out.push(InnerBox { s_lo: self.w(a), s_hi: self.w(b), a_lo: l, a_hi: h });
            if out.len() >= count {
                break;
            }
        }
        out
    }
}

/// A convex inner set of a target set: a box in (s, α).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct InnerBox {
    /// Tangential range.
    pub s_lo: f64,
    /// Tangential range.
    pub s_hi: f64,
    /// Heading range (relative to the edge normal).
    pub a_lo: f64,
    /// Heading range.
    pub a_hi: f64,
}

/// One piece of a witness path: curvature (±1/r or 0) and length.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Piece {
    /// Signed curvature.
    pub kappa: f64,
    /// Length.
    pub length: f64,
}

/// A witness path in a cell's local frame and where it leaves.
#[derive(Debug, Clone, PartialEq)]
pub struct Witness {
    /// The pieces, the last one ending on the exit line.
    pub pieces: Vec<Piece>,
    /// Exit coordinate s′ on the exit edge.
    pub s_exit: f64,
    /// Exit heading α′ relative to the exit normal.
    pub a_exit: f64,
}

/// The heading of the exit normal in the local frame.
pub fn exit_normal(turn: Turn) -> f64 {
    match turn {
        Turn::Straight => 0.0,
        Turn::Left => FRAC_PI_2,
        Turn::Right => -FRAC_PI_2,
    }
}

struct Sim {
    d: f64,
    turn: Turn,
    tol: f64,
}

fn wrap(a: f64) -> f64 {
    let w = (a + PI).rem_euclid(TAU) - PI;
    if w <= -PI {
        w + TAU
    } else {
        w
    }
}

impl Sim {
    fn inside(&self, x: f64, y: f64) -> bool {
        x >= -self.tol && x <= self.d + self.tol && y >= -self.tol && y <= self.d + self.tol
    }
    /// (axis, value): exit line x = d (axis 0) or y = d / y = 0 (axis 1).
    fn exit_line(&self) -> (usize, f64) {
        match self.turn {
            Turn::Straight => (0, self.d),
            Turn::Left => (1, self.d),
            Turn::Right => (1, 0.0),
        }
    }
    fn exit_coords(&self, x: f64, y: f64, h: f64) -> (f64, f64) {
        match self.turn {
            Turn::Straight => (y, wrap(h)),
            Turn::Left => (self.d - x, wrap(h - FRAC_PI_2)),
            Turn::Right => (x, wrap(h + FRAC_PI_2)),
        }
    }
    /// Follows an arc of curvature κ ≠ 0 for a heading sweep |Δ|; returns the new pose, or the
    /// exit pose and `true` when it reaches the exit line first; `None` if it leaves the square.
    fn arc(&self, p: (f64, f64, f64), kappa: f64, sweep: f64) -> Option<((f64, f64, f64), bool)> {
        let (x, y, h) = p;
        let r = 1.0 / kappa.abs();
        let sg = kappa.signum();
        // Centre; position at heading φ is c + sg·r·(sin φ, −cos φ).
        let (cx, cy) = (x - sg * r * h.sin(), y + sg * r * h.cos());
        let dist = |phi: f64| -> f64 {
            if sg > 0.0 {
                (phi - h).rem_euclid(TAU)
            } else {
                (h - phi).rem_euclid(TAU)
            }
        };
        let (axis, val) = self.exit_line();
        let u = if axis == 0 { (val - cx) / (sg * r) } else { (cy - val) / (sg * r) };
        let mut cross = f64::INFINITY;
        if u.abs() <= 1.0 {
            let cands = if axis == 0 { [u.asin(), PI - u.asin()] } else { [u.acos(), -u.acos()] };
            for phi in cands {
                let dd = dist(phi);
                if dd > 1e-12 && dd < cross {
                    cross = dd;
                }
            }
        }
        let end = sweep.min(cross);
        let at = |dd: f64| -> (f64, f64, f64) {
            let phi = h + sg * dd;
            (cx + sg * r * phi.sin(), cy - sg * r * phi.cos(), phi)
        };
        let q = at(end);
        if !self.inside(q.0, q.1) {
            return None;
        }
        for b in [0.0, FRAC_PI_2, PI, -FRAC_PI_2] {
            let dd = dist(b);
            if dd <= end {
                let e = at(dd);
                if !self.inside(e.0, e.1) {
                    return None;
                }
            }
        }
        Some((q, cross <= sweep))
    }
    /// A straight line from `p` to the exit line; `None` when it never gets there inside.
    fn straight(&self, p: (f64, f64, f64)) -> Option<(f64, f64, f64)> {
        let (x, y, h) = p;
        let (c, s) = (h.cos(), h.sin());
        let (axis, val) = self.exit_line();
        let (pos, dir) = if axis == 0 { (x, c) } else { (y, s) };
        let t = (val - pos) / dir;
        if !(t.is_finite() && t > self.tol) || dir.abs() < 1e-12 {
            return None;
        }
        let q = (x + t * c, y + t * s, h);
        self.inside(q.0, q.1).then_some(q)
    }
    /// Runs arcs to the headings `targets` (curvature magnitude `k`), then straight.
    fn run(&self, w: f64, alpha: f64, k: f64, targets: &[f64], record: bool) -> Option<(f64, f64, Vec<Piece>)> {
        let mut p = (0.0, w, alpha);
        let mut pieces = Vec::new();
        for &ht in targets {
            let delta = ht - p.2;
            if delta.abs() < 1e-12 {
                continue;
            }
            let kappa = k * delta.signum();
            let (q, exited) = self.arc(p, kappa, delta.abs())?;
            if record {
                pieces.push(Piece { kappa, length: (q.2 - p.2).abs() / k });
            }
            p = q;
            if exited {
                let (s, a) = self.exit_coords(p.0, p.1, p.2);
                return Some((s, a, pieces));
            }
        }
        let q = self.straight(p)?;
        if record {
            pieces.push(Piece { kappa: 0.0, length: (q.0 - p.0).hypot(q.1 - p.1) });
        }
        let (s, a) = self.exit_coords(q.0, q.1, q.2);
        Some((s, a, pieces))
    }
}

/// The heading targets tried: one arc to a heading near the exit normal (5° steps), or two arcs.
fn candidates(turn: Turn) -> Vec<Vec<f64>> {
    let n = exit_normal(turn);
    let deg = PI / 180.0;
    let mut out = vec![vec![]];
    for j in -17..=17 {
        out.push(vec![n + j as f64 * 5.0 * deg]);
    }
    for a in -3..=3 {
        for b in -4..=4 {
            out.push(vec![n + a as f64 * 25.0 * deg, n + b as f64 * 10.0 * deg]);
        }
    }
    out
}

/// Finds a witness path from (0, w, α) through a cell of side d (curvature ≤ κ_max) into `next`.
pub fn witness(d: f64, kappa_max: f64, turn: Turn, next: &TargetSet, w: f64, alpha: f64) -> Option<Witness> {
    let sim = Sim { d, turn, tol: 1e-9 * d };
    for c in candidates(turn) {
        if let Some((s, a, pieces)) = sim.run(w, alpha, kappa_max, &c, true) {
            if next.contains(s, a, 0.0) {
                return Some(Witness { pieces, s_exit: s, a_exit: a });
            }
        }
    }
    None
}

/// Every exit (s′, α′) into `next` that the witness family reaches from (0, w, α) through a
/// cell of side d (curvature ≤ κ_max), sorted by |α′| (closest to the exit normal first).
/// Used to pick a state-aware terminal box X̂1 ⊂ Ĉ_1 that the current state can reach.
pub fn witness_exits(d: f64, kappa_max: f64, turn: Turn, next: &TargetSet, w: f64, alpha: f64) -> Vec<(f64, f64)> {
    let sim = Sim { d, turn, tol: 1e-9 * d };
    let mut out: Vec<(f64, f64)> = candidates(turn)
        .iter()
        .filter_map(|c| sim.run(w, alpha, kappa_max, c, false))
        .filter(|&(s, a, _)| next.contains(s, a, 0.0))
        .map(|(s, a, _)| (s, a))
        .collect();
    out.sort_by(|x, y| x.1.abs().total_cmp(&y.1.abs()));
    out
}

fn feasible(sim: &Sim, cands: &[Vec<f64>], k: f64, next: &TargetSet, w: f64, alpha: f64) -> bool {
    cands.iter().any(|c| sim.run(w, alpha, k, c, false).is_some_and(|(s, a, _)| next.contains(s, a, 0.0)))
}

/// Ĉ_k on the entry edge of a cell of side d with curvature bound κ_max, from the set `next`
/// on its exit edge (Problems 3 and 4 by witness search).
pub fn backward(d: f64, kappa_max: f64, turn: Turn, next: &TargetSet, res: Resolution) -> TargetSet {
    let n_w = res.n_w.max(2);
    let n_a = res.n_alpha.max(3);
    let sim = Sim { d, turn, tol: 1e-9 * d };
    let cands = candidates(turn);
    let mut out = TargetSet { d, lo: vec![f64::NAN; n_w], hi: vec![f64::NAN; n_w] };
    let amax = FRAC_PI_2 - HEADING_MARGIN;
    let step = PI / n_a as f64;
    for i in 0..n_w {
        let w = d * i as f64 / (n_w - 1) as f64;
        let ok = |a: f64| feasible(&sim, &cands, kappa_max, next, w, a);
        let grid: Vec<f64> = (0..n_a).map(|j| -FRAC_PI_2 + (j as f64 + 0.5) * step).collect();
        let flags: Vec<bool> = grid.iter().map(|&a| ok(a)).collect();
        // Longest run of feasible coarse headings.
        let (mut best, mut cur) = (None::<(usize, usize)>, None::<usize>);
        for j in 0..=n_a {
            match (flags.get(j).copied().unwrap_or(false), cur) {
                (true, None) => cur = Some(j),
                (false, Some(s)) => {
                    if best.map_or(true, |(b0, b1)| j - s > b1 - b0 + 1) {
                        best = Some((s, j - 1));
                    }
                    cur = None;
                }
                _ => {}
            }
        }
        let Some((j0, j1)) = best else { continue };
        let refine = |mut good: f64, mut bad: f64| -> f64 {
            for _ in 0..res.bisection {
                let m = 0.5 * (good + bad);
                if ok(m) {
                    good = m;
                } else {
                    bad = m;
                }
            }
            good
        };
        let hi = if j1 + 1 < n_a { refine(grid[j1], grid[j1 + 1]) } else if ok(amax) { amax } else { refine(grid[j1], amax) };
        let lo = if j0 > 0 { refine(grid[j0], grid[j0 - 1]) } else if ok(-amax) { -amax } else { refine(grid[j0], -amax) };
        out.lo[i] = lo;
        out.hi[i] = hi;
    }
    out
}

/// Closed-form oracle, Type 1 (exit x = d, unconstrained): the largest feasible α ≥ 0 at w
/// (spec §3.6), by bisection on the feasibility condition.
pub fn oracle_type1_hi(d: f64, r: f64, w: f64) -> f64 {
    let feasible = |a: f64| -> bool {
        if r * a.sin() <= d {
            w + r * (1.0 - a.cos()) <= d
        } else {
            let t = a.sin() - d / r;
            w + r * ((1.0 - t * t).max(0.0).sqrt() - a.cos()) <= d
        }
    };
    bisect_boundary(feasible, 0.0, FRAC_PI_2)
}

/// Closed-form oracle, Type 2 (left turn, exit y = d, unconstrained): the smallest feasible α.
pub fn oracle_type2_lo(d: f64, r: f64, w: f64) -> f64 {
    let feasible = |a: f64| -> bool {
        if a < 0.0 && w - r * (1.0 - a.cos()) < 0.0 {
            return false;
        }
        let c = a.cos() - (d - w) / r;
        let x_exit = if c > 0.0 { r * ((1.0 - c * c).max(0.0).sqrt() - a.sin()) } else { r * (1.0 - a.sin()) };
        x_exit <= d
    };
    // Feasible set is [α_lo, π/2): bisect from the feasible top down.
    bisect_boundary(feasible, FRAC_PI_2 - 1e-9, -FRAC_PI_2)
}

fn bisect_boundary(ok: impl Fn(f64) -> bool, good: f64, bad: f64) -> f64 {
    if ok(bad) {
        return bad;
    }
    if !ok(good) {
        return f64::NAN;
    }
    let (mut g, mut b) = (good, bad);
    for _ in 0..60 {
        let m = 0.5 * (g + b);
        if ok(m) {
            g = m;
        } else {
            b = m;
        }
    }
    g
}
