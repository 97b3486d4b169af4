//! `adaptask import`.

use std::process::ExitCode;

/// Arguments of `adaptask import`.
#[derive(Debug, clap::Args)]
pub struct Args {}

/// Runs `adaptask import`.
pub fn run(_args: Args) -> anyhow::Result<ExitCode> {
    anyhow::bail!("`adaptask import` is not built yet")
}
