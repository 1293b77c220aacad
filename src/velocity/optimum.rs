//! The hot path of the exact planner: decide the profile family first, allocate nothing.
//!
//! [`solve`] returns the same optimum as the full enumeration of [`super::bounded`] and the
//! candidate table of [`super::jerk_only`] (the same candidates, verified by the same checks,
//! compared by the same tie rule), but on the stack and with early exits, cheapest first:
//!
//! 1. **jerk only**: the best of the single bangs and the roots of the two quartics, in closed
//!    form and ascending, built only while they can win ([`super::jerk_only::best`]); no notes,
//!    no table. Where its end state misses in physical units (badly conditioned data), the
//!    safeguarded isolation with every extremal polished decides instead.
//! 2. **rest to rest** (`v0 = a0 = vf = af = 0`, bounded): the classical symmetric S-curve in
//!    closed form (accelerate to a peak velocity `vp` — with an acceleration plateau when
//!    `vp > aMax²/jMax` — cruise at `vMax` if the distance allows, mirror). It is verified like
//!    any candidate and falls through to step 3 if the check fails.
//! 3. **cruises first** (closed forms, [`super::bounded_cruise`]): the fastest verified cruise
//!    bounds the rest of the search; a cruise at `vMax` that never reverses, or whose duration
//!    times `max(v0, vf, 0)` does not exceed the distance, is the optimum ([`cruise_ramps`],
//!    [`cruise_beats_slow_ends`]).
//! 4. **bounds inactive**: the jerk-only extremals below that bound (the quartics' roots in
//!    closed form, [`super::jerk_only::extremals_in`], ascending, each built only while it can
//!    win), each jerk sign only on the durations where its accelerations can stay within
//!    `±aMax` ([`ramp_window`]; most plateau problems solve neither quartic). The jerk-only
//!    optimum is a lower bound on the bounded minimum time (the bounded feasible set is a
//!    subset): if the best verified profile is a three-ramp one that takes that time, it is
//!    the optimum (the roots outside the windows are solved only to confirm this).
//!    A verified cruise at `vMax` whose ramps take no longer than that lower bound is the
//!    optimum as well ([`cruise_ramps`]).
//! 5. otherwise the plateau families ([`super::bounded_ramps`]), each sub-interval skipped when
//!    its least possible duration exceeds the best so far, each candidate verified as it is
//!    produced and only the best kept.
//!
//! Every returned profile is checked once more in physical units ([`check_terminal`]): its
//! end state, by exact propagation, must be the target to within a tolerance relative to the
//! data (not to the profile, whose own magnitudes can be huge when the data are badly
//! conditioned). A profile that fails is refined by Newton steps on its durations; if it still
//! fails the result is a `numerical` error, never a wrong profile.

use super::bounded::{self, verify};
use super::jerk_only::{self, Cand, JerkCase};
use super::{bounded_cruise, bounded_ramps, propagate, Kin, Method, Problem, Segment, Request};
use crate::error::{Error, Result};

/// Most pieces of an optimal profile (a cruise with two plateaus: 3 + 1 + 3).
pub const MAX_PIECES: usize = 7;

/// Relative tolerance of the end-state check in physical units (see [`check_terminal`]).
pub const TOL_TERMINAL: f64 = 1e-8;

/// The profile family of a plan: a jerk-only case, a bounded family, or the LP.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Family {
    /// Jerk only: a single bang `+jMax`.
    Pjds,
    /// Jerk only: a single bang `−jMax`.
    Njds,
    /// Jerk only: `+jMax` first, two switches.
    Pjs,
    /// Jerk only: `−jMax` first, two switches.
    Njs,
    /// Bounded: three jerk ramps, no plateau, no cruise (a jerk-only extremal within bounds).
    ThreeRamps,
    /// Bounded: an acceleration plateau at the first peak.
    PlateauFirst,
    /// Bounded: an acceleration plateau at the second peak.
    PlateauSecond,
    /// Bounded: acceleration plateaus at both peaks.
    PlateauBoth,
    /// Bounded: a cruise at `vMax`.
    CruiseMax,
    /// Bounded: a cruise at `vMin`.
    CruiseMin,
    /// Not an exact family: the thesis' discretised LP (teaching mode).
    Lp,
}

