//! Sandboxed WebAssembly plugin runtime (wasmtime): triggers and skills.
//!
//! Plugins are components of the worlds `trigger` and `skill` of the WIT
//! package `adaptask:mission@0.1.0` (`wit/`). This is the only crate that
//! names wasmtime types; none appear in its public API.
//!
//! - One engine per [`PluginHost`]; compiled code cached on disk (AOT),
//!   keyed by content hash and engine settings, verified before use.
//! - Instances from `InstancePre` with the pooling allocator.
//! - Every call runs under a deadline (fuel) and a memory cap ([`Limits`]),
//!   with no ambient authority (empty WASI context: no files, network,
//!   environment or arguments; stdio goes to `tracing`). A fault fails only
//!   its own call ([`PluginError`]); the instance is replaced.
//! - A versioned [`Registry`] with atomic hot swap, rollback and a directory watcher.
//!
//! # Layout
//!
//! - [`error`] — [`PluginError`].
//! - [`world`] — the two worlds and the conformance check of imports/exports.
//! - [`services`] — the plain traits (`Knowledge`, `Perception`, `Motion`,
//!   `Fleet`, `Clock`) the host calls for the WIT imports.
//! - [`memory`] — an in-memory implementation of them (tests, bench, `plugin check`).
//! - [`native`] — the in-memory services as the native plugin logic's environment.
//! - `host` — [`PluginHost`], [`HostConfig`], [`Limits`], loading.
//! - `plugin` — [`Plugin`], one loaded version.
//! - `instance` — [`TriggerInstance`], [`SkillInstance`]: calls under limits.
//! - `registry` — [`Registry`], versions, swap, rollback.
//! - `watch` — [`DirectoryWatcher`], hot deploy from a directory.
//! - `cache`, `bindings`, `state`, `stdio` — private: the AOT cache, the
//!   generated bindings, the store data and host impls, stdio capture.

mod bindings;
mod cache;
pub mod error;
mod host;
mod instance;
pub mod memory;
pub mod native;
mod plugin;
mod registry;
pub mod services;
mod state;
mod stdio;
mod watch;
pub mod world;

pub use error::PluginError;
pub use host::{HostConfig, Limits, LoadSource, MAX_MEMORY_BYTES, PluginHost};
pub use instance::{SkillInstance, TriggerInstance};
pub use plugin::Plugin;
pub use registry::{
    Deployed, PluginInfo, RESIDENT_VERSIONS, Registry, RegistryEvent, RegistrySkill,
    RegistryTrigger, VersionInfo,
};
pub use services::{NodeStatus, Param, Services};
pub use watch::{DEBOUNCE, DirectoryWatcher};
pub use world::World;
