//! Messages from the coordinator to one robot.
//!
//! Fields holding [`Step`]s or a [`Map`] travel in the wire form of the
//! private `wire` module (every field always present), not in those types'
//! JSON-oriented serde form.

use std::collections::BTreeMap;

use adaptask_mission::Step;
use adaptask_mission::map::Map;
use serde::{Deserialize, Serialize};

/// A counter the coordinator raises with every assignment or plan update it
/// sends a robot; the robot's `Ready` names the revision it now holds.
pub type PlanRevision = u64;

/// Which WIT world a plugin implements.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash, Serialize, Deserialize)]
pub enum PluginWorld {
    /// A trigger function.
    Trigger,
    /// A skill.
    Skill,
}

/// A plugin a robot needs: fetched by content hash if not cached.
#[derive(Debug, Clone, PartialEq, Eq, PartialOrd, Ord, Serialize, Deserialize)]
pub struct PluginRef {
    /// Plugin name (as `skills.yaml` or an alternative's trigger names it).
    pub name: String,
    /// The coordinator's version number of that name.
    pub version: u32,
    /// SHA-256 of the component, lower-case hex.
    pub sha256: String,
    /// Its world.
    pub world: PluginWorld,
}

/// How to evaluate one alternative's trigger.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub struct TriggerRef {
    /// The trigger plugin's name.
    pub plugin: String,
    /// Its parameters.
    pub params: BTreeMap<String, String>,
}

/// A robot's part of the mission.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Assignment {
    /// The mission's name.
    pub mission: String,
    /// The revision of this robot's plans.
    pub revision: PlanRevision,
    /// The role the robot plays.
    pub role: String,
    /// Its main local plan.
    #[serde(with = "crate::wire::plan")]
    pub main: Vec<Step>,
    /// Its local adaptation plans, by alternative.
    #[serde(with = "crate::wire::plans")]
    pub alternatives: BTreeMap<String, Vec<Step>>,
    /// Role → robot, every managed role of the coalition.
    pub coalition: BTreeMap<String, String>,
    /// Skill name → the plugin implementing it, for the skills of its plans.
    pub skills: BTreeMap<String, String>,
    /// Alternative → its trigger, for the adaptable tasks this robot decides.
    pub triggers: BTreeMap<String, TriggerRef>,
    /// Every plugin the plans and triggers name.
    pub plugins: Vec<PluginRef>,
    /// Facts the robot's knowledge base starts with (e.g. clinical records).
    pub knowledge: BTreeMap<String, String>,
    /// The environment: places (navigation targets) and rooms (perception).
    #[serde(with = "crate::wire::map")]
    pub map: Map,
    /// Set when the robot takes over a lost robot's role: where to start.
    pub resume: Option<Resume>,
    /// Skill → the battery it draws while it runs, percent per second
    /// (`skills.yaml` `energy_per_s`, the model of the coalition's estimates),
    /// for the robot's own skills (protocol version 8).
    pub energy_per_s: BTreeMap<String, f64>,
    /// The mission's minimum battery, percent: below it the robot stops and
    /// reports [`RobotToCoordinator::Unable`](crate::RobotToCoordinator::Unable).
    pub min_battery_pct: Option<f64>,
}

/// A replacement's start: the lost robot's plans from the first step it did
/// not confirm done, and what the lost robot knew.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub struct Resume {
    /// The robot it replaces.
    pub replaces: String,
    /// Where in the plans it starts (the lost robot's last confirmed position).
    pub position: crate::robot_to_coordinator::PlanPosition,
    /// Adaptable task → the alternative chosen there, every choice made so far.
    pub choices: BTreeMap<String, String>,
}

/// The component bytes of a plugin, answering a fetch or offered on deploy.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct PluginOffer {
    /// Which plugin and version.
    pub plugin: PluginRef,
    /// The component (its SHA-256 is `plugin.sha256`).
    pub bytes: Vec<u8>,
}

/// A message from the coordinator to one robot.
// An assignment (plans, map with its objects and actions) is the largest
// variant; as for [`crate::Message`], a message is built once and moved a few
// times, so it stays unboxed and keeps its plain shape for pattern matching.
#[allow(clippy::large_enum_variant)]
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub enum CoordinatorToRobot {
    /// The hello was refused (another protocol version, unknown robot); the robot stops.
    Refused {
        /// Why, naming both versions when they differ.
        reason: String,
    },
    /// The robot's role and plans.
    Assign(Assignment),
    /// Some of the robot's plans changed (a deploy or retract).
    PlanUpdate {
        /// The revision of the robot's plans after this update.
        revision: PlanRevision,
        /// Changed local adaptation plans: `None` removes the alternative's plan.
        #[serde(with = "crate::wire::optional_plans")]
        alternatives: BTreeMap<String, Option<Vec<Step>>>,
        /// A new main plan, if it changed.
        #[serde(with = "crate::wire::optional_plan")]
        main: Option<Vec<Step>>,
        /// New selection orders, by adaptable task: alternatives in order and the default.
        selections: BTreeMap<String, (Vec<String>, Option<String>)>,
        /// Changed triggers: `None` removes the alternative's trigger.
        triggers: BTreeMap<String, Option<TriggerRef>>,
        /// Skills added (skill → plugin).
        skills: BTreeMap<String, String>,
        /// Plugins the robot now needs.
        plugins: Vec<PluginRef>,
        /// The coalition after the change.
        coalition: BTreeMap<String, String>,
    },
    /// Plugin bytes.
    PluginOffer(PluginOffer),
    /// Robot `lost` was lost and `replacement` plays its role now: the
    /// robot's sends to `lost` go to `replacement` from now on, and every
    /// sync it already sent to `lost` is sent to `replacement` again.
    Reassigned {
        /// The role.
        role: String,
        /// The robot lost.
        lost: String,
        /// The robot that took its role.
        replacement: String,
        /// The coalition after the change.
        coalition: BTreeMap<String, String>,
    },
    /// Answer to `Deciding { task }`: the task is marked decided (no deploy
    /// can change its alternatives any more, and every update sent before
    /// this message has arrived): evaluate the triggers now.
    Decide {
        /// The adaptable task.
        task: String,
    },
    /// The robot is no longer needed: it stops what it does and idles.
    Release {
        /// Why (e.g. the alternative it was recruited for was not chosen).
        reason: String,
    },
    /// A coordinator resumed from its journal asks the robot where it is
    /// (protocol version 7): a robot running its plans answers
    /// [`crate::RobotToCoordinator::Rejoined`] and goes on; a robot still
    /// saying hello ignores it.
    Rejoin {
        /// The mission the coordinator runs.
        mission: String,
    },
    /// The mission ended (failed elsewhere, or cancelled): halt the running skill and stop.
    Cancel {
        /// Why.
        reason: String,
    },
}
