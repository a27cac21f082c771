//! The scenario file format (YAML or JSON), version 1. Field names here are the file's keys;
//! unknown keys are errors. Validation into a [`super::Scenario`] is in `validate.rs`.

use crate::field::RepulsiveKind;
use crate::planner::{LeaveRule, Placement, TurnSide};
use crate::yaml::kind::{Kind, Schema, Val};
use crate::yaml::Spanned;
use serde::{Deserialize, Serialize};

/// A whole scenario file.
#[derive(Clone, Debug, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct ScenarioSpec {
    #[serde(default = "one")]
    pub version: u32,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub name: Option<String>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub description: Option<String>,
    /// Required unless there is a `map` (whose extent is then the workspace).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub workspace: Option<WorkspaceSpec>,
    pub robot: RobotSpec,
    /// An occupancy-grid map beside the shape obstacles.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub map: Option<Spanned<MapSpec>>,
    /// Seconds of world time per planner step (ties the robot's step to obstacle motion).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub time_step: Option<Spanned<f64>>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub planner: Option<PlannerSpec>,
    #[serde(default)]
    pub obstacles: Vec<Spanned<ObstacleSpec>>,
    /// Set by the benchmark generators: where the scenario came from and its optimum.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub benchmark: Option<BenchmarkSpec>,
}

/// `benchmark:` — provenance and optimum of a generated scenario.
#[derive(Clone, Debug, Deserialize, Serialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct BenchmarkSpec {
    pub family: String,
    pub seed: u64,
    pub index: u64,
    /// Shortest collision-free path length for the robot radius, a lower bound (chords).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub optimal_length: Option<f64>,
    /// The same with tangents: an upper bound; the true optimum lies in between.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub optimal_upper: Option<f64>,
    /// The family's random parameters for this scenario.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub params: Option<serde_json::Map<String, serde_json::Value>>,
}

fn one() -> u32 {
    1
}

/// What unknown map cells are.
#[derive(Clone, Copy, Debug, Deserialize, Serialize, PartialEq, Eq)]
#[serde(rename_all = "lowercase")]
pub enum UnknownCells {
    Occupied,
    Free,
}

/// `map:` — an occupancy grid from a file (a ROS map_server YAML, or a MovingAI `.map`) or
/// written inline as `rows` of MovingAI characters (top row first).
#[derive(Clone, Debug, Default, Deserialize, Serialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct MapSpec {
    /// Path relative to the scenario file's directory.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub file: Option<String>,
    /// Inline grid rows, top row first (`.` free, `@` occupied; MovingAI characters).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub rows: Option<Vec<String>>,
    /// Cell side for MovingAI and inline maps (default 1); a ROS map's YAML sets its own.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub resolution: Option<f64>,
    /// World position of the grid's lower-left corner for MovingAI and inline maps (default
    /// [0, 0]); a ROS map's YAML sets its own.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub origin: Option<[f64; 2]>,
    /// Unknown cells of a ROS map: `occupied` (default) or `free`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub unknown: Option<UnknownCells>,
}

/// `workspace:` — the rectangle the robot must stay in.
#[derive(Clone, Debug, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct WorkspaceSpec {
    /// `[[x_min, y_min], [x_max, y_max]]`.
    pub bounds: Spanned<[[f64; 2]; 2]>,
    /// Whether the bounds repel like obstacles.
    #[serde(default)]
    pub walls: bool,
}

/// `robot:` — a disc robot, its start and goal.
#[derive(Clone, Debug, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct RobotSpec {
    pub start: Spanned<[f64; 2]>,
    pub goal: Spanned<[f64; 2]>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub radius: Option<Spanned<f64>>,
    /// `holonomic` (default) or `diff-drive` (a unicycle with the limits below).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub kinematics: Option<Spanned<KinematicsKind>>,
    /// Initial heading (degrees, counter-clockwise from +x); default: toward the goal.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub heading: Option<Spanned<f64>>,
    /// Forward speed limit (units per second); default: the planner's step per time step.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub max_speed: Option<Spanned<f64>>,
    /// Yaw-rate limit (degrees per second); default 90.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub max_yaw_rate: Option<Spanned<f64>>,
    /// Forward acceleration limit (units per second²); default: max_speed per time step.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub max_accel: Option<Spanned<f64>>,
    /// Yaw acceleration limit (degrees per second²); default: max_yaw_rate per time step.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub max_yaw_accel: Option<Spanned<f64>>,
}

