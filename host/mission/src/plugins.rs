//! Which plugins a mission folder names, and whether each one exists.
//!
//! A skill descriptor's `plugin:` and an alternative's `trigger.plugin` name
//! WebAssembly components. The caller says which components are available
//! and what they are ([`PluginLookup`]: the shipped plugins, the mission
//! folder's own, those sent with a deploy); the names of [`BUILTIN_PLUGINS`]
//! are capabilities the runtime provides itself.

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

/// The world a plugin's use demands: an alternative's trigger is a
/// trigger, a `skills.yaml` descriptor's plugin is a skill.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
pub enum PluginUse {
    /// Named by an alternative's `trigger.plugin`.
    Trigger,
    /// Named by a skill descriptor's `plugin`.
    Skill,
}

impl std::fmt::Display for PluginUse {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            PluginUse::Trigger => "trigger",
            PluginUse::Skill => "skill",
        })
    }
}

/// How an available plugin fits a use.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum PluginFit {
    /// No plugin of that name is available.
    Unknown,
    /// It exists and fits the use's world.
    Fits,
    /// It exists but does not fit: why (where it comes from and what it is).
    Misfits(String),
}

/// The plugins a caller has: whether a name fits a use, and the names to
/// suggest for a use.
pub trait PluginLookup {
    /// How the plugin `name` fits `use_`.
    fn fit(&self, name: &str, use_: PluginUse) -> PluginFit;
    /// The names available for `use_`, for the error message.
    fn names(&self, use_: PluginUse) -> Vec<String>;
}

/// A [`PluginLookup`] of plain name lists.
#[derive(Debug, Clone, Default, PartialEq, Eq)]
pub struct KnownPlugins {
    /// Trigger plugins.
    pub triggers: Vec<String>,
    /// Skill plugins.
    pub skills: Vec<String>,
}

impl PluginLookup for KnownPlugins {
    fn fit(&self, name: &str, use_: PluginUse) -> PluginFit {
        let (mine, other) = match use_ {
            PluginUse::Trigger => (&self.triggers, &self.skills),
            PluginUse::Skill => (&self.skills, &self.triggers),
        };
        if mine.iter().any(|n| n == name) {
            PluginFit::Fits
        } else if other.iter().any(|n| n == name) {
            let other_use = match use_ {
                PluginUse::Trigger => PluginUse::Skill,
                PluginUse::Skill => PluginUse::Trigger,
            };
            PluginFit::Misfits(format!("`{name}` is a {other_use} plugin"))
        } else {
            PluginFit::Unknown
        }
    }

    fn names(&self, use_: PluginUse) -> Vec<String> {
        match use_ {
            PluginUse::Trigger => self.triggers.clone(),
            PluginUse::Skill => self.skills.clone(),
        }
    }
}

/// Checks every plugin the folder names: each skill descriptor's and each
/// alternative's trigger plugin is built in or available, and fits the
/// world its use demands (a skill descriptor's a skill, a trigger's a
/// trigger); no task runs a built-in capability. Every problem is reported,
/// located at the plugin's name (or the task's skill).
pub fn check_plugins(folder: &MissionFolder, plugins: &dyn PluginLookup) -> Result<(), LoadErrors> {
    let known = |use_: PluginUse| {
        let mut names = plugins.names(use_);
        names.extend(BUILTIN_PLUGINS.iter().map(|n| n.to_string()));
        names.sort_unstable();
        names.dedup();
        names.join(", ")
    };
    let mut errors = Vec::new();
    let mut check = |name: &str, use_: PluginUse, used_by: String, loc: crate::model::Loc| {
        if use_ == PluginUse::Skill && is_builtin_plugin(name) {
            return;
        }
        let kind = match plugins.fit(name, use_) {
            PluginFit::Fits => return,
            PluginFit::Unknown => ErrorKind::UnknownPlugin {
                plugin: name.to_string(),
                used_by,
                known: known(use_),
            },
            PluginFit::Misfits(reason) => ErrorKind::PluginMisfit {
                plugin: name.to_string(),
                used_by,
                expected: use_,
                reason,
            },
        };
        errors.push(LoadError { loc, kind });
    };
    for (name, skill) in &folder.skills {
        check(
            &skill.plugin,
            PluginUse::Skill,
            format!("skill `{name}`"),
            skill.plugin_loc.clone(),
        );
    }
    for alt in &folder.alternatives {
        check(
            &alt.trigger.plugin,
            PluginUse::Trigger,
            format!("the trigger of alternative `{}`", alt.name),
            alt.field_locs.get("trigger.plugin", &alt.loc),
        );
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
