//! A lost robot and its replacement (`on_robot_loss:` in mission.yaml).
//!
//! - A coalition robot is lost when its heartbeats stop for the policy's
//!   `lost_after_s` (while it holds its plans) or its transport says it left.
//!   Without a policy, or with `replace: false`, the mission fails as before.
//! - Otherwise its role is staffed again from the robots outside the
//!   coalition (released, idle or newly arrived) with the cost model of
//!   coalition formation ([`RunningMission::replace_robot`]). The replacement
//!   gets the lost robot's plans from its last confirmed position, with the
//!   choices made so far; every other coalition robot is told
//!   (`Reassigned`): its steps name the replacement, and it sends again
//!   the syncs it had sent the lost robot.
//! - An object the lost robot holds and that a plan still names fails the
//!   mission with that reason: nobody can take it from a lost robot.
//! - A lost robot that comes back is released (`keep-replacement`), or
//!   takes its role back (`keep-original`): both robots are released
//!   first, and once the replacement reports where it stopped, the original
//!   is assigned from there. Nothing runs twice.

use std::collections::BTreeMap;

use adaptask_mission::model::Reconcile;
use adaptask_mission::{RobotLossPolicy, StepKind};
use adaptask_protocol::{
    AlternativePosition, CoordinatorToRobot, PlanPosition, Resume, RobotReport,
};

use crate::coordinator::{Coordinator, Stage};
use crate::distribution::{Body, assignment};
use crate::inventory::RobotPhase;

/// A role whose lost robot came back and takes it over again: the
/// replacement was released, and the handover waits for its final report.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Handover {
    /// The robot that comes back.
    pub original: String,
    /// The robot that played the role meanwhile.
    pub replacement: String,
}

impl Coordinator {
    /// The mission's robot-loss policy, if it has one.
    pub(crate) fn loss_policy(&self) -> Option<RobotLossPolicy> {
        self.folder().mission.on_robot_loss
    }

    /// Coalition robot `robot` is lost (`why`: how the coordinator knows).
    /// Its role goes to another robot if the policy says so and one
    /// qualifies; otherwise the mission fails, naming every robot's activity.
    pub(crate) fn lose(&mut self, robot: &str, why: &str) {
        let states = self.activities_with_lost(Some(robot)).join("; ");
        let replace = self.loss_policy().is_some_and(|p| p.replace);
        if !replace {
            if let Some(record) = self.inventory.get_mut(robot) {
                record.phase = RobotPhase::Failed;
            }
            self.fail(
                format!("robot `{robot}` lost: {why}: {states}"),
                Some(robot),
            );
            return;
        }
        let held = self.held_and_needed(robot);
        if let Some(record) = self.inventory.get_mut(robot) {
            record.phase = RobotPhase::Lost;
            record.report.current = format!("lost: {why}");
        }
        if !held.is_empty() {
            if let Some(record) = self.inventory.get_mut(robot) {
                record.phase = RobotPhase::Failed;
            }
            self.fail(
                format!(
                    "robot `{robot}` lost: {why}: {robot} held {}, which the mission still needs: {states}",
                    held.join(", ")
                ),
                Some(robot),
            );
            return;
        }
        self.warn(Some(robot), format!("lost: {why}; finding a replacement"));
        let position = self
            .inventory
            .get(robot)
            .map(|r| r.report.position.clone())
            .unwrap_or_default();
        if let Err(reason) = self.staff_again(robot, position, &[]) {
            if let Some(record) = self.inventory.get_mut(robot) {
                record.phase = RobotPhase::Failed;
            }
            self.fail(
                format!("robot `{robot}` lost: {why}: {states}; {reason}"),
                Some(robot),
            );
        }
    }

