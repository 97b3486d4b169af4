//! A lock-step executor of synthesized local plans in the simulated hospital:
//! every robot of the coalition runs its main local plan with the real skill
//! plugins, evaluates the real trigger plugins at its adaptable task, tells the
//! others its choice, runs its local adaptation plan and resumes.
//!
//! It is deterministic: one simulation step, then every robot (in id order)
//! ticks its running skill once and takes every step that needs no time
//! (send, a satisfied wait, a choice), until it starts the next skill or
//! blocks. Sends and waits are matched by (task, receiver); a wait on a
//! human task (`from` = environment) is satisfied by the simulator event the
//! caller maps that task to.

use std::collections::{BTreeMap, BTreeSet};
use std::sync::Arc;

use adaptask_mission::plan::ENVIRONMENT;
use adaptask_mission::synthesis::selection;
use adaptask_mission::{MissionFolder, Plans, Step, StepKind};
use adaptask_plugin_host::memory::MemoryKnowledge;
use adaptask_plugin_host::{NodeStatus, Param, Plugin, PluginHost, SkillInstance, World};
use adaptask_sim_ipc::EventKind;

use crate::sim_services::{EventLog, SharedWorld, SimRobot, lock};

/// What happened during a run, in order (for assertions and for reading).
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Happening {
    /// A robot started a skill for a task.
    Started {
        /// Simulation step.
        step: u64,
        /// Robot id.
        robot: String,
        /// Task name.
        task: String,
    },
    /// A skill finished.
    Finished {
        /// Simulation step.
        step: u64,
        /// Robot id.
        robot: String,
        /// Task name.
        task: String,
        /// Whether it succeeded.
        success: bool,
    },
    /// The robot with the adaptable task chose an alternative.
    Chose {
        /// Simulation step.
        step: u64,
        /// Robot id.
        robot: String,
        /// Adaptable task.
        task: String,
        /// Every trigger's answer, in selection order.
        triggers: Vec<(String, bool)>,
        /// The alternative chosen.
        alternative: String,
    },
}

/// How a run ended.
#[derive(Debug)]
pub struct RunReport {
    /// Simulation steps taken.
    pub steps: u64,
    /// Whether every robot reached the end of its main plan.
    pub completed: bool,
    /// The first failure, if any: robot and reason.
    pub failure: Option<(String, String)>,
    /// Alternatives chosen, by adaptable task.
    pub choices: BTreeMap<String, String>,
    /// Everything that happened.
    pub happenings: Vec<Happening>,
    /// Robots called through the fleet interface, as (caller, role called).
    pub calls: Vec<(String, String)>,
}

struct Frame {
    steps: Vec<Step>,
    next: usize,
}

struct RobotRun {
    id: String,
    sim: Arc<SimRobot>,
    knowledge: Arc<MemoryKnowledge>,
    frames: Vec<Frame>,
    running: Option<(String, SkillInstance)>,
}

/// The executor: the mission, its plans, the plugins, the world.
pub struct MissionRun<'a> {
    folder: &'a MissionFolder,
    plans: &'a Plans,
    host: &'a PluginHost,
    plugin_bytes: &'a dyn Fn(&str) -> Option<Vec<u8>>,
    world: SharedWorld,
    events: EventLog,
    human_events: BTreeMap<String, EventKind>,
    robots: Vec<RobotRun>,
    plugins: BTreeMap<String, Arc<Plugin>>,
    delivered: BTreeSet<(String, String)>,
    environment: Vec<EventKind>,
    choices: BTreeMap<String, String>,
    happenings: Vec<Happening>,
}

impl<'a> MissionRun<'a> {
    /// A run of `plans` in `world`; `plugin_bytes` finds a plugin's component by
    /// name; `human_events` maps each human task to the simulator event that
    /// says it is done; each robot's knowledge base starts as `knowledge()`.
    pub fn new(
        folder: &'a MissionFolder,
        plans: &'a Plans,
        host: &'a PluginHost,
        plugin_bytes: &'a dyn Fn(&str) -> Option<Vec<u8>>,
        world: SharedWorld,
        human_events: BTreeMap<String, EventKind>,
        knowledge: &dyn Fn() -> MemoryKnowledge,
    ) -> Self {
        let events = EventLog::default();
        let robots = plans
            .robots
            .iter()
            .map(|r| RobotRun {
                id: r.robot.clone(),
                sim: SimRobot::new(&r.robot, world.clone(), events.clone()),
                knowledge: Arc::new(knowledge()),
                frames: vec![Frame {
                    steps: r.main.clone(),
                    next: 0,
                }],
                running: None,
            })
            .collect();
        Self {
            folder,
            plans,
            host,
            plugin_bytes,
            world,
            events,
            human_events,
            robots,
            plugins: BTreeMap::new(),
            delivered: BTreeSet::new(),
            environment: Vec::new(),
            choices: BTreeMap::new(),
            happenings: Vec::new(),
        }
    }

