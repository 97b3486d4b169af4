//! A robot as a service of a distributed run: given its own facts (id,
//! skills, battery) and the coordinator's endpoint, it finds the mission
//! (by the coordinator's token, unless told), waits for the simulator, says
//! hello and from then on knows only what it is sent. It ticks on every
//! world state it receives (at least every [`IDLE_TICK`]) and stops when the
//! mission ends or its own part is over.

use std::sync::Arc;
use std::time::{Duration, Instant};

use adaptask_plugin_host::{HostConfig, PluginHost};
use adaptask_protocol::{Address, Bus, BusError};
use adaptask_robot::{RobotConfig, RobotHost};
use adaptask_sim_ipc::RobotLink;
use adaptask_zenoh::{MissionWatch, SessionConfig, ZenohBus, ZenohRobot};

use crate::error::RunError;
use crate::processes::{IDLE_TICK, StopFlag};

/// How long a robot whose part is over goes on ticking, so that its last
/// reports leave before its session closes.
const FLUSH: Duration = Duration::from_millis(300);

/// What a robot service is told.
#[derive(Debug, Clone)]
pub struct RobotServiceArgs {
    /// The robot's own facts.
    pub robot: RobotConfig,
    /// Its client session.
    pub session: SessionConfig,
    /// The mission (default: the one whose coordinator the router reaches).
    pub mission: Option<String>,
    /// Where compiled plugins are cached.
    pub cache_dir: Option<std::path::PathBuf>,
    /// Stop when standard input closes (a child of `run --zenoh`).
    pub with_parent: bool,
}

/// The mission to join: the one given, else the only one whose coordinator
/// the router reaches (waiting for one up to `timeout`).
fn find_mission(
    session: &adaptask_zenoh::Session,
    given: Option<String>,
    timeout: Duration,
) -> Result<String, RunError> {
    if let Some(mission) = given {
        return Ok(mission);
    }
    let deadline = Instant::now() + timeout;
    loop {
        let missions = adaptask_zenoh::presence::missions(session, Duration::from_millis(300))?;
        match missions.as_slice() {
            [one] => return Ok(one.clone()),
            [] if Instant::now() < deadline => std::thread::sleep(Duration::from_millis(100)),
            [] => {
                return Err(RunError::Process(format!(
                    "no coordinator answered within {} s",
                    timeout.as_secs()
                )));
            }
            many => {
                return Err(RunError::Process(format!(
                    "the router reaches the coordinators of several missions ({}): choose one with --mission",
                    many.join(", ")
                )));
            }
        }
    }
}

/// Runs the robot service until the mission ends or its part is over.
pub fn run_robot_service(args: RobotServiceArgs) -> Result<(), RunError> {
    let stop = args.with_parent.then(StopFlag::on_stdin_close);
    let stopped = || stop.as_ref().is_some_and(StopFlag::is_set);
    let id = args.robot.id.clone();
    let process = |e: &dyn std::fmt::Display| RunError::Process(format!("robot `{id}`: {e}"));
    let session = args.session.open()?;
    let mission = find_mission(&session, args.mission.clone(), args.session.connect_timeout)?;
    let host = Arc::new(
        PluginHost::new(HostConfig {
            cache_dir: args.cache_dir.clone(),
            ..HostConfig::default()
        })
        .map_err(|e| process(&e))?,
    );
    let bus = ZenohBus::new(session.clone(), &mission);
    let endpoint = bus.open(&Address::robot(id.clone())).map_err(|e| match e {
        BusError::AddressInUse(_) => process(&format!(
            "another robot with this id is already in mission `{mission}`"
        )),
        other => other.into(),
    })?;
    let transport = ZenohRobot::open(&session, &mission, &id, args.session.connect_timeout)?;
    let mut watch = MissionWatch::open(&session, &mission)?;
    tracing::info!("robot {id} joins mission {mission}");
    let mut robot = RobotHost::new(
        args.robot.clone(),
        endpoint,
        RobotLink::remote(Box::new(transport)),
        host,
    );
    let mut over: Option<Instant> = None;
    loop {
        robot
            .link_mut()
            .wait_world(IDLE_TICK)
            .map_err(|e| process(&e))?;
        robot.tick()?;
        crate::log_clock::set_sim_time(robot.world_step() as f64 * robot.world_dt());
        if over.is_none() && (robot.phase().is_final() || watch.ended().is_some() || stopped()) {
            over = Some(Instant::now());
        }
        if over.is_some_and(|at| at.elapsed() >= FLUSH) {
            break;
        }
    }
    tracing::info!("robot {id} leaves mission {mission}: {:?}", robot.phase());
    Ok(())
}
