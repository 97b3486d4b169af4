//! [`Table2`]: the paper's Table 2 as the result of `adaptask experiment
//! --all-missions` — per mission its adaptable tasks and alternatives,
//! whether their selection needs run-time knowledge, and for each
//! alternative the scenarios expecting it, whether it was selected as
//! expected and whether the run completed (and, with `--decide-early`,
//! whether the synthesis-time decision agreed). Text and JSON (serde).

use std::fmt::Write as _;
use std::path::PathBuf;
use std::time::Duration;

use adaptask_run::TaskNeeds;
use serde::Serialize;

use crate::expect::Expected;

/// Table 2: every mission folder of a missions folder, sorted by name.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Table2 {
    /// The missions folder.
    pub missions_dir: PathBuf,
    /// One row per mission folder.
    pub missions: Vec<MissionRow>,
    /// Whether the record-only tasks were also decided at synthesis time.
    pub decide_early: bool,
    /// Runs made (scenarios, plus the early-decided runs).
    pub runs: usize,
    /// Worker threads used.
    pub workers: usize,
    /// Wall time of the whole table.
    #[serde(serialize_with = "seconds")]
    pub wall: Duration,
}

/// When a mission's alternatives can be selected.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum SelectionTime {
    /// At least one adaptable task's triggers need the run (perception, queries).
    RunTime,
    /// Every adaptable task's triggers read only the clinical record.
    SynthesisTime,
}

impl SelectionTime {
    /// The table's spelling.
    pub fn as_str(self) -> &'static str {
        match self {
            Self::RunTime => "run time",
            Self::SynthesisTime => "synthesis time (record only)",
        }
    }
}

/// One mission folder.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct MissionRow {
    /// The folder's name.
    pub name: String,
    /// The folder.
    pub dir: PathBuf,
    /// Why the mission could not be loaded or run at all (then `scenarios` is 0).
    pub problem: Option<String>,
    /// Problems of the scenario files: one that does not parse, an
    /// `expect:` naming an unknown task or alternative.
    pub expect_problems: Vec<String>,
    /// When its alternatives can be selected (`None`: it did not load).
    pub selection: Option<SelectionTime>,
    /// Its adaptable tasks, in tree order.
    pub tasks: Vec<TaskRow>,
    /// Scenario files run.
    pub scenarios: usize,
}

/// One adaptable task.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct TaskRow {
    /// What its selection needs.
    pub needs: TaskNeeds,
    /// Its alternatives, in selection order.
    pub alternatives: Vec<AltRow>,
    /// The scenarios expecting no applicable alternative.
    pub none: Vec<Check>,
    /// Scenarios that state nothing about this task (they must complete).
    pub unstated: Vec<Check>,
}

/// One alternative and the scenarios that expect it.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct AltRow {
    /// The alternative.
    pub name: String,
    /// Its priority.
    pub priority: i64,
    /// Whether it is the task's default.
    pub default: bool,
    /// Its trigger plugin.
    pub trigger: String,
    /// The scenarios that expect it.
    pub expected_by: Vec<Check>,
}

/// One scenario's run, checked for one adaptable task.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Check {
    /// The scenario file's name.
    pub scenario: String,
    /// What the scenario expects for the task (`None`: it says nothing).
    pub expected: Option<Expected>,
    /// What the robot decided at run time (`None`: the task was not decided).
    pub selected: Option<Expected>,
    /// The default was chosen because no trigger held.
    pub by_default: bool,
    /// The selection is the expected one (or, unstated, anything was fine).
    pub as_expected: bool,
    /// Whether the mission completed.
    pub completed: bool,
    /// Why it did not, if it did not.
    pub failure: Option<String>,
    /// With `--decide-early`, for a record-only task: the early-decided run.
    pub early: Option<EarlyCheck>,
}

/// A scenario run again with the task decided at synthesis time.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct EarlyCheck {
    /// What was decided at synthesis time (`None`: the run could not be set up).
    pub decided: Option<Expected>,
    /// The early decision equals the run-time selection.
    pub same: bool,
    /// Whether the early-decided run completed.
    pub completed: bool,
    /// Why it did not, if it did not.
    pub failure: Option<String>,
}

