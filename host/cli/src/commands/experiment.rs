//! `adaptask experiment`: the paper's Table 1 as one command. Runs seeded
//! generated cases (or the scenario files of `--cases-dir`) through the
//! runtime on every core, prints Table 1 beside the paper's figures and
//! writes the per-case CSV.

use std::path::PathBuf;
use std::process::ExitCode;

use adaptask_experiment::{ExperimentOptions, read_cases_dir, run_experiment, write_cases};
use anyhow::Context;

/// Arguments of `adaptask experiment`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// The mission folder (with `decision-table.yaml`).
    pub mission: PathBuf,
    /// How many generated cases.
    #[arg(long, default_value_t = 40, conflicts_with = "cases_dir")]
    pub cases: usize,
    /// The seed of the generated cases.
    #[arg(long, default_value_t = 1, conflicts_with = "cases_dir")]
    pub seed: u64,
    /// Run the scenario files (`*.yaml`) of this folder instead of generated cases.
    #[arg(long)]
    pub cases_dir: Option<PathBuf>,
    /// Keep the generated scenario files (and `cases.csv`) in this folder
    /// (default: a temporary folder).
    #[arg(long, conflicts_with = "cases_dir")]
    pub out: Option<PathBuf>,
    /// The per-case CSV.
    #[arg(long, default_value = "experiment.csv")]
    pub csv: PathBuf,
    /// Table 1 as a bar chart beside the paper's (SVG; like its Figure 7).
    #[arg(long, default_value = "experiment.svg")]
    pub chart: PathBuf,
    /// Worker threads (default: one per core).
    #[arg(long)]
    pub workers: Option<usize>,
    /// The compiled-plugin cache shared by the workers (default: a temporary folder).
    #[arg(long)]
    pub cache_dir: Option<PathBuf>,
    /// No progress bar.
    #[arg(long)]
    pub quiet: bool,
}

/// Runs `adaptask experiment`.
pub fn run(args: Args) -> anyhow::Result<ExitCode> {
    let temp;
    let cases = match (&args.cases_dir, &args.out) {
        (Some(dir), _) => read_cases_dir(&args.mission, dir)?,
        (None, Some(out)) => write_cases(&args.mission, args.cases, args.seed, out)?,
        (None, None) => {
            temp = tempfile::tempdir().context("cannot create a temporary folder")?;
            write_cases(&args.mission, args.cases, args.seed, temp.path())?
        }
    };
    let source = match &args.cases_dir {
        Some(dir) => format!("the scenarios of {}", dir.display()),
        None => format!("{} cases of seed {}", cases.len(), args.seed),
    };
    println!("experiment: {} — {source}", args.mission.display());
    let table = run_experiment(
        &args.mission,
        &cases,
        &ExperimentOptions {
            workers: args.workers,
            cache_dir: args.cache_dir.clone(),
            progress: !args.quiet,
            max_sim_s: None,
        },
    )?;
    print!("{}", table.render());
    std::fs::write(&args.csv, table.csv())
        .with_context(|| format!("cannot write {}", args.csv.display()))?;
    println!("per-case results: {}", args.csv.display());
    std::fs::write(&args.chart, table.svg_chart())
        .with_context(|| format!("cannot write {}", args.chart.display()))?;
    println!("chart: {}", args.chart.display());
    let all_succeeded = table
        .cases
        .iter()
        .all(|c| c.outcome == adaptask_experiment::CaseOutcome::Success);
    Ok(if all_succeeded {
        ExitCode::SUCCESS
    } else {
        ExitCode::FAILURE
    })
}
