//! The scenario schema read through a handful of visitors, whatever the type: each schema
//! type describes itself as a [`Kind`] (a static table) and is built from the untyped [`Val`]
//! the visitors give. The derived `Deserialize` impls would instantiate the YAML reader
//! (serde-saphyr) and `serde_path_to_error`'s wrappers once per type — 1.3 MB of the browser
//! build — while these visitors instantiate it once per visitor.
//!
//! They make the same calls on the deserializer, accept the same input and fail with the same
//! errors, at the same field paths, as the derived impls read through
//! `serde_path_to_error` did (tests/compact_reader.rs compares the two on good and bad
//! files): a struct is `deserialize_struct` with serde_derive's field and sequence rules, an
//! enum `deserialize_enum` of unit variants, the untagged `SmoothSpec` and `NameOrList`
//! buffer the value (`deserialize_any`) and pick the first variant that fits, `Spanned<T>` is
//! serde-saphyr's own visitor replayed with a [`Kind`] for `T`, `benchmark.params` is
//! serde_json's map visitor. The path is tracked as `serde_path_to_error` tracks it: the
//! innermost value (map key, sequence index, enum variant) an error leaves is its path.

use serde::de::{self, DeserializeSeed, Deserializer, Error as _, IgnoredAny, IntoDeserializer, MapAccess, SeqAccess, Unexpected, Visitor};
use serde::Deserialize;
use serde_saphyr::{Location, Spanned};
use std::cell::RefCell;
use std::fmt;

/// What a schema type is, for the visitors.
#[derive(Debug)]
pub enum Kind {
    F64,
    U64,
    U32,
    Bool,
    Str,
    /// `[T; N]`.
    Array(usize, &'static Kind),
    Vec(&'static Kind),
    Option(&'static Kind),
    Spanned(&'static Kind),
    Struct(&'static StructDesc),
    /// An enum of unit variants.
    Enum(&'static EnumDesc),
    /// `SmoothSpec`: untagged `bool` or `f64`.
    Smooth,
    /// `NameOrList`: untagged `String` or `Vec<String>`.
    NameOrList,
    /// A ROS map's `negate`: untagged `bool` or `i64`.
    Flag,
    /// `serde_json::Map<String, Value>`.
    JsonMap,
    /// `serde_json::Value`.
    Json,
    /// Any YAML node, for its keys and spans only (`Val::Tree`, `Val::List` of spanned
    /// nodes, or `Val::None` for a scalar).
    Tree,
}

/// A struct with `deny_unknown_fields`: its name and fields (in declaration order).
#[derive(Debug)]
pub struct StructDesc {
    pub name: &'static str,
    pub expecting: &'static str,
    pub fields: &'static [&'static str],
    pub kinds: &'static [&'static Kind],
    /// The field has `#[serde(default)]`.
    pub defaulted: &'static [bool],
    /// `deny_unknown_fields` (otherwise unknown keys are skipped).
    pub deny_unknown: bool,
}

/// An enum of unit variants (their names as the file writes them).
#[derive(Debug)]
pub struct EnumDesc {
    pub name: &'static str,
    pub expecting: &'static str,
    pub variants: &'static [&'static str],
}

/// A value read for a [`Kind`].
#[derive(Debug)]
pub enum Val {
    /// A defaulted field that was not there.
    Missing,
    None,
    F64(f64),
    U64(u64),
    U32(u32),
    I64(i64),
    Bool(bool),
    Str(String),
    /// A sequence, an array or a list of names.
    List(Vec<Val>),
    /// A struct's fields, in declaration order.
    Fields(Vec<Val>),
    Variant(usize),
    /// A value and its two locations (boxed: `Val` stays small).
    Spanned(Box<(Val, Location, Location)>),
    Json(Box<serde_json::Map<String, serde_json::Value>>),
    Value(Box<serde_json::Value>),
    /// A mapping of [`Kind::Tree`]: its keys as text and their spanned nodes.
    Tree(Vec<(String, Val)>),
}

/// A schema type: its [`Kind`] and how it is built from the [`Val`] read for it.
pub trait Schema: Sized {
    const KIND: &'static Kind;
    /// `v` was read for [`Schema::KIND`] (never [`Val::Missing`]).
    fn from_val(v: Val) -> Self;
}

fn bad(v: &Val) -> ! {
    unreachable!("a value read for another kind: {v:?}")
}

/// The leaf kinds, each read into one [`Val`] variant (the JSON ones boxed).
macro_rules! leaf_schema {
    ($($t:ty: $kind:ident, $val:ident $(, $deref:tt)?;)*) => {$(
        impl Schema for $t {
            const KIND: &'static Kind = &Kind::$kind;
            fn from_val(v: Val) -> Self {
                match v {
                    Val::$val(x) => $($deref)? x,
                    v => bad(&v),
                }
            }
        }
    )*};
}

leaf_schema! {
    f64: F64, F64;
    u64: U64, U64;
    u32: U32, U32;
    bool: Bool, Bool;
    String: Str, Str;
    serde_json::Map<String, serde_json::Value>: JsonMap, Json, *;
    serde_json::Value: Json, Value, *;
}

impl<T: Schema> Schema for Option<T> {
    const KIND: &'static Kind = &Kind::Option(T::KIND);
    fn from_val(v: Val) -> Self {
        match v {
            Val::None | Val::Missing => None,
            v => Some(T::from_val(v)),
        }
    }
}

impl<T: Schema> Schema for Vec<T> {
    const KIND: &'static Kind = &Kind::Vec(T::KIND);
    fn from_val(v: Val) -> Self {
        match v {
            Val::List(items) => items.into_iter().map(T::from_val).collect(),
            v => bad(&v),
        }
    }
}

impl<T: Schema, const N: usize> Schema for [T; N] {
    const KIND: &'static Kind = &Kind::Array(N, T::KIND);
    fn from_val(v: Val) -> Self {
        match v {
            Val::List(items) => {
                let mut it = items.into_iter();
                std::array::from_fn(|_| T::from_val(it.next().expect("N items")))
            }
            v => bad(&v),
        }
    }
}

impl<T: Schema> Schema for Spanned<T> {
    const KIND: &'static Kind = &Kind::Spanned(T::KIND);
    fn from_val(v: Val) -> Self {
        match v {
            Val::Spanned(b) => {
                let (inner, referenced, defined) = *b;
                Spanned::new(T::from_val(inner), referenced, defined)
            }
            v => bad(&v),
        }
    }
}

/// A struct's field values, in declaration order.
pub fn fields(v: Val) -> std::vec::IntoIter<Val> {
    match v {
        Val::Fields(f) => f.into_iter(),
        v => bad(&v),
    }
}

/// A unit variant's index.
pub fn variant(v: Val) -> usize {
    match v {
        Val::Variant(i) => i,
        v => bad(&v),
    }
}

/// `impl Schema` for a struct with `deny_unknown_fields` (or, after its name,
/// `(allow_unknown)`: unknown keys skipped): each field `name: Type` and
/// whether it is `req`uired, `def`aulted (`Default::default()`) or `= (expr)` (its default).
#[macro_export]
#[doc(hidden)]
macro_rules! schema_struct {
    ($ty:ident { $($field:ident : $fty:ty = $mode:tt),* $(,)? }) => {
        $crate::schema_struct!($ty (true) { $($field: $fty = $mode),* });
    };
    ($ty:ident (allow_unknown) { $($field:ident : $fty:ty = $mode:tt),* $(,)? }) => {
        $crate::schema_struct!($ty (false) { $($field: $fty = $mode),* });
    };
    ($ty:ident ($deny:literal) { $($field:ident : $fty:ty = $mode:tt),* $(,)? }) => {
        impl $crate::yaml::compact::Schema for $ty {
            const KIND: &'static $crate::yaml::compact::Kind = &$crate::yaml::compact::Kind::Struct(&$crate::yaml::compact::StructDesc {
                name: stringify!($ty),
                expecting: concat!("struct ", stringify!($ty)),
                fields: &[$(stringify!($field)),*],
                kinds: &[$(<$fty as $crate::yaml::compact::Schema>::KIND),*],
                defaulted: &[$($crate::schema_struct!(@defaulted $mode)),*],
                deny_unknown: $deny,
            });
            fn from_val(v: $crate::yaml::compact::Val) -> Self {
                let mut it = $crate::yaml::compact::fields(v);
                $ty { $($field: {
                    let v = it.next().expect("every field");
                    $crate::schema_struct!(@value v, $fty, $mode)
                }),* }
            }
        }
    };
    (@defaulted req) => { false };
    (@defaulted $other:tt) => { true };
    (@value $v:ident, $fty:ty, req) => { <$fty as $crate::yaml::compact::Schema>::from_val($v) };
    (@value $v:ident, $fty:ty, def) => {
        match $v {
            $crate::yaml::compact::Val::Missing => Default::default(),
            v => <$fty as $crate::yaml::compact::Schema>::from_val(v),
        }
    };
    (@value $v:ident, $fty:ty, ($default:expr)) => {
        match $v {
            $crate::yaml::compact::Val::Missing => $default,
            v => <$fty as $crate::yaml::compact::Schema>::from_val(v),
        }
    };
}

/// `impl Schema` for an enum of unit variants: `Variant = "name"` (the file's spelling).
#[macro_export]
#[doc(hidden)]
macro_rules! schema_enum {
    ($ty:ty, $name:literal { $($variant:ident = $text:literal),* $(,)? }) => {
        impl $crate::yaml::compact::Schema for $ty {
            const KIND: &'static $crate::yaml::compact::Kind = &$crate::yaml::compact::Kind::Enum(&$crate::yaml::compact::EnumDesc {
                name: $name,
                expecting: concat!("enum ", $name),
                variants: &[$($text),*],
            });
            fn from_val(v: $crate::yaml::compact::Val) -> Self {
                const ALL: &[$ty] = &[$(<$ty>::$variant),*];
                ALL[$crate::yaml::compact::variant(v)]
            }
        }
    };
}