impl Family {
    /// The name shown by the playground ("PJS", "cruise at vMax", ...).
    pub fn as_str(self) -> &'static str {
        match self {
            Family::Pjds => "PJDS",
            Family::Njds => "NJDS",
            Family::Pjs => "PJS",
            Family::Njs => "NJS",
            Family::ThreeRamps => "three ramps",
            Family::PlateauFirst => "plateau at the first acceleration peak",
            Family::PlateauSecond => "plateau at the second acceleration peak",
            Family::PlateauBoth => "plateaus at both acceleration peaks",
            Family::CruiseMax => "cruise at vMax",
            Family::CruiseMin => "cruise at vMin",
            Family::Lp => "LP",
        }
    }

    /// The family of a jerk-only case.
    pub fn of_case(c: JerkCase) -> Self {
        match c {
            JerkCase::Pjds => Family::Pjds,
            JerkCase::Njds => Family::Njds,
            JerkCase::Pjs => Family::Pjs,
            JerkCase::Njs => Family::Njs,
        }
    }
}

impl std::fmt::Display for Family {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.as_str())
    }
}

/// Up to [`MAX_PIECES`] canonical pieces on the stack.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Pieces {
    segs: [Segment; MAX_PIECES],
    n: usize,
}

impl Pieces {
    const EMPTY: Pieces = Pieces { segs: [Segment { duration: 0.0, jerk: 0.0 }; MAX_PIECES], n: 0 };

    /// The canonical form of `segs` (zero-length pieces dropped, equal jerks merged), as
    /// [`super::canonical`] computes it.
    fn canonical(segs: &[Segment]) -> Pieces {
        let mut out = Pieces::EMPTY;
        for g in segs {
            if !(g.duration > 0.0) {
                continue;
            }
            if out.n > 0 && out.segs[out.n - 1].jerk == g.jerk {
                out.segs[out.n - 1].duration += g.duration;
            } else if out.n < MAX_PIECES {
                out.segs[out.n] = *g;
                out.n += 1;
            }
        }
        out
    }
    fn as_slice(&self) -> &[Segment] {
        &self.segs[..self.n]
    }
}

/// A minimum-time profile, on the stack.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Optimum {
    /// Minimum time (s).
    pub tf: f64,
    /// The family of the profile.
    pub family: Family,
    /// Jerk only: the MTVP switch times (s; 0 for single bangs). NaN for bounded problems.
    pub t1: f64,
    /// See [`Optimum::t1`].
    pub t2: f64,
    pieces: Pieces,
}

impl Optimum {
    /// The canonical constant-jerk pieces (physical units).
    pub fn segments(&self) -> &[Segment] {
        self.pieces.as_slice()
    }
}

/// The exact minimum-time profile of a request (its `method` is ignored), validated like
/// [`super::plan`], without the teaching details and without allocating.
pub fn optimum(req: &Request) -> Result<Optimum> {
    let p = Problem::from_request(&Request { method: Method::Exact, ts: None, steps: None, ..*req })?;
    solve(&p)
}

