//! Planar Dubins paths of a prescribed length (spec §3.5) and gap detection (spec §2.7).
//!
//! The paper characterises such paths (elastica, minimum-radius turns) but gives no algorithm.
//! We search one-parameter families of curvature-bounded paths whose length `λ(·)` varies
//! (mostly) continuously, scan each on a grid, and bisect every sign change of `λ − ℓ`.
//! Brackets that straddle a jump of `λ` (the shortest word switching) are rejected by a residual
//! check. Families (radius ρ):
//!
//! | family | parameter | path |
//! |---|---|---|
//! | F1-L / F1-R | φ ∈ [0, 2π] | an arc of angle φ from the start, then the shortest path to the goal |
//! | F2-L / F2-R | φ ∈ [0, 2π] | the shortest path to the goal moved back φ along its circle, then that arc |
//! | F3 | R/ρ ∈ [1, 50] (geometric) | the shortest path with radius R |
//! | F4 | r ∈ [1, 200] (geometric), LRL/RLR, side ±1 | unit start and goal circles, middle circle of radius rρ tangent to both |
//!
//! Lengths `ℓ ≥ Δ + 2πρ` are always achievable: the shortest path plus one full circle of
//! radius `(ℓ − Δ)/2π` ([`Family::Loop`]).

use std::f64::consts::{FRAC_PI_2, TAU};

use serde::{Deserialize, Serialize};

use super::segment::advance;
use super::words::{self, mod2pi, normalise, short_ccc_tpq, shortest_normalised, word_segments};
use super::{check_planar, Segment, SegmentKind, Word, MAX_RELATIVE_SIZE};
use crate::error::{check, Error, Result};
use crate::geometry::{DVec2, Pose};

/// Grid size per family (spec §3.5: M = 400).
const GRID: usize = 400;
/// Bisection halvings.
const HALVINGS: usize = 200;
/// Upper end of the F3 radius ratio grid.
const F3_MAX: f64 = 50.0;
/// Upper end of the F4 middle-radius ratio grid.
const F4_MAX: f64 = 200.0;

/// Which construction produced a path of prescribed length.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum Family {
    /// The shortest path itself (ℓ = Δ).
    Shortest,
    /// Pre-turn of angle φ (left / right), then the shortest path.
    F1L,
    /// Pre-turn of angle φ to the right, then the shortest path.
    F1R,
    /// The shortest path, then a post-turn of angle φ (left / right) into the goal.
    F2L,
    /// The shortest path, then a post-turn of angle φ to the right into the goal.
    F2R,
    /// The shortest path with an enlarged radius R.
    F3,
    /// CCC with unit outer circles and a middle circle of radius r·ρ; `side` ∈ {+1, −1}
    /// chooses one of the two middle-circle centres.
    F4 {
        /// The CCC word: `LRL` or `RLR`.
        pattern: Word,
        /// Which middle-circle centre: +1 or −1.
        side: i8,
    },
    /// The shortest path followed by one full circle of radius (ℓ − Δ)/2π ≥ ρ.
    Loop,
}

impl Family {
    /// A short label ("F1-L", "F4-LRL+", …).
    pub fn label(&self) -> String {
        match self {
            Family::Shortest => "shortest".into(),
            Family::F1L => "F1-L".into(),
            Family::F1R => "F1-R".into(),
            Family::F2L => "F2-L".into(),
            Family::F2R => "F2-R".into(),
            Family::F3 => "F3".into(),
            Family::F4 { pattern, side } => {
                format!("F4-{}{}", pattern, if *side > 0 { "+" } else { "-" })
            }
            Family::Loop => "loop".into(),
        }
    }
}

impl std::str::FromStr for Family {
    type Err = Error;
    /// Parse a [`Family::label`] ("F1-L", "F3", "F4-LRL+", "shortest", "loop").
    fn from_str(s: &str) -> Result<Self> {
        std::iter::once(Family::Shortest)
            .chain(FAMILIES)
            .chain(std::iter::once(Family::Loop))
            .find(|f| f.label() == s)
            .ok_or_else(|| {
                Error::invalid(format!(
                    "unknown family `{s}`, expected one of shortest, F1-L, F1-R, F2-L, F2-R, F3, F4-LRL+, F4-LRL-, F4-RLR+, F4-RLR-, loop"
                ))
            })
    }
}

