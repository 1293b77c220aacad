//! The wasm API tests, shared by the Node suite (`wasm_node.rs`) and the headless-Chromium
//! suite (`wasm_browser.rs`). They call the exported bindings with JS objects, exactly as a
//! page does, and compare with the native numbers.

use js_sys::{Float64Array, Reflect, JSON};
use kinolab::wasm;
use wasm_bindgen::{JsCast, JsValue};
use wasm_bindgen_test::wasm_bindgen_test;

mod agv;
mod raceline;
mod tiles;
mod velocity;

fn js(json: &str) -> JsValue {
    JSON::parse(json).expect("test JSON is valid")
}

fn get(obj: &JsValue, key: &str) -> JsValue {
    Reflect::get(obj, &key.into()).expect("property exists")
}

fn num(obj: &JsValue, key: &str) -> f64 {
    get(obj, key).as_f64().unwrap_or(f64::NAN)
}

fn arr(obj: &JsValue, key: &str) -> Vec<f64> {
    get(obj, key).dyn_into::<Float64Array>().expect("a Float64Array").to_vec()
}

fn message(err: JsValue) -> String {
    let e: js_sys::Error = err.dyn_into().expect("an Error object");
    String::from(e.message())
}

const G1: &str = r#"{"start":{"x":1,"y":2,"theta":0.3,"kappa":0.1,"dkappa":-0.05},
  "end":{"x":8,"y":5,"theta":1.2,"kappa":-0.2,"dkappa":0.02},"eta":[6,7,1,-2,3,-4]}"#;

#[track_caller]
fn assert_rel(got: f64, want: f64, tol: f64) {
    assert!((got - want).abs() <= tol * want.abs().max(1.0), "got {got:e}, want {want:e}");
}

#[wasm_bindgen_test]
fn eta3_spline_matches_native_numbers() {
    let r = wasm::eta3_spline(js(G1)).expect("valid options");
    // The spec's regression length (§2.6 G1) and the native run's samples (default 200;
    // `cargo run --release --example eta3_print`, row 100).
    assert_rel(num(&r, "length"), 8.337140595373, 1e-12);
    let (s, x, y, th, k, dk) = (arr(&r, "s"), arr(&r, "x"), arr(&r, "y"), arr(&r, "theta"), arr(&r, "kappa"), arr(&r, "dkappa"));
    for v in [&s, &x, &y, &th, &k, &dk] {
        assert_eq!(v.len(), 200);
    }
    assert_rel(s[100], 4.18951788712209527e0, 1e-13);
    assert_rel(x[100], 5.12210863095681912e0, 1e-13);
    assert_rel(y[100], 2.61788182253784285e0, 1e-13);
    assert_rel(th[100], 8.58125619560946573e-2, 1e-12);
    assert_rel(k[100], 7.50968679815770257e-2, 1e-12);
    assert_rel(dk[100], 9.34866936672879567e-2, 1e-12);
    // From the start pose to the end pose.
    assert_eq!((x[0], y[0]), (1.0, 2.0));
    assert_rel(x[199], 8.0, 1e-14);
    assert_rel(y[199], 5.0, 1e-14);
    assert_rel(th[199], 1.2, 1e-12);
    assert_rel(k[199], -0.2, 1e-12);
    assert_rel(dk[199], 0.02, 1e-11);
    assert!(get(&r, "regular").as_bool().unwrap_or(false));
    assert_eq!(arr(&get(&r, "control"), "x").len(), 8);
}

