//! `adaptask bench plugins`: what the plugin runtime costs, measured on the
//! real components built from plugins/guests (trigger `trigger-bedridden-alone`).
//!
//! Figures (medians unless noted):
//!
//! - `compile_cold_ms` — load with no cache: compile + world check + link;
//! - `load_aot_ms` — the same from the on-disk AOT cache;
//! - `instantiate_pooled_us` / `instantiate_ondemand_us` — a new store and
//!   instance from the `InstancePre`, pooling allocator vs on demand (p50);
//! - `trigger_call_us` — one evaluation at the decision (p50), made the way
//!   the robot host makes it: through a [`Registry`] handle
//!   (`RegistryTrigger::evaluate`) prepared for the food-delivery decision's
//!   context (the robot prepares the triggers of an adaptable task when it
//!   reaches it, while it waits for the coordinator's go-ahead; a
//!   `bound-trigger` is then bound to the context); its baseline is the same
//!   logic run natively over the same in-memory world, also printed as
//!   `trigger_native_us`, and the table's ratio is the call's cost in native
//!   calls;
//! - `trigger_prepare_us` — preparing a ready instance for one more context
//!   (p50): the binding's constructor, which carries the context in;
//! - `trigger_unprepared_decision_us` — a decision with nothing prepared
//!   (p50): a new handle, instantiated, bound and evaluated once;
//! - `swap_from_cache_us` — deploy a cached version until the next call
//!   returns that version's verdict (p50);
//! - `deadline_overhead_pct` — `trigger_call_us` with fuel metering against an
//!   engine without it (`trigger_call_unmetered_us`).
//!
//! Run it in release: `cargo run --release -- bench plugins`.

use std::sync::Arc;
use std::time::Instant;

use adaptask_plugin_host::memory::{MemoryKnowledge, MemoryWorld};
use adaptask_plugin_host::services::{Knowledge, Perception};
use adaptask_plugin_host::{HostConfig, Plugin, PluginHost, PluginKind, Registry, TriggerContext};
use adaptask_plugin_logic::clinical::{self, Mobility};
use adaptask_plugin_logic::env::TriggerEnv;
use anyhow::Context as _;

use crate::commands::plugin::sample;

use super::Common;
use super::report::Figure;

/// The trigger measured.
const TRIGGER: &str = "trigger-bedridden-alone";
/// The other version swapped in by `swap_from_cache_us`.
const OTHER: &str = "trigger-needs-help-alone";
/// Calls per timed sample of the call figures.
const BATCH: usize = 100;

/// Arguments of `adaptask bench plugins`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// Options shared by every suite.
    #[command(flatten)]
    pub common: Common,
    /// Samples per figure (the cold compile takes a fifth as many).
    #[arg(long, default_value_t = 200)]
    pub samples: usize,
}

pub(super) fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

pub(super) fn micros(start: Instant) -> f64 {
    start.elapsed().as_secs_f64() * 1e6
}

/// The built component of plugin `name`.
pub(super) fn component(name: &str) -> anyhow::Result<Vec<u8>> {
    adaptask_plugin_artifacts::by_name(name)
        .with_context(|| format!("plugin `{name}` was not built"))?
        .bytes()
        .with_context(|| format!("cannot read the component of `{name}`"))
}

fn params() -> Vec<(String, String)> {
    vec![
        ("patient".into(), "inpatient".into()),
        ("room".into(), "patient_room".into()),
    ]
}

/// The context the robot passes at the food-delivery decision.
fn context() -> TriggerContext {
    TriggerContext {
        mission: "food-delivery".into(),
        adaptable_task: "deliver_meal".into(),
        alternative: "bed_table_service".into(),
        robot: "carrier-1".into(),
        params: params(),
    }
}

/// The in-memory world as the native logic's environment: the very
/// situation the component sees, through the same service calls.
struct NativeTrigger<'a> {
    world: &'a MemoryWorld,
    knowledge: &'a MemoryKnowledge,
}

impl TriggerEnv for NativeTrigger<'_> {
    fn mobility(&self, patient: &str) -> Result<Mobility, String> {
        clinical::mobility(|key| self.knowledge.get(key), patient)
    }
    fn count_in_room(&self, room: &str, except: Option<&str>) -> Result<u32, String> {
        self.world.count_in_room(room, except)
    }
    fn knowledge(&self, key: &str) -> Option<String> {
        self.knowledge.get(key)
    }
    fn count_kind_in_room(&self, room: &str, kind: &str) -> Result<u32, String> {
        self.world.count_kind_in_room(room, kind)
    }
    fn object_state(&self, name: &str) -> Option<adaptask_plugin_logic::env::ObjectInfo> {
        self.world
            .object_state(name)
            .map(|o| adaptask_plugin_logic::env::ObjectInfo {
                name: o.name,
                state: o.state,
                holder: o.holder,
                x: o.position.x,
                y: o.position.y,
            })
    }
}

