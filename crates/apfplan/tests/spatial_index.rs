//! The spatial index changes no result: on random worlds (circles, rotated rectangles,
//! polygons, long walls; uniform and clustered; static and with moving obstacles) every
//! indexed query equals the plain loop over every obstacle bit for bit — the field
//! (potential, gradient, clearance, nearest), the clearance, the nearest boundary, the swept
//! disc's clearance and the swept test.

use apfplan::field::*;
use apfplan::geometry::{Circle, Polygon, Shape, Vec2};
use apfplan::world::{ObstacleMotion, Path, PoseCache, MIN_INDEXED};
use apfplan::World;
use proptest::prelude::*;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

fn v(x: f64, y: f64) -> Vec2 {
    Vec2::new(x, y)
}

/// A random world of `n` obstacles in [0, 500]², clustered or uniform; `moving` of them move.
fn random_world(seed: u64, n: usize, clustered: bool, moving: usize, walls: bool) -> World {
    random_world_of(seed, n, clustered, moving, walls, false)
}

/// [`random_world`] with half of its shapes circles, or (`mostly_circles`) 70 % (then the
/// spatial index keeps the circles beside its entries, and the field reads them there).
fn random_world_of(seed: u64, n: usize, clustered: bool, moving: usize, walls: bool, mostly_circles: bool) -> World {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let centres: Vec<Vec2> = (0..4).map(|_| v(rng.random_range(50.0..450.0), rng.random_range(50.0..450.0))).collect();
    let mut obstacles = Vec::with_capacity(n);
    for _ in 0..n {
        let c = if clustered {
            let k = centres[rng.random_range(0..centres.len())];
            k + v(rng.random_range(-40.0..40.0), rng.random_range(-40.0..40.0))
        } else {
            v(rng.random_range(0.0..500.0), rng.random_range(0.0..500.0))
        };
        let kind = match rng.random_range(0..10) {
            5 | 6 if mostly_circles => 0,
            k => k,
        };
        let shape = match kind {
            0..=4 => Shape::Circle(Circle { center: c, radius: rng.random_range(0.1..5.0) }),
            5 | 6 => Shape::Polygon(Box::new(Polygon::rectangle(c, [rng.random_range(0.2..12.0), rng.random_range(0.2..12.0)], rng.random_range(0.0..180.0)))),
            7 => {
                // A long wall, now and then one spanning the world (the index's large list).
                let len = if rng.random_range(0..6) == 0 { 480.0 } else { rng.random_range(20.0..120.0) };
                Shape::Polygon(Box::new(Polygon::rectangle(c, [len, 1.0], [0.0, 90.0, 30.0][rng.random_range(0..3)])))
            }
            _ => {
                let k = rng.random_range(3..9);
                let (r, a0) = (rng.random_range(0.5..8.0), rng.random_range(0.0..6.3));
                Shape::Polygon(Box::new(Polygon::new(
                    (0..k).map(|j| c + Vec2::new(r, 0.0).rotated(a0 + j as f64 * std::f64::consts::TAU / k as f64)).collect(),
                )))
            }
        };
        obstacles.push(shape);
    }
    let mut w = World::new(v(-50.0, -50.0), v(550.0, 550.0), walls, obstacles);
    if moving > 0 {
        let mut motions = vec![None; n];
        for _ in 0..moving {
            let i = rng.random_range(0..n);
            let shape = &w.obstacles[i];
            let pivot = match shape {
                Shape::Circle(c) => c.center,
                Shape::Polygon(p) => p.vertex_centroid(),
            };
            let extent = pivot.distance(shape.bound_center()) + shape.bound_radius();
            let path = match rng.random_range(0..3) {
                0 => Path::Linear { velocity: v(rng.random_range(-3.0..3.0), rng.random_range(-3.0..3.0)), bounce: true },
                1 => Path::Orbit { center: pivot + v(rng.random_range(-9.0..9.0), rng.random_range(-9.0..9.0)), angular_speed: rng.random_range(-0.5..0.5) },
                _ => Path::waypoints(vec![pivot, pivot + v(10.0, 3.0), pivot + v(4.0, 12.0)], rng.random_range(0.1..3.0), false),
            };
            let spin = if rng.random_range(0..3) == 0 { rng.random_range(-0.3..0.3) } else { 0.0 };
            motions[i] = Some(ObstacleMotion::new(path, spin, pivot, extent, v(-1e3, -1e3), v(1e3, 1e3)));
        }
        w.motions = motions;
    }
    w
}

fn params(influence: f64, velocity_gain: f64, khatib: bool) -> FieldParams {
    FieldParams {
        attractive: AttractiveParams { kind: AttractiveKind::Quadratic, gain: 1.0 },
        repulsive: RepulsiveParams { kind: if khatib { RepulsiveKind::Khatib } else { RepulsiveKind::Paper }, gain: 300.0, influence, velocity_gain },
        goal_factor: GoalFactor::Exponential { scale: 20.0 },
    }
}

