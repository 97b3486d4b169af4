//! The reference mission loads and keeps what its YAML says.

use std::path::PathBuf;

use adaptask_mission::model::{Cost, Pose, RobotState, TaskKind};

fn food_delivery() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../missions/food-delivery")
}

#[test]
fn food_delivery_loads() {
    let folder = match adaptask_mission::load(food_delivery()) {
        Ok(folder) => folder,
        Err(errors) => panic!("food-delivery must load:\n{errors}"),
    };
    assert_eq!(folder.mission.name, "food-delivery");
    assert_eq!(folder.mission.limits.time_bound_s, Some(1800.0));
    assert!(!folder.mission.roles["kitchen_assistant"].managed);
    let names: Vec<&str> = folder
        .alternatives
        .iter()
        .map(|a| a.name.as_str())
        .collect();
    assert_eq!(
        names,
        [
            "assistant_places_meal",
            "bed_table_service",
            "tray_handover"
        ]
    );
    assert!(
        folder
            .alternative("tray_handover")
            .expect("present")
            .default
    );
    assert_eq!(
        folder.robots.len(),
        5,
        "four robots and the spare turtlebot5"
    );
    assert_eq!(folder.robots[3].state, RobotState::Charging);
    assert!(matches!(folder.robots[1].pose, Pose::Coordinates { x, .. } if (x - 6.0).abs() < 1e-9));
    assert_eq!(folder.skills["navigate"].cost, Cost::Navigation);
    assert_eq!(
        folder.skills["wait_tray_loaded"].cost,
        Cost::ConstantS(30.0)
    );
    assert!(
        folder
            .map
            .routes
            .iter()
            .any(|r| r.from == "home" && r.to == "waypoint_a"),
        "routes are `[a, b]` pairs"
    );
    let mut adaptable = Vec::new();
    folder.mission.root.walk(&mut |t| {
        if let TaskKind::Adaptable { role } = &t.kind {
            adaptable.push((t.name.clone(), role.clone()));
        }
    });
    assert_eq!(
        adaptable,
        [("deliver_meal".to_string(), "carrier".to_string())]
    );
    let deliver_loc = {
        let mut loc = None;
        folder.mission.root.walk(&mut |t| {
            if t.name == "deliver_meal" {
                loc = Some(t.loc.clone());
            }
        });
        loc.expect("deliver_meal exists")
    };
    assert!(deliver_loc.file.ends_with("mission.yaml"));
    assert_eq!((deliver_loc.line, deliver_loc.col), (53, 13));

    // Human tasks end on a world event declared in map.yaml.
    assert_eq!(folder.map.events, ["meal-loaded", "meal-taken"]);
    let mut done_when = Vec::new();
    let trees =
        std::iter::once(&folder.mission.root).chain(folder.alternatives.iter().map(|a| &a.root));
    for root in trees {
        root.walk(&mut |t| {
            if let TaskKind::Concrete {
                done_when: Some(event),
                ..
            } = &t.kind
            {
                done_when.push((t.name.clone(), event.clone()));
            }
        });
    }
    assert_eq!(
        done_when,
        [
            ("place_on_tray".to_string(), "meal-loaded".to_string()),
            ("take_from_tray".to_string(), "meal-taken".to_string()),
        ]
    );
}