// --- paths ------------------------------------------------------------------------------

/// Where a value is, as `serde_path_to_error` chains it.
enum Chain<'a> {
    Root,
    Seq { parent: &'a Chain<'a>, index: usize },
    Map { parent: &'a Chain<'a>, key: String },
    Enum { parent: &'a Chain<'a>, variant: String },
    NonStringKey { parent: &'a Chain<'a> },
}

impl Chain<'_> {
    /// The path as `serde_path_to_error::Path` displays it.
    fn path(&self) -> String {
        enum Seg<'s> {
            Seq(usize),
            Key(&'s str),
            Unknown,
        }
        let mut segs = Vec::new();
        let mut c = self;
        loop {
            match c {
                Chain::Root => break,
                Chain::Seq { parent, index } => {
                    segs.push(Seg::Seq(*index));
                    c = parent;
                }
                Chain::Map { parent, key } | Chain::Enum { parent, variant: key } => {
                    segs.push(Seg::Key(key));
                    c = parent;
                }
                Chain::NonStringKey { parent } => {
                    segs.push(Seg::Unknown);
                    c = parent;
                }
            }
        }
        if segs.is_empty() {
            return ".".to_string();
        }
        let mut out = String::new();
        let mut sep = "";
        for s in segs.iter().rev() {
            if !matches!(s, Seg::Seq(_)) {
                out.push_str(sep);
            }
            match s {
                Seg::Seq(i) => out.push_str(&format!("[{i}]")),
                Seg::Key(k) => out.push_str(k),
                Seg::Unknown => out.push('?'),
            }
            sep = ".";
        }
        out
    }

    fn key<'a>(&'a self, key: Option<String>) -> Chain<'a> {
        match key {
            Some(key) => Chain::Map { parent: self, key },
            None => Chain::NonStringKey { parent: self },
        }
    }
}

/// The path of the first error (the innermost value it left).
#[derive(Default)]
pub struct Track(RefCell<Option<String>>);

impl Track {
    fn trigger<E>(&self, chain: &Chain, e: E) -> E {
        let mut p = self.0.borrow_mut();
        if p.is_none() {
            *p = Some(chain.path());
        }
        e
    }

    /// The path, `.` when none was recorded (as `serde_path_to_error` shows it).
    pub fn path(self) -> String {
        self.0.into_inner().unwrap_or_else(|| ".".to_string())
    }
}

/// Read a value of `kind` from `d`, tracking the error path in `track`.
pub fn read<'de, D: Deserializer<'de>>(kind: &'static Kind, d: D, track: &Track) -> Result<Val, D::Error> {
    Seed { kind, chain: &Chain::Root, track, prepended: false }.deserialize(d)
}

#[derive(Clone, Copy)]
struct Ctx<'a> {
    chain: &'a Chain<'a>,
    track: &'a Track,
}

/// A value of `kind` at `chain`.
struct Seed<'a> {
    kind: &'static Kind,
    chain: &'a Chain<'a>,
    track: &'a Track,
    /// The map this value is read from had its first key taken (serde-saphyr's
    /// `PrependMapAccess`): that key's errors are the map's.
    prepended: bool,
}

