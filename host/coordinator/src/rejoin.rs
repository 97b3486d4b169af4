//! Robots that kept running while the coordinator was away rejoin a
//! coordinator resumed from its journal (`JournalOptions::reconcile`).
//!
//! - The resumed coordinator rebuilds the running mission from the journal:
//!   the folder with every journaled deploy and retract, the coalition as it
//!   last stood (plans synthesized for it), every decision. Each coalition
//!   robot is expected at its last journaled position and plan revision.
//! - On its first tick it asks every robot of `robots.yaml` to `Rejoin`, and
//!   asks again any robot whose heartbeat arrives before its answer.
//! - A robot's `Rejoined` says where it is, the revision it holds, every
//!   choice it knows, the adaptable task it waits at and whether it is done:
//!   the coordinator takes that as it stands. Nothing is re-sent: no
//!   assignment, no plugin. A choice the coordinator had not journaled (the
//!   robot decided while it was away) is recorded, without trigger answers;
//!   a robot waiting at an adaptable task gets its `Decide`.
//! - A coalition robot that does not rejoin is lost after the heartbeat
//!   timeout (or the mission's `on_robot_loss.lost_after_s`), as any robot
//!   whose heartbeats stop, from its journaled position.
//! - A robot that answers with a role the coalition gave another robot is
//!   released; a robot without a role is idle and may be recruited.
//! - A robot that rejoins below the plan revision a journaled deploy or
//!   retract sent it (the coordinator died before the update reached it)
//!   is sent all of its plans as they stand ([`crate::distribution::refresh`]):
//!   a deploy answered before the crash is never lost.

use std::collections::{BTreeMap, BTreeSet};

use adaptask_mission::{Coalition, MissionFolder, RunningMission};
use adaptask_protocol::{CoordinatorToRobot, Rejoin};

use crate::coordinator::{Coordinator, Decision, Stage};
use crate::inventory::RobotPhase;
use crate::journal::JournalState;

/// A resumed coordinator's wait for the robots to rejoin.
#[derive(Debug, Clone, Default)]
pub(crate) struct Rejoining {
    /// The run's clock when the coordinator first ticked after resuming
    /// (`None` before: the robots are asked then).
    since_s: Option<f64>,
    /// Coalition robots that have not rejoined yet.
    awaiting: BTreeSet<String>,
    /// Robot → the run's clock when it was last asked.
    asked_s: std::collections::BTreeMap<String, f64>,
    /// Coalition robots that rejoined, in order.
    rejoined: Vec<String>,
    /// Robot → the newest plan revision a journaled change sent it.
    sent: BTreeMap<String, u64>,
    /// Alternatives a journaled retract removed that are not back.
    retracted: BTreeSet<String>,
}

/// How often a robot is asked again while its heartbeats arrive without
/// its `Rejoined` (its answer or the question was lost), in run seconds.
const ASK_AGAIN_S: f64 = 1.0;

impl Coordinator {
    /// Goes on with the journaled mission: `folder` holds every journaled
    /// change, `coalition` is the journal's. Robots are asked to rejoin on
    /// the first tick.
    pub(crate) fn resume_running(
        &mut self,
        folder: MissionFolder,
        coalition: Coalition,
        state: &JournalState,
    ) {
        let mut running = RunningMission::new(folder, coalition);
        for task in self.decided_early.iter().chain(state.decisions.keys()) {
            // A task decided twice (early and journaled) is decided once.
            let _ = running.mark_decided(task);
        }
        self.decisions.extend(state.decisions.clone());
        let parent = self.span.clone();
        let mut awaiting = BTreeSet::new();
        for plans in &running.plans().robots {
            let Some(robot) = running.folder().robot(&plans.robot) else {
                continue;
            };
            // What it was offered: a robot still fetching asks for these.
            let needs = crate::distribution::needs(running.folder(), plans, &self.catalog)
                .map(|needs| needs.plugins)
                .unwrap_or_default();
            for plugin in &needs {
                self.offered.insert(plugin.sha256.clone(), plugin.clone());
            }
            let journaled = state.positions.get(&plans.robot);
            let revision = journaled.map_or(1, |p| p.revision);
            let position = journaled.map(|p| p.position.clone()).unwrap_or_default();
            self.inventory.expect_rejoin(
                robot,
                &plans.role,
                revision,
                position,
                self.now_s,
                &parent,
            );
            if let Some(record) = self.inventory.get_mut(&plans.robot) {
                record.plugins = needs;
            }
            awaiting.insert(plans.robot.clone());
        }
        self.journaled_roles = running.plans().coalition.clone();
        self.stage = Stage::Running(Box::new(running));
        let retracted = state
            .changes
            .iter()
            .filter_map(|(change, _)| match change {
                crate::journal::JournalChange::Retract { alternative } => Some(alternative),
                crate::journal::JournalChange::Deploy { .. } => None,
            })
            .filter(|name| running_folder_lacks(&self.stage, name))
            .cloned()
            .collect();
        self.rejoining = Some(Rejoining {
            awaiting,
            sent: state.sent.clone(),
            retracted,
            ..Rejoining::default()
        });
    }

