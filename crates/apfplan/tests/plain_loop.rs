//! The field's plain loop of a small world (no spatial index; `field/potential_field.rs`'s
//! `plain_terms`, two passes: the obstacles that may be within influence in index order, then
//! the others by increasing bound for the exact clearance) gives, bit for bit, what the same
//! world padded past the two-pass loop's size gives (one pass, or the spatial index), and
//! the clearance and nearest obstacle of every exact distance: the least one, the lowest index
//! on a tie — among static and moving obstacles, with duplicated obstacles (ties) and points
//! inside obstacles.

use apfplan::field::{
    evaluate_field_at, AttractiveKind, AttractiveParams, FieldParams, FieldSample, FieldTerms, GoalFactor, RepulsiveKind, RepulsiveParams, PLAIN_DEFERRED_MAX,
};
use apfplan::geometry::{Circle, Polygon, Shape, Vec2};
use apfplan::world::{ObstacleMotion, Path, PoseCache, World};
use proptest::prelude::*;

fn v(x: f64, y: f64) -> Vec2 {
    Vec2::new(x, y)
}

/// `n` obstacles in 100 × 100 (circles, triangles and rotated rectangles, 1–10 across; every
/// fifth one a copy of the one before, every `moving`-th one orbiting or sliding; none when
/// `moving` is 0).
fn small_world(n: usize, moving: usize, seed: u64) -> World {
    let mut x = seed | 1;
    let mut u = move || {
        x ^= x << 13;
        x ^= x >> 7;
        x ^= x << 17;
        (x >> 11) as f64 / (1u64 << 53) as f64
    };
    let mut shapes: Vec<Shape> = Vec::new();
    let mut motions = Vec::new();
    for k in 0..n {
        let c = v(100.0 * u(), 100.0 * u());
        let r = 0.5 + 4.5 * u();
        let shape = match (k % 5, k % 3) {
            (4, _) if k > 0 => shapes[k - 1].clone(),
            (_, 0) => Shape::Circle(Circle { center: c, radius: r }),
            (_, 1) => Shape::Polygon(Box::new(Polygon::new(vec![c + v(-r, -r), c + v(r, -r * 0.5), c + v(0.0, r)]))),
            _ => Shape::Polygon(Box::new(Polygon::rectangle(c, [2.0 * r, r], 90.0 * u()))),
        };
        let motion = (moving > 0 && k % moving == 0).then(|| {
            let (pivot, extent) = (shape.bound_center(), shape.bound_radius());
            let path = if k % 2 == 0 {
                Path::Orbit { center: pivot + v(3.0 * u(), 3.0 * u()), angular_speed: 2.0 * (u() - 0.5) }
            } else {
                Path::Linear { velocity: v(u() - 0.5, u() - 0.5), bounce: true }
            };
            ObstacleMotion::new(path, 0.0, pivot, extent, v(0.0, 0.0), v(100.0, 100.0))
        });
        motions.push(motion);
        shapes.push(shape);
    }
    let mut w = World::new(v(0.0, 0.0), v(100.0, 100.0), false, shapes);
    if moving > 0 {
        w.motions = motions;
    }
    w
}

/// The same world with static circles far beyond every query appended, past the two-pass
/// loop's size (they add no term and are never the nearest).
fn padded(w: &World) -> World {
    let mut shapes = w.obstacles.clone();
    let mut motions = w.motions.clone();
    for k in 0..PLAIN_DEFERRED_MAX + 8 {
        shapes.push(Shape::Circle(Circle { center: v(1e7 + 10.0 * k as f64, 1e7), radius: 1.0 }));
        if !motions.is_empty() {
            motions.push(None);
        }
    }
    let mut out = World::new(w.lo, w.hi, false, shapes);
    out.motions = motions;
    out
}

fn params(influence: f64) -> FieldParams {
    FieldParams {
        attractive: AttractiveParams { kind: AttractiveKind::Quadratic, gain: 1.0 },
        repulsive: RepulsiveParams { kind: RepulsiveKind::Paper, gain: 50.0, influence, velocity_gain: 0.0 },
        goal_factor: GoalFactor::Exponential { scale: 20.0 },
    }
}

fn sample(w: &World, influence: f64, radius: f64, t: f64, p: Vec2) -> FieldSample {
    evaluate_field_at(&params(influence), w, &mut PoseCache::at(w, t), t, radius, v(90.0, 90.0), p, &FieldTerms::NONE)
}

fn same(a: &FieldSample, b: &FieldSample) -> bool {
    let bits = |s: &FieldSample| (s.potential.to_bits(), s.gradient.x.to_bits(), s.gradient.y.to_bits(), s.clearance.to_bits(), s.nearest);
    bits(a) == bits(b)
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(300))]

    #[test]
    fn the_two_pass_loop_is_the_one_pass_loop_bit_for_bit(
        seed in 1u64..u64::MAX,
        n in 1usize..=PLAIN_DEFERRED_MAX,
        moving in prop::sample::select(vec![0usize, 1, 3]),
        influence in prop::sample::select(vec![0.5, 3.0, 12.0, 60.0]),
        radius in prop::sample::select(vec![0.0, 0.4]),
        t in 0.0..20.0f64,
        pts in prop::collection::vec((-10.0..110.0f64, -10.0..110.0f64), 1..30),
    ) {
        let w = small_world(n, moving, seed);
        let big = padded(&w);
        // Every obstacle's exact clearance at t, for the least one and its lowest index.
        let mut poses = PoseCache::at(&w, t);
        for (x, y) in pts {
            let p = v(x, y);
            let (a, b) = (sample(&w, influence, radius, t, p), sample(&big, influence, radius, t, p));
            prop_assert!(same(&a, &b), "n {n}, moving {moving}, influence {influence} at {p:?}: {a:?} vs {b:?}");
            let mut best = (f64::INFINITY, None);
            for i in 0..w.obstacles.len() {
                let pose = poses.exact(&w, i, t);
                let rho = w.distance_in_pose(i, p, &pose).0 - radius;
                if rho < best.0 {
                    best = (rho, Some(i));
                }
            }
            prop_assert_eq!((a.clearance.to_bits(), a.nearest), (best.0.to_bits(), best.1), "at {:?}", p);
        }
    }
}

/// Copies of one obstacle tie exactly: the lowest index is the nearest, whichever pass finds
/// it (inside the influence, and far beyond it).
#[test]
fn a_tie_goes_to_the_lowest_index() {
    let c = Shape::Circle(Circle { center: v(50.0, 50.0), radius: 5.0 });
    let tri = Shape::Polygon(Box::new(Polygon::new(vec![v(70.0, 70.0), v(80.0, 70.0), v(75.0, 80.0)])));
    let w = World::new(v(0.0, 0.0), v(100.0, 100.0), false, vec![tri.clone(), c.clone(), tri, c.clone(), c]);
    for (p, nearest) in [(v(50.0, 58.0), 1), (v(50.0, 5.0), 1), (v(75.0, 95.0), 0), (v(50.0, 50.0), 1)] {
        for influence in [1.0, 5.0, 100.0] {
            let s = sample(&w, influence, 0.0, 0.0, p);
            assert_eq!(s.nearest, Some(nearest), "at {p:?}, influence {influence}");
            assert!(same(&s, &sample(&padded(&w), influence, 0.0, 0.0, p)), "at {p:?}, influence {influence}");
        }
    }
}