#[wasm_bindgen_test]
fn defaults_and_sample_count() {
    let r = wasm::eta3_spline(js(r#"{"start":{"x":0,"y":0,"theta":0},"end":{"x":10,"y":0,"theta":0},"eta":[10,10],"samples":11}"#))
        .expect("valid options");
    let x = arr(&r, "x");
    assert_eq!(x.len(), 11);
    for (i, xi) in x.iter().enumerate() {
        assert_rel(*xi, i as f64, 1e-12);
    }
    assert_rel(num(&r, "length"), 10.0, 1e-12);
}

#[wasm_bindgen_test]
fn eta4_spline_returns_ddkappa() {
    let r = wasm::eta4_spline(js(r#"{"start":{"x":1,"y":2,"theta":0.3,"kappa":0.1,"dkappa":-0.05,"ddkappa":0.02},
        "end":{"x":8,"y":5,"theta":1.2,"kappa":-0.2,"dkappa":0.02,"ddkappa":-0.01},"eta":[6,7,1,-2,3,-4,5,-6],"samples":101}"#))
        .expect("valid options");
    assert_rel(num(&r, "length"), 8.505728709107, 1e-11);
    let dd = arr(&r, "ddkappa");
    assert_eq!(dd.len(), 101);
    assert_rel(dd[0], 0.02, 1e-9);
    assert_rel(dd[100], -0.01, 1e-9);
}

#[wasm_bindgen_test]
fn bad_input_throws_an_error_and_the_next_call_still_works() {
    let cases: &[(&str, &str)] = &[
        (r#"{"start":{"x":0,"y":0,"theta":0},"end":{"x":1,"y":0,"theta":0},"eta":[0,1]}"#, "η1 must be > 0 (got 0)"),
        (r#"{"start":{"x":0,"y":0,"theta":0},"end":{"x":1,"y":0,"theta":0},"eta":[1,1,1]}"#, "eta must hold 6 values η1 … η6, or just η1, η2, for an η³ spline (got 3)"),
        (r#"{"start":{"x":0,"y":0},"end":{"x":1,"y":0,"theta":0},"eta":[1,1]}"#, "options.start: missing field `theta`"),
        (r#"{"start":{"x":0,"y":0,"theta":"a"},"end":{"x":1,"y":0,"theta":0},"eta":[1,1]}"#, "options.start.theta: expected a finite number, got a string"),
        (r#"{"start":{"x":0,"y":0,"theta":0,"kapa":1},"end":{"x":1,"y":0,"theta":0},"eta":[1,1]}"#, "unknown field `kapa`"),
        (r#"{"start":{"x":0,"y":0,"theta":0},"end":{"x":1,"y":0,"theta":0},"eta":[1,1],"samples":1}"#, "samples must be between 2 and 100000 (got 1)"),
        (r#"{"start":{"x":0,"y":0,"theta":0},"end":{"x":1,"y":0,"theta":0},"eta":[1e300,1e300]}"#, "too large"),
    ];
    for (json, want) in cases {
        let err = wasm::eta3_spline(js(json)).expect_err(json);
        let msg = message(err);
        assert!(msg.contains(want), "{json}: message {msg:?} should contain {want:?}");
    }
    // Non-finite numbers cannot be written in JSON: set them directly.
    let opts = js(r#"{"start":{"x":0,"y":0,"theta":0},"end":{"x":1,"y":0,"theta":0},"eta":[1,1]}"#);
    Reflect::set(&get(&opts, "end"), &"x".into(), &JsValue::from_f64(f64::NAN)).expect("set");
    assert_eq!(message(wasm::eta3_spline(opts).expect_err("NaN")), "end.x must be finite (got NaN)");
    let err = wasm::eta3_spline(JsValue::UNDEFINED).expect_err("undefined");
    assert_eq!(message(err), "an options object is required");
    let err = wasm::eta3_spline(js(r#"{"start":{"x":0,"y":0,"theta":0},"end":{"x":1,"y":0,"theta":0},"eta":[-1,1]}"#))
        .expect_err("bad eta");
    assert_eq!(get(&err, "kind").as_string().as_deref(), Some("invalid-input"));
    // The module still works.
    let r = wasm::eta3_spline(js(G1)).expect("valid options after errors");
    assert_rel(num(&r, "length"), 8.337140595373, 1e-12);
}
mod dubins;
mod trailer;
mod parking;
mod boundary;
mod tracking;

/// Results are built by one serializer (src/wasm/to_js.rs): samples are `Float64Array`s, flags
/// `Uint8Array`s, optional parts are absent (not `undefined` keys), "no value" is `null`.
#[wasm_bindgen_test]
fn results_are_plain_objects_with_typed_arrays() {
    let has = |o: &JsValue, k: &str| Reflect::has(o, &k.into()).expect("an object");
    let r3 = wasm::eta3_spline(js(G1)).expect("valid");
    assert!(!has(&r3, "ddkappa"), "η³ has no d²κ/ds²");
    assert_eq!(arr(&get(&r3, "control"), "x").len(), 8);
    assert!(get(&r3, "warnings").is_array());
    assert_eq!(get(&r3, "regular").as_bool(), Some(true));
    let r4 = wasm::eta4_spline(js(r#"{"start":{"x":18,"y":3,"theta":2.356,"kappa":-0.25},
      "end":{"x":0,"y":0,"theta":3.141592653589793},"eta":[30.33,17.31],"samples":50}"#))
    .expect("valid");
    assert_eq!(arr(&r4, "ddkappa").len(), 50);
    assert_eq!(arr(&get(&r4, "control"), "y").len(), 10);

    let t = wasm::simulate_tracking(js(r#"{"model":"unicycle","method":"feedforward","period":1,"duration":2,
      "reference":{"kind":"circle","radius":5,"speed":1}}"#))
    .expect("valid");
    assert!(!has(&t, "theta0") && !has(&t, "hitchX"), "trailer-only samples are absent");
    assert!(get(&get(&t, "guards"), "stoppedAt").is_null());
    assert_eq!(get(&get(&t, "bounds"), "iterative").is_null(), get(&get(&t, "bounds"), "convex").is_null());
    assert_eq!(arr(&t, "t").len(), arr(&get(&t, "reference"), "theta").len());
    assert!(num(&t, "steps") >= 400.0);

    let obstacles = r#"{"truck":{"d0":3,"d1":4},"start":{"x":0,"y":0,"theta0":0,"theta1":0},
      "goal":{"x":20,"y":4,"theta0":0,"theta1":0},"samples":60,
      "obstacles":[[[9.5,1.5],[10.5,1.5],[10.5,2.5],[9.5,2.5]]]}"#;
    let free = wasm::plan_trailer(js(r#"{"truck":{"d0":3,"d1":4},"start":{"x":0,"y":0,"theta0":0,"theta1":0},
      "goal":{"x":20,"y":4,"theta0":0,"theta1":0},"samples":60}"#))
    .expect("valid");
    assert!(get(&free, "clearance").is_null() && !has(&free, "hits") && !has(&free, "optimizer"));
    assert_eq!(get(&free, "collides").as_bool(), Some(false));
    let hit = wasm::plan_trailer(js(obstacles)).expect("valid");
    let truck = get(&get(&hit, "hits"), "truck").dyn_into::<js_sys::Uint8Array>().expect("a Uint8Array").to_vec();
    assert_eq!(truck.len(), 60);
    assert!(truck.iter().all(|&b| b <= 1));
    // A flagged sample is an overlap, which the dense check reports too.
    if truck.contains(&1) {
        assert_eq!(get(&hit, "collides").as_bool(), Some(true));
        assert!(num(&get(&hit, "collision"), "obstacle") == 1.0);
    }
    assert!(num(&hit, "clearance").is_finite());
}
