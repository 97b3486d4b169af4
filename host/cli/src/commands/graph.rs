//! `adaptask graph`.

use std::process::ExitCode;

/// Arguments of `adaptask graph`.
#[derive(Debug, clap::Args)]
pub struct Args {}

/// Runs `adaptask graph`.
pub fn run(_args: Args) -> anyhow::Result<ExitCode> {
    anyhow::bail!("`adaptask graph` is not built yet")
}
