//! The scenario schema read from YAML text: each [`Kind`] read from the events of
//! [`events::Source`] by one recursive descent, into the untyped [`Val`] that
//! [`kind::Schema`] builds the typed spec from.
//!
//! It reads what serde-saphyr's deserializer read through the derived schema impls (which stay,
//! as the oracle of `tests/schema_reader.rs`): the same scalar rules (YAML 1.2's numbers with
//! their underscores and `0x`/`0o`/`0b` forms, YAML 1.1's booleans, the null spellings, quoted
//! scalars as strings, the core tags), the same values, and the same errors at the same field
//! path and line, in the same words. It is a fraction of the code: serde's visitors instantiate
//! a deserializer's every method once per visitor type.

use super::events::{Ev, Fail, Item, Scalar, Source, Tag};
use super::kind::{Chain, EnumDesc, Kind, StructDesc, Val};
use std::rc::Rc;

/// The first error: its path (as `serde_path_to_error` gave it), line and message (serde-saphyr's
/// words, before `humanize_serde_message`).
pub struct ReadError {
    pub path: String,
    pub line: u64,
    pub message: String,
}

/// Read a value of `kind` from YAML `text`.
pub fn read(text: &str, kind: &'static Kind) -> Result<Val, ReadError> {
    let mut r = Reader { src: Source::new(text) };
    let v = r.read(kind, &Chain::Root)?;
    // The rest of the text: nothing but its end.
    let end = r.next(&Chain::Root)?;
    match end.ev {
        Ev::End => Ok(v),
        _ => Err(at(&Chain::Root, end.at.line(), "unexpected content after the document")),
    }
}

struct Reader<'a> {
    src: Source<'a>,
}

type Res<T> = Result<T, ReadError>;

fn at(chain: &Chain, line: u64, message: impl Into<String>) -> ReadError {
    ReadError { path: chain.path(), line, message: message.into() }
}

/// What a node can be read as when its type is not known (serde's `deserialize_any`).
enum Any {
    Unit,
    Bool(bool),
    U64(u64),
    I64(i64),
    /// An integer beyond 64 bits.
    Big(i128),
    BigU(u128),
    F64(f64),
    Str(String),
    /// A sequence: its strings when every item is one.
    Seq(Option<Vec<String>>),
    Map,
}

impl<'a> Reader<'a> {
    fn next(&mut self, chain: &Chain) -> Res<Item> {
        self.src.next().map_err(|f| fail(chain, f))
    }

    fn peek(&mut self, chain: &Chain) -> Res<Item> {
        self.src.peek().cloned().map_err(|f| fail(chain, f))
    }

