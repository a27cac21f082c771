//! Exact 2-D geometry: shapes and the distance queries between them, named by query and
//! shape pair (`distance_point_polygon`, `distance_segment_shape`, ...).

mod distance_point_circle;
mod distance_point_polygon;
mod distance_point_segment;
mod distance_segment_aabb;
mod distance_segment_shape;
pub mod nearest_edge;
mod pose;
mod segment_crosses_convex;
mod segments_intersect;
mod shape;
pub mod simple_polygon;
mod triangulate;
mod vec2;

pub use distance_point_circle::distance_point_circle;
pub use distance_point_polygon::{distance_point_edges, distance_point_polygon, distance_point_polygon_scalar};
pub use distance_point_segment::{distance_point_segment, distance_sq_point_segment, nearest_point_segment};
pub use distance_segment_aabb::{distance_point_aabb, distance_segment_aabb};
pub use distance_segment_shape::{distance_segment_shape, segment_within_shape};
pub use pose::Pose;
pub use segment_crosses_convex::{point_inside_convex, segment_crosses_convex};
pub use segments_intersect::segments_intersect;
pub use shape::{Circle, Edge, EdgeChunk, Edges, Polygon, Shape, LANES};
pub use simple_polygon::{check_simple, PolygonDefect};
pub use triangulate::triangulate;
pub use vec2::Vec2;

/// Largest coordinate or length accepted in a scene or a map: far beyond any robot's world, and
/// far enough from f64's range that squared distances cannot overflow.
pub const COORDINATE_LIMIT: f64 = 1e12;
