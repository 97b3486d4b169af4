//! `adaptask deploy <alternative.yaml> [--plugin file.wasm]… [--mission NAME]`:
//! deploy an alternative (added, or updated when its name exists) and its
//! plugins into a running mission through the run's control endpoint, and
//! print what changed. Exits 1 with the located errors or the refusal reason.

use std::path::{Path, PathBuf};
use std::process::ExitCode;

use adaptask_coordinator::control::{call, find_socket};
use adaptask_coordinator::{ControlReply, ControlRequest};
use anyhow::Context as _;

/// Arguments of `adaptask deploy`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// The alternative file (YAML), validated against the running mission.
    pub alternative: PathBuf,
    /// A plugin component it needs that the run does not have (or a new
    /// version of one), named by its file stem, e.g. `trigger-bedridden-alone.wasm`; repeatable.
    #[arg(long = "plugin", value_name = "FILE.wasm")]
    pub plugins: Vec<PathBuf>,
    /// The running mission (default: the only one running).
    #[arg(long, value_name = "NAME")]
    pub mission: Option<String>,
    /// Print the report as one JSON object.
    #[arg(long)]
    pub json: bool,
    #[command(flatten)]
    pub operator: super::remote::OperatorArgs,
}

/// Runs `adaptask deploy`.
pub fn run(args: Args) -> anyhow::Result<ExitCode> {
    if args.operator.remote() {
        let request = super::remote::deploy_request(&args.alternative, &args.plugins)?;
        let reply = args.operator.call(args.mission.as_deref(), &request)?;
        return print_change(reply, args.json, &|text| text.to_string());
    }
    let alternative = existing_absolute(&args.alternative)?;
    let plugins = args
        .plugins
        .iter()
        .map(|p| existing_absolute(p))
        .collect::<anyhow::Result<Vec<_>>>()?;
    let socket = find_socket(args.mission.as_deref())?;
    let reply = call(
        &socket,
        &ControlRequest::Deploy {
            alternative: alternative.clone(),
            plugins,
        },
    )?;
    // Errors are located in the absolute path the run was given: show the user's.
    let shown = |text: &str| {
        text.replace(
            &alternative.display().to_string(),
            &args.alternative.display().to_string(),
        )
    };
    print_change(reply, args.json, &shown)
}

/// The absolute form of a file the run will read (it must exist here).
fn existing_absolute(path: &Path) -> anyhow::Result<PathBuf> {
    std::fs::metadata(path).with_context(|| format!("cannot read {}", path.display()))?;
    std::path::absolute(path).with_context(|| format!("cannot resolve {}", path.display()))
}

/// Prints a deploy or retract reply: the report (text or JSON) and exit 0,
/// or the error on stderr and exit 1.
pub(super) fn print_change(
    reply: ControlReply,
    json: bool,
    shown: &dyn Fn(&str) -> String,
) -> anyhow::Result<ExitCode> {
    match reply {
        ControlReply::Changed(report) => {
            if json {
                println!("{}", serde_json::to_string(&report)?);
            } else {
                println!("{report}");
            }
            Ok(ExitCode::SUCCESS)
        }
        ControlReply::Error { message } => {
            eprintln!("{}", shown(&message));
            Ok(ExitCode::FAILURE)
        }
        ControlReply::Status(_) => {
            anyhow::bail!("the run answered with its status instead of a report")
        }
    }
}
