//! The options reader at the boundary (issue #10): JS exceptions raised while the options are
//! read, hostile values and huge inputs must come back as clear `Error`s and never damage the
//! instance.

use super::{get, js, message, num};
use js_sys::{Function, Object, Proxy, Reflect};
use kinolab::wasm;
use wasm_bindgen::JsValue;
use wasm_bindgen_test::wasm_bindgen_test;

const PATH: &str = r#"{"start":{"x":0,"y":0,"theta":0},"goal":{"x":4,"y":4,"theta":1.5707963267948966},"radius":1}"#;

fn kind(err: &JsValue) -> String {
    get(err, "kind").as_string().unwrap_or_default()
}

/// `options` with `key` replaced by a getter that throws.
fn with_throwing_getter(json: &str, key: &str) -> JsValue {
    let o = js(json);
    let desc = Object::new();
    let getter = Function::new_no_args("throw new Error('boom')");
    Reflect::set(&desc, &"get".into(), &getter).expect("set");
    Reflect::set(&desc, &"enumerable".into(), &JsValue::TRUE).expect("set");
    let target: &Object = o.unchecked_ref();
    Object::define_property(target, &key.into(), desc.unchecked_ref::<Object>());
    o
}

use wasm_bindgen::JsCast;

#[wasm_bindgen_test]
fn throwing_getters_never_damage_the_instance() {
    // Issue #10 item 1: 2,100 calls whose options throw while being read used to leave the
    // instance failing every call with "memory access out of bounds".
    let o = with_throwing_getter(PATH, "radius");
    for _ in 0..2100 {
        let e = wasm::dubins_path(o.clone()).expect_err("a throwing getter");
        assert_eq!(kind(&e), "invalid-input");
        let m = message(e);
        assert!(m.starts_with("options.radius: reading it threw"), "{m}");
        assert!(m.contains("boom"), "{m}");
    }
    let r = wasm::dubins_path(js(PATH)).expect("the README example still works");
    assert!((num(&r, "length") - 5.813437).abs() < 1e-6);
}

