//! The dimensional Dubins airplane (spec §1.2, §3.3–§3.5).
//!
//! Model: `ẋ = v cos θ, ẏ = v sin θ, ż ∈ [−w⁻, w⁺], |θ̇| ≤ v/ρ`, minimum time. The horizontal
//! speed `v` is constant, so time = ground length / v. With `h = |Δz|·v/w` (the horizontal
//! length needed to change altitude at the rate limit) and `Δ` the shortest Dubins length:
//!
//! * **low** (`h ≤ Δ`): the shortest Dubins path at the constant climb rate `Δz·v/Δ` (Lemma 1);
//! * **high** (`h ≥ Δ + 2πρ`): the shortest path plus a helix, climb saturated, `T = h/v`;
//! * **medium** (otherwise): a planar path of length exactly `h` (spec §3.5), climb saturated;
//! * **medium-gap**: no such path exists; the shortest known path longer than `h` (length
//!   `L₂ ≤ Δ + 2πρ`), climb not saturated.
//!
//! The altitude profile is always the constant slope `z(s) = z0 + Δz·s/Lh`, which is also
//! optimal in the Owen–Beard–McLain constant-airspeed model ([`Plan::fixed_wing`]).

use std::f64::consts::TAU;

use serde::{Deserialize, Serialize};

use super::prescribed::{
    gap_fallback, illinois, search, search_in, search_near, smoothest, Family, GapChoice,
};
use super::segment::point_on_chain;
use super::words::{normalise, shortest_normalised, word_segments};
use super::{check_planar, Segment, Word, MAX_MAGNITUDE, MAX_RELATIVE_SIZE};
use crate::error::{check, Error, Result};
use crate::geometry::Pose;
use crate::trajectory::{Trajectory, TrajectoryPoint};

/// A 3-D pose: position (m, z up) and heading θ (rad, counter-clockwise from +x).
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Pose3 {
    /// x coordinate (m).
    pub x: f64,
    /// y coordinate (m).
    pub y: f64,
    /// Altitude z (m), positive up.
    pub z: f64,
    /// Heading θ (rad), counter-clockwise from +x.
    pub theta: f64,
}

impl Pose3 {
    /// A 3-D pose at `(x, y, z)` (m) with heading `theta` (rad).
    pub const fn new(x: f64, y: f64, z: f64, theta: f64) -> Self {
        Self { x, y, z, theta }
    }
    /// The horizontal projection.
    pub fn planar(&self) -> Pose {
        Pose::new(self.x, self.y, self.theta)
    }
}

/// How the high-altitude case spends its extra length.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum HelixStyle {
    /// The paper (spec §3.4 H-paper): the shortest path, then one full circle of radius
    /// `(h − Δ)/2π ≥ ρ` at the goal. Closed form, never fails.
    #[default]
    Single,
    /// Owen–Beard–McLain: `k = ⌊(h − Δ)/2πρ⌋` turns at a radius `R ∈ [ρ, 2ρ)` with
    /// `L(R) + 2πkR = h`, the helix at the start when climbing and at the end when descending;
    /// falls back to `k − 1` turns, then to [`HelixStyle::Single`].
    Owen,
}

/// How hard the medium case searches.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum MediumMode {
    /// Scan every family and return the exact candidate with the smallest ∫κ² ds.
    #[default]
    Smoothest,
    /// Return the first exact candidate (families in the order F1-L, F1-R, F2-L, F2-R, F3, F4).
    /// Equally time-optimal, several times faster.
    First,
}

/// A Dubins-airplane query. Lengths in m, speeds in m/s, angles in rad.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "camelCase", deny_unknown_fields)]
pub struct Request {
    /// Start pose (m, rad).
    pub start: Pose3,
    /// Goal pose (m, rad).
    pub goal: Pose3,
    /// Minimum horizontal turning radius ρ (m), at least 1e-6.
    pub radius: f64,
    /// Horizontal speed v (m/s), > 0.
    pub speed: f64,
    /// Maximum climb rate w⁺ (m/s), > 0.
    pub climb_rate: f64,
    /// Maximum sink rate w⁻ (m/s, a positive number), > 0; defaults to `climb_rate`.
    #[serde(default)]
    pub sink_rate: Option<f64>,
    #[serde(default)]
    /// How the high case spends its extra length (default [`HelixStyle::Single`]).
    pub helix: HelixStyle,
    #[serde(default)]
    /// How hard the medium case searches (default [`MediumMode::Smoothest`]).
    pub medium: MediumMode,
    /// Medium case only (with [`MediumMode::Smoothest`]): when this family has an exact
    /// candidate, return it instead of the smoothest one. A page passes the previous result's
    /// family while the user drags, so the path does not flip between equally fast shapes
    /// (spec §6, "warm-start medium solutions").
    #[serde(default)]
    pub prefer: Option<Family>,
    /// With `prefer`: the previous result's [`Plan::family_parameter`]. The search then
    /// starts next to it (a few dozen evaluations instead of thousands) and falls back to the
    /// full search when that finds nothing.
    #[serde(default)]
    pub warm_start: Option<f64>,
}

