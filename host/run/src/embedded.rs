//! [`EmbeddedRun`]: coordinator, robot hosts and simulator in one process,
//! driven in lock step over the in-process bus and simulation link.
//!
//! One [`EmbeddedRun::step`] is one simulation step: the simulator applies
//! the commands it received, steps and publishes; then every robot (by id)
//! ticks; then the coordinator ticks on simulated time. The order is fixed
//! and nothing reads the wall clock, so a run is deterministic: the same
//! mission, scenario and seed give the same trace.

use std::collections::BTreeMap;
use std::sync::Arc;
use std::time::{Duration, Instant};

use adaptask_coordinator::{Coordinator, CoordinatorConfig, Journal, JournalOptions, Outcome};
use adaptask_mission::MissionFolder;
use adaptask_plugin_host::{HostConfig, PluginHost};
use adaptask_protocol::{Address, Bus, InProcessBus, Tap};
use adaptask_robot::{Happening, RobotConfig, RobotHost, SensingNoise};
use adaptask_sim::{Server, World, world_spec};
use adaptask_sim_ipc::in_process_link;

use crate::config::{Pace, RunConfig};
use crate::decide_early::EarlyDecision;
use crate::error::RunError;
use crate::knowledge::clinical_records;
use crate::observe::StepObserver;
use crate::plugins::{MissionPlugins, run_plugins};
use crate::report::RunReport;

/// Steps run after the outcome is known, so that cancellations reach every robot.
const SETTLE_STEPS: u64 = 3;

/// A mission running in this process.
pub struct EmbeddedRun {
    world: World,
    server: Server,
    robots: Vec<RobotHost>,
    /// Always set, but while [`EmbeddedRun::restart_coordinator`] replaces it.
    coordinator: Option<Coordinator>,
    /// What a coordinator restarted in process is started from.
    setup: CoordinatorSetup,
    host: Arc<PluginHost>,
    pace: Pace,
    started: Instant,
    steps: u64,
    early: Option<EarlyDecision>,
    /// What the robot hosts dropped by [`EmbeddedRun::drop_robot`] did, by id.
    dropped: BTreeMap<String, Vec<Happening>>,
    /// Robot hosts that do not tick now ([`EmbeddedRun::freeze_robot`]).
    frozen: std::collections::BTreeSet<String>,
    /// What watches the run ([`EmbeddedRun::observe`]).
    observers: Vec<Box<dyn StepObserver>>,
}

/// What the run's coordinator was started from, to start it again.
struct CoordinatorSetup {
    bus: InProcessBus,
    /// Every endpoint of the run is opened through it; on while observed.
    tap: Tap,
    folder: MissionFolder,
    plugins: Arc<MissionPlugins>,
    robots: Vec<String>,
    heartbeat_timeout_s: f64,
    journal: Option<JournalOptions>,
}

impl std::fmt::Debug for EmbeddedRun {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("EmbeddedRun")
            .field("steps", &self.steps)
            .finish_non_exhaustive()
    }
}

/// Loads the mission folder and its plugins ([`run_plugins`]), checks the
/// plugins it names by name and declared world
/// ([`MissionPlugins::check_names`]), and drops the alternatives named by
/// `without`.
pub fn load_mission(config: &RunConfig) -> Result<MissionFolder, RunError> {
    let plugins = run_plugins(config)?;
    load_mission_with(config, &plugins)
}

/// [`load_mission`] with the run's plugins already loaded.
pub fn load_mission_with(
    config: &RunConfig,
    plugins: &MissionPlugins,
) -> Result<MissionFolder, RunError> {
    let mut folder = adaptask_mission::load(&config.mission_dir)
        .map_err(|errors| RunError::Mission(errors.to_string()))?;
    plugins
        .check_names(&folder)
        .map_err(|errors| RunError::Mission(errors.to_string()))?;
    for name in &config.without {
        if folder.alternative(name).is_none() {
            return Err(RunError::UnknownAlternative {
                name: name.clone(),
                known: folder
                    .alternatives
                    .iter()
                    .map(|a| a.name.as_str())
                    .collect::<Vec<_>>()
                    .join(", "),
            });
        }
        folder.alternatives.retain(|a| a.name != *name);
    }
    Ok(folder)
}

/// Builds the world of the run's scenario (with the seed override), recording its trace.
pub fn build_world(config: &RunConfig) -> Result<World, RunError> {
    build_seeded_world(config).map(|(world, _)| world)
}

