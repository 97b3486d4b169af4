//! Errors of the simulation crate.

use std::path::PathBuf;

use adaptask_mission::model::Loc;

use crate::placement::Obstacle;

/// What went wrong while loading or running a simulation.
#[derive(Debug, thiserror::Error)]
pub enum SimError {
    /// The mission folder did not load (every problem, located).
    #[error("mission folder {dir}: {message}")]
    Mission {
        /// The folder.
        dir: PathBuf,
        /// The loader's report.
        message: String,
    },
    /// A file parsed but its content is inconsistent (unknown robot, place, ...).
    #[error("{path}: {message}")]
    Invalid {
        /// The file.
        path: PathBuf,
        /// What is wrong and where.
        message: String,
    },
    /// A value of a file is wrong, located at `file:line:col`.
    #[error("{loc}: {message}")]
    Located {
        /// Where.
        loc: Loc,
        /// What is wrong.
        message: String,
    },
    /// A recorded trace could not be replayed.
    #[error("trace line {line}: {message}")]
    Trace {
        /// 1-based line number.
        line: usize,
        /// What is wrong.
        message: String,
    },
    /// More robots, people or objects than the fixed-size world state carries.
    #[error("too many {what}: {count} (at most {max})")]
    Capacity {
        /// robots / people.
        what: &'static str,
        /// How many were asked for.
        count: usize,
        /// The limit.
        max: usize,
    },
    /// A robot's start pose runs into a wall, a person or another robot, or
    /// lies outside the rooms (see [`BadStartPose`]).
    #[error(transparent)]
    StartPose(Box<BadStartPose>),
    /// A person's start position runs into a wall, lies outside the rooms
    /// or where walls enclose them (see [`BadPersonStart`]).
    #[error(transparent)]
    PersonStart(Box<BadPersonStart>),
    /// A robot or person id, or a data object's name or state, does not fit
    /// the 31 bytes of a world-state name.
    #[error("`{0}` is longer than 31 bytes (a name of the world state)")]
    NameTooLong(String),
    /// A data object's holder is no robot, person or place of the world.
    #[error(
        "object `{object}`: holder `{holder}` is no robot, person or place of this world; name one of the scenario's robots or people, or a place of map.yaml"
    )]
    UnknownHolder {
        /// The object.
        object: String,
        /// The holder named.
        holder: String,
    },
    /// The IPC link failed.
    #[error(transparent)]
    Link(#[from] adaptask_sim_ipc::LinkError),
}

/// A refused robot start pose.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error(
    "{}robot `{robot}` (footprint radius {radius} m) cannot start at ({x:.2}, {y:.2}): {obstacle}",
    located(.loc)
)]
pub struct BadStartPose {
    /// Where the pose was given, `file:line:col`: the scenario file for a
    /// scenario override, `robots.yaml` otherwise; `None` for a
    /// [`crate::WorldSpec`] built in code.
    pub loc: Option<Loc>,
    /// The robot.
    pub robot: String,
    /// Start x.
    pub x: f64,
    /// Start y.
    pub y: f64,
    /// The robot's footprint radius, metres.
    pub radius: f64,
    /// What it runs into.
    pub obstacle: Obstacle,
}

/// A refused start position of a person.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error(
    "{}person `{person}` ({posture}, a disc of radius {radius} m) cannot start at ({x:.2}, {y:.2}): {obstacle}",
    located(.loc)
)]
pub struct BadPersonStart {
    /// Where the person is given in the scenario, `file:line:col`; `None`
    /// for a [`crate::WorldSpec`] built in code.
    pub loc: Option<Loc>,
    /// The person.
    pub person: String,
    /// `standing`, `in bed` or `by the table`.
    pub posture: &'static str,
    /// Start x.
    pub x: f64,
    /// Start y.
    pub y: f64,
    /// The person's radius, metres.
    pub radius: f64,
    /// What they run into.
    pub obstacle: Obstacle,
}

fn located(loc: &Option<Loc>) -> String {
    loc.as_ref().map(|l| format!("{l}: ")).unwrap_or_default()
}

impl SimError {
    pub(crate) fn invalid(path: &std::path::Path, message: impl Into<String>) -> Self {
        Self::Invalid {
            path: path.to_path_buf(),
            message: message.into(),
        }
    }
}
