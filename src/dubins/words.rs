//! The six Dubins words in closed form (radius normalised to 1; spec §3.2).
//!
//! Each word returns `(t, p, q)`: the arcs in radians, and `p` the straight length in units of
//! the radius for CSC words or the middle arc in radians for CCC words. The length is
//! `radius·(t + p + q)`.

use std::f64::consts::{PI, TAU};

use super::{Segment, SegmentKind, Word};
use crate::geometry::Pose;

/// Results of `mod 2π` this close to 2π are snapped to 0, so a straight-ahead goal does not
/// acquire a spurious full loop.
const SNAP: f64 = 1e-10;

/// `a mod 2π` in `[0, 2π)`, snapped to 0 near 2π.
pub(crate) fn mod2pi(a: f64) -> f64 {
    // The common ranges without the remainder (the same values: the remainder is exact there).
    let r = if (0.0..TAU).contains(&a) {
        a
    } else if (-TAU..0.0).contains(&a) {
        a + TAU
    } else {
        a.rem_euclid(TAU)
    };
    if r >= TAU - SNAP {
        0.0
    } else {
        r
    }
}

/// A planar query in normalised coordinates: `d = D/ρ`, `α = θ0 − φ`, `β = θ1 − φ`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WordParams {
    /// Normalised distance d = D/ρ between start and goal positions (dimensionless, ≥ 0).
    pub d: f64,
    /// α = θ0 − φ (rad), wrapped to [0, 2π); φ is the direction from start to goal (0 if they coincide).
    pub alpha: f64,
    /// β = θ1 − φ (rad), wrapped to [0, 2π).
    pub beta: f64,
    sa: f64,
    ca: f64,
    sb: f64,
    cb: f64,
    cab: f64,
}

impl WordParams {
    /// Normalise a query: inputs must be finite and `radius > 0` (no validation here).
    pub fn new(start: Pose, goal: Pose, radius: f64) -> Self {
        normalise(start, goal, radius)
    }
}

/// Normalise a query (inputs assumed finite, radius > 0). The sines and cosines of `α` and `β`
/// come from those of the headings rotated by the direction `(dx, dy)/D` (no trigonometry of
/// `φ`, one `sin_cos` per heading, `cos(α − β)` by the addition formula).
pub(crate) fn normalise(start: Pose, goal: Pose, radius: f64) -> WordParams {
    normalise_with(start, start.theta.sin_cos(), goal, goal.theta.sin_cos(), radius)
}

/// [`normalise`] given the sines and cosines of the two headings (`(sin θ, cos θ)`).
pub(crate) fn normalise_with(start: Pose, (s0, c0): (f64, f64), goal: Pose, (s1, c1): (f64, f64), radius: f64) -> WordParams {
    let dx = goal.x - start.x;
    let dy = goal.y - start.y;
    let dist = dx.hypot(dy);
    let (phi, sp, cp) = if dist > 0.0 { (dy.atan2(dx), dy / dist, dx / dist) } else { (0.0, 0.0, 1.0) };
    let d = dist / radius;
    let alpha = mod2pi(start.theta - phi);
    let beta = mod2pi(goal.theta - phi);
    let (sa, ca) = (s0 * cp - c0 * sp, c0 * cp + s0 * sp);
    let (sb, cb) = (s1 * cp - c1 * sp, c1 * cp + s1 * sp);
    WordParams { d, alpha, beta, sa, ca, sb, cb, cab: ca * cb + sa * sb }
}

/// `(t, p, q)` of one word, or `None` if the word is infeasible for this query.
pub fn word_tpq(word: Word, n: &WordParams) -> Option<[f64; 3]> {
    let WordParams { d, alpha: a, beta: b, sa, ca, sb, cb, cab } = *n;
    match word {
        Word::LSL => {
            let p2 = (2.0 + d * d - 2.0 * cab + 2.0 * d * (sa - sb)).max(0.0);
            let tau = (cb - ca).atan2(d + sa - sb);
            Some([mod2pi(tau - a), p2.sqrt(), mod2pi(b - tau)])
        }
        Word::RSR => {
            let p2 = (2.0 + d * d - 2.0 * cab + 2.0 * d * (sb - sa)).max(0.0);
            let tau = (ca - cb).atan2(d - sa + sb);
            Some([mod2pi(a - tau), p2.sqrt(), mod2pi(tau - b)])
        }
        Word::LSR => {
            let p2 = -2.0 + d * d + 2.0 * cab + 2.0 * d * (sa + sb);
            if !(p2 >= 0.0) {
                return None;
            }
            let p = p2.sqrt();
            // atan2(y, x) − atan2(−2, p) as one angle (equal modulo 2π).
            let tau = angle_between(-ca - cb, d + sa + sb, -2.0, p);
            Some([mod2pi(tau - a), p, mod2pi(tau - b)])
        }
        Word::RSL => {
            let p2 = d * d - 2.0 + 2.0 * cab - 2.0 * d * (sa + sb);
            if !(p2 >= 0.0) {
                return None;
            }
            let p = p2.sqrt();
            // atan2(y, x) − atan2(2, p) as one angle (equal modulo 2π).
            let tau = angle_between(ca + cb, d - sa - sb, 2.0, p);
            Some([mod2pi(a - tau), p, mod2pi(b - tau)])
        }
        Word::RLR => {
            let c = (6.0 - d * d + 2.0 * cab + 2.0 * d * (sa - sb)) / 8.0;
            if !(c.abs() <= 1.0) {
                return None;
            }
            let p = TAU - c.acos();
            Some(rlr_tq(n, p))
        }
        Word::LRL => {
            let c = (6.0 - d * d + 2.0 * cab + 2.0 * d * (sb - sa)) / 8.0;
            if !(c.abs() <= 1.0) {
                return None;
            }
            let p = TAU - c.acos();
            Some(lrl_tq(n, p))
        }
    }
}

