//! One window of moving obstacles (`MovingIndex::build`) in a world of N static circles and M
//! linear movers after them (radius 1–4 at one per 400 unit², speeds up to 0.15): µs a build,
//! over 50 windows far apart in time (none from the world's cache).
//! `cargo run --release -p apfplan --example window_cost -- 1000000 100` (N, M).
use apfplan::geometry::{Circle, Shape, Vec2};
use apfplan::world::{MovingIndex, ObstacleMotion, Path};
use apfplan::World;
use std::time::Instant;

#[path = "../benches/common/xorshift.rs"]
mod xorshift;

fn main() {
    let n: usize = std::env::args().nth(1).map_or(1_000_000, |s| s.parse().expect("a count"));
    let m: usize = std::env::args().nth(2).map_or(100, |s| s.parse().expect("a count"));
    let side = (400.0 * (n + m) as f64).sqrt();
    let mut u = xorshift::uniform(5);
    let shapes: Vec<Shape> = (0..n + m).map(|_| Shape::Circle(Circle { center: Vec2::new(u() * side, u() * side), radius: 1.0 + 3.0 * u() })).collect();
    let mut w = World::new(Vec2::new(-5.0, -5.0), Vec2::new(side + 5.0, side + 5.0), false, shapes);
    let mut motions = vec![None; n + m];
    for (k, slot) in motions.iter_mut().enumerate().skip(n) {
        let c = match &w.obstacles[k] {
            Shape::Circle(c) => c.center,
            _ => unreachable!(),
        };
        *slot = Some(ObstacleMotion::new(Path::Linear { velocity: Vec2::new(0.3 * u() - 0.15, 0.3 * u() - 0.15), bounce: false }, 0.0, c, 4.0, w.lo, w.hi));
    }
    w.motions = motions;
    let moving: Vec<u32> = (n as u32..(n + m) as u32).collect();
    let _ = w.spatial_index();
    let t = Instant::now();
    let k = 50;
    for j in 0..k {
        std::hint::black_box(MovingIndex::build(&w, &moving, 1e7 * j as f64));
    }
    println!("{n} static, {m} moving: {:.1} us a window build", t.elapsed().as_secs_f64() / k as f64 * 1e6);
}
