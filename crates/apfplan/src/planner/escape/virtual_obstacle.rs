//! The virtual-obstacle escape: each stall point gets a permanent repulsive bump (the field
//! term [`crate::field::VirtualObstacle`]), placed toward the side with less clearance so that
//! its push is toward the more open side.

use super::{Ctx, Escape, Stall, Takeover};
use crate::field::{AttractiveParams, FieldTerms, VirtualObstacle};
use crate::planner::{EscapeKind, VirtualObstacleParams};

/// Places virtual obstacles.
#[derive(Clone, Debug)]
pub struct VirtualObstacles {
    params: VirtualObstacleParams,
    attractive: AttractiveParams,
}

impl VirtualObstacles {
    pub fn new(params: VirtualObstacleParams, attractive: AttractiveParams) -> Self {
        VirtualObstacles { params, attractive }
    }
}

impl Escape for VirtualObstacles {
    fn kind(&self) -> EscapeKind {
        EscapeKind::VirtualObstacle
    }

    fn on_stall(&mut self, ctx: &Ctx, _stall: Stall, terms: &mut FieldTerms) -> Takeover {
        let (p, attractor) = (ctx.p, ctx.field.attractor());
        let attraction = self.attractive.evaluate(p, attractor).1.norm();
        let n = (attractor - p).perp().normalized();
        let probe = self.params.radius;
        let open_left = ctx.world.clearance_posed(p + n * probe, ctx.radius, ctx.poses).0 >= ctx.world.clearance_posed(p - n * probe, ctx.radius, ctx.poses).0;
        let side = if open_left { -1.0 } else { 1.0 };
        let vo = VirtualObstacle::place(self.params.radius, self.params.gain, p, attractor, attraction, side);
        terms.virtual_obstacles.push(vo);
        Takeover::Reshaped { target: vo.center, done: true }
    }
}
