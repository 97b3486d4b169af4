//! End to end through the product runtime: the food-delivery mission runs in
//! the rapier hospital with the coordinator, a robot host per robot, the real
//! trigger and skill plugins (sent to the robots by the coordinator, run in
//! the wasmtime sandbox), over the in-process bus, in lock step.

use adaptask_coordinator::DeployRequest;
use adaptask_protocol::TriggerOutcome;
use adaptask_robot::Happening;
use adaptask_run::{EmbeddedRun, RunReport};
use adaptask_tests::{WATCHDOG_STEPS, config, data, mission_dir, run_scenario};

const MISSION: &str = "food-delivery";

/// Every scenario of the mission and the alternative the paper's trigger
/// logic must select there (alternative 3 outranks alternative 2).
const EXPECTED: &[(&str, &str)] = &[
    ("self-sufficient.yaml", "tray_handover"),
    ("needs-help-alone.yaml", "assistant_places_meal"),
    ("bedridden-alone.yaml", "bed_table_service"),
    ("needs-help-with-visitor.yaml", "tray_handover"),
    ("bedridden-with-nurse.yaml", "tray_handover"),
    ("spare-robot-bedridden-alone.yaml", "bed_table_service"),
];

fn expected(scenario: &str) -> &'static str {
    EXPECTED
        .iter()
        .find(|(s, _)| *s == scenario)
        .map(|(_, a)| *a)
        .expect("scenario listed")
}

fn carrier_home(run: &EmbeddedRun) -> bool {
    let world = run.world();
    let home = world.map().places["home"];
    let (x, y, _) = world
        .pose(
            world
                .robot_index("turtlebot1")
                .expect("the carrier is in the world"),
        )
        .expect("pose");
    ((x - home.x).powi(2) + (y - home.y).powi(2)).sqrt() < 0.3
}

fn assert_completed(report: &RunReport, scenario: &str) {
    assert_eq!(report.failure, None, "{scenario}: {:#?}", report.happenings);
    assert!(
        report.completed,
        "{scenario}: stopped by the watchdog after {} steps: {:#?}",
        report.steps, report.happenings
    );
}

fn delivered(scenario: &str) -> (RunReport, EmbeddedRun) {
    let (report, run) = run_scenario(&config(MISSION, scenario));
    assert_completed(&report, scenario);
    assert_eq!(
        report.choices.get("deliver_meal").map(String::as_str),
        Some(expected(scenario)),
        "{scenario}"
    );
    assert!(carrier_home(&run), "{scenario}: the carrier is back home");
    (report, run)
}

fn chose(report: &RunReport) -> Vec<(String, TriggerOutcome)> {
    report
        .happenings
        .values()
        .flatten()
        .find_map(|h| match h {
            Happening::Chose { answers, .. } => Some(
                answers
                    .iter()
                    .map(|a| (a.alternative.clone(), a.outcome.clone()))
                    .collect(),
            ),
            _ => None,
        })
        .expect("a choice was made")
}

#[test]
fn every_scenario_file_has_an_expectation() {
    let mut files: Vec<String> = std::fs::read_dir(mission_dir(MISSION).join("scenarios"))
        .expect("scenarios folder")
        .map(|e| e.expect("entry").file_name().to_string_lossy().into_owned())
        .filter(|n| n.ends_with(".yaml"))
        .collect();
    files.sort();
    let mut listed: Vec<String> = EXPECTED.iter().map(|(s, _)| s.to_string()).collect();
    listed.sort();
    assert_eq!(files, listed);
}

#[test]
fn self_sufficient_patient_takes_the_meal_from_the_tray() {
    let (report, run) = delivered("self-sufficient.yaml");
    assert_eq!(run.world().object("meal"), Some(("taken", "inpatient")));
    assert_eq!(report.calls, [], "nobody needs calling");
}

#[test]
fn visitor_takes_the_meal_for_a_patient_who_needs_help() {
    let (_, run) = delivered("needs-help-with-visitor.yaml");
    assert_eq!(run.world().object("meal"), Some(("taken", "visitor")));
}

#[test]
fn nurse_takes_the_meal_for_a_bedridden_patient() {
    let (_, run) = delivered("bedridden-with-nurse.yaml");
    assert_eq!(meal_state(&run), "taken");
}

