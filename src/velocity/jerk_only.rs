//! Minimum-time velocity planning with a jerk bound only (MTVP, spec §2), corrected.
//!
//! The optimum is bang-bang with at most two switches: jerk `u` on `[0,t1]`, `-u` on `[t1,t2]`,
//! `u` on `[t2,tf]`, `u = ±jMax`. For each sign we examine
//! * the single bang `tf = (af-a0)/u` (PJDS/NJDS; corrected conditions, E4: checked by
//!   exact propagation instead of the printed formulas),
//! * every positive real root of the quartic `Q_u(tf)` (PJS/NJS; spec §2.3, signed `u`, E2/E3),
//!   rejecting the spurious root where `D = u tf - Δa = 0` (E6) and roots whose switch times
//!   are out of order,
//!
//! verify each candidate by exact forward propagation, and take the **minimum** over all valid
//! candidates of both signs (E5: the thesis' first-hit order can return a longer extremal).
//! Work is done in normalised units (`sf = 1`, `jMax = 1`).

use super::{canonical, poly, propagate, residual, Kin, Problem, Segment, VelocityRequest};
use crate::error::{Error, Result};

/// Acceptance threshold on the normalised end-state residual.
pub const TOL_RESIDUAL: f64 = 1e-9;

/// Which algebraic case produced a candidate (thesis names).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum JerkCase {
    /// Positive-jerk degenerate: a single bang `+jMax`.
    Pjds,
    /// Negative-jerk degenerate: a single bang `-jMax`.
    Njds,
    /// Positive-jerk start, two switches (root of the `+jMax` quartic).
    Pjs,
    /// Negative-jerk start, two switches (root of the `-jMax` quartic).
    Njs,
}

/// One extremal examined by the solver, in physical units.
#[derive(Debug, Clone, PartialEq)]
pub struct JerkCandidate {
    pub case: JerkCase,
    /// Candidate duration (s): the quartic root or the single-bang duration.
    pub tf: f64,
    /// Switch times (s) in the MTVP convention (0 for single bangs; NaN when undefined).
    pub t1: f64,
    pub t2: f64,
    /// Whether the candidate reaches the target within tolerance with ordered switch times.
    pub valid: bool,
    /// Normalised end-state residual after propagation (infinite when not simulated).
    pub residual: f64,
    /// Why it was rejected (empty when valid).
    pub note: String,
    /// The constant-jerk pieces (physical units; empty when not constructible).
    pub segments: Vec<Segment>,
}

/// The jerk-only optimum plus the full candidate table.
#[derive(Debug, Clone, PartialEq)]
pub struct JerkPlan {
    /// Minimum time (s).
    pub tf: f64,
    /// Signed jerk of the first interval (`±jMax`).
    pub u_m: f64,
    /// Switch times (s), MTVP convention.
    pub t1: f64,
    pub t2: f64,
    /// Case of the chosen candidate.
    pub case: JerkCase,
    /// Canonical pieces (zero-length pieces dropped, equal jerks merged), physical units.
    pub segments: Vec<Segment>,
    /// Every candidate in the thesis order (PJDS, NJDS, PJS roots ascending, NJS roots
    /// ascending), valid or not: the teaching table of spec §6 panel 1.
    pub candidates: Vec<JerkCandidate>,
}

impl JerkPlan {
    /// The thesis' answer: the first valid candidate in thesis order (can be non-minimal, E5).
    pub fn thesis_first_hit(&self) -> Option<&JerkCandidate> {
        self.candidates.iter().find(|c| c.valid)
    }
}

/// Solves the jerk-only problem from raw numbers (validated like [`super::plan`]).
pub fn solve(sf: f64, v0: f64, a0: f64, vf: f64, af: f64, j_max: f64) -> Result<JerkPlan> {
    let p = Problem::from_request(&VelocityRequest::jerk_only(sf, v0, a0, vf, af, j_max))?;
    solve_problem(&p)
}

