//! The scenario schema read from YAML text: each [`Kind`] read from the events of
//! [`Source`] by one recursive descent, into the untyped [`Val`] that
//! [`Schema`](super::kind::Schema) builds the typed spec from.
//!
//! It reads what serde-saphyr's deserializer read through the derived schema impls (which stay,
//! as the oracle of `tests/schema_reader.rs`): the scalar rules of `scalar.rs`, merge keys
//! (`<<`, nested, explicit keys first), duplicate keys, the core tags and their node kinds,
//! application tags naming an enum's variant, and the errors at the same field path and line,
//! in the same words. It is a fraction of the code: serde's visitors instantiate a
//! deserializer's every method once per visitor type.

use super::events::{Ev, Fail, Item, Scalar, Source, Tag};
use super::kind::{Chain, EnumDesc, Kind, StructDesc, Val};
use super::scalar::{any_scalar, binary_text, parse_bool11, parse_f64, parse_unsigned, Any};
use std::collections::HashSet;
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
    // The rest of the text: only its end (a second document is the source's error).
    r.next(&Chain::Root)?;
    Ok(v)
}

struct Reader<'a> {
    src: Source<'a>,
}

type Res<T> = Result<T, ReadError>;

fn at(chain: &Chain, line: u64, message: impl Into<String>) -> ReadError {
    ReadError { path: chain.path(), line, message: message.into() }
}

fn fail(chain: &Chain, f: Fail) -> ReadError {
    at(chain, f.line, f.message)
}

/// A mapping's key: a scalar, or a sequence or mapping (its events).
enum Key {
    Scalar(Rc<Scalar>, u64),
    Node(Vec<Item>),
}

/// A mapping being read: its keys so far (duplicates), the keys read (a merged key the mapping
/// has already is not read again), and the merge sources still to read, each a mapping's events.
#[derive(Default)]
struct MapRead {
    dups: HashSet<String>,
    taken: HashSet<String>,
    /// The sources to read after the keys of the mapping now read (its own `<<`s).
    pending: Vec<Rc<[Item]>>,
    /// The sources left, the next last.
    stack: Vec<Rc<[Item]>>,
    in_source: bool,
}

/// `s` as a merge key: `<<`, plain, untagged or `!!merge`.
fn is_merge_key(s: &Scalar) -> bool {
    s.plain && &*s.text == "<<" && matches!(s.tag, Tag::None | Tag::Merge)
}

/// A key's identity for duplicates (its value: `~` and `null` are one key, `1` and `'1'` two)
/// and its spelling in the message.
fn fingerprint(s: &Scalar) -> (String, Option<String>) {
    match any_scalar(s) {
        Ok(Any::Unit) => ("~".to_string(), Some("null".to_string())),
        Ok(Any::Str(t)) => (format!("s{t}"), Some(t)),
        Ok(v) => (format!("v{}", v.key_text().unwrap_or_default()), Some(s.text.to_string())),
        Err(_) => (format!("r{}", s.text), Some(s.text.to_string())),
    }
}

/// A collection key's identity: its events.
fn node_fingerprint(items: &[Item]) -> String {
    let mut out = String::from("n");
    for item in items {
        match &item.ev {
            Ev::Scalar(s) => {
                out.push_str(&fingerprint(s).0);
                out.push('\u{1}');
            }
            Ev::SeqStart { .. } => out.push('['),
            Ev::SeqEnd => out.push(']'),
            Ev::MapStart { .. } => out.push('{'),
            Ev::MapEnd => out.push('}'),
            Ev::End => {}
        }
    }
    out
}

