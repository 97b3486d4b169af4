//! Adaptable iHTN missions: the model, mission-folder parsing and validation,
//! coalition formation and local-plan synthesis.
//!
//! # Layout
//!
//! - [`model`] — the validated mission folder: tasks, roles, alternatives, robots, skills.
//! - [`load`] — reading a mission folder (`load`), located parsing of each file.
//! - `raw` — the serde input layer mirroring the YAML files (private).
//! - `validate` — cross-file checks: names, uniqueness, defaults, reachability (private).
//! - [`error`] — located errors (`file:line:col`, what to do).
//! - [`map`] — the environment descriptor (places, routes, walls, rooms).
//! - [`dot`] — Graphviz drawings of the iHTN and of local plans.
//! - [`import`] — converting MissionControl / MutRoSe flat iHTN JSON into a mission folder.
//!
//! This crate depends on no runtime crate (no wasmtime, tokio, iceoryx2, rapier).

pub mod dot;
pub mod error;
pub mod import;
pub mod load;
pub mod map;
pub mod model;
mod raw;
mod validate;

pub use error::{ErrorKind, LoadError, LoadErrors};
pub use load::{load, load_alternative, parse_alternative};
pub use model::MissionFolder;
