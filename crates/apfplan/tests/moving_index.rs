//! The moving obstacles binned for a window of time (`world/moving_index.rs`): every window
//! box holds its obstacle at every time of the window (against dense sampling), and the field
//! and the swept test give what the plain loop over every moving obstacle gives (the pose
//! cache's `unbinned` oracle), on worlds of every motion kind, with time stepping forward,
//! jumping back and far ahead.

use apfplan::field::{evaluate_field_at, FieldTerms};
use apfplan::geometry::{Circle, Polygon, Shape, Vec2};
use apfplan::planner::Preset;
use apfplan::world::{Candidates, MovingIndex, ObstacleMotion, Path, PoseCache, World, MIN_MOVING_INDEXED};
use proptest::prelude::*;

#[path = "../benches/common/xorshift.rs"]
mod xorshift;

fn v(x: f64, y: f64) -> Vec2 {
    Vec2::new(x, y)
}

/// A world of `n` obstacles (circles and triangles, 0.5–2 across) in 200 × 200, every one
/// moving; the motion kind of obstacle k is `kinds[k % kinds.len()]`: 0 linear bouncing, 1
/// orbit, 2 waypoints, 3 a trajectory held at its ends, 4 a trajectory absent outside its
/// samples, 5 linear and spinning.
fn world(n: usize, kinds: &[u8], seed: u64) -> World {
    let mut u = xorshift::uniform(seed | 1);
    let mut shapes = Vec::new();
    let mut motions = Vec::new();
    for k in 0..n {
        let c = v(5.0 + 190.0 * u(), 5.0 + 190.0 * u());
        let r = 0.5 + 1.5 * u();
        let shape = if k % 3 == 0 {
            Shape::Polygon(Box::new(Polygon::new(vec![c + v(-r, -r), c + v(r, -r * 0.5), c + v(0.0, r)])))
        } else {
            Shape::Circle(Circle { center: c, radius: r })
        };
        let (pivot, extent) = (shape.bound_center(), shape.bound_radius());
        let dir = v(u() - 0.5, u() - 0.5) * (2.0 * u());
        let (path, spin) = match kinds[k % kinds.len()] {
            0 => (Path::Linear { velocity: dir, bounce: true }, 0.0),
            1 => (Path::Orbit { center: pivot + v(3.0 * u(), 3.0 * u()), angular_speed: 4.0 * (u() - 0.5) }, 0.0),
            2 => (Path::waypoints(vec![pivot, pivot + v(20.0 * u(), 0.0), pivot + v(10.0, 15.0 * u())], 0.5 + u(), k % 2 == 0), 0.0),
            3 | 4 => {
                let times = vec![1.0 + u(), 4.0 + u(), 8.0 + u()];
                let points = vec![pivot, pivot + v(10.0 * u(), -10.0 * u()), pivot + v(-5.0, 5.0)];
                (Path::Trajectory { times, points, hold: kinds[k % kinds.len()] == 3 }, 0.0)
            }
            _ => (Path::Linear { velocity: dir, bounce: true }, 1.5 * (u() - 0.5)),
        };
        motions.push(Some(ObstacleMotion::new(path, spin, pivot, extent, v(1.0, 1.0), v(199.0, 199.0))));
        shapes.push(shape);
    }
    let mut w = World::new(v(0.0, 0.0), v(200.0, 200.0), false, shapes);
    w.motions = motions;
    w
}

/// The times of a walk: forward by `dt`, with a jump back and one far ahead.
fn times(steps: usize, dt: f64) -> Vec<f64> {
    (0..steps)
        .map(|k| match k {
            k if k == steps / 3 => 0.5,
            k if k == 2 * steps / 3 => 500.0,
            k => k as f64 * dt,
        })
        .collect()
}

fn close(a: f64, b: f64) -> bool {
    a == b || (a - b).abs() <= 1e-9 * a.abs().max(b.abs()).max(1.0)
}

