//! `planTrailer` from JS: the thesis numbers through the binding, optimisation, the shape of the
//! result, simulation, and errors that leave the module working.

use super::{arr, get, js, message, num};
use js_sys::Reflect;
use kinolab::wasm;
use wasm_bindgen::JsValue;
use wasm_bindgen_test::wasm_bindgen_test;

/// The thesis example (§2.2.3, corrected heading θ1 = 3π/4, θ0 = π/2) with the (2.86) optimum.
const THESIS: &str = r#"{"truck":{"d0":3,"d1":4},
  "start":{"x":18,"y":3,"theta0":1.5707963267948966,"theta1":2.356194490192345,"delta":0.2617993877991494},
  "goal":{"x":0,"y":0,"theta0":3.141592653589793,"theta1":3.141592653589793,"delta":0},
  "params":{"ddkappaA":-0.0353,"ddkappaB":-0.0825,"eta":[30.33,17.31]}}"#;

fn thesis_with(extra: &[(&str, &str)]) -> JsValue {
    let o = js(THESIS);
    for (k, v) in extra {
        Reflect::set(&o, &(*k).into(), &js(v)).expect("set");
    }
    o
}

#[track_caller]
fn near(what: &str, got: f64, want: f64, tol: f64) {
    assert!((got - want).abs() <= tol, "{what}: got {got}, want {want}");
}

#[wasm_bindgen_test]
fn evaluates_the_thesis_optimum() {
    let r = wasm::plan_trailer(js(THESIS)).expect("valid options");
    near("deltaMax", num(&r, "deltaMax"), 0.7314, 1e-4);
    near("length", num(&r, "length"), 24.1998, 1e-3);
    near("cost", num(&r, "cost"), num(&r, "deltaMax"), 0.0);
    assert!(get(&r, "withinLimit").as_bool().unwrap());
    let s = arr(&r, "s");
    assert_eq!(s.len(), 300);
    for key in ["x", "y", "theta1", "x0", "y0", "theta0", "delta", "phi", "ddelta", "speedRatio", "kappa", "dkappa", "ddkappa"] {
        assert_eq!(arr(&r, key).len(), 300, "{key}");
    }
    let (x, y, x0, y0, d, th1) = (arr(&r, "x"), arr(&r, "y"), arr(&r, "x0"), arr(&r, "y0"), arr(&r, "delta"), arr(&r, "theta1"));
    assert_eq!((x[0], y[0]), (18.0, 3.0));
    near("x end", x[299], 0.0, 1e-12);
    near("truck x0 start", x0[0], 18.0 - 2.0 * 2f64.sqrt(), 1e-12);
    near("truck y0 start", y0[0], 3.0 + 2.0 * 2f64.sqrt(), 1e-12);
    near("truck x0 goal", x0[299], -4.0, 1e-9);
    near("delta start", d[0], std::f64::consts::PI / 12.0, 1e-9);
    near("delta end", d[299], 0.0, 1e-9);
    near("theta1 start", th1[0], 3.0 * std::f64::consts::FRAC_PI_4, 1e-12);
    let ends = get(&r, "ends");
    near("kappa A", num(&get(&ends, "start"), "kappa"), -0.25, 1e-15);
    near("dkappa A", num(&get(&ends, "start"), "dkappa"), 0.188156230327, 1e-12);
    near("ddkappa A", num(&get(&ends, "start"), "ddkappa"), -0.0353, 0.0);
    let eta = arr(&get(&r, "params"), "eta");
    assert_eq!(eta, vec![30.33, 17.31, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]);
    assert!(get(&r, "optimizer").is_undefined());
    assert!(get(&r, "simulation").is_undefined());
    near("sAtMax", num(&r, "sAtMax"), 6.0, 2.0);
}

