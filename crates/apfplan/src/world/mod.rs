//! The world a robot plans in: rectangular workspace bounds, optional boundary walls, the
//! obstacles, some of which may move, and optionally a static occupancy-grid map.

mod huge_pages;
mod motion;
mod moving_index;
mod point_cloud;
mod pose_cache;
mod queries;
mod raycast;
mod spatial_index;
mod swept;

pub use crate::geometry::Pose;
pub use motion::{ObstacleMotion, Path};
pub use moving_index::{MovingIndex, MIN_MOVING_INDEXED};
pub use point_cloud::PointCloud;
pub use pose_cache::{NearList, PoseCache};
pub use queries::{LeastClearance, Nearest};
pub use raycast::{ray_shape, MAP_EPSILON, MAP_MARCHES};
pub use spatial_index::{
    candidate_entry, item_box_distance, prefetch, Candidate, Candidates, ItemBox, SpatialIndex, MAX_CELLS_PER_OBSTACLE, MIN_INDEXED, PREFETCH_MAX_CELLS,
};
pub use swept::{MAX_EVALUATIONS, TOLERANCE};

use crate::geometry::{Shape, Vec2};
use crate::map::DistanceMap;
use std::sync::Arc;

/// Workspace bounds and obstacles.
#[derive(Clone, Debug, PartialEq)]
pub struct World {
    /// Lower-left corner of the workspace.
    pub lo: Vec2,
    /// Upper-right corner of the workspace.
    pub hi: Vec2,
    /// Whether the bounds also repel like obstacles.
    pub walls: bool,
    /// The obstacles' shapes as written (their pose at t = 0).
    pub obstacles: Vec<Shape>,
    /// One entry per obstacle (`None`: static), or empty when every obstacle is static.
    pub motions: Vec<Option<ObstacleMotion>>,
    /// Seconds of world time per planner step (ties the robot's step to obstacle motion).
    pub time_step: f64,
    /// A static occupancy-grid map beside the shapes (outside its grid is free); it acts as
    /// one obstacle through its nearest occupied point.
    pub map: Option<Arc<DistanceMap>>,
    /// Sensed obstacle points (a laser scan's returns), static; like the map, they act as one
    /// obstacle through the nearest point.
    pub points: Option<Arc<PointCloud>>,
    /// The spatial index of the static obstacles ([`World::spatial_index`]), built at the
    /// first query and shared by clones. Build a new world rather than replacing or editing
    /// `obstacles` or `motions` of one that was queried: a world whose counts no longer match
    /// its index is queried without it, but an obstacle changed in place is not seen (the
    /// index keeps its box and, in a world of mostly circles, a copy of its circle, which the
    /// field reads).
    index: spatial_index::IndexCache,
    /// The windows of the moving obstacles built so far and the poses at t = 0
    /// ([`moving_index::WindowCache`]; a clone starts without them). Boxed: a `World` kept
    /// small compiles the field's plain loop tighter (paper-fig4 +6.5 % instructions with the
    /// cache inline).
    windows: Box<moving_index::WindowCache>,
}

/// A contact found by the swept test.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Hit {
    pub contact: Contact,
    /// World time of the contact.
    pub time: f64,
    /// The least clearance (distance minus robot radius, ≤ 0) along the tested piece.
    pub clearance: f64,
}

/// What a robot hit.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Contact {
    /// The obstacle with this index.
    Obstacle(usize),
    /// The workspace bounds.
    Workspace,
    /// An occupied cell of the map.
    Map,
    /// A sensed point ([`World::points`]).
    Points,
}

impl World {
    /// A world of static obstacles.
    pub fn new(lo: Vec2, hi: Vec2, walls: bool, obstacles: Vec<Shape>) -> Self {
        World { lo, hi, walls, obstacles, motions: Vec::new(), time_step: 1.0, map: None, points: None, index: Default::default(), windows: Default::default() }
    }

    /// The same world with an occupancy-grid map.
    pub fn with_map(mut self, map: Arc<DistanceMap>) -> Self {
        self.map = Some(map);
        self
    }

    /// The same world without its moving obstacles.
    pub fn statics(&self) -> World {
        let keep: Vec<usize> = (0..self.obstacles.len()).filter(|&i| self.motion(i).is_none()).collect();
        World { obstacles: keep.iter().map(|&i| self.obstacles[i].clone()).collect(), motions: Vec::new(), ..self.clone_empty() }
    }

    fn clone_empty(&self) -> World {
        World {
            lo: self.lo,
            hi: self.hi,
            walls: self.walls,
            obstacles: Vec::new(),
            motions: Vec::new(),
            time_step: self.time_step,
            map: self.map.clone(),
            points: self.points.clone(),
            index: Default::default(),
            windows: Default::default(),
        }
    }

    /// Whether any obstacle moves.
    pub fn is_dynamic(&self) -> bool {
        self.motions.iter().any(Option::is_some)
    }

    /// The motion of obstacle `i`, if it moves.
    #[inline]
    pub fn motion(&self, i: usize) -> Option<&ObstacleMotion> {
        self.motions.get(i).and_then(Option::as_ref)
    }

    /// Fill `out` with every obstacle's pose at time `t` (left empty for a static world, which
    /// the queries read as "every pose is the identity").
    pub fn poses_at(&self, t: f64, out: &mut Vec<Pose>) {
        out.clear();
        if self.is_dynamic() {
            out.extend((0..self.obstacles.len()).map(|i| self.motion(i).map_or(Pose::IDENTITY, |m| m.pose(t))));
        }
    }

