//! [`SessionConfig`]: how a participant's Zenoh session is opened.
//!
//! Decision (issue 16): **the coordinator's session is a Zenoh router**
//! (it listens); robots, the simulator and operators are **clients** that
//! connect to it and to nothing else. Since Zenoh 1.9 peers do not relay for
//! each other, so a client of one router is the only topology in which the
//! coordinator's endpoint is all a participant needs, whatever the network
//! between the robots (Wi-Fi, NAT, firewalls): everything — robot-to-robot
//! syncs included — is routed by the coordinator's host. Multicast and
//! gossip scouting are off unless `scout` is set.

use std::net::IpAddr;
use std::path::PathBuf;
use std::time::Duration;

use zenoh::Wait as _;

use crate::error::ZenohError;

/// The default lease of a Zenoh link, milliseconds (`--lease-ms`).
pub const DEFAULT_LEASE_MS: u64 = 1000;

/// Whether a session listens (the coordinator's router) or connects.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SessionMode {
    /// A Zenoh router: the coordinator.
    Router,
    /// A Zenoh client of the router: robots, the simulator, operators.
    Client,
}

/// The files of a participant's TLS identity (see `adaptask certs`).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct TlsFiles {
    /// The mission CA's certificate (PEM).
    pub ca: PathBuf,
    /// The participant's certificate (PEM).
    pub certificate: PathBuf,
    /// The participant's private key (PEM).
    pub key: PathBuf,
}

/// How to open one participant's session.
#[derive(Debug, Clone)]
pub struct SessionConfig {
    /// Router or client.
    pub mode: SessionMode,
    /// Endpoints to listen on (`tcp/0.0.0.0:7447`).
    pub listen: Vec<String>,
    /// Endpoints to connect to (`tcp/10.0.0.1:7447`).
    pub connect: Vec<String>,
    /// Multicast scouting (`--scout`); off by default.
    pub scout: bool,
    /// The link lease (`--lease-ms`): a peer silent this long is gone.
    pub lease: Duration,
    /// TLS files, for `tls/` endpoints.
    pub tls: Option<TlsFiles>,
    /// Allow plaintext off loopback (`--insecure`).
    pub insecure: bool,
    /// How long a client keeps trying to reach the router at the start.
    pub connect_timeout: Duration,
    /// The router's `access_control` section ([`crate::acl::mission_acl`]);
    /// none: no access control.
    pub acl: Option<serde_json::Value>,
}

impl SessionConfig {
    /// A router listening on `listen`.
    pub fn router(listen: Vec<String>) -> Self {
        Self {
            mode: SessionMode::Router,
            listen,
            connect: Vec::new(),
            scout: false,
            lease: Duration::from_millis(DEFAULT_LEASE_MS),
            tls: None,
            insecure: false,
            connect_timeout: Duration::from_secs(60),
            acl: None,
        }
    }

    /// A client of the router at `connect`.
    pub fn client(connect: Vec<String>) -> Self {
        Self {
            mode: SessionMode::Client,
            connect,
            ..Self::router(Vec::new())
        }
    }

    /// Checks the endpoints: `tcp/` (plaintext) only on loopback unless
    /// `insecure`; `quic/` and `tls/` only with TLS files; nothing else.
    pub fn check(&self) -> Result<(), ZenohError> {
        if self.mode == SessionMode::Router && self.listen.is_empty() {
            return Err(ZenohError::Config(
                "a router needs a --listen endpoint".into(),
            ));
        }
        if self.acl.is_some() && self.mode != SessionMode::Router {
            return Err(ZenohError::Config(
                "access control is the router's (the coordinator's)".into(),
            ));
        }
        if self.acl.is_some() && self.tls.is_none() {
            return Err(ZenohError::Config(
                "access control names participants by their certificates: give --certs DIR".into(),
            ));
        }
        if let (Some(_), Some(plain)) = (
            &self.acl,
            self.listen
                .iter()
                .find(|e| !e.starts_with("quic/") && !e.starts_with("tls/")),
        ) {
            return Err(ZenohError::Config(format!(
                "endpoint `{plain}`: with access control (--certs) the router listens on quic/ (or tls/) only, where participants show their certificates (e.g. --listen quic/0.0.0.0:7447)"
            )));
        }
        if self.mode == SessionMode::Client && self.connect.is_empty() && !self.scout {
            return Err(ZenohError::Config(
                "give the coordinator's endpoint with --connect (or --scout)".into(),
            ));
        }
        for endpoint in self.listen.iter().chain(&self.connect) {
            let (protocol, address) = endpoint.split_once('/').ok_or_else(|| {
                ZenohError::Config(format!(
                    "endpoint `{endpoint}`: expected `quic/HOST:PORT`, `tls/HOST:PORT` or `tcp/HOST:PORT`"
                ))
            })?;
            match protocol {
                "tcp" if !self.insecure && !is_loopback(address) => {
                    return Err(ZenohError::Config(format!(
                        "endpoint `{endpoint}` is plaintext off loopback: use `quic/{address}` with --certs, or --insecure"
                    )));
                }
                "tcp" => {}
                "quic" | "tls" if self.tls.is_none() => {
                    return Err(ZenohError::Config(format!(
                        "endpoint `{endpoint}` needs --certs DIR (the mission CA and this participant's certificate)"
                    )));
                }
                "quic" | "tls" => {}
                other => {
                    return Err(ZenohError::Config(format!(
                        "endpoint `{endpoint}`: protocol `{other}` is not supported (quic, tls or tcp)"
                    )));
                }
            }
        }
        Ok(())
    }

