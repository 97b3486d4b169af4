//! `run --watch`: an alternative file that appears in the mission folder of a
//! running mission is deployed into it and selected.

use std::path::Path;
use std::time::{Duration, Instant};

use adaptask_robot::Happening;
use adaptask_run::watch::FolderWatch;
use adaptask_run::{EmbeddedRun, RunConfig};

mod common;
use common::copy_dir;

#[test]
fn an_alternative_file_added_while_the_mission_runs_is_deployed_and_selected() {
    let source = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../missions/food-delivery");
    let dir = tempfile::tempdir().expect("temp dir");
    let mission = dir.path().join("food-delivery");
    copy_dir(&source, &mission);
    let alternative = mission.join("alternatives/bed_table_service.yaml");
    let text = std::fs::read_to_string(&alternative).expect("alternative");
    std::fs::remove_file(&alternative).expect("remove");

    let mut config = RunConfig::new(&mission);
    config.scenario = Some(mission.join("scenarios/bedridden-alone.yaml"));
    let mut run = EmbeddedRun::new(&config).expect("run");
    let mut watch = FolderWatch::start(&mission, run.coordinator()).expect("watch");
    // The mission runs until the carrier drives to the room...
    while !run
        .robots()
        .iter()
        .flat_map(|r| r.happenings())
        .any(|h| matches!(h, Happening::Started { task, .. } if task == "navigate_to_room"))
    {
        assert!(run.steps() < 40_000, "watchdog");
        run.step().expect("step");
    }
    // ...then the file appears (written under another name, then renamed).
    let staged = mission.join("alternatives/bed_table_service.yaml.tmp");
    std::fs::write(&staged, text).expect("write");
    std::fs::rename(&staged, &alternative).expect("rename");
    // The run holds still until the watcher has seen it (a watchdog, not a timing assertion).
    let deadline = Instant::now() + Duration::from_secs(30);
    while watch.apply(run.coordinator()) == 0 {
        assert!(
            Instant::now() < deadline,
            "watchdog: the new file was never seen"
        );
        std::thread::sleep(Duration::from_millis(10));
    }
    let selection = run.coordinator().status().adaptable[0].alternatives.clone();
    assert_eq!(selection[0], "bed_table_service", "deployed: {selection:?}");
    let report = run.run(40_000).expect("run");
    assert!(report.completed, "{:?}", report.failure);
    assert_eq!(report.choices["deliver_meal"], "bed_table_service");
}

/// Writes `bytes` to `path` under another name first, then renames it (how
/// a file is published into a watched folder).
fn publish(path: &Path, bytes: &[u8]) {
    let mut staged = path.as_os_str().to_owned();
    staged.push(".tmp");
    std::fs::write(&staged, bytes).expect("write");
    std::fs::rename(&staged, path).expect("rename");
}

#[test]
fn a_component_and_its_alternative_added_while_running_are_deployed_and_the_folder_still_checks() {
    let source = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../missions/food-delivery");
    let dir = tempfile::tempdir().expect("temp dir");
    let mission = dir.path().join("food-delivery");
    copy_dir(&source, &mission);
    let alternative = mission.join("alternatives/bed_table_service.yaml");
    let text = std::fs::read_to_string(&alternative).expect("alternative");
    std::fs::remove_file(&alternative).expect("remove");
    let renamed = text.replace(
        "plugin: trigger-bedridden-alone",
        "plugin: trigger-my-bed-table",
    );
    assert_ne!(renamed, text, "alternative 3 names trigger-bedridden-alone");
    std::fs::create_dir_all(mission.join("plugins")).expect("plugins/");

    let mut config = RunConfig::new(&mission);
    config.scenario = Some(mission.join("scenarios/bedridden-alone.yaml"));
    let mut run = EmbeddedRun::new(&config).expect("run");
    let mut watch = FolderWatch::start(&mission, run.coordinator()).expect("watch");
    while !run
        .robots()
        .iter()
        .flat_map(|r| r.happenings())
        .any(|h| matches!(h, Happening::Started { task, .. } if task == "navigate_to_room"))
    {
        assert!(run.steps() < 40_000, "watchdog");
        run.step().expect("step");
    }
    // The mission's own trigger (a copy of the shipped one under its own
    // name), then the alternative that names it.
    let component = adaptask_plugin_artifacts::by_name("trigger-bedridden-alone")
        .expect("shipped")
        .embedded;
    publish(
        &mission.join("plugins/trigger-my-bed-table.wasm"),
        component,
    );
    publish(&alternative, renamed.as_bytes());
    let deadline = Instant::now() + Duration::from_secs(30);
    loop {
        watch.apply(run.coordinator());
        let selection = run.coordinator().status().adaptable[0].alternatives.clone();
        if selection.first().map(String::as_str) == Some("bed_table_service") {
            break;
        }
        assert!(
            Instant::now() < deadline,
            "watchdog: never deployed ({selection:?})"
        );
        std::thread::sleep(Duration::from_millis(10));
    }
    let report = run.run(40_000).expect("run");
    assert!(report.completed, "{:?}", report.failure);
    assert_eq!(report.choices["deliver_meal"], "bed_table_service");

    // What the watch deployed from the folder is what the folder holds:
    // it passes the check a new run makes.
    let folder = adaptask_mission::load(&mission).expect("the folder loads");
    let plugins = adaptask_run::MissionPlugins::load(
        &mission,
        adaptask_plugin_sdk::BuildOptions::default(),
        &mut |_| {},
    )
    .expect("its plugins load");
    let host = adaptask_plugin_host::PluginHost::new(adaptask_plugin_host::HostConfig::default())
        .expect("plugin host");
    plugins
        .check(&folder, &host)
        .expect("the watched folder checks");
}
