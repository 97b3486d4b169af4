//! `adaptask import`: converts the flat MissionControl / MutRoSe iHTN JSON
//! (`id → {name, type: task|method|action, parent, agents, children,
//! locations}`, root `"0"`) into the files of a mission folder.
//!
//! What the JSON fixes, and what this module has to assume:
//!
//! - **Order.** The form carries no ordering attribute: a method lists its
//!   children, and MissionControl executes them in that listed order. Every
//!   imported method is therefore `sequential`, with subtasks in listed order.
//! - **Actions.** Each action becomes a concrete task whose skill is named
//!   after the action (`wait-for-food` → `wait_for_food`); its first location
//!   becomes the `place` parameter (further ones `location_2`, ...). An action
//!   with several agents (a joint action such as `open-door` by `r1` and `r2`)
//!   becomes an abstract task with an `unordered` method holding one concrete
//!   task per agent, so all agents do their part before the mission goes on.
//! - **Roles.** One role per agent that performs an action. The JSON does not
//!   say which agents are robots: [`is_robot_agent`] guesses from the name
//!   (`r1`, `lab_arm`, `robot2`, ...), and [`ImportOptions`] overrides it.
//!   Tasks of not-managed roles get no skill, and — the JSON names no world
//!   events — a derived `done_when: <task>-done` (kebab-case), also
//!   listed under `events:` in map.yaml, each marked as derived.
//! - **Everything else** (robot models, speeds, batteries, skill durations,
//!   place coordinates) is absent from the JSON: the emitted files use
//!   defaults, each marked with a `# default` comment.
//!
//! The module is pure: it returns file contents, the CLI writes them.
//!
//! # Layout
//!
//! - [`raw`] — reading the JSON into nodes (serde, line/column errors).
//! - `tree` — checking the node graph and building the task tree.
//! - `emit` — writing mission.yaml, robots.yaml, skills.yaml and map.yaml.

pub mod raw;

mod emit;
#[cfg(test)]
mod tests;
mod tree;

use std::collections::BTreeSet;

/// Choices the JSON cannot express.
#[derive(Debug, Clone, Default, PartialEq, Eq)]
pub struct ImportOptions {
    /// The mission name written into mission.yaml.
    pub name: String,
    /// Agents to import as managed roles (robots), whatever their name.
    pub managed: BTreeSet<String>,
    /// Agents to import as not-managed roles (humans, equipment), whatever their name.
    pub not_managed: BTreeSet<String>,
}

impl ImportOptions {
    /// Options with the given mission name and the name-based robot guess.
    pub fn named(name: impl Into<String>) -> Self {
        Self {
            name: name.into(),
            ..Self::default()
        }
    }

    /// Whether `agent` becomes a managed role.
    pub fn is_managed(&self, agent: &str) -> bool {
        if self.managed.contains(agent) {
            true
        } else if self.not_managed.contains(agent) {
            false
        } else {
            is_robot_agent(agent)
        }
    }
}

/// The name-based guess of whether an agent is a robot: `r` followed by
/// digits (`r1`), or a name containing `robot`, `bot`, `arm`, `drone`, `uav`
/// or `agv` (case-insensitive). Everything else (`nurse`, `Patient1`,
/// `Delivery1`) is taken for a human.
pub fn is_robot_agent(agent: &str) -> bool {
    let lower = agent.to_ascii_lowercase();
    let numbered_r =
        lower.len() > 1 && lower.starts_with('r') && lower[1..].chars().all(|c| c.is_ascii_digit());
    numbered_r
        || ["robot", "bot", "arm", "drone", "uav", "agv"]
            .iter()
            .any(|word| lower.contains(word))
}

/// One file of the imported mission folder.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct ImportedFile {
    /// Path relative to the mission folder, e.g. `mission.yaml`.
    pub path: String,
    /// The file's YAML text.
    pub contents: String,
}