/// [`build_world`], with the seed the world was built from.
fn build_seeded_world(config: &RunConfig) -> Result<(World, u64), RunError> {
    let scenario = config.scenario_path()?;
    let (mut spec, file) = world_spec(&config.mission_dir, &scenario)?;
    let seed = config.seed.unwrap_or(file.seed);
    spec.seed = seed;
    let mut world = World::new(spec)?;
    // The scenario's facts join the clinical records (`clinical_records`).
    world.set_knowledge(file.facts());
    let label = scenario
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_default();
    world.record_trace(&label, seed);
    Ok((world, seed))
}

/// The robots of the scenario's world that the mission's inventory lists, by id.
pub fn scenario_robots(folder: &MissionFolder, world: &World) -> Vec<String> {
    world
        .robot_ids()
        .filter(|id| folder.robot(id).is_some())
        .map(str::to_string)
        .collect()
}

/// The coordinator of a run: the mission, its plugins (shipped and the
/// folder's), the scenario's clinical records and the tasks
/// `--decide-early` decided, waiting for the hellos of `robots`.
#[allow(clippy::too_many_arguments)]
pub fn start_coordinator(
    folder: &MissionFolder,
    plugins: &MissionPlugins,
    early: Option<&EarlyDecision>,
    world: &World,
    robots: &[String],
    heartbeat_timeout_s: f64,
    endpoint: Box<dyn adaptask_protocol::Endpoint>,
    host: Arc<PluginHost>,
    journal: Option<&JournalOptions>,
) -> Result<Coordinator, RunError> {
    let mut coordinator = Coordinator::new(
        CoordinatorConfig {
            catalog: plugins.catalog(),
            knowledge: clinical_records(world),
            expected_robots: robots.to_vec(),
            heartbeat_timeout_s,
            dt_s: world.dt(),
            folder: folder.clone(),
            decided_early: early
                .map(|e| e.choices.iter().map(|c| c.task.clone()).collect())
                .unwrap_or_default(),
        },
        endpoint,
        host,
    )
    .map_err(|e| RunError::Coordinator(e.to_string()))?;
    if let Some(options) = journal {
        match Journal::open_with(options, &folder.mission.name) {
            Ok(journal) => coordinator
                .attach_journal_with(journal, options.reconcile)
                .map_err(|e| RunError::Coordinator(e.to_string()))?,
            Err(e) if options.optional() => coordinator.warn_no_journal(&e),
            Err(e) => return Err(RunError::Coordinator(e.to_string())),
        }
    }
    Ok(coordinator)
}

/// The robot hosts' own configuration, from the mission's robot inventory.
pub fn robot_config(folder: &MissionFolder, id: &str, explain: bool) -> Option<RobotConfig> {
    let robot = folder.robot(id)?;
    let mut config = RobotConfig::new(id, robot.skills.clone());
    config.battery = robot.battery;
    config.state = robot.state.to_string();
    config.explain = explain;
    Some(config)
}

impl EmbeddedRun {
    /// Sets up the world, the robots present in the scenario and the coordinator.
    pub fn new(config: &RunConfig) -> Result<Self, RunError> {
        Self::with_host(config, None)
    }

    /// Like [`EmbeddedRun::new`], with a plugin host shared with other runs
    /// (one engine per process).
    pub fn with_host(config: &RunConfig, host: Option<Arc<PluginHost>>) -> Result<Self, RunError> {
        let plugins = run_plugins(config)?;
        let folder = load_mission_with(config, &plugins)?;
        let (world, seed) = build_seeded_world(config)?;
        let sensing = SensingNoise::new(config.sensing_noise, seed)
            .map_err(|e| RunError::Process(format!("--sensing-noise: {e}")))?;
        let host = match host {
            Some(host) => host,
            None => Arc::new(
                PluginHost::new(HostConfig {
                    cache_dir: config.cache_dir.clone(),
                    ..HostConfig::default()
                })
                .map_err(|e| RunError::PluginHost(e.to_string()))?,
            ),
        };
        plugins
            .check(&folder, &host)
            .map_err(|errors| RunError::Mission(errors.to_string()))?;
        let (folder, early) = crate::decide_early::apply(config, folder, &plugins, &world, &host)?;
        let bus = InProcessBus::new();
        let tap = Tap::new();
        let (sim_link, connector) = in_process_link();
        let ids = scenario_robots(&folder, &world);
        let coordinator = start_coordinator(
            &folder,
            &plugins,
            early.as_ref(),
            &world,
            &ids,
            config.heartbeat_timeout_s,
            tap.wrap(bus.open(&Address::Coordinator)?),
            host.clone(),
            config.journal.as_ref(),
        )?;
        let mut robots = Vec::new();
        for id in &ids {
            let Some(mut robot) = robot_config(&folder, id, config.explain) else {
                continue;
            };
            robot.sensing = sensing;
            robots.push(RobotHost::new(
                robot,
                tap.wrap(bus.open(&Address::robot(id.clone()))?),
                connector.connect(),
                host.clone(),
            ));
        }
        tracing::info!(mission = %folder.mission.name, robots = robots.len(), "run set up");
        Ok(Self {
            world,
            server: Server::new(sim_link),
            robots,
            coordinator: Some(coordinator),
            setup: CoordinatorSetup {
                bus,
                tap,
                folder,
                plugins,
                robots: ids,
                heartbeat_timeout_s: config.heartbeat_timeout_s,
                journal: config.journal.clone(),
            },
            host,
            pace: config.pace,
            started: Instant::now(),
            steps: 0,
            early,
            dropped: BTreeMap::new(),
            frozen: Default::default(),
            observers: Vec::new(),
        })
    }

