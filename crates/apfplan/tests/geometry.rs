//! Exact distances: hand-made inside/edge/vertex cases and property tests against brute force.

use apfplan::geometry::*;
use proptest::prelude::*;

#[path = "../benches/common/xorshift.rs"]
mod xorshift;

fn square() -> Polygon {
    Polygon::new(vec![Vec2::new(0.0, 0.0), Vec2::new(2.0, 0.0), Vec2::new(2.0, 2.0), Vec2::new(0.0, 2.0)])
}

/// An L shape (non-convex), clockwise.
fn ell() -> Polygon {
    let v = [(0.0, 0.0), (0.0, 3.0), (1.0, 3.0), (1.0, 1.0), (3.0, 1.0), (3.0, 0.0)];
    Polygon::new(v.iter().map(|&(x, y)| Vec2::new(x, y)).collect())
}

#[test]
fn polygon_outside_edge_and_vertex_regions() {
    let sq = square();
    let (d, q) = distance_point_polygon(Vec2::new(1.0, -3.0), &sq);
    assert_eq!((d, q), (3.0, Vec2::new(1.0, 0.0)));
    let (d, q) = distance_point_polygon(Vec2::new(5.0, 6.0), &sq);
    assert!((d - 5.0).abs() < 1e-12);
    assert_eq!(q, Vec2::new(2.0, 2.0));
}

#[test]
fn polygon_inside_is_negative_and_boundary_is_zero() {
    let sq = square();
    let (d, q) = distance_point_polygon(Vec2::new(0.5, 1.0), &sq);
    assert!((d + 0.5).abs() < 1e-12, "{d}");
    assert_eq!(q, Vec2::new(0.0, 1.0));
    let (d, _) = distance_point_polygon(Vec2::new(2.0, 1.0), &sq);
    assert_eq!(d, 0.0);
    let (d, q) = distance_point_polygon(Vec2::new(2.0, 2.0), &sq);
    assert_eq!((d, q), (0.0, Vec2::new(2.0, 2.0)));
}

#[test]
fn non_convex_polygon_in_its_notch() {
    let l = ell();
    // In the notch (outside): nearest points lie on the two edges that meet at the reflex
    // vertex (1, 1), never at the vertex itself.
    let (d, q) = distance_point_polygon(Vec2::new(2.0, 1.5), &l);
    assert!((d - 0.5).abs() < 1e-12);
    assert_eq!(q, Vec2::new(2.0, 1.0));
    let (d, q) = distance_point_polygon(Vec2::new(1.5, 2.5), &l);
    assert!((d - 0.5).abs() < 1e-12);
    assert_eq!(q, Vec2::new(1.0, 2.5));
    // Beyond the tip of the foot: nearest to the convex vertex (3, 1).
    let (d, q) = distance_point_polygon(Vec2::new(4.0, 2.0), &l);
    assert!((d - 2f64.sqrt()).abs() < 1e-12);
    assert_eq!(q, Vec2::new(3.0, 1.0));
    // Inside the foot.
    let (d, _) = distance_point_polygon(Vec2::new(2.5, 0.5), &l);
    assert!((d + 0.5).abs() < 1e-12);
}

#[test]
fn circle_cases() {
    let c = Circle { center: Vec2::new(1.0, 1.0), radius: 2.0 };
    let (d, q) = distance_point_circle(Vec2::new(1.0, 5.0), &c);
    assert_eq!((d, q), (2.0, Vec2::new(1.0, 3.0)));
    let (d, _) = distance_point_circle(Vec2::new(1.0, 2.0), &c);
    assert_eq!(d, -1.0);
    let (d, q) = distance_point_circle(Vec2::new(1.0, 1.0), &c);
    assert_eq!(d, -2.0);
    assert!((q.distance(c.center) - 2.0).abs() < 1e-12);
}

