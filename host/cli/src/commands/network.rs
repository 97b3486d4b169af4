//! The Zenoh flags every service shares: endpoints, scouting, lease, plaintext.

use std::time::Duration;

use adaptask_zenoh::{DEFAULT_LEASE_MS, SessionConfig};

/// How a participant reaches the coordinator.
#[derive(Debug, Clone, clap::Args)]
pub struct ConnectArgs {
    /// The coordinator's endpoint, `tcp/HOST:PORT` (plaintext: loopback
    /// only, unless --insecure) or `tls/HOST:PORT`; repeatable.
    #[arg(long, value_name = "ENDPOINT", required_unless_present = "scout")]
    pub connect: Vec<String>,
    /// Find the coordinator by multicast scouting (off unless given).
    #[arg(long)]
    pub scout: bool,
    /// The link lease in milliseconds: a participant silent this long is gone.
    #[arg(long, value_name = "MS", default_value_t = DEFAULT_LEASE_MS)]
    pub lease_ms: u64,
    /// Allow plaintext TCP off loopback.
    #[arg(long)]
    pub insecure: bool,
    /// How long to keep trying to reach the coordinator, seconds.
    #[arg(long, value_name = "SECONDS", default_value_t = 60)]
    pub connect_timeout_s: u64,
}

impl ConnectArgs {
    /// The client session these flags describe.
    pub fn session(&self) -> SessionConfig {
        let mut config = SessionConfig::client(self.connect.clone());
        config.scout = self.scout;
        config.lease = Duration::from_millis(self.lease_ms);
        config.insecure = self.insecure;
        config.connect_timeout = Duration::from_secs(self.connect_timeout_s);
        config
    }
}

/// Where the coordinator listens.
#[derive(Debug, Clone, clap::Args)]
pub struct ListenArgs {
    /// Where robots, the simulator and operators connect: `tcp/HOST:PORT`
    /// (plaintext: loopback only, unless --insecure) or `tls/HOST:PORT`; repeatable.
    #[arg(long, value_name = "ENDPOINT", default_value = "tcp/127.0.0.1:7447")]
    pub listen: Vec<String>,
    /// Answer multicast scouting (off unless given).
    #[arg(long)]
    pub scout: bool,
    /// The link lease in milliseconds: a participant silent this long is gone.
    #[arg(long, value_name = "MS", default_value_t = DEFAULT_LEASE_MS)]
    pub lease_ms: u64,
    /// Allow plaintext TCP off loopback.
    #[arg(long)]
    pub insecure: bool,
}

impl ListenArgs {
    /// The router session these flags describe.
    pub fn session(&self) -> SessionConfig {
        let mut config = SessionConfig::router(self.listen.clone());
        config.scout = self.scout;
        config.lease = Duration::from_millis(self.lease_ms);
        config.insecure = self.insecure;
        config
    }
}
