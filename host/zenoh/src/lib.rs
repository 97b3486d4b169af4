//! The Zenoh backends of the bus and of the simulation link, for missions
//! whose participants run on hosts of their own.
//!
//! The coordinator's session is a Zenoh router; robots, the simulator and
//! operators are its clients ([`config`] says why). Keys are
//! `adaptask/<mission>/<participant>/…` ([`keys`]), with the sender in the
//! key, so access control can pin each participant to its own keys.
//!
//! # Layout
//!
//! - [`config`] — [`SessionConfig`]: router or client, endpoints (plaintext
//!   only on loopback unless `--insecure`), scouting, lease, TLS files.
//! - [`certs`] — a mission's CA and its participants' certificates
//!   (`adaptask certs`), and each participant's check of its own;
//!   [`acl`] — the router's access control, generated from the mission.
//! - [`keys`] — the key layout.
//! - [`bus`] — [`ZenohBus`], the `Bus` over Zenoh (liveliness per endpoint,
//!   a FIFO inbox, one reliable publisher per destination, sender checks).
//! - [`link`] — [`ZenohSim`] / [`ZenohRobot`], the simulation link's
//!   transports (world states in a ring, commands and events reliable).
//! - [`control`] — deploy, retract and status as Zenoh queries from an
//!   operator on another host.
//! - [`presence`] — liveliness tokens and [`PresenceWatch`].
//! - [`status`] — the coordinator's status and start signal, and
//!   [`MissionWatch`] to follow them.
//! - [`world_watch`] — [`WorldWatch`]: the newest world state, for a watcher (the dashboard).
//! - `error` — [`ZenohError`].

pub mod acl;
pub mod bus;
pub mod certs;
pub mod config;
pub mod control;
mod error;
pub mod keys;
pub mod link;
pub mod presence;
pub mod status;
pub mod world_watch;

pub use bus::ZenohBus;
pub use config::{DEFAULT_LEASE_MS, SessionConfig, SessionMode, TlsFiles};
pub use error::ZenohError;
pub use link::{ZenohRobot, ZenohSim};
pub use presence::{Presence, PresenceWatch};
pub use status::{MissionWatch, StatusPublisher};
pub use world_watch::WorldWatch;
pub use zenoh::Session;
