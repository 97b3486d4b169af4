//! The coordinator of an adaptable mission: it keeps the inventory of robots
//! from their hellos and heartbeats, forms the coalition, synthesizes and
//! distributes the local plans and the plugins they need, hot-deploys
//! alternatives into the running mission (only the robots involved are
//! told), watches heartbeats and the time bound, and decides the outcome.
//!
//! It is tick-driven, owns no thread and names no bus backend: the driver
//! (the deterministic lock-step run, or the real-time `adaptask run`) calls
//! [`Coordinator::tick`] with the run's clock and hands it control calls
//! (deploy, retract, status) between ticks. Since everything happens on one
//! thread, a robot's `Deciding` and a deploy are ordered: a deploy handled
//! after the task was decided is refused with the reason, and a refused
//! deploy changes nothing.
//!
//! # Layout
//!
//! - [`coordinator`] — [`Coordinator`], [`CoordinatorConfig`], [`Outcome`]: the tick, watchdogs, sending.
//! - `handle` — each robot message: hello, heartbeat, fetch, ready, deciding, decided, done, failed.
//! - `forming` — coalition formation once every expected robot said hello; assignments and releases.
//! - `distribution` — what each robot is sent: assignments and plan updates, and the plugins they need.
//! - `explain` — why a run is stuck: each coalition robot's activity in a
//!   clause (the time-bound and lost-robot failures, `run --explain`).
//! - `replacement` — a lost robot (`on_robot_loss`): its role staffed again,
//!   the coalition told, a robot that comes back reconciled.
//! - [`deploy`] — hot deployment: [`DeployRequest`], [`DeployReport`], deploy and retract.
//! - [`inventory`] — the robots that said hello and where each stands ([`RobotPhase`]).
//! - [`catalog`] — [`PluginCatalog`]: component bytes by name and SHA-256, versioned.
//! - [`status`] — [`Status`] for `adaptask status` (Serialize, Display);
//!   `used_plugins` — the plugins the mission uses, which it lists.
//! - [`journal`] — [`Journal`]: the mission state on disk (redb), for `--resume`;
//!   `resume` — a journal's deploys and retracts applied to a new coordinator;
//!   `rejoin` — robots that kept running rejoin a coordinator resumed mid-mission.
//! - [`log`] — [`LogLine`]: the live log of what happened.
//! - [`progress`] — [`TaskProgress`]: each task's state and robot, from the robots' plan positions.
//! - [`error`] — [`CoordinatorError`], [`DeployError`].
//! - [`control`] — the control endpoint: a private Unix socket, its server and client.

pub mod catalog;
pub mod control;
pub mod coordinator;
pub mod deploy;
mod distribution;
pub mod error;
mod explain;
mod forming;
mod handle;
pub mod inventory;
pub mod journal;
pub mod log;
pub mod progress;
mod rejoin;
mod replacement;
mod resume;
pub mod status;
mod used_plugins;

pub use catalog::{CatalogEntry, PluginCatalog, sha256_hex};
pub use control::{
    CallSubmitter, ControlCall, ControlCalls, ControlError, ControlReply, ControlRequest,
    ControlServer, Responder,
};
pub use coordinator::{Coordinator, CoordinatorConfig, Outcome};
pub use deploy::{DeployAction, DeployReport, DeployRequest, PluginVersion, Recruit, RobotUpdate};
pub use error::{CoordinatorError, DeployError};
pub use inventory::RobotPhase;
pub use journal::{Journal, JournalError, JournalOptions, JournalState};
pub use log::{LogLevel, LogLine};
pub use progress::{TaskProgress, TaskState};
pub use status::{AdaptableStatus, AnswerStatus, MissionState, RobotStatus, Status};
