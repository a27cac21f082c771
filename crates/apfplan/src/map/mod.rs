//! Occupancy-grid maps: the grid and its world placement, the exact Euclidean distance
//! transform, the interpolated distance field with exact collision queries, the ROS
//! map_server and MovingAI file formats (parsed from bytes: the core reads no files), and
//! the conversion of occupied regions into simple polygons.

mod distance_map;
mod distance_transform;
mod image;
mod movingai;
mod occupancy_grid;
mod ros_map;
mod trace_polygons;

pub use distance_map::DistanceMap;
pub use distance_transform::{squared_edt, squared_edt_brute_force, UNREACHED};
pub use image::{decode_image, DecodedImage};
pub use movingai::{parse_movingai_map, parse_scen, ScenProblem};
pub use occupancy_grid::{OccupancyGrid, MAX_CELLS, MAX_SIDE};
pub use ros_map::{parse_ros_yaml, ros_occupancy, RosMapMeta, RosMode, MAX_RESOLUTION, MIN_RESOLUTION};
pub use trace_polygons::{trace_polygons, TraceParams};

/// An error in a map file: the 1-based line when known (0: none) and the message.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct MapError {
    pub line: u64,
    /// The offending key, e.g. `occupied_thresh` (empty when none applies).
    pub key: String,
    pub message: String,
}

impl MapError {
    pub fn new(line: u64, key: impl Into<String>, message: impl Into<String>) -> Self {
        MapError { line, key: key.into(), message: message.into() }
    }
}

impl core::fmt::Display for MapError {
    /// `line 3: occupied_thresh: must be in [0, 1], got 1.5`
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        if self.line > 0 {
            write!(f, "line {}: ", self.line)?;
        }
        if !self.key.is_empty() {
            write!(f, "{}: ", self.key)?;
        }
        f.write_str(&self.message)
    }
}
