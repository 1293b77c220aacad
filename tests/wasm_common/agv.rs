//! `agvInversion` through the JS boundary: the thesis example's numbers, the result's shape,
//! defaults, the open-loop check and bad input.

use super::{arr, get, js, message, num};
use js_sys::Reflect;
use kinolab::wasm;
use wasm_bindgen::JsValue;
use wasm_bindgen_test::wasm_bindgen_test;

const THESIS: &str = r#"{"start":{"x":0,"y":0,"theta":0,"v":1,"a":-1,"delta":0,"deltaRate":0},
  "end":{"x":16,"y":8,"theta":0,"v":3,"a":0,"delta":0,"deltaRate":0},
  "wheelbase":1.1,"vMax":3,"aMax":1,"jMax":0.5,"eta":[17.88854381999832,17.88854381999832]}"#;

#[track_caller]
fn near(got: f64, want: f64, tol: f64) {
    assert!((got - want).abs() <= tol, "got {got}, want {want} (tol {tol:e})");
}

#[wasm_bindgen_test]
fn agv_inversion_reproduces_the_thesis_example() {
    let r = wasm::agv_inversion(js(THESIS)).expect("valid options");
    near(num(&r, "forwardLength"), 19.117523, 1e-6);
    near(num(&r, "rearLength"), 18.968681, 1e-6);
    near(num(&r, "tf"), 10.650285, 1e-6);
    near(num(&get(&r, "deltaMax"), "delta"), 0.20530, 5e-6);
    near(num(&get(&r, "deltaMin"), "delta"), -0.20530, 5e-6);
    near(num(&get(&r, "deltaMax"), "t"), 5.6456, 1e-4);
    let stops = arr(&r, "stops");
    assert_eq!(stops.len(), 1);
    near(stops[0], 2.0, 1e-9);
    // Time samples: default 400, from the start state to the end state.
    let (t, v, d, dr, x, y) = (arr(&r, "t"), arr(&r, "v"), arr(&r, "delta"), arr(&r, "deltaRate"), arr(&r, "x"), arr(&r, "y"));
    for a in [&t, &v, &d, &dr, &x, &y, &arr(&r, "vRear"), &arr(&r, "theta"), &arr(&r, "s"), &arr(&r, "a")] {
        assert_eq!(a.len(), 400);
    }
    near(t[399], 10.650285, 1e-6);
    near(v[0], 1.0, 1e-12);
    near(v[399], 3.0, 1e-9);
    near(x[399], 16.0, 1e-9);
    near(y[399], 8.0, 1e-9);
    assert!(d.iter().all(|x| x.abs() <= 0.20531));
    assert!(dr.iter().any(|&x| x > 0.2) && dr.iter().any(|&x| x < -0.15));
    // Paths: default 200 samples each; Γf from (1.1, 0) to (17.1, 8).
    let (rear, fwd) = (get(&r, "rear"), get(&r, "forward"));
    assert_eq!(arr(&rear, "kappa").len(), 200);
    let (fx, fy) = (arr(&fwd, "x"), arr(&fwd, "y"));
    assert_eq!(fx.len(), 200);
    near(fx[0], 1.1, 1e-12);
    near(fx[199], 17.1, 1e-9);
    near(fy[199], 8.0, 1e-9);
    near(*arr(&fwd, "s").last().unwrap(), 19.117523, 1e-6);
    near(num(&r, "kappaMax"), 0.18931, 1e-4);
    // Segments: 4 pieces (jerk +, 0, −, 0 = cruise) totalling tf.
    let segs: js_sys::Array = get(&r, "segments").into();
    let total: f64 = segs.iter().map(|g| num(&g, "duration")).sum();
    near(total, 10.650285, 1e-6);
    let warnings: js_sys::Array = get(&r, "warnings").into();
    assert_eq!(warnings.length(), 1);
    assert!(warnings.get(0).as_string().unwrap().contains("stop at t = 2.000 s"));
    assert!(get(&r, "openLoop").is_undefined());
}

