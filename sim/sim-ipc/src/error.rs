//! Errors of the IPC links.

/// What went wrong while setting up or using a link.
#[derive(Debug, thiserror::Error)]
pub enum LinkError {
    /// A service name derived from the prefix is not a valid iceoryx2 service name.
    #[error("invalid iceoryx2 service name `{name}`: {reason}")]
    ServiceName {
        /// The offending name.
        name: String,
        /// iceoryx2's reason.
        reason: String,
    },
    /// iceoryx2 failed to create a node, service or port, or to send/receive.
    #[error("iceoryx2 {what} failed: {reason}")]
    Iceoryx {
        /// The operation, e.g. `create world publisher`.
        what: &'static str,
        /// iceoryx2's error text.
        reason: String,
    },
    /// The other side did not answer within the given time.
    #[error("timed out after {millis} ms waiting for {what}")]
    Timeout {
        /// What was awaited.
        what: &'static str,
        /// How long, in milliseconds.
        millis: u128,
    },
    /// A transport of another crate (Zenoh) failed.
    #[error("link transport: {what} failed: {reason}")]
    Transport {
        /// The operation, e.g. `put world state`.
        what: &'static str,
        /// The transport's error text.
        reason: String,
    },
    /// The in-process peer was dropped.
    #[error("the in-process peer of this link is gone")]
    PeerGone,
}

impl LinkError {
    pub(crate) fn iceoryx(what: &'static str, err: impl std::fmt::Debug) -> Self {
        Self::Iceoryx {
            what,
            reason: format!("{err:?}"),
        }
    }
}
