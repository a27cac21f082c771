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
