//! `adaptask experiment --all-missions`: the paper's Table 2 as one command.
//! Every mission folder of a missions folder (sorted by name) is loaded and
//! classified ([`adaptask_run::classify`]: which adaptable tasks need only
//! the clinical record), and every one of its scenarios is run through the
//! product runtime (`adaptask_run::EmbeddedRun`, every trigger evaluated),
//! one worker thread per core; with `--decide-early`, the scenarios of
//! missions with record-only tasks run a second time with those tasks
//! decided at synthesis time. Each scenario's `expect:` says what must be
//! chosen ([`crate::expect`]); [`Table2`] holds the checks.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::sync::Arc;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::mpsc;
use std::time::Instant;

use adaptask_mission::MissionFolder;
use adaptask_plugin_host::{HostConfig, PluginHost};
use adaptask_protocol::TriggerOutcome;
use adaptask_robot::Happening;
use adaptask_run::{EarlyDecision, EmbeddedRun, RunConfig, TaskNeeds};

use crate::error::ExperimentError;
use crate::expect::{Expected, check_expect, read_expect};
use crate::table_2::{AltRow, Check, EarlyCheck, MissionRow, SelectionTime, Table2, TaskRow};

/// How `--all-missions` runs.
#[derive(Debug, Clone, Default)]
pub struct AllMissionsOptions {
    /// Worker threads (`None`: one per core).
    pub workers: Option<usize>,
    /// The compiled-plugin cache shared by the workers (`None`: a temporary directory).
    pub cache_dir: Option<PathBuf>,
    /// Show a progress bar on stderr.
    pub progress: bool,
    /// Also run the missions with record-only tasks decided at synthesis time.
    pub decide_early: bool,
    /// Simulated seconds after which a run is stopped (`None`: the mission's
    /// `time_bound_s` plus a minute, else 3600).
    pub max_sim_s: Option<f64>,
}

/// A scenario file of a mission and what it expects.
#[derive(Debug, Clone)]
struct Scenario {
    name: String,
    path: PathBuf,
    expect: BTreeMap<String, Expected>,
}

/// A mission folder, loaded and checked, before its runs.
#[derive(Debug)]
struct Prepared {
    name: String,
    dir: PathBuf,
    folder: Option<MissionFolder>,
    needs: Vec<TaskNeeds>,
    problem: Option<String>,
    expect_problems: Vec<String>,
    scenarios: Vec<Scenario>,
    watchdog_steps: u64,
}

/// How one run went, as far as Table 2 is concerned.
#[derive(Debug, Clone, Default)]
struct Ran {
    /// Adaptable task → (what was chosen, chosen as the default because no trigger held).
    chose: BTreeMap<String, (Expected, bool)>,
    completed: bool,
    failure: Option<String>,
    early: Option<EarlyDecision>,
}

/// One run to make: (mission, scenario) indices, decided early or not.
#[derive(Debug, Clone, Copy)]
struct Job {
    mission: usize,
    scenario: usize,
    early: bool,
}

/// The mission folders of `missions_dir` (its sub-folders), sorted by name.
pub fn mission_folders(missions_dir: &Path) -> Result<Vec<PathBuf>, ExperimentError> {
    let entries = std::fs::read_dir(missions_dir).map_err(|e| ExperimentError::Io {
        path: missions_dir.to_path_buf(),
        reason: e.to_string(),
    })?;
    let mut dirs: Vec<PathBuf> = entries
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.is_dir())
        .collect();
    dirs.sort();
    Ok(dirs)
}

fn prepare(dir: &Path, options: &AllMissionsOptions) -> Prepared {
    let name = dir
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_else(|| dir.display().to_string());
    let mut p = Prepared {
        name,
        dir: dir.to_path_buf(),
        folder: None,
        needs: Vec::new(),
        problem: None,
        expect_problems: Vec::new(),
        scenarios: Vec::new(),
        watchdog_steps: 0,
    };
    let folder = match adaptask_mission::load(dir) {
        Ok(folder) => folder,
        Err(errors) => {
            p.problem = Some(format!("the folder does not load:\n{errors}"));
            return p;
        }
    };
    p.needs = adaptask_run::classify(&folder);
    let max_sim_s = options
        .max_sim_s
        .or(folder.mission.limits.time_bound_s.map(|t| t + 60.0))
        .unwrap_or(3600.0);
    p.watchdog_steps = (max_sim_s / adaptask_sim::DEFAULT_DT).ceil() as u64;
    if p.needs.is_empty() {
        p.problem = Some("the mission has no adaptable task".into());
    } else if let Err(errors) = adaptask_run::MissionPlugins::load(
        dir,
        adaptask_plugin_sdk::BuildOptions::default(),
        &mut |_| {},
    )
    .and_then(|plugins| plugins.check_names(&folder))
    {
        p.problem = Some(format!("its plugins do not check:\n{errors}"));
    } else {
        let scenarios = dir.join("scenarios");
        match adaptask_run::scenario_files(&scenarios) {
            Err(e) => p.problem = Some(format!("{}: {e}", scenarios.display())),
            Ok(files) if files.is_empty() => {
                p.problem = Some(format!("{} holds no .yaml file", scenarios.display()));
            }
            Ok(files) => {
                for path in files {
                    let name = path
                        .file_name()
                        .map(|n| n.to_string_lossy().into_owned())
                        .unwrap_or_default();
                    let expect = match read_expect(&path) {
                        Ok(expect) => expect,
                        Err(e) => {
                            p.expect_problems.push(e);
                            BTreeMap::new()
                        }
                    };
                    p.expect_problems
                        .extend(check_expect(&folder, &name, &expect));
                    p.scenarios.push(Scenario { name, path, expect });
                }
            }
        }
    }
    p.folder = Some(folder);
    p
}

