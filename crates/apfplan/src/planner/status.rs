//! How a plan ended. Exactly one status per plan; `Reached` only when the goal was reached.

/// The outcome of a plan.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Status {
    /// The robot is within the goal tolerance.
    Reached,
    /// A step touched an obstacle or left the workspace (see `PlanResult::collision`).
    Collision,
    /// The robot stalled (zero force or oscillation) and no escape was left.
    LocalMinimum,
    /// Proven unreachable: an escape (boundary following around a closed boundary) or the
    /// guide stage claimed it, and the independent connectivity check
    /// ([`crate::shortest_path::provably_disconnected`]) proves that the robot's and the
    /// goal's free-space components differ.
    Unreachable,
    /// The step budget ran out before any other outcome.
    MaxSteps,
}

impl Status {
    /// Every status, in the catalogue's order.
    pub const ALL: [Status; 5] = [Status::Reached, Status::Collision, Status::LocalMinimum, Status::Unreachable, Status::MaxSteps];

    /// One line that says what the status means.
    pub fn summary(self) -> &'static str {
        match self {
            Status::Reached => "the robot reached the goal: the last path point is the goal itself",
            Status::Collision => "a step touched an obstacle or left the workspace",
            Status::LocalMinimum => "the robot stalled (vanishing force or oscillation) and no escape was left",
            Status::Unreachable => "proven unreachable: the robot's and the goal's free-space components differ",
            Status::MaxSteps => "the step budget ran out first",
        }
    }

    pub fn from_name(s: &str) -> Option<Status> {
        Status::ALL.into_iter().find(|k| k.as_str() == s)
    }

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