/// `robot.kinematics:`
#[derive(Clone, Copy, Debug, Deserialize, Serialize, PartialEq, Eq)]
#[serde(rename_all = "kebab-case")]
pub enum KinematicsKind {
    Holonomic,
    DiffDrive,
}

/// Obstacle shapes.
#[derive(Clone, Copy, Debug, Deserialize, Serialize, PartialEq, Eq)]
#[serde(rename_all = "lowercase")]
pub enum ShapeKind {
    Circle,
    Rectangle,
    Triangle,
    Polygon,
}

impl ShapeKind {
    pub fn as_str(self) -> &'static str {
        match self {
            ShapeKind::Circle => "circle",
            ShapeKind::Rectangle => "rectangle",
            ShapeKind::Triangle => "triangle",
            ShapeKind::Polygon => "polygon",
        }
    }
}

/// One entry of `obstacles:`. Which fields apply depends on `shape`:
/// circle `center`, `radius`; rectangle `center`, `size`, `angle` (degrees, default 0);
/// triangle and polygon `vertices`.
#[derive(Clone, Debug, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct ObstacleSpec {
    pub shape: ShapeKind,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub name: Option<String>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub center: Option<[f64; 2]>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub radius: Option<f64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub size: Option<[f64; 2]>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub angle: Option<f64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub vertices: Option<Vec<[f64; 2]>>,
    /// Absent: the obstacle is static.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub motion: Option<MotionModelSpec>,
}

/// Motion models of `obstacles[i].motion:`.
#[derive(Clone, Copy, Debug, Deserialize, Serialize, PartialEq, Eq)]
#[serde(rename_all = "kebab-case")]
pub enum MotionModelKind {
    /// `velocity: [vx, vy]`, `bounce: true|false` (bounce off the bounds, or stop there).
    Linear,
    /// `points: [[x, y], ...]`, `speed: v`, `mode: loop|pingpong`.
    Waypoints,
    /// `center: [x, y]`, `angular_speed: w` (degrees per second, counter-clockwise).
    Orbit,
    /// Rotation in place only (`angular_velocity`).
    Spin,
    /// `samples: [[t, x, y], ...]` (strictly increasing t; linear interpolation between
    /// them), `outside: absent|hold` (default `absent`: the obstacle does not exist before
    /// its first or after its last sample). No spin.
    Trajectory,
}

/// What a trajectory does outside its samples.
#[derive(Clone, Copy, Debug, Deserialize, Serialize, PartialEq, Eq)]
#[serde(rename_all = "kebab-case")]
pub enum TrajectoryOutside {
    /// The obstacle does not exist then.
    Absent,
    /// It stays at the end sample.
    Hold,
}

#[derive(Clone, Copy, Debug, Deserialize, Serialize, PartialEq, Eq)]
#[serde(rename_all = "kebab-case")]
pub enum WaypointMode {
    Loop,
    Pingpong,
}

/// `obstacles[i].motion:` — any model may add `angular_velocity` (degrees per second) to spin
/// the obstacle about its centre (the vertex centroid for polygons).
#[derive(Clone, Debug, Deserialize, Serialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct MotionModelSpec {
    pub kind: MotionModelKind,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub velocity: Option<[f64; 2]>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub bounce: Option<bool>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub points: Option<Vec<[f64; 2]>>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub speed: Option<f64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub mode: Option<WaypointMode>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub center: Option<[f64; 2]>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub angular_speed: Option<f64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub angular_velocity: Option<f64>,
    /// A trajectory's `[t, x, y]` samples (each with its line).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub samples: Option<Vec<Spanned<[f64; 3]>>>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub outside: Option<TrajectoryOutside>,
}

