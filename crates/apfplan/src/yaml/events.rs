//! YAML text as a stream of nodes' events (granit-parser's), within apfplan's limits: one
//! document, anchors recorded as their events arrive and aliases replayed from them (each
//! replayed event keeps where it was written, and where the alias that brought it is).

use super::spanned::Location;
use super::{MAX_ALIASES, MAX_DEPTH, MAX_EVENTS, MAX_NODES, MAX_REPLAYED_EVENTS};

/// Most merge keys (`<<`) in a text (serde-saphyr's default).
const MAX_MERGE_KEYS: usize = 10_000;
use granit_parser::{ErrorKind, Event, Parser, ScalarStyle, StrInput};
use std::rc::Rc;

/// A node's tag, as far as the reader tells them apart.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Tag {
    None,
    Str,
    Int,
    Float,
    Bool,
    Null,
    Seq,
    Map,
    Binary,
    Timestamp,
    Merge,
    Value,
    /// A bare `!`.
    NonSpecific,
    /// An application tag (`!circle`).
    Other,
}

impl Tag {
    fn of(tag: Option<&granit_parser::Tag>) -> Tag {
        let Some(t) = tag else { return Tag::None };
        if let Some(core) = t.core_suffix() {
            return match core {
                "str" => Tag::Str,
                "int" => Tag::Int,
                "float" => Tag::Float,
                "bool" => Tag::Bool,
                "null" => Tag::Null,
                "seq" => Tag::Seq,
                "map" => Tag::Map,
                _ => Tag::Other,
            };
        }
        match t.suffix_in_namespace("tag:yaml.org,2002:").as_deref() {
            Some("binary") => return Tag::Binary,
            Some("timestamp") => return Tag::Timestamp,
            Some("merge") => return Tag::Merge,
            Some("value") => return Tag::Value,
            _ => {}
        }
        match t.suffix_in_namespace("!").as_deref() {
            Some("") => Tag::NonSpecific,
            _ => Tag::Other,
        }
    }

    /// The kind of node the tag is for (`None`: any), as serde-saphyr checks it.
    fn node(self) -> Option<u8> {
        match self {
            Tag::Seq => Some(1),
            Tag::Map => Some(2),
            Tag::None | Tag::NonSpecific | Tag::Other => None,
            _ => Some(0),
        }
    }

    /// A tag that fixes a scalar's type (YAML's core schema).
    pub fn is_core(self) -> bool {
        matches!(self, Tag::Int | Tag::Float | Tag::Bool | Tag::Null | Tag::Seq | Tag::Map | Tag::Str)
    }

    /// A tag that makes a scalar a string.
    pub fn forces_string(self) -> bool {
        matches!(self, Tag::Str | Tag::NonSpecific)
    }

    /// A scalar with this tag (a quoted one's taken as [`Tag::Str`]) can be read for a type of
    /// tag `expected`: the same tag, or one that says nothing of the type.
    pub fn agrees(self, expected: Tag) -> bool {
        self == expected || matches!(self, Tag::None | Tag::Other | Tag::Merge | Tag::Value) || self == Tag::NonSpecific && expected == Tag::Str
    }

    /// A scalar with this tag can be read as a string.
    pub fn can_be_string(self) -> bool {
        matches!(self, Tag::None | Tag::Str | Tag::Merge | Tag::Value | Tag::Other | Tag::NonSpecific)
    }
}

/// A scalar: its text, whether it was written plain (unquoted, not a block scalar), its tag,
/// the tag as written (`!!int`) and the tag's name when it is an application tag (`circle` of
/// `!circle`: the variant it names, for an enum).
#[derive(Clone, Debug)]
pub struct Scalar {
    pub text: Box<str>,
    pub plain: bool,
    pub tag: Tag,
    pub tag_text: Option<Rc<str>>,
    pub tag_name: Option<Rc<str>>,
}

impl Scalar {
    /// Spelt as YAML's null: `~`, `null`, `Null`, `NULL` or nothing.
    fn null_spelling(&self) -> bool {
        matches!(&*self.text, "" | "~" | "null" | "Null" | "NULL")
    }

