//! [`Status`]: what `adaptask status` shows — the mission's state, the
//! coalition, each robot's step, activity and plan revisions, the
//! alternatives of each adaptable task, and the versions of the plugins the
//! mission uses (and of every plugin in the catalog, for `--all`).

use std::collections::BTreeMap;
use std::fmt;

use adaptask_mission::model::TaskKind;
use adaptask_mission::synthesis::selection;
use adaptask_protocol::{TriggerAnswer, TriggerOutcome};
use serde::{Deserialize, Serialize};

use crate::catalog::CatalogEntry;
use crate::coordinator::{Coordinator, Outcome, Stage};
use crate::deploy::{display_selection, sha_prefix};
use crate::inventory::RobotPhase;
use crate::progress::TaskProgress;

/// The mission's state.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
#[serde(tag = "state", rename_all = "snake_case")]
pub enum MissionState {
    /// Waiting for robots' hellos before forming the coalition.
    Forming,
    /// The coalition is formed and the robots run their plans.
    Running,
    /// Every coalition robot finished.
    Completed,
    /// The mission failed.
    Failed {
        /// Why.
        reason: String,
    },
}

impl fmt::Display for MissionState {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            MissionState::Forming => f.write_str("forming"),
            MissionState::Running => f.write_str("running"),
            MissionState::Completed => f.write_str("completed"),
            MissionState::Failed { reason } => write!(f, "failed: {reason}"),
        }
    }
}

/// One robot of the inventory.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RobotStatus {
    /// Robot id.
    pub robot: String,
    /// Its role, if it plays one.
    pub role: Option<String>,
    /// Where it stands in the run.
    pub phase: RobotPhase,
    /// The step it is at, as it last reported (`task navigate_to_kitchen [...]`, `done`).
    pub current: String,
    /// What it runs or waits for and since when, as the failure on the time
    /// bound says it (`turtlebot1 runs navigate_to_kitchen (navigate) since
    /// 3.0 s, driving to kitchen`); empty for a robot outside the coalition.
    #[serde(default)]
    pub activity: String,
    /// The simulation step it last reported.
    pub step: u64,
    /// Its pose `(x, y, theta)` as it last reported.
    pub pose: (f64, f64, f64),
    /// Battery, percent, from its hello.
    pub battery: f64,
    /// The revision of the plans sent to it (0: none).
    pub revision: u64,
    /// The revision it said it holds.
    pub ready_revision: Option<u64>,
    /// The run's clock when it last said it holds its plans (`Ready`).
    pub ready_at_s: Option<f64>,
    /// The run's clock when it was last heard from.
    pub last_seen_s: f64,
}

/// One trigger's answer at a decided adaptable task.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub struct AnswerStatus {
    /// The alternative.
    pub alternative: String,
    /// `holds`, `does not hold`, `error: …` or `not evaluated`.
    pub outcome: String,
    /// The trigger's reason for its verdict (empty when it erred or was not evaluated).
    #[serde(default)]
    pub reason: String,
}

impl From<&TriggerAnswer> for AnswerStatus {
    fn from(a: &TriggerAnswer) -> Self {
        AnswerStatus {
            alternative: a.alternative.clone(),
            outcome: match &a.outcome {
                TriggerOutcome::Holds => "holds".to_string(),
                TriggerOutcome::DoesNotHold => "does not hold".to_string(),
                TriggerOutcome::Error(e) => format!("error: {e}"),
                TriggerOutcome::NotEvaluated => "not evaluated".to_string(),
            },
            reason: a.reason.clone(),
        }
    }
}

/// One adaptable task and its alternatives.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub struct AdaptableStatus {
    /// The adaptable task.
    pub task: String,
    /// The robot that decides it.
    pub robot: Option<String>,
    /// Its alternatives in selection order.
    pub alternatives: Vec<String>,
    /// Its default alternative.
    pub default: Option<String>,
    /// Whether its robot has started deciding (deploys to it are refused).
    pub decided: bool,
    /// The alternative chosen, once known.
    pub choice: Option<String>,
    /// Every trigger's answer, once decided.
    pub answers: Vec<AnswerStatus>,
}

/// A running mission's status (`adaptask status`, `--json`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Status {
    /// The mission.
    pub mission: String,
    /// Forming, running, completed or failed (with the reason).
    #[serde(flatten)]
    pub state: MissionState,
    /// The run's clock at the last tick.
    pub time_s: f64,
    /// Simulated time: the largest step a robot reported × the step length.
    pub sim_time_s: f64,
    /// Expected robots that have not said hello yet.
    pub awaiting: Vec<String>,
    /// Role → robot.
    pub coalition: BTreeMap<String, String>,
    /// Every robot that said hello, by id.
    pub robots: Vec<RobotStatus>,
    /// The adaptable tasks, in mission order.
    pub adaptable: Vec<AdaptableStatus>,
    /// Every task of the plans with its state and robot
    /// ([`Coordinator::task_progress`]).
    #[serde(default)]
    pub tasks: Vec<TaskProgress>,
    /// The newest version of every plugin the mission uses, by name: the
    /// skills its tasks and its alternatives' tasks run, its alternatives'
    /// triggers, and plugins deployed since the start
    /// ([`Coordinator::used_plugins`]; `adaptask status --all` lists
    /// [`Status::catalog`] here instead).
    pub plugins: Vec<CatalogEntry>,
    /// The newest version of every plugin in the coordinator's catalog, by name.
    #[serde(default)]
    pub catalog: Vec<CatalogEntry>,
}

