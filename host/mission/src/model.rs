//! The validated, in-memory form of a mission folder: the iHTN of the mission
//! and of each adaptation alternative, the robot inventory, the skill
//! descriptors and the map.
//!
//! Every item that a later check may complain about keeps its [`Loc`]
//! (file, line, column) so errors can point at the YAML that caused them.
//! Locations are not serialized: the serialized form is stable across edits
//! that only move text around.

use std::collections::BTreeMap;
use std::fmt;
use std::path::PathBuf;
use std::sync::Arc;

use serde::Serialize;

use crate::map::Map;

/// A position in a mission-folder file: `file:line:col`, 1-based; line 0
/// means the whole file (shown as just `file`).
#[derive(Debug, Clone, PartialEq, Eq, PartialOrd, Ord, Hash, Default)]
pub struct Loc {
    /// The file, as found under the mission folder (folder path included).
    pub file: Arc<str>,
    /// 1-based line.
    pub line: usize,
    /// 1-based column.
    pub col: usize,
}

impl fmt::Display for Loc {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if self.line == 0 {
            write!(f, "{}", self.file)
        } else {
            write!(f, "{}:{}:{}", self.file, self.line, self.col)
        }
    }
}

/// Locations of an item's fields, keyed by a dotted field path such as
/// `role`, `params.place` or `skills.2`.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct FieldLocs(pub BTreeMap<String, Loc>);

impl FieldLocs {
    /// The location of `field`, or `fallback` when it was not recorded.
    pub fn get(&self, field: &str, fallback: &Loc) -> Loc {
        self.0.get(field).unwrap_or(fallback).clone()
    }
}

/// A whole mission folder, parsed and validated.
#[derive(Debug, Clone, Serialize)]
pub struct MissionFolder {
    /// The folder it was loaded from.
    #[serde(skip)]
    pub dir: PathBuf,
    /// `mission.yaml`.
    pub mission: Mission,
    /// `alternatives/*.yaml`, sorted by alternative name.
    pub alternatives: Vec<Alternative>,
    /// `robots.yaml`, in file order.
    pub robots: Vec<Robot>,
    /// `skills.yaml`, by skill name.
    pub skills: BTreeMap<String, Skill>,
    /// `map.yaml`.
    pub map: Map,
}

/// `mission.yaml`: the global mission.
#[derive(Debug, Clone, Serialize)]
pub struct Mission {
    /// Mission name.
    pub name: String,
    /// Free text.
    pub description: Option<String>,
    /// Time and battery limits every robot's share must respect.
    pub limits: Limits,
    /// What to do when a coalition robot is lost (`on_robot_loss:`); `None`
    /// (no block): a lost robot fails the mission.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub on_robot_loss: Option<RobotLossPolicy>,
    /// The roles of the mission, by name.
    pub roles: BTreeMap<String, Role>,
    /// The root of the task tree.
    pub root: Task,
}

/// Mission-wide limits used by coalition formation.
#[derive(Debug, Clone, Copy, PartialEq, Default, Serialize)]
pub struct Limits {
    /// Every robot's estimated share of the mission must end within this many seconds.
    pub time_bound_s: Option<f64>,
    /// No robot may end its share of the mission below this battery percentage.
    pub min_battery_pct: Option<f64>,
}

/// What the coordinator does when a coalition robot is lost (`on_robot_loss:`).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct RobotLossPolicy {
    /// A coalition robot silent this long is lost, seconds.
    pub lost_after_s: f64,
    /// Whether a lost robot's role is given to another robot (otherwise the mission fails).
    pub replace: bool,
    /// Which robot keeps the role when a lost robot comes back after it was replaced.
    pub reconcile: Reconcile,
}

/// Which robot keeps a role when its lost robot comes back after it was
/// replaced (`on_robot_loss.reconcile`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum Reconcile {
    /// The replacement keeps the role; the returning robot is released (the default).
    KeepReplacement,
    /// The returning robot takes its role back; the replacement is released.
    KeepOriginal,
}

/// A role: played by a robot (managed) or by a human / fixed equipment (not managed).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Role {
    /// Whether the coordinator assigns a robot to the role.
    pub managed: bool,
    /// Free text.
    pub description: Option<String>,
    /// Where the role is declared.
    #[serde(skip)]
    pub loc: Loc,
}

/// How a method orders its subtasks.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Order {
    /// One after the other, in the listed order.
    Sequential,
    /// In any order; in parallel when on different robots.
    Unordered,
}

/// A node of the task tree.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Task {
    /// Task name, unique within its tree.
    pub name: String,
    /// What kind of task it is.
    pub kind: TaskKind,
    /// Where the task is declared (its `task:` value).
    #[serde(skip)]
    pub loc: Loc,
    /// Where its fields are (`role`, `skill`, `method`, `done_when`,
    /// `timeout_s`, `params.<key>`).
    #[serde(skip)]
    pub field_locs: FieldLocs,
}

/// The three kinds of tasks of an iHTN.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum TaskKind {
    /// Refined by one method into subtasks.
    Abstract {
        /// The method name.
        method: String,
        /// How the subtasks are ordered.
        order: Order,
        /// The subtasks (never empty).
        subtasks: Vec<Task>,
    },
    /// A leaf bound to a role; `skill` is `None` and `done_when` is `Some`
    /// exactly when the role is not managed (the task is done by a human and
    /// observed as the event `done_when`).
    Concrete {
        /// The role that performs the task.
        role: String,
        /// The skill a robot runs for it (none for not-managed roles).
        skill: Option<String>,
        /// Skill parameters (scalars as strings). The key `place` names a map place.
        params: BTreeMap<String, String>,
        /// Not-managed roles: the world event (kebab-case, e.g. `meal-loaded`)
        /// that says the task is done; robots that wait for the task wait for it.
        #[serde(skip_serializing_if = "Option::is_none")]
        done_when: Option<String>,
        /// Not-managed roles: how many simulated seconds a robot waits for
        /// the task's `done_when` event before it fails the task (`None`:
        /// as long as the mission runs).
        #[serde(skip_serializing_if = "Option::is_none")]
        timeout_s: Option<f64>,
    },
    /// A leaf bound to a role, refined at run time by one of its alternatives.
    Adaptable {
        /// The role whose robot evaluates the triggers.
        role: String,
    },
}

