//! The paper's Table 1 as one command for any mission (issues 8 and 15),
//! and its Table 2 (issue 10): a mission's `experiment.yaml` says what
//! varies from case to case and which alternative each case expects;
//! seeded cases are generated from it, run through the product runtime
//! (`adaptask_run::EmbeddedRun`) on every core and tabulated. See
//! `docs/experiment.md`.
//!
//! # Layout
//!
//! - [`spec`] — [`ExperimentSpec`]: `<mission>/experiment.yaml`, read with
//!   located errors and checked against the mission folder; its rules.
//! - [`observe`] — [`View`]: what the observations read, at a decision or before a run.
//! - [`cases`] — [`CaseSpec`]: a case's scenario file, observations and expectations; `cases.csv`.
//! - [`generate`] — [`generate()`](generate::generate), [`write_cases`]: N seeded cases, in memory, on every core.
//! - `render` — a generated case as scenario-file text.
//! - [`experiment`] — [`run_experiment`], [`CaseResult`]: the runs.
//! - [`faults`] — [`Faults`](faults::Faults): `--faults robot-loss=P,coordinator-restart=Q`, a robot's host lost or the coordinator restarted at a seeded moment.
//! - [`hot_deploy`] — `--hot-deploy`: the deploy request and its moment.
//! - [`table`] — [`ExperimentTable`]: Table 1, the lines beyond the paper, the CSV, the time split.
//! - [`sweep`] — [`run_noise_sweep`]: the cases at several sensing-noise levels.
//! - [`chart`] — [`Chart`]: Table 1 as bars (the paper's Figure 7) and the
//!   selection accuracy against sensing noise, as SVG and PNG.
//! - [`all_missions`] — [`run_all_missions`]: the paper's Table 2, every
//!   mission folder's scenarios through the runtime (`--all-missions`,
//!   `--decide-early`).
//! - [`expect`] — a scenario's `expect: { <task>: <alternative> | none }`.
//! - [`table_2`] — [`Table2`]: the rows, their checks, the text.
//! - `workers` — the plugin cache directory, the worker count, jobs on every core.
//! - `error` — [`ExperimentError`].

pub mod all_missions;
pub mod cases;
pub mod chart;
mod error;
pub mod expect;
pub mod experiment;
pub mod faults;
pub mod generate;
pub mod hot_deploy;
pub mod observe;
mod render;
pub mod spec;
pub mod sweep;
pub mod table;
pub mod table_2;
mod workers;

use std::path::Path;

pub use all_missions::{AllMissionsOptions, mission_folders, run_all_missions};
pub use cases::{CASES_CSV, CaseSpec, read_cases_dir, read_scenarios};
pub use chart::{AccuracyPoint, Chart};
pub use error::ExperimentError;
pub use expect::Expected;
pub use experiment::{
    CaseOutcome, CaseResult, DecisionResult, ExperimentOptions, FailureKind, run_cases,
    run_experiment, tabulate,
};
pub use generate::{
    GeneratedCase, Generator, generate, generate_from, write_cases, write_generated,
};
pub use hot_deploy::DeployRecord;
pub use observe::View;
pub use spec::{EXPERIMENT_FILE, ExperimentSpec};
pub use sweep::{NoiseSweep, run_noise_sweep, sweep_cases};
pub use table::{Counts, DeployCounts, ExperimentTable, PriorityCounts, Timings};
pub use table_2::{AltRow, Check, EarlyCheck, MissionRow, SelectionTime, Table2, TaskRow};

/// The mission folder at `dir`, loaded as a run loads it
/// (`adaptask_run::load_mission`: the folder and its plugins checked).
pub fn load_folder(dir: &Path) -> Result<adaptask_mission::MissionFolder, ExperimentError> {
    adaptask_run::load_mission(&adaptask_run::RunConfig::new(dir)).map_err(|e| {
        ExperimentError::Mission {
            dir: dir.to_path_buf(),
            reason: e.to_string(),
        }
    })
}
