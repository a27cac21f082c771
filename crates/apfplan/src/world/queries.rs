//! World queries shared by the planner's escapes, the stages and the baselines: the nearest
//! boundary (obstacles, map and workspace bounds) with its normal, and the clearance of a
//! swept disc. Each is exact; the planner, the escapes and the smoothing stage use these, not
//! their own variants.

use super::{Pose, World};
use crate::geometry::{distance_segment_shape, segment_within_shape, Vec2};

/// What is nearest to a point.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Nearest {
    /// Clearance: distance minus the robot radius (negative inside).
    pub clearance: f64,
    /// Unit normal pointing away from the nearest thing.
    pub normal: Vec2,
    /// Whether the nearest thing is a workspace bound.
    pub bound: bool,
}

impl World {
    /// Clearance from `p` to the nearest obstacle, the map or a workspace bound (walls or
    /// not), with the normal pointing away from it.
    pub fn nearest_boundary(&self, p: Vec2, r: f64, poses: &[Pose]) -> Nearest {
        let mut best = Nearest { clearance: f64::INFINITY, normal: Vec2::new(0.0, 1.0), bound: false };
        for (d, n) in self.wall_distances(p) {
            if d - r < best.clearance {
                best = Nearest { clearance: d - r, normal: n, bound: true };
            }
        }
        let (c, i) = self.clearance_posed(p, r, poses);
        if c < best.clearance {
            let n = match (i, &self.map) {
                (Some(i), _) => {
                    let (d, q) = self.distance_posed(i, p, poses);
                    let n = (p - q).normalized();
                    if d < 0.0 {
                        -n
                    } else {
                        n
                    }
                }
                // A sensed point is nearest: away from it.
                (None, _) if self.points.as_ref().and_then(|c| c.nearest(p)).is_some_and(|(d, _)| d - r == c) => {
                    self.points.as_ref().and_then(|pc| pc.nearest(p)).map_or(Vec2::ZERO, |(_, q)| (p - q).normalized())
                }
                // The map is nearest: the direction of its distance field's gradient.
                (None, Some(map)) => map.distance(p).1.normalized(),
                (None, None) => Vec2::ZERO,
            };
            best = Nearest { clearance: c, normal: if n == Vec2::ZERO { best.normal } else { n }, bound: false };
        }
        best
    }

    /// Least clearance of a disc of radius `r` swept from `a` to `b` against the obstacles in
    /// the given poses, the map and the workspace bounds (exact segment–shape and segment–cell
    /// distances).
    pub fn segment_clearance(&self, a: Vec2, b: Vec2, r: f64, poses: &[Pose]) -> f64 {
        let mut best = self.bounds_margin(a, b) - r;
        if let Some(map) = &self.map {
            best = best.min(map.segment_distance(a, b) - r);
        }
        if let Some(points) = &self.points {
            best = best.min(points.segment_distance(a, b) - r);
        }
        let reach = a.distance(b);
        let visit = |i: usize, best: &mut f64| {
            let ob = &self.obstacles[i];
            let (la, lb) = match poses.get(i) {
                None => (a, b),
                Some(pose) if pose.is_absent() => return,
                Some(pose) => (pose.to_local(a), pose.to_local(b)),
            };
            if ob.distance_lower_bound(la) - r - reach >= *best {
                return;
            }
            *best = best.min(distance_segment_shape(la, lb, ob) - r);
        };
        match self.spatial_index() {
            None => (0..self.obstacles.len()).for_each(|i| visit(i, &mut best)),
            Some(ix) => {
                for &i in ix.moving() {
                    visit(i as usize, &mut best);
                }
                // The search runs piece by piece (pieces about one cell long, so that a long
                // diagonal does not search its whole bounding box): an obstacle that no piece's
                // search reaches is farther than the cutoff from every piece, so from the
                // segment. Distances are of the whole segment, as in the plain loop.
                let pieces = (a.distance(b) / ix.cell()).ceil().clamp(1.0, 1e6) as usize;
                for j in 0..pieces {
                    let (p, q) = (a + (b - a) * (j as f64 / pieces as f64), a + (b - a) * ((j + 1) as f64 / pieces as f64));
                    let (lo, hi) = (Vec2::new(p.x.min(q.x), p.y.min(q.y)), Vec2::new(p.x.max(q.x), p.y.max(q.y)));
                    ix.expand(lo, hi, false, best + r, |i| {
                        visit(i as usize, &mut best);
                        best + r
                    });
                }
            }
        }
        best
    }

