//! Reading YAML 1.2 (and therefore JSON) text and JSON values within limits, with the field
//! path and line of the first error, shared by scenario files, ROS map YAML and the bindings'
//! values (each layer wraps [`YamlError`] into its own error type). The schema types are read
//! by the crate's own reader (`reader.rs` on `events.rs`, `json_value.rs`: [`from_yaml_schema`],
//! [`from_json_schema`]); any other `Deserialize` type, and the schema types' derived impls that
//! are those readers' oracle in the tests, through serde-saphyr and serde_json
//! ([`from_yaml_str`], [`from_json_value`]).
//!
//! The text is read within limits that keep a hostile file (an alias bomb, a huge document)
//! from exhausting memory or time, while large honest files (hundreds of thousands of
//! obstacles, big inline maps) load: at most [`MAX_TEXT_BYTES`] of text and [`MAX_NODES`]
//! nodes, and alias expansion bounded by [`MAX_ALIASES`] aliases and [`MAX_REPLAYED_EVENTS`]
//! events replayed from them. A breached limit is reported in apfplan's words ("scenario too
//! large: 60000001 nodes, the limit is 50000000").

mod events;
mod json_value;
pub mod kind;
mod reader;
mod scalar;
mod spanned;

pub use spanned::{Location, Spanned};

use serde::de::DeserializeOwned;
use serde_saphyr::budget::BudgetBreach;

/// A YAML or JSON text that does not fit the type it is read into.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct YamlError {
    /// Path of the offending field, e.g. `obstacles[3].vertices` (empty when unknown).
    pub path: String,
    /// 1-based line, when known.
    pub line: Option<u64>,
    pub message: String,
}

impl YamlError {
    fn new(path: impl Into<String>, message: impl Into<String>, line: u64) -> Self {
        YamlError { path: path.into(), line: (line > 0).then_some(line), message: message.into() }
    }
}

/// Most bytes of scenario text (256 MiB).
pub const MAX_TEXT_BYTES: usize = 256 << 20;
/// Most YAML nodes (mappings, sequences and scalars) in a scenario.
pub const MAX_NODES: usize = 50_000_000;
/// Most parser events (nodes and their ends) in a scenario.
pub const MAX_EVENTS: usize = 4 * MAX_NODES;
/// Most aliases (`*name`) in a scenario.
pub const MAX_ALIASES: usize = 50_000;
/// Most events replayed from aliases in a scenario: the total size of every alias expansion.
pub const MAX_REPLAYED_EVENTS: usize = 1_000_000;
/// Deepest nesting of mappings and sequences.
pub const MAX_DEPTH: usize = 64;

/// A size in words: `268435456 bytes (256 MiB)`.
fn bytes(n: usize) -> String {
    if n >= 1 << 20 {
        format!("{n} bytes ({:.0} MiB)", n as f64 / f64::from(1u32 << 20))
    } else {
        format!("{n} bytes")
    }
}

/// A breached budget in apfplan's words.
fn breach_message(breach: &BudgetBreach) -> String {
    match breach {
        BudgetBreach::Nodes { nodes } => format!("scenario too large: {nodes} nodes, the limit is {MAX_NODES}"),
        BudgetBreach::Events { events } => format!("scenario too large: {events} YAML events, the limit is {MAX_EVENTS}"),
        BudgetBreach::ScalarBytes { total_scalar_bytes } => {
            format!("scenario too large: {} of values, the limit is {}", bytes(*total_scalar_bytes), bytes(MAX_TEXT_BYTES))
        }
        BudgetBreach::InputBytes { input_bytes } => format!("scenario too large: {} of text, the limit is {}", bytes(*input_bytes), bytes(MAX_TEXT_BYTES)),
        BudgetBreach::Aliases { aliases } => format!("too many alias expansions: {aliases} aliases, the limit is {MAX_ALIASES}"),
        BudgetBreach::AliasAnchorRatio { aliases, anchors } => {
            format!("too many alias expansions: {aliases} aliases of {anchors} anchors (at most 10 per anchor once there are 100)")
        }
        BudgetBreach::RecordedAnchorEvents { recorded_anchor_events } => {
            format!("too many alias expansions: anchors retain {recorded_anchor_events} YAML events, the limit is {MAX_REPLAYED_EVENTS}")
        }
        BudgetBreach::RecordedAnchorBytes { recorded_anchor_bytes } => {
            format!("too many alias expansions: anchors retain {}, the limit is {}", bytes(*recorded_anchor_bytes), bytes(64 << 20))
        }
        BudgetBreach::Anchors { anchors } => format!("too many anchors: {anchors}, the limit is {MAX_ALIASES}"),
        BudgetBreach::Depth { depth } => format!("nested too deeply: depth {depth}, the limit is {MAX_DEPTH}"),
        BudgetBreach::Documents { documents } => format!("a scenario is one YAML document, this text has at least {documents}"),
        BudgetBreach::MergeKeys { merge_keys } => format!("too many merge keys (`<<`): {merge_keys}"),
        other => format!("scenario too large: a YAML limit was reached ({})", variant_name(other)),
    }
}

