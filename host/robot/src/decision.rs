//! Trigger evaluation at an adaptable task: every alternative's trigger in
//! the selection order the plan step gives, stopping at the first that holds
//! (or evaluating all with `explain`), then the default.
//!
//! The robot keeps one registry handle per trigger plugin ([`Triggers`]) for
//! the whole mission. When it reaches an adaptable task it prepares the
//! triggers of the task's alternatives (instantiates them and binds each to
//! its context) while it waits for the coordinator's go-ahead, so the
//! decision itself only evaluates.

use std::collections::BTreeMap;
use std::sync::Arc;

use adaptask_plugin_host::{Registry, RegistryTrigger, Services, TriggerContext};
use adaptask_protocol::{TriggerAnswer, TriggerOutcome, TriggerRef};

/// The result of deciding an adaptable task.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Decision {
    /// Every alternative's answer, in selection order.
    pub(crate) answers: Vec<TriggerAnswer>,
    /// The alternative chosen; `None`: no trigger holds and there is no default.
    pub(crate) chosen: Option<String>,
}

/// Where a decision is taken: the mission, the adaptable task, the robot.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Where<'a> {
    /// The mission's name.
    pub(crate) mission: &'a str,
    /// The adaptable task.
    pub(crate) task: &'a str,
    /// The deciding robot.
    pub(crate) robot: &'a str,
}

/// The robot's trigger handles, one per plugin, kept across decisions.
#[derive(Debug)]
pub(crate) struct Triggers {
    registry: Arc<Registry>,
    services: Services,
    handles: BTreeMap<String, RegistryTrigger>,
}

impl Triggers {
    /// No handles yet; they will call plugins of `registry` with `services`.
    pub(crate) fn new(registry: Arc<Registry>, services: Services) -> Self {
        Self {
            registry,
            services,
            handles: BTreeMap::new(),
        }
    }

    /// Drops every handle (a new mission).
    pub(crate) fn clear(&mut self) {
        self.handles.clear();
    }

    fn handle(&mut self, plugin: &str) -> &mut RegistryTrigger {
        let Self {
            registry,
            services,
            handles,
        } = self;
        handles
            .entry(plugin.to_string())
            .or_insert_with(|| registry.trigger(plugin, services.clone()))
    }

    /// Prepares the triggers of the alternatives in `order` at `at` for the
    /// decision to come. A trigger that cannot be prepared now (its plugin
    /// has not arrived, it traps) is left to the decision, which reports why.
    pub(crate) fn prepare(
        &mut self,
        at: &Where<'_>,
        triggers: &BTreeMap<String, TriggerRef>,
        order: &[String],
    ) {
        for alternative in order {
            if let Some(trigger) = triggers.get(alternative) {
                let ctx = context(at, alternative, trigger);
                if let Err(error) = self.handle(&trigger.plugin).prepare(&ctx) {
                    tracing::debug!(alternative = %alternative, "trigger not prepared yet: {error}");
                }
            }
        }
    }

    /// Evaluates the triggers of `order` (then `default`); each answer
    /// carries the trigger's reason. A trigger that errs, traps or runs out
    /// of fuel counts as not holding and is reported with its error; so is
    /// an alternative whose trigger the robot was not sent.
    pub(crate) fn decide(
        &mut self,
        at: &Where<'_>,
        triggers: &BTreeMap<String, TriggerRef>,
        order: &[String],
        default: Option<&str>,
        explain: bool,
    ) -> Decision {
        let mut answers = Vec::with_capacity(order.len());
        let mut chosen: Option<String> = None;
        for alternative in order {
            let (outcome, reason) = if chosen.is_some() && !explain {
                (TriggerOutcome::NotEvaluated, String::new())
            } else {
                match triggers.get(alternative) {
                    Some(trigger) => self
                        .handle(&trigger.plugin)
                        .evaluate(&context(at, alternative, trigger))
                        .map_or_else(
                            |error| (TriggerOutcome::Error(error.to_string()), String::new()),
                            |verdict| {
                                let outcome = if verdict.holds {
                                    TriggerOutcome::Holds
                                } else {
                                    TriggerOutcome::DoesNotHold
                                };
                                (outcome, verdict.reason)
                            },
                        ),
                    None => (
                        TriggerOutcome::Error("this robot was not sent the trigger".into()),
                        String::new(),
                    ),
                }
            };
            if outcome == TriggerOutcome::Holds && chosen.is_none() {
                chosen = Some(alternative.clone());
            }
            answers.push(TriggerAnswer {
                alternative: alternative.clone(),
                outcome,
                reason,
            });
        }
        Decision {
            answers,
            chosen: chosen.or_else(|| default.map(str::to_string)),
        }
    }
}

/// The context of `alternative`'s trigger at `at`.
fn context(at: &Where<'_>, alternative: &str, trigger: &TriggerRef) -> TriggerContext {
    TriggerContext {
        mission: at.mission.to_string(),
        adaptable_task: at.task.to_string(),
        alternative: alternative.to_string(),
        robot: at.robot.to_string(),
        params: trigger
            .params
            .iter()
            .map(|(k, v)| (k.clone(), v.clone()))
            .collect(),
    }
}
