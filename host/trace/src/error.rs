//! [`TraceError`]: why a recording could not be written or read; every
//! variant names the file.

use std::path::PathBuf;

/// Why a recording could not be written or read.
#[derive(Debug, thiserror::Error)]
pub enum TraceError {
    /// The file could not be created, written, opened or read.
    #[error("{}: {reason}", path.display())]
    Io {
        /// The file.
        path: PathBuf,
        /// What went wrong.
        reason: String,
    },
    /// The file is not an MCAP file, or its MCAP records are broken.
    #[error("{}: not a readable MCAP file: {reason}", path.display())]
    NotMcap {
        /// The file.
        path: PathBuf,
        /// What is wrong.
        reason: String,
    },
    /// The MCAP file is not an adaptask recording: a channel has no messages.
    #[error("{}: no `{topic}` messages (not a recording of `adaptask run --trace run.mcap`)", path.display())]
    Missing {
        /// The file.
        path: PathBuf,
        /// The topic it lacks.
        topic: String,
    },
    /// A message of the recording does not read as its channel's type.
    #[error("{}: {topic} message {index}: {reason}", path.display())]
    BadMessage {
        /// The file.
        path: PathBuf,
        /// Its topic.
        topic: String,
        /// Its index on the topic, from 0.
        index: u64,
        /// What is wrong.
        reason: String,
    },
}
