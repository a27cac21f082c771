//! The field at random points of a world of N circles (issue 12's `force()` column; radius
//! 1–4 at one per 400 unit², as `benchmarks/bench_scale.py`): M points, wall clock per point,
//! best of 3, one call a point and through `evaluate_field_batch` (the bindings' path).
//! `cargo run --release -p apfplan --example force_cost -- 1000000 20000` (N, M).
//! Under callgrind, M = 1 subtracted from M = 20001 gives the instructions per point.

use apfplan::field::{evaluate_field_at, evaluate_field_batch, FieldTerms};
use apfplan::geometry::{Circle, Shape, Vec2};
use apfplan::world::PoseCache;
use apfplan::{Preset, World};
use std::hint::black_box;

#[path = "common/best_of.rs"]
mod best_of;
use best_of::best;

#[path = "../benches/common/xorshift.rs"]
mod xorshift;

fn main() {
    let n: u64 = std::env::args().nth(1).map_or(1_000_000, |s| s.parse().expect("a count"));
    let m: u64 = std::env::args().nth(2).map_or(20_000, |s| s.parse().expect("a count"));
    let side = (400.0 * n as f64).sqrt();
    let mut u = xorshift::uniform(12);
    let shapes: Vec<Shape> = (0..n).map(|_| Shape::Circle(Circle { center: Vec2::new(u() * side, u() * side), radius: 1.0 + 3.0 * u() })).collect();
    let world = World::new(Vec2::new(-5.0, -5.0), Vec2::new(side + 5.0, side + 5.0), false, shapes);
    let _ = world.spatial_index();
    let mut params = Preset::from_name("traditional").expect("a preset").params(side * std::f64::consts::SQRT_2).field;
    params.repulsive.influence = 10.0;
    let goal = Vec2::new(side - 2.0, side - 2.0);
    let mut u = xorshift::uniform(3);
    let points: Vec<Vec2> = (0..m).map(|_| Vec2::new(u() * side, u() * side)).collect();
    let (t, _) = best(3, || {
        let mut poses = PoseCache::at(&world, 0.0);
        points.iter().map(|&p| black_box(evaluate_field_at(&params, &world, &mut poses, 0.0, 0.5, goal, p, &FieldTerms::NONE)).potential).sum::<f64>()
    });
    let (tb, _) = best(3, || {
        let mut poses = PoseCache::at(&world, 0.0);
        let mut sum = 0.0;
        evaluate_field_batch(&params, &world, &mut poses, 0.0, 0.5, goal, &points, &FieldTerms::NONE, |_, s| sum += black_box(s).potential);
        sum
    });
    println!("{n} circles, {m} random points: {:.0} ns a point one by one, {:.0} ns in a batch", t / m as f64 * 1e9, tb / m as f64 * 1e9);
}
