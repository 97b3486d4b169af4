//! [`RobotHost`]: one robot of a run. Each [`RobotHost::tick`] takes the
//! world state and events from the simulation link and the messages from the
//! bus, advances the plans by at most one skill tick plus every step that
//! takes no time (send, a satisfied wait, a decision), and sends the
//! commands, reports and heartbeats that result.

use std::collections::{BTreeMap, BTreeSet};
use std::sync::Arc;

use adaptask_plugin_host::{PluginHost, RegistrySkill, Services};
use adaptask_protocol::{
    Activity, Address, Assignment, BusError, CoordinatorToRobot, Endpoint, Hello, Message,
    PROTOCOL_VERSION, PlanPosition, PlanRevision, RobotReport, RobotToCoordinator, RobotToRobot,
    SyncKey, TriggerRef,
};
use adaptask_sim_ipc::{RobotLink, SimEvent};

use crate::activity::Tracker;
use crate::config::RobotConfig;
use crate::decision::Triggers;
use crate::error::RobotError;
use crate::happening::Happening;
use crate::knowledge::KnowledgeBase;
use crate::plugins::PluginStore;
use crate::sequencer::Sequencer;
use crate::world_view::WorldView;

mod steps;

/// Where a robot is in its life.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Phase {
    /// Saying hello until the coordinator answers.
    Connecting,
    /// Running its plans.
    Running,
    /// Not (or no longer) needed: idle.
    Released,
    /// Ran its main plan to the end.
    Done,
    /// Failed, with the reason (reported to the coordinator).
    Failed(String),
    /// The mission was cancelled, with the reason.
    Cancelled(String),
    /// The coordinator refused its hello.
    Refused(String),
}

impl Phase {
    /// Whether the robot has nothing more to do in this mission.
    pub fn is_final(&self) -> bool {
        matches!(
            self,
            Phase::Done | Phase::Failed(_) | Phase::Cancelled(_) | Phase::Refused(_)
        )
    }
}

/// Where the robot is at an adaptable task.
#[derive(Debug, Clone, PartialEq, Eq)]
enum Deciding {
    /// Told the coordinator, waiting for its go-ahead.
    Asked(String),
    /// The coordinator marked it decided: evaluate now.
    Cleared(String),
}

/// One robot host.
pub struct RobotHost {
    config: RobotConfig,
    endpoint: Box<dyn Endpoint>,
    link: RobotLink,
    view: Arc<WorldView>,
    knowledge: Arc<KnowledgeBase>,
    plugins: PluginStore,
    phase: Phase,
    mission: String,
    revision: PlanRevision,
    ready_sent: Option<PlanRevision>,
    coalition: BTreeMap<String, String>,
    skills: BTreeMap<String, String>,
    triggers: BTreeMap<String, TriggerRef>,
    /// The trigger handles, prepared when the robot reaches an adaptable task.
    trigger_handles: Triggers,
    sequencer: Sequencer,
    running: Option<(String, RegistrySkill)>,
    /// The skill of the running task, which draws the battery.
    drawing: Option<String>,
    battery: crate::battery::Battery,
    syncs: BTreeSet<SyncKey>,
    /// Every sync this robot sent, to send again to a lost receiver's replacement.
    sent: Vec<SyncKey>,
    /// The plan position its last heartbeat reported (a change is reported at once).
    reported: Option<PlanPosition>,
    /// Where it stopped when it was released (its heartbeats report it).
    released_at: Option<PlanPosition>,
    choices: BTreeMap<String, String>,
    environment: Vec<String>,
    deciding: Option<Deciding>,
    happenings: Vec<Happening>,
    ticks: u64,
    events: Vec<SimEvent>,
    /// What it does now, since when (its heartbeats carry it).
    activity: Tracker,
}

impl std::fmt::Debug for RobotHost {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("RobotHost")
            .field("robot", &self.config.id)
            .field("phase", &self.phase)
            .finish_non_exhaustive()
    }
}

