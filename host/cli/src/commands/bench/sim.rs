//! `adaptask bench sim`: simulation step rate with 100 robots (step plus
//! world-state publish over iceoryx2) and one-way IPC latency against a Unix
//! socket, each transport measured blocking and spinning.
//!
//! Figures (medians unless noted):
//!
//! - `step_hz_100_robots` — ticks per second of a 40 m hall with 100 robots
//!   (half burgers, half waffles) at seeded free, non-overlapping spawn points,
//!   each driving to a seeded free goal; a tick applies commands, steps and
//!   publishes the world state over iceoryx2;
//! - `step_hz_100_robots_moving` — how many of those robots moved (more than
//!   1 cm) during the measured ticks (count);
//! - `ipc_blocking_latency_p50_ns` — one-way world-state latency (round trip
//!   / 2) between two processes over iceoryx2, each end sleeping on the event
//!   listener and woken by the publisher's notification: the product's path;
//! - `uds_blocking_latency_p50_ns` — the same payload over a Unix stream
//!   socket with blocking reads;
//! - `ipc_vs_uds_blocking_ratio` — `uds_blocking / ipc_blocking`;
//! - `ipc_spinning_latency_p50_ns` — iceoryx2 with both ends polling
//!   `receive()` in a loop;
//! - `uds_spinning_latency_p50_ns` — the socket with both ends polling a
//!   non-blocking read in a loop;
//! - `ipc_vs_uds_spinning_ratio` — `uds_spinning / ipc_spinning`;
//! - `payload_bytes` — the size of the world state both transports carry.
//!
//! For every latency figure this process is pinned to core 0 and its peer to
//! core 1 with `taskset` when possible. The spinning loops then `spin_loop`;
//! when the ends cannot be pinned apart (no `taskset`, one core) they
//! `yield_now` after each empty poll instead, since two spinners sharing a
//! core pay a scheduler slice (≈ 4 ms) per hop — a warning says so.
//!
//! Run it in release: `cargo run --release -- bench sim`.

#[path = "sim_latency.rs"]
mod sim_latency;

use std::time::Instant;

use adaptask_mission::map::{Map, Wall};
use adaptask_sim::{BURGER, RobotSpec, Server, WAFFLE, World, WorldSpec};
use adaptask_sim_ipc::{CommandKind, RobotCommand, ServiceNames, SimLink};
use anyhow::{Context, bail};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;
use sim_latency::Wait;

use super::Common;
use super::report::Figure;

/// A robot counts as moving when it ends the measurement this far from where it began, metres.
const MOVED: f64 = 0.01;
/// Random draws allowed per spawn point or goal before giving up.
const ATTEMPTS: usize = 10_000;

/// Arguments of `adaptask bench sim`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// Options shared by every suite.
    #[command(flatten)]
    pub common: Common,
    /// Steps measured for `step_hz_100_robots`.
    #[arg(long, default_value_t = 2000)]
    pub steps: u64,
    /// Round trips measured per latency figure.
    #[arg(long, default_value_t = 20000)]
    pub samples: usize,
    /// Internal: run as the latency peer (`ipc-<wait>` or `uds-<wait>`) of another bench process.
    #[arg(long, hide = true)]
    pub peer: Option<String>,
    /// Internal: the peer's service prefix or socket path.
    #[arg(long, hide = true)]
    pub endpoint: Option<String>,
}

/// A 40 m × 40 m hall with a few inner walls, for the 100-robot step rate.
fn hall() -> Map {
    let mut map = Map::default();
    let mut wall = |from: [f64; 2], to: [f64; 2]| map.walls.push(Wall { from, to });
    wall([0.0, 0.0], [40.0, 0.0]);
    wall([40.0, 0.0], [40.0, 40.0]);
    wall([40.0, 40.0], [0.0, 40.0]);
    wall([0.0, 40.0], [0.0, 0.0]);
    for i in 1..4 {
        let x = f64::from(i) * 10.0;
        wall([x, 5.0], [x, 17.0]);
        wall([x, 23.0], [x, 35.0]);
    }
    map
}

/// `count` robots at seeded spawn points that the world accepts: clear of
/// the walls and of each other.
fn spawn_points(map: &Map, count: usize, rng: &mut ChaCha8Rng) -> anyhow::Result<Vec<RobotSpec>> {
    let mut robots: Vec<RobotSpec> = Vec::with_capacity(count);
    for i in 0..count {
        let model = if i % 2 == 0 { BURGER } else { WAFFLE };
        let spot = (0..ATTEMPTS).find_map(|_| {
            let candidate = RobotSpec {
                id: format!("r{i}"),
                model,
                x: rng.random_range(1.0..39.0),
                y: rng.random_range(1.0..39.0),
                theta: rng.random_range(-std::f64::consts::PI..std::f64::consts::PI),
            };
            adaptask_sim::start_pose_obstacle(map, &[], &robots, &candidate)
                .is_none()
                .then_some(candidate)
        });
        robots.push(spot.with_context(|| format!("no free spawn point for robot {i}"))?);
    }
    Ok(robots)
}

