//! Plugin instances and their calls. Every call gets a full tank of fuel (its
//! deadline) under the plugin's memory cap; after a failed call the instance
//! is dropped and the next call instantiates a fresh one from the plugin's
//! `InstancePre`, so a fault only ever fails its own call.

use std::sync::Arc;

use wasmtime::Store;

use crate::bindings::{skill, trigger, wit};
use crate::error::PluginError;
use crate::plugin::{Plugin, Pre};
use crate::services::{NodeStatus, Param, Services};
use crate::state::StoreState;
use crate::world::World;

struct Live<B> {
    store: Store<StoreState>,
    bindings: B,
}

/// Runs `f` on the live instance in `slot`, instantiating it first when there
/// is none, with a full tank of fuel. After a failure the instance is dropped
/// (a trapped instance cannot be entered again): the next call makes a fresh one.
fn call<B, R>(
    slot: &mut Option<Live<B>>,
    plugin: &Plugin,
    services: &Services,
    instantiate: impl FnOnce(&mut Store<StoreState>) -> wasmtime::Result<B>,
    function: &str,
    f: impl FnOnce(&B, &mut Store<StoreState>) -> wasmtime::Result<R>,
) -> Result<R, PluginError> {
    let live = match slot {
        Some(live) => live,
        None => {
            let mut store = plugin.new_store(services.clone());
            let bindings = instantiate(&mut store)
                .map_err(|e| plugin.classify(&mut store, "instantiate", e))?;
            slot.insert(Live { store, bindings })
        }
    };
    plugin.refuel(&mut live.store);
    match f(&live.bindings, &mut live.store) {
        Ok(result) => Ok(result),
        Err(e) => {
            let error = plugin.classify(&mut live.store, function, e);
            *slot = None;
            Err(error)
        }
    }
}

fn wit_params(params: &[Param]) -> Vec<wit::Param> {
    params
        .iter()
        .map(|(name, value)| wit::Param {
            name: name.clone(),
            value: value.clone(),
        })
        .collect()
}

/// A trigger plugin instance bound to one robot's services.
pub struct TriggerInstance {
    plugin: Arc<Plugin>,
    services: Services,
    live: Option<Live<trigger::Trigger>>,
    /// The parameters of the last call, converted (a trigger is usually
    /// evaluated with the same parameters again and again).
    params: Vec<wit::Param>,
}

/// Whether the converted parameters are those given.
fn same_params(converted: &[wit::Param], params: &[Param]) -> bool {
    converted.len() == params.len()
        && converted
            .iter()
            .zip(params)
            .all(|(c, (name, value))| c.name == *name && c.value == *value)
}

impl std::fmt::Debug for TriggerInstance {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("TriggerInstance")
            .field("plugin", &self.plugin)
            .field("ready", &self.live.is_some())
            .finish()
    }
}

impl TriggerInstance {
    pub(crate) fn new(plugin: Arc<Plugin>, services: Services) -> Result<Self, PluginError> {
        if plugin.world != World::Trigger {
            return Err(plugin.wrong_kind(World::Trigger));
        }
        let mut instance = Self {
            plugin,
            services,
            live: None,
            params: Vec::new(),
        };
        instance.ready()?;
        Ok(instance)
    }

    /// The plugin version this instance runs.
    pub fn plugin(&self) -> &Arc<Plugin> {
        &self.plugin
    }

    /// Makes the instance live (instantiates it) if it is not.
    fn ready(&mut self) -> Result<(), PluginError> {
        self.call("instantiate", |_, _| Ok(()))
    }

    fn call<R>(
        &mut self,
        function: &str,
        f: impl FnOnce(&trigger::Trigger, &mut Store<StoreState>) -> wasmtime::Result<R>,
    ) -> Result<R, PluginError> {
        let Pre::Trigger(pre) = &self.plugin.pre else {
            return Err(self.plugin.wrong_kind(World::Trigger));
        };
        call(
            &mut self.live,
            &self.plugin,
            &self.services,
            |store| pre.instantiate(store),
            function,
            f,
        )
    }

