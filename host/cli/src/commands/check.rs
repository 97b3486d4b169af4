//! `adaptask check`.

use std::process::ExitCode;

/// Arguments of `adaptask check`.
#[derive(Debug, clap::Args)]
pub struct Args {}

/// Runs `adaptask check`.
pub fn run(_args: Args) -> anyhow::Result<ExitCode> {
    anyhow::bail!("`adaptask check` is not built yet")
}
