//! The world of `adaptask plugin check --mission DIR [--scenario F]`: a
//! mission folder loaded by `adaptask-mission`, the scenario's world built by
//! `adaptask-sim` as `adaptask run` builds it, the trigger contexts the run's
//! robots would evaluate and the skill runs they would start.
//!
//! Perception reads the world state the simulator publishes at the
//! scenario's start through `adaptask_sim::perception` — the answers the
//! robot host's world view gives its plugins (without sensing noise, the
//! run's default); the knowledge is the clinical records the coordinator
//! sends every robot (`adaptask_run::clinical_records`). A mission without
//! scenarios has its map alone: rooms and places, nobody in them, no records.
//!
//! The world does not move: a skill's commands are refused when no state of
//! the world would take them (an unknown place or object, an action the map
//! does not give a robot), as the robot host and the simulator word it, and
//! an accepted one stays under way (the state the scenario starts in need
//! not be the one the task runs in).

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::sync::{Arc, Mutex, PoisonError};

use adaptask_mission::map::Map;
use adaptask_mission::model::{Task, TaskKind};
use adaptask_mission::{Coalition, MissionFolder};
use adaptask_plugin_host::memory::MemoryKnowledge;
use adaptask_plugin_host::services::{
    ActionStatus, Clock, CommandOutcome, Fleet, Human, Motion, NavigationStatus, ObjectInfo,
    Perception, Pose, Position, Services,
};
use adaptask_plugin_host::{Param, TriggerContext};
use adaptask_sim::perception;
use adaptask_sim_ipc::WorldState;
use anyhow::Context as _;

/// A mission's world, as `plugin check` makes its smoke calls in it.
pub(crate) struct MissionWorld {
    /// The mission folder.
    pub(crate) folder: MissionFolder,
    /// The scenario whose world this is; `None`: the map alone.
    pub(crate) scenario: Option<PathBuf>,
    /// The world state at the scenario's start (empty without a scenario).
    state: Box<WorldState>,
    /// The robots of the scenario's world that the inventory lists, in world order.
    robots: Vec<String>,
    /// The facts every robot's knowledge base starts with.
    knowledge: BTreeMap<String, String>,
}

/// One smoke call of a trigger: where the run would evaluate it.
pub(crate) struct TriggerCall {
    /// The context (mission, task, alternative, robot, the trigger's params).
    pub(crate) context: TriggerContext,
    /// Whether the alternative's own trigger is the plugin checked (else the
    /// plugin is called in place of the trigger the alternative names).
    pub(crate) own: bool,
}

/// One smoke run of a skill: a task whose skill's descriptor names the plugin.
pub(crate) struct SkillCall {
    /// The task.
    pub(crate) task: String,
    /// The alternative whose tree holds the task (`None`: the mission's own).
    pub(crate) alternative: Option<String>,
    /// The task's params, then the reserved `skill` (the mission's skill
    /// name), as the robot host starts the run.
    pub(crate) params: Vec<Param>,
    /// The robot that would run it.
    pub(crate) robot: String,
}

impl MissionWorld {
    /// Loads the mission folder `dir` and the world of `scenario` (default:
    /// the scenario `adaptask run` picks — `scenarios/default.yaml`, else the
    /// first `scenarios/*.yaml` by name; none when the folder has no
    /// scenarios). Errors name the path that is wrong.
    pub(crate) fn load(dir: &Path, scenario: Option<&Path>) -> anyhow::Result<Self> {
        if !dir.is_dir() {
            anyhow::bail!(
                "--mission {}: no such mission folder (a directory holding mission.yaml, map.yaml, robots.yaml, skills.yaml)",
                dir.display()
            );
        }
        let folder = adaptask_mission::load(dir)
            .map_err(|errors| anyhow::anyhow!("--mission {}: {errors}", dir.display()))?;
        let scenario = match scenario {
            Some(given) => {
                let file = adaptask_run::named_scenario(dir, given);
                if !file.is_file() {
                    anyhow::bail!("--scenario {}: no such scenario file", file.display());
                }
                Some(file)
            }
            None => default_scenario(dir)?,
        };
        let Some(file) = &scenario else {
            return Ok(Self {
                folder,
                scenario,
                state: Box::default(),
                robots: Vec::new(),
                knowledge: BTreeMap::new(),
            });
        };
        let world = adaptask_sim::load_world(dir, file)
            .with_context(|| format!("--scenario {}", file.display()))?;
        let robots = adaptask_run::scenario_robots(&folder, &world);
        Ok(Self {
            knowledge: adaptask_run::clinical_records(&world),
            state: world.state(),
            robots,
            folder,
            scenario,
        })
    }

