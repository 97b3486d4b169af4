//! Taking the steps of the plans: a task's skill, send, wait (on a robot,
//! on a human task's world event — with its `timeout_s` — or on the choice
//! of an adaptable task) and the decision at an adaptable task. Each step
//! the robot cannot take yet is noted as its activity (`crate::activity`).

use adaptask_mission::plan::ENVIRONMENT;
use adaptask_mission::{Step, StepKind};
use adaptask_plugin_host::services::{ActionStatus, NavigationStatus, Perception};
use adaptask_plugin_host::{Param, Status};
use adaptask_protocol::{Address, Doing, Message, RobotToCoordinator, RobotToRobot, SyncKey, Tree};

use super::{Deciding, Phase, RobotHost};
use crate::activity::waiting_at;
use crate::decision::Where;
use crate::error::RobotError;
use crate::happening::Happening;

impl RobotHost {
    /// Ticks the running skill, then takes steps until one needs time.
    pub(super) fn advance(&mut self) -> Result<(), RobotError> {
        if let Some((task, mut skill)) = self.running.take() {
            let span = tracing::debug_span!("task", name = %task);
            let ticked = span.in_scope(|| skill.tick());
            match ticked {
                Ok(Status::Running) => {
                    self.running = Some((task, skill));
                    return Ok(());
                }
                Ok(status) => {
                    if !self.finished(&task, status)? {
                        return Ok(());
                    }
                }
                Err(e) => return self.fail(format!("task `{task}`: {e}")),
            }
        }
        if !self.plugins.complete() {
            // A new step may need a plugin still on its way.
            let missing = u32::try_from(self.plugins.missing_count()).unwrap_or(u32::MAX);
            let (task, alternative) = self.sequencer.holding();
            self.activity.note(
                Doing::FetchesPlugins { missing },
                task,
                alternative,
                self.view.step(),
            );
            return Ok(());
        }
        while self.phase == Phase::Running {
            let Some((tree, step)) = self.sequencer.current() else {
                tracing::info!("done");
                self.phase = Phase::Done;
                self.activity.clear(self.view.step());
                self.report(RobotToCoordinator::Done {
                    robot: self.config.id.clone(),
                })?;
                return Ok(());
            };
            let (tree, step) = (tree.clone(), step.clone());
            if !self.take(&tree, &step)? {
                if self.phase == Phase::Running && step.kind != StepKind::Task {
                    self.hold(&step)?;
                }
                return Ok(());
            }
        }
        Ok(())
    }

    /// Notes the step the robot cannot take yet as its activity; a wait on
    /// a human task that has lasted its `timeout_s` fails the task.
    fn hold(&mut self, step: &Step) -> Result<(), RobotError> {
        let (task, alternative) = self.sequencer.holding();
        let now = self.view.step();
        self.activity.note(waiting_at(step), task, alternative, now);
        let Doing::WaitsForEvent {
            event,
            timeout_s: Some(timeout),
            ..
        } = waiting_at(step)
        else {
            return Ok(());
        };
        let waited_s = now.saturating_sub(self.activity.since_step()) as f64 * self.view.dt();
        // A step's rounding must not postpone the timeout by a step.
        if waited_s + 1e-9 < timeout {
            return Ok(());
        }
        let by = step
            .role
            .as_deref()
            .map(|role| format!(" ({role})"))
            .unwrap_or_default();
        self.fail(format!(
            "human task `{}`{by} timed out: no event `{event}` within its timeout_s of {timeout} s",
            step.name
        ))
    }

    /// Takes one step; `false` when the robot must wait (a skill runs, a
    /// message or event has not come yet).
    fn take(&mut self, tree: &Tree, step: &Step) -> Result<bool, RobotError> {
        match step.kind {
            StepKind::Task => {
                self.sequencer.advance();
                self.start(step)
            }
            StepKind::Send => {
                let to = step.to.clone().unwrap_or_default();
                let key = SyncKey {
                    mission: self.mission.clone(),
                    tree: tree.clone(),
                    task: step.name.clone(),
                    receiver: to.clone(),
                };
                let sent = self.send(
                    &Address::robot(to),
                    Message::RobotToRobot(RobotToRobot::Sync(key.clone())),
                )?;
                if sent {
                    self.sent.push(key);
                    self.sequencer.advance();
                }
                Ok(sent)
            }
            StepKind::Wait if step.from.as_deref() == Some(ENVIRONMENT) => {
                let Some(event) = step.done_when.as_deref() else {
                    self.fail(format!(
                        "human task `{}` declares no `done_when` event, so nothing can tell it is done",
                        step.name
                    ))?;
                    return Ok(false);
                };
                match self.environment.iter().position(|e| e == event) {
                    Some(at) => {
                        self.environment.remove(at);
                        tracing::info!(task = %step.name, event, "sees the human task done");
                        self.sequencer.advance();
                        Ok(true)
                    }
                    None => Ok(false),
                }
            }
            StepKind::Wait => {
                let key = SyncKey {
                    mission: self.mission.clone(),
                    tree: tree.clone(),
                    task: step.name.clone(),
                    receiver: self.config.id.clone(),
                };
                let done = self.syncs.remove(&key);
                if done {
                    self.sequencer.advance();
                }
                Ok(done)
            }
            StepKind::Adaptable => self.adapt(step),
            StepKind::AdaptationWait => match self.choices.get(&step.name).cloned() {
                Some(alternative) => {
                    self.sequencer.advance();
                    if self.sequencer.enter(&alternative, &step.name) {
                        tracing::info!(task = %step.name, alternative = %alternative, "runs its part of the alternative");
                    }
                    Ok(true)
                }
                None => Ok(false),
            },
        }
    }