impl RobotHost {
    /// A robot that talks on `endpoint` (its own bus address) and acts in
    /// the world through `link` (already connected), loading plugins through `host`.
    pub fn new(
        config: RobotConfig,
        endpoint: Box<dyn Endpoint>,
        link: RobotLink,
        host: Arc<PluginHost>,
    ) -> Self {
        let view = Arc::new(WorldView::new(&config.id, config.sensing));
        let knowledge = Arc::new(KnowledgeBase::default());
        let plugins = PluginStore::new(host);
        let trigger_handles =
            Triggers::new(plugins.registry().clone(), services(&knowledge, &view));
        Self {
            endpoint,
            link,
            view,
            knowledge,
            plugins,
            phase: Phase::Connecting,
            mission: String::new(),
            revision: 0,
            ready_sent: None,
            coalition: BTreeMap::new(),
            skills: BTreeMap::new(),
            triggers: BTreeMap::new(),
            trigger_handles,
            sequencer: Sequencer::default(),
            running: None,
            drawing: None,
            battery: crate::battery::Battery::new(config.battery),
            syncs: BTreeSet::new(),
            sent: Vec::new(),
            reported: None,
            released_at: None,
            choices: BTreeMap::new(),
            environment: Vec::new(),
            deciding: None,
            happenings: Vec::new(),
            ticks: 0,
            events: Vec::new(),
            activity: Tracker::default(),
            config,
        }
    }

    /// The robot's id.
    pub fn id(&self) -> &str {
        &self.config.id
    }

    /// Where the robot is in its life.
    pub fn phase(&self) -> &Phase {
        &self.phase
    }

    /// What the robot did so far, in order.
    pub fn happenings(&self) -> &[Happening] {
        &self.happenings
    }

    /// The robots it called through the fleet interface, as `(role, reason)`.
    pub fn calls(&self) -> Vec<(String, String)> {
        self.view.calls()
    }

    /// The adaptable task the robot is deciding (it told the coordinator and
    /// has not chosen yet), if any.
    pub fn deciding(&self) -> Option<&str> {
        match &self.deciding {
            Some(Deciding::Asked(task) | Deciding::Cleared(task)) => Some(task),
            None => None,
        }
    }

    /// Whether the robot knows the choice made at adaptable task `task`.
    pub fn knows_choice(&self, task: &str) -> bool {
        self.choices.contains_key(task)
    }

    /// The simulation step of the latest world state it received.
    pub fn world_step(&self) -> u64 {
        self.view.step()
    }

    /// The step length of the latest world state received (0 before any).
    pub fn world_dt(&self) -> f64 {
        self.view.dt()
    }

    /// The simulation link (e.g. to acknowledge a lock-step).
    pub fn link_mut(&mut self) -> &mut RobotLink {
        &mut self.link
    }

    /// One tick: world and messages in, plans advanced, commands and reports out.
    pub fn tick(&mut self) -> Result<(), RobotError> {
        let span = tracing::info_span!("robot", id = %self.config.id);
        let _entered = span.enter();
        self.receive_world()?;
        self.receive_messages()?;
        if self.phase == Phase::Connecting
            && self.ticks.is_multiple_of(self.config.hello_every.max(1))
        {
            self.hello()?;
        }
        if self.phase == Phase::Running {
            self.draw_battery()?;
        }
        if self.phase == Phase::Running {
            self.fetch_plugins()?;
            self.advance()?;
        }
        for command in self.view.take_commands() {
            self.link
                .send_command(command)
                .map_err(|source| RobotError::Link {
                    robot: self.config.id.clone(),
                    source,
                })?;
        }
        // A step taken is confirmed at once: a replacement starts after it.
        let moved = match (&self.phase, &self.reported) {
            (Phase::Running, Some(reported)) => {
                !self.sequencer.is_at(reported, self.running.is_some())
            }
            (Phase::Released, Some(reported)) => match &self.released_at {
                Some(at) => reported != at,
                None => *reported != PlanPosition::default(),
            },
            (Phase::Running | Phase::Released, None) => true,
            _ => false,
        };
        if !matches!(self.phase, Phase::Connecting | Phase::Refused(_))
            && (moved
                || self
                    .ticks
                    .is_multiple_of(self.config.heartbeat_every.max(1)))
        {
            self.heartbeat()?;
        }
        self.ticks += 1;
        Ok(())
    }

    fn receive_world(&mut self) -> Result<(), RobotError> {
        let view = self.view.clone();
        let link_error = |source| RobotError::Link {
            robot: self.config.id.clone(),
            source,
        };
        self.link
            .receive_world(|world| view.receive(world))
            .map_err(link_error)?;
        self.events.clear();
        self.link
            .receive_events(&mut self.events)
            .map_err(link_error)?;
        let environment = self.view.absorb(&self.events);
        for event in &environment {
            tracing::debug!(event = %event, "world event");
        }
        self.environment.extend(environment);
        Ok(())
    }

