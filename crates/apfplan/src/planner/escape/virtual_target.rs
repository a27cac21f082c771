//! The paper's virtual target point (§3.2): on a stall, an extra attractor near the goal
//! breaks the balance of forces; it is removed once the robot has left the stall region.

use super::{Ctx, Escape, Stall, Takeover};
use crate::field::{FieldTerms, VirtualTarget};
use crate::geometry::Vec2;
use crate::planner::{EscapeKind, Placement, VirtualTargetParams};
use crate::world::{Pose, World};

/// Chooses where virtual targets go and when they are released.
#[derive(Clone, Debug)]
pub struct VirtualTargetEscape {
    params: VirtualTargetParams,
    attractive_gain: f64,
    last_side: f64,
    active: Option<(VirtualTarget, usize)>,
}

impl VirtualTargetEscape {
    pub fn new(params: VirtualTargetParams, attractive_gain: f64) -> Self {
        VirtualTargetEscape { params, attractive_gain, last_side: 0.0, active: None }
    }

    pub fn active(&self) -> Option<&VirtualTarget> {
        self.active.as_ref().map(|(t, _)| t)
    }

    /// The target placed on a stall, as the field term.
    fn term(&self) -> Option<VirtualTarget> {
        self.active.map(|(t, _)| t)
    }

    /// Place a virtual target for a stall at `p` (step `step`); `previous` is the stall point
    /// of the last escape, if any.
    /// `poses`: the obstacles' poses now (empty when all are static).
    #[allow(clippy::too_many_arguments)]
    pub fn place(&mut self, world: &World, poses: &[Pose], radius: f64, goal: Vec2, p: Vec2, step: usize, previous: Option<Vec2>) -> Vec2 {
        let to_goal = goal - p;
        let n = to_goal.perp().normalized();
        let n = if n == Vec2::ZERO { Vec2::new(0.0, 1.0) } else { n };
        // Side with more clearance, probed one release distance away on each side.
        let probe = self.params.release_distance;
        let (cl_pos, _) = world.clearance_posed(p + n * probe, radius, poses);
        let (cl_neg, _) = world.clearance_posed(p - n * probe, radius, poses);
        let mut side = if cl_pos >= cl_neg { 1.0 } else { -1.0 };
        let repeated = previous.is_some_and(|q| q.distance(p) <= probe);
        if self.params.placement == Placement::Lateral && repeated && self.last_side != 0.0 {
            side = -self.last_side;
        }
        self.last_side = side;
        let dist = match self.params.placement {
            Placement::GoalOffset => self.params.offset,
            Placement::Lateral => self.params.lateral * to_goal.norm(),
        };
        let point = goal + n * (side * dist);
        self.active = Some((VirtualTarget { point, gain: self.params.gain * self.attractive_gain }, step));
        point
    }

    /// Remove the active target (another escape takes over).
    pub fn clear(&mut self) {
        self.active = None;
    }

    /// Release the active target when the robot at `p` has left the stall region or held it
    /// long enough; true when released.
    pub fn maybe_release(&mut self, p: Vec2, stall_point: Vec2, step: usize) -> bool {
        if let Some((_, placed)) = self.active {
            if step - placed >= self.params.hold_steps || p.distance(stall_point) > self.params.release_distance {
                self.active = None;
                return true;
            }
        }
        false
    }
}

impl Escape for VirtualTargetEscape {
    fn kind(&self) -> EscapeKind {
        EscapeKind::VirtualTarget
    }

    fn on_stall(&mut self, ctx: &Ctx, stall: Stall, terms: &mut FieldTerms) -> Takeover {
        let target = self.place(ctx.world, ctx.poses, ctx.radius, ctx.goal, ctx.p, ctx.steps, stall.previous);
        terms.virtual_target = self.term();
        Takeover::Reshaped { target, done: false }
    }

    fn after_field_step(&mut self, p: Vec2, stall_point: Vec2, steps: usize, terms: &mut FieldTerms) -> bool {
        let released = self.maybe_release(p, stall_point, steps);
        if released {
            terms.virtual_target = None;
        }
        released
    }

    fn interrupt(&mut self, terms: &mut FieldTerms) {
        self.clear();
        terms.virtual_target = None;
    }
}
