//! Occupancy-grid maps: the distance transform of a 1024 × 1024 map, and the cost of one
//! planner step (field evaluation + swept test) on maps with few and with many occupied cells
//! (the same local situation: the robot 3 cells from a wall, the rest of the map varies).

use apfplan::field::{evaluate_field, FieldTerms};
use apfplan::geometry::Vec2;
use apfplan::map::{DistanceMap, OccupancyGrid};
use apfplan::planner::Preset;
use apfplan::World;
use criterion::{criterion_group, criterion_main, Criterion};
use std::hint::black_box;
use std::sync::Arc;

#[path = "common/xorshift.rs"]
mod xorshift;
use xorshift::uniform;

/// A `n × n` grid: a wall at column n/2 − 3 near the probe, plus random blocks covering
/// `fill` of the cells away from the probe.
fn grid(n: usize, fill: f64) -> OccupancyGrid {
    let mut rnd = uniform(0x9e37_79b9_7f4a_7c15);
    let c = n / 2;
    let cells = (0..n * n)
        .map(|k| {
            let (x, y) = (k % n, k / n);
            let near = x.abs_diff(c) < 12 && y.abs_diff(c) < 12;
            (x == c - 3 && y.abs_diff(c) < 10) || (!near && rnd() < fill)
        })
        .collect();
    OccupancyGrid::new(n, n, 1.0, Vec2::ZERO, 0.0, cells).unwrap()
}

fn bench(c: &mut Criterion) {
    let g = grid(1024, 0.3);
    c.bench_function("map/edt_1024x1024", |b| b.iter(|| black_box(DistanceMap::new(black_box(g.clone())))));
    c.bench_function("map/edt_1024x1024_corners_only", |b| b.iter(|| black_box(DistanceMap::with_subdivisions(black_box(g.clone()), 1))));
    for (name, fill) in [("few", 0.0), ("many", 0.45)] {
        let map = DistanceMap::new(grid(1024, fill));
        let occupied = map.grid().occupied_count();
        let world = World::new(Vec2::ZERO, Vec2::new(1024.0, 1024.0), false, vec![]).with_map(Arc::new(map));
        let params = Preset::Paper.params(world.diagonal());
        let (p, goal) = (Vec2::new(512.3, 512.6), Vec2::new(600.0, 530.0));
        c.bench_function(&format!("map/step_{name}_occupied_{occupied}"), |b| {
            b.iter(|| {
                let s = evaluate_field(&params.field, &world, 0.25, goal, black_box(p), &FieldTerms::NONE);
                let next = p + s.force().normalized() * params.step;
                black_box(world.swept_contact(p, next, 0.25))
            })
        });
    }
}

criterion_group! {
    name = benches;
    config = Criterion::default().sample_size(20).measurement_time(std::time::Duration::from_secs(3));
    targets = bench
}
criterion_main!(benches);