#[test]
fn a_window_box_holds_its_obstacle_at_every_time_of_the_window() {
    for kinds in [&[0u8][..], &[1], &[2], &[3], &[4], &[5], &[0, 1, 2, 3, 4, 5]] {
        let w = world(MIN_MOVING_INDEXED * 2, kinds, 7);
        let moving: Vec<u32> = (0..w.obstacles.len() as u32).collect();
        for t0 in [0.0, 2.5, 37.0] {
            let ix = MovingIndex::build(&w, &moving, t0);
            let mut seen = 0;
            // Dense times across the window (it covers at least [t0, t0 + a little]).
            for j in 0..400 {
                let t = t0 + j as f64 * 0.05;
                if !ix.covers(t, t) {
                    break;
                }
                seen += 1;
                let present = w.present_at(t);
                for (i, shape) in w.shapes_at(t).iter().enumerate() {
                    if !present[i] {
                        continue;
                    }
                    let (lo, hi) = shape.aabb();
                    let mut c = Candidates::default();
                    let found = ix.box_candidates(lo, hi, &mut c).is_none_or(|s| s.contains(&(i as u32)));
                    assert!(found, "kinds {kinds:?}: obstacle {i} at t = {t} outside its window box (window from {t0})");
                }
            }
            assert!(seen > 0, "the window built at {t0} does not cover it");
        }
    }
}

/// The windows of a few moving obstacles listed after many static ones (their indices sparse
/// among the world's: each entry's box found by a search of the sorted indices, not a table
/// the size of the world) give the plain loop's field, the nearest moving one included.
#[test]
fn the_field_among_moving_obstacles_after_many_static_ones_is_the_plain_loops() {
    let movers = world(100, &[0, 5], 8);
    let mut u = xorshift::uniform(21);
    let mut shapes: Vec<Shape> = (0..3000).map(|_| Shape::Circle(Circle { center: v(400.0 + 190.0 * u(), 190.0 * u()), radius: 0.2 + u() })).collect();
    let mut motions = vec![None; shapes.len()];
    shapes.extend(movers.obstacles.iter().cloned());
    motions.extend(movers.motions.iter().cloned());
    let mut w = World::new(v(0.0, 0.0), v(600.0, 200.0), false, shapes);
    w.motions = motions;
    let (binned, _) = field_walk_is_the_plain_loops(&w, Some(1.5), "3000 static first", |a, what| {
        assert!(a.nearest.is_some_and(|i| i >= 3000), "{what}: the nearest is a moving one here");
    });
    assert!(binned.0 >= 2, "{binned:?} windows");
}

/// The field along a 300-step walk through `w` (the `paper` preset, its influence or
/// `influence`; time forward with a jump back and one far ahead) through the binned pose cache
/// and the plain loop: the same to rounding (`check(binned sample, what)` too); the binned and
/// the plain caches' `windows()`.
fn field_walk_is_the_plain_loops(
    w: &World,
    influence: Option<f64>,
    label: &str,
    check: impl Fn(&apfplan::field::FieldSample, &str),
) -> ((u32, u32), (u32, u32)) {
    let mut params = Preset::Paper.params(w.diagonal()).field;
    if let Some(d) = influence {
        params.repulsive.influence = d;
    }
    let goal = v(190.0, 190.0);
    let (mut binned, mut plain) = (PoseCache::at(w, 0.0), PoseCache::at(w, 0.0).unbinned());
    for (k, &t) in times(300, 0.2).iter().enumerate() {
        let p = v(10.0 + 0.6 * k as f64 % 180.0, 10.0 + 0.45 * k as f64 % 180.0);
        let a = evaluate_field_at(&params, w, &mut binned, t, 0.5, goal, p, &FieldTerms::NONE);
        let b = evaluate_field_at(&params, w, &mut plain, t, 0.5, goal, p, &FieldTerms::NONE);
        let what = format!("{label}, step {k}, t = {t}, p = {p:?}: {a:?} vs {b:?}");
        assert!(close(a.potential, b.potential), "{what}");
        assert!(close(a.gradient.x, b.gradient.x) && close(a.gradient.y, b.gradient.y), "{what}");
        assert!(close(a.clearance, b.clearance), "{what}");
        assert!(a.nearest == b.nearest || close(a.clearance, b.clearance), "{what}");
        check(&a, &what);
    }
    (binned.windows(), plain.windows())
}

