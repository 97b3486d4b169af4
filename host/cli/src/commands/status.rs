//! `adaptask status [--json] [--all] [--mission NAME]`: a running mission's
//! state (forming, running, completed, failed with the reason), its
//! coalition, each robot's current step, activity and plan revisions, the
//! alternatives of each adaptable task (in selection order, the choice once
//! decided) and the versions of the plugins the mission uses — of every
//! plugin in the run's catalog with `--all`.

use std::process::ExitCode;

use adaptask_coordinator::control::{call, find_socket};
use adaptask_coordinator::{ControlReply, ControlRequest};

/// Arguments of `adaptask status`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// Print one JSON object instead of text.
    #[arg(long)]
    pub json: bool,
    /// List every plugin of the run's catalog, not only those the mission uses.
    #[arg(long)]
    pub all: bool,
    /// The running mission (default: the only one running).
    #[arg(long, value_name = "NAME")]
    pub mission: Option<String>,
    #[command(flatten)]
    pub operator: super::remote::OperatorArgs,
}

/// Runs `adaptask status`.
pub fn run(args: Args) -> anyhow::Result<ExitCode> {
    let reply = if args.operator.remote() {
        args.operator.call(
            args.mission.as_deref(),
            &adaptask_zenoh::control::RemoteRequest::Status,
        )?
    } else {
        call(
            &find_socket(args.mission.as_deref())?,
            &ControlRequest::Status,
        )?
    };
    match reply {
        ControlReply::Status(mut status) => {
            if args.all {
                status.plugins = status.catalog.clone();
            }
            if args.json {
                println!("{}", serde_json::to_string(&status)?);
            } else {
                println!("{status}");
            }
            Ok(ExitCode::SUCCESS)
        }
        ControlReply::Error { message } => {
            eprintln!("{message}");
            Ok(ExitCode::FAILURE)
        }
        ControlReply::Changed(_) => {
            anyhow::bail!("the run answered with a deploy report instead of its status")
        }
    }
}