    /// What the report calls this world.
    pub(crate) fn describe(&self) -> String {
        let mission = format!(
            "mission `{}` ({})",
            self.folder.mission.name,
            self.folder.dir.display()
        );
        match &self.scenario {
            Some(file) => format!("{mission}, scenario {}", file.display()),
            None => format!("{mission}, its map alone (the folder has no scenarios)"),
        }
    }

    /// The facts of the knowledge base, sorted by key.
    pub(crate) fn knowledge(&self) -> &BTreeMap<String, String> {
        &self.knowledge
    }

    /// The trigger calls the run would make of plugin `plugin`: one per
    /// alternative whose trigger names it, with that alternative's context
    /// and params; when no alternative names it, one per alternative of the
    /// mission, the plugin in place of the alternative's trigger (with that
    /// trigger's params); none when the mission has no alternatives.
    pub(crate) fn trigger_calls(&self, plugin: &str) -> Vec<TriggerCall> {
        let own: Vec<_> = self
            .folder
            .alternatives
            .iter()
            .filter(|a| a.trigger.plugin == plugin)
            .collect();
        let (alternatives, is_own) = if own.is_empty() {
            (self.folder.alternatives.iter().collect(), false)
        } else {
            (own, true)
        };
        let coalition = self.coalition();
        alternatives
            .into_iter()
            .map(|alternative| TriggerCall {
                context: TriggerContext {
                    mission: self.folder.mission.name.clone(),
                    adaptable_task: alternative.refines.clone(),
                    alternative: alternative.name.clone(),
                    robot: self.robot_for(
                        coalition.as_ref(),
                        adaptable_role(&self.folder.mission.root, &alternative.refines),
                    ),
                    params: alternative
                        .trigger
                        .params
                        .iter()
                        .map(|(k, v)| (k.clone(), v.clone()))
                        .collect::<Vec<Param>>(),
                },
                own: is_own,
            })
            .collect()
    }

    /// The skill runs the run would start with plugin `plugin`: one per task
    /// of the mission and of its alternatives (in the folder's order, each
    /// tree depth-first) whose skill's descriptor (`skills.yaml` `plugin:`)
    /// names it, with the task's params plus the reserved `skill`, run by
    /// the robot coalition formation gives the task's role. Empty when the
    /// mission does not use the plugin.
    pub(crate) fn skill_calls(&self, plugin: &str) -> Vec<SkillCall> {
        let trees = std::iter::once((None, &self.folder.mission.root)).chain(
            self.folder
                .alternatives
                .iter()
                .map(|a| (Some(a.name.as_str()), &a.root)),
        );
        let mut tasks = Vec::new();
        for (alternative, root) in trees {
            root.walk(&mut |task| {
                if let TaskKind::Concrete {
                    role,
                    skill: Some(skill),
                    params,
                    ..
                } = &task.kind
                    && self
                        .folder
                        .skills
                        .get(skill)
                        .is_some_and(|d| d.plugin == plugin)
                {
                    tasks.push((alternative, task, role, skill, params));
                }
            });
        }
        if tasks.is_empty() {
            return Vec::new();
        }
        let coalition = self.coalition();
        tasks
            .into_iter()
            .map(|(alternative, task, role, skill, params)| {
                let mut params: Vec<Param> =
                    params.iter().map(|(k, v)| (k.clone(), v.clone())).collect();
                params.push(("skill".into(), skill.clone()));
                SkillCall {
                    task: task.name.clone(),
                    alternative: alternative.map(str::to_string),
                    params,
                    robot: self.robot_for(coalition.as_ref(), Some(role)),
                }
            })
            .collect()
    }

