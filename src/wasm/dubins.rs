//! `dubinsPath`, `dubinsAirplane`.

use super::{js_error, parse, Obj};
use crate::dubins::{
    self, plan_airplane, AirplanePath, AirplaneRequest, Family, HelixStyle, MediumMode, Method,
    Pose3, Segment,
};
use crate::error::check;
use crate::geometry::Pose;
use crate::path::Path;
use js_sys::Array;
use serde::Deserialize;
use tsify::Tsify;
use std::f64::consts::TAU;
use wasm_bindgen::prelude::*;
use wasm_bindgen::intern;

#[wasm_bindgen(typescript_custom_section)]
const TS: &'static str = r#"
/** A planar pose: position (m) and heading θ (rad, counter-clockwise from +x). */
export interface Pose2 { x: number; y: number; theta: number; }
/** A 3-D pose: position (m, z up) and heading θ (rad, counter-clockwise from +x). */
export interface Pose3 { x: number; y: number; z: number; theta: number; }
/** One piece of a horizontal path. `length` is horizontal (m); `radius` is the turning radius
 *  (m, 0 for a straight). A helix is one arc whose length spans all its full turns. */
export interface DubinsSegment { kind: "L" | "S" | "R"; length: number; radius: number; }
/** The shortest Dubins path, sampled uniformly in arc length. */
export interface DubinsPathResult {
  /** Length (m). */
  length: number;
  /** The word: "LSL" | "RSR" | "LSR" | "RSL" | "RLR" | "LRL". */
  word: string;
  /** The three segments (some may have length 0). */
  segments: DubinsSegment[];
  /** The word parameters (t, p, q) in units of ρ (arcs in rad). */
  params: [number, number, number];
  /** Lengths of every feasible word (m), keyed by word; the shortest is `length`. */
  words: Record<string, number>;
  /** Arc length at each sample (m). */
  s: Float64Array;
  x: Float64Array; y: Float64Array;
  /** Heading, continuous (not wrapped), rad. */
  theta: Float64Array;
  /** Signed curvature (1/m): ±1/ρ on arcs, 0 on the straight. */
  kappa: Float64Array;
}
/** A time-optimal Dubins-airplane path: constant horizontal speed, constant climb rate. */
export interface DubinsAirplaneResult {
  /** Flight time (s) = groundLength / speed. */
  duration: number;
  /** Length of the horizontal projection (m) = Σ segment lengths. */
  groundLength: number;
  /** "low" (h ≤ Δ), "medium" (a path of length h exists), "medium-gap" (none does: the path is
   *  longer than h, the climb is not saturated) or "high" (h ≥ Δ + 2πρ: helix). */
  regime: "low" | "medium" | "medium-gap" | "high";
  /** The constant climb rate ż (m/s, negative when descending); |climb| ≤ the rate limit. */
  climb: number;
  /** True when |climb| equals the rate limit (medium and high). */
  saturated: boolean;
  /** The rate limit that applies (climbRate when climbing, sinkRate when descending), m/s. */
  rateLimit: number;
  /** The constant flight-path angle atan(Δz / groundLength), rad. */
  flightPathAngle: number;
  segments: DubinsSegment[];
  /** Full helix turns (0 unless high). */
  helixTurns: number;
  /** Helix radius (m), or null. */
  helixRadius: number | null;
  /** In "medium-gap" only: no planar path has a length in (lMax, l2) (m); the path flies l2. */
  gap?: { lMax: number; l2: number };
  /** How the horizontal path was built: "shortest", "F1-L" … "F4-RLR-", "helix-single",
   *  "helix-owen", "gap-word LSR", "gap-loop", "gap-family F3", … */
  method: string;
  /** The prescribed-length family ("F1-L", …) in the medium case (pass it back as `prefer`). */
  family: string | null;
  /** The family parameter of the medium path (φ rad for F1/F2, R/ρ for F3, r for F4), or null;
   *  pass it back as `warmStart` together with `prefer: family`. */
  familyParameter: number | null;
  /** Δ: the shortest planar Dubins length (m), and its word. */
  shortestLength: number; shortestWord: string;
  /** h = |Δz|·v/w: the horizontal length needed at the rate limit (m). */
  requiredLength: number;
  /** max(Δ/v, |Δz|/w): no path is faster (s). Equal to `duration` except in a gap. */
  lowerBound: number;
  /** ∫κ² ds of the horizontal path (1/m). */
  bending: number;
  /** Altitude changes (m, magnitudes) bounding the regimes for these planar poses: low up to
   *  Δ·w/v, high from (Δ + 2πρ)·w/v, medium between; for climbing (w⁺) and sinking (w⁻). */
  thresholds: { climbLow: number; climbHigh: number; sinkLow: number; sinkHigh: number };
  /** The same path in the Owen–Beard–McLain constant-airspeed model (spec §1.3). */
  fixedWing: { airspeed: number; length3d: number; duration: number; flightPathAngle: number };
  /** Samples uniform in time from 0 to duration. */
  t: Float64Array; x: Float64Array; y: Float64Array; z: Float64Array;
  /** Heading, continuous (not wrapped), rad. */
  theta: Float64Array;
}
"#;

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
    #[tsify(optional)]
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
    start: Pose3,
    #[tsify(type = "Pose3")]
    goal: Pose3,
    /// Minimum horizontal turning radius ρ (m), at least 1e-6.
    radius: f64,
    /// Horizontal speed v (m/s), > 0.
    speed: f64,
    /// Maximum climb rate w⁺ (m/s), > 0.
    climb_rate: f64,
    /// Maximum sink rate w⁻ (m/s, positive), > 0; defaults to `climbRate`.
    #[serde(default)]
    #[tsify(optional)]
    sink_rate: Option<f64>,
    /// High altitude: "single" (the paper: one circle of radius (h − Δ)/2π, default) or "owen"
    /// (Owen–Beard–McLain: k = ⌊(h − Δ)/2πρ⌋ turns at an adjusted radius in [ρ, 2ρ)).
    #[serde(default)]
    #[tsify(optional, type = "\"single\" | \"owen\"")]
    helix: HelixStyle,
    /// Medium altitude: "smoothest" (the exact path with the smallest ∫κ² ds, default) or
    /// "first" (the first exact path found; equally fast, cheaper).
    #[serde(default)]
    #[tsify(optional, type = "\"smoothest\" | \"first\"")]
    medium: MediumMode,
    /// Medium altitude: prefer this family (a previous result's `family`, e.g. "F1-L") when it
    /// has an exact path, so a dragged path does not flip between equally fast shapes.
    #[serde(default)]
    #[tsify(optional, type = "string | null")]
    prefer: Option<String>,
    /// With `prefer`: the previous result's `familyParameter`; the search starts next to it
    /// (a few dozen length evaluations instead of thousands) and falls back to the full search.
    #[serde(default)]
    #[tsify(optional, type = "number | null")]
    warm_start: Option<f64>,
    /// Airspeed V (m/s) of the fixed-wing (Owen) view; defaults to `speed`.
    #[serde(default)]
    #[tsify(optional)]
    airspeed: Option<f64>,
    /// Number of samples, uniform in time, 2 … 1e5 (default 400).
    #[serde(default = "default_airplane_samples")]
    #[tsify(optional)]
    samples: usize,
}