/// The scanned families, in tie-break order.
const FAMILIES: [Family; 9] = [
    Family::F1L,
    Family::F1R,
    Family::F2L,
    Family::F2R,
    Family::F3,
    Family::F4 { pattern: Word::LRL, side: 1 },
    Family::F4 { pattern: Word::LRL, side: -1 },
    Family::F4 { pattern: Word::RLR, side: 1 },
    Family::F4 { pattern: Word::RLR, side: -1 },
];

/// A planar path of (approximately, to 1e-9 relative, never shorter than) prescribed length.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct PrescribedPath {
    /// Which construction produced the path.
    pub family: Family,
    /// The family parameter: φ (rad) for F1/F2, R/ρ for F3, r for F4, the loop radius (m) for
    /// Loop, 0 for Shortest.
    pub parameter: f64,
    /// The segments in driving order (horizontal lengths, m).
    pub segments: Vec<Segment>,
    /// Σ segment lengths (m).
    pub length: f64,
    /// ∫κ² ds (1/m).
    pub bending: f64,
}

impl PrescribedPath {
    fn new(family: Family, parameter: f64, segments: Vec<Segment>) -> Self {
        let length = segments.iter().map(|s| s.length).sum();
        let bending = segments.iter().map(|s| s.bending()).sum();
        Self { family, parameter, segments, length, bending }
    }
}

/// Geometry of one query, shared by all family evaluations.
struct Query {
    start: Pose,
    goal: Pose,
    rho: f64,
}

fn shortest_len(a: Pose, b: Pose, r: f64) -> f64 {
    shortest_normalised(&normalise(a, b, r)).2 * r
}

fn shortest_segs(a: Pose, b: Pose, r: f64) -> (Word, [Segment; 3]) {
    let (w, tpq, _) = shortest_normalised(&normalise(a, b, r));
    (w, word_segments(r, w, tpq))
}

fn turn(kind_l: bool) -> SegmentKind {
    if kind_l {
        SegmentKind::L
    } else {
        SegmentKind::R
    }
}

fn circle_centre(p: Pose, kind: SegmentKind, r: f64) -> DVec2 {
    p.position() + p.normal() * (kind.sign() * r)
}

/// F4: the three arcs (m) for a middle radius ratio `r`, or None if the circles cannot touch.
fn f4_segments(q: &Query, pattern: Word, side: i8, r: f64) -> Option<[Segment; 3]> {
    let k = pattern.kinds();
    let (k1, k2) = (k[0], k[1]);
    let s1 = k1.sign();
    let rho = q.rho;
    let c0 = circle_centre(q.start, k1, rho);
    let c1 = circle_centre(q.goal, k1, rho);
    let dv = c1 - c0;
    let dist = dv.length();
    let rsum = rho * (1.0 + r);
    let ratio = dist / (2.0 * rsum);
    if !(ratio <= 1.0) {
        return None;
    }
    let b = if dist > 0.0 { dv.y.atan2(dv.x) } else { 0.0 };
    let eta = ratio.acos();
    let ang = b + f64::from(side) * eta;
    let cm = c0 + DVec2::new(ang.cos(), ang.sin()) * rsum;
    let u0 = cm - c0;
    let u1 = cm - c1;
    let th_p1 = u0.y.atan2(u0.x) + s1 * FRAC_PI_2;
    let th_p2 = u1.y.atan2(u1.x) + s1 * FRAC_PI_2;
    let a = mod2pi(s1 * (th_p1 - q.start.theta));
    let m = mod2pi(-s1 * (th_p2 - th_p1));
    let c = mod2pi(s1 * (q.goal.theta - th_p2));
    Some([
        Segment::arc(k1, a * rho, rho),
        Segment::arc(k2, m * r * rho, r * rho),
        Segment::arc(k1, c * rho, rho),
    ])
}

