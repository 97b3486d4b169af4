//! `adaptask experiment`: the paper's Table 1 as one command, for any
//! mission with an `experiment.yaml`. Runs seeded cases generated from it
//! (or the scenario files of `--cases-dir`) through the runtime on every
//! core, with a chosen set of alternatives, an optional hot deployment and
//! sensing noise; prints Table 1 (beside the figures the file gives, if
//! any) and where the time went, and writes the per-case CSV and the chart
//! (SVG and PNG). With `--all-missions`: the paper's Table 2 over every
//! mission folder (`--decide-early`: record-only tasks also decided at
//! synthesis time).

use std::path::{Path, PathBuf};
use std::process::ExitCode;
use std::time::{Duration, Instant};

use adaptask_experiment::{
    AllMissionsOptions, CaseOutcome, Chart, ExperimentOptions, ExperimentSpec, generate_from,
    read_scenarios, sweep_cases, write_generated,
};
use anyhow::Context;

/// Arguments of `adaptask experiment`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// The mission folder (with `experiment.yaml`, see docs/experiment.md).
    #[arg(required_unless_present = "all_missions")]
    pub mission: Option<PathBuf>,
    /// The paper's Table 2: every mission folder of `--missions-dir`, each
    /// scenario through the runtime, checked against its `expect:`.
    #[arg(long, conflicts_with_all = ["mission", "cases_dir", "out", "hot_deploy"])]
    pub all_missions: bool,
    /// With --all-missions: the folder of mission folders.
    #[arg(long, default_value = "missions", requires = "all_missions")]
    pub missions_dir: PathBuf,
    /// With --all-missions: also run the missions whose adaptable tasks need
    /// only the clinical record with those tasks decided at synthesis time,
    /// and compare with the robots' run-time decision.
    #[arg(long, requires = "all_missions")]
    pub decide_early: bool,
    /// With --all-missions: print Table 2 as JSON.
    #[arg(long, requires = "all_missions")]
    pub json: bool,
    /// How many generated cases.
    #[arg(long, default_value_t = 40, conflicts_with = "cases_dir")]
    pub cases: usize,
    /// The seed of the generated cases.
    #[arg(long, default_value_t = 1, conflicts_with = "cases_dir")]
    pub seed: u64,
    /// Run the scenario files (`*.yaml`) of this folder instead of generated cases.
    #[arg(long)]
    pub cases_dir: Option<PathBuf>,
    /// Keep the generated scenario files (and `cases.csv`) in this folder,
    /// each checked to build a world (default: a temporary folder, unchecked:
    /// each run builds its world anyway).
    #[arg(long, conflicts_with = "cases_dir")]
    pub out: Option<PathBuf>,
    /// The alternatives the mission starts with: `all`, or names separated by commas.
    #[arg(long, default_value = "all", value_name = "all|A,B")]
    pub alternatives: String,
    /// Start each case without this alternative and deploy it (its file and
    /// its trigger plugin, through the coordinator's deploy path) as soon as
    /// the first robot has started its plan.
    #[arg(long, value_name = "A")]
    pub hot_deploy: Option<String>,
    /// Probability that perception misses a present person or reports an
    /// absent one; a list (`0,0.05,0.1`) runs the cases at each level.
    #[arg(long, value_name = "P[,P…]", default_value = "0")]
    pub sensing_noise: String,
    /// Inject faults, seeded by `--seed`: `robot-loss=P` loses one
    /// coalition robot's host in a share P of the cases, at a random moment
    /// (the mission's `on_robot_loss` decides what follows);
    /// `coordinator-restart=P` restarts the coordinator from its journal
    /// mid-mission, the robots rejoining it. Both: `robot-loss=P,coordinator-restart=Q`.
    /// Adds the fault rows to the table and each case's faults to the CSV.
    #[arg(long, value_name = "robot-loss=P,coordinator-restart=P", value_parser = parse_faults)]
    pub faults: Option<adaptask_experiment::faults::Faults>,
    /// The per-case CSV.
    #[arg(long, default_value = "experiment.csv")]
    pub csv: PathBuf,
    /// Table 1 as a bar chart beside the paper's (SVG; like its Figure 7),
    /// with the accuracy against sensing noise when several levels run.
    #[arg(long, default_value = "experiment.svg")]
    pub chart: PathBuf,
    /// The chart as PNG (default: the `--chart` path with `.png`).
    #[arg(long)]
    pub png: Option<PathBuf>,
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

/// `all` → `None`; `A,B` → the names.
fn alternatives(text: &str) -> anyhow::Result<Option<Vec<String>>> {
    if text.trim() == "all" {
        return Ok(None);
    }
    let names: Vec<String> = text
        .split(',')
        .map(|n| n.trim().to_string())
        .filter(|n| !n.is_empty())
        .collect();
    anyhow::ensure!(
        !names.is_empty(),
        "--alternatives {text:?}: give `all` or names separated by commas"
    );
    Ok(Some(names))
}

/// `0,0.05` → the levels, each in 0..=1.
fn noise_levels(text: &str) -> anyhow::Result<Vec<f64>> {
    text.split(',')
        .map(|p| {
            let p = p.trim();
            let value: f64 = p
                .parse()
                .with_context(|| format!("--sensing-noise: `{p}` is not a number"))?;
            anyhow::ensure!(
                (0.0..=1.0).contains(&value),
                "--sensing-noise: {p} is not a probability (0 ≤ P ≤ 1)"
            );
            Ok(value)
        })
        .collect()
}