    /// A node of `kind` at `chain`.
    fn read(&mut self, kind: &'static Kind, chain: &Chain) -> Res<Val> {
        match kind {
            Kind::F64 => self
                .scalar(chain, Tag::Float, "floating point")
                .and_then(|(s, line)| parse_f64(&s).map(Val::F64).ok_or_else(|| at(chain, line, "invalid floating point"))),
            Kind::U64 => self
                .scalar(chain, Tag::Int, "u64")
                .and_then(|(s, line)| parse_unsigned(&s.text).and_then(|v| u64::try_from(v).ok()).map(Val::U64).ok_or_else(|| at(chain, line, "invalid u64"))),
            Kind::U32 => self
                .scalar(chain, Tag::Int, "u32")
                .and_then(|(s, line)| parse_unsigned(&s.text).and_then(|v| u32::try_from(v).ok()).map(Val::U32).ok_or_else(|| at(chain, line, "invalid u32"))),
            Kind::Bool => self
                .scalar(chain, Tag::Bool, "boolean")
                .and_then(|(s, line)| parse_bool11(&s.text).map(Val::Bool).ok_or_else(|| at(chain, line, "invalid boolean"))),
            Kind::Str => self.string(chain).map(Val::Str),
            Kind::Option(k) => {
                let item = self.peek(chain)?;
                let none = match &item.ev {
                    Ev::End | Ev::MapEnd | Ev::SeqEnd => return Ok(Val::None),
                    Ev::Scalar(s) => matches!(s.tag, Tag::None | Tag::Null) && s.is_null(),
                    _ => false,
                };
                if none {
                    self.next(chain)?;
                    return Ok(Val::None);
                }
                self.read(k, chain)
            }
            Kind::Array(n, k) => self.array(*n, k, chain),
            Kind::Vec(k) => {
                if matches!(self.peek(chain)?.ev, Ev::End) {
                    return Ok(Val::List(Vec::new()));
                }
                self.seq_start(chain)?;
                let mut out = Vec::new();
                loop {
                    if matches!(self.peek(chain)?.ev, Ev::SeqEnd) {
                        self.next(chain)?;
                        return Ok(Val::List(out));
                    }
                    let item = Chain::Seq { parent: chain, index: out.len() };
                    out.push(self.read(k, &item)?);
                }
            }
            Kind::Struct(d) => self.structure(d, chain),
            Kind::Enum(e) => self.enumeration(e, chain),
            Kind::Spanned(k) => {
                let item = self.peek(chain)?;
                let (referenced, defined) = (item.referenced, item.at);
                let v = self.read(k, chain)?;
                Ok(Val::Spanned(Box::new((v, referenced, defined))))
            }
            Kind::Smooth => match self.any(chain, Some("any value"))? {
                Any::Bool(b) => Ok(Val::Bool(b)),
                Any::U64(x) => Ok(Val::F64(x as f64)),
                Any::I64(x) => Ok(Val::F64(x as f64)),
                Any::F64(x) => Ok(Val::F64(x)),
                _ => Err(at(chain, self.src.last_line(), "data did not match any variant of untagged enum SmoothSpec")),
            },
            Kind::NameOrList => match self.any(chain, Some("any value"))? {
                Any::Str(s) => Ok(Val::Str(s)),
                Any::Seq(Some(v)) => Ok(Val::List(v.into_iter().map(Val::Str).collect())),
                _ => Err(at(chain, self.src.last_line(), "data did not match any variant of untagged enum NameOrList")),
            },
            Kind::Flag => match self.any(chain, Some("any value"))? {
                Any::Bool(b) => Ok(Val::Bool(b)),
                Any::I64(x) => Ok(Val::I64(x)),
                Any::U64(x) if i64::try_from(x).is_ok() => Ok(Val::I64(x as i64)),
                _ => Err(at(chain, self.src.last_line(), "data did not match any variant of untagged enum Flag")),
            },
            Kind::JsonMap => {
                let item = self.peek(chain)?;
                if let Ev::Scalar(s) = &item.ev {
                    if s.is_null() {
                        self.next(chain)?;
                        return Ok(Val::Json(Box::default()));
                    }
                }
                if !matches!(item.ev, Ev::MapStart) {
                    return Err(self.unexpected(chain, &item, "mapping start"));
                }
                match self.json(chain)? {
                    serde_json::Value::Object(m) => Ok(Val::Json(Box::new(m))),
                    _ => unreachable!("a mapping"),
                }
            }
            Kind::Json => self.json(chain).map(|v| Val::Value(Box::new(v))),
            Kind::Tree => self.tree(chain),
        }
    }

    /// A scalar for a typed read (`expected` the tag of the type, `ty` its name in messages):
    /// a quoted one is a string, a tag must agree.
    fn scalar(&mut self, chain: &Chain, expected: Tag, ty: &str) -> Res<(Rc<Scalar>, u64)> {
        let item = self.next(chain)?;
        let line = item.at.line();
        match item.ev {
            Ev::Scalar(s) => {
                let tag = if !s.plain && s.tag.can_be_string() { Tag::Str } else { s.tag };
                let compatible = tag == expected || matches!(tag, Tag::None | Tag::Other | Tag::Merge | Tag::Value);
                if !compatible {
                    return Err(at(chain, line, format!("invalid {ty}")));
                }
                Ok((s, line))
            }
            _ => Err(self.unexpected(chain, &item, "string scalar")),
        }
    }

    /// An event that is not the node asked for (serde-saphyr's `unexpected`).
    fn unexpected(&self, chain: &Chain, item: &Item, what: &str) -> ReadError {
        at(chain, item.at.line(), format!("expected {what}"))
    }

    fn string(&mut self, chain: &Chain) -> Res<String> {
        let item = self.next(chain)?;
        let line = item.at.line();
        let Ev::Scalar(s) = &item.ev else { return Err(self.unexpected(chain, &item, "string scalar")) };
        if !s.tag.forces_string() && (s.tag == Tag::Null || s.plain && matches!(&*s.text, "" | "~" | "null" | "Null" | "NULL")) {
            return Err(at(chain, line, "cannot deserialize null into string; use Option<String>"));
        }
        // (`!!binary` too: serde-saphyr decodes its base64, which no scenario field holds.)
        if !s.tag.can_be_string() {
            return Err(at(chain, line, "cannot deserialize tagged scalar into string"));
        }
        Ok(s.text.to_string())
    }