    /// Runs until every robot has finished its main plan, one fails, or
    /// `max_steps` simulation steps have passed (the watchdog).
    pub fn run(mut self, max_steps: u64) -> RunReport {
        let mut failure = None;
        let mut steps = 0;
        loop {
            for index in 0..self.robots.len() {
                if let Err(reason) = self.advance(index) {
                    failure = Some((self.robots[index].id.clone(), reason));
                    break;
                }
            }
            let completed = self.robots.iter().all(|r| r.frames.is_empty());
            if failure.is_some() || completed || steps == max_steps {
                let calls = self
                    .robots
                    .iter()
                    .flat_map(|r| {
                        r.sim
                            .calls()
                            .into_iter()
                            .map(|(role, _)| (r.id.clone(), role))
                    })
                    .collect();
                return RunReport {
                    steps,
                    completed: completed && failure.is_none(),
                    failure,
                    choices: self.choices,
                    happenings: self.happenings,
                    calls,
                };
            }
            lock(&self.world).step();
            steps += 1;
            let fresh = self.events.take_with(&self.world);
            self.environment
                .extend(fresh.iter().filter_map(|e| e.event_kind()));
        }
    }

    fn now(&self) -> u64 {
        lock(&self.world).step_count()
    }

    fn plugin(&mut self, name: &str, world: World) -> Result<Arc<Plugin>, String> {
        if let Some(p) = self.plugins.get(name) {
            return Ok(p.clone());
        }
        let bytes = (self.plugin_bytes)(name).ok_or(format!("no plugin `{name}` is built"))?;
        let plugin = self
            .host
            .load(name, &bytes, Some(world))
            .map_err(|e| e.to_string())?;
        self.plugins.insert(name.to_string(), plugin.clone());
        Ok(plugin)
    }

    /// Ticks the robot's running skill, then takes steps until it starts a
    /// skill, blocks or finishes.
    fn advance(&mut self, index: usize) -> Result<(), String> {
        if let Some((task, mut skill)) = self.robots[index].running.take() {
            match skill.tick().map_err(|e| e.to_string())? {
                NodeStatus::Running => {
                    self.robots[index].running = Some((task, skill));
                    return Ok(());
                }
                status => self.finished(index, task, status)?,
            }
        }
        loop {
            let robot = &mut self.robots[index];
            let Some(frame) = robot.frames.last_mut() else {
                return Ok(());
            };
            let Some(step) = frame.steps.get(frame.next).cloned() else {
                robot.frames.pop();
                continue;
            };
            let me = robot.id.clone();
            match step.kind {
                StepKind::Task => {
                    frame.next += 1;
                    if self.start(index, &step)? {
                        return Ok(());
                    }
                }
                StepKind::Send => {
                    frame.next += 1;
                    let to = step.to.clone().unwrap_or_default();
                    self.delivered.insert((step.name.clone(), to));
                }
                StepKind::Wait if step.from.as_deref() == Some(ENVIRONMENT) => {
                    let kind = self.human_events.get(&step.name).copied().ok_or(format!(
                        "no simulator event tells that human task `{}` is done",
                        step.name
                    ))?;
                    let Some(at) = self.environment.iter().position(|k| *k == kind) else {
                        return Ok(());
                    };
                    self.environment.remove(at);
                    frame.next += 1;
                }
                StepKind::Wait => {
                    if !self.delivered.remove(&(step.name.clone(), me)) {
                        return Ok(());
                    }
                    frame.next += 1;
                }
                StepKind::Adaptable => {
                    frame.next += 1;
                    let alternative = self.choose(index, &step.name)?;
                    self.enter(index, &alternative);
                }
                StepKind::AdaptationWait => {
                    let Some(alternative) = self.choices.get(&step.name).cloned() else {
                        return Ok(());
                    };
                    frame.next += 1;
                    self.enter(index, &alternative);
                }
            }
        }
    }

