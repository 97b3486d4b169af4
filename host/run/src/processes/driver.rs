//! [`ProcessRun`]: the coordinator of a multi-process run, the processes it
//! spawned, and the loop that drives it on wall time.

use std::collections::BTreeMap;
use std::io::{BufRead, BufReader, Write as _};
use std::path::PathBuf;
use std::process::{Child, ChildStdin, Command, Stdio};
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::{Arc, Mutex, PoisonError};
use std::time::{Duration, Instant};

use adaptask_coordinator::{ControlCalls, Coordinator, Outcome, Status};
use adaptask_plugin_host::{HostConfig, PluginHost};
use adaptask_protocol::{Address, Bus, IceoryxBus};

use crate::config::{Pace, RunConfig};
use crate::embedded::{
    build_world, load_mission_with, robot_config, scenario_robots, start_coordinator,
};
use crate::error::RunError;
use crate::plugins::run_plugins;

/// How long the coordinator blocks on its bus endpoint when nothing arrives
/// before it looks at the control calls and the watchdogs again.
const IDLE_WAIT: Duration = Duration::from_millis(2);

/// A multi-process run.
#[derive(Debug, Clone)]
pub struct ProcessesConfig {
    /// The run.
    pub run: RunConfig,
    /// The `adaptask` executable that has the hidden `sim-host` / `robot-host` commands.
    pub executable: PathBuf,
    /// Wall seconds without a heartbeat after which a robot process counts as lost.
    pub heartbeat_timeout_s: f64,
    /// The simulator writes the trace here at the end.
    pub trace: Option<PathBuf>,
    /// The simulator draws the run here at the end.
    pub svg: Option<PathBuf>,
    /// Print the children's output lines (their live log) on standard output.
    pub echo: bool,
}

/// How a multi-process run ended.
#[derive(Debug, Clone, PartialEq)]
pub struct ProcessReport {
    /// The outcome (`None`: stopped before one).
    pub outcome: Option<Outcome>,
    /// The coordinator's last status (choices, trigger answers, robots).
    pub status: Status,
    /// Wall time of the run.
    pub wall: Duration,
    /// Simulation steps, as the simulator reported when it stopped.
    pub steps: Option<u64>,
}

impl ProcessReport {
    /// The alternative chosen at each decided adaptable task.
    pub fn choices(&self) -> BTreeMap<String, String> {
        self.status
            .adaptable
            .iter()
            .filter_map(|a| a.choice.clone().map(|c| (a.task.clone(), c)))
            .collect()
    }
}

struct ChildProcess {
    name: String,
    child: Child,
    stdin: Option<ChildStdin>,
    /// How it was started (to start it again).
    program: PathBuf,
    args: Vec<std::ffi::OsString>,
}

/// A run whose simulator and robots are processes.
pub struct ProcessRun {
    coordinator: Coordinator,
    children: Vec<ChildProcess>,
    started: Instant,
    steps: Arc<AtomicU64>,
    exits: Arc<Mutex<Vec<String>>>,
    echo: bool,
    /// Whether the simulator was told to start its clock.
    sim_started: bool,
    /// The prefix of the run's iceoryx2 services.
    prefix: String,
}

impl std::fmt::Debug for ProcessRun {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("ProcessRun")
            .field("children", &self.children.len())
            .finish_non_exhaustive()
    }
}

/// A prefix for the run's iceoryx2 services, unique on this machine.
fn unique_prefix() -> String {
    static NEXT: AtomicU64 = AtomicU64::new(0);
    format!(
        "adaptask_{}_{}",
        std::process::id(),
        NEXT.fetch_add(1, Ordering::Relaxed)
    )
}

fn pace_arg(pace: Pace) -> String {
    match pace {
        Pace::Fast => "fast".into(),
        Pace::Speed(x) => x.to_string(),
    }
}

