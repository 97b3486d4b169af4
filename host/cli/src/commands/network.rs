//! The Zenoh flags every service shares: endpoints, scouting, lease,
//! plaintext, and the participant's certificates (`--certs DIR`).

use std::path::{Path, PathBuf};
use std::time::Duration;

use adaptask_zenoh::certs::{self, Role};
use adaptask_zenoh::{DEFAULT_LEASE_MS, SessionConfig, TlsFiles, keys};

/// How a participant reaches the coordinator.
#[derive(Debug, Clone, clap::Args)]
pub struct ConnectArgs {
    /// The coordinator's endpoint, `tcp/HOST:PORT` (plaintext: loopback
    /// only, unless --insecure) or `tls/HOST:PORT` (with --certs); repeatable.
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
    /// This participant's certificates: a directory holding the mission
    /// CA's ca.pem and this participant's NAME.pem and NAME.key (made by
    /// `adaptask certs issue`); needed for tls/ endpoints.
    #[arg(long, value_name = "DIR")]
    pub certs: Option<PathBuf>,
}

impl ConnectArgs {
    /// The client session of participant `name` in `role` these flags
    /// describe; with --certs, its certificate is checked first (present,
    /// signed by the mission CA, naming `name` in `role`).
    pub fn session(&self, name: &str, role: Role) -> anyhow::Result<SessionConfig> {
        let mut config = SessionConfig::client(self.connect.clone());
        config.scout = self.scout;
        config.lease = Duration::from_millis(self.lease_ms);
        config.insecure = self.insecure;
        config.connect_timeout = Duration::from_secs(self.connect_timeout_s);
        config.tls = tls(self.certs.as_deref(), name, role)?;
        Ok(config)
    }
}

/// Where the coordinator listens.
#[derive(Debug, Clone, clap::Args)]
pub struct ListenArgs {
    /// Where robots, the simulator and operators connect: `tcp/HOST:PORT`
    /// (plaintext: loopback only, unless --insecure) or `tls/HOST:PORT`
    /// (with --certs); repeatable.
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
    /// The coordinator's certificates: a directory holding the mission
    /// CA's ca.pem and coordinator.pem / coordinator.key (made by `adaptask
    /// certs issue DIR --name coordinator`). With it, only the mission's
    /// participants get in (access control).
    #[arg(long, value_name = "DIR")]
    pub certs: Option<PathBuf>,
}

impl ListenArgs {
    /// The router session these flags describe; with --certs, the
    /// coordinator's certificate is checked first.
    pub fn session(&self) -> anyhow::Result<SessionConfig> {
        let mut config = SessionConfig::router(self.listen.clone());
        config.scout = self.scout;
        config.lease = Duration::from_millis(self.lease_ms);
        config.insecure = self.insecure;
        config.tls = tls(self.certs.as_deref(), keys::COORDINATOR, Role::Participant)?;
        Ok(config)
    }
}

/// Participant `name`'s checked TLS files in `dir`, if given.
fn tls(dir: Option<&Path>, name: &str, role: Role) -> anyhow::Result<Option<TlsFiles>> {
    let Some(dir) = dir else {
        return Ok(None);
    };
    let files = certs::load(dir, name, role)
        .map_err(|e| anyhow::anyhow!("--certs {}: {e}", dir.display()))?;
    Ok(Some(files))
}
