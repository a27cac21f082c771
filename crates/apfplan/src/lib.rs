//! # apfplan — artificial potential field path planning for 2-D mobile robots
//!
//! A pure-Rust core (no I/O, no Python, builds for `wasm32-unknown-unknown`) implementing
//! "Path Planning for Robot Based on Improved Artificial Potential Field": the traditional
//! APF, the paper's goal-factor repulsion and its virtual target escape, beside the
//! well-known variants. An input object in ([`planner::Problem`], usually built from a
//! [`scenario::Scenario`]), an output object out ([`planner::PlanResult`]) with a
//! [`planner::Status`] that never claims a goal that was not reached.
//!
//! ## Catalogue
//!
//! | concept | where | paper |
//! |---|---|---|
//! | point–segment, point–circle, point–polygon distance | [`geometry::distance_point_segment`], [`geometry::distance_point_circle`], [`geometry::distance_point_polygon`] | ρ(p, p_obs) |
//! | segment–shape distance (swept collision) | [`geometry::distance_segment_shape`] | |
//! | simple-polygon validation | [`geometry::check_simple`] | |
//! | attractive potential (quadratic, conic) | [`field::AttractiveParams`] | eq. 1, 3 |
//! | repulsive potential (paper, Khatib) | [`field::RepulsiveParams`] | eq. 2, 4 |
//! | goal factor (exponential, power) | [`field::GoalFactor`] | eq. 6 (corrected), Ge & Cui |
//! | total field and force | [`field::evaluate_field`] | eq. 5 |
//! | presets | [`planner::Preset`] | §2, §3 |
//! | stall detection | [`planner::StallDetector`] | local minimum, oscillation |
//! | the driver (step loop) | [`planner::plan`] | §4 |
//! | escapes as strategies (one trait, a chain) | [`planner::escape::Escape`], [`planner::escape::EscapeChain`] | |
//! | virtual target escape (placement, release; the field term) | [`planner::escape::VirtualTargetEscape`], [`field::VirtualTarget`] | §3.2 |
//! | boundary following (distance-decrease / Bug2 leave, closed-loop claim) | [`planner::escape::BoundaryFollowing`] | |
//! | random-walk escape (Barraquand & Latombe) | [`planner::escape::RandomWalk`] | |
//! | virtual obstacles (placement; the field term) | [`planner::escape::VirtualObstacles`], [`field::VirtualObstacle`] | |
//! | stages: global guide (visibility graph; Lazy Theta* on maps), carrot, smoothing | [`planner::stages`] | |
//! | any-angle search on a lattice for a disc (Lazy Theta*, exact lines of sight) | [`shortest_path::theta_star`] | Nash et al. 2010 |
//! | proof of unreachability (connectivity) | [`shortest_path::provably_disconnected`] | |
//! | world queries: nearest boundary, swept clearance | [`world::World::nearest_boundary`], [`world::World::segment_clearance`] | |
//! | catalogues (statuses, escapes, presets, families, limits) | [`catalogue::catalogue`] | |
//! | scenario schema and validation | [`scenario`] | |
//! | triangulation (ear clipping) | [`geometry::triangulate`] | |
//! | optimal length for a disc robot (visibility graph, lower and upper bound) | [`shortest_path::shortest_path`] | |
//! | benchmark scenario families (seeded) | [`generate::generate`] | |
//! | baselines: grid A* (octile), shortcut smoothing | [`baselines::grid_astar`], [`baselines::shortcut`] | |
//! | path metrics | [`metrics`] | |
//! | batches of plans (feature `parallel`) | [`batch::plan_many`] | |
//! | segment–box distance (swept test against a grid cell) | [`geometry::distance_segment_aabb`] | |
//! | occupancy grid and its placement (origin, yaw, resolution) | [`map::OccupancyGrid`] | |
//! | exact Euclidean distance transform (Felzenszwalb–Huttenlocher, integer) | [`map::squared_edt`] | |
//! | distance field of a map: exact lattice distances, bilinear field, exact clearance and swept test | [`map::DistanceMap`] | ρ for a grid |
//! | ROS map_server YAML and pixel rules | [`map::parse_ros_yaml`], [`map::ros_occupancy`] | |
//! | PGM and PNG decoding | [`map::decode_image`] | |
//! | MovingAI `.map` and `.scen` | [`map::parse_movingai_map`], [`map::parse_scen`] | |
//! | occupied regions → simple polygons (Douglas–Peucker) | [`map::trace_polygons`] | |

pub mod baselines;
pub mod batch;
pub mod catalogue;
pub mod field;
pub mod generate;
pub mod geometry;
pub mod map;
pub mod metrics;
pub mod planner;
pub mod scenario;
pub mod shortest_path;
pub mod world;
pub mod yaml;

pub use geometry::Vec2;
pub use planner::{plan, PlanResult, PlannerParams, Preset, Problem, Status};
pub use scenario::{Scenario, ScenarioError};
pub use world::World;
