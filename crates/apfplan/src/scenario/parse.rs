//! Reading scenario text (YAML 1.2, and therefore JSON) into the schema, with the field path
//! and line of the first error.

use super::{humanize_serde_message, ScenarioError};
use serde::de::DeserializeOwned;

/// Deserialize YAML or JSON text into `T`, reporting the field path and line of an error.
pub fn from_yaml_str<T: DeserializeOwned>(text: &str) -> Result<T, ScenarioError> {
    let mut path = String::new();
    let options = serde_saphyr::options! { with_snippet: false };
    let result = serde_saphyr::with_deserializer_from_str_with_options(text, options, |de| {
        serde_path_to_error::deserialize(de).map_err(|e| {
            path = e.path().to_string();
            e.into_inner()
        })
    });
    result.map_err(|e| {
        let line = e.location().map_or(0, |l| l.line());
        let raw = e.to_string();
        // serde-saphyr appends " at line L column C"; the line is reported separately.
        let msg = raw.split(" at line ").next().unwrap_or(&raw).trim().to_string();
        ScenarioError::new(clean_path(&path), humanize_serde_message(&msg)).at_line(line)
    })
}

/// Deserialize a JSON value into `T`, reporting the field path of an error.
pub fn from_json_value<T: DeserializeOwned>(value: serde_json::Value, context: &str) -> Result<T, ScenarioError> {
    serde_path_to_error::deserialize(value).map_err(|e| {
        let p = clean_path(&e.path().to_string());
        let p = if p.is_empty() { ".".to_string() } else { p };
        let path = match (context.is_empty(), p.as_str()) {
            (true, ".") => String::new(),
            (true, _) => p.clone(),
            (false, ".") => context.to_string(),
            (false, _) => format!("{context}.{p}"),
        };
        ScenarioError::new(path, humanize_serde_message(&e.into_inner().to_string()))
    })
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
