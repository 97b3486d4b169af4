//! [`PluginHost`]: the one engine of the process, its linkers and cache, and
//! [`PluginHost::load`], which turns component bytes into a checked [`Plugin`].

use std::path::PathBuf;
use std::sync::Arc;

use wasmtime::component::{Component, HasSelf, Linker};
use wasmtime::{Config, Engine, InstanceAllocationStrategy, PoolingAllocationConfig};

use crate::bindings::{bound_trigger, skill, trigger};
use crate::cache::{self, Cache};
use crate::error::{HostError, LoadError};
use crate::imports;
use crate::plugin::{Plugin, Pre};
use crate::state::StoreState;
use crate::world::PluginKind;

/// The largest memory cap a plugin may be given (the pooling allocator's slot size).
pub const MAX_MEMORY_BYTES: usize = 64 << 20;

/// Resource limits of every call of one plugin.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Limits {
    /// Fuel per call (about one unit per WebAssembly instruction): the deadline.
    pub fuel: u64,
    /// Cap on the plugin's linear memory, in bytes (at most [`MAX_MEMORY_BYTES`]).
    pub memory_bytes: usize,
    /// Cap on the bytes of a string the plugin returns.
    pub output_bytes: usize,
}

impl Limits {
    /// Defaults for one trigger evaluation: 10 M fuel (a few ms), 16 MiB, 64 KiB.
    pub const TRIGGER: Limits = Limits {
        fuel: 10_000_000,
        memory_bytes: 16 << 20,
        output_bytes: 64 << 10,
    };
    /// Defaults for one skill call (a run's constructor, tick or halt): 20 M fuel, 32 MiB, 64 KiB.
    pub const SKILL_TICK: Limits = Limits {
        fuel: 20_000_000,
        memory_bytes: 32 << 20,
        output_bytes: 64 << 10,
    };

    /// The defaults of a kind of plugin.
    pub fn for_kind(kind: PluginKind) -> Limits {
        match kind {
            PluginKind::Trigger => Self::TRIGGER,
            PluginKind::Skill => Self::SKILL_TICK,
        }
    }
}

/// How the host is set up.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct HostConfig {
    /// Directory of the compiled-component cache; `None` compiles every load.
    pub cache_dir: Option<PathBuf>,
    /// Instances from the pooling allocator (pre-reserved slots) rather than on demand.
    pub pooling: bool,
    /// Fuel metering, the per-call deadline. Turn off only to measure what the
    /// deadline costs: calls then run without a deadline.
    pub fuel: bool,
    /// Most instances alive at once (pooling slots).
    pub max_instances: u32,
}

impl Default for HostConfig {
    fn default() -> Self {
        Self {
            cache_dir: None,
            pooling: true,
            fuel: true,
            max_instances: 128,
        }
    }
}

/// Where a loaded plugin's machine code came from.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum LoadSource {
    /// Compiled from the component now.
    Compiled,
    /// Loaded from the on-disk cache.
    Cache,
}

/// The plugin runtime: one wasmtime engine, the linkers of both worlds, the cache.
pub struct PluginHost {
    engine: Engine,
    trigger_linker: Linker<StoreState>,
    skill_linker: Linker<StoreState>,
    cache: Option<Cache>,
    config: HostConfig,
}

impl std::fmt::Debug for PluginHost {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("PluginHost")
            .field("config", &self.config)
            .finish_non_exhaustive()
    }
}

fn engine_error(what: &'static str) -> impl Fn(wasmtime::Error) -> HostError {
    move |e| HostError::Engine {
        what,
        reason: format!("{e:#}"),
    }
}