    /// One simulation step: simulator, every robot, the coordinator.
    pub fn step(&mut self) -> Result<(), RunError> {
        self.server.tick(&mut self.world)?;
        for robot in &mut self.robots {
            if !self.frozen.contains(robot.id()) {
                robot.tick()?;
            }
        }
        let now_s = self.world.time();
        self.coordinator()
            .tick(now_s)
            .map_err(|e| RunError::Coordinator(e.to_string()))?;
        self.steps += 1;
        crate::log_clock::set_sim_time(self.world.time());
        self.notify_observers()?;
        if let Pace::Speed(speed) = self.pace {
            let due = Duration::from_secs_f64(self.world.time() / speed.max(1e-6));
            if let Some(wait) = due.checked_sub(self.started.elapsed()) {
                std::thread::sleep(wait);
            }
        }
        Ok(())
    }

    /// From the next step on, `observer` is given the run after every step
    /// and the bus messages sent during it ([`StepObserver::stepped`]),
    /// until [`EmbeddedRun::end_observing`].
    pub fn observe(&mut self, observer: Box<dyn StepObserver>) {
        self.setup.tap.set_on(true);
        self.observers.push(observer);
    }

    /// Ends every observer ([`StepObserver::end`]), in the order they were
    /// added; the first error is returned after all were ended.
    pub fn end_observing(&mut self) -> Result<(), RunError> {
        self.setup.tap.set_on(false);
        self.setup.tap.take();
        let mut first = Ok(());
        for mut observer in std::mem::take(&mut self.observers) {
            if let Err(e) = observer.end(self) {
                first = first.and(Err(RunError::Observer(e)));
            }
        }
        first
    }

    /// Gives the observers the step just taken.
    fn notify_observers(&mut self) -> Result<(), RunError> {
        if self.observers.is_empty() {
            return Ok(());
        }
        let sent = self.setup.tap.take();
        let mut observers = std::mem::take(&mut self.observers);
        let result = observers
            .iter_mut()
            .try_for_each(|observer| observer.stepped(self, &sent));
        // Observers added by an observer come after the ones there were.
        observers.append(&mut self.observers);
        self.observers = observers;
        result.map_err(RunError::Observer)
    }

    /// Steps until the mission ends or `watchdog_steps` steps have passed.
    pub fn run(&mut self, watchdog_steps: u64) -> Result<RunReport, RunError> {
        while self.outcome().is_none() && self.steps < watchdog_steps {
            self.step()?;
        }
        if self.outcome().is_none() {
            self.coordinator().cancel(&format!(
                "the watchdog stopped the run after {watchdog_steps} steps"
            ));
        }
        self.finish()
    }

    /// How the mission ended, once it has.
    pub fn outcome(&self) -> Option<&Outcome> {
        self.coordinator_ref().outcome()
    }

    /// Runs a few more steps so that the end reaches every robot, then reports.
    pub fn finish(&mut self) -> Result<RunReport, RunError> {
        for _ in 0..SETTLE_STEPS {
            self.step()?;
        }
        Ok(self.report())
    }

    /// How the run stands: the outcome (if any), choices and happenings so far.
    pub fn report(&self) -> RunReport {
        let (completed, failure) = match self.outcome() {
            Some(Outcome::Completed) => (true, None),
            Some(Outcome::Failed { reason }) => (false, Some(reason.clone())),
            None => (false, None),
        };
        let mut choices = BTreeMap::new();
        let mut happenings = BTreeMap::new();
        let mut calls = Vec::new();
        let dropped = self
            .dropped
            .iter()
            .map(|(id, happened)| (id.as_str(), happened.as_slice()));
        let hosts = self
            .robots
            .iter()
            .map(|robot| (robot.id(), robot.happenings()));
        for (id, happened) in dropped.chain(hosts) {
            for h in happened {
                if let Happening::Chose {
                    task,
                    alternative: Some(alternative),
                    ..
                } = h
                {
                    choices.insert(task.clone(), alternative.clone());
                }
            }
            happenings.insert(id.to_string(), happened.to_vec());
        }
        for robot in &self.robots {
            calls.extend(
                robot
                    .calls()
                    .into_iter()
                    .map(|(role, _)| (robot.id().to_string(), role)),
            );
        }
        RunReport {
            completed,
            failure,
            steps: self.steps,
            sim_time_s: self.world.time(),
            wall: self.started.elapsed(),
            choices,
            happenings,
            calls,
        }
    }