    fn seq_start(&mut self, chain: &Chain) -> Res<()> {
        let item = self.next(chain)?;
        match item.ev {
            Ev::SeqStart { tag: Tag::None | Tag::Seq | Tag::Other | Tag::NonSpecific } => Ok(()),
            _ => Err(self.unexpected(chain, &item, "sequence start")),
        }
    }

    /// `[T; n]`: exactly `n` items.
    fn array(&mut self, n: usize, kind: &'static Kind, chain: &Chain) -> Res<Val> {
        self.seq_start(chain)?;
        let mut out = Vec::with_capacity(n);
        for i in 0..n {
            if matches!(self.peek(chain)?.ev, Ev::SeqEnd) {
                let line = self.peek(chain)?.at.line();
                return Err(at(chain, line, format!("invalid length {i}, expected an array of length {n}")));
            }
            let item = Chain::Seq { parent: chain, index: i };
            out.push(self.read(kind, &item)?);
        }
        let mut len = n;
        loop {
            let item = self.peek(chain)?;
            if matches!(item.ev, Ev::SeqEnd) {
                let line = item.at.line();
                self.next(chain)?;
                if len > n {
                    return Err(at(chain, line, format!("invalid length {len}, expected a tuple of size {n}")));
                }
                return Ok(Val::List(out));
            }
            let item = Chain::Seq { parent: chain, index: len };
            self.skip(&item)?;
            len += 1;
        }
    }

    /// A struct: a mapping of its fields (or a sequence of them in order, as serde_derive
    /// reads one).
    fn structure(&mut self, d: &'static StructDesc, chain: &Chain) -> Res<Val> {
        let start = self.next(chain)?;
        let map_line = start.referenced.line();
        match start.ev {
            Ev::MapStart => {}
            // An empty text: an empty mapping when no field is required.
            Ev::End => {
                let all_optional = (0..d.fields.len()).all(|i| d.defaulted[i] || matches!(d.kinds[i], Kind::Option(_)));
                if !all_optional {
                    return Err(at(chain, self.src.last_line().max(1), "unexpected end of input"));
                }
                return Ok(Val::Fields((0..d.fields.len()).map(|i| if d.defaulted[i] { Val::Missing } else { Val::None }).collect()));
            }
            _ => return Err(self.unexpected(chain, &start, "mapping start")),
        }
        let mut vals: Vec<Option<Val>> = d.fields.iter().map(|_| None).collect();
        let mut seen: Vec<Rc<Scalar>> = Vec::new();
        let mut merged: Vec<Vec<Item>> = Vec::new();
        loop {
            let key = self.next(chain)?;
            let key_line = key.at.line();
            let s = match key.ev {
                Ev::MapEnd => break,
                Ev::Scalar(s) => s,
                _ => return Err(self.unexpected(&chain.key(None), &key, "string scalar")),
            };
            if s.plain && &*s.text == "<<" && matches!(s.tag, Tag::None | Tag::Merge) || s.tag == Tag::Merge {
                merged.extend(self.merge_sources(chain)?);
                continue;
            }
            if seen.iter().any(|k| k.text == s.text) {
                return Err(at(&chain.key(None), key_line, format!("duplicate mapping key: {}, set DuplicateKeyPolicy in Options if acceptable", s.text)));
            }
            if !s.tag.forces_string() && (s.tag == Tag::Null || s.plain && matches!(&*s.text, "" | "~" | "null" | "Null" | "NULL")) {
                return Err(at(&chain.key(None), key_line, "cannot deserialize null into string; use Option<String>"));
            }
            if !s.tag.can_be_string() {
                return Err(at(&chain.key(None), key_line, "cannot deserialize tagged scalar into string"));
            }
            seen.push(s.clone());
            let field = chain.key(Some(s.text.to_string()));
            let Some(index) = d.fields.iter().position(|f| *f == &*s.text) else {
                if d.deny_unknown {
                    return Err(at(&field, key_line, unknown_field(&s.text, d.fields)));
                }
                self.skip(&field)?;
                continue;
            };
            self.peek(chain)?;
            vals[index] = Some(self.read(d.kinds[index], &field)?);
        }
        // Merged keys the mapping does not have itself, the first source first.
        for source in merged {
            let mut k = 0;
            while k < source.len() {
                let len = node_len(&source[k..]);
                let (key, value) = (&source[k], &source[k + len..]);
                let vlen = node_len(value);
                if let Ev::Scalar(s) = &key.ev {
                    if !seen.iter().any(|x| x.text == s.text) {
                        seen.push(s.clone());
                        let field = chain.key(Some(s.text.to_string()));
                        match d.fields.iter().position(|f| *f == &*s.text) {
                            Some(index) => {
                                self.src.replay_items(value[..vlen].to_vec());
                                vals[index] = Some(self.read(d.kinds[index], &field)?);
                            }
                            None if d.deny_unknown => return Err(at(&field, key.at.line(), unknown_field(&s.text, d.fields))),
                            None => {}
                        }
                    }
                }
                k += len + vlen;
            }
        }
        let mut out = Vec::with_capacity(vals.len());
        for (i, v) in vals.into_iter().enumerate() {
            out.push(match v {
                Some(v) => v,
                None if d.defaulted[i] => Val::Missing,
                None if matches!(d.kinds[i], Kind::Option(_)) => Val::None,
                None => return Err(at(chain, map_line, format!("missing field `{}`", d.fields[i]))),
            });
        }
        Ok(Val::Fields(out))
    }

