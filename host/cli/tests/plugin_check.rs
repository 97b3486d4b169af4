//! `adaptask plugin check` accepts every real plugin and rejects every fault
//! plugin with its own plain reason. The plugins the sample (food-delivery)
//! world suits are checked there; every other one with `--mission` of each
//! shipped mission that names it, with the params that mission gives it.

mod common;

use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};

use adaptask_plugin_artifacts::{Kind, PLUGINS};
use common::plugin_check;

/// The skills no task of any shipped mission runs, though a `skills.yaml`
/// names them (`--mission` falls back to the sample world's call, which
/// must pass: every shipped plugin passes its own check).
/// `skill-uv-disinfect`: nursing-home-day's night-time cleaning robot has
/// it and is no candidate for any role; its sample call `act(pick, meal)`
/// is answered by the sample world's `pick` action, as every data-action
/// skill's is. `skill-query-lab-status`: lab-sample-logistics names it for
/// its triggers' costing only.
const RUN_BY_NO_TASK: [&str; 2] = ["skill-query-lab-status", "skill-uv-disinfect"];

/// What the check adds when a skill fails in the sample world.
const SAMPLE_HINT: &str = "the sample parameters may not suit this skill; check it with --mission DIR of a mission that uses it";

/// What the check must say about each fault plugin; `None` for the
/// fixtures that are no faults (built for 0.2.0, or probing 0.2.1), which
/// must pass.
fn expected_reason(fault: &str) -> Option<&'static str> {
    if matches!(
        fault,
        "compat-trigger-0-2-0" | "compat-skill-0-2-0" | "probe-skill"
    ) {
        return None;
    }
    Some(match fault {
        "fault-infinite-loop" => "exceeded its deadline",
        "fault-memory-bomb" => "exceeded its memory limit",
        "fault-trap" => "fault-trap panics on purpose",
        "fault-capability" => "sandbox held",
        "fault-wrong-world" => {
            "import `adaptask:mission/motion@0.2.2`: is not offered to trigger plugins"
        }
        "fault-old-version" => "built for adaptask:mission@0.1.0",
        "fault-newer-version" => "built for adaptask:mission@0.2.3",
        "fault-initial-memory" => "asks for 1073741824 bytes of initial memory",
        "fault-skill-fails" => "the skill's run failed in the sample world: the gripper is broken",
        "fault-huge-output" => "more than its limit",
        other => panic!("no expectation for fault plugin `{other}`: add one here"),
    })
}

fn check(path: &str, world: Option<&str>) -> (bool, String) {
    let mut args = vec![path];
    if let Some(w) = world {
        args.extend(["--world", w]);
    }
    plugin_check(&args)
}

/// The plugins the `plugin:` lines of `file` name.
fn named_plugins(file: &Path) -> BTreeSet<String> {
    let text = std::fs::read_to_string(file)
        .unwrap_or_else(|e| panic!("cannot read {}: {e}", file.display()));
    text.lines()
        .filter_map(|line| {
            let value = line.trim_start().strip_prefix("plugin:")?;
            let value = value.split('#').next().unwrap_or_default().trim();
            (!value.is_empty()).then(|| value.to_string())
        })
        .collect()
}

/// A shipped mission: its folder, the plugins its `skills.yaml` names and
/// those its alternatives' triggers name.
struct Shipped {
    dir: PathBuf,
    skills: BTreeSet<String>,
    triggers: BTreeSet<String>,
}

/// The shipped missions (`missions/*/`), by folder name.
fn shipped_missions() -> BTreeMap<String, Shipped> {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../missions");
    let mut missions = BTreeMap::new();
    for entry in std::fs::read_dir(&root).expect("missions/") {
        let dir = entry.expect("entry").path();
        if !dir.join("skills.yaml").is_file() {
            continue;
        }
        let mut triggers = BTreeSet::new();
        if let Ok(files) = std::fs::read_dir(dir.join("alternatives")) {
            for file in files {
                let file = file.expect("entry").path();
                if file.extension().is_some_and(|e| e == "yaml") {
                    triggers.extend(named_plugins(&file));
                }
            }
        }
        let name = dir
            .file_name()
            .expect("name")
            .to_string_lossy()
            .into_owned();
        missions.insert(
            name,
            Shipped {
                skills: named_plugins(&dir.join("skills.yaml")),
                triggers,
                dir,
            },
        );
    }
    missions
}

fn assert_passes(name: &str, ok: bool, text: &str) {
    assert!(ok, "{name} should pass:\n{text}");
    assert!(text.contains("OK: "), "{text}");
}

