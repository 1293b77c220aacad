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

use super::{canonical, poly, propagate, residual, Kin, Problem, Segment, Request};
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
    /// Which case (single bang or quartic root, and its jerk sign) produced it.
    pub case: JerkCase,
    /// Candidate duration (s): the quartic root or the single-bang duration.
    pub tf: f64,
    /// First switch time `t1` (s), MTVP convention: jerk `u` on `[0,t1]` (spec §2.3, (1.14)
    /// corrected, E1); 0 for single bangs; NaN when undefined.
    pub t1: f64,
    /// Second switch time `t2` (s), `t1 <= t2 <= tf` (jerk `-u` on `[t1,t2]`, `u` on `[t2,tf]`;
    /// spec (1.15)): 0 for single bangs; NaN when undefined.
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
    /// First switch time `t1` (s), MTVP convention: jerk `u_m` on `[0,t1]`.
    pub t1: f64,
    /// Second switch time `t2` (s), `t1 <= t2 <= tf`: jerk `-u_m` on `[t1,t2]`, `u_m` on `[t2,tf]`.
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
    let p = Problem::from_request(&Request::jerk_only(sf, v0, a0, vf, af, j_max))?;
    solve_problem(&p)
}

/// Solves the jerk-only problem for validated data (`a_max`, `v_max` are ignored).
pub fn solve_problem(p: &Problem) -> Result<JerkPlan> {
    let n = p.normalized();
    let cands = candidates(&n);
    let best = best_index(&cands).ok_or_else(|| no_candidate(&cands))?;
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
    // The end state is checked once more in physical units (refined or an error).
    let segments = super::optimum::accept(p, &b.segments)?;
    let tf = if segments == canonical(&b.segments) { b.tf } else { segments.iter().map(|g| g.duration).sum() };
    Ok(JerkPlan { tf, u_m: sigma * p.j_max, t1: b.t1, t2: b.t2, case: b.case, segments, candidates: phys })
}

/// The `numerical` error when no candidate of the table verifies.
pub(crate) fn no_candidate(cands: &[JerkCandidate]) -> Error {
    let table: Vec<String> = cands.iter().map(|c| format!("{:?} tf={:.6}: {}", c.case, c.tf, c.note)).collect();
    Error::numerical(format!(
        "jerk-only planner found no valid candidate (this is a numerical failure: a solution always exists); candidates: [{}]",
        table.join("; ")
    ))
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

/// Why a candidate was kept or rejected. The teaching note is formatted from it only when the
/// candidate table is asked for ([`candidates`]); the hot path ([`best`]) never formats.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) enum Verdict {
    /// Reaches the target within [`TOL_RESIDUAL`] with ordered switch times.
    Valid,
    /// A single bang that misses the target (normalised residual).
    BangMiss(f64),
    /// The spurious quartic root `D = u·tf − Δa = 0` (erratum E6).
    Spurious,
    /// Switch times out of order `(t1, t2)`.
    OutOfOrder(f64, f64),
    /// A two-switch profile that misses the target after propagation (normalised residual).
    Miss(f64),
}

impl Verdict {
    /// The teaching note ("" when valid).
    fn note(self) -> String {
        match self {
            Verdict::Valid => String::new(),
            Verdict::BangMiss(r) => format!("single bang misses the target (residual {r:.2e})"),
            Verdict::Spurious => "spurious root of the quartic (D = u·tf − Δa = 0, erratum E6)".into(),
            Verdict::OutOfOrder(t1, t2) => format!("switch times out of order (t1 = {t1:.6}, t2 = {t2:.6})"),
            Verdict::Miss(r) => format!("misses the target after propagation (residual {r:.2e})"),
        }
    }
}

/// One candidate on the stack (no allocation): the pieces are `segs[..n]`.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Cand {
    pub case: JerkCase,
    pub tf: f64,
    pub t1: f64,
    pub t2: f64,
    pub residual: f64,
    pub verdict: Verdict,
    pub segs: [Segment; 3],
    pub n: usize,
}

impl Cand {
    pub fn valid(&self) -> bool {
        self.verdict == Verdict::Valid
    }
    pub fn segments(&self) -> &[Segment] {
        &self.segs[..self.n]
    }
}