    /// A merge key's value: a mapping or a sequence of them, each as its key and value events.
    fn merge_sources(&mut self, chain: &Chain) -> Res<Vec<Vec<Item>>> {
        let first = self.capture(chain)?;
        match &first[0].ev {
            Ev::MapStart => Ok(vec![first[1..first.len() - 1].to_vec()]),
            Ev::SeqStart { .. } => {
                let mut out = Vec::new();
                let mut k = 1;
                while k < first.len() - 1 {
                    let len = node_len(&first[k..]);
                    if !matches!(first[k].ev, Ev::MapStart) {
                        return Err(at(chain, first[k].at.line(), "merge key values must be mappings"));
                    }
                    out.push(first[k + 1..k + len - 1].to_vec());
                    k += len;
                }
                Ok(out)
            }
            _ => Err(at(chain, first[0].at.line(), "merge key values must be mappings")),
        }
    }

    /// An enum of unit variants: the variant's name, a mapping of it to nothing, or a tag
    /// naming it.
    fn enumeration(&mut self, e: &'static EnumDesc, chain: &Chain) -> Res<Val> {
        let item = self.next(chain)?;
        let line = item.at.line();
        let unknown = |name: &str| unknown_variant(name, e.variants);
        match &item.ev {
            Ev::Scalar(s) => {
                if let Some(name) = &s.tag_name {
                    if let Some(i) = e.variants.iter().position(|v| *v == &**name) {
                        // The tag is the variant; the scalar its (unit) payload.
                        let variant = Chain::Enum { parent: chain, variant: name.to_string() };
                        if s.is_null() || s.text.is_empty() {
                            return Ok(Val::Variant(i));
                        }
                        return Err(at(&variant, line, "unexpected value for unit"));
                    }
                    return Err(at(chain, line, format!("tagged enum `{name}` does not match target enum `{}`", e.name)));
                }
                let tag = if !s.plain && s.tag.can_be_string() { Tag::Str } else { s.tag };
                if !(matches!(tag, Tag::Str | Tag::None | Tag::Other | Tag::Merge | Tag::Value)) {
                    return Err(at(chain, line, "invalid enum variant"));
                }
                match e.variants.iter().position(|v| *v == &*s.text) {
                    Some(i) => Ok(Val::Variant(i)),
                    None => Err(at(chain, line, unknown(&s.text))),
                }
            }
            Ev::MapStart => {
                let key = self.next(chain)?;
                let Ev::Scalar(s) = &key.ev else { return Err(at(chain, key.at.line(), "expected string key for externally tagged enum")) };
                let Some(i) = e.variants.iter().position(|v| *v == &*s.text) else { return Err(at(chain, key.at.line(), unknown(&s.text))) };
                let variant = Chain::Enum { parent: chain, variant: s.text.to_string() };
                let value = self.next(&variant)?;
                match &value.ev {
                    Ev::Scalar(v) if v.is_null() => {}
                    _ => return Err(at(&variant, value.at.line(), "unexpected value for unit enum variant")),
                }
                let end = self.next(chain)?;
                if !matches!(end.ev, Ev::MapEnd) {
                    return Err(at(chain, end.at.line(), "expected end of mapping after enum variant value"));
                }
                Ok(Val::Variant(i))
            }
            _ => Err(at(chain, line, "externally tagged enum expected scalar or mapping")),
        }
    }

    /// Skip one node (reporting the errors in it at their place, as serde's `IgnoredAny`).
    fn skip(&mut self, chain: &Chain) -> Res<()> {
        self.any(chain, None).map(|_| ())
    }

