//! Shared by the integration tests: one host per test process, plugin bytes.

#![allow(dead_code)]

use std::sync::{Arc, OnceLock};

use adaptask_plugin_host::{HostConfig, Plugin, PluginHost, World};

/// The process's host (pooling, fuel, no disk cache).
pub fn host() -> Arc<PluginHost> {
    static HOST: OnceLock<Arc<PluginHost>> = OnceLock::new();
    HOST.get_or_init(|| Arc::new(PluginHost::new(HostConfig::default()).expect("host starts")))
        .clone()
}

/// The bytes of a built plugin.
pub fn bytes(name: &str) -> Vec<u8> {
    adaptask_plugin_artifacts::by_name(name)
        .unwrap_or_else(|| panic!("no plugin `{name}` was built"))
        .bytes()
        .expect("component file is readable")
}

/// A built plugin, loaded and checked against `world`.
pub fn load(name: &str, world: World) -> Arc<Plugin> {
    host()
        .load(name, &bytes(name), Some(world))
        .unwrap_or_else(|e| panic!("{e}"))
}

/// The standard trigger parameters of the food-delivery alternatives.
pub fn trigger_params() -> Vec<(String, String)> {
    vec![
        ("patient".into(), "inpatient".into()),
        ("room".into(), "patient_room".into()),
    ]
}

/// Parameters from pairs.
pub fn params(pairs: &[(&str, &str)]) -> Vec<(String, String)> {
    pairs
        .iter()
        .map(|(n, v)| (n.to_string(), v.to_string()))
        .collect()
}