/// Number of pieces of [`canonical`]`(segs)`, without allocating.
pub(crate) fn canonical_len(segs: &[Segment]) -> usize {
    let mut n = 0;
    let mut last = f64::NAN;
    for g in segs {
        if g.duration > 0.0 && (n == 0 || g.jerk != last) {
            n += 1;
            last = g.jerk;
        }
    }
    n
}

/// Every candidate (valid or not) for the problem `p` in its own units, in thesis order.
/// Used with normalised data by [`solve_problem`]: the teaching table with its notes.
pub(crate) fn candidates(p: &Problem) -> Vec<JerkCandidate> {
    let mut out = Vec::with_capacity(6);
    visit(p, |c| {
        out.push(JerkCandidate {
            case: c.case,
            tf: c.tf,
            t1: c.t1,
            t2: c.t2,
            valid: c.valid(),
            residual: c.residual,
            note: c.verdict.note(),
            segments: c.segments().to_vec(),
        })
    });
    out
}

/// The minimum-time valid candidate, decided on the stack: the same candidates and the same
/// tie rule as [`best_index`] over [`candidates`], without building the table. The single
/// bangs first, then the roots of both quartics in closed form ([`extremals`]), in ascending
/// order, each built only while it can still win (below the best time so far plus the tie
/// margin): usually one or two are built. `None` only on a numerical failure.
pub(crate) fn best(p: &Problem) -> Option<Cand> {
    let pick = std::cell::RefCell::new(Pick(None));
    // A root above the best time (with a margin over the tie rule and the polish) cannot win.
    let cutoff = || pick.borrow().0.as_ref().map_or(f64::INFINITY, |(b, _)| b.tf * (1.0 + 1e-8));
    bangs(p, &mut |c: &Cand| pick.borrow_mut().consider(c));
    extremals(p, f64::INFINITY, &cutoff, &|_| false, &mut |c: &Cand| pick.borrow_mut().consider(c));
    match pick.into_inner().0 {
        Some((c, _)) => Some(c),
        // Nothing valid (a numerical failure of the closed forms): the safeguarded isolation.
        None => best_isolated(p),
    }
}

/// [`best`] by the safeguarded root isolation of [`two_switch`] (the reference the closed form
/// falls back to): the `−` quartic is searched only below the best time found so far (plus
/// the tie margin), and skipped when [`poly::excludes`] proves it has no root there.
pub(crate) fn best_isolated(p: &Problem) -> Option<Cand> {
    let pick = std::cell::RefCell::new(Pick(None));
    let cutoff = || pick.borrow().0.as_ref().map_or(f64::INFINITY, |(b, _)| b.tf * (1.0 + 1e-8));
    bangs(p, &mut |c: &Cand| pick.borrow_mut().consider(c));
    let search = Search { hi: f64::INFINITY, cutoff: &cutoff, polish: &|_| true };
    two_switch(p, 1.0, &search, &mut |c: &Cand| pick.borrow_mut().consider(c));
    let search = Search { hi: cutoff(), ..search };
    two_switch(p, -1.0, &search, &mut |c: &Cand| pick.borrow_mut().consider(c));
    pick.into_inner().0.map(|(c, _)| c)
}

/// Calls `f` on the two-switch extremals of both jerk signs in ascending duration (PJS before
/// NJS at equal durations, the thesis order): the positive real roots of both quartics in
/// closed form ([`poly::quartic_roots`]), up to `hi` and while a root does not exceed
/// `cutoff()` (read before each). An extremal is polished by Newton steps when its residual
/// exceeds [`TOL_POLISH`] or `polish` asks for it. Where the closed form declines
/// (near-multiple roots, see [`poly::quartic_roots`]) that quartic's roots are isolated as in
/// [`two_switch`].
pub(crate) fn extremals(p: &Problem, hi: f64, cutoff: &dyn Fn() -> f64, polish: &dyn Fn(&[Segment; 3]) -> bool, f: &mut impl FnMut(&Cand)) {
    extremals_in(p, [(0.0, hi); 2], None, cutoff, polish, f);
}

/// The positive real roots of the two quartics ([`quartic`], `+jMax` then `−jMax`) that a
/// search has solved: for sign `i`, `r[i][..n[i]]` holds every root in `(0, covered[i]]`
/// (ascending for the closed form); `covered[i]` is `−∞` where that quartic was not solved.
pub(crate) struct Roots {
    r: [[f64; 8]; 2],
    n: [usize; 2],
    covered: [f64; 2],
}