fn bits(s: &FieldSample) -> (u64, u64, u64, u64, Option<usize>) {
    (s.potential.to_bits(), s.gradient.x.to_bits(), s.gradient.y.to_bits(), s.clearance.to_bits(), s.nearest)
}

/// Query points: anywhere around the world, far outside now and then, or on an obstacle.
fn points(w: &World, seed: u64, n: usize) -> Vec<Vec2> {
    let mut rng = ChaCha8Rng::seed_from_u64(seed ^ 0x5eed);
    (0..n)
        .map(|k| match k % 8 {
            0 => v(rng.random_range(-3000.0..3000.0), rng.random_range(-3000.0..3000.0)),
            1 => w.obstacles[rng.random_range(0..w.obstacles.len())].bound_center(),
            _ => v(rng.random_range(-80.0..580.0), rng.random_range(-80.0..580.0)),
        })
        .collect()
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(48))]

    #[test]
    fn indexed_queries_equal_the_plain_loops(
        seed in any::<u64>(), n in MIN_INDEXED..400usize, clustered in any::<bool>(), walls in any::<bool>(),
        influence in prop_oneof![0.5f64..5.0, 5.0f64..40.0, Just(400.0)], khatib in any::<bool>(), radius in 0.0f64..2.0,
        mostly_circles in any::<bool>(),
    ) {
        let w = random_world_of(seed, n, clustered, 0, walls, mostly_circles);
        prop_assert!(w.spatial_index().is_some());
        let plain = w.clone().unindexed();
        prop_assert!(plain.spatial_index().is_none());
        let fp = params(influence, 0.0, khatib);
        let goal = v(480.0, 470.0);
        // The least clearance along a walk (Lipschitz skips) is the plain minimum's number.
        let pts = points(&w, seed, 60);
        let walk: Vec<Vec2> = pts.windows(2).take(8).flat_map(|s| (0..400).map(move |k| s[0] + (s[1] - s[0]) * (k as f64 / 400.0))).collect();
        let plain_least = walk.iter().map(|&q| plain.reported_clearance(q, radius)).fold(f64::INFINITY, f64::min);
        prop_assert_eq!(w.least_reported_clearance(&walk, radius).to_bits(), plain_least.to_bits());
        prop_assert_eq!(plain.least_reported_clearance(&walk, radius).to_bits(), plain_least.to_bits());
        for p in pts {
            let (a, b) = (evaluate_field(&fp, &w, radius, goal, p, &FieldTerms::NONE), evaluate_field(&fp, &plain, radius, goal, p, &FieldTerms::NONE));
            prop_assert_eq!(bits(&a), bits(&b), "field at {:?}", p);
            prop_assert_eq!(w.clearance(p, radius), plain.clearance(p, radius));
            prop_assert_eq!(w.nearest_boundary(p, radius, &[]), plain.nearest_boundary(p, radius, &[]));
            prop_assert_eq!(w.reported_clearance(p, radius).to_bits(), plain.reported_clearance(p, radius).to_bits());
            let q = p + Vec2::new(3.0, -1.5).rotated(p.x);
            prop_assert_eq!(w.segment_clearance(p, q, radius, &[]).to_bits(), plain.segment_clearance(p, q, radius, &[]).to_bits());
            // The early-exit test agrees with the clearance, indexed or not, short or long.
            let far = p + Vec2::new(37.0, 21.0).rotated(p.y);
            for end in [q, far] {
                let clear = plain.segment_clearance(p, end, radius, &[]) > 0.0;
                prop_assert_eq!(w.segment_is_clear(p, end, radius), clear, "segment {:?} -> {:?}", p, end);
                prop_assert_eq!(plain.segment_is_clear(p, end, radius), clear, "segment {:?} -> {:?}", p, end);
            }
            prop_assert_eq!(w.swept_contact(p, q, radius), plain.swept_contact(p, q, radius));
            let c = w.clearance(p, radius).0;
            let mut pc = PoseCache::at(&w, 0.0);
            prop_assert_eq!(
                w.swept_contact_during(p, q, radius, c, &mut pc, 0.0, 1.0),
                plain.swept_contact_during(p, q, radius, c, &mut PoseCache::at(&plain, 0.0), 0.0, 1.0)
            );
        }
    }

    #[test]
    fn indexed_queries_equal_the_plain_loops_among_moving_obstacles(
        seed in any::<u64>(), n in MIN_INDEXED + 20..300usize, clustered in any::<bool>(), walls in any::<bool>(),
        moving in 1usize..20, influence in 1.0f64..30.0, kappa in prop_oneof![Just(0.0f64), 0.1f64..2.0], t in 0.0f64..40.0,
        mostly_circles in any::<bool>(),
    ) {
        let w = random_world_of(seed, n, clustered, moving, walls, mostly_circles);
        prop_assert!(w.is_dynamic() && w.spatial_index().is_some());
        let plain = w.clone().unindexed();
        let fp = params(influence, kappa, false);
        let goal = v(480.0, 470.0);
        let mut poses = Vec::new();
        w.poses_at(t, &mut poses);
        for p in points(&w, seed, 40) {
            let a = evaluate_field_at(&fp, &w, &mut PoseCache::at(&w, t), t, 0.5, goal, p, &FieldTerms::NONE);
            let b = evaluate_field_at(&fp, &plain, &mut PoseCache::at(&plain, t), t, 0.5, goal, p, &FieldTerms::NONE);
            prop_assert_eq!(bits(&a), bits(&b), "field at {:?}", p);
            prop_assert_eq!(w.clearance_posed(p, 0.5, &poses), plain.clearance_posed(p, 0.5, &poses));
            prop_assert_eq!(w.nearest_boundary(p, 0.5, &poses), plain.nearest_boundary(p, 0.5, &poses));
            let q = p + Vec2::new(2.0, 1.0).rotated(p.y);
            prop_assert_eq!(w.segment_clearance(p, q, 0.5, &poses).to_bits(), plain.segment_clearance(p, q, 0.5, &poses).to_bits());
            let c = w.clearance_posed(p, 0.5, &poses).0;
            for c in [c, f64::NEG_INFINITY] {
                prop_assert_eq!(
                    w.swept_contact_during(p, q, 0.5, c, &mut PoseCache::at(&w, t), t, 1.0),
                    plain.swept_contact_during(p, q, 0.5, c, &mut PoseCache::at(&plain, t), t, 1.0)
                );
            }
        }
    }
}

