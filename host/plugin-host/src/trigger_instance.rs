//! [`TriggerInstance`]: a trigger plugin instance and the contexts it is
//! prepared for. A robot prepares the triggers of its plans when it receives
//! them ([`TriggerInstance::prepare`]), so the decision itself only evaluates:
//! a `bound-trigger` component is bound to each context once (the `binding`
//! resource's constructor), a `trigger` component has each context converted
//! once and is passed it on every `evaluate(ctx)`.

use std::sync::Arc;

use wasmtime::Store;
use wasmtime::component::ResourceAny;

use crate::bindings::{bound_trigger, trigger, wit};
use crate::error::CallError;
use crate::instance::{Live, call, check_output, wit_params};
use crate::plugin::{Plugin, Pre};
use crate::services::{Services, TriggerContext, Verdict};
use crate::state::StoreState;
use crate::world::PluginKind;

/// Most contexts an instance keeps prepared; preparing one more drops the
/// one prepared first (a robot's plans name a handful per plugin).
pub const MAX_PREPARED: usize = 32;

/// The bindings of a trigger instance, by its world.
enum TriggerBindings {
    /// `trigger`: `evaluate(ctx)`.
    Evaluate(trigger::HospitalTrigger),
    /// `bound-trigger`: `binding(ctx)`, then `binding.evaluate()`.
    Bound(bound_trigger::HospitalBoundTrigger),
}

/// How a prepared context is evaluated.
enum Call {
    /// Passed to `evaluate`, converted once.
    Context(wit::Context),
    /// The binding made for it, owned by the live instance's store.
    Binding(ResourceAny),
}

/// One context an instance is prepared for.
struct Prepared {
    ctx: TriggerContext,
    call: Call,
}

/// A trigger plugin instance bound to one robot's services.
pub struct TriggerInstance {
    plugin: Arc<Plugin>,
    services: Services,
    live: Option<Live<TriggerBindings>>,
    /// The contexts prepared, in the order they were prepared.
    prepared: Vec<Prepared>,
}

impl std::fmt::Debug for TriggerInstance {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("TriggerInstance")
            .field("plugin", &self.plugin)
            .field("ready", &self.live.is_some())
            .field("prepared", &self.prepared.len())
            .finish()
    }
}

/// A fresh instance of a trigger plugin, of its world.
fn instantiate(
    plugin: &Plugin,
    store: &mut Store<StoreState>,
) -> wasmtime::Result<TriggerBindings> {
    match &plugin.pre {
        Pre::Trigger(pre) => pre.instantiate(store).map(TriggerBindings::Evaluate),
        Pre::BoundTrigger(pre) => pre.instantiate(store).map(TriggerBindings::Bound),
        Pre::Skill(_) => Err(wasmtime::format_err!("a skill is no trigger")),
    }
}

fn wit_context(ctx: &TriggerContext) -> wit::Context {
    wit::Context {
        mission: ctx.mission.clone(),
        adaptable_task: ctx.adaptable_task.clone(),
        alternative: ctx.alternative.clone(),
        robot: ctx.robot.clone(),
        params: wit_params(&ctx.params),
    }
}

impl TriggerInstance {
    pub(crate) fn new(plugin: Arc<Plugin>, services: Services) -> Result<Self, CallError> {
        if plugin.kind != PluginKind::Trigger {
            return Err(plugin.wrong_kind(PluginKind::Trigger));
        }
        let mut instance = Self {
            plugin,
            services,
            live: None,
            prepared: Vec::new(),
        };
        instance.call("instantiate", |_, _| Ok(()))?;
        Ok(instance)
    }

    /// The plugin version this instance runs.
    pub fn plugin(&self) -> &Arc<Plugin> {
        &self.plugin
    }

    /// How many contexts the instance is prepared for.
    pub fn prepared(&self) -> usize {
        self.prepared.len()
    }