impl Default for Roots {
    fn default() -> Self {
        Self { r: [[0.0; 8]; 2], n: [0; 2], covered: [f64::NEG_INFINITY; 2] }
    }
}

/// The jerk sign of quartic `i` of [`Roots`] and the windows: `+1` then `−1`.
const SIGNS: [f64; 2] = [1.0, -1.0];

/// [`extremals`] with a window of durations per jerk sign (`windows[0]` for `+jMax`,
/// `windows[1]` for `−jMax`): only the roots `tau` with `lo <= tau <= hi` are visited, and a
/// quartic that [`poly::excludes`] rules out on its (finite) window is not solved at all. An
/// empty window (`lo > hi`) skips that sign. The quartics solved are kept in `solved` when
/// given (for [`valid_extremal_below`]).
pub(crate) fn extremals_in(
    p: &Problem,
    windows: [(f64, f64); 2],
    mut solved: Option<&mut Roots>,
    cutoff: &dyn Fn() -> f64,
    polish: &dyn Fn(&[Segment; 3]) -> bool,
    f: &mut impl FnMut(&Cand),
) {
    let mut roots = [(0.0, 0.0); 16];
    let mut n = 0;
    let mut buf = [0.0; 8];
    for i in 0..2 {
        let (sigma, (lo, hi)) = (SIGNS[i], windows[i]);
        if !(lo <= hi) {
            continue;
        }
        let q = quartic(p, sigma * p.j_max);
        let out = match solved.as_deref_mut() {
            Some(s) => &mut s.r[i],
            None => &mut buf,
        };
        let Some((nr, covered)) = positive_roots(&q, lo, hi, out) else { continue };
        if let Some(s) = solved.as_deref_mut() {
            s.n[i] = nr;
            s.covered[i] = covered;
        }
        let found = match solved.as_deref() {
            Some(s) => &s.r[i][..nr],
            None => &buf[..nr],
        };
        for &tau in found {
            if tau >= lo && tau <= hi {
                roots[n] = (tau, sigma);
                n += 1;
            }
        }
    }
    // Insertion sort by duration (stable: PJS first at equal durations).
    let v = &mut roots[..n];
    for i in 1..v.len() {
        let mut j = i;
        while j > 0 && v[j - 1].0 > v[j].0 {
            v.swap(j - 1, j);
            j -= 1;
        }
    }
    for &(tau, sigma) in v.iter() {
        if tau > cutoff() {
            break;
        }
        let case = if sigma > 0.0 { JerkCase::Pjs } else { JerkCase::Njs };
        f(&extremal_with(p, case, sigma * p.j_max, tau, TOL_POLISH, polish));
    }
}

/// The positive real roots of the quartic `q` ([`quartic`]) when some may lie in `[lo, hi]`:
/// every root in `(0, covered]` into `out[..n]`, `Some((n, covered))`. `None` when
/// [`poly::excludes`] rules the (finite) window out. The closed form [`poly::quartic_roots`]
/// (all roots, `covered = ∞`), or the safeguarded isolation on `[0, hi]` where it declines.
#[inline(always)]
fn positive_roots(q: &[f64; 5], lo: f64, hi: f64, out: &mut [f64; 8]) -> Option<(usize, f64)> {
    // No root in [lo, hi] (a cheap certificate): nothing to visit.
    if hi.is_finite() && poly::excludes(q, lo.max(0.0), hi) {
        return None;
    }
    let mut n = 0;
    match poly::quartic_roots(q) {
        Some((r, nr)) => {
            for &tau in &r[..nr] {
                if tau > 0.0 {
                    out[n] = tau;
                    n += 1;
                }
            }
            Some((n, f64::INFINITY))
        }
        // Near-multiple roots: the safeguarded isolation (as in `two_switch`).
        None => {
            let bound = poly::cauchy_bound(q).min(poly::fujiwara_bound(q)).min(hi);
            if poly::excludes(q, 0.0, bound) {
                return None;
            }
            let (r, nr) = poly::real_roots4(q, 0.0, bound);
            for &tau in &r[..nr.min(8)] {
                if tau > 0.0 && tau <= bound {
                    out[n] = tau;
                    n += 1;
                }
            }
            Some((n, bound))
        }
    }
}

