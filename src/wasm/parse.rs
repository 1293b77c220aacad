//! The one strict options reader of every export.
//!
//! An options object is copied to plain data by `JSON.stringify`, called through a *catching*
//! import, and parsed in Rust by `serde_json` into the export's options struct. This order is
//! what keeps the module healthy whatever a page passes (`../shared/PITFALLS.md`):
//! - no JavaScript runs while wasm frames are on the stack except inside catching imports, so
//!   a throwing getter, a throwing or revoked Proxy, a cycle or a `BigInt` comes back as a
//!   clear `Error` and can never leak the wasm shadow stack;
//! - unknown keys are rejected by `#[serde(deny_unknown_fields)]` on the options structs (which
//!   serde-wasm-bindgen ignored), so a typo such as `kapa` is reported, not ignored;
//! - a message names the field, says the expected type in words and describes the received
//!   value by its type, never by echoing it; it is at most [`MAX_MESSAGE`] characters.
//!
//! The copy (`copyOptions` in `glue.js`, one call) is a plain `JSON.stringify` for plain data;
//! anything else (NaN, ±Infinity, functions, symbols, `BigInt`s, typed arrays, objects with a
//! `toJSON`) is copied with a JS replacer that marks what JSON would lose, so that
//! `radius: NaN` is reported as NaN (not as `null`), a symbol is not taken as "not given", and
//! a `Float64Array` is accepted where an array of numbers is expected.

use crate::error::Error;
use js_sys::{Array, ArrayBuffer, Function, JsString, Reflect};
use serde::de::DeserializeOwned;
use std::fmt::Write as _;
use wasm_bindgen::prelude::*;
use wasm_bindgen::JsCast;

/// The longest message an options error may have (characters).
pub(crate) const MAX_MESSAGE: usize = 300;
/// Options larger than this, as JSON text, are refused before parsing (bytes).
const MAX_JSON: usize = 64 << 20;
/// How deep and how many values the walk that locates a throwing field visits.
const WALK_DEPTH: usize = 64;
const WALK_NODES: usize = 20_000;
/// Arrays longer than this are named by the walk when the copy fails (`JSON.stringify` gives
/// up on a sparse array of length 2³² − 1 with "Invalid string length").
const MAX_ARRAY_LENGTH: f64 = 1e7;
/// How deep the search for a marked value in the JSON text goes.
const MAX_MARKED_DEPTH: usize = 100;
/// Marks a value that JSON cannot carry (`\u{1}NaN`, `\u{1}a function`, …).
const MARK: char = '\u{1}';

#[wasm_bindgen(module = "/src/wasm/glue.js")]
extern "C" {
    /// The options as JSON text (plain data by one `JSON.stringify`, anything else with the
    /// marking replacer), or the exception the copy threw.
    #[wasm_bindgen(catch, js_name = copyOptions)]
    fn copy_options(value: &JsValue) -> Result<JsValue, JsValue>;
}

/// Reads an export's options into `T`, strictly (see the module docs). Every failure is an
/// `invalid-input` error that names the field.
pub(crate) fn parse<T: DeserializeOwned>(options: JsValue) -> Result<T, JsValue> {
    parse_named(options, "options")
}

/// As [`parse`], for a value that the messages call `name` (e.g. `"options.params"`).
pub(crate) fn parse_named<T: DeserializeOwned>(value: JsValue, name: &str) -> Result<T, JsValue> {
    parse_value(&value, name).map_err(|e| super::js_error(&e))
}

fn parse_value<T: DeserializeOwned>(value: &JsValue, name: &str) -> Result<T, Error> {
    if value.is_undefined() || value.is_null() {
        return Err(Error::invalid(if name == "options" { "an options object is required".to_string() } else { format!("{name} is required: an object") }));
    }
    if !value.is_object() || value.is_function() {
        return Err(invalid(format!("{name}: expected an object, got {}", js_type(value))));
    }
    // One copy in JavaScript (glue.js), parsed once; a copy that throws (a getter, a Proxy
    // trap, a cycle) is located by a walk that makes catching calls only.
    match copy_options(value) {
        Ok(text) => match text.as_string() {
            Some(text) => from_json::<T>(&text, name),
            None => Err(invalid(format!("{name}: could not be read"))),
        },
        Err(exception) => Err(invalid(locate_exception(value, name, &exception))),
    }
}