impl<'de> DeserializeSeed<'de> for Seed<'_> {
    type Value = Val;

    fn deserialize<D: Deserializer<'de>>(self, d: D) -> Result<Val, D::Error> {
        let cx = Ctx { chain: self.chain, track: self.track };
        let r = match self.kind {
            Kind::F64 => f64::deserialize(d).map(Val::F64),
            Kind::U64 => u64::deserialize(d).map(Val::U64),
            Kind::U32 => u32::deserialize(d).map(Val::U32),
            Kind::Bool => bool::deserialize(d).map(Val::Bool),
            Kind::Str => String::deserialize(d).map(Val::Str),
            Kind::Option(k) => d.deserialize_option(OptionV { kind: k, cx }),
            Kind::Array(n, k) => d.deserialize_tuple(*n, ArrayV { n: *n, kind: k, cx }),
            Kind::Vec(k) => d.deserialize_seq(VecV { kind: k, cx }),
            Kind::Struct(s) => d.deserialize_struct(s.name, s.fields, StructV { desc: s, cx, prepended: self.prepended }),
            Kind::Enum(e) => d.deserialize_enum(e.name, e.variants, EnumV { desc: e, cx }),
            Kind::Spanned(k) => d.deserialize_newtype_struct("__yaml_spanned", SpannedV { kind: k, cx }),
            Kind::Smooth => d.deserialize_any(AnyV { cx }).and_then(|c| match c {
                Lite::Bool(b) => Ok(Val::Bool(b)),
                Lite::U64(x) => Ok(Val::F64(x as f64)),
                Lite::I64(x) => Ok(Val::F64(x as f64)),
                Lite::F64(x) => Ok(Val::F64(x)),
                _ => Err(D::Error::custom("data did not match any variant of untagged enum SmoothSpec")),
            }),
            Kind::NameOrList => d.deserialize_any(AnyV { cx }).and_then(|c| match c {
                Lite::Str(s) => Ok(Val::Str(s)),
                Lite::Strs(v) => Ok(Val::List(v.into_iter().map(Val::Str).collect())),
                _ => Err(D::Error::custom("data did not match any variant of untagged enum NameOrList")),
            }),
            Kind::Flag => d.deserialize_any(AnyV { cx }).and_then(|c| match c {
                Lite::Bool(b) => Ok(Val::Bool(b)),
                Lite::I64(x) => Ok(Val::I64(x)),
                Lite::U64(x) if i64::try_from(x).is_ok() => Ok(Val::I64(x as i64)),
                _ => Err(D::Error::custom("data did not match any variant of untagged enum Flag")),
            }),
            Kind::JsonMap => d.deserialize_map(JsonMapV { cx }),
            Kind::Json => d.deserialize_any(JsonV { cx }).map(|v| Val::Value(Box::new(v))),
            Kind::Tree => d.deserialize_any(TreeV { cx }),
        };
        r.map_err(|e| self.track.trigger(self.chain, e))
    }
}

/// A seed of a plain `Deserialize` type whose errors are at `chain`.
struct Plain<'a, T> {
    cx: Ctx<'a>,
    _t: std::marker::PhantomData<T>,
}

impl<'a, T> Plain<'a, T> {
    fn at(chain: &'a Chain<'a>, track: &'a Track) -> Self {
        Plain { cx: Ctx { chain, track }, _t: std::marker::PhantomData }
    }
}

impl<'de, T: Deserialize<'de>> DeserializeSeed<'de> for Plain<'_, T> {
    type Value = T;
    fn deserialize<D: Deserializer<'de>>(self, d: D) -> Result<T, D::Error> {
        T::deserialize(d).map_err(|e| self.cx.track.trigger(self.cx.chain, e))
    }
}

/// serde's `Option<T>` visitor.
struct OptionV<'a> {
    kind: &'static Kind,
    cx: Ctx<'a>,
}

impl<'de> Visitor<'de> for OptionV<'_> {
    type Value = Val;
    fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
        f.write_str("option")
    }
    fn visit_unit<E: de::Error>(self) -> Result<Val, E> {
        Ok(Val::None)
    }
    fn visit_none<E: de::Error>(self) -> Result<Val, E> {
        Ok(Val::None)
    }
    fn visit_some<D: Deserializer<'de>>(self, d: D) -> Result<Val, D::Error> {
        Seed { kind: self.kind, chain: self.cx.chain, track: self.cx.track, prepended: false }.deserialize(d)
    }
}

/// Elements of a sequence at `cx`, each of `kind`, until `n` (or the end when `None`).
fn elements<'de, A: SeqAccess<'de>>(seq: &mut A, kind: &'static Kind, cx: Ctx, index: usize) -> Result<Option<Val>, A::Error> {
    let chain = Chain::Seq { parent: cx.chain, index };
    seq.next_element_seed(Seed { kind, chain: &chain, track: cx.track, prepended: false }).map_err(|e| cx.track.trigger(cx.chain, e))
}

/// serde's `[T; N]` visitor.
struct ArrayV<'a> {
    n: usize,
    kind: &'static Kind,
    cx: Ctx<'a>,
}

impl<'de> Visitor<'de> for ArrayV<'_> {
    type Value = Val;
    fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
        write!(f, "an array of length {}", self.n)
    }
    fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<Val, A::Error> {
        let mut out = Vec::with_capacity(self.n);
        for i in 0..self.n {
            match elements(&mut seq, self.kind, self.cx, i)? {
                Some(v) => out.push(v),
                None => return Err(A::Error::invalid_length(i, &self)),
            }
        }
        Ok(Val::List(out))
    }
}

/// serde's `Vec<T>` visitor.
struct VecV<'a> {
    kind: &'static Kind,
    cx: Ctx<'a>,
}

impl<'de> Visitor<'de> for VecV<'_> {
    type Value = Val;
    fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
        f.write_str("a sequence")
    }
    fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<Val, A::Error> {
        let mut out = Vec::with_capacity(seq.size_hint().unwrap_or(0).min(4096));
        let mut i = 0;
        while let Some(v) = elements(&mut seq, self.kind, self.cx, i)? {
            out.push(v);
            i += 1;
        }
        Ok(Val::List(out))
    }
}

/// serde_derive's visitor of a struct with `deny_unknown_fields`.
struct StructV<'a> {
    desc: &'static StructDesc,
    cx: Ctx<'a>,
    prepended: bool,
}

