//! Data-driven tests over every mission folder under `missions/`: each one
//! loads and validates, its iHTN drawing is well-formed DOT, and its
//! synthesized plans match the committed snapshot (`tests/snapshots/`,
//! blessed with `INSTA_UPDATE=always` or `cargo insta review`).
//!
//! A folder added under `missions/` must be listed in [`mission_tests!`]:
//! `every_mission_folder_is_listed` fails otherwise.

use std::path::{Path, PathBuf};

use adaptask_mission::{MissionFolder, check_plans, dot, form, load, synthesize};

fn missions_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../missions")
}

fn load_mission(name: &str) -> MissionFolder {
    let dir = missions_dir().join(name);
    match load(&dir) {
        Ok(folder) => folder,
        Err(errors) => panic!("missions/{name} does not load:\n{errors}"),
    }
}

/// Everything checked for one mission folder.
fn check_mission(name: &str) {
    let folder = load_mission(name);
    assert_eq!(
        folder.mission.name, name,
        "mission name must match its folder"
    );
    assert!(
        folder.alternatives.len() >= 2 || name == "food-delivery",
        "missions/{name}: at least two alternatives expected"
    );
    let graph = dot::ihtn(&folder);
    if let Err(err) = dot::lint::check(&graph) {
        panic!("missions/{name}: iHTN DOT is malformed: {err}\n{graph}");
    }
    let coalition = match form(&folder) {
        Ok(coalition) => coalition,
        Err(err) => panic!("missions/{name}: {err}"),
    };
    let plans = synthesize(&folder, &coalition);
    if let Err(err) = check_plans(&folder, &plans) {
        panic!("missions/{name}: synthesized plans fail the checks: {err}");
    }
    let drawing = dot::plans::plans(&folder, &plans);
    if let Err(err) = dot::lint::check(&drawing) {
        panic!("missions/{name}: plans DOT is malformed: {err}\n{drawing}");
    }
    insta::assert_json_snapshot!(format!("plans-{name}"), plans);
}

macro_rules! mission_tests {
    ($($test:ident => $folder:literal),+ $(,)?) => {
        /// The folders the macro lists.
        const LISTED: &[&str] = &[$($folder),+];
        $(
            #[test]
            fn $test() {
                check_mission($folder);
            }
        )+
    };
}

mission_tests! {
    food_delivery => "food-delivery",
    vital_signs_monitoring => "vital-signs-monitoring",
    medicine_logistics => "medicine-logistics",
    lab_sample_logistics => "lab-sample-logistics",
    nursing_home_day => "nursing-home-day",
    welcoming_visitors => "welcoming-visitors",
}

#[test]
fn every_mission_folder_is_listed() {
    let mut on_disk: Vec<String> = std::fs::read_dir(missions_dir())
        .expect("missions/ is readable")
        .map(|entry| entry.expect("directory entry"))
        .filter(|entry| entry.path().is_dir())
        .map(|entry| entry.file_name().to_string_lossy().into_owned())
        .collect();
    on_disk.sort();
    let mut listed: Vec<String> = LISTED.iter().map(|s| (*s).to_owned()).collect();
    listed.sort();
    assert_eq!(
        on_disk, listed,
        "every folder under missions/ needs a line in mission_tests! (host/mission/tests/missions.rs)"
    );
}

/// The drawing conventions of the paper's figures, on the paper's mission.
#[test]
fn food_delivery_drawing_follows_the_paper() {
    let folder = load_mission("food-delivery");
    let graph = dot::ihtn(&folder);
    let line = |needle: &str| {
        graph
            .lines()
            .find(|l| l.contains(needle))
            .unwrap_or_else(|| panic!("no line with {needle} in\n{graph}"))
            .to_owned()
    };
    assert!(line("\"main/deliver_meal\" [").contains("style=dashed"));
    assert!(line("\"main/meal_delivery#method\" [").contains("shape=diamond"));
    assert!(line("\"main/load_meal#method\" [").contains("shape=parallelogram"));
    assert!(line("\"main/place_on_tray\" [").contains("kitchen_assistant (not managed)"));
    let attach = line("\"main/deliver_meal\" -> \"alt.tray_handover/deliver_meal_alt_1\"");
    assert!(
        attach.contains("style=dashed") && attach.contains("trigger trigger-self-care-or-company")
    );
    assert_eq!(graph.matches("subgraph \"cluster_alt_").count(), 3);

    let coalition = form(&folder).expect("coalition");
    let plans = synthesize(&folder, &coalition);
    let drawing = dot::plans::plans(&folder, &plans);
    for robot in &plans.robots {
        assert!(drawing.contains(&format!("subgraph \"cluster_robot_{}\"", robot.robot)));
    }
    // Every send (main plans and adaptation plans) is drawn as one edge to its wait.
    let sends = plans
        .robots
        .iter()
        .flat_map(|r| r.main.iter().chain(r.alternatives.values().flatten()))
        .filter(|s| s.kind == adaptask_mission::StepKind::Send)
        .count();
    assert!(
        sends > 0,
        "food-delivery's alternatives synchronise two robots"
    );
    assert_eq!(drawing.matches("style=dotted, color=blue").count(), sends);
}
