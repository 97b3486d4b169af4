//! Coalition formation on variations of the food-delivery inventory.

use std::path::PathBuf;

use adaptask_mission::estimate::Unfit;
use adaptask_mission::model::RobotState;
use adaptask_mission::{MissionFolder, form, load};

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
    // worst alternative: door→table + 30 s, and return_home then starts at the
    // table: + table→door; triggers 3 × (0.1 + 0.5) s.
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
    let expected = nav / 0.22 + 30.0 + (2.0 * d(door, table) / 0.22 + 30.0) + 3.0 * 0.6;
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

/// Adds `extra` (alternative YAML texts) to a folder.
fn with_alternatives(mut folder: MissionFolder, extra: &[(&str, String)]) -> MissionFolder {
    for (name, text) in extra {
        let alt = adaptask_mission::parse_alternative(name, text, &folder)
            .unwrap_or_else(|e| panic!("{name} must parse:\n{e}"));
        folder.alternatives.push(alt);
    }
    folder
}

/// An alternative of `refines` in which the carrier runs `skill` only.
fn carrier_only(name: &str, refines: &str, skill: &str) -> String {
    format!(
        "name: {name}\nrefines: {refines}\npriority: 5\n\
         trigger:\n  plugin: trigger-self-care-or-company\n  \
         params: {{ patient: inpatient, room: patient_room }}\n  \
         skills: [read_clinical_record, perceive_humans]\n\
         roles:\n  carrier:\n    managed: true\n\
         root:\n  task: {name}_root\n  role: carrier\n  skill: {skill}\n  \
         params: {{ object: meal, role: assistant_robot }}\n"
    )
}

/// A skill that is quick but draws much energy: 10 s at 0.2 %/s.
fn add_spin(folder: &mut MissionFolder) {
    folder.skills.insert(
        "spin".into(),
        adaptask_mission::model::Skill {
            plugin: "skill-wait-tray".into(),
            cost: adaptask_mission::model::Cost::ConstantS(10.0),
            energy_per_s: 0.2,
            plugin_loc: Default::default(),
        },
    );
    folder.robots[0].skills.push("spin".into());
}

/// Food delivery with a second adaptable task of the carrier, `deliver_dessert`,
/// right after `deliver_meal`.
fn with_second_adaptable(mut folder: MissionFolder) -> MissionFolder {
    use adaptask_mission::model::TaskKind;
    let TaskKind::Abstract { subtasks, .. } = &mut folder.mission.root.kind else {
        panic!("the root is abstract");
    };
    let at = subtasks
        .iter()
        .position(|t| t.name == "deliver_meal")
        .expect("deliver_meal");
    let mut dessert = subtasks[at].clone();
    dessert.name = "deliver_dessert".into();
    subtasks.insert(at + 1, dessert);
    folder
}

const TRIGGER_S: f64 = 0.6; // read_clinical_record 0.1 s + perceive_humans 0.5 s
const TRIGGER_PCT: f64 = 0.005; // 0.5 s × 0.01 %/s

#[test]
fn each_adaptable_task_adds_its_own_worst_alternative() {
    let base = form(&food_delivery()).expect("coalition").assignments["carrier"].estimate;
    let folder = with_alternatives(
        with_second_adaptable(food_delivery()),
        &[
            (
                "dessert_wait",
                carrier_only("dessert_wait", "deliver_dessert", "wait_tray_empty"),
            ),
            (
                "dessert_call",
                carrier_only("dessert_call", "deliver_dessert", "call_robot"),
            ),
        ],
    );
    let two = form(&folder).expect("coalition").assignments["carrier"].estimate;
    // deliver_dessert's worst alternative is the 30 s wait (0.15 %), on top of
    // deliver_meal's; plus two more trigger evaluations.
    let dt = two.time_s - base.time_s;
    assert!((dt - (30.0 + 2.0 * TRIGGER_S)).abs() < 1e-6, "Δtime {dt}");
    let de = two.energy_pct - base.energy_pct;
    assert!(
        (de - (0.15 + 2.0 * TRIGGER_PCT)).abs() < 1e-6,
        "Δenergy {de}"
    );
}

