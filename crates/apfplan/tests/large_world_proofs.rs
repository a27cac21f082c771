//! Worlds of more than `GLOBAL_MAX_OBSTACLES` obstacles, where the searches over every pair
//! of obstacles do not run: the disconnection proof over the obstacles nearest the goal (then
//! the start) proves an enclosed goal or start, agrees with the proof over every obstacle
//! where both run, and proves nothing through a gap; the guided and escape planners say
//! `unreachable` for an enclosed goal and stop (before: the tangent graph's complete search,
//! the visibility graph and the full proof ran for minutes and the search's open set grew
//! without bound).

use apfplan::geometry::{Circle, Shape, Vec2};
use apfplan::planner::{plan_in, Preset, Status};
use apfplan::shortest_path::{provably_disconnected, shortest_path, tangent_path, Bound, GLOBAL_MAX_OBSTACLES};
use apfplan::World;

#[path = "../benches/common/xorshift.rs"]
mod xorshift;

/// `n` circles of radius 1–4 at one per 400 unit², none within 60 of `g` (the square's
/// centre) or 8 of (2, 2), and a ring of 60 circles of radius 1.5 at 20 around `g` (touching:
/// closed for a robot of radius 0.5), `gap` of them left out.
fn enclosed(n: usize, gap: usize) -> (World, Vec2, Vec2) {
    let mut u = xorshift::uniform(0x2545_f491_4f6c_dd1d);
    let side = (400.0 * n as f64).sqrt().max(200.0);
    let (s, g) = (Vec2::new(2.0, 2.0), Vec2::new(0.5 * side, 0.5 * side));
    let mut shapes: Vec<Shape> = (0..n)
        .map(|_| Circle { center: Vec2::new(u() * side, u() * side), radius: 1.0 + 3.0 * u() })
        .filter(|c| c.center.distance(g) > 60.0 && c.center.distance(s) > 8.0 + c.radius)
        .map(Shape::Circle)
        .collect();
    for k in gap..60 {
        let a = k as f64 * std::f64::consts::TAU / 60.0;
        shapes.push(Shape::Circle(Circle { center: g + Vec2::new(a.cos(), a.sin()) * 20.0, radius: 1.5 }));
    }
    (World::new(Vec2::new(-5.0, -5.0), Vec2::new(side + 5.0, side + 5.0), false, shapes), s, g)
}

#[test]
fn the_local_proofs_agree_with_the_proof_over_every_obstacle() {
    // Just over the limit: the full proof still runs in a test's time.
    for (gap, enclosed_goal) in [(0, true), (3, false)] {
        let (w, s, g) = enclosed(560, gap);
        assert!(w.obstacles.len() > GLOBAL_MAX_OBSTACLES);
        let full = shortest_path(&w, s, g, 0.5, Bound::Lower).is_none();
        assert_eq!(full, enclosed_goal, "gap {gap}");
        assert_eq!(provably_disconnected(&w, s, g, 0.5), full, "gap {gap}");
        // The start enclosed instead (start and goal swapped).
        assert_eq!(provably_disconnected(&w, g, s, 0.5), full, "gap {gap}, swapped");
    }
}

#[test]
fn an_enclosed_goal_in_a_large_world_is_unreachable_and_the_planners_stop() {
    let (w, s, g) = enclosed(20_000, 0);
    assert!(provably_disconnected(&w, s, g, 0.5));
    let result = plan_in(&w, s, g, 0.5, &Preset::Guided.params(w.diagonal()));
    assert_eq!(result.status, Status::Unreachable);
    // Boundary following round the ring from a start beside it closes its loop: the proof.
    // (The parameters of a 300-unit scene: a preset scales its step with the diagonal.)
    let result = plan_in(&w, g + Vec2::new(26.0, 0.0), g, 0.5, &Preset::ImprovedBoundary.params(300.0));
    assert_eq!(result.status, Status::Unreachable);
    // A gap of three circles: nothing is proven, and the global path from beside the ring
    // goes in.
    let (w, s, g) = enclosed(20_000, 3);
    assert!(!provably_disconnected(&w, s, g, 0.5));
    let path = tangent_path(&w, g + Vec2::new(50.0, 10.0), g, 0.5).expect("a global path through the gap");
    assert_eq!(path.points.last(), Some(&g));
}
