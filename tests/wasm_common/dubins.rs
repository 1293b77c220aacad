//! `dubinsPath` / `dubinsAirplane` from JS objects: the numbers equal the native core's (and
//! the spec's regression targets), bad input throws a readable `Error`, and the module keeps
//! working afterwards.

use super::{arr, get, js, message, num};
use js_sys::{Array, Reflect};
use kinolab::dubins::{airplane, shortest, HelixStyle, Pose3};
use kinolab::geometry::Pose;
use kinolab::wasm;
use std::f64::consts::{PI, TAU};
use wasm_bindgen::JsValue;
use wasm_bindgen_test::wasm_bindgen_test;

#[track_caller]
fn close(got: f64, want: f64, tol: f64) {
    assert!((got - want).abs() <= tol * want.abs().max(1.0), "got {got:e}, want {want:e}");
}

fn text(obj: &JsValue, key: &str) -> String {
    get(obj, key).as_string().unwrap_or_default()
}

/// The segments as (kind, length, radius).
fn segments(obj: &JsValue) -> Vec<(String, f64, f64)> {
    Array::from(&get(obj, "segments"))
        .iter()
        .map(|s| (text(&s, "kind"), num(&s, "length"), num(&s, "radius")))
        .collect()
}

fn airplane(goal: (f64, f64, f64, f64), extra: &str) -> JsValue {
    let json = format!(
        r#"{{"start":{{"x":0,"y":0,"z":0,"theta":0}},"goal":{{"x":{},"y":{},"z":{},"theta":{}}},
            "radius":1,"speed":1,"climbRate":1{extra}}}"#,
        goal.0, goal.1, goal.2, goal.3
    );
    wasm::dubins_airplane(js(&json)).expect("valid options")
}

#[wasm_bindgen_test]
fn dubins_path_matches_native_numbers() {
    let r = wasm::dubins_path(js(
        r#"{"start":{"x":0,"y":0,"theta":0},"goal":{"x":4,"y":4,"theta":1.5707963267948966},"radius":1,"samples":51}"#,
    ))
    .expect("valid options");
    // spec §4.2 case 1: Δ = π/2 + 3√2 (LSL π/4, 3√2, π/4)
    let native = shortest(Pose::new(0.0, 0.0, 0.0), Pose::new(4.0, 4.0, PI / 2.0), 1.0).unwrap();
    assert_eq!(num(&r, "length"), native.length());
    close(num(&r, "length"), PI / 2.0 + 3.0 * 2f64.sqrt(), 1e-14);
    assert_eq!(text(&r, "word"), "LSL");
    let segs = segments(&r);
    assert_eq!(segs.len(), 3);
    assert_eq!((segs[0].0.as_str(), segs[1].0.as_str(), segs[2].0.as_str()), ("L", "S", "L"));
    close(segs[0].1, PI / 4.0, 1e-14);
    close(segs[1].1, 18f64.sqrt(), 1e-14);
    assert_eq!((segs[0].2, segs[1].2), (1.0, 0.0));
    // all feasible words: LSL is the minimum; the others are longer
    let words = get(&r, "words");
    close(num(&words, "LSL"), num(&r, "length"), 0.0);
    for w in ["RSR", "LSR", "RSL"] {
        assert!(num(&words, w) > num(&r, "length"), "{w}");
    }
    // samples from the start pose to the goal pose, curvature ±1/ρ on arcs
    let (s, x, y, th, k) = (arr(&r, "s"), arr(&r, "x"), arr(&r, "y"), arr(&r, "theta"), arr(&r, "kappa"));
    for v in [&s, &x, &y, &th, &k] {
        assert_eq!(v.len(), 51);
    }
    assert_eq!((x[0], y[0], th[0]), (0.0, 0.0, 0.0));
    close(x[50], 4.0, 1e-12);
    close(y[50], 4.0, 1e-12);
    close(th[50], PI / 2.0, 1e-12);
    close(s[50], num(&r, "length"), 1e-14);
    assert_eq!((k[0], k[25]), (1.0, 0.0));
    let p = native.point_at_s(s[10]);
    close(x[10], p.0, 1e-14);
    close(y[10], p.1, 1e-14);
}