/// p50 of one call, timed in batches of [`BATCH`] calls.
fn per_call(samples: usize, mut call: impl FnMut() -> anyhow::Result<bool>) -> anyhow::Result<f64> {
    for _ in 0..BATCH {
        call()?;
    }
    let mut times = Vec::with_capacity(samples);
    for _ in 0..samples {
        let start = Instant::now();
        for _ in 0..BATCH {
            std::hint::black_box(call()?);
        }
        times.push(micros(start) / BATCH as f64);
    }
    Ok(median(times))
}

fn host(config: HostConfig) -> anyhow::Result<PluginHost> {
    Ok(PluginHost::new(config)?)
}

/// p50 of one evaluation of the trigger `wasm`, deployed into a registry
/// over `host`, through the registry's handle as the robot host evaluates
/// triggers at the decision (prepared for the context, as the robot host
/// prepares them when it reaches the adaptable task).
pub(super) fn trigger_call(
    host: &Arc<PluginHost>,
    wasm: &[u8],
    samples: usize,
) -> anyhow::Result<f64> {
    let registry = Arc::new(Registry::new(host.clone()));
    registry.deploy(TRIGGER, wasm)?;
    let (world, knowledge) = sample::food_delivery("bedridden");
    let mut handle = registry.trigger(TRIGGER, world.services(knowledge));
    let ctx = context();
    handle.prepare(&ctx)?;
    per_call(samples, || Ok(handle.evaluate(&ctx)?.holds))
}

/// The food-delivery decision's context for alternative `n` (distinct
/// contexts, so each prepares a binding of its own).
fn numbered_context(n: usize) -> TriggerContext {
    TriggerContext {
        alternative: format!("bed_table_service_{n}"),
        ..context()
    }
}

/// `trigger_prepare_us` and `trigger_unprepared_decision_us` of `wasm`,
/// deployed into a registry over `host`.
fn prepare_and_unprepared(
    host: &Arc<PluginHost>,
    wasm: &[u8],
    samples: usize,
) -> anyhow::Result<(f64, f64)> {
    let registry = Arc::new(Registry::new(host.clone()));
    registry.deploy(TRIGGER, wasm)?;
    let (world, knowledge) = sample::food_delivery("bedridden");
    let services = world.services(knowledge);
    let contexts: Vec<TriggerContext> = (0..samples).map(numbered_context).collect();
    let per_handle = adaptask_plugin_host::MAX_PREPARED - 1;
    let mut prepares = Vec::with_capacity(samples);
    for chunk in contexts.chunks(per_handle) {
        // A new handle per chunk, so that no prepare evicts an older binding.
        let mut handle = registry.trigger(TRIGGER, services.clone());
        handle.prepare(&context())?;
        for ctx in chunk {
            let start = Instant::now();
            handle.prepare(ctx)?;
            prepares.push(micros(start));
        }
    }
    let ctx = context();
    let mut decisions = Vec::with_capacity(samples);
    for _ in 0..samples {
        let start = Instant::now();
        let mut handle = registry.trigger(TRIGGER, services.clone());
        let holds = handle.evaluate(&ctx)?.holds;
        decisions.push(micros(start));
        anyhow::ensure!(holds, "the bedridden patient alone: the trigger holds");
    }
    Ok((median(prepares), median(decisions)))
}

pub(super) fn instantiate(plugin: &Arc<Plugin>, samples: usize) -> anyhow::Result<f64> {
    let (world, knowledge) = sample::food_delivery("bedridden");
    let services = world.services(knowledge);
    let mut times = Vec::with_capacity(samples);
    for _ in 0..samples {
        let start = Instant::now();
        let instance = plugin.instantiate_trigger(services.clone())?;
        times.push(micros(start));
        drop(instance);
    }
    Ok(median(times))
}

