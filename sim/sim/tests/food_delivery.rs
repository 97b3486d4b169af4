//! The food-delivery world: geometry, scripted people, determinism and replay.

mod common;

use adaptask_sim::{BURGER, GoalOutcome, WAFFLE, perception, replay};
use adaptask_sim_ipc::{HumanStatus, NavStatus};
use common::{carrier_run, mission_dir, scenario, world};

const SCENARIOS: [&str; 5] = [
    "self-sufficient.yaml",
    "needs-help-alone.yaml",
    "bedridden-alone.yaml",
    "needs-help-with-visitor.yaml",
    "bedridden-with-nurse.yaml",
];

#[test]
fn every_place_is_free_and_reachable_for_both_footprints() {
    let mut w = world("self-sufficient.yaml");
    let places: Vec<(String, [f64; 2])> = w
        .map()
        .places
        .iter()
        .map(|(n, p)| (n.clone(), [p.x, p.y]))
        .collect();
    let home = places.iter().find(|(n, _)| n == "home").expect("home").1;
    for model in [BURGER, WAFFLE] {
        for (name, at) in &places {
            assert!(
                w.is_free_for(model.radius, at[0], at[1]),
                "{name} is not free for a {}",
                model.name
            );
            assert!(
                w.plan_path(model.radius, home, *at).is_some(),
                "{name} unreachable for a {}",
                model.name
            );
        }
    }
}

#[test]
fn rooms_hold_the_demo_places() {
    let w = world("self-sufficient.yaml");
    let map = w.map();
    let room = |place: &str| {
        let p = map.places[place];
        map.room_at(p.x, p.y).map(str::to_string)
    };
    assert_eq!(room("kitchen").as_deref(), Some("kitchen"));
    assert_eq!(room("patient_table").as_deref(), Some("patient_room"));
    assert_eq!(room("bed_side").as_deref(), Some("patient_room"));
    assert_eq!(room("waypoint_b").as_deref(), Some("corridor"));
}

#[test]
fn carrier_is_loaded_in_the_kitchen_and_the_self_sufficient_patient_takes_the_meal() {
    let mut w = world("self-sufficient.yaml");
    let script = carrier_run(&mut w, 6000);
    let outcomes: Vec<_> = script
        .outcomes()
        .map(|(r, o)| (r.to_string(), o.clone()))
        .collect();
    assert_eq!(outcomes, [("turtlebot1".to_string(), GoalOutcome::Done)]);
    assert_eq!(w.object("meal"), Some(("taken", "inpatient")));
}

#[test]
fn the_visitor_takes_the_meal_when_the_patient_needs_help() {
    let mut w = world("needs-help-with-visitor.yaml");
    carrier_run(&mut w, 6000);
    assert_eq!(w.object("meal"), Some(("taken", "visitor")));
}

#[test]
fn nobody_takes_the_meal_from_the_tray_of_a_lone_patient_who_needs_help() {
    let mut w = world("needs-help-alone.yaml");
    carrier_run(&mut w, 6000);
    assert_eq!(w.object("meal"), Some(("on-tray", "turtlebot1")));
}

