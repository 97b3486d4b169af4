//! Running the cases through the product runtime (`adaptask_run::EmbeddedRun`),
//! one worker thread per core, and the paper's Table 1 of the results.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::sync::Arc;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::mpsc;
use std::time::{Duration, Instant};

use adaptask_plugin_host::{HostConfig, PluginHost};
use adaptask_protocol::TriggerOutcome;
use adaptask_robot::Happening;
use adaptask_run::{EmbeddedRun, RunConfig, RunReport};

use crate::cases::CaseSpec;
use crate::error::ExperimentError;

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
    /// Every trigger's answer, in selection order.
    pub answers: Vec<(String, TriggerOutcome)>,
    /// Whether the mission completed.
    pub completed: bool,
    /// How the case ended.
    pub outcome: CaseOutcome,
    /// The run's failure text, if it failed.
    pub failure: Option<String>,
    /// The failure's class, if it did not succeed.
    pub failure_kind: Option<FailureKind>,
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
        Some(self.selected.as_deref() == Some(self.case.expected.as_str()))
    }
}

/// The paper's Table 1 and the per-case results behind it.
#[derive(Debug, Clone, PartialEq)]
pub struct ExperimentTable {
    /// Every case, in case order.
    pub cases: Vec<CaseResult>,
    /// The alternatives of the mission, high priority first (the CSV's trigger columns).
    pub alternatives: Vec<String>,
    /// Wall time of the whole experiment.
    pub wall: Duration,
    /// Worker threads used.
    pub workers: usize,
}

/// Table 1's counts.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Counts {
    /// Cases run.
    pub total: usize,
    /// Missions that completed.
    pub completed: usize,
    /// Failures before the adaptation.
    pub failures_before: usize,
    /// Failures after the adaptation.
    pub failures_after: usize,
    /// Selections of the expected alternative.
    pub adaptation_successes: usize,
    /// Selections of another alternative (or none).
    pub adaptation_failures: usize,
}

/// The paper's figures (Filippone et al., SEAMS 2024, Table 1; 40 cases).
pub const PAPER: Counts = Counts {
    total: 40,
    completed: 33,
    failures_before: 3,
    failures_after: 4,
    adaptation_successes: 37,
    adaptation_failures: 0,
};

impl ExperimentTable {
    /// Table 1's counts.
    pub fn counts(&self) -> Counts {
        let count = |f: &dyn Fn(&CaseResult) -> bool| self.cases.iter().filter(|c| f(c)).count();
        Counts {
            total: self.cases.len(),
            completed: count(&|c| c.completed),
            failures_before: count(&|c| !c.completed && !c.decided),
            failures_after: count(&|c| !c.completed && c.decided),
            adaptation_successes: count(&|c| c.correct_selection() == Some(true)),
            adaptation_failures: count(&|c| c.correct_selection() == Some(false)),
        }
    }

    /// Table 1 beside the paper's figures.
    pub fn render(&self) -> String {
        let c = self.counts();
        let rows = [
            ("total", c.total, PAPER.total),
            ("completed", c.completed, PAPER.completed),
            (
                "failures",
                c.failures_before + c.failures_after,
                PAPER.failures_before + PAPER.failures_after,
            ),
            (
                "  before the adaptation",
                c.failures_before,
                PAPER.failures_before,
            ),
            (
                "  after the adaptation",
                c.failures_after,
                PAPER.failures_after,
            ),
            (
                "adaptation successes",
                c.adaptation_successes,
                PAPER.adaptation_successes,
            ),
            (
                "adaptation failures",
                c.adaptation_failures,
                PAPER.adaptation_failures,
            ),
        ];
        let mut out = String::new();
        let _ = writeln!(
            out,
            "{:<26} {:>9} {:>22}",
            "Table 1", "adaptask", "paper (40 in Gazebo)"
        );
        for (name, ours, paper) in rows {
            let _ = writeln!(out, "{name:<26} {ours:>9} {paper:>22}");
        }
        let sim: f64 = self.cases.iter().map(|c| c.sim_time_s).sum();
        let _ = writeln!(
            out,
            "{} cases on {} workers in {:.2} s wall; {:.0} s simulated ({:.0}× real time overall)",
            c.total,
            self.workers,
            self.wall.as_secs_f64(),
            sim,
            sim / self.wall.as_secs_f64().max(1e-9)
        );
        let not_ok: Vec<&CaseResult> = self
            .cases
            .iter()
            .filter(|c| c.outcome != CaseOutcome::Success)
            .collect();
        for case in not_ok {
            let _ = writeln!(
                out,
                "  {}: {} ({}): {}",
                case.case.name,
                case.outcome.as_str(),
                case.failure_kind.map_or("", FailureKind::as_str),
                case.failure.as_deref().unwrap_or("")
            );
        }
        out
    }

