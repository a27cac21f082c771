//! callgrind helper: the swept test of one step among 100 spread static hexagons, N times.
use apfplan::geometry::{Shape, Vec2};
use apfplan::world::PoseCache;
use apfplan::World;

#[path = "../benches/common/step_scene.rs"]
mod step_scene;
use step_scene::ngon;

fn main() {
    let n: usize = std::env::args().nth(1).unwrap().parse().unwrap();
    let m = 100usize;
    let k = (m as f64).sqrt().ceil() as usize;
    let obstacles: Vec<Shape> =
        (0..m).map(|i| ngon(Vec2::new(10.0 + (i % k) as f64 * 430.0 / k as f64, 10.0 + (i / k) as f64 * 340.0 / k as f64), 1.0, 6)).collect();
    let world = World::new(Vec2::new(0.0, 0.0), Vec2::new(450.0, 360.0), false, obstacles);
    let mut poses = PoseCache::at(&world, 0.0);
    let near = std::env::args().nth(2).is_some();
    let (p, next) = if near { (Vec2::new(182.0, 114.5), Vec2::new(183.3, 115.8)) } else { (Vec2::new(200.0, 120.0), Vec2::new(201.3, 121.3)) };
    let c = world.clearance(p, 0.0).0;
    let mut hits = 0;
    for _ in 0..n {
        if world.swept_contact_during(std::hint::black_box(p), next, 0.0, c, &mut poses, 3.0, 0.05).is_some() {
            hits += 1;
        }
    }
    println!("{hits}");
}