    /// The Zenoh configuration.
    pub fn zenoh_config(&self) -> Result<zenoh::Config, ZenohError> {
        self.check()?;
        let mut config = zenoh::Config::default();
        let mode = match self.mode {
            SessionMode::Router => "router",
            SessionMode::Client => "client",
        };
        let set = |config: &mut zenoh::Config, key: &str, value: String| {
            config
                .insert_json5(key, &value)
                .map_err(|e| ZenohError::Config(format!("{key} = {value}: {e}")))
        };
        set(&mut config, "mode", json(&mode))?;
        let single_stream = |endpoints: &[String]| -> Vec<String> {
            endpoints.iter().map(|e| single_stream_quic(e)).collect()
        };
        set(
            &mut config,
            "listen/endpoints",
            json(&single_stream(&self.listen)),
        )?;
        set(
            &mut config,
            "connect/endpoints",
            json(&single_stream(&self.connect)),
        )?;
        set(
            &mut config,
            "scouting/multicast/enabled",
            self.scout.to_string(),
        )?;
        set(&mut config, "scouting/gossip/enabled", "false".into())?;
        let lease = self.lease.as_millis().max(100) as u64;
        set(&mut config, "transport/link/tx/lease", lease.to_string())?;
        set(&mut config, "transport/link/tx/keep_alive", "4".into())?;
        if self.mode == SessionMode::Client {
            let ms = self.connect_timeout.as_millis() as u64;
            set(&mut config, "connect/timeout_ms", ms.to_string())?;
        }
        // No admin space, no timestamps: nothing a mission does not use.
        set(&mut config, "adminspace/enabled", "false".into())?;
        if let Some(tls) = &self.tls {
            let path = |p: &PathBuf| json(&p.display().to_string());
            set(
                &mut config,
                "transport/link/tls/root_ca_certificate",
                path(&tls.ca),
            )?;
            set(&mut config, "transport/link/tls/enable_mtls", "true".into())?;
            set(
                &mut config,
                "transport/link/tls/listen_private_key",
                path(&tls.key),
            )?;
            set(
                &mut config,
                "transport/link/tls/listen_certificate",
                path(&tls.certificate),
            )?;
            set(
                &mut config,
                "transport/link/tls/connect_private_key",
                path(&tls.key),
            )?;
            set(
                &mut config,
                "transport/link/tls/connect_certificate",
                path(&tls.certificate),
            )?;
            // Participants are named by their certificates, not by host names.
            set(
                &mut config,
                "transport/link/tls/verify_name_on_connect",
                "false".into(),
            )?;
        }
        if let Some(acl) = &self.acl {
            set(&mut config, "access_control", acl.to_string())?;
        }
        Ok(config)
    }

    /// Opens the session (a client waits for the router up to `connect_timeout`).
    pub fn open(&self) -> Result<zenoh::Session, ZenohError> {
        let config = self.zenoh_config()?;
        zenoh::open(config).wait().map_err(|e| {
            let at = if self.mode == SessionMode::Router {
                format!("listen on {}", self.listen.join(", "))
            } else {
                format!("reach {}", self.connect.join(", "))
            };
            ZenohError::Open(format!("cannot {at}: {e}"))
        })
    }
}

