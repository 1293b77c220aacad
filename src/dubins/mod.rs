//! Dubins car and Dubins airplane (Chitsaz & LaValle 2007; spec `seed003`).
//!
//! * [`shortest`] — the shortest curvature-bounded planar path between two poses (one of the
//!   six words LSL RSR LSR RSL RLR LRL), returned as a [`DubinsPath`] that implements
//!   [`crate::path::Path`].
//! * [`prescribed_length`] — a planar path of a prescribed length (families F1–F4 of spec §3.5,
//!   scan and bisect), or `None` when the length falls into a gap of the achievable set.
//! * [`airplane::plan`] — the time-optimal Dubins-airplane path (constant horizontal speed `v`,
//!   minimum turning radius `ρ`, maximum climb rate `w`, optional sink rate), classified as
//!   low / medium / medium-gap / high, returned as an [`airplane::Plan`].
//! * [`verify_dubins`] / [`verify_airplane`] — independent checks (goal reached, radius ≥ ρ,
//!   climb within its limit, duration = ground length / v, optimality bound); every returned
//!   path passes them (see `tests/dubins.rs`).
//!
//! Conventions: x east, y north, z up, θ counter-clockwise from +x, L = left turn (θ
//! increasing). Lengths are metres, times seconds. The horizontal speed is constant, so the
//! time equals the horizontal (ground) length divided by `v`.
//!
//! Internally the words are computed for radius 1 and scaled at the boundary.
//!
//! File layout (one piece of math per file):
//! `words.rs` (the six words, closed form), `segment.rs` (exact pose stepping and sampling of
//! segment chains), `prescribed.rs` (prescribed length, gap detection), `airplane.rs` (the
//! dimensional airplane planner, helices), `verify.rs` (the verifiers).

// `!(x <= limit)` is deliberate throughout: it is also true when x is NaN.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

pub mod airplane;
mod prescribed;
mod segment;
mod verify;
mod words;

use serde::{Deserialize, Serialize};
use std::fmt;

use crate::error::{check, Result};
use crate::geometry::Pose;
use crate::path::{Path, PathPoint};

pub use airplane::{
    AirplaneSamples, FixedWingView, Gap, HelixStyle,
    MediumMode, Method, Pose3, Regime, MIN_SPEED,
};
pub use prescribed::{prescribed_length, Family, PrescribedPath};
pub use segment::{advance, point_on_chain};
pub use verify::{verify_airplane, verify_chain, verify_dubins};
pub use words::{short_ccc_tpq, shortest_length, word_path, word_tpq, WordParams};

/// Largest accepted magnitude for coordinates and lengths (m) and for speeds (m/s).
pub const MAX_MAGNITUDE: f64 = 1e9;
/// Largest accepted |θ| (rad) of an input pose; larger headings lose precision.
pub const MAX_HEADING: f64 = 1e6;
/// Largest accepted ratio of a distance (or required horizontal length) to the turning radius.
pub const MAX_RELATIVE_SIZE: f64 = 1e7;

/// The kind of a segment: a left arc, a straight line, a right arc.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum SegmentKind {
    /// Left arc (counter-clockwise, κ > 0).
    L,
    /// Straight line (κ = 0).
    S,
    /// Right arc (clockwise, κ < 0).
    R,
}

impl SegmentKind {
    /// +1 for L, −1 for R, 0 for S: the sign of the curvature.
    pub fn sign(self) -> f64 {
        match self {
            SegmentKind::L => 1.0,
            SegmentKind::R => -1.0,
            SegmentKind::S => 0.0,
        }
    }
    /// The one-letter name: "L", "S" or "R".
    pub fn as_str(self) -> &'static str {
        match self {
            SegmentKind::L => "L",
            SegmentKind::S => "S",
            SegmentKind::R => "R",
        }
    }
}

/// One piece of a planar path: an arc of radius `radius` or a straight line.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Segment {
    /// Left arc, straight or right arc.
    pub kind: SegmentKind,
    /// Horizontal length (m), ≥ 0. A helix is one arc whose length spans all its turns.
    pub length: f64,
    /// Turning radius (m) of an arc; 0 for a straight segment.
    pub radius: f64,
}

