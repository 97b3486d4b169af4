//! Incremental synthesis for a running mission: add, update or remove an
//! alternative and get back only the plans that change — never a full
//! re-synthesis.
//!
//! A change touches: the local adaptation plans of the robots whose roles
//! take part in the alternative (and the adaptable task's robot, whose plan
//! ends with the join), the selection order carried by the `adaptable` step,
//! and — when the alternative brings a managed role the coalition lacks — a
//! newly recruited robot, whose main plan is one `adaptation-wait` per
//! undecided adaptable task. Robots already in the coalition keep their roles;
//! recruited robots stay after their alternative is removed.
//!
//! An adaptable task is *decided* once its robot has chosen an alternative
//! (the coordinator calls [`RunningMission::mark_decided`]); changing the
//! alternatives of a decided task is refused and nothing changes.

use std::collections::{BTreeMap, BTreeSet, HashMap};

use crate::coalition::{Assignment, Coalition, RoleFailure, demands, leaves_by_role, recruit_for};
use crate::error::LoadErrors;
use crate::estimate::{Demand, Estimator, Unfit};
use crate::model::{Alternative, MissionFolder, TaskKind};
use crate::plan::{Plans, RobotPlans, Step, StepKind};
use crate::synthesis::{alternative_plans, selection, synthesize};
use crate::validate::{role_next_moves_after_adaptables, role_places_before};

/// Why a change to a running mission's alternatives was refused (nothing changed).
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum IncrementalError {
    /// The adaptable task has already been decided.
    #[error(
        "alternative `{alternative}` refines `{task}`, which has already been decided; a change now could only be half-applied, so it was refused (deploy it before the robot reaches `{task}`)"
    )]
    AlreadyDecided {
        /// The alternative.
        alternative: String,
        /// The decided adaptable task.
        task: String,
    },
    /// `add` of a name that exists.
    #[error("alternative `{0}` already exists; update it instead of adding it")]
    Exists(String),
    /// `update` / `remove` of a name that does not exist.
    #[error("no alternative `{0}` in the running mission; add it instead")]
    Unknown(String),
    /// The name given is not an adaptable task of the mission.
    #[error("`{0}` is not an adaptable task of the mission")]
    NotAdaptable(String),
    /// The alternative is invalid for this mission.
    #[error("{0}")]
    Invalid(LoadErrors),
    /// The adaptable task already has another default alternative.
    #[error(
        "alternative `{alternative}` is a default, but `{existing}` already is the default of `{task}`; keep one"
    )]
    TwoDefaults {
        /// The alternative.
        alternative: String,
        /// The current default.
        existing: String,
        /// The adaptable task.
        task: String,
    },
    /// A robot already in the coalition would no longer fit its role with
    /// the alternative (skills, time bound, battery, route).
    #[error(
        "robot `{robot}` plays `{role}` and keeps it, but with alternative `{alternative}` it {reason}; change the alternative's tasks for that role"
    )]
    RobotUnfit {
        /// The alternative.
        alternative: String,
        /// The role.
        role: String,
        /// Its robot.
        robot: String,
        /// Why it no longer fits.
        reason: Unfit,
    },
    /// No free robot can play a role the alternative brings.
    #[error("alternative `{alternative}` needs a robot: {failure}")]
    NoRobot {
        /// The alternative.
        alternative: String,
        /// Why each robot does not fit.
        failure: RoleFailure,
    },
}

/// Which plan of a robot changed.
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct PlanChange {
    /// The robot.
    pub robot: String,
    /// Its role.
    pub role: String,
    /// `None` = the main plan, otherwise the alternative's local plan.
    pub alternative: Option<String>,
    /// The new plan; `None` when it was removed.
    pub steps: Option<Vec<Step>>,
}

/// The new selection order of an adaptable task (carried by its `adaptable` step).
#[derive(Debug, Clone, PartialEq, serde::Serialize)]
pub struct SelectionChange {
    /// The adaptable task.
    pub task: String,
    /// The robot that evaluates its triggers.
    pub robot: String,
    /// Alternatives in selection order.
    pub alternatives: Vec<String>,
    /// The default alternative.
    pub default: Option<String>,
}

/// What an incremental change produced: only what changed.
#[derive(Debug, Clone, Default, PartialEq, serde::Serialize)]
pub struct PlanUpdate {
    /// Robots newly brought into the coalition, by role.
    pub recruited: Vec<(String, Assignment)>,
    /// Every plan that changed.
    pub changes: Vec<PlanChange>,
    /// Selection orders that changed.
    pub selections: Vec<SelectionChange>,
}

