//! [`Coordinator`]: its configuration, the tick that drains the bus, the
//! watchdogs (heartbeats, time bound), the outcome, and sending.
//!
//! The coordinator owns no thread and names no bus backend: the driver
//! calls [`Coordinator::tick`] with the run's clock, and hands it deploys,
//! retracts and status requests between ticks. Everything it does is
//! single-threaded, so a robot's `Deciding` and a deploy are ordered: the one
//! handled first wins.

use std::collections::{BTreeMap, BTreeSet};
use std::fmt;
use std::sync::Arc;

use adaptask_mission::{MissionFolder, Plans, RunningMission};
use adaptask_plugin_host::PluginHost;
use adaptask_protocol::{
    Address, BusError, CoordinatorToRobot, Endpoint, Message, PlanRevision, PluginRef,
};
use serde::{Deserialize, Serialize};

use crate::catalog::PluginCatalog;
use crate::distribution::Outgoing;
use crate::error::CoordinatorError;
use crate::inventory::{Inventory, RobotPhase};
use crate::log::{LogBook, LogLevel, LogLine};

/// Everything the coordinator of one run needs.
#[derive(Debug, Clone)]
pub struct CoordinatorConfig {
    /// The mission folder (alternatives already filtered, e.g. by `run --without`).
    pub folder: MissionFolder,
    /// Plugin name → component bytes, for every plugin the plans may name.
    pub catalog: PluginCatalog,
    /// Facts given to every robot's knowledge base (e.g. clinical records).
    pub knowledge: BTreeMap<String, String>,
    /// Robots whose hello the coordinator waits for before forming the coalition.
    pub expected_robots: Vec<String>,
    /// A coalition robot silent this long (by the `now_s` clock) is lost.
    pub heartbeat_timeout_s: f64,
    /// Simulation step length: reported steps × `dt_s` are checked against
    /// the mission's `time_bound_s`.
    pub dt_s: f64,
    /// Adaptable tasks decided before the coalition was formed
    /// (`--decide-early`): they count as decided from the start, and a
    /// deploy into one is refused ([`crate::DeployError::DecidedEarly`]).
    pub decided_early: BTreeSet<String>,
}

/// How the mission ended.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
#[serde(tag = "outcome", rename_all = "snake_case")]
pub enum Outcome {
    /// Every coalition robot ran its main plan to the end.
    Completed,
    /// The mission failed (or was cancelled).
    Failed {
        /// Why.
        reason: String,
    },
}

impl fmt::Display for Outcome {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Outcome::Completed => f.write_str("completed"),
            Outcome::Failed { reason } => write!(f, "failed: {reason}"),
        }
    }
}

/// Before the coalition is formed the coordinator holds the folder; after,
/// the running mission (which owns it, with every deployed alternative).
#[derive(Debug)]
pub(crate) enum Stage {
    Forming(Box<MissionFolder>),
    Running(Box<RunningMission>),
}

/// What the robot deciding an adaptable task reported (as journaled).
pub(crate) type Decision = crate::journal::JournaledDecision;

/// The coordinator of one run: inventory, coalition, distribution of plans
/// and plugins, hot deployment, and the mission's outcome.
pub struct Coordinator {
    pub(crate) stage: Stage,
    pub(crate) catalog: PluginCatalog,
    pub(crate) knowledge: BTreeMap<String, String>,
    pub(crate) expected: Vec<String>,
    pub(crate) heartbeat_timeout_s: f64,
    pub(crate) dt_s: f64,
    pub(crate) endpoint: Box<dyn Endpoint>,
    pub(crate) host: Arc<PluginHost>,
    pub(crate) inventory: Inventory,
    pub(crate) outcome: Option<Outcome>,
    /// Adaptable tasks decided at synthesis time (`--decide-early`).
    pub(crate) decided_early: BTreeSet<String>,
    /// Adaptable task → the robot that said it is deciding it.
    pub(crate) deciding: BTreeMap<String, String>,
    /// Adaptable task → what was decided.
    pub(crate) decisions: BTreeMap<String, Decision>,
    /// SHA-256 → the ref it was offered under (a fetch must name one of these).
    pub(crate) offered: BTreeMap<String, PluginRef>,
    pub(crate) log: LogBook,
    pub(crate) now_s: f64,
    /// The largest simulation step any robot reported.
    pub(crate) max_step: u64,
    /// `run --explain`: name every robot's activity this often (simulated s).
    pub(crate) explain_every_s: Option<f64>,
    /// The simulated time of the next explain lines.
    pub(crate) next_explain_s: f64,
    /// Plugins given with a deploy whose newest version it brought, by name.
    pub(crate) deployed_plugins: BTreeSet<String>,
    /// Roles handed back to a robot that came back (`reconcile: keep-original`).
    pub(crate) handovers: Vec<crate::replacement::Handover>,
    /// Where accepted changes, the coalition and decisions are kept (`--state`).
    pub(crate) journal: Option<crate::journal::Journal>,
    /// The coalition (role → robot) last written to the journal.
    pub(crate) journaled_roles: BTreeMap<String, String>,
    /// A coordinator resumed mid-mission waiting for its robots to rejoin.
    pub(crate) rejoining: Option<crate::rejoin::Rejoining>,
    /// Whether every coalition robot rejoined, once the wait ended.
    pub(crate) reconciled: Option<bool>,
    pub(crate) span: tracing::Span,
}