/// The lower-case name of a breach without its fields (`SequenceUnbalanced` → `sequence unbalanced`).
fn variant_name(breach: &BudgetBreach) -> String {
    let debug = format!("{breach:?}");
    let name = debug.split([' ', '{', '(']).next().unwrap_or("");
    let mut out = String::new();
    for (i, c) in name.chars().enumerate() {
        if c.is_ascii_uppercase() && i > 0 {
            out.push(' ');
        }
        out.push(c.to_ascii_lowercase());
    }
    out
}

/// The message of a parser error, in apfplan's words where it is about a limit.
fn message_of(e: &serde_saphyr::Error) -> String {
    // The error behind the alias and snippet wrappers.
    let mut inner = e;
    while let serde_saphyr::Error::AliasError { error, .. } | serde_saphyr::Error::WithSnippet { error, .. } = inner {
        inner = error;
    }
    match inner {
        serde_saphyr::Error::Budget { breach, .. } => breach_message(breach),
        serde_saphyr::Error::AliasReplayLimitExceeded { total_replayed_events, max_total_replayed_events, .. } => {
            format!("too many alias expansions: {total_replayed_events} YAML events replayed from aliases, the limit is {max_total_replayed_events}")
        }
        serde_saphyr::Error::AliasExpansionLimitExceeded { expansions, max_expansions_per_anchor, .. } => {
            format!("too many alias expansions: {expansions} of one anchor, the limit is {max_expansions_per_anchor}")
        }
        serde_saphyr::Error::AliasReplayStackDepthExceeded { depth, max_depth, .. } => {
            format!("too many alias expansions: aliases nested {depth} deep, the limit is {max_depth}")
        }
        serde_saphyr::Error::AliasReplayCounterOverflow { .. } => "too many alias expansions".to_string(),
        _ => {
            let raw = e.to_string();
            // serde-saphyr appends " at line L column C" (and, for a value through an alias,
            // " (defined at line L column C)"); the line is reported separately.
            let raw = raw.split(" (defined at line ").next().unwrap_or(&raw);
            humanize_serde_message(raw.split(" at line ").next().unwrap_or(raw).trim())
        }
    }
}

/// The reader's options: no snippets, apfplan's limits.
fn options() -> serde_saphyr::Options {
    serde_saphyr::options! {
        with_snippet: false,
        budget: serde_saphyr::budget! {
            max_reader_input_bytes: Some(MAX_TEXT_BYTES),
            max_events: MAX_EVENTS,
            max_nodes: MAX_NODES,
            max_total_scalar_bytes: MAX_TEXT_BYTES,
            max_aliases: MAX_ALIASES,
            max_anchors: MAX_ALIASES,
            max_recorded_anchor_events: MAX_REPLAYED_EVENTS,
            max_depth: MAX_DEPTH,
        },
        alias_limits: serde_saphyr::alias_limits! {
            max_total_replayed_events: MAX_REPLAYED_EVENTS,
        },
    }
}

