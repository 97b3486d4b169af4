//! `--decide-early`: an adaptable task whose every alternative's trigger
//! reads only the clinical record is decided at synthesis time, before the
//! coalition is formed.
//!
//! [`classify`] says, from the mission folder alone, which adaptable tasks
//! could be decided that early: those whose alternatives' triggers list at
//! least one skill and only skills whose plugin is [`RECORD_PLUGIN`] (the
//! robot host's knowledge base, which holds the clinical records every robot
//! is sent). A trigger that lists perception, a query or no skill at all needs
//! the run.
//!
//! [`decide_early`] evaluates those tasks' triggers as the real trigger
//! components (a plugin-host [`Registry`] of the built-in catalog) against
//! the knowledge the robots would be sent, in the plan's selection order
//! (priority high to low, ties by name), every trigger evaluated (as with
//! `--explain`); the first that holds is chosen, else the default, else
//! none. [`withhold`] then drops every other alternative of the task from
//! the folder and makes the chosen one the task's default, so the plans
//! carry only it and say that the decision is taken: the robot at the
//! adaptable task still evaluates that single trigger (its answer is
//! logged) and runs the alternative whichever way it answers. When no
//! alternative applies, every alternative is withheld and the robot reports
//! "no applicable alternative" there, as it would have at run time.
//! Tasks that need run-time knowledge are left to the robots.
//!
//! At synthesis time there is no world to perceive: the triggers get an
//! empty one (no rooms, people or objects) and the robot id `coordinator`.

use std::collections::BTreeMap;
use std::sync::Arc;

use adaptask_mission::MissionFolder;
use adaptask_mission::model::TaskKind;
use adaptask_plugin_host::memory::{MemoryKnowledge, MemoryWorld, Snapshot};
use adaptask_plugin_host::{PluginHost, Registry, TriggerContext};
use adaptask_protocol::{TriggerAnswer, TriggerOutcome};
use adaptask_sim::World;
use serde::Serialize;

use crate::config::RunConfig;
use crate::error::RunError;
use crate::knowledge::clinical_records;
use crate::plugins::MissionPlugins;

/// The plugin of the skills that read the clinical record: the robot host's
/// own knowledge base (a documented built-in, [`adaptask_mission::BUILTIN_PLUGINS`]).
pub const RECORD_PLUGIN: &str = "builtin-knowledge";

/// The robot id the triggers see when they are evaluated at synthesis time.
pub const SYNTHESIS_ROBOT: &str = "coordinator";

/// What deciding one adaptable task needs.
#[derive(Debug, Clone, PartialEq, Eq, Serialize)]
pub struct TaskNeeds {
    /// The adaptable task.
    pub task: String,
    /// The role whose robot decides it at run time.
    pub role: String,
    /// True when every alternative's trigger reads only the clinical record
    /// (and the task has at least one alternative).
    pub record_only: bool,
    /// Why the task needs the run: each alternative whose trigger needs more
    /// than the record, with what it needs (`perceive_humans
    /// (builtin-perception)`); empty when `record_only`.
    pub run_time: BTreeMap<String, Vec<String>>,
}

impl TaskNeeds {
    /// What the triggers that need the run use, each once, sorted.
    pub fn run_time_needs(&self) -> Vec<&str> {
        let mut needs: Vec<&str> = self
            .run_time
            .values()
            .flatten()
            .map(String::as_str)
            .collect();
        needs.sort_unstable();
        needs.dedup();
        needs
    }
}

/// Whether `skills` (a trigger's `skills:` list) are at least one skill and
/// only skills whose plugin is [`RECORD_PLUGIN`]; otherwise the skills that
/// are not, each with its plugin (`unknown skill` when the folder has no
/// such skill).
pub fn record_only_skills(folder: &MissionFolder, skills: &[String]) -> Result<(), Vec<String>> {
    if skills.is_empty() {
        return Err(vec!["no skills listed".into()]);
    }
    let others: Vec<String> = skills
        .iter()
        .filter_map(|s| match folder.skills.get(s) {
            Some(skill) if skill.plugin == RECORD_PLUGIN => None,
            Some(skill) => Some(format!("{s} ({})", skill.plugin)),
            None => Some(format!("{s} (unknown skill)")),
        })
        .collect();
    if others.is_empty() {
        Ok(())
    } else {
        Err(others)
    }
}