    /// Gives the role of `from` to another robot (only `only`, if given),
    /// from `position`, and tells the coalition. A refusal changes nothing.
    fn staff_again(
        &mut self,
        from: &str,
        position: PlanPosition,
        only: &[String],
    ) -> Result<String, String> {
        let Stage::Running(running) = &self.stage else {
            return Err("the coalition is not formed".to_string());
        };
        let mut folder = running.folder().clone();
        self.inventory.apply_to(&mut folder);
        // Failed and lost robots never qualify; with `only`, no robot but those.
        let unavailable: Vec<String> = folder
            .robots
            .iter()
            .map(|r| &r.id)
            .filter(|id| {
                (!only.is_empty() && !only.contains(id))
                    || self
                        .inventory
                        .get(id)
                        .is_some_and(|r| matches!(r.phase, RobotPhase::Failed | RobotPhase::Lost))
            })
            .cloned()
            .collect();
        let decisions: BTreeMap<String, String> = self
            .decisions
            .iter()
            .filter_map(|(task, d)| Some((task.clone(), d.alternative.clone()?)))
            .collect();
        let Stage::Running(running) = &mut self.stage else {
            return Err("the coalition is not formed".to_string());
        };
        let plans = running
            .replace_robot(from, &folder.robots, &unavailable)
            .map_err(|e| e.to_string())?;
        let position = past_decided(&plans.main, &plans.alternatives, position, &decisions);
        let mut out = match assignment(running, &plans, &self.catalog, &self.knowledge) {
            Ok(out) => out,
            Err(missing) => {
                return Err(format!(
                    "plugin `{}` needed by robot `{}` is not in the coordinator's catalog",
                    missing.plugin, missing.robot
                ));
            }
        };
        if let Body::Assign(a) = &mut out.body {
            a.resume = Some(Resume {
                replaces: from.to_string(),
                position: position.clone(),
                choices: decisions,
            });
        }
        let role = plans.role.clone();
        let replacement = plans.robot.clone();
        let coalition = running.plans().coalition.clone();
        let peers: Vec<String> = running
            .plans()
            .robots
            .iter()
            .map(|r| r.robot.clone())
            .filter(|r| *r != replacement)
            .collect();
        for (task, robot) in &mut self.deciding {
            if robot == from {
                robot.clone_from(&replacement);
                tracing::debug!(task, "the replacement decides");
            }
        }
        let revision = self.dispatch(out);
        self.info(
            Some(&replacement),
            format!(
                "takes role `{role}` of `{from}` from {} (plan revision {revision})",
                describe(&position, &plans)
            ),
        );
        for peer in peers {
            self.send(
                &peer,
                CoordinatorToRobot::Reassigned {
                    role: role.clone(),
                    lost: from.to_string(),
                    replacement: replacement.clone(),
                    coalition: coalition.clone(),
                },
            );
        }
        Ok(replacement)
    }

    /// The objects robot `robot` last reported holding that a step still
    /// ahead names (in its parameters): a step of a coalition robot that is
    /// not done, from the position it last reported, and the plans of the
    /// alternatives it may still run (chosen, or not decided yet).
    fn held_and_needed(&self, robot: &str) -> Vec<String> {
        let Some(record) = self.inventory.get(robot) else {
            return Vec::new();
        };
        let Some(plans) = self.plans() else {
            return Vec::new();
        };
        let mut ahead: Vec<&adaptask_mission::Step> = Vec::new();
        for r in &plans.robots {
            let Some(rec) = self.inventory.get(&r.robot) else {
                ahead.extend(r.main.iter().chain(r.alternatives.values().flatten()));
                continue;
            };
            if rec.phase == RobotPhase::Done {
                continue;
            }
            let at = &rec.report.position;
            ahead.extend(r.main.iter().skip(at.main as usize));
            for (alternative, steps) in &r.alternatives {
                match &at.within {
                    Some(w) if w.alternative == *alternative => {
                        ahead.extend(steps.iter().skip(w.next as usize));
                        continue;
                    }
                    _ => {}
                }
                let Some(task) = self
                    .folder()
                    .alternative(alternative)
                    .map(|a| a.refines.as_str())
                else {
                    continue;
                };
                let chosen = self
                    .decisions
                    .get(task)
                    .and_then(|d| d.alternative.as_deref());
                if chosen.is_some_and(|c| c != alternative) {
                    continue;
                }
                // Still ahead: its adaptable step or adaptation wait is not passed.
                let passed = r
                    .main
                    .iter()
                    .position(|s| {
                        s.name == task
                            && matches!(s.kind, StepKind::Adaptable | StepKind::AdaptationWait)
                    })
                    .is_some_and(|i| (at.main as usize) > i);
                if !passed {
                    ahead.extend(steps.iter());
                }
            }
        }
        record
            .report
            .holds
            .iter()
            .filter(|object| {
                ahead
                    .iter()
                    .any(|s| s.params.values().any(|v| v == *object))
            })
            .cloned()
            .collect()
    }