    /// Evaluates the trigger. `Ok(true)`: the alternative applies.
    /// [`PluginError::TriggerFailed`]: the trigger could not decide.
    pub fn evaluate(&mut self, params: &[Param]) -> Result<bool, PluginError> {
        if !same_params(&self.params, params) {
            self.params = wit_params(params);
        }
        let Pre::Trigger(pre) = &self.plugin.pre else {
            return Err(self.plugin.wrong_kind(World::Trigger));
        };
        let converted = &self.params;
        let outcome = call(
            &mut self.live,
            &self.plugin,
            &self.services,
            |store| pre.instantiate(store),
            "evaluate",
            |b, s| b.call_evaluate(s, converted),
        );
        let limits = self.plugin.limits;
        match outcome? {
            Ok(verdict) => Ok(verdict),
            Err(reason) if reason.len() > limits.output_bytes => Err(PluginError::OutputTooLarge {
                plugin: self.plugin.name.to_string(),
                function: "evaluate".into(),
                bytes: reason.len(),
                limit_bytes: limits.output_bytes,
            }),
            Err(reason) => Err(PluginError::TriggerFailed {
                plugin: self.plugin.name.to_string(),
                reason,
            }),
        }
    }
}

/// A skill plugin instance bound to one robot's services.
pub struct SkillInstance {
    plugin: Arc<Plugin>,
    services: Services,
    live: Option<Live<skill::Skill>>,
}

impl std::fmt::Debug for SkillInstance {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("SkillInstance")
            .field("plugin", &self.plugin)
            .field("ready", &self.live.is_some())
            .finish()
    }
}

fn status(s: wit::NodeStatus) -> NodeStatus {
    match s {
        wit::NodeStatus::Running => NodeStatus::Running,
        wit::NodeStatus::Success => NodeStatus::Success,
        wit::NodeStatus::Failure => NodeStatus::Failure,
    }
}

impl SkillInstance {
    pub(crate) fn new(plugin: Arc<Plugin>, services: Services) -> Result<Self, PluginError> {
        if plugin.world != World::Skill {
            return Err(plugin.wrong_kind(World::Skill));
        }
        let mut instance = Self {
            plugin,
            services,
            live: None,
        };
        instance.ready()?;
        Ok(instance)
    }

    /// The plugin version this instance runs.
    pub fn plugin(&self) -> &Arc<Plugin> {
        &self.plugin
    }

    /// Makes the instance live (instantiates it) if it is not.
    fn ready(&mut self) -> Result<(), PluginError> {
        self.call("instantiate", |_, _| Ok(()))
    }

    fn call<R>(
        &mut self,
        function: &str,
        f: impl FnOnce(&skill::Skill, &mut Store<StoreState>) -> wasmtime::Result<R>,
    ) -> Result<R, PluginError> {
        let Pre::Skill(pre) = &self.plugin.pre else {
            return Err(self.plugin.wrong_kind(World::Skill));
        };
        call(
            &mut self.live,
            &self.plugin,
            &self.services,
            |store| pre.instantiate(store),
            function,
            f,
        )
    }

    /// Starts the skill with the task's parameters.
    pub fn start(&mut self, params: &[Param]) -> Result<NodeStatus, PluginError> {
        let params = wit_params(params);
        self.call("start", |b, s| b.call_start(s, &params))
            .map(status)
    }

    /// Ticks the started skill.
    pub fn tick(&mut self) -> Result<NodeStatus, PluginError> {
        self.call("tick", |b, s| b.call_tick(s)).map(status)
    }

    /// Halts the skill.
    pub fn halt(&mut self) -> Result<(), PluginError> {
        self.call("halt", |b, s| b.call_halt(s))
    }
}
