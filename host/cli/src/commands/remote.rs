//! The operator commands (`deploy`, `retract`, `status`) against a
//! coordinator on another host: with `--connect`, the request goes over
//! Zenoh as a query under the operator's name instead of the local socket.

use std::path::{Path, PathBuf};
use std::time::Duration;

use adaptask_coordinator::ControlReply;
use adaptask_coordinator::control::CALL_TIMEOUT;
use adaptask_zenoh::SessionConfig;
use adaptask_zenoh::certs::{self, Role};
use adaptask_zenoh::control::RemoteRequest;
use anyhow::Context as _;

/// How an operator reaches a remote coordinator.
#[derive(Debug, Clone, clap::Args)]
pub struct OperatorArgs {
    /// Reach the coordinator over Zenoh at this endpoint (`tls/HOST:PORT`,
    /// or `tcp/…` on loopback) instead of the local control socket.
    #[arg(long, value_name = "ENDPOINT")]
    pub connect: Vec<String>,
    /// The operator's certificates: a directory with the mission CA's
    /// ca.pem and NAME.pem / NAME.key (`adaptask certs issue DIR --name
    /// NAME --operator`); deploy and retract over Zenoh need them.
    #[arg(long, value_name = "DIR", requires = "connect")]
    pub certs: Option<PathBuf>,
    /// The operator's name (its certificate's name).
    #[arg(long, value_name = "NAME", requires = "connect")]
    pub name: Option<String>,
    /// Allow plaintext TCP off loopback.
    #[arg(long, requires = "connect")]
    pub insecure: bool,
}

impl OperatorArgs {
    /// Whether the request goes over Zenoh.
    pub fn remote(&self) -> bool {
        !self.connect.is_empty()
    }

    /// Sends `request` to the coordinator of `mission` (default: the only
    /// one the router reaches) and returns its reply.
    pub fn call(
        &self,
        mission: Option<&str>,
        request: &RemoteRequest,
    ) -> anyhow::Result<ControlReply> {
        let name = match (&self.name, &self.certs) {
            (Some(name), _) => name.clone(),
            (None, Some(_)) => anyhow::bail!("--certs needs --name (the operator's name)"),
            (None, None) => "operator".to_string(),
        };
        let mut config = SessionConfig::client(self.connect.clone());
        config.insecure = self.insecure;
        config.connect_timeout = Duration::from_secs(10);
        if let Some(dir) = &self.certs {
            config.tls = Some(
                certs::load(dir, &name, Role::Operator)
                    .map_err(|e| anyhow::anyhow!("--certs {}: {e}", dir.display()))?,
            );
        }
        let session = config.open()?;
        let mission = match mission {
            Some(mission) => mission.to_string(),
            None => {
                let missions =
                    adaptask_zenoh::presence::missions(&session, Duration::from_secs(2))?;
                match missions.as_slice() {
                    [one] => one.clone(),
                    [] => anyhow::bail!("no coordinator answered at {}", self.connect.join(", ")),
                    many => anyhow::bail!(
                        "several missions run there ({}): choose one with --mission",
                        many.join(", ")
                    ),
                }
            }
        };
        let json = adaptask_zenoh::control::call(&session, &mission, &name, request, CALL_TIMEOUT)?;
        serde_json::from_str(&json).with_context(|| format!("the coordinator answered `{json}`"))
    }
}

/// A deploy request carrying the files' contents.
pub fn deploy_request(alternative: &Path, plugins: &[PathBuf]) -> anyhow::Result<RemoteRequest> {
    let yaml = std::fs::read_to_string(alternative)
        .with_context(|| format!("cannot read {}", alternative.display()))?;
    let plugins = plugins
        .iter()
        .map(|path| {
            let name = path
                .file_stem()
                .map(|s| s.to_string_lossy().into_owned())
                .with_context(|| format!("{}: no file name", path.display()))?;
            let bytes =
                std::fs::read(path).with_context(|| format!("cannot read {}", path.display()))?;
            Ok((name, bytes))
        })
        .collect::<anyhow::Result<Vec<_>>>()?;
    Ok(RemoteRequest::Deploy {
        path: alternative.display().to_string(),
        yaml,
        plugins,
    })
}
