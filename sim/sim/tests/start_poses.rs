//! Start poses that run into a wall, a person or another robot, or lie
//! outside the rooms, are refused with the file, line and column of the pose.

mod common;

use std::path::Path;

use adaptask_sim::{BURGER, Obstacle, RobotSpec, SimError, World, WorldSpec, load_world};
use common::mission_dir;

/// A temporary folder, removed when dropped.
fn tempdir() -> tempfile::TempDir {
    tempfile::tempdir().expect("temp dir")
}

/// `line:col` (1-based) of the first occurrence of `needle` in `text`.
fn line_col(text: &str, needle: &str) -> (usize, usize) {
    let at = text.find(needle).expect("needle in text");
    let before = &text[..at];
    let line = before.matches('\n').count() + 1;
    let col = at - before.rfind('\n').map_or(0, |i| i + 1) + 1;
    (line, col)
}

/// Loads `scenario` (text) against the food-delivery mission and returns the start-pose error.
fn refused(scenario: &str) -> (SimError, String) {
    let dir = tempdir();
    let path = dir.path().join("bad.yaml");
    std::fs::write(&path, scenario).expect("write");
    let err = load_world(&mission_dir(), &path).expect_err("the pose is refused");
    assert!(matches!(err, SimError::StartPose(_)), "{err}");
    let text = err.to_string();
    (err, text)
}

#[test]
fn a_scenario_pose_inside_a_wall_is_refused_at_its_line() {
    let scenario =
        "seed: 1\nrobots:\n  turtlebot1: { place: home }\n  turtlebot3: { x: 3.0, y: -4.0 }\n";
    let (err, text) = refused(scenario);
    let (line, col) = line_col(scenario, "{ x: 3.0");
    assert!(text.contains(&format!("bad.yaml:{line}:{col}: ")), "{text}");
    assert!(
        text.ends_with(
            "robot `turtlebot3` (footprint radius 0.105 m) cannot start at (3.00, -4.00): \
             its footprint hits the wall from (3.00, -6.30) to (3.00, -2.10)"
        ),
        "{text}"
    );
    let SimError::StartPose(bad) = err else {
        unreachable!()
    };
    assert_eq!(bad.robot, "turtlebot3");
    assert_eq!(
        bad.obstacle,
        Obstacle::Wall {
            from: [3.0, -6.3],
            to: [3.0, -2.1]
        }
    );
}

#[test]
fn two_robots_sent_to_the_same_place_overlap() {
    let scenario =
        "seed: 1\nrobots:\n  turtlebot1: { place: home }\n  turtlebot4: { place: home }\n";
    let (_, text) = refused(scenario);
    let (line, col) = line_col(scenario, "{ place: home }\n");
    let (line, col) = (line + 1, col); // turtlebot4's entry, one line below
    assert!(
        text.contains(&format!(
            "bad.yaml:{line}:{col}: robot `turtlebot4` (footprint radius 0.22 m) cannot start at (-0.20, -1.50): \
             its footprint overlaps robot `turtlebot1` at (-0.20, -1.50)"
        )),
        "{text}"
    );
}

#[test]
fn a_scenario_pose_on_a_person_is_refused() {
    let scenario = "seed: 1\nrobots:\n  turtlebot1: { x: 1.9, y: 6.9 }\npeople:\n  \
                    - id: visitor\n    kind: visitor\n    position: { x: 1.87, y: 6.66 }\n";
    let (_, text) = refused(scenario);
    assert!(text.contains("bad.yaml:3:15: "), "{text}");
    assert!(
        text.ends_with("its footprint overlaps person `visitor` at (1.87, 6.66)"),
        "{text}"
    );
}

#[test]
fn a_pose_outside_every_room_is_refused() {
    let scenario = "seed: 1\nrobots:\n  turtlebot1: { x: 10.0, y: 10.0 }\n";
    let (_, text) = refused(scenario);
    assert!(
        text.contains("bad.yaml:3:15: ") && text.ends_with("lies outside every room of the map"),
        "{text}"
    );
}