/// Logs the outcome of a change (inside its span).
fn logged(result: Result<PlanUpdate, IncrementalError>) -> Result<PlanUpdate, IncrementalError> {
    match &result {
        Ok(update) => tracing::debug!(
            recruited = update.recruited.len(),
            changes = update.changes.len(),
            selections = update.selections.len(),
            "alternatives changed"
        ),
        Err(err) => tracing::debug!(reason = %err, "change refused"),
    }
    result
}

/// A synthesized mission that is running and can take new alternatives.
#[derive(Debug, Clone)]
pub struct RunningMission {
    pub(crate) folder: MissionFolder,
    pub(crate) coalition: Coalition,
    pub(crate) plans: Plans,
    pub(crate) decided: BTreeSet<String>,
    /// Adaptable task → its role, and the adaptable tasks in depth-first order.
    pub(crate) adaptable_role: HashMap<String, String>,
    pub(crate) adaptable_order: Vec<String>,
    /// Adaptable task → position of its `adaptable` step in its robot's main plan.
    pub(crate) adaptable_step: HashMap<String, usize>,
    /// What each managed role needs, per alternative (for re-estimating on change).
    pub(crate) demands: BTreeMap<String, Demand>,
    /// Adaptable task → role → the role's first navigation task after it in
    /// the main tree (the main tree never changes while the mission runs).
    pub(crate) next_moves: HashMap<String, HashMap<String, crate::model::Task>>,
}

impl RunningMission {
    /// Synthesizes the plans of `folder` for `coalition` and starts tracking them.
    pub fn new(folder: MissionFolder, coalition: Coalition) -> Self {
        let _span =
            tracing::info_span!("running_mission", mission = %folder.mission.name).entered();
        let plans = synthesize(&folder, &coalition);
        let mut adaptable_role = HashMap::new();
        let mut adaptable_order = Vec::new();
        folder.mission.root.walk(&mut |t| {
            if let TaskKind::Adaptable { role } = &t.kind {
                adaptable_role.insert(t.name.clone(), role.clone());
                adaptable_order.push(t.name.clone());
            }
        });
        let mut adaptable_step = HashMap::new();
        for robot in &plans.robots {
            for (i, step) in robot.main.iter().enumerate() {
                if step.kind == StepKind::Adaptable {
                    adaptable_step.insert(step.name.clone(), i);
                }
            }
        }
        let demands = demands(&folder, &mut Estimator::new(&folder));
        let next_moves = role_next_moves_after_adaptables(&folder)
            .into_iter()
            .map(|(task, roles)| {
                let roles = roles
                    .into_iter()
                    .map(|(role, next)| (role, next.clone()))
                    .collect();
                (task, roles)
            })
            .collect();
        RunningMission {
            demands,
            next_moves,
            folder,
            coalition,
            plans,
            decided: BTreeSet::new(),
            adaptable_role,
            adaptable_order,
            adaptable_step,
        }
    }

    /// The current plans.
    pub fn plans(&self) -> &Plans {
        &self.plans
    }

    /// The current coalition.
    pub fn coalition(&self) -> &Coalition {
        &self.coalition
    }

    /// The mission folder, with the alternatives deployed so far.
    pub fn folder(&self) -> &MissionFolder {
        &self.folder
    }

    /// Records that adaptable task `task` has been decided: its alternatives
    /// can no longer change.
    pub fn mark_decided(&mut self, task: &str) -> Result<(), IncrementalError> {
        if !self.adaptable_role.contains_key(task) {
            return Err(IncrementalError::NotAdaptable(task.to_string()));
        }
        tracing::debug!(task, "adaptable task decided");
        self.decided.insert(task.to_string());
        Ok(())
    }

    /// Whether adaptable task `task` has been decided.
    pub fn is_decided(&self, task: &str) -> bool {
        self.decided.contains(task)
    }

    /// Adds a new alternative (parse it with [`crate::load::parse_alternative`]
    /// against [`RunningMission::folder`] first, which validates it).
    pub fn add_alternative(&mut self, alt: Alternative) -> Result<PlanUpdate, IncrementalError> {
        let _span = tracing::info_span!("add_alternative", alternative = %alt.name).entered();
        if self.folder.alternative(&alt.name).is_some() {
            return logged(Err(IncrementalError::Exists(alt.name)));
        }
        logged(self.apply(None, Some(alt)))
    }

    /// Replaces the alternative of the same name.
    pub fn update_alternative(&mut self, alt: Alternative) -> Result<PlanUpdate, IncrementalError> {
        let _span = tracing::info_span!("update_alternative", alternative = %alt.name).entered();
        let Some(old) = self.folder.alternative(&alt.name).cloned() else {
            return logged(Err(IncrementalError::Unknown(alt.name)));
        };
        logged(self.apply(Some(old), Some(alt)))
    }

