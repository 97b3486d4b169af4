//! Running the cases through the product runtime (`adaptask_run::EmbeddedRun`),
//! one worker thread per core, each with the chosen alternatives, hot
//! deployment and sensing noise; one [`CaseResult`] per case.

use std::path::{Path, PathBuf};
use std::sync::Arc;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::mpsc;
use std::time::{Duration, Instant};

use adaptask_coordinator::DeployRequest;
use adaptask_plugin_host::{HostConfig, PluginHost};
use adaptask_protocol::TriggerAnswer;
use adaptask_robot::Happening;
use adaptask_run::{EmbeddedRun, RunConfig, RunReport};

use crate::cases::CaseSpec;
use crate::decision::DecisionTable;
use crate::error::ExperimentError;
use crate::hot_deploy::{DeployRecord, deploy_request, deploy_when_under_way};
use crate::table::ExperimentTable;

/// How an experiment runs.
#[derive(Debug, Clone, Default)]
pub struct ExperimentOptions {
    /// Worker threads (`None`: one per core).
    pub workers: Option<usize>,
    /// The compiled-plugin cache shared by the workers (`None`: a temporary directory).
    pub cache_dir: Option<PathBuf>,
    /// Show a progress bar on stderr.
    pub progress: bool,
    /// Simulated seconds after which a run is stopped (`None`: the mission's
    /// `time_bound_s` plus a minute, else 3600).
    pub max_sim_s: Option<f64>,
    /// The alternatives every case starts with (`None`: all of the mission's).
    pub alternatives: Option<Vec<String>>,
    /// An alternative each case starts without and gets deployed while the
    /// first robot is under way (see [`crate::hot_deploy`]).
    pub hot_deploy: Option<String>,
    /// Probability (0..=1) of each perception error about people
    /// (`adaptask_robot::SensingNoise`); 0: perfect sensing.
    pub sensing_noise: f64,
}

/// Why a run did not succeed.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FailureKind {
    /// A robot found no path to its goal.
    NoPath,
    /// A robot was blocked for 30 s.
    Blocked,
    /// The mission's time bound (or the watchdog) ran out.
    TimeBound,
    /// A plugin erred, trapped or ran out of fuel.
    PluginError,
    /// No trigger held and there is no default.
    NoAlternative,
    /// The mission completed with another alternative than expected.
    WrongAlternative,
    /// The coordinator refused the hot deployment.
    DeployRefused,
    /// Anything else.
    Other,
}

impl FailureKind {
    /// The CSV spelling.
    pub fn as_str(self) -> &'static str {
        match self {
            Self::NoPath => "no path",
            Self::Blocked => "blocked",
            Self::TimeBound => "time bound",
            Self::PluginError => "plugin error",
            Self::NoAlternative => "no applicable alternative",
            Self::WrongAlternative => "wrong alternative",
            Self::DeployRefused => "deploy refused",
            Self::Other => "other",
        }
    }

    /// Classifies a run's failure text.
    pub fn classify(failure: &str) -> Self {
        let f = failure.to_ascii_lowercase();
        if f.contains("no applicable alternative") {
            Self::NoAlternative
        } else if f.contains("no-path") || f.contains("no path") {
            Self::NoPath
        } else if f.contains("blocked") {
            Self::Blocked
        } else if f.contains("time bound") || f.contains("watchdog") || f.contains("no outcome") {
            Self::TimeBound
        } else if f.contains("plugin") || f.contains("trap") || f.contains("fuel") {
            Self::PluginError
        } else {
            Self::Other
        }
    }
}

/// How one case ended.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum CaseOutcome {
    /// Completed with the expected alternative.
    Success,
    /// Completed with another alternative (an adaptation failure).
    WrongAlternative,
    /// Completed, but the hot deployment was refused or never made.
    CompletedWithoutDeploy,
    /// Failed before the adaptable task was decided.
    FailedBefore,
    /// Failed after it was decided.
    FailedAfter,
}

impl CaseOutcome {
    /// The CSV spelling.
    pub fn as_str(self) -> &'static str {
        match self {
            Self::Success => "completed",
            Self::WrongAlternative => "completed, wrong alternative",
            Self::CompletedWithoutDeploy => "completed without the hot deployment",
            Self::FailedBefore => "failed before the adaptation",
            Self::FailedAfter => "failed after the adaptation",
        }
    }
}

