//! `planParking` / `parkingPresets` through the JS API.

use super::{arr, get, js, message, num};
use js_sys::{Array, Reflect};
use kinolab::wasm;
use wasm_bindgen::{JsCast, JsValue};
use wasm_bindgen_test::wasm_bindgen_test;

const GARAGE: &str = r#"{
  "obstacles": [[[-3.2,-1.7],[-2.8,-1.7],[-2.8,1.7],[-3.2,1.7]],
                [[-3.2,1.3],[1.9,1.3],[1.9,1.7],[-3.2,1.7]],
                [[-3.2,-1.7],[1.9,-1.7],[1.9,-1.3],[-3.2,-1.3]]],
  "start": {"x": 7, "y": -6, "theta": 2.356194490192345},
  "goal": {"x": 0.7, "y": 0, "theta": 3.141592653589793},
  "goalMode": "forward", "weights": [0.5, 0.2, 0.3], "samples": 300 }"#;

fn with(base: &str, key: &str, value: &str) -> JsValue {
    let o = js(base);
    Reflect::set(&o, &key.into(), &js(value)).unwrap();
    o
}

#[wasm_bindgen_test]
fn plan_parking_garage_connects_and_respects_bounds() {
    let r = wasm::plan_parking(js(GARAGE), None).expect("feasible");
    assert_eq!(get(&r, "sequence").as_string().unwrap(), "− +");
    let paths: Array = get(&r, "paths").dyn_into().unwrap();
    assert_eq!(paths.length(), 2);
    let (km, dkm) = (num(&r, "kappaBound"), num(&r, "dkappaBound"));
    assert!((km - 0.464_f64.tan() / 2.3).abs() < 1e-15);
    assert!(num(&r, "kappaMax") <= km * (1.0 + 1e-9) && num(&r, "dkappaMax") <= dkm * (1.0 + 1e-9));
    assert!(num(&r, "clearance") > 0.0);
    assert!(num(&r, "cost") < 6.3447, "cheaper than the spec's §5.3 prototype");
    let p0 = paths.get(0);
    let p1 = paths.get(1);
    assert_eq!(num(&p0, "direction"), -1.0);
    assert_eq!(num(&p1, "direction"), 1.0);
    let (x0, th0) = (arr(&p0, "x"), arr(&p0, "theta"));
    assert_eq!(x0.len(), 300);
    // theta is the car heading: the start heading 3π/4 on the backward path.
    assert!((x0[0] - 7.0).abs() < 1e-9 && (th0[0] - 2.356194490192345).abs() < 1e-9);
    let (x1, y1, th1) = (arr(&p1, "x"), arr(&p1, "y"), arr(&p1, "theta"));
    assert!((x1[299] - 0.7).abs() < 1e-9 && y1[299].abs() < 1e-9);
    assert!((th1[299] - std::f64::consts::PI).abs() < 1e-9);
    // The cusp: both paths meet there, the car heading and the steering are continuous.
    let cusps: Array = get(&r, "cusps").dyn_into().unwrap();
    let c = cusps.get(0);
    assert!((num(&c, "x") - x0[299]).abs() < 1e-9 && (x1[0] - x0[299]).abs() < 1e-9);
    let (d0, d1) = (arr(&p0, "delta"), arr(&p1, "delta"));
    assert!((d0[299] - d1[0]).abs() < 1e-9 && (num(&c, "delta") - d0[299]).abs() < 1e-9);
    // Timing stops at the cusp.
    let t = get(&r, "timing");
    let (tt, v) = (arr(&t, "t"), arr(&t, "v"));
    let d = arr(&t, "durations");
    let k = tt.iter().position(|&x| (x - d[0]).abs() < 1e-9).unwrap();
    assert!(v[k].abs() < 1e-9 && v[1] < 0.0 && v[v.len() - 2] > 0.0);
    assert!((num(&r, "duration") - (d[0] + d[1])).abs() < 1e-9);
    assert_eq!(arr(&r, "z").len(), 12);
}

