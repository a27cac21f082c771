//! The controller's online side: [`Input`] (the robot's state and what it senses this cycle),
//! [`Output`] (the command with a status), [`Scan`] (a 2-D laser scan) and the world model
//! [`Controller::update`] builds from them: the known static world (bounds, walls, map and
//! static shapes given once, [`Controller::with_world`]) plus the sensed shapes at their poses
//! now (moving at their velocities, so the swept final leg and the velocity-aware repulsion
//! see them move) plus the scan's returns as a [`PointCloud`]. Model time 0 is the input's time.

use super::controller::{Controller, Decision, Obstacle, State};
use super::kinematics::Command;
use super::{EscapeKind, Status};
use crate::geometry::Vec2;
use crate::world::{ObstacleMotion, Path, PointCloud, PoseCache, World};
use std::sync::Arc;

/// A 2-D laser scan: beam k at angle `angle_min + k·angle_increment` in the sensor frame,
/// the sensor at `offset` (robot frame) turned by `offset_yaw`; returns at or beyond
/// `range_max`, non-finite or not positive are no returns.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Scan<'a> {
    pub ranges: &'a [f64],
    pub angle_min: f64,
    pub angle_increment: f64,
    pub range_max: f64,
    pub offset: Vec2,
    pub offset_yaw: f64,
}

/// One cycle's input.
#[derive(Clone, Copy, Debug)]
pub struct Input<'a> {
    pub position: Vec2,
    /// Heading θ (rad).
    pub heading: f64,
    /// World-frame velocity now (a unicycle's forward speed is its component along θ).
    pub velocity: Vec2,
    pub yaw_rate: f64,
    /// The time of this cycle (s); non-decreasing.
    pub t: f64,
    /// Shape obstacles sensed now (`None`: none this cycle).
    pub obstacles: Option<&'a [Obstacle]>,
    pub scan: Option<&'a Scan<'a>>,
}

/// Where the controller stands after a cycle.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ControlStatus {
    /// Following the field or an escape.
    Moving,
    /// Within the goal tolerance (a holonomic robot's command is its last leg to the goal).
    Reached,
    /// The robot overlaps a sensed obstacle or a known one now, or is outside the known
    /// world's bounds (the command is zero).
    Collision,
    /// The controller gave up: `local_minimum`, `unreachable` or `max_steps` (it stays so).
    Failed(Status),
}

impl ControlStatus {
    pub fn as_str(self) -> &'static str {
        match self {
            ControlStatus::Moving => "moving",
            ControlStatus::Reached => "reached",
            ControlStatus::Collision => "collision",
            ControlStatus::Failed(s) => s.as_str(),
        }
    }
}

/// One cycle's output.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Output {
    pub status: ControlStatus,
    pub command: Command,
    /// Where the command takes the robot after one period, and its heading there.
    pub next: Vec2,
    pub next_heading: f64,
    /// The point pulled toward: the virtual target while held, else the goal (or carrot).
    pub target: Vec2,
    /// The escape open now.
    pub escape: Option<EscapeKind>,
    /// Clearance at the robot's position in the model.
    pub clearance: f64,
}

/// A bad input: the field and why, one line.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ControlError(pub String);

impl std::fmt::Display for ControlError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for ControlError {}

/// The controller's world model and what it keeps between cycles.
#[derive(Clone, Debug, Default)]
pub struct Model {
    world: Option<World>,
    /// Obstacles of the known world (the sensed ones follow them).
    known: usize,
    cloud: Arc<PointCloud>,
    beams: Beams,
    failed: Option<Status>,
    last_t: Option<f64>,
}

fn finite(name: &str, v: f64) -> Result<f64, ControlError> {
    if v.is_finite() {
        Ok(v)
    } else {
        Err(ControlError(format!("{name}: must be finite, got {v}")))
    }
}

/// The model's bounds without a known world: the coordinate limit.
const FAR: f64 = crate::geometry::COORDINATE_LIMIT;

impl Controller {
    /// The same controller with a known static world: its bounds (the robot must stay in
    /// them), walls, map and static shapes are part of every cycle's model.
    pub fn with_world(mut self, world: &World) -> Self {
        let mut w = world.statics();
        w.time_step = self.period();
        self.model.known = w.obstacles.len();
        self.model.world = Some(w);
        self
    }

