//! The field the planner follows at a step: the field parameters with the attractor (the goal,
//! or the guide stage's carrot), evaluated with the escapes' terms (virtual target, virtual
//! obstacles) of that step.
//! `potential`/`force` in the bindings evaluate the same function with the same terms.

use super::stages::Carrot;
use crate::field::{evaluate_field_at, FieldParams, FieldSample, FieldTerms};
use crate::geometry::Vec2;
use crate::world::{PoseCache, World};

pub struct FollowedField<'a> {
    params: &'a FieldParams,
    world: &'a World,
    radius: f64,
    goal: Vec2,
    carrot: Option<Carrot>,
    attractor: Vec2,
}

impl<'a> FollowedField<'a> {
    pub fn new(params: &'a FieldParams, world: &'a World, radius: f64, goal: Vec2, carrot: Option<Carrot>) -> Self {
        FollowedField { params, world, radius, goal, carrot, attractor: goal }
    }

    /// The field at the robot's position `p` at time `t`; a carrot advances with the robot.
    #[inline]
    pub fn sample(&mut self, poses: &mut PoseCache, t: f64, p: Vec2, terms: &FieldTerms) -> FieldSample {
        self.attractor = self.carrot.as_mut().map_or(self.goal, |c| c.update(p));
        evaluate_field_at(self.params, self.world, poses, t, self.radius, self.attractor, p, terms)
    }

    /// The force at another point `q` (a look-ahead), without advancing the carrot.
    pub fn force_peek(&self, poses: &mut PoseCache, t: f64, q: Vec2, terms: &FieldTerms) -> Vec2 {
        let a = self.carrot.as_ref().map_or(self.goal, |c| c.peek(q));
        evaluate_field_at(self.params, self.world, poses, t, self.radius, a, q, terms).force()
    }

    /// The point the attraction pulls toward at the last sample.
    pub fn attractor(&self) -> Vec2 {
        self.attractor
    }

    /// Whether a guide's carrot moves the attractor.
    pub fn is_guided(&self) -> bool {
        self.carrot.is_some()
    }
}