/// `endpoint`, a QUIC one carried on a single stream (`multistream=0`)
/// unless it says otherwise.
///
/// Decision: with one QUIC stream per priority (Zenoh's default), a put
/// can overtake the declaration of the key expression it names, which goes
/// out at the declarations' priority on another stream; the receiver then
/// cannot resolve the key and drops the put (eclipse-zenoh/zenoh#980). A
/// publisher's first put right after its declaration was lost that way
/// about one time in two on this machine (tests/tls.rs). One stream keeps
/// the order in which they were sent, as TCP does.
fn single_stream_quic(endpoint: &str) -> String {
    if !endpoint.starts_with("quic/") || endpoint.contains("multistream=") {
        return endpoint.to_string();
    }
    let (locator, config) = match endpoint.split_once('#') {
        Some((locator, config)) => (locator, Some(config)),
        None => (endpoint, None),
    };
    let separator = if locator.contains('?') { ';' } else { '?' };
    let mut out = format!("{locator}{separator}multistream=0");
    if let Some(config) = config {
        out.push('#');
        out.push_str(config);
    }
    out
}

fn json(value: &impl serde::Serialize) -> String {
    serde_json::to_string(value).unwrap_or_default()
}

/// Whether the host of `HOST:PORT` is a loopback address (`localhost` included).
fn is_loopback(address: &str) -> bool {
    let host = match address.rsplit_once(':') {
        Some((host, _port)) => host,
        None => address,
    };
    let host = host.trim_start_matches('[').trim_end_matches(']');
    host == "localhost" || host.parse::<IpAddr>().is_ok_and(|ip| ip.is_loopback())
}

/// A free TCP port on 127.0.0.1 (for a router started on loopback: the port
/// is taken by the caller right after, so another program could in theory
/// race for it).
pub fn free_loopback_port() -> Result<u16, ZenohError> {
    let listener = std::net::TcpListener::bind(("127.0.0.1", 0))
        .map_err(|e| ZenohError::Open(format!("no free port on 127.0.0.1: {e}")))?;
    listener
        .local_addr()
        .map(|a| a.port())
        .map_err(|e| ZenohError::Open(e.to_string()))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn quic_endpoints_are_single_stream_unless_they_say_otherwise() {
        assert_eq!(
            single_stream_quic("quic/127.0.0.1:7447"),
            "quic/127.0.0.1:7447?multistream=0"
        );
        assert_eq!(
            single_stream_quic("quic/h:1?rel=1#iface=eth0"),
            "quic/h:1?rel=1;multistream=0#iface=eth0"
        );
        assert_eq!(
            single_stream_quic("quic/h:1?multistream=1"),
            "quic/h:1?multistream=1"
        );
        assert_eq!(single_stream_quic("tcp/h:1"), "tcp/h:1");
    }

    #[test]
    fn plaintext_only_on_loopback_unless_insecure() {
        let ok = SessionConfig::client(vec!["tcp/127.0.0.1:7447".into()]);
        assert!(ok.check().is_ok());
        assert!(
            SessionConfig::client(vec!["tcp/localhost:7447".into()])
                .check()
                .is_ok()
        );
        assert!(
            SessionConfig::client(vec!["tcp/[::1]:7447".into()])
                .check()
                .is_ok()
        );
        let remote = SessionConfig::client(vec!["tcp/10.0.0.1:7447".into()]);
        let err = remote.check().expect_err("plaintext off loopback");
        assert!(err.to_string().contains("--insecure"), "{err}");
        let insecure = SessionConfig {
            insecure: true,
            ..remote
        };
        assert!(insecure.check().is_ok());
        let tls = SessionConfig::client(vec!["tls/10.0.0.1:7447".into()]);
        assert!(
            tls.check()
                .expect_err("no certs")
                .to_string()
                .contains("--certs")
        );
        let udp = SessionConfig::client(vec!["udp/127.0.0.1:7447".into()]);
        assert!(udp.check().is_err());
        assert!(SessionConfig::router(Vec::new()).check().is_err());
        assert!(SessionConfig::client(Vec::new()).check().is_err());
    }

    #[test]
    fn the_zenoh_config_takes_every_key() {
        let mut config = SessionConfig::router(vec!["tcp/127.0.0.1:0".into()]);
        config.tls = Some(TlsFiles {
            ca: "ca.pem".into(),
            certificate: "c.pem".into(),
            key: "c.key".into(),
        });
        config.zenoh_config().expect("a valid zenoh config");
        SessionConfig::client(vec!["tcp/127.0.0.1:7447".into()])
            .zenoh_config()
            .expect("a valid zenoh config");
    }
}