#[test]
fn the_field_among_binned_moving_obstacles_is_the_plain_loops() {
    // The preset's influence, and a short one: nothing within it at most points, so the
    // clearance comes from the outward search of the binned moving obstacles.
    for (kinds, seed, influence) in [
        (&[0u8, 1, 2, 3, 4, 5][..], 3u64, None),
        (&[0], 11, None),
        (&[1, 5], 5, None),
        (&[3, 4], 9, None),
        (&[0, 1, 2, 3, 4, 5], 3, Some(1.5)),
        (&[0, 5], 6, Some(1.0)),
    ] {
        let w = world(150, kinds, seed);
        let ((windows, queries), plain) = field_walk_is_the_plain_loops(&w, influence, &format!("kinds {kinds:?}"), |_, _| {});
        // Linear motions need a window every few dozen steps (and one after each jump); a
        // world of supported motions alone (orbits, waypoints, trajectories) needs one.
        let linear = kinds.iter().any(|&k| k == 0 || k == 5);
        assert!(
            queries >= 250 && windows * 10 < queries && (windows >= 2 || !linear) && windows >= 1,
            "kinds {kinds:?}: {windows} windows for {queries} queries"
        );
        assert_eq!(plain, (0, 0));
    }
}

/// The neighbour list: in a sparse world it answers with its first reach, in a world ten
/// times denser its reach halves until it lists at most 128 (or meets no crowd), and the field
/// and the swept test equal the plain loop's either way.
#[test]
fn the_neighbour_list_answers_as_the_plain_loop_and_shrinks_in_a_crowd() {
    // (obstacles, influence, whether the reach must shrink: Some(false) never, None either way).
    for (n, influence, crowded) in [(150usize, 2.0, Some(false)), (150, 6.0, None), (2000, 4.0, Some(true)), (2000, 1.0, None)] {
        let w = world(n, &[0, 1, 5], 7);
        let mut params = Preset::Paper.params(w.diagonal()).field;
        params.repulsive.influence = influence;
        let goal = v(190.0, 190.0);
        let (mut binned, mut plain) = (PoseCache::at(&w, 0.0), PoseCache::at(&w, 0.0).unbinned());
        let mut reaches = Vec::new();
        for k in 0..400 {
            let t = k as f64 * 0.1;
            let p = v(10.0 + 0.45 * k as f64, 12.0 + 0.4 * k as f64);
            let a = evaluate_field_at(&params, &w, &mut binned, t, 0.5, goal, p, &FieldTerms::NONE);
            let b = evaluate_field_at(&params, &w, &mut plain, t, 0.5, goal, p, &FieldTerms::NONE);
            let what = format!("n {n}, influence {influence}, step {k}: {a:?} vs {b:?}");
            assert!(close(a.potential, b.potential) && close(a.clearance, b.clearance), "{what}");
            assert!(close(a.gradient.x, b.gradient.x) && close(a.gradient.y, b.gradient.y), "{what}");
            let q = p + v(0.45, 0.4);
            match (w.swept_contact_during(p, q, 0.5, 0.0, &mut binned, t, 0.1), w.swept_contact_during(p, q, 0.5, 0.0, &mut plain, t, 0.1)) {
                (None, None) => {}
                (Some(x), Some(y)) => assert!(x.contact == y.contact && close(x.time, y.time) && close(x.clearance, y.clearance), "{what}: {x:?} vs {y:?}"),
                (x, y) => panic!("{what}: {x:?} vs {y:?}"),
            }
            reaches.extend(binned.near_list());
        }
        assert!(reaches.len() > 300, "n {n}, influence {influence}: the list answered {} of 400 steps", reaches.len());
        let least = reaches.iter().map(|r| r.0).fold(f64::INFINITY, f64::min);
        assert!(
            reaches.iter().all(|&(r, len)| len <= 128 || r <= 0.125),
            "n {n}: a list longer than 128 at reach above 1/8: {:?}",
            reaches.iter().find(|&&(r, len)| len > 128 && r > 0.125)
        );
        match crowded {
            Some(true) => assert!(least < 2.0, "n {n}, influence {influence}: the reach never shrank"),
            Some(false) => assert_eq!(least, 2.0, "n {n}, influence {influence}: the reach shrank in a sparse world"),
            None => {}
        }
    }
}