fn write(path: &Path, bytes: &[u8]) -> anyhow::Result<()> {
    std::fs::write(path, bytes).with_context(|| format!("cannot write {}", path.display()))
}

/// Runs `adaptask experiment --all-missions`: prints Table 2 (text or
/// JSON); fails when an alternative was not selected as expected or a run
/// did not complete.
fn run_all_missions(args: &Args) -> anyhow::Result<ExitCode> {
    let options = AllMissionsOptions {
        workers: args.workers,
        cache_dir: args.cache_dir.clone(),
        progress: !args.quiet && !args.json,
        decide_early: args.decide_early,
        max_sim_s: None,
    };
    let table = adaptask_experiment::run_all_missions(&args.missions_dir, &options)?;
    if args.json {
        println!(
            "{}",
            serde_json::to_string_pretty(&table).context("cannot write Table 2 as JSON")?
        );
    } else {
        print!("{}", table.render());
    }
    Ok(if table.ok() {
        ExitCode::SUCCESS
    } else {
        ExitCode::FAILURE
    })
}

/// Runs `adaptask experiment`.
pub fn run(args: Args) -> anyhow::Result<ExitCode> {
    let started = Instant::now();
    if args.all_missions {
        return run_all_missions(&args);
    }
    let Some(mission) = args.mission.clone() else {
        anyhow::bail!("name a mission folder, or pass --all-missions");
    };
    let noise = noise_levels(&args.sensing_noise)?;
    let folder = adaptask_experiment::load_folder(&mission)?;
    let plugins = match super::folder::plugins_or_report(&mission) {
        Ok(plugins) => plugins,
        Err(code) => return Ok(code),
    };
    if let Err(code) = super::folder::check_plugins_or_report(&mission, &folder, &plugins) {
        return Ok(code);
    }
    let options = ExperimentOptions {
        workers: args.workers,
        cache_dir: args.cache_dir.clone(),
        progress: !args.quiet,
        max_sim_s: None,
        alternatives: alternatives(&args.alternatives)?,
        hot_deploy: args.hot_deploy.clone(),
        sensing_noise: 0.0,
        plugins: Some(adaptask_run::PluginSet(plugins)),
        faults: args.faults.unwrap_or_default(),
        fault_seed: args.seed,
    };
    let spec = ExperimentSpec::load(&mission, &folder)?;
    let making = Instant::now();
    let temp;
    let cases = match (&args.cases_dir, &args.out) {
        (Some(dir), _) => read_scenarios(&mission, &spec, dir, args.workers)?,
        (None, out) => {
            let generated = generate_from(&folder, &spec, args.cases, args.seed, args.workers)?;
            match out {
                Some(out) => write_generated(&mission, &spec, generated, out, true)?,
                None => {
                    temp = tempfile::tempdir().context("cannot create a temporary folder")?;
                    write_generated(&mission, &spec, generated, temp.path(), false)?
                }
            }
        }
    };
    let made = making.elapsed();
    let source = match &args.cases_dir {
        Some(dir) => format!("the scenarios of {}", dir.display()),
        None => format!("{} cases of seed {}", cases.len(), args.seed),
    };
    println!("experiment: {} — {source}", mission.display());
    let sweep = sweep_cases(&mission, &folder, &spec, &cases, &options, &noise)?;
    for table in &sweep.tables {
        print!("{}", table.render());
    }
    let mut chart = Chart::new(&sweep.tables[0]);
    if sweep.tables.len() > 1 {
        print!("{}", sweep.render());
        chart = chart.with_accuracy(sweep.accuracy());
    }
    write(&args.csv, sweep.csv().as_bytes())?;
    println!("per-case results: {}", args.csv.display());
    write(&args.chart, chart.svg()?.as_bytes())?;
    let png = args
        .png
        .clone()
        .unwrap_or_else(|| args.chart.with_extension("png"));
    write(&png, &chart.png()?)?;
    println!("chart: {} and {}", args.chart.display(), png.display());
    let runs = sweep.tables.iter().map(|t| t.cases.len()).sum::<usize>();
    let sum = |f: &dyn Fn(&adaptask_experiment::Timings) -> Duration| -> f64 {
        sweep
            .tables
            .iter()
            .map(|t| f(&t.timings))
            .sum::<Duration>()
            .as_secs_f64()
    };
    println!(
        "time: cases {:.2} s ({}), loading {:.2} s and running {:.2} s (each summed over {runs} runs on {} workers), runs {:.2} s wall, {:.2} s wall in all",
        made.as_secs_f64(),
        if args.cases_dir.is_some() {
            "read"
        } else {
            "generated"
        },
        sum(&|t| t.loading),
        sum(&|t| t.running),
        sweep.tables[0].workers,
        sum(&|t| t.wall),
        started.elapsed().as_secs_f64()
    );
    // Noisy levels are measurements: only perfect sensing must succeed.
    let all_succeeded = sweep
        .tables
        .iter()
        .filter(|t| t.sensing_noise == 0.0)
        .flat_map(|t| &t.cases)
        .all(|c| c.outcome == CaseOutcome::Success);
    Ok(if all_succeeded {
        ExitCode::SUCCESS
    } else {
        ExitCode::FAILURE
    })
}

/// `--faults`' value.
fn parse_faults(text: &str) -> Result<adaptask_experiment::faults::Faults, String> {
    adaptask_experiment::faults::Faults::parse(text)
}
