//! The visibility-graph optimum against known answers.

use apfplan::geometry::{Circle, Polygon, Shape, Vec2};
use apfplan::shortest_path::{shortest_path, Bound};
use apfplan::World;

fn world(obstacles: Vec<Shape>) -> World {
    World::new(Vec2::new(0.0, 0.0), Vec2::new(100.0, 100.0), false, obstacles)
}

#[test]
fn empty_scene_is_the_straight_line() {
    let w = world(vec![]);
    for b in [Bound::Lower, Bound::Upper] {
        let p = shortest_path(&w, Vec2::new(10.0, 20.0), Vec2::new(70.0, 100.0 - 20.0), 1.0, b).unwrap();
        assert!((p.length - 60f64.hypot(60.0)).abs() < 1e-9);
        assert_eq!(p.points.len(), 2);
    }
}

#[test]
fn one_square_between_start_and_goal_with_a_point_robot() {
    // Square [40, 60]²; start (20, 50), goal (80, 50): over a corner pair, by symmetry
    // 2·|(20,50)-(40,60)| + 20.
    let w = world(vec![Shape::Polygon(Box::new(Polygon::rectangle(Vec2::new(50.0, 50.0), [20.0, 20.0], 0.0)))]);
    let expected = 2.0 * 20f64.hypot(10.0) + 20.0;
    let lower = shortest_path(&w, Vec2::new(20.0, 50.0), Vec2::new(80.0, 50.0), 0.0, Bound::Lower).unwrap();
    assert!((lower.length - expected).abs() < 1e-9, "{} vs {expected}", lower.length);
    // The upper bound keeps a margin of 1e-7·L from the obstacles.
    let upper = shortest_path(&w, Vec2::new(20.0, 50.0), Vec2::new(80.0, 50.0), 0.0, Bound::Upper).unwrap();
    assert!(upper.length >= expected && upper.length - expected < 1e-4, "{} vs {expected}", upper.length);
}

#[test]
fn a_disc_robot_goes_around_the_inflated_square_within_the_stated_bounds() {
    // Exact answer for radius r around the square: tangent segments to the rounded corner arcs.
    let r = 3.0;
    let w = world(vec![Shape::Polygon(Box::new(Polygon::rectangle(Vec2::new(50.0, 50.0), [20.0, 20.0], 0.0)))]);
    let (s, g) = (Vec2::new(20.0, 50.0), Vec2::new(80.0, 50.0));
    // Exact: from s tangent to the circle of radius r at corner (40, 60), arc to the top
    // edge, the top edge (20), arc, tangent to g.
    let c = Vec2::new(40.0, 60.0);
    let d = s.distance(c);
    let tangent = (d * d - r * r).sqrt();
    let to_c = (c - s).y.atan2((c - s).x);
    let beta = (r / d).asin();
    let dir_tangent = to_c + beta; // the tangent line's direction (the side toward +y)
    let arc = std::f64::consts::FRAC_PI_2 - (std::f64::consts::FRAC_PI_2 - dir_tangent).abs().min(std::f64::consts::FRAC_PI_2);
    let exact = 2.0 * (tangent + r * arc) + 20.0;
    let lo = shortest_path(&w, s, g, r, Bound::Lower).unwrap().length;
    let hi = shortest_path(&w, s, g, r, Bound::Upper).unwrap().length;
    assert!(lo <= exact + 1e-9 && exact <= hi + 1e-9, "{lo} <= {exact} <= {hi}");
    assert!((hi - lo) / exact < 0.005);
}

#[test]
fn a_disc_obstacle_gives_tangent_arc_tangent() {
    let (rad, r) = (10.0, 2.0);
    let w = world(vec![Shape::Circle(Circle { center: Vec2::new(50.0, 50.0), radius: rad })]);
    let (s, g) = (Vec2::new(20.0, 50.0), Vec2::new(80.0, 50.0));
    let big = rad + r;
    let d = 30.0;
    let t = (d * d - big * big).sqrt();
    let exact = 2.0 * t + 2.0 * big * (big / d).asin();
    let lo = shortest_path(&w, s, g, r, Bound::Lower).unwrap().length;
    let hi = shortest_path(&w, s, g, r, Bound::Upper).unwrap().length;
    assert!(lo <= exact + 1e-9 && exact <= hi + 1e-9, "{lo} <= {exact} <= {hi}");
    assert!((hi - lo) / exact < 0.01);
}

#[test]
fn a_closed_wall_has_no_path_and_a_gap_narrower_than_the_robot_is_closed() {
    // A wall across the whole workspace with a gap of width 4.
    let walls = vec![
        Shape::Polygon(Box::new(Polygon::rectangle(Vec2::new(50.0, 24.0), [4.0, 48.0], 0.0))),
        Shape::Polygon(Box::new(Polygon::rectangle(Vec2::new(50.0, 76.0), [4.0, 48.0], 0.0))),
    ];
    let w = world(walls);
    let (s, g) = (Vec2::new(20.0, 50.0), Vec2::new(80.0, 50.0));
    assert!(shortest_path(&w, s, g, 1.5, Bound::Upper).is_some(), "a robot of diameter 3 fits a gap of 4");
    assert!(shortest_path(&w, s, g, 2.5, Bound::Upper).is_none(), "a robot of diameter 5 does not");
    assert!(shortest_path(&w, s, g, 2.5, Bound::Lower).is_none());
}

#[test]
fn a_non_convex_u_is_handled_through_its_triangles() {
    let cup = Polygon::new(
        [(45.0, 20.0), (66.0, 20.0), (66.0, 60.0), (45.0, 60.0), (45.0, 54.0), (60.0, 54.0), (60.0, 26.0), (45.0, 26.0)]
            .iter()
            .map(|&(x, y)| Vec2::new(x, y))
            .collect(),
    );
    let w = World::new(Vec2::new(0.0, 0.0), Vec2::new(100.0, 80.0), false, vec![Shape::Polygon(Box::new(cup))]);
    let (s, g) = (Vec2::new(10.0, 40.0), Vec2::new(90.0, 40.0));
    let p = shortest_path(&w, s, g, 0.0, Bound::Lower).unwrap();
    // Over the outer corners (45, 60) and (66, 60) (or the mirror pair below).
    let expected = s.distance(Vec2::new(45.0, 60.0)) + 21.0 + Vec2::new(66.0, 60.0).distance(g);
    assert!((p.length - expected).abs() < 1e-4, "{} vs {expected}", p.length);
    // From inside the cup the robot must come out first.
    let inside = Vec2::new(55.0, 40.0);
    let q = shortest_path(&w, inside, g, 0.0, Bound::Lower).unwrap();
    assert!(q.length > inside.distance(g) + 10.0);
}
