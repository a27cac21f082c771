//! Planner statuses on the bundled scenes and on hand-made ones; termination; honesty.

use apfplan::geometry::{Circle, Polygon, Shape, Vec2};
use apfplan::planner::*;
use apfplan::world::Contact;
use apfplan::{Scenario, World};

macro_rules! bundled {
    ($name:literal) => {
        Scenario::from_text(include_str!(concat!("../../../python/apfplan/scenarios/", $name, ".yaml"))).expect($name)
    };
}

fn run(sc: &Scenario, preset: Preset) -> PlanResult {
    plan(&sc.problem(Some(preset), None).unwrap())
}

fn assert_honest(r: &PlanResult, p: &PlannerParams, goal: Vec2) {
    assert_eq!(r.reached(), r.final_goal_distance <= p.goal_tolerance, "{:?}", r.status);
    assert_eq!(r.path.len(), r.steps + 1);
    assert!(r.steps <= p.max_steps);
    assert!((r.final_goal_distance - r.path.last().unwrap().distance(goal)).abs() < 1e-12);
    for w in r.path.windows(2) {
        assert!(w[0].distance(w[1]) <= p.step * (1.0 + 1e-12));
    }
}

#[test]
fn paper_figures_traditional_fails_and_paper_reaches() {
    for sc in [bundled!("paper-fig2"), bundled!("paper-fig3")] {
        let t = run(&sc, Preset::Traditional);
        assert_eq!(t.status, Status::LocalMinimum, "{}", sc.spec.name.as_deref().unwrap());
        let p = run(&sc, Preset::Paper);
        assert_eq!(p.status, Status::Reached, "{}", sc.spec.name.as_deref().unwrap());
        assert!(p.min_clearance > 0.0);
    }
    // Fig. 2: the traditional robot gets close but stops short of the goal next to the block.
    let fig2 = bundled!("paper-fig2");
    let t = run(&fig2, Preset::Traditional);
    assert!(t.final_goal_distance > 2.0 && t.final_goal_distance < 20.0, "{}", t.final_goal_distance);
    // Fig. 3: the traditional robot is trapped at the funnel, far from the goal; the paper's
    // virtual target (placed ε from the goal) gets it through.
    let fig3 = bundled!("paper-fig3");
    let t = run(&fig3, Preset::Traditional);
    assert!(t.final_goal_distance > 200.0);
    let p = run(&fig3, Preset::Paper);
    assert!(!p.escapes.is_empty());
    let params = fig3.planner_params(Some(Preset::Paper), None).unwrap();
    assert!(params.escape.has(EscapeKind::VirtualTarget), "paper has a virtual target");
    let vt = params.escape.virtual_target;
    for e in &p.escapes {
        assert!((e.target.distance(fig3.goal) - vt.offset).abs() < 1e-9);
    }
}

#[test]
fn gnron_goal_factor_fixes_the_unreachable_goal() {
    let sc = bundled!("gnron");
    let t = run(&sc, Preset::Traditional);
    assert_eq!(t.status, Status::LocalMinimum);
    let d0 = sc.planner_params(Some(Preset::Traditional), None).unwrap().field.repulsive.influence;
    assert!(t.final_goal_distance < d0);
    for preset in [Preset::Improved, Preset::Paper, Preset::GeCui] {
        assert_eq!(run(&sc, preset).status, Status::Reached, "{preset:?}");
    }
}

#[test]
fn every_preset_is_honest_on_every_bundled_scene() {
    for sc in [bundled!("paper-fig2"), bundled!("paper-fig3"), bundled!("gnron"), bundled!("u-trap"), bundled!("symmetric-pair"), bundled!("narrow-gap")] {
        for preset in Preset::ALL {
            let r = run(&sc, preset);
            let params = sc.planner_params(Some(preset), None).unwrap();
            assert_honest(&r, &params, sc.goal);
            if preset != Preset::ImprovedRandomWalk {
                assert_ne!(r.status, Status::Collision, "{preset:?}");
            }
        }
    }
}

#[test]
fn a_u_trap_is_a_local_minimum_for_the_field_and_its_virtual_target() {
    let sc = bundled!("u-trap");
    for preset in [Preset::Traditional, Preset::Improved, Preset::Paper, Preset::PaperLateral, Preset::Khatib, Preset::GeCui] {
        let r = run(&sc, preset);
        assert_eq!(r.status, Status::LocalMinimum, "{preset:?}");
        if preset == Preset::Paper {
            assert_eq!(r.escapes.len(), 20, "gives up after max_escapes");
        }
    }
}

fn open_world(obstacles: Vec<Shape>) -> World {
    World::new(Vec2::new(0.0, 0.0), Vec2::new(100.0, 100.0), false, obstacles)
}