    /// One node read as serde's `deserialize_any` reads it.
    fn any(&mut self, chain: &Chain, expecting: Option<&str>) -> Res<Any> {
        let item = self.next(chain)?;
        let line = item.at.line();
        match item.ev {
            Ev::Scalar(s) => {
                let v = any_scalar(&s).map_err(|m| at(chain, line, m))?;
                match (expecting, &v) {
                    (Some(e), Any::Big(x)) => Err(at(chain, line, format!("invalid type: integer `{x}` as i128, expected {e}"))),
                    (Some(e), Any::BigU(x)) => Err(at(chain, line, format!("invalid type: integer `{x}` as u128, expected {e}"))),
                    _ => Ok(v),
                }
            }
            Ev::SeqStart { .. } => {
                let mut strs = Some(Vec::new());
                let mut index = 0;
                loop {
                    if matches!(self.peek(chain)?.ev, Ev::SeqEnd) {
                        self.next(chain)?;
                        return Ok(Any::Seq(strs));
                    }
                    let item = Chain::Seq { parent: chain, index };
                    index += 1;
                    let v = self.any(&item, expecting)?;
                    strs = match (strs, v) {
                        (Some(mut all), Any::Str(s)) => {
                            all.push(s);
                            Some(all)
                        }
                        _ => None,
                    };
                }
            }
            Ev::MapStart => {
                let mut seen = Vec::new();
                loop {
                    if matches!(self.peek(chain)?.ev, Ev::MapEnd) {
                        self.next(chain)?;
                        return Ok(Any::Map);
                    }
                    self.check_duplicate(chain, &mut seen)?;
                    let key = self.any(&chain.key(None), expecting)?;
                    let field = chain.key(key_text(&key));
                    self.peek(chain)?;
                    self.any(&field, expecting)?;
                }
            }
            _ => Err(at(chain, line, "unexpected event")),
        }
    }

    /// A mapping's next key, refused when it was there before (`seen`: the scalar keys so far).
    fn check_duplicate(&mut self, chain: &Chain, seen: &mut Vec<Rc<Scalar>>) -> Res<()> {
        let key = self.peek(chain)?;
        if let Ev::Scalar(s) = &key.ev {
            if seen.iter().any(|k| k.text == s.text) {
                return Err(at(&chain.key(None), key.at.line(), format!("duplicate mapping key: {}, set DuplicateKeyPolicy in Options if acceptable", s.text)));
            }
            seen.push(s.clone());
        }
        Ok(())
    }

    /// One node as a JSON value (serde_json's `Value` visitor).
    fn json(&mut self, chain: &Chain) -> Res<serde_json::Value> {
        use serde_json::Value;
        let item = self.next(chain)?;
        let line = item.at.line();
        match item.ev {
            Ev::Scalar(s) => Ok(match any_scalar(&s).map_err(|m| at(chain, line, m))? {
                Any::Unit => Value::Null,
                Any::Bool(b) => Value::Bool(b),
                Any::U64(x) => Value::Number(x.into()),
                Any::I64(x) => Value::Number(x.into()),
                Any::Big(x) => return big_json(serde::de::value::I128Deserializer::<serde::de::value::Error>::new(x)).map_err(|m| at(chain, line, m)),
                Any::BigU(x) => return big_json(serde::de::value::U128Deserializer::<serde::de::value::Error>::new(x)).map_err(|m| at(chain, line, m)),
                Any::F64(x) => serde_json::Number::from_f64(x).map_or(Value::Null, Value::Number),
                Any::Str(s) => Value::String(s),
                Any::Seq(_) | Any::Map => unreachable!("a scalar"),
            }),
            Ev::SeqStart { .. } => {
                let mut out = Vec::new();
                loop {
                    if matches!(self.peek(chain)?.ev, Ev::SeqEnd) {
                        self.next(chain)?;
                        return Ok(Value::Array(out));
                    }
                    let item = Chain::Seq { parent: chain, index: out.len() };
                    out.push(self.json(&item)?);
                }
            }
            Ev::MapStart => {
                let mut out = serde_json::Map::new();
                let mut seen = Vec::new();
                loop {
                    if matches!(self.peek(chain)?.ev, Ev::MapEnd) {
                        self.next(chain)?;
                        return Ok(Value::Object(out));
                    }
                    self.check_duplicate(chain, &mut seen)?;
                    let k = self.string(&chain.key(None))?;
                    let field = chain.key(Some(k.clone()));
                    self.peek(chain)?;
                    let v = self.json(&field)?;
                    out.insert(k, v);
                }
            }
            _ => Err(at(chain, line, "unexpected event")),
        }
    }

