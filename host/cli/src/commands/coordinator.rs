//! `adaptask coordinator`: the coordinator of a distributed mission as a
//! service of its own: inventory, coalition, distribution, control, on a
//! Zenoh router that robots, the simulator and operators connect to.

use std::path::PathBuf;
use std::process::ExitCode;
use std::time::Duration;

use adaptask_run::distributed::{CoordinatorService, CoordinatorServiceConfig};
use adaptask_run::watch::FolderWatch;
use anyhow::Context as _;

use super::network::ListenArgs;

/// Arguments of `adaptask coordinator`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// The mission folder.
    pub mission: PathBuf,
    /// The scenario: which robots are expected and the clinical records (a
    /// file, or a name of the mission's `scenarios/`; default as `run`).
    #[arg(long)]
    pub scenario: Option<PathBuf>,
    /// Start without this alternative (deploy it later); repeatable.
    #[arg(long = "without", value_name = "ALTERNATIVE")]
    pub without: Vec<String>,
    #[command(flatten)]
    pub network: ListenArgs,
    /// An operator who may deploy and retract over Zenoh (its certificate
    /// names it, made with `adaptask certs issue DIR --name NAME
    /// --operator`); repeatable; needs --certs.
    #[arg(long = "operator", value_name = "NAME", requires = "certs")]
    pub operators: Vec<String>,
    /// Evaluate every trigger at an adaptable task and report each answer.
    #[arg(long)]
    pub explain: bool,
    /// Wall seconds without a heartbeat after which a robot counts as lost:
    /// a backstop for a robot host that hangs while its process and link
    /// live (a robot's presence ends within its lease; heartbeats are for
    /// progress, and a robot compiling its plugins on a slow host is silent
    /// for seconds).
    #[arg(long, default_value_t = super::run::ZENOH_HEARTBEAT_TIMEOUT_S)]
    pub heartbeat_timeout_s: f64,
    /// Give up after this many wall seconds without an outcome.
    #[arg(long, default_value_t = 3600.0)]
    pub max_wall_s: f64,
    /// Deploy alternatives and plugins added to the mission folder while it runs.
    #[arg(long)]
    pub watch: bool,
    /// Where compiled plugins are cached (default: the user's cache directory).
    #[arg(long)]
    pub cache_dir: Option<PathBuf>,
    #[command(flatten)]
    pub state: super::state::StateArgs,
    #[command(flatten)]
    pub dashboard: super::dashboard::DashboardArgs,
}

/// With --certs, the router's access control: the robots of the mission's
/// robots.yaml, the simulator and the `--operator`s, each pinned to its own
/// keys; everyone else is denied. Returns the ACL and who it lets in.
fn access_control(args: &Args) -> anyhow::Result<Option<(serde_json::Value, String)>> {
    if args.network.certs.is_none() {
        return Ok(None);
    }
    let folder = adaptask_mission::load(&args.mission).map_err(|errors| {
        anyhow::anyhow!(
            "the mission {} (for its access control): {errors}",
            args.mission.display()
        )
    })?;
    let robots: Vec<String> = folder.robots.iter().map(|r| r.id.clone()).collect();
    let acl = adaptask_zenoh::acl::mission_acl(&folder.mission.name, &robots, &args.operators)?;
    let mut who = robots.clone();
    who.push(adaptask_zenoh::keys::SIMULATOR.to_string());
    who.extend(args.operators.iter().map(|o| format!("{o} (operator)")));
    Ok(Some((acl, who.join(", "))))
}

/// Runs `adaptask coordinator` until the mission ends.
pub fn run(args: Args) -> anyhow::Result<ExitCode> {
    let mut config = adaptask_run::RunConfig::new(&args.mission);
    config.scenario = args.scenario.clone();
    config.without = args.without.clone();
    config.explain = args.explain;
    config.journal = Some(args.state.options(true));
    config.cache_dir = args
        .cache_dir
        .clone()
        .or_else(super::run::default_cache_dir);
    match super::folder::plugins_or_report(&args.mission) {
        Ok(plugins) => config.plugins = Some(adaptask_run::PluginSet(plugins)),
        Err(code) => return Ok(code),
    }
    let runtime = super::run::control_runtime()?;
    let _entered = runtime.enter();
    let mut session = args.network.session()?;
    let access = access_control(&args)?;
    session.acl = access.as_ref().map(|(acl, _)| acl.clone());
    let mut service = CoordinatorService::start(&CoordinatorServiceConfig {
        run: config,
        session,
        heartbeat_timeout_s: args.heartbeat_timeout_s,
        operators: args.network.certs.is_some().then(|| args.operators.clone()),
    })?;
    println!(
        "coordinator of mission {} listening on {} (robots: {})",
        service.mission(),
        args.network.listen.join(", "),
        service.robots().join(", ")
    );
    if let Some((_, who)) = &access {
        println!("access control: only {who} get in, each as its certificate names it");
    }
    let endpoint = super::run::control(service.mission());
    let own_calls = args.dashboard.own_calls(endpoint.is_some());
    let calls = super::dashboard::control_calls(endpoint.as_ref(), own_calls.as_ref());
    let dashboard = args.dashboard.start(calls)?;
    let mut dashboard = super::dashboard::ServiceDashboard::new(dashboard, &mut service)?;
    let mut watch = match args.watch {
        true => Some(FolderWatch::start(&args.mission, service.coordinator())?),
        false => None,
    };
    let report = service
        .run_observed(
            Duration::from_secs_f64(args.max_wall_s.max(0.0)),
            calls,
            watch.as_mut(),
            &mut |c| dashboard.publish(c),
        )
        .context("the coordinator failed")?;
    let (line, code) = super::run::service_outcome(&report, None);
    println!("{line}");
    drop(endpoint);
    dashboard.end(service.coordinator(), &line, &runtime);
    Ok(code)
}
