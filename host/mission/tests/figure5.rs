//! Figure 5 of the paper: the local plans synthesized for food delivery.

use std::path::PathBuf;

use adaptask_mission::{Step, StepKind, check_plans, form, load, synthesize};

fn food_delivery() -> adaptask_mission::MissionFolder {
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../missions/food-delivery");
    match load(dir) {
        Ok(folder) => folder,
        Err(errors) => panic!("food-delivery must load:\n{errors}"),
    }
}

fn kinds(steps: &[Step]) -> Vec<(StepKind, &str)> {
    steps.iter().map(|s| (s.kind, s.name.as_str())).collect()
}

#[test]
fn coalition_picks_turtlebot1_and_turtlebot2() {
    let folder = food_delivery();
    let coalition = form(&folder).expect("a coalition exists");
    assert_eq!(coalition.robot_of("carrier"), Some("turtlebot1"));
    assert_eq!(coalition.robot_of("assistant_robot"), Some("turtlebot2"));
    assert_eq!(
        coalition.robot_of("kitchen_assistant"),
        None,
        "humans get no robot"
    );
    assert_eq!(coalition.assignments.len(), 2);
}

#[test]
fn figure_5_local_plans() {
    use StepKind::*;
    let folder = food_delivery();
    let coalition = form(&folder).expect("a coalition exists");
    let plans = synthesize(&folder, &coalition);
    let carrier = plans.robot("turtlebot1").expect("carrier plans");
    assert_eq!(
        kinds(&carrier.main),
        [
            (Task, "navigate_to_kitchen"),
            (Task, "wait_load"),
            (Wait, "place_on_tray"),
            (Task, "navigate_to_room"),
            (Adaptable, "deliver_meal"),
            (Task, "return_home"),
        ]
    );
    let adaptable = &carrier.main[4];
    assert_eq!(
        adaptable.alternatives,
        [
            "bed_table_service",
            "assistant_places_meal",
            "tray_handover"
        ],
        "selection order: priority high to low"
    );
    assert_eq!(adaptable.default.as_deref(), Some("tray_handover"));
    assert_eq!(carrier.main[2].from.as_deref(), Some("environment"));
    assert_eq!(carrier.main[2].role.as_deref(), Some("kitchen_assistant"));
    assert_eq!(carrier.main[2].done_when.as_deref(), Some("meal-loaded"));
    let handover = &carrier.alternatives["tray_handover"];
    let taken = handover
        .iter()
        .find(|s| s.name == "take_from_tray")
        .expect("the carrier waits for the companion");
    assert_eq!(taken.done_when.as_deref(), Some("meal-taken"));

    let assistant = plans.robot("turtlebot2").expect("assistant plans");
    assert_eq!(kinds(&assistant.main), [(AdaptationWait, "deliver_meal")]);
    assert!(
        !assistant.alternatives.contains_key("tray_handover"),
        "not involved in alternative 1"
    );
    assert_eq!(
        kinds(&assistant.alternatives["assistant_places_meal"]),
        [
            (Wait, "invoke_assistant"),
            (Task, "navigate_to_room"),
            (Send, "navigate_to_room"),
            (Task, "take_from_tray"),
            (Task, "put_on_table"),
            (Send, "put_on_table"),
        ]
    );
    assert_eq!(
        kinds(&carrier.alternatives["assistant_places_meal"]),
        [
            (Task, "invoke_assistant"),
            (Send, "invoke_assistant"),
            (Wait, "navigate_to_room"),
            (Task, "wait_unload"),
            (Wait, "put_on_table"),
        ]
    );
    assert_eq!(
        kinds(&carrier.alternatives["tray_handover"]),
        [
            (Task, "approach_table"),
            (Task, "wait_unload"),
            (Wait, "take_from_tray")
        ]
    );
    check_plans(&folder, &plans).expect("synthesized plans pass the checks");
}

#[test]
fn json_has_the_public_shape() {
    let folder = food_delivery();
    let coalition = form(&folder).expect("a coalition exists");
    let plans = synthesize(&folder, &coalition);
    let json = serde_json::to_value(&plans).expect("serializable");
    assert_eq!(json["coalition"]["carrier"], "turtlebot1");
    let robots = json["robots"].as_array().expect("robots array");
    assert_eq!(robots[1]["robot"], "turtlebot2");
    assert_eq!(robots[1]["role"], "assistant_robot");
    assert_eq!(robots[1]["main"][0]["kind"], "adaptation-wait");
    assert_eq!(robots[1]["main"][0]["name"], "deliver_meal");
    assert_eq!(
        robots[0]["alternatives"]["assistant_places_meal"][1]["kind"],
        "send"
    );
    assert_eq!(
        robots[0]["alternatives"]["assistant_places_meal"][1]["to"],
        "turtlebot2"
    );
}

#[test]
fn tied_priorities_are_broken_by_name() {
    let mut folder = food_delivery();
    for alt in &mut folder.alternatives {
        if alt.name == "tray_handover" {
            alt.priority = 30; // ties bed_table_service
        }
    }
    let (order, default) = adaptask_mission::synthesis::selection(&folder, "deliver_meal");
    assert_eq!(
        order,
        [
            "bed_table_service",
            "tray_handover",
            "assistant_places_meal"
        ]
    );
    assert_eq!(default.as_deref(), Some("tray_handover"));
}