#[test]
fn assistant_robot_unfolds_the_bed_table_and_places_the_meal() {
    use adaptask_sim_ipc::{CommandKind, EventKind, RobotCommand};
    let mut w = world("bedridden-alone.yaml");
    carrier_run(&mut w, 6000);
    assert_eq!(w.object("meal"), Some(("on-tray", "turtlebot1")));
    let carrier = w.robot_index("turtlebot1").expect("carrier");
    let (cx, cy, _) = w.pose(carrier).expect("pose");
    // Too far from the carrier: the pick fails with a reason.
    w.apply(&RobotCommand::act(1, "turtlebot2", "pick", "meal"));
    let events = w.drain_events();
    assert_eq!(
        events.last().map(|e| (e.event_kind(), e.detail.as_str())),
        Some((Some(EventKind::ActionFailed), "too far from turtlebot1"))
    );
    let drive = |w: &mut adaptask_sim::World, seq: u64, x: f64, y: f64| {
        w.apply(&RobotCommand::new(
            seq,
            "turtlebot2",
            CommandKind::GoToPoint,
            "",
            x,
            y,
        ));
        for _ in 0..4000 {
            w.step();
            if w.nav_status(w.robot_index("turtlebot2").expect("assistant"))
                != Some(NavStatus::Moving)
            {
                break;
            }
        }
        assert_eq!(
            w.nav_status(w.robot_index("turtlebot2").expect("assistant")),
            Some(NavStatus::Arrived)
        );
    };
    drive(&mut w, 2, cx, cy + 0.8);
    w.apply(&RobotCommand::act(3, "turtlebot2", "pick", "meal"));
    assert_eq!(w.object("meal"), Some(("held", "turtlebot2")));
    w.apply(&RobotCommand::new(
        4,
        "turtlebot2",
        CommandKind::GoToPlace,
        "bed_side",
        0.0,
        0.0,
    ));
    for _ in 0..4000 {
        w.step();
    }
    let assistant = w.robot_index("turtlebot2").expect("assistant");
    assert_eq!(
        w.nav_status(assistant),
        Some(NavStatus::Arrived),
        "at {:?}",
        w.pose(assistant)
    );
    w.apply(&RobotCommand::act(
        5,
        "turtlebot2",
        "place_on_bed_table",
        "meal",
    ));
    let last = w.drain_events().into_iter().last().expect("event");
    assert_eq!(
        (last.event_kind(), last.detail.as_str()),
        (
            Some(EventKind::ActionFailed),
            "bed_table is folded, not unfolded"
        )
    );
    w.apply(&RobotCommand::act(6, "turtlebot2", "unfold", "bed_table"));
    w.apply(&RobotCommand::act(
        7,
        "turtlebot2",
        "place_on_bed_table",
        "meal",
    ));
    assert_eq!(w.object("meal"), Some(("on-bed-table", "")));
    let state = w.state();
    let bed_table = perception::object_state(&state, "bed_table").expect("bed table");
    assert_eq!(bed_table.state, "unfolded");
}

#[test]
fn perception_answers_from_the_world_state() {
    let w = world("needs-help-with-visitor.yaml");
    let state = w.state();
    let in_room = perception::humans_in_room(&state, w.map(), "patient_room").expect("room exists");
    let ids: Vec<&str> = in_room.iter().map(|h| h.id.as_str()).collect();
    assert_eq!(ids, ["inpatient", "visitor"]);
    assert_eq!(in_room[0].status, HumanStatus::NeedsHelp);
    assert!(perception::humans_in_room(&state, w.map(), "attic").is_err());
    let near_kitchen = perception::humans_within(&state, 0.5, -7.0, 2.5);
    assert_eq!(near_kitchen.len(), 1);
    assert_eq!(near_kitchen[0].id, "kitchen_assistant");
    let pose = perception::own_pose(&state, "turtlebot2").expect("pose");
    assert!((pose.x - 6.0).abs() < 1e-9 && (pose.y - 7.0).abs() < 1e-9);
    assert_eq!(
        perception::nav_status(&state, "turtlebot1"),
        Ok(NavStatus::Idle)
    );
    let meal = perception::object_state(&state, "meal").expect("meal");
    assert_eq!((meal.state.as_str(), meal.holder), ("in-kitchen", None));
}

#[test]
fn same_scenario_and_seed_give_a_byte_identical_trace() {
    for name in SCENARIOS {
        let mut a = world(name);
        let mut b = world(name);
        carrier_run(&mut a, 3000);
        carrier_run(&mut b, 3000);
        assert!(
            a.trace_text().lines().count() > 300,
            "{name}: trace too short"
        );
        assert!(a.trace_text() == b.trace_text(), "{name}: traces differ");
    }
}

