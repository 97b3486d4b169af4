//! End-to-end tests of adaptask that cross crates, and the glue they need.
//!
//! The glue connects the plugin host's services (plain Rust traits mirroring
//! the WIT interfaces) to the simulated hospital: a plugin running for a robot
//! perceives and moves in a real rapier world. It is the seam the robot
//! runtime will own; until that crate exists, it lives here, used only by tests.
//!
//! # Layout
//!
//! - [`sim_services`] — [`SimRobot`]: perception, motion, fleet and clock of one
//!   robot answered by a shared [`adaptask_sim::World`].
//! - [`knowledge`] — a robot's knowledge base filled from a scenario's clinical records.
//! - [`mission_run`] — [`MissionRun`]: every coalition robot runs its synthesized
//!   local plans with the real skill and trigger plugins, in lock step with the world.

pub mod knowledge;
pub mod mission_run;
pub mod sim_services;

pub use mission_run::{Happening, MissionRun, RunReport};
pub use sim_services::{EventLog, SharedWorld, SimRobot};
