//! The paper's Table 1 as one command (issue 8): seeded scenario generation,
//! the decision table that says which alternative each case expects, and the
//! experiment that runs every case through the product runtime
//! (`adaptask_run::EmbeddedRun`) on every core. See `docs/experiment.md`.
//!
//! # Layout
//!
//! - [`decision`] — [`DecisionTable`]: `<mission>/decision-table.yaml`, conditions → alternative.
//! - [`cases`] — [`CaseSpec`]: a case's scenario file, conditions and expectation; `cases.csv`.
//! - [`generate`] — [`generate()`](generate::generate), [`write_cases`]: N seeded scenario files.
//! - [`experiment`] — [`run_experiment`], [`ExperimentTable`]: the runs and Table 1.
//! - `chart` — [`ExperimentTable::svg_chart`]: Table 1 as bars (the paper's Figure 7).
//! - `error` — [`ExperimentError`].

pub mod cases;
mod chart;
pub mod decision;
mod error;
pub mod experiment;
pub mod generate;

pub use cases::{CASES_CSV, CaseSpec, read_cases_dir};
pub use decision::{Company, DecisionTable, Mobility};
pub use error::ExperimentError;
pub use experiment::{
    CaseOutcome, CaseResult, Counts, ExperimentOptions, ExperimentTable, FailureKind, PAPER,
    run_experiment,
};
pub use generate::{GeneratedCase, generate, write_cases};
