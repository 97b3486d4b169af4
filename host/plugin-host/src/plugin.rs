//! [`Plugin`]: one loaded, checked plugin version, ready to instantiate.

use std::sync::Arc;

use wasmtime::{Engine, Store, Trap};

use crate::bindings::{bound_trigger, skill, trigger};
use crate::error::CallError;
use crate::host::{Limits, LoadSource};
use crate::instance::SkillInstance;
use crate::services::Services;
use crate::state::StoreState;
use crate::trigger_instance::TriggerInstance;
use crate::world::PluginKind;

/// The prepared instantiation of a plugin's world.
pub(crate) enum Pre {
    /// A trigger that is passed its context (`evaluate`).
    Trigger(trigger::HospitalTriggerPre<StoreState>),
    /// A trigger bound to its contexts ahead of the decisions (`binding`).
    BoundTrigger(bound_trigger::HospitalBoundTriggerPre<StoreState>),
    Skill(skill::HospitalSkillPre<StoreState>),
}

/// A loaded plugin version: compiled, checked against its world, linked.
/// Instances made from it share its code; each has its own memory and store.
pub struct Plugin {
    pub(crate) name: Arc<str>,
    pub(crate) kind: PluginKind,
    pub(crate) hash: String,
    pub(crate) size_bytes: usize,
    pub(crate) source: LoadSource,
    pub(crate) limits: Limits,
    pub(crate) engine: Engine,
    pub(crate) fuel: bool,
    pub(crate) pre: Pre,
    /// Seed of the plugin's WASI randomness (from its content hash).
    pub(crate) seed: [u8; 32],
}

impl std::fmt::Debug for Plugin {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Plugin")
            .field("name", &self.name)
            .field("kind", &self.kind)
            .field("hash", &self.hash)
            .field("source", &self.source)
            .field("limits", &self.limits)
            .finish_non_exhaustive()
    }
}

impl Plugin {
    /// The plugin's name.
    pub fn name(&self) -> &str {
        &self.name
    }
    /// The plugin's kind (its world).
    pub fn kind(&self) -> PluginKind {
        self.kind
    }
    /// SHA-256 of the component bytes, hex.
    pub fn hash(&self) -> &str {
        &self.hash
    }
    /// Size of the component in bytes.
    pub fn size_bytes(&self) -> usize {
        self.size_bytes
    }
    /// Whether the code was compiled now or came from the cache.
    pub fn source(&self) -> LoadSource {
        self.source
    }
    /// The limits of every call.
    pub fn limits(&self) -> Limits {
        self.limits
    }

    /// A ready trigger instance over `services`.
    pub fn instantiate_trigger(
        self: &Arc<Self>,
        services: Services,
    ) -> Result<TriggerInstance, CallError> {
        TriggerInstance::new(self.clone(), services)
    }

    /// A ready skill instance over `services`.
    pub fn instantiate_skill(
        self: &Arc<Self>,
        services: Services,
    ) -> Result<SkillInstance, CallError> {
        SkillInstance::new(self.clone(), services)
    }

    pub(crate) fn wrong_kind(&self, expected: PluginKind) -> CallError {
        CallError::WrongKind {
            plugin: self.name.to_string(),
            expected,
            actual: self.kind,
        }
    }

    /// A fresh store with the memory cap and a full tank of fuel.
    pub(crate) fn new_store(&self, services: Services) -> Store<StoreState> {
        let mut store = Store::new(
            &self.engine,
            StoreState::new(
                self.name.clone(),
                services,
                self.limits.memory_bytes,
                self.seed,
            ),
        );
        store.limiter(|s| &mut s.cap);
        self.refuel(&mut store);
        store
    }

    /// Gives the store the fuel of one call.
    pub(crate) fn refuel(&self, store: &mut Store<StoreState>) {
        if self.fuel {
            // Only fails when fuel is disabled, which `self.fuel` rules out.
            let _ = store.set_fuel(self.limits.fuel);
        }
    }

    /// Turns a failed call into the error it stands for.
    pub(crate) fn classify(
        &self,
        store: &mut Store<StoreState>,
        function: &str,
        err: wasmtime::Error,
    ) -> CallError {
        let plugin = self.name.to_string();
        let function = function.to_string();
        if let Some(requested_bytes) = store.data_mut().cap.refused.take() {
            return CallError::MemoryLimit {
                plugin,
                function,
                limit_bytes: self.limits.memory_bytes,
                requested_bytes,
            };
        }
        match err.downcast_ref::<Trap>() {
            Some(Trap::OutOfFuel) | Some(Trap::Interrupt) => CallError::DeadlineExceeded {
                plugin,
                function,
                fuel: self.limits.fuel,
            },
            _ => {
                let mut message = match err.downcast_ref::<Trap>() {
                    Some(trap) => trap.to_string(),
                    None => format!("{err:#}"),
                };
                let stderr = store.data().stderr.take_tail();
                if !stderr.is_empty() {
                    message.push_str("; guest stderr: ");
                    message.push_str(&stderr);
                }
                CallError::Trap {
                    plugin,
                    function,
                    message,
                }
            }
        }
    }
}