    /// One control cycle (module doc).
    pub fn update(&mut self, input: &Input) -> Result<Output, ControlError> {
        check(input, self.model.last_t)?;
        self.model.last_t = Some(input.t);
        let mut world = self.model.world.take().unwrap_or_else(|| World::new(Vec2::new(-FAR, -FAR), Vec2::new(FAR, FAR), false, Vec::new()));
        world.time_step = self.period();
        self.sensing = input.obstacles.is_some() || input.scan.is_some();
        let sensed = sense(&mut world, &mut self.model, input);
        let result = sensed.map(|()| self.cycle(&world, input));
        self.model.world = Some(world);
        result
    }

    fn cycle(&mut self, world: &World, input: &Input) -> Output {
        let (p, heading) = (input.position, input.heading);
        let speed = input.velocity.dot(Vec2::new(heading.cos(), heading.sin()));
        let stop = |c: &Controller, status, clearance| Output {
            status,
            command: Command::default(),
            next: p,
            next_heading: heading,
            target: c.target(),
            escape: c.open_escape(),
            clearance,
        };
        if let Some(s) = self.model.failed {
            return stop(self, ControlStatus::Failed(s), f64::NAN);
        }
        let mut poses = PoseCache::at(world, 0.0);
        let step = self.step(world, &mut poses, State { position: p, heading, speed, yaw_rate: input.yaw_rate }, 0.0);
        let clearance = step.least;
        if clearance <= 0.0 {
            return stop(self, ControlStatus::Collision, clearance);
        }
        // Outside the known world's bounds: what `plan()`'s swept test calls a collision with
        // the workspace (the robot must stay in them, walls or not).
        if !world.contains_disc(p, self.robot().radius) {
            return stop(self, ControlStatus::Collision, world.bounds_clearance(p, self.robot().radius));
        }
        let (status, command, next, next_heading) = match step.decision {
            Decision::Move { to, heading: h, command } => (ControlStatus::Moving, command, to, h),
            Decision::Reached { leg, .. } => {
                let to = leg.first().copied().unwrap_or(p);
                (ControlStatus::Reached, Command { velocity: (to - p) / self.period(), speed: to.distance(p) / self.period(), yaw_rate: 0.0 }, to, heading)
            }
            Decision::End(s) => {
                self.model.failed = Some(s);
                return stop(self, ControlStatus::Failed(s), clearance);
            }
        };
        Output { status, command, next, next_heading, target: self.target(), escape: self.open_escape(), clearance }
    }
}

fn check(input: &Input, last_t: Option<f64>) -> Result<(), ControlError> {
    for (name, v) in [
        ("position.x", input.position.x),
        ("position.y", input.position.y),
        ("heading", input.heading),
        ("velocity.x", input.velocity.x),
        ("velocity.y", input.velocity.y),
        ("yaw_rate", input.yaw_rate),
        ("t", input.t),
    ] {
        finite(name, v)?;
    }
    if let Some(t0) = last_t.filter(|&t0| input.t < t0) {
        return Err(ControlError(format!("t: must not decrease, got {} after {t0}", input.t)));
    }
    if let Some(s) = input.scan {
        for (name, v) in [("scan.angle_min", s.angle_min), ("scan.angle_increment", s.angle_increment), ("scan.offset_yaw", s.offset_yaw)] {
            finite(name, v)?;
        }
        finite("scan.offset.x", s.offset.x)?;
        finite("scan.offset.y", s.offset.y)?;
        if !(s.range_max > 0.0 && s.range_max.is_finite()) {
            return Err(ControlError(format!("scan.range_max: must be > 0 and finite, got {}", s.range_max)));
        }
    }
    Ok(())
}

/// The unit directions of a scan's beams, kept between cycles: beam k's is the one before it
/// turned by the increment (one complex product), the angle evaluated exactly every
/// [`Beams::EXACT_EVERY`] beams so the rounding cannot drift.
#[derive(Clone, Debug, Default)]
struct Beams {
    /// `(first angle, increment, beams)` of `dirs`, bit for bit.
    key: Option<(u64, u64, usize)>,
    dirs: Vec<Vec2>,
}

impl Beams {
    const EXACT_EVERY: usize = 64;

    /// The directions of `n` beams from angle `first` by `inc`: recomputed only when one of
    /// them changed since the last call (a robot that does not turn, a fixed sensor). The
    /// blocks of [`EXACT_EVERY`](Self::EXACT_EVERY) beams are independent chains of products,
    /// computed side by side (the same operations per beam, so the same bits as one beam
    /// after the other, without the latency of one chain through the whole scan).
    fn directions(&mut self, first: f64, inc: f64, n: usize) -> &[Vec2] {
        let key = (first.to_bits(), inc.to_bits(), n);
        if self.key != Some(key) {
            self.key = Some(key);
            let e = Beams::EXACT_EVERY;
            self.dirs.truncate(n);
            self.dirs.resize(n, Vec2::ZERO);
            let (s, c) = inc.sin_cos();
            let turn = Vec2::new(c, s);
            for (b, block) in self.dirs.chunks_mut(e).enumerate() {
                let (s, c) = (first + (b * e) as f64 * inc).sin_cos();
                block[0] = Vec2::new(c, s);
            }
            for m in 1..e {
                for block in self.dirs.chunks_mut(e) {
                    if m < block.len() {
                        let d = block[m - 1];
                        block[m] = Vec2::new(d.x * turn.x - d.y * turn.y, d.x * turn.y + d.y * turn.x);
                    }
                }
            }
        }
        &self.dirs
    }
}

