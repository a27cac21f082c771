//! The catalogues, defined once: statuses, escape kinds, presets (name, one line, pure APF or
//! not, resolved parameters), the default preset, generator families and the numeric limits.
//! The bindings export this; the Python package, its CLI help, plots and the README table are
//! checked against it.

use crate::generate::Family;
use crate::map::{MAX_CELLS, MAX_RESOLUTION, MAX_SIDE, MIN_RESOLUTION};
use crate::planner::{EscapeKind, Preset, Status};
use crate::scenario::schema::PlannerSpec;
use crate::scenario::{COORDINATE_LIMIT, GAIN_FACTOR_LIMIT, MAX_ESCAPES_LIMIT, MAX_STEPS_LIMIT, STALL_WINDOW_LIMIT};
use serde::Serialize;

/// A named entry with one line that says what it is.
#[derive(Clone, Debug, Serialize, PartialEq)]
pub struct Entry {
    pub name: &'static str,
    pub summary: &'static str,
}

/// A preset: its entry, whether it is a pure potential-field planner, and its parameters for
/// a workspace of unit diagonal (lengths scale with the diagonal, gains as documented).
#[derive(Clone, Debug, Serialize, PartialEq)]
pub struct PresetEntry {
    pub name: &'static str,
    pub summary: &'static str,
    pub pure_apf: bool,
    pub params: PlannerSpec,
}

/// The numeric limits of scenarios and planner settings.
#[derive(Clone, Debug, Serialize, PartialEq)]
pub struct Limits {
    pub coordinate: f64,
    pub max_steps: u64,
    pub stall_window: u64,
    pub max_escapes: u64,
    pub gain_factor: f64,
    pub map_side: usize,
    pub map_cells: usize,
    pub map_resolution: [f64; 2],
}

/// Everything a binding or a front end lists.
#[derive(Clone, Debug, Serialize, PartialEq)]
pub struct Catalogue {
    pub statuses: Vec<Entry>,
    pub escape_kinds: Vec<Entry>,
    pub presets: Vec<PresetEntry>,
    pub default_preset: &'static str,
    pub families: Vec<Entry>,
    pub limits: Limits,
}

/// The catalogue.
pub fn catalogue() -> Catalogue {
    Catalogue {
        statuses: Status::ALL.iter().map(|s| Entry { name: s.as_str(), summary: s.summary() }).collect(),
        escape_kinds: EscapeKind::ALL.iter().map(|k| Entry { name: k.name(), summary: k.summary() }).collect(),
        presets: Preset::ALL
            .iter()
            .map(|p| PresetEntry { name: p.name(), summary: p.summary(), pure_apf: p.is_pure_apf(), params: PlannerSpec::of(&p.params(1.0)) })
            .collect(),
        default_preset: Preset::DEFAULT.name(),
        families: Family::ALL.iter().map(|f| Entry { name: f.name(), summary: f.summary() }).collect(),
        limits: Limits {
            coordinate: COORDINATE_LIMIT,
            max_steps: MAX_STEPS_LIMIT,
            stall_window: STALL_WINDOW_LIMIT,
            max_escapes: MAX_ESCAPES_LIMIT,
            gain_factor: GAIN_FACTOR_LIMIT,
            map_side: MAX_SIDE,
            map_cells: MAX_CELLS,
            map_resolution: [MIN_RESOLUTION, MAX_RESOLUTION],
        },
    }
}
