//! The simulator as a process of a multi-process run: it serves the world
//! over iceoryx2 and steps in lock step with the robot processes.

use std::io::Write;
use std::path::PathBuf;
use std::time::{Duration, Instant};

use adaptask_sim::Server;
use adaptask_sim_ipc::{ServiceNames, SimLink};

use super::stop::StopFlag;
use crate::config::{Pace, RunConfig};
use crate::embedded::build_world;
use crate::error::RunError;

/// How long the simulator waits for every robot process to connect.
pub const STARTUP_TIMEOUT: Duration = Duration::from_secs(60);
/// How long it waits for a robot to acknowledge a step before it goes on
/// without that robot (a process that died or hangs: the coordinator's
/// heartbeat check fails the mission), whose robot is disabled meanwhile
/// ([`adaptask_sim::World::disable_robot`]).
pub const STEP_TIMEOUT: Duration = Duration::from_secs(2);

/// What the simulator process is told.
#[derive(Debug, Clone)]
pub struct SimHostArgs {
    /// The run (mission folder, scenario, seed, pace).
    pub config: RunConfig,
    /// The iceoryx2 service prefix of the run.
    pub prefix: String,
    /// The robot processes it steps in lock step with.
    pub robots: Vec<String>,
    /// Write the trace here at the end.
    pub trace: Option<PathBuf>,
    /// Draw the run here at the end.
    pub svg: Option<PathBuf>,
}

/// Serves the world until standard input closes. Prints `ready` once its
/// services exist (robots may connect); steps once every robot process has
/// connected and the parent wrote `start` (the coalition holds its plans);
/// prints `steps <n>` at the end.
pub fn run_sim_host(args: SimHostArgs) -> Result<(), RunError> {
    let stop = StopFlag::on_stdin_close();
    let mut world = build_world(&args.config)?;
    let link = SimLink::ipc(&ServiceNames::new(&args.prefix))
        .map_err(|e| RunError::Process(format!("simulator: {e}")))?;
    let mut server = Server::new(link);
    let mut out = std::io::stdout();
    writeln!(out, "ready").map_err(|e| RunError::Process(e.to_string()))?;
    out.flush().map_err(|e| RunError::Process(e.to_string()))?;
    let mut alive: Vec<String> = args.robots.clone();
    let names: Vec<&str> = alive.iter().map(String::as_str).collect();
    let late = server.wait_step_done(0, &names, STARTUP_TIMEOUT)?;
    alive.retain(|r| !late.contains(r));
    if !late.is_empty() {
        tracing::warn!(?late, "robot processes did not connect");
    }
    // Simulated time begins once the coalition holds its plans (the parent
    // writes `start`), so people's schedules do not run ahead of the robots.
    if !stop.wait_start(STARTUP_TIMEOUT) && !stop.is_set() {
        tracing::warn!("no start signal from the run; stepping anyway");
    }
    let started = Instant::now();
    while !stop.is_set() {
        // A robot left out (it stopped answering) is back once it acknowledges
        // a recent step again: a restarted robot process. Its robot is enabled
        // again (takes commands, makes way).
        let step = world.step_count();
        for robot in &args.robots {
            let recent = server.acked_step(robot).is_some_and(|s| s + 1 >= step);
            if recent && !alive.contains(robot) {
                tracing::info!(robot = %robot, "the robot process answers again");
                world.enable_robot(robot);
                alive.push(robot.clone());
            }
        }
        server.tick(&mut world)?;
        let step = world.step_count();
        crate::log_clock::set_sim_time(world.time());
        let names: Vec<&str> = alive.iter().map(String::as_str).collect();
        let missing = server.wait_step_done(step, &names, STEP_TIMEOUT)?;
        if !missing.is_empty() {
            tracing::warn!(
                ?missing,
                step,
                "robot processes stopped answering; stepping without them"
            );
            // Their robots stay where they stopped, obstacles the others
            // plan around (they ignore commands and do not make way).
            for robot in &missing {
                world.disable_robot(robot);
            }
            alive.retain(|r| !missing.contains(r));
        }
        if let Pace::Speed(speed) = args.config.pace {
            let due = Duration::from_secs_f64(world.time() / speed.max(1e-6));
            if let Some(wait) = due.checked_sub(started.elapsed()) {
                std::thread::sleep(wait);
            }
        }
    }
    if let Some(path) = &args.trace {
        std::fs::write(path, world.trace_text())
            .map_err(|e| RunError::Process(format!("cannot write {}: {e}", path.display())))?;
    }
    if let Some(path) = &args.svg {
        let title = args.config.mission_dir.display().to_string();
        std::fs::write(path, adaptask_sim::svg::render(&world, &title))
            .map_err(|e| RunError::Process(format!("cannot write {}: {e}", path.display())))?;
    }
    writeln!(out, "steps {}", world.step_count()).map_err(|e| RunError::Process(e.to_string()))?;
    Ok(())
}