fn copy_dir(from: &Path, to: &Path) {
    std::fs::create_dir_all(to).expect("mkdir");
    for entry in std::fs::read_dir(from).expect("read dir") {
        let entry = entry.expect("entry");
        let target = to.join(entry.file_name());
        if entry.file_type().expect("type").is_dir() {
            copy_dir(&entry.path(), &target);
        } else {
            std::fs::copy(entry.path(), target).expect("copy");
        }
    }
}

#[test]
fn a_robots_yaml_pose_inside_a_wall_is_refused_at_its_line_in_robots_yaml() {
    let temp = tempdir();
    let dir = temp.path().join("mission");
    copy_dir(&mission_dir(), &dir);
    let robots_file = dir.join("robots.yaml");
    let robots = std::fs::read_to_string(&robots_file).expect("robots.yaml");
    let original = "pose: { x: 6.0, y: 7.0, theta: 3.14 }";
    assert!(robots.contains(original), "turtlebot2's pose moved");
    let robots = robots.replace(original, "pose: { x: 7.45, y: 7.0, theta: 3.14 }");
    std::fs::write(&robots_file, &robots).expect("write robots.yaml");
    let scenario = dir.join("scenarios/poses.yaml");
    // Listed without a pose: the robots.yaml pose.
    std::fs::write(&scenario, "seed: 1\nrobots:\n  turtlebot2: {}\n").expect("write");
    let err = load_world(&dir, &scenario).expect_err("refused");
    let (line, col) = line_col(&robots, "7.45");
    let text = err.to_string();
    assert!(
        text.contains(&format!(
            "robots.yaml:{line}:{col}: robot `turtlebot2` (footprint radius 0.22 m) cannot start at (7.45, 7.00): \
             its footprint hits the wall from (7.50, 2.00) to (7.50, 8.50)"
        )),
        "{text}"
    );
    // The same pose from a scenario without a robot list.
    std::fs::write(&scenario, "seed: 1\n").expect("write");
    let err = load_world(&dir, &scenario).expect_err("refused");
    assert!(
        err.to_string()
            .contains(&format!("robots.yaml:{line}:{col}: ")),
        "{err}"
    );
}

#[test]
fn a_world_built_in_code_refuses_overlapping_robots_without_a_location() {
    let spec = adaptask_sim::world_spec(&mission_dir(), &common::scenario("self-sufficient.yaml"))
        .expect("loads")
        .0;
    let robot = |id: &str, x: f64| RobotSpec {
        id: id.into(),
        model: BURGER,
        x,
        y: -1.5,
        theta: 0.0,
    };
    let err = World::new(WorldSpec {
        robots: vec![robot("a", 0.0), robot("b", 0.2)],
        humans: Vec::new(),
        ..spec.clone()
    })
    .expect_err("overlap");
    assert_eq!(
        err.to_string(),
        "robot `b` (footprint radius 0.105 m) cannot start at (0.20, -1.50): \
         its footprint overlaps robot `a` at (0.00, -1.50)"
    );
    World::new(WorldSpec {
        robots: vec![robot("a", 0.0), robot("b", 0.25)],
        humans: Vec::new(),
        ..spec
    })
    .expect("footprints apart");
}

#[test]
fn every_shipped_scenario_still_loads() {
    let missions = mission_dir().join("..");
    let mut loaded = 0;
    for mission in std::fs::read_dir(&missions).expect("missions") {
        let mission = mission.expect("entry").path();
        let Ok(scenarios) = std::fs::read_dir(mission.join("scenarios")) else {
            continue;
        };
        for scenario in scenarios {
            let scenario = scenario.expect("entry").path();
            if let Err(err) = load_world(&mission, &scenario) {
                panic!("{}: {err}", scenario.display());
            }
            loaded += 1;
        }
    }
    assert!(loaded >= 5, "only {loaded} scenarios found");
}
