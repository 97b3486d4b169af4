//! [`CoordinatorService`]: the coordinator of a distributed run. Its Zenoh
//! session is the router every other participant connects to; it learns of
//! robots' arrivals and departures from their liveliness tokens, keeps
//! heartbeats for progress (and as a backstop), publishes its status on
//! `adaptask/<m>/status`, and tells the simulator when its clock may start.

use std::sync::Arc;
use std::time::{Duration, Instant};

use adaptask_coordinator::control::{ControlCall, ControlReply};
use adaptask_coordinator::{ControlCalls, Coordinator, DeployRequest, Outcome, Status};
use adaptask_plugin_host::{HostConfig, PluginHost};
use adaptask_protocol::{Address, Bus};
use adaptask_zenoh::control::{ControlQueryable, RemoteRequest};
use adaptask_zenoh::{Presence, PresenceWatch, SessionConfig, StatusPublisher, ZenohBus, keys};

use crate::config::RunConfig;
use crate::embedded::{build_world, load_mission_with, scenario_robots, start_coordinator};
use crate::error::RunError;
use crate::plugins::run_plugins;

/// How long the coordinator blocks on its bus endpoint when nothing arrives.
const IDLE_WAIT: Duration = Duration::from_millis(2);
/// How long the coordinator stays up after the outcome for the other
/// participants to take it and leave.
const LINGER: Duration = Duration::from_secs(5);

/// What the coordinator service is told.
#[derive(Debug, Clone)]
pub struct CoordinatorServiceConfig {
    /// The run (mission folder, scenario: the robots expected and the clinical records).
    pub run: RunConfig,
    /// Its router session.
    pub session: SessionConfig,
    /// Wall seconds without a heartbeat after which a robot counts as lost
    /// (a backstop: presence sees a dead or cut-off robot within a lease).
    pub heartbeat_timeout_s: f64,
    /// Who may deploy and retract over Zenoh: the operators named on the
    /// coordinator, whose certificates access control checks. `None` (no
    /// certificates): nobody; status is open to every participant.
    pub operators: Option<Vec<String>>,
}

/// How a distributed run ended.
#[derive(Debug, Clone, PartialEq)]
pub struct ServiceReport {
    /// The outcome (`None`: stopped before one).
    pub outcome: Option<Outcome>,
    /// The coordinator's last status.
    pub status: Status,
    /// Wall time from the start of the service.
    pub wall: Duration,
}

/// The coordinator, its router and what it publishes.
pub struct CoordinatorService {
    coordinator: Coordinator,
    mission: String,
    robots: Vec<String>,
    presence: PresenceWatch,
    status: StatusPublisher,
    control: ControlQueryable,
    operators: Option<Vec<String>>,
    clock_started: bool,
    started: Instant,
    /// Last: what was declared on it goes first (it closes with its last handle).
    session: adaptask_zenoh::Session,
}

impl std::fmt::Debug for CoordinatorService {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("CoordinatorService")
            .field("mission", &self.mission)
            .finish_non_exhaustive()
    }
}

impl CoordinatorService {
    /// Loads the mission, opens the router and the coordinator's endpoint.
    pub fn start(config: &CoordinatorServiceConfig) -> Result<Self, RunError> {
        let run = &config.run;
        let plugins = run_plugins(run)?;
        let folder = load_mission_with(run, &plugins)?;
        let mission = folder.mission.name.clone();
        if !keys::valid_segment(&mission) {
            return Err(RunError::Process(format!(
                "mission name `{mission}` cannot be a Zenoh key segment (no `/ * $ ? #` or spaces)"
            )));
        }
        let world = build_world(run)?;
        let robots = scenario_robots(&folder, &world);
        let host = Arc::new(
            PluginHost::new(HostConfig {
                cache_dir: run.cache_dir.clone(),
                ..HostConfig::default()
            })
            .map_err(|e| RunError::PluginHost(e.to_string()))?,
        );
        plugins
            .check(&folder, &host)
            .map_err(|errors| RunError::Mission(errors.to_string()))?;
        let (folder, early) = crate::decide_early::apply(run, folder, &plugins, &world, &host)?;
        let session = config.session.open()?;
        let bus = ZenohBus::new(session.clone(), &mission);
        let endpoint = bus.open(&Address::Coordinator).map_err(|e| match e {
            adaptask_protocol::BusError::AddressInUse(_) => RunError::Process(format!(
                "another coordinator of mission `{mission}` is reachable from this router"
            )),
            other => other.into(),
        })?;
        let presence = PresenceWatch::open(&session, &mission)?;
        let status = StatusPublisher::open(&session, &mission)?;
        let control = ControlQueryable::open(&session, &mission)?;
        let coordinator = start_coordinator(
            &folder,
            &plugins,
            early.as_ref(),
            &world,
            &robots,
            config.heartbeat_timeout_s,
            endpoint,
            host,
            config.run.journal.as_ref(),
        )?;
        Ok(Self {
            coordinator,
            session,
            mission,
            robots,
            presence,
            status,
            control,
            operators: config.operators.clone(),
            clock_started: false,
            started: Instant::now(),
        })
    }

    /// The mission's name (the second segment of its keys).
    pub fn mission(&self) -> &str {
        &self.mission
    }

    /// The robots the scenario expects, by id.
    pub fn robots(&self) -> &[String] {
        &self.robots
    }

    /// The coordinator (deploy, retract, status).
    pub fn coordinator(&mut self) -> &mut Coordinator {
        &mut self.coordinator
    }

    /// The router session (for the tests and the launcher).
    pub fn session(&self) -> &adaptask_zenoh::Session {
        &self.session
    }