impl ProcessRun {
    /// Opens the coordinator's endpoint, starts the simulator, waits for its
    /// `ready`, then starts one process per robot of the scenario.
    pub fn start(config: &ProcessesConfig) -> Result<Self, RunError> {
        if let Err(e) = IceoryxBus::cleanup_stale() {
            tracing::warn!("cleaning up stale shared memory failed: {e}");
        }
        let run = &config.run;
        let plugins = run_plugins(run)?;
        let folder = load_mission_with(run, &plugins)?;
        let world = build_world(run)?;
        let ids = scenario_robots(&folder, &world);
        let prefix = unique_prefix();
        let bus = IceoryxBus::new(&prefix);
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
        let coordinator = start_coordinator(
            &folder,
            &plugins,
            early.as_ref(),
            &world,
            &ids,
            config.heartbeat_timeout_s,
            bus.open(&Address::Coordinator)?,
            host,
            run.journal.as_ref(),
        )?;
        let mut this = Self {
            coordinator,
            children: Vec::new(),
            started: Instant::now(),
            steps: Arc::new(AtomicU64::new(u64::MAX)),
            exits: Arc::new(Mutex::new(Vec::new())),
            echo: config.echo,
            sim_started: false,
            prefix: prefix.clone(),
        };
        let scenario = run.scenario_path()?;
        let mut sim = Command::new(&config.executable);
        sim.arg("sim-host")
            .arg(&run.mission_dir)
            .arg("--scenario")
            .arg(&scenario)
            .arg("--prefix")
            .arg(&prefix)
            .arg("--robots")
            .arg(ids.join(","))
            .arg("--pace")
            .arg(pace_arg(run.pace));
        if let Some(seed) = run.seed {
            sim.arg("--seed").arg(seed.to_string());
        }
        if let Some(trace) = &config.trace {
            sim.arg("--trace").arg(trace);
        }
        if let Some(svg) = &config.svg {
            sim.arg("--svg").arg(svg);
        }
        let ready = this.spawn("simulator", sim)?;
        ready
            .recv_timeout(Duration::from_secs(60))
            .map_err(|_| RunError::Process("the simulator process did not get ready".into()))?;
        for id in &ids {
            let Some(robot) = robot_config(&folder, id, run.explain) else {
                continue;
            };
            let json = serde_json::to_string(&robot)
                .map_err(|e| RunError::Process(format!("robot `{id}`: {e}")))?;
            let mut command = Command::new(&config.executable);
            command
                .arg("robot-host")
                .arg("--prefix")
                .arg(&prefix)
                .arg("--robot")
                .arg(json);
            if let Some(dir) = &run.cache_dir {
                command.arg("--cache-dir").arg(dir);
            }
            this.spawn(&format!("robot {id}"), command)?;
        }
        Ok(this)
    }

    /// Spawns a child whose standard input we hold (closing it stops the
    /// child) and whose output lines go to the log. Returns a receiver of
    /// its first line.
    fn spawn(
        &mut self,
        name: &str,
        mut command: Command,
    ) -> Result<std::sync::mpsc::Receiver<String>, RunError> {
        let program = PathBuf::from(command.get_program());
        let args: Vec<std::ffi::OsString> = command.get_args().map(|a| a.to_owned()).collect();
        let mut child = command
            .stdin(Stdio::piped())
            .stdout(Stdio::piped())
            .stderr(Stdio::inherit())
            .spawn()
            .map_err(|e| RunError::Process(format!("cannot start the {name} process: {e}")))?;
        tracing::info!(pid = child.id(), "started the {name} process");
        let (first_tx, first_rx) = std::sync::mpsc::channel();
        if let Some(stdout) = child.stdout.take() {
            let label = name.to_string();
            let steps = self.steps.clone();
            let exits = self.exits.clone();
            let echo = self.echo;
            std::thread::spawn(move || {
                let mut first = Some(first_tx);
                for line in BufReader::new(stdout).lines().map_while(Result::ok) {
                    if let Some(n) = line.strip_prefix("steps ").and_then(|n| n.parse().ok()) {
                        steps.store(n, Ordering::Relaxed);
                        continue;
                    }
                    match first.take() {
                        Some(tx) => {
                            let _ = tx.send(line);
                        }
                        None if echo => println!("{line}"),
                        None => {}
                    }
                }
                exits
                    .lock()
                    .unwrap_or_else(PoisonError::into_inner)
                    .push(label);
            });
        }
        let stdin = child.stdin.take();
        self.children.push(ChildProcess {
            name: name.to_string(),
            child,
            stdin,
            program,
            args,
        });
        Ok(first_rx)
    }

    /// Kills robot `id`'s process (SIGKILL: no goodbye, as a crash would).
    pub fn kill_robot(&mut self, id: &str) -> Result<(), RunError> {
        let name = format!("robot {id}");
        let at = self
            .children
            .iter()
            .position(|c| c.name == name)
            .ok_or_else(|| RunError::Process(format!("no process for robot `{id}`")))?;
        let mut gone = self.children.remove(at);
        gone.child
            .kill()
            .and_then(|()| gone.child.wait().map(|_| ()))
            .map_err(|e| RunError::Process(format!("cannot kill robot `{id}`: {e}")))
    }

    /// Starts robot `id`'s process again, as it was first started (after [`Self::kill_robot`]).
    pub fn restart_robot(
        &mut self,
        id: &str,
        program: &std::path::Path,
        args: &[std::ffi::OsString],
    ) -> Result<(), RunError> {
        let mut command = Command::new(program);
        command.args(args);
        self.spawn(&format!("robot {id}"), command)?;
        Ok(())
    }

    /// How robot `id`'s process was started: program and arguments.
    pub fn robot_command(&self, id: &str) -> Option<(PathBuf, Vec<std::ffi::OsString>)> {
        let name = format!("robot {id}");
        self.children
            .iter()
            .find(|c| c.name == name)
            .map(|c| (c.program.clone(), c.args.clone()))
    }

    /// The process id of robot `id`'s process.
    pub fn robot_pid(&self, id: &str) -> Option<u32> {
        let name = format!("robot {id}");
        self.children
            .iter()
            .find(|c| c.name == name)
            .map(|c| c.child.id())
    }

