//! `adaptask bench mission`: the runtime's figures — the whole mission as
//! fast as possible, an adaptable decision, a hot deploy until the robots are
//! ready, and the restart of a robot process it replaces.
//!
//! Every figure runs the product's own path: the embedded lock-step run
//! (in-process bus and link) or the multi-process run (iceoryx2), the real
//! plugins, the AOT cache warmed once before measuring.

use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

use adaptask_coordinator::DeployRequest;
use adaptask_run::{EmbeddedRun, ProcessRun, ProcessesConfig, RunConfig};
use anyhow::{Context, bail};

use super::Common;
use super::report::Figure;

/// Arguments of `adaptask bench mission`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// Output options.
    #[command(flatten)]
    pub common: Common,
    /// Samples per figure (the median is reported).
    #[arg(long, default_value_t = 5)]
    pub samples: usize,
    /// The food-delivery mission folder.
    #[arg(long, default_value = "missions/food-delivery")]
    pub mission: PathBuf,
}

const SCENARIO: &str = "bedridden-alone.yaml";
const NEW_ALTERNATIVE: &str = "bed_table_service";
/// Steps after which a measurement counts as stuck.
const WATCHDOG_STEPS: u64 = 40_000;

fn median(mut values: Vec<f64>) -> f64 {
    values.sort_by(f64::total_cmp);
    values.get(values.len() / 2).copied().unwrap_or(f64::NAN)
}

fn config(dir: &Path, cache: &Path) -> RunConfig {
    let mut config = RunConfig::new(dir);
    config.scenario = Some(dir.join("scenarios").join(SCENARIO));
    config.cache_dir = Some(cache.to_path_buf());
    config
}

fn deploy_request(dir: &Path) -> anyhow::Result<DeployRequest> {
    let path = dir
        .join("alternatives")
        .join(format!("{NEW_ALTERNATIVE}.yaml"));
    Ok(DeployRequest {
        yaml: std::fs::read_to_string(&path)
            .with_context(|| format!("cannot read {}", path.display()))?,
        path,
        plugins: Vec::new(),
    })
}

/// The whole mission, as fast as possible.
fn whole_mission(dir: &Path, cache: &Path, samples: usize) -> anyhow::Result<Vec<Figure>> {
    let mut wall = Vec::new();
    let mut factor = Vec::new();
    for _ in 0..samples {
        let report = EmbeddedRun::new(&config(dir, cache))?.run(WATCHDOG_STEPS)?;
        if !report.completed {
            bail!(
                "the benchmark mission did not complete: {:?}",
                report.failure
            );
        }
        wall.push(report.wall.as_secs_f64() * 1e3);
        factor.push(report.realtime_factor());
    }
    Ok(vec![
        Figure::new("mission_wall_ms", median(wall), "ms"),
        Figure::new("mission_realtime_factor", median(factor), "x"),
    ])
}

/// From the carrier reaching the adaptable task until every coalition robot
/// knows the choice (three alternatives), in-process lock step.
fn decision_in_process(dir: &Path, cache: &Path, samples: usize) -> anyhow::Result<Figure> {
    let mut micros = Vec::new();
    for _ in 0..samples {
        let mut run = EmbeddedRun::new(&config(dir, cache))?;
        while !run.robots().iter().any(|r| r.deciding().is_some()) {
            if run.steps() > WATCHDOG_STEPS {
                bail!("the carrier never reached the adaptable task");
            }
            run.step()?;
        }
        let coalition: Vec<String> = run.coordinator().status().coalition.into_values().collect();
        let started = Instant::now();
        while !run
            .robots()
            .iter()
            .filter(|r| coalition.iter().any(|c| c == r.id()))
            .all(|r| r.knows_choice("deliver_meal"))
        {
            run.step()?;
        }
        micros.push(started.elapsed().as_secs_f64() * 1e6);
    }
    Ok(Figure::new("adaptable_decision_us", median(micros), "us"))
}

/// Like `decision_round_trip_ipc_us`, in process: from the coordinator
/// marking the task decided until it knows the carrier's choice.
fn round_trip_in_process(dir: &Path, cache: &Path, samples: usize) -> anyhow::Result<Figure> {
    let mut micros = Vec::new();
    for _ in 0..samples {
        let mut run = EmbeddedRun::new(&config(dir, cache))?;
        let state = |run: &mut EmbeddedRun| {
            let (decided, choice) = run.coordinator().decision("deliver_meal");
            (decided, choice.is_some())
        };
        while !state(&mut run).0 {
            if run.steps() > WATCHDOG_STEPS {
                bail!("the carrier never reached the adaptable task");
            }
            run.step()?;
        }
        let started = Instant::now();
        while !state(&mut run).1 {
            run.step()?;
        }
        micros.push(started.elapsed().as_secs_f64() * 1e6);
    }
    Ok(Figure::new("decision_round_trip_us", median(micros), "us"))
}

