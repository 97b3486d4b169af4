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
//! - [`robot_to_coordinator`] — hello, heartbeat, plugin fetch, deciding / decided, done / failed.
//! - [`robot_to_robot`] — sync of a send/wait (keyed by mission, tree, task, receiver) and the choice.
//! - [`message`] — [`Message`], the one type on the wire, and [`Address`].
//! - [`codec`] — the versioned binary codec (postcard): never panics on any input.
//! - [`bus`] — the [`Bus`] / [`Endpoint`] traits and [`BusError`].
//! - [`in_process`] — the in-process backend (one process, no shared memory).
//! - [`iceoryx`] — the iceoryx2 backend (many processes, one host).

pub mod bus;
pub mod codec;
pub mod coordinator_to_robot;
pub mod iceoryx;
pub mod in_process;
pub mod message;
pub mod robot_to_coordinator;
pub mod robot_to_robot;

pub use bus::{Bus, BusError, Endpoint};
pub use codec::{CodecError, PROTOCOL_VERSION, decode, encode};
pub use coordinator_to_robot::{Assignment, CoordinatorToRobot, PlanRevision, PluginOffer, PluginRef, PluginWorld, TriggerRef};
pub use iceoryx::IceoryxBus;
pub use in_process::InProcessBus;
pub use message::{Address, Message};
pub use robot_to_coordinator::{Hello, RobotReport, RobotToCoordinator, TriggerAnswer, TriggerOutcome};
pub use robot_to_robot::{RobotToRobot, SyncKey, Tree};
