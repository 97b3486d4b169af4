//! Trigger evaluation at an adaptable task: every alternative's trigger in
//! the selection order the plan step gives, stopping at the first that holds
//! (or evaluating all with `explain`), then the default.

use std::collections::BTreeMap;
use std::sync::Arc;

use adaptask_plugin_host::{Registry, Services, TriggerContext};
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

/// Evaluates the triggers of `order` (then `default`) with `services`; each
/// answer carries the trigger's reason.
/// A trigger that errs, traps or runs out of fuel counts as not holding and
/// is reported with its error; so is an alternative whose trigger the robot
/// was not sent.
pub(crate) fn decide(
    registry: &Arc<Registry>,
    services: &Services,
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
            evaluate(
                registry,
                services,
                at,
                alternative,
                triggers.get(alternative),
            )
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

fn evaluate(
    registry: &Arc<Registry>,
    services: &Services,
    at: &Where<'_>,
    alternative: &str,
    trigger: Option<&TriggerRef>,
) -> (TriggerOutcome, String) {
    let Some(trigger) = trigger else {
        return (
            TriggerOutcome::Error("this robot was not sent the trigger".into()),
            String::new(),
        );
    };
    let ctx = TriggerContext {
        mission: at.mission.to_string(),
        adaptable_task: at.task.to_string(),
        alternative: alternative.to_string(),
        robot: at.robot.to_string(),
        params: trigger
            .params
            .iter()
            .map(|(k, v)| (k.clone(), v.clone()))
            .collect(),
    };
    let mut handle = registry.trigger(&trigger.plugin, services.clone());
    match handle.evaluate(&ctx) {
        Ok(verdict) if verdict.holds => (TriggerOutcome::Holds, verdict.reason),
        Ok(verdict) => (TriggerOutcome::DoesNotHold, verdict.reason),
        Err(error) => (TriggerOutcome::Error(error.to_string()), String::new()),
    }
}
