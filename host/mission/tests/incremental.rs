//! Incremental synthesis on the running food-delivery mission: only the
//! plans that change come back, and decided adaptable tasks are refused.

use std::path::PathBuf;

use adaptask_mission::incremental::IncrementalError;
use adaptask_mission::load::parse_alternative;
use adaptask_mission::model::RobotState;
use adaptask_mission::{
    MissionFolder, RunningMission, StepKind, check_plans, form, load, synthesize,
};

fn food_delivery() -> MissionFolder {
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../missions/food-delivery");
    let mut folder = match load(dir) {
        Ok(folder) => folder,
        Err(errors) => panic!("food-delivery must load:\n{errors}"),
    };
    // The spare of scenario spare-robot-bedridden-alone is not part of these inventories.
    folder.robots.retain(|r| r.id != "turtlebot5");
    folder
}

fn running(folder: MissionFolder) -> RunningMission {
    let coalition = form(&folder).expect("a coalition exists");
    RunningMission::new(folder, coalition)
}

const CARRIER_ONLY: &str = "
name: leave_at_door
refines: deliver_meal
priority: 5
trigger:
  plugin: trigger-door-closed
  params: { room: patient_room }
  skills: [perceive_humans]
roles:
  carrier: { managed: true }
root:
  task: leave_meal
  role: carrier
  skill: wait_tray_empty
  params: { object: meal }
";

const NEW_ROLE: &str = "
name: porter_service
refines: deliver_meal
priority: 40
trigger:
  plugin: trigger-needs-help-alone
  skills: [read_clinical_record]
roles:
  carrier: { managed: true }
  porter: { managed: true, description: a second robot with an arm }
root:
  task: porter_delivery
  method: m_porter
  order: sequential
  subtasks:
    - task: call_porter
      role: carrier
      skill: call_robot
      params: { role: porter }
    - task: porter_goes
      role: porter
      skill: navigate
      params: { place: patient_room_door }
    - task: porter_takes
      role: porter
      skill: pick_from_tray
      params: { object: meal }
";

#[test]
fn adding_a_carrier_only_alternative_changes_only_the_carrier_plan() {
    let mut mission = running(food_delivery());
    let alt =
        parse_alternative("leave_at_door.yaml", CARRIER_ONLY, mission.folder()).expect("valid");
    let assistant_before = mission
        .plans()
        .robot("turtlebot2")
        .expect("present")
        .clone();
    let update = mission.add_alternative(alt).expect("added");
    assert!(update.recruited.is_empty());
    assert_eq!(update.changes.len(), 1, "{:?}", update.changes);
    let change = &update.changes[0];
    assert_eq!(change.robot, "turtlebot1");
    assert_eq!(change.alternative.as_deref(), Some("leave_at_door"));
    let steps = change.steps.as_ref().expect("a new plan");
    assert_eq!(steps.len(), 1);
    assert_eq!(steps[0].kind, StepKind::Task);
    assert_eq!(update.selections.len(), 1);
    assert_eq!(
        update.selections[0].alternatives,
        [
            "bed_table_service",
            "assistant_places_meal",
            "tray_handover",
            "leave_at_door"
        ]
    );
    assert_eq!(mission.plans().robot("turtlebot2"), Some(&assistant_before));
    // The incremental result equals a full synthesis of the new folder.
    let full = synthesize(mission.folder(), mission.coalition());
    assert_eq!(&full, mission.plans());
    check_plans(mission.folder(), mission.plans()).expect("checks pass");
}

