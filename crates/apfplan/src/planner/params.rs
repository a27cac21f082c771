//! Planner parameters: one struct in, resolved from a preset and the scenario's overrides.

use crate::field::{AttractiveKind, AttractiveParams, FieldParams, GoalFactor, RepulsiveKind, RepulsiveParams};

/// How the robot moves along the force.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Motion {
    /// p ← p + min(s, ρ_g)·F/|F|: a fixed step along the force direction.
    Step,
    /// p ← p + α·F, the displacement clipped to min(s, ρ_g).
    Gradient { alpha: f64 },
}

/// When the robot counts as stalled (in a local minimum or oscillating).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StallParams {
    /// |F| below this is a stall.
    pub force_threshold: f64,
    /// Window W (steps) of the oscillation test.
    pub window: usize,
    /// Stalled when the net displacement over W steps is below `fraction`·W·step.
    pub fraction: f64,
}

/// Where the paper's virtual target is placed when a stall is detected.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Placement {
    /// Paper-literal: at distance `offset` (ε) from the goal, perpendicular to the
    /// robot–goal line, on the side with more clearance.
    GoalOffset,
    /// Generalized: at distance `lateral`·ρ_g from the goal, perpendicular to the
    /// robot–goal line, on the side with more clearance; repeated stalls alternate sides.
    Lateral,
}

/// The paper's virtual-target escape (§3.2).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct VirtualTargetParams {
    pub placement: Placement,
    /// ε for `GoalOffset`.
    pub offset: f64,
    /// λ for `Lateral`.
    pub lateral: f64,
    /// k_v / k: gain of the virtual target relative to the attractive gain.
    pub gain: f64,
    /// Give up (status `local_minimum`) after this many escapes.
    pub max_escapes: usize,
    /// Remove the virtual target after this many steps...
    pub hold_steps: usize,
    /// ...or once the robot is this far from the stall point.
    pub release_distance: f64,
}

/// What the planner does on a stall.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Escape {
    /// Stop with `local_minimum`.
    None,
    VirtualTarget(VirtualTargetParams),
}

/// Everything a plan needs besides the world, the start and the goal.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PlannerParams {
    /// Step length s.
    pub step: f64,
    /// Every plan ends within this many steps.
    pub max_steps: usize,
    /// Reached when ρ_g ≤ this.
    pub goal_tolerance: f64,
    pub motion: Motion,
    pub field: FieldParams,
    pub stall: StallParams,
    pub escape: Escape,
}

/// The named presets. A preset is only a set of defaults.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Preset {
    /// Quadratic attraction, `paper` repulsion, no goal factor, no escape.
    Traditional,
    /// Traditional + the exponential goal factor (paper §3.1).
    Improved,
    /// Improved + the virtual target (paper §3.2): the paper's full method.
    Paper,
    /// Quadratic attraction with Khatib's repulsion.
    Khatib,
    /// Khatib's repulsion × the power goal factor (Ge & Cui 2000).
    GeCui,
}

impl Preset {
    pub const ALL: [Preset; 5] = [Preset::Traditional, Preset::Improved, Preset::Paper, Preset::Khatib, Preset::GeCui];

    pub fn name(self) -> &'static str {
        match self {
            Preset::Traditional => "traditional",
            Preset::Improved => "improved",
            Preset::Paper => "paper",
            Preset::Khatib => "khatib",
            Preset::GeCui => "ge-cui",
        }
    }

    pub fn from_name(s: &str) -> Option<Preset> {
        Preset::ALL.into_iter().find(|p| p.name() == s)
    }

    /// One line that says what the preset is.
    pub fn summary(self) -> &'static str {
        match self {
            Preset::Traditional => "quadratic attraction + paper repulsion (eqs. 1-4), no goal factor, no escape",
            Preset::Improved => "traditional + exponential goal factor 1-exp(-rho_g^2/sigma^2) (eq. 6, corrected)",
            Preset::Paper => "improved + virtual target near the goal on stalls (the paper's full method)",
            Preset::Khatib => "quadratic attraction + Khatib repulsion 1/2 eta (1/rho - 1/d0)^2",
            Preset::GeCui => "Khatib repulsion x power goal factor (rho_g/sigma)^2 (Ge & Cui 2000)",
        }
    }

    /// The preset's parameters for a workspace whose diagonal is `diagonal`: lengths scale
    /// with the workspace (step L/300, influence L/15, goal tolerance = step, σ = d0 for the
    /// exponential factor and L/2 for the power factor), and
    /// the repulsive gain so that repulsion at d0/4 balances attraction at L/4.
    pub fn params(self, diagonal: f64) -> PlannerParams {
        let l = diagonal;
        let step = l / 300.0;
        let d0 = l / 15.0;
        let k = 1.0;
        let eta = k * (l / 4.0) * (d0 / 4.0).powi(3);
        let (repulsive_kind, goal_factor, escape) = match self {
            Preset::Traditional => (RepulsiveKind::Paper, GoalFactor::None, Escape::None),
            Preset::Improved => (RepulsiveKind::Paper, GoalFactor::Exponential { scale: d0 }, Escape::None),
            Preset::Paper => (
                RepulsiveKind::Paper,
                GoalFactor::Exponential { scale: d0 },
                Escape::VirtualTarget(VirtualTargetParams::defaults(Placement::GoalOffset, step, d0)),
            ),
            Preset::Khatib => (RepulsiveKind::Khatib, GoalFactor::None, Escape::None),
            // σ = L/2 keeps (ρ_g/σ)² within a few units across the workspace.
            Preset::GeCui => (RepulsiveKind::Khatib, GoalFactor::Power { scale: l / 2.0, exponent: 2.0 }, Escape::None),
        };
        // Khatib's potential is (1/ρ − 1/d0)² instead of 1/ρ² − 1/d0²: the same η gives the
        // same force as ρ → 0.
        PlannerParams {
            step,
            max_steps: 5000,
            goal_tolerance: step,
            motion: Motion::Step,
            field: FieldParams {
                attractive: AttractiveParams { kind: AttractiveKind::Quadratic, gain: k },
                repulsive: RepulsiveParams { kind: repulsive_kind, gain: eta, influence: d0, velocity_gain: 0.0 },
                goal_factor,
            },
            stall: StallParams { force_threshold: 1e-9 * k * l, window: 20, fraction: 0.1 },
            escape,
        }
    }
}

impl VirtualTargetParams {
    /// Defaults for a step `s` and influence `d0`: ε = s/2 (about 1 in the paper's 450×360
    /// workspace, its "ε ≤ 1"), λ = 0.5, k_v = 5·k, 20 escapes, held for 80 steps or d0.
    pub fn defaults(placement: Placement, step: f64, d0: f64) -> Self {
        VirtualTargetParams {
            placement,
            offset: 0.5 * step,
            lateral: 0.5,
            gain: 5.0,
            max_escapes: 20,
            hold_steps: 80,
            release_distance: d0,
        }
    }
}
