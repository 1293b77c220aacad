//! Results to JavaScript in one crossing: a serde `Serializer` that writes a result as a *tape*
//! of `f64`s in wasm memory, which `decode` in `glue.js` rebuilds as plain JS values in one call.
//! Building the object from Rust instead costs a JS call per key and per value.
//!
//! Each value is a tag and its payload (the tags are those of `glue.js`):
//! - `NULL`, `FALSE`, `TRUE`; `NUM x` (finite; a non-finite number is `NULL`);
//! - `STR n c₁…cₙ` (UTF-16 code units), `KEY id` (a static string: a struct field or an enum
//!   variant, or a short string; numbered once per instance and sent once with `addKey`);
//! - `F64 n x₁…xₙ` ([`Samples`](super::to_js::Samples): a `Float64Array`), `U8 n b₁…bₙ`
//!   (bytes: a `Uint8Array`);
//! - `ARR n v₁…vₙ`; `OBJ n (k v)…` where `k ≥ 0` is a key id and `k = −1` is followed by the
//!   key's text (`n c₁…cₙ`, for long map keys).
//!
//! The mapping is the one of the API conventions (see `to_js`): absent optional fields, `null`
//! for "no value", external enum tagging (`{ variant: data }`).

use super::to_js::{SerError, SAMPLES};
use serde::ser::{self, Serialize};
use std::cell::{Cell, RefCell};
use std::collections::HashMap;
use std::hash::{BuildHasherDefault, Hasher};
use wasm_bindgen::prelude::*;

/// FNV-1a: the string tables below are looked up several times per call with short keys of our
/// own (field names, words, statuses), where std's SipHash costs more than the lookup is worth.
#[derive(Default)]
struct Fnv(u64);

impl Hasher for Fnv {
    fn finish(&self) -> u64 {
        self.0
    }
    fn write(&mut self, bytes: &[u8]) {
        let mut h = if self.0 == 0 { 0xcbf2_9ce4_8422_2325 } else { self.0 };
        for &b in bytes {
            h = (h ^ u64::from(b)).wrapping_mul(0x0000_0100_0000_01b3);
        }
        self.0 = h;
    }
}

type Table<K> = HashMap<K, u32, BuildHasherDefault<Fnv>>;

#[wasm_bindgen(module = "/src/wasm/glue.js")]
extern "C" {
    #[wasm_bindgen(catch, js_name = addKey)]
    fn add_key(id: u32, text: &str) -> Result<(), JsValue>;
    #[wasm_bindgen(catch)]
    fn decode(tape: &[f64]) -> Result<JsValue, JsValue>;
}

const NULL: f64 = 0.0;
const FALSE: f64 = 1.0;
const TRUE: f64 = 2.0;
const NUM: f64 = 3.0;
const STR: f64 = 4.0;
const KEY: f64 = 5.0;
const F64: f64 = 6.0;
const U8: f64 = 7.0;
const ARR: f64 = 8.0;
const OBJ: f64 = 9.0;

/// Short strings (word names, statuses, map keys such as "LSL") are numbered like the static
/// keys, so that they cross once per instance: at most this many, of at most this many bytes.
const MAX_TEXTS: usize = 4096;
const MAX_TEXT_LEN: usize = 32;

thread_local! {
    /// The static strings already sent to JS, by address and length.
    static KEYS: RefCell<Table<(usize, usize)>> = RefCell::new(Table::default());
    /// The short strings already sent to JS.
    static TEXTS: RefCell<Table<String>> = RefCell::new(Table::default());
    /// The next id (static keys and short strings share one numbering).
    static NEXT: Cell<u32> = const { Cell::new(0) };
    /// The tape, kept between calls so that its memory is reused.
    static TAPE: RefCell<Vec<f64>> = const { RefCell::new(Vec::new()) };
}

/// A new id for `text`, sent to JS.
fn send(text: &str) -> Result<u32, SerError> {
    let id = NEXT.with(|n| n.replace(n.get() + 1));
    add_key(id, text).map_err(|_| SerError("a key could not be sent".into()))?;
    Ok(id)
}

/// The id of a static string, sending it to JS the first time.
fn key_id(k: &'static str) -> Result<f64, SerError> {
    KEYS.with(|keys| {
        let mut keys = keys.borrow_mut();
        let at = (k.as_ptr() as usize, k.len());
        if let Some(&id) = keys.get(&at) {
            return Ok(f64::from(id));
        }
        let id = send(k)?;
        keys.insert(at, id);
        Ok(f64::from(id))
    })
}