/// One case's result.
#[derive(Debug, Clone, PartialEq)]
pub struct CaseResult {
    /// The case.
    pub case: CaseSpec,
    /// Whether the adaptable task was decided (a `Chose` happening exists).
    pub decided: bool,
    /// The alternative chosen, if one was.
    pub selected: Option<String>,
    /// Every trigger's answer and its reason, in selection order.
    pub answers: Vec<TriggerAnswer>,
    /// Whether the mission completed.
    pub completed: bool,
    /// How the case ended.
    pub outcome: CaseOutcome,
    /// The run's failure text, if it failed.
    pub failure: Option<String>,
    /// The failure's class, if it did not succeed.
    pub failure_kind: Option<FailureKind>,
    /// The hot deployment, if one was asked for and the run got that far.
    pub deploy: Option<DeployRecord>,
    /// Simulated seconds.
    pub sim_time_s: f64,
    /// Wall time of the run.
    pub wall: Duration,
}

impl CaseResult {
    /// Whether the selection was right (`None`: nothing was selected).
    pub fn correct_selection(&self) -> Option<bool> {
        if !self.decided {
            return None;
        }
        Some(self.selected.as_deref() == self.case.expected_alternative())
    }
}

/// What every case of one experiment shares.
struct Setup {
    /// The decision table, for the conditions at the moment of the decision.
    table: DecisionTable,
    /// The alternatives the mission has at the decision (loaded or hot-deployed).
    available: Vec<String>,
    /// Alternatives removed from the mission as loaded.
    without: Vec<String>,
    /// The hot deployment, if any.
    deploy: Option<DeployRequest>,
    /// The sensing noise.
    sensing_noise: f64,
    /// Steps after which a run is stopped.
    watchdog: u64,
}

/// The mission's alternatives, high priority first.
fn by_priority(folder: &adaptask_mission::MissionFolder) -> Vec<String> {
    let mut alternatives: Vec<_> = folder
        .alternatives
        .iter()
        .map(|a| (std::cmp::Reverse(a.priority), a.name.clone()))
        .collect();
    alternatives.sort();
    alternatives.into_iter().map(|(_, n)| n).collect()
}

/// The alternatives the cases start with, checked against the mission's.
fn loaded_alternatives(all: &[String], options: &ExperimentOptions) -> Result<Vec<String>, String> {
    let check = |flag: &str, name: &str| {
        if all.iter().any(|a| a == name) {
            Ok(())
        } else {
            Err(format!(
                "{flag} {name}: the mission has no alternative `{name}` (it has: {})",
                all.join(", ")
            ))
        }
    };
    let mut loaded = match &options.alternatives {
        None => all.to_vec(),
        Some(names) if names.is_empty() => {
            return Err("--alternatives: name at least one alternative, or `all`".into());
        }
        Some(names) => {
            for name in names {
                check("--alternatives", name)?;
            }
            all.iter().filter(|a| names.contains(a)).cloned().collect()
        }
    };
    if let Some(hot) = &options.hot_deploy {
        check("--hot-deploy", hot)?;
        loaded.retain(|a| a != hot);
    }
    Ok(loaded)
}