impl fmt::Debug for Coordinator {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_struct("Coordinator")
            .field("mission", &self.folder().mission.name)
            .field("outcome", &self.outcome)
            .finish_non_exhaustive()
    }
}

impl Coordinator {
    /// A coordinator for `config`, talking over `endpoint` (the coordinator's
    /// address), checking deployed plugins with `host`.
    pub fn new(
        config: CoordinatorConfig,
        endpoint: Box<dyn Endpoint>,
        host: Arc<PluginHost>,
    ) -> Result<Self, CoordinatorError> {
        let folder = config.folder;
        for robot in &config.expected_robots {
            if folder.robot(robot).is_none() {
                return Err(CoordinatorError::UnknownExpectedRobot {
                    robot: robot.clone(),
                    mission: folder.mission.name.clone(),
                    known: robot_list(&folder),
                });
            }
        }
        let positive = |setting, value: f64| {
            if value > 0.0 && value.is_finite() {
                Ok(())
            } else {
                Err(CoordinatorError::InvalidConfig {
                    setting,
                    expected: "a positive number of seconds",
                    value,
                })
            }
        };
        positive("heartbeat_timeout_s", config.heartbeat_timeout_s)?;
        positive("dt_s", config.dt_s)?;
        let span = tracing::info_span!("mission", mission = %folder.mission.name);
        Ok(Self {
            stage: Stage::Forming(Box::new(folder)),
            catalog: config.catalog,
            knowledge: config.knowledge,
            expected: config.expected_robots,
            heartbeat_timeout_s: config.heartbeat_timeout_s,
            dt_s: config.dt_s,
            endpoint,
            host,
            inventory: Inventory::default(),
            outcome: None,
            decided_early: config.decided_early,
            deciding: BTreeMap::new(),
            decisions: BTreeMap::new(),
            offered: BTreeMap::new(),
            log: LogBook::default(),
            now_s: 0.0,
            max_step: 0,
            explain_every_s: None,
            next_explain_s: 0.0,
            deployed_plugins: BTreeSet::new(),
            handovers: Vec::new(),
            journal: None,
            journaled_roles: BTreeMap::new(),
            rejoining: None,
            reconciled: None,
            span,
        })
    }

    /// Drains the endpoint and handles every message; forms the coalition
    /// once every expected robot said hello; then checks the heartbeats and
    /// the time bound. `now_s` is the run's clock (simulation time in the
    /// deterministic embedded run, wall seconds since start across processes).
    pub fn tick(&mut self, now_s: f64) -> Result<(), CoordinatorError> {
        let span = self.span.clone();
        let _entered = span.enter();
        self.now_s = now_s;
        loop {
            match self.endpoint.try_receive() {
                Ok(Some(message)) => self.on_message(message),
                Ok(None) => break,
                Err(BusError::Decode { address, source }) => self.warn(
                    None,
                    format!("dropped a message to {address} that could not be decoded: {source}"),
                ),
                Err(other) => return Err(other.into()),
            }
        }
        self.start_rejoining();
        self.try_form();
        self.watch();
        self.journal_coalition();
        self.rejoin_gone();
        self.explain_due();
        Ok(())
    }

