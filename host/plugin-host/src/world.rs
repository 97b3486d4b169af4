//! The two kinds of plugin (the worlds of `wit/`), the package version this
//! host serves, and the conformance check of a component's imports and
//! exports against them.

use std::fmt;

use wasmtime::Engine;
use wasmtime::component::Component;
use wasmtime::component::types::ComponentItem;

use crate::error::LoadError;

/// The WIT package this host serves.
pub const PACKAGE: &str = "adaptask:mission";
/// The package version this host serves. It loads plugins built for any
/// `0.2.y` with `y` ≤ its own patch (see [`accepts`]).
pub const VERSION: Version = Version {
    major: 0,
    minor: 2,
    patch: 2,
};

/// The function a `trigger` exports (its context passed in the call).
const EVALUATE: &str = "evaluate";
/// The interface a `bound-trigger` exports (its `binding` resource).
const BINDING_EXPORT: &str = "trigger-binding";

/// The exported interface of a skill (its `run` resource).
const SKILL_EXPORT: &str = "skill-run";

/// A `major.minor.patch` package version.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
pub struct Version {
    /// Major.
    pub major: u32,
    /// Minor.
    pub minor: u32,
    /// Patch.
    pub patch: u32,
}

impl fmt::Display for Version {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}.{}.{}", self.major, self.minor, self.patch)
    }
}

impl std::str::FromStr for Version {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, String> {
        let parts: Vec<&str> = s.split('.').collect();
        let [major, minor, patch] = parts[..] else {
            return Err(format!("`{s}` is not a major.minor.patch version"));
        };
        let num = |p: &str| {
            p.parse::<u32>()
                .map_err(|_| format!("`{s}` is not a major.minor.patch version"))
        };
        Ok(Version {
            major: num(major)?,
            minor: num(minor)?,
            patch: num(patch)?,
        })
    }
}

/// Whether a host serving `host` loads a plugin built for `plugin`, by
/// semver: the same major version and, within it, nothing newer than the
/// host — for `0.x` the minor is the breaking level, so the same minor and a
/// patch no newer than the host's.
pub fn accepts(host: Version, plugin: Version) -> bool {
    if host.major == 0 {
        plugin.major == 0 && plugin.minor == host.minor && plugin.patch <= host.patch
    } else {
        plugin.major == host.major && (plugin.minor, plugin.patch) <= (host.minor, host.patch)
    }
}

/// The versions `host` accepts, for messages: e.g. `0.2.0 to 0.2.3`.
fn accepted_range(host: Version) -> String {
    let lowest = if host.major == 0 {
        Version { patch: 0, ..host }
    } else {
        Version {
            major: host.major,
            minor: 0,
            patch: 0,
        }
    };
    format!("{lowest} to {host}")
}

/// What a plugin is: the world of `wit/` it was built for (the hospital
/// worlds `hospital-trigger` / `hospital-skill` are these plus the hospital
/// interfaces).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum PluginKind {
    /// Exports `evaluate`; imports knowledge (read), perception, logging, hospital.
    Trigger,
    /// Exports `skill-run` (the `run` resource); also imports
    /// knowledge-write, motion, actions, fleet, hospital-actions.
    Skill,
}

impl fmt::Display for PluginKind {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            PluginKind::Trigger => "trigger",
            PluginKind::Skill => "skill",
        })
    }
}

impl std::str::FromStr for PluginKind {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, String> {
        match s {
            "trigger" | "hospital-trigger" => Ok(PluginKind::Trigger),
            "skill" | "hospital-skill" => Ok(PluginKind::Skill),
            other => Err(format!(
                "unknown world `{other}` (expected trigger or skill)"
            )),
        }
    }
}

/// An `adaptask:mission/<interface>@<version>` name, split.
fn split_name(name: &str) -> Option<(&str, &str)> {
    let rest = name.strip_prefix("adaptask:mission/")?;
    Some(rest.split_once('@').unwrap_or((rest, "")))
}