/// A world below the threshold keeps the plain loop; a world changed after its index was
/// built is queried without it (and still answers exactly).
#[test]
fn small_and_changed_worlds_are_not_indexed() {
    let small = random_world(1, MIN_INDEXED - 1, false, 0, false);
    assert!(small.spatial_index().is_none());
    let mut w = random_world(2, 100, true, 0, false);
    assert!(w.spatial_index().is_some());
    w.obstacles.push(Shape::Circle(Circle { center: v(250.0, 250.0), radius: 1.0 }));
    assert!(w.spatial_index().is_none());
    assert_eq!(w.clearance(v(250.0, 252.0), 0.0), (1.0, Some(100)));
}

/// The grid's box candidates hold every static obstacle whose box meets the query box: the
/// set an R*-tree (`rstar`, bulk-loaded from the boxes) returns, itself checked against the
/// loop over every box; the grid may return more. Uniform and clustered worlds, boxes of the
/// field's size and larger, some reaching outside the grid.
#[test]
fn box_candidates_hold_the_r_tree_set() {
    use apfplan::world::Candidates;
    use rstar::primitives::{GeomWithData, Rectangle};
    use rstar::{RTree, AABB};
    for (seed, clustered) in [(3, false), (4, true), (5, true)] {
        let w = random_world(seed, 600, clustered, 0, false);
        let ix = w.spatial_index().expect("indexed");
        let boxes: Vec<(Vec2, Vec2)> = w.obstacles.iter().map(|s| s.aabb()).collect();
        let tree = RTree::bulk_load(
            boxes.iter().enumerate().map(|(i, (a, b))| GeomWithData::new(Rectangle::from_corners([a.x, a.y], [b.x, b.y]), i as u32)).collect(),
        );
        let mut cands = Candidates::default();
        let mut rng = ChaCha8Rng::seed_from_u64(seed);
        for p in points(&w, seed, 400) {
            let h = [10.5, 10.5, rng.random_range(0.0..60.0)][rng.random_range(0..3)];
            let (lo, hi) = (p - v(h, h), p + v(h, h));
            let mut rt: Vec<u32> = tree.locate_in_envelope_intersecting(AABB::from_corners([lo.x, lo.y], [hi.x, hi.y])).map(|g| g.data).collect();
            rt.sort_unstable();
            let truth: Vec<u32> = (0..boxes.len() as u32)
                .filter(|&i| {
                    let (a, b) = boxes[i as usize];
                    a.x <= hi.x && b.x >= lo.x && a.y <= hi.y && b.y >= lo.y
                })
                .collect();
            assert_eq!(rt, truth, "the R-tree at {p:?}, half-size {h}");
            if let Some(grid) = ix.box_candidates(lo, hi, &mut cands) {
                assert!(rt.iter().all(|i| grid.binary_search(i).is_ok()), "a grid candidate missing at {p:?}, half-size {h}");
            }
        }
    }
}