#[test]
fn a_new_role_recruits_a_free_robot_and_existing_robots_keep_their_roles() {
    let mut folder = food_delivery();
    folder.robots[3].state = RobotState::Ready; // turtlebot4 leaves its charger
    let mut mission = running(folder);
    let alt = parse_alternative("porter_service.yaml", NEW_ROLE, mission.folder()).expect("valid");
    let update = mission.add_alternative(alt).expect("added");
    assert_eq!(update.recruited.len(), 1);
    assert_eq!(update.recruited[0].0, "porter");
    assert_eq!(update.recruited[0].1.robot, "turtlebot4");
    let mut changed: Vec<(String, Option<String>)> = update
        .changes
        .iter()
        .map(|c| (c.robot.clone(), c.alternative.clone()))
        .collect();
    changed.sort();
    assert_eq!(
        changed,
        [
            ("turtlebot1".to_string(), Some("porter_service".to_string())),
            ("turtlebot4".to_string(), None),
            ("turtlebot4".to_string(), Some("porter_service".to_string())),
        ]
    );
    assert_eq!(mission.coalition().robot_of("carrier"), Some("turtlebot1"));
    assert_eq!(
        mission.coalition().robot_of("assistant_robot"),
        Some("turtlebot2")
    );
    let porter = mission.plans().robot("turtlebot4").expect("recruited");
    assert_eq!(porter.main.len(), 1);
    assert_eq!(porter.main[0].kind, StepKind::AdaptationWait);
    check_plans(mission.folder(), mission.plans()).expect("checks pass");
}

#[test]
fn a_new_role_without_a_free_robot_is_refused_and_explained() {
    let mut mission = running(food_delivery());
    let before = mission.plans().clone();
    let alt = parse_alternative("porter_service.yaml", NEW_ROLE, mission.folder()).expect("valid");
    let err = mission.add_alternative(alt).expect_err("no free robot");
    let text = err.to_string();
    assert!(text.contains("turtlebot4: not ready (charging)"), "{text}");
    assert!(
        text.contains("turtlebot2: fits, but plays role `assistant_robot`"),
        "{text}"
    );
    assert!(
        text.contains("turtlebot3: lacks skill(s) pick_from_tray"),
        "{text}"
    );
    assert_eq!(mission.plans(), &before);
}

#[test]
fn a_decided_adaptable_task_refuses_changes_and_nothing_changes() {
    let mut mission = running(food_delivery());
    mission.mark_decided("deliver_meal").expect("adaptable");
    let before = mission.plans().clone();
    let alt =
        parse_alternative("leave_at_door.yaml", CARRIER_ONLY, mission.folder()).expect("valid");
    let err = mission.add_alternative(alt).expect_err("decided");
    assert!(
        matches!(err, IncrementalError::AlreadyDecided { .. }),
        "{err}"
    );
    assert!(err.to_string().contains("already been decided"));
    assert!(matches!(
        mission.remove_alternative("tray_handover"),
        Err(IncrementalError::AlreadyDecided { .. })
    ));
    assert_eq!(mission.plans(), &before);
    assert_eq!(mission.folder().alternatives.len(), 3);
    assert!(
        mission.mark_decided("return_home").is_err(),
        "not adaptable"
    );
}

#[test]
fn updating_only_the_priority_changes_no_plan_but_the_selection() {
    let mut mission = running(food_delivery());
    let mut alt = mission
        .folder()
        .alternative("tray_handover")
        .expect("present")
        .clone();
    alt.priority = 99;
    let update = mission.update_alternative(alt).expect("updated");
    assert!(update.changes.is_empty(), "{:?}", update.changes);
    assert_eq!(update.selections.len(), 1);
    assert_eq!(update.selections[0].alternatives[0], "tray_handover");
    let step = &mission.plans().robot("turtlebot1").expect("carrier").main[4];
    assert_eq!(step.alternatives[0], "tray_handover");
}

#[test]
fn removing_an_alternative_removes_exactly_its_plans() {
    let mut mission = running(food_delivery());
    let update = mission
        .remove_alternative("assistant_places_meal")
        .expect("removed");
    let mut changed: Vec<&str> = update.changes.iter().map(|c| c.robot.as_str()).collect();
    changed.sort();
    assert_eq!(changed, ["turtlebot1", "turtlebot2"]);
    assert!(update.changes.iter().all(|c| c.steps.is_none()));
    assert!(
        !mission
            .plans()
            .robot("turtlebot2")
            .expect("stays")
            .alternatives
            .contains_key("assistant_places_meal")
    );
    assert_eq!(
        &synthesize(mission.folder(), mission.coalition()),
        mission.plans()
    );
    assert!(matches!(
        mission.remove_alternative("nope"),
        Err(IncrementalError::Unknown(_))
    ));
}

