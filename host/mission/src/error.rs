//! Located mission-folder errors: each names `file:line:col` and says what to do.

use std::fmt;

use crate::model::Loc;

/// One problem found in a mission folder, with where it is.
#[derive(Debug, Clone, PartialEq)]
pub struct LoadError {
    /// Where the problem is.
    pub loc: Loc,
    /// What the problem is.
    pub kind: ErrorKind,
}

impl fmt::Display for LoadError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}: {}", self.loc, self.kind)
    }
}

impl std::error::Error for LoadError {}

/// Every problem found in a mission folder (never empty), in file order.
#[derive(Debug, Clone, PartialEq)]
pub struct LoadErrors(pub Vec<LoadError>);

impl fmt::Display for LoadErrors {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        for (i, error) in self.0.iter().enumerate() {
            if i > 0 {
                writeln!(f)?;
            }
            write!(f, "{error}")?;
        }
        Ok(())
    }
}

impl std::error::Error for LoadErrors {}

/// The kinds of mission-folder problems.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ErrorKind {
    /// A file could not be read.
    #[error(
        "cannot read the file ({reason}); every mission folder needs mission.yaml, robots.yaml, skills.yaml and map.yaml"
    )]
    Read {
        /// The operating system's reason.
        reason: String,
    },
    /// A file exists but could not be read.
    #[error("cannot read the file ({reason})")]
    Unreadable {
        /// The operating system's reason.
        reason: String,
    },
    /// The path is a directory, a pipe or a device, not a file.
    #[error("this is {what}; it must be a YAML file")]
    NotAFile {
        /// What it is instead.
        what: String,
    },
    /// A file larger than [`MAX_FILE_BYTES`](crate::yaml::MAX_FILE_BYTES).
    #[error(
        "the file is {bytes} bytes, more than the limit of {limit} bytes (1 MiB) for a mission-folder or scenario file; split it or remove what it does not need"
    )]
    TooLarge {
        /// Its size.
        bytes: u64,
        /// The limit.
        limit: u64,
    },
    /// A file that is not UTF-8 text; located at the first byte that is not.
    #[error("the file is not UTF-8 text: byte 0x{byte:02x} here is not; save it as UTF-8")]
    NotUtf8 {
        /// The first byte that is not UTF-8.
        byte: u8,
    },
    /// A second YAML document (after `---`).
    #[error(
        "a second YAML document begins here; a mission-folder or scenario file holds one document: remove this `---` and what follows, or merge it into the first"
    )]
    SecondDocument,
    /// A YAML anchor (`&name`) or alias (`*name`).
    #[error(
        "YAML anchors and aliases (`&name`, `*name`) are not supported in mission-folder and scenario files; write the value out"
    )]
    Anchor,
    /// A YAML tag (`!!str`, `!custom`).
    #[error(
        "YAML tags (`{tag}`) are not supported in mission-folder and scenario files; remove the tag (quote a value to make it text)"
    )]
    Tag {
        /// The tag as written.
        tag: String,
    },
    /// The YAML itself is malformed.
    #[error("YAML syntax error: {message}; fix the YAML here")]
    Syntax {
        /// The parser's message.
        message: String,
    },
    /// A mapping holds a field the format does not know.
    #[error("unknown field `{field}`; expected one of: {expected}; remove or rename it")]
    UnknownField {
        /// The field found.
        field: String,
        /// The fields allowed here, comma-separated.
        expected: String,
    },
    /// A value has the wrong type or shape, or a required field is missing.
    #[error("{message}")]
    Shape {
        /// What is wrong and what is expected.
        message: String,
    },
    /// A task or alternative names a role that is not declared.
    #[error("unknown role `{role}`; declare it under `roles:` (known roles: {known})")]
    UnknownRole {
        /// The role named.
        role: String,
        /// The declared roles, comma-separated.
        known: String,
    },
    /// A task or trigger names a skill missing from skills.yaml.
    #[error("unknown skill `{skill}`; describe it in skills.yaml or use one of: {known}")]
    UnknownSkill {
        /// The skill named.
        skill: String,
        /// The described skills, comma-separated.
        known: String,
    },
    /// A skill or trigger names a plugin that is neither available nor built in.
    #[error(
        "unknown plugin `{plugin}` ({used_by}); put its component (`{plugin}.wasm`) or its project (`adaptask plugin new`) into the mission's plugins/, deploy it with the alternative, or use one of: {known}"
    )]
    UnknownPlugin {
        /// The plugin named.
        plugin: String,
        /// What names it (`skill `x``, `the trigger of alternative `y``).
        used_by: String,
        /// The available and built-in plugins, comma-separated.
        known: String,
    },
    /// A plugin is used where its world does not fit: a trigger where a
    /// skill is needed, or a component that fails its world's check.
    #[error("plugin `{plugin}` ({used_by}) must be a {expected} plugin: {reason}")]
    PluginMisfit {
        /// The plugin named.
        plugin: String,
        /// What names it.
        used_by: String,
        /// The world its use demands (`trigger`, `skill`).
        expected: crate::plugins::PluginUse,
        /// Why it does not fit: where it comes from and what it is.
        reason: String,
    },
    /// A plugin of the mission folder's `plugins/` cannot be used: the
    /// folder or a component cannot be read, a project's manifest is
    /// malformed, or its build failed.
    #[error("{message}")]
    FolderPlugin {
        /// What is wrong and what to do.
        message: String,
    },
    /// Two plugins of `plugins/` have one name.
    #[error(
        "a second plugin named `{name}` (the first is {first}); a component is named by its file stem, a project by its adaptask.toml `name`: rename or remove one"
    )]
    DuplicatePlugin {
        /// The shared name.
        name: String,
        /// Where the first one is.
        first: String,
    },
    /// A plugin of `plugins/` has the name of a plugin shipped with adaptask.
    #[error(
        "plugin `{name}` of the mission folder has the name of the shipped {shipped} plugin `{name}`; rename it{how}"
    )]
    ShadowsShippedPlugin {
        /// The shared name.
        name: String,
        /// What the shipped one is (`trigger`, `skill`).
        shipped: String,
        /// How to replace the shipped one instead, if this kind of plugin can.
        how: String,
    },
    /// A task runs a skill whose plugin is a built-in trigger capability.
    #[error(
        "task `{task}` runs skill `{skill}`, whose plugin `{plugin}` is a built-in capability of trigger functions (the host's knowledge or perception interface), not a skill a robot can run; list it only under a trigger's `skills:`"
    )]
    BuiltinRunAsTask {
        /// The task.
        task: String,
        /// The skill.
        skill: String,
        /// The built-in plugin.
        plugin: String,
    },
    /// `leaves_early` names a role that does not wait at the alternative's end.
    #[error(
        "`leaves_early` names role `{role}`, but only {waiting} waits at the end of alternative `{alternative}`; the other roles never wait there, so remove `{role}`"
    )]
    LeavesEarlyNotAdaptableRole {
        /// The alternative.
        alternative: String,
        /// The role named.
        role: String,
        /// The role that waits: "`r` (the role of adaptable task `t`)".
        waiting: String,
    },
    /// A task, robot or route names a place missing from map.yaml.
    #[error("unknown place `{place}`; add it under `places:` in map.yaml or use one of: {known}")]
    UnknownPlace {
        /// The place named.
        place: String,
        /// The known places, comma-separated.
        known: String,
    },
    /// Two tasks of one tree share a name.
    #[error(
        "duplicate task name `{name}` (first declared at {first}); task names must be unique within a tree, rename one"
    )]
    DuplicateTask {
        /// The name.
        name: String,
        /// Where it was first declared.
        first: Loc,
    },
    /// A method has no subtasks.
    #[error(
        "method `{method}` of task `{task}` has no subtasks; give it at least one or make `{task}` a concrete task"
    )]
    EmptyMethod {
        /// The method.
        method: String,
        /// The abstract task.
        task: String,
    },
    /// An adaptable task lacks `role`.
    #[error(
        "adaptable task `{task}` has no role; add `role: <managed role>` (the robot of that role evaluates the triggers)"
    )]
    AdaptableWithoutRole {
        /// The task.
        task: String,
    },
    /// An alternative refines something that is not an adaptable task of the mission.
    #[error(
        "alternative `{alternative}` refines `{task}`, which is not an adaptable task of the mission (adaptable tasks: {known}); fix `refines:`"
    )]
    UnknownAdaptable {
        /// The alternative.
        alternative: String,
        /// The task named by `refines`.
        task: String,
        /// The mission's adaptable tasks, comma-separated.
        known: String,
    },
    /// Two alternatives of one adaptable task are both `default: true`.
    #[error(
        "alternatives `{first}` and `{second}` are both the default of `{task}`; keep `default: true` on one of them"
    )]
    TwoDefaults {
        /// The adaptable task.
        task: String,
        /// The alternative that claimed the default first (by name).
        first: String,
        /// This alternative.
        second: String,
    },
    /// A place cannot be reached through the route graph.
    #[error(
        "place `{place}` cannot be reached from {from}: no route connects them; add routes in map.yaml"
    )]
    Unreachable {
        /// The destination.
        place: String,
        /// Where the role would come from, in words.
        from: String,
    },
    /// A task of a not-managed role does not say how it ends.
    #[error(
        "task `{task}` of not-managed role `{role}` needs `done_when: <event>`, the world event that says it is done (e.g. `meal-loaded`); add one"
    )]
    MissingDoneWhen {
        /// The task.
        task: String,
        /// Its (human) role.
        role: String,
    },
    /// A `done_when` names an event map.yaml does not declare.
    #[error(
        "unknown event `{event}`; declare it under `events:` in map.yaml or use one of: {known}"
    )]
    UnknownEvent {
        /// The event named.
        event: String,
        /// The declared events, comma-separated.
        known: String,
    },
    /// A task tree nested deeper than [`MAX_TASK_DEPTH`](crate::load::MAX_TASK_DEPTH)
    /// levels; located at the first task beyond the limit.
    #[error(
        "{}, beyond the limit of {limit} levels of tasks (the root task is level 1); flatten the tree, e.g. list a sequential method's subtasks in its parent's sequential method",
        nested(task, *limit + 1)
    )]
    TaskTooDeep {
        /// The first task beyond the limit (empty when it has no `task:` name).
        task: String,
        /// The limit.
        limit: usize,
    },
    /// A file nests mappings and sequences deeper than
    /// [`MAX_YAML_DEPTH`](crate::load::MAX_YAML_DEPTH) levels.
    #[error(
        "YAML nested more than {limit} levels deep (mappings and sequences); no mission-folder file needs that many: check the indentation and brackets here"
    )]
    YamlTooDeep {
        /// The limit.
        limit: usize,
    },
    /// A file nests flow collections deeper than the YAML scanner reads
    /// ([`MAX_FLOW_DEPTH`](crate::load::MAX_FLOW_DEPTH)).
    #[error(
        "YAML flow collections (`[...]`, `{{...}}`) nested more than {limit} levels deep, more than the YAML parser reads; no mission-folder file needs that many: use block style, or check the brackets here"
    )]
    FlowTooDeep {
        /// The limit.
        limit: usize,
    },
    /// Any other inconsistency, described with what to do.
    #[error("{message}")]
    Invalid {
        /// What is wrong and what to do.
        message: String,
    },
}

/// "task `x` is nested N levels deep", or "a task ..." without a name.
fn nested(task: &str, level: usize) -> String {
    if task.is_empty() {
        format!("a task is nested {level} levels deep")
    } else {
        format!("task `{task}` is nested {level} levels deep")
    }
}
