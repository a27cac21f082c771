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
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "kebab-case")]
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
    /// Remove the virtual target after this many steps...
    pub hold_steps: usize,
    /// ...or once the robot is this far from the stall point.
    pub release_distance: f64,
}

/// The escape strategies (one interface: a stall in, steps or a reshaped field out).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum EscapeKind {
    /// The paper's virtual target point near the goal (§3.2).
    VirtualTarget,
    /// Follow the boundary of the blocking obstacles at a set clearance; leave by the
    /// distance-decrease or the Bug2 rule.
    BoundaryFollowing,
    /// A seeded random walk of growing length (Barraquand & Latombe).
    RandomWalk,
    /// A permanent repulsive virtual obstacle at the stall point (the field is reshaped).
    VirtualObstacle,
}

impl EscapeKind {
    pub const ALL: [EscapeKind; 4] = [EscapeKind::VirtualTarget, EscapeKind::BoundaryFollowing, EscapeKind::RandomWalk, EscapeKind::VirtualObstacle];

    pub fn name(self) -> &'static str {
        match self {
            EscapeKind::VirtualTarget => "virtual-target",
            EscapeKind::BoundaryFollowing => "boundary-following",
            EscapeKind::RandomWalk => "random-walk",
            EscapeKind::VirtualObstacle => "virtual-obstacle",
        }
    }

    pub fn from_name(s: &str) -> Option<EscapeKind> {
        EscapeKind::ALL.into_iter().find(|k| k.name() == s)
    }

    /// One line that says what the strategy does.
    pub fn summary(self) -> &'static str {
        match self {
            EscapeKind::VirtualTarget => "the paper's virtual target point near the goal (section 3.2)",
            EscapeKind::BoundaryFollowing => "follow the blocking boundary at a set clearance; leave by distance decrease or Bug2",
            EscapeKind::RandomWalk => "seeded random walks of growing length (Barraquand-Latombe)",
            EscapeKind::VirtualObstacle => "a permanent repulsive virtual obstacle at the stall point",
        }
    }
}

/// When boundary following hands back to the field.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum LeaveRule {
    /// Closer to the goal than the stall point by a step, with a clear straight line toward
    /// the goal for `lookahead` (a distance-decrease rule, as in DistBug).
    Distance,
    /// Bug2: back on the line from the stall point to the goal, closer to the goal than the
    /// stall point, with a clear line toward the goal.
    Bug2,
}

/// Which way boundary following turns.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum TurnSide {
    /// Look ahead: follow both sides (obstacles frozen) and take the one that reaches a leave
    /// point first; when neither does, the side whose tangent makes the smaller angle with
    /// the direction to the goal (ties: left). A repeated stall at the same place keeps the
    /// side.
    Auto,
    /// Obstacle on the robot's left (counter-clockwise around it).
    Left,
    /// Obstacle on the robot's right (clockwise around it).
    Right,
}

/// Boundary following.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BoundaryParams {
    /// The clearance kept while following (distance to the obstacles minus the robot radius);
    /// never undercut once reached (before that, never below half the clearance at the stall).
    pub clearance: f64,
    pub leave: LeaveRule,
    pub side: TurnSide,
    /// Length of the straight line toward the goal that must be clear to leave.
    pub lookahead: f64,
}

/// Random walks of growing length.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RandomWalkParams {
    /// Steps of the first walk.
    pub steps: usize,
    /// Each repeated stall at the same place multiplies the walk length by this.
    pub growth: f64,
    /// Seed of the walk (ChaCha8): the same seed gives the same walk.
    pub seed: u64,
}

/// Virtual obstacles.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct VirtualObstacleParams {
    /// Influence radius d_v of a virtual obstacle.
    pub radius: f64,
    /// Its push at the stall point relative to the attraction there.
    pub gain: f64,
}

/// What the planner does on a stall: the strategies in order (the first on a new stall, the
/// next when the robot stalls again near the previous stall point), with each one's settings.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct EscapeParams {
    chain: [Option<EscapeKind>; 4],
    /// Give up (status `local_minimum`) after this many escapes without progress: without a
    /// stall nearer the goal than every earlier one by more than the influence distance.
    pub max_escapes: usize,
    pub virtual_target: VirtualTargetParams,
    pub boundary: BoundaryParams,
    pub random_walk: RandomWalkParams,
    pub virtual_obstacle: VirtualObstacleParams,
}

