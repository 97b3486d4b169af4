//! [`ExperimentError`].

use std::path::PathBuf;

/// What can go wrong generating or running an experiment.
#[derive(Debug, thiserror::Error)]
pub enum ExperimentError {
    /// A file could not be read or written.
    #[error("{}: {reason}", path.display())]
    Io {
        /// The file.
        path: PathBuf,
        /// Why.
        reason: String,
    },
    /// A file is malformed.
    #[error("{}: {reason}", path.display())]
    Invalid {
        /// The file.
        path: PathBuf,
        /// What is wrong.
        reason: String,
    },
    /// The mission folder does not load or lacks what generation needs.
    #[error("mission {}: {reason}", dir.display())]
    Mission {
        /// The mission folder.
        dir: PathBuf,
        /// What is wrong.
        reason: String,
    },
    /// No free start pose was found.
    #[error("case {case}: no free spot found for {what} after {tries} tries")]
    NoFreeSpot {
        /// The case number.
        case: usize,
        /// What was being placed.
        what: String,
        /// How many tries.
        tries: usize,
    },
    /// A run could not be set up or stepped.
    #[error("case {case}: {reason}")]
    Run {
        /// The case file name.
        case: String,
        /// Why.
        reason: String,
    },
}
