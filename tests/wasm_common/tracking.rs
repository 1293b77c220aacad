//! `simulateTracking` through the JS boundary: the spec's numbers (§7, constant bias), the
//! result's shape, the trailer extras, identical explicit noise, and bad input.

use super::{arr, get, js, message, num};
use js_sys::Reflect;
use kinolab::wasm;
use wasm_bindgen::{JsCast, JsValue};
use wasm_bindgen_test::wasm_bindgen_test;

const POINTS: &str = "[[-4,-2],[-3,-5],[0,-5.5],[3,-5],[4.2,-2],[2,0.5],[2.5,3.5],[4,6.5],[1,8],[-1.5,6],[-4,7],[-4.5,3.5],[-2,1]]";

fn opts(extra: &str) -> JsValue {
    js(&format!(
        r#"{{"model":"unicycle","reference":{{"kind":"bspline","points":{POINTS},"speed":1}},"method":"convex","period":1,"duration":40{extra}}}"#
    ))
}

#[track_caller]
fn near(got: f64, want: f64, tol: f64) {
    assert!((got - want).abs() <= tol, "got {got}, want {want} (tol {tol:e})");
}

#[wasm_bindgen_test]
fn convex_constant_bias_matches_spec_section7() {
    let r = wasm::simulate_tracking(opts(r#","noise":{"kind":"const","amplitude":[0.5,0.5,0.5]}"#)).expect("valid options");
    // spec §7: A under a constant +0.5 bias: max ‖e‖ 1.69, rms 1.17
    near(num(&r, "maxError"), 1.69, 0.08);
    near(num(&r, "rmsError"), 1.17, 0.06);
    let jump = get(&r, "maxInputJump");
    assert!(num(&jump, "v") < 1e-9 && num(&jump, "omega") < 1e-9, "Method A's inputs are continuous");
    let t = arr(&r, "t");
    assert_eq!(t.len(), 4001);
    near(t[4000], 40.0, 1e-9);
    for k in ["x", "y", "theta", "v", "omega", "error", "headingError"] {
        assert_eq!(arr(&r, k).len(), 4001, "{k}");
    }
    let reference = get(&r, "reference");
    near(arr(&reference, "x")[0], 0.0017, 1e-4);
    near(arr(&reference, "y")[0], -5.225, 1e-3);
    let times = arr(&r, "replanTimes");
    assert_eq!(times.len(), 40);
    near(times[0], 1.0, 1e-12);
    let plans = get(&r, "plans");
    assert_eq!(arr(&plans, "x").len(), 40 * num(&plans, "points") as usize);
    assert_eq!(arr(&get(&r, "ghosts"), "theta").len(), 40);
    // the thesis's noise level is outside the corrected guarantee (spec §2.7 d)
    let b = get(&get(&r, "bounds"), "convex");
    assert!(!get(&b, "valid").as_bool().unwrap());
    near(num(&b, "kNT"), 1.6126, 1e-3);
    assert!(get(&b, "v1").is_null() || num(&b, "v1").is_finite());
    assert!(get(&get(&r, "guards"), "stoppedAt").is_null());
}

#[wasm_bindgen_test]
fn zero_noise_is_exact_and_bounds_are_finite_in_the_bound_regime() {
    // keys repeated after the defaults override them (JSON.parse keeps the last)
    let r = wasm::simulate_tracking(opts(r#","period":0.5,"duration":20,"noise":{"kind":"uniform","amplitude":[0.1,0.1,0.1],"hold":0.1,"seed":3},"samples":101"#))
        .expect("valid");
    assert_eq!(arr(&r, "t").len(), 101);
    let clean = wasm::simulate_tracking(opts(r#","method":"iterative""#)).expect("valid");
    assert!(num(&clean, "maxError") < 1e-9);
    let it = wasm::simulate_tracking(js(&format!(
        r#"{{"model":"unicycle","reference":{{"kind":"bspline","points":{POINTS},"speed":1}},"method":"iterative","period":0.5,"duration":20,
            "noise":{{"kind":"uniform","amplitude":[0.1,0.1,0.1],"hold":0.1,"seed":3}}}}"#
    )))
    .expect("valid");
    let bounds = get(&it, "bounds");
    let c = get(&bounds, "convex");
    assert!(get(&c, "valid").as_bool().unwrap());
    near(num(&c, "v1"), 0.152, 0.002);
    near(num(&c, "heading"), 0.436, 0.002);
    let ib = get(&bounds, "iterative");
    assert!(num(&it, "maxError") <= num(&ib, "trackingAPosteriori"));
    assert!(num(&it, "maxError") <= num(&ib, "trackingAPriori"));
    assert!(num(&r, "maxError") <= num(&get(&get(&r, "bounds"), "convex"), "tracking"));
}

#[wasm_bindgen_test]
fn trailer_pushing_reports_both_headings() {
    let r = wasm::simulate_tracking(js(&format!(
        r#"{{"model":"trailer","reference":{{"kind":"bspline","points":{POINTS},"speed":1}},"method":"iterative","period":1,"duration":10,
            "direction":-1,"hitch":1,"noise":{{"kind":"uniform","amplitude":[0.2,0.2,0.2,0.2],"hold":0.1,"seed":1}}}}"#
    )))
    .expect("valid");
    let (th0, th1, hx, x) = (arr(&r, "theta0"), arr(&r, "theta1"), arr(&r, "hitchX"), arr(&r, "x"));
    assert_eq!(th0.len(), arr(&r, "t").len());
    assert_eq!(th1, arr(&r, "theta"));
    assert!((hx[0] - x[0]).abs() > 0.5, "the hitch is 1 m from the trailer axle");
    let range = get(&r, "inputRange");
    assert!(num(&range, "vMax") < 0.0, "pushing");
    assert!(num(&r, "maxError") < 0.3);
    assert!(num(&get(&r, "maxInputJump"), "v") < 1e-9);
    assert!(get(&get(&r, "bounds"), "convex").is_null());
    // the circle reference and Samson's continuous observer
    let c = wasm::simulate_tracking(js(
        r#"{"model":"unicycle","reference":{"kind":"circle","radius":0.3,"speed":0.2,"center":[1,1]},"method":"samson","observer":"continuous",
            "period":0.8,"duration":10,"initialOffset":{"x":0.05,"y":0,"theta":0},"kicks":[{"t":5,"dx":0.1,"dy":0,"dtheta":0.2}],"delay":0.08}"#,
    ))
    .expect("valid");
    assert!(num(&c, "maxError") > 0.05 && num(&c, "maxError") < 0.3);
}

#[wasm_bindgen_test]
fn identical_explicit_noise_gives_identical_open_loop_runs() {
    let noise = r#","method":"feedforward","duration":3,"noise":{"hold":0.5,"values":[[0.1,0,0],[0,0.2,0],[0,0,-0.3],[0.2,0.2,0.2]]}"#;
    let a = wasm::simulate_tracking(opts(noise)).expect("valid");
    let b = wasm::simulate_tracking(opts(noise)).expect("valid");
    assert_eq!(arr(&a, "x"), arr(&b, "x"));
    assert!(num(&a, "maxError") > 0.05);
}

#[wasm_bindgen_test]
fn bad_input_throws_and_the_module_keeps_working() {
    let p = |points: &str| format!(r#"{{"model":"unicycle","reference":{{"kind":"bspline","points":{points},"speed":1}},"method":"convex","period":1,"duration":5}}"#);
    let cases: Vec<(String, &str)> = vec![
        (p("[]"), "reference.points (number of control points) must be between 6 and 256 (got 0)"),
        (p("[[0,0],[1,0],[1,1]]"), "(got 3)"),
        (p("[[0,0],[0,0],[0,0],[0,0],[0,0],[0,0]]"), "cusp"),
    ];
    for (json, want) in &cases {
        let msg = message(wasm::simulate_tracking(js(json)).expect_err(json));
        assert!(msg.contains(want), "{json}: {msg:?} should contain {want:?}");
    }
    let bad = |extra: &str, want: &str| {
        let msg = message(wasm::simulate_tracking(opts(extra)).expect_err(extra));
        assert!(msg.contains(want), "{extra}: {msg:?} should contain {want:?}");
    };
    bad(r#","period":0"#, "period must be > 0 (got 0)");
    bad(r#","period":-1"#, "period must be > 0 (got -1)");
    bad(r#","duration":0"#, "duration must be > 0 (got 0)");
    bad(r#","duration":1e6"#, "steps is more than the limit");
    bad(r#","noise":{"hold":0.1,"values":[[0.1,0.1,0.1],[0.1,0.1]]}"#, "noise.values[1] must have 3 components");
    bad(r#","noise":{"kind":"uniform","amplitude":[0.1,0.1],"hold":0.1,"seed":1}"#, "noise.amplitude must have 3 components");
    bad(r#","noise":{"kind":"uniform","amplitude":[0.1,0.1,0.1],"hold":0.1,"seed":-2}"#, "noise.seed");
    bad(r#","method":"samson","model":"trailer""#, "unicycle only");
    bad(r#","method":"iterative","smoothness":3"#, "smoothness must be 0, 1 or 2");
    bad(r#","method":"magic""#, "options.method");
    bad(r#","hitch":2"#, "trailer");
    let msg = message(
        wasm::simulate_tracking(js(r#"{"model":"unicycle","reference":{"kind":"circle","radius":1,"speed":0},"method":"convex","period":1,"duration":5}"#))
            .expect_err("speed 0"),
    );
    assert!(msg.contains("reference.speed must be > 0"), "{msg}");
    let msg = message(wasm::simulate_tracking(js(r#"{"model":"unicycle","method":"convex","period":1,"duration":5}"#)).expect_err("no reference"));
    assert!(msg.contains("reference"), "{msg}");
    // NaN cannot be written in JSON: set it directly, at the top level and inside the points.
    let o = opts("");
    Reflect::set(&o, &"period".into(), &JsValue::from_f64(f64::NAN)).expect("set");
    assert_eq!(message(wasm::simulate_tracking(o).expect_err("NaN")), "period must be finite (got NaN)");
    let o = opts("");
    // (Array::from would copy: take the nested arrays by reference)
    let points: js_sys::Array = get(&get(&o, "reference"), "points").unchecked_into();
    let pt: js_sys::Array = points.get(2).unchecked_into();
    pt.set(1, JsValue::from_f64(f64::NAN));
    assert_eq!(message(wasm::simulate_tracking(o).expect_err("NaN point")), "reference.points[2][1] must be finite (got NaN)");
    let o = opts(r#","noise":{"hold":0.1,"values":[[0.1,0.1,0.1]]}"#);
    let rows: js_sys::Array = get(&get(&o, "noise"), "values").unchecked_into();
    let row: js_sys::Array = rows.get(0).unchecked_into();
    row.set(0, JsValue::from_f64(f64::NAN));
    assert!(message(wasm::simulate_tracking(o).expect_err("NaN noise")).contains("noise.values[0][0] must be finite"));
    // every numeric option, one at a time: NaN and ±Infinity are refused with the field's name
    let set_path = |o: &JsValue, path: &[&str], v: f64| {
        let mut obj = o.clone();
        for k in &path[..path.len() - 1] {
            obj = match k.parse::<u32>() {
                Ok(i) => obj.unchecked_ref::<js_sys::Array>().get(i),
                Err(_) => get(&obj, k),
            };
        }
        let last = path[path.len() - 1];
        match last.parse::<u32>() {
            Ok(i) => obj.unchecked_ref::<js_sys::Array>().set(i, JsValue::from_f64(v)),
            Err(_) => {
                Reflect::set(&obj, &last.into(), &JsValue::from_f64(v)).expect("set");
            }
        }
    };
    let full = r#","dt":0.005,"gains":[2,2,2],"noise":{"kind":"uniform","amplitude":[0.1,0.1,0.1],"hold":0.1,"seed":1},
        "initialOffset":{"x":0,"y":0,"theta":0},"kicks":[{"t":1,"dx":0,"dy":0,"dtheta":0}],"delay":0,"duration":5"#;
    let fields: &[(&[&str], &str)] = &[
        (&["period"], "period"),
        (&["duration"], "duration"),
        (&["dt"], "dt"),
        (&["delay"], "delay"),
        (&["reference", "speed"], "reference.speed"),
        (&["reference", "points", "0", "0"], "reference.points[0][0]"),
        (&["gains", "2"], "gains[2]"),
        (&["noise", "amplitude", "1"], "noise.amplitude[1]"),
        (&["noise", "hold"], "noise.hold"),
        (&["initialOffset", "theta"], "initialOffset.theta"),
        (&["kicks", "0", "t"], "kicks[0].t"),
        (&["kicks", "0", "dy"], "kicks[0].dy"),
    ];
    for (path, name) in fields {
        for v in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
            let o = opts(full);
            set_path(&o, path, v);
            let msg = message(wasm::simulate_tracking(o).expect_err(name));
            assert!(msg.contains(name) && msg.contains("finite"), "{path:?} = {v}: {msg:?}");
        }
    }
    let circle = |extra: &str| js(&format!(r#"{{"model":"unicycle","reference":{{"kind":"circle","radius":1,"speed":1,"center":[0,0]}},"method":"samson","period":1,"duration":5{extra}}}"#));
    for (path, name) in [(&["reference", "radius"][..], "reference.radius"), (&["reference", "center", "1"][..], "reference.center[1]")] {
        let o = circle("");
        set_path(&o, path, f64::NAN);
        let msg = message(wasm::simulate_tracking(o).expect_err(name));
        assert!(msg.contains(name) && msg.contains("finite"), "{msg:?}");
    }
    let trailer = js(&format!(r#"{{"model":"trailer","reference":{{"kind":"bspline","points":{POINTS},"speed":1}},"method":"iterative","period":1,"duration":5,"hitch":1}}"#));
    set_path(&trailer, &["hitch"], f64::NAN);
    assert!(message(wasm::simulate_tracking(trailer).expect_err("hitch")).contains("hitch must be finite"));
    // negative and zero values of the other positive quantities
    bad(r#","duration":-2"#, "duration must be > 0 (got -2)");
    bad(r#","dt":0"#, "dt must be > 0 (got 0)");
    bad(r#","dt":-0.005"#, "dt must be > 0 (got -0.005)");
    bad(r#","dt":0.00001"#, "steps is more than the limit");
    bad(r#","period":0.0123"#, "multiple of dt");
    bad(r#","reference":{"kind":"bspline","points":[[0,0],[1,0],[2,1],[1,2],[0,2]],"speed":1}"#, "must be between 6 and 256 (got 5)");
    bad(r#","reference":{"kind":"bspline","points":[[-4,-2],[-3,-5],[0,-5.5],[3,-5],[4.2,-2],[2,0.5]],"speed":-1}"#, "reference.speed must be > 0 (got -1)");
    bad(r#","reference":{"kind":"circle","radius":-1,"speed":1}"#, "reference.radius must be > 0 (got -1)");
    bad(r#","reference":{"kind":"circle","radius":1,"speed":-0.5}"#, "reference.speed must be > 0 (got -0.5)");
    bad(r#","noise":{"hold":0.1,"values":[[0.1,0.1,0.1,0.1]]}"#, "noise.values[0] must have 3 components");
    bad(r#","noise":{"hold":0,"values":[[0.1,0.1,0.1]]}"#, "noise.hold must be > 0");
    bad(r#","noise":{"values":[[0.1,0.1,0.1]]}"#, "noise.hold is required");
    bad(r#","noise":{"hold":0.1,"values":[0.1,0.1,0.1]}"#, "noise.values");
    bad(r#","noise":{"kind":"uniform","amplitude":[-0.1,0.1,0.1]}"#, "noise.amplitude[0] must be >= 0");
    bad(r#","samples":1"#, "samples");
    bad(r#","samples":1000000"#, "samples");
    bad(r#","gains":[1,-1,1]"#, "gains[1] must be > 0 (got -1)");
    bad(r#","delay":-0.1"#, "delay");
    bad(r#","direction":-1"#, "trailer");
    let msg = message(
        wasm::simulate_tracking(js(&format!(
            r#"{{"model":"trailer","reference":{{"kind":"bspline","points":{POINTS},"speed":1}},"method":"iterative","period":1,"duration":5,"direction":0}}"#
        )))
        .expect_err("direction 0"),
    );
    assert!(msg.contains("direction"), "{msg}");
    let msg = message(
        wasm::simulate_tracking(js(&format!(
            r#"{{"model":"trailer","reference":{{"kind":"bspline","points":{POINTS},"speed":1}},"method":"iterative","period":1,"duration":5,
                "noise":{{"kind":"const","amplitude":[0.1,0.1,0.1]}}}}"#
        )))
        .expect_err("trailer noise rows have 4 components"),
    );
    assert!(msg.contains("noise.amplitude must have 4 components"), "{msg}");
    let err = wasm::simulate_tracking(opts(r#","period":-1"#)).expect_err("kind");
    assert_eq!(get(&err, "kind").as_string().as_deref(), Some("invalid-input"));
    assert_eq!(message(wasm::simulate_tracking(JsValue::UNDEFINED).expect_err("undefined")), "an options object is required");
    // The module still works.
    let r = wasm::simulate_tracking(opts(r#","duration":5"#)).expect("valid after errors");
    assert!(num(&r, "maxError") < 1e-9);
}