fn invalid(message: String) -> Error {
    Error::invalid(clip(&message, MAX_MESSAGE))
}

fn from_json<T: DeserializeOwned>(text: &str, name: &str) -> Result<T, Error> {
    if text.len() > MAX_JSON {
        return Err(invalid(format!(
            "{name} are too large ({} MB as JSON; the limit is {} MB)",
            text.len() >> 20,
            MAX_JSON >> 20
        )));
    }
    // One pass, tracking the path (through [`strict::Strict`], which refuses a struct written
    // as an array): a second, plain pass would double the code of every options type.
    let mut de = serde_json::Deserializer::from_str(text);
    let out: T = serde_path_to_error::deserialize(strict::Strict(&mut de)).map_err(|e| {
        let path = e.path().to_string();
        let mut field = if path == "." || path.is_empty() { name.to_string() } else { format!("{name}.{path}") };
        // serde buffers tagged enums, so a marked value inside one is reported at the enum:
        // find the marker's own place in the text.
        if e.inner().to_string().contains("\\u{1}") {
            if let Some(deeper) = find_marker(text, &field, name) {
                field = deeper;
            }
        }
        invalid(describe(&field, e.inner()))
    })?;
    de.end().map_err(|e| invalid(format!("{name}: {}", strip_position(&e.to_string()))))?;
    Ok(out)
}

/// The path (`name.a.b[2]`) of the first marked value (a NaN, a function, …) at or below
/// `field` in the JSON text.
fn find_marker(text: &str, field: &str, name: &str) -> Option<String> {
    fn dfs(v: &serde_json::Value, path: &mut String, depth: usize) -> bool {
        match v {
            serde_json::Value::String(s) => s.starts_with(MARK),
            serde_json::Value::Array(a) if depth < MAX_MARKED_DEPTH => a.iter().enumerate().any(|(i, x)| {
                let len = path.len();
                let _ = write!(path, "[{i}]");
                let found = dfs(x, path, depth + 1);
                if !found {
                    path.truncate(len);
                }
                found
            }),
            serde_json::Value::Object(m) if depth < MAX_MARKED_DEPTH => m.iter().any(|(k, x)| {
                let len = path.len();
                push_key(path, k);
                let found = dfs(x, path, depth + 1);
                if !found {
                    path.truncate(len);
                }
                found
            }),
            _ => false,
        }
    }
    let root: serde_json::Value = serde_json::from_str(text).ok()?;
    let mut path = name.to_string();
    // Walk down to `field` first, then search below it.
    let mut node = &root;
    for seg in field.strip_prefix(name)?.split(['.', '[']).filter(|s| !s.is_empty()) {
        let seg = seg.trim_end_matches(']');
        node = match node {
            serde_json::Value::Array(a) => a.get(seg.parse::<usize>().ok()?)?,
            serde_json::Value::Object(m) => m.get(seg)?,
            _ => return None,
        };
    }
    path.push_str(&field[name.len()..]);
    dfs(node, &mut path, 0).then_some(path)
}

