//! `<mission>/experiment.yaml`: what a mission's experiment varies from
//! case to case (the factors), what it reads from the world at the moment
//! of each decision (the observations), and the rules that give the
//! expected alternative from them. See `docs/experiment.md`.
//!
//! [`ExperimentSpec::load`] reads the file, checks every name against the
//! mission folder (tasks, alternatives, rooms, places, objects, robots,
//! kinds of people) and reports every problem at `file:line:col`.

mod choice;
mod parse;
mod parse_people;
mod parse_rules;
mod yaml;

use std::path::{Path, PathBuf};

use adaptask_mission::MissionFolder;
use adaptask_sim_ipc::{HumanKind, HumanPosture, HumanStatus};

pub use choice::Choice;
pub use yaml::Problem;

use crate::error::ExperimentError;
use crate::table::Counts;

/// An axis-aligned rectangle: its min and max corners `[x, y]`.
pub type Rect = ([f64; 2], [f64; 2]);

/// The experiment file of a mission folder.
pub const EXPERIMENT_FILE: &str = "experiment.yaml";

/// A mission's experiment, checked against its folder.
#[derive(Debug, Clone, PartialEq)]
pub struct ExperimentSpec {
    /// The file it was read from.
    pub path: PathBuf,
    /// The adaptable tasks whose choices are checked, each with its rules.
    pub decisions: Vec<Decision>,
    /// What is read from the world at a decision, in file order (the
    /// columns of `cases.csv` and of the per-case CSV).
    pub observations: Vec<Observation>,
    /// The generated scenarios' `description:` (`{name}` is an observation's text).
    pub description: Option<String>,
    /// Per observation (by index), the words a value stands for in the description.
    pub words: Vec<Vec<(String, String)>>,
    /// The people of every case.
    pub people: Vec<PersonSpec>,
    /// The factors, each drawn once per case, in file order.
    pub factors: Vec<Factor>,
    /// Facts of the records of every case (`None`: not on record).
    pub knowledge: Vec<(String, Choice<Option<String>>)>,
    /// Object states of every case.
    pub objects: Vec<(String, Choice<String>)>,
    /// Every robot of robots.yaml, in its order, with where it starts.
    pub robots: Vec<(String, RobotStart)>,
    /// The figures printed beside the table, if the file gives them.
    pub paper: Option<PaperFigures>,
}

/// One adaptable task and the rules that give its expected alternative.
#[derive(Debug, Clone, PartialEq)]
pub struct Decision {
    /// The adaptable task.
    pub task: String,
    /// The rules, first match wins.
    pub rules: Vec<Rule>,
}

/// Conditions on observations → the expected alternative.
#[derive(Debug, Clone, PartialEq)]
pub struct Rule {
    /// (observation index, what its value must be); all must hold.
    pub when: Vec<(usize, Match)>,
    /// What the rule expects.
    pub expect: Expect,
}

/// What a rule expects.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Expect {
    /// These alternatives in order of preference: the first one the mission
    /// has at the decision counts; a rule naming none of them is skipped.
    Alternatives(Vec<String>),
    /// No applicable alternative (`none`).
    Nothing,
}

/// A condition on an observation's value.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Match {
    /// The value is one of these.
    Is(Vec<String>),
    /// The value is none of these.
    Not(Vec<String>),
    /// The value, a comma-separated list, lists one of these names.
    Lists(Vec<String>),
    /// The value, a comma-separated list, lists none of these names.
    ListsNone(Vec<String>),
}

impl Match {
    /// Whether `value` satisfies the condition.
    pub fn holds(&self, value: &str) -> bool {
        let listed = |names: &[String]| {
            value
                .split(',')
                .map(str::trim)
                .filter(|n| !n.is_empty())
                .any(|n| names.iter().any(|m| m == n))
        };
        match self {
            Self::Is(values) => values.iter().any(|v| v == value),
            Self::Not(values) => values.iter().all(|v| v != value),
            Self::Lists(names) => listed(names),
            Self::ListsNone(names) => !listed(names),
        }
    }
}

/// The value an observation reads when what it looks at is not there (a
/// person not in the world, a fact not on record).
pub const ABSENT: &str = "(absent)";
/// The value of `kinds_in` when nobody of those kinds is in the room, and
/// of `room_of` for a person outside every room.
pub const NONE: &str = "none";

/// A named reading of the world.
#[derive(Debug, Clone, PartialEq)]
pub struct Observation {
    /// Its name (a column of the CSV, a key of the rules' `when`).
    pub name: String,
    /// What it reads.
    pub reading: Reading,
}

/// What an observation reads.
#[derive(Debug, Clone, PartialEq)]
pub enum Reading {
    /// A person's mobility: the record `<person>.mobility`.
    MobilityOf(String),
    /// A person's posture (`(absent)` when not in the world).
    PostureOf(String),
    /// The room a person is in (`none` outside every room).
    RoomOf(String),
    /// The kinds of people in a room, among `kinds`, sorted and joined by `+` (`none`).
    KindsIn {
        /// The room.
        room: String,
        /// The kinds that count.
        kinds: Vec<HumanKind>,
    },
    /// How many people of `kinds` are in a room.
    CountIn {
        /// The room.
        room: String,
        /// The kinds that count.
        kinds: Vec<HumanKind>,
    },
    /// Whether anyone of `kinds` is in a room: `yes` or `no`.
    AnyoneIn {
        /// The room.
        room: String,
        /// The kinds that count.
        kinds: Vec<HumanKind>,
        /// The value when someone is.
        yes: String,
        /// The value when nobody is.
        no: String,
    },
    /// A fact of the records (`(absent)` when not on record).
    Fact(String),
    /// An object's state.
    Object(String),
}

