//! The AOT cache: entries are reused, and corrupted or stale ones are
//! recompiled instead of trusted.

mod common;

use adaptask_plugin_host::{HostConfig, LoadSource, PluginHost, PluginKind};
use common::{bytes, trigger_params};

fn host_in(dir: &std::path::Path, fuel: bool) -> PluginHost {
    PluginHost::new(HostConfig {
        cache_dir: Some(dir.to_path_buf()),
        fuel,
        ..HostConfig::default()
    })
    .expect("host starts")
}

fn evaluates(plugin: &std::sync::Arc<adaptask_plugin_host::Plugin>) {
    let (world, knowledge) = common::food_delivery("bedridden");
    let mut i = plugin
        .instantiate_trigger(world.services(knowledge))
        .expect("instantiates");
    assert_eq!(
        i.evaluate(&common::ctx(trigger_params())).map(|v| v.holds),
        Ok(true)
    );
}

#[test]
fn second_load_comes_from_the_cache_and_works() {
    let dir = tempfile::tempdir().expect("temp dir");
    let wasm = bytes("trigger-bedridden-alone");
    let first = host_in(dir.path(), true)
        .load("t", &wasm, Some(PluginKind::Trigger))
        .expect("loads");
    assert_eq!(first.source(), LoadSource::Compiled);
    let second = host_in(dir.path(), true)
        .load("t", &wasm, Some(PluginKind::Trigger))
        .expect("loads");
    assert_eq!(second.source(), LoadSource::Cache);
    assert_eq!(first.hash(), second.hash());
    evaluates(&second);
}

#[test]
fn a_corrupted_entry_is_recompiled_and_rewritten() {
    let dir = tempfile::tempdir().expect("temp dir");
    let wasm = bytes("trigger-bedridden-alone");
    let host = host_in(dir.path(), true);
    host.load("t", &wasm, None).expect("loads");
    let entry = host.cache_entry(&wasm).expect("has a cache");
    let mut data = std::fs::read(&entry).expect("entry written");
    let middle = data.len() / 2;
    data[middle] ^= 0xff;
    std::fs::write(&entry, &data).expect("corrupts");
    let again = host_in(dir.path(), true)
        .load("t", &wasm, None)
        .expect("loads");
    assert_eq!(again.source(), LoadSource::Compiled);
    evaluates(&again);
    let third = host_in(dir.path(), true)
        .load("t", &wasm, None)
        .expect("loads");
    assert_eq!(third.source(), LoadSource::Cache, "the entry was rewritten");
}

#[test]
fn an_entry_made_by_another_engine_configuration_is_recompiled() {
    let dir = tempfile::tempdir().expect("temp dir");
    let wasm = bytes("trigger-bedridden-alone");
    let fuel_host = host_in(dir.path(), true);
    fuel_host.load("t", &wasm, None).expect("loads");
    let plain_host = host_in(dir.path(), false);
    let (from, to) = (
        fuel_host.cache_entry(&wasm).expect("cache"),
        plain_host.cache_entry(&wasm).expect("cache"),
    );
    assert_ne!(from, to, "the key covers the engine settings");
    // Plant the fuel engine's code under the other engine's key.
    std::fs::copy(&from, &to).expect("copies");
    let loaded = plain_host.load("t", &wasm, None).expect("loads");
    assert_eq!(loaded.source(), LoadSource::Compiled);
    evaluates(&loaded);
}
