//! Malformed mission folders and scenarios, mutated from food delivery as a
//! user's mistakes would be: each gets one clear error that says what and
//! where (file:line:col), printed once, and nothing runs. A closed stdout
//! ends a command quietly.

use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};

mod common;
use common::{copy_folder, repo, text};

fn adaptask(home: &Path) -> Command {
    let mut command = Command::new(env!("CARGO_BIN_EXE_adaptask"));
    command
        .env("XDG_RUNTIME_DIR", home)
        .env("XDG_CACHE_HOME", home.join("cache"))
        .env_remove("RUST_LOG");
    command
}

/// A copy of food delivery in `home`, with `file` edited by replacing `from`
/// (which must occur) with `to`.
fn mutated(home: &Path, file: &str, from: &str, to: &str) -> PathBuf {
    let mission = home.join("food-delivery");
    copy_folder(&repo().join("missions/food-delivery"), &mission);
    let path = mission.join(file);
    let source = std::fs::read_to_string(&path).expect("source");
    assert!(source.contains(from), "`{from}` not in {file}");
    std::fs::write(&path, source.replacen(from, to, 1)).expect("write");
    mission
}

/// Runs `adaptask check` on `mission`; it must fail with `needle` in its
/// output, once.
fn check_refuses(home: &Path, mission: &Path, needle: &str) {
    let out = adaptask(home)
        .arg("check")
        .arg(mission)
        .output()
        .expect("adaptask check");
    let shown = text(&out);
    assert!(!out.status.success(), "accepted:\n{shown}");
    assert_eq!(
        shown.matches(needle).count(),
        1,
        "`{needle}` once in:\n{shown}"
    );
}

#[test]
fn a_number_that_overflows_to_infinity_is_refused_where_written() {
    let home = tempfile::tempdir().expect("temp dir");
    let mission = mutated(
        home.path(),
        "map.yaml",
        "home:              { x: -0.2, y: -1.5 }",
        "home:              { x: -0.2, y: -1e999 }",
    );
    check_refuses(
        home.path(),
        &mission,
        "map.yaml:5:7: the number is infinite, or too large to be one",
    );
}

#[test]
fn a_quoted_number_is_text_and_refused_where_a_number_is_expected() {
    let home = tempfile::tempdir().expect("temp dir");
    let mission = mutated(
        home.path(),
        "alternatives/tray_handover.yaml",
        "priority: 10",
        "priority: \"10\"",
    );
    check_refuses(
        home.path(),
        &mission,
        "tray_handover.yaml:5:11: `10` is quoted, so it is text, but a number is expected here",
    );
}

#[test]
fn a_second_yaml_document_is_refused_where_it_begins() {
    let home = tempfile::tempdir().expect("temp dir");
    let mission = home.path().join("food-delivery");
    copy_folder(&repo().join("missions/food-delivery"), &mission);
    let robots = mission.join("robots.yaml");
    let mut source = std::fs::read_to_string(&robots).expect("robots.yaml");
    let line = source.lines().count() + 1;
    source.push_str("---\nrobots: []\n");
    std::fs::write(&robots, source).expect("write");
    check_refuses(
        home.path(),
        &mission,
        &format!("robots.yaml:{line}:1: a second YAML document begins here"),
    );
}

#[test]
fn a_room_whose_min_is_not_below_its_max_is_refused_at_its_name() {
    let home = tempfile::tempdir().expect("temp dir");
    let mission = mutated(
        home.path(),
        "map.yaml",
        "kitchen:      { min: [-2.5, -8.5], max: [3.0, -5.0] }",
        "kitchen:      { min: [3.5, -8.5], max: [3.0, -5.0] }",
    );
    check_refuses(
        home.path(),
        &mission,
        "map.yaml:40:3: room `kitchen` is empty: its min x 3.5 is not below its max x 3",
    );
}

#[test]
fn a_robot_pose_in_a_wall_is_refused_by_check() {
    let home = tempfile::tempdir().expect("temp dir");
    // Inside the bed's west wall (x = -1.5, y 2..8.5). Every scenario sets
    // turtlebot1's pose, so only `check` reads this one.
    let mission = mutated(
        home.path(),
        "robots.yaml",
        "pose: { place: home }",
        "pose: { x: -1.45, y: 3.4 }",
    );
    let needle = "robots.yaml:9:16: robot `turtlebot1` (footprint radius 0.105 m) cannot start at (-1.45, 3.40): its footprint hits the wall";
    check_refuses(home.path(), &mission, needle);
}

