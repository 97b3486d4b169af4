//! `adaptask sim-host` (hidden): the simulator process of `adaptask run --processes`.

use std::path::PathBuf;
use std::process::ExitCode;

use adaptask_run::processes::{SimHostArgs, run_sim_host};
use adaptask_run::{Pace, RunConfig};
use anyhow::bail;

/// Arguments of `adaptask sim-host`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// The mission folder.
    pub mission: PathBuf,
    /// The scenario file.
    #[arg(long)]
    pub scenario: PathBuf,
    /// The run's iceoryx2 service prefix.
    #[arg(long)]
    pub prefix: String,
    /// The robot processes to step in lock step with, comma-separated.
    #[arg(long, value_delimiter = ',')]
    pub robots: Vec<String>,
    /// `fast`, or a speed factor (1 = real time).
    #[arg(long, default_value = "fast")]
    pub pace: String,
    /// Overrides the scenario's seed.
    #[arg(long)]
    pub seed: Option<u64>,
    /// Write the trace here at the end.
    #[arg(long)]
    pub trace: Option<PathBuf>,
    /// Draw the run here at the end.
    #[arg(long)]
    pub svg: Option<PathBuf>,
}

/// Runs `adaptask sim-host` until its standard input closes.
pub fn run(args: Args) -> anyhow::Result<ExitCode> {
    let mut config = RunConfig::new(&args.mission);
    config.scenario = Some(args.scenario);
    config.seed = args.seed;
    config.pace = match args.pace.as_str() {
        "fast" => Pace::Fast,
        speed => match speed.parse::<f64>() {
            Ok(x) if x > 0.0 => Pace::Speed(x),
            _ => bail!("--pace {speed}: expected `fast` or a positive number"),
        },
    };
    run_sim_host(SimHostArgs {
        config,
        prefix: args.prefix,
        robots: args.robots,
        trace: args.trace,
        svg: args.svg,
    })?;
    Ok(ExitCode::SUCCESS)
}