    /// A robot that was lost (and replaced) speaks again.
    pub(crate) fn returned(&mut self, robot: &str) {
        let Some(policy) = self.loss_policy() else {
            return;
        };
        let Some((role, replacement)) = self.replaced_by(robot) else {
            return;
        };
        if let Some(record) = self.inventory.get_mut(robot) {
            record.phase = RobotPhase::Released;
            record.report.current = "released".to_string();
        }
        let keep_original = policy.reconcile == Reconcile::KeepOriginal
            && self
                .inventory
                .get(&replacement)
                .is_some_and(|r| r.phase == RobotPhase::Assigned);
        if !keep_original {
            let reason = format!(
                "`{replacement}` took role `{role}` while this robot was lost (reconcile: keep-replacement)"
            );
            self.info(Some(robot), format!("is back; released: {reason}"));
            self.send(robot, CoordinatorToRobot::Release { reason });
            return;
        }
        let reason =
            format!("`{robot}` is back and takes role `{role}` again (reconcile: keep-original)");
        self.info(
            Some(robot),
            format!("is back; takes role `{role}` again once `{replacement}` has stopped"),
        );
        // Both stop first: the original's plans restart from where the
        // replacement stopped, so nothing runs twice.
        self.send(
            robot,
            CoordinatorToRobot::Release {
                reason: reason.clone(),
            },
        );
        if let Some(record) = self.inventory.get_mut(&replacement) {
            record.phase = RobotPhase::Released;
        }
        self.info(Some(&replacement), format!("released: {reason}"));
        self.send(&replacement, CoordinatorToRobot::Release { reason });
        self.handovers.push(Handover {
            original: robot.to_string(),
            replacement,
        });
    }

    /// After a heartbeat: a released replacement that reported where it
    /// stopped hands its role back to the original robot.
    pub(crate) fn hand_over(&mut self, robot: &str, report: &RobotReport) {
        let Some(at) = self.handovers.iter().position(|h| h.replacement == robot) else {
            return;
        };
        if report.current != "released" {
            return;
        }
        let handover = self.handovers.remove(at);
        if self.outcome.is_some() {
            return;
        }
        let only = [handover.original.clone()];
        if let Err(reason) = self.staff_again(robot, report.position.clone(), &only) {
            self.fail(
                format!(
                    "robot `{}` came back but cannot take its role again: {reason}",
                    handover.original
                ),
                None,
            );
        }
    }

    /// The role robot `lost` played and the robot that plays it now.
    fn replaced_by(&self, lost: &str) -> Option<(String, String)> {
        let record = self.inventory.get(lost)?;
        if record.phase != RobotPhase::Lost {
            return None;
        }
        let role = record.role.clone()?;
        let now = self.plans()?.coalition.get(&role)?.clone();
        (now != lost).then_some((role, now))
    }
}

/// A position at an adaptable task that was already decided moves past
/// it, into the chosen alternative: the replacement never decides twice.
fn past_decided(
    main: &[adaptask_mission::Step],
    alternatives: &BTreeMap<String, Vec<adaptask_mission::Step>>,
    position: PlanPosition,
    decisions: &BTreeMap<String, String>,
) -> PlanPosition {
    if position.within.is_some() {
        return position;
    }
    let Some(step) = main.get(position.main as usize) else {
        return position;
    };
    if step.kind != StepKind::Adaptable {
        return position;
    }
    let Some(chosen) = decisions.get(&step.name) else {
        return position;
    };
    PlanPosition {
        main: position.main + 1,
        within: alternatives
            .contains_key(chosen)
            .then(|| AlternativePosition {
                task: step.name.clone(),
                alternative: chosen.clone(),
                next: 0,
            }),
    }
}

/// A position as text, for the log: the step it starts at, and where.
pub(crate) fn describe(position: &PlanPosition, plans: &adaptask_mission::RobotPlans) -> String {
    let (steps, at, part) = match &position.within {
        Some(w) => (
            plans.alternatives.get(&w.alternative),
            w.next,
            format!("its part of `{}`", w.alternative),
        ),
        None => (
            Some(&plans.main),
            position.main,
            "its main plan".to_string(),
        ),
    };
    match steps.and_then(|s| s.get(at as usize)) {
        Some(step) => format!("{step} (step {} of {part})", at + 1),
        None => format!("the end of {part}"),
    }
}