/// Runs every case of `cases` through the runtime and tabulates them.
pub fn run_experiment(
    mission_dir: &Path,
    cases: &[CaseSpec],
    options: &ExperimentOptions,
) -> Result<ExperimentTable, ExperimentError> {
    let started = Instant::now();
    let mission = |reason: String| ExperimentError::Mission {
        dir: mission_dir.to_path_buf(),
        reason,
    };
    let folder = adaptask_mission::load(mission_dir).map_err(|e| mission(e.to_string()))?;
    let alternatives = by_priority(&folder);
    let loaded = loaded_alternatives(&alternatives, options).map_err(mission)?;
    adaptask_robot::SensingNoise::new(options.sensing_noise, 0)
        .map_err(|e| mission(format!("--sensing-noise: {e}")))?;
    let deploy = match &options.hot_deploy {
        Some(name) => Some(deploy_request(mission_dir, &folder, name)?),
        None => None,
    };
    // The expected alternative among those the mission has at the decision.
    let table = DecisionTable::load(mission_dir)?;
    let at_decision = |name: &str| {
        loaded.iter().any(|a| a == name) || options.hot_deploy.as_deref() == Some(name)
    };
    let cases: Vec<CaseSpec> = cases
        .iter()
        .map(|c| {
            let mut c = c.clone();
            c.expected = table
                .expect_among(c.mobility, c.company, &at_decision)
                .unwrap_or_default()
                .to_string();
            c
        })
        .collect();
    let cases = &cases[..];
    let max_sim_s = options
        .max_sim_s
        .or(folder.mission.limits.time_bound_s.map(|t| t + 60.0))
        .unwrap_or(3600.0);
    let setup = Setup {
        available: loaded
            .iter()
            .cloned()
            .chain(options.hot_deploy.clone())
            .collect(),
        table: table.clone(),
        without: alternatives
            .iter()
            .filter(|a| !loaded.contains(a))
            .cloned()
            .collect(),
        deploy,
        sensing_noise: options.sensing_noise,
        watchdog: (max_sim_s / adaptask_sim::DEFAULT_DT).ceil() as u64,
    };
    let (cache_dir, _temp) = crate::workers::cache_dir(options.cache_dir.as_ref())?;
    let workers = crate::workers::count(options.workers, cases.len());
    // Compile every plugin once into the shared cache before the workers start.
    PluginHost::new(HostConfig {
        cache_dir: Some(cache_dir.clone()),
        ..HostConfig::default()
    })
    .map_err(|e| mission(format!("cannot start the plugin host: {e}")))?;
    let bar = if options.progress {
        let bar = indicatif::ProgressBar::new(cases.len() as u64);
        if let Ok(style) = indicatif::ProgressStyle::with_template(
            "{bar:40} {pos}/{len} cases, {elapsed} elapsed, ETA {eta} {msg}",
        ) {
            bar.set_style(style);
        }
        bar
    } else {
        indicatif::ProgressBar::hidden()
    };
    let next = AtomicUsize::new(0);
    let (tx, rx) = mpsc::channel::<(usize, Result<CaseResult, ExperimentError>)>();
    let mut results: Vec<Option<CaseResult>> = vec![None; cases.len()];
    let mut first_error = None;
    std::thread::scope(|scope| {
        for _ in 0..workers {
            let tx = tx.clone();
            let (next, cache_dir, setup) = (&next, &cache_dir, &setup);
            scope.spawn(move || {
                let host = PluginHost::new(HostConfig {
                    cache_dir: Some(cache_dir.clone()),
                    ..HostConfig::default()
                })
                .map(Arc::new);
                loop {
                    let i = next.fetch_add(1, Ordering::Relaxed);
                    let Some(case) = cases.get(i) else { break };
                    let result = match &host {
                        Ok(host) => run_case(mission_dir, case, cache_dir, host.clone(), setup),
                        Err(e) => Err(ExperimentError::Run {
                            case: case.name.clone(),
                            reason: format!("cannot start the plugin host: {e}"),
                        }),
                    };
                    if tx.send((i, result)).is_err() {
                        break;
                    }
                }
            });
        }
        drop(tx);
        let mut failed = 0;
        for (i, result) in rx {
            match result {
                Ok(r) => {
                    if r.outcome != CaseOutcome::Success {
                        failed += 1;
                        bar.set_message(format!("({failed} not successful)"));
                    }
                    results[i] = Some(r);
                }
                Err(e) => {
                    first_error.get_or_insert(e);
                }
            }
            bar.inc(1);
        }
    });
    bar.finish_and_clear();
    if let Some(e) = first_error {
        return Err(e);
    }
    Ok(ExperimentTable {
        cases: results.into_iter().flatten().collect(),
        alternatives,
        loaded,
        hot_deploy: options.hot_deploy.clone(),
        sensing_noise: options.sensing_noise,
        wall: started.elapsed(),
        workers,
    })
}