/// Whether the check ran the skill for a task of the mission (else it fell
/// back to the sample world's call).
fn ran_mission_tasks(text: &str) -> bool {
    text.lines().any(|l| {
        l.trim_start()
            .strip_prefix("smoke call: ")
            .is_some_and(|call| call.contains(" run("))
    })
}

/// Checks a plugin the sample world does not suit with `--mission` of each
/// shipped mission naming it; a skill that no task of them runs must be
/// listed in [`RUN_BY_NO_TASK`], and its fallback must pass.
fn check_in_missions(plugin: &str, path: &str, kind: Kind, missions: &BTreeMap<String, Shipped>) {
    let naming: Vec<&Shipped> = missions
        .values()
        .filter(|m| match kind {
            Kind::Skill => m.skills.contains(plugin),
            _ => m.triggers.contains(plugin),
        })
        .collect();
    assert!(
        !naming.is_empty(),
        "{plugin}: no shipped mission names it and the food-delivery sample world does not suit it"
    );
    let listed = RUN_BY_NO_TASK.contains(&plugin);
    let mut run_by_a_task = false;
    for mission in naming {
        let dir = mission.dir.to_str().expect("utf-8 path");
        let (ok, text) = plugin_check(&[path, "--mission", dir]);
        let context = format!("{plugin} --mission {dir}");
        if kind == Kind::Trigger {
            assert_passes(&context, ok, &text);
            continue;
        }
        if ran_mission_tasks(&text) {
            run_by_a_task = true;
            assert_passes(&context, ok, &text);
            continue;
        }
        assert!(text.contains("no task of mission"), "{context}:\n{text}");
        assert!(
            listed,
            "{context}: no task runs it; list it in RUN_BY_NO_TASK:\n{text}"
        );
        assert_passes(&context, ok, &text);
    }
    if kind == Kind::Skill {
        assert!(
            !(run_by_a_task && listed),
            "{plugin}: a shipped mission's task runs it now; drop it from RUN_BY_NO_TASK"
        );
    }
}

#[test]
fn accepts_real_plugins_and_rejects_each_fault_plainly() {
    let missions = shipped_missions();
    let food_delivery = &missions["food-delivery"];
    for plugin in PLUGINS {
        match plugin.kind {
            Kind::Trigger if food_delivery.triggers.contains(plugin.name) => {
                let (ok, text) = check(plugin.path, None);
                assert_passes(plugin.name, ok, &text);
            }
            Kind::Skill if food_delivery.skills.contains(plugin.name) => {
                let (ok, text) = check(plugin.path, None);
                assert_passes(plugin.name, ok, &text);
            }
            Kind::Trigger | Kind::Skill => {
                check_in_missions(plugin.name, plugin.path, plugin.kind, &missions);
            }
            Kind::Fault => {
                let (ok, text) = check(plugin.path, None);
                let Some(reason) = expected_reason(plugin.name) else {
                    assert!(ok, "fixture {} should pass:\n{text}", plugin.name);
                    assert!(text.contains("OK: "), "{text}");
                    continue;
                };
                assert!(!ok, "{} should fail:\n{text}", plugin.name);
                assert!(text.contains("FAIL: "), "{text}");
                assert!(
                    text.contains(reason),
                    "{}: expected `{reason}` in\n{text}",
                    plugin.name
                );
            }
        }
    }
}

/// A skill that fails in the sample world says the sample parameters may
/// not suit it and how to check it in a mission.
#[test]
fn a_failing_sample_run_points_to_mission() {
    let fault = adaptask_plugin_artifacts::by_name("fault-skill-fails").expect("built");
    let (ok, text) = check(fault.path, None);
    assert!(!ok, "{text}");
    assert!(text.contains(SAMPLE_HINT), "{text}");
}

#[test]
fn names_the_missing_export_when_checked_against_the_wrong_world() {
    let skill = adaptask_plugin_artifacts::by_name("skill-navigate").expect("built");
    let (ok, text) = check(skill.path, Some("trigger"));
    assert!(!ok);
    assert!(text.contains("the function `evaluate`"), "{text}");
}

#[test]
fn rejects_a_file_that_is_not_a_component() {
    let dir = std::env::temp_dir().join(format!("adaptask-plugin-check-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    let file = dir.join("notes.wasm");
    std::fs::write(&file, "just some text").expect("writes");
    let (ok, text) = check(file.to_str().expect("utf-8 path"), None);
    let _ = std::fs::remove_dir_all(&dir);
    assert!(!ok);
    assert!(text.contains("not a WebAssembly component"), "{text}");
    assert!(text.contains("wasm32-wasip2"), "{text}");
}
