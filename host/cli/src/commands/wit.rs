//! `adaptask wit --out DIR`: writes the WIT package this binary speaks (the
//! files of `wit/`, embedded at build time), so plugins built out of tree
//! generate their bindings from exactly what the host checks them against.

use std::path::PathBuf;
use std::process::ExitCode;

use adaptask_plugin_sdk::embedded;

/// Arguments of `adaptask wit`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// The folder to write the `.wit` files into (created if needed).
    #[arg(long, value_name = "DIR")]
    pub out: PathBuf,
}

/// Runs `adaptask wit`.
pub fn run(args: Args) -> anyhow::Result<ExitCode> {
    let files = embedded::write_wit(&args.out)?;
    println!(
        "wrote {} ({} files; worlds: {})",
        embedded::package(),
        files.len(),
        embedded::worlds().join(", ")
    );
    for file in files {
        println!("  {}", file.display());
    }
    Ok(ExitCode::SUCCESS)
}
