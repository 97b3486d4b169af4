//! [`RunError`]: why a run could not be set up or driven.
//!
//! A variant that shows the error it wraps in its message does not also
//! name it as its `source`: `adaptask` prints an error with its chain of
//! sources (`{:#}`), which would print the wrapped message twice.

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
    Sim(adaptask_sim::SimError),
    /// The plugin host could not start.
    #[error("plugin host: {0}")]
    PluginHost(String),
    /// The bus failed.
    #[error("bus: {0}")]
    Bus(adaptask_protocol::BusError),
    /// A robot host failed.
    #[error("{0}")]
    Robot(adaptask_robot::RobotError),
    /// The coordinator failed.
    #[error("coordinator: {0}")]
    Coordinator(String),
    /// A process of a multi-process run failed.
    #[error("{0}")]
    Process(String),
    /// An observer of the run ([`crate::StepObserver`], e.g. a recorder) failed.
    #[error("{0}")]
    Observer(String),
    /// A Zenoh session or one of its parts failed.
    #[error("{0}")]
    Network(adaptask_zenoh::ZenohError),
}

impl From<adaptask_zenoh::ZenohError> for RunError {
    fn from(e: adaptask_zenoh::ZenohError) -> Self {
        Self::Network(e)
    }
}

impl From<adaptask_sim::SimError> for RunError {
    fn from(err: adaptask_sim::SimError) -> Self {
        Self::Sim(err)
    }
}

impl From<adaptask_protocol::BusError> for RunError {
    fn from(err: adaptask_protocol::BusError) -> Self {
        Self::Bus(err)
    }
}

impl From<adaptask_robot::RobotError> for RunError {
    fn from(err: adaptask_robot::RobotError) -> Self {
        Self::Robot(err)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A wrapped simulation error is shown in the message and is not also
    /// the source, so the CLI's chain (`error: {:#}`) prints it once.
    #[test]
    fn a_wrapped_error_is_printed_once() {
        let sim = adaptask_sim::SimError::Invalid {
            path: "bad.yaml".into(),
            message: "robot `x` is not here".into(),
        };
        let err = RunError::from(sim);
        assert_eq!(
            err.to_string(),
            "simulation: bad.yaml: robot `x` is not here"
        );
        assert!(std::error::Error::source(&err).is_none());
    }
}