    /// Removes an alternative.
    pub fn remove_alternative(&mut self, name: &str) -> Result<PlanUpdate, IncrementalError> {
        let _span = tracing::info_span!("remove_alternative", alternative = name).entered();
        let Some(old) = self.folder.alternative(name).cloned() else {
            return logged(Err(IncrementalError::Unknown(name.to_string())));
        };
        logged(self.apply(Some(old), None))
    }

    fn refuse_if_decided(&self, alt: &Alternative) -> Result<(), IncrementalError> {
        if !self.adaptable_role.contains_key(&alt.refines) {
            return Err(IncrementalError::NotAdaptable(alt.refines.clone()));
        }
        if self.decided.contains(&alt.refines) {
            return Err(IncrementalError::AlreadyDecided {
                alternative: alt.name.clone(),
                task: alt.refines.clone(),
            });
        }
        Ok(())
    }

    /// Checks everything first, then changes state: a refusal changes nothing.
    fn apply(
        &mut self,
        old: Option<Alternative>,
        new: Option<Alternative>,
    ) -> Result<PlanUpdate, IncrementalError> {
        for alt in old.iter().chain(new.iter()) {
            self.refuse_if_decided(alt)?;
        }
        let mut recruits: Vec<(String, Assignment)> = Vec::new();
        let mut staffed: Vec<(String, Demand, Option<Assignment>)> = Vec::new();
        if let Some(alt) = &new {
            self.check_default(alt)?;
            staffed = self.staff(alt)?;
        }
        // Commit.
        let mut update = PlanUpdate::default();
        if let Some(old) = &old {
            self.folder.alternatives.retain(|a| a.name != old.name);
            for demand in self.demands.values_mut() {
                demand.remove_alternative(&old.name);
            }
        }
        for (role, demand, assignment) in staffed {
            self.demands.insert(role.clone(), demand);
            match assignment {
                Some(a) if !self.coalition.assignments.contains_key(&role) => {
                    recruits.push((role, a))
                }
                Some(a) => {
                    if let Some(current) = self.coalition.assignments.get_mut(&role) {
                        current.estimate = a.estimate;
                    }
                }
                None => {}
            }
        }
        if let Some(alt) = &new {
            let at = self
                .folder
                .alternatives
                .partition_point(|a| a.name < alt.name);
            self.folder.alternatives.insert(at, alt.clone());
        }
        for (role, assignment) in &recruits {
            self.coalition
                .assignments
                .insert(role.clone(), assignment.clone());
            self.plans
                .coalition
                .insert(role.clone(), assignment.robot.clone());
            let main: Vec<Step> = self
                .adaptable_order
                .iter()
                .filter(|t| !self.decided.contains(*t))
                .map(|t| Step::new(StepKind::AdaptationWait, t.clone()))
                .collect();
            let at = self
                .plans
                .robots
                .partition_point(|r| r.robot < assignment.robot);
            self.plans.robots.insert(
                at,
                RobotPlans {
                    robot: assignment.robot.clone(),
                    role: role.clone(),
                    main: main.clone(),
                    alternatives: BTreeMap::new(),
                },
            );
            update.changes.push(PlanChange {
                robot: assignment.robot.clone(),
                role: role.clone(),
                alternative: None,
                steps: Some(main),
            });
        }
        update.recruited = recruits;
        let name = new
            .as_ref()
            .or(old.as_ref())
            .map(|a| a.name.clone())
            .unwrap_or_default();
        let mut fresh: BTreeMap<String, Vec<Step>> = BTreeMap::new();
        if let Some(alt) = &new {
            let robot_of: HashMap<&str, &str> = self
                .coalition
                .assignments
                .iter()
                .map(|(r, a)| (r.as_str(), a.robot.as_str()))
                .collect();
            let role = self.adaptable_role.get(&alt.refines).map(String::as_str);
            fresh = alternative_plans(alt, role, &robot_of)
                .into_iter()
                .map(|(r, s)| (r.to_string(), s))
                .collect();
        }
        for robot in &mut self.plans.robots {
            let before = robot.alternatives.get(&name);
            let after = fresh.remove(&robot.robot);
            if before == after.as_ref() {
                continue;
            }
            update.changes.push(PlanChange {
                robot: robot.robot.clone(),
                role: robot.role.clone(),
                alternative: Some(name.clone()),
                steps: after.clone(),
            });
            match after {
                Some(steps) => {
                    robot.alternatives.insert(name.clone(), steps);
                }
                None => {
                    robot.alternatives.remove(&name);
                }
            }
        }
        let mut tasks: Vec<&str> = old
            .iter()
            .chain(new.iter())
            .map(|a| a.refines.as_str())
            .collect();
        tasks.dedup();
        for task in tasks {
            if let Some(change) = self.reselect(task) {
                update.selections.push(change);
            }
        }
        Ok(update)
    }

