//! The numbers-only entry points under the typed JS layer (`js/fast.js`): for the calls a page
//! makes many times a second (`dubinsPath`, `dubinsAirplane`, `eta3Spline`, `planVelocity`),
//! a `…Fast` export takes the options as plain numbers and writes the result as numbers into
//! one buffer in wasm memory, which the JS layer reads into a plain result object (or into the
//! previous one, reusing its `Float64Array`s). No object is walked, no JSON is built or parsed
//! and no string crosses on the way.
//!
//! The contract with `js/fast.js`:
//! - the JS layer writes the options' numbers into the input area (`fastInput()`: the address
//!   of 64 `f64`s in `fastMemory()`), then calls the `…Fast` export, which takes no argument
//!   (so that nothing a caller passes can be mis-converted) and reads them from there;
//! - a missing optional number is passed as NaN; strings (words, regimes, families) are written
//!   as label ids, their text read once per id with `fastLabel`;
//! - each `…Fast` export returns the result buffer's address (a byte offset into
//!   `fastMemory()`), or 0 when the call does not succeed for any reason; the JS layer then
//!   makes the ordinary call, which throws the ordinary error, so that both paths have the same
//!   errors;
//! - the layout of each result is written next to its export (`…::write_fast`), and read by
//!   the matching reader in `js/fast.js`, field by field in the same order. The tests compare
//!   both paths on random inputs (tests/e2e/fast-layer.test.mjs).

use super::tape;
use crate::error::Error;
use std::cell::RefCell;
use wasm_bindgen::prelude::*;

/// The size of the input area, in numbers.
const INPUTS: usize = 64;

thread_local! {
    /// The input area: the JS layer writes a call's numbers here.
    static INPUT: RefCell<[f64; INPUTS]> = const { RefCell::new([0.0; INPUTS]) };
    /// The result buffer, reused between calls.
    static BUFFER: RefCell<Vec<f64>> = const { RefCell::new(Vec::new()) };
}

/// The first `N` numbers of the input area.
pub(super) fn input<const N: usize>() -> [f64; N] {
    let mut out = [f64::NAN; N];
    INPUT.with(|i| {
        if let Ok(i) = i.try_borrow() {
            let n = N.min(INPUTS);
            out[..n].copy_from_slice(&i[..n]);
        }
    });
    out
}

/// Runs `write` into the cleared result buffer; its address, or 0 when `write` failed (the
/// buffer is then left empty) or wrote nothing.
pub(super) fn finish(write: impl FnOnce(&mut Vec<f64>) -> Result<(), Error>) -> usize {
    BUFFER.with(|b| {
        let Ok(mut buf) = b.try_borrow_mut() else { return 0 };
        buf.clear();
        match write(&mut buf) {
            Ok(()) if !buf.is_empty() => buf.as_ptr() as usize,
            _ => {
                buf.clear();
                0
            }
        }
    })
}

/// The number `v` given for a whole count, or `default` for NaN (not given); `None` when it is
/// not a whole number in `lo ..= hi`.
pub(super) fn count(v: f64, default: usize, lo: usize, hi: usize) -> Option<usize> {
    if v.is_nan() {
        return Some(default);
    }
    (v.fract() == 0.0 && v >= lo as f64 && v <= hi as f64).then_some(v as usize)
}

/// `Some(v)`, or `None` for NaN (not given).
pub(super) fn opt(v: f64) -> Option<f64> {
    (!v.is_nan()).then_some(v)
}

/// True when every number given is finite.
pub(super) fn finite(v: &[f64]) -> bool {
    v.iter().all(|x| x.is_finite())
}

/// The number of slots of the label cache.
const CACHED: usize = 64;

thread_local! {
    /// A cache in front of the label table, by the text's address and length: most labels are
    /// static strings (words, segment kinds, regimes, families), met at the same address on
    /// every call, and a text compared with the one kept in its slot costs less than a hash
    /// lookup in the table. A slot holds (address, text, id).
    static CACHE: RefCell<Vec<(usize, String, f64)>> = const { RefCell::new(Vec::new()) };
}

/// The cache slot of a text at address `at` with `len` bytes.
fn slot(at: usize, len: usize) -> usize {
    // Fibonacci hashing of the address (wasm32: 32 bits) to 6 bits.
    (((at ^ len.rotate_left(16)) as u32).wrapping_mul(0x9E37_79B9) >> 26) as usize % CACHED
}

/// The label id of `s` (see [`fastLabel`](fast_label)); an error when the label table is full.
pub(super) fn label(s: &str) -> Result<f64, Error> {
    let at = s.as_ptr() as usize;
    let k = slot(at, s.len());
    let hit = CACHE.with(|c| {
        let c = c.try_borrow().ok()?;
        let (p, text, id) = c.get(k)?;
        (*p == at && text == s).then_some(*id)
    });
    if let Some(id) = hit {
        return Ok(id);
    }
    let id = tape::label_id(s).ok_or_else(|| Error::numerical("the label table is full"))?;
    CACHE.with(|c| {
        if let Ok(mut c) = c.try_borrow_mut() {
            if c.len() < CACHED {
                c.resize(CACHED, (0, String::new(), f64::NAN));
            }
            if let Some(e) = c.get_mut(k) {
                e.0 = at;
                e.1.clear();
                e.1.push_str(s);
                e.2 = id;
            }
        }
    });
    Ok(id)
}

/// An optional value as `[0]` (none) or `[1, v]`.
pub(super) fn push_opt(buf: &mut Vec<f64>, v: Option<f64>) {
    match v {
        Some(v) => buf.extend([1.0, v]),
        None => buf.push(0.0),
    }
}

/// The address (a byte offset into `fastMemory()`) of the input area: 64 numbers that the JS
/// layer fills before it calls a `…Fast` export. Fixed for the life of the instance.
#[wasm_bindgen(js_name = fastInput)]
pub fn fast_input() -> usize {
    INPUT.with(|i| i.as_ptr() as usize)
}

/// The wasm memory (a `WebAssembly.Memory`) that the `…Fast` exports' addresses point into.
#[wasm_bindgen(js_name = fastMemory)]
pub fn fast_memory() -> JsValue {
    wasm_bindgen::memory()
}

/// The text of label `id` (a number), written by a `…Fast` export; `null` for anything else.
#[wasm_bindgen(js_name = fastLabel, unchecked_return_type = "string | null")]
pub fn fast_label(#[wasm_bindgen(unchecked_param_type = "number")] id: JsValue) -> JsValue {
    id.as_f64().and_then(tape::label_text).map_or(JsValue::NULL, |s| JsValue::from_str(&s))
}
