//! `adaptask bench <suite>`: one module per suite, all printing through [`report`].

pub mod bus;
pub mod generate;
pub mod mission;
pub mod plugins;
pub mod python_plugins;
pub mod report;
pub mod sim;
pub mod synthesis;

use std::process::ExitCode;

/// Arguments of `adaptask bench`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// Which suite to run.
    #[command(subcommand)]
    suite: Suite,
}

/// Options every suite takes.
#[derive(Debug, Clone, clap::Args)]
pub struct Common {
    /// Print one JSON object per line (`name`, `value`, `unit`, and `baseline`,
    /// `ratio` where a baseline is measured in the same run) instead of a table.
    #[arg(long)]
    pub json: bool,
}

#[derive(Debug, clap::Subcommand)]
enum Suite {
    /// Coalition formation and local-plan synthesis on generated missions.
    Synthesis(synthesis::Args),
    /// Plugin compile, load, instantiate, call and hot-swap costs.
    Plugins(plugins::Args),
    /// Simulation step rate and IPC latency (blocking and spinning, against Unix sockets).
    Sim(sim::Args),
    /// The runtime: whole mission, adaptable decision, hot deploy, robot restart, over Zenoh too.
    Mission(mission::Args),
    /// The Zenoh bus and simulation link against raw Zenoh, between two processes.
    Bus(bus::Args),
}

/// Runs the chosen suite and prints its figures.
pub fn run(args: Args) -> anyhow::Result<ExitCode> {
    let (common, figures) = match args.suite {
        Suite::Synthesis(a) => (a.common.clone(), synthesis::run(a)?),
        Suite::Plugins(a) => (a.common.clone(), plugins::run(a)?),
        Suite::Sim(a) => (a.common.clone(), sim::run(a)?),
        Suite::Mission(a) => (a.common.clone(), mission::run(a)?),
        Suite::Bus(a) => (a.common.clone(), bus::run(a)?),
    };
    report::print(&figures, common.json)?;
    Ok(ExitCode::SUCCESS)
}
