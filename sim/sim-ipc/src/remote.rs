//! The transports of a link that a crate outside this one provides (Zenoh,
//! between hosts): [`SimTransport`] for the simulator's end and
//! [`RobotTransport`] for a robot host's, with the semantics of the methods
//! of [`SimLink`](crate::SimLink) and [`RobotLink`](crate::RobotLink) that
//! call them. Payloads cross them in the byte form of [`crate::bytes`].

use std::time::Duration;

use crate::error::LinkError;
use crate::payload::{RobotCommand, SimEvent, WorldState};

/// The simulator's end of a remote link.
pub trait SimTransport: Send {
    /// Publishes a world state (superseded by the next: may be dropped on
    /// the way); returns how many robot ends are known to listen.
    fn publish_world(&self, state: &WorldState) -> Result<usize, LinkError>;
    /// Publishes an event (never dropped).
    fn publish_event(&self, event: &SimEvent) -> Result<usize, LinkError>;
    /// Appends every command received since the last call.
    fn receive_commands(&self, out: &mut Vec<RobotCommand>) -> Result<(), LinkError>;
    /// Blocks until a command arrives or `timeout` passes; whether one came.
    fn wait_commands(&self, timeout: Duration) -> Result<bool, LinkError>;
}

/// A robot host's end of a remote link.
pub trait RobotTransport: Send {
    /// Calls `visit` on each world state received since the last call
    /// (newest last; older ones may have been dropped); returns how many.
    fn receive_world(&mut self, visit: &mut dyn FnMut(&WorldState)) -> Result<usize, LinkError>;
    /// The newest world state received so far.
    fn newest(&self) -> Option<&WorldState>;
    /// Appends every event received since the last call.
    fn receive_events(&mut self, out: &mut Vec<SimEvent>) -> Result<(), LinkError>;
    /// Sends a command (never dropped); how many simulators listen.
    fn send_command(&self, command: &RobotCommand) -> Result<usize, LinkError>;
    /// Blocks until a world state arrives or `timeout` passes; whether one came.
    fn wait_world(&mut self, timeout: Duration) -> Result<bool, LinkError>;
}