    /// Runs `f` on the live instance (instantiating it if need be). When the
    /// instance dies, the bindings its store held die with it.
    fn call<R>(
        &mut self,
        function: &str,
        f: impl FnOnce(&TriggerBindings, &mut Store<StoreState>) -> wasmtime::Result<R>,
    ) -> Result<R, CallError> {
        let plugin = &self.plugin;
        let result = call(
            &mut self.live,
            plugin,
            &self.services,
            |store| instantiate(plugin, store),
            function,
            f,
        );
        self.forget_bindings_if_dead();
        result
    }

    /// After a failed call the instance is gone, and the bindings its store
    /// held with it; converted contexts stay valid for the next instance.
    fn forget_bindings_if_dead(&mut self) {
        if self.live.is_none() {
            self.prepared.retain(|p| matches!(p.call, Call::Context(_)));
        }
    }

    /// Prepares the instance for evaluations in `ctx` (instantiating it if
    /// need be): binds a `bound-trigger` to it, converts it for a `trigger`.
    /// Preparing a context already prepared does nothing; [`Self::evaluate`]
    /// prepares a context it was not prepared for itself.
    pub fn prepare(&mut self, ctx: &TriggerContext) -> Result<(), CallError> {
        self.position(ctx).map(|_| ())
    }

    /// The index in `prepared` of `ctx`, prepared now if it was not.
    fn position(&mut self, ctx: &TriggerContext) -> Result<usize, CallError> {
        if let Some(i) = self.prepared.iter().position(|p| p.ctx == *ctx) {
            return Ok(i);
        }
        let converted = wit_context(ctx);
        let call = match self.call("binding.constructor", |b, s| match b {
            TriggerBindings::Evaluate(_) => Ok(None),
            TriggerBindings::Bound(b) => b
                .adaptask_mission_trigger_binding()
                .binding()
                .call_constructor(s, &converted)
                .map(Some),
        })? {
            Some(binding) => Call::Binding(binding),
            None => Call::Context(converted),
        };
        if self.prepared.len() >= MAX_PREPARED {
            let oldest = self.prepared.remove(0);
            if let (Call::Binding(binding), Some(live)) = (oldest.call, &mut self.live) {
                // The guest frees the binding; a failure here leaves only
                // memory behind in an instance that is still sound.
                let _ = binding.resource_drop(&mut live.store);
            }
        }
        self.prepared.push(Prepared {
            ctx: ctx.clone(),
            call,
        });
        Ok(self.prepared.len() - 1)
    }

    /// Evaluates the trigger in `ctx`: its verdict (holds, reason), or
    /// [`CallError::TriggerFailed`] with the trigger's reason when it cannot
    /// decide. A context the instance was prepared for costs only the call.
    pub fn evaluate(&mut self, ctx: &TriggerContext) -> Result<Verdict, CallError> {
        let index = self.position(ctx)?;
        let Self {
            plugin,
            services,
            live,
            prepared,
        } = self;
        let prepared = &prepared[index].call;
        let function = match prepared {
            Call::Context(_) => "evaluate",
            Call::Binding(_) => "binding.evaluate",
        };
        // `position` made sure the store that owns a binding is live.
        let outcome = call(
            live,
            plugin,
            services,
            |store| instantiate(plugin, store),
            function,
            |b, s| match (b, prepared) {
                (TriggerBindings::Evaluate(b), Call::Context(converted)) => {
                    b.call_evaluate(s, converted)
                }
                (TriggerBindings::Bound(b), Call::Binding(binding)) => b
                    .adaptask_mission_trigger_binding()
                    .binding()
                    .call_evaluate(s, *binding),
                _ => wasmtime::bail!("the prepared context does not fit the instance's world"),
            },
        );
        self.forget_bindings_if_dead();
        let plugin = &self.plugin;
        match outcome? {
            Ok(verdict) => {
                check_output(plugin, function, &verdict.reason)?;
                Ok(Verdict {
                    holds: verdict.holds,
                    reason: verdict.reason,
                })
            }
            Err(reason) => {
                check_output(plugin, function, &reason)?;
                Err(CallError::TriggerFailed {
                    plugin: plugin.name.to_string(),
                    reason,
                })
            }
        }
    }
}
