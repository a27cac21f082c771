//! Memory of a built world of shapes (issue 12's target: ≤ 100 bytes per circle and per
//! polygon edge): heap bytes counted by a counting allocator (exact, unlike the resident set)
//! for a world of N circles, of N rectangles and of N 12-gons, each with its spatial index.
//! `cargo run --release -p apfplan --example world_memory -- 1000000`

use apfplan::geometry::{Circle, Polygon, Shape, Vec2};
use apfplan::World;

#[path = "common/counting_alloc.rs"]
mod counting_alloc;
use counting_alloc::live;

/// Uniform numbers in [0, 1) (a hash of the index, used before, put the circles on a few
/// hundred lines: y − x mod 1 took ~850 values).
#[path = "../benches/common/xorshift.rs"]
mod xorshift;

fn measure(label: &str, n: usize, edges_per: usize, make: impl Fn(Vec2, f64) -> Shape) {
    let side = (400.0 * n as f64).sqrt();
    let before = live();
    let mut u = xorshift::uniform(12);
    let obstacles: Vec<Shape> = (0..n).map(|_| make(Vec2::new(u() * side, u() * side), 1.0 + 3.0 * u())).collect();
    let world = World::new(Vec2::ZERO, Vec2::new(side, side), false, obstacles);
    let shapes = live() - before;
    let built = world.spatial_index().is_some();
    let total = live() - before;
    let edges = (n * edges_per) as f64;
    println!(
        "{label}: {n} obstacles, {} edges: shapes {:.1} B/edge, index {:.1} B/edge ({}), total {:.1} B/edge (size_of Shape {} B)",
        n * edges_per,
        shapes as f64 / edges,
        (total - shapes) as f64 / edges,
        if built { "built" } else { "none" },
        total as f64 / edges,
        std::mem::size_of::<Shape>()
    );
}

fn main() {
    let n: usize = std::env::args().nth(1).and_then(|a| a.parse().ok()).unwrap_or(1_000_000);
    measure("circles", n, 1, |c, r| Shape::Circle(Circle { center: c, radius: r }));
    measure("rectangles", n, 4, |c, r| Shape::Polygon(Box::new(Polygon::rectangle(c, [r, 2.0 * r], 30.0))));
    measure("12-gons", n / 4, 12, |c, r| {
        Shape::Polygon(Box::new(Polygon::new((0..12).map(|j| c + Vec2::new(r, 0.0).rotated(j as f64 * std::f64::consts::TAU / 12.0)).collect())))
    });
}
