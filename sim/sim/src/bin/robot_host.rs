//! A minimal robot host in its own process: subscribes to the world state over
//! iceoryx2, handshakes, optionally sends one navigation goal and waits for its
//! result, all on event wake-ups. Used by the two-process tests.
//!
//! Usage: `adaptask-sim-robot-host <prefix> <robot> (--goal <place> | --idle | --lock-step)`
//! - `--goal <place>`: prints `connected`, then `arrived <x> <y>` or `failed <status>`, exits 0 / 2.
//! - `--idle`: prints `connected`, then keeps reading world states until killed.
//! - `--lock-step`: prints `connected`, then acknowledges the newest world
//!   state's step after each wake-up (`step-done`) until killed; before
//!   acknowledging a step that is a multiple of 50 it sends a `velocity`
//!   command whose `seq` is that step. Exits with an error after 30 s without
//!   a new world state (a watchdog).

use std::io::Write;
use std::time::{Duration, Instant};

use adaptask_sim_ipc::{CommandKind, EventKind, NavStatus, RobotCommand, RobotLink, ServiceNames};
use anyhow::{Context, bail};

fn main() -> anyhow::Result<()> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let [prefix, robot, mode, rest @ ..] = args.as_slice() else {
        bail!(
            "usage: adaptask-sim-robot-host <prefix> <robot> (--goal <place> | --idle | --lock-step)"
        );
    };
    let mut link = RobotLink::ipc(&ServiceNames::new(prefix)).context("open the robot link")?;
    link.hello(robot, 1, Duration::from_secs(20))
        .context("handshake")?;
    let mut out = std::io::stdout();
    writeln!(out, "connected")?;
    out.flush()?;
    match (mode.as_str(), rest) {
        ("--idle", []) => loop {
            link.wait_world(Duration::from_millis(100))?;
            link.latest_world()?;
        },
        ("--lock-step", []) => lock_step(&mut link, robot),
        ("--goal", [place]) => {
            let seq = 2;
            link.send_command(RobotCommand::new(
                seq,
                robot,
                CommandKind::GoToPlace,
                place,
                0.0,
                0.0,
            ))?;
            let started = Instant::now();
            let mut events = Vec::new();
            while started.elapsed() < Duration::from_secs(120) {
                link.wait_world(Duration::from_millis(100))?;
                events.clear();
                link.receive_events(&mut events)?;
                for event in events.iter().filter(|e| e.seq == seq) {
                    match event.event_kind() {
                        Some(EventKind::Arrived) => {
                            let world = link.latest_world()?.context("no world state received")?;
                            let me = world
                                .robot(robot)
                                .context("robot missing from the world state")?;
                            writeln!(out, "arrived {:.3} {:.3}", me.x, me.y)?;
                            return Ok(());
                        }
                        Some(EventKind::NavFailed) => {
                            let status =
                                NavStatus::from_code(event.status).unwrap_or(NavStatus::Idle);
                            writeln!(out, "failed {status}")?;
                            std::process::exit(2);
                        }
                        _ => {}
                    }
                }
            }
            bail!("no navigation result within 120 s")
        }
        _ => bail!("unknown mode `{mode}`"),
    }
}

fn lock_step(link: &mut RobotLink, robot: &str) -> anyhow::Result<()> {
    const WATCHDOG: Duration = Duration::from_secs(30);
    let mut last = None;
    let mut last_new = Instant::now();
    loop {
        // Read first, then sleep on the wake-up if there is nothing new.
        let step = link.latest_world()?.map(|w| w.step);
        let Some(step) = step.filter(|&step| last.is_none_or(|last| step > last)) else {
            if last_new.elapsed() > WATCHDOG {
                bail!("no new world state for {WATCHDOG:?}");
            }
            link.wait_world(Duration::from_millis(100))?;
            continue;
        };
        if step.is_multiple_of(50) {
            link.send_command(RobotCommand::new(
                step,
                robot,
                CommandKind::Velocity,
                "",
                0.05,
                0.0,
            ))?;
        }
        link.step_done(robot, step)?;
        last = Some(step);
        last_new = Instant::now();
    }
}