impl Task {
    /// The role of a leaf task, `None` for abstract tasks.
    pub fn role(&self) -> Option<&str> {
        match &self.kind {
            TaskKind::Abstract { .. } => None,
            TaskKind::Concrete { role, .. } | TaskKind::Adaptable { role } => Some(role),
        }
    }

    /// Visits this task and all its descendants in depth-first, listed order.
    pub fn walk<'a>(&'a self, visit: &mut impl FnMut(&'a Task)) {
        visit(self);
        if let TaskKind::Abstract { subtasks, .. } = &self.kind {
            for sub in subtasks {
                sub.walk(visit);
            }
        }
    }
}

/// `alternatives/<file>.yaml`: one way to refine an adaptable task.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Alternative {
    /// Alternative name, unique in the folder.
    pub name: String,
    /// The adaptable task of the mission it refines.
    pub refines: String,
    /// Higher wins when several triggers hold; ties go to the smaller name.
    pub priority: i64,
    /// The alternative to run when no trigger holds (at most one per adaptable task).
    pub default: bool,
    /// The trigger function deciding whether the alternative fits.
    pub trigger: Trigger,
    /// Roles that do not wait at the alternative's end for the others (only
    /// the adaptable task's role waits there: the join). Empty by default,
    /// the paper's join semantics.
    pub leaves_early: Vec<String>,
    /// Roles declared by the alternative (shared ones must agree with the mission's).
    pub roles: BTreeMap<String, Role>,
    /// The sub-mission.
    pub root: Task,
    /// Where the alternative is declared (its `name:` value).
    #[serde(skip)]
    pub loc: Loc,
    /// Where its fields are (`refines`, `default`, `trigger.skills.<i>`, ...).
    #[serde(skip)]
    pub field_locs: FieldLocs,
}

/// A trigger function: a WebAssembly plugin with parameters.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Trigger {
    /// Plugin name.
    pub plugin: String,
    /// Parameters passed to the plugin (scalars as strings).
    pub params: BTreeMap<String, String>,
    /// Skills the evaluating robot needs (e.g. reading a clinical record).
    pub skills: Vec<String>,
}

/// A robot of the inventory.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Robot {
    /// Unique id.
    pub id: String,
    /// Robot model (free text).
    pub model: String,
    /// Maximum (and planning) speed in m/s.
    pub max_speed: f64,
    /// Skills it has.
    pub skills: Vec<String>,
    /// Battery in percent.
    pub battery: f64,
    /// Where it is.
    pub pose: Pose,
    /// Whether it can take a role now.
    pub state: RobotState,
    /// Where the robot is declared (its `id:` value).
    #[serde(skip)]
    pub loc: Loc,
    /// Where its fields are (`pose`, `skills.<i>`, `battery`, ...).
    #[serde(skip)]
    pub field_locs: FieldLocs,
}

/// A robot's position: a named place or world coordinates.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(untagged)]
pub enum Pose {
    /// At a named place of the map.
    Place {
        /// The place name.
        place: String,
    },
    /// At world coordinates (metres, radians).
    Coordinates {
        /// x in metres.
        x: f64,
        /// y in metres.
        y: f64,
        /// Heading in radians.
        theta: f64,
    },
}

/// A robot's availability.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum RobotState {
    /// Available for a role.
    Ready,
    /// Working on another mission.
    Busy,
    /// Docked and charging.
    Charging,
    /// Not reachable.
    Offline,
}

impl fmt::Display for RobotState {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            RobotState::Ready => "ready",
            RobotState::Busy => "busy",
            RobotState::Charging => "charging",
            RobotState::Offline => "offline",
        })
    }
}

/// A skill descriptor from `skills.yaml`.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Skill {
    /// The plugin implementing the skill.
    pub plugin: String,
    /// How long it takes.
    pub cost: Cost,
    /// Battery drawn while running, in percent per second.
    pub energy_per_s: f64,
    /// Where its `plugin:` value is (default when built in code).
    #[serde(skip)]
    pub plugin_loc: Loc,
}

/// A skill's duration model.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Cost {
    /// Shortest route length to the task's `place` divided by the robot's max speed.
    Navigation,
    /// A fixed duration in seconds.
    ConstantS(f64),
}

impl MissionFolder {
    /// The destination of a navigation task: the `place` parameter of a
    /// concrete task whose skill has the `navigation` cost model.
    pub fn navigation_target<'a>(&self, task: &'a Task) -> Option<&'a str> {
        match &task.kind {
            TaskKind::Concrete {
                skill: Some(skill),
                params,
                ..
            } if self
                .skills
                .get(skill)
                .is_some_and(|s| s.cost == Cost::Navigation) =>
            {
                params.get("place").map(String::as_str)
            }
            _ => None,
        }
    }

    /// The alternative named `name`.
    pub fn alternative(&self, name: &str) -> Option<&Alternative> {
        self.alternatives.iter().find(|a| a.name == name)
    }

    /// The robot with id `id`.
    pub fn robot(&self, id: &str) -> Option<&Robot> {
        self.robots.iter().find(|r| r.id == id)
    }
}