/// Runs Table 2 over every mission folder of `missions_dir`. A folder that
/// does not load or cannot run is a row saying why; an error here means the
/// missions folder itself (or the plugin host) is unusable.
pub fn run_all_missions(
    missions_dir: &Path,
    options: &AllMissionsOptions,
) -> Result<Table2, ExperimentError> {
    let started = Instant::now();
    let prepared: Vec<Prepared> = mission_folders(missions_dir)?
        .iter()
        .map(|dir| prepare(dir, options))
        .collect();
    let mut jobs = Vec::new();
    for (m, p) in prepared.iter().enumerate() {
        if p.problem.is_some() {
            continue;
        }
        let early = options.decide_early && p.needs.iter().any(|n| n.record_only);
        for s in 0..p.scenarios.len() {
            jobs.push(Job {
                mission: m,
                scenario: s,
                early: false,
            });
            if early {
                jobs.push(Job {
                    mission: m,
                    scenario: s,
                    early: true,
                });
            }
        }
    }
    let (cache_dir, _temp) = crate::workers::cache_dir(options.cache_dir.as_ref())?;
    let workers = crate::workers::count(options.workers, jobs.len());
    let results = run_jobs(&prepared, &jobs, &cache_dir, workers, options.progress)?;
    let mut ran: BTreeMap<(usize, usize, bool), Ran> = BTreeMap::new();
    for (job, result) in jobs.iter().zip(results) {
        ran.insert((job.mission, job.scenario, job.early), result);
    }
    let missions = prepared
        .iter()
        .enumerate()
        .map(|(m, p)| assemble(p, options.decide_early, &|s, early| ran.get(&(m, s, early))))
        .collect();
    Ok(Table2 {
        missions_dir: missions_dir.to_path_buf(),
        missions,
        decide_early: options.decide_early,
        runs: jobs.len(),
        workers,
        wall: started.elapsed(),
    })
}

/// Runs `jobs` on `workers` threads, each with its own plugin host over the
/// shared cache; results in job order.
fn run_jobs(
    prepared: &[Prepared],
    jobs: &[Job],
    cache_dir: &Path,
    workers: usize,
    progress: bool,
) -> Result<Vec<Ran>, ExperimentError> {
    let host_config = || HostConfig {
        cache_dir: Some(cache_dir.to_path_buf()),
        ..HostConfig::default()
    };
    PluginHost::new(host_config()).map_err(|e| ExperimentError::Mission {
        dir: cache_dir.to_path_buf(),
        reason: format!("cannot start the plugin host: {e}"),
    })?;
    let bar = if progress {
        let bar = indicatif::ProgressBar::new(jobs.len() as u64);
        if let Ok(style) = indicatif::ProgressStyle::with_template(
            "{bar:40} {pos}/{len} runs, {elapsed} elapsed, ETA {eta} {msg}",
        ) {
            bar.set_style(style);
        }
        bar
    } else {
        indicatif::ProgressBar::hidden()
    };
    let next = AtomicUsize::new(0);
    let (tx, rx) = mpsc::channel::<(usize, Ran)>();
    let mut results = vec![Ran::default(); jobs.len()];
    std::thread::scope(|scope| {
        for _ in 0..workers {
            let tx = tx.clone();
            let next = &next;
            scope.spawn(move || {
                let host = PluginHost::new(host_config()).map(Arc::new);
                loop {
                    let i = next.fetch_add(1, Ordering::Relaxed);
                    let Some(job) = jobs.get(i) else { break };
                    let ran = match &host {
                        Ok(host) => run_one(&prepared[job.mission], *job, cache_dir, host),
                        Err(e) => Err(format!("cannot start the plugin host: {e}")),
                    };
                    let ran = ran.unwrap_or_else(|failure| Ran {
                        failure: Some(failure),
                        ..Ran::default()
                    });
                    if tx.send((i, ran)).is_err() {
                        break;
                    }
                }
            });
        }
        drop(tx);
        for (i, ran) in rx {
            let p = &prepared[jobs[i].mission];
            bar.set_message(p.name.clone());
            results[i] = ran;
            bar.inc(1);
        }
    });
    bar.finish_and_clear();
    Ok(results)
}

