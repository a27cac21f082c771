//! The field at random points of a world of N circles (issue 12's `force()` column; radius
//! 1–4 at one per 400 unit², as `benchmarks/bench_scale.py`): M points, wall clock per point,
//! best of 3, one call a point and through `evaluate_field_batch` (the bindings' path).
//! `cargo run --release -p apfplan --example force_cost -- 1000000 20000` (N, M).
//! Under callgrind, M = 1 subtracted from M = 20001 gives the instructions per point.
//! The orders of docs/performance.md's experiments: `ORDER=obstacles` stores the circles by the
//! Morton code of their centre (cells of 20 units) instead of their generated order;
//! `ORDER=points` also times the batch with its points sorted by their cell, by Morton code and
//! by cell rows (the sort in the time).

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
    let mut shapes: Vec<Shape> = (0..n).map(|_| Shape::Circle(Circle { center: Vec2::new(u() * side, u() * side), radius: 1.0 + 3.0 * u() })).collect();
    let order = std::env::var("ORDER").unwrap_or_default();
    if order == "obstacles" {
        shapes.sort_by_key(|s| if let Shape::Circle(c) = s { morton(c.center, 20.0) } else { 0 });
    }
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
    if order == "points" {
        let cell = world.spatial_index().map_or(20.0, |ix| ix.cell());
        let rows = |p: &Vec2| ((p.y / cell).max(0.0) as u64) << 32 | (p.x / cell).max(0.0) as u64;
        for (name, key) in [("Morton", &(|p: &Vec2| morton(*p, cell)) as &dyn Fn(&Vec2) -> u64), ("cell rows", &rows)] {
            let (ts, _) = best(3, || {
                let mut by: Vec<(u64, u32)> = points.iter().enumerate().map(|(k, p)| (key(p), k as u32)).collect();
                by.sort_unstable();
                let sorted: Vec<Vec2> = by.iter().map(|&(_, k)| points[k as usize]).collect();
                let mut poses = PoseCache::at(&world, 0.0);
                let mut sum = 0.0;
                evaluate_field_batch(&params, &world, &mut poses, 0.0, 0.5, goal, &sorted, &FieldTerms::NONE, |_, s| sum += black_box(s).potential);
                sum
            });
            println!("  the batch's points sorted by {name} order (the sort included): {:.0} ns a point", ts / m as f64 * 1e9);
        }
    }
}

/// The Morton code (bits of x and y interleaved) of `p`'s cell of side `cell`.
fn morton(p: Vec2, cell: f64) -> u64 {
    let (x, y) = ((p.x / cell).max(0.0) as u64, (p.y / cell).max(0.0) as u64);
    (0..32).fold(0, |k, b| k | ((x >> b) & 1) << (2 * b) | ((y >> b) & 1) << (2 * b + 1))
}
