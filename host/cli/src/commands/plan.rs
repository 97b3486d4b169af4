//! `adaptask plan`.

use std::process::ExitCode;

/// Arguments of `adaptask plan`.
#[derive(Debug, clap::Args)]
pub struct Args {}

/// Runs `adaptask plan`.
pub fn run(_args: Args) -> anyhow::Result<ExitCode> {
    anyhow::bail!("`adaptask plan` is not built yet")
}