    /// On the first tick after resuming: the heartbeat watch of every
    /// expected robot starts now, and every robot is asked to rejoin.
    pub(crate) fn start_rejoining(&mut self) {
        let Some(rejoining) = self.rejoining.as_mut() else {
            return;
        };
        if rejoining.since_s.is_some() {
            return;
        }
        rejoining.since_s = Some(self.now_s);
        let now_s = self.now_s;
        for robot in rejoining.awaiting.clone() {
            if let Some(record) = self.inventory.get_mut(&robot) {
                record.last_seen_s = now_s;
            }
        }
        let everyone: Vec<String> = self.folder().robots.iter().map(|r| r.id.clone()).collect();
        for robot in everyone {
            self.ask(&robot);
        }
    }

    /// Asks `robot` to rejoin if the coordinator waits for it (a coalition
    /// robot that has not answered, or a robot it never heard of) and has
    /// not asked it within [`ASK_AGAIN_S`].
    pub(crate) fn ask_rejoin(&mut self, robot: &str) {
        let Some(rejoining) = &self.rejoining else {
            return;
        };
        let waited = rejoining.awaiting.contains(robot) || !self.inventory.contains(robot);
        let recently = rejoining
            .asked_s
            .get(robot)
            .is_some_and(|at| self.now_s - at < ASK_AGAIN_S);
        if waited && !recently && self.folder().robot(robot).is_some() {
            self.ask(robot);
        }
    }

    fn ask(&mut self, robot: &str) {
        if let Some(rejoining) = self.rejoining.as_mut() {
            rejoining.asked_s.insert(robot.to_string(), self.now_s);
        }
        let mission = self.folder().mission.name.clone();
        self.send_quietly(robot, CoordinatorToRobot::Rejoin { mission });
    }

    /// A robot's answer: taken as it stands.
    pub(crate) fn on_rejoined(&mut self, rejoin: Rejoin) {
        let robot = rejoin.hello.robot.clone();
        if !self.admit(&rejoin.hello) {
            return;
        }
        self.max_step = self.max_step.max(rejoin.report.step);
        let Stage::Running(running) = &self.stage else {
            // Not resumed mid-mission: the robot is known now, and waits.
            return;
        };
        let plays = rejoin
            .role
            .as_ref()
            .filter(|role| running.plans().coalition.get(*role) == Some(&robot))
            .cloned();
        if let Some(rejoining) = self.rejoining.as_mut()
            && rejoining.awaiting.remove(&robot)
        {
            rejoining.rejoined.push(robot.clone());
        }
        match plays {
            Some(role) => self.take_back(&robot, &role, rejoin),
            None if rejoin.role.is_some() => {
                self.info(
                    Some(&robot),
                    format!(
                        "rejoined as `{}`, which another robot plays now",
                        rejoin.role.unwrap_or_default()
                    ),
                );
                self.release(&robot);
            }
            None => {
                if let Some(record) = self.inventory.get_mut(&robot) {
                    record.phase = RobotPhase::Released;
                    record.report = rejoin.report;
                    record.report.current = "released".to_string();
                }
                self.info(Some(&robot), "rejoined, idle".to_string());
            }
        }
        self.rejoined_all();
    }

