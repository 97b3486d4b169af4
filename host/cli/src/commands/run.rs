//! `adaptask run`: run a mission in the simulated hospital — the coordinator,
//! a robot host per robot and the simulator — and print what happens.

use std::path::PathBuf;
use std::process::ExitCode;

use std::time::Duration;

use adaptask_coordinator::control::rundir::run_dir;
use adaptask_coordinator::{ControlCalls, ControlServer, Outcome};
use adaptask_sim_ipc::WorldState;

use super::dashboard::LiveDashboard;
use adaptask_run::watch::FolderWatch;
use adaptask_run::{EmbeddedRun, Pace, ProcessRun, ProcessesConfig, RunConfig, RunReport};
use anyhow::Context;

/// Arguments of `adaptask run`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// The mission folder.
    pub mission: PathBuf,
    /// The scenario: a file, or a name of the mission's `scenarios/` (`bedridden-alone`)
    /// (default: `scenarios/default.yaml`, else the first scenario by name).
    #[arg(long)]
    pub scenario: Option<PathBuf>,
    /// Overrides the scenario's seed.
    #[arg(long)]
    pub seed: Option<u64>,
    /// Start without this alternative (deploy it later with `adaptask deploy`); repeatable.
    #[arg(long = "without", value_name = "ALTERNATIVE")]
    pub without: Vec<String>,
    /// Simulated time runs this many times faster than real time (1 = real time).
    #[arg(long, conflicts_with = "fast")]
    pub speed: Option<f64>,
    /// As fast as the machine allows (the default without --speed).
    #[arg(long)]
    pub fast: bool,
    /// Run the simulator and each robot as an OS process, over iceoryx2.
    #[arg(long, conflicts_with = "zenoh")]
    pub processes: bool,
    /// Run the coordinator, the simulator and each robot as the services of
    /// a distributed mission (`adaptask coordinator`, `simulator`, `robot`)
    /// over Zenoh on loopback; prints the coordinator's endpoint. There is
    /// no lock step: the simulator runs at --speed (default 1, real time).
    #[arg(long, conflicts_with = "fast")]
    pub zenoh: bool,
    /// With --zenoh: the link lease in milliseconds.
    #[arg(long, value_name = "MS", default_value_t = adaptask_zenoh::DEFAULT_LEASE_MS, requires = "zenoh")]
    pub lease_ms: u64,
    /// Evaluate every trigger at an adaptable task and report each answer,
    /// and name every coalition robot's activity (what it runs or waits for,
    /// since when) every --explain-every simulated seconds.
    #[arg(long)]
    pub explain: bool,
    /// With --explain: simulated seconds between the lines naming every
    /// coalition robot's activity.
    #[arg(
        long,
        value_name = "SECONDS",
        default_value_t = 10.0,
        value_parser = positive_seconds,
        requires = "explain"
    )]
    pub explain_every: f64,
    /// Write the simulation trace (JSON lines) here; a path ending in
    /// `.mcap` gets an MCAP recording instead (world, bus messages, log,
    /// decisions; opens in Foxglove, `adaptask replay`), embedded run only.
    #[arg(long)]
    pub trace: Option<PathBuf>,
    /// Draw the run (SVG) here.
    #[arg(long)]
    pub svg: Option<PathBuf>,
    /// Where compiled plugins are cached (default: the user's cache directory).
    #[arg(long)]
    pub cache_dir: Option<PathBuf>,
    /// Stop the run after this many simulated seconds (default: the
    /// mission's `time_bound_s` plus a minute, else 3600).
    #[arg(long)]
    pub max_sim_s: Option<f64>,
    /// Deploy alternatives (`alternatives/*.yaml`) and plugins
    /// (`plugins/*.wasm`, and plugin projects in `plugins/`, rebuilt when
    /// their sources change) added to or changed in the mission folder while
    /// the run goes on; retract an alternative whose file is removed.
    #[arg(long)]
    pub watch: bool,
    /// With --processes or --zenoh: wall seconds without a heartbeat after
    /// which a robot process counts as lost (default 5 with --processes; 60
    /// with --zenoh, where a robot's presence ends within its lease and
    /// heartbeats are for progress: a robot compiling its plugins on a slow
    /// host is silent for seconds).
    #[arg(long, value_name = "SECONDS")]
    pub heartbeat_timeout_s: Option<f64>,
    /// Probability that perception misses a person present in a room or
    /// reports an absent one (embedded run only; default 0: perfect sensing).
    #[arg(long, default_value_t = 0.0, conflicts_with_all = ["processes", "zenoh"])]
    pub sensing_noise: f64,
    /// Decide the adaptable tasks whose triggers read only the clinical
    /// record at synthesis time, before the coalition is formed: their
    /// triggers run against the knowledge the robots would be sent, and the
    /// plans carry only the chosen alternative. Other tasks are left to the robots.
    #[arg(long, conflicts_with = "watch")]
    pub decide_early: bool,
    #[command(flatten)]
    pub state: super::state::StateArgs,
    #[command(flatten)]
    pub dashboard: super::dashboard::DashboardArgs,
}

