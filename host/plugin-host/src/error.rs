//! One error type per operation: [`HostError`] (making the host),
//! [`LoadError`] (turning bytes into a checked plugin), [`CallError`]
//! (instantiating and calling one), [`DeployError`] and [`RollbackError`]
//! (the registry), [`WatchError`] (a watched directory). None of them takes
//! the host or another plugin down.

use crate::world::PluginKind;

/// The plugin host could not be set up.
#[derive(Debug, thiserror::Error)]
pub enum HostError {
    /// wasmtime refused the engine configuration or the host interfaces.
    #[error("cannot set up the plugin runtime: {what}: {reason}")]
    Engine {
        /// What was being set up.
        what: &'static str,
        /// wasmtime's message.
        reason: String,
    },
    /// The compiled-code cache directory cannot be used.
    #[error("cannot use the plugin cache {dir}")]
    Cache {
        /// The cache directory.
        dir: std::path::PathBuf,
        /// The file-system error.
        #[source]
        source: std::io::Error,
    },
}

/// Component bytes could not be turned into a plugin.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum LoadError {
    /// The bytes are not a WebAssembly component (checked by the magic bytes
    /// before anything is parsed).
    #[error("plugin `{plugin}` is not a WebAssembly component: {reason}")]
    NotAComponent {
        /// Plugin name.
        plugin: String,
        /// What the bytes are instead.
        reason: String,
    },
    /// The component asks for more initial linear memory than its cap allows.
    #[error(
        "plugin `{plugin}` asks for {requested_bytes} bytes of initial memory ({module}), more than its memory limit of {limit_bytes} bytes"
    )]
    InitialMemory {
        /// Plugin name.
        plugin: String,
        /// Which memory of which core module, e.g. `memory 0 of core module 1`.
        module: String,
        /// The initial size the module declares.
        requested_bytes: u64,
        /// The plugin's cap.
        limit_bytes: usize,
    },
    /// The component does not compile (invalid or unsupported WebAssembly).
    #[error("plugin `{plugin}` does not compile: {reason}")]
    Compile {
        /// Plugin name.
        plugin: String,
        /// The compiler's message.
        reason: String,
    },
    /// The component was built against a package version this host does not serve.
    #[error(
        "plugin `{plugin}` was built for adaptask:mission@{found} ({item}), but this host serves adaptask:mission@{served} and loads plugins built for {accepted}"
    )]
    Version {
        /// Plugin name.
        plugin: String,
        /// The import or export that names the version.
        item: String,
        /// The version the plugin was built for.
        found: String,
        /// The version this host serves.
        served: String,
        /// The versions it accepts, e.g. `0.2.0 to 0.2.1`.
        accepted: String,
    },
    /// The component's imports or exports do not match the world.
    #[error("plugin `{plugin}` does not fit the `{world}` world: {item}: {reason}")]
    WorldMismatch {
        /// Plugin name.
        plugin: String,
        /// The world checked against (or `trigger|skill` when none fits).
        world: String,
        /// The missing or mismatching import or export, e.g. `import adaptask:mission/motion@0.2.0`.
        item: String,
        /// Why it does not fit and what the world expects.
        reason: String,
    },
    /// The limits asked for exceed what the host allows.
    #[error(
        "plugin `{plugin}`: a memory cap of {asked_bytes} bytes exceeds the host maximum of {max_bytes}"
    )]
    LimitTooLarge {
        /// Plugin name.
        plugin: String,
        /// The cap asked for.
        asked_bytes: usize,
        /// [`crate::MAX_MEMORY_BYTES`].
        max_bytes: usize,
    },
}

