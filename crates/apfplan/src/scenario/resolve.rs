//! Resolving a `planner:` section (a preset plus overrides) into [`PlannerParams`]: one short
//! function per section, every number checked against its documented range.
//!
//! Ranges (L: the workspace diagonal; "× default": relative to the preset's value for this
//! workspace, so the checks scale with the world): lengths (step, goal tolerance, influence,
//! clearances, look-aheads, offsets, radii, margins) in (0, L] or [0, L]; gains and the motion's
//! α in (0, 10⁹ × default]; velocity gain in [0, 10⁶]; goal-factor scale in (0, 10³·L] and
//! exponent in (0, 16]; counts in [1, their limit].

use super::schema::*;
use super::validate::{finite, positive, show};
use super::{did_you_mean, ScenarioError};
use crate::field::{AttractiveKind, FieldParams, GoalFactor};
use crate::planner::{EscapeKind, EscapeParams, GuideParams, Motion, PlannerParams, Preset};

/// Largest `max_steps`: a path of this many points takes 160 MB.
pub const MAX_STEPS_LIMIT: u64 = 10_000_000;
/// Largest stall window (it is kept in memory).
pub const STALL_WINDOW_LIMIT: u64 = 100_000;
/// Most escapes in one plan (each can place a field term that every later step evaluates).
pub const MAX_ESCAPES_LIMIT: u64 = 10_000;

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

/// Largest factor between a gain and the preset's default for the workspace.
pub const GAIN_FACTOR_LIMIT: f64 = 1e9;

/// `v` in (0, `hi`].
fn within(path: &str, v: f64, hi: f64) -> Result<f64, ScenarioError> {
    let v = positive(path, v)?;
    if v > hi {
        return Err(ScenarioError::new(path, format!("must be at most {}, got {}", show(hi), show(v))));
    }
    Ok(v)
}

/// `v` in [0, `hi`].
fn non_negative(path: &str, v: f64, hi: f64) -> Result<f64, ScenarioError> {
    let v = finite(path, v)?;
    if !(0.0..=hi).contains(&v) {
        return Err(ScenarioError::new(path, format!("must be in [0, {}], got {}", show(hi), show(v))));
    }
    Ok(v)
}

/// A gain in (0, GAIN_FACTOR_LIMIT × `default`].
fn gain(path: &str, v: f64, default: f64) -> Result<f64, ScenarioError> {
    within(path, v, GAIN_FACTOR_LIMIT * default)
}

impl PlannerSpec {
    /// The parameters for a workspace of diagonal `diagonal`: the preset's defaults (the
    /// spec's own `preset`, else [`Preset::DEFAULT`]) with every field the spec sets overriding
    /// them.
    pub fn resolve(&self, diagonal: f64) -> Result<PlannerParams, ScenarioError> {
        let preset = match &self.preset {
            Some(name) => parse_preset(name)?,
            None => Preset::DEFAULT,
        };
        let defaults = preset.params(diagonal);
        let mut p = defaults;
        self.resolve_steps(&mut p, diagonal)?;
        if let Some(m) = &self.motion {
            p.motion = m.resolve(p.motion)?;
        }
        if let Some(a) = &self.attractive {
            a.resolve(&mut p.field, &defaults.field, diagonal)?;
        }
        if let Some(r) = &self.repulsive {
            r.resolve(&mut p.field, &defaults.field, diagonal)?;
        }
        p.field.goal_factor = resolve_goal_factor(self.goal_factor.as_ref(), p.field.goal_factor, p.field.repulsive.influence, diagonal)?;
        if let Some(s) = &self.stall {
            s.resolve(&mut p, &defaults)?;
        }
        p.escape = resolve_escape(self.escape.as_ref(), &p, diagonal)?;
        p.smooth = resolve_smooth(self.smooth, p.smooth.is_some(), p.escape.boundary.clearance, diagonal)?;
        let d0 = p.field.repulsive.influence;
        p.guide = match (&self.guide, p.guide) {
            (Some(g), _) => Some(GuideParams { lookahead: g.lookahead.map_or(Ok(d0), |v| within("planner.guide.lookahead", v, diagonal))? }),
            (None, Some(_)) => Some(GuideParams { lookahead: d0 }),
            (None, None) => None,
        };
        Ok(p)
    }

