//! The fixed-size `#[repr(C)]` payloads exchanged over iceoryx2.
//!
//! Enumerations travel as `u8` codes; each has a Rust enum with `code()` /
//! `from_code()` so that no invalid value can be read back silently.

use iceoryx2::prelude::ZeroCopySend;

use crate::detail::Detail;
use crate::name::Name;

/// Most robots a world state can carry.
pub const MAX_ROBOTS: usize = 128;
/// Most people a world state can carry.
pub const MAX_HUMANS: usize = 16;
/// Most objects a world state can carry.
pub const MAX_OBJECTS: usize = 32;

macro_rules! codes {
    ($(#[$meta:meta])* $name:ident { $($(#[$vmeta:meta])* $variant:ident = $code:expr, $text:expr;)+ }) => {
        $(#[$meta])*
        #[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
        pub enum $name {
            $($(#[$vmeta])* $variant,)+
        }

        impl $name {
            /// The wire code.
            pub fn code(self) -> u8 {
                match self { $(Self::$variant => $code,)+ }
            }

            /// The value of a wire code, if valid.
            pub fn from_code(code: u8) -> Option<Self> {
                match code { $($code => Some(Self::$variant),)+ _ => None }
            }

            /// The lower-case name used in traces, scenarios and perception.
            pub fn as_str(self) -> &'static str {
                match self { $(Self::$variant => $text,)+ }
            }

            /// The value named `text` (see [`Self::as_str`]).
            pub fn parse(text: &str) -> Option<Self> {
                match text { $($text => Some(Self::$variant),)+ _ => None }
            }

            /// Every value, in code order.
            pub const ALL: &'static [Self] = &[$(Self::$variant,)+];
        }

        impl std::fmt::Display for $name {
            fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                f.write_str(self.as_str())
            }
        }
    };
}

codes! {
    /// Navigation status of a robot.
    NavStatus {
        /// No goal.
        Idle = 0, "idle";
        /// Driving towards a goal.
        Moving = 1, "moving";
        /// The last goal was reached within tolerance.
        Arrived = 2, "arrived";
        /// No path from the robot to the goal.
        NoPath = 3, "failed-no-path";
        /// Blocked beyond the timeout.
        Blocked = 4, "failed-blocked";
        /// The goal place is not on the map.
        UnknownPlace = 5, "failed-unknown-place";
        /// Driven by velocity commands.
        Teleoperated = 6, "velocity";
    }
}

impl NavStatus {
    /// Whether this status is a failure.
    pub fn is_failure(self) -> bool {
        matches!(self, Self::NoPath | Self::Blocked | Self::UnknownPlace)
    }
}

codes! {
    /// What kind of person.
    HumanKind {
        /// A patient in a ward bed.
        Inpatient = 0, "inpatient";
        /// A visitor in the patient room.
        Visitor = 1, "visitor";
        /// A nurse.
        Nurse = 2, "nurse";
        /// Kitchen staff.
        KitchenAssistant = 3, "kitchen_assistant";
        /// Authorised laboratory personnel.
        Technician = 4, "technician";
        /// A resident of a nursing home.
        Resident = 5, "resident";
        /// A caregiver of a nursing home.
        Caregiver = 6, "caregiver";
        /// A receptionist.
        Receptionist = 7, "receptionist";
        /// The professional managing the hospital entrance.
        EntranceManager = 8, "entrance_manager";
        /// The healthcare operator in a ward who receives a person.
        HealthcareOperator = 9, "healthcare_operator";
        /// A pharmacist.
        Pharmacist = 10, "pharmacist";
    }
}

codes! {
    /// Clinical state of a person (only meaningful for the inpatient).
    HumanStatus {
        /// Not an inpatient.
        NotApplicable = 0, "n/a";
        /// Eats without help.
        SelfSufficient = 1, "self-sufficient";
        /// Needs help, can sit up.
        NeedsHelp = 2, "needs-help";
        /// Cannot leave the bed.
        Bedridden = 3, "bedridden";
    }
}

codes! {
    /// Where a person is.
    HumanPosture {
        /// Standing or walking.
        Standing = 0, "standing";
        /// Lying in bed.
        InBed = 1, "in-bed";
        /// Sitting by the table.
        ByTable = 2, "by-table";
    }
}

codes! {
    /// What a command asks for.
    CommandKind {
        /// Navigate to the place named `target`.
        GoToPlace = 0, "go-to-place";
        /// Navigate to (`x`, `y`).
        GoToPoint = 1, "go-to-point";
        /// Drive with linear `x` m/s and angular `y` rad/s (clamped to the robot's limits).
        Velocity = 2, "velocity";
        /// Stop and drop the goal.
        Stop = 3, "stop";
        /// No-op that only proves the link works (answered with [`EventKind::Hello`]).
        Hello = 7, "hello";
        /// Lock-step acknowledgement: the robot host has processed the world
        /// state of step `seq` (see [`RobotCommand::step_done`]). Never applied
        /// to the world and answered with no event.
        StepDone = 8, "step-done";
        /// Take the data action named `target` on the object named
        /// [`RobotCommand::object`] (see [`RobotCommand::act`]).
        Act = 9, "act";
    }
}

codes! {
    /// What an event reports.
    EventKind {
        /// Navigation goal reached.
        Arrived = 0, "arrived";
        /// Navigation failed (`status` says why).
        NavFailed = 1, "nav-failed";
        /// An object action succeeded.
        ActionDone = 2, "action-done";
        /// An object action failed (`detail` says why).
        ActionFailed = 3, "action-failed";
        /// Answer to [`CommandKind::Hello`].
        Hello = 6, "hello";
        /// A command was rejected (unknown robot, bad kind).
        Rejected = 7, "rejected";
        /// A world event declared by a data action (`event:`): `detail` is the
        /// event's name (e.g. `sample-deposited`), `robot` the robot at hand.
        Happened = 8, "happened";
    }
}

/// One robot in the world state.
#[repr(C)]
#[derive(Debug, Clone, Copy, Default, PartialEq, ZeroCopySend)]
pub struct RobotState {
    /// Robot id (from robots.yaml).
    pub id: Name,
    /// Position x, metres.
    pub x: f64,
    /// Position y, metres.
    pub y: f64,
    /// Heading, radians.
    pub theta: f64,
    /// Linear velocity, m/s.
    pub v: f64,
    /// Angular velocity, rad/s.
    pub w: f64,
    /// Current goal x (valid while moving / arrived).
    pub goal_x: f64,
    /// Current goal y.
    pub goal_y: f64,
    /// [`NavStatus`] code.
    pub nav: u8,
    /// Padding.
    pub reserved: [u8; 7],
}

impl RobotState {
    /// The navigation status (Idle if the code is invalid).
    pub fn nav_status(&self) -> NavStatus {
        NavStatus::from_code(self.nav).unwrap_or(NavStatus::Idle)
    }
}

/// One person in the world state.
#[repr(C)]
#[derive(Debug, Clone, Copy, Default, PartialEq, ZeroCopySend)]
pub struct HumanState {
    /// Person id, e.g. `inpatient`.
    pub id: Name,
    /// Position x, metres.
    pub x: f64,
    /// Position y, metres.
    pub y: f64,
    /// [`HumanKind`] code.
    pub kind: u8,
    /// [`HumanStatus`] code.
    pub status: u8,
    /// [`HumanPosture`] code.
    pub posture: u8,
    /// Padding.
    pub reserved: [u8; 5],
}

/// One object in the world state.
#[repr(C)]
#[derive(Debug, Clone, Copy, Default, PartialEq, ZeroCopySend)]
pub struct ObjectState {
    /// Object name (map.yaml `objects:`), e.g. `locked_drawer`.
    pub name: Name,
    /// Robot, person or place holding it, if any.
    pub holder: Name,
    /// Padding.
    pub reserved: [u8; 8],
    /// Its state, e.g. `in-drawer`.
    pub state: Name,
    /// Where the object is (its holder's position), x in metres.
    pub x: f64,
    /// y in metres.
    pub y: f64,
}

/// The whole world, published every tick.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, ZeroCopySend)]
pub struct WorldState {
    /// Simulation step (the clock).
    pub step: u64,
    /// Step length, seconds.
    pub dt: f64,
    /// Valid entries in `robots`.
    pub robot_count: u32,
    /// Valid entries in `humans`.
    pub human_count: u32,
    /// Valid entries in `objects`.
    pub object_count: u32,
    /// Padding.
    pub reserved: u32,
    /// Robots; only the first `robot_count` are valid.
    pub robots: [RobotState; MAX_ROBOTS],
    /// People; only the first `human_count` are valid.
    pub humans: [HumanState; MAX_HUMANS],
    /// Objects; only the first `object_count` are valid.
    pub objects: [ObjectState; MAX_OBJECTS],
}

impl Default for WorldState {
    fn default() -> Self {
        Self {
            step: 0,
            dt: 0.0,
            robot_count: 0,
            human_count: 0,
            object_count: 0,
            reserved: 0,
            robots: [RobotState::default(); MAX_ROBOTS],
            humans: [HumanState::default(); MAX_HUMANS],
            objects: [ObjectState::default(); MAX_OBJECTS],
        }
    }
}

impl WorldState {
    /// Resets `self` to [`WorldState::default`], writing only the entries
    /// that may differ from it: the valid ones. (Every writer starts from a
    /// default state and writes only valid entries, so the entries past the
    /// counts are default already.) The state is about 30 kB, of which a
    /// mission uses a few hundred bytes.
    pub fn reset(&mut self) {
        let (robots, humans, objects) = self.counts();
        self.robots[..robots].fill(RobotState::default());
        self.humans[..humans].fill(HumanState::default());
        self.objects[..objects].fill(ObjectState::default());
        self.step = 0;
        self.dt = 0.0;
        self.robot_count = 0;
        self.human_count = 0;
        self.object_count = 0;
        self.reserved = 0;
    }

    /// Makes `self` equal to `other`, copying only the valid entries of
    /// `other` and resetting those of `self` beyond them (both with default
    /// entries past their counts, as [`WorldState::reset`] says).
    pub fn copy_from(&mut self, other: &WorldState) {
        let (old_robots, old_humans, old_objects) = self.counts();
        let (robots, humans, objects) = other.counts();
        self.robots[..robots].copy_from_slice(&other.robots[..robots]);
        self.humans[..humans].copy_from_slice(&other.humans[..humans]);
        self.objects[..objects].copy_from_slice(&other.objects[..objects]);
        if old_robots > robots {
            self.robots[robots..old_robots].fill(RobotState::default());
        }
        if old_humans > humans {
            self.humans[humans..old_humans].fill(HumanState::default());
        }
        if old_objects > objects {
            self.objects[objects..old_objects].fill(ObjectState::default());
        }
        self.step = other.step;
        self.dt = other.dt;
        self.robot_count = other.robot_count;
        self.human_count = other.human_count;
        self.object_count = other.object_count;
        self.reserved = other.reserved;
    }

    /// The counts, each capped at its array's length.
    fn counts(&self) -> (usize, usize, usize) {
        (
            (self.robot_count as usize).min(MAX_ROBOTS),
            (self.human_count as usize).min(MAX_HUMANS),
            (self.object_count as usize).min(MAX_OBJECTS),
        )
    }

    /// The valid robots.
    pub fn robots(&self) -> &[RobotState] {
        &self.robots[..(self.robot_count as usize).min(MAX_ROBOTS)]
    }

    /// The valid people.
    pub fn humans(&self) -> &[HumanState] {
        &self.humans[..(self.human_count as usize).min(MAX_HUMANS)]
    }

    /// The valid objects.
    pub fn objects(&self) -> &[ObjectState] {
        &self.objects[..(self.object_count as usize).min(MAX_OBJECTS)]
    }

    /// The robot with this id.
    pub fn robot(&self, id: &str) -> Option<&RobotState> {
        self.robots().iter().find(|r| r.id.as_str() == id)
    }
}

/// A command from a robot host to the simulator.
#[repr(C)]
#[derive(Debug, Clone, Copy, Default, PartialEq, ZeroCopySend)]
pub struct RobotCommand {
    /// Sender-chosen sequence number, echoed in the resulting events.
    pub seq: u64,
    /// The robot to command.
    pub robot: Name,
    /// Place name, robot id or object target (see [`CommandKind`]).
    pub target: Name,
    /// x, or linear velocity.
    pub x: f64,
    /// y, or angular velocity.
    pub y: f64,
    /// [`CommandKind`] code.
    pub kind: u8,
    /// Padding.
    pub reserved: [u8; 7],
    /// The object of an [`CommandKind::Act`] command (empty otherwise).
    pub object: Name,
}

impl RobotCommand {
    /// A command of `kind` for `robot` with `target` (truncated names are rejected by the simulator as unknown).
    pub fn new(seq: u64, robot: &str, kind: CommandKind, target: &str, x: f64, y: f64) -> Self {
        Self {
            seq,
            robot: Name::new(robot).unwrap_or_default(),
            target: Name::new(target).unwrap_or_default(),
            x,
            y,
            kind: kind.code(),
            reserved: [0; 7],
            object: Name::EMPTY,
        }
    }

    /// An [`CommandKind::Act`] command: `robot` takes the data action `action`
    /// on `object` (truncated names are rejected by the simulator as unknown).
    pub fn act(seq: u64, robot: &str, action: &str, object: &str) -> Self {
        Self {
            object: Name::new(object).unwrap_or_default(),
            ..Self::new(seq, robot, CommandKind::Act, action, 0.0, 0.0)
        }
    }

    /// The kind, if the code is valid.
    pub fn command_kind(&self) -> Option<CommandKind> {
        CommandKind::from_code(self.kind)
    }

    /// A [`CommandKind::StepDone`] acknowledgement: `robot` has processed the
    /// world state of `step`. The step travels in `seq`.
    pub fn step_done(robot: &str, step: u64) -> Self {
        Self::new(step, robot, CommandKind::StepDone, "", 0.0, 0.0)
    }
}

/// A result or happening reported by the simulator.
#[repr(C)]
#[derive(Debug, Clone, Copy, Default, PartialEq, ZeroCopySend)]
pub struct SimEvent {
    /// Step at which it happened.
    pub step: u64,
    /// Sequence number of the command it answers (0 for spontaneous events).
    pub seq: u64,
    /// The robot concerned.
    pub robot: Name,
    /// A reason or the other party (e.g. `no path`, `kitchen_assistant`).
    pub detail: Detail,
    /// [`EventKind`] code.
    pub kind: u8,
    /// [`NavStatus`] code for navigation events.
    pub status: u8,
    /// Padding.
    pub reserved: [u8; 6],
}

impl SimEvent {
    /// The kind, if the code is valid.
    pub fn event_kind(&self) -> Option<EventKind> {
        EventKind::from_code(self.kind)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn codes_round_trip() {
        for s in NavStatus::ALL {
            assert_eq!(NavStatus::from_code(s.code()), Some(*s));
            assert_eq!(NavStatus::parse(s.as_str()), Some(*s));
        }
        for k in EventKind::ALL {
            assert_eq!(EventKind::from_code(k.code()), Some(*k));
        }
        assert_eq!(CommandKind::from_code(200), None);
    }

    /// A state with `robots` and `humans` valid entries, told apart by `seed`.
    fn state_with(robots: usize, humans: usize, seed: f64) -> Box<WorldState> {
        let mut state = Box::<WorldState>::default();
        state.step = seed as u64;
        state.dt = 0.05;
        state.robot_count = robots as u32;
        state.human_count = humans as u32;
        for (i, r) in state.robots[..robots].iter_mut().enumerate() {
            r.id = Name::new(&format!("r{i}")).expect("a short name");
            r.x = seed + i as f64;
            r.nav = 2;
        }
        for (i, h) in state.humans[..humans].iter_mut().enumerate() {
            h.id = Name::new(&format!("h{i}")).expect("a short name");
            h.y = seed - i as f64;
        }
        state
    }

    #[test]
    fn reset_and_copy_from_touch_only_valid_entries_and_equal_the_full_ones() {
        let mut state = state_with(5, 3, 1.0);
        state.reset();
        assert!(
            *state == WorldState::default(),
            "reset is the default state"
        );
        // Copying a smaller state over a larger one clears what it leaves.
        let (big, small) = (state_with(6, 4, 2.0), state_with(2, 1, 3.0));
        let mut view = Box::<WorldState>::default();
        view.copy_from(&big);
        assert!(*view == *big);
        view.copy_from(&small);
        assert!(
            *view == *small,
            "the entries past the new counts are default again"
        );
        view.copy_from(&big);
        assert!(*view == *big);
    }

    #[test]
    fn world_state_is_fixed_size() {
        // One fixed-size iceoryx2 sample (128 robots, 16 people, 32
        // objects), which each robot host copies once per received state:
        // keep it small.
        assert!(std::mem::size_of::<WorldState>() < 32 * 1024);
    }
}
