//! The operator's live web dashboard of a run (`adaptask run --dashboard`):
//! a page served by the binary (assets embedded, no build step) that draws
//! the map with the robots, people and objects, the mission's task tree
//! with each task's state and robot, every adaptable task's alternatives,
//! triggers' answers and choice, the fleet and the log; and that deploys
//! and retracts alternatives with the run's token.
//!
//! The run's driver hands every tick to the [`Publisher`]; the server
//! streams the newest frame to each page over server-sent events, at most
//! 20 a second whatever the speed of the run. Deploys and retracts go to
//! the driver as control calls, answered in turn with those of `adaptask
//! deploy`.
//!
//! # Layout
//!
//! - [`token`] — [`Token`], the run's secret, compared in constant time.
//! - [`view`] — [`view::WorldView`] and the mission view: what the page draws, as JSON.
//! - [`feed`] — [`Publisher`]: the newest frame and log lines, for the server.
//! - `server` — the routes: the page, `GET /api/status`, `/api/mission`, `/api/stream`.
//! - `actions` — `POST /api/deploy` and `/api/retract`, with the token.
//! - `assets/` — the page (HTML, CSS, JavaScript), embedded.

mod actions;
pub mod feed;
mod server;
pub mod token;
pub mod view;

use std::net::SocketAddr;
use std::sync::Arc;

use adaptask_coordinator::CallSubmitter;

pub use feed::Publisher;
pub use server::MAX_UPLOAD_BYTES;
pub use token::Token;

/// The default address: loopback, port 8080.
pub const DEFAULT_ADDR: &str = "127.0.0.1:8080";

/// Why the dashboard could not start.
#[derive(Debug, thiserror::Error)]
pub enum DashboardError {
    /// The address could not be bound.
    #[error("cannot listen on {addr}: {source}")]
    Bind {
        /// The address.
        addr: SocketAddr,
        /// Why.
        #[source]
        source: std::io::Error,
    },
    /// Started outside a tokio runtime.
    #[error("the dashboard must be started from within a tokio runtime")]
    NoRuntime,
}

/// A running dashboard server. Dropping it stops serving.
#[derive(Debug)]
pub struct Dashboard {
    addr: SocketAddr,
    token: Token,
    task: tokio::task::JoinHandle<()>,
}

impl Dashboard {
    /// Binds `addr` and serves the dashboard on the current tokio runtime;
    /// deploys and retracts go to `calls`. Returns the server and the
    /// publisher the run's driver feeds.
    pub fn start(
        addr: SocketAddr,
        calls: CallSubmitter,
    ) -> Result<(Dashboard, Publisher), DashboardError> {
        let runtime =
            tokio::runtime::Handle::try_current().map_err(|_| DashboardError::NoRuntime)?;
        let bind = |source| DashboardError::Bind { addr, source };
        let listener = std::net::TcpListener::bind(addr).map_err(bind)?;
        listener.set_nonblocking(true).map_err(bind)?;
        let local = listener.local_addr().map_err(bind)?;
        let listener = {
            let _entered = runtime.enter();
            tokio::net::TcpListener::from_std(listener).map_err(bind)?
        };
        let shared = feed::Shared::new();
        let token = Token::random();
        let app = server::App {
            shared: Arc::clone(&shared),
            token: token.clone(),
            calls,
        };
        let router = server::router(app);
        let task = runtime.spawn(async move {
            if let Err(e) = axum::serve(listener, router).await {
                tracing::warn!("dashboard server stopped: {e}");
            }
        });
        Ok((
            Dashboard {
                addr: local,
                token,
                task,
            },
            Publisher::new(shared),
        ))
    }

    /// The address it listens on.
    pub fn addr(&self) -> SocketAddr {
        self.addr
    }

    /// The run's token.
    pub fn token(&self) -> &Token {
        &self.token
    }

    /// The page's URL with the token (loopback for an unspecified address).
    pub fn url(&self) -> String {
        let mut addr = self.addr;
        if addr.ip().is_unspecified() {
            addr.set_ip(std::net::Ipv4Addr::LOCALHOST.into());
        }
        format!("http://{addr}/?token={}", self.token.as_str())
    }
}

impl Drop for Dashboard {
    fn drop(&mut self) {
        self.task.abort();
    }
}
