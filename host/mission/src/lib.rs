//! Adaptable iHTN missions: the model, mission-folder parsing and validation,
//! coalition formation and local-plan synthesis.
//!
//! # Layout
//!
//! - [`model`] — the validated mission folder: tasks, roles, alternatives, robots, skills.
//! - [`load`] — reading a mission folder (`load`), located parsing of each file.
//! - [`yaml`] — reading and parsing one file: size limit, UTF-8, no coercion, finite numbers and coordinates.
//! - `prescan` — the nesting limits, one document, no anchors / aliases / tags: checked on the raw text before any recursive step (private).
//! - `raw` — the serde input layer mirroring the YAML files (private).
//! - `convert` — raw layer → model, with the checks that need one file only (private).
//! - `validate` — cross-file checks: names, uniqueness, defaults, reachability (private).
//! - [`error`] — located errors (`file:line:col`, what to do).
//! - [`coalition`] — coalition formation (one robot per managed role, at most one role per robot).
//! - [`estimate`] — cost estimates of a robot playing a role (time, battery).
//! - `routes` — shortest route lengths, one cached Dijkstra per source place (private).
//! - [`synthesis`] — local-plan synthesis: projection, send/wait, joins, adaptation waits.
//! - [`plan`] — the local plans (`Plans`, `Step`): the serializable synthesis result.
//! - [`incremental`] — a running mission: add / update / remove alternatives, only changed plans returned.
//! - [`replace`] — a lost robot's role staffed again from the robots outside the coalition; plans renamed.
//! - [`check`] — plan checks: wait/send matching, acyclic synchronisation.
//! - [`map`] — the environment descriptor (places, routes, walls, rooms).
//! - [`world_data`] — map.yaml's data objects and actions, parsed and checked.
//! - [`plugins`] — whether every plugin a folder names exists (or is built in).
//! - [`dot`] — Graphviz drawings of the iHTN and of local plans.
//! - [`import`] — converting MissionControl / MutRoSe flat iHTN JSON into a mission folder.
//!
//! This crate depends on no runtime crate (no wasmtime, tokio, iceoryx2, rapier).
//! It logs through `tracing`: an info span per big operation (loading a folder
//! or an alternative, coalition formation, synthesis, plan checks, each change
//! to a running mission, import) with a debug event for its outcome; nothing
//! per task.

pub mod check;
pub mod coalition;
mod convert;
pub mod dot;
pub mod error;
pub mod estimate;
pub mod import;
pub mod incremental;
pub mod load;
mod locate;
pub mod map;
pub mod model;
pub mod plan;
pub mod plugins;
mod prescan;
mod raw;
pub mod replace;
mod routes;
pub mod synthesis;
mod validate;
pub mod world_data;
pub mod yaml;

pub use check::{PlanCheckError, check_plans};
pub use coalition::{Coalition, CoalitionError, form};
pub use error::{ErrorKind, LoadError, LoadErrors};
pub use incremental::{IncrementalError, PlanUpdate, RunningMission};
pub use load::{
    MAX_FLOW_DEPTH, MAX_TASK_DEPTH, MAX_YAML_DEPTH, load, load_alternative, parse_alternative,
};
pub use model::{MissionFolder, Reconcile, RobotLossPolicy};
pub use plan::{Plans, RobotPlans, Step, StepKind};
pub use plugins::{
    BUILTIN_PLUGINS, KnownPlugins, PluginFit, PluginLookup, PluginUse, check_plugins,
    is_builtin_plugin,
};
pub use replace::ReplaceError;
pub use synthesis::synthesize;