trait PointAt {
    fn point_at_s(&self, s: f64) -> (f64, f64);
}
impl PointAt for kinolab::dubins::DubinsPath {
    fn point_at_s(&self, s: f64) -> (f64, f64) {
        let p = kinolab::path::Path::point_at(self, s);
        (p.x, p.y)
    }
}

#[wasm_bindgen_test]
fn airplane_regimes_match_native_numbers() {
    let delta = PI / 2.0 + 3.0 * 2f64.sqrt();
    // spec §4.2 case 1, low: the shortest path at climb 3/Δ
    let r = airplane((4.0, 4.0, 3.0, PI / 2.0), "");
    assert_eq!(text(&r, "regime"), "low");
    close(num(&r, "duration"), delta, 1e-14);
    close(num(&r, "climb"), 3.0 / delta, 1e-14);
    assert_eq!(get(&r, "saturated").as_bool(), Some(false));
    assert_eq!(num(&r, "helixTurns"), 0.0);
    assert!(get(&r, "gap").is_undefined());
    let th = get(&r, "thresholds");
    close(num(&th, "climbLow"), delta, 1e-14);
    close(num(&th, "climbHigh"), delta + TAU, 1e-14);
    // case 2, medium: exactly h = 7, saturated climb, a family path (pass it back as prefer)
    let r = airplane((4.0, 4.0, 7.0, PI / 2.0), "");
    assert_eq!(text(&r, "regime"), "medium");
    close(num(&r, "duration"), 7.0, 1e-9);
    close(num(&r, "groundLength"), 7.0, 1e-9);
    assert_eq!(get(&r, "saturated").as_bool(), Some(true));
    assert!(text(&r, "family").starts_with("F4"), "{}", text(&r, "family"));
    let p = airplane((4.0, 4.0, 7.0, PI / 2.0), r#","prefer":"F1-L""#);
    assert_eq!(text(&p, "family"), "F1-L");
    close(num(&p, "bending"), 5.7159, 1e-4);
    close(num(&p, "duration"), 7.0, 1e-9);
    // spec §4.2 case 2, first found: F1-L with φ = 2.0852; a warm-started drag step keeps it
    close(num(&p, "familyParameter"), 2.0852, 1e-4);
    let extra = format!(r#","prefer":"F1-L","warmStart":{}"#, num(&p, "familyParameter"));
    let w = airplane((4.0, 4.0, 7.05, PI / 2.0), &extra);
    assert_eq!(text(&w, "family"), "F1-L");
    close(num(&w, "duration"), 7.05, 1e-9);
    assert!((num(&w, "familyParameter") - 2.0852).abs() < 0.05);
    let low = airplane((4.0, 4.0, 3.0, PI / 2.0), "");
    assert!(get(&low, "family").is_null() && get(&low, "familyParameter").is_null());
    // case 13, medium-gap: S = [2, 2π/3] ∪ [2 + 2π, ∞): fly L₂ = 2 + 2π at a reduced climb
    let r = airplane((2.0, 0.0, 3.0, 0.0), "");
    assert_eq!(text(&r, "regime"), "medium-gap");
    let gap = get(&r, "gap");
    close(num(&gap, "lMax"), TAU / 3.0, 1e-12);
    close(num(&gap, "l2"), 2.0 + TAU, 1e-12);
    close(num(&r, "duration"), 2.0 + TAU, 1e-12);
    close(num(&r, "lowerBound"), 3.0, 1e-14);
    close(num(&r, "climb"), 0.362180, 1e-6);
    assert_eq!(text(&r, "method"), "gap-loop");
    // case 7, high: paper r = 4.115493 (one turn), Owen k = 4 at R = 1.027619
    let r = airplane((0.0, 3.0, 30.0, PI), "");
    assert_eq!((text(&r, "regime").as_str(), num(&r, "helixTurns")), ("high", 1.0));
    close(num(&r, "helixRadius"), 4.115493, 1e-6);
    close(num(&r, "duration"), 30.0, 1e-12);
    let r = airplane((0.0, 3.0, 30.0, PI), r#","helix":"owen""#);
    assert_eq!((text(&r, "method").as_str(), num(&r, "helixTurns")), ("helix-owen", 4.0));
    close(num(&r, "helixRadius"), 1.027619, 1e-6);
    let segs = segments(&r);
    close(segs[0].1, 4.0 * TAU * 1.027619, 1e-6);
    close(segs.iter().map(|s| s.1).sum::<f64>(), 30.0, 1e-12);
    // The samples end at the goal; the fixed-wing view is √(Lh² + Δz²)/V.
    let (t, x, y, z, th) = (arr(&r, "t"), arr(&r, "x"), arr(&r, "y"), arr(&r, "z"), arr(&r, "theta"));
    assert_eq!(t.len(), 400);
    close(t[399], 30.0, 1e-14);
    close(x[399], 0.0, 1e-9);
    close(y[399], 3.0, 1e-9);
    close(z[399], 30.0, 1e-12);
    close(th[399].rem_euclid(TAU), PI, 1e-9);
    let fw = get(&r, "fixedWing");
    close(num(&fw, "length3d"), 30f64.hypot(30.0), 1e-14);
    close(num(&fw, "duration"), 30f64.hypot(30.0), 1e-14);
}

#[wasm_bindgen_test]
fn airplane_equals_the_core_beard_case_5() {
    // spec §4.4 case 5 (NED → x = n, y = −e, z = −d, θ = −χ): ρ = 40 m, s_max = tan 10°,
    // v = 15 m/s, sink rate different from the climb rate, airspeed 16 m/s for the Owen view.
    let w = 15.0 * 10f64.to_radians().tan();
    let opts = js(&format!(
        r#"{{"start":{{"x":0,"y":0,"z":100,"theta":0}},"goal":{{"x":0,"y":-200,"z":250,"theta":{}}},
            "radius":40,"speed":15,"climbRate":{w},"sinkRate":0.5,"helix":"owen","airspeed":16,"samples":7}}"#,
        -270f64.to_radians()
    ));
    let r = wasm::dubins_airplane(opts).expect("valid options");
    let mut q = airplane::Request::new(
        Pose3::new(0.0, 0.0, 100.0, 0.0),
        Pose3::new(0.0, -200.0, 250.0, -270f64.to_radians()),
        40.0,
        15.0,
        w,
    );
    q.sink_rate = Some(0.5);
    q.helix = HelixStyle::Owen;
    let p = airplane::plan(&q).unwrap();
    assert_eq!(num(&r, "duration"), p.duration);
    assert_eq!(num(&r, "groundLength"), p.ground_length);
    assert_eq!(num(&r, "climb"), p.climb);
    assert_eq!(num(&r, "rateLimit"), w);
    close(num(&r, "shortestLength"), 353.420, 1e-6);
    assert_eq!(text(&r, "shortestWord"), "RSR");
    close(num(&r, "groundLength"), 850.692, 1e-6);
    assert_eq!(num(&r, "helixTurns"), 1.0);
    close(num(&r, "helixRadius"), 63.683, 1e-5);
    let segs = segments(&r);
    assert_eq!(segs.len(), p.segments.len());
    for (a, b) in segs.iter().zip(&p.segments) {
        assert_eq!((a.0.as_str(), a.1, a.2), (b.kind.as_str(), b.length, b.radius));
    }
    let s = p.sample(7);
    assert_eq!(arr(&r, "t"), s.trajectory.t);
    assert_eq!(arr(&r, "x"), s.trajectory.x);
    assert_eq!(arr(&r, "z"), s.z);
    assert_eq!(arr(&r, "theta"), s.trajectory.theta);
    let fw = p.fixed_wing(16.0).unwrap();
    let jfw = get(&r, "fixedWing");
    assert_eq!(num(&jfw, "duration"), fw.duration);
    assert_eq!(num(&jfw, "airspeed"), 16.0);
    // sink thresholds use the sink rate
    let th = get(&r, "thresholds");
    close(num(&th, "sinkLow"), 353.420 * 0.5 / 15.0, 1e-6);
    close(num(&th, "climbHigh"), (353.420 + TAU * 40.0) * w / 15.0, 1e-6);
}

#[wasm_bindgen_test]
fn dubins_bad_input_throws_and_the_module_keeps_working() {
    let planar = |extra: &str| format!(r#"{{"start":{{"x":0,"y":0,"theta":0}},"goal":{{"x":3,"y":1,"theta":0}}{extra}}}"#);
    let path_cases: &[(String, &str)] = &[
        (planar(r#","radius":0"#), "radius must be > 0 (got 0)"),
        (planar(r#","radius":-2"#), "radius must be > 0 (got -2)"),
        (planar(""), "options: missing field `radius`"),
        (planar(r#","radius":1,"samples":1"#), "samples must be between 2 and 100000 (got 1)"),
        (planar(r#","radius":1,"radias":1"#), "options: unknown field `radias`"),
        (planar(r#","radius":"big""#), "options.radius: expected a finite number, got a string"),
        (r#"{"start":{"x":0,"y":0,"z":0,"theta":0},"goal":{"x":3,"y":1,"theta":0},"radius":1}"#.into(), "options.start: unknown field `z`"),
    ];
    for (json, want) in path_cases {
        let msg = message(wasm::dubins_path(js(json)).expect_err(json));
        assert!(msg.contains(want), "{json}: {msg:?} should contain {want:?}");
    }
    let air = |extra: &str| {
        format!(r#"{{"start":{{"x":0,"y":0,"z":0,"theta":0}},"goal":{{"x":3,"y":1,"z":5,"theta":0}},"radius":1{extra}}}"#)
    };
    let air_cases: &[(String, &str)] = &[
        (air(r#","speed":1,"climbRate":0"#), "climb rate must be > 0 (got 0)"),
        (air(r#","speed":-1,"climbRate":1"#), "speed must be > 0 (got -1)"),
        (air(r#","speed":1,"climbRate":1,"sinkRate":-3"#), "sink rate must be > 0 (got -3)"),
        (air(r#","speed":1,"climbRate":1,"helix":"twice""#), "options.helix: unknown variant `twice`, expected `single` or `owen`"),
        (air(r#","speed":1,"climbRate":1,"medium":"best""#), "options.medium: unknown variant `best`"),
        (air(r#","speed":1,"climbRate":1,"prefer":"F9""#), "unknown family `F9`"),
        (air(r#","speed":1,"climbRate":1,"airspeed":0"#), "airspeed must be > 0 (got 0)"),
        (air(r#","speed":1,"climbRate":1,"samples":0"#), "samples must be between 2 and 100000 (got 0)"),
        (air(r#","speed":1"#), "options: missing field `climbRate`"),
        (air(r#","speed":1,"climbrate":1"#), "unknown field `climbrate`"),
        (air(r#","speed":1,"climbRate":1e-300"#), "the altitude change of 5 m needs"),
        (air(r#","speed":1e300,"climbRate":1"#), "speed is too large"),
    ];
    for (json, want) in air_cases {
        let err = wasm::dubins_airplane(js(json)).expect_err(json);
        assert_eq!(get(&err, "kind").as_string().as_deref(), Some("invalid-input"), "{json}");
        let msg = message(err);
        assert!(msg.contains(want), "{json}: {msg:?} should contain {want:?}");
    }
    // Non-finite numbers cannot be written in JSON: set them directly.
    let opts = js(&air(r#","speed":1,"climbRate":1"#));
    Reflect::set(&get(&opts, "goal"), &"z".into(), &JsValue::from_f64(f64::NAN)).expect("set");
    assert_eq!(message(wasm::dubins_airplane(opts).expect_err("NaN")), "goal.z must be finite (got NaN)");
    let opts = js(&planar(r#","radius":1"#));
    Reflect::set(&get(&opts, "start"), &"theta".into(), &JsValue::from_f64(f64::INFINITY)).expect("set");
    assert_eq!(message(wasm::dubins_path(opts).expect_err("inf")), "start.theta must be finite (got inf)");
    assert_eq!(message(wasm::dubins_airplane(JsValue::UNDEFINED).expect_err("undefined")), "an options object is required");
    // The module still works.
    let r = airplane((2.0, 0.0, 3.0, 0.0), "");
    assert_eq!(text(&r, "regime"), "medium-gap");
    let r = wasm::dubins_path(js(&planar(r#","radius":1"#))).expect("valid after errors");
    assert!(num(&r, "length") > 0.0);
}
