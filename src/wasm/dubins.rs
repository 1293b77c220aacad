//! `dubinsPath`, `dubinsAirplane`.

use super::{fast, parse};
use super::to_js::{to_js, Samples};
use crate::dubins::{self, airplane, Family, HelixStyle, MediumMode, Method, Segment, MAX_SAMPLES};
use crate::error::check;
use crate::geometry::Pose;
use crate::path::Path;
use serde::{Deserialize, Serialize};
use std::f64::consts::TAU;
use tsify::Tsify;
use wasm_bindgen::prelude::*;

/// A planar pose: position (m) and heading θ (rad, counter-clockwise from +x). (The TypeScript of
/// [`Pose`], which deserialises itself.)
#[derive(Tsify)]
#[allow(dead_code)] // declares the TypeScript only
struct Pose2 {
    x: f64, y: f64, theta: f64,
}

/// A 3-D pose: position (m, z up) and heading θ (rad, counter-clockwise from +x). (The
/// TypeScript of [`dubins::Pose3`], which deserialises itself.)
#[derive(Tsify)]
#[allow(dead_code)] // declares the TypeScript only
struct Pose3 {
    x: f64, y: f64, z: f64, theta: f64,
}

/// One piece of a horizontal path. `length` is horizontal (m); `radius` is the turning radius
/// (m, 0 for a straight). A helix is one arc whose length spans all its full turns.
#[derive(Serialize, Tsify)]
struct DubinsSegment {
    #[tsify(type = "\"L\" | \"S\" | \"R\"")]
    kind: &'static str,
    length: f64, radius: f64,
}

fn segments(segs: &[Segment]) -> Vec<DubinsSegment> {
    segs.iter().map(|s| DubinsSegment { kind: s.kind.as_str(), length: s.length, radius: s.radius }).collect()
}