impl<'de> Visitor<'de> for StructV<'_> {
    type Value = Val;
    fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
        f.write_str(self.desc.expecting)
    }

    fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<Val, A::Error> {
        let d = self.desc;
        let mut out = Vec::with_capacity(d.fields.len());
        for (i, kind) in d.kinds.iter().enumerate() {
            match elements(&mut seq, kind, self.cx, i)? {
                Some(v) => out.push(v),
                None if d.defaulted[i] => out.push(Val::Missing),
                None => {
                    let n = d.fields.len();
                    let expecting = format!("{} with {n} element{}", d.expecting, if n == 1 { "" } else { "s" });
                    return Err(A::Error::invalid_length(i, &expecting.as_str()));
                }
            }
        }
        Ok(Val::Fields(out))
    }

    fn visit_map<A: MapAccess<'de>>(self, mut map: A) -> Result<Val, A::Error> {
        let d = self.desc;
        let cx = self.cx;
        let mut vals: Vec<Option<Val>> = d.fields.iter().map(|_| None).collect();
        let mut first = self.prepended;
        loop {
            let mut key = None;
            let index = match map.next_key_seed(Cap { v: FieldV(d), key: &mut key }) {
                Ok(Some(i)) => i,
                Ok(None) => break,
                Err(e) if first => return Err(cx.track.trigger(cx.chain, e)),
                Err(e) => return Err(cx.track.trigger(&cx.chain.key(key), e)),
            };
            first = false;
            if index == d.fields.len() {
                // An unknown key of a struct that allows them: its value skipped.
                next_plain::<A, IgnoredAny>(&mut map, cx, key)?;
                continue;
            }
            if vals[index].is_some() {
                return Err(A::Error::duplicate_field(d.fields[index]));
            }
            let chain = cx.chain.key(key);
            let v = map
                .next_value_seed(Seed { kind: d.kinds[index], chain: &chain, track: cx.track, prepended: false })
                .map_err(|e| cx.track.trigger(cx.chain, e))?;
            vals[index] = Some(v);
        }
        let mut out = Vec::with_capacity(vals.len());
        for (i, v) in vals.into_iter().enumerate() {
            out.push(match v {
                Some(v) => v,
                None if d.defaulted[i] => Val::Missing,
                None if matches!(d.kinds[i], Kind::Option(_)) => Val::None,
                None => return Err(A::Error::missing_field(d.fields[i])),
            });
        }
        Ok(Val::Fields(out))
    }
}

/// Seeds a `DeserializeSeed` through `deserialize_identifier`, capturing the key as
/// `serde_path_to_error` does (booleans, integers and strings).
struct Cap<'k, V> {
    v: V,
    key: &'k mut Option<String>,
}

impl<'de, V: Visitor<'de>> DeserializeSeed<'de> for Cap<'_, V>
where
    V: KeyVisitor,
{
    type Value = V::Value;
    fn deserialize<D: Deserializer<'de>>(self, d: D) -> Result<V::Value, D::Error> {
        match V::HOW {
            KeyHow::Identifier => d.deserialize_identifier(self),
            KeyHow::Str => d.deserialize_str(self),
            KeyHow::String => d.deserialize_string(self),
            KeyHow::Any => d.deserialize_any(self),
        }
    }
}

/// How a key visitor's key is asked for.
enum KeyHow {
    Identifier,
    Str,
    String,
    Any,
}

trait KeyVisitor {
    const HOW: KeyHow;
}

macro_rules! capture {
    ($($method:ident: $t:ty),*) => {
        $(fn $method<E: de::Error>(self, v: $t) -> Result<Self::Value, E> {
            *self.key = Some(v.to_string());
            self.v.$method(v)
        })*
    };
}

macro_rules! forward {
    ($($method:ident: $t:ty),*) => {
        $(fn $method<E: de::Error>(self, v: $t) -> Result<Self::Value, E> {
            self.v.$method(v)
        })*
    };
}

impl<'de, V: Visitor<'de>> Visitor<'de> for Cap<'_, V> {
    type Value = V::Value;
    fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
        self.v.expecting(f)
    }
    capture!(visit_bool: bool, visit_i8: i8, visit_i16: i16, visit_i32: i32, visit_i64: i64, visit_i128: i128, visit_u8: u8, visit_u16: u16, visit_u32: u32, visit_u64: u64, visit_u128: u128, visit_str: &str, visit_string: String);
    forward!(visit_f32: f32, visit_f64: f64, visit_char: char, visit_bytes: &[u8], visit_byte_buf: Vec<u8>);
    fn visit_borrowed_str<E: de::Error>(self, v: &'de str) -> Result<Self::Value, E> {
        *self.key = Some(v.to_string());
        self.v.visit_borrowed_str(v)
    }
    fn visit_borrowed_bytes<E: de::Error>(self, v: &'de [u8]) -> Result<Self::Value, E> {
        self.v.visit_borrowed_bytes(v)
    }
    fn visit_none<E: de::Error>(self) -> Result<Self::Value, E> {
        self.v.visit_none()
    }
    fn visit_unit<E: de::Error>(self) -> Result<Self::Value, E> {
        self.v.visit_unit()
    }
    fn visit_some<D: Deserializer<'de>>(self, d: D) -> Result<Self::Value, D::Error> {
        self.v.visit_some(d)
    }
    fn visit_newtype_struct<D: Deserializer<'de>>(self, d: D) -> Result<Self::Value, D::Error> {
        self.v.visit_newtype_struct(d)
    }
    fn visit_seq<A: SeqAccess<'de>>(self, a: A) -> Result<Self::Value, A::Error> {
        self.v.visit_seq(a)
    }
    fn visit_map<A: MapAccess<'de>>(self, a: A) -> Result<Self::Value, A::Error> {
        self.v.visit_map(a)
    }
    fn visit_enum<A: de::EnumAccess<'de>>(self, a: A) -> Result<Self::Value, A::Error> {
        self.v.visit_enum(a)
    }
}

