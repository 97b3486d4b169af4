//! A multi-process run: the coordinator in this process, the simulator and
//! each robot as an OS process of their own, over iceoryx2 (the bus and the
//! simulation link), in lock step: the simulator steps once every robot
//! process has acknowledged the previous step.
//!
//! - `stop` — children stop when their standard input closes.
//! - `sim_host` — [`run_sim_host`]: the simulator process.
//! - `robot_host` — [`run_robot_host`]: a robot process.
//! - `driver` — [`ProcessRun`]: spawns them and runs the coordinator.

mod driver;
mod robot_host;
mod sim_host;
mod stop;

pub use driver::{ProcessReport, ProcessRun, ProcessesConfig};
pub use robot_host::{IDLE_TICK, RobotHostArgs, run_robot_host};
pub use sim_host::{STARTUP_TIMEOUT, STEP_TIMEOUT, SimHostArgs, run_sim_host};
pub use stop::StopFlag;
