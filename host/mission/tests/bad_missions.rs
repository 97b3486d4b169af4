//! The corpus of broken mission folders in `tests/bad-missions/<case>/`:
//! each must be rejected (by loading, coalition formation or the plan checks)
//! with every line of its `expected.txt` in the report. Paths in the report
//! are shown relative to the case folder, as `adaptask check` users see them
//! when run from inside it.

use std::path::{Path, PathBuf};

use adaptask_mission::{check_plans, form, load, synthesize};

fn corpus() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../tests/bad-missions")
}

/// Everything `adaptask check` would report for the folder, or `None` if it passes.
fn report(dir: &Path) -> Option<String> {
    let folder = match load(dir) {
        Ok(folder) => folder,
        Err(errors) => return Some(errors.to_string()),
    };
    let coalition = match form(&folder) {
        Ok(coalition) => coalition,
        Err(err) => return Some(err.to_string()),
    };
    let plans = synthesize(&folder, &coalition);
    check_plans(&folder, &plans).err().map(|e| e.to_string())
}

fn run_case(name: &str) {
    let dir = corpus().join(name);
    let expected = std::fs::read_to_string(dir.join("expected.txt"))
        .unwrap_or_else(|e| panic!("case `{name}` needs expected.txt: {e}"));
    let Some(report) = report(&dir) else {
        panic!("case `{name}` was accepted, but it must fail with:\n{expected}");
    };
    let prefix = format!("{}/", dir.display());
    let report = report.replace(&prefix, "");
    let missing: Vec<&str> = expected
        .lines()
        .map(str::trim)
        .filter(|l| !l.is_empty())
        .filter(|l| !report.contains(l))
        .collect();
    assert!(
        missing.is_empty(),
        "case `{name}`: these expected lines are not in the report:\n{}\n--- report:\n{report}",
        missing.join("\n")
    );
}

macro_rules! cases {
    ($($name:ident),* $(,)?) => {
        $(
            #[test]
            fn $name() {
                run_case(stringify!($name));
            }
        )*

        #[test]
        fn every_case_folder_is_listed() {
            let listed = [$(stringify!($name)),*];
            let mut unlisted = Vec::new();
            for entry in std::fs::read_dir(corpus()).expect("tests/bad-missions exists") {
                let entry = entry.expect("readable entry");
                if entry.path().is_dir() {
                    let name = entry.file_name().to_string_lossy().into_owned();
                    if !listed.contains(&name.as_str()) {
                        unlisted.push(name);
                    }
                }
            }
            assert!(unlisted.is_empty(), "add these cases to the cases! list: {unlisted:?}");
        }
    };
}

cases!(
    adaptable_without_role,
    alternative_role_mismatch,
    alternative_unknown_adaptable,
    disconnected_kitchen,
    done_when_not_kebab_case,
    done_when_on_robot_task,
    duplicate_task,
    empty_method,
    human_task_with_skill,
    human_task_without_done_when,
    many_errors,
    map_events_malformed,
    missing_skills_file,
    no_robot_for_carrier,
    robot_pose_incomplete,
    robot_pose_typo,
    robot_state_unknown,
    route_to_unknown_place,
    task_tree_too_deep,
    trigger_skill_unknown,
    two_defaults,
    unknown_cost_model,
    unknown_event,
    unknown_field,
    unknown_place,
    unknown_role,
    unknown_room,
    unknown_skill,
    unreachable_place,
    yaml_syntax,
);
