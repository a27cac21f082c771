//! The field the planner follows at a step: the field parameters with the attractor (the goal,
//! or the guide stage's carrot), evaluated with the escapes' terms (virtual target, virtual
//! obstacles) of that step.
//! `potential`/`force` in the bindings evaluate the same function with the same terms.
//!
//! The field owns no world: the controller evaluates it in whatever world model a step has
//! (the scenario's own world in `plan()`, the sensed one in `Controller::update`);
//! [`FieldView`] pairs it with that world for the escapes.

use super::stages::Carrot;
use crate::field::{evaluate_field_at, FieldParams, FieldSample, FieldTerms};
use crate::geometry::Vec2;
use crate::world::{PoseCache, World};

#[derive(Clone, Debug)]
pub struct FollowedField {
    params: FieldParams,
    radius: f64,
    goal: Vec2,
    carrot: Option<Carrot>,
    attractor: Vec2,
}

impl FollowedField {
    pub fn new(params: FieldParams, radius: f64, goal: Vec2, carrot: Option<Carrot>) -> Self {
        FollowedField { params, radius, goal, carrot, attractor: goal }
    }

    /// The field at the robot's position `p` at time `t`; a carrot advances with the robot.
    #[inline]
    pub fn sample(&mut self, world: &World, poses: &mut PoseCache, t: f64, p: Vec2, terms: &FieldTerms) -> FieldSample {
        self.attractor = self.carrot.as_mut().map_or(self.goal, |c| c.update(p));
        evaluate_field_at(&self.params, world, poses, t, self.radius, self.attractor, p, terms)
    }

    /// The field in `world`, for the escapes.
    pub fn view<'a>(&'a self, world: &'a World) -> FieldView<'a> {
        FieldView { field: self, world }
    }

    /// The point the attraction pulls toward at the last sample.
    pub fn attractor(&self) -> Vec2 {
        self.attractor
    }
}

/// The followed field in one world model (what an escape sees).
#[derive(Clone, Copy)]
pub struct FieldView<'a> {
    field: &'a FollowedField,
    world: &'a World,
}

impl FieldView<'_> {
    /// The force at another point `q` (a look-ahead), without advancing the carrot.
    pub fn force_peek(&self, poses: &mut PoseCache, t: f64, q: Vec2, terms: &FieldTerms) -> Vec2 {
        let f = self.field;
        let a = f.carrot.as_ref().map_or(f.goal, |c| c.peek(q));
        evaluate_field_at(&f.params, self.world, poses, t, f.radius, a, q, terms).force()
    }

    /// The point the attraction pulls toward at the last sample.
    pub fn attractor(&self) -> Vec2 {
        self.field.attractor
    }

    /// Whether a guide's carrot moves the attractor.
    pub fn is_guided(&self) -> bool {
        self.field.carrot.is_some()
    }
}
