//! Hot deployment: add, update or retract an alternative of the running
//! mission, and tell only the robots it involves.
//!
//! Everything is checked before anything changes: the file is validated
//! against the running mission (located errors), every given plugin passes
//! its conformance check, every plugin the alternative names is in the
//! catalog or given, the change is applied to a copy of the running mission,
//! a recruited robot must have said hello, and every message is built. Only
//! then are the running mission and the catalog replaced and the messages
//! sent: a refused deploy changes nothing.

use std::collections::{BTreeMap, BTreeSet};
use std::fmt;
use std::path::PathBuf;

use adaptask_mission::model::{Alternative, TaskKind};
use adaptask_mission::synthesis::selection;
use adaptask_mission::{
    IncrementalError, MissionFolder, PlanUpdate, RunningMission, parse_alternative,
};
use adaptask_plugin_host::PluginKind as World;
use serde::{Deserialize, Serialize};

use crate::catalog::{PluginCatalog, sha256_hex};
use crate::coordinator::{Coordinator, Stage};
use crate::distribution::{TriggerChange, plan_updates, trigger_ref};
use crate::error::DeployError;
use crate::inventory::RobotPhase;
use crate::journal::{JournalChange, JournaledPlugin};

/// An alternative to deploy into the running mission, with plugins.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct DeployRequest {
    /// The alternative file (errors are located in it).
    pub path: PathBuf,
    /// Its text.
    pub yaml: String,
    /// Plugins given with it: name (the file stem) → component bytes.
    pub plugins: Vec<(String, Vec<u8>)>,
}

/// What a deploy or retract did.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum DeployAction {
    /// A new alternative.
    Added,
    /// An alternative of the same name was replaced.
    Updated,
    /// The alternative was removed.
    Retracted,
}

impl fmt::Display for DeployAction {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            DeployAction::Added => "added",
            DeployAction::Updated => "updated",
            DeployAction::Retracted => "retracted",
        })
    }
}

/// A robot brought into the coalition by a deploy.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub struct Recruit {
    /// The new role.
    pub role: String,
    /// The robot playing it.
    pub robot: String,
}

/// A robot that got new plans.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub struct RobotUpdate {
    /// The robot.
    pub robot: String,
    /// Its role.
    pub role: String,
    /// The revision of its plans now.
    pub revision: u64,
    /// What it was sent (`plan of x`, `selection of t`, `trigger of x (p)`, `assignment as r …`).
    pub sent: Vec<String>,
}

/// A plugin version the alternative uses.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub struct PluginVersion {
    /// Plugin name.
    pub name: String,
    /// Its version in the catalog.
    pub version: u32,
    /// SHA-256 of the component, lower-case hex.
    pub sha256: String,
    /// Whether this deploy brought this version.
    pub new: bool,
}

/// What a deploy or retract changed (Serialize for `--json`, Display for people).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct DeployReport {
    /// The alternative.
    pub alternative: String,
    /// The adaptable task it refines.
    pub refines: String,
    /// Added, updated or retracted.
    pub action: DeployAction,
    /// The task's alternatives in selection order, after the change.
    pub selection: Vec<String>,
    /// The task's default alternative, after the change.
    pub default: Option<String>,
    /// Robots brought into the coalition, with their roles.
    pub recruited: Vec<Recruit>,
    /// Robots that got new plans (nobody else got a message).
    pub updated: Vec<RobotUpdate>,
    /// The plugins the alternative uses.
    pub plugins: Vec<PluginVersion>,
}

/// The first 12 hex digits of a SHA-256.
pub fn sha_prefix(sha256: &str) -> &str {
    sha256.get(..12).unwrap_or(sha256)
}

impl fmt::Display for DeployReport {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "{} alternative `{}` of `{}`",
            self.action, self.alternative, self.refines
        )?;
        write!(
            f,
            "\n  selection: {}",
            display_selection(&self.selection, self.default.as_deref())
        )?;
        for recruit in &self.recruited {
            write!(f, "\n  recruited: {} plays {}", recruit.robot, recruit.role)?;
        }
        if self.updated.is_empty() {
            write!(f, "\n  new plans: none")?;
        }
        for robot in &self.updated {
            write!(
                f,
                "\n  new plans: {} ({}, revision {}): {}",
                robot.robot,
                robot.role,
                robot.revision,
                robot.sent.join(", ")
            )?;
        }
        for plugin in &self.plugins {
            write!(
                f,
                "\n  plugin: {} v{} (sha256 {}){}",
                plugin.name,
                plugin.version,
                sha_prefix(&plugin.sha256),
                if plugin.new { ", new" } else { "" }
            )?;
        }
        Ok(())
    }
}

