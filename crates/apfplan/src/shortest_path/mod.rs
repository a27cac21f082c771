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

/// The most obstacles for which the searches over every pair of obstacles run: the tangent
/// graph's complete search, the guide stage's visibility-graph fallback and the disconnection
/// proof over every obstacle. Their cost grows with the square of the count or faster (the
/// proof: 0.17 s at 100 circles, 1.3 s at 300, 13 s at 1,000; the complete search's open set
/// grows by twice the circle count at every expansion); above it, the tangent graph's pruned
/// search alone and the proof's local versions run (`connectivity.rs`).
pub const GLOBAL_MAX_OBSTACLES: usize = 512;

pub use connectivity::{provably_disconnected, LOCAL_PROOF_SIZES};
pub use tangent_graph::{tangent_path, TangentPath};
pub use theta_star::{theta_star, ThetaStarParams, MAX_SIGHT_LENGTH};
pub use visibility_graph::{shortest_path, Bound, ShortestPath};
