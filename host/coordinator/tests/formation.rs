//! Hellos, coalition formation, assignments, releases and plugin fetches.

mod common;

use adaptask_coordinator::{MissionState, Outcome, RobotPhase, sha256_hex};
use adaptask_mission::StepKind;
use adaptask_protocol::{CoordinatorToRobot, PROTOCOL_VERSION, PluginWorld};
use common::{ROBOTS, Run, catalog_without, food_delivery};

#[test]
fn a_robot_speaking_another_protocol_version_is_refused_naming_both_versions() {
    let mut run = Run::new(food_delivery(&[]), catalog_without(&[]), &["turtlebot1"]);
    let folder = run.folder.clone();
    run.peer("turtlebot2")
        .hello_version(&folder, PROTOCOL_VERSION + 1);
    run.tick();
    let inbox = run.peer("turtlebot2").inbox();
    let [CoordinatorToRobot::Refused { reason }] = inbox.as_slice() else {
        panic!("expected a refusal, got {inbox:?}");
    };
    assert!(
        reason.contains(&format!("version {}", PROTOCOL_VERSION + 1))
            && reason.contains(&format!("version {PROTOCOL_VERSION}")),
        "{reason}"
    );
    assert!(
        run.coordinator.status().robots.is_empty(),
        "not in the inventory"
    );
    assert_eq!(
        run.coordinator.outcome(),
        None,
        "turtlebot2 was not awaited"
    );
}

#[test]
fn refusing_an_awaited_robot_fails_the_mission_instead_of_waiting_for_ever() {
    let mut run = Run::new(food_delivery(&[]), catalog_without(&[]), &["turtlebot1"]);
    let folder = run.folder.clone();
    run.peer("turtlebot1")
        .hello_version(&folder, PROTOCOL_VERSION + 7);
    run.tick();
    let Some(Outcome::Failed { reason }) = run.coordinator.outcome() else {
        panic!("expected failure, got {:?}", run.coordinator.outcome());
    };
    assert!(
        reason.contains("turtlebot1") && reason.contains("version"),
        "{reason}"
    );
}

#[test]
fn an_unknown_robot_is_refused() {
    let mut run = Run::new(food_delivery(&[]), catalog_without(&[]), &ROBOTS);
    run.hello("intruder");
    run.tick();
    let inbox = run.peer("intruder").inbox();
    let [CoordinatorToRobot::Refused { reason }] = inbox.as_slice() else {
        panic!("expected a refusal, got {inbox:?}");
    };
    assert!(
        reason.contains("intruder") && reason.contains("robots.yaml"),
        "{reason}"
    );
}

#[test]
fn the_coalition_forms_once_every_expected_robot_said_hello() {
    let mut run = Run::new(food_delivery(&[]), catalog_without(&[]), &ROBOTS);
    for id in &ROBOTS[..3] {
        run.hello(id);
    }
    run.tick();
    assert_eq!(run.coordinator.status().state, MissionState::Forming);
    assert_eq!(
        run.coordinator.status().awaiting,
        vec!["turtlebot4".to_string()]
    );
    assert!(run.inboxes().is_empty(), "nothing is sent while forming");
    run.hello("turtlebot4");
    run.tick();
    assert_eq!(run.coordinator.status().state, MissionState::Running);
    let inboxes = run.inboxes();

    // The carrier and the assistant get their assignments; the others are released.
    for id in ["turtlebot3", "turtlebot4"] {
        assert!(
            matches!(inboxes[id].as_slice(), [CoordinatorToRobot::Release { reason }] if reason == "not needed by the coalition"),
            "{id}: {:?}",
            inboxes[id]
        );
    }
    let assign = |id: &str| match inboxes[id].as_slice() {
        [CoordinatorToRobot::Assign(a)] => a.clone(),
        other => panic!("{id}: {other:?}"),
    };
    let carrier = assign("turtlebot1");
    let assistant = assign("turtlebot2");
    assert_eq!((carrier.role.as_str(), carrier.revision), ("carrier", 1));
    assert_eq!(assistant.role, "assistant_robot");
    assert_eq!(carrier.mission, "food-delivery");
    assert_eq!(carrier.coalition, assistant.coalition);
    assert_eq!(carrier.coalition["carrier"], "turtlebot1");
    assert_eq!(carrier.knowledge["inpatient.mobility"], "bedridden");

    // The carrier's main plan has the adaptable step, with the selection order.
    let adaptable = carrier
        .main
        .iter()
        .find(|s| s.kind == StepKind::Adaptable)
        .expect("adaptable step");
    assert_eq!(adaptable.name, "deliver_meal");
    assert_eq!(
        adaptable.alternatives,
        [
            "bed_table_service",
            "assistant_places_meal",
            "tray_handover"
        ]
    );
    assert_eq!(adaptable.default.as_deref(), Some("tray_handover"));
    assert_eq!(
        carrier.triggers.keys().collect::<Vec<_>>(),
        [
            "assistant_places_meal",
            "bed_table_service",
            "tray_handover"
        ]
    );
    assert_eq!(
        carrier.triggers["bed_table_service"].plugin,
        "trigger-bedridden-alone"
    );
    assert_eq!(
        carrier.triggers["bed_table_service"].params["patient"],
        "inpatient"
    );
    assert_eq!(carrier.skills["navigate"], "skill-navigate");
    assert_eq!(carrier.skills["wait_tray_empty"], "skill-wait-tray");
    let worlds: Vec<(&str, PluginWorld)> = carrier
        .plugins
        .iter()
        .map(|p| (p.name.as_str(), p.world))
        .collect();
    assert!(
        worlds.contains(&("trigger-bedridden-alone", PluginWorld::Trigger)),
        "{worlds:?}"
    );
    assert!(
        worlds.contains(&("skill-navigate", PluginWorld::Skill)),
        "{worlds:?}"
    );
    assert!(
        !carrier
            .plugins
            .iter()
            .any(|p| p.name.starts_with("builtin-")),
        "trigger skills are capabilities, not components"
    );

    // The assistant waits for the adaptation and decides nothing.
    let main: Vec<String> = assistant.main.iter().map(ToString::to_string).collect();
    assert_eq!(main, ["adaptation-wait deliver_meal"]);
    assert!(assistant.triggers.is_empty());
    assert!(assistant.alternatives.contains_key("bed_table_service"));
    assert_eq!(
        assistant.skills["unfold_bed_table"],
        "skill-unfold-bed-table"
    );
    assert!(
        assistant
            .plugins
            .iter()
            .all(|p| p.world == PluginWorld::Skill)
    );

    let status = run.coordinator.status();
    let phase = |id: &str| {
        status
            .robots
            .iter()
            .find(|r| r.robot == id)
            .map(|r| r.phase)
    };
    assert_eq!(phase("turtlebot1"), Some(RobotPhase::Assigned));
    assert_eq!(phase("turtlebot3"), Some(RobotPhase::Released));
}

