//! Scenario errors: one line naming the field path and, where known, the line in the file.

/// A bad scenario or a bad override.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ScenarioError {
    /// Path of the offending field, e.g. `obstacles[3].vertices` (empty when unknown).
    pub path: String,
    /// 1-based line in the source text, when known.
    pub line: Option<u64>,
    pub message: String,
    /// The file the line is in, when it is not the scenario text itself (a map file).
    pub file: Option<String>,
}

impl ScenarioError {
    pub fn new(path: impl Into<String>, message: impl Into<String>) -> Self {
        ScenarioError { path: path.into(), line: None, message: message.into(), file: None }
    }

    /// The error is in `file` (a map file), not in the scenario text.
    pub fn in_file(mut self, file: impl Into<String>) -> Self {
        self.file = Some(file.into());
        self
    }

    pub fn at_line(mut self, line: u64) -> Self {
        if line > 0 {
            self.line = Some(line);
        }
        self
    }
}

impl core::fmt::Display for ScenarioError {
    /// `line 12: obstacles[3].vertices: a polygon needs at least 3 vertices`
    /// `office.yaml:3: occupied_thresh: must be in [0, 1], got 1.5` for an error in a map file.
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        match (&self.file, self.line) {
            (Some(file), Some(l)) => write!(f, "{file}:{l}: ")?,
            (Some(file), None) => write!(f, "{file}: ")?,
            (None, Some(l)) => write!(f, "line {l}: ")?,
            (None, None) => {}
        }
        if !self.path.is_empty() {
            write!(f, "{}: ", self.path)?;
        }
        f.write_str(&self.message)
    }
}

impl std::error::Error for ScenarioError {}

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
    if let Some(rest) = msg.strip_prefix("invalid type: ") {
        if let Some((got, want)) = rest.split_once(", expected ") {
            let want = match want {
                "u64" => "a whole number >= 0",
                "f64" => "a number",
                w => w,
            };
            return format!("expected {want}, got {got}");
        }
    }
    msg.to_string()
}
