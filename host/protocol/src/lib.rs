//! The runtime's messages, their codec and the bus they travel on.
//!
//! Messages are named by direction: [`coordinator_to_robot`],
//! [`robot_to_coordinator`], [`robot_to_robot`]; every one travels as a
//! [`Message`] encoded by the versioned [`codec`]. A [`Bus`] gives each
//! participant ([`Address`]) an [`Endpoint`] that sends to any address and
//! receives what is sent to its own. Coordinator and robot code only name the
//! traits; the backend is chosen once, where the run is set up.
//!
//! # Layout
//!
//! - [`coordinator_to_robot`] — assignment, plan updates, plugin offers, release, cancel.
//! - [`robot_to_coordinator`] — hello, heartbeat (with the robot's activity: what it
//!   runs or waits for, since when), plugin fetch, deciding / decided, done / failed.
//! - [`robot_to_robot`] — sync of a send/wait (keyed by mission, tree, task, receiver) and the choice.
//! - [`message`] — [`Message`], the one type on the wire, and [`Address`].
//! - [`codec`] — the versioned binary codec (postcard): never panics on any input.
//! - `wire` (private) — the wire form of the mission's `Step` and `Map` (whose
//!   own serde forms skip empty fields), used by the fields of
//!   [`coordinator_to_robot`] that carry plans and the map.
//! - [`bus`] — the [`Bus`] / [`Endpoint`] traits and [`BusError`].
//! - [`tap`] — [`Tap`]: copies of the messages sent through the endpoints it wraps (recordings).
//! - [`in_process`] — the in-process backend (one process, no shared memory).
//! - [`iceoryx`] — the iceoryx2 backend (many processes, one host): services,
//!   fragments, backpressure and stale-resource cleanup.
//!
//! The conformance suite (`tests/conformance.rs`) runs the same cases against
//! both backends, plus a cross-process echo and a SIGKILL-recovery case for
//! iceoryx2.

pub mod bus;
pub mod codec;
pub mod coordinator_to_robot;
pub mod iceoryx;
pub mod in_process;
pub mod message;
pub mod robot_to_coordinator;
pub mod robot_to_robot;
pub mod tap;
mod wire;

pub use bus::{Bus, BusError, Endpoint};
pub use codec::{CodecError, MAX_MESSAGE_BYTES, PROTOCOL_VERSION, decode, encode};
pub use coordinator_to_robot::{
    Assignment, CoordinatorToRobot, PlanRevision, PluginOffer, PluginRef, PluginWorld, Resume,
    TriggerRef,
};
pub use iceoryx::{IceoryxBus, StaleCleanup};
pub use in_process::InProcessBus;
pub use message::{Address, Message};
pub use robot_to_coordinator::{
    Activity, AlternativePosition, Doing, Hello, Motion, PlanPosition, Rejoin, RobotReport,
    RobotToCoordinator, TriggerAnswer, TriggerOutcome,
};
pub use robot_to_robot::{RobotToRobot, SyncKey, Tree};
pub use tap::{Tap, Tapped};