#[wasm_bindgen_test]
fn defaults_sample_counts_and_open_loop() {
    // eta defaults to [d, d]; v, a, delta, deltaRate default to 0 (here only v is given).
    let r = wasm::agv_inversion(js(r#"{"start":{"x":0,"y":0,"theta":0,"v":1,"a":-1},"end":{"x":16,"y":8,"theta":0,"v":3},
        "wheelbase":1.1,"vMax":3,"aMax":1,"jMax":0.5,"samples":51,"pathSamples":31,"simulate":true}"#))
    .expect("valid options");
    near(num(&r, "tf"), 10.650285, 1e-6);
    assert_eq!(arr(&r, "t").len(), 51);
    assert_eq!(arr(&get(&r, "rear"), "x").len(), 31);
    let ol = get(&r, "openLoop");
    assert!(num(&ol, "finalPositionError") < 1e-5, "{}", num(&ol, "finalPositionError"));
    assert!(num(&ol, "maxDeviation") < 1e-4);
    let ox = arr(&ol, "x");
    assert!(ox.len() >= 51);
    near(*ox.last().unwrap(), 16.0, 1e-5);
    // restDkappa shapes the path at an end at rest only.
    let rest = |dk: &str| {
        let r = wasm::agv_inversion(js(&format!(r#"{{"start":{{"x":0,"y":0,"theta":0}},"end":{{"x":8,"y":3,"theta":0.3,"v":1}},
            "wheelbase":1,"vMax":2,"aMax":1,"jMax":1,"restDkappa":{dk}}}"#))).expect("valid options");
        (num(&r, "forwardLength"), arr(&get(&r, "rear"), "dkappa")[0])
    };
    let (l0, d0) = rest("[0, 0]");
    let (l1, d1) = rest("[0.1, 5]");
    near(d0, 0.0, 1e-12);
    near(d1, 0.1, 1e-9);
    assert!((l1 - l0).abs() > 1e-6);
}

#[wasm_bindgen_test]
fn agv_bad_input_throws_and_the_module_keeps_working() {
    let base = r#""wheelbase":1.1,"vMax":3,"aMax":1,"jMax":0.5"#;
    let cases: Vec<(String, &str)> = vec![
        (format!(r#"{{"start":{{"x":0,"y":0,"theta":0}},"end":{{"x":5,"y":0,"theta":0,"delta":2}},{base}}}"#), "end.delta must lie strictly between -π/2 and π/2 (got 2)"),
        (format!(r#"{{"start":{{"x":0,"y":0,"theta":0,"v":4}},"end":{{"x":5,"y":0,"theta":0}},{base}}}"#), "start.v must be in [0, vMax] = [0, 3] (got 4)"),
        (format!(r#"{{"start":{{"x":0,"y":0,"theta":0,"deltaRate":0.3}},"end":{{"x":5,"y":0,"theta":0}},{base}}}"#), "start: a steering rate (deltaRate = 0.3) at standstill"),
        (format!(r#"{{"start":{{"x":0,"y":0,"theta":0,"vv":1}},"end":{{"x":5,"y":0,"theta":0}},{base}}}"#), "options.start: unknown field `vv`"),
        (format!(r#"{{"start":{{"x":0,"y":0,"theta":0}},"end":{{"x":5,"y":0,"theta":0}},{base},"wheelBase":2}}"#), "options: unknown field `wheelBase`"),
        (r#"{"start":{"x":0,"y":0,"theta":0},"end":{"x":5,"y":0,"theta":0},"wheelbase":1.1,"vMax":3,"aMax":1}"#.to_string(), "options: missing field `jMax`"),
        (r#"{"start":{"x":0,"y":0,"theta":0},"end":{"x":5,"y":0,"theta":0},"wheelbase":-1,"vMax":3,"aMax":1,"jMax":0.5}"#.to_string(), "wheelbase must be > 0 (got -1)"),
        (format!(r#"{{"start":{{"x":0,"y":0,"theta":0}},"end":{{"x":5,"y":0,"theta":0}},{base},"samples":1}}"#), "samples must be between 2 and 100000 (got 1)"),
        (format!(r#"{{"start":{{"x":0,"y":0,"theta":0}},"end":{{"x":5,"y":0,"theta":0}},{base},"eta":[1,2,3]}}"#), "eta takes 2 values"),
    ];
    for (json, want) in &cases {
        let msg = message(wasm::agv_inversion(js(json)).expect_err(json));
        assert!(msg.contains(want), "{json}: message {msg:?} should contain {want:?}");
    }
    // Infeasible: 0 → 3 m/s over 1 m.
    let err = wasm::agv_inversion(js(&format!(r#"{{"start":{{"x":0,"y":0,"theta":0}},"end":{{"x":1,"y":0,"theta":0,"v":3}},{base}}}"#)))
        .expect_err("infeasible");
    assert_eq!(get(&err, "kind").as_string().as_deref(), Some("infeasible"));
    assert!(message(err).starts_with("no speed profile along the forward path"));
    // NaN cannot be written in JSON: set it directly.
    let opts = js(THESIS);
    Reflect::set(&get(&opts, "start"), &"theta".into(), &JsValue::from_f64(f64::NAN)).expect("set");
    assert_eq!(message(wasm::agv_inversion(opts).expect_err("NaN")), "options.start.theta: expected a finite number, got NaN");
    assert_eq!(message(wasm::agv_inversion(JsValue::UNDEFINED).expect_err("undefined")), "an options object is required");
    // Still working.
    let r = wasm::agv_inversion(js(THESIS)).expect("valid options after errors");
    near(num(&r, "tf"), 10.650285, 1e-6);
}
