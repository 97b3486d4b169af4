//! [`ZenohError`].

/// What went wrong with a Zenoh session or one of its parts.
#[derive(Debug, thiserror::Error)]
pub enum ZenohError {
    /// The session's configuration is refused.
    #[error("zenoh configuration: {0}")]
    Config(String),
    /// The session could not be opened.
    #[error("zenoh: {0}")]
    Open(String),
    /// Declaring a publisher, subscriber, token or query failed.
    #[error("zenoh {what}: {reason}")]
    Declare {
        /// What was declared, with its key.
        what: String,
        /// Zenoh's error.
        reason: String,
    },
}

impl ZenohError {
    pub(crate) fn declare(what: impl Into<String>, reason: impl std::fmt::Display) -> Self {
        Self::Declare {
            what: what.into(),
            reason: reason.to_string(),
        }
    }
}