/// A positive, finite number of seconds.
fn positive_seconds(text: &str) -> Result<f64, String> {
    match text.parse::<f64>() {
        Ok(s) if s > 0.0 && s.is_finite() => Ok(s),
        _ => Err(format!("`{text}` is not a positive number of seconds")),
    }
}

/// `--explain`: the coordinator names every robot's activity every `--explain-every` seconds.
fn explain_activities(
    args: &Args,
    coordinator: &mut adaptask_coordinator::Coordinator,
) -> anyhow::Result<()> {
    if args.explain {
        coordinator
            .explain_every(Some(args.explain_every))
            .map_err(|s| {
                anyhow::anyhow!("--explain-every {s}: give a positive number of seconds")
            })?;
    }
    Ok(())
}

/// The default cache of compiled plugins: `$XDG_CACHE_HOME/adaptask/aot`,
/// else `$HOME/.cache/adaptask/aot`.
pub fn default_cache_dir() -> Option<PathBuf> {
    let base = std::env::var_os("XDG_CACHE_HOME")
        .map(PathBuf::from)
        .or_else(|| std::env::var_os("HOME").map(|h| PathBuf::from(h).join(".cache")))?;
    Some(base.join("adaptask").join("aot"))
}

fn config(args: &Args) -> RunConfig {
    let mut config = RunConfig::new(&args.mission);
    config.scenario = args.scenario.clone();
    config.seed = args.seed;
    config.without = args.without.clone();
    config.pace = match args.speed {
        Some(speed) if !args.fast => Pace::Speed(speed),
        _ => Pace::Fast,
    };
    config.explain = args.explain;
    config.sensing_noise = args.sensing_noise;
    config.decide_early = args.decide_early;
    config.cache_dir = args.cache_dir.clone().or_else(default_cache_dir);
    config.journal = Some(args.state.options(false));
    config
}

/// How an embedded run ended, as printed, and the exit code that says the same.
fn outcome_line(report: &RunReport) -> (String, ExitCode) {
    let choices: Vec<String> = report
        .choices
        .iter()
        .map(|(task, alt)| format!("{task} → {alt}"))
        .collect();
    let timing = format!(
        "{:.1} s simulated in {} steps, {:.2} s wall ({:.0}× real time)",
        report.sim_time_s,
        report.steps,
        report.wall.as_secs_f64(),
        report.realtime_factor()
    );
    match &report.failure {
        None if report.completed => (
            format!(
                "mission completed: {timing}{}",
                if choices.is_empty() {
                    String::new()
                } else {
                    format!("; chosen: {}", choices.join(", "))
                }
            ),
            ExitCode::SUCCESS,
        ),
        Some(reason) => (
            format!("mission failed: {reason} ({timing})"),
            ExitCode::FAILURE,
        ),
        None => (format!("mission did not end ({timing})"), ExitCode::FAILURE),
    }
}

/// How a run with an [`Outcome`] ended, as printed, and its exit code.
fn outcome_of(outcome: Option<&Outcome>, timing: &str, choices: &[String]) -> (String, ExitCode) {
    match outcome {
        Some(Outcome::Completed) => (
            format!(
                "mission completed: {timing}; chosen: {}",
                choices.join(", ")
            ),
            ExitCode::SUCCESS,
        ),
        Some(Outcome::Failed { reason }) => (
            format!("mission failed: {reason} ({timing})"),
            ExitCode::FAILURE,
        ),
        None => (format!("mission did not end ({timing})"), ExitCode::FAILURE),
    }
}

/// The async runtime the control endpoint's server runs on.
pub(crate) fn control_runtime() -> anyhow::Result<tokio::runtime::Runtime> {
    tokio::runtime::Builder::new_multi_thread()
        .worker_threads(1)
        .enable_all()
        .build()
        .context("cannot start the async runtime")
}

/// Starts the control endpoint (`adaptask deploy`, `retract`, `status`).
/// Without one the run still goes on, with a warning.
pub(crate) fn control(mission: &str) -> Option<(ControlServer, ControlCalls)> {
    let started = run_dir(mission).and_then(|dir| ControlServer::start(&dir));
    match started {
        Ok((server, calls)) => {
            println!(
                "control endpoint: {} (adaptask deploy | retract | status)",
                server.socket().display()
            );
            Some((server, calls))
        }
        Err(e) => {
            println!("warning: no control endpoint, deploys are not possible: {e}");
            None
        }
    }
}

