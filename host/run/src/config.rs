//! [`RunConfig`]: what to run and how.

use std::path::{Path, PathBuf};

use crate::error::RunError;
use crate::plugins::PluginSet;

/// How fast simulated time passes.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Pace {
    /// As fast as the machine allows.
    Fast,
    /// `x` times real time (1.0 = real time).
    Speed(f64),
}

/// A run of one mission in one scenario.
#[derive(Debug, Clone, PartialEq)]
pub struct RunConfig {
    /// The mission folder.
    pub mission_dir: PathBuf,
    /// The scenario file; `None`: [`default_scenario`].
    pub scenario: Option<PathBuf>,
    /// Overrides the scenario's seed.
    pub seed: Option<u64>,
    /// Alternatives the mission starts without (deployable later).
    pub without: Vec<String>,
    /// How fast simulated time passes.
    pub pace: Pace,
    /// Evaluate every trigger at an adaptable task and report each answer.
    pub explain: bool,
    /// Where compiled plugins are cached (`None`: no disk cache).
    pub cache_dir: Option<PathBuf>,
    /// Simulated seconds without a heartbeat after which a robot counts as lost.
    pub heartbeat_timeout_s: f64,
    /// Probability (0..=1) that a robot misses a person present in a room or
    /// reports an absent one (`adaptask_robot::SensingNoise`; 0: perfect sensing).
    pub sensing_noise: f64,
    /// Decide the adaptable tasks whose triggers read only the clinical
    /// record at synthesis time, before the coalition is formed, and
    /// withhold their other alternatives (`--decide-early`, see
    /// [`crate::decide_early`]).
    pub decide_early: bool,
    /// The plugins the run starts with, loaded once for many runs of one
    /// mission (`None`: the shipped plugins and the mission folder's own,
    /// loaded when the run is set up; [`crate::MissionPlugins::load`]).
    pub plugins: Option<PluginSet>,
    /// Where the coordinator journals the mission state, and whether it
    /// resumes from it (`--state DIR`, `--resume`; `None`: no journal).
    pub journal: Option<adaptask_coordinator::JournalOptions>,
}

impl RunConfig {
    /// The defaults for `mission_dir`: its default scenario, fast, no cache.
    pub fn new(mission_dir: impl Into<PathBuf>) -> Self {
        Self {
            mission_dir: mission_dir.into(),
            scenario: None,
            seed: None,
            without: Vec::new(),
            pace: Pace::Fast,
            explain: false,
            cache_dir: None,
            heartbeat_timeout_s: 10.0,
            sensing_noise: 0.0,
            decide_early: false,
            plugins: None,
            journal: None,
        }
    }

    /// The scenario file this run uses.
    pub fn scenario_path(&self) -> Result<PathBuf, RunError> {
        match &self.scenario {
            Some(path) => Ok(named_scenario(&self.mission_dir, path)),
            None => default_scenario(&self.mission_dir),
        }
    }
}

/// The scenario file `given` names: the path itself when it exists, else
/// the mission's `scenarios/<given>` or `scenarios/<given>.yaml` (so
/// `--scenario bedridden-alone` works from anywhere), else `given` as it is
/// (reading it then says that it is missing).
pub fn named_scenario(mission_dir: &Path, given: &Path) -> PathBuf {
    if given.exists() || given.components().count() != 1 {
        return given.to_path_buf();
    }
    let dir = mission_dir.join("scenarios");
    let mut with_yaml = given.as_os_str().to_owned();
    with_yaml.push(".yaml");
    [dir.join(given), dir.join(with_yaml)]
        .into_iter()
        .find(|p| p.is_file())
        .unwrap_or_else(|| given.to_path_buf())
}

/// A mission's default scenario: `scenarios/default.yaml` if there is one,
/// else the first `scenarios/*.yaml` by name.
pub fn default_scenario(mission_dir: &Path) -> Result<PathBuf, RunError> {
    let dir = mission_dir.join("scenarios");
    let preferred = dir.join("default.yaml");
    if preferred.is_file() {
        return Ok(preferred);
    }
    let files = scenario_files(&dir).map_err(|e| RunError::NoScenario {
        dir: dir.clone(),
        reason: e.to_string(),
    })?;
    files.into_iter().next().ok_or(RunError::NoScenario {
        dir,
        reason: "it holds no .yaml file; pass --scenario".into(),
    })
}

/// The scenario files (`*.yaml`) of a folder, sorted by name (the list
/// `adaptask check` checks too: [`adaptask_sim::scenario_files`]).
pub fn scenario_files(dir: &Path) -> std::io::Result<Vec<PathBuf>> {
    adaptask_sim::scenario_files(dir)
}