fn run_case(
    mission_dir: &Path,
    case: &CaseSpec,
    cache_dir: &Path,
    host: Arc<PluginHost>,
    setup: &Setup,
) -> Result<CaseResult, ExperimentError> {
    let mut config = RunConfig::new(mission_dir);
    config.scenario = Some(case.path.clone());
    config.cache_dir = Some(cache_dir.to_path_buf());
    config.without = setup.without.clone();
    config.sensing_noise = setup.sensing_noise;
    // Every trigger is evaluated, so the CSV shows when several hold.
    config.explain = true;
    let error = |e: adaptask_run::RunError| ExperimentError::Run {
        case: case.name.clone(),
        reason: e.to_string(),
    };
    let mut run = EmbeddedRun::with_host(&config, Some(host)).map_err(error)?;
    let deploy = match &setup.deploy {
        Some(request) => deploy_when_under_way(&mut run, request, setup.watchdog).map_err(error)?,
        None => None,
    };
    // Step as `run` does, looking at the world when the adaptable task's
    // robot reports that it is deciding: the conditions that count are
    // those of that moment (people may have come or gone).
    let mut in_room = None;
    while run.outcome().is_none() && run.steps() < setup.watchdog {
        run.step().map_err(error)?;
        if in_room.is_none() && run.coordinator().decision(&setup.table.task).0 {
            let state = run.world().state();
            in_room = adaptask_sim::perception::humans_in_room(
                &state,
                run.world().map(),
                &setup.table.room,
            )
            .ok();
        }
    }
    let report = run.run(setup.watchdog).map_err(error)?;
    let case = match &in_room {
        Some(people) => case.at_decision(&setup.table, people, &|n| {
            setup.available.iter().any(|a| a == n)
        }),
        None => case.clone(),
    };
    let mut result = tabulate(&case, &report);
    if setup.deploy.is_some() {
        with_deploy(&mut result, deploy);
    }
    Ok(result)
}

/// Records a case's hot deployment: a refused one is the case's failure
/// reason (a run that ended before the deploy moment keeps its own).
fn with_deploy(result: &mut CaseResult, deploy: Option<DeployRecord>) {
    if deploy.as_ref().is_some_and(|d| !d.accepted) {
        result.failure_kind = Some(FailureKind::DeployRefused);
        if result.outcome == CaseOutcome::Success {
            result.outcome = CaseOutcome::CompletedWithoutDeploy;
        }
    }
    result.deploy = deploy;
}

/// One case's row from its run report.
pub fn tabulate(case: &CaseSpec, report: &RunReport) -> CaseResult {
    let chose = report.happenings.values().flatten().find_map(|h| match h {
        Happening::Chose {
            answers,
            alternative,
            ..
        } => Some((answers, alternative)),
        _ => None,
    });
    let decided = chose.is_some();
    let selected = chose.and_then(|(_, a)| a.clone());
    let answers = chose
        .map(|(answers, _)| answers.clone())
        .unwrap_or_default();
    let right = selected.as_deref() == case.expected_alternative();
    let (outcome, failure_kind) = match (report.completed, decided) {
        (true, _) if right => (CaseOutcome::Success, None),
        (true, _) => (
            CaseOutcome::WrongAlternative,
            Some(FailureKind::WrongAlternative),
        ),
        (false, d) => {
            let kind = report
                .failure
                .as_deref()
                .map_or(FailureKind::Other, FailureKind::classify);
            // A wrong choice is the first thing that went wrong: what failed
            // after it (e.g. a patient who cannot take the tray, so the time
            // bound ran out) stays in the failure text.
            let kind = if d && !right && kind != FailureKind::NoAlternative {
                FailureKind::WrongAlternative
            } else {
                kind
            };
            let outcome = if d {
                CaseOutcome::FailedAfter
            } else {
                CaseOutcome::FailedBefore
            };
            (outcome, Some(kind))
        }
    };
    // A run stopped by the clock says which tasks were still under way.
    let report_failure = match (&report.failure, failure_kind) {
        (Some(text), Some(FailureKind::TimeBound)) => {
            let stuck = unfinished(report);
            Some(if stuck.is_empty() {
                text.clone()
            } else {
                format!("{text}; under way: {stuck}")
            })
        }
        (text, _) => text.clone(),
    };
    // A wrong choice says what was chosen and expected, then what followed.
    let failure = if decided && !right {
        let choice = format!(
            "selected {}, expected {}",
            selected.as_deref().unwrap_or("none"),
            case.expected_alternative().unwrap_or("none")
        );
        Some(match &report_failure {
            Some(then) => format!("{choice}; then {then}"),
            None => choice,
        })
    } else {
        report_failure
    };
    CaseResult {
        case: case.clone(),
        decided,
        selected,
        answers,
        completed: report.completed,
        outcome,
        failure,
        failure_kind,
        deploy: None,
        sim_time_s: report.sim_time_s,
        wall: report.wall,
    }
}

