//! [`ExperimentTable`]: the paper's Table 1 of an experiment's results
//! (beside the figures the mission's `experiment.yaml` gives, if any), the
//! lines beyond the paper (loaded alternatives, hot deployment, the
//! priority rule, sensing noise, the real-time factor, where the time
//! went) and the per-case CSV.

use std::fmt::Write as _;
use std::time::Duration;

use adaptask_protocol::{TriggerAnswer, TriggerOutcome};

use crate::cases::quote;
use crate::experiment::{CaseOutcome, CaseResult, FailureKind};
use crate::faults::{FaultKind, FaultRecord};
use crate::spec::PaperFigures;

/// The paper's Table 1 and the per-case results behind it.
#[derive(Debug, Clone, PartialEq)]
pub struct ExperimentTable {
    /// Every case, in case order.
    pub cases: Vec<CaseResult>,
    /// The adaptable tasks whose choices are checked (the experiment's decisions).
    pub tasks: Vec<String>,
    /// The observations' names (the CSV's condition columns).
    pub observations: Vec<String>,
    /// Every alternative of the mission, high priority first (the CSV's trigger columns).
    pub alternatives: Vec<String>,
    /// The alternatives each case started with, high priority first.
    pub loaded: Vec<String>,
    /// The alternative deployed into each case while it ran, if any.
    pub hot_deploy: Option<String>,
    /// The probability of a perception error about people (0: perfect sensing).
    pub sensing_noise: f64,
    /// The figures printed beside ours (`experiment.yaml`'s `paper`).
    pub paper: Option<PaperFigures>,
    /// Wall time of the runs.
    pub wall: Duration,
    /// Worker threads used.
    pub workers: usize,
    /// Where the time went.
    pub timings: Timings,
    /// The faults injected (`--faults`).
    pub faults: crate::faults::Faults,
}

/// Where an experiment's time went.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Timings {
    /// Setting up each case's run (mission, scenario, world, coordinator,
    /// robots), summed over the cases.
    pub loading: Duration,
    /// Stepping each case's run to its end, summed over the cases.
    pub running: Duration,
    /// Wall time of the runs (all workers).
    pub wall: Duration,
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
    /// Cases whose decisions selected the expected alternatives.
    pub adaptation_successes: usize,
    /// Cases in which a decision selected another alternative (or none).
    pub adaptation_failures: usize,
}

/// How the priority rule decided the decisions where several triggers held.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct PriorityCounts {
    /// Decisions in which two or more triggers held.
    pub several_held: usize,
    /// Of those, the decisions whose selection is the highest-priority holding one.
    pub decided_by_priority: usize,
}

/// How the hot deployments went.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct DeployCounts {
    /// Cases in which the deploy was made.
    pub attempted: usize,
    /// Deploys the coordinator accepted.
    pub accepted: usize,
    /// Cases in which the deployed alternative was selected.
    pub selected: usize,
}

impl ExperimentTable {
    /// Table 1's counts.
    pub fn counts(&self) -> Counts {
        let count = |f: &dyn Fn(&CaseResult) -> bool| self.cases.iter().filter(|c| f(c)).count();
        Counts {
            total: self.cases.len(),
            completed: count(&|c| c.completed),
            failures_before: count(&|c| !c.completed && !c.decided()),
            failures_after: count(&|c| !c.completed && c.decided()),
            adaptation_successes: count(&|c| c.correct_selection() == Some(true)),
            adaptation_failures: count(&|c| c.correct_selection() == Some(false)),
        }
    }

