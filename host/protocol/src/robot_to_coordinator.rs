//! Messages from a robot to the coordinator.

use serde::{Deserialize, Serialize};

use crate::coordinator_to_robot::PlanRevision;

/// What a robot says first: who it is, what it can do, where it is.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Hello {
    /// The protocol version the robot speaks ([`crate::PROTOCOL_VERSION`]).
    pub protocol_version: u32,
    /// Robot id.
    pub robot: String,
    /// Skills it has.
    pub skills: Vec<String>,
    /// Pose `(x, y, theta)`, metres and radians.
    pub pose: (f64, f64, f64),
    /// Battery, percent.
    pub battery: f64,
    /// `ready`, `busy`, `charging` or `offline`.
    pub state: String,
}

/// A trigger's answer at an adaptable task.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub enum TriggerOutcome {
    /// The trigger holds.
    Holds,
    /// The trigger does not hold.
    DoesNotHold,
    /// The trigger erred, trapped or ran out of fuel: counts as not holding.
    Error(String),
    /// Not evaluated: an earlier alternative held (without `--explain`).
    NotEvaluated,
}

/// One alternative's trigger answer.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub struct TriggerAnswer {
    /// The alternative.
    pub alternative: String,
    /// What its trigger said.
    pub outcome: TriggerOutcome,
    /// The trigger's own reason for its verdict (e.g. "inpatient bedridden,
    /// alone in patient_room"); empty when it erred or was not evaluated.
    pub reason: String,
}

/// Where a robot is in its plans (for heartbeats and `adaptask status`).
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct RobotReport {
    /// Simulation step the robot last saw.
    pub step: u64,
    /// Pose `(x, y, theta)`.
    pub pose: (f64, f64, f64),
    /// The step it is at, as text (`task go_to_kitchen`, `wait …`, `done`).
    pub current: String,
}

/// A message from a robot to the coordinator.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub enum RobotToCoordinator {
    /// The first message of a robot (repeated until answered).
    Hello(Hello),
    /// Liveness and progress, sent periodically.
    Heartbeat {
        /// Robot id.
        robot: String,
        /// Where it is.
        report: RobotReport,
    },
    /// Send the bytes of the plugin with this SHA-256.
    FetchPlugin {
        /// Robot id.
        robot: String,
        /// The component's SHA-256.
        sha256: String,
    },
    /// The robot holds revision `revision` of its plans and every plugin they name.
    Ready {
        /// Robot id.
        robot: String,
        /// The plan revision.
        revision: PlanRevision,
    },
    /// The robot reached adaptable task `task` and is evaluating its triggers:
    /// from now on its alternatives cannot change.
    Deciding {
        /// Robot id.
        robot: String,
        /// The adaptable task.
        task: String,
    },
    /// The robot decided adaptable task `task`.
    Decided {
        /// Robot id.
        robot: String,
        /// The adaptable task.
        task: String,
        /// The alternative chosen; `None`: no applicable alternative (the mission fails).
        alternative: Option<String>,
        /// Every trigger's answer, in selection order.
        answers: Vec<TriggerAnswer>,
    },
    /// The robot ran its main plan to the end.
    Done {
        /// Robot id.
        robot: String,
    },
    /// The robot failed; the mission fails with this reason.
    Failed {
        /// Robot id.
        robot: String,
        /// Why.
        reason: String,
    },
}