/// `planner:` — a preset plus any overrides. Every field is optional.
#[derive(Clone, Debug, Default, Deserialize, Serialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct PlannerSpec {
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub preset: Option<String>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub step: Option<f64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub max_steps: Option<u64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub goal_tolerance: Option<f64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub motion: Option<MotionSpec>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub attractive: Option<AttractiveSpec>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub repulsive: Option<RepulsiveSpec>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub goal_factor: Option<GoalFactorSpec>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub escape: Option<EscapeSpec>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub guide: Option<GuideSpec>,
    /// Shortcut a reached path (static worlds): `true`, `false`, or the clearance margin.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub smooth: Option<SmoothSpec>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub stall: Option<StallSpec>,
}

#[derive(Clone, Copy, Debug, Deserialize, Serialize, PartialEq, Eq)]
#[serde(rename_all = "kebab-case")]
pub enum MotionKind {
    Step,
    Gradient,
}

/// `planner.motion:`
#[derive(Clone, Debug, Default, Deserialize, Serialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct MotionSpec {
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub kind: Option<MotionKind>,
    /// α of the `gradient` mode.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub alpha: Option<f64>,
}

#[derive(Clone, Copy, Debug, Deserialize, Serialize, PartialEq, Eq)]
#[serde(rename_all = "kebab-case")]
pub enum AttractiveKindSpec {
    Quadratic,
    Conic,
}

/// `planner.attractive:`
#[derive(Clone, Debug, Default, Deserialize, Serialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct AttractiveSpec {
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub kind: Option<AttractiveKindSpec>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub gain: Option<f64>,
    /// d* of the conic kind.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub switch_distance: Option<f64>,
}

/// `planner.repulsive:`
#[derive(Clone, Debug, Default, Deserialize, Serialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct RepulsiveSpec {
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub kind: Option<RepulsiveKind>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub gain: Option<f64>,
    /// d0.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub influence: Option<f64>,
    /// κ of the velocity-aware repulsion (0: off).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub velocity_gain: Option<f64>,
}

#[derive(Clone, Copy, Debug, Deserialize, Serialize, PartialEq, Eq)]
#[serde(rename_all = "kebab-case")]
pub enum GoalFactorKindSpec {
    None,
    Exponential,
    Power,
}

/// `planner.goal_factor:`
#[derive(Clone, Debug, Default, Deserialize, Serialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct GoalFactorSpec {
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub kind: Option<GoalFactorKindSpec>,
    /// σ.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub scale: Option<f64>,
    /// n of the power kind.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub exponent: Option<f64>,
}

/// `planner.smooth:` — a switch or a clearance margin.
#[derive(Clone, Copy, Debug, Deserialize, Serialize, PartialEq)]
#[serde(untagged)]
pub enum SmoothSpec {
    On(bool),
    Margin(f64),
}

/// One name or a list of names.
#[derive(Clone, Debug, Deserialize, Serialize, PartialEq)]
#[serde(untagged)]
pub enum NameOrList {
    One(String),
    Many(Vec<String>),
}

impl NameOrList {
    pub fn names(&self) -> Vec<&str> {
        match self {
            NameOrList::One(s) => vec![s.as_str()],
            NameOrList::Many(v) => v.iter().map(String::as_str).collect(),
        }
    }
}

/// `planner.escape:` — the strategy (or a chain of them, tried in order on repeated stalls
/// at one place) and every strategy's settings.
#[derive(Clone, Debug, Default, Deserialize, Serialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct EscapeSpec {
    /// `none`, one of `virtual-target`, `boundary-following`, `random-walk`,
    /// `virtual-obstacle`, or a list of them.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub kind: Option<NameOrList>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub max_escapes: Option<u64>,
    // virtual target
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub placement: Option<Placement>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub offset: Option<f64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub lateral: Option<f64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub gain: Option<f64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub hold_steps: Option<u64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub release_distance: Option<f64>,
    // boundary following
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub clearance: Option<f64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub leave: Option<LeaveRule>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub side: Option<TurnSide>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub lookahead: Option<f64>,
    // random walk
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub walk_steps: Option<u64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub walk_growth: Option<f64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub seed: Option<u64>,
    // virtual obstacle
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub obstacle_radius: Option<f64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub obstacle_gain: Option<f64>,
}