impl DeployReport {
    /// One line: what changed, the new selection, who got plans, new plugin versions.
    pub fn summary(&self) -> String {
        let mut text = format!(
            "{} alternative `{}` of `{}` (selection: {})",
            self.action,
            self.alternative,
            self.refines,
            display_selection(&self.selection, self.default.as_deref())
        );
        for recruit in &self.recruited {
            text.push_str(&format!(
                "; recruited {} as {}",
                recruit.robot, recruit.role
            ));
        }
        let robots: Vec<&str> = self.updated.iter().map(|u| u.robot.as_str()).collect();
        text.push_str(&match robots.as_slice() {
            [] => "; nobody needed new plans".to_string(),
            _ => format!("; new plans for {}", robots.join(", ")),
        });
        let new: Vec<String> = self
            .plugins
            .iter()
            .filter(|p| p.new)
            .map(|p| format!("{} v{}", p.name, p.version))
            .collect();
        if !new.is_empty() {
            text.push_str(&format!("; new plugins: {}", new.join(", ")));
        }
        text
    }
}

/// `a > b > c (default c)`, or `none`.
pub(crate) fn display_selection(order: &[String], default: Option<&str>) -> String {
    let mut text = if order.is_empty() {
        "none".to_string()
    } else {
        order.join(" > ")
    };
    if let Some(default) = default {
        text.push_str(&format!(" (default {default})"));
    }
    text
}

/// Plugin names of the skills of an alternative's tasks.
fn skill_plugins<'a>(folder: &'a MissionFolder, alt: &Alternative) -> BTreeSet<&'a str> {
    let mut plugins = BTreeSet::new();
    alt.root.walk(&mut |t| {
        if let TaskKind::Concrete {
            skill: Some(skill), ..
        } = &t.kind
            && let Some(descriptor) = folder.skills.get(skill)
        {
            plugins.insert(descriptor.plugin.as_str());
        }
    });
    plugins
}

/// How the running mission already uses plugin `name`, if at all.
fn used_as(folder: &MissionFolder, name: &str) -> Option<World> {
    if folder.skills.values().any(|s| s.plugin == name) {
        Some(World::Skill)
    } else if folder.alternatives.iter().any(|a| a.trigger.plugin == name) {
        Some(World::Trigger)
    } else {
        None
    }
}

impl Coordinator {
    /// Adds (or, when the name exists, updates) the alternative of `request`
    /// and sends the involved robots their new plans. Refused with the
    /// reason, changing nothing, when anything is wrong.
    pub fn deploy(&mut self, request: DeployRequest) -> Result<DeployReport, DeployError> {
        let span = self.span.clone();
        let _entered = span.enter();
        let path = request.path.display().to_string();
        let result = self.try_deploy(request);
        self.log_change(&format!("deploy of {path}"), &result);
        result
    }

    /// Removes an alternative and tells the involved robots.
    pub fn retract(&mut self, alternative: &str) -> Result<DeployReport, DeployError> {
        let span = self.span.clone();
        let _entered = span.enter();
        let result = self.try_retract(alternative);
        self.log_change(&format!("retract of `{alternative}`"), &result);
        result
    }

    fn log_change(&mut self, what: &str, result: &Result<DeployReport, DeployError>) {
        match result {
            Ok(report) => {
                let text = report.summary();
                self.info(None, text);
            }
            Err(error) => self.warn(None, format!("{what} refused: {error}")),
        }
    }

    fn running_for_change(&self) -> Result<&RunningMission, DeployError> {
        let mission = self.folder().mission.name.clone();
        if let Some(outcome) = &self.outcome {
            return Err(DeployError::NotRunning {
                mission,
                state: outcome.to_string(),
            });
        }
        match &self.stage {
            Stage::Forming(_) => Err(DeployError::NotRunning {
                mission,
                state: "still forming its coalition".to_string(),
            }),
            Stage::Running(running) => Ok(running),
        }
    }