/// [`optimum`] for validated data.
pub fn solve(p: &Problem) -> Result<Optimum> {
    let ts = p.time_scale();
    let n = p.normalized_at(ts);
    if p.is_jerk_only() {
        let Some(c) = jerk_only::best(&n) else { return Err(no_jerk_candidate(&n)) };
        return finish(p, ts, Family::of_case(c.case), c.segments(), (c.t1, c.t2)).or_else(|e| {
            // Badly conditioned data: every extremal polished, as the isolation path does.
            match jerk_only::best_isolated(&n) {
                Some(c) => finish(p, ts, Family::of_case(c.case), c.segments(), (c.t1, c.t2)),
                None => Err(e),
            }
        });
    }
    bounded::check_boundary(p)?;
    if n.v0 == 0.0 && n.a0 == 0.0 && n.vf == 0.0 && n.af == 0.0 {
        if let Some((family, segs)) = rest_to_rest(&n) {
            if verify(&n, &segs).is_some() {
                return finish(p, ts, family, &segs, NO_SWITCHES);
            }
        }
    }
    // The cruises first (closed forms, cheap): their time bounds the search of the others.
    let mut best = Best::default();
    bounded_cruise::visit(&n, &mut |family, segs| best.consider(&n, family, segs));
    // A cruise at vMax that never reverses, or that no profile with the boundary velocities
    // as its fastest could beat, is the optimum ([`cruise_ramps`], [`cruise_beats_slow_ends`]).
    if let Some((tf, Family::CruiseMax, pieces)) = &best.0 {
        if matches!(cruise_ramps(&n, pieces.as_slice()), Some((_, v_least)) if v_least >= 0.0 || cruise_beats_slow_ends(&n, *tf)) {
            return best.finish(p, ts);
        }
    }
    // The jerk-only extremals (three ramps) below that time (with a margin over the tie rule
    // and the polish), each sign only on the durations where its accelerations can stay
    // within ±aMax ([`ramp_window`]: the others fail the verification anyway). `lower` is the
    // least valid jerk-only time seen: together with the roots outside the windows
    // ([`jerk_only::valid_extremal_below`], asked only when a certificate needs it) it is the
    // jerk-only optimum, a lower bound of every bounded profile (a verified cruise is
    // feasible, so that optimum is below its time).
    let hi = best.cutoff() * (1.0 + 1e-8);
    let windows = [ramp_window(&n, 1.0, hi), ramp_window(&n, -1.0, hi)];
    let mut lower = f64::INFINITY;
    let best = std::cell::RefCell::new(best);
    let mut ramp = |c: &Cand| {
        if c.valid() {
            lower = lower.min(c.tf);
            best.borrow_mut().consider(&n, Family::ThreeRamps, c.segments());
        }
    };
    jerk_only::bangs(&n, &mut ramp);
    let cut = || best.borrow().cutoff() * (1.0 + 1e-8);
    // Both quartics in closed form, roots ascending, while they can still win.
    let mut solved = jerk_only::Roots::default();
    jerk_only::extremals_in(&n, windows, Some(&mut solved), &cut, &|_| false, &mut ramp);
    let mut best = best.into_inner();
    // No valid jerk-only profile lasts less than `x`: those seen, then those outside the windows.
    let lower_at_least = |x: f64| lower >= x && !jerk_only::valid_extremal_below(&n, x, windows, &solved);
    // Step 4: a three-ramp optimum that takes the least time of all extremals: nothing is faster.
    if let Some((tf, Family::ThreeRamps, _)) = best.0 {
        if lower.is_finite() && tf <= lower * (1.0 + 1e-12) && !jerk_only::valid_extremal_below(&n, tf / (1.0 + 1e-12), windows, &solved) {
            return best.finish(p, ts);
        }
    }
    // A cruise at vMax whose ramps last less than any profile can (the jerk-only optimum is a
    // lower bound of every bounded profile): see [`cruise_ramps`].
    if let Some((tf, Family::CruiseMax, pieces)) = &best.0 {
        if let Some((ramps, _)) = cruise_ramps(&n, pieces.as_slice()) {
            if lower_at_least(ramps + 1e-9 * tf) {
                return best.finish(p, ts);
            }
        }
    }
    let cutoff = std::cell::Cell::new(best.cutoff());
    bounded_ramps::visit_plateaus(&n, &|| cutoff.get(), &mut |family, segs| {
        best.consider(&n, family, segs);
        cutoff.set(best.cutoff());
    });
    if best.0.is_none() {
        return Err(bounded::diagnose(p));
    }
    best.finish(p, ts)
}

