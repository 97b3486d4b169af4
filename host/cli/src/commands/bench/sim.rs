//! `adaptask bench sim`.

use super::Common;
use super::report::Figure;

/// Arguments of `adaptask bench sim`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// Options shared by every suite.
    #[command(flatten)]
    pub common: Common,
}

/// Measures the suite and returns its figures.
pub fn run(_args: Args) -> anyhow::Result<Vec<Figure>> {
    anyhow::bail!("`adaptask bench sim` is not built yet")
}