impl PluginKind {
    /// The `adaptask:mission` interfaces plugins of this kind may import.
    pub fn interfaces(self) -> &'static [&'static str] {
        match self {
            PluginKind::Trigger => &["types", "knowledge", "perception", "logging", "hospital"],
            PluginKind::Skill => &[
                "types",
                "knowledge",
                "knowledge-write",
                "perception",
                "motion",
                "actions",
                "fleet",
                "logging",
                "hospital",
                "hospital-actions",
            ],
        }
    }

    /// What plugins of this kind must export.
    pub fn exports(self) -> &'static str {
        match self {
            PluginKind::Trigger => {
                "the function `evaluate` (world `trigger`) or the interface \
                 `adaptask:mission/trigger-binding` (world `bound-trigger`, resource `binding`)"
            }
            PluginKind::Skill => "the interface `adaptask:mission/skill-run` (resource `run`)",
        }
    }

    /// The kind whose exports the component has, if any.
    pub fn detect(engine: &Engine, component: &Component) -> Option<PluginKind> {
        let ty = component.component_type();
        let mut found = None;
        for (name, item) in ty.exports(engine) {
            match (name, item.ty) {
                (EVALUATE, ComponentItem::ComponentFunc(_)) => found = Some(PluginKind::Trigger),
                (n, ComponentItem::ComponentInstance(_))
                    if split_name(n).is_some_and(|(i, _)| i == BINDING_EXPORT) =>
                {
                    found = Some(PluginKind::Trigger)
                }
                (n, ComponentItem::ComponentInstance(_))
                    if split_name(n).is_some_and(|(i, _)| i == SKILL_EXPORT) =>
                {
                    found = Some(PluginKind::Skill)
                }
                _ => {}
            }
        }
        found
    }

    /// Whether a trigger component is bound to its decisions ahead of them:
    /// it exports `trigger-binding` (world `bound-trigger`) rather than `evaluate`.
    pub(crate) fn is_bound_trigger(engine: &Engine, component: &Component) -> bool {
        component
            .component_type()
            .exports(engine)
            .any(|(name, item)| {
                matches!(item.ty, ComponentItem::ComponentInstance(_))
                    && split_name(name).is_some_and(|(i, _)| i == BINDING_EXPORT)
            })
    }

    /// Checks the package version of every `adaptask:mission` import and
    /// export, then the imports and exports by name against this kind's
    /// world; the types are checked afterwards when wasmtime links it.
    pub fn check(
        self,
        plugin: &str,
        engine: &Engine,
        component: &Component,
    ) -> Result<(), LoadError> {
        let ty = component.component_type();
        let names: Vec<(String, bool)> = ty
            .imports(engine)
            .map(|(n, _)| (n.to_string(), true))
            .chain(ty.exports(engine).map(|(n, _)| (n.to_string(), false)))
            .collect();
        for (name, import) in &names {
            version_problem(plugin, name, *import)?;
        }
        let mismatch = |item: String, reason: String| LoadError::WorldMismatch {
            plugin: plugin.to_string(),
            world: self.to_string(),
            item,
            reason,
        };
        if Self::detect(engine, component) != Some(self) {
            let found: Vec<&str> = names
                .iter()
                .filter(|(_, import)| !import)
                .map(|(n, _)| n.as_str())
                .collect();
            return Err(mismatch(
                "exports".into(),
                format!(
                    "a {self} plugin exports {}; the component exports {}",
                    self.exports(),
                    if found.is_empty() {
                        "nothing".into()
                    } else {
                        found.join(", ")
                    }
                ),
            ));
        }
        for (name, _) in names.iter().filter(|(_, import)| *import) {
            if let Some(reason) = self.import_problem(name) {
                return Err(mismatch(format!("import `{name}`"), reason));
            }
        }
        Ok(())
    }

    /// Why an import name is not offered to this kind, if it is not.
    fn import_problem(self, name: &str) -> Option<String> {
        if name.starts_with("wasi:") {
            // Linked from wasmtime-wasi with an empty context; versions are
            // checked when linking.
            return None;
        }
        let Some((interface, _)) = split_name(name) else {
            return Some(format!(
                "is not part of {PACKAGE} nor WASI; the {self} world imports only {PACKAGE}/{{{}}}",
                self.interfaces().join(",")
            ));
        };
        if !self.interfaces().contains(&interface) {
            let other = match self {
                PluginKind::Trigger => " (it belongs to the skill world: triggers may only read)",
                PluginKind::Skill => "",
            };
            return Some(format!(
                "is not offered to {self} plugins{other}; the {self} world imports {}",
                self.interfaces().join(", ")
            ));
        }
        None
    }
}