    /// The decisions where two or more triggers held (every trigger is
    /// evaluated, in selection order) and whether the priority rule decided.
    pub fn priority(&self) -> PriorityCounts {
        let mut counts = PriorityCounts {
            several_held: 0,
            decided_by_priority: 0,
        };
        for d in self
            .cases
            .iter()
            .flat_map(|c| &c.decisions)
            .filter(|d| d.decided)
        {
            let mut holding = d
                .answers
                .iter()
                .filter(|a| a.outcome == TriggerOutcome::Holds)
                .map(|a| a.alternative.as_str());
            let Some(first) = holding.next() else {
                continue;
            };
            if holding.next().is_some() {
                counts.several_held += 1;
                if d.selected.as_deref() == Some(first) {
                    counts.decided_by_priority += 1;
                }
            }
        }
        counts
    }

    /// How the hot deployments went (`None`: nothing was hot-deployed).
    pub fn deploys(&self) -> Option<DeployCounts> {
        let name = self.hot_deploy.as_deref()?;
        let deploys = self.cases.iter().filter_map(|c| c.deploy.as_ref());
        Some(DeployCounts {
            attempted: deploys.clone().count(),
            accepted: deploys.filter(|d| d.accepted).count(),
            selected: self
                .cases
                .iter()
                .filter(|c| {
                    c.decisions
                        .iter()
                        .any(|d| d.selected.as_deref() == Some(name))
                })
                .count(),
        })
    }

    /// Simulated seconds over all cases per wall second of the experiment.
    pub fn real_time_factor(&self) -> f64 {
        let sim: f64 = self.cases.iter().map(|c| c.sim_time_s).sum();
        sim / self.wall.as_secs_f64().max(1e-9)
    }