    /// A node's keys and spans only (`scenario::locate`).
    fn tree(&mut self, chain: &Chain) -> Res<Val> {
        let item = self.next(chain)?;
        let line = item.at.line();
        match item.ev {
            Ev::Scalar(s) => match any_scalar(&s).map_err(|m| at(chain, line, m))? {
                Any::Big(x) => Err(at(chain, line, format!("invalid type: integer `{x}` as i128, expected any YAML node"))),
                Any::BigU(x) => Err(at(chain, line, format!("invalid type: integer `{x}` as u128, expected any YAML node"))),
                _ => Ok(Val::None),
            },
            Ev::SeqStart { .. } => {
                let mut out = Vec::new();
                loop {
                    let next = self.peek(chain)?;
                    if matches!(next.ev, Ev::SeqEnd) {
                        self.next(chain)?;
                        return Ok(Val::List(out));
                    }
                    let (referenced, defined) = (next.referenced, next.at);
                    let item = Chain::Seq { parent: chain, index: out.len() };
                    let v = self.tree(&item)?;
                    out.push(Val::Spanned(Box::new((v, referenced, defined))));
                }
            }
            Ev::MapStart => {
                let mut out = Vec::new();
                let mut seen = Vec::new();
                loop {
                    if matches!(self.peek(chain)?.ev, Ev::MapEnd) {
                        self.next(chain)?;
                        return Ok(Val::Tree(out));
                    }
                    self.check_duplicate(chain, &mut seen)?;
                    let key_chain = chain.key(None);
                    let key_line = self.peek(chain)?.at.line();
                    let key = self.any(&key_chain, Some("a mapping key"))?;
                    let Some(text) = key_text(&key).filter(|_| !matches!(key, Any::Seq(_) | Any::Map | Any::Unit)) else {
                        return Err(at(&key_chain, key_line, format!("invalid type: {}, expected a mapping key", key.unexpected())));
                    };
                    let field = chain.key(Some(text.clone()));
                    let next = self.peek(chain)?;
                    let (referenced, defined) = (next.referenced, next.at);
                    let v = self.tree(&field)?;
                    out.push((text, Val::Spanned(Box::new((v, referenced, defined)))));
                }
            }
            _ => Err(at(chain, line, "unexpected event")),
        }
    }

    /// The events of the next node, taken.
    fn capture(&mut self, chain: &Chain) -> Res<Vec<Item>> {
        let mut out = Vec::new();
        let mut depth = 0usize;
        loop {
            let item = self.next(chain)?;
            match item.ev {
                Ev::SeqStart { .. } | Ev::MapStart => depth += 1,
                Ev::SeqEnd | Ev::MapEnd => depth -= 1,
                Ev::End => return Err(at(chain, item.at.line(), "unexpected end of the text")),
                Ev::Scalar(_) => {}
            }
            out.push(item);
            if depth == 0 {
                return Ok(out);
            }
        }
    }
}

fn fail(chain: &Chain, f: Fail) -> ReadError {
    at(chain, f.line, f.message)
}

/// The number of events of the node that `items` starts with.
fn node_len(items: &[Item]) -> usize {
    let mut depth = 0usize;
    for (k, item) in items.iter().enumerate() {
        match item.ev {
            Ev::SeqStart { .. } | Ev::MapStart => depth += 1,
            Ev::SeqEnd | Ev::MapEnd => depth = depth.saturating_sub(1),
            _ => {}
        }
        if depth == 0 {
            return k + 1;
        }
    }
    items.len()
}

/// A big integer as serde_json's `Number` takes it (an error: it is out of its range).
fn big_json<'de, D: serde::Deserializer<'de, Error = serde::de::value::Error>>(d: D) -> Result<serde_json::Value, String> {
    use serde::Deserialize;
    serde_json::Number::deserialize(d).map(serde_json::Value::Number).map_err(|e| e.to_string())
}

impl Any {
    /// The value as serde's `Unexpected` shows it.
    fn unexpected(&self) -> String {
        match self {
            Any::Unit => "unit value".to_string(),
            Any::Bool(b) => format!("boolean `{b}`"),
            Any::U64(x) => format!("integer `{x}`"),
            Any::I64(x) => format!("integer `{x}`"),
            Any::Big(x) => format!("integer `{x}` as i128"),
            Any::BigU(x) => format!("integer `{x}` as u128"),
            Any::F64(x) => format!("floating point `{x}`"),
            Any::Str(s) => format!("string {s:?}"),
            Any::Seq(_) => "sequence".to_string(),
            Any::Map => "map".to_string(),
        }
    }
}

