//! Resolving a `planner:` section (a preset plus overrides) into [`PlannerParams`].

use super::schema::*;
use super::validate::{finite, positive, show};
use super::{did_you_mean, ScenarioError};
use crate::field::{AttractiveKind, GoalFactor, RepulsiveKind};
use crate::planner::{EscapeKind, EscapeParams, GuideParams, LeaveRule, Motion, Placement, PlannerParams, Preset, TurnSide};

/// Largest `max_steps`: a path of this many points takes 160 MB.
pub const MAX_STEPS_LIMIT: u64 = 10_000_000;
/// Largest stall window (it is kept in memory).
pub const STALL_WINDOW_LIMIT: u64 = 100_000;

fn count(path: &str, v: u64, limit: u64) -> Result<usize, ScenarioError> {
    if v == 0 {
        return Err(ScenarioError::new(path, "must be >= 1"));
    }
    if v > limit {
        return Err(ScenarioError::new(path, format!("must be <= {limit}, got {v}")));
    }
    usize::try_from(v).map_err(|_| ScenarioError::new(path, "is too large"))
}

/// Parse a preset name, with a suggestion for a typo.
pub fn parse_preset(name: &str) -> Result<Preset, ScenarioError> {
    Preset::from_name(name).ok_or_else(|| {
        let names = Preset::ALL.map(Preset::name);
        let hint = match did_you_mean(name, names) {
            Some(s) => format!(" (did you mean `{s}`?)"),
            None => format!("; expected one of {}", names.join(", ")),
        };
        ScenarioError::new("planner.preset", format!("unknown planner `{name}`{hint}"))
    })
}