    /// Blocks until a message arrives or `timeout` passes (woken by the bus,
    /// never spinning), handles it, then ticks as [`Coordinator::tick`] does.
    /// For a real-time driver that has nothing else to wait on.
    pub fn wait_and_tick(
        &mut self,
        timeout: std::time::Duration,
        now_s: impl Fn() -> f64,
    ) -> Result<(), CoordinatorError> {
        let first = match self.endpoint.receive_timeout(timeout) {
            Ok(message) => message,
            Err(BusError::Decode { address, source }) => {
                self.warn(
                    None,
                    format!("dropped a message to {address} that could not be decoded: {source}"),
                );
                None
            }
            Err(other) => return Err(other.into()),
        };
        if let Some(message) = first {
            let span = self.span.clone();
            let _entered = span.enter();
            self.now_s = now_s();
            self.on_message(message);
        }
        self.tick(now_s())
    }

    /// How the mission ended, once it has.
    pub fn outcome(&self) -> Option<&Outcome> {
        self.outcome.as_ref()
    }

    /// The user interrupted the run: `Cancel` to every robot, outcome failed
    /// with `cancelled: <reason>` (unless the mission had already ended).
    pub fn cancel(&mut self, reason: &str) {
        let span = self.span.clone();
        let _entered = span.enter();
        let robots: Vec<String> = self.inventory.iter().map(|(id, _)| id.clone()).collect();
        if self.outcome.is_none() {
            let reason = format!("cancelled: {reason}");
            self.info(None, format!("mission failed: {reason}"));
            self.outcome = Some(Outcome::Failed { reason });
        }
        for robot in robots {
            self.send(
                &robot,
                CoordinatorToRobot::Cancel {
                    reason: format!("cancelled: {reason}"),
                },
            );
        }
    }

    /// The live-log lines written since the last call (oldest first). The
    /// same lines are `tracing` events ([`crate::log`]): print one or the other.
    pub fn log(&mut self) -> Vec<LogLine> {
        self.log.take()
    }

    /// The live log's lines numbered `seq` and after (numbered from 0, the
    /// newest [`crate::log::LOG_CAPACITY`] kept), and the number after the
    /// last: for a reader of its own, such as the dashboard; it does not
    /// change what [`Coordinator::log`] hands out.
    pub fn log_from(&self, seq: u64) -> (Vec<LogLine>, u64) {
        self.log.from(seq)
    }

    /// The mission folder with every alternative deployed so far.
    pub fn folder(&self) -> &MissionFolder {
        match &self.stage {
            Stage::Forming(folder) => folder,
            Stage::Running(running) => running.folder(),
        }
    }

    /// The current local plans, once the coalition is formed.
    pub fn plans(&self) -> Option<&Plans> {
        match &self.stage {
            Stage::Forming(_) => None,
            Stage::Running(running) => Some(running.plans()),
        }
    }

    /// The coalition with each role's winning estimate, once it is formed.
    pub fn coalition(&self) -> Option<&adaptask_mission::Coalition> {
        self.running().map(RunningMission::coalition)
    }

    /// Where robot `robot` stands, if it said hello.
    pub fn phase(&self, robot: &str) -> Option<RobotPhase> {
        self.inventory.get(robot).map(|r| r.phase)
    }

    /// The robot ids that play a role and have not finished it (assigned).
    pub fn assigned_robots(&self) -> Vec<String> {
        self.inventory.in_phase(RobotPhase::Assigned)
    }

    /// The plugin catalog (every version deployed so far).
    pub fn catalog(&self) -> &PluginCatalog {
        &self.catalog
    }

    /// Whether every robot of the coalition holds the latest revision of its
    /// plans (said `Ready` with it). False before the coalition is formed.
    pub fn all_ready(&self) -> bool {
        let Some(plans) = self.plans() else {
            return false;
        };
        plans.robots.iter().all(|r| {
            self.inventory
                .get(&r.robot)
                .is_some_and(|rec| rec.ready == Some(rec.revision))
        })
    }

    /// Whether adaptable task `task` was marked decided, and the alternative
    /// chosen there once the deciding robot reported it (cheap, for drivers
    /// and benchmarks; [`Coordinator::status`] has the full picture).
    pub fn decision(&self, task: &str) -> (bool, Option<&str>) {
        let decision = self.decisions.get(task);
        (
            self.deciding.contains_key(task) || decision.is_some(),
            decision.and_then(|d| d.alternative.as_deref()),
        )
    }

