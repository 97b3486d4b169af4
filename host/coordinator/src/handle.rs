//! Handling each message a robot sends the coordinator.
//!
//! - `Hello`: refused for another protocol version (naming both) or a robot
//!   not in `robots.yaml`; otherwise kept in the inventory. A repeated hello
//!   is answered again: its assignment (rebuilt from the current plans, at
//!   the revision it has), its release, or — once the mission ended — a cancel.
//!   Refusing a robot the coordinator waits for fails the mission (the
//!   coalition could never form).
//! - `FetchPlugin`: answered with a `PluginOffer`. A hash the coordinator
//!   never offered cannot be answered; a coalition robot asking for one could
//!   never hold its plans, so the mission fails with that reason rather than
//!   hang (a robot outside the coalition is only warned about).
//! - `Ready`, `Heartbeat`: recorded (status, watchdogs).
//! - `Deciding`: the task is marked decided — deploys to it are refused from
//!   now on — and the robot gets `Decide`, its go-ahead to evaluate the
//!   triggers (every update sent before has reached it, in order).
//! - `Decided`: every trigger answer and the choice are logged; no choice
//!   fails the mission.
//! - `Done` from every coalition robot completes the mission; `Failed` fails it.

use adaptask_protocol::{
    CoordinatorToRobot, Hello, Message, PROTOCOL_VERSION, PluginOffer, RobotReport,
    RobotToCoordinator, TriggerAnswer, TriggerOutcome,
};

use crate::coordinator::{Coordinator, Decision, Outcome, Stage, robot_list};
use crate::distribution::assignment;
use crate::inventory::RobotPhase;

impl Coordinator {
    pub(crate) fn on_message(&mut self, message: Message) {
        let message = match message {
            Message::RobotToCoordinator(m) => m,
            Message::RobotToRobot(m) => {
                tracing::debug!(
                    ?m,
                    "a robot-to-robot message reached the coordinator; ignored"
                );
                return;
            }
            Message::CoordinatorToRobot(m) => {
                self.warn(
                    None,
                    format!(
                        "a coordinator-to-robot message reached the coordinator; ignored: {m:?}"
                    ),
                );
                return;
            }
        };
        let robot = message.robot().to_string();
        let span = self
            .inventory
            .get(&robot)
            .map_or_else(tracing::Span::none, |r| r.span.clone());
        let _entered = span.enter();
        match message {
            RobotToCoordinator::Hello(hello) => self.on_hello(hello),
            RobotToCoordinator::Rejoined(rejoin) => self.on_rejoined(*rejoin),
            RobotToCoordinator::Heartbeat { .. } if !self.inventory.contains(&robot) => {
                self.ask_rejoin(&robot);
            }
            _ if !self.inventory.contains(&robot) => {
                tracing::debug!(
                    robot,
                    "a message from a robot that did not say hello; ignored"
                );
            }
            RobotToCoordinator::Heartbeat { report, .. } => self.on_heartbeat(&robot, report),
            RobotToCoordinator::FetchPlugin { sha256, .. } => self.on_fetch(&robot, &sha256),
            RobotToCoordinator::Ready { revision, .. } => {
                self.seen(&robot);
                if let Some(record) = self.inventory.get_mut(&robot) {
                    record.ready = record.ready.max(Some(revision));
                    record.ready_at_s = Some(self.now_s);
                }
                self.info(Some(&robot), format!("holds plan revision {revision}"));
            }
            RobotToCoordinator::Deciding { task, .. } => self.on_deciding(&robot, task),
            RobotToCoordinator::Decided {
                task,
                alternative,
                answers,
                ..
            } => self.on_decided(&robot, task, alternative, answers),
            RobotToCoordinator::Done { .. } => self.on_done(&robot),
            RobotToCoordinator::Failed { reason, .. } => {
                self.seen(&robot);
                if let Some(record) = self.inventory.get_mut(&robot) {
                    record.phase = RobotPhase::Failed;
                    record.report.current = format!("failed: {reason}");
                }
                self.warn(Some(&robot), format!("failed: {reason}"));
                self.fail(format!("robot `{robot}`: {reason}"), Some(&robot));
            }
            RobotToCoordinator::Unable {
                reason, battery, ..
            } => self.on_unable(&robot, &reason, battery),
        }
    }