impl Query {
    /// Parameter of grid point `i` of family `f`.
    fn grid(&self, f: Family, i: usize) -> f64 {
        let t = i as f64 / GRID as f64;
        match f {
            Family::F1L | Family::F1R | Family::F2L | Family::F2R => TAU * t,
            Family::F3 => F3_MAX.powf(t),
            Family::F4 { .. } => F4_MAX.powf(t),
            Family::Shortest | Family::Loop => 0.0,
        }
    }

    /// λ(param) in metres; NaN when the family member does not exist.
    fn length(&self, f: Family, p: f64) -> f64 {
        let rho = self.rho;
        match f {
            Family::F1L | Family::F1R => {
                let k = turn(f == Family::F1L);
                let s = advance(self.start, k, p * rho, rho);
                p * rho + shortest_len(s, self.goal, rho)
            }
            Family::F2L | Family::F2R => {
                let k = turn(f == Family::F2L);
                let g = advance(self.goal, k, -p * rho, rho);
                shortest_len(self.start, g, rho) + p * rho
            }
            Family::F3 => shortest_len(self.start, self.goal, p * rho),
            Family::F4 { pattern, side } => f4_segments(self, pattern, side, p)
                .map_or(f64::NAN, |s| s[0].length + s[1].length + s[2].length),
            Family::Shortest | Family::Loop => f64::NAN,
        }
    }

    /// The segments of a family member.
    fn segments(&self, f: Family, p: f64) -> Option<Vec<Segment>> {
        let rho = self.rho;
        Some(match f {
            Family::F1L | Family::F1R => {
                let k = turn(f == Family::F1L);
                let s = advance(self.start, k, p * rho, rho);
                let mut v = vec![Segment::arc(k, p * rho, rho)];
                v.extend_from_slice(&shortest_segs(s, self.goal, rho).1);
                v
            }
            Family::F2L | Family::F2R => {
                let k = turn(f == Family::F2L);
                let g = advance(self.goal, k, -p * rho, rho);
                let mut v = shortest_segs(self.start, g, rho).1.to_vec();
                v.push(Segment::arc(k, p * rho, rho));
                v
            }
            Family::F3 => shortest_segs(self.start, self.goal, p * rho).1.to_vec(),
            Family::F4 { pattern, side } => f4_segments(self, pattern, side, p)?.to_vec(),
            Family::Shortest | Family::Loop => return None,
        })
    }
}

/// Result of scanning one family.
struct Scan {
    /// Parameter of the first exact solution.
    found: Option<f64>,
    /// The shortest sampled member with λ ≥ ℓ: (parameter, λ).
    above: Option<(f64, f64)>,
}

/// Safeguarded bisection on a bracket with `(λ(a) − ℓ)(λ(b) − ℓ) ≤ 0`. Returns the bracket end
/// with `λ ≥ ℓ` if its residual is within `tol` (a jump bracket fails this test).
/// Written here because the crate has no root-finding dependency; λ is only piecewise
/// continuous, so plain bisection (which never leaves the bracket) is the robust choice.
fn bisect(
    f: &dyn Fn(f64) -> f64,
    mut a: f64,
    mut ga: f64,
    mut b: f64,
    mut gb: f64,
    tol: f64,
) -> Option<f64> {
    if ga == 0.0 {
        return Some(a);
    }
    if gb == 0.0 {
        return Some(b);
    }
    for _ in 0..HALVINGS {
        let m = 0.5 * (a + b);
        if m <= a.min(b) || m >= a.max(b) || (b - a).abs() <= 1e-14 * a.abs().max(1.0) {
            break;
        }
        let gm = f(m);
        if !gm.is_finite() {
            return None;
        }
        if gm == 0.0 {
            return Some(m);
        }
        if (gm > 0.0) == (ga > 0.0) {
            a = m;
            ga = gm;
        } else {
            b = m;
            gb = gm;
        }
    }
    let (p, g) = if ga >= 0.0 { (a, ga) } else { (b, gb) };
    if g >= 0.0 && g <= tol {
        Some(p)
    } else {
        None
    }
}

