//! A coordinator that dies and starts again mid-mission, in the embedded
//! (lock-step, deterministic) run: the robots keep running while it is
//! away, the new coordinator resumes from the run's journal, the robots
//! rejoin, and the mission completes with the choice an undisturbed run
//! makes, with nothing assigned again.

use adaptask_coordinator::{JournalOptions, LogLine};
use adaptask_run::{EmbeddedRun, RunConfig};

mod common;
use common::started;

/// Steps after which a test gives up (a watchdog, not a time limit).
const WATCHDOG: u64 = 60_000;

fn config(scenario: &str, state: Option<&std::path::Path>) -> RunConfig {
    let mission =
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../missions/food-delivery");
    let mut config = RunConfig::new(&mission);
    config.scenario = Some(mission.join("scenarios").join(scenario));
    config.journal = state.map(|dir| JournalOptions {
        dir: Some(dir.to_path_buf()),
        ..JournalOptions::default()
    });
    config
}

fn texts(lines: &[LogLine]) -> Vec<String> {
    lines
        .iter()
        .map(|l| match &l.robot {
            Some(robot) => format!("{robot}: {}", l.text),
            None => l.text.clone(),
        })
        .collect()
}

/// Runs `scenario` restarting the coordinator once, `at` steps after the
/// coalition formed; returns the report, the log after the restart and the
/// coalition's robots.
fn restarted_at(scenario: &str, at: u64) -> (adaptask_run::RunReport, Vec<String>, Vec<String>) {
    let state = tempfile::tempdir().expect("a state directory");
    let mut run = EmbeddedRun::new(&config(scenario, Some(state.path()))).expect("run");
    while run.coordinator().coalition().is_none() {
        assert!(
            run.steps() < WATCHDOG,
            "watchdog: the coalition never formed"
        );
        run.step().expect("step");
    }
    let coalition = run.coordinator().coalition().cloned();
    let robots = coalition
        .iter()
        .flat_map(|c| c.roles().into_values())
        .collect();
    for _ in 0..at {
        if run.outcome().is_some() {
            break;
        }
        run.step().expect("step");
    }
    let before = run.coordinator().log();
    assert!(
        run.outcome().is_none(),
        "the mission ended before the restart at {at}: {:?}",
        texts(&before)
    );
    run.restart_coordinator().expect("the coordinator restarts");
    let report = run.run(WATCHDOG).expect("run");
    let after = texts(&run.coordinator().log());
    assert_eq!(
        run.coordinator().coalition().map(|c| c.roles()),
        coalition.map(|c| c.roles()),
        "the same coalition after the restart at {at}:\n{}",
        after.join("\n")
    );
    (report, after, robots)
}

#[test]
fn a_coordinator_restarted_at_any_moment_goes_on_where_the_robots_are() {
    let scenario = "bedridden-alone.yaml";
    let undisturbed = EmbeddedRun::new(&config(scenario, None))
        .expect("run")
        .run(WATCHDOG)
        .expect("run");
    assert!(undisturbed.completed, "{:?}", undisturbed.failure);
    let steps = undisturbed.steps;
    // Twelve moments from the coalition's forming to just before the end.
    for k in 0..12 {
        let at = 1 + k * steps / 13;
        let (report, after, robots) = restarted_at(scenario, at);
        let log = after.join("\n");
        assert!(
            report.completed,
            "restarted {at} steps after forming: {:?}\n{log}",
            report.failure
        );
        assert_eq!(
            report.choices, undisturbed.choices,
            "the same choices when restarted at {at}:\n{log}"
        );
        assert!(
            log.contains("its robots are asked to rejoin") && log.contains("reconciled: "),
            "restarted at {at}: the log says it resumed and reconciled:\n{log}"
        );
        for robot in &robots {
            assert!(
                log.contains(&format!("{robot}: rejoined as `")),
                "{robot} rejoined after the restart at {at}:\n{log}"
            );
        }
        assert!(
            !log.contains("assigned: ") && !log.contains("assignment re-sent"),
            "nothing is assigned again after the restart at {at}:\n{log}"
        );
    }
}

#[test]
fn a_coordinator_without_a_journal_cannot_restart() {
    let mut run = EmbeddedRun::new(&config("bedridden-alone.yaml", None)).expect("run");
    let error = run.restart_coordinator().expect_err("refused").to_string();
    assert!(error.contains("only with a journal"), "{error}");
    let report = run.run(WATCHDOG).expect("the run goes on");
    assert!(report.completed, "{:?}", report.failure);
}

