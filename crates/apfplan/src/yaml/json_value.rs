//! The scenario schema read from a JSON value (what the Python bindings and the browser build
//! pass): each [`Kind`] read from a `serde_json::Value` by one recursive walk into the untyped
//! [`Val`], with the values and errors (path and words) of the derived schema impls read
//! through serde_json's `Value` deserializer (the oracle of `tests/schema_reader.rs`).

use super::kind::{Chain, EnumDesc, Kind, StructDesc, Val};
use super::reader::{unknown_field, unknown_variant, ReadError};
use super::spanned::Location;
use serde_json::{Map, Value};

/// Read a value of `kind` from `v`.
pub fn read(v: &Value, kind: &'static Kind) -> Result<Val, ReadError> {
    node(kind, v, &Chain::Root, Way::Value)
}

type Res<T> = Result<T, ReadError>;

fn at(chain: &Chain, message: impl Into<String>) -> ReadError {
    ReadError { path: chain.path(), line: 0, message: message.into() }
}

/// How a value reaches its visitor: as a `serde_json::Value`, or through serde-saphyr's
/// `Spanned` visitor, which hands it on as serde's own primitive deserializers.
#[derive(Clone, Copy, PartialEq)]
enum Way {
    Value,
    Plain,
}

/// `v` as serde_json's errors show it.
fn unexpected(v: &Value) -> String {
    match v {
        Value::Null => "null".to_string(),
        Value::Bool(b) => format!("boolean `{b}`"),
        Value::Number(n) => match (n.as_u64(), n.as_i64()) {
            (Some(x), _) => format!("integer `{x}`"),
            (None, Some(x)) => format!("integer `{x}`"),
            _ => format!("floating point `{n}`"),
        },
        Value::String(s) => format!("string {s:?}"),
        Value::Array(_) => "sequence".to_string(),
        Value::Object(_) => "map".to_string(),
    }
}

fn invalid_type(chain: &Chain, v: &Value, expected: &str) -> ReadError {
    at(chain, format!("invalid type: {}, expected {expected}", unexpected(v)))
}

/// An integer for an unsigned field of `ty` at most `max`.
fn unsigned(chain: &Chain, v: &Value, ty: &str, max: u64) -> Res<u64> {
    let Value::Number(n) = v else { return Err(invalid_type(chain, v, ty)) };
    match (n.as_u64(), n.as_i64()) {
        (Some(x), _) if x <= max => Ok(x),
        (Some(x), _) => Err(at(chain, format!("invalid value: integer `{x}`, expected {ty}"))),
        (None, Some(x)) => Err(at(chain, format!("invalid value: integer `{x}`, expected {ty}"))),
        _ => Err(invalid_type(chain, v, ty)),
    }
}

