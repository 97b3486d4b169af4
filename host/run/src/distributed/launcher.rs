//! [`ZenohRun`]: `adaptask run --zenoh`, a one-command way to see the
//! distributed mode: the coordinator service in this process on a router at
//! `tcp/127.0.0.1:<free port>`, and the simulator and every robot of the
//! scenario as processes started with the very commands a user would give
//! on separate hosts (`adaptask simulator`, `adaptask robot`), plus
//! `--with-parent` so that they stop with this process.

use std::io::{BufRead as _, BufReader};
use std::path::PathBuf;
use std::process::{Child, Command, Stdio};
use std::sync::Arc;
use std::sync::atomic::{AtomicU64, Ordering};
use std::time::{Duration, Instant};

use adaptask_coordinator::ControlCalls;
use adaptask_zenoh::SessionConfig;

use super::coordinator::{CoordinatorService, CoordinatorServiceConfig, ServiceReport};
use crate::config::RunConfig;
use crate::embedded::{load_mission, robot_config};
use crate::error::RunError;

/// What `run --zenoh` is told.
#[derive(Debug, Clone)]
pub struct ZenohRunConfig {
    /// The run.
    pub run: RunConfig,
    /// Simulated seconds per wall second.
    pub speed: f64,
    /// The `adaptask` executable (its `simulator` and `robot` commands).
    pub executable: PathBuf,
    /// The Zenoh link lease, milliseconds.
    pub lease_ms: u64,
    /// The coordinator's heartbeat backstop, wall seconds.
    pub heartbeat_timeout_s: f64,
    /// The simulator writes the trace here at the end.
    pub trace: Option<PathBuf>,
    /// The simulator draws the run here at the end.
    pub svg: Option<PathBuf>,
}

/// A distributed run on loopback.
pub struct ZenohRun {
    service: CoordinatorService,
    endpoint: String,
    children: Vec<(String, Child)>,
    steps: Arc<AtomicU64>,
}

impl std::fmt::Debug for ZenohRun {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("ZenohRun")
            .field("endpoint", &self.endpoint)
            .field("children", &self.children.len())
            .finish_non_exhaustive()
    }
}

impl ZenohRun {
    /// Starts the coordinator's router on a free loopback port, then the
    /// simulator and one robot process per robot of the scenario.
    pub fn start(config: &ZenohRunConfig) -> Result<Self, RunError> {
        let port = adaptask_zenoh::config::free_loopback_port()?;
        let endpoint = format!("tcp/127.0.0.1:{port}");
        let lease = Duration::from_millis(config.lease_ms);
        let mut session = SessionConfig::router(vec![endpoint.clone()]);
        session.lease = lease;
        let service = CoordinatorService::start(&CoordinatorServiceConfig {
            run: config.run.clone(),
            session,
            heartbeat_timeout_s: config.heartbeat_timeout_s,
            operators: None,
        })?;
        let mut this = Self {
            service,
            endpoint: endpoint.clone(),
            children: Vec::new(),
            steps: Arc::new(AtomicU64::new(u64::MAX)),
        };
        let run = &config.run;
        let lease_ms = config.lease_ms.to_string();
        let mut sim = Command::new(&config.executable);
        sim.arg("simulator")
            .arg(&run.mission_dir)
            .arg("--scenario")
            .arg(run.scenario_path()?)
            .arg("--connect")
            .arg(&endpoint)
            .arg("--speed")
            .arg(config.speed.to_string())
            .arg("--lease-ms")
            .arg(&lease_ms)
            .arg("--with-parent");
        if let Some(seed) = run.seed {
            sim.arg("--seed").arg(seed.to_string());
        }
        if let Some(trace) = &config.trace {
            sim.arg("--trace").arg(trace);
        }
        if let Some(svg) = &config.svg {
            sim.arg("--svg").arg(svg);
        }
        this.spawn("simulator", sim, true)?;
        let folder = load_mission(run)?;
        let mission = this.service.mission().to_string();
        for id in this.service.robots().to_vec() {
            let Some(robot) = robot_config(&folder, &id, run.explain) else {
                continue;
            };
            let mut command = Command::new(&config.executable);
            command
                .arg("robot")
                .arg("--id")
                .arg(&id)
                .arg("--skills")
                .arg(robot.skills.join(","))
                .arg("--battery")
                .arg(robot.battery.to_string())
                .arg("--state")
                .arg(&robot.state)
                .arg("--connect")
                .arg(&endpoint)
                .arg("--mission")
                .arg(&mission)
                .arg("--lease-ms")
                .arg(&lease_ms)
                .arg("--with-parent");
            if robot.explain {
                command.arg("--explain");
            }
            if let Some(dir) = &run.cache_dir {
                command.arg("--cache").arg(dir);
            }
            this.spawn(&format!("robot {id}"), command, false)?;
        }
        Ok(this)
    }