impl Check {
    /// Whether the run went as the scenario says: the expected selection,
    /// and completed — or, when `none` is expected, no alternative and the
    /// mission failed for that reason; with an early decision, the same
    /// selection and the same ending.
    pub fn ok(&self) -> bool {
        let ending = match &self.expected {
            Some(Expected::None) => !self.completed,
            _ => self.completed,
        };
        let early = self
            .early
            .as_ref()
            .is_none_or(|e| e.same && e.completed == self.completed);
        self.as_expected && ending && early
    }
}

impl TaskRow {
    /// Every check of the task: by alternative, `none`, unstated.
    pub fn checks(&self) -> impl Iterator<Item = &Check> {
        self.alternatives
            .iter()
            .flat_map(|a| &a.expected_by)
            .chain(&self.none)
            .chain(&self.unstated)
    }

    /// Every alternative is expected by a scenario and every check is ok.
    pub fn ok(&self) -> bool {
        self.alternatives.iter().all(|a| !a.expected_by.is_empty()) && self.checks().all(Check::ok)
    }
}

impl MissionRow {
    /// Loaded, ran, every alternative selected as expected and completed.
    pub fn ok(&self) -> bool {
        self.problem.is_none()
            && self.expect_problems.is_empty()
            && self.scenarios > 0
            && self.tasks.iter().all(TaskRow::ok)
    }
}

impl Table2 {
    /// Every mission is [`MissionRow::ok`].
    pub fn ok(&self) -> bool {
        !self.missions.is_empty() && self.missions.iter().all(MissionRow::ok)
    }

    /// The table as text.
    pub fn render(&self) -> String {
        let mut out = String::new();
        let _ = writeln!(
            out,
            "Table 2 — {} missions in {}",
            self.missions.len(),
            self.missions_dir.display()
        );
        let _ = writeln!(
            out,
            "The robots decide every adaptable task at run time{}.",
            if self.decide_early {
                "; --decide-early: record-only tasks were also decided at synthesis time, \
                 before the coalition formed, and those runs compared with the run-time ones"
            } else {
                " (record-only tasks could be decided at synthesis time: --decide-early)"
            }
        );
        for mission in &self.missions {
            render_mission(&mut out, mission, self.decide_early);
        }
        let ok = self.missions.iter().filter(|m| m.ok()).count();
        let _ = writeln!(
            out,
            "\n{ok} of {} missions: every alternative selected as expected and completed; \
             {} runs on {} workers in {:.1} s",
            self.missions.len(),
            self.runs,
            self.workers,
            self.wall.as_secs_f64()
        );
        out
    }
}

fn render_mission(out: &mut String, m: &MissionRow, decide_early: bool) {
    let verdict = if m.ok() { "ok" } else { "NOT OK" };
    let _ = writeln!(out, "\n{} — {verdict}", m.name);
    if let Some(selection) = m.selection {
        let decided = match (selection, decide_early) {
            (SelectionTime::SynthesisTime, true) => {
                "decided at run time, and at synthesis time with --decide-early"
            }
            (SelectionTime::SynthesisTime, false) => "decided at run time",
            (SelectionTime::RunTime, _) => "decided at run time",
        };
        let _ = writeln!(out, "  selection needs: {}; {decided}", selection.as_str());
    }
    if let Some(problem) = &m.problem {
        for (i, line) in problem.lines().enumerate() {
            let lead = if i == 0 { "  cannot run: " } else { "    " };
            let _ = writeln!(out, "{lead}{line}");
        }
    }
    for p in &m.expect_problems {
        let _ = writeln!(out, "  scenario problem: {p}");
    }
    for task in &m.tasks {
        if m.problem.is_some() {
            render_alternatives(out, task);
        } else {
            render_task(out, task, decide_early && task.needs.record_only);
        }
    }
}

/// What a task needs, as the line that heads its table.
fn task_line(out: &mut String, t: &TaskRow) {
    let needs = if t.needs.record_only {
        "synthesis time (record only: its triggers read only the clinical record)".to_string()
    } else if t.needs.run_time.is_empty() {
        "run time (it has no alternatives)".to_string()
    } else {
        format!(
            "run time (its triggers use {})",
            t.needs.run_time_needs().join(", ")
        )
    };
    let _ = writeln!(
        out,
        "  adaptable task {} (role {}): {needs}",
        t.needs.task, t.needs.role
    );
}

/// A task of a mission that did not run: its alternatives only.
fn render_alternatives(out: &mut String, t: &TaskRow) {
    task_line(out, t);
    let alternatives: Vec<String> = t
        .alternatives
        .iter()
        .map(|a| {
            format!(
                "{} ({}{})",
                a.name,
                a.priority,
                if a.default { ", default" } else { "" }
            )
        })
        .collect();
    let _ = writeln!(out, "    alternatives: {}", alternatives.join(", "));
}

