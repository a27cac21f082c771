//! Analytic gradients equal central finite differences of the potentials, for every
//! repulsive kind, goal factor and attractive kind.

use apfplan::field::*;
use apfplan::geometry::{Circle, Polygon, Shape, Vec2};
use apfplan::World;
use proptest::prelude::*;

fn world() -> World {
    World::new(
        Vec2::new(0.0, 0.0),
        Vec2::new(100.0, 100.0),
        true,
        vec![
            Shape::Circle(Circle { center: Vec2::new(40.0, 50.0), radius: 8.0 }),
            Shape::Polygon(Box::new(Polygon::rectangle(Vec2::new(70.0, 30.0), [12.0, 6.0], 30.0))),
            Shape::Polygon(Box::new(Polygon::new(vec![Vec2::new(20.0, 75.0), Vec2::new(35.0, 80.0), Vec2::new(25.0, 90.0)]))),
        ],
    )
}

fn all_params() -> Vec<FieldParams> {
    let mut out = Vec::new();
    for rk in [RepulsiveKind::Paper, RepulsiveKind::Khatib] {
        for gf in [
            GoalFactor::None,
            GoalFactor::Exponential { scale: 15.0 },
            GoalFactor::Power { scale: 50.0, exponent: 2.0 },
            GoalFactor::Power { scale: 30.0, exponent: 1.5 },
        ] {
            for ak in [AttractiveKind::Quadratic, AttractiveKind::Conic { switch_distance: 25.0 }] {
                out.push(FieldParams {
                    attractive: AttractiveParams { kind: ak, gain: 1.3 },
                    repulsive: RepulsiveParams { kind: rk, gain: 900.0, influence: 12.0, velocity_gain: 0.0 },
                    goal_factor: gf,
                });
            }
        }
    }
    out
}

const GOAL: Vec2 = Vec2::new(80.0, 80.0);

proptest! {
    #![proptest_config(ProptestConfig::with_cases(400))]

    #[test]
    fn gradient_equals_central_differences(x in 1.0f64..99.0, y in 1.0f64..99.0, which in 0usize..16, vt in any::<bool>()) {
        let params = all_params()[which];
        let w = world();
        let p = Vec2::new(x, y);
        let target = VirtualTarget { point: Vec2::new(60.0, 85.0), gain: 4.0 };
        let vt = &if vt { FieldTerms::with_target(target) } else { FieldTerms::NONE };
        let s = evaluate_field(&params, &w, 0.5, GOAL, p, vt);
        // Stay off the influence boundary (the paper force jumps there) and out of obstacles.
        let d0 = params.repulsive.influence;
        let dists: Vec<f64> = w.obstacles.iter().map(|o| o.distance(p).0 - 0.5)
            .chain(w.wall_distances(p).iter().map(|(d, _)| d - 0.5)).collect();
        prop_assume!(dists.iter().all(|&d| d > 0.5 && (d - d0).abs() > 1e-3));
        let h = 1e-5;
        let u = |q: Vec2| evaluate_field(&params, &w, 0.5, GOAL, q, vt).potential;
        let fd = Vec2::new((u(p + Vec2::new(h, 0.0)) - u(p - Vec2::new(h, 0.0))) / (2.0 * h),
                           (u(p + Vec2::new(0.0, h)) - u(p - Vec2::new(0.0, h))) / (2.0 * h));
        let scale = 1.0 + s.gradient.norm();
        prop_assert!((fd - s.gradient).norm() <= 1e-5 * scale, "p={p:?} analytic={:?} fd={fd:?}", s.gradient);
    }
}

#[test]
fn exponential_goal_factor_cancels_repulsion_at_the_goal() {
    let w = World::new(Vec2::new(0.0, 0.0), Vec2::new(100.0, 100.0), false, vec![Shape::Circle(Circle { center: Vec2::new(80.0, 86.0), radius: 3.0 })]);
    let base = FieldParams {
        attractive: AttractiveParams { kind: AttractiveKind::Quadratic, gain: 1.0 },
        repulsive: RepulsiveParams { kind: RepulsiveKind::Paper, gain: 500.0, influence: 10.0, velocity_gain: 0.0 },
        goal_factor: GoalFactor::None,
    };
    // Traditional: the goal is inside the influence region, the force there points away.
    let s = evaluate_field(&base, &w, 0.0, GOAL, GOAL, &FieldTerms::NONE);
    assert!(s.force().y < -1.0, "{:?}", s.force());
    assert!(s.potential > 0.0);
    // Improved: force and potential vanish exactly at the goal.
    let improved = FieldParams { goal_factor: GoalFactor::Exponential { scale: 10.0 }, ..base };
    let s = evaluate_field(&improved, &w, 0.0, GOAL, GOAL, &FieldTerms::NONE);
    assert_eq!(s.force(), Vec2::ZERO);
    assert_eq!(s.potential, 0.0);
    // And the goal is the minimum: nearby points have a larger potential.
    for k in 0..16 {
        let a = k as f64 * std::f64::consts::TAU / 16.0;
        let q = GOAL + Vec2::new(a.cos(), a.sin()) * 0.5;
        assert!(evaluate_field(&improved, &w, 0.0, GOAL, q, &FieldTerms::NONE).potential > 0.0);
    }
}

#[test]
fn repulsion_is_zero_beyond_influence_and_infinite_inside() {
    let r = RepulsiveParams { kind: RepulsiveKind::Paper, gain: 2.0, influence: 4.0, velocity_gain: 0.0 };
    assert_eq!(r.evaluate(4.5), (0.0, 0.0));
    assert_eq!(r.evaluate(4.0).0, 0.0);
    assert_eq!(r.evaluate(-0.1).0, f64::INFINITY);
    let (u, du) = r.evaluate(2.0);
    assert!((u - 0.5 * 2.0 * (0.25 - 1.0 / 16.0)).abs() < 1e-15);
    assert!((du + 2.0 / 8.0).abs() < 1e-15);
    let k = RepulsiveParams { kind: RepulsiveKind::Khatib, ..r };
    let (u, du) = k.evaluate(2.0);
    assert!((u - 0.5 * 2.0 * 0.25f64.powi(2)).abs() < 1e-15);
    assert!((du + 2.0 * 0.25 / 4.0).abs() < 1e-15);
}

#[test]
fn conic_attraction_is_continuous_at_the_switch() {
    let a = AttractiveParams { kind: AttractiveKind::Conic { switch_distance: 10.0 }, gain: 2.0 };
    let (u_in, g_in) = a.evaluate(Vec2::new(10.0 - 1e-9, 0.0), Vec2::ZERO);
    let (u_out, g_out) = a.evaluate(Vec2::new(10.0 + 1e-9, 0.0), Vec2::ZERO);
    assert!((u_in - u_out).abs() < 1e-6 && (g_in - g_out).norm() < 1e-6);
    let (_, g_far) = a.evaluate(Vec2::new(1000.0, 0.0), Vec2::ZERO);
    assert!((g_far.norm() - 20.0).abs() < 1e-9, "conic force is bounded by k·d*");
}