/// Measures the suite and returns its figures.
pub fn run(args: Args) -> anyhow::Result<Vec<Figure>> {
    let samples = args.samples.max(5);
    let wasm = component(TRIGGER)?;
    let other = component(OTHER)?;
    let mut figures = Vec::new();

    let pooled = Arc::new(host(HostConfig::default())?);
    let mut compile = Vec::new();
    for _ in 0..(samples / 5).max(3) {
        let start = Instant::now();
        pooled.load(TRIGGER, &wasm, Some(PluginKind::Trigger))?;
        compile.push(micros(start) / 1e3);
    }
    figures.push(Figure::new("compile_cold_ms", median(compile), "ms"));

    let cache_dir =
        std::env::temp_dir().join(format!("adaptask-bench-cache-{}", std::process::id()));
    let measured = measure_cached(&cache_dir, &wasm, &other, samples);
    let _ = std::fs::remove_dir_all(&cache_dir);
    let (load_aot_ms, swap_us) = measured?;
    figures.push(Figure::new("load_aot_ms", load_aot_ms, "ms"));

    let plugin = pooled.load(TRIGGER, &wasm, Some(PluginKind::Trigger))?;
    figures.push(Figure::new(
        "instantiate_pooled_us",
        instantiate(&plugin, samples)?,
        "us",
    ));
    let on_demand = host(HostConfig {
        pooling: false,
        ..HostConfig::default()
    })?;
    let plugin_od = on_demand.load(TRIGGER, &wasm, Some(PluginKind::Trigger))?;
    figures.push(Figure::new(
        "instantiate_ondemand_us",
        instantiate(&plugin_od, samples)?,
        "us",
    ));

    let call_us = trigger_call(&pooled, &wasm, samples)?;
    let (world, knowledge) = sample::food_delivery("bedridden");
    let native_env = NativeTrigger {
        world: &world,
        knowledge: &knowledge,
    };
    let p = params();
    let native_us = per_call(samples, || {
        adaptask_plugin_logic::triggers::bedridden_alone(&native_env, &p)
            .map(|v| v.holds)
            .map_err(anyhow::Error::msg)
    })?;
    figures.push(Figure::with_baseline(
        "trigger_call_us",
        call_us,
        "us",
        native_us,
    ));
    figures.push(Figure::new("trigger_native_us", native_us, "us"));
    let (prepare_us, unprepared_us) = prepare_and_unprepared(&pooled, &wasm, samples)?;
    figures.push(Figure::new("trigger_prepare_us", prepare_us, "us"));
    figures.push(Figure::new(
        "trigger_unprepared_decision_us",
        unprepared_us,
        "us",
    ));
    figures.push(Figure::new("swap_from_cache_us", swap_us, "us"));

    let unmetered = Arc::new(host(HostConfig {
        fuel: false,
        ..HostConfig::default()
    })?);
    let unmetered_us = trigger_call(&unmetered, &wasm, samples)?;
    figures.push(Figure::new("trigger_call_unmetered_us", unmetered_us, "us"));
    figures.push(Figure::new(
        "deadline_overhead_pct",
        (call_us - unmetered_us) / unmetered_us * 100.0,
        "pct",
    ));
    super::python_plugins::extend(&mut figures, samples)?;
    Ok(figures)
}

/// `load_aot_ms` and `swap_from_cache_us`, with a cache in `dir`.
fn measure_cached(
    dir: &std::path::Path,
    wasm: &[u8],
    other: &[u8],
    samples: usize,
) -> anyhow::Result<(f64, f64)> {
    let cached = Arc::new(host(HostConfig {
        cache_dir: Some(dir.to_path_buf()),
        ..HostConfig::default()
    })?);
    cached.load(TRIGGER, wasm, Some(PluginKind::Trigger))?;
    cached.load(OTHER, other, Some(PluginKind::Trigger))?;
    let mut loads = Vec::with_capacity(samples);
    for _ in 0..samples {
        let start = Instant::now();
        let plugin = cached.load(TRIGGER, wasm, Some(PluginKind::Trigger))?;
        loads.push(micros(start) / 1e3);
        anyhow::ensure!(
            plugin.source() == adaptask_plugin_host::LoadSource::Cache,
            "the AOT cache in {} was not used",
            dir.display()
        );
    }

    // A needs-help patient alone: TRIGGER (bedridden-alone) says false, OTHER says true.
    let registry = Arc::new(Registry::new(cached));
    let (world, knowledge) = sample::food_delivery("needs-help");
    let mut handle = registry.trigger("alt", world.services(knowledge));
    let ctx = context();
    let mut swaps = Vec::with_capacity(samples);
    for i in 0..samples {
        let (bytes, expected) = if i % 2 == 0 {
            (wasm, false)
        } else {
            (other, true)
        };
        let start = Instant::now();
        registry.deploy("alt", bytes)?;
        let verdict = handle.evaluate(&ctx)?.holds;
        swaps.push(micros(start));
        anyhow::ensure!(
            verdict == expected,
            "after a swap the call ran the old version"
        );
    }
    Ok((median(loads), median(swaps)))
}