const NO_SWITCHES: (f64, f64) = (f64::NAN, f64::NAN);

/// The durations `[lo, hi]` (cut at `hi`) of the three-ramp profiles of jerk sign `σ` whose
/// accelerations can stay within `±aMax` (normalised units; an empty window, `lo > hi`, when
/// none can). Jerk `σ, −σ, σ` takes `a0 → a1 → a2 → af` in `τ = 2E + σ(af − a0)` with
/// `E = σ(a1 − a2) >= 0` the middle ramp; the velocity condition (spec §3.1, as in
/// `bounded_ramps`) is `a1² − a2² = K = σΔv + (a0² − af²)/2`, so `a1 = σ(E + K/E)/2`,
/// `a2 = σ(K/E − E)/2`, and `|a1|, |a2| <= aM` ⇔ `E² + |K| <= 2aM·E` ⇔
/// `E ∈ [aM − √(aM² − |K|), aM + √(aM² − |K|)]` (none if `|K| > aM²`).
///
/// A superset, so that no profile the verification accepts is dropped: `aM` widened by 1e-6
/// relative (the verification allows 1e-9), `|K|` lowered by `κ = 3e-7·(1 + |v0| + |vf| + a0² +
/// af² + aM²)` (the velocity and acceleration misses a verified profile may have, up to 1e-8
/// of their scales, move `K` by less), the ends moved out by `1e-6·(1 + |τ| + |a0| + |af|)`
/// (its final acceleration miss moves `τ` by less). Non-finite data give the whole `[0, hi]`.
fn ramp_window(n: &Problem, sigma: f64, hi: f64) -> (f64, f64) {
    let am = n.a_max * (1.0 + 1e-6);
    let (a02, af2) = (n.a0 * n.a0, n.af * n.af);
    let kappa = 3e-7 * (1.0 + n.v0.abs() + n.vf.abs() + a02 + af2 + am * am);
    let k = ((sigma * (n.vf - n.v0) + 0.5 * (a02 - af2)).abs() - kappa).max(0.0);
    let disc = am * am - k;
    if disc < 0.0 {
        return (1.0, 0.0);
    }
    if !(disc.is_finite() && kappa.is_finite()) {
        return (0.0, hi);
    }
    let root = disc.sqrt();
    // The smaller end in its cancellation-free form.
    let (e_lo, e_hi) = (k / (am + root), am + root);
    let shift = sigma * (n.af - n.a0);
    let (lo, up) = (2.0 * e_lo + shift, 2.0 * e_hi + shift);
    let margin = 1e-6 * (1.0 + up.abs() + n.a0.abs() + n.af.abs());
    ((lo - margin).max(0.0), (up + margin).min(hi))
}

