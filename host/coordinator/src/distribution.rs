//! What each robot is sent: its assignment, or the plan update after a
//! deploy or retract — built from the running mission and the catalog,
//! before anything is sent (a missing plugin refuses the whole change).
//!
//! Which plugins a robot needs: the plugin of every skill of its plans
//! (`skills.yaml`), world skill, and the trigger plugin of every alternative
//! of the adaptable tasks in its main plan, world trigger. The `skills:` of a
//! trigger are capabilities of the robot, not components.

use std::collections::{BTreeMap, BTreeSet};

use adaptask_mission::model::TaskKind;
use adaptask_mission::{MissionFolder, PlanUpdate, RobotPlans, RunningMission, Step, StepKind};
use adaptask_protocol::{
    Assignment, CoordinatorToRobot, PlanRevision, PluginRef, PluginWorld, TriggerRef,
};

use crate::catalog::PluginCatalog;

/// A plugin a robot needs is not in the catalog.
#[derive(Debug, Clone, PartialEq, Eq)]
pub(crate) struct MissingPlugin {
    /// The plugin.
    pub plugin: String,
    /// The robot that needs it.
    pub robot: String,
}

/// What a robot's plans need: skill → plugin, alternative → trigger, plugin refs.
#[derive(Debug, Clone, Default, PartialEq)]
pub(crate) struct Needs {
    pub skills: BTreeMap<String, String>,
    pub triggers: BTreeMap<String, TriggerRef>,
    pub plugins: Vec<PluginRef>,
}

/// A message for one robot, still without its plan revision.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Outgoing {
    pub robot: String,
    pub body: Body,
    /// The plugins the robot needs once it holds this.
    pub plugins: Vec<PluginRef>,
}

/// The two kinds of plan messages.
#[derive(Debug, Clone, PartialEq)]
pub(crate) enum Body {
    /// A whole assignment (first assignment, or a recruit).
    Assign(Box<Assignment>),
    /// What changed.
    Update(Box<UpdateBody>),
}

/// The fields of [`CoordinatorToRobot::PlanUpdate`] but the revision.
#[derive(Debug, Clone, Default, PartialEq)]
pub(crate) struct UpdateBody {
    pub alternatives: BTreeMap<String, Option<Vec<Step>>>,
    pub main: Option<Vec<Step>>,
    pub selections: BTreeMap<String, (Vec<String>, Option<String>)>,
    pub triggers: BTreeMap<String, Option<TriggerRef>>,
    pub skills: BTreeMap<String, String>,
    pub plugins: Vec<PluginRef>,
    pub coalition: BTreeMap<String, String>,
}

impl Outgoing {
    /// The message, at plan revision `revision`.
    pub(crate) fn message(self, revision: PlanRevision) -> CoordinatorToRobot {
        match self.body {
            Body::Assign(mut assignment) => {
                assignment.revision = revision;
                CoordinatorToRobot::Assign(*assignment)
            }
            Body::Update(update) => {
                let u = *update;
                CoordinatorToRobot::PlanUpdate {
                    revision,
                    alternatives: u.alternatives,
                    main: u.main,
                    selections: u.selections,
                    triggers: u.triggers,
                    skills: u.skills,
                    plugins: u.plugins,
                    coalition: u.coalition,
                }
            }
        }
    }

    /// A short account of what the message carries, for the report and the log.
    pub(crate) fn summary(&self) -> Vec<String> {
        match &self.body {
            Body::Assign(a) => vec![format!(
                "assignment as {} ({}, {})",
                a.role,
                count(a.main.len(), "main step", "main steps"),
                count(
                    a.alternatives.len(),
                    "alternative plan",
                    "alternative plans"
                )
            )],
            Body::Update(u) => {
                let mut parts = Vec::new();
                for (alt, steps) in &u.alternatives {
                    parts.push(match steps {
                        Some(_) => format!("plan of {alt}"),
                        None => format!("plan of {alt} removed"),
                    });
                }
                if u.main.is_some() {
                    parts.push("main plan".to_string());
                }
                for task in u.selections.keys() {
                    parts.push(format!("selection of {task}"));
                }
                for (alt, trigger) in &u.triggers {
                    parts.push(match trigger {
                        Some(t) => format!("trigger of {alt} ({})", t.plugin),
                        None => format!("trigger of {alt} removed"),
                    });
                }
                if parts.is_empty() {
                    parts.push("plugins".to_string());
                }
                parts
            }
        }
    }
}

/// `1 thing`, `2 things`.
fn count(n: usize, one: &str, many: &str) -> String {
    format!("{n} {}", if n == 1 { one } else { many })
}