    fn check_default(&self, alt: &Alternative) -> Result<(), IncrementalError> {
        if !alt.default {
            return Ok(());
        }
        match self
            .folder
            .alternatives
            .iter()
            .find(|o| o.default && o.refines == alt.refines && o.name != alt.name)
        {
            Some(existing) => Err(IncrementalError::TwoDefaults {
                alternative: alt.name.clone(),
                existing: existing.name.clone(),
                task: alt.refines.clone(),
            }),
            None => Ok(()),
        }
    }

    /// Checks the roles of `alt` without changing anything: each existing
    /// robot is re-estimated with its share of the alternative (it must still
    /// fit), and each new managed role gets the cheapest free robot. Returns
    /// per role its new demand and its new (or re-estimated) assignment.
    fn staff(
        &self,
        alt: &Alternative,
    ) -> Result<Vec<(String, Demand, Option<Assignment>)>, IncrementalError> {
        let leaves = leaves_by_role(&alt.root);
        let evaluator = self.adaptable_role.get(&alt.refines).map(String::as_str);
        let managed = |role: &str| {
            alt.roles
                .get(role)
                .or_else(|| self.folder.mission.roles.get(role))
                .is_some_and(|r| r.managed)
        };
        let mut roles: BTreeSet<&str> = leaves.keys().copied().filter(|r| managed(r)).collect();
        roles.extend(
            alt.roles
                .iter()
                .filter(|(_, r)| r.managed)
                .map(|(n, _)| n.as_str()),
        );
        roles.extend(evaluator);
        let role_set: std::collections::HashSet<&str> = roles.iter().copied().collect();
        let places = role_places_before(&self.folder, &alt.refines, &role_set);
        let next_moves = self.next_moves.get(&alt.refines);
        let mut estimator = Estimator::new(&self.folder);
        let mut staffed = self.coalition.clone();
        let mut out = Vec::new();
        let empty = Vec::new();
        for role in roles {
            let tasks = leaves.get(role).unwrap_or(&empty);
            let trigger: &[String] = if evaluator == Some(role) {
                &alt.trigger.skills
            } else {
                &[]
            };
            let start = places.get(role).map(String::as_str);
            let next = next_moves.and_then(|n| n.get(role));
            let share = estimator.alt_demand(&alt.refines, tasks, start, next, trigger);
            let mut demand = self.demands.get(role).cloned().unwrap_or_default();
            demand.set_alternative(&alt.name, share);
            let assignment = match staffed.assignments.get(role) {
                Some(current) => {
                    let robot = current.robot.clone();
                    let index = self.folder.robots.iter().position(|r| r.id == robot);
                    let bits = estimator.demand_bits(&demand);
                    let estimate = match index.map(|i| estimator.bid(i, &demand, &bits)) {
                        Some(Ok(estimate)) => estimate,
                        Some(Err(reason)) => {
                            return Err(IncrementalError::RobotUnfit {
                                alternative: alt.name.clone(),
                                role: role.to_string(),
                                robot,
                                reason,
                            });
                        }
                        None => current.estimate,
                    };
                    Assignment {
                        robot,
                        estimate,
                        viable: current.viable,
                    }
                }
                None => {
                    let assignment =
                        recruit_for(&self.folder, &mut estimator, &staffed, role, &demand)
                            .map_err(|failure| IncrementalError::NoRobot {
                                alternative: alt.name.clone(),
                                failure,
                            })?;
                    staffed
                        .assignments
                        .insert(role.to_string(), assignment.clone());
                    assignment
                }
            };
            out.push((role.to_string(), demand, Some(assignment)));
        }
        Ok(out)
    }

    /// Recomputes an adaptable task's selection order; `Some` if it changed.
    fn reselect(&mut self, task: &str) -> Option<SelectionChange> {
        let (order, default) = selection(&self.folder, task);
        let role = self.adaptable_role.get(task)?;
        let robot = self.coalition.robot_of(role)?.to_string();
        let index = *self.adaptable_step.get(task)?;
        let at = self
            .plans
            .robots
            .binary_search_by(|r| r.robot.as_str().cmp(&robot))
            .ok()?;
        let step = self.plans.robots[at].main.get_mut(index)?;
        if step.alternatives == order && step.default == default {
            return None;
        }
        step.alternatives = order.clone();
        step.default = default.clone();
        Some(SelectionChange {
            task: task.to_string(),
            robot,
            alternatives: order,
            default,
        })
    }
}