#[test]
fn a_scenario_pose_in_a_wall_is_refused_by_check_as_run_refuses_it() {
    let home = tempfile::tempdir().expect("temp dir");
    let mission = mutated(
        home.path(),
        "scenarios/bedridden-alone.yaml",
        "turtlebot1: { place: home }",
        "turtlebot1: { x: -1.45, y: 3.4 }",
    );
    let needle = "bedridden-alone.yaml:6:15: robot `turtlebot1` (footprint radius 0.105 m) cannot start at (-1.45, 3.40): its footprint hits the wall";
    check_refuses(home.path(), &mission, needle);
    let out = adaptask(home.path())
        .arg("run")
        .arg(&mission)
        .arg("--scenario")
        .arg("bedridden-alone")
        .output()
        .expect("adaptask run");
    let shown = text(&out);
    assert!(!out.status.success(), "{shown}");
    assert_eq!(
        shown.matches(needle).count(),
        1,
        "`{needle}` once in:
{shown}"
    );
    assert!(!shown.contains("coalition formed"), "{shown}");
}

#[test]
fn a_file_above_the_size_limit_is_refused_before_it_is_parsed() {
    let home = tempfile::tempdir().expect("temp dir");
    let mission = home.path().join("food-delivery");
    copy_folder(&repo().join("missions/food-delivery"), &mission);
    let file = mission.join("mission.yaml");
    let mut source = std::fs::read_to_string(&file).expect("mission.yaml");
    source.push_str(&format!("# {}\n", "x".repeat(2 << 20)));
    std::fs::write(&file, source).expect("write");
    check_refuses(
        home.path(),
        &mission,
        "more than the limit of 1048576 bytes (1 MiB) for a mission-folder or scenario file",
    );
}

/// Runs food delivery with the `bedridden-alone` scenario edited; the run
/// must be refused with `needle`, located and printed once.
fn scenario_refused(from: &str, to: &str, needle: &str) {
    let home = tempfile::tempdir().expect("temp dir");
    let mission = repo().join("missions/food-delivery");
    let source =
        std::fs::read_to_string(mission.join("scenarios/bedridden-alone.yaml")).expect("scenario");
    assert!(source.contains(from), "`{from}` not in the scenario");
    let scenario = home.path().join("bad.yaml");
    std::fs::write(&scenario, source.replacen(from, to, 1)).expect("write");
    let out = adaptask(home.path())
        .arg("run")
        .arg(&mission)
        .arg("--scenario")
        .arg(&scenario)
        .output()
        .expect("adaptask run");
    let shown = text(&out);
    assert!(!out.status.success(), "accepted:\n{shown}");
    assert!(shown.contains(needle), "`{needle}` in:\n{shown}");
    assert_eq!(
        shown.matches("bad.yaml:").count(),
        1,
        "printed once:\n{shown}"
    );
}

#[test]
fn a_person_in_a_wall_or_outside_every_room_is_refused_where_placed() {
    scenario_refused(
        "position: { x: -1.45, y: -7.72 }",
        "position: { x: -1.4, y: 3.4 }",
        "bad.yaml:11:7: person `kitchen_assistant` (standing, a disc of radius 0.25 m) cannot start at (-1.40, 3.40): its footprint hits the wall from (-1.50, 2.00) to (-1.50, 8.50)",
    );
    scenario_refused(
        "position: { x: -1.45, y: -7.72 }",
        "position: { x: 100.0, y: 100.0 }",
        "bad.yaml:11:7: person `kitchen_assistant` (standing, a disc of radius 0.25 m) cannot start at (100.00, 100.00): its centre lies outside every room of the map",
    );
}

#[test]
fn scenario_errors_name_the_line() {
    scenario_refused(
        "turtlebot3: { x: 1.8",
        "turtlebot9: { x: 1.8",
        "bad.yaml:8:15: robot `turtlebot9` is not in",
    );
    scenario_refused(
        "turtlebot1: { place: home }",
        "turtlebot1: { place: nowhere }",
        "bad.yaml:6:15: robot `turtlebot1`: unknown place `nowhere`",
    );
    scenario_refused(
        "  - id: inpatient",
        "  - id: kitchen_assistant",
        "bad.yaml:14:7: person `kitchen_assistant` appears twice (first at line 11)",
    );
}

#[test]
fn a_command_whose_stdout_is_a_closed_pipe_ends_quietly() {
    let home = tempfile::tempdir().expect("temp dir");
    let mission = repo().join("missions/food-delivery");
    for args in [
        vec!["plan".into(), mission.clone().into_os_string()],
        vec!["graph".into(), mission.clone().into_os_string()],
        vec!["run".into(), mission.clone().into_os_string()],
    ] {
        let (reader, writer) = std::io::pipe().expect("pipe");
        drop(reader);
        let out = adaptask(home.path())
            .args(&args)
            .stdout(writer)
            .stderr(Stdio::piped())
            .output()
            .expect("adaptask");
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert!(
            out.status.success() && !stderr.contains("panicked") && !stderr.contains("Broken pipe"),
            "{args:?} into a closed pipe: {:?}: {stderr}",
            out.status
        );
    }
}