/// A factor: one of its levels is drawn per case.
#[derive(Debug, Clone, PartialEq)]
pub struct Factor {
    /// Its name (for messages).
    pub name: String,
    /// Its levels.
    pub levels: Choice<Level>,
}

/// What one level of a factor adds to a case.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Level {
    /// People.
    pub people: Vec<PersonSpec>,
    /// Facts of the records.
    pub knowledge: Vec<(String, Choice<Option<String>>)>,
    /// Object states.
    pub objects: Vec<(String, Choice<String>)>,
}

/// A person of a case.
#[derive(Debug, Clone, PartialEq)]
pub struct PersonSpec {
    /// The scenario id.
    pub id: String,
    /// Their kind.
    pub kind: HumanKind,
    /// Their mobility (the record `<id>.mobility`; `NotApplicable`: none).
    pub mobility: Choice<HumanStatus>,
    /// Where they are.
    pub spot: Choice<Spot>,
    /// The window their move starts in, simulated seconds (drawn whenever given).
    pub moves_at_s: Option<(f64, f64)>,
    /// Their move, if any.
    pub moves: Option<Move>,
}

/// A person's move, at the drawn moment.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Move {
    /// Absent at first, they enter at this point (x, y) and walk to their spot.
    Comes([f64; 2]),
    /// They walk to this point and leave.
    Goes([f64; 2]),
    /// They walk to this point and stay.
    WalksTo([f64; 2]),
}

/// Where a person is put.
#[derive(Debug, Clone, PartialEq)]
pub struct Spot {
    /// Their posture.
    pub posture: Choice<HumanPosture>,
    /// The rectangle the position is drawn in (min, max; equal for a fixed point).
    pub area: Choice<Rect>,
    /// The person's disc must be free of walls and of the people placed before.
    pub free: bool,
    /// The person keeps clear of every place of the map.
    pub clear_of_places: bool,
    /// The person can walk there from this point (a place).
    pub reachable_from: Option<[f64; 2]>,
}

/// Where a robot starts.
#[derive(Debug, Clone, PartialEq)]
pub enum RobotStart {
    /// Its robots.yaml pose.
    Fixed,
    /// Not in the generated cases (`absent`): e.g. a spare of robots.yaml
    /// that only some scenarios bring.
    Absent,
    /// Anywhere in these rooms (min, max), each chosen with its weight.
    Rooms(Vec<(Rect, f64)>),
}

/// Figures printed beside the table (and drawn beside the chart's bars).
#[derive(Debug, Clone, PartialEq)]
pub struct PaperFigures {
    /// The column's heading (`paper (40 in Gazebo)`).
    pub label: String,
    /// The figures.
    pub counts: Counts,
}

impl ExperimentSpec {
    /// Reads and checks `<mission_dir>/experiment.yaml` against `folder`.
    /// Without the file, the error says what to write.
    pub fn load(mission_dir: &Path, folder: &MissionFolder) -> Result<Self, ExperimentError> {
        let path = mission_dir.join(EXPERIMENT_FILE);
        let text = match std::fs::read_to_string(&path) {
            Ok(text) => text,
            Err(e) if e.kind() == std::io::ErrorKind::NotFound => {
                return Err(ExperimentError::NoExperimentFile {
                    dir: mission_dir.to_path_buf(),
                });
            }
            Err(e) => {
                return Err(ExperimentError::Io {
                    path,
                    reason: e.to_string(),
                });
            }
        };
        Self::parse(&path, &text, folder)
    }

    /// Parses experiment text (`origin` names it in errors) against `folder`.
    pub fn parse(
        origin: &Path,
        text: &str,
        folder: &MissionFolder,
    ) -> Result<Self, ExperimentError> {
        parse::parse(origin, text, folder).map_err(|problems| ExperimentError::ExperimentFile {
            path: origin.to_path_buf(),
            problems,
        })
    }

    /// The index of the observation named `name`.
    pub fn observation(&self, name: &str) -> Option<usize> {
        self.observations.iter().position(|o| o.name == name)
    }

    /// Every alternative a decision's rules name, in file order, once each.
    pub fn alternatives(&self) -> Vec<&str> {
        let mut names: Vec<&str> = Vec::new();
        for rule in self.decisions.iter().flat_map(|d| &d.rules) {
            if let Expect::Alternatives(alts) = &rule.expect {
                for name in alts {
                    if !names.contains(&name.as_str()) {
                        names.push(name);
                    }
                }
            }
        }
        names
    }
}

impl Decision {
    /// The expected alternative when the observations read `values` and the
    /// mission has the alternatives `loaded` accepts: the first rule whose
    /// conditions hold and that expects nothing or names a loaded
    /// alternative (its first loaded one). `None`: no applicable alternative.
    pub fn expect(&self, values: &[String], loaded: &dyn Fn(&str) -> bool) -> Option<String> {
        for rule in &self.rules {
            let holds = rule
                .when
                .iter()
                .all(|(i, m)| values.get(*i).is_some_and(|v| m.holds(v)));
            if !holds {
                continue;
            }
            match &rule.expect {
                Expect::Nothing => return None,
                Expect::Alternatives(names) => {
                    if let Some(name) = names.iter().find(|n| loaded(n)) {
                        return Some(name.clone());
                    }
                }
            }
        }
        None
    }
}