#[wasm_bindgen_test]
fn throwing_and_revoked_proxies_are_named() {
    // A Proxy whose `get` trap throws, nested as `goal`.
    let handler = Object::new();
    Reflect::set(&handler, &"get".into(), &Function::new_no_args("throw new TypeError('trap')")).expect("set");
    let proxy = Proxy::new(&js(r#"{"x":4,"y":4,"theta":0}"#), &handler);
    let o = js(PATH);
    Reflect::set(&o, &"goal".into(), &proxy).expect("set");
    let m = message(wasm::dubins_path(o).expect_err("proxy"));
    assert!(m.starts_with("options.goal"), "{m}");
    assert!(m.contains("trap"), "{m}");
    // A revoked Proxy as the whole options object.
    let revocable = Function::new_no_args("const r = Proxy.revocable({}, {}); r.revoke(); return r.proxy;")
        .call0(&JsValue::UNDEFINED)
        .expect("a revoked proxy");
    for _ in 0..500 {
        let e = wasm::eta3_spline(revocable.clone()).expect_err("revoked");
        assert_eq!(kind(&e), "invalid-input");
        assert!(message(e).starts_with("options"));
    }
    assert!(wasm::dubins_path(js(PATH)).is_ok());
}

#[wasm_bindgen_test]
fn deep_nesting_long_strings_and_odd_types_give_short_clear_messages() {
    let deep = Function::new_no_args("let v = 1; for (let i = 0; i < 4000; i++) v = [v]; return v;")
        .call0(&JsValue::UNDEFINED)
        .expect("nested");
    let o = js(PATH);
    Reflect::set(&o, &"radius".into(), &deep).expect("set");
    let e = wasm::dubins_path(o).expect_err("deep");
    assert_eq!(kind(&e), "invalid-input");
    // Refused before any copy, so the message does not depend on the caller's stack (a copy of
    // 4000 levels overflows when called from deep in a page's code).
    assert_eq!(message(e), "options.radius: nested too deeply");
    // 150 levels are copied, and then refused by their type.
    let deep = Function::new_no_args("let v = 1; for (let i = 0; i < 150; i++) v = [v]; return v;")
        .call0(&JsValue::UNDEFINED)
        .expect("nested");
    let o = js(PATH);
    Reflect::set(&o, &"radius".into(), &deep).expect("set");
    assert_eq!(message(wasm::dubins_path(o).expect_err("deep")), "options.radius: expected a finite number, got an array");

    // A 300,000-character string is described by its type, never echoed.
    let long = "x".repeat(300_000);
    let o = js(PATH);
    Reflect::set(&o, &"radius".into(), &JsValue::from_str(&long)).expect("set");
    let m = message(wasm::dubins_path(o).expect_err("long"));
    assert_eq!(m, "options.radius: expected a finite number, got a string");
    // An unknown key of that length is clipped.
    let o = js(PATH);
    Reflect::set(&o, &JsValue::from_str(&long), &JsValue::from_f64(1.0)).expect("set");
    let m = message(wasm::dubins_path(o).expect_err("long key"));
    assert!(m.starts_with("options: unknown field `xxx"), "{m}");
    assert!(m.chars().count() <= 300, "{} characters", m.chars().count());

    // Typed arrays, functions, BigInts, symbols: their type in words.
    let cases: [(&str, &str); 4] = [
        ("new Int32Array(2)", "options.goal.y: expected a finite number, got an array"),
        ("() => 1", "options.goal.y: expected a finite number, got a function"),
        ("10n", "options.goal.y: expected a finite number, got a BigInt"),
        ("Symbol('s')", "options.goal.y: expected a finite number, got a symbol"),
    ];
    for (expr, want) in cases {
        let v = Function::new_no_args(&format!("return {expr};")).call0(&JsValue::UNDEFINED).expect(expr);
        let o = js(PATH);
        Reflect::set(&get(&o, "goal"), &"y".into(), &v).expect("set");
        let e = wasm::dubins_path(o).expect_err(expr);
        assert_eq!(kind(&e), "invalid-input", "{expr}");
        assert_eq!(message(e), want, "{expr}");
    }
    // Not an object at all.
    for (v, want) in [
        (JsValue::from_f64(3.0), "options: expected an object, got a number"),
        (JsValue::from_str("{}"), "options: expected an object, got a string"),
        (JsValue::NULL, "an options object is required"),
    ] {
        assert_eq!(message(wasm::dubins_path(v).expect_err("not an object")), want);
    }
    // A cycle.
    let o = js(PATH);
    Reflect::set(&get(&o, "goal"), &"self".into(), &o).expect("set");
    let m = message(wasm::dubins_path(o).expect_err("cycle"));
    assert!(m.contains("cycle"), "{m}");
    assert!(wasm::dubins_path(js(PATH)).is_ok());
}

#[wasm_bindgen_test]
fn typed_arrays_are_accepted_where_arrays_of_numbers_are_expected() {
    let o = js(r#"{"start":{"x":0,"y":0,"theta":0},"end":{"x":10,"y":4,"theta":0.5}}"#);
    let eta = js_sys::Float64Array::from(&[11.0, 11.0][..]);
    Reflect::set(&o, &"eta".into(), &eta).expect("set");
    let r = wasm::eta3_spline(o).expect("a Float64Array for eta");
    let plain = wasm::eta3_spline(js(r#"{"start":{"x":0,"y":0,"theta":0},"end":{"x":10,"y":4,"theta":0.5},"eta":[11,11]}"#))
        .expect("plain");
    assert_eq!(num(&r, "length"), num(&plain, "length"));
    // `undefined` means "not given", as in JS.
    let o = js(PATH);
    Reflect::set(&o, &"samples".into(), &JsValue::UNDEFINED).expect("set");
    let r = wasm::dubins_path(o).expect("undefined samples");
    assert_eq!(get(&r, "x").unchecked_into::<js_sys::Float64Array>().length(), 200);
}

/// `JSON.parse(json)` with `key` of the object at `path` replaced by `value` (a JS expression).
fn with_value(json: &str, path: &[&str], expr: &str) -> JsValue {
    let o = js(json);
    let mut holder = o.clone();
    for k in &path[..path.len() - 1] {
        holder = get(&holder, k);
    }
    let v = Function::new_no_args(&format!("return {expr};")).call0(&JsValue::UNDEFINED).expect(expr);
    Reflect::set(&holder, &path[path.len() - 1].into(), &v).expect("set");
    o
}

#[wasm_bindgen_test]
fn a_struct_is_never_read_from_an_array() {
    // serde reads a struct from a sequence: `goal: [4, 4, 1.57]` was taken as x = 4, y = 4,
    // theta = 1.57 (fuzz finding of issue #10). Arrays and typed arrays where an object is
    // expected are now an error that names the field and lists the keys.
    for expr in ["[4, 4, 1.5707963267948966]", "new Float64Array([4, 4, 1.5707963267948966])", "[]", "[[1, 2]]"] {
        let e = wasm::dubins_path(with_value(PATH, &["goal"], expr)).expect_err(expr);
        assert_eq!(kind(&e), "invalid-input", "{expr}");
        assert_eq!(message(e), "options.goal: expected an object {x, y, theta}, got an array", "{expr}");
    }
    let eta = r#"{"start":{"x":0,"y":0,"theta":0},"end":{"x":10,"y":4,"theta":0.5},"eta":[11,11]}"#;
    let m = message(wasm::eta3_spline(with_value(eta, &["end"], "new Float32Array([1, 2, 3, 4, 5, 6])")).expect_err("typed array"));
    assert!(m.starts_with("options.end: expected an object {x, y, theta, "), "{m}");
    assert!(m.ends_with("got an array"), "{m}");
    let agv = r#"{"start":{"x":0,"y":0,"theta":0,"v":1,"a":-1},"end":{"x":16,"y":8,"theta":0,"v":3},"wheelbase":1.1,"vMax":3,"aMax":1,"jMax":0.5}"#;
    let m = message(wasm::agv_inversion(with_value(agv, &["start"], "[0, 0, 0, 1, -1]")).expect_err("array"));
    assert!(m.starts_with("options.start: expected an object {x, y, theta, v, a, delta, deltaRate}"), "{m}");
    // A wrong type at a struct names its keys too.
    let m = message(wasm::dubins_path(with_value(PATH, &["start"], "'origin'")).expect_err("string"));
    assert_eq!(m, "options.start: expected an object {x, y, theta}, got a string");
    // Fields that take arrays still do: η as an array or a typed array (the polygons, points
    // and grids of the other exports are read by their own tests in this suite).
    assert!(wasm::eta3_spline(with_value(eta, &["eta"], "new Float64Array([11, 11])")).is_ok());
    assert!(wasm::eta3_spline(js(eta)).is_ok());
}

#[wasm_bindgen_test]
fn every_proxy_trap_that_the_copy_meets_is_named() {
    // A `getOwnPropertyDescriptor` trap (JSON.stringify reads each key's descriptor) was not
    // located: "options: could not be read (Error: …)".
    for trap in ["get", "ownKeys", "getOwnPropertyDescriptor"] {
        let handler = Object::new();
        Reflect::set(&handler, &trap.into(), &Function::new_no_args("throw new Error('fuzz trap')")).expect("set");
        let proxy = Proxy::new(&js(r#"{"x":4,"y":4,"theta":0}"#), &handler);
        let o = js(PATH);
        Reflect::set(&o, &"goal".into(), &proxy).expect("set");
        let e = wasm::dubins_path(o).expect_err(trap);
        assert_eq!(kind(&e), "invalid-input");
        let m = message(e);
        assert!(m.starts_with("options.goal"), "{trap}: {m}");
        assert!(m.contains("fuzz trap"), "{trap}: {m}");
    }
    assert!(wasm::dubins_path(js(PATH)).is_ok());
}

#[wasm_bindgen_test]
fn dubins_sample_counts_stop_at_the_documented_maximum() {
    // 10⁶ samples (the former maximum) took 3–12 s per call; the maximum is now 10⁵.
    let e = wasm::dubins_path(with_value(PATH, &["samples"], "1e6")).expect_err("1e6 samples");
    assert_eq!(message(e), "samples must be between 2 and 100000 (got 1000000)");
    let r = wasm::dubins_path(with_value(PATH, &["samples"], "1e5")).expect("1e5 samples");
    assert_eq!(get(&r, "x").unchecked_into::<js_sys::Float64Array>().length(), 100_000);
    let plane = r#"{"start":{"x":0,"y":0,"z":0,"theta":0},"goal":{"x":400,"y":300,"z":250,"theta":3.14159},"radius":80,"speed":20,"climbRate":2,"samples":1000000}"#;
    assert_eq!(message(wasm::dubins_airplane(js(plane)).expect_err("1e6")), "samples must be between 2 and 100000 (got 1000000)");
    // A radius too small to represent, between equal points, is refused by name.
    let tiny = with_value(r#"{"start":{"x":1,"y":1,"theta":0},"goal":{"x":1,"y":1,"theta":2},"radius":1}"#, &["radius"], "5e-324");
    let m = message(wasm::dubins_path(tiny).expect_err("tiny radius"));
    assert!(m.starts_with("radius must be at least 1e-6 m (got 5e-324)"), "{m}");
}

#[wasm_bindgen_test]
fn a_symbol_or_a_function_is_never_taken_as_not_given() {
    // JSON.stringify drops such a key: `samples: Symbol()` was read as the default 200 samples
    // (and raceLine's `method: Symbol()` ran its default OCP for seconds).
    for (expr, got) in [("Symbol('s')", "a symbol"), ("() => 1", "a function")] {
        let e = wasm::dubins_path(with_value(PATH, &["samples"], expr)).expect_err(expr);
        assert_eq!(kind(&e), "invalid-input");
        assert_eq!(message(e), format!("options.samples: expected a whole number >= 0, got {got}"));
    }
    // `undefined` still means "not given".
    assert!(wasm::dubins_path(with_value(PATH, &["samples"], "undefined")).is_ok());
}

#[wasm_bindgen_test]
fn the_one_call_copy_and_the_result_tape_give_the_plain_result() {
    // The options copy (glue.js) takes one JSON.stringify for plain data and the marking copy
    // otherwise; the result is rebuilt from one tape. Whatever path a value takes, the result
    // must be the same as for plain options.
    let plain = wasm::dubins_path(js(PATH)).expect("plain");
    let length = num(&plain, "length");
    // A forwarding Proxy, a throwing getPrototypeOf trap (JSON.stringify never calls it), and
    // one object shared by two fields.
    let forwarding = Proxy::new(&js(r#"{"x":4,"y":4,"theta":1.5707963267948966}"#), &Object::new());
    let handler = Object::new();
    Reflect::set(&handler, &"getPrototypeOf".into(), &Function::new_no_args("throw new Error('never read')")).expect("set");
    let trapped = Proxy::new(&js(r#"{"x":0,"y":0,"theta":0}"#), &handler);
    for (field, value) in [("goal", JsValue::from(forwarding)), ("start", JsValue::from(trapped))] {
        let o = js(PATH);
        Reflect::set(&o, &field.into(), &value).expect("set");
        let r = wasm::dubins_path(o).unwrap_or_else(|e| panic!("{field}: {}", message(e)));
        assert_eq!(num(&r, "length"), length, "{field}");
    }
    let shared = js(r#"{"x":1,"y":2,"theta":0.5}"#);
    let o = js(PATH);
    Reflect::set(&o, &"start".into(), &shared).expect("set");
    Reflect::set(&o, &"goal".into(), &shared).expect("set");
    assert!(num(&wasm::dubins_path(o).expect("shared object"), "length").abs() < 1e-9);
    // A setter someone put on Object.prototype under a result key is never called: the key is
    // still an own property of the result.
    let pollute = Function::new_no_args(
        "Object.defineProperty(Object.prototype, 'length', { set() { throw new Error('polluted'); }, configurable: true });",
    );
    pollute.call0(&JsValue::UNDEFINED).expect("pollute");
    let r = wasm::dubins_path(js(PATH));
    Function::new_no_args("delete Object.prototype.length;").call0(&JsValue::UNDEFINED).expect("clean");
    let r = r.expect("a polluted prototype");
    let own = Reflect::get_own_property_descriptor(r.unchecked_ref::<Object>(), &"length".into()).expect("descriptor");
    assert!(!own.is_undefined(), "length is an own property");
    assert_eq!(num(&r, "length"), length);
    // Samples are Float64Arrays of the requested length, with the path's ends.
    let r = wasm::dubins_path(with_value(PATH, &["samples"], "200")).expect("200 samples");
    let x = get(&r, "x").dyn_into::<js_sys::Float64Array>().expect("Float64Array").to_vec();
    assert_eq!(x.len(), 200);
    assert!(x[0].abs() < 1e-12 && (x[199] - 4.0).abs() < 1e-9, "{} … {}", x[0], x[199]);
}

/// The JS half of the boundary (`src/wasm/glue.js`), called directly: this test crate gets its
/// own instance of the module, so the ids it sends do not touch the library's.
mod glue {
    use wasm_bindgen::prelude::*;

    #[wasm_bindgen(module = "/src/wasm/glue.js")]
    extern "C" {
        #[wasm_bindgen(catch, js_name = copyOptions)]
        pub fn test_copy_options(value: &JsValue) -> Result<JsValue, JsValue>;
        #[wasm_bindgen(catch, js_name = addKey)]
        pub fn test_add_key(id: u32, text: &str) -> Result<(), JsValue>;
        #[wasm_bindgen(catch, js_name = decode)]
        pub fn test_decode(tape: &[f64]) -> Result<JsValue, JsValue>;
    }
}

/// `copyOptions` of a JS expression, as text (or the message of what it threw).
fn copied(expr: &str) -> Result<String, String> {
    let v = Function::new_no_args(&format!("return {expr};")).call0(&JsValue::UNDEFINED).expect(expr);
    glue::test_copy_options(&v)
        .map(|t| t.as_string().expect("a string"))
        .map_err(|e| Reflect::get(&e, &"message".into()).ok().and_then(|m| m.as_string()).unwrap_or_default())
}

#[wasm_bindgen_test]
fn copy_options_marks_what_json_would_lose_and_refuses_what_no_copy_should_try() {
    // Plain data: exactly JSON.stringify.
    assert_eq!(copied(r#"({ a: 1.5, b: [1, 2], c: { d: "x", e: true } })"#).unwrap(), r#"{"a":1.5,"b":[1,2],"c":{"d":"x","e":true}}"#);
    // `undefined` is "not given", as in JSON.
    assert_eq!(copied("({ a: undefined, b: 1 })").unwrap(), r#"{"b":1}"#);
    // Non-finite numbers, functions, symbols and BigInts are marked, not turned into null or dropped.
    assert_eq!(
        copied("({ a: NaN, b: Infinity, c: -Infinity, d: () => 1, e: Symbol('s'), f: 1n })").unwrap(),
        "{\"a\":\"\\u0001NaN\",\"b\":\"\\u0001Infinity\",\"c\":\"\\u0001-Infinity\",\"d\":\"\\u0001a function\",\"e\":\"\\u0001a symbol\",\"f\":\"\\u0001a BigInt\"}"
    );
    // Typed arrays become arrays; one whose iterator throws is marked.
    assert_eq!(copied("({ eta: new Float64Array([11, 12.5]) })").unwrap(), r#"{"eta":[11,12.5]}"#);
    let broken = "(() => { const a = new Float64Array(2); a[Symbol.iterator] = () => { throw new Error('no'); }; return { eta: a }; })()";
    assert_eq!(copied(broken).unwrap(), "{\"eta\":\"\\u0001a typed array that could not be read\"}");
    // A shared object is copied twice, as JSON does.
    assert_eq!(copied("(() => { const p = { x: 1 }; return { a: p, b: p }; })()").unwrap(), r#"{"a":{"x":1},"b":{"x":1}}"#);
    // A throwing getPrototypeOf trap (JSON never calls it) changes nothing.
    assert_eq!(copied("({ p: new Proxy({ x: 2 }, { getPrototypeOf() { throw new Error('t'); } }) })").unwrap(), r#"{"p":{"x":2}}"#);
    // What no copy should attempt is refused up front, whatever the caller's stack.
    assert_eq!(copied("(() => { let v = 1; for (let i = 0; i < 4000; i++) v = [v]; return { r: v }; })()").unwrap_err(), "nested too deeply");
    assert_eq!(copied("({ a: new Array(2 ** 32 - 1) })").unwrap_err(), "an array is too long to read");
    // A cycle and a throwing getter come back as the exception JSON.stringify threw.
    assert!(copied("(() => { const o = {}; o.self = o; return o; })()").unwrap_err().contains("circular"));
    assert_eq!(copied("({ get x() { throw new Error('boom'); } })").unwrap_err(), "boom");
}

#[wasm_bindgen_test]
fn decode_rebuilds_each_tape_value_and_refuses_a_corrupt_tape() {
    use js_sys::{Array, Float64Array, Uint8Array};
    // Ids far above any the tests' own serializer would use.
    glue::test_add_key(100_000, "length").expect("addKey");
    glue::test_add_key(100_001, "LSL").expect("addKey");
    // { length: 2.5, word: "LSL", x: Float64Array [1, 2], ok: true, none: null, flags: Uint8Array [1, 0],
    //   parts: [3, "ab"], "long key": false }
    let tape = [
        9.0, 8.0,
        100_000.0, 3.0, 2.5,
        -1.0, 4.0, 119.0, 111.0, 114.0, 100.0, 5.0, 100_001.0,
        -1.0, 1.0, 120.0, 6.0, 2.0, 1.0, 2.0,
        -1.0, 2.0, 111.0, 107.0, 2.0,
        -1.0, 4.0, 110.0, 111.0, 110.0, 101.0, 0.0,
        -1.0, 5.0, 102.0, 108.0, 97.0, 103.0, 115.0, 7.0, 2.0, 1.0, 0.0,
        -1.0, 5.0, 112.0, 97.0, 114.0, 116.0, 115.0, 8.0, 2.0, 3.0, 3.0, 4.0, 2.0, 97.0, 98.0,
        -1.0, 8.0, 108.0, 111.0, 110.0, 103.0, 32.0, 107.0, 101.0, 121.0, 1.0,
    ];
    let v = glue::test_decode(&tape).expect("decode");
    assert_eq!(num(&v, "length"), 2.5);
    assert_eq!(get(&v, "word").as_string().as_deref(), Some("LSL"));
    let x = get(&v, "x").dyn_into::<Float64Array>().expect("Float64Array");
    assert_eq!(x.to_vec(), vec![1.0, 2.0]);
    // A copy, not a view of the tape.
    assert_eq!(x.buffer().byte_length(), 16);
    assert_eq!(get(&v, "ok"), JsValue::TRUE);
    assert!(get(&v, "none").is_null());
    assert_eq!(get(&v, "flags").dyn_into::<Uint8Array>().expect("Uint8Array").to_vec(), vec![1, 0]);
    let parts: Array = get(&v, "parts").dyn_into().expect("array");
    assert_eq!(parts.get(0).as_f64(), Some(3.0));
    assert_eq!(parts.get(1).as_string().as_deref(), Some("ab"));
    assert_eq!(get(&v, "long key"), JsValue::FALSE);
    // An unknown tag is an error, never a half-built value.
    let e = glue::test_decode(&[9.0, 1.0, 100_000.0, 42.0]).expect_err("corrupt");
    assert!(message(e).contains("corrupt result tape"));
}