/// serde_derive's field identifier visitor (`deny_unknown_fields`): the field's index.
struct FieldV(&'static StructDesc);

impl KeyVisitor for FieldV {
    const HOW: KeyHow = KeyHow::Identifier;
}

impl<'de> Visitor<'de> for FieldV {
    type Value = usize;
    fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
        f.write_str("field identifier")
    }
    fn visit_u64<E: de::Error>(self, v: u64) -> Result<usize, E> {
        let n = self.0.fields.len();
        if v < n as u64 {
            Ok(v as usize)
        } else if !self.0.deny_unknown {
            Ok(n)
        } else {
            Err(E::invalid_value(Unexpected::Unsigned(v), &format!("field index 0 <= i < {n}").as_str()))
        }
    }
    fn visit_str<E: de::Error>(self, v: &str) -> Result<usize, E> {
        match self.0.fields.iter().position(|f| *f == v) {
            Some(i) => Ok(i),
            None if !self.0.deny_unknown => Ok(self.0.fields.len()),
            None => Err(E::unknown_field(v, self.0.fields)),
        }
    }
    fn visit_bytes<E: de::Error>(self, v: &[u8]) -> Result<usize, E> {
        match self.0.fields.iter().position(|f| f.as_bytes() == v) {
            Some(i) => Ok(i),
            None if !self.0.deny_unknown => Ok(self.0.fields.len()),
            None => Err(E::unknown_field(&String::from_utf8_lossy(v), self.0.fields)),
        }
    }
}

/// serde_derive's variant identifier visitor: the variant's index.
struct VariantV(&'static EnumDesc);

impl KeyVisitor for VariantV {
    const HOW: KeyHow = KeyHow::Identifier;
}

impl<'de> Visitor<'de> for VariantV {
    type Value = usize;
    fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
        f.write_str("variant identifier")
    }
    fn visit_u64<E: de::Error>(self, v: u64) -> Result<usize, E> {
        let n = self.0.variants.len();
        if v < n as u64 {
            Ok(v as usize)
        } else {
            Err(E::invalid_value(Unexpected::Unsigned(v), &format!("variant index 0 <= i < {n}").as_str()))
        }
    }
    fn visit_str<E: de::Error>(self, v: &str) -> Result<usize, E> {
        self.0.variants.iter().position(|f| *f == v).ok_or_else(|| E::unknown_variant(v, self.0.variants))
    }
    fn visit_bytes<E: de::Error>(self, v: &[u8]) -> Result<usize, E> {
        self.0.variants.iter().position(|f| f.as_bytes() == v).ok_or_else(|| E::unknown_variant(&String::from_utf8_lossy(v), self.0.variants))
    }
}

/// serde_derive's visitor of an enum of unit variants.
struct EnumV<'a> {
    desc: &'static EnumDesc,
    cx: Ctx<'a>,
}

impl<'de> Visitor<'de> for EnumV<'_> {
    type Value = Val;
    fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
        f.write_str(self.desc.expecting)
    }
    fn visit_enum<A: de::EnumAccess<'de>>(self, data: A) -> Result<Val, A::Error> {
        use de::VariantAccess;
        let cx = self.cx;
        let mut key = None;
        let (index, access) = data.variant_seed(Cap { v: VariantV(self.desc), key: &mut key }).map_err(|e| cx.track.trigger(cx.chain, e))?;
        let chain = match key {
            Some(variant) => Chain::Enum { parent: cx.chain, variant },
            None => Chain::NonStringKey { parent: cx.chain },
        };
        access.unit_variant().map_err(|e| cx.track.trigger(&chain, e))?;
        Ok(Val::Variant(index))
    }
}

// --- Spanned<T> -------------------------------------------------------------------------

/// serde-saphyr's `Spanned<T>` visitor (`deserialize_newtype_struct("__yaml_spanned")`).
struct SpannedV<'a> {
    kind: &'static Kind,
    cx: Ctx<'a>,
}

impl<'de> Visitor<'de> for SpannedV<'_> {
    type Value = Val;
    fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
        f.write_str("a span-aware newtype wrapper")
    }
    fn visit_newtype_struct<D: Deserializer<'de>>(self, d: D) -> Result<Val, D::Error> {
        let cx = self.cx;
        d.deserialize_any(ReprV { kind: self.kind, cx }).map_err(|e| cx.track.trigger(cx.chain, e))
    }
}

/// serde-saphyr's `ReprOrPlainVisitor`: its synthesized `{marker, value, referenced,
/// defined}` map, or a plain value (without a location).
struct ReprV<'a> {
    kind: &'static Kind,
    cx: Ctx<'a>,
}

impl ReprV<'_> {
    fn plain<'de, D: Deserializer<'de>>(self, d: D) -> Result<Val, D::Error> {
        // The value itself is not tracked: its errors are the Spanned's.
        Seed { kind: self.kind, chain: self.cx.chain, track: self.cx.track, prepended: false }
            .deserialize(d)
            .map(|v| Val::Spanned(Box::new((v, Location::UNKNOWN, Location::UNKNOWN))))
    }
}

macro_rules! plain {
    ($($method:ident: $t:ty),*) => {
        $(fn $method<E: de::Error>(self, v: $t) -> Result<Val, E> {
            self.plain(v.into_deserializer())
        })*
    };
}

/// serde-saphyr's `PrependMapAccess`: a map whose first key was already read.
struct Prepend<A> {
    first_key: Option<String>,
    tail: A,
}

impl<'de, A: MapAccess<'de>> MapAccess<'de> for Prepend<A> {
    type Error = A::Error;
    fn next_key_seed<K: DeserializeSeed<'de>>(&mut self, seed: K) -> Result<Option<K::Value>, A::Error> {
        if let Some(first_key) = self.first_key.take() {
            seed.deserialize(first_key.into_deserializer()).map(Some)
        } else {
            self.tail.next_key_seed(seed)
        }
    }
    fn next_value_seed<V: DeserializeSeed<'de>>(&mut self, seed: V) -> Result<V::Value, A::Error> {
        self.tail.next_value_seed(seed)
    }
}

/// The fields of serde-saphyr's span map.
enum SpanField {
    Value,
    Referenced,
    Defined,
    Ignore,
}

struct SpanFieldV;

impl KeyVisitor for SpanFieldV {
    const HOW: KeyHow = KeyHow::Identifier;
}

impl Visitor<'_> for SpanFieldV {
    type Value = SpanField;
    fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
        f.write_str("a Spanned<T> field")
    }
    fn visit_str<E: de::Error>(self, value: &str) -> Result<SpanField, E> {
        Ok(match value {
            "value" => SpanField::Value,
            "referenced" => SpanField::Referenced,
            "defined" => SpanField::Defined,
            _ => SpanField::Ignore,
        })
    }
}

/// serde's `String` visitor.
struct StringV;

impl KeyVisitor for StringV {
    const HOW: KeyHow = KeyHow::String;
}

