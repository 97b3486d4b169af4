//! `adaptask sim`.

use std::process::ExitCode;

/// Arguments of `adaptask sim`.
#[derive(Debug, clap::Args)]
pub struct Args {}

/// Runs `adaptask sim`.
pub fn run(_args: Args) -> anyhow::Result<ExitCode> {
    anyhow::bail!("`adaptask sim` is not built yet")
}