    /// A robot cannot go on (its battery fell below the minimum): a
    /// coalition robot still playing its role is lost, and stays idle with
    /// its battery as it said (so that it qualifies for no role it cannot
    /// finish); any other robot is only noted.
    fn on_unable(&mut self, robot: &str, reason: &str, battery: f64) {
        self.seen(robot);
        let Some(record) = self.inventory.get_mut(robot) else {
            return;
        };
        record.battery = battery;
        let playing = record.phase == RobotPhase::Assigned;
        if !playing || self.outcome.is_some() {
            self.info(Some(robot), format!("unable: {reason}"));
            return;
        }
        self.lose(
            robot,
            &format!("it reported that it cannot go on: {reason}"),
        );
        if let Some(record) = self.inventory.get_mut(robot)
            && record.phase == RobotPhase::Lost
        {
            // It is not coming back: it heartbeats on, idle, where it stopped.
            record.phase = RobotPhase::Released;
            record.report.current = format!("unable: {reason}");
        }
    }

    fn seen(&mut self, robot: &str) {
        let now_s = self.now_s;
        if let Some(record) = self.inventory.get_mut(robot) {
            record.last_seen_s = now_s;
        }
    }

    fn on_hello(&mut self, hello: Hello) {
        let robot = hello.robot.clone();
        if !self.admit(&hello) {
            return;
        }
        if let Some(outcome) = self.outcome.clone() {
            let reason = match outcome {
                Outcome::Completed => "the mission completed".to_string(),
                Outcome::Failed { reason } => format!("mission failed: {reason}"),
            };
            self.send(&robot, CoordinatorToRobot::Cancel { reason });
            return;
        }
        let Some(record) = self.inventory.get(&robot) else {
            return;
        };
        match record.phase {
            RobotPhase::Waiting if matches!(self.stage, Stage::Running(_)) => self.release(&robot),
            RobotPhase::Waiting | RobotPhase::Done | RobotPhase::Failed => {}
            RobotPhase::Lost => self.returned(&robot),
            RobotPhase::Released => self.release(&robot),
            RobotPhase::Assigned => self.resend_assignment(&robot),
        }
    }

    /// Refuses a hello of another protocol version or from a robot not in
    /// `robots.yaml`; otherwise keeps it in the inventory. Whether it was kept.
    pub(crate) fn admit(&mut self, hello: &Hello) -> bool {
        let robot = hello.robot.clone();
        if hello.protocol_version != PROTOCOL_VERSION {
            let reason = format!(
                "robot `{robot}` speaks protocol version {}, but this coordinator speaks version {PROTOCOL_VERSION}; run robots and coordinator of the same adaptask release",
                hello.protocol_version
            );
            self.refuse(&robot, reason);
            return false;
        }
        if self.folder().robot(&robot).is_none() {
            let reason = format!(
                "robot `{robot}` is not in robots.yaml of mission `{}` (robots: {}); add it there to use it",
                self.folder().mission.name,
                robot_list(self.folder())
            );
            self.refuse(&robot, reason);
            return false;
        }
        let parent = self.span.clone();
        if self.inventory.hello(hello, self.now_s, &parent) {
            let (x, y, _) = hello.pose;
            self.info(
                Some(&robot),
                format!(
                    "said hello ({}, battery {:.0} %, at ({x:.2}, {y:.2}))",
                    hello.state, hello.battery
                ),
            );
        }
        true
    }

    fn refuse(&mut self, robot: &str, reason: String) {
        self.warn(Some(robot), format!("refused: {reason}"));
        self.send(
            robot,
            CoordinatorToRobot::Refused {
                reason: reason.clone(),
            },
        );
        let forming = matches!(self.stage, Stage::Forming(_));
        if forming && self.expected.iter().any(|r| r == robot) && !self.inventory.contains(robot) {
            self.fail(
                format!("the coalition cannot form without expected robot `{robot}`: {reason}"),
                None,
            );
        }
    }

    /// `Release` to a robot the coalition does not need (it stays in the inventory).
    pub(crate) fn release(&mut self, robot: &str) {
        if let Some(record) = self.inventory.get_mut(robot) {
            record.phase = RobotPhase::Released;
            record.report.current = "released".to_string();
        }
        self.info(
            Some(robot),
            "released: not needed by the coalition".to_string(),
        );
        self.send(
            robot,
            CoordinatorToRobot::Release {
                reason: "not needed by the coalition".to_string(),
            },
        );
    }

    /// A repeated hello from an assigned robot: its assignment again, as it
    /// stands now, at the revision it was last sent.
    fn resend_assignment(&mut self, robot: &str) {
        let Stage::Running(running) = &self.stage else {
            return;
        };
        let Some(plans) = running.plans().robot(robot) else {
            return;
        };
        let revision = self.inventory.get(robot).map_or(0, |r| r.revision);
        match assignment(running, plans, &self.catalog, &self.knowledge) {
            Ok(out) => {
                self.info(
                    Some(robot),
                    format!("said hello again: assignment re-sent (revision {revision})"),
                );
                self.send(robot, out.message(revision));
            }
            Err(missing) => self.fail(
                format!(
                    "plugin `{}` needed by robot `{}` is not in the coordinator's catalog",
                    missing.plugin, missing.robot
                ),
                None,
            ),
        }
    }

