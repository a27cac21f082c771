//! Resolved parameters written back as a `planner:` section: the inverse of
//! [`PlannerSpec::resolve`], so that a reproduction file can be written from any plan and
//! every binding passes the core's own serialisation.

use super::schema::*;
use crate::field::{AttractiveKind, GoalFactor};
use crate::planner::{Motion, PlannerParams};

impl PlannerSpec {
    /// The section that resolves to exactly `p` (every field set, no preset).
    pub fn of(p: &PlannerParams) -> PlannerSpec {
        let f = &p.field;
        let (attractive_kind, switch_distance) = match f.attractive.kind {
            AttractiveKind::Quadratic => (AttractiveKindSpec::Quadratic, None),
            AttractiveKind::Conic { switch_distance } => (AttractiveKindSpec::Conic, Some(switch_distance)),
        };
        let (gf_kind, scale, exponent) = match f.goal_factor {
            GoalFactor::None => (GoalFactorKindSpec::None, None, None),
            GoalFactor::Exponential { scale } => (GoalFactorKindSpec::Exponential, Some(scale), None),
            GoalFactor::Power { scale, exponent } => (GoalFactorKindSpec::Power, Some(scale), Some(exponent)),
        };
        let (motion, alpha) = match p.motion {
            Motion::Step => (MotionKind::Step, None),
            Motion::Gradient { alpha } => (MotionKind::Gradient, Some(alpha)),
        };
        let e = &p.escape;
        let chain: Vec<String> = e.chain().map(|k| k.name().to_string()).collect();
        let kind = match chain.len() {
            0 => NameOrList::One("none".to_string()),
            1 => NameOrList::One(chain[0].clone()),
            _ => NameOrList::Many(chain),
        };
        let (vt, bf) = (&e.virtual_target, &e.boundary);
        PlannerSpec {
            preset: None,
            step: Some(p.step),
            max_steps: Some(p.max_steps as u64),
            goal_tolerance: Some(p.goal_tolerance),
            motion: Some(MotionSpec { kind: Some(motion), alpha }),
            attractive: Some(AttractiveSpec { kind: Some(attractive_kind), gain: Some(f.attractive.gain), switch_distance }),
            repulsive: Some(RepulsiveSpec {
                kind: Some(f.repulsive.kind),
                gain: Some(f.repulsive.gain),
                influence: Some(f.repulsive.influence),
                velocity_gain: Some(f.repulsive.velocity_gain),
            }),
            goal_factor: Some(GoalFactorSpec { kind: Some(gf_kind), scale, exponent }),
            escape: Some(EscapeSpec {
                kind: Some(kind),
                max_escapes: Some(e.max_escapes as u64),
                placement: Some(vt.placement),
                offset: Some(vt.offset),
                lateral: Some(vt.lateral),
                gain: Some(vt.gain),
                hold_steps: Some(vt.hold_steps as u64),
                release_distance: Some(vt.release_distance),
                clearance: Some(bf.clearance),
                leave: Some(bf.leave),
                side: Some(bf.side),
                lookahead: Some(bf.lookahead),
                walk_steps: Some(e.random_walk.steps as u64),
                walk_growth: Some(e.random_walk.growth),
                seed: Some(e.random_walk.seed),
                obstacle_radius: Some(e.virtual_obstacle.radius),
                obstacle_gain: Some(e.virtual_obstacle.gain),
            }),
            guide: p.guide.map(|g| GuideSpec { lookahead: Some(g.lookahead) }),
            smooth: Some(p.smooth.map_or(SmoothSpec::On(false), SmoothSpec::Margin)),
            stall: Some(StallSpec { force_threshold: Some(p.stall.force_threshold), window: Some(p.stall.window as u64), fraction: Some(p.stall.fraction) }),
        }
    }
}
