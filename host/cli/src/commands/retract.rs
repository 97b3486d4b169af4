//! `adaptask retract <alternative> [--mission NAME]`: remove an alternative
//! from a running mission through the run's control endpoint, and print what
//! changed. Exits 1 with the refusal reason (e.g. its task was decided).

use std::process::ExitCode;

use adaptask_coordinator::ControlRequest;
use adaptask_coordinator::control::{call, find_socket};

/// Arguments of `adaptask retract`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// The alternative's name (its `name:`, not its file).
    pub alternative: String,
    /// The running mission (default: the only one running).
    #[arg(long, value_name = "NAME")]
    pub mission: Option<String>,
    /// Print the report as one JSON object.
    #[arg(long)]
    pub json: bool,
    #[command(flatten)]
    pub operator: super::remote::OperatorArgs,
}

/// Runs `adaptask retract`.
pub fn run(args: Args) -> anyhow::Result<ExitCode> {
    if args.operator.remote() {
        let request = adaptask_zenoh::control::RemoteRequest::Retract {
            alternative: args.alternative.clone(),
        };
        let reply = args.operator.call(args.mission.as_deref(), &request)?;
        return super::deploy::print_change(reply, args.json, &|text| text.to_string());
    }
    let socket = find_socket(args.mission.as_deref())?;
    let reply = call(
        &socket,
        &ControlRequest::Retract {
            alternative: args.alternative,
        },
    )?;
    super::deploy::print_change(reply, args.json, &|text| text.to_string())
}