/// The batch evaluation (the bindings' `field`; it prefetches the cells and obstacles of the
/// points ahead in a world of at least `BATCH_PREFETCH_MIN` obstacles) gives every point's
/// sample bit for bit, in order: a world above the threshold (static, then with moving
/// obstacles at a time t) and one below it, with and without walls, the escapes' terms on.
#[test]
fn the_batch_field_is_the_field_point_by_point() {
    let terms = FieldTerms::with_target(VirtualTarget { point: v(300.0, 120.0), gain: 2.0 });
    for (n, moving, walls, t, mostly_circles) in [
        (BATCH_PREFETCH_MIN + 100, 0, false, 0.0, true),
        (BATCH_PREFETCH_MIN + 50, 0, false, 0.0, false),
        (2000, 0, false, 0.0, false),
        (BATCH_PREFETCH_MIN + 7, 40, true, 3.5, true),
        (300, 5, true, 1.0, false),
    ] {
        let w = random_world_of(n as u64, n, false, moving, walls, mostly_circles);
        let fp = params(12.0, 0.0, false);
        let goal = v(480.0, 470.0);
        let pts = points(&w, 7, 3000);
        let mut got = Vec::new();
        evaluate_field_batch(&fp, &w, &mut PoseCache::at(&w, t), t, 0.5, goal, &pts, &terms, |k, s| got.push((k, bits(&s))));
        let want: Vec<_> =
            pts.iter().enumerate().map(|(k, &p)| (k, bits(&evaluate_field_at(&fp, &w, &mut PoseCache::at(&w, t), t, 0.5, goal, p, &terms)))).collect();
        assert_eq!(got, want, "{n} obstacles, {moving} moving");
        // The prefetch stages never panic, the obstacles listed for a box (no ring) hold every
        // binned candidate of the box whose shape the grid does not keep beside its entry, and a
        // kept circle (when the world is mostly circles) is its obstacle's: boxes inside, across
        // and far outside the grid, inverted, not finite.
        if let Some(ix) = w.spatial_index().filter(|ix| ix.bins_statics()) {
            let mut c = apfplan::world::Candidates::<u64>::default();
            let mut kept_circles = 0;
            for &p in pts.iter().take(300) {
                for (lo, hi) in [(p - v(12.5, 12.5), p + v(12.5, 12.5)), (p, p - v(1.0, 1.0)), (v(f64::NAN, 0.0), p), (v(-1e300, -1e300), v(1e300, 1e300))] {
                    ix.prefetch_rows(lo, hi, 1);
                    ix.prefetch_lists(lo, hi, 1);
                    let mut listed = Vec::new();
                    ix.listed(lo, hi, 0, |i| listed.push(i));
                    if let (Some(cands), true) = (ix.box_listed(lo, hi, &mut c), lo.x <= hi.x && lo.y <= hi.y && (hi - lo).norm() < 100.0) {
                        // A kept circle is the obstacle's own, bit for bit.
                        for &e in cands {
                            if let Some(circle) = ix.item_circle(apfplan::world::candidate_entry(e)) {
                                assert_eq!(Shape::Circle(circle), w.obstacles[(e >> 32) as usize], "{n} obstacles: entry {e:#x}'s circle");
                                kept_circles += 1;
                            }
                        }
                        let unkept: Vec<u32> =
                            cands.iter().filter(|&&e| ix.item_circle(apfplan::world::candidate_entry(e)).is_none()).map(|&e| (e >> 32) as u32).collect();
                        let large: Vec<u32> = unkept.into_iter().filter(|i| !listed.contains(i)).collect();
                        // What is not listed is a large obstacle (in no cell): a candidate of every box.
                        let mut far = apfplan::world::Candidates::default();
                        let elsewhere = ix.box_candidates(v(-40.0, -40.0), v(-39.0, -39.0), &mut far).unwrap_or(&[]);
                        assert!(large.iter().all(|i| elsewhere.contains(i)), "{n} obstacles: {large:?} neither listed nor large");
                    }
                }
            }
            // Kept when at least half of the static obstacles are circles.
            let statics = (0..n).filter(|&i| w.motion(i).is_none());
            let (circles, total) = statics.fold((0, 0), |(c, t), i| (c + matches!(w.obstacles[i], Shape::Circle(_)) as usize, t + 1));
            assert_eq!(ix.keeps_circles(), 2 * circles >= total, "{n} obstacles, {circles} of {total} static ones circles");
            assert!(ix.keeps_circles() || !mostly_circles, "{n} obstacles, {circles} of {total} static ones circles");
            assert_eq!(kept_circles > 0, ix.keeps_circles(), "{n} obstacles: circles kept {kept_circles} times");
        }
    }
}
