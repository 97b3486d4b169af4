//! Plugin instances and their calls. Every call gets a full tank of fuel (its
//! deadline) under the plugin's memory cap; after a failed call the instance
//! is dropped and the next call instantiates a fresh one from the plugin's
//! `InstancePre`, so a fault only ever fails its own call. This file holds
//! the call itself and [`SkillInstance`]; triggers are in `trigger_instance`.

use std::collections::BTreeMap;
use std::sync::Arc;

use wasmtime::Store;
use wasmtime::component::ResourceAny;

use crate::bindings::{skill, wit};
use crate::error::CallError;
use crate::plugin::{Plugin, Pre};
use crate::services::{Param, Services, Status};
use crate::state::StoreState;
use crate::world::PluginKind;

pub(crate) struct Live<B> {
    pub(crate) store: Store<StoreState>,
    pub(crate) bindings: B,
}

/// Runs `f` on the live instance in `slot`, instantiating it first when there
/// is none, with a full tank of fuel. After a failure the instance is dropped
/// (a trapped instance cannot be entered again): the next call makes a fresh one.
pub(crate) fn call<B, R>(
    slot: &mut Option<Live<B>>,
    plugin: &Plugin,
    services: &Services,
    instantiate: impl FnOnce(&mut Store<StoreState>) -> wasmtime::Result<B>,
    function: &str,
    f: impl FnOnce(&B, &mut Store<StoreState>) -> wasmtime::Result<R>,
) -> Result<R, CallError> {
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

pub(crate) fn wit_params(params: &[Param]) -> Vec<wit::Param> {
    params
        .iter()
        .map(|(name, value)| wit::Param {
            name: name.clone(),
            value: value.clone(),
        })
        .collect()
}

/// Refuses a string longer than the plugin's output limit.
pub(crate) fn check_output(plugin: &Plugin, function: &str, text: &str) -> Result<(), CallError> {
    let limit_bytes = plugin.limits.output_bytes;
    if text.len() > limit_bytes {
        return Err(CallError::OutputTooLarge {
            plugin: plugin.name.to_string(),
            function: function.into(),
            bytes: text.len(),
            limit_bytes,
        });
    }
    Ok(())
}

/// Identifies one run of a skill on a [`SkillInstance`].
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub struct RunId(u64);

/// A skill plugin instance bound to one robot's services. It serves any
/// number of runs (the WIT `run` resource), each started with its own parameters.
pub struct SkillInstance {
    plugin: Arc<Plugin>,
    services: Services,
    live: Option<Live<skill::HospitalSkill>>,
    runs: BTreeMap<RunId, ResourceAny>,
    next_run: u64,
}

impl std::fmt::Debug for SkillInstance {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("SkillInstance")
            .field("plugin", &self.plugin)
            .field("ready", &self.live.is_some())
            .field("runs", &self.runs.len())
            .finish()
    }
}

fn status(s: wit::Status) -> Status {
    match s {
        wit::Status::Running => Status::Running,
        wit::Status::Success => Status::Success,
        wit::Status::Failure(reason) => Status::Failure(reason),
    }
}

impl SkillInstance {
    pub(crate) fn new(plugin: Arc<Plugin>, services: Services) -> Result<Self, CallError> {
        if plugin.kind != PluginKind::Skill {
            return Err(plugin.wrong_kind(PluginKind::Skill));
        }
        let mut instance = Self {
            plugin,
            services,
            live: None,
            runs: BTreeMap::new(),
            next_run: 0,
        };
        instance.call("instantiate", |_, _| Ok(()))?;
        Ok(instance)
    }

    /// The plugin version this instance runs.
    pub fn plugin(&self) -> &Arc<Plugin> {
        &self.plugin
    }

    /// How many runs are under way.
    pub fn runs(&self) -> usize {
        self.runs.len()
    }

    fn call<R>(
        &mut self,
        function: &str,
        f: impl FnOnce(&skill::HospitalSkill, &mut Store<StoreState>) -> wasmtime::Result<R>,
    ) -> Result<R, CallError> {
        let Pre::Skill(pre) = &self.plugin.pre else {
            return Err(self.plugin.wrong_kind(PluginKind::Skill));
        };
        let result = call(
            &mut self.live,
            &self.plugin,
            &self.services,
            |store| pre.instantiate(store),
            function,
            f,
        );
        if self.live.is_none() {
            // The instance died: its runs died with it.
            self.runs.clear();
        }
        result
    }

    fn no_run(&self) -> CallError {
        CallError::NoRun {
            plugin: self.plugin.name.to_string(),
        }
    }

    /// Starts a run with the task's parameters (the `run` constructor).
    pub fn start(&mut self, params: &[Param]) -> Result<RunId, CallError> {
        let params = wit_params(params);
        let resource = self.call("run.constructor", |b, s| {
            b.adaptask_mission_skill_run()
                .run()
                .call_constructor(s, &params)
        })?;
        let id = RunId(self.next_run);
        self.next_run += 1;
        self.runs.insert(id, resource);
        Ok(id)
    }

    /// Ticks a run. A run that returns `success` or `failure` has ended.
    pub fn tick(&mut self, run: RunId) -> Result<Status, CallError> {
        let resource = *self.runs.get(&run).ok_or_else(|| self.no_run())?;
        let result = self
            .call("run.tick", |b, s| {
                b.adaptask_mission_skill_run().run().call_tick(s, resource)
            })
            .map(status);
        if !matches!(result, Ok(Status::Running)) {
            self.end(run);
        }
        if let Ok(Status::Failure(reason)) = &result {
            check_output(&self.plugin, "run.tick", reason)?;
        }
        result
    }

    /// Halts a run early and ends it.
    pub fn halt(&mut self, run: RunId) -> Result<(), CallError> {
        let resource = *self.runs.get(&run).ok_or_else(|| self.no_run())?;
        let result = self.call("run.halt", |b, s| {
            b.adaptask_mission_skill_run().run().call_halt(s, resource)
        });
        self.end(run);
        result
    }

    /// Drops a run's resource (the guest's destructor runs).
    fn end(&mut self, run: RunId) {
        let Some(resource) = self.runs.remove(&run) else {
            return;
        };
        let result = self.call("run.drop", |_, s| resource.resource_drop(s));
        if let Err(e) = result {
            tracing::warn!(plugin = %self.plugin.name, "dropping a skill run failed: {e}");
        }
    }
}