    /// YAML's null: a null spelling, plain, without a tag that says otherwise (or `!!null` of
    /// one of those).
    pub fn is_null(&self) -> bool {
        (self.tag == Tag::Null && self.null_spelling())
            || (!self.tag.is_core() && !self.tag.forces_string() && !matches!(self.tag, Tag::Binary | Tag::Timestamp) && self.plain && self.null_spelling())
    }

    /// Null where a string is asked for (serde-saphyr's "cannot deserialize null into string").
    pub fn is_null_for_string(&self) -> bool {
        !self.tag.forces_string() && (self.tag == Tag::Null || self.plain && self.null_spelling())
    }
}

/// One event of a node.
#[derive(Clone, Debug)]
pub enum Ev {
    Scalar(Rc<Scalar>),
    /// A sequence's start and the name of its application tag (as [`Scalar::tag_name`]; a
    /// core tag is checked when the event is read).
    SeqStart {
        tag_name: Option<Rc<str>>,
    },
    SeqEnd,
    MapStart {
        tag_name: Option<Rc<str>>,
    },
    MapEnd,
    /// The document ended (no node: an empty text).
    End,
}

/// An event and where it is: `at` where it is written, `referenced` where the text uses it
/// (the alias, for an event replayed from an anchor; `at` otherwise).
#[derive(Clone, Debug)]
pub struct Item {
    pub ev: Ev,
    pub at: Location,
    pub referenced: Location,
}

/// A failure of the text itself: its message (in apfplan's words for a limit) and line.
#[derive(Clone, Debug)]
pub struct Fail {
    pub message: String,
    pub line: u64,
}

impl Fail {
    pub fn new(message: impl Into<String>, line: u64) -> Fail {
        Fail { message: message.into(), line }
    }
}

struct Recording {
    anchor: usize,
    items: Vec<Item>,
    depth: usize,
}

struct Replay {
    items: Rc<[Item]>,
    pos: usize,
    /// Where the text uses the items: the alias's place, or a merge's source.
    referenced: Location,
    /// A merge's source, read again: neither recorded nor counted (it was, when first read).
    merge: bool,
}

/// The events of one YAML document.
pub struct Source<'a> {
    parser: Parser<'a, StrInput<'a>>,
    peeked: Option<Item>,
    anchors: Vec<Option<Rc<[Item]>>>,
    recording: Vec<Recording>,
    replay: Vec<Replay>,
    events: usize,
    nodes: usize,
    depth: usize,
    aliases: usize,
    anchors_defined: usize,
    recorded: usize,
    replayed: usize,
    documents: usize,
    merge_keys: usize,
    ended: bool,
    last_line: u64,
}

/// A node's tag (`node`: 0 a scalar, 1 a sequence, 2 a mapping): what it is, as written, and
/// the name of an application tag; a core tag on another kind of node is refused.
#[allow(clippy::type_complexity)]
fn tag_parts(tag: Option<&granit_parser::Tag>, node: u8, at: Location) -> Result<(Tag, Option<Rc<str>>, Option<Rc<str>>), Fail> {
    let Some(t) = tag else { return Ok((Tag::None, None, None)) };
    let kind = Tag::of(Some(t));
    let text: Rc<str> = format!("{}{}", t.original_handle(), t.suffix()).into();
    if kind.node().is_some_and(|n| n != node) {
        return Err(Fail::new(format!("unsupported tag `{text}`"), at.line()));
    }
    let name = (kind == Tag::Other).then(|| t.suffix_in_namespace("!").map_or_else(|| t.to_string().into(), |n| Rc::from(n.as_ref())));
    Ok((kind, Some(text), name))
}

fn parser_options() -> granit_parser::Options {
    let mut o = granit_parser::Options::default();
    o.block_nesting_limit = o.block_nesting_limit.max(MAX_DEPTH + 1);
    o.emit_comments = false;
    o
}

fn scan_message(e: &granit_parser::ScanError) -> String {
    match e.kind() {
        ErrorKind::UnknownAnchor => "alias references unknown anchor".to_string(),
        _ => e.info(),
    }
}