impl Segment {
    /// An arc of horizontal `length` (m) at `radius` (m); kind `S` gives a straight segment (radius ignored).
    pub fn arc(kind: SegmentKind, length: f64, radius: f64) -> Self {
        if kind == SegmentKind::S {
            Self::straight(length)
        } else {
            Self { kind, length, radius }
        }
    }
    /// A straight segment of horizontal `length` (m).
    pub fn straight(length: f64) -> Self {
        Self { kind: SegmentKind::S, length, radius: 0.0 }
    }
    /// Signed curvature (1/m).
    pub fn kappa(&self) -> f64 {
        if self.kind == SegmentKind::S || self.radius <= 0.0 {
            0.0
        } else {
            self.kind.sign() / self.radius
        }
    }
    /// ∫κ² ds over the segment (1/m).
    pub fn bending(&self) -> f64 {
        let k = self.kappa();
        k * k * self.length
    }
}

/// The six Dubins words.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum Word {
    /// Left arc, straight, left arc.
    LSL,
    /// Right arc, straight, right arc.
    RSR,
    /// Left arc, straight, right arc.
    LSR,
    /// Right arc, straight, left arc.
    RSL,
    /// Right arc, left arc, right arc (CCC).
    RLR,
    /// Left arc, right arc, left arc (CCC).
    LRL,
}

impl Word {
    /// All words, in the fixed tie-break order of spec §3.2.
    pub const ALL: [Word; 6] = [Word::LSL, Word::RSR, Word::LSR, Word::RSL, Word::RLR, Word::LRL];

    /// The three segment kinds.
    pub fn kinds(self) -> [SegmentKind; 3] {
        use SegmentKind::*;
        match self {
            Word::LSL => [L, S, L],
            Word::RSR => [R, S, R],
            Word::LSR => [L, S, R],
            Word::RSL => [R, S, L],
            Word::RLR => [R, L, R],
            Word::LRL => [L, R, L],
        }
    }
    /// True for the CCC words.
    pub fn is_ccc(self) -> bool {
        matches!(self, Word::RLR | Word::LRL)
    }
    /// The word's name, e.g. "LSL".
    pub fn as_str(self) -> &'static str {
        match self {
            Word::LSL => "LSL",
            Word::RSR => "RSR",
            Word::LSR => "LSR",
            Word::RSL => "RSL",
            Word::RLR => "RLR",
            Word::LRL => "LRL",
        }
    }
}

impl fmt::Display for Word {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.as_str())
    }
}

/// A planar Dubins path: one word with three segments at radius `radius`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct DubinsPath {
    /// The start pose (m, rad).
    pub start: Pose,
    /// Turning radius (m).
    pub radius: f64,
    /// Which of the six words.
    pub word: Word,
    /// The three segments of the word (some may have length 0).
    pub segments: [Segment; 3],
}

impl DubinsPath {
    /// Total length (m).
    pub fn length(&self) -> f64 {
        self.segments.iter().map(|s| s.length).sum()
    }
    /// The word parameters `(t, p, q)` normalised by the radius (arcs in radians).
    pub fn params(&self) -> [f64; 3] {
        let mut out = [0.0; 3];
        for (o, s) in out.iter_mut().zip(&self.segments) {
            *o = s.length / self.radius;
        }
        out
    }
    /// The end pose (heading not wrapped).
    pub fn end(&self) -> Pose {
        segment::chain_end(self.start, &self.segments)
    }
}

impl Path for DubinsPath {
    fn length(&self) -> f64 {
        DubinsPath::length(self)
    }
    fn point_at(&self, s: f64) -> PathPoint {
        point_on_chain(self.start, &self.segments, s)
    }
}

/// Validate one coordinate `name.field`; the field name is formatted only for the error.
pub(crate) fn check_coordinate(name: &str, field: &str, value: f64, limit: f64) -> Result<()> {
    if value.abs() <= limit {
        return Ok(());
    }
    check::named(|| format!("{name}.{field}"), |n| check::bounded(n, value, limit)).map(|_| ())
}

/// Validate a planar pose; `name` is used in messages ("start", "goal").
pub(crate) fn check_pose(name: &str, p: &Pose) -> Result<()> {
    check_coordinate(name, "x", p.x, MAX_MAGNITUDE)?;
    check_coordinate(name, "y", p.y, MAX_MAGNITUDE)?;
    check_coordinate(name, "theta", p.theta, MAX_HEADING)
}