/// The role of adaptable task `task` of the mission.
pub(crate) fn adaptable_role<'a>(folder: &'a MissionFolder, task: &str) -> Option<&'a str> {
    let mut role = None;
    folder.mission.root.walk(&mut |t| {
        if let TaskKind::Adaptable { role: r } = &t.kind
            && t.name == task
        {
            role = Some(r.as_str());
        }
    });
    role
}

/// The robot deciding adaptable task `task`.
pub(crate) fn adaptable_robot<'a>(running: &'a RunningMission, task: &str) -> Option<&'a str> {
    adaptable_role(running.folder(), task).and_then(|role| running.coalition().robot_of(role))
}

/// Skill → plugin for the task steps among `steps`.
fn skills_of<'a>(
    steps: impl IntoIterator<Item = &'a Step>,
    folder: &MissionFolder,
) -> BTreeMap<String, String> {
    steps
        .into_iter()
        .filter(|s| s.kind == StepKind::Task)
        .filter_map(|s| s.skill.as_ref())
        .filter_map(|skill| {
            folder
                .skills
                .get(skill)
                .map(|d| (skill.clone(), d.plugin.clone()))
        })
        .collect()
}

/// Alternative → trigger, for the adaptable steps of `main`.
fn triggers_of(main: &[Step], folder: &MissionFolder) -> BTreeMap<String, TriggerRef> {
    let mut triggers = BTreeMap::new();
    for step in main.iter().filter(|s| s.kind == StepKind::Adaptable) {
        for name in step.alternatives.iter().chain(step.default.iter()) {
            if let Some(alt) = folder.alternative(name) {
                triggers.insert(name.clone(), trigger_ref(alt));
            }
        }
    }
    triggers
}

/// The trigger of an alternative, as robots get it.
pub(crate) fn trigger_ref(alt: &adaptask_mission::model::Alternative) -> TriggerRef {
    TriggerRef {
        plugin: alt.trigger.plugin.clone(),
        params: alt.trigger.params.clone(),
    }
}

/// What `plans` need, with the newest catalog version of each plugin.
pub(crate) fn needs(
    folder: &MissionFolder,
    plans: &RobotPlans,
    catalog: &PluginCatalog,
) -> Result<Needs, MissingPlugin> {
    let skills = skills_of(
        plans
            .main
            .iter()
            .chain(plans.alternatives.values().flatten()),
        folder,
    );
    let triggers = triggers_of(&plans.main, folder);
    let mut wanted: BTreeSet<(&str, PluginWorld)> = BTreeSet::new();
    wanted.extend(skills.values().map(|p| (p.as_str(), PluginWorld::Skill)));
    wanted.extend(
        triggers
            .values()
            .map(|t| (t.plugin.as_str(), PluginWorld::Trigger)),
    );
    let mut plugins = Vec::with_capacity(wanted.len());
    for (name, world) in wanted {
        let entry = catalog.latest(name).ok_or_else(|| MissingPlugin {
            plugin: name.to_string(),
            robot: plans.robot.clone(),
        })?;
        plugins.push(PluginRef {
            name: entry.name.clone(),
            version: entry.version,
            sha256: entry.sha256.clone(),
            world,
        });
    }
    Ok(Needs {
        skills,
        triggers,
        plugins,
    })
}

/// The full assignment of one coalition robot (revision still 0).
pub(crate) fn assignment(
    running: &RunningMission,
    plans: &RobotPlans,
    catalog: &PluginCatalog,
    knowledge: &BTreeMap<String, String>,
) -> Result<Outgoing, MissingPlugin> {
    let needs = needs(running.folder(), plans, catalog)?;
    let folder = running.folder();
    let energy_per_s = folder
        .robot(&plans.robot)
        .into_iter()
        .flat_map(|robot| &robot.skills)
        .filter_map(|skill| Some((skill.clone(), folder.skills.get(skill)?.energy_per_s)))
        .collect();
    Ok(Outgoing {
        robot: plans.robot.clone(),
        plugins: needs.plugins.clone(),
        body: Body::Assign(Box::new(Assignment {
            mission: running.folder().mission.name.clone(),
            revision: 0,
            role: plans.role.clone(),
            main: plans.main.clone(),
            alternatives: plans.alternatives.clone(),
            coalition: running.plans().coalition.clone(),
            skills: needs.skills,
            triggers: needs.triggers,
            plugins: needs.plugins,
            knowledge: knowledge.clone(),
            map: running.folder().map.clone(),
            resume: None,
            energy_per_s,
            min_battery_pct: folder.mission.limits.min_battery_pct,
        })),
    })
}