/// `planner.guide:` — track a carrot on the global shortest path (the `guided` planner).
#[derive(Clone, Debug, Default, Deserialize, Serialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct GuideSpec {
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub lookahead: Option<f64>,
}

/// `planner.stall:`
#[derive(Clone, Debug, Default, Deserialize, Serialize, PartialEq)]
#[serde(deny_unknown_fields)]
pub struct StallSpec {
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub force_threshold: Option<f64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub window: Option<u64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub fraction: Option<f64>,
}

// The schema as the readers see it (crate::yaml::kind): the same fields, kinds and
// defaults as the serde attributes above.
crate::schema_struct!(ScenarioSpec {
    version: u32 = (one()),
    name: Option<String> = def,
    description: Option<String> = def,
    workspace: Option<WorkspaceSpec> = def,
    robot: RobotSpec = req,
    map: Option<Spanned<MapSpec>> = def,
    time_step: Option<Spanned<f64>> = def,
    planner: Option<PlannerSpec> = def,
    obstacles: Vec<Spanned<ObstacleSpec>> = def,
    benchmark: Option<BenchmarkSpec> = def,
});
crate::schema_struct!(BenchmarkSpec {
    family: String = req,
    seed: u64 = req,
    index: u64 = req,
    optimal_length: Option<f64> = def,
    optimal_upper: Option<f64> = def,
    params: Option<serde_json::Map<String, serde_json::Value>> = def,
});
crate::schema_struct!(MapSpec {
    file: Option<String> = def,
    rows: Option<Vec<String>> = def,
    resolution: Option<f64> = def,
    origin: Option<[f64; 2]> = def,
    unknown: Option<UnknownCells> = def,
});
crate::schema_struct!(WorkspaceSpec {
    bounds: Spanned<[[f64; 2]; 2]> = req,
    walls: bool = def,
});
crate::schema_struct!(RobotSpec {
    start: Spanned<[f64; 2]> = req,
    goal: Spanned<[f64; 2]> = req,
    radius: Option<Spanned<f64>> = def,
    kinematics: Option<Spanned<KinematicsKind>> = def,
    heading: Option<Spanned<f64>> = def,
    max_speed: Option<Spanned<f64>> = def,
    max_yaw_rate: Option<Spanned<f64>> = def,
    max_accel: Option<Spanned<f64>> = def,
    max_yaw_accel: Option<Spanned<f64>> = def,
});
crate::schema_struct!(ObstacleSpec {
    shape: ShapeKind = req,
    name: Option<String> = def,
    center: Option<[f64; 2]> = def,
    radius: Option<f64> = def,
    size: Option<[f64; 2]> = def,
    angle: Option<f64> = def,
    vertices: Option<Vec<[f64; 2]>> = def,
    motion: Option<MotionModelSpec> = def,
});
crate::schema_struct!(MotionModelSpec {
    kind: MotionModelKind = req,
    velocity: Option<[f64; 2]> = def,
    bounce: Option<bool> = def,
    points: Option<Vec<[f64; 2]>> = def,
    speed: Option<f64> = def,
    mode: Option<WaypointMode> = def,
    center: Option<[f64; 2]> = def,
    angular_speed: Option<f64> = def,
    angular_velocity: Option<f64> = def,
    samples: Option<Vec<Spanned<[f64; 3]>>> = def,
    outside: Option<TrajectoryOutside> = def,
});
crate::schema_struct!(PlannerSpec {
    preset: Option<String> = def,
    step: Option<f64> = def,
    max_steps: Option<u64> = def,
    goal_tolerance: Option<f64> = def,
    motion: Option<MotionSpec> = def,
    attractive: Option<AttractiveSpec> = def,
    repulsive: Option<RepulsiveSpec> = def,
    goal_factor: Option<GoalFactorSpec> = def,
    escape: Option<EscapeSpec> = def,
    guide: Option<GuideSpec> = def,
    smooth: Option<SmoothSpec> = def,
    stall: Option<StallSpec> = def,
});
crate::schema_struct!(MotionSpec {
    kind: Option<MotionKind> = def,
    alpha: Option<f64> = def,
});
crate::schema_struct!(AttractiveSpec {
    kind: Option<AttractiveKindSpec> = def,
    gain: Option<f64> = def,
    switch_distance: Option<f64> = def,
});
crate::schema_struct!(RepulsiveSpec {
    kind: Option<RepulsiveKind> = def,
    gain: Option<f64> = def,
    influence: Option<f64> = def,
    velocity_gain: Option<f64> = def,
});
crate::schema_struct!(GoalFactorSpec {
    kind: Option<GoalFactorKindSpec> = def,
    scale: Option<f64> = def,
    exponent: Option<f64> = def,
});
crate::schema_struct!(EscapeSpec {
    kind: Option<NameOrList> = def,
    max_escapes: Option<u64> = def,
    placement: Option<Placement> = def,
    offset: Option<f64> = def,
    lateral: Option<f64> = def,
    gain: Option<f64> = def,
    hold_steps: Option<u64> = def,
    release_distance: Option<f64> = def,
    clearance: Option<f64> = def,
    leave: Option<LeaveRule> = def,
    side: Option<TurnSide> = def,
    lookahead: Option<f64> = def,
    walk_steps: Option<u64> = def,
    walk_growth: Option<f64> = def,
    seed: Option<u64> = def,
    obstacle_radius: Option<f64> = def,
    obstacle_gain: Option<f64> = def,
});
crate::schema_struct!(GuideSpec {
    lookahead: Option<f64> = def,
});
crate::schema_struct!(StallSpec {
    force_threshold: Option<f64> = def,
    window: Option<u64> = def,
    fraction: Option<f64> = def,
});
crate::schema_enum!(UnknownCells, "UnknownCells" { Occupied = "occupied", Free = "free" });
crate::schema_enum!(KinematicsKind, "KinematicsKind" { Holonomic = "holonomic", DiffDrive = "diff-drive" });
crate::schema_enum!(ShapeKind, "ShapeKind" { Circle = "circle", Rectangle = "rectangle", Triangle = "triangle", Polygon = "polygon" });
crate::schema_enum!(MotionModelKind, "MotionModelKind" { Linear = "linear", Waypoints = "waypoints", Orbit = "orbit", Spin = "spin", Trajectory = "trajectory" });
crate::schema_enum!(TrajectoryOutside, "TrajectoryOutside" { Absent = "absent", Hold = "hold" });
crate::schema_enum!(WaypointMode, "WaypointMode" { Loop = "loop", Pingpong = "pingpong" });
crate::schema_enum!(MotionKind, "MotionKind" { Step = "step", Gradient = "gradient" });
crate::schema_enum!(AttractiveKindSpec, "AttractiveKindSpec" { Quadratic = "quadratic", Conic = "conic" });
crate::schema_enum!(GoalFactorKindSpec, "GoalFactorKindSpec" { None = "none", Exponential = "exponential", Power = "power" });
crate::schema_enum!(RepulsiveKind, "RepulsiveKind" { Paper = "paper", Khatib = "khatib" });
crate::schema_enum!(Placement, "Placement" { GoalOffset = "goal-offset", Lateral = "lateral" });
crate::schema_enum!(LeaveRule, "LeaveRule" { Distance = "distance", Bug2 = "bug2" });
crate::schema_enum!(TurnSide, "TurnSide" { Auto = "auto", Left = "left", Right = "right" });

impl Schema for SmoothSpec {
    const KIND: &'static Kind = &Kind::Smooth;
    fn from_val(v: Val) -> Self {
        match v {
            Val::Bool(b) => SmoothSpec::On(b),
            v => SmoothSpec::Margin(f64::from_val(v)),
        }
    }
}

impl Schema for NameOrList {
    const KIND: &'static Kind = &Kind::NameOrList;
    fn from_val(v: Val) -> Self {
        match v {
            Val::Str(s) => NameOrList::One(s),
            v => NameOrList::Many(Vec::from_val(v)),
        }
    }
}
