//! Coalition formation on variations of the food-delivery inventory.

use std::path::PathBuf;

use adaptask_mission::estimate::Unfit;
use adaptask_mission::model::RobotState;
use adaptask_mission::{MissionFolder, form, load};

fn food_delivery() -> MissionFolder {
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../missions/food-delivery");
    match load(dir) {
        Ok(folder) => folder,
        Err(errors) => panic!("food-delivery must load:\n{errors}"),
    }
}

fn carrier_skills(folder: &mut MissionFolder, robot: usize) {
    for skill in ["wait_tray_loaded", "wait_tray_empty", "call_robot"] {
        folder.robots[robot].skills.push(skill.to_string());
    }
}

#[test]
fn estimates_follow_routes_speed_and_constant_costs() {
    let folder = food_delivery();
    let coalition = form(&folder).expect("coalition");
    let carrier = &coalition.assignments["carrier"];
    // home→a→b→kitchen, kitchen→b→a→door, door→a→home at 0.22 m/s; 30 s loading;
    // worst alternative: door→table + 30 s; triggers 3 × (0.1 + 0.5) s.
    let p = |x: f64, y: f64| (x, y);
    let d = |a: (f64, f64), b: (f64, f64)| ((a.0 - b.0).powi(2) + (a.1 - b.1).powi(2)).sqrt();
    let (home, wa, wb, kitchen, door, table) = (
        p(-0.2, -1.5),
        p(4.0, -1.0),
        p(4.0, -7.0),
        p(0.5, -7.0),
        p(4.0, 3.0),
        p(2.0, 6.0),
    );
    let nav = d(home, wa)
        + d(wa, wb)
        + d(wb, kitchen)
        + d(kitchen, wb)
        + d(wb, wa)
        + d(wa, door)
        + d(door, wa)
        + d(wa, home);
    let expected = nav / 0.22 + 30.0 + (d(door, table) / 0.22 + 30.0) + 3.0 * 0.6;
    assert!(
        (carrier.estimate.time_s - expected).abs() < 1e-6,
        "{} vs {expected}",
        carrier.estimate.time_s
    );
    assert!(carrier.estimate.end_battery_pct < 95.0);
}

#[test]
fn one_robot_never_wins_two_roles_and_a_displaced_role_falls_back() {
    let mut folder = food_delivery();
    folder.robots[0].state = RobotState::Offline; // turtlebot1
    carrier_skills(&mut folder, 1); // turtlebot2 could now carry too
    folder.robots[3].state = RobotState::Ready; // turtlebot4 can assist
    folder.robots[3].skills.push("unfold_bed_table".into());
    let coalition = form(&folder).expect("a coalition exists: tb2 carries, tb4 assists");
    assert_eq!(coalition.robot_of("carrier"), Some("turtlebot2"));
    assert_eq!(coalition.robot_of("assistant_robot"), Some("turtlebot4"));
}

#[test]
fn a_robot_taken_by_another_role_is_explained() {
    let mut folder = food_delivery();
    folder.robots[0].state = RobotState::Offline;
    carrier_skills(&mut folder, 1);
    let err = form(&folder).expect_err("tb2 cannot play both roles");
    assert_eq!(err.failures.len(), 1);
    let failure = &err.failures[0];
    let tb2 = failure
        .robots
        .iter()
        .find(|(r, _)| r == "turtlebot2")
        .expect("listed");
    assert!(matches!(&tb2.1, Unfit::TakenBy { .. }), "{:?}", tb2.1);
    let text = err.to_string();
    assert!(text.contains("turtlebot1: not ready (offline)"), "{text}");
    assert!(text.contains("turtlebot3: would end at"), "{text}");
    assert!(text.contains("turtlebot4: not ready (charging)"), "{text}");
}

#[test]
fn a_skill_nobody_has_is_named() {
    let mut folder = food_delivery();
    for robot in &mut folder.robots {
        robot.skills.retain(|s| s != "unfold_bed_table");
    }
    let err = form(&folder).expect_err("nobody can unfold the bed table");
    let text = err.to_string();
    assert!(
        text.contains(
            "role `assistant_robot` has no robot; no robot has skill(s) unfold_bed_table"
        ),
        "{text}"
    );
}

#[test]
fn the_time_bound_is_enforced() {
    let mut folder = food_delivery();
    folder.mission.limits.time_bound_s = Some(100.0);
    let err = form(&folder).expect_err("the carrier needs about 240 s");
    let text = err.to_string();
    assert!(text.contains("turtlebot1: would need"), "{text}");
    assert!(text.contains("over the 100.0 s time bound"), "{text}");
}
