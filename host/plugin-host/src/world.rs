//! The two worlds of `wit/` and the conformance check of a component's
//! imports and exports against them.

use std::fmt;

use wasmtime::Engine;
use wasmtime::component::Component;
use wasmtime::component::types::ComponentItem;

use crate::error::PluginError;

/// The WIT package (and version) this host serves.
pub const PACKAGE: &str = "adaptask:mission@0.1.0";

/// A world of the `adaptask:mission` package.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum World {
    /// Exports `evaluate`; imports knowledge (read), perception, clock, logging.
    Trigger,
    /// Exports `start`, `tick`, `halt`; also imports knowledge-write, motion, fleet.
    Skill,
}

impl fmt::Display for World {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            World::Trigger => "trigger",
            World::Skill => "skill",
        })
    }
}

impl std::str::FromStr for World {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, String> {
        match s {
            "trigger" => Ok(World::Trigger),
            "skill" => Ok(World::Skill),
            other => Err(format!(
                "unknown world `{other}` (expected trigger or skill)"
            )),
        }
    }
}

impl World {
    /// The `adaptask:mission` interfaces the world offers.
    pub fn interfaces(self) -> &'static [&'static str] {
        match self {
            World::Trigger => &["types", "knowledge", "perception", "clock", "logging"],
            World::Skill => &[
                "types",
                "knowledge",
                "knowledge-write",
                "perception",
                "motion",
                "fleet",
                "clock",
                "logging",
            ],
        }
    }

    /// The functions the world's plugins must export.
    pub fn exports(self) -> &'static [&'static str] {
        match self {
            World::Trigger => &["evaluate"],
            World::Skill => &["start", "tick", "halt"],
        }
    }

    /// The world whose exports the component has, if any.
    pub fn detect(engine: &Engine, component: &Component) -> Option<World> {
        let ty = component.component_type();
        let has = |name: &str| {
            ty.exports(engine)
                .any(|(n, item)| n == name && matches!(item.ty, ComponentItem::ComponentFunc(_)))
        };
        if has("evaluate") {
            Some(World::Trigger)
        } else if has("start") && has("tick") && has("halt") {
            Some(World::Skill)
        } else {
            None
        }
    }

    /// Checks the component's imports and exports by name against the world;
    /// the types are checked afterwards when wasmtime links it.
    pub fn check(
        self,
        plugin: &str,
        engine: &Engine,
        component: &Component,
    ) -> Result<(), PluginError> {
        let mismatch = |item: String, reason: String| PluginError::WorldMismatch {
            plugin: plugin.to_string(),
            world: self.to_string(),
            item,
            reason,
        };
        let ty = component.component_type();
        for export in self.exports() {
            match ty.get_export(engine, export).map(|e| e.ty) {
                Some(ComponentItem::ComponentFunc(_)) => {}
                Some(_) => {
                    return Err(mismatch(
                        format!("export `{export}`"),
                        "is not a function".into(),
                    ));
                }
                None => {
                    let found: Vec<String> =
                        ty.exports(engine).map(|(n, _)| n.to_string()).collect();
                    return Err(mismatch(
                        format!("export `{export}`"),
                        format!(
                            "is missing (the {self} world exports {}; the component exports {})",
                            self.exports().join(", "),
                            if found.is_empty() {
                                "nothing".into()
                            } else {
                                found.join(", ")
                            }
                        ),
                    ));
                }
            }
        }
        for (name, _) in ty.imports(engine) {
            if let Some(reason) = self.import_problem(name) {
                return Err(mismatch(format!("import `{name}`"), reason));
            }
        }
        Ok(())
    }

    /// Why an import name is not offered by this world, if it is not.
    fn import_problem(self, name: &str) -> Option<String> {
        if name.starts_with("wasi:") {
            // Linked from wasmtime-wasi with an empty context; versions are
            // checked when linking.
            return None;
        }
        let Some(rest) = name.strip_prefix("adaptask:mission/") else {
            return Some(format!(
                "is not part of {PACKAGE} nor WASI; the {self} world imports only adaptask:mission/{{{}}}@0.1.0",
                self.interfaces().join(",")
            ));
        };
        let (interface, version) = rest.split_once('@').unwrap_or((rest, ""));
        if version != "0.1.0" {
            return Some(format!(
                "was built against package version {}, but this host serves {PACKAGE}: rebuild the plugin against wit/ of this release",
                if version.is_empty() {
                    "(none)"
                } else {
                    version
                }
            ));
        }
        if !self.interfaces().contains(&interface) {
            let other = match self {
                World::Trigger => " (it belongs to the skill world: triggers may only read)",
                World::Skill => "",
            };
            return Some(format!(
                "is not offered to {self} plugins{other}; the {self} world imports {}",
                self.interfaces().join(", ")
            ));
        }
        None
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn import_names_are_checked_against_the_world() {
        assert_eq!(
            World::Trigger.import_problem("adaptask:mission/knowledge@0.1.0"),
            None
        );
        assert_eq!(World::Trigger.import_problem("wasi:cli/stderr@0.2.6"), None);
        let motion = World::Trigger
            .import_problem("adaptask:mission/motion@0.1.0")
            .expect("triggers may not move the robot");
        assert!(motion.contains("skill world"), "{motion}");
        assert_eq!(
            World::Skill.import_problem("adaptask:mission/motion@0.1.0"),
            None
        );
        let version = World::Skill
            .import_problem("adaptask:mission/clock@0.2.0")
            .expect("another package version");
        assert!(
            version.contains("0.2.0") && version.contains(PACKAGE),
            "{version}"
        );
        let foreign = World::Skill
            .import_problem("acme:robots/arm")
            .expect("unknown package");
        assert!(foreign.contains("nor WASI"), "{foreign}");
    }

    #[test]
    fn worlds_parse_from_their_names() {
        assert_eq!("skill".parse::<World>(), Ok(World::Skill));
        assert!("effect".parse::<World>().is_err());
    }
}
