//! What a YAML scalar's text is, by serde-saphyr's rules (its defaults): YAML 1.2's numbers
//! with their underscores and `0x`/`0o`/`0b` forms (an integer spelling read as a float too),
//! YAML 1.1's booleans, the null spellings (in `events::Scalar`), `!!binary` as base64 text, and
//! what an untyped read makes of a scalar.

use super::events::{Scalar, Tag};

/// A scalar (or, for a key, a node) read untyped (serde's `deserialize_any`).
#[derive(Clone, Debug)]
pub enum Any {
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

impl Any {
    /// The value as serde's `Unexpected` shows it.
    pub fn unexpected(&self) -> String {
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

    /// A key's text as `serde_path_to_error` captures it (strings, booleans and numbers).
    pub fn key_text(&self) -> Option<String> {
        match self {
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
}

fn trim(s: &str) -> &str {
    s.trim_matches([' ', '\t', '\r', '\n'])
}

/// YAML 1.1's booleans: y, yes, on, true and n, no, off, false, in any case.
pub fn parse_bool11(s: &str) -> Option<bool> {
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

/// An integer without its sign: its magnitude (`0x`, `0o`, `0b` prefixes; a decimal one without
/// a leading zero).
fn magnitude(rest: &str) -> Option<u128> {
    for (p, r) in [("0x", 16), ("0X", 16), ("0o", 8), ("0O", 8), ("0b", 2), ("0B", 2)] {
        if let Some(d) = rest.strip_prefix(p) {
            return digits(d, r);
        }
    }
    if rest.starts_with('0') && rest != "0" || rest.bytes().any(|c| !(c.is_ascii_digit() || c == b'_')) {
        return None;
    }
    digits(rest, 10)
}

pub fn parse_unsigned(s: &str) -> Option<u128> {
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
    if !neg {
        i128::try_from(m).ok()
    } else if m == (i128::MAX as u128) + 1 {
        Some(i128::MIN)
    } else {
        i128::try_from(m).ok().map(|v| -v)
    }
}

fn is_signed_nan(t: &str) -> bool {
    t.strip_prefix(['+', '-']).is_some_and(|u| matches!(u, ".nan" | ".NaN" | ".NAN"))
}

/// `.inf`, `-.inf`, `.nan` and their capitalised spellings (a `-.nan` keeps its sign under a
/// `!!float` tag only).
fn non_finite(t: &str, float_tag: bool) -> Option<f64> {
    let (neg, u) = match t.strip_prefix('-') {
        Some(r) => (true, r),
        None => (false, t.strip_prefix('+').unwrap_or(t)),
    };
    match u {
        ".nan" | ".NaN" | ".NAN" => Some(if neg && float_tag { -f64::NAN } else { f64::NAN }),
        ".inf" | ".Inf" | ".INF" => Some(if neg { f64::NEG_INFINITY } else { f64::INFINITY }),
        _ => None,
    }
}

/// A YAML number for an `f64`: `.inf`/`.nan`, an integer in any of its forms, or a decimal
/// that is finite.
pub fn parse_f64(s: &Scalar) -> Option<f64> {
    let t = trim(&s.text);
    if let Some(v) = non_finite(t, s.tag == Tag::Float) {
        return Some(v);
    }
    let int = if t.starts_with('-') { parse_signed(t).map(|v| if v == 0 { -0.0 } else { v as f64 }) } else { parse_unsigned(t).map(|v| v as f64) };
    if let Some(v) = int {
        return v.is_finite().then_some(v);
    }
    t.parse::<f64>().ok().filter(|v| v.is_finite())
}

/// A float for an untyped read: a numeral too large for an `f64` is infinite.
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

/// An integer of any width, as an untyped read gives it (64 bits when it fits).
fn integer(t: &str) -> Option<Any> {
    if t.starts_with('-') {
        let v = parse_signed(t)?;
        Some(i64::try_from(v).map_or(Any::Big(v), Any::I64))
    } else {
        let v = parse_unsigned(t)?;
        Some(u64::try_from(v).map_or(Any::BigU(v), Any::U64))
    }
}

/// A float for an untyped read: a non-finite one is refused.
fn typeless(v: f64, text: &str) -> Result<Any, String> {
    if v.is_finite() {
        Ok(Any::F64(v))
    } else {
        Err(format!("non-finite float `{text}` rejected by the configured policy"))
    }
}

/// A `!!binary` scalar's text (base64 of UTF-8).
pub fn binary_text(s: &str) -> Result<String, String> {
    let mut bits: u32 = 0;
    let mut n = 0;
    let mut out = Vec::new();
    let mut pad = 0;
    for c in s.bytes().filter(|c| !c.is_ascii_whitespace()) {
        let v = match c {
            b'A'..=b'Z' => c - b'A',
            b'a'..=b'z' => c - b'a' + 26,
            b'0'..=b'9' => c - b'0' + 52,
            b'+' => 62,
            b'/' => 63,
            b'=' => {
                pad += 1;
                continue;
            }
            _ => return Err("invalid base64 in a !!binary scalar".to_string()),
        };
        if pad > 0 {
            return Err("invalid base64 in a !!binary scalar".to_string());
        }
        bits = bits << 6 | u32::from(v);
        n += 6;
        if n >= 8 {
            n -= 8;
            out.push((bits >> n) as u8);
        }
    }
    String::from_utf8(out).map_err(|_| {
        "!!binary scalar is not valid UTF-8 so cannot be stored into string. If you just use !!binary for documentation/annotation, set ignore_binary_tag_for_string in Options"
            .to_string()
    })
}

/// A scalar read untyped: null, a boolean, an integer, a float, or a string.
pub fn any_scalar(s: &Scalar) -> Result<Any, String> {
    if s.is_null() {
        return Ok(Any::Unit);
    }
    let t = trim(&s.text);
    match s.tag {
        Tag::Null => return Err("unexpected value for unit".to_string()),
        Tag::Bool => return parse_bool11(&s.text).map(Any::Bool).ok_or_else(|| "invalid boolean".to_string()),
        Tag::Int => return integer(t).ok_or_else(|| format!("invalid {}", if t.starts_with('-') { "i128" } else { "u128" })),
        Tag::Float => return float_incl_overflow(s).ok_or_else(|| "invalid floating point".to_string()).and_then(|v| typeless(v, &s.text)),
        Tag::Binary => return binary_text(&s.text).map(Any::Str),
        _ => {}
    }
    if !s.plain || !s.tag.can_be_string() || s.tag.forces_string() {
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
