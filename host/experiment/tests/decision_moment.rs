//! The expected alternative is the decision table's answer for the world at
//! the moment of the decision, not for the scenario's people once all their
//! moves are made.

use std::path::{Path, PathBuf};

use adaptask_experiment::{
    CaseOutcome, Expected, ExperimentOptions, ExperimentSpec, load_folder, read_cases_dir,
    run_experiment,
};

fn mission() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../missions/food-delivery")
}

/// A patient who needs help, alone when the carrier decides; a visitor walks
/// in long after (at 2,000 s, past the mission's end).
const LATE_VISITOR: &str = "\
description: Needs help, alone at the decision; a visitor comes much later.
seed: 14
robots:
  turtlebot1: { place: home }
  turtlebot2: { place: assistant_dock, theta: 3.14 }
  turtlebot3: { x: 1.8, y: -5.8, theta: 0.0 }
  turtlebot4: { x: -1.0, y: -2.3, theta: 0.0 }
people:
  - id: kitchen_assistant
    kind: kitchen_assistant
    position: { x: -1.45, y: -7.72 }
  - id: inpatient
    kind: inpatient
    state: needs-help
    posture: by-table
    position: { x: 0.05, y: 6.04 }
  - id: visitor
    kind: visitor
    place: patient_room_door
    schedule:
      - { at_s: 2000, enter: true }
";

#[test]
fn a_visitor_who_comes_after_the_decision_does_not_count() {
    let dir = tempfile::tempdir().expect("temp dir");
    std::fs::write(dir.path().join("late-visitor.yaml"), LATE_VISITOR).expect("written");
    let folder = load_folder(&mission()).expect("loads");
    let spec = ExperimentSpec::load(&mission(), &folder).expect("experiment.yaml");
    let company = spec.observation("company").expect("observed");
    let cases = read_cases_dir(&mission(), dir.path()).expect("read");
    // Counted once every move is made, the visitor is there: accompanied.
    assert_eq!(cases[0].observed[company], "accompanied");
    assert_eq!(
        cases[0].expected,
        [Expected::Alternative("tray_handover".into())]
    );
    let options = ExperimentOptions {
        progress: false,
        ..ExperimentOptions::default()
    };
    let table = run_experiment(&mission(), &cases, &options).expect("runs");
    let case = &table.cases[0];
    assert_eq!(case.case.observed[company], "alone", "{}", table.csv());
    assert_eq!(
        case.case.expected,
        [Expected::Alternative("assistant_places_meal".into())],
        "{}",
        table.csv()
    );
    assert_eq!(case.selected(), Some("assistant_places_meal"));
    assert_eq!(case.outcome, CaseOutcome::Success, "{}", table.csv());
}
