//! Sandboxed WebAssembly plugin runtime (wasmtime): triggers and skills.
//!
//! Plugins are components of the worlds of the WIT package
//! `adaptask:mission@0.2.2` (`wit/`): `trigger` / `bound-trigger` /
//! `skill` (domain-neutral) and `hospital-trigger` /
//! `hospital-bound-trigger` / `hospital-skill` (the same plus the hospital
//! interfaces). A host of 0.2.x loads plugins built for 0.2.y, y ≤ x. This
//! is the only crate that names wasmtime types; none appear in its public API.
//!
//! - One engine per [`PluginHost`]; compiled code cached on disk (AOT),
//!   keyed by content hash and engine settings, verified before use.
//! - Instances from `InstancePre` with the pooling allocator.
//! - Every call runs under a deadline (fuel) and a memory cap ([`Limits`]),
//!   with no ambient authority (empty WASI context: no files, network,
//!   environment or arguments; WASI clocks show simulation time; stdio goes
//!   to `tracing`). A fault fails only its own call ([`CallError`]); the
//!   instance is replaced.
//! - A versioned [`Registry`] with atomic hot swap, rollback and a directory watcher.
//!
//! # Layout
//!
//! - [`error`] — one error type per operation: [`HostError`], [`LoadError`],
//!   [`CallError`], [`DeployError`], [`RollbackError`], [`WatchError`].
//! - [`world`] — [`PluginKind`], the served [`world::VERSION`] and its semver
//!   rule, the conformance check of imports/exports.
//! - [`services`] — the plain traits (`Knowledge`, `Perception`, `Motion`,
//!   `Fleet`, `Clock`) the host calls for the WIT imports, and the plain
//!   types of a call ([`TriggerContext`], [`Verdict`], [`Status`]).
//! - [`memory`] — an in-memory implementation of them (tests, bench, `plugin check`).
//! - `host` — [`PluginHost`], [`HostConfig`], [`Limits`], loading.
//! - `plugin` — [`Plugin`], one loaded version.
//! - `instance` — calls under limits; [`SkillInstance`] (its runs).
//! - `trigger_instance` — [`TriggerInstance`] and the contexts it is
//!   prepared for (bound ahead of the decision).
//! - `registry` — [`Registry`], versions, swap, rollback.
//! - `watch` — [`DirectoryWatcher`], hot deploy from a directory.
//! - `cache`, `bindings`, `state`, `imports`, `stdio` — private: the AOT
//!   cache, the generated bindings, the store data and host impls, the hot
//!   trigger imports defined over guest memory (no host string per
//!   argument), stdio capture.

// The tests' shared sample world (tests/common) names the crate by its name.
#[cfg(test)]
extern crate self as adaptask_plugin_host;

mod bindings;
mod cache;
pub mod error;
mod host;
mod imports;
mod instance;
pub mod memory;
mod plugin;
mod registry;
pub mod services;
mod state;
mod stdio;
mod trigger_instance;
mod watch;
pub mod world;

pub use error::{CallError, DeployError, HostError, LoadError, RollbackError, WatchError};
pub use host::{HostConfig, Limits, LoadSource, MAX_MEMORY_BYTES, PluginHost};
pub use instance::{RunId, SkillInstance};
pub use plugin::Plugin;
pub use registry::{
    Deployed, PluginInfo, RESIDENT_VERSIONS, Registry, RegistryEvent, RegistrySkill,
    RegistryTrigger, VersionInfo,
};
pub use services::{Param, Services, Status, TriggerContext, Verdict};
pub use trigger_instance::{MAX_PREPARED, TriggerInstance};
pub use watch::{DEBOUNCE, DirectoryWatcher};
pub use world::PluginKind;