    fn bus_error(&self, source: BusError) -> RobotError {
        RobotError::Bus {
            robot: self.config.id.clone(),
            source,
        }
    }

    /// Sends; `false` when nobody listens at `to` (yet).
    fn send(&mut self, to: &Address, message: Message) -> Result<bool, RobotError> {
        match self.endpoint.send(to, &message) {
            Ok(()) => Ok(true),
            Err(BusError::NoReceiver(_)) => {
                tracing::debug!(to = %to, "nobody listens yet");
                Ok(false)
            }
            Err(e) => Err(self.bus_error(e)),
        }
    }

    fn report(&mut self, message: RobotToCoordinator) -> Result<bool, RobotError> {
        self.send(&Address::Coordinator, Message::RobotToCoordinator(message))
    }

    fn receive_messages(&mut self) -> Result<(), RobotError> {
        loop {
            match self.endpoint.try_receive() {
                Ok(Some(message)) => self.handle(message)?,
                Ok(None) => return Ok(()),
                Err(e @ BusError::Decode { .. }) => {
                    tracing::warn!("dropped a message: {e}");
                }
                Err(e) => return Err(self.bus_error(e)),
            }
        }
    }

    fn handle(&mut self, message: Message) -> Result<(), RobotError> {
        match message {
            Message::CoordinatorToRobot(m) => self.on_coordinator_message(m),
            Message::RobotToRobot(RobotToRobot::Sync(key)) => {
                if key.receiver == self.config.id {
                    self.syncs.insert(key);
                }
                Ok(())
            }
            Message::RobotToRobot(RobotToRobot::Choice {
                mission,
                task,
                alternative,
                from,
            }) => {
                if mission == self.mission || self.mission.is_empty() {
                    tracing::info!(task = %task, alternative = %alternative, from = %from, "learns the choice");
                    self.happenings.push(Happening::Learnt {
                        step: self.view.step(),
                        task: task.clone(),
                        alternative: alternative.clone(),
                    });
                    self.choices.insert(task, alternative);
                }
                Ok(())
            }
            Message::RobotToCoordinator(m) => {
                tracing::warn!("a robot-to-coordinator message reached a robot: {m:?}");
                Ok(())
            }
        }
    }

    fn on_coordinator_message(&mut self, message: CoordinatorToRobot) -> Result<(), RobotError> {
        match message {
            CoordinatorToRobot::Refused { reason } => {
                tracing::error!("the coordinator refused this robot: {reason}");
                self.phase = Phase::Refused(reason);
            }
            CoordinatorToRobot::Assign(assignment) => self.assign(assignment),
            CoordinatorToRobot::PlanUpdate {
                revision,
                alternatives,
                main,
                selections,
                triggers,
                skills,
                plugins,
                coalition,
            } => {
                tracing::info!(revision, "plan update");
                for (name, steps) in alternatives {
                    self.sequencer.set_alternative(&name, steps);
                }
                if let Some(main) = main {
                    self.sequencer.replace_main(main);
                    if self.phase == Phase::Released || self.phase == Phase::Done {
                        self.phase = Phase::Running;
                    }
                }
                for (task, (order, default)) in selections {
                    self.sequencer.set_selection(&task, order, default);
                }
                for (name, trigger) in triggers {
                    match trigger {
                        Some(t) => self.triggers.insert(name, t),
                        None => self.triggers.remove(&name),
                    };
                }
                self.skills.extend(skills);
                self.plugins.need(&plugins);
                self.coalition = coalition;
                self.revision = revision;
            }
            CoordinatorToRobot::Reassigned {
                role,
                lost,
                replacement,
                coalition,
            } => self.reassigned(&role, &lost, &replacement, coalition)?,
            CoordinatorToRobot::PluginOffer(offer) => {
                if let Err(reason) = self.plugins.accept(offer) {
                    self.fail(reason)?;
                }
            }
            CoordinatorToRobot::Decide { task } => {
                if self.deciding == Some(Deciding::Asked(task.clone())) {
                    self.deciding = Some(Deciding::Cleared(task));
                }
            }
            CoordinatorToRobot::Release { reason } => {
                if !self.phase.is_final() {
                    tracing::info!("released: {reason}");
                    self.released_at = Some(self.position());
                    self.stop_skill();
                    self.phase = Phase::Released;
                }
            }
            CoordinatorToRobot::Rejoin { mission } => self.rejoin(&mission)?,
            CoordinatorToRobot::Cancel { reason } => {
                if !self.phase.is_final() {
                    if self.phase == Phase::Released {
                        tracing::info!("the mission ended: {reason}");
                    } else {
                        tracing::warn!("mission cancelled: {reason}");
                    }
                    self.stop_skill();
                    self.sequencer.clear();
                    self.phase = Phase::Cancelled(reason);
                }
            }
        }
        Ok(())
    }

