//! `adaptask scenarios`: write N seeded scenario files of a mission, each
//! with its expected alternative (from the mission's `decision-table.yaml`)
//! listed in `cases.csv` beside them.

use std::path::PathBuf;
use std::process::ExitCode;

/// Arguments of `adaptask scenarios`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// The mission folder (with `decision-table.yaml`).
    pub mission: PathBuf,
    /// How many cases.
    #[arg(long, default_value_t = 40)]
    pub cases: usize,
    /// The seed: the same seed gives byte-identical files.
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// The folder to write `case-001.yaml`, … and `cases.csv` to.
    #[arg(long)]
    pub out: PathBuf,
}

/// Runs `adaptask scenarios`.
pub fn run(args: Args) -> anyhow::Result<ExitCode> {
    let cases = adaptask_experiment::write_cases(&args.mission, args.cases, args.seed, &args.out)?;
    let mut by_expected = std::collections::BTreeMap::<&str, usize>::new();
    for case in &cases {
        *by_expected.entry(case.expected.as_str()).or_default() += 1;
    }
    let counts: Vec<String> = by_expected
        .iter()
        .map(|(alt, n)| format!("{n} × {alt}"))
        .collect();
    println!(
        "{} scenarios (seed {}) in {}: {}; conditions and expected alternatives in {}",
        cases.len(),
        args.seed,
        args.out.display(),
        counts.join(", "),
        args.out.join(adaptask_experiment::CASES_CSV).display()
    );
    Ok(ExitCode::SUCCESS)
}
