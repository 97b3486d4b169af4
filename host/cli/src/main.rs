//! `adaptask`: check, plan, draw, simulate and benchmark adaptable multi-robot missions.
//!
//! # Layout
//!
//! - `main.rs` — argument parsing and dispatch, the tracing subscriber.
//! - `closed_pipe.rs` — ending quietly when stdout or stderr is a closed pipe.
//! - `commands/` — one file per subcommand; `commands/bench/` one file per suite
//!   plus `report.rs`, the shared table / JSON-lines printer.

mod closed_pipe;
mod commands;

use clap::{Parser, Subcommand};

/// Adaptable multi-robot missions: coalition formation, local plans,
/// sandboxed WebAssembly triggers and skills, a 2D hospital simulation.
#[derive(Debug, Parser)]
#[command(name = "adaptask", version, about)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Debug, Subcommand)]
enum Command {
    /// Run a mission in the simulated hospital: coordinator, robots, simulator.
    Run(commands::run::Args),
    /// Deploy an alternative (and its plugins) into a running mission.
    Deploy(commands::deploy::Args),
    /// Retract an alternative from a running mission.
    Retract(commands::retract::Args),
    /// Show a running mission's state, coalition, robots and alternatives.
    Status(commands::status::Args),
    /// Write N seeded scenario files of a mission, with their expected alternatives (cases.csv).
    Scenarios(commands::scenarios::Args),
    /// Run the paper's Table 1 experiment through the runtime, on every core.
    Experiment(commands::experiment::Args),
    /// Validate a mission folder and the plans synthesized from it.
    Check(commands::check::Args),
    /// Form the coalition and print the local plans of every robot.
    Plan(commands::plan::Args),
    /// Print Graphviz DOT of a mission's iHTN (or, with --plans, of its local plans).
    Graph(commands::graph::Args),
    /// Convert a MissionControl / MutRoSe flat iHTN JSON file into a mission folder.
    Import(commands::import::Args),
    /// Work with WebAssembly plugins.
    Plugin(commands::plugin::Args),
    /// Write the WIT package this binary speaks (for plugins built out of tree).
    Wit(commands::wit::Args),
    /// Run the hospital simulation and draw it.
    Sim(commands::sim::Args),
    /// Read an MCAP recording of a run (`run --trace run.mcap`) and redraw the run from it.
    Replay(commands::replay::Args),
    /// The coordinator of a mission whose robots run on hosts of their own (Zenoh router).
    Coordinator(commands::coordinator::Args),
    /// The simulated hospital of a distributed mission, connected to its coordinator.
    Simulator(commands::simulator::Args),
    /// One robot host, connected to the coordinator of a distributed mission.
    Robot(commands::robot::Args),
    /// A mission's certificates: its CA (`init`) and each participant's (`issue`).
    Certs(commands::certs::Args),
    /// Run a benchmark suite and print its figures.
    Bench(commands::bench::Args),
    /// The simulator process of `run --processes` (internal).
    #[command(hide = true)]
    SimHost(commands::sim_host::Args),
    /// A robot process of `run --processes` (internal).
    #[command(hide = true)]
    RobotHost(commands::robot_host::Args),
}

/// Zenoh's QUIC link warns of every connection that it does not verify the
/// coordinator's host name: participants trust the mission CA, not host names
/// (docs/runtime.md, "Security"), so that warning is kept out of the log.
const QUIET_ZENOH: &str = "zenoh_link_commons::quic::utils=error";

/// The runtime's crates, whose info events are the live log of `adaptask run`.
const RUN_LOG: &str = "warn,adaptask_robot=info,adaptask_coordinator=info,adaptask_run=info";

/// `adaptask experiment`: warnings, but none of the cases' runtime logs.
const EXPERIMENT_LOG: &str = "warn,adaptask_robot=off,adaptask_coordinator=off";

fn main() -> std::process::ExitCode {
    closed_pipe::end_quietly_on_closed_pipes();
    let cli = Cli::parse();
    let filter = |default: &str| {
        tracing_subscriber::EnvFilter::try_from_default_env().unwrap_or_else(|_| {
            tracing_subscriber::EnvFilter::new(format!("{default},{QUIET_ZENOH}"))
        })
    };
    if matches!(
        cli.command,
        Command::Run(_)
            | Command::RobotHost(_)
            | Command::SimHost(_)
            | Command::Coordinator(_)
            | Command::Simulator(_)
            | Command::Robot(_)
    ) {
        tracing_subscriber::fmt()
            .with_ansi(false)
            .event_format(commands::run_log::RunFormat)
            .with_env_filter(filter(RUN_LOG))
            .with_writer(closed_pipe::Stdout)
            .init();
    } else {
        // An experiment's summary and CSV say how each case ended: the
        // cases' own robot and coordinator warnings would say it again.
        let default = match cli.command {
            Command::Experiment(_) => EXPERIMENT_LOG,
            _ => "warn",
        };
        tracing_subscriber::fmt()
            .with_env_filter(filter(default))
            .with_writer(std::io::stderr)
            .init();
    }
    let result = match cli.command {
        Command::Run(args) => commands::run::run(args),
        Command::Deploy(args) => commands::deploy::run(args),
        Command::Retract(args) => commands::retract::run(args),
        Command::Status(args) => commands::status::run(args),
        Command::Scenarios(args) => commands::scenarios::run(args),
        Command::Experiment(args) => commands::experiment::run(args),
        Command::Check(args) => commands::check::run(args),
        Command::Plan(args) => commands::plan::run(args),
        Command::Graph(args) => commands::graph::run(args),
        Command::Import(args) => commands::import::run(args),
        Command::Plugin(args) => commands::plugin::run(args),
        Command::Wit(args) => commands::wit::run(args),
        Command::Sim(args) => commands::sim::run(args),
        Command::Replay(args) => commands::replay::run(args),
        Command::Coordinator(args) => commands::coordinator::run(args),
        Command::Simulator(args) => commands::simulator::run(args),
        Command::Robot(args) => commands::robot::run(args),
        Command::Certs(args) => commands::certs::run(args),
        Command::Bench(args) => commands::bench::run(args),
        Command::SimHost(args) => commands::sim_host::run(args),
        Command::RobotHost(args) => commands::robot_host::run(args),
    };
    match result {
        Ok(code) => code,
        Err(err) if closed_pipe::is_closed_pipe(&err) => closed_pipe::EXIT,
        Err(err) => {
            eprintln!("error: {err:#}");
            std::process::ExitCode::FAILURE
        }
    }
}
