//! The inventory: every robot that said hello, with what it last reported
//! (hello, heartbeats) and where it stands in the run.

use std::collections::BTreeMap;

use adaptask_mission::MissionFolder;
use adaptask_mission::model::{Pose, RobotState};
use adaptask_protocol::{Hello, PlanRevision, PluginRef, RobotReport};
use serde::{Deserialize, Serialize};

/// Where a robot of the inventory stands in the run.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum RobotPhase {
    /// Said hello; the coalition is not formed yet.
    Waiting,
    /// Plays a role of the coalition (got an `Assign`).
    Assigned,
    /// Not needed by the coalition (got a `Release`); a deploy may recruit it.
    Released,
    /// Ran its main plan to the end.
    Done,
    /// Reported a failure, or was lost (no heartbeat).
    Failed,
    /// Was lost, and its role went to another robot (`on_robot_loss`).
    Lost,
}

impl RobotPhase {
    /// As shown by `adaptask status`.
    pub fn as_str(self) -> &'static str {
        match self {
            RobotPhase::Waiting => "waiting",
            RobotPhase::Assigned => "assigned",
            RobotPhase::Released => "released",
            RobotPhase::Done => "done",
            RobotPhase::Failed => "failed",
            RobotPhase::Lost => "lost",
        }
    }
}

/// What the coordinator knows of one robot.
#[derive(Debug, Clone)]
pub(crate) struct RobotRecord {
    /// Skills it says it has.
    pub skills: Vec<String>,
    /// Battery, percent (from its hello).
    pub battery: f64,
    /// `ready`, `busy`, `charging` or `offline` (from its hello).
    pub state: String,
    /// Its last report (heartbeat); the pose starts as the hello's.
    pub report: RobotReport,
    /// The run's clock when it was last heard from.
    pub last_seen_s: f64,
    /// Where it stands.
    pub phase: RobotPhase,
    /// Its role, once assigned.
    pub role: Option<String>,
    /// The revision of the plans last sent to it (0: none).
    pub revision: PlanRevision,
    /// The revision it said it holds.
    pub ready: Option<PlanRevision>,
    /// The run's clock when it last said `Ready`.
    pub ready_at_s: Option<f64>,
    /// The plugins its plans need, as last sent.
    pub plugins: Vec<PluginRef>,
    /// Its tracing span (a child of the mission's).
    pub span: tracing::Span,
}

/// Robot id → record, for every robot that said hello.
#[derive(Debug, Default)]
pub(crate) struct Inventory {
    robots: BTreeMap<String, RobotRecord>,
}

impl Inventory {
    /// Records a hello (new robot, or a repeated hello refreshing its
    /// battery, state, skills and pose). Returns whether the robot is new.
    pub(crate) fn hello(&mut self, hello: &Hello, now_s: f64, parent: &tracing::Span) -> bool {
        match self.robots.get_mut(&hello.robot) {
            Some(record) => {
                record.skills = hello.skills.clone();
                record.battery = hello.battery;
                record.state = hello.state.clone();
                if record.phase == RobotPhase::Waiting {
                    record.report.pose = hello.pose;
                }
                record.last_seen_s = now_s;
                false
            }
            None => {
                let span = tracing::info_span!(parent: parent, "robot", id = %hello.robot);
                self.robots.insert(
                    hello.robot.clone(),
                    RobotRecord {
                        skills: hello.skills.clone(),
                        battery: hello.battery,
                        state: hello.state.clone(),
                        report: RobotReport {
                            step: 0,
                            pose: hello.pose,
                            current: "said hello".to_string(),
                            ..RobotReport::default()
                        },
                        last_seen_s: now_s,
                        phase: RobotPhase::Waiting,
                        role: None,
                        revision: 0,
                        ready: None,
                        ready_at_s: None,
                        plugins: Vec::new(),
                        span,
                    },
                );
                true
            }
        }
    }

    /// A record for a coalition robot that a resumed coordinator expects
    /// to rejoin: playing `role`, holding plans `revision`, last confirmed
    /// at `position` (the journal's). Its heartbeat watch starts at `now_s`.
    pub(crate) fn expect_rejoin(
        &mut self,
        robot: &adaptask_mission::model::Robot,
        role: &str,
        revision: PlanRevision,
        position: adaptask_protocol::PlanPosition,
        now_s: f64,
        parent: &tracing::Span,
    ) {
        let span = tracing::info_span!(parent: parent, "robot", id = %robot.id);
        self.robots.insert(
            robot.id.clone(),
            RobotRecord {
                skills: robot.skills.clone(),
                battery: robot.battery,
                state: robot.state.to_string(),
                report: RobotReport {
                    current: "expected to rejoin".to_string(),
                    position,
                    ..RobotReport::default()
                },
                last_seen_s: now_s,
                phase: RobotPhase::Assigned,
                role: Some(role.to_string()),
                revision,
                ready: Some(revision),
                ready_at_s: None,
                plugins: Vec::new(),
                span,
            },
        );
    }

    pub(crate) fn get(&self, robot: &str) -> Option<&RobotRecord> {
        self.robots.get(robot)
    }

    pub(crate) fn get_mut(&mut self, robot: &str) -> Option<&mut RobotRecord> {
        self.robots.get_mut(robot)
    }

    pub(crate) fn contains(&self, robot: &str) -> bool {
        self.robots.contains_key(robot)
    }

    /// Every robot, by id.
    pub(crate) fn iter(&self) -> impl Iterator<Item = (&String, &RobotRecord)> {
        self.robots.iter()
    }

    /// Robots in `phase`, by id.
    pub(crate) fn in_phase(&self, phase: RobotPhase) -> Vec<String> {
        self.robots
            .iter()
            .filter(|(_, r)| r.phase == phase)
            .map(|(id, _)| id.clone())
            .collect()
    }

    /// Writes what the robots reported into the folder's robot list
    /// (battery, state, pose as coordinates) for coalition formation. Robots
    /// of `robots.yaml` that did not say hello are marked offline: nobody
    /// can be assigned a robot that is not there.
    pub(crate) fn apply_to(&self, folder: &mut MissionFolder) {
        for robot in &mut folder.robots {
            match self.robots.get(&robot.id) {
                Some(record) => {
                    robot.battery = record.battery;
                    robot.state = parse_state(&record.state);
                    let (x, y, theta) = record.report.pose;
                    robot.pose = Pose::Coordinates { x, y, theta };
                }
                None => robot.state = RobotState::Offline,
            }
        }
    }

    /// The first assigned robot (by id) silent for longer than its
    /// timeout, with how long it has been silent: `running_s` once it holds
    /// the latest revision of its plans, `setup_s` while it fetches and
    /// loads them (loading plugins may hold a robot's heartbeats back).
    pub(crate) fn lost(&self, now_s: f64, running_s: f64, setup_s: f64) -> Option<(String, f64)> {
        self.robots
            .iter()
            .filter(|(_, r)| r.phase == RobotPhase::Assigned)
            .map(|(id, r)| {
                let timeout = if r.ready == Some(r.revision) {
                    running_s
                } else {
                    setup_s
                };
                (id, now_s - r.last_seen_s, timeout)
            })
            .find(|(_, silence, timeout)| silence > timeout)
            .map(|(id, silence, _)| (id.clone(), silence))
    }
}

/// A hello's state text as a [`RobotState`]; anything unknown is offline.
pub(crate) fn parse_state(state: &str) -> RobotState {
    match state {
        "ready" => RobotState::Ready,
        "busy" => RobotState::Busy,
        "charging" => RobotState::Charging,
        _ => RobotState::Offline,
    }
}
