//! A schema type described as a static table ([`Kind`]: fields, defaults, variants) and the
//! untyped value ([`Val`]) the two readers give for it: `reader` (YAML text, on the parser's
//! events) and `json_value` (a `serde_json::Value`). Each type builds itself from its `Val`
//! ([`Schema::from_val`]); `schema_struct!` and `schema_enum!` write both halves. One
//! description read by two small walks is what keeps the browser build small: the derived
//! `Deserialize` impls (kept, as the readers' oracle in `tests/schema_reader.rs`) instantiate a
//! deserializer's every method once per type.

use crate::yaml::{Location, Spanned};

/// What a schema type is, for the readers.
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

/// A struct: its name and fields (in declaration order), and whether unknown keys are errors
/// (`deny_unknown_fields`).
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

impl StructDesc {
    /// The struct's value from the fields read (`None`: not in the mapping): a defaulted field
    /// missing, an optional one none; a required one missing is an error naming it.
    pub fn finish(&self, vals: Vec<Option<Val>>) -> Result<Val, String> {
        let mut out = Vec::with_capacity(vals.len());
        for (i, v) in vals.into_iter().enumerate() {
            out.push(match v {
                Some(v) => v,
                None if self.defaulted[i] => Val::Missing,
                None if matches!(self.kinds[i], Kind::Option(_)) => Val::None,
                None => return Err(format!("missing field `{}`", self.fields[i])),
            });
        }
        Ok(Val::Fields(out))
    }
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
        impl $crate::yaml::kind::Schema for $ty {
            const KIND: &'static $crate::yaml::kind::Kind = &$crate::yaml::kind::Kind::Struct(&$crate::yaml::kind::StructDesc {
                name: stringify!($ty),
                expecting: concat!("struct ", stringify!($ty)),
                fields: &[$(stringify!($field)),*],
                kinds: &[$(<$fty as $crate::yaml::kind::Schema>::KIND),*],
                defaulted: &[$($crate::schema_struct!(@defaulted $mode)),*],
                deny_unknown: $deny,
            });
            fn from_val(v: $crate::yaml::kind::Val) -> Self {
                let mut it = $crate::yaml::kind::fields(v);
                $ty { $($field: {
                    let v = it.next().expect("every field");
                    $crate::schema_struct!(@value v, $fty, $mode)
                }),* }
            }
        }
    };
    (@defaulted req) => { false };
    (@defaulted $other:tt) => { true };
    (@value $v:ident, $fty:ty, req) => { <$fty as $crate::yaml::kind::Schema>::from_val($v) };
    (@value $v:ident, $fty:ty, def) => {
        match $v {
            $crate::yaml::kind::Val::Missing => Default::default(),
            v => <$fty as $crate::yaml::kind::Schema>::from_val(v),
        }
    };
    (@value $v:ident, $fty:ty, ($default:expr)) => {
        match $v {
            $crate::yaml::kind::Val::Missing => $default,
            v => <$fty as $crate::yaml::kind::Schema>::from_val(v),
        }
    };
}

/// `impl Schema` for an enum of unit variants: `Variant = "name"` (the file's spelling).
#[macro_export]
#[doc(hidden)]
macro_rules! schema_enum {
    ($ty:ty, $name:literal { $($variant:ident = $text:literal),* $(,)? }) => {
        impl $crate::yaml::kind::Schema for $ty {
            const KIND: &'static $crate::yaml::kind::Kind = &$crate::yaml::kind::Kind::Enum(&$crate::yaml::kind::EnumDesc {
                name: $name,
                expecting: concat!("enum ", $name),
                variants: &[$($text),*],
            });
            fn from_val(v: $crate::yaml::kind::Val) -> Self {
                const ALL: &[$ty] = &[$(<$ty>::$variant),*];
                ALL[$crate::yaml::kind::variant(v)]
            }
        }
    };
}

// --- paths ------------------------------------------------------------------------------

/// Where a value is, as `serde_path_to_error` chains it.
pub(super) enum Chain<'a> {
    Root,
    Seq { parent: &'a Chain<'a>, index: usize },
    Map { parent: &'a Chain<'a>, key: String },
    Enum { parent: &'a Chain<'a>, variant: String },
    NonStringKey { parent: &'a Chain<'a> },
}

impl Chain<'_> {
    /// The path as `serde_path_to_error::Path` displays it.
    pub(super) fn path(&self) -> String {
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

    pub(super) fn key<'a>(&'a self, key: Option<String>) -> Chain<'a> {
        match key {
            Some(key) => Chain::Map { parent: self, key },
            None => Chain::NonStringKey { parent: self },
        }
    }
}
