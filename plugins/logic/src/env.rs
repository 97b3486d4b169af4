//! Plain mirrors of the WIT types and the traits through which the logic
//! reads (and, for skills, changes) the world.

/// A named parameter: `(name, value)`.
pub type Param = (String, String);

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
    /// Stable identifier (a trigger's `patient` parameter names one).
    pub id: String,
    /// What kind of human.
    pub kind: HumanKind,
    /// What the human's body is doing.
    pub posture: Posture,
    /// East coordinate in metres.
    pub x: f64,
    /// North coordinate in metres.
    pub y: f64,
}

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

/// What a trigger may read.
pub trait TriggerEnv {
    /// The knowledge-base value under `key`.
    fn knowledge(&self, key: &str) -> Option<String>;
    /// The humans inside the named room; `Err` when there is no such room.
    fn humans_in_room(&self, room: &str) -> Result<Vec<Human>, String>;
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
    /// Call the robot playing `role`.
    fn call_robot(&mut self, role: &str, reason: &str) -> Outcome;
    /// Store a fact in the knowledge base.
    fn set_knowledge(&mut self, key: &str, value: &str);
    /// Log a message at info level.
    fn log(&mut self, message: &str);
}