    /// The per-case CSV.
    pub fn csv(&self) -> String {
        let mut out = String::from("case,mobility,posture,companions,company,expected,selected");
        for alt in &self.alternatives {
            let _ = write!(out, ",trigger {alt}");
        }
        out.push_str(",outcome,failure reason,failure,sim time s,wall time s\n");
        for c in &self.cases {
            let _ = write!(
                out,
                "{},{}",
                c.case.csv_conditions(),
                c.selected.as_deref().unwrap_or("")
            );
            for alt in &self.alternatives {
                let answer = c
                    .answers
                    .iter()
                    .find(|(a, _)| a == alt)
                    .map(|(_, o)| answer_str(o))
                    .unwrap_or_default();
                let _ = write!(out, ",{}", quote(&answer));
            }
            let _ = writeln!(
                out,
                ",{},{},{},{:.2},{:.3}",
                quote(c.outcome.as_str()),
                c.failure_kind.map_or("", FailureKind::as_str),
                quote(c.failure.as_deref().unwrap_or("")),
                c.sim_time_s,
                c.wall.as_secs_f64()
            );
        }
        out
    }
}

fn answer_str(o: &TriggerOutcome) -> String {
    match o {
        TriggerOutcome::Holds => "holds".into(),
        TriggerOutcome::DoesNotHold => "does not hold".into(),
        TriggerOutcome::Error(e) => format!("error: {e}"),
        TriggerOutcome::NotEvaluated => "not evaluated".into(),
    }
}

fn quote(field: &str) -> String {
    if field.contains([',', '"', '\n']) {
        format!("\"{}\"", field.replace('"', "\"\""))
    } else {
        field.to_string()
    }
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
    let mut alternatives: Vec<_> = folder
        .alternatives
        .iter()
        .map(|a| (std::cmp::Reverse(a.priority), a.name.clone()))
        .collect();
    alternatives.sort();
    let alternatives: Vec<String> = alternatives.into_iter().map(|(_, n)| n).collect();
    let max_sim_s = options
        .max_sim_s
        .or(folder.mission.limits.time_bound_s.map(|t| t + 60.0))
        .unwrap_or(3600.0);
    let watchdog = (max_sim_s / adaptask_sim::DEFAULT_DT).ceil() as u64;
    let temp;
    let cache_dir = match &options.cache_dir {
        Some(dir) => dir.clone(),
        None => {
            temp = tempfile::tempdir().map_err(|e| ExperimentError::Io {
                path: std::env::temp_dir(),
                reason: e.to_string(),
            })?;
            temp.path().to_path_buf()
        }
    };
    let workers = options
        .workers
        .unwrap_or_else(|| std::thread::available_parallelism().map_or(1, |n| n.get()))
        .clamp(1, cases.len().max(1));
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
            let (next, cache_dir) = (&next, &cache_dir);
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
                        Ok(host) => run_case(mission_dir, case, cache_dir, host.clone(), watchdog),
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
        wall: started.elapsed(),
        workers,
    })
}

fn run_case(
    mission_dir: &Path,
    case: &CaseSpec,
    cache_dir: &Path,
    host: Arc<PluginHost>,
    watchdog: u64,
) -> Result<CaseResult, ExperimentError> {
    let mut config = RunConfig::new(mission_dir);
    config.scenario = Some(case.path.clone());
    config.cache_dir = Some(cache_dir.to_path_buf());
    let error = |e: adaptask_run::RunError| ExperimentError::Run {
        case: case.name.clone(),
        reason: e.to_string(),
    };
    let mut run = EmbeddedRun::with_host(&config, Some(host)).map_err(error)?;
    let report = run.run(watchdog).map_err(error)?;
    Ok(tabulate(case, &report))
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
        .map(|(answers, _)| {
            answers
                .iter()
                .map(|a| (a.alternative.clone(), a.outcome.clone()))
                .collect()
        })
        .unwrap_or_default();
    let right = selected.as_deref() == Some(case.expected.as_str());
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
            let kind = if d && !right && kind == FailureKind::Other {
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
    CaseResult {
        case: case.clone(),
        decided,
        selected,
        answers,
        completed: report.completed,
        outcome,
        failure: report.failure.clone(),
        failure_kind,
        sim_time_s: report.sim_time_s,
        wall: report.wall,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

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
