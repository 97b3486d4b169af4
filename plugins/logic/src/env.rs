//! Plain mirrors of the WIT types and the traits through which the logic
//! reads (and, for skills, changes) the world.

/// A named parameter: `(name, value)`.
pub type Param = (String, String);

/// The perceived state of a named object.
#[derive(Debug, Clone, PartialEq)]
pub struct ObjectInfo {
    /// Object name.
    pub name: String,
    /// `on-tray`, `on-table`, `held`, `folded`, `unfolded`, ...
    pub state: String,
    /// Robot id or place name holding the object.
    pub holder: Option<String>,
    /// East coordinate in metres.
    pub x: f64,
    /// North coordinate in metres.
    pub y: f64,
}

/// Progress of a navigation goal.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Navigation {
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
pub enum Action {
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
pub enum Outcome {
    /// Accepted and under way.
    Accepted,
    /// Refused, with the reason.
    Refused(String),
}

/// Behaviour-tree node status.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Status {
    /// Needs more ticks.
    Running,
    /// Goal achieved.
    Success,
    /// Goal cannot be achieved.
    Failure,
}

/// A trigger's answer: whether the alternative applies, and why.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Verdict {
    /// True when the alternative applies.
    pub holds: bool,
    /// A short reason, e.g. `inpatient bedridden, alone in patient_room`.
    pub reason: String,
}

/// What a trigger may read.
pub trait TriggerEnv {
    /// The patient's mobility from the clinical record; `Err` naming the key
    /// when there is no record or its value is unknown.
    fn mobility(&self, patient: &str) -> Result<crate::clinical::Mobility, String>;
    /// How many people are in the named room, not counting `except`; `Err`
    /// when there is no such room.
    fn count_in_room(&self, room: &str, except: Option<&str>) -> Result<u32, String>;
    /// The fact stored under `key` in the knowledge base, if any.
    fn knowledge(&self, key: &str) -> Option<String>;
    /// How many people of `kind` (the simulation's kind names: `nurse`,
    /// `technician`, `resident`, ...) are in the named room; `Err` when there
    /// is no such room.
    fn count_kind_in_room(&self, room: &str, kind: &str) -> Result<u32, String>;
    /// The perceived state of the named object, none when it is not perceived.
    fn object_state(&self, name: &str) -> Option<ObjectInfo>;
}

/// What a skill may read and command.
pub trait SkillEnv {
    /// This robot's id.
    fn robot_id(&self) -> String;
    /// The perceived state of the named object.
    fn object_state(&self, name: &str) -> Option<ObjectInfo>;
    /// Progress of the navigation goal.
    fn navigation(&self) -> Navigation;
    /// Progress of the object action.
    fn action(&self) -> Action;
    /// Simulation time in seconds.
    fn now(&self) -> f64;
    /// Navigate to a named place.
    fn go_to_place(&mut self, place: &str) -> Outcome;
    /// Stop moving.
    fn stop(&mut self);
    /// Pick the named object.
    fn pick(&mut self, object: &str) -> Outcome;
    /// Place the held object on a place.
    fn place(&mut self, object: &str, place: &str) -> Outcome;
    /// Unfold a foldable object at a place.
    fn unfold(&mut self, object: &str, place: &str) -> Outcome;
    /// Take the data action `action` (a `by: robot` action of the map) on
    /// `object`; progress through [`SkillEnv::action`].
    fn act(&mut self, action: &str, object: &str) -> Outcome;
    /// The fact stored under `key` in the knowledge base, if any.
    fn knowledge(&self, key: &str) -> Option<String>;
    /// How many people of `kind` (the simulation's kind names) are within
    /// `radius` metres of this robot.
    fn count_kind_within(&self, radius: f64, kind: &str) -> u32;
    /// How many people of `kind` are in the named room; `Err` when there is
    /// no such room.
    fn count_kind_in_room(&self, room: &str, kind: &str) -> Result<u32, String>;
    /// Call the robot playing `role`.
    fn call_robot(&mut self, role: &str, reason: &str) -> Outcome;
    /// Store a fact in the knowledge base.
    fn set_knowledge(&mut self, key: &str, value: &str);
    /// Log a message at info level.
    fn log(&mut self, message: &str);
}