impl PluginHost {
    /// Creates the engine and links WASI (empty context) and the host interfaces.
    pub fn new(config: HostConfig) -> Result<Self, HostError> {
        let mut wasm = Config::new();
        wasm.consume_fuel(config.fuel);
        if config.pooling {
            let n = config.max_instances.max(1);
            let mut pool = PoolingAllocationConfig::default();
            pool.total_component_instances(n)
                .total_core_instances(n * 8)
                .total_memories(n * 2)
                .total_tables(n * 4)
                .max_memory_size(MAX_MEMORY_BYTES);
            wasm.allocation_strategy(InstanceAllocationStrategy::Pooling(pool));
        }
        let engine = Engine::new(&wasm).map_err(engine_error("the wasmtime engine"))?;
        let mut trigger_linker = Linker::new(&engine);
        wasmtime_wasi::p2::add_to_linker_sync(&mut trigger_linker).map_err(engine_error("WASI"))?;
        trigger::HospitalTrigger::add_to_linker::<_, HasSelf<_>>(&mut trigger_linker, |s| s)
            .map_err(engine_error("the trigger world"))?;
        let mut skill_linker = Linker::new(&engine);
        wasmtime_wasi::p2::add_to_linker_sync(&mut skill_linker).map_err(engine_error("WASI"))?;
        skill::HospitalSkill::add_to_linker::<_, HasSelf<_>>(&mut skill_linker, |s| s)
            .map_err(engine_error("the skill world"))?;
        imports::add_to_linker(&mut trigger_linker)
            .map_err(engine_error("the trigger world's fast imports"))?;
        imports::add_to_linker(&mut skill_linker)
            .map_err(engine_error("the skill world's fast imports"))?;
        let settings = format!("fuel={} pooling={}", config.fuel, config.pooling);
        let cache = match &config.cache_dir {
            Some(dir) => Some(Cache::open(dir, &engine, &settings)?),
            None => None,
        };
        Ok(Self {
            engine,
            trigger_linker,
            skill_linker,
            cache,
            config,
        })
    }

    /// The configuration the host was made with.
    pub fn config(&self) -> &HostConfig {
        &self.config
    }

    /// The cache file a component's compiled code is (or would be) stored in.
    pub fn cache_entry(&self, bytes: &[u8]) -> Option<PathBuf> {
        self.cache
            .as_ref()
            .map(|c| c.entry(&cache::content_hash(bytes)))
    }

    /// Loads a plugin with its world's default limits. See [`PluginHost::load_with_limits`].
    pub fn load(
        &self,
        name: &str,
        bytes: &[u8],
        kind: Option<PluginKind>,
    ) -> Result<Arc<Plugin>, LoadError> {
        self.load_with_limits(name, bytes, kind, None)
    }

    /// Checks the magic bytes and the initial memory, compiles the component
    /// (or loads it from the cache), checks it against `kind` (or the kind
    /// its exports match) and prepares instantiation.
    pub fn load_with_limits(
        &self,
        name: &str,
        bytes: &[u8],
        kind: Option<PluginKind>,
        limits: Option<Limits>,
    ) -> Result<Arc<Plugin>, LoadError> {
        check_magic(name, bytes)?;
        let initial = initial_memory(bytes);
        if let Some(limits) = limits
            && limits.memory_bytes > MAX_MEMORY_BYTES
        {
            return Err(LoadError::LimitTooLarge {
                plugin: name.to_string(),
                asked_bytes: limits.memory_bytes,
                max_bytes: MAX_MEMORY_BYTES,
            });
        }
        let check_initial = |limit_bytes: usize| match &initial {
            Some((requested_bytes, module)) if *requested_bytes > limit_bytes as u64 => {
                Err(LoadError::InitialMemory {
                    plugin: name.to_string(),
                    module: module.clone(),
                    requested_bytes: *requested_bytes,
                    limit_bytes,
                })
            }
            _ => Ok(()),
        };
        check_initial(
            limits
                .or(kind.map(Limits::for_kind))
                .map_or(MAX_MEMORY_BYTES, |l| l.memory_bytes),
        )?;
        let hash = cache::content_hash(bytes);
        let (component, source) = self.compile(name, bytes, &hash)?;
        let kind = match kind {
            Some(k) => k,
            None => PluginKind::detect(&self.engine, &component).ok_or_else(|| {
                LoadError::WorldMismatch {
                    plugin: name.to_string(),
                    world: "trigger|skill".into(),
                    item: "exports".into(),
                    reason: format!(
                        "the component exports neither {} (trigger world) nor {} (skill world)",
                        PluginKind::Trigger.exports(),
                        PluginKind::Skill.exports()
                    ),
                }
            })?,
        };
        kind.check(name, &self.engine, &component)?;
        let limits = limits.unwrap_or(Limits::for_kind(kind));
        check_initial(limits.memory_bytes)?;
        let link_error = |e: wasmtime::Error| LoadError::WorldMismatch {
            plugin: name.to_string(),
            world: kind.to_string(),
            item: "imports/exports".into(),
            reason: format!("{e:#}"),
        };
        let pre = match kind {
            PluginKind::Trigger if PluginKind::is_bound_trigger(&self.engine, &component) => {
                Pre::BoundTrigger(
                    bound_trigger::HospitalBoundTriggerPre::new(
                        self.trigger_linker
                            .instantiate_pre(&component)
                            .map_err(link_error)?,
                    )
                    .map_err(link_error)?,
                )
            }
            PluginKind::Trigger => Pre::Trigger(
                trigger::HospitalTriggerPre::new(
                    self.trigger_linker
                        .instantiate_pre(&component)
                        .map_err(link_error)?,
                )
                .map_err(link_error)?,
            ),
            PluginKind::Skill => Pre::Skill(
                skill::HospitalSkillPre::new(
                    self.skill_linker
                        .instantiate_pre(&component)
                        .map_err(link_error)?,
                )
                .map_err(link_error)?,
            ),
        };
        let seed = cache::seed(&hash);
        Ok(Arc::new(Plugin {
            name: Arc::from(name),
            kind,
            hash,
            size_bytes: bytes.len(),
            source,
            limits,
            engine: self.engine.clone(),
            fuel: self.config.fuel,
            pre,
            seed,
        }))
    }