    /// A coalition robot's state as it reported it on rejoining.
    fn take_back(&mut self, robot: &str, role: &str, rejoin: Rejoin) {
        let now_s = self.now_s;
        let at = self
            .plans()
            .and_then(|plans| plans.robot(robot))
            .map(|plans| crate::replacement::describe(&rejoin.report.position, plans))
            .unwrap_or_default();
        if let Some(record) = self.inventory.get_mut(robot) {
            record.phase = RobotPhase::Assigned;
            record.role = Some(role.to_string());
            record.revision = record.revision.max(rejoin.revision);
            // Still fetching plugins: its `Ready` comes when it holds them.
            record.ready = rejoin.ready.then_some(rejoin.revision);
            record.ready_at_s = rejoin.ready.then_some(now_s);
            record.report = rejoin.report.clone();
            record.last_seen_s = now_s;
        }
        self.info(
            Some(robot),
            format!(
                "rejoined as `{role}` at {at}, plan revision {}",
                rejoin.revision
            ),
        );
        for (task, alternative) in rejoin.choices {
            if self.decisions.contains_key(&task) {
                continue;
            }
            if let Stage::Running(running) = &mut self.stage {
                let _ = running.mark_decided(&task);
            }
            self.record_decision(
                &task,
                Decision {
                    robot: robot.to_string(),
                    alternative: Some(alternative.clone()),
                    answers: Vec::new(),
                },
            );
            self.info(
                Some(robot),
                format!("`{task}`: chose `{alternative}` while the coordinator was away"),
            );
        }
        let missed = self
            .rejoining
            .as_ref()
            .and_then(|r| r.sent.get(robot))
            .copied()
            .filter(|sent| rejoin.revision < *sent);
        if let Some(sent) = missed
            && rejoin.failed.is_none()
            && !rejoin.done
        {
            self.send_plans_again(robot, rejoin.revision, sent);
        }
        if let Some(reason) = rejoin.failed {
            if let Some(record) = self.inventory.get_mut(robot) {
                record.phase = RobotPhase::Failed;
            }
            self.fail(format!("robot `{robot}`: {reason}"), Some(robot));
        } else if rejoin.done {
            self.on_done(robot);
        } else if let Some(task) = rejoin.deciding {
            self.on_deciding(robot, task);
        }
    }

    /// `robot` rejoined at plan revision `holds`, below the revision `sent`
    /// a journaled change sent it: it is sent all of its plans as they stand.
    fn send_plans_again(&mut self, robot: &str, holds: u64, sent: u64) {
        let retracted = self
            .rejoining
            .as_ref()
            .map(|r| r.retracted.clone())
            .unwrap_or_default();
        let Stage::Running(running) = &self.stage else {
            return;
        };
        let Some(plans) = running.plans().robot(robot) else {
            return;
        };
        match crate::distribution::refresh(running, plans, &self.catalog, &retracted) {
            Ok(out) => {
                let revision = self.dispatch(out);
                self.info(
                    Some(robot),
                    format!(
                        "holds plan revision {holds}, not revision {sent} that a journaled change sent it before the restart: sent its plans as they stand (revision {revision})"
                    ),
                );
            }
            Err(missing) => self.fail(
                format!(
                    "robot `{robot}` missed an update and plugin `{}` it needs is not in the catalog",
                    missing.plugin
                ),
                None,
            ),
        }
    }

    /// Coalition robots lost, failed or done before they rejoined are not
    /// waited for any more.
    pub(crate) fn rejoin_gone(&mut self) {
        let Some(rejoining) = self.rejoining.as_mut() else {
            return;
        };
        if rejoining.since_s.is_none() {
            return;
        }
        let inventory = &self.inventory;
        rejoining.awaiting.retain(|robot| {
            inventory
                .get(robot)
                .is_some_and(|r| r.phase == RobotPhase::Assigned)
        });
        self.rejoined_all();
    }

    /// Once every coalition robot rejoined: says so, with how long it took.
    fn rejoined_all(&mut self) {
        let Some(rejoining) = &self.rejoining else {
            return;
        };
        if !rejoining.awaiting.is_empty() {
            return;
        }
        let took = self.now_s - rejoining.since_s.unwrap_or(self.now_s);
        self.reconciled = Some(rejoining.rejoined.len() == self.journaled_roles.len());
        let rejoined = if rejoining.rejoined.is_empty() {
            "no coalition robot rejoined".to_string()
        } else {
            format!("{} rejoined", rejoining.rejoined.join(", "))
        };
        self.rejoining = None;
        self.info(
            None,
            format!("reconciled: {rejoined} ({took:.2} s after the restart)"),
        );
    }

    /// Whether a resumed coordinator still waits for coalition robots to rejoin.
    pub fn is_rejoining(&self) -> bool {
        self.rejoining.is_some()
    }

    /// Once a coordinator resumed mid-mission stopped waiting: whether
    /// every coalition robot rejoined it (`false`: some were lost, failed
    /// or done first). `None` before, or when it did not resume so.
    pub fn reconciled(&self) -> Option<bool> {
        self.reconciled
    }
}

/// Whether the running mission in `stage` has no alternative `name`.
fn running_folder_lacks(stage: &Stage, name: &str) -> bool {
    match stage {
        Stage::Running(running) => running.folder().alternative(name).is_none(),
        _ => true,
    }
}