/// Serialises (key, value) pairs as an object, in their order.
fn as_object<S: serde::Serializer>(pairs: &[(&'static str, f64)], s: S) -> Result<S::Ok, S::Error> {
    s.collect_map(pairs.iter().map(|(k, v)| (k, v)))
}

/// The shortest Dubins path, sampled uniformly in arc length.
#[derive(Serialize, Tsify)]
struct DubinsPathResult {
    /// Length (m).
    length: f64,
    /// The word: "LSL" | "RSR" | "LSR" | "RSL" | "RLR" | "LRL".
    word: &'static str,
    /// The three segments (some may have length 0).
    segments: Vec<DubinsSegment>,
    /// The word parameters (t, p, q) in units of ρ (arcs in rad).
    params: [f64; 3],
    /// Lengths of every feasible word (m), keyed by word; the shortest is `length`.
    #[serde(serialize_with = "as_object")]
    #[tsify(type = "Record<string, number>")]
    words: Vec<(&'static str, f64)>,
    /// Arc length at each sample (m).
    s: Samples, x: Samples, y: Samples,
    /// Heading, continuous (not wrapped), rad.
    theta: Samples,
    /// Signed curvature (1/m): ±1/ρ on arcs, 0 on the straight.
    kappa: Samples,
}

/// In "medium-gap" only: no planar path has a length in (lMax, l2) (m); the path flies l2.
#[derive(Serialize, Tsify)]
#[serde(rename_all = "camelCase")]
struct DubinsGap {
    l_max: f64, l2: f64,
}

/// Altitude changes (m, magnitudes) bounding the regimes for these planar poses: low up to
/// Δ·w/v, high from (Δ + 2πρ)·w/v, medium between; for climbing (w⁺) and sinking (w⁻).
#[derive(Serialize, Tsify)]
#[serde(rename_all = "camelCase")]
struct DubinsThresholds {
    climb_low: f64, climb_high: f64, sink_low: f64, sink_high: f64,
}

/// The same path in the Owen–Beard–McLain constant-airspeed model (spec §1.3).
#[derive(Serialize, Tsify)]
#[serde(rename_all = "camelCase")]
struct DubinsFixedWing {
    airspeed: f64, length3d: f64, duration: f64, flight_path_angle: f64,
}

/// A time-optimal Dubins-airplane path: constant horizontal speed, constant climb rate.
#[derive(Serialize, Tsify)]
#[serde(rename_all = "camelCase")]
struct DubinsAirplaneResult {
    /// Flight time (s) = groundLength / speed.
    duration: f64,
    /// Length of the horizontal projection (m) = Σ segment lengths.
    ground_length: f64,
    /// "low" (h ≤ Δ), "medium" (a path of length h exists), "medium-gap" (none does: the path is
    /// longer than h, the climb is not saturated) or "high" (h ≥ Δ + 2πρ: helix).
    #[tsify(type = "\"low\" | \"medium\" | \"medium-gap\" | \"high\"")]
    regime: &'static str,
    /// The constant climb rate ż (m/s, negative when descending); |climb| ≤ the rate limit.
    climb: f64,
    /// True when |climb| equals the rate limit (medium and high).
    saturated: bool,
    /// The rate limit that applies (climbRate when climbing, sinkRate when descending), m/s.
    rate_limit: f64,
    /// The constant flight-path angle atan(Δz / groundLength), rad.
    flight_path_angle: f64,
    segments: Vec<DubinsSegment>,
    /// Full helix turns (0 unless high).
    helix_turns: u32,
    /// Helix radius (m), or null.
    helix_radius: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    #[tsify(optional)]
    gap: Option<DubinsGap>,
    /// How the horizontal path was built: "shortest", "F1-L" … "F4-RLR-", "helix-single",
    /// "helix-owen", "gap-word LSR", "gap-loop", "gap-family F3", …
    method: String,
    /// The prescribed-length family ("F1-L", …) in the medium case (pass it back as `prefer`).
    family: Option<String>,
    /// The family parameter of the medium path (φ rad for F1/F2, R/ρ for F3, r for F4), or null;
    /// pass it back as `warmStart` together with `prefer: family`.
    family_parameter: Option<f64>,
    /// Δ: the shortest planar Dubins length (m), and its word.
    shortest_length: f64,
    shortest_word: &'static str,
    /// h = |Δz|·v/w: the horizontal length needed at the rate limit (m).
    required_length: f64,
    /// max(Δ/v, |Δz|/w): no path is faster (s). Equal to `duration` except in a gap.
    lower_bound: f64,
    /// ∫κ² ds of the horizontal path (1/m).
    bending: f64,
    thresholds: DubinsThresholds,
    fixed_wing: DubinsFixedWing,
    /// Samples uniform in time from 0 to duration.
    t: Samples, x: Samples, y: Samples, z: Samples,
    /// Heading, continuous (not wrapped), rad.
    theta: Samples,
}

/// Options of {@link dubinsPath}.
#[derive(Deserialize, Tsify)]
#[serde(deny_unknown_fields)]
pub struct DubinsPathOptions {
    #[tsify(type = "Pose2")]
    start: Pose,
    #[tsify(type = "Pose2")]
    goal: Pose,
    /// Minimum turning radius ρ (m), at least 1e-6.
    radius: f64,
    /// Number of samples, uniform in arc length, 2 … 1e5 (default 200).
    #[serde(default = "default_path_samples")]
    samples: usize,
}

fn default_path_samples() -> usize {
    200
}

/// Options of {@link dubinsAirplane}. Lengths m, speeds m/s, angles rad.
#[derive(Deserialize, Tsify)]
#[serde(rename_all = "camelCase", deny_unknown_fields)]
pub struct DubinsAirplaneOptions {
    #[tsify(type = "Pose3")]
    start: dubins::Pose3,
    #[tsify(type = "Pose3")]
    goal: dubins::Pose3,
    /// Minimum horizontal turning radius ρ (m), at least 1e-6.
    radius: f64,
    /// Horizontal speed v (m/s), > 0.
    speed: f64,
    /// Maximum climb rate w⁺ (m/s), > 0.
    climb_rate: f64,
    /// Maximum sink rate w⁻ (m/s, positive), > 0; defaults to `climbRate`.
    #[tsify(optional)]
    sink_rate: Option<f64>,
    /// High altitude: "single" (the paper: one circle of radius (h − Δ)/2π, default) or "owen"
    /// (Owen–Beard–McLain: k = ⌊(h − Δ)/2πρ⌋ turns at an adjusted radius in [ρ, 2ρ)).
    #[serde(default)]
    #[tsify(type = "\"single\" | \"owen\"")]
    helix: HelixStyle,
    /// Medium altitude: "smoothest" (the exact path with the smallest ∫κ² ds, default) or
    /// "first" (the first exact path found; equally fast, cheaper).
    #[serde(default)]
    #[tsify(type = "\"smoothest\" | \"first\"")]
    medium: MediumMode,
    /// Medium altitude: prefer this family (a previous result's `family`, e.g. "F1-L") when it
    /// has an exact path, so a dragged path does not flip between equally fast shapes.
    #[tsify(optional, type = "string | null")]
    prefer: Option<String>,
    /// With `prefer`: the previous result's `familyParameter`; the search starts next to it
    /// (a few dozen length evaluations instead of thousands) and falls back to the full search.
    #[tsify(optional, type = "number | null")]
    warm_start: Option<f64>,
    /// Airspeed V (m/s) of the fixed-wing (Owen) view; defaults to `speed`.
    #[tsify(optional)]
    airspeed: Option<f64>,
    /// Number of samples, uniform in time, 2 … 1e5 (default 400).
    #[serde(default = "default_airplane_samples")]
    samples: usize,
}

fn default_airplane_samples() -> usize {
    400
}

/// The shortest Dubins path (minimum turning radius `radius`) between two planar poses,
/// sampled uniformly in arc length.
///
/// ```js
/// const r = dubinsPath({ start: { x: 0, y: 0, theta: 0 }, goal: { x: 4, y: 4, theta: Math.PI / 2 },
///                        radius: 1 });
/// r.word;     // "LSL"
/// r.length;   // 5.813437 (= π/2 + 3√2: an eighth of a turn, 4.2426 m straight, an eighth)
/// r.segments; // [{ kind: "L", length: 0.7854, radius: 1 }, { kind: "S", length: 4.2426, radius: 0 }, …]
/// r.x.length; // 200 samples
/// ```
/// Throws an `Error` with a readable message on bad input ("radius must be > 0 (got 0)").
#[wasm_bindgen(js_name = dubinsPath, unchecked_return_type = "DubinsPathResult")]
pub fn dubins_path(
    #[wasm_bindgen(unchecked_param_type = "DubinsPathOptions")] options: JsValue,
) -> Result<JsValue, JsValue> {
    let o: DubinsPathOptions = parse(options)?;
    to_js(&path_result(&o)?)
}

fn path_result(o: &DubinsPathOptions) -> Result<DubinsPathResult, crate::Error> {
    check::count("samples", o.samples, 2, MAX_SAMPLES)?;
    let p = dubins::shortest(o.start, o.goal, o.radius)?;
    let words = dubins::all_words(o.start, o.goal, o.radius)?.iter().map(|w| (w.word.as_str(), w.length())).collect();
    let smp = p.sample_uniform(o.samples);
    Ok(DubinsPathResult {
        length: p.length(),
        word: p.word.as_str(),
        segments: segments(&p.segments),
        params: p.params(),
        words,
        s: smp.s.into(), x: smp.x.into(), y: smp.y.into(), theta: smp.theta.into(), kappa: smp.kappa.into(),
    })
}

impl DubinsPathResult {
    /// The fast path's layout (read by `dubinsPath` in js/fast.js): length, word, the three
    /// segments (kind, length, radius), params, the word count and (word, length) pairs, then
    /// s, x, y, theta and kappa, `samples` each.
    fn write_fast(&self, b: &mut Vec<f64>) -> Result<(), crate::Error> {
        b.extend([self.length, fast::label(self.word)?]);
        write_segments(b, &self.segments)?;
        b.extend(self.params);
        b.push(self.words.len() as f64);
        for (w, l) in &self.words {
            b.extend([fast::label(w)?, *l]);
        }
        for v in [&self.s, &self.x, &self.y, &self.theta, &self.kappa] {
            b.extend_from_slice(&v.0);
        }
        Ok(())
    }
}

/// Segments as their count, then (kind, length, radius) each.
fn write_segments(b: &mut Vec<f64>, segs: &[DubinsSegment]) -> Result<(), crate::Error> {
    b.push(segs.len() as f64);
    for s in segs {
        b.extend([fast::label(s.kind)?, s.length, s.radius]);
    }
    Ok(())
}

/// `dubinsPath` with numbers (the JS layer's fast path, src/wasm/fast.rs). Input area: the
/// start and goal poses (x, y, θ), the radius and the sample count (NaN: the default). The
/// result buffer's address, or 0.
#[wasm_bindgen(js_name = dubinsPathFast)]
pub fn dubins_path_fast() -> usize {
    let [sx, sy, st, gx, gy, gt, radius, samples] = fast::input();
    fast::finish(|b| {
        let samples = fast::count(samples, default_path_samples(), 2, MAX_SAMPLES).filter(|_| fast::finite(&[sx, sy, st, gx, gy, gt, radius]));
        let Some(samples) = samples else { return Err(crate::Error::invalid("")) };
        let o = DubinsPathOptions { start: Pose::new(sx, sy, st), goal: Pose::new(gx, gy, gt), radius, samples };
        path_result(&o)?.write_fast(b)
    })
}

/// The core work of one `dubinsPath` call, without the conversions: for `benchCore`.
pub(super) fn path_core(options: JsValue) -> Result<impl FnMut() -> Result<(), crate::Error>, JsValue> {
    let o: DubinsPathOptions = parse(options)?;
    check::count("samples", o.samples, 2, MAX_SAMPLES)?;
    Ok(move || {
        let p = dubins::shortest(o.start, o.goal, o.radius)?;
        std::hint::black_box(dubins::all_words(o.start, o.goal, o.radius)?);
        std::hint::black_box(p.sample_uniform(o.samples));
        Ok(())
    })
}

/// The core work of one `dubinsAirplane` call, without the conversions: for `benchCore`.
pub(super) fn airplane_core(options: JsValue) -> Result<impl FnMut() -> Result<(), crate::Error>, JsValue> {
    let o: DubinsAirplaneOptions = parse(options)?;
    check::count("samples", o.samples, 2, MAX_SAMPLES)?;
    let req = airplane_request(&o)?;
    let airspeed = o.airspeed.unwrap_or(o.speed);
    Ok(move || {
        let p = airplane::plan(&req)?;
        std::hint::black_box(p.fixed_wing(airspeed)?);
        std::hint::black_box(p.sample(o.samples));
        Ok(())
    })
}

fn airplane_request(o: &DubinsAirplaneOptions) -> Result<airplane::Request, crate::Error> {
    let prefer = match o.prefer.as_deref() {
        None | Some("") => None,
        Some(s) => Some(s.parse::<Family>()?),
    };
    Ok(airplane::Request {
        start: o.start,
        goal: o.goal,
        radius: o.radius,
        speed: o.speed,
        climb_rate: o.climb_rate,
        sink_rate: o.sink_rate,
        helix: o.helix,
        medium: o.medium,
        prefer,
        warm_start: o.warm_start,
    })
}

fn method_label(m: &Method) -> (String, Option<String>) {
    match m {
        Method::Shortest => ("shortest".into(), None),
        Method::Prescribed(f) => (f.label(), Some(f.label())),
        Method::HelixSingle => ("helix-single".into(), None),
        Method::HelixOwen => ("helix-owen".into(), None),
        Method::GapWord(w) => (format!("gap-word {w}"), None),
        Method::GapLoop => ("gap-loop".into(), None),
        Method::GapFamily(f) => (format!("gap-family {}", f.label()), None),
    }
}

/// The time-optimal Dubins-airplane path (Chitsaz & LaValle 2007) between two 3-D poses:
/// constant horizontal speed `speed`, minimum turning radius `radius`, climb rate at most
/// `climbRate` (sink rate at most `sinkRate`). The flight time equals the ground length divided
/// by the speed; the altitude changes at a constant rate. Every result is verified by the core
/// before it is returned: goal pose reached, radius and climb within bounds, duration equal to
/// the lower bound max(Δ/v, |Δz|/w) except in the "medium-gap" case (no path of length h
/// exists), where it lies between h/v and (Δ + 2πρ)/v.
///
/// ```js
/// const r = dubinsAirplane({
///   start: { x: 0, y: 0, z: 0, theta: 0 }, goal: { x: 400, y: 0, z: 300, theta: 0 },
///   radius: 100, speed: 20, climbRate: 2, helix: "owen",
/// });
/// r.regime;      // "high": h = 300·20/2 = 3000 m ≥ Δ + 2πρ = 1028 m
/// r.duration;    // 150 s (= h / v: the altitude change at the full climb rate)
/// r.helixTurns;  // 4, at radius r.helixRadius = 103.45 m, then 400 m straight
/// r.thresholds;  // { climbLow: 40, climbHigh: 102.83, … }: low below 40 m, high above 102.83 m
/// r.z[r.z.length - 1]; // 300
/// ```
/// Throws an `Error` with a readable message on bad input ("climb rate must be > 0 (got 0)",
/// "options.helix: unknown variant `twice`, expected `single` or `owen`").
#[wasm_bindgen(js_name = dubinsAirplane, unchecked_return_type = "DubinsAirplaneResult")]
pub fn dubins_airplane(
    #[wasm_bindgen(unchecked_param_type = "DubinsAirplaneOptions")] options: JsValue,
) -> Result<JsValue, JsValue> {
    let o: DubinsAirplaneOptions = parse(options)?;
    to_js(&airplane_result(&o)?)
}

fn airplane_result(o: &DubinsAirplaneOptions) -> Result<DubinsAirplaneResult, crate::Error> {
    check::count("samples", o.samples, 2, MAX_SAMPLES)?;
    let req = airplane_request(o)?;
    let p = airplane::plan(&req)?;
    let airspeed = o.airspeed.unwrap_or(o.speed);
    let fw = p.fixed_wing(airspeed)?;
    let w = req.rate_limit();
    let dz = req.goal.z - req.start.z;
    let sink = req.sink_rate.unwrap_or(req.climb_rate);
    let (delta, rho, v) = (p.shortest_length, req.radius, req.speed);
    let (method, family) = method_label(&p.method);
    let smp = p.sample(o.samples);
    Ok(DubinsAirplaneResult {
        duration: p.duration,
        ground_length: p.ground_length,
        regime: p.regime.as_str(),
        climb: p.climb,
        saturated: dz != 0.0 && p.climb.abs() >= w * (1.0 - 1e-9),
        rate_limit: w,
        flight_path_angle: p.flight_path_angle,
        segments: segments(&p.segments),
        helix_turns: p.helix_turns,
        helix_radius: p.helix_radius,
        gap: p.gap.map(|g| DubinsGap { l_max: g.l_max, l2: g.l2 }),
        method,
        family,
        family_parameter: p.family_parameter,
        shortest_length: delta,
        shortest_word: p.shortest_word.as_str(),
        required_length: p.required_length,
        lower_bound: (delta / v).max(dz.abs() / w),
        bending: p.bending,
        thresholds: DubinsThresholds {
            climb_low: delta * req.climb_rate / v,
            climb_high: (delta + TAU * rho) * req.climb_rate / v,
            sink_low: delta * sink / v,
            sink_high: (delta + TAU * rho) * sink / v,
        },
        fixed_wing: DubinsFixedWing {
            airspeed,
            length3d: fw.length_3d,
            duration: fw.duration,
            flight_path_angle: fw.flight_path_angle,
        },
        t: smp.trajectory.t.into(), x: smp.trajectory.x.into(), y: smp.trajectory.y.into(), z: smp.z.into(),
        theta: smp.trajectory.theta.into(),
    })
}

impl DubinsAirplaneResult {
    /// The fast path's layout (read by `dubinsAirplane` in js/fast.js), the fields in their
    /// order: numbers as they are, booleans 0/1, labels as ids, options as `[0]` or `[1, v]`,
    /// segments as in [`write_segments`], the gap as `[0]` or `[1, lMax, l2]`, then t, x, y, z
    /// and theta, `samples` each.
    fn write_fast(&self, b: &mut Vec<f64>) -> Result<(), crate::Error> {
        b.extend([self.duration, self.ground_length, fast::label(self.regime)?, self.climb]);
        b.extend([f64::from(u8::from(self.saturated)), self.rate_limit, self.flight_path_angle]);
        write_segments(b, &self.segments)?;
        b.push(f64::from(self.helix_turns));
        fast::push_opt(b, self.helix_radius);
        match &self.gap {
            Some(g) => b.extend([1.0, g.l_max, g.l2]),
            None => b.push(0.0),
        }
        b.push(fast::label(&self.method)?);
        fast::push_opt(b, self.family.as_deref().map(fast::label).transpose()?);
        fast::push_opt(b, self.family_parameter);
        b.extend([self.shortest_length, fast::label(self.shortest_word)?, self.required_length, self.lower_bound, self.bending]);
        let t = &self.thresholds;
        b.extend([t.climb_low, t.climb_high, t.sink_low, t.sink_high]);
        let f = &self.fixed_wing;
        b.extend([f.airspeed, f.length3d, f.duration, f.flight_path_angle]);
        for v in [&self.t, &self.x, &self.y, &self.z, &self.theta] {
            b.extend_from_slice(&v.0);
        }
        Ok(())
    }
}

/// `dubinsAirplane` with numbers (the JS layer's fast path, src/wasm/fast.rs). Input area:
/// the poses (x, y, z, θ), radius, speed, climb rate, sink rate (NaN: not given), helix
/// (0 "single", 1 "owen"), medium (0 "smoothest", 1 "first"), prefer (the label id of an
/// earlier result's family, NaN: none), warm start, airspeed (NaN: not given) and the sample
/// count (NaN: the default). The result buffer's address, or 0.
#[wasm_bindgen(js_name = dubinsAirplaneFast)]
pub fn dubins_airplane_fast() -> usize {
    let [sx, sy, sz, st, gx, gy, gz, gt, radius, speed, climb_rate, sink_rate, helix, medium, prefer, warm_start, airspeed, samples] =
        fast::input();
    fast::finish(|b| {
        let given = [sx, sy, sz, st, gx, gy, gz, gt, radius, speed, climb_rate];
        let optional = [sink_rate, warm_start, airspeed].iter().all(|v| v.is_nan() || v.is_finite());
        let samples = fast::count(samples, default_airplane_samples(), 2, MAX_SAMPLES).filter(|_| fast::finite(&given) && optional);
        let prefer = match fast::opt(prefer) {
            None => Some(None),
            Some(id) => super::tape::label_text(id).map(Some),
        };
        let (Some(samples), Some(prefer)) = (samples, prefer) else { return Err(crate::Error::invalid("")) };
        let helix = match helix {
            0.0 => HelixStyle::Single,
            1.0 => HelixStyle::Owen,
            _ => return Err(crate::Error::invalid("")),
        };
        let medium = match medium {
            0.0 => MediumMode::Smoothest,
            1.0 => MediumMode::First,
            _ => return Err(crate::Error::invalid("")),
        };
        let o = DubinsAirplaneOptions {
            start: dubins::Pose3 { x: sx, y: sy, z: sz, theta: st },
            goal: dubins::Pose3 { x: gx, y: gy, z: gz, theta: gt },
            radius, speed, climb_rate, sink_rate: fast::opt(sink_rate), helix, medium, prefer,
            warm_start: fast::opt(warm_start), airspeed: fast::opt(airspeed), samples,
        };
        airplane_result(&o)?.write_fast(b)
    })
}