    /// The coalition formation forms among the scenario's robots (the whole
    /// inventory with the map alone); `None` when it forms none.
    fn coalition(&self) -> Option<Coalition> {
        let mut present = self.folder.clone();
        if self.scenario.is_some() {
            present.robots.retain(|r| self.robots.contains(&r.id));
        }
        adaptask_mission::form(&present).ok()
    }

    /// The robot playing `role` in `coalition`; failing that, the first
    /// robot of the scenario (or of the inventory).
    fn robot_for(&self, coalition: Option<&Coalition>, role: Option<&str>) -> String {
        let formed = role
            .zip(coalition)
            .and_then(|(role, c)| c.robot_of(role).map(str::to_string));
        formed
            .or_else(|| self.robots.first().cloned())
            .or_else(|| self.folder.robots.first().map(|r| r.id.clone()))
            .unwrap_or_default()
    }

    /// The services of robot `robot` in this world (a fresh view: no
    /// command under way, the knowledge as it starts).
    pub(crate) fn services(&self, robot: &str) -> Services {
        let view = Arc::new(View {
            robot: robot.to_string(),
            state: self.state.clone(),
            map: self.folder.map.clone(),
            navigation: Mutex::new(NavigationStatus::Idle),
            action: Mutex::new(ActionStatus::Idle),
        });
        Services {
            knowledge: Arc::new(MemoryKnowledge::with_facts(self.knowledge.clone())),
            perception: view.clone(),
            motion: view.clone(),
            fleet: view.clone(),
            clock: view,
        }
    }
}

/// `adaptask run`'s default scenario of `dir`, or `None` when the folder has
/// no `scenarios/*.yaml`.
fn default_scenario(dir: &Path) -> anyhow::Result<Option<PathBuf>> {
    let scenarios = dir.join("scenarios");
    if !scenarios.is_dir() {
        return Ok(None);
    }
    let files = adaptask_run::scenario_files(&scenarios).with_context(|| {
        format!(
            "--mission {}: cannot list {}",
            dir.display(),
            scenarios.display()
        )
    })?;
    if files.is_empty() {
        return Ok(None);
    }
    Ok(Some(adaptask_run::default_scenario(dir)?))
}

/// The role of the adaptable task named `task` in the tree under `root`.
fn adaptable_role<'a>(root: &'a Task, task: &str) -> Option<&'a str> {
    let mut role = None;
    root.walk(&mut |t| {
        if let TaskKind::Adaptable { role: r } = &t.kind
            && t.name == task
        {
            role = Some(r.as_str());
        }
    });
    role
}

/// One robot's view of the world state: perception through
/// `adaptask_sim::perception`, converted by `adaptask_robot::perceived`, as the robot host converts it.
/// Commands (a skill's; a trigger's world has no motion or fleet) are
/// refused only when no state of the world would take them, as the robot
/// host and the simulator word it; an accepted one stays under way: the
/// world does not move.
struct View {
    robot: String,
    state: Box<WorldState>,
    map: Map,
    /// The navigation command under way, if any.
    navigation: Mutex<NavigationStatus>,
    /// The object action under way (or refused by the simulator), if any.
    action: Mutex<ActionStatus>,
}

impl View {
    fn set_navigation(&self, status: NavigationStatus) {
        *self
            .navigation
            .lock()
            .unwrap_or_else(PoisonError::into_inner) = status;
    }

    fn set_action(&self, status: ActionStatus) {
        *self.action.lock().unwrap_or_else(PoisonError::into_inner) = status;
    }

    /// The simulator's answer to `act(action, object)` before it starts:
    /// the reason it fails at once, if it does (its wording).
    fn act_refusal(&self, action: &str, object: &str) -> Option<String> {
        let Some(found) = self
            .map
            .actions
            .iter()
            .find(|a| a.name == action && a.object == object)
        else {
            return Some(if self.map.objects.contains_key(object) {
                format!("no action {action} on {object}")
            } else {
                format!("unknown object {object}")
            });
        };
        (!found.by_robot()).then(|| format!("{action} is for a {}", found.by))
    }
}