#[test]
fn the_swept_test_among_binned_moving_obstacles_is_the_plain_loops() {
    for (kinds, seed) in [(&[0u8, 1, 2, 3, 4, 5][..], 4u64), (&[0, 5], 8)] {
        let w = world(200, kinds, seed);
        let (mut binned, mut plain) = (PoseCache::at(&w, 0.0), PoseCache::at(&w, 0.0).unbinned());
        let (mut hits, dt) = (0, 0.2);
        for (k, &t) in times(600, dt).iter().enumerate() {
            let a = v(5.0 + (k as f64 * 0.7) % 190.0, 5.0 + (k as f64 * 1.3) % 190.0);
            let b = a + v(1.5, 0.8);
            let x = w.swept_contact_during(a, b, 0.6, 0.0, &mut binned, t, dt);
            let y = w.swept_contact_during(a, b, 0.6, 0.0, &mut plain, t, dt);
            match (x, y) {
                (None, None) => {}
                (Some(x), Some(y)) => {
                    hits += 1;
                    assert_eq!(x.contact, y.contact, "step {k}, t = {t}");
                    assert!(close(x.time, y.time) && close(x.clearance, y.clearance), "step {k}, t = {t}: {x:?} vs {y:?}");
                }
                (x, y) => panic!("kinds {kinds:?}, step {k}, t = {t}: {x:?} vs {y:?}"),
            }
        }
        assert!(hits > 10, "the walk should hit something now and then ({hits})");
        let (windows, queries) = binned.windows();
        assert!(windows >= 2 && windows * 10 < queries, "kinds {kinds:?}: {windows} windows for {queries} queries");
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(24))]

    /// Random worlds, points and times: the field and its clearance as the plain loop's.
    #[test]
    fn binned_and_plain_fields_agree(seed in 1u64..u64::MAX, kind in 0u8..6, n in MIN_MOVING_INDEXED..200, influence in prop::sample::select(vec![1.0, 4.0, 30.0]), pts in prop::collection::vec((0.0..200.0f64, 0.0..200.0f64, 0.0..30.0f64), 1..40)) {
        let w = world(n, &[kind, (kind + 1) % 6], seed);
        let mut params = Preset::Paper.params(w.diagonal()).field;
        params.repulsive.influence = influence;
        let (mut binned, mut plain) = (PoseCache::at(&w, 0.0), PoseCache::at(&w, 0.0).unbinned());
        for (x, y, t) in pts {
            let p = v(x, y);
            let a = evaluate_field_at(&params, &w, &mut binned, t, 0.3, v(100.0, 100.0), p, &FieldTerms::NONE);
            let b = evaluate_field_at(&params, &w, &mut plain, t, 0.3, v(100.0, 100.0), p, &FieldTerms::NONE);
            prop_assert!(close(a.potential, b.potential) && close(a.clearance, b.clearance), "{:?} vs {:?}", a, b);
            prop_assert!(close(a.gradient.x, b.gradient.x) && close(a.gradient.y, b.gradient.y), "{:?} vs {:?}", a, b);
        }
    }
}

/// The windows lie on a lattice of times and the world keeps those built: the same time, or
/// another time of the same window, gives the window already built; a clone starts without
/// them (a clone whose motions are replaced bins its own); the field over a walk is the same
/// with the kept windows, with fresh ones (a new world) and unbinned.
#[test]
fn a_world_keeps_its_windows_and_its_clones_do_not_share_them() {
    let w = world(MIN_MOVING_INDEXED * 2, &[0], 3);
    let moving: Vec<u32> = (0..w.obstacles.len() as u32).collect();
    let a = MovingIndex::build(&w, &moving, 1.0);
    assert!(a.covers(1.0, 1.0));
    assert!(std::sync::Arc::ptr_eq(&a, &MovingIndex::build(&w, &moving, 1.0)));
    // Another time of the same lattice window (k = ⌊t / stride⌋ equal): the same window.
    assert!(std::sync::Arc::ptr_eq(&a, &MovingIndex::build(&w, &moving, 1.0 + 1e-9)));
    let mut spun = w.clone();
    spun.motions = w
        .obstacles
        .iter()
        .map(|s| {
            Some(ObstacleMotion::new(
                Path::Linear { velocity: v(1.5, -0.5), bounce: true },
                1.2,
                s.bound_center(),
                s.bound_radius(),
                v(1.0, 1.0),
                v(199.0, 199.0),
            ))
        })
        .collect();
    let b = MovingIndex::build(&spun, &moving, 1.0);
    assert!(!std::sync::Arc::ptr_eq(&a, &b));
    // The spinning clone's windows hold its own obstacles (the original's would not).
    for j in 0..200 {
        let t = 1.0 + j as f64 * 0.05;
        if !b.covers(t, t) {
            break;
        }
        for (i, shape) in spun.shapes_at(t).iter().enumerate() {
            let (lo, hi) = shape.aabb();
            let mut c = Candidates::default();
            assert!(b.box_candidates(lo, hi, &mut c).is_none_or(|s| s.contains(&(i as u32))), "obstacle {i} at t = {t}");
        }
    }
    let params = Preset::Paper.params(w.diagonal()).field;
    let walk = |w: &World, unbinned: bool| -> Vec<u64> {
        let mut poses = if unbinned { PoseCache::at(w, 0.0).unbinned() } else { PoseCache::at(w, 0.0) };
        (0..300)
            .map(|k| {
                let p = v(10.0 + 0.6 * k as f64 % 180.0, 10.0 + 0.45 * k as f64 % 180.0);
                evaluate_field_at(&params, w, &mut poses, 0.3 * k as f64, 0.5, v(190.0, 190.0), p, &FieldTerms::NONE).potential.to_bits()
            })
            .collect()
    };
    let (first, again) = (walk(&w, false), walk(&w, false));
    assert_eq!(first, again, "the kept windows give the same field");
    assert_eq!(first, walk(&w.clone(), false), "a fresh world's windows give the same field");
    let plain = walk(&w, true);
    assert!(first.iter().zip(&plain).all(|(a, b)| close(f64::from_bits(*a), f64::from_bits(*b))), "binned vs plain");
}

