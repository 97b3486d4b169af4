//! What a scenario says its run must choose: `expect: { <adaptable task>:
//! <alternative> | none }` (`none`: no applicable alternative), checked
//! against the mission's adaptable tasks and their alternatives.

use std::collections::BTreeMap;
use std::path::Path;

use adaptask_mission::MissionFolder;
use serde::{Deserialize, Serialize};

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
    /// The scenario-file spelling.
    pub fn parse(text: &str) -> Self {
        match text.trim() {
            "none" => Self::None,
            name => Self::Alternative(name.to_string()),
        }
    }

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

/// The one field of a scenario file read here; the simulator reads the rest.
#[derive(Deserialize)]
struct ExpectOnly {
    #[serde(default)]
    expect: BTreeMap<String, String>,
}

/// The `expect:` map of a scenario file (empty when it has none).
pub fn read_expect(path: &Path) -> Result<BTreeMap<String, Expected>, String> {
    let text = std::fs::read_to_string(path)
        .map_err(|e| format!("{}: cannot read: {e}", path.display()))?;
    parse_expect(path, &text)
}

/// [`read_expect`] over text (`origin` names the file in errors).
pub fn parse_expect(origin: &Path, text: &str) -> Result<BTreeMap<String, Expected>, String> {
    let file: ExpectOnly = marked_yaml::from_yaml(0, text).map_err(|err| {
        let at = match &err {
            marked_yaml::FromYamlError::ParseYaml(inner) => inner.to_string(),
            marked_yaml::FromYamlError::FromNode(inner) => match inner.start_mark() {
                Some(mark) => format!("{}:{}: {inner}", mark.line(), mark.column()),
                None => inner.to_string(),
            },
        };
        format!(
            "{}:{at} (expect: {{ <adaptable task>: <alternative> | none }})",
            origin.display()
        )
    })?;
    Ok(file
        .expect
        .into_iter()
        .map(|(task, alt)| (task, Expected::parse(&alt)))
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

    #[test]
    fn expect_is_read_beside_the_simulators_fields() {
        let text =
            "seed: 3\npeople: []\nexpect: { deliver_meal: tray_handover, health_check: none }\n";
        let expect = parse_expect(Path::new("s.yaml"), text).expect("parsed");
        assert_eq!(
            expect.get("deliver_meal"),
            Some(&Expected::Alternative("tray_handover".into()))
        );
        assert_eq!(expect.get("health_check"), Some(&Expected::None));
        assert!(
            parse_expect(Path::new("s.yaml"), "seed: 3\n")
                .expect("parsed")
                .is_empty()
        );
    }

    #[test]
    fn a_malformed_expect_names_the_file_and_the_shape() {
        let err =
            parse_expect(Path::new("s.yaml"), "seed: 3\nexpect: [a, b]\n").expect_err("a list");
        assert!(err.starts_with("s.yaml:"), "{err}");
        assert!(err.contains("<adaptable task>"), "{err}");
    }
}