impl EscapeParams {
    /// Defaults for a step `s`, influence `d0` and no strategy.
    pub fn defaults(step: f64, d0: f64) -> Self {
        EscapeParams {
            chain: [None; 4],
            max_escapes: 20,
            virtual_target: VirtualTargetParams::defaults(Placement::GoalOffset, step, d0),
            boundary: BoundaryParams { clearance: 0.1 * d0, leave: LeaveRule::Distance, side: TurnSide::Auto, lookahead: 0.5 * d0 },
            random_walk: RandomWalkParams { steps: 100, growth: 2.0, seed: 0 },
            virtual_obstacle: VirtualObstacleParams { radius: 0.5 * d0, gain: 2.0 },
        }
    }

    /// The same settings with this chain of strategies (at most four; extra ones dropped).
    pub fn with_chain(mut self, kinds: &[EscapeKind]) -> Self {
        self.chain = [None; 4];
        for (slot, &k) in self.chain.iter_mut().zip(kinds) {
            *slot = Some(k);
        }
        self
    }

    /// The strategies in order.
    pub fn chain(&self) -> impl Iterator<Item = EscapeKind> + '_ {
        self.chain.iter().map_while(|k| *k)
    }

    pub fn is_none(&self) -> bool {
        self.chain[0].is_none()
    }

    /// The strategy for the `level`-th consecutive stall at one place (the last one repeats).
    pub fn at_level(&self, level: usize) -> Option<EscapeKind> {
        let n = self.chain().count();
        if n == 0 {
            None
        } else {
            self.chain[level.min(n - 1)]
        }
    }

    pub fn has(&self, kind: EscapeKind) -> bool {
        self.chain().any(|k| k == kind)
    }
}

/// A global path followed by a moving carrot (the `guided` planner).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GuideParams {
    /// Arc length of the carrot ahead of the robot's projection on the global path.
    pub lookahead: f64,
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
    pub escape: EscapeParams,
    /// `Some`: the `guided` planner — attraction toward a carrot on the global shortest path
    /// instead of toward the goal (not a pure potential-field planner).
    pub guide: Option<GuideParams>,
    /// Shortcut a reached path afterwards (static worlds only) with this extra clearance
    /// margin, resampled at the step length — path simplification, as OMPL applies to its
    /// sampling planners' solutions.
    pub smooth: Option<f64>,
}

/// The named presets. A preset is only a set of defaults.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Preset {
    /// Quadratic attraction, `paper` repulsion, no goal factor, no escape.
    Traditional,
    /// Traditional + the exponential goal factor (paper §3.1).
    Improved,
    /// Improved + the virtual target (paper §3.2): the paper's full method.
    Paper,
    /// The paper's method with the generalized (lateral) virtual-target placement.
    PaperLateral,
    /// Quadratic attraction with Khatib's repulsion.
    Khatib,
    /// Khatib's repulsion × the power goal factor (Ge & Cui 2000).
    GeCui,
    /// Improved + boundary following on stalls.
    ImprovedBoundary,
    /// The paper's virtual target first, boundary following when the robot stalls again there.
    PaperBoundary,
    /// `paper+boundary`, then the reached path shortcut (static worlds).
    PaperBoundarySmooth,
    /// Improved + random walks of growing length.
    ImprovedRandomWalk,
    /// Improved + virtual obstacles at stall points.
    ImprovedVirtualObstacle,
    /// Not pure APF: the global shortest path cut into a carrot that the improved field
    /// tracks, with boundary following on stalls.
    Guided,
}

impl Preset {
    /// The planner used when a scenario names none: the paper's full method.
    pub const DEFAULT: Preset = Preset::Paper;

    pub const ALL: [Preset; 12] = [
        Preset::Traditional,
        Preset::Improved,
        Preset::Paper,
        Preset::PaperLateral,
        Preset::Khatib,
        Preset::GeCui,
        Preset::ImprovedBoundary,
        Preset::PaperBoundary,
        Preset::PaperBoundarySmooth,
        Preset::ImprovedRandomWalk,
        Preset::ImprovedVirtualObstacle,
        Preset::Guided,
    ];

