//! `adaptask graph`: Graphviz DOT of a mission's iHTN, drawn like the paper's
//! figures (render with `adaptask graph missions/food-delivery | dot -Tpng -o ihtn.png`).

use std::path::PathBuf;
use std::process::ExitCode;

use anyhow::Context as _;

/// Arguments of `adaptask graph`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// The mission folder.
    pub dir: PathBuf,
    /// Write the DOT text to this file instead of stdout.
    #[arg(long, short)]
    pub out: Option<PathBuf>,
}

/// Runs `adaptask graph`.
pub fn run(args: Args) -> anyhow::Result<ExitCode> {
    let folder = adaptask_mission::load(&args.dir)
        .map_err(|errors| anyhow::anyhow!("{errors}"))
        .with_context(|| format!("cannot load mission folder {}", args.dir.display()))?;
    let text = adaptask_mission::dot::ihtn(&folder);
    match &args.out {
        Some(path) => std::fs::write(path, &text)
            .with_context(|| format!("cannot write {}", path.display()))?,
        None => print!("{text}"),
    }
    Ok(ExitCode::SUCCESS)
}
