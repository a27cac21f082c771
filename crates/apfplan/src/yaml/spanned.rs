//! A value with the place in the text it came from: what the scenario schema keeps for the
//! fields whose errors are found after parsing (a bad radius, an obstacle that overlaps the
//! start), so that those errors can name their line too.

use serde::{Deserialize, Deserializer, Serialize, Serializer};

/// A place in the text: 1-based line and column (0 when unknown).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub struct Location {
    line: u32,
    column: u32,
}

impl Location {
    /// No place (a value built in code, not read from text).
    pub const UNKNOWN: Location = Location { line: 0, column: 0 };

    /// Line `line` and column `column` (1-based; values past `u32::MAX` are kept at it).
    pub fn new(line: usize, column: usize) -> Location {
        Location { line: u32::try_from(line).unwrap_or(u32::MAX), column: u32::try_from(column).unwrap_or(u32::MAX) }
    }

    /// 1-based line (0: unknown).
    pub fn line(&self) -> u64 {
        u64::from(self.line)
    }

    /// 1-based column (0: unknown).
    pub fn column(&self) -> u64 {
        u64::from(self.column)
    }
}

/// `value` and where it is: `referenced` is where the text uses it (an alias's place, for a
/// value reached through one), `defined` where it is written.
#[derive(Clone, Debug, PartialEq)]
pub struct Spanned<T> {
    pub value: T,
    pub referenced: Location,
    pub defined: Location,
}

impl<T> Spanned<T> {
    pub fn new(value: T, referenced: Location, defined: Location) -> Self {
        Spanned { value, referenced, defined }
    }
}

impl<T: Serialize> Serialize for Spanned<T> {
    /// The value only.
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        self.value.serialize(s)
    }
}

/// serde-saphyr's own `Spanned` (what the derived schema impls read, the reader's oracle in
/// `tests/schema_reader.rs`), its locations kept as line and column.
impl<'de, T: Deserialize<'de>> Deserialize<'de> for Spanned<T> {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let s = serde_saphyr::Spanned::<T>::deserialize(d)?;
        let at = |l: serde_saphyr::Location| Location::new(l.line() as usize, l.column() as usize);
        Ok(Spanned { value: s.value, referenced: at(s.referenced), defined: at(s.defined) })
    }
}