    fn try_deploy(&mut self, request: DeployRequest) -> Result<DeployReport, DeployError> {
        let running = self.running_for_change()?;
        let name = request.path.display().to_string();
        let alt = parse_alternative(&name, &request.yaml, running.folder()).map_err(|errors| {
            DeployError::Invalid {
                path: request.path.clone(),
                errors,
            }
        })?;
        if self.decided_early.contains(&alt.refines) {
            return Err(DeployError::DecidedEarly {
                alternative: alt.name,
                task: alt.refines,
            });
        }
        let mut catalog = self.catalog.clone();
        let added = self.check_plugins(running.folder(), &alt, &request.plugins, &mut catalog)?;
        let mut needed: Vec<String> = skill_plugins(running.folder(), &alt)
            .into_iter()
            .map(str::to_string)
            .collect();
        needed.push(alt.trigger.plugin.clone());
        needed.sort();
        needed.dedup();
        if let Some(missing) = needed.iter().find(|p| catalog.latest(p).is_none()) {
            return Err(DeployError::MissingPlugin {
                plugin: missing.clone(),
            });
        }
        let old = running.folder().alternative(&alt.name).cloned();
        let mut next = running.clone();
        let (update, action) = match &old {
            Some(_) => (next.update_alternative(alt.clone())?, DeployAction::Updated),
            None => (next.add_alternative(alt.clone())?, DeployAction::Added),
        };
        let mut triggers = Vec::new();
        if let Some(old) = &old
            && old.refines != alt.refines
        {
            triggers.push(TriggerChange {
                alternative: old.name.clone(),
                task: old.refines.clone(),
                trigger: None,
            });
        }
        if old
            .as_ref()
            .is_none_or(|o| o.trigger != alt.trigger || o.refines != alt.refines)
        {
            triggers.push(TriggerChange {
                alternative: alt.name.clone(),
                task: alt.refines.clone(),
                trigger: Some(trigger_ref(&alt)),
            });
        }
        let record = JournalChange::Deploy {
            path: name,
            yaml: request.yaml,
            plugins: request
                .plugins
                .iter()
                .map(|(name, bytes)| JournaledPlugin {
                    name: name.clone(),
                    sha256: sha256_hex(bytes),
                })
                .collect(),
        };
        let change = Change {
            alternative: alt.name.clone(),
            refines: alt.refines.clone(),
            action,
            plugins: needed,
            added,
            record,
            given: request.plugins,
        };
        self.commit(next, catalog, update, &triggers, change)
    }

    fn try_retract(&mut self, name: &str) -> Result<DeployReport, DeployError> {
        let running = self.running_for_change()?;
        let Some(old) = running.folder().alternative(name).cloned() else {
            return Err(IncrementalError::Unknown(name.to_string()).into());
        };
        let mut next = running.clone();
        let update = next.remove_alternative(name)?;
        let triggers = [TriggerChange {
            alternative: old.name.clone(),
            task: old.refines.clone(),
            trigger: None,
        }];
        let change = Change {
            alternative: old.name.clone(),
            refines: old.refines.clone(),
            action: DeployAction::Retracted,
            plugins: Vec::new(),
            added: BTreeSet::new(),
            record: JournalChange::Retract {
                alternative: old.name.clone(),
            },
            given: Vec::new(),
        };
        let catalog = self.catalog.clone();
        self.commit(next, catalog, update, &triggers, change)
    }

    /// Checks every given plugin (conformance against the world the mission
    /// uses it as, or the world it has) and adds it to `catalog`. Returns the
    /// names whose newest version changed.
    fn check_plugins(
        &self,
        folder: &MissionFolder,
        alt: &Alternative,
        given: &[(String, Vec<u8>)],
        catalog: &mut PluginCatalog,
    ) -> Result<BTreeSet<String>, DeployError> {
        let skills = skill_plugins(folder, alt);
        let mut added = BTreeSet::new();
        for (name, bytes) in given {
            let world = if *name == alt.trigger.plugin {
                Some(World::Trigger)
            } else if skills.contains(name.as_str()) {
                Some(World::Skill)
            } else {
                used_as(folder, name)
            };
            let plugin =
                self.host
                    .load(name, bytes, world)
                    .map_err(|source| DeployError::Plugin {
                        plugin: name.clone(),
                        world: world.map_or("trigger|skill".to_string(), |w| w.to_string()),
                        source: Box::new(source),
                    })?;
            if let Some(used) = world
                && plugin.kind() != used
            {
                return Err(DeployError::WrongWorld {
                    plugin: name.clone(),
                    given: plugin.kind().to_string(),
                    used: format!("the mission uses it as a {used} plugin"),
                });
            }
            let before = catalog.latest(name).map(|e| e.sha256.clone());
            let entry = catalog.add(name, bytes.clone());
            if before.as_deref() != Some(entry.sha256.as_str()) {
                added.insert(name.clone());
            }
        }
        Ok(added)
    }

