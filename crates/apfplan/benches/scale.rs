//! Criterion benchmarks of the spatial index: one planner step (the field and the swept
//! test) in worlds of 10² … 10⁶ circles at constant density (one circle of radius 1–4 per
//! 400 unit², influence 10), indexed and, up to 10⁴ circles, with the plain loops.
//! `cargo bench -p apfplan --bench scale`

use apfplan::field::{evaluate_field, FieldTerms};
use apfplan::geometry::{Circle, Shape, Vec2};
use apfplan::world::PoseCache;
use apfplan::Preset;
use apfplan::World;
use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion};
use std::hint::black_box;

/// Uniform numbers in [0, 1) (a hash of the index, used before, put the circles on a few
/// hundred lines: y − x mod 1 took ~850 values).
#[path = "common/xorshift.rs"]
mod xorshift;

/// `n` circles in a square of side √(400 n), none on the diagonal.
fn world(n: usize) -> (World, f64) {
    let side = (400.0 * n as f64).sqrt();
    let mut u = xorshift::uniform(12);
    let obstacles = (0..n)
        .map(|_| (Vec2::new(u() * side, u() * side), 1.0 + 3.0 * u()))
        .filter(|(c, r)| (c.x - c.y).abs() / std::f64::consts::SQRT_2 > r + 1.5)
        .map(|(center, radius)| Shape::Circle(Circle { center, radius }))
        .collect();
    (World::new(Vec2::new(-5.0, -5.0), Vec2::new(side + 5.0, side + 5.0), false, obstacles), side)
}

fn bench_steps(c: &mut Criterion) {
    let mut g = c.benchmark_group("step_vs_circles");
    for &n in &[100usize, 10_000, 1_000_000] {
        let (w, side) = world(n);
        let mut params = Preset::Traditional.params(w.diagonal());
        params.field.repulsive.influence = 10.0;
        let plain = w.clone().unindexed();
        // Points along the diagonal, as the robot runs it.
        let pts: Vec<Vec2> = (0..64).map(|k| Vec2::new(1.0, 1.0) * (side * (k as f64 + 0.5) / 64.0)).collect();
        let goal = Vec2::new(side, side);
        let run = |w: &World| {
            for &p in &pts {
                let s = evaluate_field(&params.field, w, 0.5, goal, p, &FieldTerms::NONE);
                let next = p + s.force() * (1.0 / s.force().norm().max(1e-12));
                black_box(w.swept_contact_during(p, next, 0.5, s.clearance, &mut PoseCache::default(), 0.0, 1.0));
            }
        };
        let _ = w.spatial_index();
        g.bench_with_input(BenchmarkId::new("indexed_64_steps", n), &w, |b, w| b.iter(|| run(w)));
        if n <= 10_000 {
            g.bench_with_input(BenchmarkId::new("plain_64_steps", n), &plain, |b, w| b.iter(|| run(w)));
        }
    }
    g.finish();
}

criterion_group!(benches, bench_steps);
criterion_main!(benches);
