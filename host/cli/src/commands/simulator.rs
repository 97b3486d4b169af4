//! `adaptask simulator`: the simulated hospital of a distributed mission as
//! a service of its own, connected to the coordinator, stepping in real
//! time (or `--speed` times faster). `adaptask sim` draws a run instead.

use std::path::PathBuf;
use std::process::ExitCode;

use adaptask_run::distributed::{SimulatorServiceArgs, run_simulator_service};
use adaptask_zenoh::certs::Role;

use super::network::ConnectArgs;

/// Arguments of `adaptask simulator`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// The mission folder (its map).
    pub mission: PathBuf,
    /// The scenario: a file, or a name of the mission's `scenarios/`.
    #[arg(long)]
    pub scenario: PathBuf,
    #[command(flatten)]
    pub network: ConnectArgs,
    /// Simulated seconds per wall second (1 = real time).
    #[arg(long, default_value_t = 1.0)]
    pub speed: f64,
    /// Overrides the scenario's seed.
    #[arg(long)]
    pub seed: Option<u64>,
    /// Write the simulation trace (JSON lines) here at the end.
    #[arg(long)]
    pub trace: Option<PathBuf>,
    /// Draw the run (SVG) here at the end.
    #[arg(long)]
    pub svg: Option<PathBuf>,
    /// Seconds the world goes on after the coordinator left, for it to come
    /// back (`adaptask coordinator --resume`); then the simulator stops.
    #[arg(long, value_name = "S", default_value_t = 10.0)]
    pub coordinator_grace_s: f64,
    /// Stop when standard input closes (used by `run --zenoh`).
    #[arg(long, hide = true)]
    pub with_parent: bool,
}

/// Runs `adaptask simulator` until the mission ends.
pub fn run(args: Args) -> anyhow::Result<ExitCode> {
    if let Some(path) = args.trace.as_ref().filter(|p| adaptask_trace::is_mcap(p)) {
        anyhow::bail!(
            "--trace {}: the simulator writes a JSON-lines trace (e.g. run.jsonl); MCAP recordings come from the embedded `adaptask run`",
            path.display()
        );
    }
    let mut config = adaptask_run::RunConfig::new(&args.mission);
    config.scenario = Some(args.scenario);
    config.seed = args.seed;
    run_simulator_service(SimulatorServiceArgs {
        config,
        speed: args.speed,
        session: args
            .network
            .session(adaptask_zenoh::keys::SIMULATOR, Role::Participant)?,
        with_parent: args.with_parent,
        trace: args.trace,
        svg: args.svg,
        coordinator_grace: std::time::Duration::try_from_secs_f64(args.coordinator_grace_s)
            .map_err(|_| {
                anyhow::anyhow!(
                    "--coordinator-grace-s {}: give a number of seconds ≥ 0",
                    args.coordinator_grace_s
                )
            })?,
    })?;
    Ok(ExitCode::SUCCESS)
}