/// Text over [`MAX_TEXT_BYTES`].
fn too_large(text: &str) -> Option<YamlError> {
    (text.len() > MAX_TEXT_BYTES)
        .then(|| YamlError::new("", format!("scenario too large: {} of text, the limit is {}", bytes(text.len()), bytes(MAX_TEXT_BYTES)), 0))
}

/// Deserialize YAML or JSON text into `T`, reporting the field path and line of an error.
pub fn from_yaml_str<T: DeserializeOwned>(text: &str) -> Result<T, YamlError> {
    if let Some(e) = too_large(text) {
        return Err(e);
    }
    let mut path = String::new();
    let result = serde_saphyr::with_deserializer_from_str_with_options(text, options(), |de| {
        serde_path_to_error::deserialize(de).map_err(|e| {
            path = e.path().to_string();
            e.into_inner()
        })
    });
    result.map_err(|e| {
        let line = e.location().map_or(0, |l| l.line());
        YamlError::new(clean_path(&path), message_of(&e), line)
    })
}

/// [`from_yaml_str`] for a schema type, read by the crate's reader on the parser's events (the same
/// values and errors as the derived impls through serde-saphyr, a fraction of the code).
pub fn from_yaml_schema<T: kind::Schema>(text: &str) -> Result<T, YamlError> {
    read_yaml(text, T::KIND).map(T::from_val)
}

fn read_yaml(text: &str, kind: &'static kind::Kind) -> Result<kind::Val, YamlError> {
    if let Some(e) = too_large(text) {
        return Err(e);
    }
    reader::read(text, kind).map_err(|e| YamlError::new(clean_path(&e.path), humanize_serde_message(&e.message), e.line))
}

/// The path of a JSON value's error under `context`.
fn json_path(path: &str, context: &str) -> String {
    let p = clean_path(path);
    let p = if p.is_empty() { ".".to_string() } else { p };
    match (context.is_empty(), p.as_str()) {
        (true, ".") => String::new(),
        (true, _) => p.clone(),
        (false, ".") => context.to_string(),
        (false, _) => format!("{context}.{p}"),
    }
}

/// Deserialize a JSON value into `T`, reporting the field path of an error.
pub fn from_json_value<T: DeserializeOwned>(value: serde_json::Value, context: &str) -> Result<T, YamlError> {
    serde_path_to_error::deserialize(value)
        .map_err(|e| YamlError::new(json_path(&e.path().to_string(), context), humanize_serde_message(&e.into_inner().to_string()), 0))
}

/// [`from_json_value`] for a schema type (see [`from_yaml_schema`]).
pub fn from_json_schema<T: kind::Schema>(value: serde_json::Value, context: &str) -> Result<T, YamlError> {
    read_json(value, T::KIND, context).map(T::from_val)
}

fn read_json(value: serde_json::Value, kind: &'static kind::Kind, context: &str) -> Result<kind::Val, YamlError> {
    json_value::read(&value, kind).map_err(|e| YamlError::new(json_path(&e.path, context), humanize_serde_message(&e.message), 0))
}

/// The user's view of a serde path: no `.value` of the span wrappers, nothing for the root
/// or an unknown position.
fn clean_path(path: &str) -> String {
    let p = path.replace(".value", "");
    if p == "." || p == "?" {
        String::new()
    } else {
        p
    }
}

/// A number for a message: plain when short, scientific when huge or tiny.
pub fn show_number(v: f64) -> String {
    if v.is_finite() && v != 0.0 && !(1e-4..1e7).contains(&v.abs()) {
        format!("{v:e}")
    } else {
        format!("{v}")
    }
}

/// Levenshtein distance, for "did you mean".
fn edit_distance(a: &str, b: &str) -> usize {
    let b: Vec<char> = b.chars().collect();
    let mut prev: Vec<usize> = (0..=b.len()).collect();
    for (i, ca) in a.chars().enumerate() {
        let mut cur = vec![i + 1; b.len() + 1];
        for (j, &cb) in b.iter().enumerate() {
            cur[j + 1] = (prev[j] + usize::from(ca != cb)).min(prev[j + 1] + 1).min(cur[j] + 1);
        }
        prev = cur;
    }
    prev[b.len()]
}

