//! [`PluginError`]: everything that can go wrong loading or calling a plugin.

use crate::world::World;

/// An error of the plugin runtime. Each variant says what went wrong with
/// which plugin; none of them takes the host or another plugin down.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum PluginError {
    /// The bytes are not a WebAssembly component (checked by the magic bytes
    /// before anything is parsed).
    #[error("plugin `{plugin}` is not a WebAssembly component: {reason}")]
    NotAComponent {
        /// Plugin name.
        plugin: String,
        /// What the bytes are instead.
        reason: String,
    },
    /// The component does not compile (invalid or unsupported WebAssembly).
    #[error("plugin `{plugin}` does not compile: {reason}")]
    Compile {
        /// Plugin name.
        plugin: String,
        /// The compiler's message.
        reason: String,
    },
    /// The component's imports or exports do not match the world.
    #[error("plugin `{plugin}` does not fit the `{world}` world: {item}: {reason}")]
    WorldMismatch {
        /// Plugin name.
        plugin: String,
        /// The world checked against (or `trigger|skill` when none fits).
        world: String,
        /// The missing or mismatching import or export, e.g. `import adaptask:mission/knowledge@0.2.0`.
        item: String,
        /// Why it does not fit and what the world expects.
        reason: String,
    },
    /// The plugin trapped (a panic, `unreachable`, an out-of-bounds access, ...).
    /// The instance is discarded; the next call gets a fresh one.
    #[error("plugin `{plugin}` trapped in `{function}`: {message}")]
    Trap {
        /// Plugin name.
        plugin: String,
        /// The exported function that was running.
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
        /// The world the caller needs.
        expected: World,
        /// The plugin's world.
        actual: World,
    },
    /// The registry has no plugin of that name.
    #[error("no plugin named `{0}` is deployed")]
    UnknownPlugin(String),
    /// `rollback` was asked of a plugin with only one resident version.
    #[error("plugin `{0}` has no previous version to roll back to")]
    NothingToRollBack(String),
    /// The compiled-code cache or a watched directory could not be used.
    #[error("{0}")]
    Io(String),
    /// wasmtime refused the engine configuration or failed outside a call.
    #[error("plugin runtime: {0}")]
    Runtime(String),
}
