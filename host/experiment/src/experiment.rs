//! Running the cases through the product runtime (`adaptask_run::EmbeddedRun`),
//! one worker thread per core, each with the chosen alternatives, hot
//! deployment and sensing noise; one [`CaseResult`] per case.

use std::path::{Path, PathBuf};
use std::sync::Arc;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::mpsc;
use std::time::{Duration, Instant};

use adaptask_coordinator::DeployRequest;
use adaptask_mission::map::Map;
use adaptask_plugin_host::{HostConfig, PluginHost};
use adaptask_protocol::TriggerAnswer;
use adaptask_robot::Happening;
use adaptask_run::{EmbeddedRun, RunConfig, RunReport};

use crate::cases::CaseSpec;
use crate::error::ExperimentError;
use crate::faults::{FaultPlan, FaultRecord, Faults, Injector};
use crate::hot_deploy::{DeployRecord, deploy_request, deploy_when_under_way};
use crate::observe::View;
use crate::spec::ExperimentSpec;
use crate::table::{ExperimentTable, Timings};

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
    /// The plugins of every case (`None`: the shipped ones and the mission
    /// folder's, loaded once, building stale projects quietly).
    pub plugins: Option<adaptask_run::PluginSet>,
    /// The faults injected (`--faults`; none by default).
    pub faults: Faults,
    /// The seed of the faults' moments and robots (the experiment's `--seed`).
    pub fault_seed: u64,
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
    /// Completed with the expected alternatives.
    Success,
    /// Completed with another alternative (an adaptation failure).
    WrongAlternative,
    /// Completed, but the hot deployment was refused or never made.
    CompletedWithoutDeploy,
    /// Failed before an adaptable task was decided.
    FailedBefore,
    /// Failed after one was decided.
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

/// What one decision of a case did.
#[derive(Debug, Clone, PartialEq)]
pub struct DecisionResult {
    /// The adaptable task.
    pub task: String,
    /// Whether it was decided (a `Chose` happening exists).
    pub decided: bool,
    /// The alternative chosen, if one was.
    pub selected: Option<String>,
    /// Every trigger's answer and its reason, in selection order.
    pub answers: Vec<TriggerAnswer>,
}

/// One case's result.
#[derive(Debug, Clone, PartialEq)]
pub struct CaseResult {
    /// The case, with its observations and expectations at the moment of
    /// its decisions.
    pub case: CaseSpec,
    /// Each decision of the experiment, in its order.
    pub decisions: Vec<DecisionResult>,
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
    /// The faults planned for the case (`--faults`), and what became of each.
    pub faults: Vec<FaultRecord>,
    /// Simulated seconds.
    pub sim_time_s: f64,
    /// Wall time of the run's steps.
    pub wall: Duration,
    /// Wall time of setting the run up (mission, scenario, world, robots).
    pub setup: Duration,
}

impl CaseResult {
    /// Whether any adaptable task was decided.
    pub fn decided(&self) -> bool {
        self.decisions.iter().any(|d| d.decided)
    }

    /// The alternative the first decision selected.
    pub fn selected(&self) -> Option<&str> {
        self.decisions.first().and_then(|d| d.selected.as_deref())
    }

    /// Whether every decision taken selected its expected alternative
    /// (`None`: nothing was decided).
    pub fn correct_selection(&self) -> Option<bool> {
        if !self.decided() {
            return None;
        }
        Some(
            self.decisions
                .iter()
                .enumerate()
                .filter(|(_, d)| d.decided)
                .all(|(i, d)| d.selected.as_deref() == self.case.expected_alternative(i)),
        )
    }
}