fn node(kind: &'static Kind, v: &Value, chain: &Chain, way: Way) -> Res<Val> {
    match kind {
        Kind::F64 => match v {
            Value::Number(n) => Ok(Val::F64(n.as_f64().unwrap_or(f64::NAN))),
            _ => Err(invalid_type(chain, v, "f64")),
        },
        Kind::U64 => unsigned(chain, v, "u64", u64::MAX).map(Val::U64),
        Kind::U32 => unsigned(chain, v, "u32", u64::from(u32::MAX)).map(|x| Val::U32(x as u32)),
        Kind::Bool => match v {
            Value::Bool(b) => Ok(Val::Bool(*b)),
            _ => Err(invalid_type(chain, v, "a boolean")),
        },
        Kind::Str => match v {
            Value::String(s) => Ok(Val::Str(s.clone())),
            _ => Err(invalid_type(chain, v, "a string")),
        },
        Kind::Option(k) => match v {
            Value::Null => Ok(Val::None),
            _ => node(k, v, chain, way),
        },
        Kind::Array(n, k) => match v {
            Value::Array(items) => {
                let mut out = Vec::with_capacity(*n);
                for i in 0..*n {
                    let Some(x) = items.get(i) else { return Err(at(chain, format!("invalid length {i}, expected an array of length {n}"))) };
                    out.push(node(k, x, &Chain::Seq { parent: chain, index: i }, Way::Value)?);
                }
                fewer(chain, items.len(), *n)?;
                Ok(Val::List(out))
            }
            _ => Err(invalid_type(chain, v, &format!("an array of length {n}"))),
        },
        Kind::Vec(k) => match v {
            Value::Array(items) => {
                let out = items.iter().enumerate().map(|(i, x)| node(k, x, &Chain::Seq { parent: chain, index: i }, Way::Value)).collect::<Res<Vec<_>>>()?;
                Ok(Val::List(out))
            }
            _ => Err(invalid_type(chain, v, "a sequence")),
        },
        Kind::Struct(d) => match v {
            Value::Object(m) => structure(d, m, chain, false),
            Value::Array(items) => struct_seq(d, items, chain),
            _ => Err(invalid_type(chain, v, d.expecting)),
        },
        Kind::Enum(e) => match (v, way) {
            (Value::String(s), _) => variant(e, s, chain).map(Val::Variant),
            (Value::Object(m), Way::Value) => {
                let mut it = m.iter();
                let (Some((name, value)), None) = (it.next(), it.next()) else {
                    return Err(at(chain, "invalid value: map, expected map with a single key"));
                };
                let i = variant(e, name, chain)?;
                unit(value, &Chain::Enum { parent: chain, variant: name.clone() })?;
                Ok(Val::Variant(i))
            }
            (_, Way::Value) => Err(invalid_type(chain, v, "string or map")),
            (_, Way::Plain) => Err(invalid_type(chain, v, e.expecting)),
        },
        Kind::Spanned(k) => spanned(k, v, chain),
        Kind::Smooth => match lite(v, chain)? {
            Lite::Bool(b) => Ok(Val::Bool(b)),
            Lite::Num(x) => Ok(Val::F64(x)),
            _ => Err(at(chain, "data did not match any variant of untagged enum SmoothSpec")),
        },
        Kind::NameOrList => match lite(v, chain)? {
            Lite::Str(s) => Ok(Val::Str(s)),
            Lite::Strs(v) => Ok(Val::List(v.into_iter().map(Val::Str).collect())),
            _ => Err(at(chain, "data did not match any variant of untagged enum NameOrList")),
        },
        Kind::Flag => match v {
            Value::Bool(b) => Ok(Val::Bool(*b)),
            Value::Number(n) if n.as_i64().is_some() => Ok(Val::I64(n.as_i64().unwrap_or(0))),
            _ => Err(at(chain, "data did not match any variant of untagged enum Flag")),
        },
        Kind::JsonMap => match v {
            Value::Null => Ok(Val::Json(Box::default())),
            Value::Object(m) => Ok(Val::Json(Box::new(m.clone()))),
            _ => Err(invalid_type(chain, v, "a map")),
        },
        Kind::Json => Ok(Val::Value(Box::new(v.clone()))),
        Kind::Tree => Ok(Val::None),
    }
}

/// serde_json's check that a sequence's visitor took every item.
fn fewer(chain: &Chain, len: usize, taken: usize) -> Res<()> {
    if len > taken {
        Err(at(chain, format!("invalid length {len}, expected fewer elements in array")))
    } else {
        Ok(())
    }
}

/// A unit variant's payload: nothing (null).
fn unit(v: &Value, chain: &Chain) -> Res<()> {
    match v {
        Value::Null => Ok(()),
        _ => Err(invalid_type(chain, v, "unit")),
    }
}

fn variant(e: &EnumDesc, name: &str, chain: &Chain) -> Res<usize> {
    e.variants.iter().position(|v| *v == name).ok_or_else(|| at(chain, unknown_variant(name, e.variants)))
}

/// A struct from a mapping (`prepended`: read through serde-saphyr's `Spanned` visitor, which
/// took its first key: that key's errors are the mapping's).
fn structure(d: &'static StructDesc, m: &Map<String, Value>, chain: &Chain, prepended: bool) -> Res<Val> {
    let mut vals: Vec<Option<Val>> = d.fields.iter().map(|_| None).collect();
    for (k, (key, value)) in m.iter().enumerate() {
        let field = chain.key(Some(key.clone()));
        let Some(index) = d.fields.iter().position(|f| f == key) else {
            if d.deny_unknown {
                return Err(at(if prepended && k == 0 { chain } else { &field }, unknown_field(key, d.fields)));
            }
            continue;
        };
        vals[index] = Some(node(d.kinds[index], value, &field, Way::Value)?);
    }
    d.finish(vals).map_err(|m| at(chain, m))
}