/// The message of a serde_json error at `field`, in words.
fn describe(field: &str, e: &serde_json::Error) -> String {
    let raw = strip_position(&e.to_string());
    if raw.starts_with("recursion limit exceeded") {
        return format!("{field}: nested too deeply (more than 128 levels)");
    }
    if let Some(rest) = raw.strip_prefix("invalid type: ").or_else(|| raw.strip_prefix("invalid value: ")) {
        let (got, expected) = match rest.rfind(", expected ") {
            Some(i) => (&rest[..i], &rest[i + ", expected ".len()..]),
            None => (rest, ""),
        };
        let got = unexpected_words(got);
        // A NaN or an infinity where a number belongs reads as the core's own check does
        // ("start.x must be finite (got NaN)").
        let non_finite = match got.as_str() {
            "NaN" => Some("NaN"),
            "Infinity" => Some("inf"),
            "-Infinity" => Some("-inf"),
            _ => None,
        };
        if let (Some(v), "f64" | "f32") = (non_finite, expected.trim()) {
            let short = field.strip_prefix("options.").unwrap_or(field);
            return format!("{short} must be finite (got {v})");
        }
        return format!("{field}: expected {}, got {got}", expected_words(expected));
    }
    if let Some(rest) = raw.strip_prefix("missing field ") {
        return format!("{field}: missing field `{}`", clip(rest.trim_matches('`'), 40));
    }
    if let Some(rest) = raw.strip_prefix("unknown field ") {
        let (key, expected) = split_expected(rest);
        let key = key.trim_matches('`');
        // The path already ends with the unknown key: name the object that holds it.
        let holder = field.strip_suffix(key).and_then(|f| f.strip_suffix('.')).unwrap_or(field);
        return format!("{holder}: unknown field `{}`, expected {}", clip(key, 40), expected);
    }
    if let Some(rest) = raw.strip_prefix("unknown variant ") {
        let (key, expected) = split_expected(rest);
        let key = key.trim_matches('`');
        let got = if let Some(m) = key.strip_prefix(MARK) { m.to_string() } else { format!("`{}`", clip(key, 40)) };
        return format!("{field}: unknown variant {got}, expected {expected}");
    }
    if let Some(rest) = raw.strip_prefix("invalid length ") {
        let (n, expected) = split_expected(rest);
        return format!("{field}: expected {}, got {n} elements", expected_words(expected));
    }
    // A message of our own (a custom `Deserialize` impl) or serde's; keep it short.
    format!("{field}: {}", clip(&raw, 200))
}

fn split_expected(rest: &str) -> (&str, &str) {
    match rest.find(", expected ") {
        Some(i) => (&rest[..i], &rest[i + ", expected ".len()..]),
        None => (rest, "something else"),
    }
}

fn strip_position(msg: &str) -> String {
    match msg.rfind(" at line ") {
        Some(i) if msg[i..].contains(" column ") => msg[..i].to_string(),
        _ => msg.to_string(),
    }
}

/// serde's "expected …" in words.
fn expected_words(exp: &str) -> String {
    let exp = exp.trim();
    let word = match exp {
        "f64" | "f32" => "a finite number",
        "usize" | "u64" | "u32" | "u16" | "u8" => "a whole number >= 0",
        "isize" | "i64" | "i32" | "i16" | "i8" => "a whole number",
        "a boolean" => "true or false",
        "a string" | "a borrowed string" => "a string",
        "a sequence" => "an array",
        "unit" => "null",
        _ => "",
    };
    if !word.is_empty() {
        return word.to_string();
    }
    if let Some(name) = exp.strip_prefix("struct ") {
        return struct_words(name);
    }
    if let Some(n) = exp.strip_prefix("a tuple of size ").or_else(|| exp.strip_prefix("tuple of size ")) {
        return format!("an array of {n} values");
    }
    if let Some(n) = exp.strip_prefix("an array of length ") {
        return format!("an array of {n} values");
    }
    if exp.starts_with("enum ") || exp == "variant identifier" {
        return "one of the named values (a string)".to_string();
    }
    if exp.starts_with("internally tagged enum") {
        return "an object with a `kind`".to_string();
    }
    clip(exp, 80)
}

/// "an object with x, y, theta" for the shapes users meet most; "an object" otherwise.
fn struct_words(name: &str) -> String {
    let fields = match name {
        "Pose" | "PoseOptions" => "x, y, theta",
        "Pose3" => "x, y, z, theta",
        "EndOptions" => "x, y, theta (kappa, dkappa, ddkappa optional)",
        _ => "",
    };
    if fields.is_empty() {
        "an object".to_string()
    } else {
        format!("an object with {fields}")
    }
}

