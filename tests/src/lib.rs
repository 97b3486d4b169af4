//! End-to-end tests of adaptask that cross crates, and the little they share.
//!
//! Every mission run in these tests goes through the product runtime
//! (`adaptask-run`: the coordinator, the robot hosts and the simulator over
//! the in-process bus and link); nothing here executes plans itself.
//!
//! # Layout
//!
//! - this file — paths of the repository's missions and test data, the
//!   watchdog, and [`run_scenario`].
//! - `tests/food_delivery_runtime.rs` — every food-delivery scenario, hot
//!   deployment, refused deploys, faulty triggers, determinism.

use std::path::{Path, PathBuf};

use adaptask_run::{EmbeddedRun, RunConfig, RunReport};

/// Simulation steps (dt = 0.05 s) after which a run counts as stuck: a
/// watchdog, far above the ~6,000 steps the longest food-delivery scenario needs.
pub const WATCHDOG_STEPS: u64 = 40_000;

/// The repository's root.
pub fn repo() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("..")
}

/// `missions/<name>`.
pub fn mission_dir(name: &str) -> PathBuf {
    repo().join("missions").join(name)
}

/// `tests/data/<file>`.
pub fn data(file: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("data")
        .join(file)
}

/// The run configuration of `mission`'s scenario `scenario` (a file name in its `scenarios/`).
pub fn config(mission: &str, scenario: &str) -> RunConfig {
    let dir = mission_dir(mission);
    let mut config = RunConfig::new(&dir);
    config.scenario = Some(dir.join("scenarios").join(scenario));
    config
}

/// Runs `config` to its end in one process (lock step) and returns the report.
pub fn run_scenario(config: &RunConfig) -> (RunReport, EmbeddedRun) {
    let mut run = EmbeddedRun::new(config).expect("the run sets up");
    let report = run.run(WATCHDOG_STEPS).expect("the run steps");
    (report, run)
}
