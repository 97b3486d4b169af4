//! `adaptask plugin check --mission DIR [--scenario F]`: the food-delivery
//! triggers, checked in the food-delivery mission's world, decide in each
//! scenario as the scenario expects, with the context and params of the
//! alternative that names them; a skill is run for the tasks that use it;
//! bad paths are refused naming the path.

mod common;

use common::plugin_check;
use std::path::{Path, PathBuf};

/// The food-delivery mission folder of this repository.
fn mission() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../missions/food-delivery")
}

fn component(name: &str) -> &'static str {
    adaptask_plugin_artifacts::by_name(name)
        .unwrap_or_else(|| panic!("plugin `{name}` was built"))
        .path
}

fn path(p: &Path) -> &str {
    p.to_str().expect("utf-8 path")
}

/// The smoke-call lines of a check's output.
fn smoke_calls(text: &str) -> Vec<&str> {
    text.lines()
        .filter(|l| l.trim_start().starts_with("smoke call:"))
        .collect()
}

/// Each scenario with whether each trigger holds in it, as the scenario's
/// description says (bedridden-alone, needs-help-alone, self-care-or-company).
const EXPECTED: [(&str, [bool; 3]); 6] = [
    ("bedridden-alone.yaml", [true, true, false]),
    ("bedridden-with-nurse.yaml", [false, false, true]),
    ("needs-help-alone.yaml", [false, true, false]),
    ("needs-help-with-visitor.yaml", [false, false, true]),
    ("self-sufficient.yaml", [false, false, true]),
    ("spare-robot-bedridden-alone.yaml", [true, true, false]),
];

/// Each trigger with the alternative whose trigger it is.
const TRIGGERS: [(&str, &str); 3] = [
    ("trigger-bedridden-alone", "bed_table_service"),
    ("trigger-needs-help-alone", "assistant_places_meal"),
    ("trigger-self-care-or-company", "tray_handover"),
];

#[test]
fn each_food_delivery_trigger_decides_each_scenario_as_expected() {
    let dir = mission();
    let scenarios = dir.join("scenarios");
    let mut listed: Vec<String> = std::fs::read_dir(&scenarios)
        .expect("scenarios folder")
        .filter_map(|e| e.ok())
        .map(|e| e.file_name().to_string_lossy().into_owned())
        .filter(|n| n.ends_with(".yaml"))
        .collect();
    listed.sort();
    let covered: Vec<&str> = EXPECTED.iter().map(|(s, _)| *s).collect();
    assert_eq!(listed, covered, "every scenario has its expectation here");
    for (scenario, holds) in EXPECTED {
        let file = scenarios.join(scenario);
        for ((trigger, alternative), expected) in TRIGGERS.iter().zip(holds) {
            let (ok, text) = plugin_check(&[
                component(trigger),
                "--mission",
                path(&dir),
                "--scenario",
                path(&file),
            ]);
            assert!(ok, "{trigger} in {scenario} should pass:\n{text}");
            assert!(
                text.contains(&format!("scenario {}", file.display())),
                "{text}"
            );
            let calls = smoke_calls(&text);
            assert_eq!(calls.len(), 1, "one alternative names {trigger}:\n{text}");
            let call = calls[0];
            assert!(
                call.contains(&format!(
                    "evaluate(patient=inpatient, room=patient_room) for alternative `{alternative}` of `deliver_meal`"
                )),
                "{trigger} gets its alternative's context and params:\n{text}"
            );
            assert!(
                call.contains(&format!("→ {expected} (inpatient ")),
                "{trigger} in {scenario}: expected {expected}:\n{text}"
            );
        }
    }
}

/// Whether `trigger` holds in `scenario` according to `plugin check --mission`.
fn holds_in(trigger: &str, scenario: &Path) -> bool {
    let (ok, text) = plugin_check(&[
        component(trigger),
        "--mission",
        path(&mission()),
        "--scenario",
        path(scenario),
    ]);
    assert!(ok, "{trigger} in {}:\n{text}", scenario.display());
    let calls = smoke_calls(&text);
    assert_eq!(calls.len(), 1, "{text}");
    calls[0].contains("→ true (")
}