/// The adaptable tasks of the mission's tree, in tree order, with their roles.
pub fn adaptable_tasks(folder: &MissionFolder) -> Vec<(String, String)> {
    let mut out = Vec::new();
    folder.mission.root.walk(&mut |task| {
        if let TaskKind::Adaptable { role } = &task.kind {
            out.push((task.name.clone(), role.clone()));
        }
    });
    out
}

/// What deciding each adaptable task of `folder` needs, in tree order.
pub fn classify(folder: &MissionFolder) -> Vec<TaskNeeds> {
    adaptable_tasks(folder)
        .into_iter()
        .map(|(task, role)| {
            let (order, _) = adaptask_mission::synthesis::selection(folder, &task);
            let mut run_time = BTreeMap::new();
            for name in &order {
                let Some(alt) = folder.alternative(name) else {
                    continue;
                };
                if let Err(needs) = record_only_skills(folder, &alt.trigger.skills) {
                    run_time.insert(name.clone(), needs);
                }
            }
            TaskNeeds {
                record_only: !order.is_empty() && run_time.is_empty(),
                task,
                role,
                run_time,
            }
        })
        .collect()
}

/// One adaptable task decided at synthesis time.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct EarlyChoice {
    /// The adaptable task.
    pub task: String,
    /// Every alternative's trigger answer, in selection order.
    pub answers: Vec<TriggerAnswer>,
    /// The alternative chosen (`None`: no trigger holds and there is no default).
    pub chosen: Option<String>,
    /// True when the chosen alternative is the default because no trigger held.
    pub by_default: bool,
    /// The alternatives withheld from the plans.
    pub withheld: Vec<String>,
}

/// What `--decide-early` decided for a mission.
#[derive(Debug, Clone, PartialEq, Default, Serialize)]
pub struct EarlyDecision {
    /// The record-only tasks, decided, in tree order.
    pub choices: Vec<EarlyChoice>,
    /// The tasks left to the robots (they need run-time knowledge), in tree order.
    pub left_to_robots: Vec<String>,
}

impl EarlyDecision {
    /// The alternative chosen for `task`, if it was decided early:
    /// `Some(None)` when no alternative applied.
    pub fn chosen(&self, task: &str) -> Option<Option<&str>> {
        self.choices
            .iter()
            .find(|c| c.task == task)
            .map(|c| c.chosen.as_deref())
    }
}