/// The duration of the ramps (everything but the cruise) of a verified cruise at `vMax`, when
/// it has a cruise piece of positive duration; `None` otherwise.
///
/// Why it certifies the optimum: a verified cruise `C` at `vMax` of
/// duration `Tc` rises to `vMax` as fast as the bounds allow (jerk `+jMax`, a plateau at
/// `aMax`, then `−jMax` landing on `a = 0` exactly at `vMax`: the velocity of any profile that
/// never exceeds `vMax` stays below this head, because `v + a²/(2jMax) <= vMax` whenever
/// `a > 0`), and by time reversal its tail is the latest possible descent onto `(vf, af)`.
/// So a feasible profile `P` of duration `T` covers at most
/// `∫ head + vMax·(T − t_head − t_tail) + ∫ tail` when `T >= t_head + t_tail`, which is less
/// than the distance of `C` when `T < Tc`. If every profile lasts at least `t_head + t_tail`
/// (the jerk-only optimum, a lower bound of every bounded profile, is at least that), no
/// profile is faster than `C`, and none as fast differs from it (the bound is then attained
/// only by `C` itself): `C` is the optimum of every family.
///
/// Also returned: the least velocity of `C`. When it is `>= 0`, the bound holds for every
/// `T < Tc` without the lower bound (for `T < t_head + t_tail`, split `[0, T]` at
/// `m = min(t_head, T)`: `P` covers at most `∫₀^m head + ∫ of the last T − m of the tail`,
/// and the parts of the head and tail it leaves out, like the cruise, cover `>= 0`).
fn cruise_ramps(n: &Problem, segs: &[Segment]) -> Option<(f64, f64)> {
    let mut k = n.start();
    let mut cruise = 0.0;
    let mut total = 0.0;
    let mut v_least = k.v;
    let atol = 1e-9 * (1.0 + n.a_max.min(1e300));
    for g in segs {
        if g.jerk == 0.0 && k.a.abs() <= atol && (k.v - n.v_max).abs() <= 1e-9 * (1.0 + n.v_max.abs()) {
            cruise += g.duration;
        }
        if g.jerk != 0.0 {
            // Interior velocity extremum where a crosses 0.
            let t0 = -k.a / g.jerk;
            if t0 > 0.0 && t0 < g.duration {
                v_least = v_least.min(k.step(t0, g.jerk).v);
            }
        }
        total += g.duration;
        k = k.step(g.duration, g.jerk);
        v_least = v_least.min(k.v);
    }
    if cruise > 0.0 {
        Some((total - cruise, v_least))
    } else {
        None
    }
}

/// A second certificate for a verified cruise `C` at `vMax` of duration `Tc` (with a cruise
/// piece): `max(v0, vf, 0)·Tc <= sf` (with a relative margin of 1e-9).
///
/// Why: let `P` be a feasible profile of duration `T < Tc` covering `sf`. If `P` had an
/// instant with `a = 0` and `v >= 0`, holding that state for `Tc − T` would give a feasible
/// profile of duration `Tc` covering `sf + v·(Tc − T) >= sf`; but at duration `Tc` the
/// largest distance is that of `C` (the head/cruise/tail envelope of [`cruise_ramps`]),
/// attained only by `C`, which never holds `v = 0` on an interval: impossible. So wherever
/// `v >= 0`, `a ≠ 0`: `v` has no local extremum with `v >= 0`, hence `v >= 0` only on an
/// initial interval where it decreases from `v0` and a final one where it increases to `vf`
/// (or on all of `[0, T]`, monotone between them), and `P` covers at most
/// `max(v0, vf)·T < max(v0, vf)·Tc <= sf` (nothing at all if `v0, vf < 0`): a contradiction.
/// No profile is faster than `C`, and one as fast would meet the envelope, i.e. be `C`.
fn cruise_beats_slow_ends(n: &Problem, tc: f64) -> bool {
    n.v0.max(n.vf).max(0.0) * tc <= n.sf * (1.0 - 1e-9)
}

/// Order of the families in the full enumeration (for ties).
fn rank(f: Family) -> u8 {
    match f {
        Family::CruiseMax | Family::CruiseMin => 2,
        Family::PlateauFirst | Family::PlateauSecond | Family::PlateauBoth => 1,
        _ => 0,
    }
}

/// The best verified candidate so far: `(tf, family, canonical pieces)` (normalised units).
#[derive(Default)]
struct Best(Option<(f64, Family, Pieces)>);

impl Best {
    /// Verifies a candidate and keeps it if it is faster. Ties within 1e-12 relative go to
    /// fewer pieces, then to the family earlier in the enumeration order (ramps, plateaus,
    /// cruises: the cruises are visited first but rank last), then to the earlier one: the
    /// decision of the full enumeration.
    fn consider(&mut self, n: &Problem, family: Family, segs: &[Segment]) {
        let Some(tf) = verify(n, segs) else { return };
        let c = Pieces::canonical(segs);
        let better = match &self.0 {
            None => true,
            Some((bt, bf, bp)) => {
                let tie = tf <= bt * (1.0 + 1e-12);
                tf < bt * (1.0 - 1e-12) || (tie && c.n < bp.n) || (tie && c.n == bp.n && rank(family) < rank(*bf))
            }
        };
        if better {
            self.0 = Some((tf, family, c));
        }
    }
    /// The duration a candidate must not exceed to have a chance (infinite before the first).
    fn cutoff(&self) -> f64 {
        self.0.as_ref().map_or(f64::INFINITY, |(t, _, _)| t * (1.0 + 1e-12))
    }
    fn finish(&self, p: &Problem, ts: f64) -> Result<Optimum> {
        match &self.0 {
            Some((_, family, pieces)) => finish(p, ts, *family, pieces.as_slice(), NO_SWITCHES),
            None => Err(bounded::diagnose(p)),
        }
    }
}

