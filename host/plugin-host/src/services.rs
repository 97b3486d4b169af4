//! What the host offers plugins, as plain Rust traits with plain types that
//! mirror the WIT interfaces (`hospital` is answered from `Perception` and
//! `Knowledge`). The runtime calls these from the generated
//! bindings; the robot runtime implements them over the simulation (and
//! [`crate::memory`] over plain in-memory data).

use std::sync::Arc;

/// A named parameter `(name, value)`.
pub type Param = (String, String);

/// A point on the map, in metres.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Position {
    /// East, metres.
    pub x: f64,
    /// North, metres.
    pub y: f64,
}

/// A robot pose.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Pose {
    /// East, metres.
    pub x: f64,
    /// North, metres.
    pub y: f64,
    /// Heading, radians counter-clockwise from east.
    pub theta: f64,
}

/// What kind of human.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum HumanKind {
    /// A patient.
    Patient,
    /// A nurse.
    Nurse,
    /// A visitor.
    Visitor,
    /// Other hospital staff.
    Staff,
    /// Anyone else.
    Other,
}

/// What a human's body is doing.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Posture {
    /// Standing still.
    Standing,
    /// Sitting.
    Sitting,
    /// Lying.
    Lying,
    /// Walking.
    Walking,
    /// Not known.
    Unknown,
}

/// A perceived human.
#[derive(Debug, Clone, PartialEq)]
pub struct Human {
    /// Stable id (e.g. `inpatient`).
    pub id: String,
    /// What kind of human.
    pub kind: HumanKind,
    /// What the human's body is doing.
    pub posture: Posture,
    /// Where the human is.
    pub position: Position,
}

/// The perceived state of a named object.
#[derive(Debug, Clone, PartialEq)]
pub struct ObjectInfo {
    /// Object name.
    pub name: String,
    /// `on-tray`, `on-table`, `held`, `folded`, `unfolded`, ...
    pub state: String,
    /// Robot id or place name holding it.
    pub holder: Option<String>,
    /// Where it is.
    pub position: Position,
}

/// Progress of a navigation goal.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum NavigationStatus {
    /// No goal.
    Idle,
    /// Under way.
    Moving,
    /// Reached.
    Arrived,
    /// Unreachable, with the reason.
    Failed(String),
}

/// Progress of an object action.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum ActionStatus {
    /// No action.
    Idle,
    /// Under way.
    InProgress,
    /// Completed.
    Done,
    /// Failed, with the reason.
    Failed(String),
}

/// Whether a command was accepted.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum CommandOutcome {
    /// Accepted and under way.
    Accepted,
    /// Refused, with the reason.
    Refused(String),
}

/// Behaviour-tree status returned by a skill run.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Status {
    /// Needs more ticks.
    Running,
    /// Goal achieved.
    Success,
    /// Goal cannot be achieved, with the skill's reason.
    Failure(String),
}

/// Where a trigger is evaluated (the WIT `context` record).
#[derive(Debug, Clone, PartialEq, Eq, Default)]
pub struct TriggerContext {
    /// The mission's name.
    pub mission: String,
    /// The adaptable task being decided.
    pub adaptable_task: String,
    /// The alternative the trigger guards.
    pub alternative: String,
    /// The deciding robot's id.
    pub robot: String,
    /// The parameters of the alternative's `trigger` block.
    pub params: Vec<Param>,
}

/// A trigger's answer: whether the alternative applies, and why.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Verdict {
    /// True when the alternative applies.
    pub holds: bool,
    /// The trigger's short reason (e.g. "2 people in patient_room").
    pub reason: String,
}

/// The robot's knowledge base (`knowledge` and, for skills, `knowledge-write`).
pub trait Knowledge: Send + Sync {
    /// The value under `key`.
    fn get(&self, key: &str) -> Option<String>;
    /// Stores `value` under `key`.
    fn set(&self, key: &str, value: &str);
}