/// `atan2(y1, x1) − atan2(y2, x2)` modulo 2π, with one `atan2`: the angle of the first
/// vector rotated back by the second.
fn angle_between(y1: f64, x1: f64, y2: f64, x2: f64) -> f64 {
    (y1 * x2 - x1 * y2).atan2(x1 * x2 + y1 * y2)
}

fn rlr_tq(n: &WordParams, p: f64) -> [f64; 3] {
    let t = mod2pi(n.alpha - (n.ca - n.cb).atan2(n.d - n.sa + n.sb) + p / 2.0);
    let q = mod2pi(n.alpha - n.beta - t + p);
    [t, p, q]
}

fn lrl_tq(n: &WordParams, p: f64) -> [f64; 3] {
    let t = mod2pi(-n.alpha + (n.cb - n.ca).atan2(n.d + n.sa - n.sb) + p / 2.0);
    let q = mod2pi(n.beta - n.alpha - t + p);
    [t, p, q]
}

/// The "short" CCC of a CCC word (middle arc `acos(c)` instead of `2π − acos(c)`), kept only
/// if all three arcs are shorter than π: a locally longest curve (spec §2.4, §2.7).
pub fn short_ccc_tpq(word: Word, n: &WordParams) -> Option<[f64; 3]> {
    let WordParams { d, sa, sb, cab, .. } = *n;
    let c = match word {
        Word::RLR => (6.0 - d * d + 2.0 * cab + 2.0 * d * (sa - sb)) / 8.0,
        Word::LRL => (6.0 - d * d + 2.0 * cab + 2.0 * d * (sb - sa)) / 8.0,
        _ => return None,
    };
    if !(c.abs() <= 1.0) {
        return None;
    }
    let p = c.acos();
    let tpq = if word == Word::RLR { rlr_tq(n, p) } else { lrl_tq(n, p) };
    if tpq.iter().all(|&a| a < PI) {
        Some(tpq)
    } else {
        None
    }
}

/// The shortest word for a normalised query: `(word, tpq, normalised length)`.
/// Ties go to the first word in [`Word::ALL`].
pub(crate) fn shortest_normalised(n: &WordParams) -> (Word, [f64; 3], f64) {
    let mut best = (Word::LSL, [0.0; 3], f64::INFINITY);
    for w in Word::ALL {
        // A word is at least as long as its middle piece (the arcs are >= 0): skip its
        // angles when that already exceeds the best (the choice is unchanged, ties included).
        if least_length(w, n) > best.2 {
            continue;
        }
        if let Some(tpq) = word_tpq(w, n) {
            let l = tpq[0] + tpq[1] + tpq[2];
            if l < best.2 {
                best = (w, tpq, l);
            }
        }
    }
    best
}

/// A lower bound of a word's normalised length without its angles: the straight piece `p`
/// of a CSC word (from `p²`, as in [`word_tpq`]), `π` for a CCC word (its middle arc is
/// `2π − acos(c) >= π`); `+∞` when the word is infeasible.
fn least_length(word: Word, n: &WordParams) -> f64 {
    let WordParams { d, sa, sb, cab, .. } = *n;
    let p2 = match word {
        Word::LSL => (2.0 + d * d - 2.0 * cab + 2.0 * d * (sa - sb)).max(0.0),
        Word::RSR => (2.0 + d * d - 2.0 * cab + 2.0 * d * (sb - sa)).max(0.0),
        Word::LSR => -2.0 + d * d + 2.0 * cab + 2.0 * d * (sa + sb),
        Word::RSL => d * d - 2.0 + 2.0 * cab - 2.0 * d * (sa + sb),
        Word::RLR | Word::LRL => return PI,
    };
    if p2 >= 0.0 {
        p2.sqrt()
    } else {
        f64::INFINITY
    }
}

/// The shortest word between validated poses.
pub(crate) fn shortest_unchecked(start: Pose, goal: Pose, radius: f64) -> (Word, [f64; 3]) {
    let (w, tpq, _) = shortest_normalised(&normalise(start, goal, radius));
    (w, tpq)
}

/// [`shortest_unchecked`] given the sines and cosines of the two headings.
pub(crate) fn shortest_unchecked_with(start: Pose, sc0: (f64, f64), goal: Pose, sc1: (f64, f64), radius: f64) -> (Word, [f64; 3]) {
    let (w, tpq, _) = shortest_normalised(&normalise_with(start, sc0, goal, sc1, radius));
    (w, tpq)
}

/// The length (m) of the shortest Dubins path between two poses with radius `radius`.
/// No validation: inputs must be finite and `radius > 0` (returns NaN otherwise).
pub fn shortest_length(start: Pose, goal: Pose, radius: f64) -> f64 {
    if !(radius > 0.0) {
        return f64::NAN;
    }
    shortest_normalised(&normalise(start, goal, radius)).2 * radius
}

/// The three segments (m) of a word with parameters `tpq` at radius `radius`.
pub(crate) fn word_segments(radius: f64, word: Word, tpq: [f64; 3]) -> [Segment; 3] {
    let k = word.kinds();
    let mk = |i: usize| {
        if k[i] == SegmentKind::S {
            Segment::straight(tpq[i] * radius)
        } else {
            Segment::arc(k[i], tpq[i] * radius, radius)
        }
    };
    [mk(0), mk(1), mk(2)]
}

/// Build a [`super::DubinsPath`] from a word and its normalised parameters.
pub fn word_path(start: Pose, radius: f64, word: Word, tpq: [f64; 3]) -> super::DubinsPath {
    super::DubinsPath { start, radius, word, segments: word_segments(radius, word, tpq) }
}
