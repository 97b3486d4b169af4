//! [`Registry`]: named, versioned plugins with atomic hot swap and rollback.
//!
//! `deploy` compiles (or loads from the cache) and checks the new version
//! before it touches the registry, so a failed deploy changes nothing. The
//! swap replaces an `Arc` under a write lock held only for the pointer swap:
//! calls in flight keep their `Arc` of the old version and finish on it; the
//! next call through a [`RegistryTrigger`] / [`RegistrySkill`] sees the new one.

use std::collections::BTreeMap;
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::mpsc::{Receiver, Sender, channel};
use std::sync::{Arc, Mutex, PoisonError, RwLock};

use crate::error::{CallError, DeployError, RollbackError};
use crate::host::{Limits, LoadSource, PluginHost};
use crate::instance::{RunId, SkillInstance};
use crate::plugin::Plugin;
use crate::services::{Param, Services, Status, TriggerContext, Verdict};
use crate::trigger_instance::TriggerInstance;
use crate::world::PluginKind;

/// How many versions of a plugin stay resident (the current one included).
pub const RESIDENT_VERSIONS: usize = 4;

/// One resident version.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct VersionInfo {
    /// Version number, counting from 1 per plugin name.
    pub version: u32,
    /// SHA-256 of the component, hex.
    pub hash: String,
    /// The plugin's kind.
    pub kind: PluginKind,
    /// Whether this is the version calls run on.
    pub current: bool,
}

/// A plugin name and its resident versions, oldest first.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct PluginInfo {
    /// Plugin name.
    pub name: String,
    /// Resident versions, oldest first.
    pub versions: Vec<VersionInfo>,
}

/// What a successful deploy did.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Deployed {
    /// Plugin name.
    pub name: String,
    /// The version now current.
    pub version: u32,
    /// Its SHA-256, hex.
    pub hash: String,
    /// Where its code came from.
    pub source: LoadSource,
    /// False when the bytes equal the current version's (nothing changed).
    pub changed: bool,
}

/// What happened in the registry, for subscribers (e.g. a watcher's caller).
#[derive(Debug, Clone, PartialEq)]
pub enum RegistryEvent {
    /// A version was deployed.
    Deployed(Deployed),
    /// A deploy failed; the registry is unchanged.
    Rejected {
        /// Plugin name.
        name: String,
        /// Why.
        error: DeployError,
    },
    /// A plugin was rolled back to an earlier version.
    RolledBack {
        /// Plugin name.
        name: String,
        /// The version now current.
        version: u32,
    },
}

struct Entry {
    /// Resident versions, oldest first; the last one is current.
    versions: Vec<(u32, Arc<Plugin>)>,
    next_version: u32,
}

impl Entry {
    fn current(&self) -> Option<&(u32, Arc<Plugin>)> {
        self.versions.last()
    }
}

/// Named, versioned plugins.
pub struct Registry {
    host: Arc<PluginHost>,
    entries: RwLock<BTreeMap<String, Entry>>,
    /// Counts the changes of any current version (deploys that changed
    /// something, rollbacks), bumped under the write lock after the swap. A
    /// handle that saw the same count since its last lookup still holds the
    /// current version and skips the lock and the name lookup.
    generation: AtomicU64,
    subscribers: Mutex<Vec<Sender<RegistryEvent>>>,
}

impl std::fmt::Debug for Registry {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Registry")
            .field("plugins", &self.list())
            .finish()
    }
}

impl Registry {
    /// An empty registry loading plugins through `host`.
    pub fn new(host: Arc<PluginHost>) -> Self {
        Self {
            host,
            entries: RwLock::default(),
            generation: AtomicU64::new(0),
            subscribers: Mutex::default(),
        }
    }

    /// The host plugins are loaded through.
    pub fn host(&self) -> &Arc<PluginHost> {
        &self.host
    }

    /// Events of every later deploy, rejection and rollback.
    pub fn subscribe(&self) -> Receiver<RegistryEvent> {
        let (tx, rx) = channel();
        self.subscribers
            .lock()
            .unwrap_or_else(PoisonError::into_inner)
            .push(tx);
        rx
    }

    fn publish(&self, event: RegistryEvent) {
        self.subscribers
            .lock()
            .unwrap_or_else(PoisonError::into_inner)
            .retain(|s| s.send(event.clone()).is_ok());
    }

    /// Compiles (or loads from cache) and checks `bytes` against its world —
    /// the world of the current version when the name is known, else the
    /// world its exports match — then makes it the current version of `name`.
    /// On error nothing changes.
    pub fn deploy(&self, name: &str, bytes: &[u8]) -> Result<Deployed, DeployError> {
        let result = self.try_deploy(name, bytes, None);
        self.report(name, &result);
        result
    }

