//! `adaptask robot-host` (hidden): one robot process of `adaptask run --processes`.

use std::path::PathBuf;
use std::process::ExitCode;

use adaptask_robot::RobotConfig;
use adaptask_run::processes::{RobotHostArgs, run_robot_host};
use anyhow::Context;

/// Arguments of `adaptask robot-host`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// The run's iceoryx2 service prefix.
    #[arg(long)]
    pub prefix: String,
    /// The robot's own configuration, as JSON (id, skills, battery, state, ...).
    #[arg(long)]
    pub robot: String,
    /// Where compiled plugins are cached.
    #[arg(long)]
    pub cache_dir: Option<PathBuf>,
}

/// Runs `adaptask robot-host` until its standard input closes.
pub fn run(args: Args) -> anyhow::Result<ExitCode> {
    let robot: RobotConfig =
        serde_json::from_str(&args.robot).context("--robot: not a robot configuration")?;
    run_robot_host(RobotHostArgs {
        robot,
        prefix: args.prefix,
        cache_dir: args.cache_dir,
    })?;
    Ok(ExitCode::SUCCESS)
}