impl Visitor<'_> for StringV {
    type Value = String;
    fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
        f.write_str("a string")
    }
    fn visit_str<E: de::Error>(self, v: &str) -> Result<String, E> {
        Ok(v.to_owned())
    }
    fn visit_string<E: de::Error>(self, v: String) -> Result<String, E> {
        Ok(v)
    }
    fn visit_bytes<E: de::Error>(self, v: &[u8]) -> Result<String, E> {
        match std::str::from_utf8(v) {
            Ok(s) => Ok(s.to_owned()),
            Err(_) => Err(E::invalid_value(Unexpected::Bytes(v), &self)),
        }
    }
    fn visit_byte_buf<E: de::Error>(self, v: Vec<u8>) -> Result<String, E> {
        match String::from_utf8(v) {
            Ok(s) => Ok(s),
            Err(e) => Err(E::invalid_value(Unexpected::Bytes(&e.into_bytes()), &self)),
        }
    }
}

/// The next key of `map` at `cx` (errors: the key's path, or the map's for a key that is
/// not a string), captured for the value's path.
fn next_key<'de, A: MapAccess<'de>, V: Visitor<'de> + KeyVisitor>(map: &mut A, v: V, cx: Ctx, key: &mut Option<String>) -> Result<Option<V::Value>, A::Error> {
    map.next_key_seed(Cap { v, key }).map_err(|e| cx.track.trigger(&cx.chain.key(key.take()), e))
}

/// The value of the key just read, a plain `Deserialize` type.
fn next_plain<'de, A: MapAccess<'de>, T: Deserialize<'de>>(map: &mut A, cx: Ctx, key: Option<String>) -> Result<T, A::Error> {
    let chain = cx.chain.key(key);
    map.next_value_seed(Plain::<T>::at(&chain, cx.track)).map_err(|e| cx.track.trigger(cx.chain, e))
}

impl<'de> Visitor<'de> for ReprV<'_> {
    type Value = Val;
    fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
        f.write_str("a value or a span-aware map with value/referenced/defined fields")
    }

    fn visit_map<A: MapAccess<'de>>(self, mut map: A) -> Result<Val, A::Error> {
        let cx = self.cx;
        let mut key = None;
        let Some(first_key) = next_key(&mut map, StringV, cx, &mut key)? else {
            return self.plain(de::value::MapAccessDeserializer::new(map));
        };
        if first_key != "__serde_saphyr_private_spanned" {
            let (kind, cx) = (self.kind, self.cx);
            return Seed { kind, chain: cx.chain, track: cx.track, prepended: true }
                .deserialize(de::value::MapAccessDeserializer::new(Prepend { first_key: Some(first_key), tail: map }))
                .map(|v| Val::Spanned(Box::new((v, Location::UNKNOWN, Location::UNKNOWN))));
        }
        next_plain::<A, IgnoredAny>(&mut map, cx, key)?;
        let mut value = None;
        let mut referenced = None;
        let mut defined = None;
        loop {
            let mut key = None;
            let Some(field) = next_key(&mut map, SpanFieldV, cx, &mut key)? else { break };
            match field {
                SpanField::Value => {
                    if value.is_some() {
                        return Err(A::Error::duplicate_field("value"));
                    }
                    let chain = cx.chain.key(key);
                    value = Some(
                        map.next_value_seed(Seed { kind: self.kind, chain: &chain, track: cx.track, prepended: false })
                            .map_err(|e| cx.track.trigger(cx.chain, e))?,
                    );
                }
                SpanField::Referenced => {
                    if referenced.is_some() {
                        return Err(A::Error::duplicate_field("referenced"));
                    }
                    referenced = Some(next_plain::<A, Location>(&mut map, cx, key)?);
                }
                SpanField::Defined => {
                    if defined.is_some() {
                        return Err(A::Error::duplicate_field("defined"));
                    }
                    defined = Some(next_plain::<A, Location>(&mut map, cx, key)?);
                }
                SpanField::Ignore => {
                    next_plain::<A, IgnoredAny>(&mut map, cx, key)?;
                }
            }
        }
        let value = value.ok_or_else(|| A::Error::missing_field("value"))?;
        let referenced = referenced.ok_or_else(|| A::Error::missing_field("referenced"))?;
        let defined = defined.ok_or_else(|| A::Error::missing_field("defined"))?;
        Ok(Val::Spanned(Box::new((value, referenced, defined))))
    }

    plain!(visit_bool: bool, visit_i8: i8, visit_i16: i16, visit_i32: i32, visit_i64: i64, visit_u8: u8, visit_u16: u16, visit_u32: u32, visit_u64: u64, visit_f32: f32, visit_f64: f64, visit_char: char, visit_string: String);

    fn visit_str<E: de::Error>(self, v: &str) -> Result<Val, E> {
        self.plain(v.into_deserializer())
    }
    fn visit_bytes<E: de::Error>(self, v: &[u8]) -> Result<Val, E> {
        self.plain(de::value::BytesDeserializer::new(v))
    }
    fn visit_byte_buf<E: de::Error>(self, v: Vec<u8>) -> Result<Val, E> {
        self.plain(de::value::BytesDeserializer::new(&v))
    }
    fn visit_unit<E: de::Error>(self) -> Result<Val, E> {
        self.plain(().into_deserializer())
    }
    fn visit_none<E: de::Error>(self) -> Result<Val, E> {
        self.plain(().into_deserializer())
    }
    fn visit_seq<A: SeqAccess<'de>>(self, seq: A) -> Result<Val, A::Error> {
        self.plain(de::value::SeqAccessDeserializer::new(seq))
    }
}

// --- untagged ---------------------------------------------------------------------------

/// What an untagged enum's buffered value (serde's `Content`) can be read as.
enum Lite {
    Bool(bool),
    U64(u64),
    I64(i64),
    F64(f64),
    Str(String),
    /// A sequence of strings.
    Strs(Vec<String>),
    Other,
}

/// serde's `ContentVisitor`, keeping only what `SmoothSpec` and `NameOrList` can read.
struct AnyV<'a> {
    cx: Ctx<'a>,
}

impl KeyVisitor for AnyV<'_> {
    const HOW: KeyHow = KeyHow::Any;
}

/// A buffered value at `cx` (`Content::deserialize`: `deserialize_any`).
struct AnySeed<'a> {
    cx: Ctx<'a>,
}

impl<'de> DeserializeSeed<'de> for AnySeed<'_> {
    type Value = Lite;
    fn deserialize<D: Deserializer<'de>>(self, d: D) -> Result<Lite, D::Error> {
        let cx = self.cx;
        d.deserialize_any(AnyV { cx }).map_err(|e| cx.track.trigger(cx.chain, e))
    }
}