/// The id of a short string (sent to JS the first time), or `None` for a long one or when the
/// table is full: it is then written as text.
fn text_id(s: &str) -> Result<Option<f64>, SerError> {
    if s.len() > MAX_TEXT_LEN {
        return Ok(None);
    }
    TEXTS.with(|texts| {
        let mut texts = texts.borrow_mut();
        if let Some(&id) = texts.get(s) {
            return Ok(Some(f64::from(id)));
        }
        if texts.len() >= MAX_TEXTS {
            return Ok(None);
        }
        let id = send(s)?;
        texts.insert(s.to_string(), id);
        Ok(Some(f64::from(id)))
    })
}

/// The id of a label of the fast path (src/wasm/fast.rs): a short text numbered once per
/// instance as [`text_id`] does, for texts of up to 512 bytes (messages too); `None` when the
/// table is full or JS could not be told.
pub(super) fn label_id(s: &str) -> Option<f64> {
    if s.len() > 512 {
        return None;
    }
    TEXTS.with(|texts| {
        let mut texts = texts.borrow_mut();
        if let Some(&id) = texts.get(s) {
            return Some(f64::from(id));
        }
        if texts.len() >= MAX_TEXTS {
            return None;
        }
        let id = send(s).ok()?;
        texts.insert(s.to_string(), id);
        Some(f64::from(id))
    })
}

/// The text of a short string's id (see [`label_id`]), if it is one.
pub(super) fn label_text(id: f64) -> Option<String> {
    TEXTS.with(|texts| texts.borrow().iter().find(|(_, &v)| f64::from(v) == id).map(|(k, _)| k.clone()))
}

/// `value` as a plain JS value, through the tape.
pub(crate) fn encode<T: Serialize + ?Sized>(value: &T) -> Result<JsValue, SerError> {
    let mut tape = TAPE.with(|t| std::mem::take(&mut *t.borrow_mut()));
    tape.clear();
    let written = value.serialize(&mut Tape(&mut tape));
    let out = written.and_then(|()| decode(&tape).map_err(|_| SerError("the result could not be rebuilt in JavaScript".into())));
    // Keep the buffer unless one huge result made it large.
    if tape.capacity() <= 1 << 20 {
        TAPE.with(|t| *t.borrow_mut() = tape);
    }
    out
}

struct Tape<'a>(&'a mut Vec<f64>);

impl Tape<'_> {
    fn text(&mut self, s: &str) {
        let at = self.0.len();
        self.0.push(0.0);
        self.0.extend(s.encode_utf16().map(f64::from));
        self.0[at] = (self.0.len() - at - 1) as f64;
    }
    /// A placeholder for a count, filled in by [`Tape::close`].
    fn open(&mut self, tag: f64) -> usize {
        self.0.push(tag);
        self.0.push(0.0);
        self.0.len() - 1
    }
    fn close(&mut self, at: usize, count: usize) {
        self.0[at] = count as f64;
    }
    /// `{ variant: … }` around a value: the object header and the key.
    fn variant(&mut self, variant: &'static str) -> Result<(), SerError> {
        self.0.extend([OBJ, 1.0]);
        let id = key_id(variant)?;
        self.0.push(id);
        Ok(())
    }
}

impl<'a, 'b> ser::Serializer for &'b mut Tape<'a> {
    type Ok = ();
    type Error = SerError;
    type SerializeSeq = Seq<'a, 'b>;
    type SerializeTuple = Seq<'a, 'b>;
    type SerializeTupleStruct = Seq<'a, 'b>;
    type SerializeTupleVariant = Seq<'a, 'b>;
    type SerializeMap = Seq<'a, 'b>;
    type SerializeStruct = Seq<'a, 'b>;
    type SerializeStructVariant = Seq<'a, 'b>;