    /// Every obstacle's shape at time `t`, materialized (for drawing; planning uses poses). An
    /// obstacle that does not exist then ([`World::present_at`]) is in its nearest sample's pose.
    pub fn shapes_at(&self, t: f64) -> Vec<Shape> {
        self.obstacles
            .iter()
            .enumerate()
            .map(|(i, s)| match self.motion(i) {
                None => s.clone(),
                Some(m) => s.posed(&m.pose_held(t)),
            })
            .collect()
    }

    /// Whether each obstacle exists at time `t` (false only for a recorded trajectory outside
    /// its samples with `outside: absent`).
    pub fn present_at(&self, t: f64) -> Vec<bool> {
        (0..self.obstacles.len()).map(|i| self.motion(i).is_none_or(|m| m.present(t))).collect()
    }

    /// Signed distance from `p` to obstacle `i` in pose `poses[i]` and the nearest point
    /// (+∞ and `p` itself for an absent obstacle).
    #[inline]
    pub fn distance_posed(&self, i: usize, p: Vec2, poses: &[Pose]) -> (f64, Vec2) {
        match poses.get(i) {
            None => self.obstacles[i].distance(p),
            Some(pose) => self.distance_in_pose(i, p, pose),
        }
    }

    /// Signed distance from `p` to obstacle `i` in `pose` and the nearest point (+∞ and `p`
    /// itself when the pose is [`Pose::ABSENT`]).
    #[inline]
    pub fn distance_in_pose(&self, i: usize, p: Vec2, pose: &Pose) -> (f64, Vec2) {
        if pose.is_absent() {
            return (f64::INFINITY, p);
        }
        let (d, q) = self.obstacles[i].distance(pose.to_local(p));
        (d, pose.to_world(q))
    }

    /// Cheap lower bound of [`World::distance_posed`].
    #[inline]
    pub fn lower_bound_posed(&self, i: usize, p: Vec2, poses: &[Pose]) -> f64 {
        match poses.get(i) {
            None => self.obstacles[i].distance_lower_bound(p),
            Some(pose) if pose.is_absent() => f64::INFINITY,
            Some(pose) => self.obstacles[i].distance_lower_bound(pose.to_local(p)),
        }
    }

    /// Length of the workspace diagonal: the scale that defaults are derived from.
    pub fn diagonal(&self) -> f64 {
        self.lo.distance(self.hi)
    }

    /// Distance from `p` to each of the four bounds with the inward normal, for walls.
    #[inline]
    pub fn wall_distances(&self, p: Vec2) -> [(f64, Vec2); 4] {
        [
            (p.x - self.lo.x, Vec2::new(1.0, 0.0)),
            (self.hi.x - p.x, Vec2::new(-1.0, 0.0)),
            (p.y - self.lo.y, Vec2::new(0.0, 1.0)),
            (self.hi.y - p.y, Vec2::new(0.0, -1.0)),
        ]
    }

    /// Whether a disc of radius `r` at `p` lies inside the bounds (touching is outside).
    #[inline]
    pub fn contains_disc(&self, p: Vec2, r: f64) -> bool {
        p.x - r > self.lo.x && p.x + r < self.hi.x && p.y - r > self.lo.y && p.y + r < self.hi.y
    }

    /// The least distance from the disc of radius `r` at `p` to the bounds' nearest side
    /// (negative when the disc crosses it or lies outside).
    pub fn bounds_clearance(&self, p: Vec2, r: f64) -> f64 {
        [p.x - self.lo.x, self.hi.x - p.x, p.y - self.lo.y, self.hi.y - p.y].into_iter().fold(f64::INFINITY, f64::min) - r
    }

    /// Least clearance (distance minus `r`) from `p` to any obstacle at rest (t = 0).
    pub fn clearance(&self, p: Vec2, r: f64) -> (f64, Option<usize>) {
        self.clearance_posed(p, r, &[])
    }

    /// Least clearance from `p` to any obstacle in the given poses, with the obstacle
    /// (`None` when the map is nearest, or nothing is there).
    pub fn clearance_posed(&self, p: Vec2, r: f64, poses: &[Pose]) -> (f64, Option<usize>) {
        let mut best = (f64::INFINITY, None);
        if let Some(map) = &self.map {
            best.0 = map.exact_distance(p) - r;
        }
        if let Some((d, _)) = self.points.as_ref().and_then(|c| c.nearest_within(p, best.0 + r)) {
            best = (best.0.min(d - r), None);
        }
        let visit = |i: usize, best: &mut (f64, Option<usize>)| {
            if self.lower_bound_posed(i, p, poses) - r > best.0 {
                return;
            }
            let d = self.distance_posed(i, p, poses).0 - r;
            // Ties go to the lowest index (and to the map), as in a loop in index order.
            if d < best.0 || (d == best.0 && best.1.is_some_and(|j| i < j)) {
                *best = (d, Some(i));
            }
        };
        match self.spatial_index() {
            None => {
                for i in 0..self.obstacles.len() {
                    if self.lower_bound_posed(i, p, poses) - r >= best.0 {
                        continue;
                    }
                    let d = self.distance_posed(i, p, poses).0 - r;
                    if d < best.0 {
                        best = (d, Some(i));
                    }
                }
            }
            Some(ix) => {
                for &i in ix.moving() {
                    visit(i as usize, &mut best);
                }
                let cutoff = best.0 + r;
                ix.expand(p, p, false, cutoff, |i| {
                    visit(i as usize, &mut best);
                    best.0 + r
                });
            }
        }
        best
    }
}