impl<'a> Source<'a> {
    pub fn new(text: &'a str) -> Self {
        Source {
            parser: Parser::new_from_str_with_options(text, parser_options()),
            peeked: None,
            anchors: Vec::new(),
            recording: Vec::new(),
            replay: Vec::new(),
            events: 0,
            nodes: 0,
            depth: 0,
            aliases: 0,
            anchors_defined: 0,
            recorded: 0,
            replayed: 0,
            documents: 0,
            merge_keys: 0,
            ended: false,
            last_line: 0,
        }
    }

    /// The line of the last event read (for an error at the end of the text).
    pub fn last_line(&self) -> u64 {
        self.last_line
    }

    /// The next event, not taken.
    pub fn peek(&mut self) -> Result<&Item, Fail> {
        if self.peeked.is_none() {
            let item = self.produce()?;
            self.peeked = Some(item);
        }
        Ok(self.peeked.as_ref().expect("just set"))
    }

    /// The next event, taken.
    pub fn next(&mut self) -> Result<Item, Fail> {
        let item = match self.peeked.take() {
            Some(item) => item,
            None => self.produce()?,
        };
        self.last_line = item.at.line().max(item.referenced.line());
        Ok(item)
    }

    /// Read `items` next (from an alias at `referenced`; `merge`: a merge's source read again).
    pub(super) fn push_replay(&mut self, items: Rc<[Item]>, referenced: Location, merge: bool) {
        debug_assert!(self.peeked.is_none(), "a replay starts before the next event is seen");
        self.replay.push(Replay { items, pos: 0, referenced, merge });
    }

    /// The next event from a replay or the parser, recorded for the anchors open.
    fn produce(&mut self) -> Result<Item, Fail> {
        while let Some(r) = self.replay.last_mut() {
            if let Some(item) = r.items.get(r.pos) {
                r.pos += 1;
                let item = Item { ev: item.ev.clone(), at: item.at, referenced: r.referenced };
                if r.merge {
                    return Ok(item);
                }
                self.replayed += 1;
                if self.replayed > MAX_REPLAYED_EVENTS {
                    return Err(Fail::new(
                        format!("too many alias expansions: {} YAML events replayed from aliases, the limit is {MAX_REPLAYED_EVENTS}", self.replayed),
                        item.referenced.line(),
                    ));
                }
                self.record(&item)?;
                return Ok(item);
            }
            self.replay.pop();
        }
        if self.ended {
            return Ok(Item { ev: Ev::End, at: Location::UNKNOWN, referenced: Location::UNKNOWN });
        }
        loop {
            let Some(next) = self.parser.next_event() else {
                self.ended = true;
                return Ok(Item { ev: Ev::End, at: Location::UNKNOWN, referenced: Location::UNKNOWN });
            };
            let (event, span) = next.map_err(|e| Fail::new(scan_message(&e), e.marker().line() as u64))?;
            let at = Location::new(span.start.line(), span.start.col() + 1);
            self.events += 1;
            if self.events > MAX_EVENTS {
                return Err(Fail::new(format!("scenario too large: {} YAML events, the limit is {MAX_EVENTS}", self.events), at.line()));
            }
            let (ev, anchor) = match event {
                Event::StreamStart { .. } | Event::DocumentEnd { .. } => continue,
                Event::DocumentStart { .. } => {
                    self.documents += 1;
                    if self.documents > 1 {
                        // At the second document's first event (its first node).
                        let line = match self.parser.next_event() {
                            Some(Ok((_, span))) => span.start.line() as u64,
                            _ => at.line(),
                        };
                        return Err(Fail::new("multiple YAML documents detected; use from_str_multiple or from_str_multiple_with_options", line));
                    }
                    continue;
                }
                Event::StreamEnd { .. } => {
                    self.ended = true;
                    // serde-saphyr's check once the text is read: aliases are not an anchor's
                    // tenfold, once there are a hundred.
                    let anchors = self.anchors_defined;
                    if self.aliases >= 100 && (anchors == 0 || self.aliases > 10 * anchors) {
                        let message =
                            format!("too many alias expansions: {} aliases of {anchors} anchors (at most 10 per anchor once there are 100)", self.aliases);
                        return Err(Fail::new(message, at.line()));
                    }
                    return Ok(Item { ev: Ev::End, at, referenced: at });
                }
                Event::Alias { anchor_id, .. } => {
                    self.aliases += 1;
                    if self.aliases > MAX_ALIASES {
                        return Err(Fail::new(format!("too many alias expansions: {} aliases, the limit is {MAX_ALIASES}", self.aliases), at.line()));
                    }
                    let Some(items) = self.anchors.get(anchor_id).cloned().flatten() else {
                        let open = self.recording.iter().any(|r| r.anchor == anchor_id);
                        let message = if open { "recursive references require weak recursion types" } else { "alias references unknown anchor" };
                        return Err(Fail::new(message, at.line()));
                    };
                    self.push_replay(items, at, false);
                    return self.produce();
                }
                Event::Scalar { value, style, anchor_id, tag, .. } => {
                    let (tag, tag_text, tag_name) = tag_parts(tag.as_deref(), 0, at)?;
                    let plain = matches!(style, ScalarStyle::Plain { .. });
                    if plain && value.as_ref() == "<<" && matches!(tag, Tag::None | Tag::Merge) {
                        self.merge_keys += 1;
                        if self.merge_keys > MAX_MERGE_KEYS {
                            return Err(Fail::new(format!("too many merge keys (`<<`): {}", self.merge_keys), at.line()));
                        }
                    }
                    (Ev::Scalar(Rc::new(Scalar { text: value.as_ref().into(), plain, tag, tag_text, tag_name })), anchor_id)
                }
                Event::SequenceStart { anchor_id, tag, .. } => {
                    let (_, _, tag_name) = tag_parts(tag.as_deref(), 1, at)?;
                    (Ev::SeqStart { tag_name }, anchor_id)
                }
                Event::MappingStart { anchor_id, tag, .. } => {
                    let (_, _, tag_name) = tag_parts(tag.as_deref(), 2, at)?;
                    (Ev::MapStart { tag_name }, anchor_id)
                }
                Event::SequenceEnd { .. } => (Ev::SeqEnd, 0),
                Event::MappingEnd { .. } => (Ev::MapEnd, 0),
                _ => continue,
            };
            let item = Item { ev, at, referenced: at };
            if anchor != 0 {
                self.anchors_defined += 1;
                if self.anchors_defined > MAX_ALIASES {
                    return Err(Fail::new(format!("too many anchors: {}, the limit is {MAX_ALIASES}", self.anchors_defined), at.line()));
                }
                self.recording.push(Recording { anchor, items: Vec::new(), depth: 0 });
            }
            self.record(&item)?;
            return Ok(item);
        }
    }