/// The rest-to-rest optimum in normalised units (`sf = jMax = 1`): see the module doc.
fn rest_to_rest(n: &Problem) -> Option<(Family, [Segment; 7])> {
    let (am, vm) = (n.a_max, n.v_max);
    if !(am > 0.0 && vm > 0.0 && n.v_min <= 0.0) {
        return None;
    }
    // Distance to accelerate from rest to rest at velocity v (and the same to stop).
    let s_acc = |v: f64| if v <= am * am { v * v.sqrt() } else { 0.5 * v * (am + v / am) };
    let (vp, cruise) = if 2.0 * s_acc(vm) <= 1.0 {
        (vm, (1.0 - 2.0 * s_acc(vm)) / vm)
    } else if 2.0 * am * am * am >= 1.0 {
        (0.5f64.powf(2.0 / 3.0), 0.0)
    } else {
        // v (aMax + v/aMax) = 1, the root in its cancellation-free form.
        (2.0 / (am + (am * am + 4.0 / am).sqrt()), 0.0)
    };
    let (ap, plateau) = if vp <= am * am { (vp.sqrt(), 0.0) } else { (am, vp / am - am) };
    let g = |d: f64, j: f64| Segment { duration: d, jerk: j };
    let segs = [g(ap, 1.0), g(plateau, 0.0), g(ap, -1.0), g(cruise, 0.0), g(ap, -1.0), g(plateau, 0.0), g(ap, 1.0)];
    let family = if cruise > 0.0 {
        Family::CruiseMax
    } else if plateau > 0.0 {
        Family::PlateauBoth
    } else {
        Family::ThreeRamps
    };
    Some((family, segs))
}

/// Denormalises the canonical pieces, checks the end state in physical units (refining once
/// if needed) and packs the result. The duration is the sum of the physical pieces, so that it
/// is bit for bit the duration of the profile built from them (its samples end at `tf`).
fn finish(p: &Problem, ts: f64, family: Family, segs_n: &[Segment], (t1, t2): (f64, f64)) -> Result<Optimum> {
    let mut phys = Pieces::EMPTY;
    for g in segs_n {
        if phys.n < MAX_PIECES {
            phys.segs[phys.n] = Segment { duration: g.duration * ts, jerk: g.jerk * p.j_max };
            phys.n += 1;
        }
    }
    let mut pieces = Pieces::canonical(phys.as_slice());
    let mut tf: f64 = pieces.as_slice().iter().map(|g| g.duration).sum();
    if let Err(miss) = check_terminal_at(p, ts, pieces.as_slice()) {
        match refine(p, pieces.as_slice()) {
            Some(r) if check_terminal_at(p, ts, r.as_slice()).is_ok() => {
                pieces = r;
                tf = pieces.as_slice().iter().map(|g| g.duration).sum();
            }
            _ => return Err(inaccurate(p, pieces.as_slice(), miss)),
        }
    }
    Ok(Optimum { tf, family, t1: t1 * ts, t2: t2 * ts, pieces })
}

/// Tolerances `(s, v, a)` of the end-state check: [`TOL_TERMINAL`] relative to the scale of
/// the data (distance, boundary velocities and accelerations over the time scale
/// `(distance/jMax)^(1/3)`).
pub fn terminal_tolerance(p: &Problem) -> (f64, f64, f64) {
    terminal_tolerance_at(p, p.time_scale())
}

