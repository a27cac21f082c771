//! Reading scenario text (YAML 1.2, and therefore JSON) into the schema: the crate's YAML
//! reader ([`crate::yaml`], limits included) with its errors as [`ScenarioError`]s.

use super::ScenarioError;
use crate::yaml::YamlError;
use serde::de::DeserializeOwned;

pub use crate::yaml::{MAX_ALIASES, MAX_DEPTH, MAX_NODES, MAX_REPLAYED_EVENTS, MAX_TEXT_BYTES};

impl From<YamlError> for ScenarioError {
    fn from(e: YamlError) -> Self {
        let line = e.line.unwrap_or(0);
        ScenarioError::new(e.path, e.message).at_line(line)
    }
}

/// Deserialize YAML or JSON text into `T`, reporting the field path and line of an error.
pub fn from_yaml_str<T: DeserializeOwned>(text: &str) -> Result<T, ScenarioError> {
    crate::yaml::from_yaml_str(text).map_err(ScenarioError::from)
}

/// Deserialize a JSON value into `T`, reporting the field path of an error.
pub fn from_json_value<T: DeserializeOwned>(value: serde_json::Value, context: &str) -> Result<T, ScenarioError> {
    crate::yaml::from_json_value(value, context).map_err(ScenarioError::from)
}

/// [`from_yaml_str`] for a schema type, read by the crate's YAML reader ([`crate::yaml::kind`]):
/// the same values and errors.
pub fn from_yaml_schema<T: crate::yaml::kind::Schema>(text: &str) -> Result<T, ScenarioError> {
    crate::yaml::from_yaml_schema(text).map_err(ScenarioError::from)
}

/// [`from_json_value`] for a schema type, read by the crate's JSON walk: the same values and
/// errors.
pub fn from_json_schema<T: crate::yaml::kind::Schema>(value: serde_json::Value, context: &str) -> Result<T, ScenarioError> {
    crate::yaml::from_json_schema(value, context).map_err(ScenarioError::from)
}
