//! The robot's plugins: the references its plans need, fetched by SHA-256
//! from the coordinator when not held yet, verified, and deployed into the
//! robot's versioned [`Registry`] (so a new version replaces the old one
//! atomically and calls in flight finish on the old one).

use std::collections::{BTreeMap, BTreeSet};
use std::sync::Arc;

use adaptask_plugin_host::{PluginHost, PluginKind, Registry};
use adaptask_protocol::{PluginOffer, PluginRef, PluginWorld};
use sha2::{Digest, Sha256};

/// What the robot holds and what it still needs.
#[derive(Debug)]
pub(crate) struct PluginStore {
    registry: Arc<Registry>,
    /// Plugin name → the reference the current plans need.
    needed: BTreeMap<String, PluginRef>,
    /// Hashes asked for and not received yet.
    requested: BTreeSet<String>,
}

fn sha256_hex(bytes: &[u8]) -> String {
    Sha256::digest(bytes)
        .iter()
        .map(|b| format!("{b:02x}"))
        .collect()
}

fn world(world: PluginWorld) -> PluginKind {
    match world {
        PluginWorld::Trigger => PluginKind::Trigger,
        PluginWorld::Skill => PluginKind::Skill,
    }
}

impl PluginStore {
    /// An empty store loading through `host`.
    pub(crate) fn new(host: Arc<PluginHost>) -> Self {
        Self {
            registry: Arc::new(Registry::new(host)),
            needed: BTreeMap::new(),
            requested: BTreeSet::new(),
        }
    }

    /// The registry plugins are called through.
    pub(crate) fn registry(&self) -> &Arc<Registry> {
        &self.registry
    }

    /// Records what the plans need now (replacing earlier needs of the same names).
    pub(crate) fn need(&mut self, refs: &[PluginRef]) {
        for r in refs {
            self.needed.insert(r.name.clone(), r.clone());
        }
    }

    fn holds(&self, r: &PluginRef) -> bool {
        self.registry
            .current(&r.name)
            .is_some_and(|p| p.hash() == r.sha256)
    }

    /// The hashes to ask the coordinator for (each asked once until it arrives).
    pub(crate) fn missing_hashes(&mut self) -> Vec<String> {
        let missing: Vec<String> = self
            .needed
            .values()
            .filter(|r| !self.holds(r))
            .map(|r| r.sha256.clone())
            .filter(|sha| !self.requested.contains(sha))
            .collect();
        self.requested.extend(missing.iter().cloned());
        missing
    }

    /// How many needed plugins are not deployed at the needed version yet.
    pub(crate) fn missing_count(&self) -> usize {
        self.needed.values().filter(|r| !self.holds(r)).count()
    }

    /// Whether every needed plugin is deployed at the needed version.
    pub(crate) fn complete(&self) -> bool {
        self.needed.values().all(|r| self.holds(r))
    }

    /// Verifies an offer's bytes against its hash and world and deploys it.
    pub(crate) fn accept(&mut self, offer: PluginOffer) -> Result<(), String> {
        let PluginOffer { plugin, bytes } = offer;
        self.requested.remove(&plugin.sha256);
        let actual = sha256_hex(&bytes);
        if actual != plugin.sha256 {
            return Err(format!(
                "plugin `{}` v{}: the bytes received hash to {actual}, not {}",
                plugin.name, plugin.version, plugin.sha256
            ));
        }
        let deployed = self
            .registry
            .deploy(&plugin.name, &bytes)
            .map_err(|e| format!("plugin `{}` v{}: {e}", plugin.name, plugin.version))?;
        let loaded = self
            .registry
            .current(&plugin.name)
            .map(|p| p.kind())
            .unwrap_or(world(plugin.world));
        if loaded != world(plugin.world) {
            return Err(format!(
                "plugin `{}` is a {loaded} plugin, but the plans use it as a {}",
                plugin.name,
                world(plugin.world)
            ));
        }
        tracing::debug!(plugin = %plugin.name, version = deployed.version, "plugin deployed");
        Ok(())
    }
}