/// What every case of one experiment shares.
struct Setup<'a> {
    /// The experiment: its decisions and observations.
    spec: &'a ExperimentSpec,
    /// The map, for the observations.
    map: &'a Map,
    /// The alternatives the mission has at the decision (loaded or hot-deployed).
    available: Vec<String>,
    /// Alternatives removed from the mission as loaded.
    without: Vec<String>,
    /// The hot deployment, if any.
    deploy: Option<DeployRequest>,
    /// The plugins of every case.
    plugins: adaptask_run::PluginSet,
    /// The sensing noise.
    sensing_noise: f64,
    /// Steps after which a run is stopped.
    watchdog: u64,
    /// The faults injected, and their seed.
    faults: Faults,
    fault_seed: u64,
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
    let folder = crate::load_folder(mission_dir)?;
    let spec = ExperimentSpec::load(mission_dir, &folder)?;
    run_cases(mission_dir, &folder, &spec, cases, options)
}

/// [`run_experiment`] for a loaded folder and experiment.
pub fn run_cases(
    mission_dir: &Path,
    folder: &adaptask_mission::MissionFolder,
    spec: &ExperimentSpec,
    cases: &[CaseSpec],
    options: &ExperimentOptions,
) -> Result<ExperimentTable, ExperimentError> {
    let started = Instant::now();
    let mission = |reason: String| ExperimentError::Mission {
        dir: mission_dir.to_path_buf(),
        reason,
    };
    let alternatives = by_priority(folder);
    let loaded = loaded_alternatives(&alternatives, options).map_err(mission)?;
    adaptask_robot::SensingNoise::new(options.sensing_noise, 0)
        .map_err(|e| mission(format!("--sensing-noise: {e}")))?;
    let plugins = match &options.plugins {
        Some(plugins) => plugins.clone(),
        None => adaptask_run::MissionPlugins::load(
            mission_dir,
            adaptask_plugin_sdk::BuildOptions {
                quiet: true,
                ..Default::default()
            },
            &mut |_| {},
        )
        .map(|p| adaptask_run::PluginSet(Arc::new(p)))
        .map_err(|errors| mission(format!("its plugins do not load:\n{errors}")))?,
    };
    let deploy = match &options.hot_deploy {
        Some(name) => Some(deploy_request(folder, &plugins.0, name).map_err(mission)?),
        None => None,
    };
    // The expected alternatives among those the mission has at the decision.
    let at_decision = |name: &str| {
        loaded.iter().any(|a| a == name) || options.hot_deploy.as_deref() == Some(name)
    };
    let cases: Vec<CaseSpec> = cases
        .iter()
        .map(|c| c.at_decisions(spec, &[], &at_decision))
        .collect();
    let cases = &cases[..];
    let max_sim_s = options
        .max_sim_s
        .or(folder.mission.limits.time_bound_s.map(|t| t + 60.0))
        .unwrap_or(3600.0);
    let setup = Setup {
        spec,
        map: &folder.map,
        available: loaded
            .iter()
            .cloned()
            .chain(options.hot_deploy.clone())
            .collect(),
        without: alternatives
            .iter()
            .filter(|a| !loaded.contains(a))
            .cloned()
            .collect(),
        deploy,
        plugins,
        sensing_noise: options.sensing_noise,
        watchdog: (max_sim_s / adaptask_sim::DEFAULT_DT).ceil() as u64,
        faults: options.faults,
        fault_seed: options.fault_seed,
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
                    let faults = setup.faults.plan(setup.fault_seed, i);
                    let result = match &host {
                        Ok(host) => {
                            run_case(mission_dir, case, cache_dir, host.clone(), setup, faults)
                        }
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
    let cases: Vec<CaseResult> = results.into_iter().flatten().collect();
    let timings = Timings {
        loading: cases.iter().map(|c| c.setup).sum(),
        running: cases.iter().map(|c| c.wall).sum(),
        wall: started.elapsed(),
    };
    Ok(ExperimentTable {
        cases,
        tasks: spec.decisions.iter().map(|d| d.task.clone()).collect(),
        observations: spec.observations.iter().map(|o| o.name.clone()).collect(),
        alternatives,
        loaded,
        hot_deploy: options.hot_deploy.clone(),
        sensing_noise: options.sensing_noise,
        paper: spec.paper.clone(),
        wall: started.elapsed(),
        workers,
        timings,
        faults: options.faults,
    })
}

fn run_case(
    mission_dir: &Path,
    case: &CaseSpec,
    cache_dir: &Path,
    host: Arc<PluginHost>,
    setup: &Setup<'_>,
    faults: Vec<FaultPlan>,
) -> Result<CaseResult, ExperimentError> {
    let loading = Instant::now();
    let mut config = RunConfig::new(mission_dir);
    config.scenario = Some(case.path.clone());
    config.cache_dir = Some(cache_dir.to_path_buf());
    config.plugins = Some(setup.plugins.clone());
    config.without = setup.without.clone();
    config.sensing_noise = setup.sensing_noise;
    // Every trigger is evaluated, so the CSV shows when several hold.
    config.explain = true;
    let error = |e: adaptask_run::RunError| ExperimentError::Run {
        case: case.name.clone(),
        reason: e.to_string(),
    };
    // A coordinator restarted in the case resumes from a journal of its own.
    let state = match faults.iter().any(FaultPlan::needs_journal) {
        true => Some(tempfile::tempdir().map_err(|e| ExperimentError::Run {
            case: case.name.clone(),
            reason: format!("cannot create the journal's directory: {e}"),
        })?),
        false => None,
    };
    config.journal = state
        .as_ref()
        .map(|dir| adaptask_coordinator::JournalOptions {
            dir: Some(dir.path().to_path_buf()),
            ..Default::default()
        });
    let mut run = EmbeddedRun::with_host(&config, Some(host)).map_err(error)?;
    let setup_time = loading.elapsed();
    let deploy = match &setup.deploy {
        Some(request) => deploy_when_under_way(&mut run, request, setup.watchdog).map_err(error)?,
        None => None,
    };
    // Step as `run` does, looking at the world when an adaptable task's
    // robot reports that it is deciding: the observations that count are
    // those of that moment (people may have come or gone).
    let decisions = &setup.spec.decisions;
    let mut moments: Vec<Option<Vec<String>>> = vec![None; decisions.len()];
    let mut injectors: Vec<Injector> = faults.into_iter().map(Injector::new).collect();
    while run.outcome().is_none() && run.steps() < setup.watchdog {
        run.step().map_err(error)?;
        if moments.iter().any(Option::is_none) {
            observe(&mut run, setup, &mut moments);
        }
        for injector in &mut injectors {
            injector.step(&mut run).map_err(error)?;
        }
    }
    let report = run.run(setup.watchdog).map_err(error)?;
    let case = case.at_decisions(setup.spec, &moments, &|n| {
        setup.available.iter().any(|a| a == n)
    });
    let tasks: Vec<&str> = decisions.iter().map(|d| d.task.as_str()).collect();
    let mut result = tabulate(&case, &tasks, &report);
    result.setup = setup_time;
    if setup.deploy.is_some() {
        with_deploy(&mut result, deploy);
    }
    result.faults = injectors.into_iter().filter_map(Injector::finish).collect();
    Ok(result)
}

/// The observations of every decision that its robot has just reported
/// it is deciding, read from the world state of this step.
fn observe(run: &mut EmbeddedRun, setup: &Setup<'_>, moments: &mut [Option<Vec<String>>]) {
    for (i, d) in setup.spec.decisions.iter().enumerate() {
        if moments[i].is_none() && run.coordinator().decision(&d.task).0 {
            let view = View::of_state(
                &run.world().state(),
                adaptask_run::clinical_records(run.world()),
            );
            moments[i] = Some(view.read_all(setup.map, &setup.spec.observations));
        }
    }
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

/// One case's row from its run report: each of `tasks` (the experiment's
/// decisions, in order) with what its robot chose.
pub fn tabulate(case: &CaseSpec, tasks: &[&str], report: &RunReport) -> CaseResult {
    let decisions: Vec<DecisionResult> = tasks
        .iter()
        .map(|task| {
            let chose = report.happenings.values().flatten().find_map(|h| match h {
                Happening::Chose {
                    task: t,
                    answers,
                    alternative,
                    ..
                } if t == task => Some((answers, alternative)),
                _ => None,
            });
            DecisionResult {
                task: task.to_string(),
                decided: chose.is_some(),
                selected: chose.and_then(|(_, a)| a.clone()),
                answers: chose.map(|(a, _)| a.clone()).unwrap_or_default(),
            }
        })
        .collect();
    let decided = decisions.iter().any(|d| d.decided);
    let wrong: Vec<(usize, &DecisionResult)> = decisions
        .iter()
        .enumerate()
        .filter(|(i, d)| d.decided && d.selected.as_deref() != case.expected_alternative(*i))
        .collect();
    let right = wrong.is_empty();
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
            // after it (e.g. a person who cannot take what the robot
            // brings, so the time bound ran out) stays in the failure text.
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
        let several = decisions.len() > 1;
        let choice = wrong
            .iter()
            .map(|(i, d)| {
                format!(
                    "{}selected {}, expected {}",
                    if several {
                        format!("{}: ", d.task)
                    } else {
                        String::new()
                    },
                    d.selected.as_deref().unwrap_or("none"),
                    case.expected_alternative(*i).unwrap_or("none")
                )
            })
            .collect::<Vec<_>>()
            .join("; ");
        Some(match &report_failure {
            Some(then) => format!("{choice}; then {then}"),
            None => choice,
        })
    } else {
        report_failure
    };
    CaseResult {
        case: case.clone(),
        decisions,
        completed: report.completed,
        outcome,
        failure,
        failure_kind,
        deploy: None,
        faults: Vec::new(),
        sim_time_s: report.sim_time_s,
        wall: report.wall,
        setup: Duration::ZERO,
    }
}

/// Each robot's task started and not finished, with when it started
/// (`robot1 wait_load since 76.20 s, …`).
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
    use crate::expect::Expected;

    fn completed_case() -> CaseResult {
        CaseResult {
            case: CaseSpec {
                name: "case-001.yaml".into(),
                path: PathBuf::new(),
                observed: vec!["a".into()],
                expected: vec![Expected::Alternative("alt_b".into())],
            },
            decisions: vec![DecisionResult {
                task: "t".into(),
                decided: true,
                selected: Some("alt_b".into()),
                answers: Vec::new(),
            }],
            completed: true,
            outcome: CaseOutcome::Success,
            failure: None,
            failure_kind: None,
            deploy: None,
            faults: Vec::new(),
            sim_time_s: 100.0,
            wall: Duration::ZERO,
            setup: Duration::ZERO,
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
    fn a_case_is_right_when_every_decision_taken_chose_its_expected_alternative() {
        let mut case = completed_case();
        case.case.expected.push(Expected::None);
        case.decisions.push(DecisionResult {
            task: "u".into(),
            decided: false,
            selected: None,
            answers: Vec::new(),
        });
        assert_eq!(
            case.correct_selection(),
            Some(true),
            "an undecided task does not count"
        );
        case.decisions[1].decided = true;
        case.decisions[1].selected = Some("alt_c".into());
        assert_eq!(case.correct_selection(), Some(false));
        case.decisions.iter_mut().for_each(|d| d.decided = false);
        assert_eq!(case.correct_selection(), None);
    }

    #[test]
    fn failure_texts_are_classified() {
        let cases = [
            (
                "robot `r2`: task `navigate_to_room` failed (navigation: failed-no-path)",
                FailureKind::NoPath,
            ),
            (
                "robot `r1`: task `return_home` failed (navigation: failed-blocked)",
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
                "robot `r1`: no applicable alternative for `deliver`",
                FailureKind::NoAlternative,
            ),
            (
                "robot `r2`: plugin `skill-x` trapped",
                FailureKind::PluginError,
            ),
            ("robot `r1` lost", FailureKind::Other),
        ];
        for (text, kind) in cases {
            assert_eq!(FailureKind::classify(text), kind, "{text}");
        }
    }
}