#[wasm_bindgen_test]
fn optimises_problem_2_86_and_2_88() {
    let r = wasm::plan_trailer(thesis_with(&[("optimize", "true"), ("parameters", "\"simple\"")])).expect("valid");
    assert!(num(&r, "deltaMax") <= 0.7314, "{}", num(&r, "deltaMax"));
    near("(2.86) deltaMax", num(&r, "deltaMax"), 0.7294, 3e-4);
    let opt = get(&r, "optimizer");
    assert!(num(&opt, "evaluations") > 100.0 && num(&opt, "evaluations") <= 4050.0);
    assert!(num(&opt, "cost") < num(&opt, "startCost"));
    let r = wasm::plan_trailer(thesis_with(&[("optimize", "true"), ("objective", r#"{"steer":0.95,"length":0.05}"#)])).expect("valid");
    assert!(num(&r, "cost") <= 1.8734, "{}", num(&r, "cost"));
    near("(2.88) J", num(&r, "cost"), 0.95 * num(&r, "deltaMax") + 0.05 * num(&r, "length"), 1e-12);
}

#[wasm_bindgen_test]
fn simulation_and_backward_motion() {
    let r = wasm::plan_trailer(thesis_with(&[("simulate", "true")])).expect("valid");
    let sim = get(&r, "simulation");
    assert!(num(&sim, "maxDrift") <= 1e-4, "{}", num(&sim, "maxDrift"));
    assert!(arr(&sim, "x").len() > 100);
    // Pushing from the thesis goal back to its start with the reversed parameters.
    let o = js(r#"{"truck":{"d0":3,"d1":4},"direction":"backward","simulate":true,
      "start":{"x":0,"y":0,"theta0":3.141592653589793,"theta1":3.141592653589793,"delta":0},
      "goal":{"x":18,"y":3,"theta0":1.5707963267948966,"theta1":2.356194490192345,"delta":0.2617993877991494},
      "params":{"ddkappaA":0.0825,"ddkappaB":0.0353,"eta":[17.31,30.33]}}"#);
    let b = wasm::plan_trailer(o).expect("valid");
    near("backward deltaMax", num(&b, "deltaMax"), 0.7314, 1e-4);
    let (s_ratio, d) = (arr(&b, "speedRatio"), arr(&b, "delta"));
    assert!(s_ratio.iter().all(|v| *v < 0.0));
    near("delta at the end", d[299], std::f64::consts::PI / 12.0, 1e-9);
    assert!(num(&get(&b, "simulation"), "maxDrift") <= 1e-4);
    let w: js_sys::Array = get(&b, "warnings").into();
    assert!(w.get(0).as_string().unwrap().contains("unstable"));
}

#[wasm_bindgen_test]
fn steering_limit_is_reported() {
    let o = js(THESIS);
    Reflect::set(&get(&o, "truck"), &"maxSteer".into(), &JsValue::from_f64(0.6)).unwrap();
    let r = wasm::plan_trailer(o).expect("valid");
    assert_eq!(get(&r, "withinLimit").as_bool(), Some(false));
    let w: js_sys::Array = get(&r, "warnings").into();
    assert!(w.get(0).as_string().unwrap().contains("exceeds the limit 0.6000 rad"));
}

#[wasm_bindgen_test]
fn bad_input_throws_and_the_module_keeps_working() {
    let cases: &[(&[(&str, &str)], &str)] = &[
        (&[("truck", r#"{"d0":-1,"d1":4}"#)], "truck.d0 (the truck wheelbase) must be > 0 (got -1)"),
        (&[("truck", r#"{"d0":3,"d1":4,"maxsteer":1}"#)], "options.truck: unknown field `maxsteer`"),
        (&[("start", r#"{"x":18,"y":3,"theta0":0,"theta1":2.356}"#)], "the start hitch angle θ0 − θ1 must lie strictly between −90° and 90° (got -135.0°): the trailer is jack-knifed"),
        (&[("goal", r#"{"x":0,"y":0,"theta0":3.14,"theta1":3.14,"delta":2}"#)], "the goal steering angle must lie strictly between −90° and 90° (got 114.6°)"),
        (&[("parameters", "\"all\"")], "options.parameters: unknown variant `all`, expected `simple` or `full`"),
        (&[("direction", "\"sideways\"")], "unknown variant `sideways`"),
        (&[("objective", r#"{"steer":0,"length":0}"#)], "the objective weights steer and length must not both be 0"),
        (&[("params", r#"{"ddkappaA":0,"ddkappaB":0,"eta":[1,2,3]}"#)], "params.eta must hold 8 values η1 … η8 (or just η1, η2), got 3"),
        (&[("params", r#"{"ddkappaA":0,"ddkappaB":0,"eta":[-1,2]}"#)], "η1 must be > 0 (got -1)"),
        (&[("samples", "1")], "samples must be between 2 and 100000 (got 1)"),
        (&[("optimize", "true"), ("maxEvaluations", "0")], "maxEvaluations (the optimiser budget) must be between 1 and 30000 (got 0)"),
        (&[("extra", "1")], "options: unknown field `extra`"),
    ];
    for (extra, want) in cases {
        let err = wasm::plan_trailer(thesis_with(extra)).expect_err(want);
        let m = message(err);
        assert!(m.contains(want), "message {m:?} should contain {want:?}");
    }
    // A cusped trailer path (a straight line traversed back and forth) is infeasible.
    let cusp = js(r#"{"truck":{"d0":3,"d1":4},"start":{"x":0,"y":0,"theta0":0,"theta1":0},"goal":{"x":10,"y":0,"theta0":0,"theta1":0},
      "params":{"ddkappaA":0,"ddkappaB":0,"eta":[10,10,-400,0,0,0,0,0]}}"#);
    let err = wasm::plan_trailer(cusp).expect_err("cusp");
    assert_eq!(get(&err, "kind").as_string().as_deref(), Some("infeasible"));
    assert!(message(err).contains("jack-knife"));
    // NaN cannot be written in JSON.
    let o = js(THESIS);
    Reflect::set(&get(&o, "start"), &"x".into(), &JsValue::from_f64(f64::NAN)).unwrap();
    assert_eq!(message(wasm::plan_trailer(o).expect_err("NaN")), "options.start.x: expected a finite number, got NaN");
    assert_eq!(message(wasm::plan_trailer(JsValue::UNDEFINED).expect_err("undefined")), "an options object is required");
    let r = wasm::plan_trailer(js(THESIS)).expect("still works");
    near("deltaMax", num(&r, "deltaMax"), 0.7314, 1e-4);
}

/// A 2 m square on the (2.86) optimum's path, halfway along it.
const BLOCK: &str = "[[[7.97,5.87],[9.97,5.87],[9.97,7.87],[7.97,7.87]]]";

#[wasm_bindgen_test]
fn obstacles_are_reported_and_avoided() {
    // The thesis optimum runs through the obstacle: reported, with a named warning and hit flags.
    let r = wasm::plan_trailer(thesis_with(&[("obstacles", BLOCK)])).expect("valid options");
    assert!(get(&r, "collides").as_bool().unwrap());
    assert!(num(&r, "clearance") < -0.5, "clearance {}", num(&r, "clearance"));
    let c = get(&r, "collision");
    assert_eq!(num(&c, "obstacle"), 1.0);
    let s = num(&c, "s");
    assert!(s > 3.0 && s < 12.0, "first hit at s = {s}");
    let w = js_sys::Array::from(&get(&r, "warnings")).iter().map(|v| v.as_string().unwrap()).collect::<Vec<_>>().join(" ");
    assert!(w.contains(&format!("hits obstacle 1 at s = {s:.2} m")), "{w}");
    let hits = get(&r, "hits");
    let trailer = js_sys::Uint8Array::new(&get(&hits, "trailer")).to_vec();
    assert_eq!(trailer.len(), 300);
    assert!(trailer.iter().any(|&h| h == 1) && trailer[0] == 0 && trailer[299] == 0);

    // Optimised among it: clear by about the margin, still at the goal.
    let r = wasm::plan_trailer(thesis_with(&[("obstacles", BLOCK), ("optimize", "true")])).expect("optimises");
    assert!(!get(&r, "collides").as_bool().unwrap());
    assert!(num(&r, "clearance") > 0.05, "clearance {}", num(&r, "clearance"));
    assert!(get(&r, "collision").is_undefined());
    let x = arr(&r, "x");
    near("x end", x[299], 0.0, 1e-9);

    // Without obstacles: no scene, no clearance (null: JSON has no Infinity; issue #10).
    let r = wasm::plan_trailer(js(THESIS)).unwrap();
    assert!(get(&r, "clearance").is_null());
    assert!(!get(&r, "collides").as_bool().unwrap() && get(&r, "hits").is_undefined());
}

#[wasm_bindgen_test]
fn bad_obstacles_and_bodies_give_clear_errors() {
    let e = message(wasm::plan_trailer(thesis_with(&[("obstacles", "[[[0,0],[1,0]]]")])).unwrap_err());
    assert_eq!(e, "obstacle 1 must have between 3 and 200 vertices (got 2)");
    let e = message(wasm::plan_trailer(thesis_with(&[("obstacles", BLOCK), ("body", r#"{"width":0}"#)])).unwrap_err());
    assert_eq!(e, "body.width must be > 0 (got 0)");
    let e = message(wasm::plan_trailer(thesis_with(&[("body", r#"{"length":3}"#)])).unwrap_err());
    assert!(e.contains("options.body") && e.contains("length"), "{e}");
    // The module still works.
    assert!(wasm::plan_trailer(thesis_with(&[("obstacles", BLOCK), ("body", r#"{"width":1.8}"#)])).is_ok());
}