/// A change of one alternative's trigger, for the adaptable task's robot.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct TriggerChange {
    /// The alternative.
    pub alternative: String,
    /// The adaptable task it refines.
    pub task: String,
    /// Its new trigger; `None` when it was retracted.
    pub trigger: Option<TriggerRef>,
}

/// The messages a change of the running mission sends: an assignment to
/// each recruit, a plan update to every other robot the change involves
/// (a changed plan, selection or trigger, or a new plugin version it uses).
/// Trigger changes go to the robot of the adaptable task, in order (a later
/// change of the same alternative wins).
/// `sent` gives the plugins a robot was last told about.
pub(crate) fn plan_updates(
    next: &RunningMission,
    update: &PlanUpdate,
    triggers: &[TriggerChange],
    catalog: &PluginCatalog,
    knowledge: &BTreeMap<String, String>,
    sent: &dyn Fn(&str) -> Vec<PluginRef>,
) -> Result<Vec<Outgoing>, MissingPlugin> {
    let recruits: BTreeSet<&str> = update
        .recruited
        .iter()
        .map(|(_, a)| a.robot.as_str())
        .collect();
    let mut out = Vec::new();
    for plans in &next.plans().robots {
        if recruits.contains(plans.robot.as_str()) {
            out.push(assignment(next, plans, catalog, knowledge)?);
            continue;
        }
        let mut body = UpdateBody::default();
        for change in update.changes.iter().filter(|c| c.robot == plans.robot) {
            match &change.alternative {
                Some(alt) => {
                    body.alternatives.insert(alt.clone(), change.steps.clone());
                }
                None => body.main.clone_from(&change.steps),
            }
        }
        for selection in update.selections.iter().filter(|s| s.robot == plans.robot) {
            body.selections.insert(
                selection.task.clone(),
                (selection.alternatives.clone(), selection.default.clone()),
            );
        }
        for change in triggers {
            if adaptable_robot(next, &change.task) == Some(plans.robot.as_str()) {
                body.triggers
                    .insert(change.alternative.clone(), change.trigger.clone());
            }
        }
        let needs = needs(next.folder(), plans, catalog)?;
        let plugins_changed = needs.plugins != sent(&plans.robot);
        if body == UpdateBody::default() && !plugins_changed {
            continue;
        }
        body.skills = skills_of(
            body.alternatives
                .values()
                .flatten()
                .flatten()
                .chain(body.main.iter().flatten()),
            next.folder(),
        );
        body.plugins = needs.plugins.clone();
        body.coalition = next.plans().coalition.clone();
        out.push(Outgoing {
            robot: plans.robot.clone(),
            plugins: needs.plugins,
            body: Body::Update(Box::new(body)),
        });
    }
    Ok(out)
}

/// A plan update that carries all of one coalition robot's plans as they
/// stand (main plan, every alternative's plan, every selection, trigger,
/// skill, plugin and the coalition), and removes the alternatives in
/// `retracted` that are gone: for a robot that missed an update, whatever
/// it holds. The robot keeps the steps it has taken.
pub(crate) fn refresh(
    running: &RunningMission,
    plans: &RobotPlans,
    catalog: &PluginCatalog,
    retracted: &BTreeSet<String>,
) -> Result<Outgoing, MissingPlugin> {
    let needs = needs(running.folder(), plans, catalog)?;
    let mut alternatives: BTreeMap<String, Option<Vec<Step>>> = plans
        .alternatives
        .iter()
        .map(|(name, steps)| (name.clone(), Some(steps.clone())))
        .collect();
    let mut triggers: BTreeMap<String, Option<TriggerRef>> = needs
        .triggers
        .into_iter()
        .map(|(name, trigger)| (name, Some(trigger)))
        .collect();
    for gone in retracted {
        alternatives.entry(gone.clone()).or_insert(None);
        triggers.entry(gone.clone()).or_insert(None);
    }
    let selections = plans
        .alternatives
        .values()
        .chain(std::iter::once(&plans.main))
        .flatten()
        .filter(|step| step.kind == StepKind::Adaptable)
        .map(|step| {
            (
                step.name.clone(),
                (step.alternatives.clone(), step.default.clone()),
            )
        })
        .collect();
    Ok(Outgoing {
        robot: plans.robot.clone(),
        plugins: needs.plugins.clone(),
        body: Body::Update(Box::new(UpdateBody {
            alternatives,
            main: Some(plans.main.clone()),
            selections,
            triggers,
            skills: needs.skills,
            plugins: needs.plugins,
            coalition: running.plans().coalition.clone(),
        })),
    })
}