#[test]
fn assistant_robot_puts_the_meal_on_the_table_for_a_lone_patient_who_needs_help() {
    let (report, run) = delivered("needs-help-alone.yaml");
    assert_eq!(meal_state(&run), "on-table");
    assert_eq!(
        report.calls,
        [("turtlebot1".to_string(), "assistant_robot".to_string())]
    );
    // The assistant robot only moves once it knows the choice.
    let assistant = &report.happenings["turtlebot2"];
    let learnt = assistant
        .iter()
        .position(|h| matches!(h, Happening::Learnt { .. }))
        .expect("the assistant learnt the choice");
    let first_task = assistant
        .iter()
        .position(|h| matches!(h, Happening::Started { .. }))
        .expect("the assistant worked");
    assert!(learnt < first_task);
}

#[test]
fn assistant_robot_serves_a_lone_bedridden_patient_on_the_bed_table() {
    let (report, run) = delivered("bedridden-alone.yaml");
    assert_eq!(meal_state(&run), "on-bed-table");
    // Both alternative 2 and alternative 3 hold; the priority picks 3, and
    // the triggers after the first that holds are not evaluated.
    assert_eq!(
        chose(&report),
        [
            ("bed_table_service".to_string(), TriggerOutcome::Holds),
            (
                "assistant_places_meal".to_string(),
                TriggerOutcome::NotEvaluated
            ),
            ("tray_handover".to_string(), TriggerOutcome::NotEvaluated),
        ]
    );
}

#[test]
fn explain_evaluates_every_trigger() {
    let mut config = config(MISSION, "bedridden-alone.yaml");
    config.explain = true;
    let (report, _) = run_scenario(&config);
    assert_completed(&report, "bedridden-alone.yaml");
    assert_eq!(
        chose(&report),
        [
            ("bed_table_service".to_string(), TriggerOutcome::Holds),
            ("assistant_places_meal".to_string(), TriggerOutcome::Holds),
            ("tray_handover".to_string(), TriggerOutcome::DoesNotHold),
        ]
    );
    // Each evaluated trigger's reason reaches the robot's happening.
    let reasons: Vec<String> = report
        .happenings
        .values()
        .flatten()
        .find_map(|h| match h {
            Happening::Chose { answers, .. } => {
                Some(answers.iter().map(|a| a.reason.clone()).collect())
            }
            _ => None,
        })
        .unwrap_or_default();
    assert_eq!(reasons.len(), 3);
    for reason in &reasons {
        assert!(
            reason.starts_with("inpatient bedridden, alone in "),
            "{reason}"
        );
    }
}

fn started(run: &EmbeddedRun, robot: &str, task: &str) -> bool {
    run.robots()
        .iter()
        .filter(|r| r.id() == robot)
        .flat_map(|r| r.happenings())
        .any(|h| matches!(h, Happening::Started { task: t, .. } if t == task))
}

fn step_until(run: &mut EmbeddedRun, what: &str, done: impl Fn(&EmbeddedRun) -> bool) {
    while !done(run) {
        assert!(
            run.steps() < WATCHDOG_STEPS,
            "watchdog: {what} never happened"
        );
        run.step().expect("the run steps");
    }
}

fn deploy_request(file: &std::path::Path) -> DeployRequest {
    DeployRequest {
        path: file.to_path_buf(),
        yaml: std::fs::read_to_string(file).expect("alternative file"),
        plugins: Vec::new(),
    }
}

/// The paper's hot deployment: the mission starts with alternatives 1 and 2;
/// alternative 3 is deployed while the carrier drives to the room, and it is
/// the one selected.
#[test]
fn an_alternative_deployed_while_the_carrier_drives_is_selected() {
    let mut config = config(MISSION, "bedridden-alone.yaml");
    config.without = vec!["bed_table_service".into()];
    let mut run = EmbeddedRun::new(&config).expect("run");
    step_until(&mut run, "the carrier drives to the room", |run| {
        started(run, "turtlebot1", "navigate_to_room")
    });
    let file = mission_dir(MISSION).join("alternatives/bed_table_service.yaml");
    let report = run
        .coordinator()
        .deploy(deploy_request(&file))
        .expect("the deploy is accepted");
    assert!(
        report.to_string().contains("bed_table_service"),
        "the report names the alternative: {report}"
    );
    let report = run.run(WATCHDOG_STEPS).expect("run");
    assert_completed(&report, "bedridden-alone.yaml (hot deployed)");
    assert_eq!(report.choices["deliver_meal"], "bed_table_service");
    assert_eq!(meal_state(&run), "on-bed-table");
}