fn default_airplane_samples() -> usize {
    400
}

use dubins::MAX_SAMPLES;

fn segments_js(segs: &[Segment]) -> JsValue {
    let arr: Array = segs
        .iter()
        .map(|s| Obj::new().str("kind", intern(s.kind.as_str())).num("length", s.length).num("radius", s.radius).build())
        .collect();
    arr.into()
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
    check::count("samples", o.samples, 2, MAX_SAMPLES).map_err(|e| js_error(&e))?;
    let p = dubins::shortest(o.start, o.goal, o.radius).map_err(|e| js_error(&e))?;
    let all = dubins::all_words(o.start, o.goal, o.radius).map_err(|e| js_error(&e))?;
    let mut words = Obj::new();
    for w in &all {
        words = words.num(w.word.as_str(), w.length());
    }
    let samples = p.sample_uniform(o.samples);
    let params = p.params();
    let params: Array = params.iter().map(|&v| JsValue::from_f64(v)).collect();
    Ok(Obj::new()
        .num("length", p.length())
        .str("word", p.word.as_str())
        .val("segments", &segments_js(&p.segments))
        .val("params", &params.into())
        .obj("words", words)
        .f64s("s", &samples.s)
        .f64s("x", &samples.x)
        .f64s("y", &samples.y)
        .f64s("theta", &samples.theta)
        .f64s("kappa", &samples.kappa)
        .build())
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
        let p = plan_airplane(&req)?;
        std::hint::black_box(p.fixed_wing(airspeed)?);
        std::hint::black_box(p.sample(o.samples));
        Ok(())
    })
}

