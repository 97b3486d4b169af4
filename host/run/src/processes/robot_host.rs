//! A robot as a process of a multi-process run: its robot host, the bus
//! over iceoryx2, the simulation link over iceoryx2, one tick per world state.

use std::sync::Arc;
use std::time::Duration;

use adaptask_plugin_host::{HostConfig, PluginHost};
use adaptask_protocol::{Address, Bus, IceoryxBus};
use adaptask_robot::{RobotConfig, RobotHost};
use adaptask_sim_ipc::{RobotLink, ServiceNames};

use super::stop::StopFlag;
use crate::error::RunError;

/// The longest a robot process goes without a tick when no world state
/// comes (the simulator waits for another robot): bus messages are then
/// handled at least this often.
pub const IDLE_TICK: Duration = Duration::from_millis(20);

/// What a robot process is told.
#[derive(Debug, Clone)]
pub struct RobotHostArgs {
    /// The robot's own configuration.
    pub robot: RobotConfig,
    /// The iceoryx2 service prefix of the run.
    pub prefix: String,
    /// Where compiled plugins are cached.
    pub cache_dir: Option<std::path::PathBuf>,
}

/// Runs the robot until standard input closes.
pub fn run_robot_host(args: RobotHostArgs) -> Result<(), RunError> {
    let stop = StopFlag::on_stdin_close();
    let id = args.robot.id.clone();
    let process = |e: &dyn std::fmt::Display| RunError::Process(format!("robot `{id}`: {e}"));
    let host = Arc::new(
        PluginHost::new(HostConfig {
            cache_dir: args.cache_dir.clone(),
            ..HostConfig::default()
        })
        .map_err(|e| process(&e))?,
    );
    let link = RobotLink::ipc(&ServiceNames::new(&args.prefix)).map_err(|e| process(&e))?;
    let endpoint = IceoryxBus::new(&args.prefix).open(&Address::robot(id.clone()))?;
    let mut robot = RobotHost::new(args.robot, endpoint, link, host);
    // The simulator waits for every robot's "step 0 done" before it steps.
    robot
        .link_mut()
        .step_done(&id, 0)
        .map_err(|e| process(&e))?;
    let mut acked = 0;
    while !stop.is_set() {
        robot
            .link_mut()
            .wait_world(IDLE_TICK)
            .map_err(|e| process(&e))?;
        robot.tick()?;
        let step = robot.world_step();
        crate::log_clock::set_sim_time(step as f64 * robot.world_dt());
        if step > acked {
            robot
                .link_mut()
                .step_done(&id, step)
                .map_err(|e| process(&e))?;
            acked = step;
        }
    }
    Ok(())
}
