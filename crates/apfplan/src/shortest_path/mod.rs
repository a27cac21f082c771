//! The optimal path length for a disc robot: the shortest path in the visibility graph of
//! the obstacles inflated by the robot radius (for the benchmark's `optimal_length`).
//!
//! Inflated shapes have circular arcs (discs, and the rounded corners of inflated polygons).
//! They are replaced by polygons in two ways: [`Bound::Lower`] uses chords (the polygon is
//! inside the true inflated shape, so its shortest path is a lower bound of the true optimum)
//! and [`Bound::Upper`] uses tangents plus a margin of 1e-7·L (the polygon contains the true
//! shape, so a path found is strictly collision-free and its length an upper bound). With `arc_segments` chords per half
//! turn the two differ by a few tenths of a per cent; both are reported.
//!
//! Beside it: the fast tangent-graph path among shapes ([`tangent_path`]), any-angle Lazy
//! Theta* on a lattice ([`theta_star`], the global path on maps) and the proof behind every
//! `unreachable` ([`provably_disconnected`]).

mod connectivity;
mod tangent_graph;
mod theta_star;
mod visibility_graph;

pub use connectivity::provably_disconnected;
pub use tangent_graph::{tangent_path, TangentPath};
pub use theta_star::{theta_star, ThetaStarParams, MAX_SIGHT_LENGTH};
pub use visibility_graph::{shortest_path, Bound, ShortestPath};