/// [`terminal_tolerance`] with the time scale `t` computed once by the caller.
fn terminal_tolerance_at(p: &Problem, t: f64) -> (f64, f64, f64) {
    let vs = p.v0.abs() + p.vf.abs();
    let as_ = p.a0.abs() + p.af.abs();
    let ss = p.sf + vs * t + as_ * t * t;
    let vsc = vs + as_ * t + p.sf / t;
    let asc = as_ + p.j_max * t;
    (TOL_TERMINAL * ss, TOL_TERMINAL * vsc, TOL_TERMINAL * asc)
}

/// The end-state miss `(Δs, Δv, Δa)` of `segs` (physical units) when it exceeds the tolerance
/// of [`terminal_tolerance`] or of [`user_tolerance`] (or is not finite).
pub fn check_terminal(p: &Problem, segs: &[Segment]) -> std::result::Result<(), Kin> {
    check_terminal_at(p, p.time_scale(), segs)
}

/// Relative tolerance of the end state in the units the user reads (see [`user_tolerance`]).
pub const TOL_USER: f64 = 1e-7;

/// The end-state tolerance in the user's units, whatever the conditioning of the data:
/// [`TOL_USER`] times `max(1, distance, tf, |v0|, |vf|)` (and the target component itself).
/// The data-scale tolerance of [`terminal_tolerance`] grows with `|a0| + |af|`; this one keeps
/// a profile of badly conditioned data from ending visibly off its target (issue #10: a
/// reversing profile that misses `distance` is an error, not a result with a warning).
pub fn user_tolerance(p: &Problem, tf: f64) -> (f64, f64, f64) {
    let user = 1f64.max(p.sf).max(tf).max(p.v0.abs()).max(p.vf.abs());
    (TOL_USER * user, TOL_USER * user.max(p.vf.abs()), TOL_USER * user.max(p.af.abs()))
}

/// [`check_terminal`] with the time scale `t` computed once by the caller.
fn check_terminal_at(p: &Problem, t: f64, segs: &[Segment]) -> std::result::Result<(), Kin> {
    let e = propagate(p.start(), segs);
    let miss = Kin::new(e.s - p.sf, e.v - p.vf, e.a - p.af);
    let (ts, tv, ta) = terminal_tolerance_at(p, t);
    let (us, uv, ua) = user_tolerance(p, segs.iter().map(|g| g.duration).sum());
    let (ts, tv, ta) = (ts.min(us), tv.min(uv), ta.min(ua));
    if miss.s.abs() <= ts && miss.v.abs() <= tv && miss.a.abs() <= ta {
        Ok(())
    } else {
        Err(miss)
    }
}

/// Newton steps on the durations of a three-piece profile in physical units (the profiles
/// that can lose accuracy are the long jerk-only ones).
fn refine(p: &Problem, segs: &[Segment]) -> Option<Pieces> {
    let three: [Segment; 3] = segs.try_into().ok()?;
    let r = jerk_only::polish(p.start(), p.target(), &three)?;
    Some(Pieces::canonical(&r))
}

fn inaccurate(p: &Problem, segs: &[Segment], miss: Kin) -> Error {
    let tf: f64 = segs.iter().map(|g| g.duration).sum();
    let ts = terminal_tolerance(p).0.min(user_tolerance(p, tf).0);
    Error::numerical(format!(
        "the optimal profile cannot be computed accurately for these data (badly conditioned: |af − a0| / jMax = {:.2e} s \
         against a time scale of {:.2e} s): it lasts {tf:.3e} s and misses the target by Δs = {:.2e} m (tolerance {ts:.1e} m)",
        (p.af - p.a0).abs() / p.j_max,
        p.time_scale(),
        miss.s,
    ))
}

/// The error when no jerk-only candidate verifies (the table is built only here).
fn no_jerk_candidate(n: &Problem) -> Error {
    jerk_only::no_candidate(&jerk_only::candidates(n))
}

