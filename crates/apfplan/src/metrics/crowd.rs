//! Crowd-navigation metrics of a plan among moving obstacles ("agents": every obstacle with a
//! motion, pedestrians of a recorded crowd included): the least separation from any agent,
//! the intrusions into a personal-space radius, the time to the goal and the path
//! irregularity (docs/theory.md, "Crowd metrics").
//!
//! Every quantity is taken at the path points, point k at world time k·`time_step` (the
//! plan's own clock; a smoothed path has no such clock, but smoothing is for static worlds,
//! which have no agents). Agents absent at a point's time (a recorded trajectory outside its
//! samples) are not there.

use crate::geometry::Vec2;
use crate::planner::{PlanResult, Status};
use crate::world::World;

/// The default personal-space radius: 0.5 m (scene units are metres in the crowd data sets).
pub const DEFAULT_PERSONAL_SPACE: f64 = 0.5;

/// The crowd metrics of one plan (see the module doc). No NaN or infinity: what has no value
/// is `None`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CrowdMetrics {
    /// Number of agents (moving obstacles) in the world.
    pub agents: usize,
    /// Least separation between the robot's disc and any agent present (distance between
    /// their boundaries; ≤ 0 on contact) over the path points; `None` when no agent was
    /// present at any of them.
    pub min_separation: Option<f64>,
    /// The personal-space radius the intrusions are counted with.
    pub personal_space: f64,
    /// Path points at which some agent is closer than `personal_space` (separation below it).
    pub intrusion_steps: usize,
    /// `intrusion_steps` × `time_step`: the time spent with an agent inside the personal space.
    pub intrusion_time: f64,
    /// `intrusion_steps` / number of path points (0 for an empty path).
    pub intrusion_fraction: f64,
    /// World time at which the goal was reached (`None` unless the status is `reached`).
    pub time_to_goal: Option<f64>,
    /// Unnecessary turning per unit length (rad per unit): see [`path_irregularity`].
    pub path_irregularity: f64,
}

/// Path irregularity after Guzzi et al. (ICRA 2013): the robot's total absolute heading
/// change minus the least a direct path needs, per unit path length. A holonomic robot's
/// heading is its direction of motion and a direct path needs no turn, so with the heading
/// at the start taken as the direction to `goal`, this is (|turn from the goal direction
/// to the first segment| + Σ |turn between consecutive segments|) / length. Zero-length
/// segments are skipped; 0 for a path of zero length.
pub fn path_irregularity(path: &[Vec2], goal: Vec2) -> f64 {
    let dirs: Vec<Vec2> = path.windows(2).map(|w| w[1] - w[0]).filter(|d| d.norm_sq() > 0.0).collect();
    let length: f64 = dirs.iter().map(|d| d.norm()).sum();
    if length <= 0.0 {
        return 0.0;
    }
    let turn = |a: Vec2, b: Vec2| a.cross(b).atan2(a.dot(b)).abs();
    let to_goal = goal - path[0];
    let first = if to_goal.norm_sq() > 0.0 { turn(to_goal, dirs[0]) } else { 0.0 };
    let total: f64 = first + dirs.windows(2).map(|w| turn(w[0], w[1])).sum::<f64>();
    total / length
}

/// The crowd metrics of `result` (a plan in `world` toward `goal` for a robot of `radius`)
/// with the personal-space radius `personal_space`; `None` in a world without agents.
pub fn crowd_metrics(result: &PlanResult, world: &World, goal: Vec2, radius: f64, personal_space: f64) -> Option<CrowdMetrics> {
    path_crowd_metrics(&result.path, result.time_step, result.status == Status::Reached, world, goal, radius, personal_space)
}

/// [`crowd_metrics`] of any run given as its points, point k at world time k·`time_step`
/// (a closed-loop simulation's trajectory); `reached`: whether it ended at the goal.
pub fn path_crowd_metrics(path: &[Vec2], time_step: f64, reached: bool, world: &World, goal: Vec2, radius: f64, personal_space: f64) -> Option<CrowdMetrics> {
    let agents: Vec<usize> = (0..world.obstacles.len()).filter(|&i| world.motion(i).is_some()).collect();
    if agents.is_empty() {
        return None;
    }
    let mut min_separation: Option<f64> = None;
    let mut intrusion_steps = 0;
    let mut poses = Vec::new();
    for (k, &p) in path.iter().enumerate() {
        world.poses_at(k as f64 * time_step, &mut poses);
        let nearest = agents.iter().map(|&i| world.distance_posed(i, p, &poses).0).fold(f64::INFINITY, f64::min) - radius;
        if nearest.is_finite() {
            min_separation = Some(min_separation.map_or(nearest, |m| m.min(nearest)));
            if nearest < personal_space {
                intrusion_steps += 1;
            }
        }
    }
    let points = path.len();
    Some(CrowdMetrics {
        agents: agents.len(),
        min_separation,
        personal_space,
        intrusion_steps,
        intrusion_time: intrusion_steps as f64 * time_step,
        intrusion_fraction: if points > 0 { intrusion_steps as f64 / points as f64 } else { 0.0 },
        time_to_goal: reached.then(|| (points.saturating_sub(1)) as f64 * time_step),
        path_irregularity: if points > 0 { path_irregularity(path, goal) } else { 0.0 },
    })
}
