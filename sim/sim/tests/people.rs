//! People move: scheduled entries, exits and walks, seen by perception where
//! they are now; a self-sufficient inpatient in bed walks to the table;
//! bad schedule entries are refused with their location.

mod common;

use std::path::Path;

use adaptask_sim::{GoalScript, World, perception};
use adaptask_sim_ipc::HumanPosture;

/// Writes a scenario file of the food-delivery mission into a fresh folder
/// (removed afterwards) and gives `f` its path.
fn with_scenario<T>(name: &str, text: &str, f: impl FnOnce(&Path) -> T) -> T {
    let dir = tempfile::Builder::new()
        .prefix("adaptask-sim-people-")
        .tempdir()
        .expect("temp dir");
    let path = dir.path().join(format!("{name}.yaml"));
    std::fs::write(&path, text).expect("write scenario");
    f(&path)
}

fn load(name: &str, text: &str) -> Result<World, adaptask_sim::SimError> {
    with_scenario(name, text, |path| {
        adaptask_sim::load_world(&common::mission_dir(), path)
    })
}

const ROBOTS: &str = "robots:
  turtlebot1: { place: home }
  turtlebot2: { place: assistant_dock, theta: 3.14 }
";

#[test]
fn a_self_sufficient_inpatient_in_bed_gets_up_walks_to_the_table_and_takes_the_meal() {
    let text = format!(
        "seed: 3\n{ROBOTS}people:
  - id: kitchen_assistant
    kind: kitchen_assistant
    position: {{ x: -1.45, y: -7.72 }}
  - id: inpatient
    kind: inpatient
    state: self-sufficient
    posture: in-bed
    position: {{ x: -0.5, y: 3.4 }}
"
    );
    let mut world = load("in-bed", &text).expect("scenario loads");
    let mut script = GoalScript::new(100);
    script.push("turtlebot1", "kitchen");
    script.push("turtlebot1", "patient_table");
    let mut taken_at = None;
    for step in 0..8000 {
        script.tick(&mut world);
        world.step();
        if world
            .object("meal")
            .is_some_and(|(state, _)| state == "taken")
        {
            taken_at = Some(step);
            break;
        }
    }
    assert!(taken_at.is_some(), "the meal was never taken");
    let (_, by) = world.object("meal").expect("the meal");
    assert_eq!(by, "inpatient");
    let state = world.state();
    let patient = perception::humans_within(&state, 2.0, 6.0, 1.0);
    assert_eq!(patient.len(), 1, "the patient stands by the carrier");
    assert_eq!(patient[0].posture, HumanPosture::ByTable);
}

#[test]
fn a_self_sufficient_inpatient_in_bed_with_a_visitor_stays_in_bed() {
    let text = format!(
        "seed: 4\n{ROBOTS}people:
  - id: kitchen_assistant
    kind: kitchen_assistant
    position: {{ x: -1.45, y: -7.72 }}
  - id: inpatient
    kind: inpatient
    state: self-sufficient
    posture: in-bed
    position: {{ x: -0.5, y: 3.4 }}
  - id: visitor
    kind: visitor
    position: {{ x: 5.5, y: 7.5 }}
"
    );
    let mut world = load("in-bed-visitor", &text).expect("scenario loads");
    let mut script = GoalScript::new(100);
    script.push("turtlebot1", "kitchen");
    script.push("turtlebot1", "patient_table");
    for _ in 0..8000 {
        script.tick(&mut world);
        world.step();
        if world
            .object("meal")
            .is_some_and(|(state, _)| state == "taken")
        {
            break;
        }
    }
    assert_eq!(world.object("meal"), Some(("taken", "visitor")));
    let state = world.state();
    let patient = perception::humans_within(&state, -0.5, 3.4, 0.01);
    assert_eq!(patient.len(), 1);
    assert_eq!(patient[0].posture, HumanPosture::InBed);
}