#[test]
fn a_repeated_hello_gets_the_assignment_again() {
    let mut run = Run::formed(&[], &[]);
    let first = run.assignments()["turtlebot1"].clone();
    run.hello("turtlebot1");
    run.hello("turtlebot3");
    run.tick();
    assert_eq!(run.peer("turtlebot1").assignment(), first);
    assert!(matches!(
        run.peer("turtlebot3").inbox().as_slice(),
        [CoordinatorToRobot::Release { .. }]
    ));
}

#[test]
fn a_fetch_is_answered_with_the_bytes_of_that_hash() {
    let mut run = Run::formed(&[], &[]);
    let carrier = run.assignments()["turtlebot1"].clone();
    let wanted = carrier
        .plugins
        .iter()
        .find(|p| p.name == "trigger-bedridden-alone")
        .expect("ref")
        .clone();
    run.peer("turtlebot1").fetch(&wanted.sha256);
    run.tick();
    let inbox = run.peer("turtlebot1").inbox();
    let [CoordinatorToRobot::PluginOffer(offer)] = inbox.as_slice() else {
        panic!("expected an offer, got {inbox:?}");
    };
    assert_eq!(offer.plugin, wanted);
    assert_eq!(sha256_hex(&offer.bytes), wanted.sha256);
    assert_eq!(offer.bytes, common::component("trigger-bedridden-alone"));
}

#[test]
fn a_coalition_robot_fetching_a_hash_never_offered_fails_the_mission() {
    let mut run = Run::formed(&[], &[]);
    run.assignments();
    run.peer("turtlebot1").fetch(&"0".repeat(64));
    run.tick();
    let Some(Outcome::Failed { reason }) = run.coordinator.outcome() else {
        panic!("{:?}", run.coordinator.outcome());
    };
    assert!(
        reason.contains("never offered") && reason.contains("turtlebot1"),
        "{reason}"
    );
    assert!(
        run.peer("turtlebot2")
            .inbox()
            .iter()
            .any(|m| matches!(m, CoordinatorToRobot::Cancel { .. }))
    );
}

#[test]
fn a_plugin_missing_from_the_catalog_fails_formation_clearly() {
    let mut run = Run::formed(&[], &["skill-pick-place"]);
    let Some(Outcome::Failed { reason }) = run.coordinator.outcome() else {
        panic!("{:?}", run.coordinator.outcome());
    };
    assert!(
        reason.contains("skill-pick-place") && reason.contains("catalog"),
        "{reason}"
    );
    let inboxes = run.inboxes();
    assert!(
        inboxes
            .values()
            .all(|m| matches!(m.as_slice(), [CoordinatorToRobot::Cancel { .. }])),
        "nobody is half-assigned: {inboxes:?}"
    );
}

#[test]
fn no_coalition_fails_with_the_explanation_and_cancels_everyone() {
    // Only the low-battery carrier candidate is there.
    let mut run = Run::new(food_delivery(&[]), catalog_without(&[]), &["turtlebot3"]);
    run.hello("turtlebot3");
    run.tick();
    let Some(Outcome::Failed { reason }) = run.coordinator.outcome() else {
        panic!("{:?}", run.coordinator.outcome());
    };
    assert!(
        reason.contains("no coalition") && reason.contains("carrier"),
        "{reason}"
    );
    assert!(matches!(
        run.peer("turtlebot3").inbox().as_slice(),
        [CoordinatorToRobot::Cancel { .. }]
    ));
}

#[test]
fn the_log_tells_who_was_assigned() {
    let mut run = Run::formed(&[], &[]);
    let lines: Vec<String> = run
        .coordinator
        .log()
        .iter()
        .map(ToString::to_string)
        .collect();
    assert!(
        lines.iter().any(|l| l.contains("coalition formed")),
        "{lines:#?}"
    );
    assert!(
        lines.iter().any(|l| l.contains("turtlebot1: assigned")),
        "{lines:#?}"
    );
    assert!(run.coordinator.log().is_empty(), "taken once");
}
