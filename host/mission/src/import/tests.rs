//! The importer against MissionControl's reference files and broken input.

use std::path::{Path, PathBuf};

use super::*;

/// MissionControl's reference missions, copied into `tests/data/missioncontrol/`.
fn reference(file: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/data/missioncontrol")
        .join(file)
}

/// A fresh folder under the system temp dir, removed when dropped.
struct TempFolder(PathBuf);

impl TempFolder {
    fn new(tag: &str) -> Self {
        let dir =
            std::env::temp_dir().join(format!("adaptask-import-{tag}-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir).expect("temp dir is writable");
        Self(dir)
    }
}

impl Drop for TempFolder {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.0);
    }
}

fn import_reference(file: &str) -> (TempFolder, crate::MissionFolder) {
    let path = reference(file);
    let text = std::fs::read_to_string(&path)
        .unwrap_or_else(|err| panic!("cannot read {}: {err}", path.display()));
    let stem = file.trim_end_matches(".json").replace('_', "-");
    let files = import(&text, file, &ImportOptions::named(stem.clone())).expect("imports");
    let dir = TempFolder::new(&stem);
    for f in &files {
        std::fs::write(dir.0.join(&f.path), &f.contents).expect("writes");
    }
    match crate::load(&dir.0) {
        Ok(folder) => {
            // `adaptask check` accepts it: a coalition exists and the plans pass the checks.
            let coalition = crate::form(&folder)
                .unwrap_or_else(|err| panic!("imported {file} has no coalition: {err}"));
            let plans = crate::synthesize(&folder, &coalition);
            if let Err(err) = crate::check_plans(&folder, &plans) {
                panic!("imported {file}: plans fail the checks: {err}");
            }
            (dir, folder)
        }
        Err(errors) => {
            let dump: String = files
                .iter()
                .map(|f| format!("--- {}\n{}", f.path, f.contents))
                .collect();
            panic!("imported {file} does not load:\n{errors}\n{dump}")
        }
    }
}

fn leaves(folder: &crate::MissionFolder) -> Vec<(String, String, Option<String>)> {
    let mut out = Vec::new();
    folder.mission.root.walk(&mut |task| {
        if let crate::model::TaskKind::Concrete { role, skill, .. } = &task.kind {
            out.push((task.name.clone(), role.clone(), skill.clone()));
        }
    });
    out
}

#[test]
fn food_logistics_delivery_imports_and_loads() {
    let (_dir, folder) = import_reference("ihtn_fld.json");
    let roles: Vec<(&str, bool)> = folder
        .mission
        .roles
        .iter()
        .map(|(name, role)| (name.as_str(), role.managed))
        .collect();
    assert_eq!(
        roles,
        [("delivery1", false), ("patient1", false), ("r1", true)]
    );
    // `r2` is named on tasks only, never on an action: no role.
    let leaves = leaves(&folder);
    let names: Vec<&str> = leaves.iter().map(|(n, _, _)| n.as_str()).collect();
    assert_eq!(
        names,
        [
            "navto_kitchen",
            "wait_for_food_kitchen_r1",
            "wait_for_food_kitchen_delivery1",
            "navto_room_a",
            "approach_human_room_a_r1",
            "approach_human_room_a_patient1",
            "wait_for_human_to_fetch_room_a_r1",
            "wait_for_human_to_fetch_room_a_patient1",
        ]
    );
    // Human tasks end on a derived event, declared in map.yaml.
    let mut events = Vec::new();
    folder.mission.root.walk(&mut |task| {
        if let crate::model::TaskKind::Concrete {
            done_when: Some(event),
            ..
        } = &task.kind
        {
            events.push(event.as_str());
        }
    });
    assert_eq!(
        events,
        [
            "wait-for-food-kitchen-delivery1-done",
            "approach-human-room-a-patient1-done",
            "wait-for-human-to-fetch-room-a-patient1-done",
        ]
    );
    assert_eq!(folder.map.events, events);
    assert_eq!(folder.robots.len(), 1);
    assert_eq!(folder.robots[0].id, "r1");
    assert!(folder.map.places.contains_key("kitchen") && folder.map.places.contains_key("room_a"));
}

#[test]
fn food_logistics_pickup_imports_and_loads() {
    let (_dir, folder) = import_reference("ihtn_flp.json");
    let managed: Vec<&str> = folder
        .mission
        .roles
        .iter()
        .filter(|(_, r)| r.managed)
        .map(|(n, _)| n.as_str())
        .collect();
    assert_eq!(managed, ["r1", "r2"]);
    let leaves = leaves(&folder);
    // Two `navto` actions to the same room stay distinct tasks.
    assert!(
        leaves
            .iter()
            .any(|(n, r, _)| n == "navto_room_a" && r == "r1")
    );
    assert!(
        leaves
            .iter()
            .any(|(n, r, _)| n == "navto_room_a_2" && r == "r2")
    );
    // The patient's part of the joint action has no skill.
    assert!(
        leaves
            .iter()
            .any(|(n, r, s)| n == "pick_patient_dishes_patient1" && r == "patient1" && s.is_none())
    );
}

#[test]
fn lab_samples_imports_and_loads() {
    let (_dir, folder) = import_reference("ihtn_lsl.json");
    assert!(!folder.mission.roles["nurse"].managed);
    assert!(folder.mission.roles["lab_arm"].managed);
    assert!(folder.map.places.contains_key("pc_room_2"));
    let robot_ids: Vec<&str> = folder.robots.iter().map(|r| r.id.as_str()).collect();
    assert_eq!(robot_ids, ["lab_arm", "r1"]);
}

