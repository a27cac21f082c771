//! The scene of the controller's benchmark (`benches/controller.rs`) and its instruction-count
//! helper (`examples/update_cost.rs`), shared by both through `#[path]`.

use apfplan::geometry::{Circle, Shape, Vec2};
use apfplan::planner::Obstacle;

#[path = "xorshift.rs"]
mod xorshift;
use xorshift::uniform;

/// 100 discs of radius 1 off the corridor y ∈ [44, 56] (a fixed pseudo-random layout), each
/// drifting slowly.
pub fn discs() -> Vec<Obstacle> {
    let mut next = uniform(12345);
    (0..100)
        .map(|_| {
            let cx = 2.0 + 96.0 * next();
            let cy = if next() < 0.5 { 2.0 + 40.0 * next() } else { 58.0 + 40.0 * next() };
            Obstacle { shape: Shape::Circle(Circle { center: Vec2::new(cx, cy), radius: 1.0 }), velocity: Vec2::new(0.01, 0.0) }
        })
        .collect()
}
