//! `adaptask scenarios`: write N seeded scenario files of a mission,
//! generated from its `experiment.yaml`, each with its expected
//! alternatives listed in `cases.csv` beside them.

use std::path::PathBuf;
use std::process::ExitCode;
use std::time::Instant;

use adaptask_experiment::{Expected, ExperimentSpec, generate_from, write_generated};

/// Arguments of `adaptask scenarios`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// The mission folder (with `experiment.yaml`, see docs/experiment.md).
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
    /// Worker threads (default: one per core).
    #[arg(long)]
    pub workers: Option<usize>,
}

/// Runs `adaptask scenarios`.
pub fn run(args: Args) -> anyhow::Result<ExitCode> {
    let folder = adaptask_experiment::load_folder(&args.mission)?;
    let spec = ExperimentSpec::load(&args.mission, &folder)?;
    let started = Instant::now();
    let generated = generate_from(&folder, &spec, args.cases, args.seed, args.workers)?;
    let generation = started.elapsed();
    let cases = write_generated(&args.mission, &spec, generated, &args.out, true)?;
    let several = spec.decisions.len() > 1;
    let mut by_expected = std::collections::BTreeMap::<String, usize>::new();
    for case in &cases {
        for (d, e) in spec.decisions.iter().zip(&case.expected) {
            let key = match (several, e) {
                (true, e) => format!("{}: {e}", d.task),
                (false, Expected::Alternative(name)) => name.clone(),
                (false, Expected::None) => "none".into(),
            };
            *by_expected.entry(key).or_default() += 1;
        }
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
    println!(
        "time: generating {:.2} s, writing and checking each file builds a world {:.2} s",
        generation.as_secs_f64(),
        (started.elapsed() - generation).as_secs_f64()
    );
    Ok(ExitCode::SUCCESS)
}