    fn on_heartbeat(&mut self, robot: &str, report: RobotReport) {
        self.seen(robot);
        self.ask_rejoin(robot);
        self.max_step = self.max_step.max(report.step);
        let Some(record) = self.inventory.get_mut(robot) else {
            return;
        };
        if record.phase == RobotPhase::Lost {
            // A lost robot that was replaced speaks again (it was frozen or cut off).
            self.returned(robot);
            return;
        }
        let changed = record.report.current != report.current;
        let moved = record.report.position != report.position;
        let current = report.current.clone();
        record.report = report.clone();
        let confirmed = match (&record.role, record.ready) {
            (Some(role), Some(ready)) if moved => Some((role.clone(), ready)),
            _ => None,
        };
        if changed {
            self.progress(Some(robot), current);
        }
        if let Some((role, revision)) = confirmed {
            self.journal_position(robot, role, &report.position, revision);
        }
        self.hand_over(robot, &report);
    }

    fn on_fetch(&mut self, robot: &str, sha256: &str) {
        self.seen(robot);
        let offer = self.offered.get(sha256).and_then(|plugin| {
            self.catalog.bytes_of(sha256).map(|bytes| PluginOffer {
                plugin: plugin.clone(),
                bytes: bytes.to_vec(),
            })
        });
        match offer {
            Some(offer) => {
                self.progress(
                    Some(robot),
                    format!(
                        "fetched plugin {} v{} ({} bytes)",
                        offer.plugin.name,
                        offer.plugin.version,
                        offer.bytes.len()
                    ),
                );
                self.send(robot, CoordinatorToRobot::PluginOffer(offer));
            }
            None => {
                let assigned = self
                    .inventory
                    .get(robot)
                    .is_some_and(|r| r.phase == RobotPhase::Assigned);
                let what = format!(
                    "asked for plugin sha256 {sha256}, which the coordinator never offered"
                );
                self.warn(Some(robot), what.clone());
                if assigned {
                    self.fail(format!("robot `{robot}` {what}"), None);
                }
            }
        }
    }

    pub(crate) fn on_deciding(&mut self, robot: &str, task: String) {
        self.seen(robot);
        let Stage::Running(running) = &mut self.stage else {
            self.warn(
                Some(robot),
                format!("deciding `{task}` before the coalition formed; ignored"),
            );
            return;
        };
        match running.mark_decided(&task) {
            Ok(()) => {
                self.deciding.insert(task.clone(), robot.to_string());
                self.info(
                    Some(robot),
                    format!("deciding `{task}`: its alternatives are fixed from now on"),
                );
            }
            Err(error) => self.warn(Some(robot), format!("deciding `{task}`: {error}")),
        }
        // The go-ahead: every update sent before it has reached the robot
        // (in order), and no deploy can change the task any more.
        self.send(robot, CoordinatorToRobot::Decide { task });
    }

    fn on_decided(
        &mut self,
        robot: &str,
        task: String,
        alternative: Option<String>,
        answers: Vec<TriggerAnswer>,
    ) {
        self.seen(robot);
        for answer in &answers {
            let said = match &answer.outcome {
                TriggerOutcome::Holds => format!("holds ({})", answer.reason),
                TriggerOutcome::DoesNotHold => format!("does not hold ({})", answer.reason),
                TriggerOutcome::Error(error) => format!("failed ({error}); counted as not holding"),
                TriggerOutcome::NotEvaluated => "not evaluated".to_string(),
            };
            let text = format!("`{task}`: trigger of `{}` {said}", answer.alternative);
            if matches!(answer.outcome, TriggerOutcome::Error(_)) {
                self.warn(Some(robot), text);
            } else {
                self.info(Some(robot), text);
            }
        }
        self.record_decision(
            &task,
            Decision {
                robot: robot.to_string(),
                alternative: alternative.clone(),
                answers,
            },
        );
        match alternative {
            Some(choice) => self.info(Some(robot), format!("`{task}`: chose `{choice}`")),
            None => self.fail(
                format!("no applicable alternative for `{task}`"),
                Some(robot),
            ),
        }
    }

    pub(crate) fn on_done(&mut self, robot: &str) {
        self.seen(robot);
        if let Some(record) = self.inventory.get_mut(robot) {
            if record.phase != RobotPhase::Assigned {
                return;
            }
            record.phase = RobotPhase::Done;
            record.report.current = "done".to_string();
        }
        self.info(Some(robot), "done".to_string());
        let all_done = self.plans().is_some_and(|plans| {
            plans.robots.iter().all(|r| {
                self.inventory
                    .get(&r.robot)
                    .is_some_and(|rec| rec.phase == RobotPhase::Done)
            })
        });
        if all_done {
            self.complete();
        }
    }
}
