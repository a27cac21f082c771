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