/// Refuses an `adaptask:mission` name whose version this host does not load.
fn version_problem(plugin: &str, name: &str, import: bool) -> Result<(), LoadError> {
    let Some((_, version)) = split_name(name) else {
        return Ok(());
    };
    let refuse = |found: String| LoadError::Version {
        plugin: plugin.to_string(),
        item: format!("{} `{name}`", if import { "import" } else { "export" }),
        found,
        served: VERSION.to_string(),
        accepted: accepted_range(VERSION),
    };
    match version.parse::<Version>() {
        Ok(v) if accepts(VERSION, v) => Ok(()),
        Ok(v) => Err(refuse(v.to_string())),
        Err(_) if version.is_empty() => Err(refuse("(no version)".into())),
        Err(_) => Err(refuse(version.to_string())),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn v(s: &str) -> Version {
        s.parse().expect("a version")
    }

    #[test]
    fn semver_acceptance_of_a_0_2_host() {
        let host = v("0.2.3");
        for ok in ["0.2.0", "0.2.2", "0.2.3"] {
            assert!(accepts(host, v(ok)), "{ok}");
        }
        for refused in ["0.2.4", "0.1.0", "0.1.9", "0.3.0", "1.2.0"] {
            assert!(!accepts(host, v(refused)), "{refused}");
        }
        assert!(accepts(v("1.4.0"), v("1.3.7")));
        assert!(!accepts(v("1.4.0"), v("1.4.1")));
        assert_eq!(accepted_range(host), "0.2.0 to 0.2.3");
        assert!("0.2".parse::<Version>().is_err());
    }

    #[test]
    fn a_0_1_name_is_refused_naming_both_versions() {
        let err = version_problem("p", "adaptask:mission/knowledge@0.1.0", true)
            .expect_err("0.1 is refused");
        let text = err.to_string();
        assert!(
            text.contains("adaptask:mission@0.1.0") && text.contains("adaptask:mission@0.2.2"),
            "{text}"
        );
        assert!(text.contains("0.2.0 to 0.2.2"), "{text}");
        // 0.2.0 and 0.2.1 plugins keep loading on a 0.2.2 host; 0.2.3 ones do not.
        assert!(version_problem("p", "adaptask:mission/knowledge@0.2.0", true).is_ok());
        assert!(version_problem("p", "adaptask:mission/knowledge@0.2.1", true).is_ok());
        assert!(version_problem("p", "adaptask:mission/trigger-binding@0.2.2", false).is_ok());
        assert!(version_problem("p", "adaptask:mission/knowledge@0.2.3", true).is_err());
        assert!(version_problem("p", "wasi:cli/stderr@0.2.6", true).is_ok());
    }

    #[test]
    fn import_names_are_checked_against_the_world() {
        let t = PluginKind::Trigger;
        assert_eq!(t.import_problem("adaptask:mission/knowledge@0.2.0"), None);
        assert_eq!(t.import_problem("adaptask:mission/hospital@0.2.0"), None);
        assert_eq!(t.import_problem("wasi:cli/stderr@0.2.6"), None);
        let motion = t
            .import_problem("adaptask:mission/motion@0.2.0")
            .expect("triggers may not move the robot");
        assert!(motion.contains("skill world"), "{motion}");
        assert_eq!(
            PluginKind::Skill.import_problem("adaptask:mission/hospital-actions@0.2.0"),
            None
        );
        assert_eq!(
            PluginKind::Skill.import_problem("adaptask:mission/actions@0.2.1"),
            None
        );
        let act = t
            .import_problem("adaptask:mission/actions@0.2.1")
            .expect("triggers may not act");
        assert!(act.contains("skill world"), "{act}");
        let foreign = PluginKind::Skill
            .import_problem("acme:robots/arm")
            .expect("unknown package");
        assert!(foreign.contains("nor WASI"), "{foreign}");
    }

    #[test]
    fn kinds_parse_from_world_names() {
        assert_eq!("skill".parse::<PluginKind>(), Ok(PluginKind::Skill));
        assert_eq!(
            "hospital-trigger".parse::<PluginKind>(),
            Ok(PluginKind::Trigger)
        );
        assert!("effect".parse::<PluginKind>().is_err());
    }
}