    /// Every adaptable task decided so far, by name, with what was decided
    /// (the robot, its choice and every trigger's answer).
    pub fn decisions(&self) -> &BTreeMap<String, crate::journal::JournaledDecision> {
        &self.decisions
    }

    /// Whether robot `robot` holds the latest revision of the plans sent to it.
    pub fn is_ready(&self, robot: &str) -> bool {
        self.inventory
            .get(robot)
            .is_some_and(|r| r.revision > 0 && r.ready == Some(r.revision))
    }

    /// The run's clock when robot `robot` last said it holds its plans.
    pub fn ready_at_s(&self, robot: &str) -> Option<f64> {
        self.inventory.get(robot).and_then(|r| r.ready_at_s)
    }

    /// Simulated seconds: the largest step a robot reported × the step length.
    pub fn sim_time_s(&self) -> f64 {
        self.max_step as f64 * self.dt_s
    }

    /// The running mission, or why a change cannot be made now.
    pub(crate) fn running(&self) -> Option<&RunningMission> {
        match &self.stage {
            Stage::Forming(_) => None,
            Stage::Running(running) => Some(running),
        }
    }

    /// Sends `message` to `robot`. A robot that does not listen is logged
    /// (it is lost only by its heartbeat); any other failure to reach a
    /// coalition robot fails the mission.
    pub(crate) fn send(&mut self, robot: &str, message: CoordinatorToRobot) {
        self.send_or_log(robot, message, true);
    }

    /// Sends `message` to `robot`, like [`Coordinator::send`], but a robot
    /// that does not listen is only a debug event (a question to every
    /// robot of `robots.yaml`, some of which may not run).
    pub(crate) fn send_quietly(&mut self, robot: &str, message: CoordinatorToRobot) {
        self.send_or_log(robot, message, false);
    }

    fn send_or_log(&mut self, robot: &str, message: CoordinatorToRobot, loud: bool) {
        let to = Address::robot(robot);
        match self
            .endpoint
            .send(&to, &Message::CoordinatorToRobot(message))
        {
            Ok(()) => {}
            Err(BusError::NoReceiver(_)) if !loud => {
                tracing::debug!(robot, "does not listen; message dropped");
            }
            Err(BusError::NoReceiver(_)) => self.warn(
                Some(robot),
                "does not listen; message dropped (a robot that stays silent is lost by its heartbeat)".to_string(),
            ),
            Err(error) => {
                self.warn(Some(robot), format!("cannot be sent to: {error}"));
                let assigned = self
                    .inventory
                    .get(robot)
                    .is_some_and(|r| r.phase == RobotPhase::Assigned);
                if assigned {
                    self.fail(format!("cannot reach robot `{robot}`: {error}"), Some(robot));
                }
            }
        }
    }

    /// Sends a plan message, raising the robot's revision; returns the revision.
    pub(crate) fn dispatch(&mut self, out: Outgoing) -> PlanRevision {
        let now_s = self.now_s;
        let Some(record) = self.inventory.get_mut(&out.robot) else {
            return 0;
        };
        record.revision += 1;
        let revision = record.revision;
        record.plugins.clone_from(&out.plugins);
        if let crate::distribution::Body::Assign(assignment) = &out.body {
            record.phase = RobotPhase::Assigned;
            record.role = Some(assignment.role.clone());
            record.report.current = format!("assigned as {}", assignment.role);
            // The heartbeat watch starts now.
            record.last_seen_s = now_s;
        }
        for plugin in &out.plugins {
            self.offered.insert(plugin.sha256.clone(), plugin.clone());
        }
        let robot = out.robot.clone();
        self.send(&robot, out.message(revision));
        revision
    }

    /// Ends the mission as failed (the first outcome wins) and cancels
    /// every robot still going but `except`.
    pub(crate) fn fail(&mut self, reason: String, except: Option<&str>) {
        if self.outcome.is_some() {
            return;
        }
        self.warn(None, format!("mission failed: {reason}"));
        self.outcome = Some(Outcome::Failed {
            reason: reason.clone(),
        });
        self.cancel_going(&format!("mission failed: {reason}"), except);
    }

    /// Ends the mission as completed and stops the robots that were not needed.
    pub(crate) fn complete(&mut self) {
        if self.outcome.is_some() {
            return;
        }
        self.info(None, "mission completed".to_string());
        self.outcome = Some(Outcome::Completed);
        self.cancel_going("the mission completed", None);
    }