#[test]
fn rotated_rectangle_corners() {
    let r = Polygon::rectangle(Vec2::new(0.0, 0.0), [2.0, 2.0], 45.0);
    let h = 2f64.sqrt();
    for (v, e) in r.vertices().iter().zip([Vec2::new(0.0, -h), Vec2::new(h, 0.0), Vec2::new(0.0, h), Vec2::new(-h, 0.0)]) {
        assert!(v.distance(e) < 1e-12, "{v:?} vs {e:?}");
    }
}

#[test]
fn simple_polygon_validation() {
    let p = |v: &[(f64, f64)]| v.iter().map(|&(x, y)| Vec2::new(x, y)).collect::<Vec<_>>();
    assert_eq!(check_simple(&p(&[(0.0, 0.0), (1.0, 0.0)])), Err(PolygonDefect::TooFewVertices(2)));
    assert!(matches!(check_simple(&p(&[(0.0, 0.0), (4.0, 4.0), (4.0, 0.0), (0.0, 2.0)])), Err(PolygonDefect::SelfIntersection { .. })));
    assert_eq!(check_simple(&p(&[(0.0, 0.0), (1.0, 1.0), (2.0, 2.0)])), Err(PolygonDefect::ZeroArea));
    assert_eq!(check_simple(&p(&[(0.0, 0.0), (0.0, 0.0), (1.0, 0.0), (0.0, 1.0)])), Err(PolygonDefect::RepeatedVertex(1)));
    assert!(check_simple(ell().vertices()).is_ok());
    // Both windings are fine.
    let mut v = square().vertices().to_vec();
    assert!(check_simple(&v).is_ok());
    v.reverse();
    assert!(check_simple(&v).is_ok());
}

#[test]
fn swept_segment_detects_a_thin_obstacle_between_end_points() {
    let wall = Shape::Polygon(Box::new(Polygon::rectangle(Vec2::new(0.0, 0.0), [0.1, 10.0], 0.0)));
    let (a, b) = (Vec2::new(-1.0, 0.0), Vec2::new(1.0, 0.0));
    assert!(wall.distance(a).0 > 0.5 && wall.distance(b).0 > 0.5);
    assert_eq!(distance_segment_shape(a, b, &wall), 0.0);
    let disc = Shape::Circle(Circle { center: Vec2::new(0.0, 1.0), radius: 0.5 });
    assert!((distance_segment_shape(a, b, &disc) - 0.5).abs() < 1e-12);
}

/// A random star-shaped (hence simple) polygon around the origin.
fn star_polygon() -> impl Strategy<Value = Polygon> {
    (3usize..12, prop::collection::vec(0.3f64..3.0, 12), 0.0f64..std::f64::consts::TAU).prop_map(|(n, radii, phase)| {
        let v = (0..n)
            .map(|i| {
                let a = phase + i as f64 * std::f64::consts::TAU / n as f64;
                Vec2::new(radii[i] * a.cos(), radii[i] * a.sin())
            })
            .collect();
        Polygon::new(v)
    })
}

/// Brute force: distance to a dense sampling of the boundary.
fn brute_boundary_distance(p: Vec2, poly: &Polygon) -> f64 {
    let v = poly.vertices();
    let mut best = f64::INFINITY;
    for i in 0..v.len() {
        let (a, b) = (v[i], v[(i + 1) % v.len()]);
        for k in 0..=2000 {
            let q = a + (b - a) * (k as f64 / 2000.0);
            best = best.min(p.distance(q));
        }
    }
    best
}