fn duplicate(chain: &Chain, line: u64, shown: Option<&str>) -> ReadError {
    let key = chain.key(None);
    match shown {
        Some(k) => at(&key, line, format!("duplicate mapping key: {k}, set DuplicateKeyPolicy in Options if acceptable")),
        None => at(&key, line, "duplicate mapping key, set DuplicateKeyPolicy in Options if acceptable"),
    }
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
            Kind::F64 => {
                let (s, line) = self.scalar(chain, Tag::Float, "floating point")?;
                parse_f64(&s).map(Val::F64).ok_or_else(|| at(chain, line, "invalid floating point"))
            }
            Kind::U64 => {
                let (s, line) = self.scalar(chain, Tag::Int, "u64")?;
                parse_unsigned(&s.text).and_then(|v| u64::try_from(v).ok()).map(Val::U64).ok_or_else(|| at(chain, line, "invalid u64"))
            }
            Kind::U32 => {
                let (s, line) = self.scalar(chain, Tag::Int, "u32")?;
                parse_unsigned(&s.text).and_then(|v| u32::try_from(v).ok()).map(Val::U32).ok_or_else(|| at(chain, line, "invalid u32"))
            }
            Kind::Bool => {
                let (s, line) = self.scalar(chain, Tag::Bool, "boolean")?;
                parse_bool11(&s.text).map(Val::Bool).ok_or_else(|| at(chain, line, "invalid boolean"))
            }
            Kind::Str => {
                let item = self.next(chain)?;
                self.string(chain, &item).map(Val::Str)
            }
            Kind::Option(k) => {
                let item = self.peek(chain)?;
                let none = match &item.ev {
                    Ev::End => true,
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
                let v = self.read(k, chain)?;
                Ok(Val::Spanned(Box::new((v, item.referenced, item.at))))
            }
            Kind::Smooth => match self.untagged(chain)? {
                (Any::Bool(b), _) => Ok(Val::Bool(b)),
                (Any::U64(x), _) => Ok(Val::F64(x as f64)),
                (Any::I64(x), _) => Ok(Val::F64(x as f64)),
                (Any::F64(x), _) => Ok(Val::F64(x)),
                (_, line) => Err(at(chain, line, "data did not match any variant of untagged enum SmoothSpec")),
            },
            Kind::NameOrList => match self.untagged(chain)? {
                (Any::Str(s), _) => Ok(Val::Str(s)),
                (Any::Seq(Some(v)), _) => Ok(Val::List(v.into_iter().map(Val::Str).collect())),
                (_, line) => Err(at(chain, line, "data did not match any variant of untagged enum NameOrList")),
            },
            Kind::Flag => match self.untagged(chain)? {
                (Any::Bool(b), _) => Ok(Val::Bool(b)),
                (Any::I64(x), _) => Ok(Val::I64(x)),
                (Any::U64(x), _) if i64::try_from(x).is_ok() => Ok(Val::I64(x as i64)),
                (_, line) => Err(at(chain, line, "data did not match any variant of untagged enum Flag")),
            },
            Kind::JsonMap => {
                let item = self.peek(chain)?;
                match &item.ev {
                    Ev::Scalar(s) if s.is_null() => {
                        self.next(chain)?;
                        Ok(Val::Json(Box::default()))
                    }
                    Ev::MapStart { .. } => match self.json(chain)? {
                        serde_json::Value::Object(m) => Ok(Val::Json(Box::new(m))),
                        _ => unreachable!("a mapping"),
                    },
                    _ => Err(at(chain, item.referenced.line(), "expected mapping start")),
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
        let line = item.referenced.line();
        let Ev::Scalar(s) = item.ev else { return Err(at(chain, line, "expected string scalar")) };
        let tag = if !s.plain && s.tag.can_be_string() { Tag::Str } else { s.tag };
        if !tag.agrees(expected) {
            return Err(at(chain, line, format!("invalid {ty}")));
        }
        Ok((s, line))
    }

    /// `item` as a string: a scalar, not null (`!!binary`: its base64 decoded).
    fn string(&mut self, chain: &Chain, item: &Item) -> Res<String> {
        let line = item.referenced.line();
        let Ev::Scalar(s) = &item.ev else { return Err(at(chain, line, "expected string scalar")) };
        string_of(chain, s, line)
    }
}

/// Scalar `s` (on `line`) as a string.
fn string_of(chain: &Chain, s: &Scalar, line: u64) -> Res<String> {
    if s.is_null_for_string() {
        return Err(at(chain, line, "cannot deserialize null into string; use Option<String>"));
    }
    if s.tag == Tag::Binary {
        return binary_text(&s.text).map_err(|m| at(chain, line, m));
    }
    if !s.tag.can_be_string() {
        return Err(at(chain, line, "cannot deserialize tagged scalar into string"));
    }
    Ok(s.text.to_string())
}

impl Reader<'_> {
    fn seq_start(&mut self, chain: &Chain) -> Res<()> {
        let item = self.next(chain)?;
        match item.ev {
            Ev::SeqStart { .. } => Ok(()),
            _ => Err(at(chain, item.referenced.line(), "expected sequence start")),
        }
    }

    /// `[T; n]`: exactly `n` items (one more is read, unchecked, before the error).
    fn array(&mut self, n: usize, kind: &'static Kind, chain: &Chain) -> Res<Val> {
        self.seq_start(chain)?;
        let mut out = Vec::with_capacity(n);
        for i in 0..n {
            let item = self.peek(chain)?;
            if matches!(item.ev, Ev::SeqEnd) {
                return Err(at(chain, item.referenced.line(), format!("invalid length {i}, expected an array of length {n}")));
            }
            out.push(self.read(kind, &Chain::Seq { parent: chain, index: i })?);
        }
        let item = self.peek(chain)?;
        if matches!(item.ev, Ev::SeqEnd) {
            self.next(chain)?;
            return Ok(Val::List(out));
        }
        // The errors in the extra item are the array's.
        self.any(chain, None).map_err(|e| ReadError { path: chain.path(), ..e })?;
        Err(at(chain, item.referenced.line(), format!("invalid length {}, expected a tuple of size {n}", n + 1)))
    }

    /// The next key of the mapping at `chain` (`None`: its end, its merged keys' too), with its
    /// value next in the stream (the caller peeks it at `chain`: an error in fetching the value,
    /// an unknown alias, is the mapping's). `<<` keys are read here: their sources (each a mapping) are
    /// read after the mapping's own keys, one after the other, each source's own `<<`s after its
    /// keys; a merged key the mapping already has is skipped with its value.
    fn next_key(&mut self, chain: &Chain, m: &mut MapRead) -> Res<Option<Key>> {
        let key_chain = chain.key(None);
        loop {
            let item = self.next(&key_chain)?;
            let line = item.referenced.line();
            let key = match item.ev {
                Ev::MapEnd => {
                    m.stack.extend(m.pending.drain(..).rev());
                    let Some(source) = m.stack.pop() else { return Ok(None) };
                    let referenced = source[0].referenced;
                    self.src.push_replay(source, referenced, true);
                    self.next(&key_chain)?;
                    m.in_source = true;
                    continue;
                }
                Ev::Scalar(s) if is_merge_key(&s) => {
                    self.peek(&key_chain)?;
                    let sources = self.merge_sources(chain)?;
                    m.pending.extend(sources);
                    continue;
                }
                Ev::Scalar(s) => Key::Scalar(s, line),
                Ev::SeqStart { .. } | Ev::MapStart { .. } => Key::Node(self.capture_from(&key_chain, item)?),
                Ev::SeqEnd | Ev::End => return Err(at(&key_chain, line, "unexpected container end while reading key")),
            };
            let id = match &key {
                Key::Scalar(s, _) => fingerprint(s).0,
                Key::Node(items) => node_fingerprint(items),
            };
            if !m.in_source {
                if !m.dups.insert(id.clone()) {
                    let shown = match &key {
                        Key::Scalar(s, _) => fingerprint(s).1,
                        Key::Node(_) => None,
                    };
                    return Err(duplicate(chain, line, shown.as_deref()));
                }
            } else if m.taken.contains(&id) {
                self.discard(&key_chain)?;
                continue;
            }
            m.taken.insert(id);
            return Ok(Some(key));
        }
    }

    /// A merge key's value: nothing (null), a mapping, or a sequence of them (nulls and empty
    /// sequences are nothing), each source's keys checked for duplicates.
    fn merge_sources(&mut self, chain: &Chain) -> Res<Vec<Rc<[Item]>>> {
        let key_chain = chain.key(None);
        let items = self.capture(&key_chain)?;
        let bad = |item: &Item| at(&key_chain, item.referenced.line(), "YAML merge value must be mapping or sequence of mappings");
        let mut out: Vec<Rc<[Item]>> = Vec::new();
        match &items[0].ev {
            Ev::Scalar(s) if s.is_null() => {}
            Ev::MapStart { .. } => out.push(items.clone().into()),
            Ev::SeqStart { .. } => {
                let mut k = 1;
                while k + 1 < items.len() {
                    let len = node_len(&items[k..]);
                    match &items[k].ev {
                        Ev::MapStart { .. } => out.push(items[k..k + len].into()),
                        Ev::Scalar(s) if s.is_null() => {}
                        Ev::SeqStart { .. } if len == 2 => {}
                        _ => return Err(bad(&items[k])),
                    }
                    k += len;
                }
            }
            _ => return Err(bad(&items[0])),
        }
        for source in &out {
            let mut keys = HashSet::new();
            let mut k = 1;
            while k + 1 < source.len() {
                let len = node_len(&source[k..]);
                let (id, shown) = match &source[k].ev {
                    Ev::Scalar(s) if is_merge_key(s) => (None, None),
                    Ev::Scalar(s) => {
                        let (id, shown) = fingerprint(s);
                        (Some(id), shown)
                    }
                    _ => (Some(node_fingerprint(&source[k..k + len])), None),
                };
                if let Some(id) = id {
                    if !keys.insert(id) {
                        return Err(duplicate(chain, source[k].referenced.line(), shown.as_deref()));
                    }
                }
                k += len;
                k += node_len(&source[k..]);
            }
        }
        Ok(out)
    }

    /// A struct: a mapping of its fields.
    fn structure(&mut self, d: &'static StructDesc, chain: &Chain) -> Res<Val> {
        let start = self.next(chain)?;
        let map_line = start.referenced.line();
        match start.ev {
            Ev::MapStart { .. } => {}
            // An empty text: an empty mapping when no field is required.
            Ev::End => {
                let empty = d.fields.iter().map(|_| None).collect();
                return d.finish(empty).map_err(|_| at(chain, self.src.last_line().max(1), "unexpected end of input"));
            }
            _ => return Err(at(chain, map_line, "expected mapping start")),
        }
        let mut vals: Vec<Option<Val>> = d.fields.iter().map(|_| None).collect();
        let mut m = MapRead::default();
        while let Some(key) = self.next_key(chain, &mut m)? {
            let key_chain = chain.key(None);
            let (s, line) = match key {
                Key::Scalar(s, line) => (s, line),
                Key::Node(items) => return Err(at(&key_chain, items[0].referenced.line(), "expected string scalar")),
            };
            if let Some(tag) = &s.tag_text {
                return Err(at(&key_chain, line, format!("tag `{tag}` on a struct field name is not allowed by configured policy")));
            }
            let name = string_of(&key_chain, &s, line)?;
            let field = chain.key(Some(name));
            let index = d.fields.iter().position(|f| *f == &*s.text);
            if index.is_none() && d.deny_unknown {
                return Err(at(&field, line, unknown_field(&s.text, d.fields)));
            }
            self.peek(chain)?;
            match index {
                Some(index) => vals[index] = Some(self.read(d.kinds[index], &field)?),
                None => self.any(&field, None).map(|_| ())?,
            }
        }
        d.finish(vals).map_err(|m| at(chain, map_line, m))
    }

    /// An enum of unit variants: the variant's name, a mapping of it to nothing, or a tag
    /// naming it (on nothing).
    fn enumeration(&mut self, e: &'static EnumDesc, chain: &Chain) -> Res<Val> {
        let item = self.next(chain)?;
        let line = item.referenced.line();
        let tag_name = match &item.ev {
            Ev::Scalar(s) => s.tag_name.clone(),
            Ev::SeqStart { tag_name, .. } | Ev::MapStart { tag_name, .. } => tag_name.clone(),
            _ => None,
        };
        if let Some(name) = tag_name {
            let Some(i) = e.variants.iter().position(|v| *v == &*name) else {
                return Err(at(chain, line, format!("tagged enum `{name}` does not match target enum `{}`", e.name)));
            };
            // The tag is the variant; the node its (unit) payload.
            let variant = Chain::Enum { parent: chain, variant: name.to_string() };
            return match &item.ev {
                Ev::Scalar(s) if s.is_null() => Ok(Val::Variant(i)),
                _ => Err(at(&variant, line, "unexpected value for unit")),
            };
        }
        match &item.ev {
            Ev::Scalar(s) => {
                let tag = if !s.plain && s.tag.can_be_string() { Tag::Str } else { s.tag };
                if !tag.agrees(Tag::Str) {
                    return Err(at(chain, line, "invalid enum variant"));
                }
                e.variants.iter().position(|v| *v == &*s.text).map(Val::Variant).ok_or_else(|| at(chain, line, unknown_variant(&s.text, e.variants)))
            }
            Ev::MapStart { .. } => {
                let key = self.next(chain)?;
                let key_line = key.referenced.line();
                let Ev::Scalar(s) = &key.ev else { return Err(at(chain, key_line, "expected string key for externally tagged enum")) };
                let Some(i) = e.variants.iter().position(|v| *v == &*s.text) else { return Err(at(chain, key_line, unknown_variant(&s.text, e.variants))) };
                let variant = Chain::Enum { parent: chain, variant: s.text.to_string() };
                let value = self.next(&variant)?;
                match &value.ev {
                    Ev::Scalar(v) if v.is_null() => {}
                    _ => return Err(at(&variant, value.referenced.line(), "unexpected value for unit enum variant")),
                }
                let end = self.next(&variant)?;
                if !matches!(end.ev, Ev::MapEnd) {
                    return Err(at(&variant, end.referenced.line(), "expected end of mapping after enum variant value"));
                }
                Ok(Val::Variant(i))
            }
            _ => Err(at(chain, line, "externally tagged enum expected scalar or mapping")),
        }
    }

    /// An untagged enum's value read untyped, and the line it starts on.
    fn untagged(&mut self, chain: &Chain) -> Res<(Any, u64)> {
        let line = self.peek(chain)?.referenced.line();
        Ok((self.any(chain, Some("any value"))?, line))
    }

    /// One node read as serde's `deserialize_any` reads it (`expecting`: the visitor's words,
    /// for an integer beyond 64 bits, which it does not take; `None`: skipped, it takes all).
    fn any(&mut self, chain: &Chain, expecting: Option<&str>) -> Res<Any> {
        let item = self.next(chain)?;
        let line = item.referenced.line();
        match item.ev {
            Ev::Scalar(s) => {
                let v = any_scalar(&s).map_err(|m| at(chain, line, m))?;
                match (expecting, &v) {
                    (Some(e), Any::Big(_) | Any::BigU(_)) => Err(at(chain, line, format!("invalid type: {}, expected {e}", v.unexpected()))),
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
                    let v = self.any(&Chain::Seq { parent: chain, index }, expecting)?;
                    index += 1;
                    strs = match (strs, v) {
                        (Some(mut all), Any::Str(s)) => {
                            all.push(s);
                            Some(all)
                        }
                        _ => None,
                    };
                }
            }
            Ev::MapStart { .. } => {
                let mut m = MapRead::default();
                while let Some(key) = self.next_key(chain, &mut m)? {
                    let key = match key {
                        Key::Scalar(s, line) => {
                            let v = any_scalar(&s).map_err(|m| at(&chain.key(None), line, m))?;
                            if let (Some(e), Any::Big(_) | Any::BigU(_)) = (expecting, &v) {
                                return Err(at(&chain.key(v.key_text()), line, format!("invalid type: {}, expected {e}", v.unexpected())));
                            }
                            v.key_text()
                        }
                        Key::Node(_) => None,
                    };
                    self.peek(chain)?;
                    self.any(&chain.key(key), expecting)?;
                }
                Ok(Any::Map)
            }
            _ => Err(at(chain, line, "unexpected event")),
        }
    }

    /// One node as a JSON value (serde_json's `Value` visitor).
    fn json(&mut self, chain: &Chain) -> Res<serde_json::Value> {
        use serde_json::Value;
        let item = self.next(chain)?;
        let line = item.referenced.line();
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
                    out.push(self.json(&Chain::Seq { parent: chain, index: out.len() })?);
                }
            }
            Ev::MapStart { .. } => {
                let mut out = serde_json::Map::new();
                let mut m = MapRead::default();
                while let Some(key) = self.next_key(chain, &mut m)? {
                    let k = match key {
                        Key::Scalar(s, line) => string_of(&chain.key(None), &s, line)?,
                        Key::Node(items) => return Err(at(&chain.key(None), items[0].referenced.line(), "expected string scalar")),
                    };
                    self.peek(chain)?;
                    let v = self.json(&chain.key(Some(k.clone())))?;
                    out.insert(k, v);
                }
                Ok(Value::Object(out))
            }
            _ => Err(at(chain, line, "unexpected event")),
        }
    }

    /// A node's keys and spans only (`scenario::locate`).
    fn tree(&mut self, chain: &Chain) -> Res<Val> {
        let item = self.next(chain)?;
        let line = item.referenced.line();
        let spanned = |next: &Item, v: Val| Val::Spanned(Box::new((v, next.referenced, next.at)));
        match item.ev {
            Ev::Scalar(s) => match any_scalar(&s).map_err(|m| at(chain, line, m))? {
                v @ (Any::Big(_) | Any::BigU(_)) => Err(at(chain, line, format!("invalid type: {}, expected any YAML node", v.unexpected()))),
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
                    let v = self.tree(&Chain::Seq { parent: chain, index: out.len() })?;
                    out.push(spanned(&next, v));
                }
            }
            Ev::MapStart { .. } => {
                let mut out = Vec::new();
                let mut m = MapRead::default();
                while let Some(key) = self.next_key(chain, &mut m)? {
                    let key_chain = chain.key(None);
                    let (v, line) = match key {
                        Key::Scalar(s, line) => (any_scalar(&s).map_err(|m| at(&key_chain, line, m))?, line),
                        Key::Node(items) => (if matches!(items[0].ev, Ev::MapStart { .. }) { Any::Map } else { Any::Seq(None) }, items[0].referenced.line()),
                    };
                    let Some(text) = v.key_text().filter(|_| !matches!(v, Any::Big(_) | Any::BigU(_))) else {
                        return Err(at(&key_chain, line, format!("invalid type: {}, expected a mapping key", v.unexpected())));
                    };
                    let field = chain.key(Some(text.clone()));
                    let next = self.peek(chain)?;
                    let v = self.tree(&field)?;
                    out.push((text, spanned(&next, v)));
                }
                Ok(Val::Tree(out))
            }
            _ => Err(at(chain, line, "unexpected event")),
        }
    }

    /// The events of the next node, taken.
    fn capture(&mut self, chain: &Chain) -> Res<Vec<Item>> {
        let first = self.next(chain)?;
        self.capture_from(chain, first)
    }

    /// The events of the node that `first` (taken) starts, taken.
    fn capture_from(&mut self, chain: &Chain, first: Item) -> Res<Vec<Item>> {
        let mut out = Vec::new();
        let mut depth = 0usize;
        let mut item = first;
        loop {
            match item.ev {
                Ev::SeqStart { .. } | Ev::MapStart { .. } => depth += 1,
                Ev::SeqEnd | Ev::MapEnd => depth = depth.saturating_sub(1),
                Ev::End => return Err(at(chain, item.referenced.line(), "unexpected end of input")),
                Ev::Scalar(_) => {}
            }
            out.push(item);
            if depth == 0 {
                return Ok(out);
            }
            item = self.next(chain)?;
        }
    }

    /// The next node, taken unread.
    fn discard(&mut self, chain: &Chain) -> Res<()> {
        self.capture(chain).map(|_| ())
    }
}

/// The number of events of the node that `items` starts with.
fn node_len(items: &[Item]) -> usize {
    let mut depth = 0usize;
    for (k, item) in items.iter().enumerate() {
        match item.ev {
            Ev::SeqStart { .. } | Ev::MapStart { .. } => depth += 1,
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
