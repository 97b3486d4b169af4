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

/// A running robot's answer to [`crate::CoordinatorToRobot::Rejoin`]:
/// everything a resumed coordinator needs to go on without re-sending
/// what the robot already has or did (protocol version 7).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Rejoin {
    /// Who it is, as in its hello.
    pub hello: Hello,
    /// The mission whose plans it holds (empty when it holds none).
    pub mission: String,
    /// Its role (`None`: released, it holds no plans).
    pub role: Option<String>,
    /// The plan revision it holds.
    pub revision: PlanRevision,
    /// Whether it holds every plugin of that revision (it sent `Ready`
    /// for it); if not, it is still fetching and sends `Ready` when done.
    pub ready: bool,
    /// Where it is in its plans.
    pub report: RobotReport,
    /// Adaptable task → the alternative chosen there, every choice it knows.
    pub choices: std::collections::BTreeMap<String, String>,
    /// The adaptable task it waits at for `Decide`, if any.
    pub deciding: Option<String>,
    /// Whether it ran its main plan to the end.
    pub done: bool,
    /// Why it stopped, if it failed or its mission was cancelled.
    pub failed: Option<String>,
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
    /// What it does or waits for, since when (protocol version 5).
    pub activity: Activity,
    /// How far it is in its plans: the steps it has taken (protocol version 6).
    pub position: PlanPosition,
    /// The objects of the world it holds, by name (protocol version 6).
    pub holds: Vec<String>,
}

/// How far a robot is in its local plans: what a replacement resumes from.
/// Every step before the position is done (a send was sent, a wait satisfied).
#[derive(Debug, Clone, PartialEq, Eq, Default, Serialize, Deserialize)]
pub struct PlanPosition {
    /// Steps of the main plan taken. While `within` is set, the step before
    /// is the adaptable task or adaptation wait whose alternative runs.
    pub main: u32,
    /// The local adaptation plan being run, if any.
    pub within: Option<AlternativePosition>,
}

/// Where a robot is in the local adaptation plan of a chosen alternative.
#[derive(Debug, Clone, PartialEq, Eq, Default, Serialize, Deserialize)]
pub struct AlternativePosition {
    /// The adaptable task it was chosen at.
    pub task: String,
    /// The alternative.
    pub alternative: String,
    /// Steps of its local plan taken.
    pub next: u32,
}

/// What a robot does now and since which simulation step: what the
/// coordinator names when a run is stuck (a failure on the time bound or a
/// lost robot, `run --explain`).
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub struct Activity {
    /// What it does.
    pub doing: Doing,
    /// The task of its own plans it is in: the task it runs; for a wait, the
    /// next task of the plan it is in (the wait holds that task back), or
    /// the adaptable task at the end of an alternative's local plan; `None`
    /// at the end of its main plan or before it has one.
    pub task: Option<String>,
    /// The alternative whose local adaptation plan it is in, if any.
    pub alternative: Option<String>,
    /// The simulation step at which it began.
    pub since_step: u64,
}

/// The kinds of [`Activity`].
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub enum Doing {
    /// Nothing of a plan: not assigned yet, released, done, failed or cancelled.
    #[default]
    Nothing,
    /// Waits for plugins its plans name, fetched from the coordinator.
    FetchesPlugins {
        /// How many are still missing.
        missing: u32,
    },
    /// Runs the skill of its task.
    Runs {
        /// The mission's skill.
        skill: String,
        /// What the skill has the robot do in the world now.
        motion: Motion,
    },
    /// A sync wait: robot `robot` must say that its task `task` is done.
    WaitsForRobot {
        /// The robot awaited.
        robot: String,
        /// Its task.
        task: String,
    },
    /// A human task: waits for the world event `event`.
    WaitsForEvent {
        /// The human task.
        task: String,
        /// The not-managed role doing it.
        role: Option<String>,
        /// The event that says it is done.
        event: String,
        /// The task's `timeout_s`, if it has one.
        timeout_s: Option<f64>,
    },
    /// An adaptation wait: waits for the choice made at adaptable task `task`.
    WaitsForChoice {
        /// The adaptable task.
        task: String,
    },
    /// At adaptable task `task`: waits for the coordinator's `Decide`.
    WaitsForDecide {
        /// The adaptable task.
        task: String,
    },
    /// Would tell robot `to` that task `task` is done, but `to` does not listen.
    Sends {
        /// The robot to tell.
        to: String,
        /// The task done.
        task: String,
    },
}

/// What a running skill has the robot do in the world.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
pub enum Motion {
    /// Nothing the robot host sees (the skill waits or computes).
    #[default]
    None,
    /// Drives to a place of the map.
    DrivesTo {
        /// The place.
        place: String,
    },
    /// Drives to a point.
    DrivesToPoint {
        /// x, metres.
        x: f64,
        /// y, metres.
        y: f64,
    },
    /// Does a data action of the map on an object, awaiting the world's answer.
    Acts {
        /// The action (`pick`, `open`, …).
        action: String,
        /// The object.
        object: String,
    },
}

/// A message from a robot to the coordinator.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub enum RobotToCoordinator {
    /// The first message of a robot (repeated until answered).
    Hello(Hello),
    /// The answer to a resumed coordinator's `Rejoin`.
    Rejoined(Box<Rejoin>),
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
    /// The robot cannot go on with its plans (its battery fell below the
    /// mission's minimum): it stopped where it is and is idle. The
    /// coordinator loses it as a robot whose heartbeats stop, and
    /// `on_robot_loss` applies (protocol version 8).
    Unable {
        /// Robot id.
        robot: String,
        /// Why, e.g. `battery 19.9 % is below the mission's 20 % minimum`.
        reason: String,
        /// Its battery now, percent.
        battery: f64,
    },
}

impl RobotToCoordinator {
    /// The robot that sends it (each message names its robot).
    pub fn robot(&self) -> &str {
        match self {
            RobotToCoordinator::Hello(hello) => &hello.robot,
            RobotToCoordinator::Rejoined(rejoin) => &rejoin.hello.robot,
            RobotToCoordinator::Heartbeat { robot, .. }
            | RobotToCoordinator::FetchPlugin { robot, .. }
            | RobotToCoordinator::Ready { robot, .. }
            | RobotToCoordinator::Deciding { robot, .. }
            | RobotToCoordinator::Decided { robot, .. }
            | RobotToCoordinator::Done { robot }
            | RobotToCoordinator::Failed { robot, .. }
            | RobotToCoordinator::Unable { robot, .. } => robot,
        }
    }
}