fn render_task(out: &mut String, t: &TaskRow, early: bool) {
    task_line(out, t);
    let mut header = vec![
        "alternative".to_string(),
        "priority".into(),
        "default".into(),
        "expected by".into(),
        "selected as expected".into(),
        "completed".into(),
    ];
    if early {
        header.push("decided early".into());
    }
    let mut rows: Vec<Vec<String>> = vec![header];
    let mut notes = Vec::new();
    let mut group = |lead: [String; 3], checks: &[Check], empty: Option<&str>| {
        if checks.is_empty()
            && let Some(empty) = empty
        {
            let mut row = lead.to_vec();
            row.extend(["—".to_string(), empty.to_string()]);
            rows.push(row);
        }
        for (i, c) in checks.iter().enumerate() {
            let mut row = if i == 0 {
                lead.to_vec()
            } else {
                vec![String::new(); 3]
            };
            row.extend(check_cells(c, early));
            rows.push(row);
            notes.extend(check_notes(c));
        }
    };
    for alt in &t.alternatives {
        let lead = [
            alt.name.clone(),
            alt.priority.to_string(),
            if alt.default { "yes" } else { "" }.to_string(),
        ];
        group(
            lead,
            &alt.expected_by,
            Some("NOT COVERED: no scenario expects it"),
        );
    }
    // `none` is the fallback of a task without a default; otherwise it is
    // shown only when a scenario expects it.
    let has_default = t.alternatives.iter().any(|a| a.default);
    group(
        ["none".into(), String::new(), String::new()],
        &t.none,
        (!has_default).then_some(""),
    );
    group(
        ["(not stated)".into(), String::new(), String::new()],
        &t.unstated,
        None,
    );
    let widths: Vec<usize> = (0..rows[0].len())
        .map(|col| {
            rows.iter()
                .map(|r| r.get(col).map_or(0, |c| c.chars().count()))
                .max()
                .unwrap_or(0)
        })
        .collect();
    for row in &rows {
        let mut line = String::from("   ");
        for (cell, width) in row.iter().zip(&widths) {
            let _ = write!(line, " {cell:<width$} ");
        }
        let _ = writeln!(out, "{}", line.trim_end());
    }
    for note in notes {
        let _ = writeln!(out, "      ! {note}");
    }
}

/// A check's cells: scenario, selected as expected, completed, decided early.
fn check_cells(c: &Check, early: bool) -> Vec<String> {
    let selected = match (&c.selected, c.as_expected) {
        (None, _) => "no: not decided".to_string(),
        (Some(s), true) if c.expected.is_none() => format!("({s})"),
        (Some(_), true) if c.by_default => "yes (no trigger held)".to_string(),
        (Some(Expected::None), true) => "yes (none applied)".to_string(),
        (Some(_), true) => "yes".to_string(),
        (Some(s), false) => format!("NO: {s}"),
    };
    let completed = match (c.completed, &c.expected) {
        (true, Some(Expected::None)) => "YES, unexpected".to_string(),
        (true, _) => "yes".to_string(),
        (false, Some(Expected::None)) => "no, as expected".to_string(),
        (false, _) => "NO".to_string(),
    };
    let mut cells = vec![c.scenario.clone(), selected, completed];
    if early {
        cells.push(match &c.early {
            None => "—".to_string(),
            Some(e) => match (&e.decided, e.same, e.completed == c.completed) {
                (None, _, _) => "NOT DECIDED".to_string(),
                (Some(d), true, true) => format!("{d}: same"),
                (Some(d), true, false) => format!("{d}: same, but the run ended otherwise"),
                (Some(d), false, _) => format!("{d}: DIFFERENT"),
            },
        });
    }
    cells
}

/// Why a check is not ok, for the lines under the table.
fn check_notes(c: &Check) -> Vec<String> {
    if c.ok() {
        return Vec::new();
    }
    let mut notes = Vec::new();
    if let Some(f) = &c.failure {
        notes.push(format!("{}: {f}", c.scenario));
    }
    if let Some(f) = c.early.as_ref().and_then(|e| e.failure.as_ref()) {
        notes.push(format!("{} (decided early): {f}", c.scenario));
    }
    notes
}

fn seconds<S: serde::Serializer>(d: &Duration, s: S) -> Result<S::Ok, S::Error> {
    s.serialize_f64(d.as_secs_f64())
}