/// The verdicts of the check select, by the alternatives' priorities (the
/// default when none holds), the alternative each scenario's `expect:` names.
#[test]
fn the_verdicts_select_the_alternative_each_scenario_expects() {
    let folder = adaptask_mission::load(mission()).expect("the mission loads");
    let mut alternatives: Vec<_> = folder
        .alternatives
        .iter()
        .filter(|a| a.refines == "deliver_meal")
        .collect();
    alternatives.sort_by(|a, b| b.priority.cmp(&a.priority).then(a.name.cmp(&b.name)));
    for (scenario, _) in EXPECTED {
        let file = mission().join("scenarios").join(scenario);
        let expected = adaptask_sim::load_scenario(&file)
            .expect("the scenario loads")
            .scenario
            .expected("deliver_meal")
            .map(|alternative| alternative.map(str::to_string))
            .expect("the scenario says what it expects");
        let chosen = alternatives
            .iter()
            .find(|a| holds_in(&a.trigger.plugin, &file))
            .or_else(|| alternatives.iter().find(|a| a.default))
            .map(|a| a.name.clone());
        assert_eq!(chosen, expected, "{scenario}");
    }
}

#[test]
fn reasons_come_from_the_scenario_and_its_clinical_records() {
    let dir = mission();
    let file = dir.join("scenarios/needs-help-with-visitor.yaml");
    let (ok, text) = plugin_check(&[
        component("trigger-self-care-or-company"),
        "--mission",
        path(&dir),
        "--scenario",
        path(&file),
    ]);
    assert!(ok, "{text}");
    assert!(
        text.contains("knowledge: inpatient.mobility=needs-help"),
        "the run's clinical records:\n{text}"
    );
    assert!(
        text.contains("→ true (inpatient needs-help, 1 other person in patient_room)"),
        "{text}"
    );
}

#[test]
fn the_default_scenario_is_the_first_by_name() {
    let dir = mission();
    let (ok, text) = plugin_check(&[
        component("trigger-bedridden-alone"),
        "--mission",
        path(&dir),
    ]);
    assert!(ok, "{text}");
    assert!(text.contains("scenarios/bedridden-alone.yaml"), "{text}");
    assert!(
        text.contains("→ true (inpatient bedridden, alone in patient_room)"),
        "{text}"
    );
}

#[test]
fn a_plugin_no_alternative_names_is_called_in_place_of_each_trigger() {
    let dir = mission();
    let temp = tempfile::tempdir().expect("temp dir");
    let copy = temp.path().join("my-trigger.wasm");
    std::fs::copy(component("trigger-bedridden-alone"), &copy).expect("copies");
    let (ok, text) = plugin_check(&[path(&copy), "--mission", path(&dir)]);
    assert!(ok, "{text}");
    assert!(
        text.contains("no alternative of mission `food-delivery` names `my-trigger`"),
        "{text}"
    );
    let calls = smoke_calls(&text);
    assert_eq!(calls.len(), 3, "one call per alternative:\n{text}");
    for (_, alternative) in TRIGGERS {
        assert!(
            calls
                .iter()
                .any(|c| c.contains(&format!("alternative `{alternative}`"))),
            "{alternative}:\n{text}"
        );
    }
}

#[test]
fn a_mission_without_scenarios_has_its_map_alone() {
    let temp = tempfile::tempdir().expect("temp dir");
    let dir = temp.path().join("food-delivery");
    std::fs::create_dir_all(dir.join("alternatives")).expect("creates");
    let source = mission();
    for file in ["mission.yaml", "map.yaml", "robots.yaml", "skills.yaml"] {
        std::fs::copy(source.join(file), dir.join(file)).expect("copies");
    }
    for entry in std::fs::read_dir(source.join("alternatives")).expect("alternatives") {
        let entry = entry.expect("entry");
        std::fs::copy(
            entry.path(),
            dir.join("alternatives").join(entry.file_name()),
        )
        .expect("copies");
    }
    let (ok, text) = plugin_check(&[
        component("trigger-bedridden-alone"),
        "--mission",
        path(&dir),
    ]);
    assert!(text.contains("its map alone"), "{text}");
    assert!(text.contains("knowledge: no facts"), "{text}");
    assert!(
        !ok,
        "without a scenario there is no clinical record:\n{text}"
    );
    assert!(
        text.contains("the knowledge base has no clinical record `inpatient.mobility`"),
        "{text}"
    );
    assert!(text.contains("in the mission's world"), "{text}");
}