#[wasm_bindgen_test]
fn plan_parking_warm_start_round_trip() {
    let r = wasm::plan_parking(js(GARAGE), None).unwrap();
    let o = with(GARAGE, "start", r#"{"x": 7.2, "y": -6, "theta": 2.3}"#);
    Reflect::set(&o, &"warmStart".into(), &get(&r, "warmStart")).unwrap();
    let w = wasm::plan_parking(o, None).expect("warm re-plan");
    assert_eq!(get(&w, "warmStarted").as_bool(), Some(true));
    assert!(num(&w, "evaluations") < num(&r, "evaluations") / 5.0);
    let paths: Array = get(&w, "paths").dyn_into().unwrap();
    assert!((arr(&paths.get(0), "x")[0] - 7.2).abs() < 1e-9);
}

#[wasm_bindgen_test]
fn plan_parking_errors_are_readable() {
    let cases = [
        (with(GARAGE, "goal", r#"{"x": -3.0, "y": 0, "theta": 3.14}"#), "no collision-free maneuver with 3 paths or fewer: the goal pose overlaps obstacle 1"),
        (with(GARAGE, "maxPaths", "7"), "maxPaths must be between 1 and 3 (got 7)"),
        (with(GARAGE, "goalMode", r#""sideways""#), "options.goalMode: unknown variant `sideways`, expected one of `forward`, `backward`, `any`"),
        (with(GARAGE, "prefer", r#""cheapest""#), "options.prefer: unknown variant `cheapest`, expected `fewestPaths` or `lowestCost`"),
        (with(GARAGE, "car", r#"{"width": -1}"#), "car.width must be > 0 (got -1)"),
        (with(GARAGE, "car", r#"{"wheelbse": 2}"#), "options.car: unknown field `wheelbse`, expected one of `wheelbase`, `maxSteer`, `maxCurvatureRate`, `rearOverhang`, `frontOverhang`, `width`"),
        (with(GARAGE, "weights", "[0, 0, 0]"), "weights: at least one of λ1, λ2, λ3 must be > 0"),
        (with(GARAGE, "obstacles", "[[[0, 5], [1, 5]]]"), "obstacle 1 must have between 3 and 200 vertices (got 2)"),
        (with(GARAGE, "samples", "1"), "samples must be between 2 and 10000 (got 1)"),
        (with(GARAGE, "colour", "1"), "options: unknown field `colour`, expected one of `car`, `obstacles`, `bounds`, `start`, `goal`, `goalMode`, `weights`, `prefer`, `maxPaths`, `warmStart`, `speed`, `samples`, `eps`, `verifyEps`, `budget`"),
        (with(GARAGE, "car", r#"{"wheelbase": 1e-6}"#), "car.wheelbase must be between 0.1 and 100 m (got 0.000001)"),
        (with(GARAGE, "budget", r#"{"evaluations": 5}"#), "budget.evaluations must be between 100 and 1000000 (got 5)"),
        (with(GARAGE, "budget", r#"{"timeMs": -1}"#), "budget.timeMs must be > 0 (got -1)"),
    ];
    for (o, want) in cases {
        let e = wasm::plan_parking(o, None).expect_err(want);
        assert_eq!(message(e), want);
    }
    let e = wasm::plan_parking(JsValue::UNDEFINED, None).unwrap_err();
    assert_eq!(message(e), "an options object is required");
    // The module keeps working after errors.
    assert!(wasm::plan_parking(with(GARAGE, "maxPaths", "2"), None).is_ok());
}

#[wasm_bindgen_test]
fn plan_parking_prefer_lowest_cost_searches_every_number_of_paths() {
    let sequences = |r: &JsValue| -> Vec<String> {
        let a: Array = get(r, "attempts").dyn_into().unwrap();
        a.iter().map(|x| get(&x, "sequence").as_string().unwrap()).collect()
    };
    let fewest = wasm::plan_parking(js(GARAGE), None).unwrap();
    let lowest = wasm::plan_parking(with(GARAGE, "prefer", r#""lowestCost""#), None).unwrap();
    let three = |v: &[String]| v.iter().filter(|s| s.split(' ').count() == 3).count();
    // The thesis' rule stops at the 2-path "− +"; "lowestCost" also refines the 3-path patterns.
    assert_eq!(three(&sequences(&fewest)), 0, "{:?}", sequences(&fewest));
    assert!(three(&sequences(&lowest)) > 0, "{:?}", sequences(&lowest));
    assert!(num(&lowest, "cost") <= num(&fewest, "cost") * (1.0 + 1e-9));
    assert!(num(&lowest, "clearance") > 0.0);
}

#[wasm_bindgen_test]
fn parking_presets_are_plannable_options() {
    let p: Array = wasm::parking_presets().dyn_into().unwrap();
    assert_eq!(p.length(), 9);
    let ids: Vec<String> = p.iter().map(|q| get(&q, "id").as_string().unwrap()).collect();
    assert_eq!(ids[5..], ["parallel", "perpendicular", "garage", "three-point-turn"]);
    let first = p.get(0);
    assert_eq!(get(&first, "id").as_string().unwrap(), "thesis-garage");
    let opts = get(&first, "options");
    let start = get(&opts, "start");
    assert_eq!((num(&start, "x"), num(&start, "y")), (7.0, -6.0));
    assert_eq!(get(&opts, "goalMode").as_string().unwrap(), "forward");
    let obstacles: Array = get(&opts, "obstacles").dyn_into().unwrap();
    assert_eq!(obstacles.length(), 3);
    // The preset's options are accepted as they are (the tight garage needs 3 paths).
    let tight = p.get(4);
    let r = wasm::plan_parking(get(&tight, "options"), None).expect("tight garage plans");
    assert!(num(&r, "clearance") > 0.0);
}

#[wasm_bindgen_test]
fn plan_parking_results_carry_no_nan_or_infinity() {
    // #10: infeasible attempts have cost null (not NaN), and without obstacles clearance is null.
    let r = wasm::plan_parking(js(GARAGE), None).unwrap();
    let attempts: Array = get(&r, "attempts").dyn_into().unwrap();
    for a in attempts.iter() {
        let c = get(&a, "cost");
        if get(&a, "feasible").as_bool() == Some(true) {
            assert!(c.as_f64().is_some_and(f64::is_finite));
        } else {
            assert!(c.is_null(), "cost {c:?}");
        }
    }
    let free = js(r#"{"start": {"x": -8, "y": 0, "theta": 0}, "goal": {"x": 0, "y": 1, "theta": 0}, "maxPaths": 1}"#);
    let r = wasm::plan_parking(free, None).unwrap();
    assert!(get(&r, "clearance").is_null());
}

#[wasm_bindgen_test]
fn plan_parking_progress_and_budget() {
    // A progress callback is called with fractions in [0, 1]; returning false stops the search.
    let seen = Array::new();
    let f = js_sys::Function::new_with_args("p", "this.push(p.fraction); return this.length < 3;");
    let f = f.bind0(&seen);
    let res = wasm::plan_parking(js(GARAGE), Some(f));
    assert_eq!(seen.length(), 3);
    assert!(seen.iter().all(|v| v.as_f64().is_some_and(|x| (0.0..=1.0).contains(&x))));
    if let Err(e) = res {
        assert!(message(e).starts_with("the search was stopped"));
    }
    // A throwing callback stops it as well and the module keeps working.
    let throws = js_sys::Function::new_with_args("p", "throw new Error('no')");
    let _ = wasm::plan_parking(js(GARAGE), Some(throws));
    assert!(wasm::plan_parking(js(GARAGE), None).is_ok());
}

#[wasm_bindgen_test]
fn parking_scene_builds_the_four_families() {
    for (fam, seq_len) in [("parallel", 4), ("perpendicular", 4), ("garage", 6), ("three-point-turn", 2)] {
        let s = wasm::parking_scene(js(&format!(r#"{{"family": "{fam}"}}"#))).unwrap();
        assert_eq!(get(&s, "id").as_string().unwrap(), fam);
        let o = get(&s, "options");
        let obstacles: Array = get(&o, "obstacles").dyn_into().unwrap();
        assert_eq!(obstacles.length(), seq_len, "{fam}");
        assert_eq!(num(&get(&o, "car"), "wheelbase"), 2.6);
    }
    let e = wasm::parking_scene(js(r#"{"family": "parallel", "gap": 3}"#)).unwrap_err();
    assert_eq!(message(e), "gap must be between 4.50 and 17.60 m for this car (got 3)");
    let e = wasm::parking_scene(js(r#"{"family": "carwash"}"#)).unwrap_err();
    assert!(message(e).starts_with("options.family: unknown variant `carwash`"));
    let e = wasm::parking_scene(js(r#"{"family": "garage", "wdth": 3}"#)).unwrap_err();
    assert!(message(e).starts_with("options: unknown field `wdth`"));
    // A custom car changes the scene.
    let s = wasm::parking_scene(js(r#"{"family": "garage", "car": {"width": 1.6}}"#)).unwrap();
    assert_eq!(num(&get(&get(&s, "options"), "car"), "width"), 1.6);
}
