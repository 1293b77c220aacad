//! Results to JavaScript: one serde `Serializer` that turns a binding's result struct into a
//! plain JS object, so that a result is declared once (a `#[derive(Serialize, Tsify)]` struct
//! whose doc comments become its TypeScript) instead of being built key by key.
//!
//! The mapping is the one of the API conventions (DEVELOPERS.md):
//! - a struct or a map is a plain object (keys interned: cached JS strings); a field skipped by
//!   `skip_serializing_if` is absent;
//! - a number is a JS number, and `null` when it is not finite (a result never holds NaN or
//!   ±Infinity: "no value" is `null`); `None` and `()` are `null`;
//! - [`Samples`] (a `Vec<f64>` of samples) is a `Float64Array`, [`Flags`] a `Uint8Array`; other
//!   sequences and tuples are arrays;
//! - a unit enum variant is its (serde-renamed) name as a string; a variant with data is
//!   `{ name: data }` (serde's external tagging).

use js_sys::{Array, Float64Array, Object, Reflect, Uint8Array};
use serde::ser::{self, Impossible, Serialize};
use std::fmt;
use tsify::Tsify;
use wasm_bindgen::prelude::*;

/// The newtype name by which [`Samples`] tells this serializer to build a `Float64Array`.
const SAMPLES: &str = "\u{1}kinolab::Samples";

/// Sampled values of a result, delivered to JavaScript as a `Float64Array`.
#[derive(Debug, Clone, Default, PartialEq, Tsify)]
#[tsify(type = "Float64Array")]
pub(crate) struct Samples(pub(crate) Vec<f64>);

impl From<Vec<f64>> for Samples {
    fn from(v: Vec<f64>) -> Self {
        Samples(v)
    }
}

impl From<&[f64]> for Samples {
    fn from(v: &[f64]) -> Self {
        Samples(v.to_vec())
    }
}

impl FromIterator<f64> for Samples {
    fn from_iter<I: IntoIterator<Item = f64>>(iter: I) -> Self {
        Samples(iter.into_iter().collect())
    }
}

impl Serialize for Samples {
    fn serialize<S: ser::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        // Any other serializer sees a list of numbers.
        s.serialize_newtype_struct(SAMPLES, &self.0)
    }
}

/// Per-sample flags (1 or 0), delivered to JavaScript as a `Uint8Array`.
#[derive(Debug, Clone, Default, PartialEq, Tsify)]
#[tsify(type = "Uint8Array")]
pub(crate) struct Flags(pub(crate) Vec<u8>);

impl From<&[bool]> for Flags {
    fn from(v: &[bool]) -> Self {
        Flags(v.iter().map(|&b| u8::from(b)).collect())
    }
}

impl Serialize for Flags {
    fn serialize<S: ser::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        s.serialize_bytes(&self.0)
    }
}

/// `value` as a plain JS value (see the module documentation).
pub(crate) fn to_js<T: Serialize + ?Sized>(value: &T) -> Result<JsValue, JsValue> {
    value.serialize(JsSer).map_err(|e| {
        let err = js_sys::Error::new(&format!("the result could not be converted ({})", e.0));
        let _ = Reflect::set(&err, &"kind".into(), &"numerical".into());
        err.into()
    })
}

/// Why a value could not be converted (a bug in a result type, never user input).
#[derive(Debug)]
pub(crate) struct SerError(String);

impl fmt::Display for SerError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for SerError {}

impl ser::Error for SerError {
    fn custom<T: fmt::Display>(msg: T) -> Self {
        SerError(msg.to_string())
    }
}

fn key(k: &'static str) -> JsValue {
    JsValue::from_str(wasm_bindgen::intern(k))
}

fn set(obj: &Object, k: &JsValue, v: &JsValue) {
    let _ = Reflect::set(obj, k, v);
}

fn number(v: f64) -> JsValue {
    if v.is_finite() {
        JsValue::from_f64(v)
    } else {
        JsValue::NULL
    }
}

