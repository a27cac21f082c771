//! The line of a key path in the scenario text, for errors found after parsing (planner
//! fields are checked after the merge with the preset, where serde's spans are gone).
//!
//! A text search that follows the path one key at a time, each inside the block of its
//! parent (by indentation) or on the parent's own line (flow style); YAML block and flow
//! mappings and JSON are covered. `None` when a key is not found.

fn indent(line: &str) -> usize {
    line.len() - line.trim_start().len()
}

/// Whether `line` has the mapping key `key` at byte offset ≥ `from`, as `key:` or `"key":`.
fn has_key(line: &str, key: &str, from: usize) -> bool {
    let bytes = line.as_bytes();
    let mut start = from.min(line.len());
    while let Some(k) = line[start..].find(key) {
        let i = start + k;
        let before = if i == 0 { b' ' } else { bytes[i - 1] };
        let mut j = i + key.len();
        let quoted = before == b'"' || before == b'\'';
        if quoted && j < bytes.len() && bytes[j] == before {
            j += 1;
        }
        let before_ok = matches!(before, b' ' | b'{' | b',' | b'\t' | b'-') || i == 0 || quoted;
        let rest = line[j..].trim_start();
        if before_ok && rest.starts_with(':') {
            return true;
        }
        start = i + key.len();
    }
    false
}

/// 1-based line of the last key of `path` (`planner.escape.clearance`; indices such as
/// `kind[1]` are ignored), searching from the 1-based line `from` of its first key (or of
/// that key's value: the key is then found on or before it).
pub fn key_line(text: &str, path: &str, from: u64) -> Option<u64> {
    let lines: Vec<&str> = text.lines().collect();
    let mut at = usize::try_from(from).ok()?.checked_sub(1)?;
    lines.get(at)?;
    // A span may start at the section's value (its first key): go back to the section's key.
    let first = path.split('.').next()?;
    if let Some(k) = (0..=at).rev().find(|&k| has_key(lines[k], first, 0)) {
        at = k;
    }
    for key in path.split('.').skip(1) {
        let key = key.split('[').next().unwrap_or(key);
        if key.is_empty() {
            return None;
        }
        let parent = indent(lines[at]);
        let mut found = None;
        for (j, line) in lines.iter().enumerate().skip(at) {
            let t = line.trim_start();
            if j > at && !t.is_empty() && !t.starts_with('#') && indent(line) <= parent && !t.starts_with('}') {
                break; // left the parent's block
            }
            // On the parent's own line only after the parent's key (flow style).
            let from_col = if j == at { line.find(':').map_or(line.len(), |c| c + 1) } else { 0 };
            if has_key(line, key, from_col) {
                found = Some(j);
                break;
            }
        }
        at = found?;
    }
    u64::try_from(at + 1).ok()
}