    fn assign(&mut self, a: Assignment) {
        if self.phase == Phase::Running && a.mission == self.mission && a.revision <= self.revision
        {
            return; // the answer to a repeated hello
        }
        tracing::info!(mission = %a.mission, role = %a.role, revision = a.revision, "assigned");
        self.mission = a.mission;
        self.revision = a.revision;
        self.coalition = a.coalition;
        self.skills = a.skills;
        self.triggers = a.triggers;
        self.trigger_handles.clear();
        self.knowledge.reset(a.knowledge);
        self.view.set_map(a.map);
        self.battery.set_mission(a.energy_per_s, a.min_battery_pct);
        self.plugins.need(&a.plugins);
        self.sequencer.assign(a.main, a.alternatives);
        if let Some(resume) = a.resume {
            tracing::info!(replaces = %resume.replaces, position = ?resume.position, "takes over a lost robot's plans");
            self.choices.extend(resume.choices);
            if !self.sequencer.resume(&resume.position) {
                tracing::warn!(position = ?resume.position, "the lost robot's position does not fit the plans; starting them from the top");
            }
        }
        self.reported = None;
        self.released_at = None;
        self.phase = Phase::Running;
    }

    /// Robot `lost` was lost and `replacement` plays `role` now: steps that
    /// named it name the replacement, and every sync sent to it is sent again.
    fn reassigned(
        &mut self,
        role: &str,
        lost: &str,
        replacement: &str,
        coalition: BTreeMap<String, String>,
    ) -> Result<(), RobotError> {
        tracing::info!(role, lost, replacement, "a role has a new robot");
        self.coalition = coalition;
        if replacement == self.config.id {
            return Ok(());
        }
        self.sequencer.rename(lost, replacement);
        let again: Vec<SyncKey> = self
            .sent
            .iter()
            .filter(|k| k.receiver == lost)
            .map(|k| SyncKey {
                receiver: replacement.to_string(),
                ..k.clone()
            })
            .collect();
        for key in again {
            self.sent.push(key.clone());
            if !self.send(
                &Address::robot(replacement.to_string()),
                Message::RobotToRobot(RobotToRobot::Sync(key)),
            )? {
                tracing::warn!(to = %replacement, "could not send a sync again: nobody listens");
            }
        }
        Ok(())
    }

    fn hello_message(&self) -> Hello {
        Hello {
            protocol_version: PROTOCOL_VERSION,
            robot: self.config.id.clone(),
            skills: self.config.skills.clone(),
            pose: self.view.pose().unwrap_or_default(),
            battery: self.config.battery,
            state: self.config.state.clone(),
        }
    }

    fn hello(&mut self) -> Result<(), RobotError> {
        let hello = self.hello_message();
        self.report(RobotToCoordinator::Hello(hello))?;
        Ok(())
    }

    /// Answers a resumed coordinator's `Rejoin`: where the robot is, what
    /// it holds and chose, and the adaptable task it waits at, if any.
    fn rejoin(&mut self, mission: &str) -> Result<(), RobotError> {
        let other_mission = !self.mission.is_empty() && mission != self.mission;
        if matches!(self.phase, Phase::Connecting | Phase::Refused(_)) || other_mission {
            return Ok(()); // its hello goes on, or it has no part in that mission
        }
        let role = match self.phase {
            Phase::Released => None,
            _ => self
                .coalition
                .iter()
                .find(|(_, robot)| **robot == self.config.id)
                .map(|(role, _)| role.clone()),
        };
        let failed = match &self.phase {
            Phase::Failed(reason) => Some(reason.clone()),
            Phase::Cancelled(reason) => Some(format!("cancelled: {reason}")),
            _ => None,
        };
        let deciding = match &self.deciding {
            Some(Deciding::Asked(task)) => Some(task.clone()),
            _ => None,
        };
        tracing::info!(
            revision = self.revision,
            ?deciding,
            "a resumed coordinator asked: rejoining"
        );
        let rejoin = adaptask_protocol::Rejoin {
            hello: self.hello_message(),
            mission: self.mission.clone(),
            role,
            revision: self.revision,
            ready: self.ready_sent == Some(self.revision),
            report: self.current_report(),
            choices: self.choices.clone(),
            deciding,
            done: self.phase == Phase::Done,
            failed,
        };
        self.report(RobotToCoordinator::Rejoined(Box::new(rejoin)))?;
        Ok(())
    }