/// Runs `adaptask run`.
pub fn run(args: Args) -> anyhow::Result<ExitCode> {
    if let Some(path) = args.trace.as_ref().filter(|p| adaptask_trace::is_mcap(p))
        && (args.processes || args.zenoh)
    {
        anyhow::bail!(
            "--trace {}: only the embedded run writes MCAP recordings; with --processes or --zenoh give a JSON-lines trace (e.g. run.jsonl)",
            path.display()
        );
    }
    let mut config = config(&args);
    // The mission folder's own plugins, built first if need be (with a progress line each).
    match super::folder::plugins_or_report(&args.mission) {
        Ok(plugins) => config.plugins = Some(adaptask_run::PluginSet(plugins)),
        Err(code) => return Ok(code),
    }
    let folder = adaptask_run::load_mission(&config)?;
    let max_sim_s = args
        .max_sim_s
        .or(folder.mission.limits.time_bound_s.map(|t| t + 60.0))
        .unwrap_or(3600.0);
    println!(
        "running mission {} in scenario {}{}",
        folder.mission.name,
        config.scenario_path()?.display(),
        if args.processes {
            " (simulator and robots as processes, over iceoryx2)"
        } else if args.zenoh {
            " (coordinator, simulator and robots as services, over Zenoh)"
        } else {
            ""
        }
    );
    let runtime = control_runtime()?;
    let _entered = runtime.enter();
    let endpoint = control(&folder.mission.name);
    let own_calls = args.dashboard.own_calls(endpoint.is_some());
    let calls = super::dashboard::control_calls(endpoint.as_ref(), own_calls.as_ref());
    let dashboard = args.dashboard.start(calls)?;
    if args.processes {
        return run_processes(&args, config, max_sim_s, calls, dashboard, &runtime);
    }
    if args.zenoh {
        return run_zenoh(&args, config, max_sim_s, calls, dashboard, &runtime);
    }
    let mut dashboard = dashboard;
    let mut run = EmbeddedRun::new(&config)?;
    let mcap = args.trace.as_ref().filter(|p| adaptask_trace::is_mcap(p));
    if let Some(path) = mcap {
        let title = format!("{} — {}", folder.mission.name, scenario_label(&config)?);
        adaptask_trace::record(&mut run, path, &title)?;
    }
    explain_activities(&args, run.coordinator())?;
    let mut watch = match args.watch {
        true => Some(FolderWatch::start(&args.mission, run.coordinator())?),
        false => None,
    };
    let watchdog = (max_sim_s / run.world().dt()).ceil() as u64;
    let mut world = Box::<WorldState>::default();
    while run.outcome().is_none() && run.steps() < watchdog {
        run.step()?;
        if let Some(calls) = calls {
            while let Some((call, responder)) = calls.try_next() {
                responder.reply(run.coordinator().answer(call));
            }
        }
        if let Some(watch) = watch.as_mut() {
            watch.apply(run.coordinator());
        }
        if let Some(dashboard) = dashboard.as_mut() {
            let due = dashboard.due();
            if due {
                run.world().write_state(&mut world);
            }
            dashboard.publish(run.coordinator(), due.then_some(&*world));
        }
    }
    if run.outcome().is_none() {
        run.coordinator()
            .cancel(&format!("no outcome after {max_sim_s} simulated seconds"));
    }
    let report = run.finish()?;
    if mcap.is_some() {
        run.end_observing()?;
    }
    if let Some(path) = &args.trace {
        if mcap.is_none() {
            std::fs::write(path, run.world().trace_text())
                .with_context(|| format!("cannot write {}", path.display()))?;
        }
        println!("trace: {}", path.display());
    }
    if let Some(path) = &args.svg {
        let title = format!("{} — {}", folder.mission.name, scenario_label(&config)?);
        std::fs::write(path, adaptask_sim::svg::render(run.world(), &title))
            .with_context(|| format!("cannot write {}", path.display()))?;
        println!("picture: {}", path.display());
    }
    let (line, code) = outcome_line(&report);
    println!("{line}");
    drop(endpoint);
    if let Some(dashboard) = dashboard {
        run.world().write_state(&mut world);
        dashboard.end(run.coordinator(), Some(&world), &line, &runtime);
    }
    Ok(code)
}

/// The scenario's file name, as the run's pictures and recordings are titled.
fn scenario_label(config: &RunConfig) -> anyhow::Result<String> {
    let scenario = config.scenario_path()?;
    Ok(scenario
        .file_name()
        .unwrap_or_default()
        .to_string_lossy()
        .into_owned())
}

