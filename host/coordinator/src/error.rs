//! [`CoordinatorError`] (setting up and ticking) and [`DeployError`]
//! (a deploy or retract that was refused: nothing changed).

use std::path::PathBuf;

use adaptask_mission::{IncrementalError, LoadErrors};
use adaptask_plugin_host::LoadError;
use adaptask_protocol::BusError;

/// Why the coordinator could not be created or could not tick.
#[derive(Debug, thiserror::Error)]
pub enum CoordinatorError {
    /// An expected robot is not in the mission's `robots.yaml`.
    #[error(
        "robot `{robot}` is expected but not in robots.yaml of mission `{mission}` (robots: {known}); add it there or do not wait for it"
    )]
    UnknownExpectedRobot {
        /// The robot.
        robot: String,
        /// The mission.
        mission: String,
        /// The robots `robots.yaml` lists.
        known: String,
    },
    /// A setting is out of range.
    #[error("coordinator setting `{setting}` must be {expected}, got {value}")]
    InvalidConfig {
        /// The setting.
        setting: &'static str,
        /// What it must be.
        expected: &'static str,
        /// What it is.
        value: f64,
    },
    /// Receiving from the bus failed (decode errors are logged, not returned).
    #[error("the coordinator cannot receive: {0}")]
    Bus(#[from] BusError),
    /// The journal cannot be opened, read or written.
    #[error(transparent)]
    Journal(#[from] crate::journal::JournalError),
    /// The journal's changes cannot be applied to the mission: nothing was.
    #[error("cannot resume: {0}")]
    Resume(String),
}

/// Why a deploy or retract was refused. Nothing changed: no plan, no
/// catalog entry, no message.
#[derive(Debug, thiserror::Error)]
pub enum DeployError {
    /// The change could not be made durable, so it was not made.
    #[error("not applied, since it could not be journaled: {0}")]
    Journal(crate::journal::JournalError),
    /// The mission is not running: still forming its coalition, or ended.
    #[error("mission `{mission}` is {state}; alternatives can be deployed only while it runs")]
    NotRunning {
        /// The mission.
        mission: String,
        /// `forming its coalition`, `completed`, `failed: …`.
        state: String,
    },
    /// The alternative file has errors (each located at `file:line:col`).
    #[error("{} is not a valid alternative for this mission:\n{errors}", .path.display())]
    Invalid {
        /// The file.
        path: PathBuf,
        /// Every problem found.
        errors: LoadErrors,
    },
    /// A given plugin failed its conformance check.
    #[error("plugin `{plugin}` ({world}) was refused: {source}")]
    Plugin {
        /// The plugin name (the file stem).
        plugin: String,
        /// The world it was checked against (`trigger`, `skill`, or `trigger|skill` when detected).
        world: String,
        /// What was wrong.
        #[source]
        source: Box<LoadError>,
    },
    /// A given plugin's world differs from the world it is used as.
    #[error(
        "plugin `{plugin}` is a {given} plugin, but {used}; give the plugin the alternative names"
    )]
    WrongWorld {
        /// The plugin name.
        plugin: String,
        /// The world of the given component.
        given: String,
        /// How the mission uses the name.
        used: String,
    },
    /// A plugin the alternative (or a robot's plans) names is neither in the
    /// catalog nor given.
    #[error("plugin `{plugin}` is neither deployed nor given: pass --plugin {plugin}.wasm")]
    MissingPlugin {
        /// The plugin name.
        plugin: String,
    },
    /// The alternative refines an adaptable task decided at synthesis time
    /// (`--decide-early`): its other alternatives were withheld from the
    /// plans, so a new one could never be chosen.
    #[error(
        "alternative `{alternative}` refines `{task}`, which was decided at synthesis time (--decide-early): the plans carry only its chosen alternative, so a deployed one would never run; deploy it into a run without --decide-early"
    )]
    DecidedEarly {
        /// The alternative.
        alternative: String,
        /// The adaptable task decided early.
        task: String,
    },
    /// The running mission refused the change (already decided, exists,
    /// unknown, two defaults, a robot no longer fits, no robot for a role).
    #[error("{0}")]
    Refused(#[from] IncrementalError),
    /// The robot chosen for a new role never said hello.
    #[error(
        "alternative `{alternative}` needs robot `{robot}` for role `{role}`, but it has not said hello (or has failed); start it and deploy again"
    )]
    RecruitAbsent {
        /// The alternative.
        alternative: String,
        /// The role.
        role: String,
        /// The robot formation chose.
        robot: String,
    },
}