fn scan(q: &Query, fam: Family, ell: f64, tol: f64) -> Scan {
    let f = |p: f64| q.length(fam, p) - ell;
    let mut out = Scan { found: None, above: None };
    let mut prev: Option<(f64, f64)> = None;
    for i in 0..=GRID {
        let p = q.grid(fam, i);
        let g = f(p);
        if !g.is_finite() {
            prev = None;
            continue;
        }
        if g >= 0.0 && out.above.map_or(true, |(_, l)| g + ell < l) {
            out.above = Some((p, g + ell));
        }
        if let Some((pp, pg)) = prev {
            if pg * g <= 0.0 {
                if let Some(x) = bisect(&f, pp, pg, p, g, tol) {
                    out.found = Some(x);
                    return out;
                }
            }
        }
        prev = Some((p, g));
    }
    out
}

/// Everything the family search learned about one (query, ℓ).
pub(crate) struct Search {
    /// Exact candidates, one per family at most, in family order.
    pub candidates: Vec<PrescribedPath>,
    /// The shortest sampled family member with length ≥ ℓ (used by the gap fallback).
    pub above: Option<PrescribedPath>,
}

/// Scan the families for paths of length `ell` (m), `ell` assumed in `(Δ, Δ + 2πρ)`.
/// With `first_only`, stop at the first exact candidate.
pub(crate) fn search(start: Pose, goal: Pose, rho: f64, ell: f64, first_only: bool) -> Search {
    search_in(start, goal, rho, ell, &FAMILIES, first_only)
}

/// [`search`] over the given families only.
pub(crate) fn search_in(
    start: Pose,
    goal: Pose,
    rho: f64,
    ell: f64,
    families: &[Family],
    first_only: bool,
) -> Search {
    let q = Query { start, goal, rho };
    let tol = 1e-9 * ell.max(rho);
    let mut candidates = Vec::new();
    let mut above: Option<(Family, f64, f64)> = None;
    for &fam in families {
        let s = scan(&q, fam, ell, tol);
        if let Some(p) = s.found {
            if let Some(segs) = q.segments(fam, p) {
                let cand = PrescribedPath::new(fam, p, segs);
                if cand.length >= ell - tol {
                    candidates.push(cand);
                    if first_only {
                        break;
                    }
                }
            }
        }
        if let Some((p, l)) = s.above {
            if above.map_or(true, |(_, _, bl)| l < bl) {
                above = Some((fam, p, l));
            }
        }
    }
    let above = above
        .and_then(|(f, p, _)| q.segments(f, p).map(|segs| PrescribedPath::new(f, p, segs)));
    Search { candidates, above }
}

/// Warm start (spec §6): a member of family `fam` of length `ell`, searched outwards from the
/// parameter `p0` of a previous solution (steps of one grid cell doubling up to the whole
/// domain, on both sides), then bisected. `None` when no sign change is met that way; the
/// caller then runs the full [`search`]. Used while the user drags: the path keeps its shape and
/// the query costs a few dozen length evaluations instead of thousands.
pub(crate) fn search_near(
    start: Pose,
    goal: Pose,
    rho: f64,
    ell: f64,
    fam: Family,
    p0: f64,
) -> Option<PrescribedPath> {
    let q = Query { start, goal, rho };
    let tol = 1e-9 * ell.max(rho);
    let (lo, hi) = match fam {
        Family::F1L | Family::F1R | Family::F2L | Family::F2R => (0.0, TAU),
        Family::F3 => (1.0, F3_MAX),
        Family::F4 { .. } => (1.0, F4_MAX),
        Family::Shortest | Family::Loop => return None,
    };
    if !(p0 >= lo && p0 <= hi) {
        return None;
    }
    let f = |p: f64| q.length(fam, p) - ell;
    let build = |p: f64| {
        let segs = q.segments(fam, p)?;
        let c = PrescribedPath::new(fam, p, segs);
        (c.length >= ell - tol).then_some(c)
    };
    let g0 = f(p0);
    if !g0.is_finite() {
        return None;
    }
    if g0 >= 0.0 && g0 <= tol {
        return build(p0);
    }
    // One grid cell of the full scan at p0 (the F3/F4 grids are geometric).
    let cell = match fam {
        Family::F3 => p0 * (F3_MAX.powf(1.0 / GRID as f64) - 1.0),
        Family::F4 { .. } => p0 * (F4_MAX.powf(1.0 / GRID as f64) - 1.0),
        _ => TAU / GRID as f64,
    };
    let mut sides = [Some((p0, g0)), Some((p0, g0))];
    for k in 0..14 {
        let d = cell * f64::from(1u32 << k);
        for (i, dir) in [1.0, -1.0].into_iter().enumerate() {
            let Some((pp, pg)) = sides[i] else { continue };
            let p = (p0 + dir * d).clamp(lo, hi);
            if p == pp {
                sides[i] = None; // reached the end of the domain
                continue;
            }
            let g = f(p);
            if !g.is_finite() {
                sides[i] = None;
                continue;
            }
            if pg * g <= 0.0 {
                if let Some(c) = illinois(&f, pp, pg, p, g, tol).and_then(build) {
                    return Some(c);
                }
            }
            sides[i] = Some((p, g));
        }
        if sides.iter().all(Option::is_none) {
            break;
        }
    }
    None
}

