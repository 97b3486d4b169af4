//! End to end through the product runtime: the medicine-logistics mission
//! runs in the simulated pharmacy and ward with the coordinator, a robot
//! host per robot and the real trigger and skill plugins, in lock step.
//! Every scenario completes and chooses what its `expect:` says; every
//! trigger is evaluated as a component against the scenario's world
//! (`--explain`): the expected alternative's trigger holds, the
//! higher-priority ones do not. Then the world shows where the medicine went.

use adaptask_robot::Happening;
use adaptask_run::{EmbeddedRun, RunReport};
use adaptask_tests::{
    assert_scenarios_listed_and_alternatives_expected, effect_mismatches, robot_at, run_expecting,
    verdict_mismatches,
};

const MISSION: &str = "medicine-logistics";

/// The scenario files, one test each below.
const SCENARIOS: &[&str] = &[
    "assisted-dispensing.yaml",
    "nurse-awaited-default.yaml",
    "nurse-present.yaml",
    "robot-dispenses.yaml",
];

/// Runs `scenario` against its `expect:` and checks every trigger's verdict
/// there: those of `holding` hold, those of `erring` err, every other does not hold.
fn run(scenario: &str, holding: &[&str], erring: &[&str]) -> (RunReport, EmbeddedRun) {
    let (report, run) = run_expecting(MISSION, scenario).unwrap_or_else(|e| panic!("{e}"));
    let wrong = verdict_mismatches(MISSION, scenario, holding, erring);
    assert!(wrong.is_empty(), "{wrong:#?}");
    (report, run)
}

/// The prescription's state and holder now.
fn prescription(run: &EmbeddedRun) -> (String, String) {
    run.world()
        .state()
        .objects()
        .iter()
        .find(|o| o.name.as_str() == "prescription")
        .map(|o| (o.state.as_str().to_string(), o.holder.as_str().to_string()))
        .expect("the prescription is in the world")
}

fn did(report: &RunReport, robot: &str, task: &str) -> bool {
    report.happenings[robot]
        .iter()
        .any(|h| matches!(h, Happening::Finished { task: t, success: true, .. } if t == task))
}

/// The courier's main plan ran to its end: the storage arm loaded its
/// drawer, it locked it, logged the delivery and is back at the pharmacy
/// with its drawer locked.
fn courier_done(report: &RunReport, run: &EmbeddedRun, scenario: &str) {
    assert!(
        robot_at(run.world(), "courier1", "pharmacy", 0.3),
        "{scenario}: the courier is back at the pharmacy"
    );
    for (robot, task) in [
        ("pharmacy_arm", "put_in_drawer"),
        ("courier1", "wait_drawer_loaded"),
        ("courier1", "lock_drawer"),
        ("courier1", "log_delivery"),
    ] {
        assert!(did(report, robot, task), "{scenario}: {robot} did `{task}`");
    }
    let wrong = effect_mismatches(
        run.world(),
        &[("locked_drawer", Some("courier1"), "closed")],
    );
    assert!(wrong.is_empty(), "{scenario}: {wrong:?}");
}

#[test]
fn the_scenarios_cover_every_alternative() {
    assert_scenarios_listed_and_alternatives_expected(MISSION, SCENARIOS);
}

#[test]
fn the_courier_dispenses_to_an_independent_patient_and_watches_the_intake() {
    // The nurse in the room would do too, but the courier's own dispensing comes first.
    let (report, run) = run(
        "robot-dispenses.yaml",
        &["robot_dispenses", "nurse_dispenses"],
        &[],
    );
    assert_eq!(prescription(&run), ("taken".into(), "inpatient".into()));
    assert_eq!(report.calls, [], "nobody needs calling");
    courier_done(&report, &run, "robot-dispenses.yaml");
}

#[test]
fn a_nurse_in_the_room_takes_the_medicine_from_the_drawer() {
    let (report, run) = run("nurse-present.yaml", &["nurse_dispenses"], &[]);
    assert_eq!(prescription(&run), ("with-nurse".into(), "nurse".into()));
    courier_done(&report, &run, "nurse-present.yaml");
}

#[test]
fn the_dispensing_assistant_serves_a_patient_who_needs_help_alone() {
    let (report, run) = run("assisted-dispensing.yaml", &["assisted_dispensing"], &[]);
    assert_eq!(
        report.calls,
        [("courier1".to_string(), "dispensing_assistant".to_string())]
    );
    // The assistant took the medicine from the drawer and put the pills on
    // the bedside table, where the patient took them.
    for task in ["assistant_takes_medicine", "give_pills_and_water"] {
        assert!(did(&report, "helper1", task), "the assistant did `{task}`");
    }
    assert_eq!(prescription(&run), ("taken".into(), "inpatient".into()));
    assert!(
        robot_at(run.world(), "helper1", "assistant_dock", 0.3),
        "the assistant went back to its dock"
    );
    courier_done(&report, &run, "assisted-dispensing.yaml");
}

#[test]
fn with_no_record_and_no_nurse_the_default_waits_for_a_nurse() {
    // The two triggers that read the patient's mobility find no record and
    // err (counted as not holding); the nurse's finds nobody. The default
    // runs, and the nurse who comes in after the decision takes the medicine.
    let (report, run) = run(
        "nurse-awaited-default.yaml",
        &[],
        &["assisted_dispensing", "robot_dispenses"],
    );
    assert_eq!(prescription(&run), ("with-nurse".into(), "nurse".into()));
    courier_done(&report, &run, "nurse-awaited-default.yaml");
}