fn airplane_request(o: &DubinsAirplaneOptions) -> Result<AirplaneRequest, crate::Error> {
    let prefer = match o.prefer.as_deref() {
        None | Some("") => None,
        Some(s) => Some(s.parse::<Family>()?),
    };
    Ok(AirplaneRequest {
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
    check::count("samples", o.samples, 2, MAX_SAMPLES)?;
    let req = airplane_request(&o)?;
    let p = plan_airplane(&req)?;
    let airspeed = o.airspeed.unwrap_or(o.speed);
    let fw = p.fixed_wing(airspeed).map_err(|e| js_error(&e))?;
    Ok(airplane_result(&req, &p, airspeed, fw, o.samples))
}

fn airplane_result(
    req: &AirplaneRequest,
    p: &AirplanePath,
    airspeed: f64,
    fw: dubins::FixedWingView,
    samples: usize,
) -> JsValue {
    let w = req.rate_limit();
    let dz = req.goal.z - req.start.z;
    let sink = req.sink_rate.unwrap_or(req.climb_rate);
    let (delta, rho, v) = (p.shortest_length, req.radius, req.speed);
    let thresholds = Obj::new()
        .num("climbLow", delta * req.climb_rate / v)
        .num("climbHigh", (delta + TAU * rho) * req.climb_rate / v)
        .num("sinkLow", delta * sink / v)
        .num("sinkHigh", (delta + TAU * rho) * sink / v);
    let (method, family) = method_label(&p.method);
    let s = p.sample(samples);
    let mut out = Obj::new()
        .num("duration", p.duration)
        .num("groundLength", p.ground_length)
        .str("regime", intern(p.regime.as_str()))
        .num("climb", p.climb)
        .bool("saturated", dz != 0.0 && p.climb.abs() >= w * (1.0 - 1e-9))
        .num("rateLimit", w)
        .num("flightPathAngle", p.flight_path_angle)
        .val("segments", &segments_js(&p.segments))
        .num("helixTurns", f64::from(p.helix_turns))
        .val("helixRadius", &p.helix_radius.map_or(JsValue::NULL, JsValue::from_f64))
        .str("method", &method)
        .val("family", &family.map_or(JsValue::NULL, |f| JsValue::from_str(&f)))
        .val("familyParameter", &p.family_parameter.map_or(JsValue::NULL, JsValue::from_f64))
        .num("shortestLength", delta)
        .str("shortestWord", p.shortest_word.as_str())
        .num("requiredLength", p.required_length)
        .num("lowerBound", (delta / v).max(dz.abs() / w))
        .num("bending", p.bending)
        .obj("thresholds", thresholds)
        .obj(
            "fixedWing",
            Obj::new()
                .num("airspeed", airspeed)
                .num("length3d", fw.length_3d)
                .num("duration", fw.duration)
                .num("flightPathAngle", fw.flight_path_angle),
        );
    if let Some(g) = p.gap {
        out = out.obj("gap", Obj::new().num("lMax", g.l_max).num("l2", g.l2));
    }
    out.f64s("t", &s.t).f64s("x", &s.x).f64s("y", &s.y).f64s("z", &s.z).f64s("theta", &s.theta).build()
}
