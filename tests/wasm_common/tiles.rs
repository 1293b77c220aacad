//! `planTiles` through the JS boundary: a small corridor plan, the result's shape, the RRT
//! tree, "no path" as a result, and bad input (wrong cell count, start in an obstacle, NaN,
//! H < 1, unknown planner or pricing) as errors after which the module keeps working; exact
//! pricing.

use super::{arr, get, js, message, num};
use js_sys::Reflect;
use kinolab::wasm;
use wasm_bindgen::JsValue;
use wasm_bindgen_test::wasm_bindgen_test;

const CORRIDOR: &str = r#"{"grid":{"cols":6,"rows":1,"cellSize":4,"cells":[2,2,2,2,2,2]},
  "start":{"x":2,"y":2,"theta":0,"v":1},"goal":{"col":5,"row":0},"H":3}"#;

#[wasm_bindgen_test]
fn corridor_plan_reaches_the_goal_inside_the_channel() {
    let r = wasm::plan_tiles(js(CORRIDOR)).expect("valid options");
    assert_eq!(get(&r, "success").as_bool(), Some(true));
    assert!(get(&r, "reason").is_null());
    let (t, x, y, v) = (arr(&r, "t"), arr(&r, "x"), arr(&r, "y"), arr(&r, "v"));
    assert!(t.len() > 100 && t.len() == x.len() && x.len() == arr(&r, "omega").len());
    // Starts at the start, ends on the goal cell's entry edge x = 20, stays in the row.
    assert_eq!((x[0], y[0]), (2.0, 2.0));
    assert!((x.last().unwrap() - 20.0).abs() < 1e-9);
    assert!(y.iter().all(|&y| (0.0..=4.0).contains(&y)));
    assert!(v.iter().all(|&v| (0.25 - 1e-3..=2.0 + 1e-3).contains(&v)));
    // Cost = final time = Σ tile costs.
    let cost = num(&r, "cost");
    assert!((cost - t.last().unwrap()).abs() < 1e-9);
    let tiles: js_sys::Array = get(&r, "tiles").into();
    assert_eq!(tiles.length(), 5);
    let sum: f64 = tiles.iter().map(|t| num(&t, "cost")).sum();
    assert!((sum - cost).abs() < 1e-9);
    assert!(get(&tiles.get(0), "entry").is_null());
    let channel: js_sys::Array = get(&r, "channel").into();
    assert_eq!(channel.length(), 6);
    let stats = get(&r, "stats");
    assert!(num(&stats, "solves") > 0.0);
    assert!(get(&r, "tree").is_null());
}

#[wasm_bindgen_test]
fn rrt_returns_a_tree_and_no_path_is_a_result() {
    let o = js(CORRIDOR);
    Reflect::set(&o, &"planner".into(), &"rrt".into()).unwrap();
    Reflect::set(&o, &"maxNodes".into(), &JsValue::from_f64(3000.0)).unwrap();
    let r = wasm::plan_tiles(o).expect("valid options");
    let tree = get(&r, "tree");
    assert_eq!(arr(&tree, "parent")[0], -1.0);
    assert_eq!(arr(&tree, "x").len() as f64, num(&get(&r, "stats"), "nodes"));
    // A wall between start and goal.
    let r = wasm::plan_tiles(js(r#"{"grid":{"cols":3,"rows":1,"cellSize":4,"cells":[2,0,2]},
        "start":{"x":2,"y":2,"theta":0,"v":1},"goal":{"col":2,"row":0}}"#)).expect("no path is not an error");
    assert_eq!(get(&r, "success").as_bool(), Some(false));
    assert!(get(&r, "reason").as_string().unwrap().contains("cannot be reached"));
}

#[wasm_bindgen_test]
fn exact_pricing_plans_the_corridor_no_costlier_than_the_estimate() {
    let fast = wasm::plan_tiles(js(CORRIDOR)).expect("valid options");
    let o = js(CORRIDOR);
    Reflect::set(&o, &"pricing".into(), &"exact".into()).unwrap();
    let exact = wasm::plan_tiles(o).expect("valid options");
    assert_eq!(get(&exact, "success").as_bool(), Some(true));
    assert!(num(&exact, "cost") <= num(&fast, "cost") + 1e-9, "exact {} vs estimate {}", num(&exact, "cost"), num(&fast, "cost"));
    assert!((num(&exact, "cost") - arr(&exact, "t").last().unwrap()).abs() < 1e-9);
    let o = js(CORRIDOR);
    Reflect::set(&o, &"pricing".into(), &"guess".into()).unwrap();
    assert!(message(wasm::plan_tiles(o).expect_err("unknown pricing")).contains("options.pricing"));
}

#[wasm_bindgen_test]
fn bad_input_throws_and_the_module_keeps_working() {
    let cases: &[(&str, &str)] = &[
        (r#"{"grid":{"cols":3,"rows":1,"cellSize":4,"cells":[2,2]},"start":{"x":2,"y":2,"theta":0},"goal":{"col":2,"row":0}}"#, "grid.cells must have cols·rows = 3·1 = 3 values (got 2)"),
        (r#"{"grid":{"cols":3,"rows":1,"cellSize":4,"cells":[0,2,2]},"start":{"x":2,"y":2,"theta":0},"goal":{"col":2,"row":0}}"#, "is in an obstacle"),
        (r#"{"grid":{"cols":3,"rows":1,"cellSize":4,"cells":[2,2,2]},"start":{"x":2,"y":2,"theta":0},"goal":{"col":2,"row":0},"H":0}"#, "H must be between 1 and 6 (got 0)"),
        (r#"{"grid":{"cols":3,"rows":1,"cellSize":4,"cells":[2,2,2]},"start":{"x":2,"y":2,"theta":0},"goal":{"col":2,"row":0},"planner":"rrt*"}"#, "options.planner"),
        (r#"{"grid":{"cols":3,"rows":1,"cellSize":4,"cells":[2,2,2]},"start":{"x":2,"y":2,"theta":0},"goal":{"col":7,"row":0}}"#, "outside the 3×1 grid"),
        (r#"{"grid":{"cols":3,"rows":1,"cellSize":4,"cells":[2,-1,2]},"start":{"x":2,"y":2,"theta":0},"goal":{"col":2,"row":0}}"#, "grid.cells[1] (col 1, row 0) must be >= 0 (got -1)"),
    ];
    for (json, want) in cases {
        let msg = message(wasm::plan_tiles(js(json)).expect_err(json));
        assert!(msg.contains(want), "{json}: {msg:?} should contain {want:?}");
    }
    let o = js(CORRIDOR);
    Reflect::set(&get(&o, "start"), &"theta".into(), &JsValue::from_f64(f64::NAN)).unwrap();
    assert_eq!(message(wasm::plan_tiles(o).expect_err("NaN")), "start.theta must be finite (got NaN)");
    let err = wasm::plan_tiles(JsValue::UNDEFINED).expect_err("undefined");
    assert_eq!(get(&err, "kind").as_string().as_deref(), Some("invalid-input"));
    let r = wasm::plan_tiles(js(CORRIDOR)).expect("still works");
    assert_eq!(get(&r, "success").as_bool(), Some(true));
}