    pub fn name(self) -> &'static str {
        PRESET_NAMES[self as usize]
    }

    pub fn from_name(s: &str) -> Option<Preset> {
        Preset::ALL.into_iter().find(|p| p.name() == s)
    }

    /// Whether the preset is a pure potential-field planner (everything but `guided`).
    pub fn is_pure_apf(self) -> bool {
        self != Preset::Guided
    }

    /// One line that says what the preset is.
    pub fn summary(self) -> &'static str {
        match self {
            Preset::Traditional => "quadratic attraction + paper repulsion (eqs. 1-4), no goal factor, no escape",
            Preset::Improved => "traditional + exponential goal factor 1-exp(-rho_g^2/sigma^2) (eq. 6, corrected)",
            Preset::Paper => "improved + virtual target near the goal on stalls (the paper's full method)",
            Preset::PaperLateral => "paper with the lateral virtual-target placement (lambda*rho_g from the goal, sides alternate)",
            Preset::Khatib => "quadratic attraction + Khatib repulsion 1/2 eta (1/rho - 1/d0)^2",
            Preset::GeCui => "Khatib repulsion x power goal factor (rho_g/sigma)^2 (Ge & Cui 2000)",
            Preset::ImprovedBoundary => "improved + boundary following at a set clearance on stalls (distance-decrease leave rule)",
            Preset::PaperBoundary => "paper's virtual target first, boundary following when the robot stalls there again",
            Preset::PaperBoundarySmooth => "paper+boundary, then the reached path shortcut (exact swept test, static worlds)",
            Preset::ImprovedRandomWalk => "improved + seeded random walks of growing length on stalls (Barraquand-Latombe)",
            Preset::ImprovedVirtualObstacle => "improved + a permanent repulsive virtual obstacle at each stall point",
            Preset::Guided => "NOT pure APF: a global tangent-graph path (or Lazy Theta* on a map) tracked by the improved field via a carrot, repulsion capped to its corridor, the path itself where tracking fails",
        }
    }

    /// The preset's parameters for a workspace whose diagonal is `diagonal`: lengths scale
    /// with the workspace (step L/300, influence L/15, goal tolerance = step, σ = d0 for the
    /// exponential factor and L/2 for the power factor), and
    /// the repulsive gain so that repulsion at d0/4 balances attraction at L/4.
    pub fn params(self, diagonal: f64) -> PlannerParams {
        use EscapeKind::*;
        let l = diagonal;
        let step = l / 300.0;
        let d0 = l / 15.0;
        let k = 1.0;
        let eta = k * (l / 4.0) * (d0 / 4.0).powi(3);
        let exponential = GoalFactor::Exponential { scale: d0 };
        let escape = EscapeParams::defaults(step, d0);
        let (repulsive_kind, goal_factor, chain): (_, _, &[EscapeKind]) = match self {
            Preset::Traditional => (RepulsiveKind::Paper, GoalFactor::None, &[]),
            Preset::Improved => (RepulsiveKind::Paper, exponential, &[]),
            Preset::Paper | Preset::PaperLateral => (RepulsiveKind::Paper, exponential, &[VirtualTarget]),
            Preset::Khatib => (RepulsiveKind::Khatib, GoalFactor::None, &[]),
            // σ = L/2 keeps (ρ_g/σ)² within a few units across the workspace.
            Preset::GeCui => (RepulsiveKind::Khatib, GoalFactor::Power { scale: l / 2.0, exponent: 2.0 }, &[]),
            Preset::ImprovedBoundary | Preset::Guided => (RepulsiveKind::Paper, exponential, &[BoundaryFollowing]),
            Preset::PaperBoundary | Preset::PaperBoundarySmooth => (RepulsiveKind::Paper, exponential, &[VirtualTarget, BoundaryFollowing]),
            Preset::ImprovedRandomWalk => (RepulsiveKind::Paper, exponential, &[RandomWalk]),
            Preset::ImprovedVirtualObstacle => (RepulsiveKind::Paper, exponential, &[VirtualObstacle]),
        };
        let mut escape = escape.with_chain(chain);
        if self == Preset::PaperLateral {
            escape.virtual_target.placement = Placement::Lateral;
        }
        if self == Preset::ImprovedVirtualObstacle {
            escape.max_escapes = 100;
        }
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
            guide: (self == Preset::Guided).then_some(GuideParams { lookahead: 3.0 * step }),
            smooth: (self == Preset::PaperBoundarySmooth).then_some(0.01 * d0),
        }
    }
}

impl VirtualTargetParams {
    /// Defaults for a step `s` and influence `d0`: ε = s/2 (about 1 in the paper's 450×360
    /// workspace, its "ε ≤ 1"), λ = 0.5, k_v = 5·k, held for 80 steps or d0.
    pub fn defaults(placement: Placement, step: f64, d0: f64) -> Self {
        VirtualTargetParams { placement, offset: 0.5 * step, lateral: 0.5, gain: 5.0, hold_steps: 80, release_distance: d0 }
    }
}

impl serde::Serialize for Preset {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        s.serialize_str(self.name())
    }
}

impl<'de> serde::Deserialize<'de> for Preset {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let name = String::deserialize(d)?;
        Preset::from_name(&name).ok_or_else(|| serde::de::Error::unknown_variant(&name, &PRESET_NAMES))
    }
}

/// The presets' names, in [`Preset::ALL`]'s order.
pub const PRESET_NAMES: [&str; 12] = [
    "traditional",
    "improved",
    "paper",
    "paper-lateral",
    "khatib",
    "ge-cui",
    "improved+boundary",
    "paper+boundary",
    "paper+boundary+smooth",
    "improved+random-walk",
    "improved+virtual-obstacle",
    "guided",
];
