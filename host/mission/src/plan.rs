//! Local plans: the public, serializable result of synthesis.
//!
//! JSON shape (a fixed public interface):
//! `{"coalition": {role: robot}, "robots": [{"robot", "role", "main": [step],
//! "alternatives": {name: [step]}}]}`; each step has `"kind"` (`task`, `send`,
//! `wait`, `adaptable`, `adaptation-wait`) and `"name"`, plus the fields below
//! when they apply.

use std::collections::BTreeMap;
use std::fmt;

use serde::{Deserialize, Serialize};

/// The id used as `from` of a wait on a human task's completion event.
pub use crate::validate::ENVIRONMENT;

/// Every robot's local plans.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct Plans {
    /// Managed role → robot id.
    pub coalition: BTreeMap<String, String>,
    /// One entry per coalition robot, by robot id.
    pub robots: Vec<RobotPlans>,
}

impl Plans {
    /// The plans of robot `id`.
    pub fn robot(&self, id: &str) -> Option<&RobotPlans> {
        self.robots.iter().find(|r| r.robot == id)
    }

    /// The number of steps of every plan, main and adaptation plans.
    pub fn steps(&self) -> usize {
        self.robots
            .iter()
            .map(|r| r.main.len() + r.alternatives.values().map(Vec::len).sum::<usize>())
            .sum()
    }
}

/// One robot's main local plan and its local adaptation plans.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RobotPlans {
    /// Robot id.
    pub robot: String,
    /// The role it plays.
    pub role: String,
    /// The main local plan.
    pub main: Vec<Step>,
    /// Local adaptation plans, for the alternatives the robot takes part in.
    pub alternatives: BTreeMap<String, Vec<Step>>,
}

/// What a step does.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum StepKind {
    /// Run a skill for a concrete task.
    Task,
    /// Tell robot `to` that task `name` is done.
    Send,
    /// Wait until robot `from` (or the environment, for a human task) says task `name` is done.
    Wait,
    /// Evaluate the triggers of adaptable task `name`, choose, broadcast, run the chosen plan.
    Adaptable,
    /// Wait for the choice made at adaptable task `name`, then run this robot's plan for it.
    AdaptationWait,
}

impl fmt::Display for StepKind {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            StepKind::Task => "task",
            StepKind::Send => "send",
            StepKind::Wait => "wait",
            StepKind::Adaptable => "adaptable",
            StepKind::AdaptationWait => "adaptation-wait",
        })
    }
}

/// One step of a local plan.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Step {
    /// What it does.
    pub kind: StepKind,
    /// The task it is about (the task run, signalled, awaited or adapted).
    pub name: String,
    /// `send`: the robot told.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub to: Option<String>,
    /// `wait`: the robot awaited, or [`ENVIRONMENT`] for a human task.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub from: Option<String>,
    /// `wait` on the environment: the not-managed role doing the task.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub role: Option<String>,
    /// `task`: the skill to run.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub skill: Option<String>,
    /// `task`: the skill's parameters.
    #[serde(default, skip_serializing_if = "BTreeMap::is_empty")]
    pub params: BTreeMap<String, String>,
    /// `adaptable`: the alternatives in selection order (priority high to
    /// low, ties by name); their triggers are evaluated in this order.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub alternatives: Vec<String>,
    /// `adaptable`: the alternative to run when no trigger holds.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub default: Option<String>,
    /// `wait` on the environment: the world event that says the human task
    /// is done (the task's `done_when`, e.g. `meal-loaded`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub done_when: Option<String>,
    /// `wait` on the environment: simulated seconds the robot waits for
    /// `done_when` before it fails the task (the human task's `timeout_s`;
    /// `None`: as long as the mission runs).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub timeout_s: Option<f64>,
}

impl Step {
    /// A step with only a kind and a name.
    pub fn new(kind: StepKind, name: impl Into<String>) -> Self {
        Step {
            kind,
            name: name.into(),
            to: None,
            from: None,
            role: None,
            skill: None,
            params: BTreeMap::new(),
            alternatives: Vec::new(),
            default: None,
            done_when: None,
            timeout_s: None,
        }
    }
}

impl fmt::Display for Step {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self.kind {
            StepKind::Task => {
                write!(f, "task {}", self.name)?;
                if let Some(skill) = &self.skill {
                    write!(f, " [{skill}")?;
                    for (k, v) in &self.params {
                        write!(f, " {k}={v}")?;
                    }
                    write!(f, "]")?;
                }
                Ok(())
            }
            StepKind::Send => write!(
                f,
                "send {} -> {}",
                self.name,
                self.to.as_deref().unwrap_or("?")
            ),
            StepKind::Wait => match (&self.role, &self.done_when) {
                (Some(role), Some(event)) => {
                    write!(
                        f,
                        "wait {} <- {} ({role}, on {event}",
                        self.name,
                        self.from.as_deref().unwrap_or("?")
                    )?;
                    if let Some(timeout) = self.timeout_s {
                        write!(f, ", timeout {timeout} s")?;
                    }
                    f.write_str(")")
                }
                (Some(role), None) => write!(
                    f,
                    "wait {} <- {} ({role})",
                    self.name,
                    self.from.as_deref().unwrap_or("?")
                ),
                (None, _) => write!(
                    f,
                    "wait {} <- {}",
                    self.name,
                    self.from.as_deref().unwrap_or("?")
                ),
            },
            StepKind::Adaptable => {
                write!(
                    f,
                    "adaptable {} [{}]",
                    self.name,
                    self.alternatives.join(" > ")
                )?;
                if let Some(d) = &self.default {
                    write!(f, " default {d}")?;
                }
                Ok(())
            }
            StepKind::AdaptationWait => write!(f, "adaptation-wait {}", self.name),
        }
    }
}
