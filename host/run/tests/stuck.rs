//! A run says why it is stuck. Lab-sample logistics, copied into a temp
//! dir, in a scenario whose nurse never deposits the sample (it is in the
//! analyzer already, so her `deposit` never becomes possible): the
//! transporter waits for the event `sample-deposited` until the mission's
//! time bound, and the failure names every coalition robot's wait; with
//! the human task's `timeout_s`, the transporter fails the task itself;
//! `explain_every` names every robot's activity every N simulated seconds.
//! Embedded, lock-step runs: deterministic.

use std::path::{Path, PathBuf};

use adaptask_run::{EmbeddedRun, RunConfig, RunReport};

mod common;
use common::copy_dir;

/// Replaces `from` (which must be there) by `to` in `file`.
fn edit(file: &Path, from: &str, to: &str) {
    let text = std::fs::read_to_string(file).expect("read");
    assert!(text.contains(from), "{} has no `{from}`", file.display());
    std::fs::write(file, text.replacen(from, to, 1)).expect("write");
}

/// A copy of lab-sample logistics with a time bound of `bound_s` and, when
/// given, `timeout_s` on the nurse's `deposit_sample`; its scenario
/// `never-deposited.yaml` is technician-present with the sample in the
/// analyzer from the start.
fn lab_mission(dir: &Path, bound_s: u32, timeout_s: Option<u32>) -> (PathBuf, PathBuf) {
    let source = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../missions/lab-sample-logistics");
    let mission = dir.join("lab-sample-logistics");
    copy_dir(&source, &mission);
    let file = mission.join("mission.yaml");
    edit(
        &file,
        "time_bound_s: 1800",
        &format!("time_bound_s: {bound_s}"),
    );
    if let Some(t) = timeout_s {
        edit(
            &file,
            "done_when: sample-deposited",
            &format!("done_when: sample-deposited\n          timeout_s: {t}"),
        );
    }
    let scenario = mission.join("scenarios/never-deposited.yaml");
    std::fs::copy(mission.join("scenarios/technician-present.yaml"), &scenario).expect("copy");
    edit(
        &scenario,
        "sample: { state: with-nurse, holder: nurse }",
        "sample: { state: in-analyzer, holder: analyzer }",
    );
    (mission, scenario)
}

fn run(mission: &Path, scenario: &Path, explain_every_s: Option<f64>) -> (RunReport, Vec<String>) {
    let mut config = RunConfig::new(mission);
    config.scenario = Some(scenario.to_path_buf());
    let mut run = EmbeddedRun::new(&config).expect("the run sets up");
    run.coordinator()
        .explain_every(explain_every_s)
        .expect("a positive period");
    let mut log = Vec::new();
    while run.outcome().is_none() {
        assert!(run.steps() < 100_000, "watchdog");
        run.step().expect("step");
        log.extend(
            run.coordinator()
                .log()
                .into_iter()
                .map(|l| format!("{:.2} {}", l.time_s, l.text)),
        );
    }
    (run.finish().expect("finish"), log)
}

#[test]
fn the_time_bound_names_every_coalition_robots_wait() {
    let dir = tempfile::tempdir().expect("temp dir");
    let (mission, scenario) = lab_mission(dir.path(), 300, None);
    let (report, _) = run(&mission, &scenario, None);
    let reason = report.failure.expect("the mission fails");
    assert_eq!(
        reason,
        "time bound of 300 s exceeded (a robot reported step 6001, 300.05 s): \
         lab_arm1 waits in unload_sample for transporter1's choice of an alternative since 0.2 s; \
         lab_rover1 waits in unload_sample for transporter1's choice of an alternative since 0.2 s; \
         transporter1 waits in close_drawer_after_deposit for event sample-deposited since 37.0 s (nurse's deposit_sample)"
    );
}

#[test]
fn a_human_tasks_timeout_fails_the_task_naming_task_event_and_timeout() {
    let dir = tempfile::tempdir().expect("temp dir");
    let (mission, scenario) = lab_mission(dir.path(), 1800, Some(20));
    let (report, _) = run(&mission, &scenario, None);
    assert_eq!(
        report.failure.as_deref(),
        Some(
            "robot `transporter1`: human task `deposit_sample` (nurse) timed out: no event `sample-deposited` within its timeout_s of 20 s"
        )
    );
}

#[test]
fn explain_names_every_robots_activity_every_period() {
    let dir = tempfile::tempdir().expect("temp dir");
    let (mission, scenario) = lab_mission(dir.path(), 300, None);
    let (_, log) = run(&mission, &scenario, Some(50.0));
    let explained: Vec<&String> = log.iter().filter(|l| l.contains(" explain: ")).collect();
    // Every 50 simulated seconds until the bound, one line per coalition
    // robot, by id; the waits keep the step they began at.
    let clauses = [
        "lab_arm1 waits in unload_sample for transporter1's choice of an alternative since 0.2 s",
        "lab_rover1 waits in unload_sample for transporter1's choice of an alternative since 0.2 s",
        "transporter1 waits in close_drawer_after_deposit for event sample-deposited since 37.0 s (nurse's deposit_sample)",
    ];
    let expected: Vec<String> = [50, 100, 150, 200, 250]
        .iter()
        .flat_map(|t| clauses.iter().map(move |c| format!("{t}.05 explain: {c}")))
        .collect();
    let explained: Vec<String> = explained.into_iter().cloned().collect();
    assert_eq!(explained, expected, "{log:#?}");
}