/// A key as `serde_path_to_error` captures it (strings, booleans and integers).
fn key_text(key: &Any) -> Option<String> {
    match key {
        Any::Str(s) => Some(s.clone()),
        Any::Bool(b) => Some(b.to_string()),
        Any::U64(x) => Some(x.to_string()),
        Any::I64(x) => Some(x.to_string()),
        Any::Big(x) => Some(x.to_string()),
        Any::BigU(x) => Some(x.to_string()),
        Any::F64(x) => Some(x.to_string()),
        _ => None,
    }
}

fn one_of(names: &[&str]) -> String {
    match names {
        [] => String::new(),
        [a] => format!("`{a}`"),
        [a, b] => format!("`{a}` or `{b}`"),
        _ => {
            let all: Vec<String> = names.iter().map(|n| format!("`{n}`")).collect();
            format!("one of {}", all.join(", "))
        }
    }
}

pub(super) fn unknown_field(name: &str, fields: &[&str]) -> String {
    if fields.is_empty() {
        format!("unknown field `{name}`, there are no fields")
    } else {
        format!("unknown field `{name}`, expected {}", one_of(fields))
    }
}

pub(super) fn unknown_variant(name: &str, variants: &[&str]) -> String {
    if variants.is_empty() {
        format!("unknown variant `{name}`, there are no variants")
    } else {
        format!("unknown variant `{name}`, expected {}", one_of(variants))
    }
}

// --- scalars ----------------------------------------------------------------------------

fn trim(s: &str) -> &str {
    s.trim_matches([' ', '\t', '\r', '\n'])
}

/// YAML 1.1's booleans (as serde-saphyr reads them): y, yes, on, true and n, no, off, false
/// in any case.
fn parse_bool11(s: &str) -> Option<bool> {
    let t = trim(s);
    let is = |w: &str| t.eq_ignore_ascii_case(w);
    if is("yes") || is("y") || is("on") || is("true") {
        Some(true)
    } else if is("no") || is("n") || is("off") || is("false") {
        Some(false)
    } else {
        None
    }
}

/// Digits in `radix` with single underscores between them.
fn digits(d: &str, radix: u32) -> Option<u128> {
    let b = d.as_bytes();
    let mut v: u128 = 0;
    let mut saw = false;
    for (i, &c) in b.iter().enumerate() {
        if c == b'_' {
            if i == 0 || b[i - 1] == b'_' || i + 1 >= b.len() || b[i + 1] == b'_' {
                return None;
            }
            continue;
        }
        let d = (c as char).to_digit(16)?;
        if d >= radix {
            return None;
        }
        v = v.checked_mul(u128::from(radix))?.checked_add(u128::from(d))?;
        saw = true;
    }
    saw.then_some(v)
}

/// The radix and digits of an unsigned spelling (`0x`, `0o`, `0b` prefixes).
fn radix(rest: &str) -> (u32, &str) {
    for (p, r) in [("0x", 16), ("0X", 16), ("0o", 8), ("0O", 8), ("0b", 2), ("0B", 2)] {
        if let Some(d) = rest.strip_prefix(p) {
            return (r, d);
        }
    }
    (10, rest)
}

/// An integer without a sign: its magnitude (a decimal one without a leading zero).
fn magnitude(rest: &str) -> Option<u128> {
    let (r, d) = radix(rest);
    if r == 10 && d.starts_with('0') && d != "0" {
        return None;
    }
    if r == 10 && d.bytes().any(|c| !(c.is_ascii_digit() || c == b'_')) {
        return None;
    }
    digits(d, r)
}

fn parse_unsigned(s: &str) -> Option<u128> {
    let t = trim(s);
    if t.starts_with('-') {
        return None;
    }
    magnitude(t.strip_prefix('+').unwrap_or(t))
}

fn parse_signed(s: &str) -> Option<i128> {
    let t = trim(s);
    let (neg, rest) = match t.strip_prefix('+') {
        Some(r) => (false, r),
        None => match t.strip_prefix('-') {
            Some(r) => (true, r),
            None => (false, t),
        },
    };
    let m = magnitude(rest)?;
    if neg {
        if m == (i128::MAX as u128) + 1 {
            Some(i128::MIN)
        } else {
            i128::try_from(m).ok().map(|v| -v)
        }
    } else {
        i128::try_from(m).ok()
    }
}

