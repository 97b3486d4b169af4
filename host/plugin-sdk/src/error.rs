//! [`SdkError`]: why a plugin project could not be read, scaffolded or built.

use std::path::PathBuf;

/// Why a plugin project could not be read, scaffolded or built.
#[derive(Debug, thiserror::Error)]
pub enum SdkError {
    /// A file or folder could not be read, written or created.
    #[error("cannot {action} {}: {source}", path.display())]
    Io {
        /// What was attempted (`read`, `create`, …).
        action: &'static str,
        /// The file or folder.
        path: PathBuf,
        /// The operating system's reason.
        #[source]
        source: std::io::Error,
    },
    /// `adaptask.toml` is malformed; located.
    #[error("{}:{line}:{col}: {message}", path.display())]
    Manifest {
        /// The manifest file.
        path: PathBuf,
        /// 1-based line.
        line: usize,
        /// 1-based column.
        col: usize,
        /// What is wrong and what to do.
        message: String,
    },
    /// The project or the request cannot be used as it is; says what to do.
    #[error("{0}")]
    Invalid(String),
    /// A build tool (cargo, componentize-py, pip) could not start or failed.
    #[error("{what}{}", if output.trim().is_empty() { String::new() } else { format!(":\n{}", output.trim_end()) })]
    Tool {
        /// Which step failed and what to check.
        what: String,
        /// The tool's output (empty when it was shown as it ran).
        output: String,
    },
}

impl SdkError {
    /// An [`SdkError::Io`] for `path`.
    pub(crate) fn io(
        action: &'static str,
        path: impl Into<PathBuf>,
    ) -> impl FnOnce(std::io::Error) -> Self {
        let path = path.into();
        move |source| SdkError::Io {
            action,
            path,
            source,
        }
    }
}

/// A result of this crate.
pub type Result<T, E = SdkError> = std::result::Result<T, E>;