    /// Like [`Registry::deploy`], with limits of its own for every call of this version.
    pub fn deploy_with_limits(
        &self,
        name: &str,
        bytes: &[u8],
        limits: Limits,
    ) -> Result<Deployed, DeployError> {
        let result = self.try_deploy(name, bytes, Some(limits));
        self.report(name, &result);
        result
    }

    fn report(&self, name: &str, result: &Result<Deployed, DeployError>) {
        match result {
            Ok(d) => {
                tracing::info!(plugin = name, version = d.version, hash = %d.hash, changed = d.changed, "deployed");
                self.publish(RegistryEvent::Deployed(d.clone()));
            }
            Err(error) => {
                tracing::warn!(plugin = name, "deploy rejected: {error}");
                self.publish(RegistryEvent::Rejected {
                    name: name.to_string(),
                    error: error.clone(),
                });
            }
        }
    }

    fn try_deploy(
        &self,
        name: &str,
        bytes: &[u8],
        limits: Option<Limits>,
    ) -> Result<Deployed, DeployError> {
        let kind = self.current(name).map(|p| p.kind());
        let plugin = self
            .host
            .load_with_limits(name, bytes, kind, limits)
            .map_err(|source| DeployError::Load {
                name: name.to_string(),
                source: Box::new(source),
            })?;
        let mut entries = self.entries.write().unwrap_or_else(PoisonError::into_inner);
        let entry = entries.entry(name.to_string()).or_insert(Entry {
            versions: Vec::new(),
            next_version: 1,
        });
        if let Some((version, current)) = entry.current()
            && current.hash() == plugin.hash()
            && current.limits() == plugin.limits()
        {
            return Ok(Deployed {
                name: name.to_string(),
                version: *version,
                hash: plugin.hash().to_string(),
                source: plugin.source(),
                changed: false,
            });
        }
        let version = entry.next_version;
        entry.next_version += 1;
        let deployed = Deployed {
            name: name.to_string(),
            version,
            hash: plugin.hash().to_string(),
            source: plugin.source(),
            changed: true,
        };
        entry.versions.push((version, plugin));
        if entry.versions.len() > RESIDENT_VERSIONS {
            entry.versions.remove(0);
        }
        self.generation.fetch_add(1, Ordering::Release);
        Ok(deployed)
    }

    /// Makes the previous resident version current again (the current one is
    /// unloaded once no call uses it). Returns the version now current.
    pub fn rollback(&self, name: &str) -> Result<u32, RollbackError> {
        let version = {
            let mut entries = self.entries.write().unwrap_or_else(PoisonError::into_inner);
            let entry = entries
                .get_mut(name)
                .ok_or_else(|| RollbackError::UnknownPlugin(name.to_string()))?;
            if entry.versions.len() < 2 {
                return Err(RollbackError::NothingToRollBack(name.to_string()));
            }
            entry.versions.pop();
            self.generation.fetch_add(1, Ordering::Release);
            entry.current().map(|(v, _)| *v).unwrap_or_default()
        };
        tracing::info!(plugin = name, version, "rolled back");
        self.publish(RegistryEvent::RolledBack {
            name: name.to_string(),
            version,
        });
        Ok(version)
    }

    /// The current version of `name`.
    pub fn current(&self, name: &str) -> Option<Arc<Plugin>> {
        let entries = self.entries.read().unwrap_or_else(PoisonError::into_inner);
        entries
            .get(name)
            .and_then(|e| e.current())
            .map(|(_, p)| p.clone())
    }

    /// The current version number of `name`.
    pub fn current_version(&self, name: &str) -> Option<u32> {
        let entries = self.entries.read().unwrap_or_else(PoisonError::into_inner);
        entries.get(name).and_then(|e| e.current()).map(|(v, _)| *v)
    }

    /// Every plugin with its resident versions, sorted by name.
    pub fn list(&self) -> Vec<PluginInfo> {
        let entries = self.entries.read().unwrap_or_else(PoisonError::into_inner);
        entries
            .iter()
            .map(|(name, entry)| PluginInfo {
                name: name.clone(),
                versions: entry
                    .versions
                    .iter()
                    .enumerate()
                    .map(|(i, (version, p))| VersionInfo {
                        version: *version,
                        hash: p.hash().to_string(),
                        kind: p.kind(),
                        current: i + 1 == entry.versions.len(),
                    })
                    .collect(),
            })
            .collect()
    }