fn run_processes(
    args: &Args,
    config: RunConfig,
    max_sim_s: f64,
    calls: Option<&ControlCalls>,
    mut dashboard: Option<LiveDashboard>,
    runtime: &tokio::runtime::Runtime,
) -> anyhow::Result<ExitCode> {
    let max_wall = match config.pace {
        Pace::Speed(x) => max_sim_s / x.max(1e-6) + 60.0,
        Pace::Fast => max_sim_s,
    };
    let mut run = ProcessRun::start(&ProcessesConfig {
        run: config,
        executable: std::env::current_exe().context("cannot find the adaptask executable")?,
        heartbeat_timeout_s: args.heartbeat_timeout_s.unwrap_or(5.0),
        trace: args.trace.clone(),
        svg: args.svg.clone(),
        echo: true,
    })?;
    explain_activities(args, run.coordinator())?;
    let mut watch = match args.watch {
        true => Some(FolderWatch::start(&args.mission, run.coordinator())?),
        false => None,
    };
    // The dashboard watches the world over the run's shared memory.
    let mut world = match dashboard.is_some() {
        true => Some(run.world_link()?),
        false => None,
    };
    let mut observe = |coordinator: &mut adaptask_coordinator::Coordinator| {
        if let Some(dashboard) = dashboard.as_mut() {
            let state = world
                .as_mut()
                .filter(|_| dashboard.due())
                .and_then(|link| link.latest_world().ok().flatten());
            dashboard.publish(coordinator, state);
        }
    };
    let report = run.run_observed(
        Duration::from_secs_f64(max_wall),
        calls,
        watch.as_mut(),
        &mut observe,
    )?;
    let choices = report
        .choices()
        .iter()
        .map(|(task, alt)| format!("{task} → {alt}"))
        .collect::<Vec<_>>();
    let timing = format!(
        "{:.1} s simulated in {} steps, {:.2} s wall",
        report.status.sim_time_s,
        report.steps.map_or("?".to_string(), |s| s.to_string()),
        report.wall.as_secs_f64()
    );
    let (line, code) = outcome_of(report.outcome.as_ref(), &timing, &choices);
    println!("{line}");
    if let Some(dashboard) = dashboard {
        dashboard.end(run.coordinator(), None, &line, runtime);
    }
    Ok(code)
}

/// The heartbeat backstop of the Zenoh services (presence sees a robot gone
/// within its lease; a silence this long means a robot host that hangs).
pub(crate) const ZENOH_HEARTBEAT_TIMEOUT_S: f64 = 60.0;

fn run_zenoh(
    args: &Args,
    config: RunConfig,
    max_sim_s: f64,
    calls: Option<&ControlCalls>,
    dashboard: Option<LiveDashboard>,
    runtime: &tokio::runtime::Runtime,
) -> anyhow::Result<ExitCode> {
    let speed = args.speed.unwrap_or(1.0);
    let mut run = adaptask_run::ZenohRun::start(&adaptask_run::ZenohRunConfig {
        run: config,
        speed,
        executable: std::env::current_exe().context("cannot find the adaptask executable")?,
        lease_ms: args.lease_ms,
        heartbeat_timeout_s: args
            .heartbeat_timeout_s
            .unwrap_or(ZENOH_HEARTBEAT_TIMEOUT_S),
        trace: args.trace.clone(),
        svg: args.svg.clone(),
    })?;
    println!("coordinator endpoint: {}", run.endpoint());
    explain_activities(args, run.service().coordinator())?;
    let mut watch = match args.watch {
        true => Some(FolderWatch::start(
            &args.mission,
            run.service().coordinator(),
        )?),
        false => None,
    };
    let max_wall = Duration::from_secs_f64(max_sim_s / speed.max(1e-6) + 60.0);
    let mut dashboard = super::dashboard::ServiceDashboard::new(dashboard, run.service())?;
    let (report, steps) = run.run_observed(max_wall, calls, watch.as_mut(), &mut |c| {
        dashboard.publish(c)
    })?;
    let (line, code) = service_outcome(&report, steps);
    println!("{line}");
    dashboard.end(run.service().coordinator(), &line, runtime);
    Ok(code)
}

/// How a distributed run ended, as printed, and the exit code that says the same.
pub(crate) fn service_outcome(
    report: &adaptask_run::distributed::ServiceReport,
    steps: Option<u64>,
) -> (String, ExitCode) {
    let choices: Vec<String> = report
        .status
        .adaptable
        .iter()
        .filter_map(|a| a.choice.as_ref().map(|c| format!("{} → {c}", a.task)))
        .collect();
    let steps = steps.map_or(String::new(), |s| format!(" in {s} steps"));
    let timing = format!(
        "{:.1} s simulated{steps}, {:.2} s wall",
        report.status.sim_time_s,
        report.wall.as_secs_f64()
    );
    outcome_of(report.outcome.as_ref(), &timing, &choices)
}
