//! End to end: the food-delivery mission's synthesized local plans run in the
//! rapier hospital world, with the real trigger and skill plugins in the
//! wasmtime sandbox. Each scenario must end with the expected alternative
//! chosen, the meal where that alternative puts it, and every robot done.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::sync::{Arc, Mutex};

use adaptask_mission::{form, load, synthesize};
use adaptask_plugin_host::{HostConfig, PluginHost};
use adaptask_sim::load_world;
use adaptask_sim_ipc::{EventKind, ObjectStatus};
use adaptask_tests::knowledge::clinical_records;
use adaptask_tests::{Happening, MissionRun, RunReport};

/// Every scenario of the mission and the alternative the paper's trigger
/// logic must select there (alternative 3 outranks alternative 2).
const EXPECTED: &[(&str, &str)] = &[
    ("self-sufficient.yaml", "tray_handover"),
    ("needs-help-alone.yaml", "assistant_places_meal"),
    ("bedridden-alone.yaml", "bed_table_service"),
    ("needs-help-with-visitor.yaml", "tray_handover"),
    ("bedridden-with-nurse.yaml", "tray_handover"),
];

/// Simulation steps (dt = 0.05 s) after which a run counts as stuck: a
/// watchdog, far above the ~6,000 steps the longest scenario needs.
const WATCHDOG_STEPS: u64 = 40_000;

fn mission_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../missions/food-delivery")
}

struct Outcome {
    report: RunReport,
    meal: (ObjectStatus, String),
    trace: String,
    carrier_home: bool,
}

fn run(scenario: &str) -> Outcome {
    let dir = mission_dir();
    let folder = load(&dir).expect("mission loads");
    let coalition = form(&folder).expect("coalition forms");
    let plans = synthesize(&folder, &coalition);
    let world = load_world(&dir, &dir.join("scenarios").join(scenario)).expect("world builds");
    let records = clinical_records(&world);
    let world = Arc::new(Mutex::new(world));
    let host = PluginHost::new(HostConfig::default()).expect("plugin host");
    let bytes = |name: &str| adaptask_plugin_artifacts::by_name(name).and_then(|p| p.bytes().ok());
    let human_events = BTreeMap::from([
        ("place_on_tray".to_string(), EventKind::MealLoaded),
        ("take_from_tray".to_string(), EventKind::MealTaken),
    ]);
    let knowledge = || adaptask_plugin_host::memory::MemoryKnowledge::with_facts(records.facts());
    let report = MissionRun::new(
        &folder,
        &plans,
        &host,
        &bytes,
        world.clone(),
        human_events,
        &knowledge,
    )
    .run(WATCHDOG_STEPS);
    let world = adaptask_tests::sim_services::lock(&world);
    let (status, holder) = world.meal_status();
    let carrier = coalition.robot_of("carrier").expect("carrier").to_string();
    let home = folder.map.places["home"];
    let (x, y, _) = world
        .pose(world.robot_index(&carrier).expect("carrier in the world"))
        .expect("pose");
    Outcome {
        meal: (status, holder.to_string()),
        trace: world.trace_text().to_string(),
        carrier_home: ((x - home.x).powi(2) + (y - home.y).powi(2)).sqrt() < 0.3,
        report,
    }
}

fn expected(scenario: &str) -> &'static str {
    EXPECTED
        .iter()
        .find(|(s, _)| *s == scenario)
        .map(|(_, a)| *a)
        .expect("scenario listed")
}

fn assert_delivered(scenario: &str) -> Outcome {
    let outcome = run(scenario);
    let report = &outcome.report;
    assert_eq!(report.failure, None, "{scenario}: {:#?}", report.happenings);
    assert!(
        report.completed,
        "{scenario}: stopped by the watchdog after {} steps: {:#?}",
        report.steps, report.happenings
    );
    assert_eq!(
        report.choices.get("deliver_meal").map(String::as_str),
        Some(expected(scenario)),
        "{scenario}"
    );
    assert!(outcome.carrier_home, "{scenario}: the carrier is back home");
    outcome
}

#[test]
fn every_scenario_file_has_an_expectation() {
    let mut files: Vec<String> = std::fs::read_dir(mission_dir().join("scenarios"))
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
    let outcome = assert_delivered("self-sufficient.yaml");
    assert_eq!(outcome.meal, (ObjectStatus::Taken, "inpatient".into()));
    assert_eq!(outcome.report.calls, [], "nobody needs calling");
}

#[test]
fn visitor_takes_the_meal_for_a_patient_who_needs_help() {
    let outcome = assert_delivered("needs-help-with-visitor.yaml");
    assert_eq!(outcome.meal, (ObjectStatus::Taken, "visitor".into()));
}

#[test]
fn nurse_takes_the_meal_for_a_bedridden_patient() {
    let outcome = assert_delivered("bedridden-with-nurse.yaml");
    assert_eq!(outcome.meal.0, ObjectStatus::Taken);
}

#[test]
fn assistant_robot_puts_the_meal_on_the_table_for_a_lone_patient_who_needs_help() {
    let outcome = assert_delivered("needs-help-alone.yaml");
    assert_eq!(outcome.meal.0, ObjectStatus::OnTable);
    assert_eq!(
        outcome.report.calls,
        [("turtlebot1".to_string(), "assistant_robot".to_string())]
    );
}

#[test]
fn assistant_robot_serves_a_lone_bedridden_patient_on_the_bed_table() {
    let outcome = assert_delivered("bedridden-alone.yaml");
    assert_eq!(outcome.meal.0, ObjectStatus::OnBedTable);
    // Both alternative 2 and alternative 3 hold; the priority picks 3.
    let chose = outcome
        .report
        .happenings
        .iter()
        .find_map(|h| match h {
            Happening::Chose { triggers, .. } => Some(triggers.clone()),
            _ => None,
        })
        .expect("a choice was made");
    assert_eq!(
        chose,
        [
            ("bed_table_service".to_string(), true),
            ("assistant_places_meal".to_string(), true),
            ("tray_handover".to_string(), false),
        ]
    );
}

#[test]
fn the_assistant_robot_only_moves_after_the_choice() {
    let outcome = assert_delivered("needs-help-alone.yaml");
    let happenings = &outcome.report.happenings;
    let chose_at = happenings
        .iter()
        .position(|h| matches!(h, Happening::Chose { .. }))
        .expect("chose");
    let first_assistant_task = happenings
        .iter()
        .position(|h| matches!(h, Happening::Started { robot, .. } if robot == "turtlebot2"))
        .expect("the assistant worked");
    assert!(first_assistant_task > chose_at);
}

#[test]
fn a_mission_run_is_deterministic() {
    let a = run("bedridden-alone.yaml");
    let b = run("bedridden-alone.yaml");
    assert_eq!(a.report.happenings, b.report.happenings);
    assert_eq!(a.trace, b.trace);
}