/// Smallest accepted turning radius (m). The words are computed at radius 1 and scaled, so a
/// segment's length is `t·ρ` and its turn `t·ρ/ρ`: below about 1e-300 these products lose
/// their precision (and 1/ρ overflows at 5e-324), and any radius much below a micrometre is
/// lost in the rounding of the coordinates anyway.
pub const MIN_RADIUS: f64 = 1e-6;

/// Largest number of samples of a path in one call (the sampling costs ~1 µs per sample in
/// wasm on a loaded machine; 10⁵ samples stay well under a second).
pub const MAX_SAMPLES: usize = 100_000;

/// Validate a turning radius.
pub(crate) fn check_radius(radius: f64) -> Result<()> {
    check::positive("radius", radius)?;
    check::bounded("radius", radius, MAX_MAGNITUDE)?;
    if !(radius >= MIN_RADIUS) {
        return Err(crate::Error::invalid(format!(
            "radius must be at least {MIN_RADIUS:e} m (got {}): a smaller turning radius cannot be represented accurately",
            check::show(radius)
        )));
    }
    Ok(())
}

/// Validate start, goal and radius of a planar query, including the distance/radius ratio.
pub(crate) fn check_planar(start: &Pose, goal: &Pose, radius: f64) -> Result<()> {
    // The common case in one pass (NaN fails every comparison; the squared distance with a
    // margin, so that only inputs near the limit take the exact test below).
    let c = |x: f64| x.abs() <= MAX_MAGNITUDE;
    let h = |x: f64| x.abs() <= MAX_HEADING;
    let (dx, dy) = (goal.x - start.x, goal.y - start.y);
    let far = MAX_RELATIVE_SIZE * radius * (1.0 - 1e-9);
    if c(start.x) && c(start.y) && h(start.theta) && c(goal.x) && c(goal.y) && h(goal.theta)
        && (MIN_RADIUS..=MAX_MAGNITUDE).contains(&radius)
        && dx * dx + dy * dy <= far * far
    {
        return Ok(());
    }
    check_pose("start", start)?;
    check_pose("goal", goal)?;
    check_radius(radius)?;
    let d = (goal.position() - start.position()).length() / radius;
    if !(d <= MAX_RELATIVE_SIZE) {
        return Err(crate::Error::invalid(format!(
            "start and goal are too far apart for the turning radius (distance/radius = {d:e}, the limit is {MAX_RELATIVE_SIZE:e})"
        )));
    }
    Ok(())
}

/// The shortest Dubins path from `start` to `goal` with minimum turning radius `radius` (m).
///
/// Ties between words are broken in the order of [`Word::ALL`]. Coincident poses give a path
/// of length 0 (word LSL with three empty segments).
///
/// Errors: non-finite or huge coordinates, `radius` below [`MIN_RADIUS`], or a distance of
/// more than [`MAX_RELATIVE_SIZE`] radii. The path is verified ([`verify_dubins`]) before it is
/// returned: one that misses the goal is a `numerical` error.
pub fn shortest(start: Pose, goal: Pose, radius: f64) -> Result<DubinsPath> {
    check_planar(&start, &goal, radius)?;
    // The headings' sines and cosines serve both the word formulas and the verification.
    let (sc0, sc1) = (start.theta.sin_cos(), goal.theta.sin_cos());
    let (word, tpq) = words::shortest_unchecked_with(start, sc0, goal, sc1, radius);
    let path = word_path(start, radius, word, tpq);
    verify::verify_chain_with(start, sc0, &path.segments, goal, sc1, radius)?;
    Ok(path)
}

/// Every feasible word from `start` to `goal` (standard formulas, long middle arc for CCC), in
/// the order of [`Word::ALL`].
pub fn all_words(start: Pose, goal: Pose, radius: f64) -> Result<Vec<DubinsPath>> {
    check_planar(&start, &goal, radius)?;
    let n = words::normalise(start, goal, radius);
    Ok(Word::ALL
        .iter()
        .filter_map(|&w| word_tpq(w, &n).map(|tpq| word_path(start, radius, w, tpq)))
        .collect())
}