/// serde's description of the received value, reduced to its type.
fn unexpected_words(got: &str) -> String {
    let got = got.trim();
    if let Some(rest) = got.strip_prefix("string \"") {
        if let Some(mark) = rest.strip_prefix("\\u{1}") {
            return mark.trim_end_matches('"').to_string();
        }
        return "a string".to_string();
    }
    let words = [
        ("floating point", "a number"),
        ("integer", "a number"),
        ("boolean", "a boolean"),
        ("null", "null"),
        ("unit", "null"),
        ("sequence", "an array"),
        ("map", "an object"),
        ("char", "a string"),
    ];
    for (prefix, w) in words {
        if got.starts_with(prefix) {
            // Numbers of the wrong kind (a negative count, a fraction) say which.
            if prefix == "integer" && got.contains('-') {
                return "a negative number".to_string();
            }
            if prefix == "floating point" {
                return "a number with a fraction or out of range".to_string();
            }
            return w.to_string();
        }
    }
    "a value of another type".to_string()
}

/// The type of a JS value in words (never its contents).
pub(crate) fn js_type(v: &JsValue) -> &'static str {
    if v.is_undefined() {
        "undefined"
    } else if v.is_null() {
        "null"
    } else if let Some(x) = v.as_f64() {
        if x.is_nan() {
            "NaN"
        } else if x.is_infinite() {
            "an infinity"
        } else {
            "a number"
        }
    } else if v.is_string() {
        "a string"
    } else if v.as_bool().is_some() {
        "a boolean"
    } else if v.is_function() {
        "a function"
    } else if v.is_symbol() {
        "a symbol"
    } else if v.is_bigint() {
        "a BigInt"
    } else if ArrayBuffer::is_view(v) {
        "a typed array"
    } else {
        "an object"
    }
}

/// Where copying the options threw: walks the value with catching `Reflect` calls only and
/// names the first field whose reading throws (or the cycle / depth that stopped the copy).
fn locate_exception(value: &JsValue, name: &str, exception: &JsValue) -> String {
    let mut path = name.to_string();
    let mut budget = WALK_NODES;
    let mut seen: Vec<JsValue> = Vec::new();
    match walk(value, &mut path, 0, &mut budget, &mut seen) {
        Some(reason) => {
            if reason.starts_with("nested too deeply") {
                // Name the field, not the 64 levels below it.
                let cut = path.match_indices(['.', '[']).nth(name.matches('.').count() + 1).map_or(path.len(), |(i, _)| i);
                path.truncate(cut);
            }
            format!("{path}: {reason}")
        }
        None if exception_words(exception).starts_with("RangeError") => format!(
            "{name}: too large to copy ({}): an array or a string in it is far too long",
            exception_words(exception)
        ),
        None => format!("{name}: could not be read ({})", exception_words(exception)),
    }
}

fn walk(v: &JsValue, path: &mut String, depth: usize, budget: &mut usize, seen: &mut Vec<JsValue>) -> Option<String> {
    if !v.is_object() {
        return None;
    }
    if depth >= WALK_DEPTH {
        return Some("nested too deeply".to_string());
    }
    if *budget == 0 {
        return None;
    }
    *budget -= 1;
    if seen.iter().any(|s| s == v) {
        return Some("refers back to itself (a cycle)".to_string());
    }
    // A `toJSON` method runs during the copy.
    match Reflect::get(v, &JsValue::from_str("toJSON")) {
        Err(e) => return Some(format!("reading it threw ({})", exception_words(&e))),
        Ok(f) => {
            if let Some(f) = f.dyn_ref::<Function>() {
                if let Err(e) = f.call0(v) {
                    return Some(format!("its toJSON threw ({})", exception_words(&e)));
                }
            }
        }
    }
    let keys = match Reflect::own_keys(v) {
        Ok(k) => k,
        Err(e) => return Some(format!("reading it threw ({})", exception_words(&e))),
    };
    // `own_keys` did not throw, so `v` is no revoked Proxy and `Array.isArray` cannot throw.
    if Array::is_array(v) {
        let length = Reflect::get(v, &JsValue::from_str("length")).ok().and_then(|l| l.as_f64()).unwrap_or(0.0);
        if length > MAX_ARRAY_LENGTH {
            return Some(format!("an array of length {length} is too long to read (the limit is {MAX_ARRAY_LENGTH:e} elements)"));
        }
    }
    seen.push(v.clone());
    let object: &js_sys::Object = v.unchecked_ref();
    for key in keys.iter() {
        let Some(k) = key.as_string() else { continue };
        // `JSON.stringify` reads each key's descriptor (a Proxy's `getOwnPropertyDescriptor`
        // trap), then its value.
        if let Err(e) = Reflect::get_own_property_descriptor(object, &key) {
            push_key(path, &k);
            return Some(format!("reading it threw ({})", exception_words(&e)));
        }
        let child = match Reflect::get(v, &key) {
            Ok(c) => c,
            Err(e) => {
                push_key(path, &k);
                return Some(format!("reading it threw ({})", exception_words(&e)));
            }
        };
        if child.is_bigint() {
            push_key(path, &k);
            return Some("expected a finite number, got a BigInt".to_string());
        }
        let len = path.len();
        push_key(path, &k);
        if let Some(r) = walk(&child, path, depth + 1, budget, seen) {
            return Some(r);
        }
        path.truncate(len);
    }
    seen.pop();
    None
}