/// Why a JSON file could not be imported.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum ImportError {
    /// The text is not JSON of the flat iHTN form (syntax, missing field,
    /// wrong type, unknown node type).
    #[error("{file}:{line}:{column}: {message}")]
    Json {
        /// The file (as given by the caller).
        file: String,
        /// 1-based line.
        line: usize,
        /// 1-based column.
        column: usize,
        /// What serde_json expected there.
        message: String,
    },
    /// The nodes do not form an iHTN tree (missing root, unknown child id,
    /// parent mismatch, cycle, task without method, method without children,
    /// action without agents, unreachable node).
    #[error("{file}:{line}: at {path}: {message}")]
    Structure {
        /// The file (as given by the caller).
        file: String,
        /// 1-based line of the node's key, 0 when it could not be found.
        line: usize,
        /// JSON path of the offending value, e.g. `$["3"].children[1]`.
        path: String,
        /// What is wrong and what to do.
        message: String,
    },
}

/// Converts the JSON `text` (read from `file`, used in messages) into the
/// files of a mission folder.
///
/// # Errors
///
/// [`ImportError::Json`] for text that is not the flat iHTN form,
/// [`ImportError::Structure`] for nodes that do not form a tree.
pub fn import(
    text: &str,
    file: &str,
    options: &ImportOptions,
) -> Result<Vec<ImportedFile>, ImportError> {
    let _span = tracing::info_span!("import", file).entered();
    let nodes = raw::parse(text).map_err(|err| ImportError::Json {
        file: file.to_owned(),
        line: err.line(),
        column: err.column(),
        message: strip_position(&err.to_string()),
    })?;
    let mission = tree::build(&nodes, options).map_err(|problem| ImportError::Structure {
        file: file.to_owned(),
        line: key_line(text, &problem.node_id),
        path: problem.path,
        message: problem.message,
    })?;
    tracing::debug!(
        nodes = nodes.len(),
        roles = mission.roles.len(),
        "iHTN imported"
    );
    Ok(emit::folder(&mission, file))
}

/// serde_json appends " at line L column C"; the error already carries both.
fn strip_position(message: &str) -> String {
    match message.rfind(" at line ") {
        Some(at) => message[..at].to_owned(),
        None => message.to_owned(),
    }
}

/// The 1-based line where the object key `"id":` first appears, or 0.
fn key_line(text: &str, id: &str) -> usize {
    let needle = format!("\"{id}\"");
    let mut from = 0;
    while let Some(found) = text[from..].find(&needle) {
        let end = from + found + needle.len();
        if text[end..].trim_start().starts_with(':') {
            return text[..end].lines().count();
        }
        from = end;
    }
    0
}

#[cfg(test)]
mod unit_tests {
    use super::*;

    #[test]
    fn robot_guess_follows_names() {
        for robot in ["r1", "R12", "lab_arm", "robot2", "turtlebot"] {
            assert!(is_robot_agent(robot), "{robot}");
        }
        for human in ["nurse", "Patient1", "Delivery1", "r", "rx1"] {
            assert!(!is_robot_agent(human), "{human}");
        }
    }

    #[test]
    fn options_override_the_guess() {
        let mut options = ImportOptions::named("m");
        options.not_managed.insert("r1".into());
        options.managed.insert("nurse".into());
        assert!(!options.is_managed("r1"));
        assert!(options.is_managed("nurse"));
        assert!(options.is_managed("r2"));
    }

    #[test]
    fn syntax_error_names_file_line_and_column() {
        let err = import(
            "{\n  \"0\": {\"name\": \"ROOT\",,}\n}",
            "bad.json",
            &ImportOptions::named("m"),
        )
        .expect_err("syntax error");
        let text = err.to_string();
        assert!(text.starts_with("bad.json:2:"), "{text}");
        assert!(!text.contains(" at line "), "{text}");
    }

    #[test]
    fn key_line_skips_values() {
        let text = "{\n \"0\": {\"parent\": \"-1\", \"children\": [\"1\"]},\n \"1\": {}\n}";
        assert_eq!(key_line(text, "1"), 3);
        assert_eq!(key_line(text, "0"), 2);
        assert_eq!(key_line(text, "7"), 0);
    }
}