    fn serialize_bool(self, v: bool) -> Result<(), SerError> {
        self.0.push(if v { TRUE } else { FALSE });
        Ok(())
    }
    fn serialize_i8(self, v: i8) -> Result<(), SerError> {
        self.serialize_f64(v.into())
    }
    fn serialize_i16(self, v: i16) -> Result<(), SerError> {
        self.serialize_f64(v.into())
    }
    fn serialize_i32(self, v: i32) -> Result<(), SerError> {
        self.serialize_f64(v.into())
    }
    fn serialize_i64(self, v: i64) -> Result<(), SerError> {
        self.serialize_f64(v as f64)
    }
    fn serialize_u8(self, v: u8) -> Result<(), SerError> {
        self.serialize_f64(v.into())
    }
    fn serialize_u16(self, v: u16) -> Result<(), SerError> {
        self.serialize_f64(v.into())
    }
    fn serialize_u32(self, v: u32) -> Result<(), SerError> {
        self.serialize_f64(v.into())
    }
    fn serialize_u64(self, v: u64) -> Result<(), SerError> {
        self.serialize_f64(v as f64)
    }
    fn serialize_f32(self, v: f32) -> Result<(), SerError> {
        self.serialize_f64(v.into())
    }
    fn serialize_f64(self, v: f64) -> Result<(), SerError> {
        if v.is_finite() {
            self.0.extend([NUM, v]);
        } else {
            self.0.push(NULL);
        }
        Ok(())
    }
    fn serialize_char(self, v: char) -> Result<(), SerError> {
        self.serialize_str(v.encode_utf8(&mut [0; 4]))
    }
    fn serialize_str(self, v: &str) -> Result<(), SerError> {
        match text_id(v)? {
            Some(id) => self.0.extend([KEY, id]),
            None => {
                self.0.push(STR);
                self.text(v);
            }
        }
        Ok(())
    }
    fn serialize_bytes(self, v: &[u8]) -> Result<(), SerError> {
        self.0.extend([U8, v.len() as f64]);
        self.0.extend(v.iter().map(|&b| f64::from(b)));
        Ok(())
    }
    fn serialize_none(self) -> Result<(), SerError> {
        self.0.push(NULL);
        Ok(())
    }
    fn serialize_some<T: Serialize + ?Sized>(self, v: &T) -> Result<(), SerError> {
        v.serialize(self)
    }
    fn serialize_unit(self) -> Result<(), SerError> {
        self.0.push(NULL);
        Ok(())
    }
    fn serialize_unit_struct(self, _: &'static str) -> Result<(), SerError> {
        self.0.push(NULL);
        Ok(())
    }
    fn serialize_unit_variant(self, _: &'static str, _: u32, variant: &'static str) -> Result<(), SerError> {
        let id = key_id(variant)?;
        self.0.extend([KEY, id]);
        Ok(())
    }
    fn serialize_newtype_struct<T: Serialize + ?Sized>(self, name: &'static str, v: &T) -> Result<(), SerError> {
        if name == SAMPLES {
            // The numbers in place: `F64 n x₁…xₙ`.
            let at = self.open(F64);
            v.serialize(Numbers(&mut *self.0))?;
            let n = self.0.len() - at - 1;
            self.close(at, n);
            return Ok(());
        }
        v.serialize(self)
    }
    fn serialize_newtype_variant<T: Serialize + ?Sized>(
        self,
        _: &'static str,
        _: u32,
        variant: &'static str,
        v: &T,
    ) -> Result<(), SerError> {
        self.variant(variant)?;
        v.serialize(self)
    }
    fn serialize_seq(self, _: Option<usize>) -> Result<Seq<'a, 'b>, SerError> {
        let at = self.open(ARR);
        Ok(Seq { tape: self, at, count: 0 })
    }
    fn serialize_tuple(self, _: usize) -> Result<Seq<'a, 'b>, SerError> {
        self.serialize_seq(None)
    }
    fn serialize_tuple_struct(self, _: &'static str, _: usize) -> Result<Seq<'a, 'b>, SerError> {
        self.serialize_seq(None)
    }
    fn serialize_tuple_variant(self, _: &'static str, _: u32, variant: &'static str, _: usize) -> Result<Seq<'a, 'b>, SerError> {
        self.variant(variant)?;
        self.serialize_seq(None)
    }
    fn serialize_map(self, _: Option<usize>) -> Result<Seq<'a, 'b>, SerError> {
        let at = self.open(OBJ);
        Ok(Seq { tape: self, at, count: 0 })
    }
    fn serialize_struct(self, _: &'static str, _: usize) -> Result<Seq<'a, 'b>, SerError> {
        self.serialize_map(None)
    }
    fn serialize_struct_variant(
        self,
        _: &'static str,
        _: u32,
        variant: &'static str,
        _: usize,
    ) -> Result<Seq<'a, 'b>, SerError> {
        self.variant(variant)?;
        self.serialize_map(None)
    }
}