/// Solves the jerk-only problem for validated data (`a_max`, `v_max` are ignored).
pub fn solve_problem(p: &Problem) -> Result<JerkPlan> {
    let n = p.normalized();
    let cands = candidates(&n);
    let best = best_index(&cands).ok_or_else(|| {
        let table: Vec<String> = cands.iter().map(|c| format!("{:?} tf={:.6}: {}", c.case, c.tf, c.note)).collect();
        Error::numerical(format!(
            "jerk-only planner found no valid candidate (this is a numerical failure: a solution always exists); candidates: [{}]",
            table.join("; ")
        ))
    })?;
    let t = p.time_scale();
    // To physical units in place (the same arithmetic as `Problem::denormalize`).
    let phys: Vec<JerkCandidate> = cands
        .into_iter()
        .map(|mut c| {
            c.tf *= t;
            c.t1 *= t;
            c.t2 *= t;
            for g in &mut c.segments {
                *g = Segment { duration: g.duration * t, jerk: g.jerk * p.j_max };
            }
            c
        })
        .collect();
    let b = &phys[best];
    let sigma = match b.case {
        JerkCase::Pjds | JerkCase::Pjs => 1.0,
        _ => -1.0,
    };
    Ok(JerkPlan {
        tf: b.tf,
        u_m: sigma * p.j_max,
        t1: b.t1,
        t2: b.t2,
        case: b.case,
        segments: canonical(&b.segments),
        candidates: phys,
    })
}

/// Index of the minimum-time valid candidate. Ties (within 1e-9 relative) go to the profile
/// with fewer canonical pieces, then to the earlier one in thesis order.
pub(crate) fn best_index(c: &[JerkCandidate]) -> Option<usize> {
    let mut best: Option<usize> = None;
    for (i, ci) in c.iter().enumerate() {
        if !ci.valid {
            continue;
        }
        match best {
            None => best = Some(i),
            Some(b) => {
                let cb = &c[b];
                let tie = (ci.tf - cb.tf).abs() <= 1e-9 * cb.tf.max(1e-300);
                if (!tie && ci.tf < cb.tf) || (tie && canonical(&ci.segments).len() < canonical(&cb.segments).len()) {
                    best = Some(i);
                }
            }
        }
    }
    best
}

/// Quartic `96u²·Q_u(tf)` of spec §2.3 (division-free form), ascending coefficients.
pub fn quartic(p: &Problem, u: f64) -> [f64; 5] {
    let (a0, af, v0, vf, sf) = (p.a0, p.af, p.v0, p.vf, p.sf);
    let da = af - a0;
    let dv = vf - v0;
    let u2 = u * u;
    let u3 = u2 * u;
    [
        -da.powi(4) - 48.0 * u2 * dv * dv + 96.0 * u2 * da * sf,
        4.0 * u * da.powi(3) + 96.0 * u2 * (a0 * vf - af * v0) - 96.0 * u3 * sf,
        48.0 * u3 * (v0 + vf) - 6.0 * u2 * (a0 * a0 + 6.0 * a0 * af + af * af),
        12.0 * u3 * (a0 - af),
        3.0 * u2 * u2,
    ]
}

/// Every candidate (valid or not) for the problem `p` in its own units, in thesis order.
/// Used with normalised data by [`solve_problem`] and by the bounded solver.
pub(crate) fn candidates(p: &Problem) -> Vec<JerkCandidate> {
    candidates_with(p, true)
}

