//! Which plugins a mission folder names, and whether each one exists.
//!
//! A skill descriptor's `plugin:` and an alternative's `trigger.plugin` name
//! WebAssembly components. The caller says which components are available
//! (the built plugins of the binary, those sent with a deploy); the names of
//! [`BUILTIN_PLUGINS`] are capabilities the runtime provides itself.

use crate::error::{ErrorKind, LoadError, LoadErrors};
use crate::model::{MissionFolder, Task, TaskKind};

/// Plugin names the runtime provides itself, without a component: the trigger
/// world's host interfaces. A skill descriptor naming one describes what a
/// trigger function costs when it reads the clinical record
/// (`builtin-knowledge`, the `knowledge` interface) or looks at people and
/// objects (`builtin-perception`, the `perception` interface); such a skill
/// may be listed under a trigger's `skills:`, never run by a task.
pub const BUILTIN_PLUGINS: &[&str] = &["builtin-knowledge", "builtin-perception"];

/// Whether `name` is one of [`BUILTIN_PLUGINS`].
pub fn is_builtin_plugin(name: &str) -> bool {
    BUILTIN_PLUGINS.contains(&name)
}

/// Checks that every plugin the folder names exists: each skill descriptor's
/// and each alternative's trigger plugin is built in or `available`, and no
/// task runs a built-in capability. `known` lists the available names for the
/// error message. Every problem is reported, located at the plugin's name (or
/// the task's skill).
pub fn check_plugins(
    folder: &MissionFolder,
    available: &dyn Fn(&str) -> bool,
    known: &[&str],
) -> Result<(), LoadErrors> {
    let exists = |name: &str| is_builtin_plugin(name) || available(name);
    let known = || {
        let mut names: Vec<&str> = known.iter().chain(BUILTIN_PLUGINS).copied().collect();
        names.sort_unstable();
        names.dedup();
        names.join(", ")
    };
    let mut errors = Vec::new();
    for (name, skill) in &folder.skills {
        if !exists(&skill.plugin) {
            errors.push(LoadError {
                loc: skill.plugin_loc.clone(),
                kind: ErrorKind::UnknownPlugin {
                    plugin: skill.plugin.clone(),
                    used_by: format!("skill `{name}`"),
                    known: known(),
                },
            });
        }
    }
    for alt in &folder.alternatives {
        if !exists(&alt.trigger.plugin) {
            errors.push(LoadError {
                loc: alt.field_locs.get("trigger.plugin", &alt.loc),
                kind: ErrorKind::UnknownPlugin {
                    plugin: alt.trigger.plugin.clone(),
                    used_by: format!("the trigger of alternative `{}`", alt.name),
                    known: known(),
                },
            });
        }
    }
    let trees =
        std::iter::once(&folder.mission.root).chain(folder.alternatives.iter().map(|a| &a.root));
    for root in trees {
        root.walk(&mut |task: &Task| {
            if let TaskKind::Concrete {
                skill: Some(skill), ..
            } = &task.kind
                && let Some(descriptor) = folder.skills.get(skill)
                && is_builtin_plugin(&descriptor.plugin)
            {
                errors.push(LoadError {
                    loc: task.field_locs.get("skill", &task.loc),
                    kind: ErrorKind::BuiltinRunAsTask {
                        task: task.name.clone(),
                        skill: skill.clone(),
                        plugin: descriptor.plugin.clone(),
                    },
                });
            }
        });
    }
    errors.sort_by(|a, b| a.loc.cmp(&b.loc));
    if errors.is_empty() {
        Ok(())
    } else {
        Err(LoadErrors(errors))
    }
}