    /// A trigger handle that always calls the current version of `name`.
    pub fn trigger(self: &Arc<Self>, name: &str, services: Services) -> RegistryTrigger {
        RegistryTrigger {
            registry: self.clone(),
            name: name.to_string(),
            services,
            instance: None,
            seen: None,
        }
    }

    /// A skill handle that starts the current version of `name`.
    pub fn skill(self: &Arc<Self>, name: &str, services: Services) -> RegistrySkill {
        RegistrySkill {
            registry: self.clone(),
            name: name.to_string(),
            services,
            instance: None,
            run: None,
        }
    }

    fn require(&self, name: &str) -> Result<Arc<Plugin>, CallError> {
        self.current(name)
            .ok_or_else(|| CallError::UnknownPlugin(name.to_string()))
    }

    /// The count of changes of current versions so far (see `generation`).
    fn generation(&self) -> u64 {
        self.generation.load(Ordering::Acquire)
    }
}

/// Calls the current version of a registered trigger, re-instantiating when
/// the version changed since the last call.
#[derive(Debug)]
pub struct RegistryTrigger {
    registry: Arc<Registry>,
    name: String,
    services: Services,
    instance: Option<TriggerInstance>,
    /// The registry's generation when `instance` was found current.
    seen: Option<u64>,
}

impl RegistryTrigger {
    /// The instance of the current version.
    ///
    /// While no version of any plugin changed since the last call, the
    /// instance of that call is still the current version's and is returned
    /// at once; otherwise the current version is looked up (and
    /// instantiated when it is not the one of the last call: the contexts
    /// the old one was prepared for are prepared again as they come).
    fn current(&mut self) -> Result<&mut TriggerInstance, CallError> {
        let generation = self.registry.generation();
        if self.seen == Some(generation) && self.instance.is_some() {
            return self
                .instance
                .as_mut()
                .ok_or_else(|| CallError::UnknownPlugin(self.name.clone()));
        }
        self.seen = None;
        let current = self.registry.require(&self.name)?;
        let instance = match self.instance.take() {
            Some(instance) if Arc::ptr_eq(instance.plugin(), &current) => instance,
            _ => current.instantiate_trigger(self.services.clone())?,
        };
        self.seen = Some(generation);
        Ok(self.instance.insert(instance))
    }

    /// Prepares the current version for evaluations in `ctx` (see
    /// [`TriggerInstance::prepare`]): a robot does it when it receives its
    /// plans, so that the decision only evaluates.
    pub fn prepare(&mut self, ctx: &TriggerContext) -> Result<(), CallError> {
        self.current()?.prepare(ctx)
    }

    /// Evaluates the current version in `ctx`.
    pub fn evaluate(&mut self, ctx: &TriggerContext) -> Result<Verdict, CallError> {
        self.current()?.evaluate(ctx)
    }

    /// The version the last call ran on.
    pub fn plugin(&self) -> Option<&Arc<Plugin>> {
        self.instance.as_ref().map(TriggerInstance::plugin)
    }
}

/// Runs a registered skill, one run at a time: `start` takes the current
/// version, which the run's ticks and halt keep using (a run never changes
/// version); the next `start` runs the version current then.
#[derive(Debug)]
pub struct RegistrySkill {
    registry: Arc<Registry>,
    name: String,
    services: Services,
    instance: Option<SkillInstance>,
    run: Option<RunId>,
}

impl RegistrySkill {
    /// Starts a run of the current version and ticks it once (halting a run
    /// still under way first).
    pub fn start(&mut self, params: &[Param]) -> Result<Status, CallError> {
        self.halt()?;
        let current = self.registry.require(&self.name)?;
        let instance = match self.instance.take() {
            Some(instance) if Arc::ptr_eq(instance.plugin(), &current) => instance,
            _ => current.instantiate_skill(self.services.clone())?,
        };
        let instance = self.instance.insert(instance);
        let run = instance.start(params)?;
        self.run = Some(run);
        self.tick()
    }

    /// Ticks the run under way.
    pub fn tick(&mut self) -> Result<Status, CallError> {
        let (Some(instance), Some(run)) = (&mut self.instance, self.run) else {
            return Err(CallError::NoRun {
                plugin: self.name.clone(),
            });
        };
        let status = instance.tick(run);
        if !matches!(status, Ok(Status::Running)) {
            self.run = None;
        }
        status
    }

    /// Halts the run under way (nothing to do if there is none).
    pub fn halt(&mut self) -> Result<(), CallError> {
        match (&mut self.instance, self.run.take()) {
            (Some(instance), Some(run)) => instance.halt(run),
            _ => Ok(()),
        }
    }
}