    /// At an adaptable task: ask the coordinator to mark it decided, then
    /// (once it agrees) evaluate the triggers, tell everyone, run the plan.
    fn adapt(&mut self, step: &Step) -> Result<bool, RobotError> {
        let task = step.name.clone();
        match &self.deciding {
            Some(Deciding::Cleared(t)) if *t == task => {}
            Some(Deciding::Asked(t)) if *t == task => return Ok(false),
            _ => {
                tracing::info!(task = %task, "reaches the adaptable task; deciding");
                // While the coordinator answers, get the triggers ready.
                let at = Where {
                    mission: &self.mission,
                    task: &task,
                    robot: &self.config.id,
                };
                self.trigger_handles
                    .prepare(&at, &self.triggers, &step.alternatives);
                self.report(RobotToCoordinator::Deciding {
                    robot: self.config.id.clone(),
                    task: task.clone(),
                })?;
                self.deciding = Some(Deciding::Asked(task));
                return Ok(false);
            }
        }
        self.deciding = None;
        let decision = self.trigger_handles.decide(
            &Where {
                mission: &self.mission,
                task: &task,
                robot: &self.config.id,
            },
            &self.triggers,
            &step.alternatives,
            step.default.as_deref(),
            self.config.explain,
        );
        for answer in &decision.answers {
            tracing::debug!(task = %task, alternative = %answer.alternative, reason = %answer.reason, "trigger: {:?}", answer.outcome);
        }
        self.happenings.push(Happening::Chose {
            step: self.view.step(),
            task: task.clone(),
            answers: decision.answers.clone(),
            alternative: decision.chosen.clone(),
        });
        self.sequencer.advance();
        self.report(RobotToCoordinator::Decided {
            robot: self.config.id.clone(),
            task: task.clone(),
            alternative: decision.chosen.clone(),
            answers: decision.answers,
        })?;
        let Some(alternative) = decision.chosen else {
            self.fail(format!("no applicable alternative for `{task}`"))?;
            return Ok(false);
        };
        tracing::info!(task = %task, alternative = %alternative, "chooses");
        let peers: Vec<String> = self
            .coalition
            .values()
            .filter(|r| **r != self.config.id)
            .cloned()
            .collect();
        for peer in peers {
            let choice = RobotToRobot::Choice {
                mission: self.mission.clone(),
                task: task.clone(),
                alternative: alternative.clone(),
                from: self.config.id.clone(),
            };
            if !self.send(&Address::robot(peer.clone()), Message::RobotToRobot(choice))? {
                tracing::warn!(peer = %peer, "could not tell the choice: nobody listens");
            }
        }
        self.sequencer.enter(&alternative, &task);
        self.choices.insert(task, alternative);
        Ok(true)
    }

    /// Starts a task's skill; `true` when it finished at once with success.
    fn start(&mut self, step: &Step) -> Result<bool, RobotError> {
        let skill_name = step.skill.clone().unwrap_or_default();
        let Some(plugin) = self.skills.get(&skill_name).cloned() else {
            self.fail(format!(
                "task `{}`: no plugin was sent for skill `{skill_name}`",
                step.name
            ))?;
            return Ok(false);
        };
        let mut skill = self.plugins.registry().skill(&plugin, self.services());
        let mut params: Vec<Param> = step
            .params
            .iter()
            .map(|(k, v)| (k.clone(), v.clone()))
            .collect();
        params.push(("skill".into(), skill_name.clone()));
        tracing::info!(task = %step.name, skill = %skill_name, "starts");
        self.happenings.push(Happening::Started {
            step: self.view.step(),
            task: step.name.clone(),
            skill: skill_name,
        });
        let span = tracing::debug_span!("task", name = %step.name);
        let started = span.in_scope(|| skill.start(&params));
        match started {
            Ok(Status::Running) => {
                let (_, alternative) = self.sequencer.holding();
                self.activity.note(
                    waiting_at(step),
                    Some(step.name.clone()),
                    alternative,
                    self.view.step(),
                );
                self.drawing = step.skill.clone();
                self.running = Some((step.name.clone(), skill));
                Ok(false)
            }
            Ok(status) => self.finished(&step.name, status),
            Err(e) => {
                self.fail(format!("task `{}`: {e}", step.name))?;
                Ok(false)
            }
        }
    }

    /// Records a finished skill; `true` on success (the plan goes on).
    fn finished(&mut self, task: &str, status: Status) -> Result<bool, RobotError> {
        let success = status == Status::Success;
        tracing::info!(task = %task, success, "finishes");
        self.happenings.push(Happening::Finished {
            step: self.view.step(),
            task: task.to_string(),
            success,
        });
        if success {
            return Ok(true);
        }
        let mut why = Vec::new();
        if let Status::Failure(reason) = status {
            why.push(reason);
        }
        if let NavigationStatus::Failed(reason) = self.view.navigation() {
            why.push(format!("navigation: {reason}"));
        }
        if let ActionStatus::Failed(reason) = self.view.action() {
            why.push(format!("action: {reason}"));
        }
        if why.is_empty() {
            why.push("the skill reported failure".into());
        }
        self.fail(format!("task `{task}` failed ({})", why.join("; ")))?;
        Ok(false)
    }
}
