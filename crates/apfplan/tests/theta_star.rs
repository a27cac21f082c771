//! Lazy Theta* (the global path of the `guided` planner on maps) and the tracker that follows
//! it: exact collision-freedom for the radius, lengths against grid A* and the `.scen`
//! octile optimum, and the guided plans on the bundled MovingAI map rooms-64.

use apfplan::baselines::{grid_astar, shortcut, GridAstarParams};
use apfplan::map::{parse_scen, DistanceMap, OccupancyGrid};
use apfplan::metrics::path_length;
use apfplan::planner::stages::{global_guide, Guide};
use apfplan::planner::{plan, Preset, Status};
use apfplan::scenario::MemoryFiles;
use apfplan::shortest_path::{provably_disconnected, theta_star, ThetaStarParams};
use apfplan::{Scenario, Vec2, World};
use std::sync::Arc;

const ROOMS_MAP: &str = include_str!("../../../python/apfplan/scenarios/maps/rooms-64.map");
const ROOMS_SCEN: &str = include_str!("../../../python/apfplan/scenarios/maps/rooms-64.map.scen");

/// The robot radius of `apfplan scen` on a MovingAI map: a quarter cell.
const RADIUS: f64 = 0.25;

/// Every problem of rooms-64's `.scen` as a scenario (unit cells, start and goal at the cell
/// centres, as `apfplan scen` places them), with the `.scen` octile optimum.
fn rooms() -> Vec<(u64, Scenario, f64)> {
    let mut files = MemoryFiles::default();
    files.0.insert("rooms-64.map".to_string(), ROOMS_MAP.as_bytes().to_vec());
    parse_scen(ROOMS_SCEN)
        .unwrap()
        .into_iter()
        .map(|pr| {
            let (s, g) = (pr.cell_center(pr.start, 1.0, Vec2::ZERO), pr.cell_center(pr.goal, 1.0, Vec2::ZERO));
            let text = format!(
                "version: 1\nname: rooms-{}\nrobot: {{start: [{}, {}], goal: [{}, {}], radius: {RADIUS}}}\nmap: {{file: rooms-64.map}}\n",
                pr.line, s.x, s.y, g.x, g.y
            );
            (pr.line, Scenario::from_text_with(&text, &files).unwrap(), pr.optimal)
        })
        .collect()
}

fn theta(sc: &Scenario) -> Option<Vec<Vec2>> {
    theta_star(&sc.world, sc.start, sc.goal, sc.radius, ThetaStarParams { cell: 0.5 })
}

/// Every piece clear for the disc under both exact tests (segment clearance and the swept
/// test the planner executes steps with).
fn assert_clear(world: &World, path: &[Vec2], radius: f64, what: &str) {
    for w in path.windows(2) {
        assert!(world.segment_clearance(w[0], w[1], radius, &[]) > 0.0, "{what}: {:?} -> {:?} touches", w[0], w[1]);
        assert_eq!(world.swept_contact(w[0], w[1], radius), None, "{what}: {:?} -> {:?}", w[0], w[1]);
    }
}

fn map_world(w: usize, h: usize, occupied: impl Fn(usize, usize) -> bool) -> World {
    let cells = (0..w * h).map(|k| occupied(k % w, k / w)).collect();
    let grid = OccupancyGrid::new(w, h, 1.0, Vec2::ZERO, 0.0, cells).unwrap();
    World::new(Vec2::ZERO, Vec2::new(w as f64, h as f64), false, vec![]).with_map(Arc::new(DistanceMap::new(grid)))
}

#[test]
fn theta_star_reaches_every_rooms_64_problem_collision_free_for_the_radius() {
    for (line, sc, _) in rooms() {
        let path = theta(&sc).unwrap_or_else(|| panic!("line {line}: no path"));
        assert_eq!((path[0], *path.last().unwrap()), (sc.start, sc.goal), "line {line}");
        assert_clear(&sc.world, &path, sc.radius, &format!("line {line}"));
    }
}

#[test]
fn theta_star_is_never_longer_than_grid_astar_on_rooms_64() {
    for (line, sc, _) in rooms() {
        let t = path_length(&theta(&sc).unwrap());
        let raw = grid_astar(&sc.world, sc.start, sc.goal, sc.radius, GridAstarParams { cell: 0.5 }).unwrap();
        let (a, short) = (path_length(&raw), path_length(&shortcut(&sc.world, &raw, sc.radius)));
        assert!(t <= a + 1e-9, "line {line}: Theta* {t} vs grid A* {a}");
        // The shortcut grid path is any-angle too, so a little slack.
        assert!(t <= short * 1.01, "line {line}: Theta* {t} vs grid A* shortcut {short}");
    }
}