    /// The coordinator (deploy, retract, status).
    pub fn coordinator(&mut self) -> &mut Coordinator {
        self.coordinator
            .as_mut()
            .expect("the run has a coordinator but while it restarts")
    }

    fn coordinator_ref(&self) -> &Coordinator {
        self.coordinator
            .as_ref()
            .expect("the run has a coordinator but while it restarts")
    }

    /// The coordinator's process dies and starts again (a fault): the old
    /// one stops at once, its bus endpoint and journal closed, with
    /// nothing more said to anyone; the new one resumes from the run's
    /// journal and the robots, which kept running, rejoin it. Needs the
    /// run's journal (`RunConfig::journal`). The new coordinator's clock
    /// goes on from the simulation's.
    pub fn restart_coordinator(&mut self) -> Result<(), RunError> {
        let Some(options) = self.setup.journal.clone() else {
            return Err(RunError::Coordinator(
                "the coordinator can restart only with a journal (--state DIR)".into(),
            ));
        };
        drop(self.coordinator.take());
        tracing::debug!(step = self.steps, "the coordinator restarts");
        let setup = &self.setup;
        let coordinator = start_coordinator(
            &setup.folder,
            &setup.plugins,
            self.early.as_ref(),
            &self.world,
            &setup.robots,
            setup.heartbeat_timeout_s,
            setup.tap.wrap(setup.bus.open(&Address::Coordinator)?),
            self.host.clone(),
            Some(&JournalOptions {
                resume: true,
                reconcile: true,
                ..options
            }),
        )?;
        self.coordinator = Some(coordinator);
        Ok(())
    }

    /// [`Self::restart_coordinator`], and what the old coordinator had sent
    /// that no robot had received yet is lost with it (its router died
    /// with the queues): the harsher crash, for a deploy answered and
    /// journaled whose plan updates never reached the robots.
    pub fn crash_coordinator(&mut self) -> Result<usize, RunError> {
        let lost = self
            .setup
            .bus
            .drop_queued(|m| matches!(m, adaptask_protocol::Message::CoordinatorToRobot(_)));
        self.restart_coordinator()?;
        Ok(lost)
    }

    /// The robot hosts, by id.
    pub fn robots(&self) -> &[RobotHost] {
        &self.robots
    }

    /// A robot's host is lost (its computer died): the host stops at once,
    /// its bus endpoint and simulation link close, and its body stays in
    /// the world where it stopped, inert. The coordinator learns it as it
    /// would across processes, from the heartbeats that stop. `false` when
    /// no robot host of that id runs.
    pub fn drop_robot(&mut self, id: &str) -> bool {
        let Some(at) = self.robots.iter().position(|r| r.id() == id) else {
            return false;
        };
        let host = self.robots.remove(at);
        tracing::debug!(robot = id, step = self.steps, "the robot's host is lost");
        self.dropped
            .insert(id.to_string(), host.happenings().to_vec());
        self.world.disable_robot(id);
        true
    }

    /// Freezes a robot's host (`true`: it stops ticking, as a process
    /// stopped by SIGSTOP or cut off; its body stays inert in the world) or
    /// thaws it (`false`: it goes on where it was, with what it knew).
    /// `false` when no robot host of that id runs.
    pub fn freeze_robot(&mut self, id: &str, frozen: bool) -> bool {
        if !self.robots.iter().any(|r| r.id() == id) {
            return false;
        }
        if frozen {
            self.frozen.insert(id.to_string());
            self.world.disable_robot(id);
        } else {
            self.frozen.remove(id);
            self.world.enable_robot(id);
        }
        true
    }

    /// The simulated world.
    pub fn world(&self) -> &World {
        &self.world
    }

    /// The plugin host (one engine for the whole process).
    pub fn host(&self) -> &Arc<PluginHost> {
        &self.host
    }

    /// Steps taken so far.
    pub fn steps(&self) -> u64 {
        self.steps
    }

    /// What `--decide-early` decided at synthesis time (`None` without it).
    pub fn early_decision(&self) -> Option<&EarlyDecision> {
        self.early.as_ref()
    }
}
