//! `adaptask bench sim`: simulation step rate with 100 robots (step plus
//! world-state publish over iceoryx2), one-way IPC latency against a Unix
//! socket, and the real-time factor of the food-delivery world.

#[path = "sim_latency.rs"]
mod sim_latency;

use std::path::PathBuf;
use std::time::Instant;

use adaptask_mission::map::{Map, Wall};
use adaptask_sim::{BURGER, GoalScript, Meal, RobotSpec, Server, WAFFLE, World, WorldSpec};
use adaptask_sim_ipc::{CommandKind, RobotCommand, ServiceNames, SimLink};
use anyhow::Context;
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

use super::Common;
use super::report::Figure;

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
    /// The food-delivery mission folder (for `realtime_factor_food_delivery`).
    #[arg(long, default_value = "missions/food-delivery")]
    pub mission: PathBuf,
    /// Internal: run as the latency peer (`ipc` or `uds`) of another bench process.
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

fn step_rate(robots: usize, steps: u64) -> anyhow::Result<f64> {
    let map = hall();
    let mut rng = ChaCha8Rng::seed_from_u64(100);
    let specs: Vec<RobotSpec> = (0..robots)
        .map(|i| RobotSpec {
            id: format!("r{i}"),
            model: if i % 2 == 0 { BURGER } else { WAFFLE },
            x: 2.0 + (i % 10) as f64 * 4.0,
            y: 2.0 + (i / 10) as f64 * 4.0,
            theta: 0.0,
        })
        .collect();
    let mut world = World::new(WorldSpec {
        map,
        robots: specs,
        humans: Vec::new(),
        meal: Meal::InKitchen,
        bed_table_unfolded: false,
        seed: 100,
        dt: adaptask_sim::DEFAULT_DT,
    })?;
    for i in 0..robots {
        let (x, y) = (rng.random_range(1.0..39.0), rng.random_range(1.0..39.0));
        world.apply(&RobotCommand::new(
            i as u64,
            &format!("r{i}"),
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
    let started = Instant::now();
    for _ in 0..steps {
        server.tick(&mut world)?;
    }
    Ok(steps as f64 / started.elapsed().as_secs_f64())
}

fn realtime_factor(mission: &std::path::Path) -> anyhow::Result<f64> {
    let scenario = mission.join("scenarios/self-sufficient.yaml");
    let mut world = adaptask_sim::load_world(mission, &scenario).with_context(|| {
        format!(
            "load {} (run from the repository root or pass --mission)",
            scenario.display()
        )
    })?;
    let mut script = GoalScript::new(100);
    script.push("turtlebot1", "kitchen");
    script.push("turtlebot1", "patient_table");
    script.push("turtlebot1", "home");
    let prefix = format!("bench-rtf-{}", std::process::id());
    let mut server = Server::new(SimLink::ipc(&ServiceNames::new(&prefix))?);
    let started = Instant::now();
    while !script.finished() && world.step_count() < 20_000 {
        script.tick(&mut world);
        server.tick(&mut world)?;
    }
    Ok(world.time() / started.elapsed().as_secs_f64())
}

/// Measures the suite and returns its figures.
pub fn run(args: Args) -> anyhow::Result<Vec<Figure>> {
    if let Some(kind) = &args.peer {
        let endpoint = args
            .endpoint
            .as_deref()
            .context("--peer needs --endpoint")?;
        match kind.as_str() {
            "ipc" => sim_latency::ipc_peer(endpoint)?,
            "uds" => sim_latency::uds_peer(endpoint)?,
            other => anyhow::bail!("unknown peer kind `{other}`"),
        }
        return Ok(Vec::new());
    }
    let step_hz = step_rate(100, args.steps)?;
    let rtf = realtime_factor(&args.mission)?;
    let pinned = sim_latency::pin_self(0);
    if !pinned {
        tracing::warn!("taskset unavailable: latency peers are not pinned to separate cores");
    }
    let prefix = format!("bench-lat-{}", std::process::id());
    let ipc = sim_latency::ipc_latency(&prefix, args.samples, pinned);
    let uds = sim_latency::uds_latency(&std::env::temp_dir(), args.samples, pinned);
    if pinned {
        sim_latency::unpin_self();
    }
    let (ipc, uds) = (ipc?, uds?);
    Ok(vec![
        Figure::new("step_hz_100_robots", step_hz, "hz"),
        Figure::new("ipc_latency_p50_ns", ipc, "ns"),
        Figure::new("uds_latency_p50_ns", uds, "ns"),
        Figure::new("ipc_vs_uds_ratio", uds / ipc, "x"),
        Figure::new("realtime_factor_food_delivery", rtf, "x"),
        Figure::new("payload_bytes", sim_latency::payload_size() as f64, "bytes"),
    ])
}
