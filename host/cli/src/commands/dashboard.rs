//! `--dashboard [ADDR]` and `--dashboard-exit` of `adaptask run` and
//! `adaptask coordinator`: start the live dashboard, feed it every tick,
//! and keep it up after the outcome until Ctrl-C; [`ServiceDashboard`]
//! feeds it from a coordinator service, watching the world over Zenoh.

use std::net::SocketAddr;

use adaptask_coordinator::{ControlCalls, Coordinator};
use adaptask_dashboard::{DEFAULT_ADDR, Dashboard, Publisher};
use adaptask_sim_ipc::WorldState;

/// The dashboard's options.
#[derive(Debug, Clone, clap::Args)]
pub struct DashboardArgs {
    /// Serve the live dashboard (map, mission, fleet, log; deploy and
    /// retract with the printed token) at this address; loopback unless an
    /// address such as 0.0.0.0:8080 is given. Put it after the mission.
    #[arg(long, value_name = "ADDR", num_args = 0..=1, default_missing_value = DEFAULT_ADDR)]
    pub dashboard: Option<SocketAddr>,
    /// With --dashboard: end the run at its outcome instead of keeping the
    /// page up until Ctrl-C.
    #[arg(long, requires = "dashboard")]
    pub dashboard_exit: bool,
}

/// A dashboard serving the run.
pub struct LiveDashboard {
    _server: Dashboard,
    publisher: Publisher,
    exit: bool,
}

/// The control calls the run answers: the control endpoint's, else the
/// run's own (`own`, for a dashboard without one).
pub fn control_calls<'a, E>(
    endpoint: Option<&'a (E, ControlCalls)>,
    own: Option<&'a ControlCalls>,
) -> Option<&'a ControlCalls> {
    endpoint.map(|(_, calls)| calls).or(own)
}

impl DashboardArgs {
    /// Control calls of the run's own, when there is a dashboard but no
    /// control endpoint (`has_endpoint`): its deploys still reach the run.
    pub fn own_calls(&self, has_endpoint: bool) -> Option<ControlCalls> {
        (!has_endpoint && self.dashboard.is_some()).then(ControlCalls::standalone)
    }

    /// Starts the dashboard if asked for, its deploys answered with `calls`,
    /// and prints its URL (with the token) and the token.
    pub fn start(&self, calls: Option<&ControlCalls>) -> anyhow::Result<Option<LiveDashboard>> {
        let Some(addr) = self.dashboard else {
            return Ok(None);
        };
        let Some(calls) = calls else {
            anyhow::bail!("the dashboard needs the run's control calls");
        };
        let (server, publisher) = Dashboard::start(addr, calls.submitter())
            .map_err(|e| anyhow::anyhow!("--dashboard {addr}: {e}"))?;
        println!(
            "dashboard: {} (token {}: deploy and retract need it)",
            server.url(),
            server.token().as_str()
        );
        if !addr.ip().is_loopback() {
            println!(
                "warning: the dashboard listens on {addr}, not only on loopback: anyone who reaches it sees the mission"
            );
        }
        Ok(Some(LiveDashboard {
            _server: server,
            publisher,
            exit: self.dashboard_exit,
        }))
    }
}

impl LiveDashboard {
    /// Whether the next tick publishes a frame (read the world state only then).
    pub fn due(&self) -> bool {
        self.publisher.due()
    }

    /// Feeds one tick.
    pub fn publish(&mut self, coordinator: &mut Coordinator, world: Option<&WorldState>) {
        self.publisher.publish(coordinator, world);
    }

    /// Shows the outcome; then, unless `--dashboard-exit`, keeps the page up until Ctrl-C.
    pub fn end(
        mut self,
        coordinator: &mut Coordinator,
        world: Option<&WorldState>,
        outcome: &str,
        runtime: &tokio::runtime::Runtime,
    ) {
        self.publisher.finish(coordinator, world, outcome);
        if self.exit {
            return;
        }
        println!("the dashboard stays up with the outcome; Ctrl-C ends it");
        if let Err(e) = runtime.block_on(tokio::signal::ctrl_c()) {
            println!("warning: cannot wait for Ctrl-C ({e}); the dashboard ends now");
        }
    }
}

/// A dashboard fed by a coordinator service, which watches the world over Zenoh.
pub(crate) struct ServiceDashboard {
    live: Option<(LiveDashboard, adaptask_zenoh::WorldWatch)>,
}

impl ServiceDashboard {
    /// Watches the world of `service`'s mission when there is a dashboard.
    pub(crate) fn new(
        dashboard: Option<LiveDashboard>,
        service: &mut adaptask_run::distributed::CoordinatorService,
    ) -> anyhow::Result<ServiceDashboard> {
        Ok(ServiceDashboard {
            live: match dashboard {
                Some(dashboard) => Some((dashboard, service.world_watch()?)),
                None => None,
            },
        })
    }

    /// Feeds one tick.
    pub(crate) fn publish(&mut self, coordinator: &mut adaptask_coordinator::Coordinator) {
        if let Some((dashboard, world)) = self.live.as_mut() {
            let state = if dashboard.due() {
                world.newest()
            } else {
                None
            };
            dashboard.publish(coordinator, state);
        }
    }

    /// Shows the outcome, and keeps the page up unless `--dashboard-exit`.
    pub(crate) fn end(
        self,
        coordinator: &mut adaptask_coordinator::Coordinator,
        outcome: &str,
        runtime: &tokio::runtime::Runtime,
    ) {
        if let Some((dashboard, mut world)) = self.live {
            dashboard.end(coordinator, world.newest(), outcome, runtime);
        }
    }
}