impl PlannerSpec {
    /// The parameters for a workspace of diagonal `diagonal`: the preset's defaults (the
    /// spec's own `preset`, else `paper`) with every field the spec sets overriding them.
    pub fn resolve(&self, diagonal: f64) -> Result<PlannerParams, ScenarioError> {
        let preset = match &self.preset {
            Some(name) => parse_preset(name)?,
            None => Preset::Paper,
        };
        let mut p = preset.params(diagonal);
        if let Some(v) = self.step {
            p.step = positive("planner.step", v)?;
            // The tolerance follows a smaller step; a larger step keeps the default tolerance
            // (the last step is clipped onto the goal anyway), so a long step cannot "reach"
            // a goal far away.
            p.goal_tolerance = p.goal_tolerance.min(p.step);
        }
        if let Some(v) = self.max_steps {
            p.max_steps = count("planner.max_steps", v, MAX_STEPS_LIMIT)?;
        }
        if let Some(v) = self.goal_tolerance {
            p.goal_tolerance = positive("planner.goal_tolerance", v)?;
        }
        if let Some(m) = &self.motion {
            let alpha = match m.alpha {
                Some(a) => positive("planner.motion.alpha", a)?,
                None => match p.motion {
                    Motion::Gradient { alpha } => alpha,
                    Motion::Step => 1.0,
                },
            };
            p.motion = match m.kind {
                Some(MotionKind::Step) => Motion::Step,
                Some(MotionKind::Gradient) => Motion::Gradient { alpha },
                None => match p.motion {
                    Motion::Step => Motion::Step,
                    Motion::Gradient { .. } => Motion::Gradient { alpha },
                },
            };
        }
        let f = &mut p.field;
        if let Some(a) = &self.attractive {
            if let Some(g) = a.gain {
                f.attractive.gain = positive("planner.attractive.gain", g)?;
            }
            let ds = match a.switch_distance {
                Some(d) => Some(positive("planner.attractive.switch_distance", d)?),
                None => None,
            };
            let kind = a.kind.unwrap_or(match f.attractive.kind {
                AttractiveKind::Quadratic if ds.is_some() => AttractiveKindSpec::Conic,
                AttractiveKind::Quadratic => AttractiveKindSpec::Quadratic,
                AttractiveKind::Conic { .. } => AttractiveKindSpec::Conic,
            });
            f.attractive.kind = match kind {
                AttractiveKindSpec::Quadratic => AttractiveKind::Quadratic,
                AttractiveKindSpec::Conic => AttractiveKind::Conic { switch_distance: ds.unwrap_or(diagonal / 4.0) },
            };
        }
        if let Some(r) = &self.repulsive {
            if let Some(k) = r.kind {
                f.repulsive.kind = match k {
                    RepulsiveKindSpec::Paper => RepulsiveKind::Paper,
                    RepulsiveKindSpec::Khatib => RepulsiveKind::Khatib,
                };
            }
            if let Some(g) = r.gain {
                f.repulsive.gain = positive("planner.repulsive.gain", g)?;
            }
            if let Some(d) = r.influence {
                f.repulsive.influence = positive("planner.repulsive.influence", d)?;
            }
            if let Some(k) = r.velocity_gain {
                let k = finite("planner.repulsive.velocity_gain", k)?;
                if k < 0.0 {
                    return Err(ScenarioError::new("planner.repulsive.velocity_gain", format!("must be >= 0, got {k}")));
                }
                f.repulsive.velocity_gain = k;
            }
        }
        let d0 = f.repulsive.influence;
        let mut exponent = match f.goal_factor {
            GoalFactor::Power { exponent, .. } => exponent,
            _ => 2.0,
        };
        let mut kind = match f.goal_factor {
            GoalFactor::None => GoalFactorKindSpec::None,
            GoalFactor::Exponential { .. } => GoalFactorKindSpec::Exponential,
            GoalFactor::Power { .. } => GoalFactorKindSpec::Power,
        };
        let mut scale = None;
        if let Some(g) = &self.goal_factor {
            if let Some(k) = g.kind {
                kind = k;
            }
            if let Some(s) = g.scale {
                scale = Some(positive("planner.goal_factor.scale", s)?);
            }
            if let Some(n) = g.exponent {
                exponent = positive("planner.goal_factor.exponent", n)?;
            }
        }
        f.goal_factor = match kind {
            GoalFactorKindSpec::None => GoalFactor::None,
            // σ defaults to d0 (after an influence override) and to L/2 for the power kind.
            GoalFactorKindSpec::Exponential => GoalFactor::Exponential { scale: scale.unwrap_or(d0) },
            GoalFactorKindSpec::Power => GoalFactor::Power { scale: scale.unwrap_or(diagonal / 2.0), exponent },
        };
        if let Some(s) = &self.stall {
            if let Some(v) = s.force_threshold {
                let v = finite("planner.stall.force_threshold", v)?;
                if v < 0.0 {
                    return Err(ScenarioError::new("planner.stall.force_threshold", "must be >= 0"));
                }
                p.stall.force_threshold = v;
            }
            if let Some(v) = s.window {
                p.stall.window = count("planner.stall.window", v, STALL_WINDOW_LIMIT)?;
            }
            if let Some(v) = s.fraction {
                p.stall.fraction = positive("planner.stall.fraction", v)?;
            }
        }
        // Escape settings: the defaults for the resolved step and influence, the preset's
        // chain and placement, then the spec's overrides.
        let preset_escape = p.escape;
        let mut ep = EscapeParams::defaults(p.step, d0).with_chain(&preset_escape.chain().collect::<Vec<_>>());
        ep.max_escapes = preset_escape.max_escapes;
        ep.virtual_target.placement = preset_escape.virtual_target.placement;
        if let Some(e) = &self.escape {
            if let Some(kinds) = &e.kind {
                let names = kinds.names();
                let mut chain = Vec::new();
                for (i, name) in names.iter().enumerate() {
                    if *name == "none" {
                        if names.len() == 1 {
                            break;
                        }
                        return Err(ScenarioError::new(format!("planner.escape.kind[{i}]"), "`none` cannot be combined with other escapes"));
                    }
                    let at = if names.len() == 1 { "planner.escape.kind".to_string() } else { format!("planner.escape.kind[{i}]") };
                    match EscapeKind::from_name(name) {
                        Some(k) => chain.push(k),
                        None => {
                            let all = ["none", "virtual-target", "boundary-following", "random-walk", "virtual-obstacle"];
                            let hint = match did_you_mean(name, all) {
                                Some(s) => format!(" (did you mean `{s}`?)"),
                                None => format!("; expected one of {}", all.join(", ")),
                            };
                            return Err(ScenarioError::new(&at, format!("unknown escape `{name}`{hint}")));
                        }
                    }
                }
                if chain.len() > 4 {
                    return Err(ScenarioError::new("planner.escape.kind", format!("at most 4 escapes in a chain, got {}", chain.len())));
                }
                ep = ep.with_chain(&chain);
            }
            if let Some(v) = e.max_escapes {
                if v > MAX_STEPS_LIMIT {
                    return Err(ScenarioError::new("planner.escape.max_escapes", format!("must be <= {MAX_STEPS_LIMIT}, got {v}")));
                }
                ep.max_escapes = v as usize;
            }
            let vt = &mut ep.virtual_target;
            if let Some(pl) = e.placement {
                vt.placement = match pl {
                    PlacementSpec::GoalOffset => Placement::GoalOffset,
                    PlacementSpec::Lateral => Placement::Lateral,
                };
            }
            if let Some(v) = e.offset {
                vt.offset = positive("planner.escape.offset", v)?;
            }
            if let Some(v) = e.lateral {
                vt.lateral = positive("planner.escape.lateral", v)?;
            }
            if let Some(v) = e.gain {
                vt.gain = positive("planner.escape.gain", v)?;
            }
            if let Some(v) = e.hold_steps {
                vt.hold_steps = count("planner.escape.hold_steps", v, MAX_STEPS_LIMIT)?;
            }
            if let Some(v) = e.release_distance {
                vt.release_distance = positive("planner.escape.release_distance", v)?;
            }
            let bf = &mut ep.boundary;
            if let Some(v) = e.clearance {
                bf.clearance = positive("planner.escape.clearance", v)?;
            }
            if let Some(v) = e.lookahead {
                bf.lookahead = positive("planner.escape.lookahead", v)?;
            }
            if let Some(l) = e.leave {
                bf.leave = match l {
                    LeaveRuleSpec::Distance => LeaveRule::Distance,
                    LeaveRuleSpec::Bug2 => LeaveRule::Bug2,
                };
            }
            if let Some(sd) = e.side {
                bf.side = match sd {
                    TurnSideSpec::Auto => TurnSide::Auto,
                    TurnSideSpec::Left => TurnSide::Left,
                    TurnSideSpec::Right => TurnSide::Right,
                };
            }
            if let Some(v) = e.walk_steps {
                ep.random_walk.steps = count("planner.escape.walk_steps", v, MAX_STEPS_LIMIT)?;
            }
            if let Some(v) = e.walk_growth {
                let v = finite("planner.escape.walk_growth", v)?;
                if !(1.0..=100.0).contains(&v) {
                    return Err(ScenarioError::new("planner.escape.walk_growth", format!("must be in [1, 100], got {v}")));
                }
                ep.random_walk.growth = v;
            }
            if let Some(v) = e.seed {
                ep.random_walk.seed = v;
            }
            if let Some(v) = e.obstacle_radius {
                let v = positive("planner.escape.obstacle_radius", v)?;
                if v > diagonal {
                    return Err(ScenarioError::new(
                        "planner.escape.obstacle_radius",
                        format!("must be at most the workspace diagonal {}, got {}", show(diagonal), show(v)),
                    ));
                }
                ep.virtual_obstacle.radius = v;
            }
            if let Some(v) = e.obstacle_gain {
                let v = positive("planner.escape.obstacle_gain", v)?;
                if v > 1e6 {
                    return Err(ScenarioError::new("planner.escape.obstacle_gain", format!("must be <= 1e6, got {}", show(v))));
                }
                ep.virtual_obstacle.gain = v;
            }
        }
        p.escape = ep;
        match self.smooth {
            None => {
                if p.smooth.is_some() {
                    p.smooth = Some(p.escape.boundary.clearance);
                }
            }
            Some(SmoothSpec::On(false)) => p.smooth = None,
            Some(SmoothSpec::On(true)) => p.smooth = Some(p.escape.boundary.clearance),
            Some(SmoothSpec::Margin(m)) => {
                let m = finite("planner.smooth", m)?;
                if m < 0.0 {
                    return Err(ScenarioError::new("planner.smooth", format!("must be true, false or a margin >= 0, got {m}")));
                }
                p.smooth = Some(m);
            }
        }
        if let Some(g) = &self.guide {
            let lookahead = match g.lookahead {
                Some(v) => positive("planner.guide.lookahead", v)?,
                None => d0,
            };
            p.guide = Some(GuideParams { lookahead });
        } else if p.guide.is_some() {
            p.guide = Some(GuideParams { lookahead: d0 });
        }
        Ok(p)
    }
}