/// Brute-force inside test: winding number.
fn winding_inside(p: Vec2, poly: &Polygon) -> bool {
    let v = poly.vertices();
    let mut w = 0.0;
    for i in 0..v.len() {
        let (a, b) = (v[i] - p, v[(i + 1) % v.len()] - p);
        w += a.cross(b).atan2(a.dot(b));
    }
    w.abs() > 1.0
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(300))]

    #[test]
    fn polygon_distance_equals_brute_force(poly in star_polygon(), x in -5.0f64..5.0, y in -5.0f64..5.0) {
        let p = Vec2::new(x, y);
        let (d, q) = distance_point_polygon(p, &poly);
        let brute = brute_boundary_distance(p, &poly);
        // The sampled boundary overestimates by at most half a sample spacing.
        prop_assert!(d.abs() <= brute + 1e-12);
        prop_assert!(brute - d.abs() < 3e-3);
        // The nearest point is on the boundary and at the reported distance.
        prop_assert!((p.distance(q) - d.abs()).abs() < 1e-9);
        if d.abs() > 1e-9 {
            prop_assert_eq!(d < 0.0, winding_inside(p, &poly));
        }
    }

    #[test]
    fn segment_distance_is_min_over_samples(poly in star_polygon(), ax in -6.0f64..6.0, ay in -6.0f64..6.0, bx in -6.0f64..6.0, by in -6.0f64..6.0) {
        let (a, b) = (Vec2::new(ax, ay), Vec2::new(bx, by));
        let shape = Shape::Polygon(Box::new(poly));
        let d = distance_segment_shape(a, b, &shape);
        let sampled = (0..=400).map(|k| shape.distance(a + (b - a) * (k as f64 / 400.0)).0).fold(f64::INFINITY, f64::min);
        if sampled <= 0.0 {
            prop_assert!(d <= 0.0);
        } else {
            prop_assert!(d <= sampled + 1e-9);
            prop_assert!(d >= 0.0);
            // Exact minimum cannot be much below the samples' minimum.
            prop_assert!(sampled - d <= (b - a).norm() / 400.0 + 1e-9);
        }
    }

    #[test]
    fn circle_distance_matches_definition(cx in -3.0f64..3.0, cy in -3.0f64..3.0, r in 0.1f64..3.0, x in -6.0f64..6.0, y in -6.0f64..6.0) {
        let c = Circle { center: Vec2::new(cx, cy), radius: r };
        let p = Vec2::new(x, y);
        let (d, q) = distance_point_circle(p, &c);
        prop_assert!((d - (p.distance(c.center) - r)).abs() < 1e-12);
        prop_assert!((q.distance(c.center) - r).abs() < 1e-9);
    }
}

/// The cheap lower bound never exceeds the computed distance, even on the ray from the
/// bounding centre through a vertex, where the two meet (a review's case: the bound was 291 ulps
/// above the distance before the bound got its rounding margin).
#[test]
fn the_lower_bound_never_exceeds_the_distance_on_a_vertex_ray() {
    let r = 4.918480084490718;
    let rect = Shape::Polygon(Box::new(Polygon::rectangle(Vec2::new(0.6924544239574226, 72.60806485694505), [2.0 * r, r], 21.520088675491476)));
    let p = Vec2::new(-4.846793158836223, 73.09706668840074);
    assert!(rect.distance_lower_bound(p) <= rect.distance(p).0, "{} > {}", rect.distance_lower_bound(p), rect.distance(p).0);
    // Every vertex of random rectangles and stars, at distances from 10⁻³ to 10⁴ beyond it.
    let mut u = xorshift::uniform(0x9e3779b97f4a7c15);
    for _ in 0..2000 {
        let c = Vec2::new(2000.0 * (u() - 0.5), 2000.0 * (u() - 0.5));
        let poly = Polygon::rectangle(c, [0.1 + 20.0 * u(), 0.1 + 20.0 * u()], 360.0 * u());
        let shape = Shape::Polygon(Box::new(poly.clone()));
        for &v in poly.vertices() {
            let dir = (v - shape.bound_center()).normalized();
            let beyond = 10f64.powf(-3.0 + 7.0 * u());
            let p = v + dir * beyond;
            let (lb, d) = (shape.distance_lower_bound(p), shape.distance(p).0);
            assert!(lb <= d, "bound {lb} > distance {d} at {p:?} ({c:?})");
        }
    }
}