/// [`candidates`]; with `notes = false` the rejection notes are left empty (the bounded solver
/// keeps only the valid candidates, so formatting them would be wasted work).
pub(crate) fn candidates_with(p: &Problem, notes: bool) -> Vec<JerkCandidate> {
    let mut out = Vec::with_capacity(6);
    let da = p.af - p.a0;
    let dv = p.vf - p.v0;
    let start = p.start();
    let target = p.target();
    // Degenerate single bangs.
    for (sigma, case) in [(1.0, JerkCase::Pjds), (-1.0, JerkCase::Njds)] {
        let u = sigma * p.j_max;
        let tau = da / u;
        if tau > 0.0 && tau.is_finite() {
            let segs = vec![Segment { duration: tau, jerk: u }];
            let r = residual(p, propagate(start, &segs), tau);
            let valid = r <= TOL_RESIDUAL;
            let note = if valid || !notes { String::new() } else { format!("single bang misses the target (residual {r:.2e})") };
            out.push(JerkCandidate { case, tf: tau, t1: 0.0, t2: 0.0, valid, residual: r, note, segments: segs });
        }
    }
    // Two-switch extremals.
    for (sigma, case) in [(1.0, JerkCase::Pjs), (-1.0, JerkCase::Njs)] {
        let u = sigma * p.j_max;
        let q = quartic(p, u);
        // Both are valid root bounds (same root set); Fujiwara's is much tighter here and keeps
        // the outer isolating interval short.
        let bound = poly::cauchy_bound(&q).min(poly::fujiwara_bound(&q));
        let (roots, nr) = poly::real_roots4(&q, 0.0, bound);
        for &tau in &roots[..nr] {
            if !(tau > 0.0) {
                continue;
            }
            let d = u * tau - da;
            let mut cand = JerkCandidate {
                case,
                tf: tau,
                t1: f64::NAN,
                t2: f64::NAN,
                valid: false,
                residual: f64::INFINITY,
                note: String::new(),
                segments: Vec::new(),
            };
            if d.abs() <= 1e-12 * (u.abs() * tau + da.abs() + 1.0) {
                if notes {
                    cand.note = "spurious root of the quartic (D = u·tf − Δa = 0, erratum E6)".into();
                }
                out.push(cand);
                continue;
            }
            let mut t2 = (0.75 * u * tau * tau - 0.5 * (3.0 * p.af - p.a0) * tau + da * da / (4.0 * u) + dv) / d;
            let mut t1 = t2 - tau / 2.0 + da / (2.0 * u);
            cand.t1 = t1;
            cand.t2 = t2;
            let eps = 1e-9 * tau.max(1.0);
            if !(t1 >= -eps && t1 <= t2 + eps && t2 <= tau + eps) {
                if notes {
                    cand.note = format!("switch times out of order (t1 = {t1:.6}, t2 = {t2:.6})");
                }
                out.push(cand);
                continue;
            }
            t1 = t1.clamp(0.0, tau);
            t2 = t2.clamp(t1, tau);
            let mut segs = vec![
                Segment { duration: t1, jerk: u },
                Segment { duration: t2 - t1, jerk: -u },
                Segment { duration: tau - t2, jerk: u },
            ];
            let mut r = residual(p, propagate(start, &segs), tau);
            if let Some(better) = polish(start, target, &segs) {
                let tb: f64 = better.iter().map(|g| g.duration).sum();
                let rb = residual(p, propagate(start, &better), tb);
                if rb < r {
                    segs = better;
                    r = rb;
                }
            }
            let tf: f64 = segs.iter().map(|g| g.duration).sum();
            cand.tf = tf;
            cand.t1 = segs[0].duration;
            cand.t2 = segs[0].duration + segs[1].duration;
            cand.residual = r;
            cand.valid = r <= TOL_RESIDUAL;
            if !cand.valid && notes {
                cand.note = format!("misses the target after propagation (residual {r:.2e})");
            }
            cand.segments = segs;
            out.push(cand);
        }
    }
    out
}

/// Up to three Newton steps on the three durations of a three-piece profile so that the end
/// state hits `target`. Returns `None` if a step fails or makes a duration negative.
pub(crate) fn polish(start: Kin, target: Kin, segs: &[Segment]) -> Option<Vec<Segment>> {
    if segs.len() != 3 {
        return None;
    }
    let mut cur = segs.to_vec();
    for _ in 0..3 {
        let end = propagate(start, &cur);
        let f = [end.s - target.s, end.v - target.v, end.a - target.a];
        // Jacobian columns: e^{A T_after} (v_i, a_i, u_i) at the end of piece i.
        let mut cols = [[0.0; 3]; 3];
        let mut k = start;
        let total: f64 = cur.iter().map(|g| g.duration).sum();
        let mut elapsed = 0.0;
        for (i, g) in cur.iter().enumerate() {
            k = k.step(g.duration, g.jerk);
            elapsed += g.duration;
            let tr = total - elapsed;
            let (v, a, u) = (k.v, k.a, g.jerk);
            cols[i] = [v + a * tr + u * tr * tr / 2.0, a + u * tr, u];
        }
        let dx = solve3(cols, [-f[0], -f[1], -f[2]])?;
        for i in 0..3 {
            cur[i].duration += dx[i];
            if cur[i].duration < -1e-12 {
                return None;
            }
            cur[i].duration = cur[i].duration.max(0.0);
        }
    }
    Some(cur)
}

/// Solves `[c0 c1 c2] x = b` (columns given) by Cramer's rule; `None` if singular.
pub(crate) fn solve3(c: [[f64; 3]; 3], b: [f64; 3]) -> Option<[f64; 3]> {
    let det = |m: [[f64; 3]; 3]| {
        m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) - m[1][0] * (m[0][1] * m[2][2] - m[0][2] * m[2][1])
            + m[2][0] * (m[0][1] * m[1][2] - m[0][2] * m[1][1])
    };
    let d = det(c);
    let scale: f64 = c.iter().flatten().map(|x| x.abs()).fold(0.0, f64::max);
    if !(d.abs() > 1e-14 * scale.powi(3)) || !d.is_finite() {
        return None;
    }
    let mut x = [0.0; 3];
    for i in 0..3 {
        let mut m = c;
        m[i] = b;
        x[i] = det(m) / d;
    }
    if x.iter().all(|v| v.is_finite()) {
        Some(x)
    } else {
        None
    }
}
