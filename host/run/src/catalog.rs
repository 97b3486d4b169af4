//! The plugins a run starts with: every trigger and skill component built
//! from `plugins/` (the fault plugins of the test suite are left out).

use adaptask_coordinator::PluginCatalog;
use adaptask_mission::{LoadErrors, MissionFolder};
use adaptask_plugin_artifacts::{Kind, PLUGINS};

use crate::error::RunError;

/// A catalog holding every built trigger and skill plugin.
pub fn builtin_catalog() -> Result<PluginCatalog, RunError> {
    let mut catalog = PluginCatalog::new();
    for plugin in PLUGINS.iter().filter(|p| p.kind != Kind::Fault) {
        let bytes = plugin.bytes().map_err(|e| {
            RunError::PluginHost(format!(
                "cannot read the built plugin `{}` at {}: {e}",
                plugin.name, plugin.path
            ))
        })?;
        catalog.add(plugin.name, bytes);
    }
    Ok(catalog)
}

/// The names of the trigger and skill plugins a run starts with.
pub fn builtin_plugin_names() -> Vec<&'static str> {
    PLUGINS
        .iter()
        .filter(|p| p.kind != Kind::Fault)
        .map(|p| p.name)
        .collect()
}

/// Checks that every plugin `folder` names is one a run starts with, or a
/// capability the runtime provides ([`adaptask_mission::BUILTIN_PLUGINS`]).
pub fn check_mission_plugins(folder: &MissionFolder) -> Result<(), LoadErrors> {
    let names = builtin_plugin_names();
    adaptask_mission::check_plugins(folder, &|name| names.contains(&name), &names)
}