#[test]
fn empty_world_goes_straight_to_the_goal() {
    let world = open_world(vec![]);
    let params = Preset::Traditional.params(world.diagonal());
    let r = plan(&Problem { world, start: Vec2::new(10.0, 10.0), goal: Vec2::new(70.0, 90.0), radius: 0.0, params });
    assert_eq!(r.status, Status::Reached);
    // A straight line: what was walked plus what is left is the distance start–goal.
    assert!((r.path_length + r.final_goal_distance - 100.0).abs() < 1e-9, "{}", r.path_length);
    assert!(r.final_goal_distance <= r.path.len() as f64 * 0.0 + Preset::Traditional.params(141.42).goal_tolerance);
}

#[test]
fn a_goal_enclosed_by_an_obstacle_ring_never_reports_reached() {
    // The goal sits inside a closed square ring: no path exists.
    let bars = vec![
        Shape::Polygon(Box::new(Polygon::rectangle(Vec2::new(50.0, 41.0), [20.0, 2.0], 0.0))),
        Shape::Polygon(Box::new(Polygon::rectangle(Vec2::new(50.0, 59.0), [20.0, 2.0], 0.0))),
        Shape::Polygon(Box::new(Polygon::rectangle(Vec2::new(41.0, 50.0), [2.0, 20.0], 0.0))),
        Shape::Polygon(Box::new(Polygon::rectangle(Vec2::new(59.0, 50.0), [2.0, 20.0], 0.0))),
    ];
    let world = open_world(bars);
    for preset in Preset::ALL {
        let mut params = preset.params(world.diagonal());
        params.max_steps = 3000;
        let r = plan(&Problem { world: world.clone(), start: Vec2::new(10.0, 10.0), goal: Vec2::new(50.0, 50.0), radius: 0.5, params });
        assert!(!r.reached(), "{preset:?}");
        assert!(matches!(r.status, Status::LocalMinimum | Status::MaxSteps | Status::Unreachable), "{preset:?}: {:?}", r.status);
        if preset.params(1.0).escape.at_level(0) == Some(EscapeKind::BoundaryFollowing) {
            // Boundary following goes all the way round the ring: a proof, not a guess.
            assert_eq!(r.status, Status::Unreachable, "{preset:?}");
        }
        assert!(r.steps <= 3000);
    }
}

#[test]
fn a_huge_step_collides_instead_of_tunnelling_through_a_thin_wall() {
    let wall = Shape::Polygon(Box::new(Polygon::rectangle(Vec2::new(50.0, 50.0), [0.5, 80.0], 0.0)));
    let world = open_world(vec![wall]);
    let mut params = Preset::Traditional.params(world.diagonal());
    params.step = 30.0;
    params.field.repulsive.influence = 0.1; // the field barely sees it
    let r = plan(&Problem { world, start: Vec2::new(30.0, 50.0), goal: Vec2::new(80.0, 50.0), radius: 0.0, params });
    assert_eq!(r.status, Status::Collision);
    let c = r.collision.unwrap();
    assert_eq!(c.contact, Contact::Obstacle(0));
    assert_eq!(c.step, 1);
}

#[test]
fn leaving_the_workspace_is_a_collision() {
    // A disc just above the robot pushes it down and out of the bottom edge in one long step.
    let world = open_world(vec![Shape::Circle(Circle { center: Vec2::new(50.0, 8.0), radius: 4.0 })]);
    let mut params = Preset::Traditional.params(world.diagonal());
    params.step = 200.0;
    let r = plan(&Problem { world, start: Vec2::new(50.0, 3.0), goal: Vec2::new(50.0, 95.0), radius: 0.0, params });
    assert_eq!(r.status, Status::Collision);
    assert_eq!(r.collision.unwrap().contact, Contact::Workspace);
}

#[test]
fn max_steps_ends_a_long_plan() {
    let world = open_world(vec![]);
    let mut params = Preset::Paper.params(world.diagonal());
    params.max_steps = 10;
    let r = plan(&Problem { world, start: Vec2::new(10.0, 10.0), goal: Vec2::new(90.0, 90.0), radius: 0.0, params });
    assert_eq!(r.status, Status::MaxSteps);
    assert_eq!(r.steps, 10);
}

#[test]
fn lateral_placement_alternates_sides_and_is_deterministic() {
    let sc = bundled!("u-trap");
    let mut params = sc.planner_params(Some(Preset::Paper), None).unwrap();
    params.escape.virtual_target.placement = Placement::Lateral;
    let problem = Problem { world: sc.world.clone(), start: sc.start, goal: sc.goal, radius: sc.radius, params };
    let a = plan(&problem);
    let b = plan(&problem);
    assert_eq!(a, b);
    assert!(!a.escapes.is_empty());
    for e in &a.escapes {
        // At λ·ρ_g from the goal, perpendicular to the stall point's line to the goal.
        let to_goal = sc.goal - e.stall_point;
        let off = e.target - sc.goal;
        assert!(off.dot(to_goal).abs() < 1e-6 * (1.0 + off.norm() * to_goal.norm()));
        assert!((off.norm() - 0.5 * to_goal.norm()).abs() < 1e-9);
    }
}