#[test]
fn malformed_json_names_the_line() {
    let text = "{\n  \"0\": {\"name\": \"ROOT\", \"type\": \"task\", \"parent\": \"-1\",\n         \"children\": [\"1\"}\n}\n";
    let err = import(text, "broken.json", &ImportOptions::named("m")).expect_err("syntax error");
    let message = err.to_string();
    assert!(message.starts_with("broken.json:3:"), "{message}");
}

#[test]
fn wrong_field_type_names_line_and_field() {
    let text = "{\n  \"0\": {\"name\": \"ROOT\", \"type\": \"task\", \"parent\": \"-1\",\n         \"agents\": 7}\n}\n";
    let err = import(text, "types.json", &ImportOptions::named("m")).expect_err("bad agents");
    let message = err.to_string();
    assert!(message.starts_with("types.json:3:"), "{message}");
    assert!(message.contains("a list of strings"), "{message}");
}

#[test]
fn unknown_child_names_the_json_path_and_line() {
    let text = r#"{
  "0": {"name": "ROOT", "type": "task", "parent": "-1", "children": ["1"]},
  "1": {"name": "ROOT_M", "type": "method", "parent": "0", "children": ["2", "9"]},
  "2": {"name": "navto", "type": "action", "parent": "1", "agents": ["r1"], "locations": ["Kitchen"]}
}"#;
    let err = import(text, "tree.json", &ImportOptions::named("m")).expect_err("dangling child");
    assert_eq!(
        err.to_string(),
        "tree.json:3: at $[\"1\"].children[1]: child \"9\" is not a node of the file"
    );
}

#[test]
fn structural_errors_are_specific() {
    let cases = [
        (
            r#"{"1": {"name": "T", "type": "task", "parent": "-1"}}"#,
            "no root node",
        ),
        (
            r#"{"0": {"name": "T", "type": "task", "parent": "-1", "children": []}}"#,
            "has 0 children",
        ),
        (
            r#"{"0": {"name": "T", "type": "task", "parent": "-1", "children": ["1"]},
                "1": {"name": "M", "type": "method", "parent": "0", "children": []}}"#,
            "has no children",
        ),
        (
            r#"{"0": {"name": "T", "type": "task", "parent": "-1", "children": ["1"]},
                "1": {"name": "M", "type": "method", "parent": "0", "children": ["2"]},
                "2": {"name": "a", "type": "action", "parent": "1", "agents": []}}"#,
            "has no agents",
        ),
        (
            r#"{"0": {"name": "T", "type": "task", "parent": "-1", "children": ["1"]},
                "1": {"name": "M", "type": "method", "parent": "7", "children": ["2"]},
                "2": {"name": "a", "type": "action", "parent": "1", "agents": ["r1"]}}"#,
            "names \"7\" as its parent",
        ),
        (
            r#"{"0": {"name": "T", "type": "task", "parent": "-1", "children": ["1"]},
                "1": {"name": "M", "type": "method", "parent": "0", "children": ["2"]},
                "2": {"name": "a", "type": "action", "parent": "1", "agents": ["r1"]},
                "3": {"name": "b", "type": "action", "parent": "1", "agents": ["r1"]}}"#,
            "not reachable from the root",
        ),
    ];
    for (text, expected) in cases {
        let err = import(text, "case.json", &ImportOptions::named("m")).expect_err(expected);
        assert!(
            matches!(err, ImportError::Structure { .. }) && err.to_string().contains(expected),
            "expected `{expected}`, got `{err}`"
        );
    }
}

#[test]
fn a_tree_deeper_than_the_mission_format_allows_is_refused() {
    // Task `i` has id 2 i, its method 2 i + 1; the last method holds one action.
    let levels = 3_000;
    let mut nodes = Vec::new();
    for i in 0..levels {
        let (task, method) = (2 * i, 2 * i + 1);
        let parent = if i == 0 { -1 } else { 2 * i as i64 - 1 };
        nodes.push(format!(
            r#""{task}": {{"name": "T{i}", "type": "task", "parent": "{parent}", "children": ["{method}"]}}"#
        ));
        nodes.push(format!(
            r#""{method}": {{"name": "M{i}", "type": "method", "parent": "{task}", "children": ["{}"]}}"#,
            method + 1
        ));
    }
    nodes.push(format!(
        r#""{}": {{"name": "navto", "type": "action", "parent": "{}", "agents": ["r1"], "locations": ["Kitchen"]}}"#,
        2 * levels,
        2 * levels - 1
    ));
    let text = format!("{{\n{}\n}}\n", nodes.join(",\n"));
    let err = std::thread::Builder::new()
        .stack_size(2 * 1024 * 1024)
        .spawn(move || {
            import(&text, "deep.json", &ImportOptions::named("m")).expect_err("too deep")
        })
        .expect("spawns")
        .join()
        .expect("no panic");
    let limit = crate::MAX_TASK_DEPTH;
    // The root is node 0 on line 2: task T<limit> (level limit + 1) is node 2 limit.
    assert_eq!(
        err.to_string(),
        format!(
            "deep.json:{}: at $[\"{}\"]: \"T{limit}\" would be a task at level {}, beyond the mission format's limit of {limit} levels of tasks (a joint action adds one level): flatten the tree",
            2 + 2 * limit,
            2 * limit,
            limit + 1
        )
    );
}