const LONG_TRIP: &str = "
name: fetch_again
refines: deliver_meal
priority: 1
trigger:
  plugin: trigger-meal-cold
roles:
  carrier: { managed: true }
root:
  task: fetch_again
  method: m_fetch
  order: sequential
  subtasks:
    - { task: back_to_kitchen, role: carrier, skill: navigate, params: { place: kitchen } }
    - { task: back_to_room, role: carrier, skill: navigate, params: { place: patient_room_door } }
";

#[test]
fn an_alternative_that_breaks_the_time_bound_of_a_coalition_robot_is_refused() {
    let mut folder = food_delivery();
    folder.mission.limits.time_bound_s = Some(300.0); // the carrier needs about 240 s
    let mut mission = running(folder);
    let before = mission.plans().clone();
    let alt = parse_alternative("fetch_again.yaml", LONG_TRIP, mission.folder()).expect("valid");
    let err = mission
        .add_alternative(alt)
        .expect_err("two more kitchen trips exceed 300 s");
    let text = err.to_string();
    assert!(matches!(err, IncrementalError::RobotUnfit { .. }), "{text}");
    assert!(
        text.contains("robot `turtlebot1` plays `carrier`"),
        "{text}"
    );
    assert!(text.contains("over the 300.0 s time bound"), "{text}");
    assert_eq!(mission.plans(), &before);
    assert_eq!(mission.folder().alternatives.len(), 3);
}

#[test]
fn accepted_alternatives_update_the_winning_estimate() {
    let mut mission = running(food_delivery());
    let before = mission.coalition().assignments["carrier"].estimate.time_s;
    let alt = parse_alternative("fetch_again.yaml", LONG_TRIP, mission.folder()).expect("valid");
    mission.add_alternative(alt).expect("fits the 1800 s bound");
    let after = mission.coalition().assignments["carrier"].estimate.time_s;
    assert!(after > before + 50.0, "{before} -> {after}");
    mission.remove_alternative("fetch_again").expect("removed");
}

const WITH_NURSE: &str = "
name: nurse_serves
refines: deliver_meal
priority: 15
trigger:
  plugin: trigger-nurse-in-room
  skills: [perceive_humans]
roles:
  carrier: { managed: true }
  nurse: { managed: false, description: the nurse on the ward }
root:
  task: nurse_service
  method: m_nurse
  order: sequential
  subtasks:
    - task: nurse_takes_meal
      role: nurse
      done_when: meal-taken
    - task: back_off
      role: carrier
      skill: navigate
      params: { place: patient_room_door }
";

#[test]
fn an_added_alternative_with_a_human_task_waits_for_its_event() {
    let mut mission = running(food_delivery());
    let alt = parse_alternative("nurse_serves.yaml", WITH_NURSE, mission.folder()).expect("valid");
    let update = mission.add_alternative(alt).expect("added");
    let change = update
        .changes
        .iter()
        .find(|c| c.alternative.as_deref() == Some("nurse_serves"))
        .expect("the carrier's adaptation plan");
    let steps = change.steps.as_ref().expect("a new plan");
    assert_eq!(steps[0].kind, StepKind::Wait);
    assert_eq!(steps[0].name, "nurse_takes_meal");
    assert_eq!(steps[0].from.as_deref(), Some("environment"));
    assert_eq!(steps[0].done_when.as_deref(), Some("meal-taken"));
    check_plans(mission.folder(), mission.plans()).expect("checks pass");

    // An event the map does not declare is refused when parsing.
    let wrong = WITH_NURSE.replace("done_when: meal-taken", "done_when: meal-served");
    let errors = parse_alternative("nurse_serves.yaml", &wrong, mission.folder())
        .expect_err("meal-served is no event of the map")
        .to_string();
    assert_eq!(
        errors,
        "nurse_serves.yaml:18:18: unknown event `meal-served`; declare it under `events:` in map.yaml or use one of: meal-loaded, meal-taken"
    );
}
