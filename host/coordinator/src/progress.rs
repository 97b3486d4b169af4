//! [`TaskProgress`]: each task's state (pending, running, done, failed) and
//! the robot that runs it, read off every robot's local plans and the plan
//! position its heartbeats report (`status --json` field `tasks`, and the
//! dashboard's mission view).
//!
//! A robot's steps before its position are done and the step at it runs;
//! a robot that failed or was lost failed the step it was at; a robot that
//! ran its plan to the end did every step. The tasks of an alternative's
//! sub-mission are listed with the alternative once it is chosen. A human
//! task (a wait on the environment) is done once a robot has passed its
//! wait, running while one waits at it.

use std::collections::BTreeMap;

use adaptask_mission::plan::{ENVIRONMENT, Step, StepKind};
use serde::{Deserialize, Serialize};

use crate::coordinator::Coordinator;
use crate::inventory::RobotPhase;

/// Where a task stands.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum TaskState {
    /// Not started.
    Pending,
    /// Its robot is at it (a skill runs, an adaptable task decides or runs
    /// its alternative, a robot waits for a human task).
    Running,
    /// Done.
    Done,
    /// Its robot failed or was lost while at it.
    Failed,
}

/// One task's progress.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub struct TaskProgress {
    /// The task.
    pub task: String,
    /// The alternative whose sub-mission the task belongs to (`None`: the mission's own).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub alternative: Option<String>,
    /// The robot that runs it (`None` for a human task).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub robot: Option<String>,
    /// Where it stands.
    pub state: TaskState,
}

/// How far one robot is in one plan, as it bears on a step's state.
#[derive(Clone, Copy)]
struct Cursor {
    /// Steps taken.
    taken: usize,
    /// The robot's phase.
    phase: RobotPhase,
}

impl Cursor {
    fn state(self, index: usize) -> TaskState {
        match self.phase {
            RobotPhase::Done => TaskState::Done,
            _ if index < self.taken => TaskState::Done,
            RobotPhase::Failed | RobotPhase::Lost if index == self.taken => TaskState::Failed,
            RobotPhase::Assigned if index == self.taken => TaskState::Running,
            _ => TaskState::Pending,
        }
    }
}

/// Tasks by (alternative, task), keeping the most advanced state a robot reports.
#[derive(Default)]
struct Board {
    tasks: BTreeMap<(Option<String>, String), TaskProgress>,
}

impl Board {
    fn put(&mut self, alternative: Option<&str>, step: &Step, robot: &str, state: TaskState) {
        let robot = match step.kind {
            StepKind::Task | StepKind::Adaptable => Some(robot.to_string()),
            StepKind::Wait if step.from.as_deref() == Some(ENVIRONMENT) => None,
            _ => return,
        };
        let key = (alternative.map(str::to_string), step.name.clone());
        let entry = self.tasks.entry(key).or_insert_with(|| TaskProgress {
            task: step.name.clone(),
            alternative: alternative.map(str::to_string),
            robot: robot.clone(),
            state,
        });
        if robot.is_some() {
            entry.robot = robot;
            entry.state = state;
        } else {
            entry.state = entry.state.max(state);
        }
    }

    fn plan(&mut self, alternative: Option<&str>, steps: &[Step], robot: &str, cursor: Cursor) {
        for (index, step) in steps.iter().enumerate() {
            self.put(alternative, step, robot, cursor.state(index));
        }
    }
}

impl Coordinator {
    /// Every task of the running mission's plans with its state, in name
    /// order (the mission's own tasks first); empty while forming.
    pub fn task_progress(&self) -> Vec<TaskProgress> {
        let Some(plans) = self.plans() else {
            return Vec::new();
        };
        let mut board = Board::default();
        for robot_plans in &plans.robots {
            let Some(record) = self.inventory.get(&robot_plans.robot) else {
                continue;
            };
            let position = &record.report.position;
            let mut main = Cursor {
                taken: position.main as usize,
                phase: record.phase,
            };
            if position.within.is_some() && record.phase == RobotPhase::Assigned {
                // The step before the position runs the chosen alternative.
                main.taken = main.taken.saturating_sub(1);
            }
            board.plan(None, &robot_plans.main, &robot_plans.robot, main);
            for (alternative, steps) in &robot_plans.alternatives {
                let cursor = match &position.within {
                    Some(within) if &within.alternative == alternative => Cursor {
                        taken: within.next as usize,
                        phase: record.phase,
                    },
                    _ if self.chosen(alternative)
                        && !self.runs_later(robot_plans, alternative, main) =>
                    {
                        Cursor {
                            taken: steps.len(),
                            phase: RobotPhase::Done,
                        }
                    }
                    _ => continue,
                };
                board.plan(Some(alternative), steps, &robot_plans.robot, cursor);
            }
        }
        board.tasks.into_values().collect()
    }

    /// Whether `alternative` was chosen at its adaptable task.
    fn chosen(&self, alternative: &str) -> bool {
        self.decisions
            .values()
            .any(|d| d.alternative.as_deref() == Some(alternative))
    }

    /// Whether the robot has not reached the adaptable step that runs
    /// `alternative` yet (its plan for it is still ahead).
    fn runs_later(
        &self,
        plans: &adaptask_mission::plan::RobotPlans,
        alternative: &str,
        main: Cursor,
    ) -> bool {
        if main.phase == RobotPhase::Done {
            return false;
        }
        let refines = self
            .folder()
            .alternatives
            .iter()
            .find(|a| a.name == alternative)
            .map(|a| a.refines.as_str());
        plans.main.iter().enumerate().any(|(index, step)| {
            matches!(step.kind, StepKind::Adaptable | StepKind::AdaptationWait)
                && Some(step.name.as_str()) == refines
                && index >= main.taken
        })
    }
}