    fn resolve_steps(&self, p: &mut PlannerParams, diagonal: f64) -> Result<(), ScenarioError> {
        if let Some(v) = self.step {
            p.step = within("planner.step", v, diagonal)?;
            // The tolerance follows a smaller step; a larger step keeps the default tolerance
            // (the last step is clipped onto the goal anyway), so a long step cannot "reach"
            // a goal far away.
            p.goal_tolerance = p.goal_tolerance.min(p.step);
        }
        if let Some(v) = self.max_steps {
            p.max_steps = count("planner.max_steps", v, MAX_STEPS_LIMIT)?;
        }
        if let Some(v) = self.goal_tolerance {
            p.goal_tolerance = within("planner.goal_tolerance", v, diagonal)?;
        }
        Ok(())
    }
}

impl MotionSpec {
    fn resolve(&self, motion: Motion) -> Result<Motion, ScenarioError> {
        let alpha = match self.alpha {
            Some(a) => gain("planner.motion.alpha", a, 1.0)?,
            None => match motion {
                Motion::Gradient { alpha } => alpha,
                Motion::Step => 1.0,
            },
        };
        Ok(match (self.kind, motion) {
            (Some(MotionKind::Step), _) | (None, Motion::Step) => Motion::Step,
            (Some(MotionKind::Gradient), _) | (None, Motion::Gradient { .. }) => Motion::Gradient { alpha },
        })
    }
}

impl AttractiveSpec {
    fn resolve(&self, f: &mut FieldParams, defaults: &FieldParams, diagonal: f64) -> Result<(), ScenarioError> {
        if let Some(g) = self.gain {
            f.attractive.gain = gain("planner.attractive.gain", g, defaults.attractive.gain)?;
        }
        let ds = self.switch_distance.map(|d| within("planner.attractive.switch_distance", d, diagonal)).transpose()?;
        let kind = self.kind.unwrap_or(match f.attractive.kind {
            AttractiveKind::Quadratic if ds.is_some() => AttractiveKindSpec::Conic,
            AttractiveKind::Quadratic => AttractiveKindSpec::Quadratic,
            AttractiveKind::Conic { .. } => AttractiveKindSpec::Conic,
        });
        f.attractive.kind = match kind {
            AttractiveKindSpec::Quadratic => AttractiveKind::Quadratic,
            AttractiveKindSpec::Conic => AttractiveKind::Conic { switch_distance: ds.unwrap_or(diagonal / 4.0) },
        };
        Ok(())
    }
}

impl RepulsiveSpec {
    fn resolve(&self, f: &mut FieldParams, defaults: &FieldParams, diagonal: f64) -> Result<(), ScenarioError> {
        if let Some(k) = self.kind {
            f.repulsive.kind = k;
        }
        if let Some(g) = self.gain {
            f.repulsive.gain = gain("planner.repulsive.gain", g, defaults.repulsive.gain)?;
        }
        if let Some(d) = self.influence {
            f.repulsive.influence = within("planner.repulsive.influence", d, diagonal)?;
        }
        if let Some(k) = self.velocity_gain {
            f.repulsive.velocity_gain = non_negative("planner.repulsive.velocity_gain", k, 1e6)?;
        }
        Ok(())
    }
}

/// σ defaults to d0 (after an influence override) and to L/2 for the power kind.
fn resolve_goal_factor(spec: Option<&GoalFactorSpec>, current: GoalFactor, d0: f64, diagonal: f64) -> Result<GoalFactor, ScenarioError> {
    let mut exponent = match current {
        GoalFactor::Power { exponent, .. } => exponent,
        _ => 2.0,
    };
    let mut kind = match current {
        GoalFactor::None => GoalFactorKindSpec::None,
        GoalFactor::Exponential { .. } => GoalFactorKindSpec::Exponential,
        GoalFactor::Power { .. } => GoalFactorKindSpec::Power,
    };
    let mut scale = None;
    if let Some(g) = spec {
        kind = g.kind.unwrap_or(kind);
        scale = g.scale.map(|s| within("planner.goal_factor.scale", s, 1e3 * diagonal)).transpose()?;
        if let Some(n) = g.exponent {
            exponent = within("planner.goal_factor.exponent", n, 16.0)?;
        }
    }
    Ok(match kind {
        GoalFactorKindSpec::None => GoalFactor::None,
        GoalFactorKindSpec::Exponential => GoalFactor::Exponential { scale: scale.unwrap_or(d0) },
        GoalFactorKindSpec::Power => GoalFactor::Power { scale: scale.unwrap_or(diagonal / 2.0), exponent },
    })
}