impl Request {
    /// A request with a symmetric climb/sink limit and default options.
    pub fn new(start: Pose3, goal: Pose3, radius: f64, speed: f64, climb_rate: f64) -> Self {
        Self {
            start,
            goal,
            radius,
            speed,
            climb_rate,
            sink_rate: None,
            helix: HelixStyle::Single,
            medium: MediumMode::Smoothest,
            prefer: None,
            warm_start: None,
        }
    }
    /// The rate limit (m/s, positive) that applies to this query's altitude change.
    pub fn rate_limit(&self) -> f64 {
        if self.goal.z - self.start.z >= 0.0 {
            self.climb_rate
        } else {
            self.sink_rate.unwrap_or(self.climb_rate)
        }
    }
}

/// The altitude case of spec Def. 2.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Regime {
    /// `h ≤ Δ`: the shortest Dubins path at a constant, unsaturated climb rate (Lemma 1).
    Low,
    /// `Δ < h < Δ + 2πρ` and a planar path of length exactly `h` exists (spec §3.5); climb saturated.
    Medium,
    /// Medium, but no planar path of length `h` exists: the shortest known longer path, climb not saturated.
    MediumGap,
    /// `h ≥ Δ + 2πρ`: the shortest path plus a helix, climb saturated, `T = h/v`.
    High,
}

impl Regime {
    /// "low", "medium", "medium-gap", "high".
    pub fn as_str(self) -> &'static str {
        match self {
            Regime::Low => "low",
            Regime::Medium => "medium",
            Regime::MediumGap => "medium-gap",
            Regime::High => "high",
        }
    }
}

/// The lengths bounding a gap of achievable lengths: no planar path has a length in
/// `(l_max, l2)` (m). `l2` is the ground length actually flown.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Gap {
    /// The longest path of the shortest path's family: the longest short unit CCC (Δ if none).
    pub l_max: f64,
    /// The shortest path found that is at least as long as required.
    pub l2: f64,
}

/// How the horizontal path was built.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub enum Method {
    /// Low: the shortest Dubins path.
    Shortest,
    /// Medium: a prescribed-length family member.
    Prescribed(Family),
    /// High: the paper's single circle.
    HelixSingle,
    /// High: Owen's k turns at an adjusted radius.
    HelixOwen,
    /// Gap: a (non-shortest) Dubins word.
    GapWord(Word),
    /// Gap: one unit loop plus the shortest word.
    GapLoop,
    /// Gap: a sampled family member.
    GapFamily(Family),
}

/// A time-optimal Dubins-airplane path, flown at constant horizontal speed and constant climb
/// rate.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "camelCase")]
pub struct Plan {
    /// Start pose of the request (m, rad).
    pub start: Pose3,
    /// Goal pose of the request (m, rad).
    pub goal: Pose3,
    /// Horizontal speed v (m/s).
    pub speed: f64,
    /// The minimum turning radius ρ of the request (m).
    pub radius: f64,
    /// Flight time (s) = `ground_length / speed`.
    pub duration: f64,
    /// Length of the horizontal projection (m) = Σ segment lengths.
    pub ground_length: f64,
    /// The altitude case (spec Def. 2).
    pub regime: Regime,
    /// The constant climb rate ż (m/s, signed: negative when descending); |ż| ≤ the limit.
    pub climb: f64,
    /// The constant slope angle atan(Δz / ground length) (rad, signed).
    pub flight_path_angle: f64,
    /// Horizontal segments. A helix is one arc whose length spans all its turns; its radius
    /// may exceed ρ.
    pub segments: Vec<Segment>,
    /// Full helix turns (0 unless high).
    pub helix_turns: u32,
    /// Radius of the helix (m), if any.
    pub helix_radius: Option<f64>,
    /// Present in the medium-gap case.
    pub gap: Option<Gap>,
    /// Δ: length of the shortest planar Dubins path (m).
    pub shortest_length: f64,
    /// The shortest Dubins word.
    pub shortest_word: Word,
    /// h = |Δz|·v/w: the horizontal length needed at the rate limit (m).
    pub required_length: f64,
    /// ∫κ² ds of the horizontal path (1/m).
    pub bending: f64,
    /// How the horizontal path was built.
    pub method: Method,
    /// Medium case: the parameter of the family member ([`super::PrescribedPath::parameter`]);
    /// pass it back as [`Request::warm_start`].
    pub family_parameter: Option<f64>,
}

