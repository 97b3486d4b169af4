//! iceoryx2 service names and zero-copy payloads shared by the simulator and robot hosts.
//!
//! The simulator publishes a fixed-size [`WorldState`] every tick and wakes
//! waiting robot hosts through an event service; robot hosts send
//! [`RobotCommand`]s back and receive [`SimEvent`]s (arrived, failed, action
//! results). [`SimLink`] is the simulator's end, [`RobotLink`] a robot
//! host's; both run over iceoryx2 shared memory ([`SimLink::ipc`],
//! [`RobotLink::ipc`]) or in one process without shared memory
//! ([`in_process_link`]: one simulator, any number of robot ends, each
//! receiving every world state and event) behind the same methods.
//!
//! A lock-stepped simulator waits until every robot host acknowledged a step
//! ([`RobotLink::step_done`], [`CommandKind::StepDone`]) before the next.
//!
//! # Layout
//!
//! - `name` — [`Name`], a fixed-size UTF-8 identifier usable in shared memory.
//! - `payload` — the `#[repr(C)]` payloads: [`WorldState`], [`RobotCommand`], [`SimEvent`] and their codes.
//! - `services` — [`ServiceNames`], the iceoryx2 service names derived from one prefix.
//! - `ipc` — the iceoryx2 endpoints (publish/subscribe plus event wake-ups).
//! - `in_process` — the same endpoints over a mutex and condition variables, one simulator to many robot ends.
//! - `remote` — [`SimTransport`] / [`RobotTransport`]: a link's transport provided by another crate (Zenoh).
//! - [`bytes`] — the payloads' compact byte form for such transports (valid entries only, never panics).
//! - `link` — [`SimLink`] / [`RobotLink`], choosing one of the backends.
//! - `error` — [`LinkError`].

pub mod bytes;
mod detail;
mod error;
mod in_process;
mod ipc;
mod link;
mod name;
mod payload;
mod remote;
mod services;

pub use detail::{DETAIL_CAPACITY, Detail};
pub use error::LinkError;
pub use link::{InProcessConnector, RobotLink, SimLink, in_process_link, in_process_pair};
pub use name::Name;
pub use payload::{
    CommandKind, EventKind, HumanKind, HumanPosture, HumanState, HumanStatus, MAX_HUMANS,
    MAX_OBJECTS, MAX_ROBOTS, NavStatus, ObjectState, RobotCommand, RobotState, SimEvent,
    WorldState,
};
pub use remote::{RobotTransport, SimTransport};
pub use services::ServiceNames;