    /// Table 1 (beside the experiment's `paper` figures, if any), then the
    /// lines beyond the paper and every case that did not succeed.
    pub fn render(&self) -> String {
        let c = self.counts();
        let p = self.paper.as_ref().map(|p| p.counts);
        let rows: [(&str, usize, Option<usize>); 7] = [
            ("total", c.total, p.map(|p| p.total)),
            ("completed", c.completed, p.map(|p| p.completed)),
            (
                "failures",
                c.failures_before + c.failures_after,
                p.map(|p| p.failures_before + p.failures_after),
            ),
            (
                "  before the adaptation",
                c.failures_before,
                p.map(|p| p.failures_before),
            ),
            (
                "  after the adaptation",
                c.failures_after,
                p.map(|p| p.failures_after),
            ),
            (
                "adaptation successes",
                c.adaptation_successes,
                p.map(|p| p.adaptation_successes),
            ),
            (
                "adaptation failures",
                c.adaptation_failures,
                p.map(|p| p.adaptation_failures),
            ),
        ];
        let mut out = String::new();
        let mut loaded = self.loaded.join(", ");
        if let Some(hot) = &self.hot_deploy {
            let _ = write!(loaded, "; {hot} hot-deployed");
        }
        let _ = writeln!(out, "alternatives: {loaded}");
        if self.sensing_noise > 0.0 {
            let _ = writeln!(out, "sensing noise: P = {}", self.sensing_noise);
        }
        match &self.paper {
            Some(paper) => {
                let _ = writeln!(
                    out,
                    "{:<26} {:>9} {:>22}",
                    "Table 1", "adaptask", paper.label
                );
            }
            None => {
                let _ = writeln!(out, "{:<26} {:>9}", "Table 1", "adaptask");
            }
        }
        for (name, ours, theirs) in rows {
            match theirs {
                Some(theirs) => {
                    let _ = writeln!(out, "{name:<26} {ours:>9} {theirs:>22}");
                }
                None => {
                    let _ = writeln!(out, "{name:<26} {ours:>9}");
                }
            }
        }
        if let Some(d) = self.deploys() {
            let _ = writeln!(
                out,
                "hot deployments: {} made, {} accepted, {} selected",
                d.attempted, d.accepted, d.selected
            );
        }
        if self.faults.any() {
            out.push_str(&self.render_faults());
        }
        let p = self.priority();
        let _ = writeln!(
            out,
            "cases with two triggers holding: {}, decided by priority: {}",
            p.several_held, p.decided_by_priority
        );
        let sim: f64 = self.cases.iter().map(|c| c.sim_time_s).sum();
        let _ = writeln!(
            out,
            "{} cases on {} workers in {:.2} s wall; {:.0} s simulated; real-time factor {:.0}",
            c.total,
            self.workers,
            self.wall.as_secs_f64(),
            sim,
            self.real_time_factor()
        );
        for case in self
            .cases
            .iter()
            .filter(|c| c.outcome != CaseOutcome::Success)
        {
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

    /// The rows of Table 1 under faults: faults planned and injected by
    /// kind, recovered (a robot took the lost robot's role; every robot
    /// rejoined the restarted coordinator), missions completed despite a
    /// fault, and the failures of faulted cases by reason.
    fn render_faults(&self) -> String {
        let faulted: Vec<&CaseResult> = self
            .cases
            .iter()
            .filter(|c| c.faults.iter().any(FaultRecord::injected))
            .collect();
        let completed = faulted.iter().filter(|c| c.completed).count();
        let mut out = String::new();
        let mut kinds = Vec::new();
        for (kind, p) in [
            (FaultKind::RobotLoss, self.faults.robot_loss),
            (
                FaultKind::CoordinatorRestart,
                self.faults.coordinator_restart,
            ),
        ] {
            if p > 0.0 {
                kinds.push((kind, format!("{} P = {p}", kind.as_str())));
            }
        }
        let all = |kind: FaultKind| {
            self.cases
                .iter()
                .flat_map(|c| c.faults.iter())
                .filter(move |f| f.kind == kind)
        };
        let planned: usize = kinds.iter().map(|(k, _)| all(*k).count()).sum();
        let injected: usize = kinds
            .iter()
            .map(|(k, _)| all(*k).filter(|f| f.injected()).count())
            .sum();
        let named: Vec<&str> = kinds.iter().map(|(_, n)| n.as_str()).collect();
        let _ = writeln!(
            out,
            "faults ({}): {planned} planned, {injected} injected in {} cases ({} came after their case ended)",
            named.join(", "),
            faulted.len(),
            planned - injected
        );
        for (kind, _) in &kinds {
            let struck = all(*kind).filter(|f| f.injected()).count();
            let recovered = all(*kind).filter(|f| f.recovered()).count();
            let how = match kind {
                FaultKind::RobotLoss => "recovered (role taken over)",
                FaultKind::CoordinatorRestart => "recovered (every robot rejoined)",
            };
            let _ = writeln!(
                out,
                "  {:<30} {struck:>9}",
                format!("{} injected", kind.as_str())
            );
            let _ = writeln!(
                out,
                "  {how:<32} {recovered:>7} ({:.1} % of the {} injected)",
                100.0 * recovered as f64 / struck.max(1) as f64,
                kind.as_str()
            );
        }
        let _ = writeln!(
            out,
            "  {:<30} {completed:>9} ({:.1} % of the faulted cases)",
            "completed despite the fault",
            100.0 * completed as f64 / faulted.len().max(1) as f64
        );
        let mut reasons: std::collections::BTreeMap<String, usize> = Default::default();
        for case in faulted.iter().filter(|c| !c.completed) {
            *reasons.entry(fault_failure_class(case)).or_default() += 1;
        }
        if !reasons.is_empty() {
            let _ = writeln!(out, "failures of faulted cases, by reason:");
            for (reason, n) in reasons {
                let _ = writeln!(out, "  {reason:<52} {n:>5}");
            }
        }
        out
    }

    /// The header of the per-case CSV.
    pub fn csv_header(&self) -> String {
        let mut fields = vec!["case".to_string(), "sensing noise".to_string()];
        fields.extend(self.observations.iter().map(|o| quote(o)));
        let headings = |word: &str| match self.tasks.as_slice() {
            [_] => vec![word.to_string()],
            many => many.iter().map(|t| format!("{word} {t}")).collect(),
        };
        fields.extend(headings("expected"));
        fields.extend(headings("selected"));
        fields.extend(self.alternatives.iter().map(|a| format!("trigger {a}")));
        let mut out = fields.join(",");
        out.push_str(",deployed at s,deploy,outcome,failure reason,failure,sim time s,wall time s");
        if self.faults.any() {
            out.push_str(",faults");
        }
        out.push('\n');
        out
    }

    /// The per-case rows of the CSV, without the header.
    pub fn csv_rows(&self) -> String {
        let mut out = String::new();
        for c in &self.cases {
            let mut fields = c.case.csv_conditions();
            fields.insert_str(
                fields.find(',').unwrap_or(fields.len()),
                &format!(",{}", self.sensing_noise),
            );
            out.push_str(&fields);
            for d in &c.decisions {
                let _ = write!(out, ",{}", quote(d.selected.as_deref().unwrap_or("")));
            }
            for alt in &self.alternatives {
                let answer = c
                    .decisions
                    .iter()
                    .flat_map(|d| &d.answers)
                    .find(|a| a.alternative == *alt)
                    .map(answer_str)
                    .unwrap_or_default();
                let _ = write!(out, ",{}", quote(&answer));
            }
            let (at, deploy) = match &c.deploy {
                None => (String::new(), String::new()),
                Some(d) => (
                    format!("{:.2}", d.at_s),
                    match &d.refusal {
                        None => "accepted".to_string(),
                        Some(reason) => format!("refused: {reason}"),
                    },
                ),
            };
            let _ = write!(
                out,
                ",{at},{},{},{},{},{:.2},{:.3}",
                quote(&deploy),
                quote(c.outcome.as_str()),
                c.failure_kind.map_or("", FailureKind::as_str),
                quote(c.failure.as_deref().unwrap_or("")),
                c.sim_time_s,
                c.wall.as_secs_f64(),
            );
            if self.faults.any() {
                let faults: Vec<String> = c.faults.iter().map(ToString::to_string).collect();
                let _ = write!(out, ",{}", quote(&faults.join("; ")));
            }
            out.push('\n');
        }
        out
    }

    /// The per-case CSV.
    pub fn csv(&self) -> String {
        self.csv_header() + &self.csv_rows()
    }
}

/// The class of a faulted case's failure, naming the fault.
fn fault_failure_class(case: &CaseResult) -> String {
    let failure = case.failure.as_deref().unwrap_or("");
    if failure.contains(" lost: ") {
        return if failure.contains(" held ") {
            "the lost robot held what the mission needs"
        } else if failure.contains("no robot can take role") {
            "no robot could take the lost robot's role"
        } else {
            "robot lost (the mission does not replace robots)"
        }
        .to_string();
    }
    // A failure that does not say a robot was lost still followed a fault:
    // say which, and the failure's kind.
    let kind = case.failure_kind.map_or("other", FailureKind::as_str);
    let struck: Vec<&FaultRecord> = case.faults.iter().filter(|f| f.injected()).collect();
    let by_replacement = struck.iter().any(|f| {
        f.replaced_by
            .as_ref()
            .is_some_and(|by| failure.contains(&format!("`{by}`")))
    });
    if by_replacement {
        return format!("the replacement failed after taking over ({kind})");
    }
    let after: Vec<&str> = struck.iter().map(|f| f.kind.as_str()).collect();
    format!("failed after a {} ({kind})", after.join(" and a "))
}

/// A trigger's answer with the trigger's own reason: `holds: <its reason>`.
fn answer_str(a: &TriggerAnswer) -> String {
    let verdict = match &a.outcome {
        TriggerOutcome::Holds => "holds".to_string(),
        TriggerOutcome::DoesNotHold => "does not hold".into(),
        TriggerOutcome::Error(e) => format!("error: {e}"),
        TriggerOutcome::NotEvaluated => "not evaluated".into(),
    };
    if a.reason.is_empty() {
        verdict
    } else {
        format!("{verdict}: {}", a.reason)
    }
}
