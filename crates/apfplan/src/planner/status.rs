//! How a plan ended. Exactly one status per plan; `Reached` only when the goal was reached.

/// The outcome of a plan.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Status {
    /// The robot is within the goal tolerance.
    Reached,
    /// A step touched an obstacle or left the workspace (see `PlanResult::collision`).
    Collision,
    /// The robot stalled (zero force or oscillation) and no escape was left.
    LocalMinimum,
    /// Proven unreachable at the planner's settings: boundary following went all the way
    /// around the blocking obstacles (at its clearance) without a leave point, or the guided
    /// planner found no global path.
    Unreachable,
    /// The step budget ran out before any other outcome.
    MaxSteps,
}

impl Status {
    pub fn as_str(self) -> &'static str {
        match self {
            Status::Reached => "reached",
            Status::Collision => "collision",
            Status::LocalMinimum => "local_minimum",
            Status::Unreachable => "unreachable",
            Status::MaxSteps => "max_steps",
        }
    }
}

impl core::fmt::Display for Status {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.write_str(self.as_str())
    }
}
