//! The simulator as a service of a distributed run: it connects to the
//! coordinator's router, serves the world over Zenoh, starts its clock when
//! the coordinator says the coalition holds its plans, and steps in real
//! time (or `speed` times faster) with no lock step: robots act on the
//! newest world state they hold. It stops when the mission ends, when `stop`
//! is set, or when the coordinator has been gone for `coordinator_grace`:
//! a coordinator that restarts from its journal within it (`adaptask
//! coordinator --resume`) finds the world still running, as the robots go
//! on with their plans while it is away.

use std::io::Write as _;
use std::path::PathBuf;
use std::time::{Duration, Instant};

use adaptask_sim::Server;
use adaptask_sim_ipc::SimLink;
use adaptask_zenoh::{MissionWatch, Presence, PresenceWatch, SessionConfig, ZenohSim, keys};

use crate::config::RunConfig;
use crate::embedded::build_world;
use crate::error::RunError;
use crate::processes::StopFlag;

/// What the simulator service is told.
#[derive(Debug, Clone)]
pub struct SimulatorServiceArgs {
    /// The mission folder and scenario (its map, people and objects).
    pub config: RunConfig,
    /// Simulated seconds per wall second (1 = real time).
    pub speed: f64,
    /// Its client session.
    pub session: SessionConfig,
    /// Stop when standard input closes (a child of `run --zenoh`).
    pub with_parent: bool,
    /// Write the trace here at the end.
    pub trace: Option<PathBuf>,
    /// Draw the run here at the end.
    pub svg: Option<PathBuf>,
    /// How long the world goes on after the coordinator left, for it to
    /// come back (a restart); after that the simulator stops.
    pub coordinator_grace: Duration,
}

/// Whether the coordinator is there, from its liveliness token.
#[derive(Debug, Default)]
struct CoordinatorPresence {
    /// When it left, while it is away.
    away_since: Option<Instant>,
}

impl CoordinatorPresence {
    /// Takes the presence changes; says when the coordinator leaves and
    /// comes back.
    fn poll(&mut self, presence: &PresenceWatch, grace: Duration) {
        for change in presence.poll() {
            match change {
                Presence::Left(name) if name == keys::COORDINATOR => {
                    tracing::warn!(
                        "the coordinator left; the world goes on for {:.0} s for it to come back",
                        grace.as_secs_f64()
                    );
                    self.away_since = Some(Instant::now());
                }
                Presence::Arrived(name) if name == keys::COORDINATOR => {
                    if let Some(since) = self.away_since.take() {
                        tracing::info!(
                            "the coordinator is back after {:.1} s",
                            since.elapsed().as_secs_f64()
                        );
                    }
                }
                _ => {}
            }
        }
    }

    /// Whether it has been away for longer than `grace`.
    fn gone(&self, grace: Duration) -> bool {
        self.away_since
            .is_some_and(|since| since.elapsed() >= grace)
    }
}

fn say(line: &str) -> Result<(), RunError> {
    let mut out = std::io::stdout();
    writeln!(out, "{line}")
        .and_then(|()| out.flush())
        .map_err(|e| RunError::Process(e.to_string()))
}

/// Runs the simulator service; prints `steps <n>` at the end.
pub fn run_simulator_service(args: SimulatorServiceArgs) -> Result<(), RunError> {
    if !(args.speed > 0.0 && args.speed.is_finite()) {
        return Err(RunError::Process(format!(
            "--speed {}: give a positive number",
            args.speed
        )));
    }
    let stop = args.with_parent.then(StopFlag::on_stdin_close);
    let stopped = || stop.as_ref().is_some_and(StopFlag::is_set);
    let folder = adaptask_mission::load(&args.config.mission_dir)
        .map_err(|errors| RunError::Mission(errors.to_string()))?;
    let mission = folder.mission.name.clone();
    let mut world = build_world(&args.config)?;
    let session = args.session.open()?;
    let _token = adaptask_zenoh::presence::declare(&session, &mission, keys::SIMULATOR)?;
    let presence = PresenceWatch::open(&session, &mission)?;
    let mut watch = MissionWatch::open(&session, &mission)?;
    let link = SimLink::remote(Box::new(ZenohSim::open(&session, &mission)?));
    let mut server = Server::new(link);
    tracing::info!("simulator of mission {mission} connected; waiting for the coordinator's start");
    let grace = args.coordinator_grace;
    let mut coordinator = CoordinatorPresence::default();
    let mut ended = None;
    while !watch.started() {
        coordinator.poll(&presence, grace);
        if stopped() || coordinator.gone(grace) {
            ended = Some("stopped before the start".to_string());
            break;
        }
        if let Some(outcome) = watch.ended() {
            ended = Some(outcome);
            break;
        }
        std::thread::sleep(Duration::from_millis(10));
    }
    if ended.is_none() {
        tracing::info!(speed = args.speed, "the simulator's clock starts");
    }
    let started = Instant::now();
    while ended.is_none() {
        server.tick(&mut world)?;
        crate::log_clock::set_sim_time(world.time());
        if let Some(outcome) = watch.ended() {
            ended = Some(outcome);
        } else if stopped() {
            ended = Some("stopped".into());
        } else {
            coordinator.poll(&presence, grace);
            if coordinator.gone(grace) {
                ended = Some(format!(
                    "the coordinator left and did not come back within {:.0} s",
                    grace.as_secs_f64()
                ));
            }
        }
        let due = Duration::from_secs_f64(world.time() / args.speed);
        if let Some(wait) = due.checked_sub(started.elapsed()) {
            std::thread::sleep(wait);
        }
    }
    tracing::info!(
        "the simulator stops at step {} ({})",
        world.step_count(),
        ended.unwrap_or_default()
    );
    if let Some(path) = &args.trace {
        std::fs::write(path, world.trace_text())
            .map_err(|e| RunError::Process(format!("cannot write {}: {e}", path.display())))?;
    }
    if let Some(path) = &args.svg {
        let title = args.config.mission_dir.display().to_string();
        std::fs::write(path, adaptask_sim::svg::render(&world, &title))
            .map_err(|e| RunError::Process(format!("cannot write {}: {e}", path.display())))?;
    }
    say(&format!("steps {}", world.step_count()))
}