/// Ticks per second with `robots` robots, and how many of them moved while measured.
fn step_rate(robots: usize, steps: u64) -> anyhow::Result<(f64, usize)> {
    let map = hall();
    let mut rng = ChaCha8Rng::seed_from_u64(100);
    let specs = spawn_points(&map, robots, &mut rng)?;
    let mut world = World::new(WorldSpec {
        map,
        robots: specs.clone(),
        humans: Vec::new(),
        seed: 100,
        dt: adaptask_sim::DEFAULT_DT,
    })?;
    for (i, spec) in specs.iter().enumerate() {
        let radius = spec.model.radius;
        let goal = (0..ATTEMPTS)
            .map(|_| (rng.random_range(1.0..39.0), rng.random_range(1.0..39.0)))
            .find(|&(x, y)| world.is_free_for(radius, x, y));
        let Some((x, y)) = goal else {
            bail!("no free goal for robot {i}");
        };
        world.apply(&RobotCommand::new(
            i as u64,
            &spec.id,
            CommandKind::GoToPoint,
            "",
            x,
            y,
        ));
    }
    let prefix = format!("bench-step-{}", std::process::id());
    let mut server = Server::new(SimLink::ipc(&ServiceNames::new(&prefix))?);
    for _ in 0..50 {
        server.tick(&mut world)?;
    }
    let before: Vec<(f64, f64, f64)> = (0..robots).filter_map(|i| world.pose(i)).collect();
    let started = Instant::now();
    for _ in 0..steps {
        server.tick(&mut world)?;
    }
    let hz = steps as f64 / started.elapsed().as_secs_f64();
    let moving = before
        .iter()
        .enumerate()
        .filter(|(i, (x0, y0, _))| {
            world
                .pose(*i)
                .is_some_and(|(x, y, _)| (x - x0).hypot(y - y0) > MOVED)
        })
        .count();
    Ok((hz, moving))
}

/// The latency figures, each transport blocking and spinning.
fn latencies(samples: usize) -> anyhow::Result<Vec<Figure>> {
    let cores = std::thread::available_parallelism().map_or(1, |n| n.get());
    let pinned = cores >= 2 && sim_latency::pin_self(0);
    let (peer_core, spin) = if pinned {
        (Some(1), Wait::Spin)
    } else {
        tracing::warn!(
            "cannot pin the latency peers to separate cores (taskset, {cores} cores): \
             the spinning loops yield between polls"
        );
        (None, Wait::Yield)
    };
    let prefix = format!("bench-lat-{}", std::process::id());
    let dir = std::env::temp_dir();
    let measured = (|| {
        Ok::<_, anyhow::Error>([
            sim_latency::ipc_latency(&prefix, samples, Wait::Block, peer_core)?,
            sim_latency::uds_latency(&dir, samples, Wait::Block, peer_core)?,
            sim_latency::ipc_latency(&prefix, samples, spin, peer_core)?,
            sim_latency::uds_latency(&dir, samples, spin, peer_core)?,
        ])
    })();
    if pinned {
        sim_latency::unpin_self();
    }
    let [ipc_block, uds_block, ipc_spin, uds_spin] = measured?;
    Ok(vec![
        Figure::new("ipc_blocking_latency_p50_ns", ipc_block, "ns"),
        Figure::new("uds_blocking_latency_p50_ns", uds_block, "ns"),
        Figure::new("ipc_vs_uds_blocking_ratio", uds_block / ipc_block, "x"),
        Figure::new("ipc_spinning_latency_p50_ns", ipc_spin, "ns"),
        Figure::new("uds_spinning_latency_p50_ns", uds_spin, "ns"),
        Figure::new("ipc_vs_uds_spinning_ratio", uds_spin / ipc_spin, "x"),
    ])
}

/// Measures the suite and returns its figures.
pub fn run(args: Args) -> anyhow::Result<Vec<Figure>> {
    if let Some(kind) = &args.peer {
        let endpoint = args
            .endpoint
            .as_deref()
            .context("--peer needs --endpoint")?;
        sim_latency::peer(kind, endpoint)?;
        return Ok(Vec::new());
    }
    let (step_hz, moving) = step_rate(100, args.steps)?;
    let mut figures = vec![
        Figure::new("step_hz_100_robots", step_hz, "hz"),
        Figure::new("step_hz_100_robots_moving", moving as f64, "count"),
    ];
    figures.extend(latencies(args.samples)?);
    figures.push(Figure::new(
        "payload_bytes",
        sim_latency::payload_size() as f64,
        "bytes",
    ));
    Ok(figures)
}