/// Regula falsi with the Illinois modification on a bracket `(g(a), g(b))` of opposite signs:
/// superlinear where λ is smooth (a warm start is a short bracket on one smooth branch), so a
/// handful of evaluations instead of bisection's ~45. Like [`bisect`] it never leaves the
/// bracket and returns the end with `λ ≥ ℓ` only if its residual is within `tol`; a bracket
/// that straddles a jump of λ fails that test and the caller falls back to the full search.
pub(crate) fn illinois(
    f: &dyn Fn(f64) -> f64,
    mut a: f64,
    mut ga: f64,
    mut b: f64,
    mut gb: f64,
    tol: f64,
) -> Option<f64> {
    // (wa, wb): the residuals used for the interpolation, halved by the Illinois rule; (ga, gb)
    // stay the true residuals, which alone decide acceptance.
    let (mut wa, mut wb) = (ga, gb);
    let mut side = 0i8;
    for _ in 0..100 {
        for (p, g) in [(a, ga), (b, gb)] {
            if g >= 0.0 && g <= tol {
                return Some(p);
            }
        }
        let m = (a * wb - b * wa) / (wb - wa);
        if !(m > a.min(b) && m < a.max(b)) {
            break;
        }
        let gm = f(m);
        if !gm.is_finite() {
            return None;
        }
        if (gm > 0.0) == (gb > 0.0) {
            b = m;
            gb = gm;
            wb = gm;
            if side == -1 {
                wa *= 0.5;
            }
            side = -1;
        } else {
            a = m;
            ga = gm;
            wa = gm;
            if side == 1 {
                wb *= 0.5;
            }
            side = 1;
        }
    }
    // Not converged (a jump, or a flat spot): finish by bisection, which checks the residual.
    bisect(f, a, ga, b, gb, tol)
}

/// The candidate with the smallest ∫κ² (ties: family order).
pub(crate) fn smoothest(c: Vec<PrescribedPath>) -> Option<PrescribedPath> {
    let mut best: Option<PrescribedPath> = None;
    for p in c {
        if best.as_ref().map_or(true, |b| p.bending < b.bending) {
            best = Some(p);
        }
    }
    best
}

/// How the gap fallback realised its length.
#[derive(Debug, Clone, PartialEq)]
pub(crate) enum GapChoice {
    Word(Word),
    Loop,
    Family(Family),
}

/// Result of the gap fallback (spec §3.5): a path of length `l2 ≥ ℓ`, and the gap `(l_max, l2)`.
pub(crate) struct GapPath {
    pub choice: GapChoice,
    pub segments: Vec<Segment>,
    pub l_max: f64,
    pub l2: f64,
}

/// The longest valid short unit CCC (a locally longest curve), or Δ if there is none (m).
pub(crate) fn l_max(start: Pose, goal: Pose, rho: f64, delta: f64) -> f64 {
    let n = normalise(start, goal, rho);
    let mut best = delta;
    for w in [Word::RLR, Word::LRL] {
        if let Some(t) = short_ccc_tpq(w, &n) {
            best = best.max((t[0] + t[1] + t[2]) * rho);
        }
    }
    best
}

