//! `adaptask bench plugins`, the Python figures: the food-delivery trigger
//! `trigger-bedridden-alone` written in Python (`plugins/python`, embedded
//! here), built with componentize-py by `adaptask plugin build`'s driver, and
//! measured like the Rust trigger of the same run, which is each figure's
//! baseline:
//!
//! - `python_trigger_compile_cold_ms` — load with no cache (baseline `compile_cold_ms`);
//! - `python_trigger_load_aot_ms` — the same from the AOT cache (baseline `load_aot_ms`);
//! - `python_trigger_instantiate_us` — a new store and instance, pooled
//!   (p50; baseline `instantiate_pooled_us`);
//! - `python_trigger_call_us` — one evaluation on a ready instance through
//!   the registry, as `trigger_call_us` (p50; baseline `trigger_call_us`).
//!
//! Without Python (or componentize-py) the figures are left out with a warning.

use std::path::Path;
use std::sync::Arc;
use std::time::Instant;

use adaptask_plugin_host::{HostConfig, LoadSource, PluginHost, PluginKind};
use anyhow::Context as _;

use super::plugins::{instantiate, median, micros, trigger_call};
use super::report::Figure;

/// The plugin measured (named like the shipped Rust trigger it mirrors).
const NAME: &str = "trigger-bedridden-alone";
/// Cold compiles measured (each takes seconds).
const COLD_SAMPLES: usize = 3;
/// The Python trigger's project, as in `plugins/python`.
const FILES: [(&str, &str); 3] = [
    (
        "common/food_delivery.py",
        include_str!("../../../../../plugins/python/common/food_delivery.py"),
    ),
    (
        "trigger-bedridden-alone/app.py",
        include_str!("../../../../../plugins/python/trigger-bedridden-alone/app.py"),
    ),
    (
        "trigger-bedridden-alone/adaptask.toml",
        include_str!("../../../../../plugins/python/trigger-bedridden-alone/adaptask.toml"),
    ),
];

/// Appends the Python figures to `figures` (which hold the Rust figures of
/// this run, their baselines); warns and appends nothing when the Python
/// trigger cannot be built here.
pub fn extend(figures: &mut Vec<Figure>, samples: usize) -> anyhow::Result<()> {
    let dir = tempfile::tempdir().context("cannot create a temporary folder")?;
    let wasm = match build(dir.path()) {
        Ok(wasm) => wasm,
        Err(e) => {
            eprintln!("warning: no python_trigger_* figures: {e:#}");
            return Ok(());
        }
    };
    let baseline = |name: &str| figures.iter().find(|f| f.name == name).map(|f| f.value);
    let figure = |name: &str, value: f64, unit: &str, rust: Option<f64>| match rust {
        Some(b) => Figure::with_baseline(name, value, unit, b),
        None => Figure::new(name, value, unit),
    };

    let cold_host = PluginHost::new(HostConfig::default())?;
    let mut cold = Vec::with_capacity(COLD_SAMPLES);
    for _ in 0..COLD_SAMPLES {
        let start = Instant::now();
        cold_host.load(NAME, &wasm, Some(PluginKind::Trigger))?;
        cold.push(micros(start) / 1e3);
    }
    let cache = dir.path().join("aot");
    let cached = Arc::new(PluginHost::new(HostConfig {
        cache_dir: Some(cache.clone()),
        ..HostConfig::default()
    })?);
    cached.load(NAME, &wasm, Some(PluginKind::Trigger))?;
    let mut loads = Vec::with_capacity(samples);
    for _ in 0..samples.clamp(5, 50) {
        let start = Instant::now();
        let plugin = cached.load(NAME, &wasm, Some(PluginKind::Trigger))?;
        loads.push(micros(start) / 1e3);
        anyhow::ensure!(
            plugin.source() == LoadSource::Cache,
            "the AOT cache in {} was not used",
            cache.display()
        );
    }
    let plugin = cold_host.load(NAME, &wasm, Some(PluginKind::Trigger))?;
    let new = vec![
        figure(
            "python_trigger_compile_cold_ms",
            median(cold),
            "ms",
            baseline("compile_cold_ms"),
        ),
        figure(
            "python_trigger_load_aot_ms",
            median(loads),
            "ms",
            baseline("load_aot_ms"),
        ),
        figure(
            "python_trigger_instantiate_us",
            instantiate(&plugin, samples)?,
            "us",
            baseline("instantiate_pooled_us"),
        ),
        figure(
            "python_trigger_call_us",
            trigger_call(&cached, &wasm, samples)?,
            "us",
            baseline("trigger_call_us"),
        ),
    ];
    figures.extend(new);
    Ok(())
}

/// Writes the embedded project into `dir` and builds it; the component's bytes.
fn build(dir: &Path) -> anyhow::Result<Vec<u8>> {
    for (path, text) in FILES {
        let path = dir.join(path);
        if let Some(parent) = path.parent() {
            std::fs::create_dir_all(parent)?;
        }
        std::fs::write(&path, text).with_context(|| format!("cannot write {}", path.display()))?;
    }
    let project = dir.join(NAME);
    let manifest = adaptask_plugin_sdk::manifest::read(&project)?;
    let component = adaptask_plugin_sdk::build(
        &project,
        &manifest,
        adaptask_plugin_sdk::BuildOptions::default(),
    )?;
    std::fs::read(&component).with_context(|| format!("cannot read {}", component.display()))
}