/// `{ variant: value }`.
fn tagged(variant: &'static str, value: JsValue) -> JsValue {
    let o = Object::new();
    set(&o, &key(variant), &value);
    o.into()
}

struct JsSer;

impl ser::Serializer for JsSer {
    type Ok = JsValue;
    type Error = SerError;
    type SerializeSeq = SeqSer;
    type SerializeTuple = SeqSer;
    type SerializeTupleStruct = SeqSer;
    type SerializeTupleVariant = SeqSer;
    type SerializeMap = MapSer;
    type SerializeStruct = StructSer;
    type SerializeStructVariant = StructSer;

    fn serialize_bool(self, v: bool) -> Result<JsValue, SerError> {
        Ok(JsValue::from_bool(v))
    }
    fn serialize_i8(self, v: i8) -> Result<JsValue, SerError> {
        Ok(JsValue::from_f64(v.into()))
    }
    fn serialize_i16(self, v: i16) -> Result<JsValue, SerError> {
        Ok(JsValue::from_f64(v.into()))
    }
    fn serialize_i32(self, v: i32) -> Result<JsValue, SerError> {
        Ok(JsValue::from_f64(v.into()))
    }
    fn serialize_i64(self, v: i64) -> Result<JsValue, SerError> {
        Ok(JsValue::from_f64(v as f64))
    }
    fn serialize_u8(self, v: u8) -> Result<JsValue, SerError> {
        Ok(JsValue::from_f64(v.into()))
    }
    fn serialize_u16(self, v: u16) -> Result<JsValue, SerError> {
        Ok(JsValue::from_f64(v.into()))
    }
    fn serialize_u32(self, v: u32) -> Result<JsValue, SerError> {
        Ok(JsValue::from_f64(v.into()))
    }
    fn serialize_u64(self, v: u64) -> Result<JsValue, SerError> {
        Ok(JsValue::from_f64(v as f64))
    }
    fn serialize_f32(self, v: f32) -> Result<JsValue, SerError> {
        Ok(number(v.into()))
    }
    fn serialize_f64(self, v: f64) -> Result<JsValue, SerError> {
        Ok(number(v))
    }
    fn serialize_char(self, v: char) -> Result<JsValue, SerError> {
        Ok(JsValue::from_str(v.encode_utf8(&mut [0; 4])))
    }
    fn serialize_str(self, v: &str) -> Result<JsValue, SerError> {
        Ok(JsValue::from_str(v))
    }
    fn serialize_bytes(self, v: &[u8]) -> Result<JsValue, SerError> {
        Ok(Uint8Array::from(v).into())
    }
    fn serialize_none(self) -> Result<JsValue, SerError> {
        Ok(JsValue::NULL)
    }
    fn serialize_some<T: Serialize + ?Sized>(self, v: &T) -> Result<JsValue, SerError> {
        v.serialize(self)
    }
    fn serialize_unit(self) -> Result<JsValue, SerError> {
        Ok(JsValue::NULL)
    }
    fn serialize_unit_struct(self, _: &'static str) -> Result<JsValue, SerError> {
        Ok(JsValue::NULL)
    }
    fn serialize_unit_variant(self, _: &'static str, _: u32, variant: &'static str) -> Result<JsValue, SerError> {
        Ok(key(variant))
    }
    fn serialize_newtype_struct<T: Serialize + ?Sized>(self, name: &'static str, v: &T) -> Result<JsValue, SerError> {
        if name == SAMPLES {
            let mut c = Collect(Vec::new());
            v.serialize(&mut c)?;
            return Ok(Float64Array::from(&c.0[..]).into());
        }
        v.serialize(self)
    }
    fn serialize_newtype_variant<T: Serialize + ?Sized>(
        self,
        _: &'static str,
        _: u32,
        variant: &'static str,
        v: &T,
    ) -> Result<JsValue, SerError> {
        Ok(tagged(variant, v.serialize(JsSer)?))
    }
    fn serialize_seq(self, _: Option<usize>) -> Result<SeqSer, SerError> {
        Ok(SeqSer { arr: Array::new(), variant: None })
    }
    fn serialize_tuple(self, _: usize) -> Result<SeqSer, SerError> {
        self.serialize_seq(None)
    }
    fn serialize_tuple_struct(self, _: &'static str, _: usize) -> Result<SeqSer, SerError> {
        self.serialize_seq(None)
    }
    fn serialize_tuple_variant(self, _: &'static str, _: u32, variant: &'static str, _: usize) -> Result<SeqSer, SerError> {
        Ok(SeqSer { arr: Array::new(), variant: Some(variant) })
    }
    fn serialize_map(self, _: Option<usize>) -> Result<MapSer, SerError> {
        Ok(MapSer { obj: Object::new(), key: None })
    }
    fn serialize_struct(self, _: &'static str, _: usize) -> Result<StructSer, SerError> {
        Ok(StructSer { obj: Object::new(), variant: None })
    }
    fn serialize_struct_variant(
        self,
        _: &'static str,
        _: u32,
        variant: &'static str,
        _: usize,
    ) -> Result<StructSer, SerError> {
        Ok(StructSer { obj: Object::new(), variant: Some(variant) })
    }
}