    /// Waits briefly for a bus message, handles what arrived, notes
    /// departures, starts the simulator's clock once the coalition holds its
    /// plans, publishes the status, answers control calls.
    pub fn tick(&mut self, control: Option<&ControlCalls>) -> Result<(), RunError> {
        let started = self.started;
        self.coordinator
            .wait_and_tick(IDLE_WAIT, || started.elapsed().as_secs_f64())
            .map_err(|e| RunError::Coordinator(e.to_string()))?;
        crate::log_clock::set_sim_time(self.coordinator.sim_time_s());
        for change in self.presence.poll() {
            match change {
                Presence::Arrived(name) => tracing::debug!(participant = %name, "arrived"),
                Presence::Left(name) if name == keys::SIMULATOR => {
                    if self.coordinator.outcome().is_none() {
                        self.coordinator.cancel("the simulator left the mission");
                    }
                }
                Presence::Left(name) => self.coordinator.robot_left(
                    &name,
                    "its Zenoh session ended (liveliness token withdrawn)",
                ),
            }
        }
        if !self.clock_started
            && (self.coordinator.all_ready() || self.coordinator.outcome().is_some())
        {
            self.clock_started = true;
            self.status.start_clock();
        }
        let ended = self.coordinator.outcome().is_some();
        if self.status.due() || ended {
            self.status.publish(&self.coordinator.status())?;
        }
        if let Some(calls) = control {
            while let Some((call, responder)) = calls.try_next() {
                responder.reply(self.coordinator.answer(call));
            }
        }
        self.answer_remote();
        Ok(())
    }

    /// Answers the operators' requests that came over Zenoh.
    fn answer_remote(&mut self) {
        while let Some(incoming) = self.control.try_next() {
            let reply = match &incoming.request {
                Err(reason) => ControlReply::Error {
                    message: reason.clone(),
                },
                Ok(request) if request.changes() && !self.may_change(&incoming.operator) => {
                    ControlReply::Error {
                        message: match &self.operators {
                            None => "deploy and retract over Zenoh need an operator certificate: run the coordinator with --certs and --operator NAME".to_string(),
                            Some(_) => format!("`{}` is not an operator of this mission", incoming.operator),
                        },
                    }
                }
                Ok(request) => {
                    let call = match request.clone() {
                        RemoteRequest::Deploy {
                            path,
                            yaml,
                            plugins,
                        } => ControlCall::Deploy(DeployRequest {
                            path: path.into(),
                            yaml,
                            plugins,
                        }),
                        RemoteRequest::Retract { alternative } => ControlCall::Retract(alternative),
                        RemoteRequest::Status => ControlCall::Status,
                    };
                    tracing::info!(operator = %incoming.operator, "control request over Zenoh");
                    self.coordinator.answer(call)
                }
            };
            let json = serde_json::to_string(&reply).unwrap_or_else(|e| {
                format!(r#"{{"reply":"error","message":"cannot write the reply: {e}"}}"#)
            });
            if let Err(e) = incoming.reply(json) {
                tracing::warn!("cannot answer a control request: {e}");
            }
        }
    }

    /// Whether `operator` may deploy and retract.
    fn may_change(&self, operator: &str) -> bool {
        self.operators
            .as_ref()
            .is_some_and(|names| names.iter().any(|n| n == operator))
    }

    /// Ticks until the mission ends or `max_wall` passes, then stays up
    /// (still routing) until every other participant left or [`LINGER`] passed.
    pub fn run(
        &mut self,
        max_wall: Duration,
        control: Option<&ControlCalls>,
        watch: Option<&mut crate::watch::FolderWatch>,
    ) -> Result<ServiceReport, RunError> {
        self.run_observed(max_wall, control, watch, &mut |_| {})
    }

    /// [`CoordinatorService::run`], handing the coordinator to `observe`
    /// after every tick (the dashboard publishes its frames there).
    pub fn run_observed(
        &mut self,
        max_wall: Duration,
        control: Option<&ControlCalls>,
        mut watch: Option<&mut crate::watch::FolderWatch>,
        observe: &mut dyn FnMut(&mut Coordinator),
    ) -> Result<ServiceReport, RunError> {
        while self.coordinator.outcome().is_none() && self.started.elapsed() < max_wall {
            self.tick(control)?;
            if let Some(watch) = watch.as_deref_mut() {
                watch.apply(&mut self.coordinator);
            }
            observe(&mut self.coordinator);
        }
        if self.coordinator.outcome().is_none() {
            self.coordinator.cancel(&format!(
                "no outcome after {} s of wall time",
                max_wall.as_secs()
            ));
        }
        let report = ServiceReport {
            outcome: self.coordinator.outcome().cloned(),
            status: self.coordinator.status(),
            wall: self.started.elapsed(),
        };
        let until = Instant::now() + LINGER;
        while Instant::now() < until && self.others_present()? {
            self.tick(None)?;
        }
        Ok(report)
    }

    /// A watcher of the world states the mission's simulator publishes.
    pub fn world_watch(&self) -> Result<adaptask_zenoh::WorldWatch, RunError> {
        Ok(adaptask_zenoh::WorldWatch::open(
            &self.session,
            &self.mission,
        )?)
    }

    /// Whether any participant besides the coordinator holds a token.
    fn others_present(&self) -> Result<bool, RunError> {
        let present = adaptask_zenoh::presence::present(
            &self.session,
            &self.mission,
            Duration::from_millis(100),
        )?;
        Ok(present.iter().any(|name| name != keys::COORDINATOR))
    }
}
