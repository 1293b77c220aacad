//! `raceLine` through the JS boundary: the result's shape, numbers against the native core,
//! the progress callback (and one that throws), bad input, and the module working after errors.

use super::{arr, get, js, message, num};
use js_sys::{Function, Reflect};
use kinolab::raceline::{self, Method, Request};
use kinolab::wasm;
use wasm_bindgen::JsValue;
use wasm_bindgen_test::wasm_bindgen_test;

#[track_caller]
fn near(got: f64, want: f64, tol: f64) {
    assert!((got - want).abs() <= tol, "got {got}, want {want} (tol {tol:e})");
}

const KEYS: [&str; 17] = [
    "time", "lapTimes", "s", "t", "x", "y", "n", "v", "ax", "ay", "delta", "psi", "iterations", "defect", "status", "trackLength", "reason",
];

#[wasm_bindgen_test]
fn min_curvature_matches_the_native_core() {
    let r = wasm::race_line(js(r#"{"track":{"kind":"ellipse"},"method":"min-curvature","ds":2}"#)).expect("valid options");
    let keys: Vec<String> = js_sys::Object::keys(&r.clone().into()).iter().filter_map(|k| k.as_string()).collect();
    assert_eq!(keys, KEYS.iter().map(|k| k.to_string()).collect::<Vec<_>>());
    let native = raceline::plan(&Request { method: Method::MinCurvature, ..Request::default() }).expect("native");
    // The same numbers as the native core (up to the last bits: wasm's libm is not the host's).
    near(num(&r, "time"), native.time, 1e-9);
    near(num(&r, "trackLength"), 453.963, 1e-3);
    let (x, v, t) = (arr(&r, "x"), arr(&r, "v"), arr(&r, "t"));
    assert_eq!(x.len(), native.x.len());
    for (i, xi) in x.iter().enumerate() {
        near(*xi, native.x[i], 1e-8);
        near(v[i], native.v[i], 1e-8);
    }
    near(v[0], 10.0, 0.0);
    near(*t.last().unwrap(), num(&r, "time"), 1e-12);
    assert_eq!(arr(&r, "lapTimes").len(), 1);
    assert_eq!(get(&r, "status").as_string().as_deref(), Some("converged"));
    assert_eq!(num(&r, "iterations"), 1.0);
}

#[wasm_bindgen_test]
fn ocp_point_mass_reports_progress() {
    let opts = js(r#"{"track":{"kind":"ellipse"},"model":"point-mass","ds":4}"#);
    let log = js_sys::Array::new();
    let make = Function::new_with_args("log", "return (p) => { log.push(p.iteration, p.time, p.defect); }");
    let callback = make.call1(&JsValue::NULL, &log).expect("a function");
    Reflect::set(&opts, &"onProgress".into(), &callback).expect("set");
    let r = wasm::race_line(opts).expect("valid options");
    // The native run (tests/raceline.rs, point mass T(4)): 18.062270031 s.
    near(num(&r, "time"), 18.062270031, 1e-6);
    near(num(&r, "time"), 18.059, 0.003 * 18.059);
    let iters = num(&r, "iterations");
    assert_eq!(log.length() as f64, 3.0 * iters);
    assert_eq!(log.get(0).as_f64(), Some(1.0));
    assert_eq!(log.get(log.length() - 3).as_f64(), Some(iters));
    near(log.get(log.length() - 2).as_f64().unwrap(), num(&r, "time"), 1e-12);
    assert!(num(&r, "defect") <= 1e-6);
    assert_eq!(get(&r, "status").as_string().as_deref(), Some("converged"));
}

#[wasm_bindgen_test]
fn a_throwing_progress_callback_stops_the_solve() {
    let opts = js(r#"{"track":{"kind":"ellipse"},"model":"point-mass","ds":4}"#);
    Reflect::set(&opts, &"onProgress".into(), &Function::new_with_args("p", "if (p.iteration >= 2) throw new Error('boom')"))
        .expect("set");
    let err = wasm::race_line(opts).expect_err("throws");
    assert_eq!(message(err), "onProgress threw: boom");
    let opts = js(r#"{"track":{"kind":"ellipse"},"onProgress":5}"#);
    assert_eq!(message(wasm::race_line(opts).expect_err("not a function")), "options.onProgress must be a function");
    // Still working.
    let r = wasm::race_line(js(r#"{"track":{"kind":"ellipse"},"method":"centerline"}"#)).expect("valid");
    assert!(num(&r, "time") > 18.0);
}

#[wasm_bindgen_test]
fn bad_input_throws_clear_errors_and_the_module_keeps_working() {
    let circle = |n: usize, r: f64| -> (String, String) {
        let xs: Vec<String> = (0..n).map(|i| format!("{}", r * (i as f64 * std::f64::consts::TAU / n as f64).cos())).collect();
        let ys: Vec<String> = (0..n).map(|i| format!("{}", r * (i as f64 * std::f64::consts::TAU / n as f64).sin())).collect();
        (xs.join(","), ys.join(","))
    };
    let (cx, cy) = circle(12, 10.0);
    let eight_x: Vec<String> = (0..16).map(|i| format!("{}", 100.0 * (i as f64 * std::f64::consts::TAU / 16.0).sin())).collect();
    let eight_y: Vec<String> = (0..16).map(|i| format!("{}", 50.0 * (2.0 * i as f64 * std::f64::consts::TAU / 16.0).sin())).collect();
    let cases: Vec<(String, &str)> = vec![
        (r#"{"track":{"kind":"centerline","x":[0,1,2,3,4],"y":[0,1,0,1,0],"width":4}}"#.into(), "a centre line needs at least 8 points (got 5)"),
        (
            format!(r#"{{"track":{{"kind":"centerline","x":[{}],"y":[{}],"width":4}},"method":"centerline"}}"#, eight_x.join(","), eight_y.join(",")),
            "the centre line crosses itself",
        ),
        (format!(r#"{{"track":{{"kind":"centerline","x":[{cx}],"y":[{cy}],"width":20}}}}"#), "too tight for the half-width 10 m"),
        (r#"{"track":{"kind":"ellipse","width":-1}}"#.into(), "track.width must be > 0 (got -1)"),
        (r#"{"track":{"kind":"square"}}"#.into(), "unknown variant `square`"),
        (r#"{"track":{"kind":"ellipse"},"method":"fast"}"#.into(), "unknown variant `fast`"),
        (r#"{"track":{"kind":"ellipse"},"laps":9}"#.into(), "laps must be between 1 and 5 (got 9)"),
        (r#"{"track":{"kind":"ellipse"},"model":"point-mass","tyres":"linear"}"#.into(), "tyres apply to the bicycle only"),
        (r#"{"laps":1}"#.into(), "missing field `track`"),
    ];
    for (json, want) in &cases {
        let err = wasm::race_line(js(json)).expect_err(json);
        let msg = message(err);
        assert!(msg.contains(want), "{json}: message {msg:?} should contain {want:?}");
    }
    // NaN cannot be written in JSON: set it directly.
    let (cx8, cy8) = circle(10, 100.0);
    let opts = js(&format!(r#"{{"track":{{"kind":"centerline","x":[{cx8}],"y":[{cy8}],"width":8}},"method":"centerline"}}"#));
    let x = get(&get(&opts, "track"), "x");
    Reflect::set(&x, &JsValue::from(2), &JsValue::from_f64(f64::NAN)).expect("set");
    let err = wasm::race_line(opts).expect_err("NaN");
    assert_eq!(get(&err, "kind").as_string().as_deref(), Some("invalid-input"));
    assert_eq!(message(err), "track.x[2] must be finite (got NaN)");
    let opts = js(r#"{"track":{"kind":"ellipse"},"method":"centerline"}"#);
    Reflect::set(&opts, &"v0".into(), &JsValue::from_f64(f64::NAN)).expect("set");
    assert_eq!(message(wasm::race_line(opts).expect_err("NaN v0")), "v0 must be finite (got NaN)");
    assert_eq!(message(wasm::race_line(JsValue::UNDEFINED).expect_err("undefined")), "an options object is required");
    // A valid centre line through points works after all that.
    let r = wasm::race_line(js(&format!(r#"{{"track":{{"kind":"centerline","x":[{cx8}],"y":[{cy8}],"width":8}},"method":"min-curvature"}}"#)))
        .expect("valid centre line");
    assert!(num(&r, "trackLength") > 600.0 && num(&r, "trackLength") < 630.0);
}