fn push_key(path: &mut String, key: &str) {
    if !key.is_empty() && key.bytes().all(|b| b.is_ascii_digit()) {
        let _ = write!(path, "[{}]", clip(key, 12));
    } else {
        let _ = write!(path, ".{}", clip(key, 40));
    }
}

/// A thrown JS value in a few words: an `Error`'s name and message (clipped), else its type.
fn exception_words(e: &JsValue) -> String {
    // Only catching reads: a thrown object may itself have throwing getters.
    if e.dyn_ref::<js_sys::Error>().is_some() {
        let read = |k: &str| Reflect::get(e, &JsValue::from_str(k)).ok().and_then(|v| v.as_string()).unwrap_or_default();
        return clip(&format!("{}: {}", read("name"), read("message")), 100);
    }
    if let Some(s) = e.dyn_ref::<JsString>() {
        return clip(&format!("\"{}\"", String::from(s)), 60);
    }
    format!("{} was thrown", js_type(e))
}

/// At most `max` characters of `s`, with an ellipsis when cut.
pub(crate) fn clip(s: &str, max: usize) -> String {
    if s.chars().count() <= max {
        return s.to_string();
    }
    let mut out: String = s.chars().take(max.saturating_sub(1)).collect();
    out.push('…');
    out
}

/// A deserializer wrapper that refuses to read a struct from a sequence.
///
/// serde's derived `Deserialize` of a struct accepts both a map and a sequence (the fields in
/// declaration order), so `end: [1, 2, 3]` would silently become `{x: 1, y: 2, theta: 3}`.
/// [`Strict`] wraps a deserializer and every nested one (through the visitors, sequence and map
/// accessors and seeds it hands out) and answers a sequence given to a struct's visitor with
/// serde's "invalid type: sequence, expected struct …" error. Arrays where the type is a
/// sequence, a tuple or a fixed-size array (`[f64; 2]` points, `Vec<f64>` η, polygons) are read
/// as before. Values that serde buffers first (internally tagged and untagged enums) are
/// re-read by serde's own buffer, past this wrapper: there a struct may still come from a
/// sequence.
mod strict {
    use serde::de::{self, DeserializeSeed, Deserializer, EnumAccess, MapAccess, SeqAccess, Unexpected, VariantAccess, Visitor};
    use std::fmt;

