//! The scenes of the planner's step benchmarks (`benches/planner.rs`) and their
//! instruction-count helpers (`examples/step_cost.rs`, `examples/swept_cost.rs`), shared
//! through `#[path]`.
#![allow(dead_code)]

use apfplan::geometry::{Circle, Polygon, Shape, Vec2};
use apfplan::world::{ObstacleMotion, Path};
use apfplan::World;

/// The time at which the moving scenes are stepped.
pub const T: f64 = 3.0;

/// A regular polygon with `n` edges of circumradius `r` around `c` (a circle for `n` = 1).
pub fn ngon(c: Vec2, r: f64, n: usize) -> Shape {
    if n == 1 {
        return Shape::Circle(Circle { center: c, radius: r });
    }
    Shape::Polygon(Box::new(Polygon::new(
        (0..n)
            .map(|i| {
                let a = i as f64 * std::f64::consts::TAU / n as f64;
                c + Vec2::new(a.cos(), a.sin()) * r
            })
            .collect(),
    )))
}

/// `m` hexagons of radius 1 in a 450 × 360 workspace: `clustered` (all within a few steps of
/// (200, 120)) or `spread` over the whole workspace; the same obstacles frozen where they are
/// at [`T`], all moving (linear, bouncing), and moving and spinning.
pub fn moving_worlds(layout: &str, m: usize) -> (World, World, World) {
    let obstacles: Vec<Shape> = (0..m)
        .map(|i| {
            let (x, y) = if layout == "clustered" {
                (190.0 + (i % 10) as f64 * 4.0, 130.0 + (i / 10) as f64 * 4.0)
            } else {
                let k = (m as f64).sqrt().ceil() as usize;
                (10.0 + (i % k) as f64 * 430.0 / k as f64, 10.0 + (i / k) as f64 * 340.0 / k as f64)
            };
            ngon(Vec2::new(x, y), 1.0, 6)
        })
        .collect();
    let motion = |spin: f64| -> Vec<Option<ObstacleMotion>> {
        obstacles
            .iter()
            .map(|s| {
                Some(ObstacleMotion::new(
                    Path::Linear { velocity: Vec2::new(0.6, -0.4), bounce: true },
                    spin,
                    s.bound_center(),
                    s.bound_radius(),
                    Vec2::new(5.0, 5.0),
                    Vec2::new(445.0, 355.0),
                ))
            })
            .collect()
    };
    let mut moving = World::new(Vec2::new(0.0, 0.0), Vec2::new(450.0, 360.0), false, obstacles.clone());
    moving.motions = motion(0.0);
    let mut spinning = moving.clone();
    spinning.motions = motion(0.2);
    let still = World::new(Vec2::new(0.0, 0.0), Vec2::new(450.0, 360.0), false, moving.shapes_at(T));
    (still, moving, spinning)
}
