//! `adaptask robot`: one robot host as a service of its own, on the robot's
//! computer. It is given its own facts and the coordinator's endpoint, and
//! knows nothing of the mission until its Assign.

use std::path::PathBuf;
use std::process::ExitCode;

use adaptask_robot::RobotConfig;
use adaptask_run::distributed::{RobotServiceArgs, run_robot_service};
use adaptask_zenoh::certs::Role;

use super::network::ConnectArgs;

/// Arguments of `adaptask robot`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// The robot's id (as the fleet's robots.yaml names it).
    #[arg(long)]
    pub id: String,
    /// The skills it has, comma-separated.
    #[arg(long, value_delimiter = ',', required = true)]
    pub skills: Vec<String>,
    /// Its battery, percent.
    #[arg(long, default_value_t = 100.0)]
    pub battery: f64,
    /// `ready`, `busy`, `charging` or `offline`.
    #[arg(long, default_value = "ready")]
    pub state: String,
    #[command(flatten)]
    pub network: ConnectArgs,
    /// The mission to join (default: the one whose coordinator is reachable).
    #[arg(long)]
    pub mission: Option<String>,
    /// Where compiled plugins are cached (default: the user's cache directory).
    #[arg(long)]
    pub cache: Option<PathBuf>,
    /// Evaluate every trigger at an adaptable task and report each answer.
    #[arg(long)]
    pub explain: bool,
    /// Stop when standard input closes (used by `run --zenoh`).
    #[arg(long, hide = true)]
    pub with_parent: bool,
}

/// Runs `adaptask robot` until the mission ends or the robot's part is over.
pub fn run(args: Args) -> anyhow::Result<ExitCode> {
    let mut robot = RobotConfig::new(&args.id, args.skills);
    robot.battery = args.battery;
    robot.state = args.state;
    robot.explain = args.explain;
    run_robot_service(RobotServiceArgs {
        robot,
        session: args.network.session(&args.id, Role::Participant)?,
        mission: args.mission,
        cache_dir: args.cache.or_else(super::run::default_cache_dir),
        with_parent: args.with_parent,
    })?;
    Ok(ExitCode::SUCCESS)
}