impl StallSpec {
    fn resolve(&self, p: &mut PlannerParams, defaults: &PlannerParams) -> Result<(), ScenarioError> {
        if let Some(v) = self.force_threshold {
            p.stall.force_threshold = non_negative("planner.stall.force_threshold", v, GAIN_FACTOR_LIMIT * defaults.stall.force_threshold)?;
        }
        if let Some(v) = self.window {
            p.stall.window = count("planner.stall.window", v, STALL_WINDOW_LIMIT)?;
        }
        if let Some(v) = self.fraction {
            p.stall.fraction = within("planner.stall.fraction", v, 1e3)?;
        }
        Ok(())
    }
}

/// The chain of `planner.escape.kind`: a name, `none`, or a list of at most four names.
fn resolve_chain(kinds: &NameOrList) -> Result<Vec<EscapeKind>, ScenarioError> {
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
                let all: Vec<&str> = std::iter::once("none").chain(EscapeKind::ALL.map(EscapeKind::name)).collect();
                let hint = match did_you_mean(name, all.iter().copied()) {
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
    Ok(chain)
}

/// Escape settings: the defaults for the resolved step and influence, the preset's chain and
/// placement, then the spec's overrides.
fn resolve_escape(spec: Option<&EscapeSpec>, p: &PlannerParams, diagonal: f64) -> Result<EscapeParams, ScenarioError> {
    let preset = p.escape;
    let mut ep = EscapeParams::defaults(p.step, p.field.repulsive.influence).with_chain(&preset.chain().collect::<Vec<_>>());
    ep.max_escapes = preset.max_escapes;
    ep.virtual_target.placement = preset.virtual_target.placement;
    let Some(e) = spec else { return Ok(ep) };
    if let Some(kinds) = &e.kind {
        ep = ep.with_chain(&resolve_chain(kinds)?);
    }
    if let Some(v) = e.max_escapes {
        if v > MAX_ESCAPES_LIMIT {
            return Err(ScenarioError::new("planner.escape.max_escapes", format!("must be <= {MAX_ESCAPES_LIMIT}, got {v}")));
        }
        ep.max_escapes = v as usize;
    }
    let vt = &mut ep.virtual_target;
    vt.placement = e.placement.unwrap_or(vt.placement);
    if let Some(v) = e.offset {
        vt.offset = within("planner.escape.offset", v, diagonal)?;
    }
    if let Some(v) = e.lateral {
        vt.lateral = within("planner.escape.lateral", v, 100.0)?;
    }
    if let Some(v) = e.gain {
        vt.gain = within("planner.escape.gain", v, 1e6)?;
    }
    if let Some(v) = e.hold_steps {
        vt.hold_steps = count("planner.escape.hold_steps", v, MAX_STEPS_LIMIT)?;
    }
    if let Some(v) = e.release_distance {
        vt.release_distance = within("planner.escape.release_distance", v, diagonal)?;
    }
    let bf = &mut ep.boundary;
    if let Some(v) = e.clearance {
        bf.clearance = within("planner.escape.clearance", v, diagonal)?;
    }
    if let Some(v) = e.lookahead {
        bf.lookahead = within("planner.escape.lookahead", v, diagonal)?;
    }
    bf.leave = e.leave.unwrap_or(bf.leave);
    bf.side = e.side.unwrap_or(bf.side);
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
    ep.random_walk.seed = e.seed.unwrap_or(ep.random_walk.seed);
    if let Some(v) = e.obstacle_radius {
        ep.virtual_obstacle.radius = within("planner.escape.obstacle_radius", v, diagonal)?;
    }
    if let Some(v) = e.obstacle_gain {
        ep.virtual_obstacle.gain = within("planner.escape.obstacle_gain", v, 1e6)?;
    }
    Ok(ep)
}

/// `smooth:` true, false or a margin in [0, L]; unset keeps the preset's choice (at the
/// resolved clearance).
fn resolve_smooth(spec: Option<SmoothSpec>, preset_smooths: bool, clearance: f64, diagonal: f64) -> Result<Option<f64>, ScenarioError> {
    Ok(match spec {
        None => preset_smooths.then_some(clearance),
        Some(SmoothSpec::On(on)) => on.then_some(clearance),
        Some(SmoothSpec::Margin(m)) => Some(non_negative("planner.smooth", m, diagonal)?),
    })
}