#[test]
fn a_coordinator_restarted_after_a_replacement_keeps_the_replacement() {
    // The assistant is lost while it drives; the spare takes its role;
    // the coordinator restarts at moments from just after the replacement
    // (the spare still fetching its plans) to well after it.
    for after in [0, 1, 3, 10, 40, 200] {
        let state = tempfile::tempdir().expect("a state directory");
        let mut run = EmbeddedRun::new(&config(
            "spare-robot-bedridden-alone.yaml",
            Some(state.path()),
        ))
        .expect("run");
        let step = |run: &mut EmbeddedRun, what: &str| {
            assert!(run.steps() < WATCHDOG, "watchdog: never {what}");
            assert!(run.outcome().is_none(), "ended before {what}");
            run.step().expect("step");
        };
        while !started(&run, "turtlebot2", "navigate_to_room") {
            step(&mut run, "the assistant drives");
        }
        for _ in 0..40 {
            step(&mut run, "the assistant drives on");
        }
        assert!(run.drop_robot("turtlebot2"));
        let replaced = |run: &mut EmbeddedRun| {
            run.coordinator()
                .plans()
                .and_then(|p| p.coalition.get("assistant_robot").cloned())
                == Some("turtlebot5".to_string())
        };
        while !replaced(&mut run) {
            step(&mut run, "the spare takes the role");
        }
        for _ in 0..after {
            step(&mut run, "the spare runs");
        }
        run.restart_coordinator().expect("restarts");
        let report = run.run(WATCHDOG).expect("run");
        let log = texts(&run.coordinator().log()).join("\n");
        assert!(
            report.completed,
            "restarted {after} steps after the replacement: {:?}\n{log}",
            report.failure
        );
        assert_eq!(
            report.choices.get("deliver_meal").map(String::as_str),
            Some("bed_table_service"),
            "{log}"
        );
        assert_eq!(
            run.coordinator().reconciled(),
            Some(true),
            "every coalition robot rejoined, {after} steps after the replacement:\n{log}"
        );
        assert!(
            log.contains("turtlebot5: rejoined as `assistant_robot`"),
            "{log}"
        );
    }
}

/// bedridden-alone without bed_table_service, journaled in `state`, run
/// until every robot holds its plans; then bed_table_service is deployed
/// and answered.
fn deployed_when_ready(
    state: &std::path::Path,
) -> (EmbeddedRun, adaptask_coordinator::DeployReport) {
    let mut config = config("bedridden-alone.yaml", Some(state));
    config.without = vec!["bed_table_service".to_string()];
    let mut run = EmbeddedRun::new(&config).expect("run");
    while !run.coordinator().all_ready() {
        assert!(run.steps() < WATCHDOG, "watchdog: never ready");
        run.step().expect("step");
    }
    let path = config
        .mission_dir
        .join("alternatives/bed_table_service.yaml");
    let yaml = std::fs::read_to_string(&path).expect("the alternative");
    let report = run
        .coordinator()
        .deploy(adaptask_coordinator::DeployRequest {
            path,
            yaml,
            plugins: Vec::new(),
        })
        .expect("the deploy is answered");
    (run, report)
}

#[test]
fn a_deploy_answered_before_the_restart_is_still_selected_after_it() {
    let state = tempfile::tempdir().expect("a state directory");
    let (mut run, _) = deployed_when_ready(state.path());
    // Killed between the deploy's answer and the decision.
    for _ in 0..20 {
        run.step().expect("step");
    }
    assert!(run.report().choices.is_empty(), "not decided yet");
    run.restart_coordinator().expect("restarts");
    let report = run.run(WATCHDOG).expect("run");
    let log = texts(&run.coordinator().log()).join("\n");
    assert!(report.completed, "{:?}\n{log}", report.failure);
    assert!(
        log.contains("1 deploy and 0 retracts applied"),
        "the journaled deploy is applied:\n{log}"
    );
    assert_eq!(
        report.choices.get("deliver_meal").map(String::as_str),
        Some("bed_table_service"),
        "the deployed alternative is selected:\n{log}"
    );
}

#[test]
fn a_deploy_whose_plan_updates_died_with_the_coordinator_reaches_the_robots_after_the_restart() {
    let state = tempfile::tempdir().expect("a state directory");
    let (mut run, report) = deployed_when_ready(state.path());
    let updated: Vec<String> = report.updated.iter().map(|u| u.robot.clone()).collect();
    assert!(!updated.is_empty(), "the deploy updates robots");
    // Killed right after the answer: its plan updates and plugin offers
    // never leave.
    let lost = run.crash_coordinator().expect("restarts");
    assert!(lost >= updated.len(), "{lost} messages lost");
    let report = run.run(WATCHDOG).expect("run");
    let log = texts(&run.coordinator().log()).join("\n");
    assert!(report.completed, "{:?}\n{log}", report.failure);
    for robot in &updated {
        assert!(
            log.contains(&format!("{robot}: holds plan revision 1, not revision 2")),
            "{robot} is sent its plans again:\n{log}"
        );
    }
    assert_eq!(
        report.choices.get("deliver_meal").map(String::as_str),
        Some("bed_table_service"),
        "the deployed alternative is selected:\n{log}"
    );
    assert!(
        !log.contains("assigned: "),
        "nothing is assigned again:\n{log}"
    );
}