/// Whether the coordinator marked `deliver_meal` decided, and whether it knows the choice.
fn decided(run: &mut ProcessRun) -> (bool, bool) {
    let (decided, choice) = run.coordinator().decision("deliver_meal");
    (decided, choice.is_some())
}

fn ready_at(run: &mut ProcessRun, robot: &str) -> Option<f64> {
    run.coordinator().ready_at_s(robot)
}

/// Ticks the multi-process run until `done` holds (a watchdog of 60 s wall).
fn tick_until(
    run: &mut ProcessRun,
    what: &str,
    mut done: impl FnMut(&mut ProcessRun) -> bool,
) -> anyhow::Result<()> {
    let deadline = Instant::now() + Duration::from_secs(60);
    while !done(run) {
        if Instant::now() > deadline {
            bail!("watchdog: {what} did not happen within 60 s");
        }
        if let Some(outcome) = run.coordinator().outcome() {
            bail!("the mission ended before {what}: {outcome}");
        }
        run.tick(None)?;
    }
    Ok(())
}

/// Over iceoryx2 with robot processes: a deploy of a new alternative with a
/// new trigger until every robot it involves is ready, and the restart of
/// the assistant robot's process until it is ready again.
fn processes(dir: &Path, cache: &Path, samples: usize) -> anyhow::Result<Vec<Figure>> {
    let mut deploy_ms = Vec::new();
    let mut restart_ms = Vec::new();
    let mut round_trip_us = Vec::new();
    for _ in 0..samples {
        let mut config = config(dir, cache);
        config.without = vec![NEW_ALTERNATIVE.into()];
        let mut run = ProcessRun::start(&ProcessesConfig {
            run: config,
            executable: std::env::current_exe()?,
            heartbeat_timeout_s: 60.0,
            trace: None,
            svg: None,
            echo: false,
        })?;
        tick_until(&mut run, "every robot being ready", |run| {
            run.coordinator().all_ready()
        })?;
        // Deploy: until every robot the deploy involves holds its plan and plugins.
        let started = Instant::now();
        let report = run.coordinator().deploy(deploy_request(dir)?)?;
        let involved: Vec<String> = report.updated.iter().map(|u| u.robot.clone()).collect();
        tick_until(&mut run, "the deployed plans being ready", |run| {
            involved
                .iter()
                .all(|robot| run.coordinator().is_ready(robot))
        })?;
        deploy_ms.push(started.elapsed().as_secs_f64() * 1e3);
        // Restart (before the decision, while the assistant robot waits):
        // kill its process and start it again.
        let robot = "turtlebot2";
        let (program, args) = run
            .robot_command(robot)
            .context("the assistant robot runs as a process")?;
        let before = ready_at(&mut run, robot);
        let started = Instant::now();
        run.kill_robot(robot)?;
        run.restart_robot(robot, &program, &args)?;
        tick_until(&mut run, "the restarted robot being ready", |run| {
            ready_at(run, robot) != before
        })?;
        restart_ms.push(started.elapsed().as_secs_f64() * 1e3);
        // The decision's round trip: the coordinator marks the task decided
        // and answers; the carrier evaluates and reports its choice.
        tick_until(&mut run, "the carrier deciding", |run| decided(run).0)?;
        let started = Instant::now();
        tick_until(&mut run, "the carrier's choice", |run| decided(run).1)?;
        round_trip_us.push(started.elapsed().as_secs_f64() * 1e6);
        run.stop();
    }
    let deploy = median(deploy_ms);
    let restart = median(restart_ms);
    Ok(vec![
        Figure::new("decision_round_trip_ipc_us", median(round_trip_us), "us"),
        Figure::new("deploy_to_ready_ms", deploy, "ms"),
        Figure::with_baseline("restart_robot_ms", restart, "ms", deploy),
        Figure::new("deploy_vs_restart_ratio", restart / deploy, "x"),
    ])
}

/// Runs the suite.
pub fn run(args: Args) -> anyhow::Result<Vec<Figure>> {
    let cache = tempfile::tempdir().context("cannot create a cache directory")?;
    let samples = args.samples.max(1);
    let dir = args.mission.as_path();
    // Warm the AOT cache: one run compiles every plugin it uses.
    EmbeddedRun::new(&config(dir, cache.path()))?.run(WATCHDOG_STEPS)?;
    let mut figures = whole_mission(dir, cache.path(), samples)?;
    figures.push(decision_in_process(dir, cache.path(), samples)?);
    figures.push(round_trip_in_process(dir, cache.path(), samples)?);
    figures.extend(processes(dir, cache.path(), samples)?);
    Ok(figures)
}