    fn compile(
        &self,
        name: &str,
        bytes: &[u8],
        hash: &str,
    ) -> Result<(Component, LoadSource), LoadError> {
        if let Some(component) = self.cache.as_ref().and_then(|c| c.load(&self.engine, hash)) {
            return Ok((component, LoadSource::Cache));
        }
        let component = Component::new(&self.engine, bytes).map_err(|e| LoadError::Compile {
            plugin: name.to_string(),
            reason: format!("{e:#}"),
        })?;
        if let Some(Err(e)) = self.cache.as_ref().map(|c| c.store(hash, &component)) {
            tracing::warn!(plugin = name, "{e}");
        }
        Ok((component, LoadSource::Compiled))
    }
}

/// Rejects anything but a binary component before wasmtime parses it.
fn check_magic(name: &str, bytes: &[u8]) -> Result<(), LoadError> {
    let reason = if bytes.len() < 8 || &bytes[..4] != b"\0asm" {
        let shown = String::from_utf8_lossy(&bytes[..bytes.len().min(8)])
            .escape_debug()
            .to_string();
        format!(
            "the file does not start with the WebAssembly magic bytes `\\0asm` (it starts with \"{shown}\", {} bytes in all)",
            bytes.len()
        )
    } else if bytes[4..8] == [1, 0, 0, 0] {
        "it is a core WebAssembly module, not a component: build it for the wasm32-wasip2 target (or wrap it with `wasm-tools component new`)".into()
    } else if bytes[6..8] == [1, 0] {
        return Ok(());
    } else {
        format!("unknown WebAssembly version/layer bytes {:?}", &bytes[4..8])
    };
    Err(LoadError::NotAComponent {
        plugin: name.to_string(),
        reason,
    })
}

/// The largest initial linear memory any core module of the component
/// declares, in bytes, with which memory of which module it is. `None` when
/// there is none or the bytes cannot be read this far (compiling reports that).
fn initial_memory(bytes: &[u8]) -> Option<(u64, String)> {
    let mut largest: Option<(u64, String)> = None;
    let mut module = 0usize;
    for payload in wasmparser::Parser::new(0).parse_all(bytes) {
        match payload.ok()? {
            wasmparser::Payload::Version {
                encoding: wasmparser::Encoding::Module,
                ..
            } => module += 1,
            wasmparser::Payload::MemorySection(reader) => {
                for (index, memory) in reader.into_iter().enumerate() {
                    let memory = memory.ok()?;
                    let page = 1u64 << memory.page_size_log2.unwrap_or(16);
                    let size = memory.initial.saturating_mul(page);
                    if largest.as_ref().is_none_or(|(l, _)| size > *l) {
                        largest = Some((
                            size,
                            format!("memory {index} of core module {}", module.saturating_sub(1)),
                        ));
                    }
                }
            }
            _ => {}
        }
    }
    largest
}