#[cfg(test)]
mod tests {
    use std::collections::BTreeMap;

    use super::*;

    fn check(expected: Option<Expected>, selected: Option<Expected>, completed: bool) -> Check {
        Check {
            scenario: "s.yaml".into(),
            as_expected: match &expected {
                Some(e) => selected.as_ref() == Some(e),
                None => selected.is_some(),
            },
            expected,
            selected,
            by_default: false,
            completed,
            failure: (!completed).then(|| "robot `r`: no applicable alternative for `t`".into()),
            early: None,
        }
    }

    fn alt(name: &str) -> Expected {
        Expected::Alternative(name.into())
    }

    fn task(alternatives: Vec<AltRow>, none: Vec<Check>) -> TaskRow {
        TaskRow {
            needs: TaskNeeds {
                task: "t".into(),
                role: "r".into(),
                record_only: true,
                run_time: BTreeMap::new(),
            },
            alternatives,
            none,
            unstated: Vec::new(),
        }
    }

    fn alt_row(name: &str, expected_by: Vec<Check>) -> AltRow {
        AltRow {
            name: name.into(),
            priority: 1,
            default: false,
            trigger: "trigger-x".into(),
            expected_by,
        }
    }

    #[test]
    fn a_check_is_ok_when_selected_as_expected_and_completed() {
        assert!(check(Some(alt("a")), Some(alt("a")), true).ok());
        assert!(!check(Some(alt("a")), Some(alt("b")), true).ok());
        assert!(!check(Some(alt("a")), Some(alt("a")), false).ok());
        assert!(!check(Some(alt("a")), None, false).ok());
        // `none`: the robot found nothing applicable, so the mission failed.
        assert!(check(Some(Expected::None), Some(Expected::None), false).ok());
        assert!(!check(Some(Expected::None), Some(alt("a")), true).ok());
        // Unstated: anything chosen, but the run must complete.
        assert!(check(None, Some(alt("a")), true).ok());
        assert!(!check(None, Some(alt("a")), false).ok());
    }

    #[test]
    fn an_early_decision_must_agree_and_end_the_same_way() {
        let mut c = check(Some(alt("a")), Some(alt("a")), true);
        c.early = Some(EarlyCheck {
            decided: Some(alt("a")),
            same: true,
            completed: true,
            failure: None,
        });
        assert!(c.ok());
        c.early = Some(EarlyCheck {
            decided: Some(alt("b")),
            same: false,
            completed: true,
            failure: None,
        });
        assert!(!c.ok());
        c.early = Some(EarlyCheck {
            decided: Some(alt("a")),
            same: true,
            completed: false,
            failure: Some("time bound".into()),
        });
        assert!(!c.ok());
    }

    #[test]
    fn an_alternative_no_scenario_expects_is_not_covered() {
        let covered = alt_row("a", vec![check(Some(alt("a")), Some(alt("a")), true)]);
        let t = task(vec![covered.clone(), alt_row("b", Vec::new())], Vec::new());
        assert!(!t.ok());
        let t = task(vec![covered], Vec::new());
        assert!(t.ok());
        let mission = MissionRow {
            name: "m".into(),
            dir: PathBuf::from("missions/m"),
            problem: None,
            expect_problems: Vec::new(),
            selection: Some(SelectionTime::SynthesisTime),
            tasks: vec![t],
            scenarios: 1,
        };
        assert!(mission.ok());
        let table = Table2 {
            missions_dir: PathBuf::from("missions"),
            missions: vec![mission.clone()],
            decide_early: false,
            runs: 1,
            workers: 1,
            wall: Duration::ZERO,
        };
        assert!(table.ok());
        let text = table.render();
        assert!(text.contains("m — ok"), "{text}");
        assert!(text.contains("synthesis time (record only)"), "{text}");
        let broken = MissionRow {
            problem: Some("the folder does not load:\nmap.yaml:3:1: bad".into()),
            scenarios: 0,
            ..mission
        };
        assert!(!broken.ok());
        let table = Table2 {
            missions: vec![broken],
            ..table
        };
        let text = table.render();
        assert!(!table.ok());
        assert!(
            text.contains("cannot run: the folder does not load:"),
            "{text}"
        );
        assert!(text.contains("    map.yaml:3:1: bad"), "{text}");
        assert!(text.contains("alternatives: a (1)"), "{text}");
    }
}