    /// The coordinator's endpoint (`tcp/127.0.0.1:PORT`).
    pub fn endpoint(&self) -> &str {
        &self.endpoint
    }

    /// The coordinator service.
    pub fn service(&mut self) -> &mut CoordinatorService {
        &mut self.service
    }

    /// The process id of robot `id`'s process.
    pub fn robot_pid(&self, id: &str) -> Option<u32> {
        let name = format!("robot {id}");
        self.children
            .iter()
            .find(|(n, _)| *n == name)
            .map(|(_, c)| c.id())
    }

    fn spawn(
        &mut self,
        name: &str,
        mut command: Command,
        read_steps: bool,
    ) -> Result<(), RunError> {
        command.stdin(Stdio::piped()).stderr(Stdio::inherit());
        command.stdout(if read_steps {
            Stdio::piped()
        } else {
            Stdio::inherit()
        });
        let mut child = command
            .spawn()
            .map_err(|e| RunError::Process(format!("cannot start the {name} process: {e}")))?;
        tracing::info!(pid = child.id(), "started the {name} process");
        if let Some(stdout) = child.stdout.take() {
            let steps = self.steps.clone();
            std::thread::spawn(move || {
                for line in BufReader::new(stdout).lines().map_while(Result::ok) {
                    match line.strip_prefix("steps ").and_then(|n| n.parse().ok()) {
                        Some(n) => steps.store(n, Ordering::Relaxed),
                        None => println!("{line}"),
                    }
                }
            });
        }
        self.children.push((name.to_string(), child));
        Ok(())
    }

    /// Runs the coordinator until the outcome (or `max_wall`), then waits
    /// for the processes to end (they stop when the mission ends), killing
    /// any left after a grace period.
    pub fn run(
        &mut self,
        max_wall: Duration,
        control: Option<&ControlCalls>,
        watch: Option<&mut crate::watch::FolderWatch>,
    ) -> Result<(ServiceReport, Option<u64>), RunError> {
        self.run_observed(max_wall, control, watch, &mut |_| {})
    }

    /// [`ZenohRun::run`], handing the coordinator to `observe` after every tick.
    pub fn run_observed(
        &mut self,
        max_wall: Duration,
        control: Option<&ControlCalls>,
        watch: Option<&mut crate::watch::FolderWatch>,
        observe: &mut dyn FnMut(&mut adaptask_coordinator::Coordinator),
    ) -> Result<(ServiceReport, Option<u64>), RunError> {
        let report = self
            .service
            .run_observed(max_wall, control, watch, observe)?;
        self.stop();
        let steps = self.steps.load(Ordering::Relaxed);
        Ok((report, (steps != u64::MAX).then_some(steps)))
    }

    /// Closes every child's standard input and waits for it (killing it after 10 s).
    pub fn stop(&mut self) {
        for (_, child) in &mut self.children {
            drop(child.stdin.take());
        }
        let deadline = Instant::now() + Duration::from_secs(10);
        for (name, child) in &mut self.children {
            loop {
                match child.try_wait() {
                    Ok(Some(_)) | Err(_) => break,
                    Ok(None) if Instant::now() >= deadline => {
                        tracing::warn!("the {name} process did not stop; killing it");
                        let _ = child.kill();
                        let _ = child.wait();
                        break;
                    }
                    Ok(None) => std::thread::sleep(Duration::from_millis(10)),
                }
            }
        }
        // Let the simulator's output reader record its last line.
        let until = Instant::now() + Duration::from_secs(2);
        while self.steps.load(Ordering::Relaxed) == u64::MAX && Instant::now() < until {
            std::thread::sleep(Duration::from_millis(5));
        }
    }
}

impl Drop for ZenohRun {
    fn drop(&mut self) {
        for (_, child) in &mut self.children {
            if matches!(child.try_wait(), Ok(None)) {
                let _ = child.kill();
                let _ = child.wait();
            }
        }
    }
}
