//! The tangent-graph global path ([`apfplan::shortest_path::tangent_path`]) on generated scenes
//! of every family: from the start to the goal, every segment strictly clear for the robot
//! radius (the world's exact segment clearance over every obstacle, not the spatial index the graph uses), never
//! shorter than the optimum's lower bound, its reported length the length of an arc path that
//! its points approximate from outside (so at most the points' length), and found on almost
//! every scene the strictly clear visibility graph solves (not all: where two polygon corners
//! nearly coincide, a bitangent between their circles can pass within the margin of an edge
//! and is refused; the guide stage then plans a little off the obstacles or falls back to the
//! visibility graph).

use apfplan::generate::{generate, Family};
use apfplan::metrics::path_length;
use apfplan::shortest_path::{shortest_path, tangent_path, Bound};
use proptest::prelude::*;

/// `Ok(false)`: no tangent path where the visibility graph has one.
fn check(family: Family, seed: u64, index: u64) -> Result<bool, String> {
    let sc = generate(family, seed, index).map_err(|e| e.to_string())?;
    let name = sc.spec.name.clone().unwrap_or_default();
    let (w, r) = (&sc.world, sc.radius);
    let upper = shortest_path(w, sc.start, sc.goal, r, Bound::Upper);
    let lower = shortest_path(w, sc.start, sc.goal, r, Bound::Lower).map(|p| p.length);
    let Some(tp) = tangent_path(w, sc.start, sc.goal, r) else {
        return Ok(upper.is_none());
    };
    if tp.points.first() != Some(&sc.start) || tp.points.last() != Some(&sc.goal) {
        return Err(format!("{name}: the path does not run from the start to the goal"));
    }
    for s in tp.points.windows(2) {
        let c = w.segment_clearance(s[0], s[1], r, &[]);
        if c.is_nan() || c <= 0.0 {
            return Err(format!("{name}: segment {:?} -> {:?} has clearance {c}", s[0], s[1]));
        }
    }
    let walked = path_length(&tp.points);
    if let Some(lo) = lower {
        if tp.length < lo * (1.0 - 1e-9) || walked < lo * (1.0 - 1e-9) {
            return Err(format!("{name}: length {} (points {walked}) below the lower bound {lo}", tp.length));
        }
    }
    if tp.length > walked * (1.0 + 1e-9) {
        return Err(format!("{name}: reported length {} above its points' length {walked}", tp.length));
    }
    Ok(true)
}

#[test]
fn tangent_paths_on_the_first_scenes_of_every_family() {
    for f in Family::ALL {
        let results: Vec<Result<bool, String>> = (0..20).map(|i| check(f, 1, i)).collect();
        let failures: Vec<&String> = results.iter().filter_map(|r| r.as_ref().err()).collect();
        assert!(failures.is_empty(), "{failures:?}");
        let found = results.iter().filter(|r| matches!(r, Ok(true))).count();
        assert!(found >= 18, "{}: tangent paths on {found} of 20 scenes", f.name());
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 24, failure_persistence: None, ..ProptestConfig::default() })]

    #[test]
    fn tangent_paths_are_clear_and_never_below_the_optimum(seed in 0u64..1_000_000, index in 0u64..1000) {
        for family in Family::ALL {
            if let Err(e) = check(family, seed, index).map(|_| ()) {
                prop_assert!(false, "{}", e);
            }
        }
    }
}

/// A world of `n` obstacles at one per 400 unit² (circles of radius 1–4 and, one in five, a
/// rotated rectangle), seeded.
fn uniform_world(n: usize, seed: u64) -> (apfplan::world::World, f64) {
    use apfplan::geometry::{Circle, Polygon, Shape, Vec2};
    let mut state = seed.wrapping_mul(0x9e37_79b9_7f4a_7c15) | 1;
    let mut u = move || {
        state ^= state << 13;
        state ^= state >> 7;
        state ^= state << 17;
        (state >> 11) as f64 / (1u64 << 53) as f64
    };
    let side = (400.0 * n as f64).sqrt();
    let shapes = (0..n)
        .map(|i| {
            let c = Vec2::new(u() * side, u() * side);
            if i % 5 == 4 {
                Shape::Polygon(Box::new(Polygon::rectangle(c, [2.0 + 6.0 * u(), 1.0 + 3.0 * u()], 360.0 * u())))
            } else {
                Shape::Circle(Circle { center: c, radius: 1.0 + 3.0 * u() })
            }
        })
        .collect();
    (apfplan::world::World::new(Vec2::new(-5.0, -5.0), Vec2::new(side + 5.0, side + 5.0), false, shapes), side)
}

/// The candidates the ring searches of the spatial index find are exactly those of a scan over
/// every circle: the same path, bit for bit, as the same world without its index (whose
/// tests loop over every obstacle) — between corners, along an edge (where the outward
/// sectors never fill and the search stops by the world's extent) and across the middle.
#[test]
fn ring_searched_candidates_give_the_scanned_path() {
    use apfplan::geometry::Vec2;
    for (n, seed) in [(1100, 1), (1100, 2), (2000, 3)] {
        let (world, side) = uniform_world(n, seed);
        assert!(world.spatial_index().is_some_and(|ix| ix.bins_statics()));
        let plain = world.clone().unindexed();
        let trips = [
            (Vec2::new(0.5, 0.5), Vec2::new(side - 0.5, side - 0.5)),
            (Vec2::new(-3.0, 0.3 * side), Vec2::new(-3.0, 0.7 * side)),
            (Vec2::new(0.1 * side, 0.5 * side), Vec2::new(0.9 * side, 0.45 * side)),
            (Vec2::new(side + 3.0, side + 3.0), Vec2::new(0.5 * side, 0.2 * side)),
        ];
        let mut found = 0;
        for (start, goal) in trips {
            for r in [0.3, 1.5] {
                let (a, b) = (tangent_path(&world, start, goal, r), tangent_path(&plain, start, goal, r));
                assert_eq!(a, b, "{n} obstacles (seed {seed}), {start:?} -> {goal:?}, radius {r}");
                found += usize::from(a.is_some());
            }
        }
        assert!(found >= 5, "{n} obstacles (seed {seed}): {found} of 8 paths");
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 16, failure_persistence: None, ..ProptestConfig::default() })]

    #[test]
    fn ring_searched_candidates_give_the_scanned_path_anywhere(seed in 0u64..1_000_000, sx in 0.0f64..1.0, sy in 0.0f64..1.0, gx in 0.0f64..1.0, gy in 0.0f64..1.0, r in 0.1f64..2.0) {
        use apfplan::geometry::Vec2;
        let (world, side) = uniform_world(1100, seed);
        let plain = world.clone().unindexed();
        let (start, goal) = (Vec2::new(sx * side, sy * side), Vec2::new(gx * side, gy * side));
        prop_assert_eq!(tangent_path(&world, start, goal, r), tangent_path(&plain, start, goal, r));
    }
}