/// Put this cycle's sensed obstacles and scan into the model `world` (after the known ones).
fn sense(world: &mut World, model: &mut Model, input: &Input) -> Result<(), ControlError> {
    // A fresh world (moving the buffers): the world's spatial index is built for the
    // obstacles it was first queried with, and this cycle's obstacles are new ones.
    let mut fresh = World::new(world.lo, world.hi, world.walls, std::mem::take(&mut world.obstacles));
    (fresh.map, fresh.time_step, fresh.motions) = (world.map.take(), world.time_step, std::mem::take(&mut world.motions));
    *world = fresh;
    world.obstacles.truncate(model.known);
    world.motions.clear();
    let sensed = input.obstacles.unwrap_or(&[]);
    for (i, o) in sensed.iter().enumerate() {
        if !(o.velocity.is_finite() && o.shape.bound_center().is_finite() && o.shape.bound_radius().is_finite()) {
            return Err(ControlError(format!("obstacles[{i}]: shape and velocity must be finite")));
        }
        world.obstacles.push(o.shape.clone());
    }
    if sensed.iter().any(|o| o.velocity != Vec2::ZERO) {
        let (lo, hi) = (world.lo, world.hi);
        world.motions = vec![None; model.known];
        world.motions.extend(sensed.iter().map(|o| {
            (o.velocity != Vec2::ZERO).then(|| {
                let path = Path::Linear { velocity: o.velocity, bounce: false };
                ObstacleMotion::new(path, 0.0, o.shape.bound_center(), o.shape.bound_radius(), lo - Vec2::new(FAR, FAR), hi + Vec2::new(FAR, FAR))
            })
        }));
    }
    world.points = None;
    if let Some(s) = input.scan {
        let cloud = Arc::make_mut(&mut model.cloud);
        let (c, sn) = (input.heading.cos(), input.heading.sin());
        let origin = input.position + Vec2::new(c * s.offset.x - sn * s.offset.y, sn * s.offset.x + c * s.offset.y);
        let yaw = input.heading + s.offset_yaw;
        let dirs = model.beams.directions(yaw + s.angle_min, s.angle_increment, s.ranges.len());
        cloud.rebuild_with(|raw| {
            raw.reserve(s.ranges.len());
            for (&d, &r) in dirs.iter().zip(s.ranges) {
                // A return: 0 < r < range_max (NaN and ±∞ fail one of the two; range_max is finite).
                if r > 0.0 && r < s.range_max {
                    raw.push(origin + d * r);
                }
            }
        });
        if !cloud.is_empty() {
            world.points = Some(model.cloud.clone());
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The beam directions one after the other, as the first implementation computed them.
    fn serial(first: f64, inc: f64, n: usize) -> Vec<Vec2> {
        let (s, c) = inc.sin_cos();
        let mut dir = Vec2::ZERO;
        (0..n)
            .map(|k| {
                dir = if k % Beams::EXACT_EVERY == 0 {
                    let (s, c) = (first + k as f64 * inc).sin_cos();
                    Vec2::new(c, s)
                } else {
                    Vec2::new(dir.x * c - dir.y * s, dir.x * s + dir.y * c)
                };
                dir
            })
            .collect()
    }

    #[test]
    fn beam_directions_are_the_serial_ones_bit_for_bit() {
        let mut beams = Beams::default();
        for (first, inc, n) in [(-3.0, 0.00628, 1000), (0.1, -0.3, 1), (2.0, 1e-3, 64), (2.0, 1e-3, 65), (-1.0, 0.017, 360), (0.5, 0.02, 0), (-1.0, 0.017, 360)]
        {
            let got = beams.directions(first, inc, n).to_vec();
            let want = serial(first, inc, n);
            assert_eq!(got.len(), want.len());
            for (a, b) in got.iter().zip(&want) {
                assert!(a.x.to_bits() == b.x.to_bits() && a.y.to_bits() == b.y.to_bits(), "{a:?} vs {b:?}");
            }
        }
    }
}