/// The end-state check of [`finish`] for a profile built elsewhere (the teaching table's
/// optimum): the canonical pieces, refined if needed, or the `numerical` error.
pub(crate) fn accept(p: &Problem, segs: &[Segment]) -> Result<Vec<Segment>> {
    let pieces = Pieces::canonical(segs);
    match check_terminal(p, pieces.as_slice()) {
        Ok(()) => Ok(pieces.as_slice().to_vec()),
        Err(miss) => match refine(p, pieces.as_slice()) {
            Some(r) if check_terminal(p, r.as_slice()).is_ok() => Ok(r.as_slice().to_vec()),
            _ => Err(inaccurate(p, pieces.as_slice(), miss)),
        },
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A deterministic stream of uniform numbers in `[0, 1)` (xorshift64*).
    fn stream(seed: u64) -> impl FnMut() -> f64 {
        let mut x = seed;
        move || {
            x ^= x >> 12;
            x ^= x << 25;
            x ^= x >> 27;
            (x.wrapping_mul(0x2545_F491_4F6C_DD1D) >> 11) as f64 / (1u64 << 53) as f64
        }
    }

    /// Every three-ramp profile whose accelerations stay within `±aMax` (those touching it
    /// included) lasts a duration inside [`ramp_window`] of its sign, and the window is empty
    /// where the velocity condition needs `|a1|` or `|a2|` clearly above `aMax`.
    #[test]
    fn ramp_window_holds_every_three_ramp_profile_within_the_bounds() {
        let mut u = stream(0x7261_6d70);
        let mut empty = 0;
        for i in 0..20_000 {
            let am = 0.05 + 3.0 * u();
            let sigma = if i % 2 == 0 { 1.0 } else { -1.0 };
            let a0 = am * (2.0 * u() - 1.0);
            // The peak on the σ side of a0, the trough below it, af back up: all within ±aM,
            // one in four touching a bound exactly.
            let a1 = if i % 4 == 1 { sigma * am } else { a0 + sigma * u() * (am - sigma * a0) };
            let a2 = if i % 4 == 3 { -sigma * am } else { a1 - sigma * u() * (am + sigma * a1) };
            let af = a2 + sigma * u() * (am + sigma * a2);
            let segs = [
                Segment { duration: sigma * (a1 - a0), jerk: sigma },
                Segment { duration: sigma * (a1 - a2), jerk: -sigma },
                Segment { duration: sigma * (af - a2), jerk: sigma },
            ];
            let v0 = 4.0 * u() - 2.0;
            let e = propagate(Kin::new(0.0, v0, a0), &segs);
            let n = Problem { sf: 1.0, v0, a0, vf: e.v, af: e.a, j_max: 1.0, a_max: am, v_max: f64::INFINITY, v_min: f64::NEG_INFINITY };
            let tau: f64 = segs.iter().map(|g| g.duration).sum();
            let (lo, hi) = ramp_window(&n, sigma, f64::INFINITY);
            assert!(lo <= tau && tau <= hi, "#{i}: tau = {tau} outside [{lo}, {hi}] for {n:?}");
            // The same end state with aMax 10 % lower: where the velocity condition alone
            // needs more than that bound (|K| > aM²), no three-ramp profile of this sign fits.
            let k = (sigma * (n.vf - n.v0) + 0.5 * (n.a0 * n.a0 - n.af * n.af)).abs();
            let tight = Problem { a_max: 0.9 * am, ..n };
            if k > 0.82 * am * am {
                let (lo, hi) = ramp_window(&tight, sigma, f64::INFINITY);
                assert!(lo > hi, "#{i}: |K| = {k} > aMax² = {} yet the window is [{lo}, {hi}]", 0.81 * am * am);
                empty += 1;
            }
        }
        // The second check ran on a fair share of the profiles.
        assert!(empty > 1_000, "{empty}");
    }
}