/// Samples of an airplane path, uniform in time: the ground track's [`Trajectory`] (its `v` is
/// the constant horizontal speed) and the altitude.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct AirplaneSamples {
    /// The horizontal projection in time, from 0 to the duration; heading continuous.
    pub trajectory: Trajectory,
    /// Altitudes (m).
    pub z: Vec<f64>,
}

/// The same path seen in the Owen–Beard–McLain model (constant airspeed V, spec §1.3).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "camelCase")]
pub struct FixedWingView {
    /// 3-D length `√(Lh² + Δz²)` (m) of the constant-slope path.
    pub length_3d: f64,
    /// `length_3d / V` (s).
    pub duration: f64,
    /// Flight-path angle γ = atan(Δz/Lh) (rad).
    pub flight_path_angle: f64,
}

impl Plan {
    /// The state `(x, y, z, θ)` at time `t` (s), clamped to `[0, duration]`.
    pub fn state_at(&self, t: f64) -> Pose3 {
        let s = if self.duration > 0.0 { t.clamp(0.0, self.duration) * self.speed } else { 0.0 };
        let p = point_on_chain(self.start.planar(), &self.segments, s);
        let frac = if self.ground_length > 0.0 { (s / self.ground_length).min(1.0) } else { 1.0 };
        let z = self.start.z + (self.goal.z - self.start.z) * frac;
        Pose3::new(p.x, p.y, z, p.theta)
    }

    /// `n` samples (clamped to 2 … [`super::MAX_SAMPLES`]) uniform in time from 0 to `duration` (inclusive).
    pub fn sample(&self, n: usize) -> AirplaneSamples {
        let n = n.clamp(2, super::MAX_SAMPLES);
        let mut out = AirplaneSamples { trajectory: Trajectory::with_capacity(n), z: Vec::with_capacity(n) };
        for i in 0..n {
            let t = if i + 1 == n { self.duration } else { self.duration * i as f64 / (n - 1) as f64 };
            let p = self.state_at(t);
            out.trajectory.push(TrajectoryPoint { t, x: p.x, y: p.y, theta: p.theta, v: self.speed });
            out.z.push(p.z);
        }
        out
    }

    /// 3-D length and time in the constant-airspeed (Owen) model at airspeed `airspeed` (m/s).
    ///
    /// Errors: `airspeed` not finite, below [`MIN_SPEED`] or above [`MAX_MAGNITUDE`].
    pub fn fixed_wing(&self, airspeed: f64) -> Result<FixedWingView> {
        check_speed("airspeed", airspeed)?;
        let dz = self.goal.z - self.start.z;
        let length_3d = self.ground_length.hypot(dz);
        let duration = length_3d / airspeed;
        if !(duration.is_finite() && length_3d.is_finite()) {
            return Err(Error::numerical(format!(
                "the fixed-wing time is not finite (3-D length {length_3d:e} m at airspeed {airspeed:e} m/s)"
            )));
        }
        Ok(FixedWingView { length_3d, duration, flight_path_angle: self.flight_path_angle })
    }
}

/// Smallest accepted horizontal speed or airspeed (m/s): below it the times (length / speed)
/// leave the range of finite numbers or lose all precision. (A tiny climb or sink rate is
/// caught by the altitude check instead: it needs too many turning radii.)
pub const MIN_SPEED: f64 = 1e-9;