/// Decides every record-only adaptable task of `folder` (see the module
/// docs) with the trigger components of `plugins` (shipped and the
/// mission folder's), loaded through `host`, against `knowledge`. A trigger
/// that cannot be loaded or errs counts as not holding and is reported with
/// its error, as at run time.
pub fn decide_early(
    folder: &MissionFolder,
    plugins: &MissionPlugins,
    knowledge: &BTreeMap<String, String>,
    host: &Arc<PluginHost>,
) -> Result<EarlyDecision, RunError> {
    let catalog = plugins.catalog();
    let registry = Arc::new(Registry::new(host.clone()));
    let world = Arc::new(MemoryWorld::new(Snapshot::new(SYNTHESIS_ROBOT)));
    let services = world.services(Arc::new(MemoryKnowledge::with_facts(
        knowledge.iter().map(|(k, v)| (k.clone(), v.clone())),
    )));
    let mut loaded: BTreeMap<String, Result<(), String>> = BTreeMap::new();
    let mut decision = EarlyDecision::default();
    for needs in classify(folder) {
        if !needs.record_only {
            decision.left_to_robots.push(needs.task);
            continue;
        }
        let (order, default) = adaptask_mission::synthesis::selection(folder, &needs.task);
        let mut answers = Vec::with_capacity(order.len());
        for name in &order {
            let Some(alt) = folder.alternative(name) else {
                continue;
            };
            let plugin = &alt.trigger.plugin;
            let deployed = loaded
                .entry(plugin.clone())
                .or_insert_with(|| match catalog.get(plugin) {
                    Some((_, bytes)) => registry
                        .deploy(plugin, bytes)
                        .map(|_| ())
                        .map_err(|e| e.to_string()),
                    None => Err(format!("no built plugin `{plugin}`")),
                })
                .clone();
            let (outcome, reason) = match deployed {
                Err(error) => (TriggerOutcome::Error(error), String::new()),
                Ok(()) => {
                    let ctx = TriggerContext {
                        mission: folder.mission.name.clone(),
                        adaptable_task: needs.task.clone(),
                        alternative: name.clone(),
                        robot: SYNTHESIS_ROBOT.to_string(),
                        params: alt
                            .trigger
                            .params
                            .iter()
                            .map(|(k, v)| (k.clone(), v.clone()))
                            .collect(),
                    };
                    match registry.trigger(plugin, services.clone()).evaluate(&ctx) {
                        Ok(v) if v.holds => (TriggerOutcome::Holds, v.reason),
                        Ok(v) => (TriggerOutcome::DoesNotHold, v.reason),
                        Err(e) => (TriggerOutcome::Error(e.to_string()), String::new()),
                    }
                }
            };
            answers.push(TriggerAnswer {
                alternative: name.clone(),
                outcome,
                reason,
            });
        }
        let held = answers
            .iter()
            .find(|a| a.outcome == TriggerOutcome::Holds)
            .map(|a| a.alternative.clone());
        let by_default = held.is_none() && default.is_some();
        let chosen = held.or(default);
        let withheld = order
            .iter()
            .filter(|n| Some(*n) != chosen.as_ref())
            .cloned()
            .collect();
        decision.choices.push(EarlyChoice {
            task: needs.task,
            answers,
            chosen,
            by_default,
            withheld,
        });
    }
    Ok(decision)
}

/// Drops the alternatives `decision` withheld from `folder` and makes each
/// chosen alternative its task's default (the plan's way of saying the
/// decision is taken).
pub fn withhold(folder: &mut MissionFolder, decision: &EarlyDecision) {
    for choice in &decision.choices {
        folder
            .alternatives
            .retain(|a| !(a.refines == choice.task && choice.withheld.contains(&a.name)));
        for alt in &mut folder.alternatives {
            if alt.refines == choice.task {
                alt.default = choice.chosen.as_deref() == Some(alt.name.as_str());
            }
        }
    }
}

/// The decision as log lines: one per task (`decided early: health_check →
/// status_conversation (the default: no trigger held)`).
pub fn describe(decision: &EarlyDecision) -> Vec<String> {
    let mut lines = Vec::new();
    for c in &decision.choices {
        let why = match (&c.chosen, c.by_default) {
            (None, _) => "no trigger held and there is no default".to_string(),
            (Some(_), true) => "the default: no trigger held".to_string(),
            (Some(chosen), false) => c
                .answers
                .iter()
                .find(|a| &a.alternative == chosen)
                .map_or_else(String::new, |a| format!("its trigger holds: {}", a.reason)),
        };
        lines.push(format!(
            "decided early: {} → {} ({why}){}",
            c.task,
            c.chosen.as_deref().unwrap_or("no applicable alternative"),
            if c.withheld.is_empty() {
                String::new()
            } else {
                format!("; withheld: {}", c.withheld.join(", "))
            }
        ));
    }
    for task in &decision.left_to_robots {
        lines.push(format!(
            "left to the robots: {task} (its triggers need run-time knowledge)"
        ));
    }
    lines
}

/// With `config.decide_early`: decides `folder`'s record-only tasks against
/// the clinical records of `world` and withholds the other alternatives;
/// otherwise `folder` unchanged and no decision.
pub(crate) fn apply(
    config: &RunConfig,
    mut folder: MissionFolder,
    plugins: &MissionPlugins,
    world: &World,
    host: &Arc<PluginHost>,
) -> Result<(MissionFolder, Option<EarlyDecision>), RunError> {
    if !config.decide_early {
        return Ok((folder, None));
    }
    let decision = decide_early(&folder, plugins, &clinical_records(world), host)?;
    for line in describe(&decision) {
        tracing::info!("{line}");
    }
    withhold(&mut folder, &decision);
    Ok((folder, Some(decision)))
}
