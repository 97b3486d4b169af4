//! `MissionPlugins`: the shipped plugins and a mission folder's own, by name;
//! a shipped name is taken only with `overrides = true`; every plugin a
//! mission names is checked against the world its use demands, loading the
//! folder's own in a real plugin host.

use std::path::Path;

use adaptask_mission::ErrorKind;
use adaptask_plugin_host::{HostConfig, PluginHost};
use adaptask_plugin_sdk::{BuildOptions, manifest, stamp};
use adaptask_run::MissionPlugins;

fn load(mission: &Path) -> Result<MissionPlugins, adaptask_mission::LoadErrors> {
    MissionPlugins::load(mission, BuildOptions::default(), &mut |n| {
        panic!("nothing is built here, yet {} was", n.name)
    })
}

fn shipped(name: &str) -> &'static [u8] {
    adaptask_plugin_artifacts::by_name(name)
        .unwrap_or_else(|| panic!("{name} is shipped"))
        .embedded
}

/// A plugin project `plugins/<dir>` named `name` whose current component
/// (with its stamp) is `bytes`, so that loading it builds nothing.
fn built_project(mission: &Path, dir: &str, name: &str, overrides: bool, bytes: &[u8]) {
    let project = mission.join("plugins").join(dir);
    std::fs::create_dir_all(project.join("build")).expect("project");
    std::fs::write(
        project.join(manifest::FILE),
        format!(
            "name = \"{name}\"\nworld = \"trigger\"\nlang = \"python\"\noverrides = {overrides}\n"
        ),
    )
    .expect("manifest");
    std::fs::write(project.join("app.py"), "# a trigger\n").expect("source");
    let component = project.join("build").join(format!("{name}.wasm"));
    std::fs::write(&component, bytes).expect("component");
    let manifest = manifest::read(&project).expect("manifest");
    let sources = stamp::sources_hash(&project, &manifest).expect("hash");
    stamp::Stamp::new(sources, bytes)
        .write(&component)
        .expect("stamp");
}

#[test]
fn the_shipped_plugins_come_without_a_folder() {
    let dir = tempfile::tempdir().expect("temp dir");
    let plugins = load(dir.path()).expect("no plugins/ is no plugin of its own");
    assert!(plugins.folder_plugins().is_empty());
    assert!(plugins.names().any(|n| n == "skill-navigate"));
    assert!(
        plugins.names().all(|n| !n.starts_with("fault-")),
        "no fault plugin"
    );
}

#[test]
fn a_shipped_name_is_taken_only_by_a_project_that_overrides() {
    let dir = tempfile::tempdir().expect("temp dir");
    let replacement = shipped("trigger-needs-help-alone");
    built_project(
        dir.path(),
        "mine",
        "trigger-bedridden-alone",
        false,
        replacement,
    );
    let errors = load(dir.path()).expect_err("a clash");
    assert_eq!(errors.0.len(), 1, "{errors}");
    assert!(
        matches!(&errors.0[0].kind, ErrorKind::ShadowsShippedPlugin { name, .. } if name == "trigger-bedridden-alone"),
        "{errors}"
    );
    let text = errors.to_string();
    assert!(text.contains("mine/adaptask.toml:1:8"), "{text}");
    assert!(text.contains("overrides = true"), "{text}");

    built_project(
        dir.path(),
        "mine",
        "trigger-bedridden-alone",
        true,
        replacement,
    );
    let plugins = load(dir.path()).expect("an override");
    assert_eq!(
        plugins.bytes("trigger-bedridden-alone"),
        Some(replacement),
        "the folder's component replaces the shipped one"
    );
    assert_eq!(plugins.folder_plugins().len(), 1);
}

#[test]
fn a_folder_plugin_is_checked_against_the_world_its_use_demands() {
    let repo = Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    let folder = adaptask_mission::load(repo.join("missions/food-delivery")).expect("loads");
    let dir = tempfile::tempdir().expect("temp dir");
    std::fs::create_dir_all(dir.path().join("plugins")).expect("plugins/");
    // A skill component under the name an alternative's trigger uses.
    let mut renamed = folder.clone();
    let alt = renamed
        .alternatives
        .iter_mut()
        .find(|a| a.name == "bed_table_service")
        .expect("alternative 3");
    alt.trigger.plugin = "trigger-my-bed-table".into();
    std::fs::write(
        dir.path().join("plugins/trigger-my-bed-table.wasm"),
        shipped("skill-navigate"),
    )
    .expect("component");
    let plugins = load(dir.path()).expect("loads");
    let host = PluginHost::new(HostConfig::default()).expect("plugin host");
    plugins
        .check_names(&renamed)
        .expect("by name it exists; a bare component's world is known once loaded");
    let errors = plugins
        .check(&renamed, &host)
        .expect_err("a skill used as a trigger");
    assert_eq!(errors.0.len(), 1, "{errors}");
    let text = errors.to_string();
    assert!(
        text.contains("bed_table_service.yaml:"),
        "located at the use: {text}"
    );
    assert!(
        text.contains("plugin `trigger-my-bed-table` (the trigger of alternative `bed_table_service`) must be a trigger plugin"),
        "{text}"
    );

    // The right world loads and passes.
    std::fs::write(
        dir.path().join("plugins/trigger-my-bed-table.wasm"),
        shipped("trigger-bedridden-alone"),
    )
    .expect("component");
    let plugins = load(dir.path()).expect("loads");
    plugins
        .check(&renamed, &host)
        .expect("a trigger used as a trigger");
}
