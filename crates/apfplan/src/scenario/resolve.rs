//! Resolving a `planner:` section (a preset plus overrides) into [`PlannerParams`].

use super::schema::*;
use super::validate::{finite, positive};
use super::{did_you_mean, ScenarioError};
use crate::field::{AttractiveKind, GoalFactor, RepulsiveKind};
use crate::planner::{Escape, Motion, Placement, PlannerParams, Preset, VirtualTargetParams};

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
        if let Some(e) = &self.escape {
            let placement = match p.escape {
                Escape::VirtualTarget(vt) => vt.placement,
                Escape::None => Placement::GoalOffset,
            };
            let mut vt = VirtualTargetParams::defaults(placement, p.step, d0);
            let mut enabled = matches!(p.escape, Escape::VirtualTarget(_));
            if let Some(k) = e.kind {
                enabled = k == EscapeKindSpec::VirtualTarget;
            }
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
            if let Some(v) = e.max_escapes {
                if v > MAX_STEPS_LIMIT {
                    return Err(ScenarioError::new("planner.escape.max_escapes", format!("must be <= {MAX_STEPS_LIMIT}, got {v}")));
                }
                vt.max_escapes = v as usize;
            }
            if let Some(v) = e.hold_steps {
                vt.hold_steps = count("planner.escape.hold_steps", v, MAX_STEPS_LIMIT)?;
            }
            if let Some(v) = e.release_distance {
                vt.release_distance = positive("planner.escape.release_distance", v)?;
            }
            p.escape = if enabled { Escape::VirtualTarget(vt) } else { Escape::None };
        } else if let Escape::VirtualTarget(vt) = &mut p.escape {
            // Keep the default offsets tied to the resolved step and influence.
            *vt = VirtualTargetParams { offset: 0.5 * p.step, release_distance: d0, ..*vt };
        }
        Ok(p)
    }
}