#[test]
fn the_worst_alternative_is_taken_per_measure() {
    let mut folder = food_delivery();
    add_spin(&mut folder);
    let base = form(&folder).expect("coalition").assignments["carrier"].estimate;
    // `spin` (10 s, 2 %) is shorter than tray_handover (about 79 s, 0.8 %)
    // but draws more energy: the time stays tray_handover's, the energy is spin's.
    let folder = with_alternatives(
        folder,
        &[(
            "spin_only",
            carrier_only("spin_only", "deliver_meal", "spin"),
        )],
    );
    let with_spin = form(&folder).expect("coalition").assignments["carrier"].estimate;
    let dt = with_spin.time_s - base.time_s;
    assert!((dt - TRIGGER_S).abs() < 1e-6, "Δtime {dt}");
    // tray_handover's energy: door→table→door at 0.22 m/s × 0.02 %/s + 30 s × 0.005 %/s.
    let d = (2.0f64.powi(2) + 3.0f64.powi(2)).sqrt();
    let tray = 2.0 * d / 0.22 * 0.02 + 0.15;
    let de = with_spin.energy_pct - base.energy_pct;
    assert!(
        (de - (2.0 - tray + TRIGGER_PCT)).abs() < 1e-6,
        "Δenergy {de}"
    );
}

#[test]
fn the_next_leg_starts_where_the_worst_alternative_leaves_the_robot() {
    // An alternative that leaves the carrier at the bed side: return_home is
    // then costed bed_side→door→a→home, the worst of the three end places.
    let mut folder = food_delivery();
    let base = form(&folder).expect("coalition").assignments["carrier"].estimate;
    let text = carrier_only("to_bed", "deliver_meal", "navigate").replace(
        "params: { object: meal, role: assistant_robot }",
        "params: { place: bed_side }",
    );
    folder = with_alternatives(folder, &[("to_bed", text)]);
    let with_bed = form(&folder).expect("coalition").assignments["carrier"].estimate;
    let d = |a: (f64, f64), b: (f64, f64)| ((a.0 - b.0).powi(2) + (a.1 - b.1).powi(2)).sqrt();
    let (door, table, bed) = ((4.0, 3.0), (2.0, 6.0), (0.6, 3.4));
    // to_bed: door→bed and back = 2 × 3.42 m; tray_handover: 2 × 3.61 m + 30 s.
    let to_bed = 2.0 * d(door, bed) / 0.22;
    let tray = 2.0 * d(door, table) / 0.22 + 30.0;
    assert!(to_bed < tray);
    let dt = with_bed.time_s - base.time_s;
    assert!((dt - TRIGGER_S).abs() < 1e-6, "Δtime {dt}");
}

#[test]
fn the_assignment_minimises_the_total_cost_where_greedy_does_not() {
    // Two robots that can play both roles, both at home: a fast one (1 m/s)
    // and a slow one (0.1 m/s). The assistant's bid on the fast robot is the
    // cheapest of all, so greedy gives it the fast robot and leaves the long
    // carrier round trip to the slow one; the optimum is the other way round.
    let mut folder = food_delivery();
    let all: Vec<String> = folder
        .robots
        .iter()
        .flat_map(|r| r.skills.clone())
        .collect::<std::collections::BTreeSet<_>>()
        .into_iter()
        .collect();
    for (i, robot) in folder.robots.iter_mut().enumerate() {
        robot.skills = all.clone();
        robot.pose = adaptask_mission::model::Pose::Place {
            place: "home".into(),
        };
        robot.battery = 100.0;
        robot.state = if i < 2 {
            RobotState::Ready
        } else {
            RobotState::Offline
        };
    }
    folder.robots[0].max_speed = 1.0;
    folder.robots[1].max_speed = 0.1;
    let total = |c: &adaptask_mission::Coalition| {
        c.assignments
            .values()
            .map(|a| a.estimate.time_s)
            .sum::<f64>()
    };
    let optimal = form(&folder).expect("coalition");
    let greedy = adaptask_mission::coalition::form_greedy_baseline_for_bench(&folder)
        .expect("greedy coalition");
    assert_eq!(greedy.robot_of("assistant_robot"), Some("turtlebot1"));
    assert_eq!(greedy.robot_of("carrier"), Some("turtlebot2"));
    assert_eq!(optimal.robot_of("carrier"), Some("turtlebot1"));
    assert_eq!(optimal.robot_of("assistant_robot"), Some("turtlebot2"));
    assert!(
        total(&optimal) < total(&greedy),
        "{} vs {}",
        total(&optimal),
        total(&greedy)
    );
}

#[test]
fn equal_bids_go_to_the_smaller_robot_id() {
    let mut folder = food_delivery();
    // turtlebot3 becomes an exact twin of turtlebot1 (same place, battery, speed).
    folder.robots[2].battery = folder.robots[0].battery;
    folder.robots[2].pose = folder.robots[0].pose.clone();
    let coalition = form(&folder).expect("coalition");
    assert_eq!(coalition.robot_of("carrier"), Some("turtlebot1"));
    folder.robots.swap(0, 2);
    let coalition = form(&folder).expect("coalition");
    assert_eq!(coalition.robot_of("carrier"), Some("turtlebot1"));
}
