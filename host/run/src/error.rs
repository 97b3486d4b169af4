//! [`RunError`]: why a run could not be set up or driven.

use std::path::PathBuf;

/// Why a run could not be set up or went wrong (a mission that fails is an
/// outcome, not an error).
#[derive(Debug, thiserror::Error)]
pub enum RunError {
    /// The mission folder is invalid.
    #[error("{0}")]
    Mission(String),
    /// No scenario to run.
    #[error("no scenario in {}: {reason}", dir.display())]
    NoScenario {
        /// The scenarios folder.
        dir: PathBuf,
        /// Why.
        reason: String,
    },
    /// `--without` names an alternative the mission does not have.
    #[error("--without {name}: the mission has no alternative `{name}` (it has: {known})")]
    UnknownAlternative {
        /// The name given.
        name: String,
        /// The alternatives there are.
        known: String,
    },
    /// The simulation could not be built or stepped.
    #[error("simulation: {0}")]
    Sim(#[from] adaptask_sim::SimError),
    /// The plugin host could not start.
    #[error("plugin host: {0}")]
    PluginHost(String),
    /// The bus failed.
    #[error("bus: {0}")]
    Bus(#[from] adaptask_protocol::BusError),
    /// A robot host failed.
    #[error("{0}")]
    Robot(#[from] adaptask_robot::RobotError),
    /// The coordinator failed.
    #[error("coordinator: {0}")]
    Coordinator(String),
    /// A process of a multi-process run failed.
    #[error("{0}")]
    Process(String),
}