struct SeqSer {
    arr: Array,
    variant: Option<&'static str>,
}

impl SeqSer {
    fn push<T: Serialize + ?Sized>(&mut self, v: &T) -> Result<(), SerError> {
        self.arr.push(&v.serialize(JsSer)?);
        Ok(())
    }
    fn done(self) -> Result<JsValue, SerError> {
        Ok(match self.variant {
            Some(v) => tagged(v, self.arr.into()),
            None => self.arr.into(),
        })
    }
}

/// The four sequence-like serde traits, all building an array.
macro_rules! seq_like {
    ($($tr:ident::$method:ident),*) => {$(
        impl ser::$tr for SeqSer {
            type Ok = JsValue;
            type Error = SerError;
            fn $method<T: Serialize + ?Sized>(&mut self, v: &T) -> Result<(), SerError> {
                self.push(v)
            }
            fn end(self) -> Result<JsValue, SerError> {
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

struct MapSer {
    obj: Object,
    key: Option<JsValue>,
}

impl ser::SerializeMap for MapSer {
    type Ok = JsValue;
    type Error = SerError;
    fn serialize_key<T: Serialize + ?Sized>(&mut self, k: &T) -> Result<(), SerError> {
        self.key = Some(k.serialize(JsSer)?);
        Ok(())
    }
    fn serialize_value<T: Serialize + ?Sized>(&mut self, v: &T) -> Result<(), SerError> {
        let k = self.key.take().ok_or_else(|| SerError("a map value without its key".into()))?;
        set(&self.obj, &k, &v.serialize(JsSer)?);
        Ok(())
    }
    fn end(self) -> Result<JsValue, SerError> {
        Ok(self.obj.into())
    }
}

struct StructSer {
    obj: Object,
    variant: Option<&'static str>,
}

impl StructSer {
    fn field<T: Serialize + ?Sized>(&mut self, k: &'static str, v: &T) -> Result<(), SerError> {
        set(&self.obj, &key(k), &v.serialize(JsSer)?);
        Ok(())
    }
    fn done(self) -> Result<JsValue, SerError> {
        Ok(match self.variant {
            Some(v) => tagged(v, self.obj.into()),
            None => self.obj.into(),
        })
    }
}

/// The two struct-like serde traits, both building an object.
macro_rules! struct_like {
    ($($tr:ident),*) => {$(
        impl ser::$tr for StructSer {
            type Ok = JsValue;
            type Error = SerError;
            fn serialize_field<T: Serialize + ?Sized>(&mut self, k: &'static str, v: &T) -> Result<(), SerError> {
                self.field(k, v)
            }
            fn end(self) -> Result<JsValue, SerError> {
                self.done()
            }
        }
    )*};
}

struct_like!(SerializeStruct, SerializeStructVariant);

/// Collects the numbers of a [`Samples`] (a sequence of `f64`).
struct Collect(Vec<f64>);

fn not_samples() -> SerError {
    SerError("Samples holds numbers only".into())
}

/// Every method but `f64` and the sequence is refused.
macro_rules! refuse {
    ($($name:ident($($t:ty),*)),* $(,)?) => {
        $(fn $name(self, $(_: $t),*) -> Result<(), SerError> { Err(not_samples()) })*
    };
}

impl ser::Serializer for &mut Collect {
    type Ok = ();
    type Error = SerError;
    type SerializeSeq = Self;
    type SerializeTuple = Impossible<(), SerError>;
    type SerializeTupleStruct = Impossible<(), SerError>;
    type SerializeTupleVariant = Impossible<(), SerError>;
    type SerializeMap = Impossible<(), SerError>;
    type SerializeStruct = Impossible<(), SerError>;
    type SerializeStructVariant = Impossible<(), SerError>;

    fn serialize_f64(self, v: f64) -> Result<(), SerError> {
        self.0.push(v);
        Ok(())
    }
    fn serialize_seq(self, len: Option<usize>) -> Result<Self, SerError> {
        self.0.reserve(len.unwrap_or(0));
        Ok(self)
    }
    refuse!(
        serialize_bool(bool),
        serialize_i8(i8),
        serialize_i16(i16),
        serialize_i32(i32),
        serialize_i64(i64),
        serialize_u8(u8),
        serialize_u16(u16),
        serialize_u32(u32),
        serialize_u64(u64),
        serialize_f32(f32),
        serialize_char(char),
        serialize_str(&str),
        serialize_bytes(&[u8]),
        serialize_none(),
        serialize_unit(),
        serialize_unit_struct(&'static str),
        serialize_unit_variant(&'static str, u32, &'static str),
    );
    fn serialize_some<T: Serialize + ?Sized>(self, _: &T) -> Result<(), SerError> {
        Err(not_samples())
    }
    fn serialize_newtype_struct<T: Serialize + ?Sized>(self, _: &'static str, _: &T) -> Result<(), SerError> {
        Err(not_samples())
    }
    fn serialize_newtype_variant<T: Serialize + ?Sized>(
        self,
        _: &'static str,
        _: u32,
        _: &'static str,
        _: &T,
    ) -> Result<(), SerError> {
        Err(not_samples())
    }
    fn serialize_tuple(self, _: usize) -> Result<Self::SerializeTuple, SerError> {
        Err(not_samples())
    }
    fn serialize_tuple_struct(self, _: &'static str, _: usize) -> Result<Self::SerializeTupleStruct, SerError> {
        Err(not_samples())
    }
    fn serialize_tuple_variant(
        self,
        _: &'static str,
        _: u32,
        _: &'static str,
        _: usize,
    ) -> Result<Self::SerializeTupleVariant, SerError> {
        Err(not_samples())
    }
    fn serialize_map(self, _: Option<usize>) -> Result<Self::SerializeMap, SerError> {
        Err(not_samples())
    }
    fn serialize_struct(self, _: &'static str, _: usize) -> Result<Self::SerializeStruct, SerError> {
        Err(not_samples())
    }
    fn serialize_struct_variant(
        self,
        _: &'static str,
        _: u32,
        _: &'static str,
        _: usize,
    ) -> Result<Self::SerializeStructVariant, SerError> {
        Err(not_samples())
    }
}

impl ser::SerializeSeq for &mut Collect {
    type Ok = ();
    type Error = SerError;
    fn serialize_element<T: Serialize + ?Sized>(&mut self, v: &T) -> Result<(), SerError> {
        v.serialize(&mut **self)
    }
    fn end(self) -> Result<(), SerError> {
        Ok(())
    }
}