    /// Count `item` (nodes, depth) and add it to the recordings open, closing those it ends.
    fn record(&mut self, item: &Item) -> Result<(), Fail> {
        let line = item.referenced.line();
        let opens = matches!(item.ev, Ev::SeqStart { .. } | Ev::MapStart { .. });
        let closes = matches!(item.ev, Ev::SeqEnd | Ev::MapEnd);
        if opens || matches!(item.ev, Ev::Scalar(_)) {
            self.nodes += 1;
            if self.nodes > MAX_NODES {
                return Err(Fail::new(format!("scenario too large: {} nodes, the limit is {MAX_NODES}", self.nodes), line));
            }
        }
        if opens {
            self.depth += 1;
            if self.depth > MAX_DEPTH {
                return Err(Fail::new(format!("nested too deeply: depth {}, the limit is {MAX_DEPTH}", self.depth), line));
            }
        } else if closes {
            self.depth = self.depth.saturating_sub(1);
        }
        let mut k = 0;
        while k < self.recording.len() {
            let r = &mut self.recording[k];
            r.items.push(item.clone());
            self.recorded += 1;
            if opens {
                r.depth += 1;
            } else if closes {
                r.depth -= 1;
            }
            if r.depth == 0 {
                let r = self.recording.remove(k);
                if self.anchors.len() <= r.anchor {
                    self.anchors.resize(r.anchor + 1, None);
                }
                self.anchors[r.anchor] = Some(r.items.into());
            } else {
                k += 1;
            }
        }
        if self.recorded > MAX_REPLAYED_EVENTS {
            return Err(Fail::new(
                format!("too many alias expansions: anchors retain {} YAML events, the limit is {MAX_REPLAYED_EVENTS}", self.recorded),
                line,
            ));
        }
        Ok(())
    }
}