    /// The coordinator (deploy, retract, status).
    pub fn coordinator(&mut self) -> &mut Coordinator {
        &mut self.coordinator
    }

    /// Wall seconds since the run started.
    pub fn elapsed_s(&self) -> f64 {
        self.started.elapsed().as_secs_f64()
    }

    /// Waits for the next bus message (at most briefly, woken by the bus,
    /// never spinning), handles everything received, ticks the coordinator on
    /// wall time, then answers pending control calls.
    pub fn tick(&mut self, control: Option<&ControlCalls>) -> Result<(), RunError> {
        let started = self.started;
        self.coordinator
            .wait_and_tick(IDLE_WAIT, || started.elapsed().as_secs_f64())
            .map_err(|e| RunError::Coordinator(e.to_string()))?;
        crate::log_clock::set_sim_time(self.coordinator.sim_time_s());
        if !self.sim_started
            && (self.coordinator.all_ready() || self.coordinator.outcome().is_some())
        {
            self.start_sim_clock();
        }
        if let Some(calls) = control {
            while let Some((call, responder)) = calls.try_next() {
                responder.reply(self.coordinator.answer(call));
            }
        }
        Ok(())
    }

    /// Tells the simulator to begin stepping (its clock starts now).
    fn start_sim_clock(&mut self) {
        self.sim_started = true;
        let Some(sim) = self.children.iter_mut().find(|c| c.name == "simulator") else {
            return;
        };
        let Some(stdin) = sim.stdin.as_mut() else {
            return;
        };
        let sent = writeln!(stdin, "{}", super::stop::START_LINE).and_then(|()| stdin.flush());
        if let Err(e) = sent {
            tracing::warn!("cannot tell the simulator to start: {e}");
        }
    }

    /// An end of the simulation link that only watches: it receives every
    /// world state the simulator publishes over shared memory and sends
    /// nothing (the simulator does not wait for it).
    pub fn world_link(&self) -> Result<adaptask_sim_ipc::RobotLink, RunError> {
        adaptask_sim_ipc::RobotLink::ipc(&adaptask_sim_ipc::ServiceNames::new(&self.prefix))
            .map_err(|e| RunError::Process(format!("cannot watch the world: {e}")))
    }

    /// Ticks until the mission ends or `max_wall` passes, then stops every process.
    pub fn run(
        &mut self,
        max_wall: Duration,
        control: Option<&ControlCalls>,
        watch: Option<&mut crate::watch::FolderWatch>,
    ) -> Result<ProcessReport, RunError> {
        self.run_observed(max_wall, control, watch, &mut |_| {})
    }

    /// [`ProcessRun::run`], handing the coordinator to `observe` after every
    /// tick (the dashboard publishes its frames there).
    pub fn run_observed(
        &mut self,
        max_wall: Duration,
        control: Option<&ControlCalls>,
        mut watch: Option<&mut crate::watch::FolderWatch>,
        observe: &mut dyn FnMut(&mut Coordinator),
    ) -> Result<ProcessReport, RunError> {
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
        // Let the cancellations and last reports go out.
        for _ in 0..10 {
            self.tick(None)?;
        }
        let status = self.coordinator.status();
        let outcome = self.coordinator.outcome().cloned();
        self.stop();
        let steps = self.steps.load(Ordering::Relaxed);
        Ok(ProcessReport {
            outcome,
            status,
            wall: self.started.elapsed(),
            steps: (steps != u64::MAX).then_some(steps),
        })
    }

    /// Closes every child's standard input and waits for it to exit (killing
    /// it after a grace period), still receiving what the robots send last.
    pub fn stop(&mut self) {
        for child in &mut self.children {
            child.stdin = None;
        }
        let deadline = Instant::now() + Duration::from_secs(10);
        loop {
            let mut running = 0;
            for child in &mut self.children {
                if matches!(child.child.try_wait(), Ok(None)) {
                    running += 1;
                }
            }
            if running == 0 {
                break;
            }
            if Instant::now() >= deadline {
                for child in &mut self.children {
                    if matches!(child.child.try_wait(), Ok(None)) {
                        tracing::warn!("the {} process did not stop; killing it", child.name);
                        let _ = child.child.kill();
                        let _ = child.child.wait();
                    }
                }
                break;
            }
            // Keep taking the robots' last messages, so that they can close.
            if let Err(e) = self.tick(None) {
                tracing::warn!("while stopping: {e}");
            }
        }
        // Give the stdout readers a moment to record the simulator's last line.
        let wait_until = Instant::now() + Duration::from_secs(2);
        while self.steps.load(Ordering::Relaxed) == u64::MAX && Instant::now() < wait_until {
            std::thread::sleep(Duration::from_millis(5));
        }
        if let Err(e) = IceoryxBus::cleanup_stale() {
            tracing::warn!("cleaning up stale shared memory failed: {e}");
        }
    }
}

impl Drop for ProcessRun {
    fn drop(&mut self) {
        let running = self
            .children
            .iter_mut()
            .any(|c| matches!(c.child.try_wait(), Ok(None)));
        if running {
            self.stop();
        }
    }
}