#[test]
fn a_deploy_after_the_decision_is_refused_and_changes_nothing() {
    let mut config = config(MISSION, "needs-help-alone.yaml");
    config.without = vec!["bed_table_service".into()];
    let mut run = EmbeddedRun::new(&config).expect("run");
    step_until(&mut run, "the carrier decides", |run| {
        run.robots()
            .iter()
            .flat_map(|r| r.happenings())
            .any(|h| matches!(h, Happening::Chose { .. }))
    });
    let before = serde_json::to_value(run.coordinator().status()).expect("status json");
    let file = mission_dir(MISSION).join("alternatives/bed_table_service.yaml");
    let error = run
        .coordinator()
        .deploy(deploy_request(&file))
        .expect_err("refused");
    assert!(
        error.to_string().contains("already been decided"),
        "the reason says why: {error}"
    );
    let after = serde_json::to_value(run.coordinator().status()).expect("status json");
    assert_eq!(before, after, "a refused deploy changes nothing");
    let report = run.run(WATCHDOG_STEPS).expect("run");
    assert_completed(&report, "needs-help-alone.yaml");
    assert_eq!(report.choices["deliver_meal"], "assistant_places_meal");
}

#[test]
fn a_trapping_trigger_is_reported_and_the_next_holding_alternative_is_chosen() {
    let config = config(MISSION, "needs-help-alone.yaml");
    let mut run = EmbeddedRun::new(&config).expect("run");
    step_until(&mut run, "the carrier sets off", |run| {
        started(run, "turtlebot1", "navigate_to_kitchen")
    });
    let trap = adaptask_plugin_artifacts::by_name("fault-trap").expect("the trap fault is built");
    let mut request = deploy_request(&data("alternatives/trapping_first.yaml"));
    request.plugins = vec![("fault-trap".into(), trap.bytes().expect("bytes"))];
    run.coordinator()
        .deploy(request)
        .expect("the faulty alternative deploys (its component conforms)");
    let report = run.run(WATCHDOG_STEPS).expect("run");
    assert_completed(&report, "needs-help-alone.yaml with a trapping trigger");
    assert_eq!(report.choices["deliver_meal"], "assistant_places_meal");
    let answers = chose(&report);
    assert_eq!(answers[0].0, "trapping_first");
    assert!(
        matches!(&answers[0].1, TriggerOutcome::Error(e) if e.contains("trap") || e.contains("panic")),
        "the trap is reported: {answers:?}"
    );
}

#[test]
fn a_mission_run_is_deterministic() {
    let (a, run_a) = run_scenario(&config(MISSION, "bedridden-alone.yaml"));
    let (b, run_b) = run_scenario(&config(MISSION, "bedridden-alone.yaml"));
    assert_eq!(a.happenings, b.happenings);
    assert_eq!(a.steps, b.steps);
    assert_eq!(run_a.world().trace_text(), run_b.world().trace_text());
}

#[test]
fn no_applicable_alternative_fails_the_mission_with_that_reason() {
    // Without the default (tray handover) and alternative 2, a patient who
    // needs help is served by no alternative: alternative 3 is for
    // bedridden patients only.
    let mut config = config(MISSION, "needs-help-alone.yaml");
    config.without = vec!["tray_handover".into(), "assistant_places_meal".into()];
    let (report, run) = run_scenario(&config);
    assert!(!report.completed);
    let reason = report.failure.clone().unwrap_or_default();
    assert!(
        reason.contains("no applicable alternative for `deliver_meal`"),
        "{reason}"
    );
    // Nothing hangs: every robot ended (the carrier failed, the others were cancelled).
    for robot in run.robots() {
        assert!(
            robot.phase().is_final(),
            "{}: {:?}",
            robot.id(),
            robot.phase()
        );
    }
}

/// The meal's state at the end of `run`.
fn meal_state(run: &EmbeddedRun) -> &str {
    run.world().object("meal").map_or("", |(state, _)| state)
}
