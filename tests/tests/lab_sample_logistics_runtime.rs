//! End to end through the product runtime: the lab-sample-logistics mission
//! runs in the simulated ward and laboratory with the coordinator, a robot
//! host per robot and the real trigger and skill plugins, in lock step.
//! Every scenario completes and chooses what its `expect:` says; every
//! trigger is evaluated as a component against the scenario's world
//! (`--explain`): the expected alternative's trigger holds, the
//! higher-priority ones do not. Then the world shows where the sample went.

use adaptask_robot::Happening;
use adaptask_run::{EmbeddedRun, RunReport};
use adaptask_tests::{
    assert_scenarios_listed_and_alternatives_expected, effect_mismatches, robot_at, run_expecting,
    verdict_mismatches,
};

const MISSION: &str = "lab-sample-logistics";

/// The scenario files, one test each below.
const SCENARIOS: &[&str] = &[
    "assistant-free.yaml",
    "lab-arm-free.yaml",
    "technician-awaited-default.yaml",
    "technician-present.yaml",
];

/// Runs `scenario` against its `expect:` and checks every trigger's verdict
/// there: those of `holding` hold, every other does not.
fn run(scenario: &str, holding: &[&str]) -> (RunReport, EmbeddedRun) {
    let (report, run) = run_expecting(MISSION, scenario).unwrap_or_else(|e| panic!("{e}"));
    let wrong = verdict_mismatches(MISSION, scenario, holding, &[]);
    assert!(wrong.is_empty(), "{wrong:#?}");
    (report, run)
}

/// The sample's state and holder now.
fn sample(run: &EmbeddedRun) -> (String, String) {
    run.world()
        .state()
        .objects()
        .iter()
        .find(|o| o.name.as_str() == "sample")
        .map(|o| (o.state.as_str().to_string(), o.holder.as_str().to_string()))
        .expect("the sample is in the world")
}

fn finished(report: &RunReport, robot: &str, task: &str) -> Option<u64> {
    report.happenings[robot].iter().find_map(|h| match h {
        Happening::Finished {
            step,
            task: t,
            success: true,
        } if t == task => Some(*step),
        _ => None,
    })
}

/// The transporter's main plan ran to its end: the nurse deposited the
/// sample, the pickup and the delivery were logged, it is back at its dock
/// and its drawer is closed.
fn transporter_done(report: &RunReport, run: &EmbeddedRun, scenario: &str) {
    assert!(
        robot_at(run.world(), "transporter1", "transporter_dock", 0.3),
        "{scenario}: the transporter is back at its dock"
    );
    for task in ["close_drawer_after_deposit", "log_pickup", "log_delivery"] {
        assert!(
            finished(report, "transporter1", task).is_some(),
            "{scenario}: the transporter did `{task}`"
        );
    }
    let wrong = effect_mismatches(
        run.world(),
        &[("locked_drawer", Some("transporter1"), "closed")],
    );
    assert!(wrong.is_empty(), "{scenario}: {wrong:?}");
}

#[test]
fn the_scenarios_cover_every_alternative() {
    assert_scenarios_listed_and_alternatives_expected(MISSION, SCENARIOS);
}

#[test]
fn a_free_arm_picks_scans_and_loads_the_sample() {
    // The technician at the desk would do too, but the arm comes first.
    let (report, run) = run(
        "lab-arm-free.yaml",
        &["lab_arm_unloads", "technician_unloads"],
    );
    assert_eq!(sample(&run), ("in-analyzer".into(), "analyzer".into()));
    assert_eq!(report.calls, [], "nobody needs calling");
    transporter_done(&report, &run, "lab-arm-free.yaml");
}

#[test]
fn a_technician_at_the_desk_takes_the_sample() {
    // The lab assistant is free too, but the technician comes first.
    let (report, run) = run(
        "technician-present.yaml",
        &["technician_unloads", "assistant_robot_unloads"],
    );
    assert_eq!(
        sample(&run),
        ("with-technician".into(), "technician".into())
    );
    assert_eq!(report.calls, [], "nobody needs calling");
    transporter_done(&report, &run, "technician-present.yaml");
}

#[test]
fn the_lab_assistant_takes_the_sample_to_the_arm_and_the_transporter_leaves_early() {
    let (report, run) = run("assistant-free.yaml", &["assistant_robot_unloads"]);
    assert_eq!(sample(&run), ("picked".into(), "lab_rover1".into()));
    assert_eq!(
        report.calls,
        [("transporter1".to_string(), "lab_assistant".to_string())]
    );
    assert!(
        robot_at(run.world(), "lab_rover1", "arm_station", 0.3),
        "the assistant brought the sample to the arm"
    );
    transporter_done(&report, &run, "assistant-free.yaml");
    // `leaves_early`: the transporter logged the delivery before the
    // assistant reached the arm.
    let logged = finished(&report, "transporter1", "log_delivery").expect("logged");
    let at_arm = finished(&report, "lab_rover1", "assistant_to_arm_tray").expect("at the arm");
    assert!(
        logged < at_arm,
        "logged at step {logged}, at the arm at {at_arm}"
    );
}

#[test]
fn with_nobody_free_the_default_waits_for_a_technician() {
    // No trigger holds: the default runs, and the technician who comes in
    // after the decision takes the sample.
    let (report, run) = run("technician-awaited-default.yaml", &[]);
    assert_eq!(
        sample(&run),
        ("with-technician".into(), "technician".into())
    );
    transporter_done(&report, &run, "technician-awaited-default.yaml");
}