/// An array or an object being written: its count is filled in at the end.
pub(crate) struct Seq<'a, 'b> {
    tape: &'b mut Tape<'a>,
    at: usize,
    count: usize,
}

impl Seq<'_, '_> {
    fn element<T: Serialize + ?Sized>(&mut self, v: &T) -> Result<(), SerError> {
        self.count += 1;
        v.serialize(&mut *self.tape)
    }
    fn field<T: Serialize + ?Sized>(&mut self, k: &'static str, v: &T) -> Result<(), SerError> {
        let id = key_id(k)?;
        self.tape.0.push(id);
        self.element(v)
    }
    fn done(self) -> Result<(), SerError> {
        self.tape.close(self.at, self.count);
        Ok(())
    }
}

/// The sequence-like serde traits: elements in order.
macro_rules! seq_like {
    ($($tr:ident::$method:ident),*) => {$(
        impl ser::$tr for Seq<'_, '_> {
            type Ok = ();
            type Error = SerError;
            fn $method<T: Serialize + ?Sized>(&mut self, v: &T) -> Result<(), SerError> {
                self.element(v)
            }
            fn end(self) -> Result<(), SerError> {
                self.done()
            }
        }
    )*};
}

seq_like!(
    SerializeSeq::serialize_element,
    SerializeTuple::serialize_element,
    SerializeTupleStruct::serialize_field,
    SerializeTupleVariant::serialize_field
);

/// The struct-like serde traits: a key id, then the value.
macro_rules! struct_like {
    ($($tr:ident),*) => {$(
        impl ser::$tr for Seq<'_, '_> {
            type Ok = ();
            type Error = SerError;
            fn serialize_field<T: Serialize + ?Sized>(&mut self, k: &'static str, v: &T) -> Result<(), SerError> {
                self.field(k, v)
            }
            fn end(self) -> Result<(), SerError> {
                self.done()
            }
        }
    )*};
}

struct_like!(SerializeStruct, SerializeStructVariant);

impl ser::SerializeMap for Seq<'_, '_> {
    type Ok = ();
    type Error = SerError;
    fn serialize_key<T: Serialize + ?Sized>(&mut self, k: &T) -> Result<(), SerError> {
        // A map key is written as text (`−1 n c₁…cₙ`): only strings are keys in JS.
        let text = k.serialize(KeyText)?;
        match text_id(&text)? {
            Some(id) => self.tape.0.push(id),
            None => {
                self.tape.0.push(-1.0);
                self.tape.text(&text);
            }
        }
        Ok(())
    }
    fn serialize_value<T: Serialize + ?Sized>(&mut self, v: &T) -> Result<(), SerError> {
        self.element(v)
    }
    fn end(self) -> Result<(), SerError> {
        self.done()
    }
}

/// Writes the numbers of a [`Samples`](super::to_js::Samples) bare (no tags).
struct Numbers<'c>(&'c mut Vec<f64>);

fn not_samples() -> SerError {
    SerError("Samples holds numbers only".into())
}

fn not_key() -> SerError {
    SerError("a map key must be a string or a number".into())
}

/// The serde methods a [`Numbers`] or a [`KeyText`] refuses.
macro_rules! refuse {
    ($err:ident; $($name:ident($($t:ty),*)),* $(,)?) => {
        $(fn $name(self, $(_: $t),*) -> Result<Self::Ok, SerError> { Err($err()) })*
    };
}

/// Every serde method that takes a value, a compound or a name, refused.
macro_rules! refuse_compounds {
    ($err:ident) => {
        fn serialize_some<T: Serialize + ?Sized>(self, _: &T) -> Result<Self::Ok, SerError> {
            Err($err())
        }
        fn serialize_newtype_struct<T: Serialize + ?Sized>(self, _: &'static str, _: &T) -> Result<Self::Ok, SerError> {
            Err($err())
        }
        fn serialize_newtype_variant<T: Serialize + ?Sized>(self, _: &'static str, _: u32, _: &'static str, _: &T) -> Result<Self::Ok, SerError> {
            Err($err())
        }
        fn serialize_tuple(self, _: usize) -> Result<Self::SerializeTuple, SerError> {
            Err($err())
        }
        fn serialize_tuple_struct(self, _: &'static str, _: usize) -> Result<Self::SerializeTupleStruct, SerError> {
            Err($err())
        }
        fn serialize_tuple_variant(self, _: &'static str, _: u32, _: &'static str, _: usize) -> Result<Self::SerializeTupleVariant, SerError> {
            Err($err())
        }
        fn serialize_map(self, _: Option<usize>) -> Result<Self::SerializeMap, SerError> {
            Err($err())
        }
        fn serialize_struct(self, _: &'static str, _: usize) -> Result<Self::SerializeStruct, SerError> {
            Err($err())
        }
        fn serialize_struct_variant(self, _: &'static str, _: u32, _: &'static str, _: usize) -> Result<Self::SerializeStructVariant, SerError> {
            Err($err())
        }
    };
}

