//! A distributed run over Zenoh: each participant a service that may run
//! on a host of its own, and no lock step between them (the simulator paces
//! itself; robots act on the newest world state they hold).
//!
//! - `coordinator` — [`CoordinatorService`]: the coordinator on a Zenoh
//!   router, presence from liveliness tokens, the status on Zenoh.
//! - `simulator` — [`run_simulator_service`]: the world, stepped in real time.
//! - `robot` — [`run_robot_service`]: a robot host that knows nothing of
//!   the mission until its Assign.
//! - `launcher` — [`ZenohRun`]: `run --zenoh`, every service as a process on loopback.

mod coordinator;
mod launcher;
mod robot;
mod simulator;

pub use coordinator::{CoordinatorService, CoordinatorServiceConfig, ServiceReport};
pub use launcher::{ZenohRun, ZenohRunConfig};
pub use robot::{RobotServiceArgs, run_robot_service};
pub use simulator::{SimulatorServiceArgs, run_simulator_service};