/// One scenario through the runtime; `Err`: the run could not be set up or stepped.
fn run_one(
    p: &Prepared,
    job: Job,
    cache_dir: &Path,
    host: &Arc<PluginHost>,
) -> Result<Ran, String> {
    let scenario = &p.scenarios[job.scenario];
    let mut config = RunConfig::new(&p.dir);
    config.scenario = Some(scenario.path.clone());
    config.cache_dir = Some(cache_dir.to_path_buf());
    config.explain = true;
    config.decide_early = job.early;
    let mut run = EmbeddedRun::with_host(&config, Some(host.clone())).map_err(|e| e.to_string())?;
    let early = run.early_decision().cloned();
    let report = run.run(p.watchdog_steps).map_err(|e| e.to_string())?;
    let mut chose = BTreeMap::new();
    for h in report.happenings.values().flatten() {
        if let Happening::Chose {
            task,
            answers,
            alternative,
            ..
        } = h
        {
            let by_default = alternative.is_some()
                && !answers.iter().any(|a| a.outcome == TriggerOutcome::Holds);
            let chosen = match alternative {
                Some(name) => Expected::Alternative(name.clone()),
                None => Expected::None,
            };
            chose.entry(task.clone()).or_insert((chosen, by_default));
        }
    }
    Ok(Ran {
        chose,
        completed: report.completed,
        failure: report.failure,
        early,
    })
}

/// A mission's row from its runs (`ran(scenario, early)`).
fn assemble<'a>(
    p: &Prepared,
    decide_early: bool,
    ran: &dyn Fn(usize, bool) -> Option<&'a Ran>,
) -> MissionRow {
    let selection = p.folder.as_ref().map(|_| {
        if !p.needs.is_empty() && p.needs.iter().all(|n| n.record_only) {
            SelectionTime::SynthesisTime
        } else {
            SelectionTime::RunTime
        }
    });
    let mut tasks = Vec::new();
    if let Some(folder) = &p.folder {
        for needs in &p.needs {
            let (order, _) = adaptask_mission::synthesis::selection(folder, &needs.task);
            let mut row = TaskRow {
                needs: needs.clone(),
                alternatives: order
                    .iter()
                    .filter_map(|n| folder.alternative(n))
                    .map(|a| AltRow {
                        name: a.name.clone(),
                        priority: a.priority,
                        default: a.default,
                        trigger: a.trigger.plugin.clone(),
                        expected_by: Vec::new(),
                    })
                    .collect(),
                none: Vec::new(),
                unstated: Vec::new(),
            };
            for (s, scenario) in p.scenarios.iter().enumerate() {
                let Some(run_time) = ran(s, false) else {
                    continue;
                };
                let early = (decide_early && needs.record_only).then(|| ran(s, true));
                let check = check(&needs.task, scenario, run_time, early.flatten());
                match &check.expected {
                    None => row.unstated.push(check),
                    Some(Expected::None) => row.none.push(check),
                    Some(Expected::Alternative(name)) => {
                        // An alternative of another task is an expect problem, reported.
                        if let Some(alt) = row.alternatives.iter_mut().find(|a| &a.name == name) {
                            alt.expected_by.push(check);
                        }
                    }
                }
            }
            tasks.push(row);
        }
    }
    MissionRow {
        name: p.name.clone(),
        dir: p.dir.clone(),
        problem: p.problem.clone(),
        expect_problems: p.expect_problems.clone(),
        selection,
        tasks,
        scenarios: if p.problem.is_some() {
            0
        } else {
            p.scenarios.len()
        },
    }
}

/// One scenario's run checked for `task`.
fn check(task: &str, scenario: &Scenario, run_time: &Ran, early: Option<&Ran>) -> Check {
    let expected = scenario.expect.get(task).cloned();
    let (selected, by_default) = match run_time.chose.get(task) {
        Some((chosen, by_default)) => (Some(chosen.clone()), *by_default),
        None => (None, false),
    };
    let as_expected = match &expected {
        Some(e) => selected.as_ref() == Some(e),
        None => selected.is_some(),
    };
    let early = early.map(|e| {
        let decided = e.early.as_ref().and_then(|d| {
            d.chosen(task).map(|c| match c {
                Some(name) => Expected::Alternative(name.to_string()),
                None => Expected::None,
            })
        });
        // The early run's robot ran what was decided for it.
        let ran_it = e.chose.get(task).map(|(c, _)| c) == decided.as_ref();
        EarlyCheck {
            same: decided.is_some() && decided == selected && ran_it,
            decided,
            completed: e.completed,
            failure: e.failure.clone(),
        }
    });
    Check {
        scenario: scenario.name.clone(),
        expected,
        selected,
        by_default,
        as_expected,
        completed: run_time.completed,
        failure: run_time.failure.clone(),
        early,
    }
}
