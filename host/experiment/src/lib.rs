//! The paper's Table 1 as one command (issue 8), and its Table 2 (issue 10): seeded scenario generation,
//! the decision table that says which alternative each case expects, and the
//! experiment that runs every case through the product runtime
//! (`adaptask_run::EmbeddedRun`) on every core. See `docs/experiment.md`.
//!
//! # Layout
//!
//! - [`decision`] — [`DecisionTable`]: `<mission>/decision-table.yaml`, conditions → alternative.
//! - [`cases`] — [`CaseSpec`]: a case's scenario file, conditions and expectation; `cases.csv`.
//! - [`generate`] — [`generate()`](generate::generate), [`write_cases`]: N seeded scenario files.
//! - [`experiment`] — [`run_experiment`], [`CaseResult`]: the runs.
//! - [`hot_deploy`] — `--hot-deploy`: the deploy request and its moment.
//! - [`table`] — [`ExperimentTable`]: Table 1, the lines beyond the paper, the CSV.
//! - [`sweep`] — [`run_noise_sweep`]: the cases at several sensing-noise levels.
//! - [`chart`] — [`Chart`]: Table 1 as bars (the paper's Figure 7) and the
//!   selection accuracy against sensing noise, as SVG and PNG.
//! - [`all_missions`] — [`run_all_missions`]: the paper's Table 2, every
//!   mission folder's scenarios through the runtime (`--all-missions`,
//!   `--decide-early`).
//! - [`expect`] — a scenario's `expect: { <task>: <alternative> | none }`.
//! - [`table_2`] — [`Table2`]: the rows, their checks, the text.
//! - `workers` — the plugin cache directory and the worker count both tables use.
//! - `error` — [`ExperimentError`].

pub mod all_missions;
pub mod cases;
pub mod chart;
pub mod decision;
mod error;
pub mod expect;
pub mod experiment;
pub mod generate;
pub mod hot_deploy;
pub mod sweep;
pub mod table;
pub mod table_2;
mod workers;

pub use all_missions::{AllMissionsOptions, mission_folders, run_all_missions};
pub use cases::{CASES_CSV, CaseSpec, read_cases_dir};
pub use chart::{AccuracyPoint, Chart};
pub use decision::{Company, DecisionTable, Mobility};
pub use error::ExperimentError;
pub use expect::Expected;
pub use experiment::{
    CaseOutcome, CaseResult, ExperimentOptions, FailureKind, run_experiment, tabulate,
};
pub use generate::{GeneratedCase, generate, write_cases};
pub use hot_deploy::DeployRecord;
pub use sweep::{NoiseSweep, run_noise_sweep};
pub use table::{Counts, DeployCounts, ExperimentTable, PAPER, PriorityCounts};
pub use table_2::{AltRow, Check, EarlyCheck, MissionRow, SelectionTime, Table2, TaskRow};