impl Coordinator {
    /// The mission's status now.
    pub fn status(&self) -> Status {
        let state = match (&self.outcome, &self.stage) {
            (Some(Outcome::Completed), _) => MissionState::Completed,
            (Some(Outcome::Failed { reason }), _) => MissionState::Failed {
                reason: reason.clone(),
            },
            (None, Stage::Forming(_)) => MissionState::Forming,
            (None, Stage::Running(_)) => MissionState::Running,
        };
        let folder = self.folder();
        let coalition = self
            .plans()
            .map(|p| p.coalition.clone())
            .unwrap_or_default();
        let robots = self
            .inventory
            .iter()
            .map(|(id, r)| RobotStatus {
                robot: id.clone(),
                role: r.role.clone(),
                phase: r.phase,
                current: r.report.current.clone(),
                activity: if coalition.values().any(|robot| robot == id) {
                    self.clause(id, false)
                } else {
                    String::new()
                },
                step: r.report.step,
                pose: r.report.pose,
                battery: r.battery,
                revision: r.revision,
                ready_revision: r.ready,
                ready_at_s: r.ready_at_s,
                last_seen_s: r.last_seen_s,
            })
            .collect();
        let mut adaptable = Vec::new();
        folder.mission.root.walk(&mut |t| {
            let TaskKind::Adaptable { role } = &t.kind else {
                return;
            };
            let (alternatives, default) = selection(folder, &t.name);
            let decision = self.decisions.get(&t.name);
            adaptable.push(AdaptableStatus {
                task: t.name.clone(),
                robot: coalition.get(role).cloned(),
                alternatives,
                default,
                decided: self.deciding.contains_key(&t.name) || decision.is_some(),
                choice: decision.and_then(|d| d.alternative.clone()),
                answers: decision
                    .map(|d| d.answers.iter().map(AnswerStatus::from).collect())
                    .unwrap_or_default(),
            });
        });
        Status {
            mission: folder.mission.name.clone(),
            state,
            time_s: self.now_s,
            sim_time_s: self.max_step as f64 * self.dt_s,
            awaiting: self
                .expected
                .iter()
                .filter(|r| !self.inventory.contains(r))
                .cloned()
                .collect(),
            coalition,
            robots,
            adaptable,
            tasks: self.task_progress(),
            plugins: self.used_catalog(),
            catalog: self.catalog.latest_all().cloned().collect(),
        }
    }
}

impl fmt::Display for Status {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "mission {}: {} (simulated {:.1} s)",
            self.mission, self.state, self.sim_time_s
        )?;
        if !self.awaiting.is_empty() {
            write!(f, "\nawaiting hello from: {}", self.awaiting.join(", "))?;
        }
        if !self.coalition.is_empty() {
            write!(f, "\ncoalition:")?;
            for (role, robot) in &self.coalition {
                write!(f, "\n  {role} → {robot}")?;
            }
        }
        if !self.robots.is_empty() {
            write!(f, "\nrobots:")?;
        }
        for r in &self.robots {
            write!(
                f,
                "\n  {} ({}, {}) at step {}: {}",
                r.robot,
                r.role.as_deref().unwrap_or("no role"),
                r.phase.as_str(),
                r.step,
                r.current,
            )?;
            if r.revision > 0 {
                match r.ready_revision {
                    Some(ready) => write!(f, "; plans r{}, holds r{ready}", r.revision)?,
                    None => write!(f, "; plans r{}, not ready yet", r.revision)?,
                }
            }
            if !r.activity.is_empty() {
                write!(f, "\n    {}", r.activity)?;
            }
        }
        for task in &self.adaptable {
            write!(
                f,
                "\nadaptable {} ({}): {}",
                task.task,
                task.robot.as_deref().unwrap_or("no robot"),
                display_selection(&task.alternatives, task.default.as_deref())
            )?;
            match (&task.choice, task.decided) {
                (Some(choice), _) => write!(f, " — chose {choice}")?,
                (None, true) => write!(f, " — deciding")?,
                (None, false) => write!(f, " — not decided")?,
            }
            for answer in &task.answers {
                write!(f, "\n    {}: {}", answer.alternative, answer.outcome)?;
            }
        }
        if !self.plugins.is_empty() {
            write!(f, "\nplugins:")?;
        }
        for p in &self.plugins {
            write!(
                f,
                "\n  {} v{} ({})",
                p.name,
                p.version,
                sha_prefix(&p.sha256)
            )?;
        }
        let more = self
            .catalog
            .iter()
            .filter(|c| !self.plugins.iter().any(|p| p.name == c.name))
            .count();
        if more > 0 {
            write!(
                f,
                "\n  ({more} more in the catalog, which the mission does not use: adaptask status --all)"
            )?;
        }
        Ok(())
    }
}
