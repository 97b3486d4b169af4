//! `adaptask bench mission`: the runtime's figures — the whole mission as
//! fast as possible, an adaptable decision, a hot deploy until the robots are
//! ready, and the restart of a robot process it replaces; a killed robot
//! process's role taken over by a spare (`robot_loss_to_replacement_ms`:
//! from the coordinator seeing it lost until the spare holds its plans,
//! over iceoryx2 processes in `spare-robot-bedridden-alone`); then the same
//! decision and deploy over Zenoh, and how soon the router sees a robot
//! process gone.
//!
//! Every figure runs the product's own path: the embedded lock-step run
//! (in-process bus and link), the multi-process run (iceoryx2) or
//! `run --zenoh` ([`ZenohRun`]: the coordinator on a router on loopback,
//! the simulator and each robot a client process of it), the real plugins,
//! the AOT cache warmed once before measuring.
//!
//! `coordinator_resume_ms` is a coordinator restarted in process while the
//! carrier drives, until every robot rejoined it ([`coordinator_resume`]).
//!
//! `journal_commit_us` is one deploy made durable in the coordinator's
//! journal (`Journal::record_change`, the call a deploy waits for: the
//! bed-table alternative with its two plugins, a redb commit with fsync),
//! against a baseline of the same bytes written to a new file and
//! `fsync`ed (`sync_all`), in the same directory, alternating.
//!
//! The Zenoh figures (`zenoh_*`) are measured in a child process of this
//! one (`--zenoh-figures`, hidden), whose robot and simulator processes
//! write their live log to its standard output, which goes nowhere:
//!
//! - `zenoh_decision_round_trip_us` — as `decision_round_trip_ipc_us`: from
//!   the coordinator marking `deliver_meal` decided until it knows the
//!   carrier's choice. There is no lock step: the simulator runs at
//!   `--zenoh-speed` (default 20) and a robot handles bus messages when it
//!   ticks, on each world state (every 50 ms / speed, 2.5 ms at 20);
//! - `zenoh_deploy_to_ready_ms` — as `deploy_to_ready_ms`;
//! - `zenoh_loss_detect_killed_ms` — from SIGKILL to a robot process (one
//!   the coalition does not need) until a `PresenceWatch` on the router's
//!   session reports its departure, with a link lease of 1000 ms; the
//!   signal is sent by `kill(1)` and the clock starts when that program is
//!   running, before its signal, so the figure is an upper bound;
//!   `zenoh_loss_detect_ms` is the same figure, by the name;
//! - `zenoh_loss_detect_frozen_ms` — the same from SIGSTOP to another such
//!   robot (killed afterwards): its lease runs out.

use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

use adaptask_coordinator::DeployRequest;
use adaptask_run::{EmbeddedRun, ProcessRun, ProcessesConfig, RunConfig, ZenohRun, ZenohRunConfig};
use adaptask_zenoh::{Presence, PresenceWatch};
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
    /// Simulated seconds per wall second of the Zenoh runs (no lock step there).
    #[arg(long, default_value_t = 20.0)]
    pub zenoh_speed: f64,
    /// Internal: measure only the Zenoh figures, writing them to this file as JSON lines.
    #[arg(long, hide = true)]
    pub zenoh_figures: Option<PathBuf>,
    /// Internal: the AOT cache the Zenoh figures use (warmed by the parent).
    #[arg(long, hide = true)]
    pub cache: Option<PathBuf>,
}

const SCENARIO: &str = "bedridden-alone.yaml";
const NEW_ALTERNATIVE: &str = "bed_table_service";
/// Steps after which a measurement counts as stuck.
const WATCHDOG_STEPS: u64 = 40_000;
/// The Zenoh link lease of the loss figures, milliseconds.
const LEASE_MS: u64 = 1000;
/// How long a Zenoh measurement waits for anything before it fails.
const ZENOH_WATCHDOG: Duration = Duration::from_secs(60);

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