impl ser::Serializer for Numbers<'_> {
    type Ok = ();
    type Error = SerError;
    type SerializeSeq = Self;
    type SerializeTuple = ser::Impossible<(), SerError>;
    type SerializeTupleStruct = ser::Impossible<(), SerError>;
    type SerializeTupleVariant = ser::Impossible<(), SerError>;
    type SerializeMap = ser::Impossible<(), SerError>;
    type SerializeStruct = ser::Impossible<(), SerError>;
    type SerializeStructVariant = ser::Impossible<(), SerError>;

    fn serialize_f64(self, v: f64) -> Result<(), SerError> {
        self.0.push(v);
        Ok(())
    }
    fn serialize_seq(self, len: Option<usize>) -> Result<Self, SerError> {
        self.0.reserve(len.unwrap_or(0));
        Ok(self)
    }
    refuse!(not_samples;
        serialize_bool(bool), serialize_i8(i8), serialize_i16(i16), serialize_i32(i32), serialize_i64(i64),
        serialize_u8(u8), serialize_u16(u16), serialize_u32(u32), serialize_u64(u64), serialize_f32(f32),
        serialize_char(char), serialize_str(&str), serialize_bytes(&[u8]), serialize_none(), serialize_unit(),
        serialize_unit_struct(&'static str), serialize_unit_variant(&'static str, u32, &'static str),
    );
    refuse_compounds!(not_samples);
}

impl ser::SerializeSeq for Numbers<'_> {
    type Ok = ();
    type Error = SerError;
    fn serialize_element<T: Serialize + ?Sized>(&mut self, v: &T) -> Result<(), SerError> {
        v.serialize(Numbers(&mut *self.0))
    }
    fn end(self) -> Result<(), SerError> {
        Ok(())
    }
}

/// A map key as text.
struct KeyText;

impl ser::Serializer for KeyText {
    type Ok = String;
    type Error = SerError;
    type SerializeSeq = ser::Impossible<String, SerError>;
    type SerializeTuple = ser::Impossible<String, SerError>;
    type SerializeTupleStruct = ser::Impossible<String, SerError>;
    type SerializeTupleVariant = ser::Impossible<String, SerError>;
    type SerializeMap = ser::Impossible<String, SerError>;
    type SerializeStruct = ser::Impossible<String, SerError>;
    type SerializeStructVariant = ser::Impossible<String, SerError>;

    fn serialize_str(self, v: &str) -> Result<String, SerError> {
        Ok(v.to_string())
    }
    fn serialize_char(self, v: char) -> Result<String, SerError> {
        Ok(v.to_string())
    }
    fn serialize_unit_variant(self, _: &'static str, _: u32, variant: &'static str) -> Result<String, SerError> {
        Ok(variant.to_string())
    }
    fn serialize_i64(self, v: i64) -> Result<String, SerError> {
        Ok(v.to_string())
    }
    fn serialize_u64(self, v: u64) -> Result<String, SerError> {
        Ok(v.to_string())
    }
    fn serialize_i32(self, v: i32) -> Result<String, SerError> {
        Ok(v.to_string())
    }
    fn serialize_u32(self, v: u32) -> Result<String, SerError> {
        Ok(v.to_string())
    }
    fn serialize_seq(self, _: Option<usize>) -> Result<Self::SerializeSeq, SerError> {
        Err(not_key())
    }
    refuse!(not_key;
        serialize_bool(bool), serialize_i8(i8), serialize_i16(i16), serialize_u8(u8), serialize_u16(u16),
        serialize_f32(f32), serialize_f64(f64), serialize_bytes(&[u8]), serialize_none(), serialize_unit(),
        serialize_unit_struct(&'static str),
    );
    refuse_compounds!(not_key);
}