/// A speed in `[MIN_SPEED, MAX_MAGNITUDE]`.
fn check_speed(name: &str, v: f64) -> Result<()> {
    check::positive(name, v)?;
    check::bounded(name, v, MAX_MAGNITUDE)?;
    if v < MIN_SPEED {
        return Err(Error::invalid(format!("{name} must be at least {MIN_SPEED:e} m/s (got {v:e})")));
    }
    Ok(())
}

fn check_pose3(name: &str, p: &Pose3) -> Result<()> {
    super::check_coordinate(name, "z", p.z, MAX_MAGNITUDE)?;
    super::check_pose(name, &p.planar())
}

/// Validate a request; returns the rate limit that applies.
fn validate(r: &Request) -> Result<f64> {
    check_pose3("start", &r.start)?;
    check_pose3("goal", &r.goal)?;
    check_planar(&r.start.planar(), &r.goal.planar(), r.radius)?;
    check_speed("speed", r.speed)?;
    check::positive("climb rate", r.climb_rate)?;
    check::bounded("climb rate", r.climb_rate, MAX_MAGNITUDE)?;
    if let Some(s) = r.sink_rate {
        check::positive("sink rate", s)?;
        check::bounded("sink rate", s, MAX_MAGNITUDE)?;
    }
    let w = r.rate_limit();
    let dz = r.goal.z - r.start.z;
    let h = dz.abs() * (r.speed / w);
    if !(h / r.radius <= MAX_RELATIVE_SIZE) {
        return Err(Error::invalid(format!(
            "the altitude change of {dz} m needs {h:e} m of horizontal flight at the rate limit, \
             more than {MAX_RELATIVE_SIZE:e} turning radii; increase the climb rate or the radius"
        )));
    }
    Ok(w)
}

/// Owen's helix with `k ≥ 1` turns: find R with `L(R) + 2πkR = h` by bisection on `[ρ, hi]`;
/// `None` if the length function jumps over `h` (no root).
fn owen(
    start: Pose,
    goal: Pose,
    rho: f64,
    h: f64,
    k: u32,
    climb: bool,
) -> Option<(Vec<Segment>, f64)> {
    let kf = f64::from(k);
    let f = |r: f64| shortest_normalised(&normalise(start, goal, r)).2 * r + TAU * kf * r - h;
    let mut lo = rho;
    let mut hi = (rho * (1.0 + 1.0 / kf)).max(h / (TAU * kf));
    let mut flo = f(lo);
    let mut fhi = f(hi);
    if !(flo <= 0.0 && fhi >= 0.0) {
        return None;
    }
    // Regula falsi (Illinois) first: a few evaluations where L(R) is smooth. If it does not
    // reach a tight residual (a jump of L(R) in the bracket), plain bisection decides as before.
    if let Some(r) = illinois(&f, lo, flo, hi, fhi, 1e-12 * h.max(rho)) {
        return Some(owen_segments(start, goal, r, kf, climb));
    }
    for _ in 0..200 {
        let m = 0.5 * (lo + hi);
        if m <= lo || m >= hi {
            break;
        }
        let fm = f(m);
        if !fm.is_finite() {
            return None;
        }
        if fm <= 0.0 {
            lo = m;
            flo = fm;
        } else {
            hi = m;
            fhi = fm;
        }
    }
    // Take the side that is at least h long (the climb then stays within its limit).
    let (r, fr) = if flo == 0.0 { (lo, flo) } else { (hi, fhi) };
    if !(fr >= 0.0 && fr <= 1e-9 * h.max(rho)) {
        return None;
    }
    Some(owen_segments(start, goal, r, kf, climb))
}

/// The shortest word at radius `r` plus `kf` full turns of radius `r`: at the start when
/// climbing, at the end when descending.
fn owen_segments(start: Pose, goal: Pose, r: f64, kf: f64, climb: bool) -> (Vec<Segment>, f64) {
    let (w, tpq, _) = shortest_normalised(&normalise(start, goal, r));
    let segs = word_segments(r, w, tpq);
    let kinds = w.kinds();
    let helix = Segment::arc(if climb { kinds[0] } else { kinds[2] }, TAU * kf * r, r);
    let mut v = Vec::with_capacity(4);
    if climb {
        v.push(helix);
        v.extend_from_slice(&segs);
    } else {
        v.extend_from_slice(&segs);
        v.push(helix);
    }
    (v, r)
}