    /// Pushes the robot's local adaptation plan for `alternative`, if it takes part.
    fn enter(&mut self, index: usize, alternative: &str) {
        let id = &self.robots[index].id;
        if let Some(steps) = self
            .plans
            .robot(id)
            .and_then(|p| p.alternatives.get(alternative))
        {
            self.robots[index].frames.push(Frame {
                steps: steps.clone(),
                next: 0,
            });
        }
    }

    /// Starts the skill of a task; `true` when it is still running.
    fn start(&mut self, index: usize, step: &Step) -> Result<bool, String> {
        let skill_name = step.skill.clone().unwrap_or_default();
        let descriptor = self
            .folder
            .skills
            .get(&skill_name)
            .ok_or(format!("no skill `{skill_name}` in skills.yaml"))?;
        let plugin = self.plugin(&descriptor.plugin.clone(), World::Skill)?;
        let robot = &self.robots[index];
        let services = robot.sim.services(robot.knowledge.clone());
        let mut skill = plugin
            .instantiate_skill(services)
            .map_err(|e| e.to_string())?;
        let mut params: Vec<Param> = step
            .params
            .iter()
            .map(|(k, v)| (k.clone(), v.clone()))
            .collect();
        params.push(("skill".into(), skill_name));
        let now = self.now();
        self.happenings.push(Happening::Started {
            step: now,
            robot: robot.id.clone(),
            task: step.name.clone(),
        });
        match skill.start(&params).map_err(|e| e.to_string())? {
            NodeStatus::Running => {
                self.robots[index].running = Some((step.name.clone(), skill));
                Ok(true)
            }
            status => {
                self.finished(index, step.name.clone(), status)?;
                Ok(false)
            }
        }
    }

    fn finished(&mut self, index: usize, task: String, status: NodeStatus) -> Result<(), String> {
        let success = status == NodeStatus::Success;
        let step = self.now();
        self.happenings.push(Happening::Finished {
            step,
            robot: self.robots[index].id.clone(),
            task: task.clone(),
            success,
        });
        if success {
            return Ok(());
        }
        use adaptask_plugin_host::services::{ActionStatus, NavigationStatus, Perception};
        let sim = &self.robots[index].sim;
        let mut why = Vec::new();
        if let NavigationStatus::Failed(reason) = sim.navigation() {
            why.push(format!("navigation: {reason}"));
        }
        if let ActionStatus::Failed(reason) = sim.action() {
            why.push(format!("action: {reason}"));
        }
        Err(format!("task `{task}` failed ({})", why.join("; ")))
    }

    /// Runs every alternative's trigger (in selection order), picks the first
    /// that holds (or the default), and records the choice for the others.
    fn choose(&mut self, index: usize, adaptable: &str) -> Result<String, String> {
        let (order, default) = selection(self.folder, adaptable);
        let mut triggers = Vec::new();
        let mut chosen = None;
        for name in &order {
            let alternative = self
                .folder
                .alternative(name)
                .ok_or(format!("no alternative `{name}`"))?;
            let plugin = self.plugin(&alternative.trigger.plugin.clone(), World::Trigger)?;
            let robot = &self.robots[index];
            let mut trigger = plugin
                .instantiate_trigger(robot.sim.services(robot.knowledge.clone()))
                .map_err(|e| e.to_string())?;
            let params: Vec<Param> = alternative
                .trigger
                .params
                .iter()
                .map(|(k, v)| (k.clone(), v.clone()))
                .collect();
            let holds = trigger.evaluate(&params).map_err(|e| e.to_string())?;
            triggers.push((name.clone(), holds));
            if holds && chosen.is_none() {
                chosen = Some(name.clone());
            }
        }
        let alternative = chosen
            .or(default)
            .ok_or(format!("no applicable alternative for `{adaptable}`"))?;
        self.choices
            .insert(adaptable.to_string(), alternative.clone());
        let step = self.now();
        self.happenings.push(Happening::Chose {
            step,
            robot: self.robots[index].id.clone(),
            task: adaptable.to_string(),
            triggers,
            alternative: alternative.clone(),
        });
        Ok(alternative)
    }
}