    /// The wrapped deserializer.
    pub(super) struct Strict<D>(pub(super) D);
    /// A wrapped visitor (`W<V>`), sequence or map accessor, enum or variant accessor, or seed.
    pub(super) struct W<T>(T);
    /// A struct's visitor: a sequence is an error. `fields` are the struct's keys (as serde
    /// names them, after `rename_all`), for the message.
    struct StructOnly<V> {
        visitor: V,
        fields: &'static [&'static str],
    }

    /// "an object {x, y, theta}" (or "an object" for a struct with many fields).
    fn object_words(f: &mut fmt::Formatter<'_>, fields: &[&str]) -> fmt::Result {
        let list = fields.join(", ");
        if fields.is_empty() || list.len() > 60 {
            f.write_str("an object")
        } else {
            write!(f, "an object {{{list}}}")
        }
    }

    macro_rules! forward_deserialize {
        ($($method:ident),*) => {$(
            fn $method<V: Visitor<'de>>(self, visitor: V) -> Result<V::Value, Self::Error> {
                self.0.$method(W(visitor))
            }
        )*};
    }

    impl<'de, D: Deserializer<'de>> Deserializer<'de> for Strict<D> {
        type Error = D::Error;
        forward_deserialize!(
            deserialize_any, deserialize_bool, deserialize_i8, deserialize_i16, deserialize_i32, deserialize_i64,
            deserialize_i128, deserialize_u8, deserialize_u16, deserialize_u32, deserialize_u64, deserialize_u128,
            deserialize_f32, deserialize_f64, deserialize_char, deserialize_str, deserialize_string, deserialize_bytes,
            deserialize_byte_buf, deserialize_option, deserialize_unit, deserialize_seq, deserialize_map,
            deserialize_identifier, deserialize_ignored_any
        );
        fn deserialize_unit_struct<V: Visitor<'de>>(self, name: &'static str, visitor: V) -> Result<V::Value, Self::Error> {
            self.0.deserialize_unit_struct(name, W(visitor))
        }
        fn deserialize_newtype_struct<V: Visitor<'de>>(self, name: &'static str, visitor: V) -> Result<V::Value, Self::Error> {
            self.0.deserialize_newtype_struct(name, W(visitor))
        }
        fn deserialize_tuple<V: Visitor<'de>>(self, len: usize, visitor: V) -> Result<V::Value, Self::Error> {
            self.0.deserialize_tuple(len, W(visitor))
        }
        fn deserialize_tuple_struct<V: Visitor<'de>>(self, name: &'static str, len: usize, visitor: V) -> Result<V::Value, Self::Error> {
            self.0.deserialize_tuple_struct(name, len, W(visitor))
        }
        fn deserialize_struct<V: Visitor<'de>>(
            self,
            name: &'static str,
            fields: &'static [&'static str],
            visitor: V,
        ) -> Result<V::Value, Self::Error> {
            self.0.deserialize_struct(name, fields, StructOnly { visitor: W(visitor), fields })
        }
        fn deserialize_enum<V: Visitor<'de>>(
            self,
            name: &'static str,
            variants: &'static [&'static str],
            visitor: V,
        ) -> Result<V::Value, Self::Error> {
            self.0.deserialize_enum(name, variants, W(visitor))
        }
        fn is_human_readable(&self) -> bool {
            self.0.is_human_readable()
        }
    }

    macro_rules! forward_visit {
        ($($method:ident($ty:ty)),*) => {$(
            fn $method<E: de::Error>(self, v: $ty) -> Result<Self::Value, E> {
                self.0.$method(v)
            }
        )*};
    }

    impl<'de, V: Visitor<'de>> Visitor<'de> for W<V> {
        type Value = V::Value;
        fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
            self.0.expecting(f)
        }
        forward_visit!(
            visit_bool(bool), visit_i8(i8), visit_i16(i16), visit_i32(i32), visit_i64(i64), visit_i128(i128),
            visit_u8(u8), visit_u16(u16), visit_u32(u32), visit_u64(u64), visit_u128(u128), visit_f32(f32),
            visit_f64(f64), visit_char(char), visit_str(&str), visit_borrowed_str(&'de str), visit_string(String),
            visit_bytes(&[u8]), visit_borrowed_bytes(&'de [u8]), visit_byte_buf(Vec<u8>)
        );
        fn visit_none<E: de::Error>(self) -> Result<Self::Value, E> {
            self.0.visit_none()
        }
        fn visit_unit<E: de::Error>(self) -> Result<Self::Value, E> {
            self.0.visit_unit()
        }
        fn visit_some<D: Deserializer<'de>>(self, d: D) -> Result<Self::Value, D::Error> {
            self.0.visit_some(Strict(d))
        }
        fn visit_newtype_struct<D: Deserializer<'de>>(self, d: D) -> Result<Self::Value, D::Error> {
            self.0.visit_newtype_struct(Strict(d))
        }
        fn visit_seq<A: SeqAccess<'de>>(self, seq: A) -> Result<Self::Value, A::Error> {
            self.0.visit_seq(W(seq))
        }
        fn visit_map<A: MapAccess<'de>>(self, map: A) -> Result<Self::Value, A::Error> {
            self.0.visit_map(W(map))
        }
        fn visit_enum<A: EnumAccess<'de>>(self, data: A) -> Result<Self::Value, A::Error> {
            self.0.visit_enum(W(data))
        }
    }

    /// serde_json reports a wrong type at a struct (a number, a string, null) with this
    /// visitor's `expecting`, and hands it a sequence or a map.
    impl<'de, V: Visitor<'de>> Visitor<'de> for StructOnly<V> {
        type Value = V::Value;
        fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
            object_words(f, self.fields)
        }
        /// The one refusal: a struct is an object, never an array.
        fn visit_seq<A: SeqAccess<'de>>(self, _seq: A) -> Result<Self::Value, A::Error> {
            Err(de::Error::invalid_type(Unexpected::Seq, &self))
        }
        fn visit_map<A: MapAccess<'de>>(self, map: A) -> Result<Self::Value, A::Error> {
            self.visitor.visit_map(map)
        }
        fn visit_enum<A: EnumAccess<'de>>(self, data: A) -> Result<Self::Value, A::Error> {
            self.visitor.visit_enum(data)
        }
        fn visit_newtype_struct<D: Deserializer<'de>>(self, d: D) -> Result<Self::Value, D::Error> {
            self.visitor.visit_newtype_struct(d)
        }
    }

    impl<'de, A: SeqAccess<'de>> SeqAccess<'de> for W<A> {
        type Error = A::Error;
        fn next_element_seed<T: DeserializeSeed<'de>>(&mut self, seed: T) -> Result<Option<T::Value>, Self::Error> {
            self.0.next_element_seed(W(seed))
        }
        fn size_hint(&self) -> Option<usize> {
            self.0.size_hint()
        }
    }

    impl<'de, A: MapAccess<'de>> MapAccess<'de> for W<A> {
        type Error = A::Error;
        fn next_key_seed<K: DeserializeSeed<'de>>(&mut self, seed: K) -> Result<Option<K::Value>, Self::Error> {
            self.0.next_key_seed(W(seed))
        }
        fn next_value_seed<V: DeserializeSeed<'de>>(&mut self, seed: V) -> Result<V::Value, Self::Error> {
            self.0.next_value_seed(W(seed))
        }
        fn size_hint(&self) -> Option<usize> {
            self.0.size_hint()
        }
    }

    impl<'de, A: EnumAccess<'de>> EnumAccess<'de> for W<A> {
        type Error = A::Error;
        type Variant = W<A::Variant>;
        fn variant_seed<S: DeserializeSeed<'de>>(self, seed: S) -> Result<(S::Value, Self::Variant), Self::Error> {
            self.0.variant_seed(W(seed)).map(|(v, variant)| (v, W(variant)))
        }
    }

    impl<'de, A: VariantAccess<'de>> VariantAccess<'de> for W<A> {
        type Error = A::Error;
        fn unit_variant(self) -> Result<(), Self::Error> {
            self.0.unit_variant()
        }
        fn newtype_variant_seed<S: DeserializeSeed<'de>>(self, seed: S) -> Result<S::Value, Self::Error> {
            self.0.newtype_variant_seed(W(seed))
        }
        fn tuple_variant<V: Visitor<'de>>(self, len: usize, visitor: V) -> Result<V::Value, Self::Error> {
            self.0.tuple_variant(len, W(visitor))
        }
        fn struct_variant<V: Visitor<'de>>(self, fields: &'static [&'static str], visitor: V) -> Result<V::Value, Self::Error> {
            self.0.struct_variant(fields, StructOnly { visitor: W(visitor), fields })
        }
    }

    impl<'de, S: DeserializeSeed<'de>> DeserializeSeed<'de> for W<S> {
        type Value = S::Value;
        fn deserialize<D: Deserializer<'de>>(self, d: D) -> Result<Self::Value, D::Error> {
            self.0.deserialize(Strict(d))
        }
    }
}