/// A multi-process run of `config`, ticked until every coalition robot holds its plans.
fn start_ready(config: RunConfig) -> anyhow::Result<ProcessRun> {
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
    Ok(run)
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
        let mut run = start_ready(config)?;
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

/// Over iceoryx2 with robot processes, in `spare-robot-bedridden-alone`: the
/// assistant robot's process is killed while it waits for the choice; from
/// the moment the coordinator sees it lost (its heartbeats stopped for the
/// mission's `lost_after_s`) until the spare holds the lost robot's plans
/// and their plugins (`Ready`).
fn robot_loss(dir: &Path, cache: &Path, samples: usize) -> anyhow::Result<Vec<Figure>> {
    let mut replacement_ms = Vec::new();
    for _ in 0..samples {
        let mut config = config(dir, cache);
        config.scenario = Some(dir.join("scenarios/spare-robot-bedridden-alone.yaml"));
        let mut run = start_ready(config)?;
        run.kill_robot("turtlebot2")?;
        tick_until(&mut run, "the killed robot being seen lost", |run| {
            run.coordinator().phase("turtlebot2") == Some(adaptask_coordinator::RobotPhase::Lost)
        })?;
        let seen = Instant::now();
        tick_until(&mut run, "the spare holding the plans", |run| {
            run.coordinator().is_ready("turtlebot5")
        })?;
        replacement_ms.push(seen.elapsed().as_secs_f64() * 1e3);
        run.stop();
    }
    Ok(vec![Figure::new(
        "robot_loss_to_replacement_ms",
        median(replacement_ms),
        "ms",
    )])
}

/// `coordinator_resume_ms`, in the embedded lock-step run of the
/// benchmark scenario with a journal: the coordinator is restarted in
/// process while the carrier drives (200 steps after every robot holds its
/// plans); from the restart (the old coordinator dropped, the new one
/// opening the journal and rebuilding the mission) until every coalition
/// robot rejoined it. Baseline, in the same run: from the same run's start
/// (the coordinator created) until the coalition formed and every robot held
/// its plans, the work a restart without the journal would redo.
fn coordinator_resume(dir: &Path, cache: &Path, samples: usize) -> anyhow::Result<Figure> {
    let (mut resume_ms, mut start_ms) = (Vec::new(), Vec::new());
    for _ in 0..samples {
        let state = tempfile::tempdir().context("cannot create a state directory")?;
        let mut config = config(dir, cache);
        config.journal = Some(adaptask_coordinator::JournalOptions {
            dir: Some(state.path().to_path_buf()),
            ..Default::default()
        });
        let started = Instant::now();
        let mut run = EmbeddedRun::new(&config)?;
        while !run.coordinator().all_ready() {
            embedded_step(&mut run, "every robot holding its plans")?;
        }
        start_ms.push(started.elapsed().as_secs_f64() * 1e3);
        for _ in 0..200 {
            embedded_step(&mut run, "the carrier driving")?;
        }
        let restarted = Instant::now();
        run.restart_coordinator()?;
        loop {
            embedded_step(&mut run, "every robot rejoining")?;
            if let Some(all) = run.coordinator().reconciled() {
                if !all {
                    bail!("a robot did not rejoin the restarted coordinator");
                }
                break;
            }
        }
        resume_ms.push(restarted.elapsed().as_secs_f64() * 1e3);
        let report = run.run(WATCHDOG_STEPS)?;
        if !report.completed {
            bail!(
                "the restarted mission did not complete: {:?}",
                report.failure
            );
        }
    }
    Ok(Figure::with_baseline(
        "coordinator_resume_ms",
        median(resume_ms),
        "ms",
        median(start_ms),
    ))
}

/// One embedded step; an error once the mission ended or the watchdog passed
/// before `what`.
fn embedded_step(run: &mut EmbeddedRun, what: &str) -> anyhow::Result<()> {
    if run.outcome().is_some() || run.steps() > WATCHDOG_STEPS {
        bail!(
            "the benchmark mission ended before {what}: {:?}",
            run.outcome()
        );
    }
    run.step()?;
    Ok(())
}

/// One deploy made durable in the journal, against the same bytes written
/// and fsynced to a file of their own.
fn journal_commit(dir: &Path, samples: usize) -> anyhow::Result<Figure> {
    use adaptask_coordinator::journal::{JournalChange, JournaledPlugin};
    use adaptask_coordinator::{Journal, JournalOptions, sha256_hex};
    use std::io::Write as _;
    let request = deploy_request(dir)?;
    let plugins: Vec<(String, Vec<u8>)> = ["trigger-bedridden-alone", "skill-unfold-bed-table"]
        .iter()
        .map(|name| super::plugins::component(name).map(|bytes| (name.to_string(), bytes)))
        .collect::<anyhow::Result<_>>()?;
    let change = JournalChange::Deploy {
        path: request.path.display().to_string(),
        yaml: request.yaml.clone(),
        plugins: plugins
            .iter()
            .map(|(name, bytes)| JournaledPlugin {
                name: name.clone(),
                sha256: sha256_hex(bytes),
            })
            .collect(),
    };
    let state = tempfile::tempdir().context("cannot create a state directory")?;
    let mut journal = Journal::open_with(
        &JournalOptions {
            dir: Some(state.path().to_path_buf()),
            resume: false,
            reconcile: false,
        },
        "bench",
    )?;
    let bytes: Vec<u8> = plugins
        .iter()
        .flat_map(|(_, b)| b.iter().copied())
        .chain(request.yaml.bytes())
        .collect();
    let (mut commit_us, mut fsync_us) = (Vec::new(), Vec::new());
    for i in 0..samples.max(5) * 4 {
        let started = Instant::now();
        journal.record_change(&change, &plugins)?;
        commit_us.push(started.elapsed().as_secs_f64() * 1e6);
        let started = Instant::now();
        let mut file = std::fs::File::create(state.path().join(format!("baseline-{i}")))?;
        file.write_all(&bytes)?;
        file.sync_all()?;
        fsync_us.push(started.elapsed().as_secs_f64() * 1e6);
    }
    Ok(Figure::with_baseline(
        "journal_commit_us",
        median(commit_us),
        "us",
        median(fsync_us),
    ))
}

/// Over Zenoh (`run --zenoh` on loopback), one run per sample: a deploy of
/// the new alternative until every robot it involves is ready, the
/// decision's round trip, then two robots the coalition does not need seen
/// gone by the router: one frozen (SIGSTOP), one killed (SIGKILL).
fn zenoh(dir: &Path, cache: &Path, samples: usize, speed: f64) -> anyhow::Result<Vec<Figure>> {
    let mut deploy_ms = Vec::new();
    let mut round_trip_us = Vec::new();
    let mut killed_ms = Vec::new();
    let mut frozen_ms = Vec::new();
    for _ in 0..samples {
        let mut config = config(dir, cache);
        config.without = vec![NEW_ALTERNATIVE.into()];
        let mut run = ZenohRun::start(&ZenohRunConfig {
            run: config,
            speed,
            executable: std::env::current_exe()?,
            lease_ms: LEASE_MS,
            heartbeat_timeout_s: 60.0,
            trace: None,
            svg: None,
        })?;
        zenoh_tick_until(&mut run, "every robot being ready", |run| {
            coordinator(run).all_ready()
        })?;
        let started = Instant::now();
        let report = coordinator(&mut run).deploy(deploy_request(dir)?)?;
        let involved: Vec<String> = report.updated.iter().map(|u| u.robot.clone()).collect();
        zenoh_tick_until(&mut run, "the deployed plans being ready", |run| {
            involved
                .iter()
                .all(|robot| coordinator(run).is_ready(robot))
        })?;
        deploy_ms.push(started.elapsed().as_secs_f64() * 1e3);
        let decision = |run: &mut ZenohRun| {
            let (decided, choice) = coordinator(run).decision("deliver_meal");
            (decided, choice.is_some())
        };
        zenoh_tick_until(&mut run, "the carrier deciding", |run| decision(run).0)?;
        let started = Instant::now();
        zenoh_tick_until(&mut run, "the carrier's choice", |run| decision(run).1)?;
        round_trip_us.push(started.elapsed().as_secs_f64() * 1e6);
        // Two robots outside the coalition: losing them does not end the mission.
        let coalition: Vec<String> = coordinator(&mut run)
            .status()
            .coalition
            .into_values()
            .collect();
        let spare: Vec<String> = run
            .service()
            .robots()
            .iter()
            .filter(|robot| !coalition.contains(robot))
            .cloned()
            .collect();
        let [frozen, killed, ..] = spare.as_slice() else {
            bail!("the scenario needs two robots outside the coalition, it has {spare:?}");
        };
        let service = run.service();
        let watch = PresenceWatch::open(service.session(), service.mission())?;
        frozen_ms.push(departure_after(&mut run, &watch, frozen, "-STOP")?);
        killed_ms.push(departure_after(&mut run, &watch, killed, "-KILL")?);
        if let Some(pid) = run.robot_pid(frozen) {
            signal(pid, "-KILL")?;
        }
        run.stop();
    }
    let killed = median(killed_ms);
    Ok(vec![
        Figure::new("zenoh_decision_round_trip_us", median(round_trip_us), "us"),
        Figure::new("zenoh_deploy_to_ready_ms", median(deploy_ms), "ms"),
        Figure::new("zenoh_loss_detect_killed_ms", killed, "ms"),
        Figure::new("zenoh_loss_detect_frozen_ms", median(frozen_ms), "ms"),
        Figure::new("zenoh_loss_detect_ms", killed, "ms"),
    ])
}

/// The coordinator of a Zenoh run.
fn coordinator(run: &mut ZenohRun) -> &mut adaptask_coordinator::Coordinator {
    run.service().coordinator()
}

/// Ticks the coordinator service until `done` holds (a watchdog of 60 s wall).
fn zenoh_tick_until(
    run: &mut ZenohRun,
    what: &str,
    mut done: impl FnMut(&mut ZenohRun) -> bool,
) -> anyhow::Result<()> {
    let deadline = Instant::now() + ZENOH_WATCHDOG;
    while !done(run) {
        if Instant::now() > deadline {
            bail!("watchdog: {what} did not happen within {ZENOH_WATCHDOG:?}");
        }
        if let Some(outcome) = run.service().coordinator().outcome() {
            bail!("the mission ended before {what}: {outcome}");
        }
        run.service().tick(None)?;
    }
    Ok(())
}

/// Sends `signal` to `pid` with `kill(1)`; returns when `kill` was running
/// (spawned and exec'd: before its signal).
fn signal(pid: u32, signal: &str) -> anyhow::Result<Instant> {
    let mut kill = std::process::Command::new("kill")
        .args([signal, &pid.to_string()])
        .spawn()
        .context("cannot run kill")?;
    let at = Instant::now();
    let status = kill.wait()?;
    if !status.success() {
        bail!("kill {signal} {pid}: {status}");
    }
    Ok(at)
}

/// Milliseconds from sending `sig` to `robot`'s process until `watch` (on
/// the router's session) reports its departure; the coordinator service
/// goes on ticking meanwhile, as it does in a mission.
fn departure_after(
    run: &mut ZenohRun,
    watch: &PresenceWatch,
    robot: &str,
    sig: &str,
) -> anyhow::Result<f64> {
    let pid = run
        .robot_pid(robot)
        .with_context(|| format!("no process for robot `{robot}`"))?;
    let stop = std::sync::atomic::AtomicBool::new(false);
    std::thread::scope(|scope| {
        let (tx, rx) = std::sync::mpsc::channel();
        let stop = &stop;
        scope.spawn(move || {
            let deadline = Instant::now() + ZENOH_WATCHDOG;
            while Instant::now() < deadline && !stop.load(std::sync::atomic::Ordering::Relaxed) {
                if let Some(Presence::Left(name)) = watch.next(Duration::from_millis(100))
                    && name == robot
                {
                    let _ = tx.send(Instant::now());
                    return;
                }
            }
        });
        let measured = (|| {
            let sent = signal(pid, sig)?;
            loop {
                match rx.try_recv() {
                    Ok(at) => return Ok(at.duration_since(sent).as_secs_f64() * 1e3),
                    Err(std::sync::mpsc::TryRecvError::Empty) => run.service().tick(None)?,
                    Err(std::sync::mpsc::TryRecvError::Disconnected) => bail!(
                        "the router did not see robot `{robot}` go within {ZENOH_WATCHDOG:?} of kill {sig}"
                    ),
                }
            }
        })();
        stop.store(true, std::sync::atomic::Ordering::Relaxed);
        measured
    })
}

/// Runs [`zenoh`] in a child process (`--zenoh-figures`), so that the live
/// log its robot and simulator processes print goes nowhere, and reads its figures.
fn zenoh_in_child(args: &Args, cache: &Path, samples: usize) -> anyhow::Result<Vec<Figure>> {
    let out = tempfile::NamedTempFile::new().context("cannot create a file for the figures")?;
    let status = std::process::Command::new(std::env::current_exe()?)
        .args(["bench", "mission", "--samples", &samples.to_string()])
        .arg("--mission")
        .arg(&args.mission)
        .args(["--zenoh-speed", &args.zenoh_speed.to_string()])
        .arg("--cache")
        .arg(cache)
        .arg("--zenoh-figures")
        .arg(out.path())
        .stdin(std::process::Stdio::null())
        .stdout(std::process::Stdio::null())
        .status()
        .context("cannot start the Zenoh measurement")?;
    if !status.success() {
        bail!("the Zenoh measurement failed ({status})");
    }
    let text = std::fs::read_to_string(out.path())?;
    text.lines()
        .map(|line| {
            let figure: serde_json::Value = serde_json::from_str(line)?;
            let name = figure["name"].as_str().context("a figure without a name")?;
            let value = figure["value"].as_f64().unwrap_or(f64::NAN);
            let unit = figure["unit"].as_str().unwrap_or_default();
            Ok(Figure::new(name, value, unit))
        })
        .collect()
}

/// Runs the suite.
pub fn run(args: Args) -> anyhow::Result<Vec<Figure>> {
    let samples = args.samples.max(1);
    let dir = args.mission.as_path();
    if !(args.zenoh_speed > 0.0 && args.zenoh_speed.is_finite()) {
        bail!("--zenoh-speed {}: give a positive number", args.zenoh_speed);
    }
    if let Some(out) = &args.zenoh_figures {
        let cache = args
            .cache
            .as_deref()
            .context("--zenoh-figures needs --cache")?;
        let mut text = String::new();
        for figure in zenoh(dir, cache, samples, args.zenoh_speed)? {
            text.push_str(&serde_json::to_string(&figure)?);
            text.push('\n');
        }
        std::fs::write(out, text).with_context(|| format!("cannot write {}", out.display()))?;
        return Ok(Vec::new());
    }
    let cache = tempfile::tempdir().context("cannot create a cache directory")?;
    // Warm the AOT cache: one run compiles every plugin it uses.
    EmbeddedRun::new(&config(dir, cache.path()))?.run(WATCHDOG_STEPS)?;
    let mut figures = whole_mission(dir, cache.path(), samples)?;
    figures.push(decision_in_process(dir, cache.path(), samples)?);
    figures.push(round_trip_in_process(dir, cache.path(), samples)?);
    figures.extend(processes(dir, cache.path(), samples)?);
    figures.extend(robot_loss(dir, cache.path(), samples)?);
    figures.push(journal_commit(dir, samples)?);
    figures.push(coordinator_resume(dir, cache.path(), samples)?);
    figures.extend(zenoh_in_child(&args, cache.path(), samples)?);
    Ok(figures)
}