    /// How far the segment `[a, b]` stays inside the workspace bounds (the least distance of
    /// an end to a bound: the bounds are a box, so an end is the nearest point).
    #[inline]
    fn bounds_margin(&self, a: Vec2, b: Vec2) -> f64 {
        let (lo, hi) = (self.lo, self.hi);
        [a.x - lo.x, hi.x - a.x, a.y - lo.y, hi.y - a.y, b.x - lo.x, hi.x - b.x, b.y - lo.y, hi.y - b.y].into_iter().fold(f64::INFINITY, f64::min)
    }

    /// Whether a disc of radius `r` moves from `a` to `b` in a straight line without touching
    /// anything at rest (obstacles, map, bounds): `segment_clearance(a, b, r, &[]) > 0`, but
    /// only the obstacles within `r` of the segment are searched, and the first one touched
    /// ends the search (the shortcuts and the tightening of the smoothing stage, the theta*
    /// line of sight).
    pub fn segment_is_clear(&self, a: Vec2, b: Vec2, r: f64) -> bool {
        if self.bounds_margin(a, b) - r <= 0.0 {
            return false;
        }
        // Whether obstacle `i` at rest touches the swept disc.
        let touches = |i: usize| segment_within_shape(a, b, &self.obstacles[i], r);
        let obstacles_clear = match self.spatial_index() {
            None => !(0..self.obstacles.len()).any(touches),
            Some(ix) => ix.moving().iter().all(|&i| !touches(i as usize)) && ix.segment_candidates(a, b, r, |i| !touches(i as usize)),
        };
        obstacles_clear
            && self.points.as_ref().is_none_or(|p| p.segment_distance(a, b) - r > 0.0)
            && self.map.as_ref().is_none_or(|m| m.segment_distance(a, b) - r > 0.0)
    }

    /// The clearance the planner reports at `p` for obstacles at rest: obstacles and the map,
    /// and the workspace bounds when they are walls.
    pub fn reported_clearance(&self, p: Vec2, r: f64) -> f64 {
        let c = self.clearance(p, r).0;
        if self.walls {
            self.wall_distances(p).iter().map(|w| w.0 - r).fold(c, f64::min)
        } else {
            c
        }
    }

    /// The least [`World::reported_clearance`] over `points` (see [`LeastClearance`]).
    pub fn least_reported_clearance(&self, points: &[Vec2], r: f64) -> f64 {
        let mut least = LeastClearance::new();
        points.iter().for_each(|&q| least.add(self, q, r));
        least.value()
    }
}

/// The least [`World::reported_clearance`] of the points added so far: the plain minimum's
/// number, with the points that cannot lower it skipped. Without a map the clearance is
/// 1-Lipschitz (the distances to shapes, points and bounds are), so a point within `c − least`
/// of one whose clearance is `c` is not below `least`; the skip keeps a slack far above
/// rounding. A map's interpolated distance is not 1-Lipschitz: with one, every point is
/// evaluated.
#[derive(Clone, Copy, Debug)]
pub struct LeastClearance {
    least: f64,
    /// The last point evaluated and its clearance.
    anchor: Option<(Vec2, f64)>,
}

impl Default for LeastClearance {
    fn default() -> Self {
        Self::new()
    }
}

impl LeastClearance {
    /// Nothing added (+∞).
    pub fn new() -> Self {
        LeastClearance { least: f64::INFINITY, anchor: None }
    }

    /// Add the point `q` for a robot of radius `r` in `world`.
    pub fn add(&mut self, world: &World, q: Vec2, r: f64) {
        if let (None, Some((p, c))) = (&world.map, self.anchor) {
            let slack = 1e-9 * (1.0 + q.x.abs().max(q.y.abs()) + c.abs());
            if c - p.distance(q) - self.least > slack {
                return;
            }
        }
        let c = world.reported_clearance(q, r);
        self.least = self.least.min(c);
        self.anchor = Some((q, c));
    }

    /// The least clearance added (+∞ when none).
    pub fn value(&self) -> f64 {
        self.least
    }
}