#[test]
fn theta_star_is_at_most_the_scen_octile_optimum_on_rooms_64() {
    for (line, sc, optimum) in rooms() {
        let t = path_length(&theta(&sc).unwrap());
        assert!(t <= optimum + 1e-9, "line {line}: {t} vs the octile optimum {optimum}");
    }
}

#[test]
fn theta_star_on_an_open_map_is_the_straight_line_or_at_most_octile() {
    // No occupied cell: the straight line.
    let open = map_world(40, 30, |_, _| false);
    let (s, g) = (Vec2::new(2.5, 3.5), Vec2::new(37.5, 26.5));
    assert_eq!(theta_star(&open, s, g, 0.3, ThetaStarParams { cell: 0.5 }), Some(vec![s, g]));
    // A wall across the middle with a gap near the top: around its end, at most the octile
    // distance through the gap (the octile path is one of the lattice's).
    let wall = map_world(40, 30, |x, y| x == 20 && y < 24);
    let gap = Vec2::new(20.5, 24.5);
    let octile = |a: Vec2, b: Vec2| {
        let (dx, dy) = ((a.x - b.x).abs(), (a.y - b.y).abs());
        dx.max(dy) + (2f64.sqrt() - 1.0) * dx.min(dy)
    };
    let path = theta_star(&wall, s, g, 0.3, ThetaStarParams { cell: 0.5 }).unwrap();
    assert_clear(&wall, &path, 0.3, "wall");
    let t = path_length(&path);
    assert!(t <= octile(s, gap) + octile(gap, g), "{t}");
    // and no shorter than the Euclidean detour over the wall's end (20, 24)
    let corner = Vec2::new(20.0, 24.0);
    assert!(t >= s.distance(corner) + corner.distance(g) - 1e-9, "{t}");
}

#[test]
fn theta_star_passes_a_one_cell_corridor() {
    // Two rooms joined by a corridor one cell wide (row 10, x 15..25).
    let world = map_world(40, 21, |x, y| (15..25).contains(&x) && y != 10);
    let (s, g) = (Vec2::new(3.5, 3.5), Vec2::new(36.5, 17.5));
    let path = theta_star(&world, s, g, 0.3, ThetaStarParams { cell: 0.5 }).unwrap();
    assert_clear(&world, &path, 0.3, "corridor");
    // It crosses x = 20 on the corridor's centre line (the only place the disc fits).
    let crossing = path.windows(2).find(|w| w[0].x <= 20.0 && w[1].x >= 20.0).map(|w| w[0].y + (w[1].y - w[0].y) * (20.0 - w[0].x) / (w[1].x - w[0].x));
    assert!(crossing.is_some_and(|y| (y - 10.5).abs() < 0.2), "{path:?}");
}

#[test]
fn theta_star_finds_nothing_between_walled_off_rooms_and_the_guide_proves_it() {
    let world = map_world(40, 20, |x, _| x == 20);
    let (s, g) = (Vec2::new(5.5, 5.5), Vec2::new(35.5, 15.5));
    assert_eq!(theta_star(&world, s, g, 0.3, ThetaStarParams { cell: 0.5 }), None);
    assert!(provably_disconnected(&world, s, g, 0.3));
    assert_eq!(global_guide(&world, s, g, 0.3, 0.3), Guide::Unreachable);
}

#[test]
fn guided_reaches_every_rooms_64_problem_within_two_percent_of_the_optimum() {
    let mut ratios = Vec::new();
    for (line, sc, optimum) in rooms() {
        let r = plan(&sc.problem(Some(Preset::Guided), None).unwrap());
        assert_eq!(r.status, Status::Reached, "line {line}");
        assert!(r.collision.is_none() && r.min_clearance > 0.0, "line {line}: clearance {}", r.min_clearance);
        assert_clear(&sc.world, &r.path, sc.radius, &format!("line {line}"));
        // Never much longer than the global path it follows.
        let guide = path_length(&r.guide);
        assert!(r.path_length <= guide * 1.02 + 1e-9, "line {line}: {} vs its guide {guide}", r.path_length);
        ratios.push(r.path_length / optimum);
    }
    ratios.sort_by(f64::total_cmp);
    let median = 0.5 * (ratios[ratios.len() / 2 - 1] + ratios[ratios.len() / 2]);
    assert!(median <= 1.02, "median {median} of {ratios:?}");
}
