//! Setting up and driving a run of a mission: the coordinator, one robot host
//! per robot of the scenario and the simulator, over the in-process bus and
//! simulation link (one process, lock step, deterministic).
//!
//! # Layout
//!
//! - [`config`] — [`RunConfig`], [`Pace`], the default scenario.
//! - `error` — [`RunError`].
//! - `plugins` — [`MissionPlugins`]: the plugins a run starts with, shipped
//!   and the mission folder's own (`<mission>/plugins/`), checked against
//!   the worlds their uses demand.
//! - [`decide_early`] — `--decide-early`: which adaptable tasks need only the
//!   clinical record ([`classify`]), deciding those at synthesis time.
//! - `knowledge` — the clinical records every robot is sent.
//! - `embedded` — [`EmbeddedRun`]: everything in this process, in lock step.
//! - `observe` — [`StepObserver`]: watching an embedded run step by step (recorders).
//! - `report` — [`RunReport`]: how a run ended, what happened.
//! - [`watch`] — [`watch::FolderWatch`]: `run --watch`, deploys from the mission folder.
//! - [`log_clock`] — the simulated time the live log is stamped with.
//! - [`processes`] — [`ProcessRun`]: the simulator and each robot as OS
//!   processes over iceoryx2, the coordinator here; the two child mains.
//! - [`distributed`] — over Zenoh: the coordinator, simulator and robot
//!   services, each able to run on a host of its own, and `run --zenoh`.

pub mod config;
pub mod decide_early;
pub mod distributed;
mod embedded;
mod error;
mod knowledge;
pub mod log_clock;
mod observe;
mod plugins;
pub mod processes;
mod report;
pub mod watch;

pub use config::{Pace, RunConfig, default_scenario, named_scenario, scenario_files};
pub use decide_early::{EarlyChoice, EarlyDecision, TaskNeeds, classify};
pub use distributed::{ZenohRun, ZenohRunConfig};
pub use embedded::{
    EmbeddedRun, build_world, load_mission, load_mission_with, robot_config, scenario_robots,
    start_coordinator,
};
pub use error::RunError;
pub use knowledge::clinical_records;
pub use observe::StepObserver;
pub use plugins::{MissionPlugins, PluginSet, run_plugins};
pub use processes::{ProcessReport, ProcessRun, ProcessesConfig};
pub use report::RunReport;