#[test]
fn bad_paths_are_refused_naming_the_path() {
    let trigger = component("trigger-bedridden-alone");
    let temp = tempfile::tempdir().expect("temp dir");

    let missing = temp.path().join("no-such-mission");
    let (ok, text) = plugin_check(&[trigger, "--mission", path(&missing)]);
    assert!(!ok);
    assert!(
        text.contains(&format!(
            "--mission {}: no such mission folder",
            missing.display()
        )),
        "{text}"
    );

    let empty = temp.path().join("empty");
    std::fs::create_dir_all(&empty).expect("creates");
    let (ok, text) = plugin_check(&[trigger, "--mission", path(&empty)]);
    assert!(!ok);
    assert!(
        text.contains(&format!("--mission {}", empty.display())),
        "{text}"
    );
    assert!(
        text.contains("mission.yaml"),
        "the missing file is named:\n{text}"
    );

    let dir = mission();
    let no_scenario = dir.join("scenarios/no-such-scenario.yaml");
    let (ok, text) = plugin_check(&[
        trigger,
        "--mission",
        path(&dir),
        "--scenario",
        path(&no_scenario),
    ]);
    assert!(!ok);
    assert!(
        text.contains(&format!(
            "--scenario {}: no such scenario file",
            no_scenario.display()
        )),
        "{text}"
    );

    let broken = temp.path().join("broken.yaml");
    std::fs::write(&broken, "people: [ { id: x, kind: dragon } ]\n").expect("writes");
    let (ok, text) = plugin_check(&[
        trigger,
        "--mission",
        path(&dir),
        "--scenario",
        path(&broken),
    ]);
    assert!(!ok);
    assert!(text.contains(&broken.display().to_string()), "{text}");

    let (ok, text) = plugin_check(&[trigger, "--scenario", path(&broken)]);
    assert!(!ok, "--scenario needs --mission:\n{text}");
    assert!(text.contains("--mission"), "{text}");
}

/// A shipped mission folder of this repository.
fn shipped(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../missions")
        .join(name)
}

/// A catalogue skill is run in the mission's world for every task whose
/// skill's descriptor names it, with the task's params and the reserved
/// `skill`, by the robot of the task's role; a skill whose runs fail fails
/// the check with `--mission` too, naming the task.
#[test]
fn a_skill_is_run_for_each_task_of_the_mission_that_uses_it() {
    let dir = shipped("lab-sample-logistics");
    let (ok, text) = plugin_check(&[component("skill-operate-drawer"), "--mission", path(&dir)]);
    assert!(ok, "{text}");
    assert!(
        text.contains("mission `lab-sample-logistics`") && text.contains("scenario "),
        "{text}"
    );
    let calls = smoke_calls(&text);
    // Two tasks of the mission and two of each of its three alternatives.
    assert_eq!(
        calls.len(),
        8,
        "one call per task operating the drawer:\n{text}"
    );
    assert!(
        calls[0].contains(
            "smoke call: open_drawer_for_nurse run(object=locked_drawer, skill=operate_drawer) as `transporter1`, "
        ),
        "{text}"
    );
    assert!(
        calls.iter().any(|c| c.contains(
            "smoke call: open_drawer_for_arm (alternative `lab_arm_unloads`) run(object=locked_drawer, skill=operate_drawer) as `transporter1`"
        )),
        "{text}"
    );
    for call in &calls {
        assert!(call.contains("tick(s) → Running, halted"), "{text}");
    }

    // The pick of the lab assistant, a role of an alternative only.
    let (ok, text) = plugin_check(&[component("skill-pick-place"), "--mission", path(&dir)]);
    assert!(ok, "{text}");
    assert!(
        text.contains(
            "smoke call: assistant_picks_sample (alternative `assistant_robot_unloads`) run(object=sample, skill=pick_sample) as `lab_rover1`"
        ),
        "{text}"
    );

    // A mission that does not use the plugin: the sample world's call.
    let (ok, text) = plugin_check(&[component("fault-skill-fails"), "--mission", path(&dir)]);
    assert!(!ok, "{text}");
    assert!(
        text.contains(
            "no task of mission `lab-sample-logistics` runs a skill whose plugin is `fault-skill-fails`"
        ),
        "{text}"
    );
    assert!(
        text.contains("FAIL: the skill's run failed in the sample world: the gripper is broken"),
        "{text}"
    );

    // The same failing skill where the mission runs it: the task is named.
    let temp = tempfile::tempdir().expect("temp dir");
    let copy = temp.path().join("skill-operate-drawer.wasm");
    std::fs::copy(component("fault-skill-fails"), &copy).expect("copies");
    let (ok, text) = plugin_check(&[path(&copy), "--mission", path(&dir)]);
    assert!(!ok, "{text}");
    assert_eq!(smoke_calls(&text).len(), 8, "{text}");
    assert!(
        text.contains(
            "FAIL: the skill's run failed in the mission's world for task `open_drawer_for_nurse`: the gripper is broken; "
        ),
        "{text}"
    );
    assert!(
        text.contains(
            "task `close_drawer_after_arm` (alternative `lab_arm_unloads`): the gripper is broken"
        ),
        "{text}"
    );
}