    fn heartbeat(&mut self) -> Result<(), RobotError> {
        let report = self.current_report();
        self.reported = Some(report.position.clone());
        self.report(RobotToCoordinator::Heartbeat {
            robot: self.config.id.clone(),
            report,
        })?;
        Ok(())
    }

    /// What a heartbeat reports now.
    fn current_report(&mut self) -> RobotReport {
        RobotReport {
            step: self.view.step(),
            pose: self.view.pose().unwrap_or_default(),
            current: match &self.phase {
                Phase::Running => match (&self.running, &self.deciding) {
                    (Some((task, _)), _) => format!("task {task} (running)"),
                    // Its `Deciding` is not answered yet (the coordinator
                    // may be away): it waits and says so.
                    (None, Some(Deciding::Asked(task))) => {
                        format!("adaptable {task}: waits for the coordinator's Decide")
                    }
                    (None, _) => self.sequencer.describe(),
                },
                Phase::Released => "released".into(),
                Phase::Done => "done".into(),
                Phase::Failed(reason) => format!("failed: {reason}"),
                Phase::Cancelled(reason) => format!("cancelled: {reason}"),
                Phase::Connecting | Phase::Refused(_) => String::new(),
            },
            activity: match &self.phase {
                Phase::Running => self.activity.report(self.view.motion()),
                _ => Activity::default(),
            },
            position: self.position(),
            holds: self.view.holds(),
        }
    }

    /// How far it is in its plans: where it stopped, once released.
    fn position(&self) -> PlanPosition {
        match self.phase {
            Phase::Released => self.released_at.clone().unwrap_or_default(),
            _ => self.sequencer.position(self.running.is_some()),
        }
    }

    fn fetch_plugins(&mut self) -> Result<(), RobotError> {
        for sha256 in self.plugins.missing_hashes() {
            self.report(RobotToCoordinator::FetchPlugin {
                robot: self.config.id.clone(),
                sha256,
            })?;
        }
        if self.plugins.complete() && self.ready_sent != Some(self.revision) {
            let revision = self.revision;
            if self.report(RobotToCoordinator::Ready {
                robot: self.config.id.clone(),
                revision,
            })? {
                self.ready_sent = Some(revision);
            }
        }
        Ok(())
    }

    fn services(&self) -> Services {
        services(&self.knowledge, &self.view)
    }

    fn stop_skill(&mut self) {
        if let Some((task, mut skill)) = self.running.take()
            && let Err(e) = skill.halt()
        {
            tracing::warn!(task = %task, "halt failed: {e}");
        }
        self.view.halt();
    }

    /// Ends the robot's mission with `reason`, reported to the coordinator.
    /// The battery its running skill drew since the last tick; below the
    /// mission's minimum the robot stops where it is, idle, and reports
    /// that it cannot go on.
    fn draw_battery(&mut self) -> Result<(), RobotError> {
        let skill = self.running.as_ref().and(self.drawing.as_deref());
        let Some(reason) = self.battery.draw(self.view.step(), self.view.dt(), skill) else {
            return Ok(());
        };
        tracing::warn!("unable to go on: {reason}");
        self.released_at = Some(self.position());
        self.stop_skill();
        self.activity.clear(self.view.step());
        self.phase = Phase::Released;
        self.report(RobotToCoordinator::Unable {
            robot: self.config.id.clone(),
            reason,
            battery: self.battery.level(),
        })?;
        Ok(())
    }

    /// Its battery now, percent.
    pub fn battery(&self) -> f64 {
        self.battery.level()
    }

    fn fail(&mut self, reason: String) -> Result<(), RobotError> {
        tracing::error!("fails: {reason}");
        self.stop_skill();
        self.activity.clear(self.view.step());
        self.phase = Phase::Failed(reason.clone());
        self.report(RobotToCoordinator::Failed {
            robot: self.config.id.clone(),
            reason,
        })?;
        Ok(())
    }
}

/// The services a robot's plugins call: its knowledge and its view of the world.
fn services(knowledge: &Arc<KnowledgeBase>, view: &Arc<WorldView>) -> Services {
    Services {
        knowledge: knowledge.clone(),
        perception: view.clone(),
        motion: view.clone(),
        fleet: view.clone(),
        clock: view.clone(),
    }
}
