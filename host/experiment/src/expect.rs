//! What a scenario says its run must choose: `expect: { <adaptable task>:
//! <alternative> | none }` (`none`: no applicable alternative), checked
//! against the mission's adaptable tasks and their alternatives.

use std::collections::BTreeMap;
use std::path::Path;

use adaptask_mission::MissionFolder;
use serde::Serialize;

/// The expected outcome of one adaptable task.
#[derive(Debug, Clone, PartialEq, Eq, PartialOrd, Ord, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Expected {
    /// This alternative is selected.
    Alternative(String),
    /// No alternative applies (`none`): the robot reports "no applicable alternative".
    None,
}

impl Expected {
    /// The alternative, if one is expected.
    pub fn alternative(&self) -> Option<&str> {
        match self {
            Self::Alternative(name) => Some(name),
            Self::None => None,
        }
    }
}

impl std::fmt::Display for Expected {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.alternative().unwrap_or("none"))
    }
}

/// The `expect:` map of a scenario file (empty when it has none), read by
/// the simulator's scenario parser: a scenario that does not parse is an
/// error naming the file, line and column.
pub fn read_expect(path: &Path) -> Result<BTreeMap<String, Expected>, String> {
    let file = adaptask_sim::load_scenario(path).map_err(|e| e.to_string())?;
    Ok(file
        .scenario
        .expect
        .iter()
        .map(|(task, expected)| {
            let expected = match expected.alternative() {
                Some(name) => Expected::Alternative(name.to_string()),
                None => Expected::None,
            };
            (task.clone(), expected)
        })
        .collect())
}

/// Problems of `expect` against `folder`: a task that is not one of its
/// adaptable tasks, an alternative that does not refine the task.
pub fn check_expect(
    folder: &MissionFolder,
    scenario: &str,
    expect: &BTreeMap<String, Expected>,
) -> Vec<String> {
    let tasks = adaptask_run::decide_early::adaptable_tasks(folder);
    let mut problems = Vec::new();
    for (task, expected) in expect {
        if !tasks.iter().any(|(t, _)| t == task) {
            problems.push(format!(
                "{scenario}: expect: `{task}` is not an adaptable task of the mission (it has: {})",
                tasks
                    .iter()
                    .map(|(t, _)| t.as_str())
                    .collect::<Vec<_>>()
                    .join(", ")
            ));
            continue;
        }
        if let Expected::Alternative(name) = expected {
            let (order, _) = adaptask_mission::synthesis::selection(folder, task);
            if !order.contains(name) {
                problems.push(format!(
                    "{scenario}: expect: {task}: no alternative `{name}` refines it (it has: {}, or `none`)",
                    order.join(", ")
                ));
            }
        }
    }
    problems
}

#[cfg(test)]
mod tests {
    use super::*;

    fn scenario(dir: &Path, text: &str) -> std::path::PathBuf {
        let path = dir.join("s.yaml");
        std::fs::write(&path, text).expect("written");
        path
    }

    #[test]
    fn expect_is_read_beside_the_simulators_fields() {
        let dir = tempfile::tempdir().expect("temp dir");
        let text = "seed: 3\nexpect: { deliver_meal: tray_handover, health_check: none }\n";
        let expect = read_expect(&scenario(dir.path(), text)).expect("parsed");
        assert_eq!(
            expect.get("deliver_meal"),
            Some(&Expected::Alternative("tray_handover".into()))
        );
        assert_eq!(expect.get("health_check"), Some(&Expected::None));
        let none = read_expect(&scenario(dir.path(), "seed: 3\n")).expect("parsed");
        assert!(none.is_empty());
    }

    #[test]
    fn a_malformed_expect_names_the_file() {
        let dir = tempfile::tempdir().expect("temp dir");
        let err =
            read_expect(&scenario(dir.path(), "seed: 3\nexpect: [a, b]\n")).expect_err("a list");
        assert!(err.contains("s.yaml"), "{err}");
    }
}