/// A struct from a sequence of its fields in order (as serde_derive reads one).
fn struct_seq(d: &'static StructDesc, items: &[Value], chain: &Chain) -> Res<Val> {
    let mut out = Vec::with_capacity(d.fields.len());
    for (i, kind) in d.kinds.iter().enumerate() {
        match items.get(i) {
            Some(x) => out.push(node(kind, x, &Chain::Seq { parent: chain, index: i }, Way::Value)?),
            None if d.defaulted[i] => out.push(Val::Missing),
            None => {
                let n = d.fields.len();
                return Err(at(chain, format!("invalid length {i}, expected {} with {n} element{}", d.expecting, if n == 1 { "" } else { "s" })));
            }
        }
    }
    fewer(chain, items.len(), d.fields.len())?;
    Ok(Val::Fields(out))
}

/// serde-saphyr's `Spanned` visitor on a JSON value: a plain value (without a location), or
/// its span map `{__serde_saphyr_private_spanned, value, referenced, defined}`.
fn spanned(kind: &'static Kind, v: &Value, chain: &Chain) -> Res<Val> {
    let plain = |x: Val| Val::Spanned(Box::new((x, Location::UNKNOWN, Location::UNKNOWN)));
    let Value::Object(m) = v else { return node(kind, v, chain, Way::Plain).map(plain) };
    let Some((first, _)) = m.iter().next() else { return empty_map(kind, v, chain).map(plain) };
    if first != "__serde_saphyr_private_spanned" {
        return match kind {
            Kind::Struct(d) => structure(d, m, chain, true),
            Kind::Enum(e) => {
                let i = variant(e, first, chain)?;
                unit(&m[first], &Chain::Enum { parent: chain, variant: first.clone() })?;
                if m.len() > 1 {
                    return Err(at(chain, format!("invalid length {}, expected fewer elements in map", m.len())));
                }
                Ok(Val::Variant(i))
            }
            _ => node(kind, v, chain, Way::Plain),
        }
        .map(plain);
    }
    let mut value = None;
    let (mut referenced, mut defined) = (None, None);
    for (key, x) in m.iter().skip(1) {
        let field = chain.key(Some(key.clone()));
        match key.as_str() {
            "value" => value = Some(node(kind, x, &field, Way::Value)?),
            "referenced" => referenced = Some(location(x, &field)?),
            "defined" => defined = Some(location(x, &field)?),
            _ => {}
        }
    }
    let value = value.ok_or_else(|| at(chain, "missing field `value`"))?;
    let referenced = referenced.ok_or_else(|| at(chain, "missing field `referenced`"))?;
    let defined = defined.ok_or_else(|| at(chain, "missing field `defined`"))?;
    Ok(Val::Spanned(Box::new((value, referenced, defined))))
}

/// An empty mapping read for `kind` (serde's `MapAccessDeserializer` over it).
fn empty_map(kind: &'static Kind, v: &Value, chain: &Chain) -> Res<Val> {
    match kind {
        Kind::Struct(d) => structure(d, &Map::new(), chain, true),
        Kind::Enum(_) => Err(invalid_type(chain, v, "enum")),
        _ => node(kind, v, chain, Way::Plain),
    }
}

/// serde-saphyr's `Location` from its map (`line` and `column`).
fn location(v: &Value, chain: &Chain) -> Res<Location> {
    let Value::Object(m) = v else { return Err(invalid_type(chain, v, "a source location")) };
    let get = |name: &'static str| -> Res<usize> {
        let x = m.get(name).ok_or_else(|| at(chain, format!("missing field `{name}`")))?;
        let field = chain.key(Some(name.to_string()));
        unsigned(&field, x, "u32", u64::from(u32::MAX)).map(|x| x as usize)
    };
    Ok(Location::new(get("line")?, get("column")?))
}

/// What an untagged enum's buffered value can be read as.
enum Lite {
    Bool(bool),
    Num(f64),
    Str(String),
    /// A sequence of strings.
    Strs(Vec<String>),
    Other,
}

fn lite(v: &Value, _chain: &Chain) -> Res<Lite> {
    Ok(match v {
        Value::Bool(b) => Lite::Bool(*b),
        Value::Number(n) => Lite::Num(n.as_f64().unwrap_or(f64::NAN)),
        Value::String(s) => Lite::Str(s.clone()),
        Value::Array(items) => items.iter().map(|x| x.as_str().map(str::to_string)).collect::<Option<Vec<_>>>().map_or(Lite::Other, Lite::Strs),
        _ => Lite::Other,
    })
}
