//! [`MissionPlugins`]: the plugins a run starts with — every trigger and
//! skill shipped with adaptask (built from `plugins/`, the fault plugins of
//! the test suite left out) and the mission folder's own (`<mission>/plugins/`:
//! components and plugin projects, built first when they are not current;
//! `adaptask_plugin_sdk::folder`). A folder plugin may not take a shipped
//! plugin's name unless its project's manifest says `overrides = true`;
//! then it replaces the shipped one for this mission.

use std::cell::RefCell;
use std::collections::BTreeMap;
use std::path::Path;
use std::sync::Arc;

use adaptask_coordinator::PluginCatalog;
use adaptask_mission::{
    ErrorKind, LoadError, LoadErrors, MissionFolder, PluginFit, PluginLookup, PluginUse,
};
use adaptask_plugin_artifacts::{Kind, PLUGINS};
use adaptask_plugin_host::{PluginHost, PluginKind};
use adaptask_plugin_sdk::{BuildNotice, BuildOptions, FolderPlugin, Origin};

use crate::error::RunError;

/// Where a plugin of a run comes from.
#[derive(Debug, Clone)]
enum Source {
    /// Shipped with adaptask, of this kind.
    Shipped(PluginUse),
    /// The mission folder's, at this index of `folder`.
    Folder(usize),
}

/// The shipped plugins and a mission folder's own, by name.
#[derive(Clone)]
pub struct MissionPlugins {
    by_name: BTreeMap<String, Source>,
    folder: Vec<FolderPlugin>,
    catalog: PluginCatalog,
}

impl std::fmt::Debug for MissionPlugins {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let folder: Vec<&str> = self.folder.iter().map(|p| p.name.as_str()).collect();
        f.debug_struct("MissionPlugins")
            .field("plugins", &self.by_name.len())
            .field("folder", &folder)
            .finish()
    }
}

/// The kind a shipped plugin is used as (fault plugins are not shipped).
fn shipped_use(kind: Kind) -> Option<PluginUse> {
    match kind {
        Kind::Trigger => Some(PluginUse::Trigger),
        Kind::Skill => Some(PluginUse::Skill),
        Kind::Fault => None,
    }
}

/// The plugin-host world of a use.
fn world_of(use_: PluginUse) -> PluginKind {
    match use_ {
        PluginUse::Trigger => PluginKind::Trigger,
        PluginUse::Skill => PluginKind::Skill,
    }
}

impl MissionPlugins {
    /// The shipped plugins alone.
    pub fn shipped() -> Self {
        let mut plugins = MissionPlugins {
            by_name: BTreeMap::new(),
            folder: Vec::new(),
            catalog: PluginCatalog::new(),
        };
        for plugin in PLUGINS {
            if let Some(use_) = shipped_use(plugin.kind) {
                plugins.catalog.add(plugin.name, plugin.embedded);
                plugins
                    .by_name
                    .insert(plugin.name.to_string(), Source::Shipped(use_));
            }
        }
        plugins
    }

    /// The shipped plugins and those of `mission_dir/plugins/`, building
    /// projects that are not current (`notify` is told of each build before
    /// it starts). A folder plugin with a shipped plugin's name is a located
    /// error unless its manifest says `overrides = true`.
    pub fn load(
        mission_dir: &Path,
        options: BuildOptions<'_>,
        notify: &mut dyn FnMut(&BuildNotice<'_>),
    ) -> Result<Self, LoadErrors> {
        let folder = adaptask_plugin_sdk::load_folder_plugins(mission_dir, options, notify)?;
        let mut plugins = Self::shipped();
        let mut errors = Vec::new();
        for (index, plugin) in folder.iter().enumerate() {
            if let Some(Source::Shipped(use_)) = plugins.by_name.get(&plugin.name)
                && !plugin.overrides
            {
                let how = match plugin.origin {
                    Origin::Project { .. } => {
                        ", or set `overrides = true` in its adaptask.toml to replace the shipped one in this mission"
                    }
                    Origin::Component => {
                        ", or make it a plugin project (`adaptask plugin new`) whose adaptask.toml says `overrides = true` to replace the shipped one"
                    }
                };
                errors.push(LoadError {
                    loc: plugin.loc.clone(),
                    kind: ErrorKind::ShadowsShippedPlugin {
                        name: plugin.name.clone(),
                        shipped: use_.to_string(),
                        how: how.to_string(),
                    },
                });
                continue;
            }
            plugins.catalog.add(&plugin.name, plugin.bytes.clone());
            plugins
                .by_name
                .insert(plugin.name.clone(), Source::Folder(index));
        }
        if !errors.is_empty() {
            return Err(LoadErrors(errors));
        }
        plugins.folder = folder;
        Ok(plugins)
    }

    /// Every plugin's component, by name, for the coordinator to hand out.
    pub fn catalog(&self) -> PluginCatalog {
        self.catalog.clone()
    }

    /// The mission folder's own plugins.
    pub fn folder_plugins(&self) -> &[FolderPlugin] {
        &self.folder
    }

    /// The folder's plugin `name`, if it has one.
    pub fn folder_plugin(&self, name: &str) -> Option<&FolderPlugin> {
        match self.by_name.get(name) {
            Some(Source::Folder(i)) => self.folder.get(*i),
            _ => None,
        }
    }

    /// The component bytes of `name` (shipped or the folder's).
    pub fn bytes(&self, name: &str) -> Option<&[u8]> {
        self.catalog.get(name).map(|(_, bytes)| bytes)
    }

    /// Every plugin's name.
    pub fn names(&self) -> impl Iterator<Item = &str> {
        self.by_name.keys().map(String::as_str)
    }

    /// Checks every plugin `folder` names: it exists, and fits the world its
    /// use demands. Shipped plugins are known by kind; the folder's are
    /// loaded in `host` against that world (compiled once, into its AOT
    /// cache), so a component of the wrong world or WIT is a located error
    /// at the name that uses it, with the plugin host's reason.
    pub fn check(&self, folder: &MissionFolder, host: &PluginHost) -> Result<(), LoadErrors> {
        adaptask_mission::check_plugins(
            folder,
            &Lookup {
                plugins: self,
                host: Some(host),
                fits: RefCell::new(BTreeMap::new()),
            },
        )
    }

    /// [`MissionPlugins::check`] without loading anything: a folder
    /// project is taken at its manifest's world, a bare component fits
    /// any use (its world is checked where it is loaded).
    pub fn check_names(&self, folder: &MissionFolder) -> Result<(), LoadErrors> {
        adaptask_mission::check_plugins(
            folder,
            &Lookup {
                plugins: self,
                host: None,
                fits: RefCell::new(BTreeMap::new()),
            },
        )
    }
}

/// [`PluginLookup`] over [`MissionPlugins`], loading folder plugins at most
/// once per (name, use).
struct Lookup<'a> {
    plugins: &'a MissionPlugins,
    host: Option<&'a PluginHost>,
    fits: RefCell<BTreeMap<(String, PluginUse), PluginFit>>,
}