/// Plan the time-optimal Dubins-airplane path (spec §3.3).
///
/// The result always passes [`super::verify_airplane`] (the planner checks it before
/// returning; a failure is reported as a numerical error, never as a wrong path).
///
/// Errors: non-finite, non-positive or huge parameters ("climb rate must be > 0 (got 0)"),
/// start and goal more than 1e7 radii apart, or an altitude change that needs more than 1e7
/// radii of horizontal flight.
pub fn plan(req: &Request) -> Result<Plan> {
    let w = validate(req)?;
    let rho = req.radius;
    let (s, g) = (req.start.planar(), req.goal.planar());
    let dz = req.goal.z - req.start.z;
    let climbing = dz >= 0.0;
    let h = dz.abs() * (req.speed / w);
    let (sw, stpq, sl) = shortest_normalised(&normalise(s, g, rho));
    let delta = sl * rho;
    let shortest_segs = word_segments(rho, sw, stpq).to_vec();
    let eps = 1e-12 * rho.max(delta);

    let mut helix_turns = 0;
    let mut helix_radius = None;
    let mut gap = None;
    let mut family_parameter = None;
    let (regime, method, segments) = if h <= delta {
        (Regime::Low, Method::Shortest, shortest_segs)
    } else if h >= delta + TAU * rho - eps {
        let mut out = None;
        if req.helix == HelixStyle::Owen {
            let k0 = ((h - delta) / (TAU * rho)).floor().max(1.0) as u32;
            for k in [k0, k0 - 1] {
                if k == 0 {
                    continue;
                }
                if let Some((segs, r)) = owen(s, g, rho, h, k, climbing) {
                    helix_turns = k;
                    helix_radius = Some(r);
                    out = Some((Regime::High, Method::HelixOwen, segs));
                    break;
                }
            }
        }
        match out {
            Some(o) => o,
            None => {
                let r = ((h - delta) / TAU).max(rho);
                let mut segs = shortest_segs;
                segs.push(Segment::arc(sw.kinds()[2], TAU * r, r));
                helix_turns = 1;
                helix_radius = Some(r);
                (Regime::High, Method::HelixSingle, segs)
            }
        }
    } else {
        // A preferred family is tried first: near the previous parameter, then over its grid.
        let warm = match (req.prefer, req.warm_start) {
            (Some(f), Some(p0)) => search_near(s, g, rho, h, f, p0),
            _ => None,
        };
        let warm = warm.or_else(|| {
            let f = req.prefer?;
            search_in(s, g, rho, h, &[f], true).candidates.pop()
        });
        let (pick, above) = match warm {
            Some(p) => (Some(p), None),
            None => {
                let found = search(s, g, rho, h, req.medium == MediumMode::First);
                (smoothest(found.candidates), found.above)
            }
        };
        match pick {
            Some(p) => {
                family_parameter = Some(p.parameter);
                (Regime::Medium, Method::Prescribed(p.family), p.segments)
            }
            None => {
                let fb = gap_fallback(s, g, rho, h, climbing, above);
                gap = Some(Gap { l_max: fb.l_max, l2: fb.l2 });
                let m = match fb.choice {
                    GapChoice::Word(w) => Method::GapWord(w),
                    GapChoice::Loop => Method::GapLoop,
                    GapChoice::Family(f) => Method::GapFamily(f),
                };
                (Regime::MediumGap, m, fb.segments)
            }
        }
    };

    let ground_length: f64 = segments.iter().map(|x| x.length).sum();
    let duration = ground_length / req.speed;
    let climb = if duration > 0.0 { dz / duration } else { 0.0 };
    let flight_path_angle = if ground_length > 0.0 { dz.atan2(ground_length) } else { 0.0 };
    let bending = segments.iter().map(|x| x.bending()).sum();
    let path = Plan {
        start: req.start,
        goal: req.goal,
        speed: req.speed,
        radius: rho,
        duration,
        ground_length,
        regime,
        climb,
        flight_path_angle,
        segments,
        helix_turns,
        helix_radius,
        gap,
        shortest_length: delta,
        shortest_word: sw,
        required_length: h,
        bending,
        method,
        family_parameter,
    };
    super::verify::verify_airplane(req, &path)
        .map_err(|e| Error::numerical(format!("internal check failed: {}", e.message())))?;
    Ok(path)
}