fn non_finite(t: &str) -> Option<f64> {
    let (neg, u) = match t.strip_prefix('-') {
        Some(r) => (true, r),
        None => (false, t.strip_prefix('+').unwrap_or(t)),
    };
    match u {
        ".nan" | ".NaN" | ".NAN" => Some(f64::NAN),
        ".inf" | ".Inf" | ".INF" => Some(if neg { f64::NEG_INFINITY } else { f64::INFINITY }),
        _ => None,
    }
}

/// A YAML number for an `f64`: `.inf`/`.nan`, an integer in any of its forms, or a decimal
/// that is finite.
fn parse_f64(s: &Scalar) -> Option<f64> {
    let t = trim(&s.text);
    if s.tag == Tag::Float {
        if let Some(u) = t.strip_prefix(['+', '-']).filter(|u| matches!(*u, ".nan" | ".NaN" | ".NAN")) {
            let _ = u;
            return Some(if t.starts_with('-') { -f64::NAN } else { f64::NAN });
        }
    }
    if let Some(v) = non_finite(t) {
        return Some(v);
    }
    if let Some(v) = integer_as_f64(t) {
        return v.is_finite().then_some(v);
    }
    t.parse::<f64>().ok().filter(|v| v.is_finite())
}

fn integer_as_f64(t: &str) -> Option<f64> {
    if t.starts_with('-') {
        parse_signed(t).map(|v| if v == 0 { -0.0 } else { v as f64 })
    } else {
        parse_unsigned(t).map(|v| v as f64)
    }
}

fn is_signed_nan(t: &str) -> bool {
    t.strip_prefix(['+', '-']).is_some_and(|u| matches!(u, ".nan" | ".NaN" | ".NAN"))
}

/// A float for an untyped read, a numeral too large for `f64` as infinite.
fn float_incl_overflow(s: &Scalar) -> Option<f64> {
    if let Some(v) = parse_f64(s) {
        return Some(v);
    }
    let t = trim(&s.text);
    let unsigned = t.strip_prefix(['+', '-']).unwrap_or(t);
    if !unsigned.as_bytes().first().is_some_and(u8::is_ascii_digit) {
        return None;
    }
    t.parse::<f64>().ok().filter(|v| v.is_infinite())
}

/// A scalar read untyped: null, a boolean, an integer, a float, or a string.
fn any_scalar(s: &Scalar) -> Result<Any, String> {
    if s.is_null() {
        return Ok(Any::Unit);
    }
    let t = trim(&s.text);
    match s.tag {
        Tag::Null => return Err("unexpected value for unit".to_string()),
        Tag::Bool => return parse_bool11(&s.text).map(Any::Bool).ok_or_else(|| "invalid boolean".to_string()),
        Tag::Int => return integer(t).ok_or_else(|| "invalid i128".to_string()),
        Tag::Float => return float_incl_overflow(s).ok_or_else(|| "invalid floating point".to_string()).and_then(|v| typeless(v, &s.text)),
        _ => {}
    }
    if !s.plain || !s.tag.can_be_string() || s.tag == Tag::Binary || s.tag.forces_string() {
        if !s.tag.can_be_string() {
            return Err("cannot deserialize tagged scalar into string".to_string());
        }
        return Ok(Any::Str(s.text.to_string()));
    }
    if let Some(b) = parse_bool11(&s.text) {
        return Ok(Any::Bool(b));
    }
    if is_signed_nan(t) {
        return Ok(Any::Str(s.text.to_string()));
    }
    if let Some(v) = integer(t) {
        return Ok(v);
    }
    if let Some(v) = float_incl_overflow(s) {
        return typeless(v, &s.text);
    }
    Ok(Any::Str(s.text.to_string()))
}

/// A float for an untyped read: a non-finite one is refused.
fn typeless(v: f64, text: &str) -> Result<Any, String> {
    if v.is_finite() {
        Ok(Any::F64(v))
    } else {
        Err(format!("non-finite float `{text}` rejected by the configured policy"))
    }
}

/// An integer of any width, as the untyped read gives it (64 bits when it fits).
fn integer(t: &str) -> Option<Any> {
    if t.starts_with('-') {
        let v = parse_signed(t)?;
        Some(i64::try_from(v).map_or(Any::Big(v), Any::I64))
    } else {
        let v = parse_unsigned(t)?;
        Some(u64::try_from(v).map_or(Any::BigU(v), Any::U64))
    }
}

impl Source<'_> {
    /// Read `items` (a node's events) next, before the rest of the text.
    pub(super) fn replay_items(&mut self, items: Vec<Item>) {
        self.push_replay(items.into(), None);
    }
}
