//! `adaptask plugin`.

use std::process::ExitCode;

/// Arguments of `adaptask plugin`.
#[derive(Debug, clap::Args)]
pub struct Args {}

/// Runs `adaptask plugin`.
pub fn run(_args: Args) -> anyhow::Result<ExitCode> {
    anyhow::bail!("`adaptask plugin` is not built yet")
}