macro_rules! num {
    ($($method:ident: $t:ty => $lite:ident),*) => {
        $(fn $method<E: de::Error>(self, v: $t) -> Result<Lite, E> {
            Ok(Lite::$lite(v.into()))
        })*
    };
}

impl<'de> Visitor<'de> for AnyV<'_> {
    type Value = Lite;
    fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
        f.write_str("any value")
    }
    fn visit_bool<E: de::Error>(self, v: bool) -> Result<Lite, E> {
        Ok(Lite::Bool(v))
    }
    num!(visit_i8: i8 => I64, visit_i16: i16 => I64, visit_i32: i32 => I64, visit_i64: i64 => I64, visit_u8: u8 => U64, visit_u16: u16 => U64, visit_u32: u32 => U64, visit_u64: u64 => U64, visit_f32: f32 => F64, visit_f64: f64 => F64);
    fn visit_char<E: de::Error>(self, _: char) -> Result<Lite, E> {
        Ok(Lite::Other)
    }
    fn visit_str<E: de::Error>(self, v: &str) -> Result<Lite, E> {
        Ok(Lite::Str(v.to_owned()))
    }
    fn visit_string<E: de::Error>(self, v: String) -> Result<Lite, E> {
        Ok(Lite::Str(v))
    }
    fn visit_bytes<E: de::Error>(self, v: &[u8]) -> Result<Lite, E> {
        Ok(std::str::from_utf8(v).map_or(Lite::Other, |s| Lite::Str(s.to_owned())))
    }
    fn visit_byte_buf<E: de::Error>(self, v: Vec<u8>) -> Result<Lite, E> {
        Ok(String::from_utf8(v).map_or(Lite::Other, Lite::Str))
    }
    fn visit_unit<E: de::Error>(self) -> Result<Lite, E> {
        Ok(Lite::Other)
    }
    fn visit_none<E: de::Error>(self) -> Result<Lite, E> {
        Ok(Lite::Other)
    }
    fn visit_some<D: Deserializer<'de>>(self, d: D) -> Result<Lite, D::Error> {
        AnySeed { cx: self.cx }.deserialize(d).map(|_| Lite::Other)
    }
    fn visit_newtype_struct<D: Deserializer<'de>>(self, d: D) -> Result<Lite, D::Error> {
        AnySeed { cx: self.cx }.deserialize(d).map(|_| Lite::Other)
    }
    fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<Lite, A::Error> {
        let cx = self.cx;
        let mut strs = Some(Vec::new());
        let mut index = 0;
        loop {
            let chain = Chain::Seq { parent: cx.chain, index };
            index += 1;
            let Some(v) = seq.next_element_seed(AnySeed { cx: Ctx { chain: &chain, track: cx.track } }).map_err(|e| cx.track.trigger(cx.chain, e))? else {
                break;
            };
            strs = match (strs, v) {
                (Some(mut all), Lite::Str(s)) => {
                    all.push(s);
                    Some(all)
                }
                _ => None,
            };
        }
        Ok(strs.map_or(Lite::Other, Lite::Strs))
    }
    fn visit_map<A: MapAccess<'de>>(self, mut map: A) -> Result<Lite, A::Error> {
        let cx = self.cx;
        loop {
            let mut key = None;
            if next_key(&mut map, AnyV { cx }, cx, &mut key)?.is_none() {
                break;
            }
            let chain = cx.chain.key(key);
            map.next_value_seed(AnySeed { cx: Ctx { chain: &chain, track: cx.track } }).map_err(|e| cx.track.trigger(cx.chain, e))?;
        }
        Ok(Lite::Other)
    }
    fn visit_enum<A: de::EnumAccess<'de>>(self, _: A) -> Result<Lite, A::Error> {
        Err(A::Error::custom("untagged and internally tagged enums do not support enum input"))
    }
}

// --- benchmark.params: serde_json's map --------------------------------------------------

/// serde_json's `Map<String, Value>` visitor.
struct JsonMapV<'a> {
    cx: Ctx<'a>,
}

impl<'de> Visitor<'de> for JsonMapV<'_> {
    type Value = Val;
    fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
        f.write_str("a map")
    }
    fn visit_unit<E: de::Error>(self) -> Result<Val, E> {
        Ok(Val::Json(Box::default()))
    }
    fn visit_map<A: MapAccess<'de>>(self, mut map: A) -> Result<Val, A::Error> {
        let cx = self.cx;
        let mut values = serde_json::Map::new();
        loop {
            let mut key = None;
            let Some(k) = next_key(&mut map, StringV, cx, &mut key)? else { break };
            let chain = cx.chain.key(key);
            let v = map.next_value_seed(JsonSeed { cx: Ctx { chain: &chain, track: cx.track } }).map_err(|e| cx.track.trigger(cx.chain, e))?;
            values.insert(k, v);
        }
        Ok(Val::Json(Box::new(values)))
    }
}

/// serde_json's `Value` (`deserialize_any`) at `cx`.
struct JsonSeed<'a> {
    cx: Ctx<'a>,
}

impl<'de> DeserializeSeed<'de> for JsonSeed<'_> {
    type Value = serde_json::Value;
    fn deserialize<D: Deserializer<'de>>(self, d: D) -> Result<serde_json::Value, D::Error> {
        let cx = self.cx;
        d.deserialize_any(JsonV { cx }).map_err(|e| cx.track.trigger(cx.chain, e))
    }
}

/// serde_json's `ValueVisitor`.
struct JsonV<'a> {
    cx: Ctx<'a>,
}

/// serde_json's `KeyClassifier` (a map's first key).
struct KeyClassV;

impl KeyVisitor for KeyClassV {
    const HOW: KeyHow = KeyHow::Str;
}

impl Visitor<'_> for KeyClassV {
    type Value = String;
    fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
        f.write_str("a string key")
    }
    fn visit_str<E: de::Error>(self, s: &str) -> Result<String, E> {
        Ok(s.to_owned())
    }
    fn visit_string<E: de::Error>(self, s: String) -> Result<String, E> {
        Ok(s)
    }
}