/// A pose cache of a world of many obstacles gives slots only to the obstacles its queries
/// evaluate, reading the others' poses from the world's shared copy at t = 0; it answers as
/// the dense cache of a small world: the same 150 movers alone (dense) and with 3,000 static
/// obstacles far away (sparse; outside the workspace, so that the windows are the same), the field and the swept test bit for bit over a walk in time
/// (with a jump back and one far ahead), every motion kind, spinning ones included.
#[test]
fn a_sparse_pose_cache_answers_as_the_dense_one() {
    for (kinds, seed) in [(&[0u8, 1, 2, 3, 4, 5][..], 3u64), (&[5], 8), (&[0], 2)] {
        let small = world(150, kinds, seed);
        let far = (0..3000).map(|k| Shape::Circle(Circle { center: v(5e4 + (k % 60) as f64 * 10.0, 5e4 + (k / 60) as f64 * 10.0), radius: 1.0 }));
        let mut big = World::new(small.lo, small.hi, false, small.obstacles.iter().cloned().chain(far).collect());
        big.motions = small.motions.clone();
        big.motions.resize(big.obstacles.len(), None);
        let params = Preset::Paper.params(small.diagonal()).field;
        let goal = v(190.0, 190.0);
        // Three caches in turn: the second and third take the table of slots the one before
        // gave back to the world (cleared), and answer as a fresh one.
        for round in 0..3 {
            let (mut dense, mut sparse) = (PoseCache::at(&small, 0.0), PoseCache::at(&big, 0.0));
            for (k, &t) in times(400 - 100 * round, 0.2).iter().enumerate() {
                let p = v(10.0 + (0.6 + 0.1 * round as f64) * k as f64 % 180.0, 10.0 + 0.45 * k as f64 % 180.0);
                let a = evaluate_field_at(&params, &small, &mut dense, t, 0.5, goal, p, &FieldTerms::NONE);
                let b = evaluate_field_at(&params, &big, &mut sparse, t, 0.5, goal, p, &FieldTerms::NONE);
                assert_eq!(
                    (a.potential.to_bits(), a.gradient.x.to_bits(), a.gradient.y.to_bits(), a.clearance.to_bits(), a.nearest),
                    (b.potential.to_bits(), b.gradient.x.to_bits(), b.gradient.y.to_bits(), b.clearance.to_bits(), b.nearest),
                    "kinds {kinds:?}, step {k}, t = {t}"
                );
                let q = p + v(1.5, 0.8);
                assert_eq!(
                    small.swept_contact_during(p, q, 0.6, 0.0, &mut dense, t, 0.2),
                    big.swept_contact_during(p, q, 0.6, 0.0, &mut sparse, t, 0.2),
                    "step {k}"
                );
            }
            assert_eq!(dense.all_exact(&small, 3.3), &sparse.all_exact(&big, 3.3)[..150]);
        }
    }
}