/// The closest of `candidates` to `word`, if it is close enough to be a typo.
pub fn did_you_mean<'a>(word: &str, candidates: impl IntoIterator<Item = &'a str>) -> Option<&'a str> {
    candidates.into_iter().map(|c| (edit_distance(word, c), c)).filter(|&(d, c)| d <= 2.max(c.len() / 3) && d < c.len()).min_by_key(|&(d, _)| d).map(|(_, c)| c)
}

/// A Rust or serde type name as what a file must hold there (`None`: not one of them).
fn wanted(ty: &str) -> Option<&'static str> {
    Some(match ty {
        "u64" => "a whole number >= 0",
        "u32" => "a whole number from 0 to 4294967295",
        "i64" => "a whole number",
        "f64" => "a number",
        "floating point" => "a number (as 12.5 or 1e3: finite, unquoted)",
        "bool" | "boolean" => "true or false",
        "string" => "a string",
        t if t.starts_with("struct ") => "a mapping of keys",
        _ => return None,
    })
}

/// Rewrite serde's "unknown field `x`, expected one of `a`, `b`" (and the same for
/// variants) into a shorter message with a suggestion.
pub fn humanize_serde_message(msg: &str) -> String {
    if let Some(rest) = msg.strip_prefix("duplicate mapping key: ") {
        let key = rest.split(',').next().unwrap_or(rest).trim();
        return format!("duplicate key `{key}`");
    }
    for (head, noun) in [("unknown field `", "key"), ("unknown variant `", "value")] {
        if let Some(rest) = msg.strip_prefix(head) {
            if let Some((word, tail)) = rest.split_once('`') {
                let expected: Vec<&str> = tail.split('`').skip(1).step_by(2).collect();
                let mut out = format!("unknown {noun} `{word}`");
                if let Some(s) = did_you_mean(word, expected.iter().copied()) {
                    out.push_str(&format!(" (did you mean `{s}`?)"));
                } else if !expected.is_empty() {
                    out.push_str(&format!("; expected one of {}", expected.join(", ")));
                }
                return out;
            }
        }
    }
    // Untagged enums say only that nothing matched: say what is expected instead.
    if msg.starts_with("data did not match any variant of untagged enum NameOrList") {
        return "expected an escape name or a list of names (none, virtual-target, boundary-following, random-walk, virtual-obstacle)".to_string();
    }
    if msg.starts_with("data did not match any variant of untagged enum SmoothSpec") {
        return "expected true, false or a clearance margin >= 0".to_string();
    }
    if msg == "recursive references require weak recursion types" {
        return "an alias inside the node it refers to (a recursive reference)".to_string();
    }
    if msg.starts_with("multiple YAML documents detected") {
        return "a scenario is one YAML document; this text has another after `---`".to_string();
    }
    // serde-saphyr's words for a node of the wrong kind.
    match msg {
        "expected string scalar" => return "expected a single value, got a sequence or a mapping".to_string(),
        "expected mapping start" => return "expected a mapping of keys".to_string(),
        "expected sequence start" => return "expected a sequence".to_string(),
        _ => {}
    }
    // A scalar that is not of the type asked for: serde-saphyr's `invalid {type}`.
    if let Some(want) = msg.strip_prefix("invalid ").and_then(wanted) {
        return format!("expected {want}");
    }
    if let Some(rest) = msg.strip_prefix("cannot deserialize null into ") {
        let want = rest.split(';').next().unwrap_or(rest).trim();
        return format!("expected {}, got nothing (null)", wanted(want).unwrap_or(want));
    }
    if let Some((_, rest)) = msg.split_once("non-finite float `") {
        if msg.ends_with("rejected by the configured policy") {
            let value = rest.split('`').next().unwrap_or("");
            return format!("must be a finite number, got `{value}`");
        }
    }
    for head in ["invalid type: ", "invalid value: "] {
        if let Some((got, want)) = msg.strip_prefix(head).and_then(|rest| rest.split_once(", expected ")) {
            return format!("expected {}, got {got}", wanted(want).unwrap_or(want));
        }
    }
    msg.to_string()
}