impl<'de> Visitor<'de> for JsonV<'_> {
    type Value = serde_json::Value;
    fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
        f.write_str("any valid JSON value")
    }
    fn visit_bool<E: de::Error>(self, v: bool) -> Result<serde_json::Value, E> {
        Ok(serde_json::Value::Bool(v))
    }
    fn visit_i64<E: de::Error>(self, v: i64) -> Result<serde_json::Value, E> {
        Ok(serde_json::Value::Number(v.into()))
    }
    fn visit_i128<E: de::Error>(self, v: i128) -> Result<serde_json::Value, E> {
        serde_json::Number::deserialize(de::value::I128Deserializer::new(v)).map(serde_json::Value::Number)
    }
    fn visit_u64<E: de::Error>(self, v: u64) -> Result<serde_json::Value, E> {
        Ok(serde_json::Value::Number(v.into()))
    }
    fn visit_u128<E: de::Error>(self, v: u128) -> Result<serde_json::Value, E> {
        serde_json::Number::deserialize(de::value::U128Deserializer::new(v)).map(serde_json::Value::Number)
    }
    fn visit_f64<E: de::Error>(self, v: f64) -> Result<serde_json::Value, E> {
        Ok(serde_json::Number::from_f64(v).map_or(serde_json::Value::Null, serde_json::Value::Number))
    }
    fn visit_str<E: de::Error>(self, v: &str) -> Result<serde_json::Value, E> {
        Ok(serde_json::Value::String(v.to_owned()))
    }
    fn visit_string<E: de::Error>(self, v: String) -> Result<serde_json::Value, E> {
        Ok(serde_json::Value::String(v))
    }
    fn visit_none<E: de::Error>(self) -> Result<serde_json::Value, E> {
        Ok(serde_json::Value::Null)
    }
    fn visit_some<D: Deserializer<'de>>(self, d: D) -> Result<serde_json::Value, D::Error> {
        JsonSeed { cx: self.cx }.deserialize(d)
    }
    fn visit_unit<E: de::Error>(self) -> Result<serde_json::Value, E> {
        Ok(serde_json::Value::Null)
    }
    fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<serde_json::Value, A::Error> {
        let cx = self.cx;
        let mut vec = Vec::new();
        loop {
            let chain = Chain::Seq { parent: cx.chain, index: vec.len() };
            let Some(v) = seq.next_element_seed(JsonSeed { cx: Ctx { chain: &chain, track: cx.track } }).map_err(|e| cx.track.trigger(cx.chain, e))? else {
                break;
            };
            vec.push(v);
        }
        Ok(serde_json::Value::Array(vec))
    }
    fn visit_map<A: MapAccess<'de>>(self, mut map: A) -> Result<serde_json::Value, A::Error> {
        let cx = self.cx;
        let mut key = None;
        let Some(first) = next_key(&mut map, KeyClassV, cx, &mut key)? else {
            return Ok(serde_json::Value::Object(serde_json::Map::new()));
        };
        let mut values = serde_json::Map::new();
        let chain = cx.chain.key(key);
        let v = map.next_value_seed(JsonSeed { cx: Ctx { chain: &chain, track: cx.track } }).map_err(|e| cx.track.trigger(cx.chain, e))?;
        values.insert(first, v);
        loop {
            let mut key = None;
            let Some(k) = next_key(&mut map, StringV, cx, &mut key)? else { break };
            let chain = cx.chain.key(key);
            let v = map.next_value_seed(JsonSeed { cx: Ctx { chain: &chain, track: cx.track } }).map_err(|e| cx.track.trigger(cx.chain, e))?;
            values.insert(k, v);
        }
        Ok(serde_json::Value::Object(values))
    }
}

// --- any node, for its spans (scenario::locate) -------------------------------------------

/// A spanned [`Kind::Tree`].
static SPANNED_TREE: Kind = Kind::Spanned(&Kind::Tree);

/// `scenario::locate`'s key visitor: a scalar key as text.
struct TreeKeyV;

impl KeyVisitor for TreeKeyV {
    const HOW: KeyHow = KeyHow::Any;
}

impl Visitor<'_> for TreeKeyV {
    type Value = String;
    fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
        f.write_str("a mapping key")
    }
    fn visit_str<E: de::Error>(self, v: &str) -> Result<String, E> {
        Ok(v.to_string())
    }
    fn visit_u64<E: de::Error>(self, v: u64) -> Result<String, E> {
        Ok(v.to_string())
    }
    fn visit_i64<E: de::Error>(self, v: i64) -> Result<String, E> {
        Ok(v.to_string())
    }
    fn visit_f64<E: de::Error>(self, v: f64) -> Result<String, E> {
        Ok(v.to_string())
    }
    fn visit_bool<E: de::Error>(self, v: bool) -> Result<String, E> {
        Ok(v.to_string())
    }
}

/// `scenario::locate`'s node visitor: mappings and sequences of spanned nodes, scalars.
struct TreeV<'a> {
    cx: Ctx<'a>,
}

impl<'de> Visitor<'de> for TreeV<'_> {
    type Value = Val;
    fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
        f.write_str("any YAML node")
    }
    fn visit_map<A: MapAccess<'de>>(self, mut a: A) -> Result<Val, A::Error> {
        let cx = self.cx;
        let mut out = Vec::new();
        loop {
            let mut key = None;
            let Some(k) = next_key(&mut a, TreeKeyV, cx, &mut key)? else { break };
            let chain = cx.chain.key(key);
            let v =
                a.next_value_seed(Seed { kind: &SPANNED_TREE, chain: &chain, track: cx.track, prepended: false }).map_err(|e| cx.track.trigger(cx.chain, e))?;
            out.push((k, v));
        }
        Ok(Val::Tree(out))
    }
    fn visit_seq<A: SeqAccess<'de>>(self, mut a: A) -> Result<Val, A::Error> {
        let mut out = Vec::new();
        while let Some(v) = elements(&mut a, &SPANNED_TREE, self.cx, out.len())? {
            out.push(v);
        }
        Ok(Val::List(out))
    }
    fn visit_bool<E: de::Error>(self, _: bool) -> Result<Val, E> {
        Ok(Val::None)
    }
    fn visit_i64<E: de::Error>(self, _: i64) -> Result<Val, E> {
        Ok(Val::None)
    }
    fn visit_u64<E: de::Error>(self, _: u64) -> Result<Val, E> {
        Ok(Val::None)
    }
    fn visit_f64<E: de::Error>(self, _: f64) -> Result<Val, E> {
        Ok(Val::None)
    }
    fn visit_str<E: de::Error>(self, _: &str) -> Result<Val, E> {
        Ok(Val::None)
    }
    fn visit_unit<E: de::Error>(self) -> Result<Val, E> {
        Ok(Val::None)
    }
    fn visit_none<E: de::Error>(self) -> Result<Val, E> {
        Ok(Val::None)
    }
    fn visit_some<D: Deserializer<'de>>(self, d: D) -> Result<Val, D::Error> {
        let cx = self.cx;
        Plain::<IgnoredAny>::at(cx.chain, cx.track).deserialize(d).map(|_| Val::None)
    }
}