/// The robot's perception of the world (`perception`).
pub trait Perception: Send + Sync {
    /// This robot's id.
    fn robot_id(&self) -> String;
    /// This robot's pose.
    fn own_pose(&self) -> Pose;
    /// The humans in a room; `Err` naming the room when the map has none of that name.
    fn humans_in_room(&self, room: &str) -> Result<Vec<Human>, String>;
    /// How many humans are in a room, not counting `except`; `Err` naming
    /// the room when the map has none of that name.
    fn count_in_room(&self, room: &str, except: Option<&str>) -> Result<u32, String> {
        let humans = self.humans_in_room(room)?;
        let n = humans
            .iter()
            .filter(|h| Some(h.id.as_str()) != except)
            .count();
        Ok(u32::try_from(n).unwrap_or(u32::MAX))
    }
    /// The humans within `radius` metres of `center`.
    fn humans_within(&self, center: Position, radius: f64) -> Vec<Human>;
    /// How many people of `kind` are in a room; `Err` naming the room when
    /// the map has none of that name. `kind` is the simulation's name of a
    /// kind of person (`inpatient`, `nurse`, `technician`, `resident`, ...;
    /// see `adaptask_sim_ipc::HumanKind`), finer than [`HumanKind`]; an
    /// unknown kind counts nobody.
    fn count_kind_in_room(&self, room: &str, kind: &str) -> Result<u32, String>;
    /// How many people of `kind` (as in [`Perception::count_kind_in_room`])
    /// are within `radius` metres of `center`.
    fn count_kind_within(&self, center: Position, radius: f64, kind: &str) -> u32;
    /// The state of a named object.
    fn object_state(&self, name: &str) -> Option<ObjectInfo>;
    /// Progress of the navigation goal.
    fn navigation(&self) -> NavigationStatus;
    /// Progress of the object action.
    fn action(&self) -> ActionStatus;
}

/// The robot's motion and manipulation commands (`motion`,
/// `hospital-actions` for `unfold`, `actions` for `act`).
pub trait Motion: Send + Sync {
    /// Navigate to a named place.
    fn go_to_place(&self, place: &str) -> CommandOutcome;
    /// Navigate to a point.
    fn go_to_point(&self, target: Position) -> CommandOutcome;
    /// Drive with a velocity.
    fn set_velocity(&self, linear: f64, angular: f64) -> CommandOutcome;
    /// Stop and cancel the goal.
    fn stop(&self);
    /// Pick a named object.
    fn pick(&self, object: &str) -> CommandOutcome;
    /// Place the held object on a place.
    fn place(&self, object: &str, place: &str) -> CommandOutcome;
    /// Unfold an object at a place.
    fn unfold(&self, object: &str, place: &str) -> CommandOutcome;
    /// Take the data action `action` (map.yaml `actions:`) on `object`;
    /// progress through [`Perception::action`].
    fn act(&self, action: &str, object: &str) -> CommandOutcome;
}

/// Requests to the rest of the fleet (`fleet`).
pub trait Fleet: Send + Sync {
    /// Call the robot playing `role`.
    fn call_robot(&self, role: &str, reason: &str) -> CommandOutcome;
}

/// The simulation clock, which WASI's clocks show plugins.
pub trait Clock: Send + Sync {
    /// Simulation seconds since the start.
    fn now(&self) -> f64;
    /// Simulation steps since the start.
    fn step(&self) -> u64;
}

/// Everything one plugin instance may use. Triggers only reach the read-only
/// parts: their world does not import `knowledge-write`, `motion`, `actions`
/// or `fleet`.
#[derive(Clone)]
pub struct Services {
    /// The knowledge base.
    pub knowledge: Arc<dyn Knowledge>,
    /// Perception.
    pub perception: Arc<dyn Perception>,
    /// Motion commands.
    pub motion: Arc<dyn Motion>,
    /// Fleet requests.
    pub fleet: Arc<dyn Fleet>,
    /// The clock.
    pub clock: Arc<dyn Clock>,
}

impl std::fmt::Debug for Services {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Services")
            .field("robot", &self.perception.robot_id())
            .finish_non_exhaustive()
    }
}