/// Whether a valid two-switch extremal of either sign lasts less than `x`, looking only at the
/// roots outside `skip` (per sign: the windows of an [`extremals_in`] search, whose roots the
/// caller has seen), with the quartics that search `solved` reused.
pub(crate) fn valid_extremal_below(p: &Problem, x: f64, skip: [(f64, f64); 2], solved: &Roots) -> bool {
    let mut fresh = [0.0; 8];
    for i in 0..2 {
        let (sigma, (lo, hi)) = (SIGNS[i], skip[i]);
        let u = sigma * p.j_max;
        let r = if solved.covered[i] >= x {
            &solved.r[i][..solved.n[i]]
        } else {
            match positive_roots(&quartic(p, u), 0.0, x, &mut fresh) {
                Some((nr, _)) => &fresh[..nr],
                None => continue,
            }
        };
        let case = if sigma > 0.0 { JerkCase::Pjs } else { JerkCase::Njs };
        for &tau in r {
            if tau < x && !(tau >= lo && tau <= hi) && extremal_with(p, case, u, tau, TOL_POLISH, &|_| false).valid() {
                return true;
            }
        }
    }
    false
}

/// Residual above which the hot path polishes an extremal by Newton steps on its durations
/// (below it the closed-form durations are exact to rounding: the polish would only move
/// them by rounding amounts).
pub const TOL_POLISH: f64 = 1e-14;

/// The best valid candidate so far and its number of canonical pieces.
struct Pick(Option<(Cand, usize)>);

impl Pick {
    /// The tie rule of [`best_index`]: faster by more than 1e-9 relative, or as fast with
    /// fewer canonical pieces.
    fn consider(&mut self, c: &Cand) {
        if !c.valid() {
            return;
        }
        let n = canonical_len(c.segments());
        let better = match &self.0 {
            None => true,
            Some((b, bn)) => {
                let tie = (c.tf - b.tf).abs() <= 1e-9 * b.tf.max(1e-300);
                (!tie && c.tf < b.tf) || (tie && n < *bn)
            }
        };
        if better {
            self.0 = Some((*c, n));
        }
    }
}

/// Calls `f` on every candidate of `p` (its own units) in thesis order: the single bangs
/// (PJDS, NJDS) where their duration is positive, then every positive real root of the `+`
/// and the `−` quartic (PJS, NJS), each verified by exact propagation.
pub(crate) fn visit(p: &Problem, mut f: impl FnMut(&Cand)) {
    bangs(p, &mut f);
    for sigma in [1.0, -1.0] {
        two_switch(p, sigma, &Search::ALL, &mut f);
    }
}

/// The degenerate single bangs (PJDS, NJDS) where their duration is positive.
pub(crate) fn bangs(p: &Problem, f: &mut impl FnMut(&Cand)) {
    let da = p.af - p.a0;
    let start = p.start();
    let none = Segment { duration: 0.0, jerk: 0.0 };
    for (sigma, case) in [(1.0, JerkCase::Pjds), (-1.0, JerkCase::Njds)] {
        let u = sigma * p.j_max;
        let tau = da / u;
        if tau > 0.0 && tau.is_finite() {
            let segs = [Segment { duration: tau, jerk: u }, none, none];
            let r = residual(p, propagate(start, &segs[..1]), tau);
            let verdict = if r <= TOL_RESIDUAL { Verdict::Valid } else { Verdict::BangMiss(r) };
            f(&Cand { case, tf: tau, t1: 0.0, t2: 0.0, residual: r, verdict, segs, n: 1 });
        }
    }
}

/// How far a search of the two-switch extremals goes (the hot paths cut it short).
pub(crate) struct Search<'a> {
    /// Roots above this time are not isolated (infinite: all of them).
    pub hi: f64,
    /// Roots above this time (read before each root, in ascending order) end the search.
    pub cutoff: &'a dyn Fn() -> f64,
    /// Whether an ordered candidate is worth its Newton polish (unpolished it is still
    /// reported with its residual, so that its time counts).
    pub polish: &'a dyn Fn(&[Segment; 3]) -> bool,
}

impl Search<'static> {
    /// Every root, every candidate polished: the teaching table.
    pub const ALL: Search<'static> = Search { hi: f64::INFINITY, cutoff: &|| f64::INFINITY, polish: &|_| true };
}