#[test]
fn a_visitor_leaves_and_a_nurse_walks_in_on_schedule() {
    let text = format!(
        "seed: 5\n{ROBOTS}people:
  - id: visitor
    kind: visitor
    position: {{ x: 1.9, y: 7.0 }}
    schedule:
      - {{ at_s: 2, leave: patient_room_door }}
  - id: nurse
    kind: nurse
    place: waypoint_a
    schedule:
      - {{ at_s: 10, enter: true }}
      - {{ at_s: 10, go_to: {{ x: 1.0, y: 7.5 }} }}
"
    );
    let mut world = load("schedule", &text).expect("scenario loads");
    let map = world.map().clone();
    let in_room = |world: &World| -> Vec<String> {
        perception::humans_in_room(&world.state(), &map, "patient_room")
            .expect("room")
            .into_iter()
            .map(|h| h.id)
            .collect()
    };
    assert_eq!(in_room(&world), ["visitor"]);
    assert_eq!(
        world.state().humans().len(),
        1,
        "the nurse is not there yet"
    );
    // The visitor walks about 4.7 m to the door at 0.8 m/s and leaves; the
    // nurse is not there before 10 s.
    let mut left_at = None;
    while world.time() < 9.9 {
        world.step();
        if left_at.is_none() && world.state().humans().is_empty() {
            left_at = Some(world.time());
        }
    }
    let left_at = left_at.expect("the visitor left before 9.9 s");
    assert!(
        left_at > 6.0,
        "left at {left_at} s (the walk starts at 2 s)"
    );
    assert!(in_room(&world).is_empty());
    // At 12 s the nurse has entered at waypoint_a and walks north.
    while world.time() < 12.0 {
        world.step();
    }
    let state = world.state();
    let nurse = state.humans().first().expect("the nurse entered");
    assert_eq!(nurse.id.as_str(), "nurse");
    assert!(
        nurse.y > -1.0 && nurse.y < 2.0,
        "the nurse walks towards the room: {nurse:?}"
    );
    for _ in 0..800 {
        world.step();
    }
    let state = world.state();
    let near = perception::humans_within(&state, 1.0, 7.5, 0.15);
    assert_eq!(
        near.len(),
        1,
        "the nurse stands where the schedule sent her"
    );
    assert_eq!(in_room(&world), ["nurse"]);
    assert_eq!(
        world.object("meal").map(|(state, _)| state),
        Some("in-kitchen")
    );
}

#[test]
fn an_idle_robot_on_a_walking_person_s_path_makes_way_without_events() {
    let text = "seed: 6\nrobots:
  turtlebot1: { x: 4.0, y: 0.0 }
people:
  - id: nurse
    kind: nurse
    position: { x: 4.0, y: -4.0 }
    schedule:
      - { at_s: 0, go_to: { x: 4.0, y: 4.0 } }
";
    let mut world = load("make-way", text).expect("scenario loads");
    let mut moved = 0.0_f64;
    for _ in 0..400 {
        world.step();
        let (x, y, _) = world.pose(0).expect("robot");
        moved = moved.max((x - 4.0).hypot(y));
    }
    assert!(moved > 0.3, "the robot moved aside by {moved} m");
    assert!(
        world.drain_events().is_empty(),
        "making way answers nothing"
    );
    let state = world.state();
    assert!(
        perception::humans_within(&state, 4.0, 4.0, 0.15).len() == 1,
        "the nurse got through"
    );
    for _ in 0..400 {
        world.step();
    }
    let (x, y, _) = world.pose(0).expect("robot");
    assert!(
        (x - 4.0).hypot(y) < 0.15,
        "the robot went back: ({x:.2}, {y:.2})"
    );
}

#[test]
fn bad_schedule_entries_are_refused_with_their_location() {
    let cases = [
        (
            "unknown-place",
            "      - { at_s: 3, go_to: nowhere }\n",
            "9:9",
            "unknown place `nowhere`",
        ),
        (
            "out-of-order",
            "      - { at_s: 3, go_to: home }\n      - { at_s: 1, leave: home }\n",
            "10:9",
            "earlier than the entry before it",
        ),
        (
            "two-actions",
            "      - { at_s: 3, go_to: home, leave: home }\n",
            "9:9",
            "exactly one of",
        ),
        (
            "late-enter",
            "      - { at_s: 3, go_to: home }\n      - { at_s: 4, enter: true }\n",
            "10:9",
            "only be the first entry",
        ),
        (
            "after-leave",
            "      - { at_s: 3, leave: home }\n      - { at_s: 4, go_to: home }\n",
            "10:9",
            "nothing can follow a `leave`",
        ),
        (
            "outside",
            "      - { at_s: 3, go_to: { x: 40.0, y: 0.0 } }\n",
            "9:9",
            "outside every room",
        ),
        (
            "negative",
            "      - { at_s: -1, go_to: home }\n",
            "9:9",
            "0 s or more",
        ),
    ];
    for (name, entries, at, reason) in cases {
        let text = format!(
            "seed: 1\nrobots:\n  turtlebot2: {{}}\npeople:\n  - id: visitor\n    kind: visitor\n    place: home\n    schedule:\n{entries}"
        );
        let (err, located) = with_scenario(name, &text, |path| {
            let err = adaptask_sim::load_world(&common::mission_dir(), path).expect_err(name);
            (err.to_string(), format!("{}:{at}", path.display()))
        });
        assert!(
            err.contains(&located) && err.contains(reason),
            "{name}: {err}"
        );
    }
}