    /// `Cancel` to every robot that said hello and is not done or failed.
    fn cancel_going(&mut self, reason: &str, except: Option<&str>) {
        let going: Vec<String> = self
            .inventory
            .iter()
            .filter(|(id, r)| {
                Some(id.as_str()) != except
                    && matches!(
                        r.phase,
                        RobotPhase::Waiting | RobotPhase::Assigned | RobotPhase::Released
                    )
            })
            .map(|(id, _)| id.clone())
            .collect();
        for robot in going {
            self.send(
                &robot,
                CoordinatorToRobot::Cancel {
                    reason: reason.to_string(),
                },
            );
        }
    }

    /// The transport says robot `robot` is gone (its presence ended: the
    /// process died, or it was frozen or cut off for a whole lease). A
    /// coalition robot that had not finished is lost, as when its
    /// heartbeats stop: replaced under the mission's `on_robot_loss`, else
    /// the mission fails, naming its last report. Any other robot is only
    /// logged. `why` says how the transport knew.
    pub fn robot_left(&mut self, robot: &str, why: &str) {
        let span = self.span.clone();
        let _entered = span.enter();
        let Some(record) = self.inventory.get(robot) else {
            return;
        };
        if self.outcome.is_some() || record.phase != RobotPhase::Assigned {
            self.info(Some(robot), format!("left the mission ({why})"));
            return;
        }
        self.lose(robot, why);
    }

    /// The heartbeat watch and the time bound.
    fn watch(&mut self) {
        if self.outcome.is_some() || self.running().is_none() {
            return;
        }
        let running_s = self
            .loss_policy()
            .map_or(self.heartbeat_timeout_s, |p| p.lost_after_s);
        if let Some((robot, silence)) = self.inventory.lost(
            self.now_s,
            running_s,
            self.heartbeat_timeout_s.max(running_s),
        ) {
            self.lose(&robot, &format!("no heartbeat for {silence:.1} s"));
            return;
        }
        if let Some(bound) = self.folder().mission.limits.time_bound_s {
            let elapsed = self.max_step as f64 * self.dt_s;
            if elapsed > bound {
                let states = self.activities().join("; ");
                self.fail(
                    format!(
                        "time bound of {bound} s exceeded (a robot reported step {}, {elapsed:.2} s): {states}",
                        self.max_step
                    ),
                    None,
                );
            }
        }
    }

    /// A line of the live log (a `tracing` event at info).
    pub(crate) fn info(&mut self, robot: Option<&str>, text: String) {
        self.line(robot, LogLevel::Info, tracing::Level::INFO, text);
    }

    /// A line of the live log that robot hosts report themselves too (a `tracing` event at debug).
    pub(crate) fn progress(&mut self, robot: Option<&str>, text: String) {
        self.line(robot, LogLevel::Info, tracing::Level::DEBUG, text);
    }

    /// A warning line of the live log (a `tracing` event at warn).
    pub(crate) fn warn(&mut self, robot: Option<&str>, text: String) {
        self.line(robot, LogLevel::Warn, tracing::Level::WARN, text);
    }

    fn line(&mut self, robot: Option<&str>, level: LogLevel, trace: tracing::Level, text: String) {
        // The event's parent is explicit, so a mission-wide line handled
        // while a robot's span is entered is not shown as that robot's.
        let robot_span = robot
            .and_then(|r| self.inventory.get(r))
            .map(|r| r.span.clone());
        // A robot without a span (refused at hello) is named in the text.
        let shown = match (robot, &robot_span) {
            (Some(robot), None) => format!("{robot}: {text}"),
            _ => text.clone(),
        };
        let parent = robot_span.unwrap_or_else(|| self.span.clone());
        match trace {
            tracing::Level::WARN => {
                tracing::warn!(target: "adaptask_coordinator::log", parent: &parent, "{shown}")
            }
            tracing::Level::INFO => {
                tracing::info!(target: "adaptask_coordinator::log", parent: &parent, "{shown}")
            }
            _ => tracing::debug!(target: "adaptask_coordinator::log", parent: &parent, "{shown}"),
        }
        self.log.push(self.now_s, robot, level, text);
    }
}

/// The robots of `robots.yaml`, comma separated.
pub(crate) fn robot_list(folder: &MissionFolder) -> String {
    folder
        .robots
        .iter()
        .map(|r| r.id.as_str())
        .collect::<Vec<_>>()
        .join(", ")
}
