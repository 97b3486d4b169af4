//! A robot host: it runs the local plans the coordinator sends it, with
//! skills and triggers as sandboxed WebAssembly components, tick by tick.
//!
//! The robot knows only what it is sent — its role, its main and local
//! adaptation plans, the triggers it evaluates, the map, the plugins by
//! content hash — and never reads the mission folder. It owns no thread:
//! a driver calls [`RobotHost::tick`] once per simulation step (the
//! deterministic lock-step driver of the tests and of `adaptask run`, or a
//! robot process woken by the simulator). Wall time never enters a decision.
//!
//! # Layout
//!
//! - [`config`] — [`RobotConfig`]: who the robot is and what it can do.
//! - `error` — [`RobotError`].
//! - `world_view` — perception, motion, fleet and clock of the robot over the
//!   latest world state received from the simulation link (plugins' services).
//! - [`perceived`] — the simulator's perception answers as plugin-host types
//!   (people, objects), shared with `adaptask plugin check --mission`.
//! - `knowledge` — the robot's knowledge base.
//! - `battery` — the charge its skills draw, and its fall below the mission's minimum.
//! - `plugins` — the robot's plugin registry: fetch by SHA-256, verify, deploy.
//! - `decision` — trigger evaluation at an adaptable task.
//! - [`sensing`] — [`SensingNoise`]: seeded, stateless errors in perceiving people.
//! - `sequencer` — the local plans as a stack of frames; one step at a time.
//! - `host` — [`RobotHost`]: messages in, plan advanced, commands and reports
//!   out; `host/steps` takes the plan's steps (skills, sends, waits with a
//!   human task's `timeout_s`, decisions).
//! - `activity` — what the robot does or waits for, since which step (its
//!   heartbeats carry it, so the coordinator can say why a run is stuck).
//! - [`happening`] — [`Happening`]: what the robot did, in order.

mod activity;
mod battery;
pub mod config;
mod decision;
mod error;
pub mod happening;
mod host;
mod knowledge;
pub mod map_actions;
pub mod perceived;
mod plugins;
pub mod sensing;
mod sequencer;
mod world_view;

pub use config::RobotConfig;
pub use error::RobotError;
pub use happening::Happening;
pub use host::{Phase, RobotHost};
pub use sensing::SensingNoise;