#[test]
fn a_recorded_run_replays_identically() {
    let mut recorded = world("self-sufficient.yaml");
    carrier_run(&mut recorded, 4000);
    let replayed =
        replay(world("self-sufficient.yaml"), recorded.trace_text(), 4000).expect("replays");
    assert!(recorded.trace_text().contains("\"type\":\"command\""));
    assert!(
        replayed == recorded.trace_text(),
        "replay differs from the recording"
    );
}

#[test]
fn another_seed_changes_the_run() {
    let dir = tempdir();
    let text = std::fs::read_to_string(scenario("self-sufficient.yaml")).expect("read");
    let path = dir.path().join("reseeded.yaml");
    std::fs::write(&path, text.replace("seed: 11", "seed: 99")).expect("write");
    let mut a = world("self-sufficient.yaml");
    let mut b = adaptask_sim::load_world(&mission_dir(), &path).expect("loads");
    carrier_run(&mut a, 3000);
    carrier_run(&mut b, 3000);
    let events = |w: &adaptask_sim::World| {
        w.trace_text()
            .lines()
            .filter(|l| l.contains("meal-loaded"))
            .map(|l| l.split("\"step\":").nth(1).unwrap_or("").to_string())
            .collect::<Vec<_>>()
    };
    assert_ne!(
        events(&a),
        events(&b),
        "the loading delay comes from the seed"
    );
}

#[test]
fn scenario_errors_name_the_file_line_and_field() {
    let dir = tempdir();
    let path = dir.path().join("bad.yaml");
    std::fs::write(&path, "seed: 1\nrobots:\n  turtlebot1: { place: home }\npeople:\n  - id: x\n    kind: visitor\n    place: home\n    mood: happy\n").expect("write");
    let err = adaptask_sim::load_world(&mission_dir(), &path).expect_err("unknown field");
    let text = err.to_string();
    assert!(
        text.contains("bad.yaml:8:") && text.contains("mood"),
        "{text}"
    );
    std::fs::write(&path, "seed: 1\nrobots:\n  turtlebot9: {}\n").expect("write");
    let err = adaptask_sim::load_world(&mission_dir(), &path).expect_err("unknown robot");
    assert!(err.to_string().contains("turtlebot9"), "{err}");
}

/// A temporary folder, removed when dropped.
fn tempdir() -> tempfile::TempDir {
    tempfile::tempdir().expect("temp dir")
}

#[test]
fn the_picture_shows_rooms_walls_people_meal_and_trajectories() {
    let mut w = world("self-sufficient.yaml");
    carrier_run(&mut w, 6000);
    let svg = adaptask_sim::svg::render(&w, "self-sufficient");
    assert!(svg.starts_with("<svg") && svg.trim_end().ends_with("</svg>"));
    for room in ["kitchen", "corridor", "patient_room", "charging_bay"] {
        assert!(
            svg.contains(&format!(">{room}</text>")),
            "room {room} missing"
        );
    }
    let walls = svg.matches(r##"stroke="#333" stroke-width="5""##).count();
    assert_eq!(walls, w.map().walls.len());
    assert_eq!(
        svg.matches("<polyline").count(),
        4,
        "one trajectory per robot"
    );
    assert!(svg.contains("inpatient (self-sufficient, by-table)"));
    assert!(svg.contains("meal (taken)"));
}

#[test]
fn a_goal_script_stops_at_a_failed_goal() {
    use adaptask_sim::GoalScript;
    let mut w = world("self-sufficient.yaml");
    let mut script = GoalScript::new(0);
    script.push("turtlebot1", "waypoint_a");
    script.push("turtlebot1", "nowhere");
    script.push("turtlebot1", "kitchen");
    for _ in 0..3000 {
        script.tick(&mut w);
        w.step();
    }
    let outcomes: Vec<GoalOutcome> = script.outcomes().map(|(_, o)| o.clone()).collect();
    assert_eq!(
        outcomes,
        [GoalOutcome::Failed {
            place: "nowhere".into(),
            status: NavStatus::UnknownPlace
        }]
    );
}
