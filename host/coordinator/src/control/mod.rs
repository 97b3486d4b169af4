//! The control endpoint of a run: `adaptask deploy`, `retract` and `status`
//! reach the coordinator through it.
//!
//! Only the local user who started the run can reach it: a Unix socket
//! (`control.sock`, mode 0600) in the run's directory (mode 0700, owned by
//! that user), and the server checks the peer's uid. The default run
//! directory is `$XDG_RUNTIME_DIR/adaptask/<mission>/`, else
//! `/tmp/adaptask-<uid>/<mission>/` ([`rundir`]).
//!
//! Protocol: one JSON [`ControlRequest`] line, one JSON [`ControlReply`] line.
//! The server reads the files a deploy names (same user, same machine; the
//! client sends absolute paths) and hands the tick-driven driver a
//! [`ControlCall`], which [`Coordinator::answer`] turns into the reply.
//!
//! - [`rundir`] — where runs live, private directories, the user's uid.
//! - [`server`] — [`ControlServer`] (a tokio task) and [`ControlCalls`].
//! - [`client`] — [`call`] and [`find_socket`] (blocking, for the CLI).

pub mod client;
pub mod rundir;
pub mod server;

use std::path::PathBuf;

use serde::{Deserialize, Serialize};

pub use client::{CALL_TIMEOUT, call, call_with_timeout, find_socket, find_socket_in};
pub use server::{CallSubmitter, ControlCalls, ControlServer, Responder};

use crate::coordinator::Coordinator;
use crate::deploy::{DeployReport, DeployRequest};
use crate::status::Status;

/// A request to a running mission's control endpoint.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
#[serde(tag = "request", rename_all = "snake_case")]
pub enum ControlRequest {
    /// Deploy (add or update) an alternative, with plugins.
    Deploy {
        /// The alternative file (absolute).
        alternative: PathBuf,
        /// Plugin component files (absolute); each plugin is named by its file stem.
        plugins: Vec<PathBuf>,
    },
    /// Retract an alternative.
    Retract {
        /// The alternative's name.
        alternative: String,
    },
    /// The mission's status.
    Status,
}

/// The answer to a [`ControlRequest`].
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(tag = "reply", rename_all = "snake_case")]
pub enum ControlReply {
    /// What a deploy or retract changed.
    Changed(DeployReport),
    /// The mission's status.
    Status(Box<Status>),
    /// The request was refused or failed; nothing changed.
    Error {
        /// Why (located errors, a refusal reason, an unreadable file).
        message: String,
    },
}

/// A request the server has read the files of, for the driver to answer.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum ControlCall {
    /// Deploy this alternative.
    Deploy(DeployRequest),
    /// Retract the alternative of this name.
    Retract(String),
    /// Report the status.
    Status,
}

/// Why the control endpoint could not be set up or reached.
#[derive(Debug, thiserror::Error)]
pub enum ControlError {
    /// The run directory could not be found (no uid).
    #[error("cannot tell where runs live: {reason}")]
    NoRunRoot {
        /// Why.
        reason: String,
    },
    /// A file operation on the run directory or socket failed.
    #[error("{}: {what}: {source}", .path.display())]
    Io {
        /// The path.
        path: PathBuf,
        /// What was being done.
        what: &'static str,
        /// The operating system's error.
        #[source]
        source: std::io::Error,
    },
    /// A run directory belongs to another user (someone could read the socket).
    #[error(
        "{} belongs to uid {owner}, not to you (uid {uid}); remove it or set XDG_RUNTIME_DIR",
        .path.display()
    )]
    NotOwned {
        /// The directory.
        path: PathBuf,
        /// Our uid.
        uid: u32,
        /// Its owner.
        owner: u32,
    },
    /// Another run of the mission holds the socket.
    #[error("a run of mission {mission} is already going (socket {})", .socket.display())]
    AlreadyRunning {
        /// The mission.
        mission: String,
        /// Its socket.
        socket: PathBuf,
    },
    /// [`ControlServer::start`] was called outside a tokio runtime.
    #[error("the control server must be started from within a tokio runtime")]
    NoRuntime,
    /// The socket could not be connected to.
    #[error("cannot connect to {}: {source}", .socket.display())]
    Connect {
        /// The socket.
        socket: PathBuf,
        /// Why.
        #[source]
        source: std::io::Error,
    },
    /// The run did not answer in time.
    #[error("the run at {} did not answer within {} s", .socket.display(), .after.as_secs())]
    Timeout {
        /// The socket.
        socket: PathBuf,
        /// The watchdog.
        after: std::time::Duration,
    },
    /// The answer was not a reply (closed early, bad JSON).
    #[error("the run at {} answered something unexpected: {reason}", .socket.display())]
    Protocol {
        /// The socket.
        socket: PathBuf,
        /// What was wrong.
        reason: String,
    },
    /// No run of the named mission is going.
    #[error("no run of mission {mission} is going (no live socket at {}); start one with `adaptask run`", .socket.display())]
    NoRun {
        /// The mission.
        mission: String,
        /// Where its socket would be.
        socket: PathBuf,
    },
    /// No mission is running at all.
    #[error("no mission is running (no live socket under {}); start one with `adaptask run`", .root.display())]
    NoMission {
        /// Where runs live.
        root: PathBuf,
    },
    /// Several missions are running: the caller must pick one.
    #[error("several missions are running ({}); pick one with --mission NAME", .missions.join(", "))]
    SeveralMissions {
        /// Their names.
        missions: Vec<String>,
    },
}

impl Coordinator {
    /// Answers a control call (deploy, retract or status).
    pub fn answer(&mut self, call: ControlCall) -> ControlReply {
        match call {
            ControlCall::Deploy(request) => match self.deploy(request) {
                Ok(report) => ControlReply::Changed(report),
                Err(error) => ControlReply::Error {
                    message: error.to_string(),
                },
            },
            ControlCall::Retract(name) => match self.retract(&name) {
                Ok(report) => ControlReply::Changed(report),
                Err(error) => ControlReply::Error {
                    message: error.to_string(),
                },
            },
            ControlCall::Status => ControlReply::Status(Box::new(self.status())),
        }
    }
}