/// The shortest path we know of with length ≥ `ell` (m), when no exact path was found:
/// a Dubins word, one unit loop at the start (`loop_at_start`) or the end plus the shortest
/// word, or the shortest sampled family member (`above`).
pub(crate) fn gap_fallback(
    start: Pose,
    goal: Pose,
    rho: f64,
    ell: f64,
    loop_at_start: bool,
    above: Option<PrescribedPath>,
) -> GapPath {
    let n = normalise(start, goal, rho);
    let (sw, stpq, sl) = shortest_normalised(&n);
    let delta = sl * rho;
    // 1. the loop: always available, length Δ + 2πρ.
    let word_segs = word_segments(rho, sw, stpq);
    let kinds = sw.kinds();
    let mut segs = Vec::with_capacity(4);
    if loop_at_start {
        segs.push(Segment::arc(kinds[0], TAU * rho, rho));
        segs.extend_from_slice(&word_segs);
    } else {
        segs.extend_from_slice(&word_segs);
        segs.push(Segment::arc(kinds[2], TAU * rho, rho));
    }
    let mut best = (GapChoice::Loop, segs, delta + TAU * rho);
    // 2. the six words (preferred over the loop on ties).
    for w in Word::ALL {
        if let Some(t) = words::word_tpq(w, &n) {
            let l = (t[0] + t[1] + t[2]) * rho;
            if l >= ell && l <= best.2 {
                best = (GapChoice::Word(w), word_segments(rho, w, t).to_vec(), l);
            }
        }
    }
    // 3. sampled family members.
    // Only if clearly shorter: a family that is flat at Δ + 2πρ (e.g. F1 straight ahead, a
    // pre-turn plus the rest of the loop) would otherwise win by rounding and split the loop.
    if let Some(p) = above {
        if p.length >= ell && p.length < best.2 - 1e-9 * best.2.max(rho) {
            best = (GapChoice::Family(p.family), p.segments, p.length);
        }
    }
    let l2: f64 = best.1.iter().map(|s| s.length).sum();
    GapPath { choice: best.0, segments: best.1, l_max: l_max(start, goal, rho, delta), l2 }
}

/// A planar path from `start` to `goal` with turning radius ≥ `radius` and length `length`
/// (m), or `Ok(None)` when the search finds none (`length < Δ`, or a gap of spec §2.7).
///
/// The returned length is within `1e-9·max(radius, length)` of `length` and never shorter.
/// Among the exact candidates of families F1–F4 the one with the smallest ∫κ² is returned.
/// `length = Δ` gives the shortest path; `length ≥ Δ + 2πρ` the shortest path plus a loop.
pub fn prescribed_length(
    start: Pose,
    goal: Pose,
    radius: f64,
    length: f64,
) -> Result<Option<PrescribedPath>> {
    check_planar(&start, &goal, radius)?;
    check::non_negative("length", length)?;
    if !(length / radius <= MAX_RELATIVE_SIZE) {
        return Err(Error::invalid(format!(
            "length is too large for the turning radius (length/radius = {:e}, the limit is {MAX_RELATIVE_SIZE:e})",
            length / radius
        )));
    }
    let (sw, stpq) = words::shortest_unchecked(start, goal, radius);
    let delta = (stpq[0] + stpq[1] + stpq[2]) * radius;
    let tol = 1e-9 * length.max(radius);
    if length < delta - tol {
        return Ok(None);
    }
    if length <= delta + tol {
        let segs = word_segments(radius, sw, stpq).to_vec();
        return Ok(Some(PrescribedPath::new(Family::Shortest, 0.0, segs)));
    }
    if length >= delta + TAU * radius {
        let r = ((length - delta) / TAU).max(radius);
        let mut segs = word_segments(radius, sw, stpq).to_vec();
        segs.push(Segment::arc(sw.kinds()[2], TAU * r, r));
        return Ok(Some(PrescribedPath::new(Family::Loop, r, segs)));
    }
    Ok(smoothest(search(start, goal, radius, length, false).candidates))
}