/// A call of a plugin (or making the instance it runs on) failed. The
/// instance is discarded; the next call gets a fresh one.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum CallError {
    /// The plugin trapped (a panic, `unreachable`, an out-of-bounds access, ...).
    #[error("plugin `{plugin}` trapped in `{function}`: {message}")]
    Trap {
        /// Plugin name.
        plugin: String,
        /// The exported function that was running (or `instantiate`).
        function: String,
        /// The trap and what the guest last wrote to stderr (e.g. its panic message).
        message: String,
    },
    /// The call used up its deadline (fuel) and was stopped.
    #[error("plugin `{plugin}` exceeded its deadline of {fuel} fuel units in `{function}`")]
    DeadlineExceeded {
        /// Plugin name.
        plugin: String,
        /// The exported function that was running.
        function: String,
        /// The fuel the call was given.
        fuel: u64,
    },
    /// The plugin tried to grow its memory beyond its cap.
    #[error(
        "plugin `{plugin}` exceeded its memory limit of {limit_bytes} bytes in `{function}` (asked for {requested_bytes})"
    )]
    MemoryLimit {
        /// Plugin name.
        plugin: String,
        /// The exported function that was running.
        function: String,
        /// The cap.
        limit_bytes: usize,
        /// The size the guest asked to grow to.
        requested_bytes: usize,
    },
    /// The plugin returned more bytes than its output limit.
    #[error(
        "plugin `{plugin}` returned {bytes} bytes from `{function}`, more than its limit of {limit_bytes}"
    )]
    OutputTooLarge {
        /// Plugin name.
        plugin: String,
        /// The exported function.
        function: String,
        /// Size of the output.
        bytes: usize,
        /// The limit.
        limit_bytes: usize,
    },
    /// The trigger returned `err(reason)`: it cannot decide (e.g. a fact is missing).
    #[error("trigger `{plugin}` could not decide: {reason}")]
    TriggerFailed {
        /// Plugin name.
        plugin: String,
        /// The trigger's own reason.
        reason: String,
    },
    /// A trigger was asked of a skill plugin or the other way round.
    #[error("plugin `{plugin}` is a {actual} plugin, not a {expected} plugin")]
    WrongKind {
        /// Plugin name.
        plugin: String,
        /// The kind the caller needs.
        expected: PluginKind,
        /// The plugin's kind.
        actual: PluginKind,
    },
    /// The registry has no plugin of that name.
    #[error("no plugin named `{0}` is deployed")]
    UnknownPlugin(String),
    /// A skill run was ticked or halted after it ended or before it began.
    #[error("skill `{plugin}` has no run under way")]
    NoRun {
        /// Plugin name.
        plugin: String,
    },
}

/// A deploy was refused; the registry is unchanged.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum DeployError {
    /// The bytes could not be loaded as a plugin of the name's kind.
    #[error("deploy of `{name}` refused: {source}")]
    Load {
        /// Plugin name.
        name: String,
        /// Why loading failed.
        #[source]
        source: Box<LoadError>,
    },
}

impl DeployError {
    /// Why loading the bytes failed.
    pub fn load_error(&self) -> &LoadError {
        match self {
            DeployError::Load { source, .. } => source,
        }
    }
}

/// A rollback was refused; the registry is unchanged.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum RollbackError {
    /// The registry has no plugin of that name.
    #[error("no plugin named `{0}` is deployed")]
    UnknownPlugin(String),
    /// Only one version is resident.
    #[error("plugin `{0}` has no previous version to roll back to")]
    NothingToRollBack(String),
}

/// A plugin directory cannot be watched.
#[derive(Debug, thiserror::Error)]
pub enum WatchError {
    /// The directory cannot be listed.
    #[error("cannot read the plugin directory {dir}")]
    Read {
        /// The directory.
        dir: std::path::PathBuf,
        /// The file-system error.
        #[source]
        source: std::io::Error,
    },
    /// The file-system watcher cannot be set up on it.
    #[error("cannot watch the plugin directory {dir}")]
    Watch {
        /// The directory.
        dir: std::path::PathBuf,
        /// The watcher's error.
        #[source]
        source: notify_debouncer_full::notify::Error,
    },
}