impl PluginLookup for Lookup<'_> {
    fn fit(&self, name: &str, use_: PluginUse) -> PluginFit {
        let key = (name.to_string(), use_);
        if let Some(fit) = self.fits.borrow().get(&key) {
            return fit.clone();
        }
        let fit = match self.plugins.by_name.get(name) {
            None => PluginFit::Unknown,
            Some(Source::Shipped(kind)) if *kind == use_ => PluginFit::Fits,
            Some(Source::Shipped(kind)) => {
                PluginFit::Misfits(format!("the shipped plugin `{name}` is a {kind} plugin"))
            }
            Some(Source::Folder(i)) => {
                let plugin = &self.plugins.folder[*i];
                folder_fit(plugin, use_, self.host)
            }
        };
        self.fits.borrow_mut().insert(key, fit.clone());
        fit
    }

    fn names(&self, use_: PluginUse) -> Vec<String> {
        self.plugins
            .by_name
            .iter()
            .filter(|(_, source)| match source {
                Source::Shipped(kind) => *kind == use_,
                Source::Folder(i) => match &self.plugins.folder[*i].origin {
                    Origin::Project { world, .. } => declared_use(world) == Some(use_),
                    Origin::Component => true,
                },
            })
            .map(|(name, _)| name.clone())
            .collect()
    }
}

/// The use a manifest's world declares (`hospital-trigger` is a trigger).
fn declared_use(world: &str) -> Option<PluginUse> {
    match adaptask_plugin_sdk::scaffold::kind_of(world).ok()? {
        "trigger" => Some(PluginUse::Trigger),
        "skill" => Some(PluginUse::Skill),
        _ => None,
    }
}

/// How a folder plugin fits `use_`: its manifest's world first, then (with
/// a host) the component itself.
fn folder_fit(plugin: &FolderPlugin, use_: PluginUse, host: Option<&PluginHost>) -> PluginFit {
    if let Origin::Project { world, .. } = &plugin.origin
        && let Some(declared) = declared_use(world)
        && declared != use_
    {
        return PluginFit::Misfits(format!(
            "{} is a {declared} plugin (its adaptask.toml says `world = \"{world}\"`)",
            plugin.describe()
        ));
    }
    let Some(host) = host else {
        return PluginFit::Fits;
    };
    match host.load(&plugin.name, &plugin.bytes, Some(world_of(use_))) {
        Ok(_) => PluginFit::Fits,
        Err(e) => {
            let component = match plugin.origin {
                Origin::Component => String::new(),
                Origin::Project { .. } => format!(" (its {})", plugin.component.display()),
            };
            PluginFit::Misfits(format!(
                "{}{component} does not load as one: {e}",
                plugin.describe()
            ))
        }
    }
}

/// The plugins of a run of `config`: those it was given, else the shipped
/// ones and the mission folder's, building projects as needed (each build
/// logged).
pub fn run_plugins(config: &crate::RunConfig) -> Result<Arc<MissionPlugins>, RunError> {
    if let Some(plugins) = &config.plugins {
        return Ok(plugins.0.clone());
    }
    MissionPlugins::load(
        &config.mission_dir,
        BuildOptions::default(),
        &mut |notice| {
            tracing::info!(
                plugin = notice.name,
                dir = %notice.dir.display(),
                "building the {} plugin ({})",
                notice.lang.name(),
                notice.reason.describe()
            );
        },
    )
    .map(Arc::new)
    .map_err(|errors| RunError::Mission(errors.to_string()))
}

/// The plugins a run was given ([`crate::RunConfig::plugins`]), shared by
/// every run that clones the configuration. Two are equal when they are the
/// same set.
#[derive(Debug, Clone)]
pub struct PluginSet(pub Arc<MissionPlugins>);

impl PartialEq for PluginSet {
    fn eq(&self, other: &Self) -> bool {
        Arc::ptr_eq(&self.0, &other.0)
    }
}