/// A perceived person as the plugin services type them (the robot host's mapping).
impl Perception for View {
    fn robot_id(&self) -> String {
        self.robot.clone()
    }

    fn own_pose(&self) -> Pose {
        perception::own_pose(&self.state, &self.robot)
            .map(|p| Pose {
                x: p.x,
                y: p.y,
                theta: p.theta,
            })
            .unwrap_or_default()
    }

    fn humans_in_room(&self, room: &str) -> Result<Vec<Human>, String> {
        perception::humans_in_room(&self.state, &self.map, room)
            .map(|hs| {
                hs.into_iter()
                    .map(adaptask_robot::perceived::human)
                    .collect()
            })
            .map_err(|e| e.to_string())
    }

    fn humans_within(&self, center: Position, radius: f64) -> Vec<Human> {
        perception::humans_within(&self.state, center.x, center.y, radius)
            .into_iter()
            .map(adaptask_robot::perceived::human)
            .collect()
    }

    fn count_kind_in_room(&self, room: &str, kind: &str) -> Result<u32, String> {
        perception::count_kind_in_room(&self.state, &self.map, room, kind)
            .map_err(|e| e.to_string())
    }

    fn count_kind_within(&self, center: Position, radius: f64, kind: &str) -> u32 {
        perception::count_kind_within(&self.state, center.x, center.y, radius, kind)
    }

    fn object_state(&self, name: &str) -> Option<ObjectInfo> {
        adaptask_robot::perceived::object_info(&self.state, &self.robot, name)
    }

    fn navigation(&self) -> NavigationStatus {
        self.navigation
            .lock()
            .unwrap_or_else(PoisonError::into_inner)
            .clone()
    }

    fn action(&self) -> ActionStatus {
        self.action
            .lock()
            .unwrap_or_else(PoisonError::into_inner)
            .clone()
    }
}

impl Motion for View {
    fn go_to_place(&self, place: &str) -> CommandOutcome {
        if !self.map.places.contains_key(place) {
            return CommandOutcome::Refused(format!("no place `{place}` on the map"));
        }
        self.set_navigation(NavigationStatus::Moving);
        CommandOutcome::Accepted
    }
    fn go_to_point(&self, _target: Position) -> CommandOutcome {
        self.set_navigation(NavigationStatus::Moving);
        CommandOutcome::Accepted
    }
    fn set_velocity(&self, _linear: f64, _angular: f64) -> CommandOutcome {
        self.set_navigation(NavigationStatus::Idle);
        CommandOutcome::Accepted
    }
    fn stop(&self) {
        self.set_navigation(NavigationStatus::Idle);
    }
    // As the robot host: the map's data actions, sent as `act`.
    fn pick(&self, object: &str) -> CommandOutcome {
        self.act("pick", object)
    }
    fn place(&self, object: &str, place: &str) -> CommandOutcome {
        match adaptask_robot::map_actions::place_action(&self.map, object, place) {
            Ok(action) => self.act(&action, object),
            Err(reason) => CommandOutcome::Refused(reason),
        }
    }
    fn unfold(&self, object: &str, place: &str) -> CommandOutcome {
        match adaptask_robot::map_actions::unfold_refusal(&self.map, object, place) {
            Some(reason) => CommandOutcome::Refused(reason),
            None => self.act("unfold", object),
        }
    }
    fn act(&self, action: &str, object: &str) -> CommandOutcome {
        // The robot host accepts every `act`; the simulator answers it.
        self.set_action(match self.act_refusal(action, object) {
            Some(reason) => ActionStatus::Failed(reason),
            None => ActionStatus::InProgress,
        });
        CommandOutcome::Accepted
    }
}

impl Fleet for View {
    fn call_robot(&self, _role: &str, _reason: &str) -> CommandOutcome {
        // The robot host accepts every call (the coordinator routes it).
        CommandOutcome::Accepted
    }
}

impl Clock for View {
    fn now(&self) -> f64 {
        self.state.step as f64 * self.state.dt
    }
    fn step(&self) -> u64 {
        self.state.step
    }
}