/// Each robot's task started and not finished, with when it started
/// (`turtlebot1 wait_load since 76.20 s, …`).
fn unfinished(report: &RunReport) -> String {
    let dt = report.sim_time_s / report.steps.max(1) as f64;
    let mut out = Vec::new();
    for (robot, happenings) in &report.happenings {
        let mut open: Option<(&str, u64)> = None;
        for h in happenings {
            match h {
                Happening::Started { step, task, .. } => open = Some((task, *step)),
                Happening::Finished { task, .. } if open.is_some_and(|(t, _)| t == task) => {
                    open = None;
                }
                _ => {}
            }
        }
        if let Some((task, step)) = open {
            out.push(format!("{robot} {task} since {:.2} s", step as f64 * dt));
        }
    }
    out.join(", ")
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::decision::{Company, Mobility};

    fn completed_case() -> CaseResult {
        CaseResult {
            case: CaseSpec {
                name: "case-001.yaml".into(),
                path: PathBuf::new(),
                mobility: Mobility::Bedridden,
                posture: adaptask_sim_ipc::HumanPosture::InBed,
                companions: "none".into(),
                company: Company::Alone,
                expected: "assistant_places_meal".into(),
            },
            decided: true,
            selected: Some("assistant_places_meal".into()),
            answers: Vec::new(),
            completed: true,
            outcome: CaseOutcome::Success,
            failure: None,
            failure_kind: None,
            deploy: None,
            sim_time_s: 100.0,
            wall: Duration::ZERO,
        }
    }

    #[test]
    fn a_refused_deploy_is_the_failure_reason_and_an_accepted_one_changes_nothing() {
        let mut refused = completed_case();
        with_deploy(
            &mut refused,
            Some(DeployRecord {
                at_s: 0.1,
                accepted: false,
                refusal: Some("the task has already been decided".into()),
            }),
        );
        assert_eq!(refused.outcome, CaseOutcome::CompletedWithoutDeploy);
        assert_eq!(refused.failure_kind, Some(FailureKind::DeployRefused));
        let mut accepted = completed_case();
        let record = DeployRecord {
            at_s: 0.1,
            accepted: true,
            refusal: None,
        };
        with_deploy(&mut accepted, Some(record.clone()));
        assert_eq!(accepted.outcome, CaseOutcome::Success);
        assert_eq!(accepted.failure_kind, None);
        assert_eq!(accepted.deploy, Some(record));
    }

    #[test]
    fn failure_texts_are_classified() {
        let cases = [
            (
                "robot `turtlebot2`: task `navigate_to_room` failed (navigation: failed-no-path)",
                FailureKind::NoPath,
            ),
            (
                "robot `turtlebot1`: task `return_home` failed (navigation: failed-blocked)",
                FailureKind::Blocked,
            ),
            (
                "time bound of 1800 s exceeded (a robot reported step 36001, 1800.05 s)",
                FailureKind::TimeBound,
            ),
            (
                "the watchdog stopped the run after 37200 steps",
                FailureKind::TimeBound,
            ),
            (
                "robot `turtlebot1`: no applicable alternative for `deliver_meal`",
                FailureKind::NoAlternative,
            ),
            (
                "robot `turtlebot2`: plugin `skill-pick-place` trapped",
                FailureKind::PluginError,
            ),
            ("robot `turtlebot1` lost", FailureKind::Other),
        ];
        for (text, kind) in cases {
            assert_eq!(FailureKind::classify(text), kind, "{text}");
        }
    }
}