/// Calls `f` on the two-switch extremals of jerk sign `sigma` (PJS for `+1`, NJS for `−1`):
/// the positive real roots of the quartic, ascending, as far as `search` allows. A quartic
/// whose roots [`poly::excludes`] rules out on `[0, hi]` is not isolated at all.
pub(crate) fn two_switch(p: &Problem, sigma: f64, search: &Search, f: &mut impl FnMut(&Cand)) {
    let case = if sigma > 0.0 { JerkCase::Pjs } else { JerkCase::Njs };
    let u = sigma * p.j_max;
    let q = quartic(p, u);
    // Both are valid root bounds (same root set); Fujiwara's is much tighter here and keeps
    // the outer isolating interval short.
    let bound = poly::cauchy_bound(&q).min(poly::fujiwara_bound(&q)).min(search.hi);
    if poly::excludes(&q, 0.0, bound) {
        return;
    }
    let (roots, nr) = poly::real_roots4(&q, 0.0, bound);
    for &tau in &roots[..nr.min(roots.len())] {
        if tau > (search.cutoff)() {
            break;
        }
        if tau > 0.0 {
            f(&extremal(p, case, u, tau, search.polish));
        }
    }
}

/// The two-switch candidate of the quartic root `tau` (erratum E6: the spurious root
/// `D = 0` is reported, not built), polished by Newton steps when `polish` says it is worth
/// it (kept when they reduce the residual: long profiles need them).
fn extremal(p: &Problem, case: JerkCase, u: f64, tau: f64, polish_if: &dyn Fn(&[Segment; 3]) -> bool) -> Cand {
    extremal_with(p, case, u, tau, TOL_RESIDUAL, polish_if)
}

/// [`extremal`], polished when the residual exceeds `tol_polish` or `polish_if` says so.
fn extremal_with(p: &Problem, case: JerkCase, u: f64, tau: f64, tol_polish: f64, polish_if: &dyn Fn(&[Segment; 3]) -> bool) -> Cand {
    let da = p.af - p.a0;
    let dv = p.vf - p.v0;
    let start = p.start();
    let none = Segment { duration: 0.0, jerk: 0.0 };
    let d = u * tau - da;
    let mut cand =
        Cand { case, tf: tau, t1: f64::NAN, t2: f64::NAN, residual: f64::INFINITY, verdict: Verdict::Spurious, segs: [none; 3], n: 0 };
    if d.abs() <= 1e-12 * (u.abs() * tau + da.abs() + 1.0) {
        return cand;
    }
    let mut t2 = (0.75 * u * tau * tau - 0.5 * (3.0 * p.af - p.a0) * tau + da * da / (4.0 * u) + dv) / d;
    let mut t1 = t2 - tau / 2.0 + da / (2.0 * u);
    cand.t1 = t1;
    cand.t2 = t2;
    let eps = 1e-9 * tau.max(1.0);
    if !(t1 >= -eps && t1 <= t2 + eps && t2 <= tau + eps) {
        cand.verdict = Verdict::OutOfOrder(t1, t2);
        return cand;
    }
    t1 = t1.clamp(0.0, tau);
    t2 = t2.clamp(t1, tau);
    let mut segs = [
        Segment { duration: t1, jerk: u },
        Segment { duration: t2 - t1, jerk: -u },
        Segment { duration: tau - t2, jerk: u },
    ];
    let mut r = residual(p, propagate(start, &segs), tau);
    if r > tol_polish || polish_if(&segs) {
        if let Some(better) = polish(start, p.target(), &segs) {
            let tb: f64 = better.iter().map(|g| g.duration).sum();
            let rb = residual(p, propagate(start, &better), tb);
            if rb < r {
                segs = better;
                r = rb;
            }
        }
    }
    cand.tf = segs.iter().map(|g| g.duration).sum();
    cand.t1 = segs[0].duration;
    cand.t2 = segs[0].duration + segs[1].duration;
    cand.residual = r;
    cand.verdict = if r <= TOL_RESIDUAL { Verdict::Valid } else { Verdict::Miss(r) };
    cand.segs = segs;
    cand.n = 3;
    cand
}

/// Up to three Newton steps on the three durations of a three-piece profile so that the end
/// state hits `target`. Returns `None` if a step fails or makes a duration negative.
pub(crate) fn polish(start: Kin, target: Kin, segs: &[Segment; 3]) -> Option<[Segment; 3]> {
    let mut cur = *segs;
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
