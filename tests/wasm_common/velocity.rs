//! `planVelocity` through the wasm API: the spec's regression numbers, the LP mode, the
//! teaching table, the samples, and bad input.

use super::{arr, get, js, message, num};
use js_sys::{Array, Reflect};
use kinolab::wasm;
use wasm_bindgen::{JsCast, JsValue};
use wasm_bindgen_test::wasm_bindgen_test;

#[track_caller]
fn close(got: f64, want: f64, tol: f64) {
    assert!((got - want).abs() <= tol * want.abs().max(1.0), "got {got:e}, want {want:e}");
}

fn list(obj: &JsValue, key: &str) -> Vec<JsValue> {
    get(obj, key).dyn_into::<Array>().expect("an array").to_vec()
}

fn plan(json: &str) -> JsValue {
    wasm::plan_velocity(js(json)).unwrap_or_else(|e| panic!("{json}: {}", message(e)))
}

#[wasm_bindgen_test]
fn jerk_only_example1_with_samples_and_marks() {
    let r = plan(r#"{"distance":3.25,"v0":0,"a0":0,"vf":2.25,"af":1.5,"jMax":0.5,"samples":8,"teaching":true}"#);
    close(num(&r, "tf"), 7.0, 1e-10);
    close(num(&r, "t1"), 1.0, 1e-9);
    close(num(&r, "t2"), 3.0, 1e-9);
    assert_eq!(get(&r, "method").as_string().as_deref(), Some("exact"));
    assert_eq!(get(&r, "family").as_string().as_deref(), Some("PJS"));
    let segs = list(&r, "segments");
    let want = [(1.0, 0.5), (2.0, -0.5), (4.0, 0.5)];
    assert_eq!(segs.len(), 3);
    for (g, (d, j)) in segs.iter().zip(want) {
        close(num(g, "duration"), d, 1e-9);
        assert_eq!(num(g, "jerk"), j);
    }
    // 8 uniform samples (t = 0 … 7) plus each switch twice, minus the coinciding uniform ones.
    let (t, s, v, a, j) = (arr(&r, "t"), arr(&r, "s"), arr(&r, "v"), arr(&r, "a"), arr(&r, "j"));
    assert_eq!(t.len(), 10);
    for x in [&s, &v, &a, &j] {
        assert_eq!(x.len(), 10);
    }
    assert_eq!(j, vec![0.5, 0.5, -0.5, -0.5, -0.5, 0.5, 0.5, 0.5, 0.5, 0.5]);
    close(v[3], 0.5, 1e-12); // v(2) = 0.5, the maximum
    close(s[9], 3.25, 1e-12);
    close(a[9], 1.5, 1e-12);
    let sw = arr(&r, "switches");
    assert_eq!(sw.len(), 2);
    close(sw[0], 1.0, 1e-9);
    close(sw[1], 3.0, 1e-9);
    assert!(get(&r, "lp").is_null());
    // The teaching table: PJDS tf = 3 (misses by 1 m), the spurious PJS root 3 (D = 0), PJS 7.
    let jo = get(&r, "jerkOnly");
    let rows = list(&jo, "candidates");
    let best = &rows[num(&jo, "best") as usize];
    close(num(best, "tf"), 7.0, 1e-10);
    assert_eq!(num(&jo, "best"), num(&jo, "firstHit"));
    let spurious = rows.iter().find(|c| get(c, "case").as_string().as_deref() == Some("PJS") && (num(c, "tf") - 3.0).abs() < 1e-9).expect("spurious root listed");
    assert!(!get(spurious, "valid").as_bool().unwrap() && num(spurious, "d").abs() < 1e-9);
    assert!(get(spurious, "note").as_string().unwrap().contains("E6"));
    // The quartics (normalised time): Q₊ vanishes at the roots 7 and 3 (the spurious one), Q₋
    // has no positive root near them (spec §2.3 numeric checks).
    let q = get(&jo, "quartic");
    let ts = num(&q, "timeScale");
    close(ts, (3.25f64 / 0.5).cbrt(), 1e-12);
    let horner = |c: &[f64], x: f64| c.iter().rev().fold(0.0, |a, ci| a * x + ci);
    let (plus, minus) = (arr(&q, "plus"), arr(&q, "minus"));
    assert_eq!(plus.len(), 5);
    let scale = plus.iter().map(|c| c.abs()).fold(0.0, f64::max) * (7.0 / ts).powi(4);
    for root in [7.0, 3.0] {
        assert!(horner(&plus, root / ts).abs() < 1e-12 * scale, "Q+({root}) = {}", horner(&plus, root / ts));
    }
    assert!(horner(&minus, 7.0 / ts).abs() > 1e-3 * scale);
    // The vehicle touches v = 0 at t = 4 but never reverses: no warning.
    assert_eq!(list(&r, "warnings").len(), 0);
}

#[wasm_bindgen_test]
fn e5_counterexample_first_hit_is_not_the_minimum() {
    let r = plan(r#"{"distance":0.1,"v0":3,"a0":-1.5,"vf":-2.5,"af":-1,"jMax":0.25,"teaching":true}"#);
    close(num(&r, "tf"), 3.873874359, 1e-8);
    let jo = get(&r, "jerkOnly");
    assert_eq!(get(&jo, "case").as_string().as_deref(), Some("NJS"));
    let rows = list(&jo, "candidates");
    let first = &rows[num(&jo, "firstHit") as usize];
    assert_eq!(get(first, "case").as_string().as_deref(), Some("PJS"));
    close(num(first, "tf"), 5.439003655, 1e-8);
    assert_eq!(list(first, "segments").len(), 3);
    assert_ne!(num(&jo, "best"), num(&jo, "firstHit"));
    // v goes from 3 to −2.5: the vehicle reverses, and the result says so.
    let w = list(&r, "warnings");
    assert!(w.iter().any(|m| m.as_string().unwrap().contains("reverses")));
}

#[wasm_bindgen_test]
fn bounded_exact_and_lp_agree() {
    let base = r#""distance":2,"v0":0,"a0":0,"vf":0,"af":0,"jMax":0.5,"aMax":0.5,"vMax":0.65"#;
    let e = plan(&format!("{{{base},\"teaching\":true}}"));
    close(num(&e, "tf"), 4.6 + 0.505 / 0.65, 1e-9);
    // Without `teaching` the candidate table is not built.
    assert!(get(&plan(&format!("{{{base}}}")), "jerkOnly").is_null());
    assert_eq!(list(&e, "segments").len(), 7);
    assert_eq!(arr(&e, "switches").len(), 6);
    assert!(get(&e, "t1").is_null());
    // The jerk-only relaxation is a lower bound (5.0397, spec §3.6).
    close(num(&get(&e, "jerkOnly"), "tf"), 5.0397, 1e-4);
    for (v, a) in arr(&e, "v").iter().zip(arr(&e, "a")) {
        assert!(*v <= 0.65 * (1.0 + 1e-12) && *v >= -1e-12 && a.abs() <= 0.5 * (1.0 + 1e-12));
    }
    let l = plan(&format!(r#"{{{base},"method":"lp","steps":200}}"#));
    close(num(&l, "tf"), 5.377008, 3e-6);
    assert!(num(&l, "tf") >= num(&e, "tf"));
    assert_eq!(get(&l, "method").as_string().as_deref(), Some("lp"));
    assert_eq!(list(&l, "segments").len(), 200);
    assert_eq!(arr(&l, "switches").len(), 0);
    let rep = get(&l, "lp");
    assert_eq!(num(&rep, "steps"), 200.0);
    close(num(&rep, "lowerBound"), 5.0397, 1e-4);
    let calls = list(&rep, "calls");
    assert!(calls.len() >= 5 && calls.len() <= 40, "{} calls", calls.len());
    assert!(calls.iter().any(|c| get(c, "feasible").as_bool() == Some(true)));
    assert!(calls.iter().any(|c| get(c, "feasible").as_bool() == Some(false)));
    assert!(get(&get(&rep, "prop2"), "holds").as_bool().unwrap());
    // Fixed Ts (thesis mode): k* = 108 at Ts = 0.05 (spec §3.7).
    let l = plan(&format!(r#"{{{base},"method":"lp","ts":0.05}}"#));
    assert_eq!(num(&get(&l, "lp"), "steps"), 108.0);
    close(num(&l, "tf"), 5.4, 1e-12);
}

#[wasm_bindgen_test]
fn bad_input_throws_and_the_module_keeps_working() {
    let ok = r#""distance":2,"v0":0,"a0":0,"vf":0,"af":0,"jMax":0.5"#;
    let cases: &[(String, &str)] = &[
        (r#"{"distance":2,"v0":0,"a0":0,"vf":0,"af":0,"jMax":0}"#.into(), "jMax must be > 0 (got 0)"),
        (r#"{"distance":-1,"v0":0,"a0":0,"vf":0,"af":0,"jMax":1}"#.into(), "distance must be > 0 (got -1)"),
        (format!(r#"{{{ok},"aMax":1,"vMax":1,"v0":2}}"#).replace(r#""v0":0,"#, ""), "initial velocity v0 = 2 is above vMax = 1"),
        (format!(r#"{{{ok},"aMax":0.1,"vMax":1,"a0":0.5}}"#).replace(r#""a0":0,"#, ""), "initial acceleration a0 = 0.5 exceeds aMax = 0.1"),
        (format!(r#"{{{ok},"vMax":1}}"#), "vMax needs aMax"),
        (format!(r#"{{{ok},"method":"fast"}}"#), "method must be \"exact\" or \"lp\" (got \"fast\")"),
        (format!(r#"{{{ok},"ts":0.01}}"#), "ts and steps apply only to method \"lp\""),
        (format!(r#"{{{ok},"method":"lp","ts":0.01,"steps":100}}"#), "give either ts"),
        (format!(r#"{{{ok},"method":"lp","steps":1}}"#), "steps must be between 2 and 2000 (got 1)"),
        (format!(r#"{{{ok},"samples":1}}"#), "samples must be between 2 and 1000000 (got 1)"),
        (format!(r#"{{{ok},"jmax":1}}"#), "unknown field `jmax`"),
        (r#"{"distance":2,"v0":0,"a0":0,"vf":0,"af":0}"#.into(), "missing field `jMax`"),
        (r#"{"distance":"far","v0":0,"a0":0,"vf":0,"af":0,"jMax":1}"#.into(), "options.distance: expected a finite number, got a string"),
    ];
    for (json, want) in cases {
        let err = wasm::plan_velocity(js(json)).expect_err(json);
        let msg = message(err);
        assert!(msg.contains(want), "{json}: message {msg:?} should contain {want:?}");
    }
    let opts = js(&format!("{{{ok}}}"));
    Reflect::set(&opts, &"vf".into(), &JsValue::from_f64(f64::NAN)).expect("set");
    let err = wasm::plan_velocity(opts).expect_err("NaN");
    assert_eq!(get(&err, "kind").as_string().as_deref(), Some("invalid-input"));
    assert_eq!(message(err), "vf must be finite (got NaN)");
    let err = wasm::plan_velocity(js(&format!(r#"{{{ok},"aMax":1,"vMax":1,"v0":2}}"#).replace(r#""v0":0,"#, ""))).expect_err("v0 > vMax");
    assert_eq!(get(&err, "kind").as_string().as_deref(), Some("infeasible"));
    assert_eq!(message(wasm::plan_velocity(JsValue::UNDEFINED).expect_err("undefined")), "an options object is required");
    // undefined optional fields are omitted fields.
    let opts = js(&format!("{{{ok}}}"));
    Reflect::set(&opts, &"aMax".into(), &JsValue::UNDEFINED).expect("set");
    assert!(wasm::plan_velocity(opts).is_ok());
    // Still working.
    let r = plan(r#"{"distance":3.25,"v0":0,"a0":0,"vf":2.25,"af":1.5,"jMax":0.5}"#);
    close(num(&r, "tf"), 7.0, 1e-10);
    assert_eq!(arr(&r, "t").len(), 500 + 2 * 2);
}