    /// Checks the recruits and builds every message, then replaces the
    /// running mission and the catalog and sends.
    fn commit(
        &mut self,
        next: RunningMission,
        catalog: PluginCatalog,
        update: PlanUpdate,
        triggers: &[TriggerChange],
        change: Change,
    ) -> Result<DeployReport, DeployError> {
        for (role, assignment) in &update.recruited {
            let present = self
                .inventory
                .get(&assignment.robot)
                .is_some_and(|r| matches!(r.phase, RobotPhase::Waiting | RobotPhase::Released));
            if !present {
                return Err(DeployError::RecruitAbsent {
                    alternative: change.alternative,
                    role: role.clone(),
                    robot: assignment.robot.clone(),
                });
            }
        }
        let sent = |robot: &str| {
            self.inventory
                .get(robot)
                .map(|r| r.plugins.clone())
                .unwrap_or_default()
        };
        let outgoing = plan_updates(&next, &update, triggers, &catalog, &self.knowledge, &sent)
            .map_err(|missing| DeployError::MissingPlugin {
                plugin: missing.plugin,
            })?;
        let roles: BTreeMap<String, String> = next
            .plans()
            .robots
            .iter()
            .map(|r| (r.robot.clone(), r.role.clone()))
            .collect();
        let (order, default) = selection(next.folder(), &change.refines);
        // Durable before anything changes: a deploy is answered only once
        // it would survive a restart, and one that cannot be journaled is refused.
        // The revision `dispatch` gives each update, journaled with the change.
        let revisions: BTreeMap<String, u64> = outgoing
            .iter()
            .filter_map(|out| {
                let record = self.inventory.get(&out.robot)?;
                Some((out.robot.clone(), record.revision + 1))
            })
            .collect();
        if let Some(journal) = self.journal.as_mut() {
            journal
                .record_change_sent(&change.record, &change.given, &revisions)
                .map_err(DeployError::Journal)?;
        }
        // Commit.
        self.stage = Stage::Running(Box::new(next));
        self.catalog = catalog;
        self.deployed_plugins.extend(change.added.iter().cloned());
        let mut updated = Vec::with_capacity(outgoing.len());
        for out in outgoing {
            let sent = out.summary();
            let robot = out.robot.clone();
            let revision = self.dispatch(out);
            updated.push(RobotUpdate {
                role: roles.get(&robot).cloned().unwrap_or_default(),
                robot,
                revision,
                sent,
            });
        }
        let plugins = change
            .plugins
            .iter()
            .filter_map(|name| self.catalog.latest(name))
            .map(|entry| PluginVersion {
                name: entry.name.clone(),
                version: entry.version,
                sha256: entry.sha256.clone(),
                new: change.added.contains(&entry.name),
            })
            .collect();
        Ok(DeployReport {
            alternative: change.alternative,
            refines: change.refines,
            action: change.action,
            selection: order,
            default,
            recruited: update
                .recruited
                .iter()
                .map(|(role, a)| Recruit {
                    role: role.clone(),
                    robot: a.robot.clone(),
                })
                .collect(),
            updated,
            plugins,
        })
    }
}

/// What is being changed, for the report.
struct Change {
    alternative: String,
    refines: String,
    action: DeployAction,
    /// The plugins the alternative uses.
    plugins: Vec<String>,
    /// Names whose newest version this change brought.
    added: BTreeSet<String>,
    /// What the journal keeps of it.
    record: JournalChange,
    /// The plugins given with it (name, bytes).
    given: Vec<(String, Vec<u8>)>,
}
