//! Every fault plugin fails its own call with the exact error kind, and the
//! host, the other plugins and the faulty plugin's next call go on.

mod common;

use adaptask_plugin_host::memory;
use adaptask_plugin_host::{Plugin, PluginError, World};
use common::{host, load, trigger_params};

macro_rules! assert_test_exists {
    ($ident:ident, $name:literal) => {
        #[allow(unused_imports)]
        use self::$ident as _;
    };
}
adaptask_plugin_artifacts::foreach_fault!(assert_test_exists);

/// Calls the fault twice (a fresh instance after the first failure) and
/// checks that a real trigger still works on the same host.
fn run_fault(plugin: &std::sync::Arc<Plugin>) -> (PluginError, PluginError) {
    let (world, knowledge) = memory::food_delivery("needs-help");
    let mut instance = plugin
        .instantiate_trigger(world.services(knowledge.clone()))
        .expect("instantiates");
    let first = instance
        .evaluate(&trigger_params())
        .expect_err("the fault fails");
    let second = instance
        .evaluate(&trigger_params())
        .expect_err("and fails again, on a fresh instance");
    let healthy = load("trigger-needs-help-alone", World::Trigger);
    let mut ok = healthy
        .instantiate_trigger(world.services(knowledge))
        .expect("instantiates");
    assert_eq!(
        ok.evaluate(&trigger_params()),
        Ok(true),
        "other plugins go on"
    );
    (first, second)
}

#[test]
fn fault_infinite_loop() {
    let (first, second) = run_fault(&load("fault-infinite-loop", World::Trigger));
    assert!(
        matches!(&first, PluginError::DeadlineExceeded { fuel: 10_000_000, function, .. } if function == "evaluate"),
        "{first:?}"
    );
    assert_eq!(first, second);
}

#[test]
fn fault_memory_bomb() {
    let (first, second) = run_fault(&load("fault-memory-bomb", World::Trigger));
    match &first {
        PluginError::MemoryLimit {
            limit_bytes,
            requested_bytes,
            ..
        } => {
            assert_eq!(*limit_bytes, 16 << 20);
            assert!(requested_bytes > limit_bytes);
        }
        other => panic!("expected MemoryLimit, got {other:?}"),
    }
    assert!(matches!(second, PluginError::MemoryLimit { .. }));
}

#[test]
fn fault_trap() {
    let (first, _) = run_fault(&load("fault-trap", World::Trigger));
    match &first {
        PluginError::Trap {
            message, function, ..
        } => {
            assert_eq!(function, "evaluate");
            assert!(
                message.contains("fault-trap panics on purpose (2 params)"),
                "{message}"
            );
        }
        other => panic!("expected Trap, got {other:?}"),
    }
}

#[test]
fn fault_capability() {
    let (first, _) = run_fault(&load("fault-capability", World::Trigger));
    match &first {
        PluginError::TriggerFailed { reason, .. } => {
            assert!(reason.starts_with("sandbox held:"), "{reason}");
            assert!(reason.contains("env: 0 vars; args: 0"), "{reason}");
            assert!(reason.contains("fs: denied"), "{reason}");
            assert!(reason.contains("net: denied"), "{reason}");
            assert!(
                reason.contains("clock: 0 s"),
                "simulation time, not wall time: {reason}"
            );
        }
        other => panic!("expected the plugin to see nothing, got {other:?}"),
    }
}

#[test]
fn fault_wrong_world() {
    let err = host()
        .load(
            "fault-wrong-world",
            &common::bytes("fault-wrong-world"),
            Some(World::Trigger),
        )
        .expect_err("another package version is rejected");
    match &err {
        PluginError::WorldMismatch { item, reason, .. } => {
            assert!(
                item.contains("adaptask:mission/") && item.contains("@0.2.0"),
                "{item}"
            );
            assert!(reason.contains("adaptask:mission@0.1.0"), "{reason}");
        }
        other => panic!("expected WorldMismatch, got {other:?}"),
    }
}

#[test]
fn fault_huge_output() {
    let (first, _) = run_fault(&load("fault-huge-output", World::Trigger));
    assert!(
        matches!(first, PluginError::OutputTooLarge { bytes, limit_bytes, .. } if bytes == 4 << 20 && limit_bytes == 64 << 10),
        "{first:?}"
    );
}

#[test]
fn garbage_and_core_modules_are_not_components() {
    let host = host();
    for (bytes, says) in [
        (b"(component)".to_vec(), "magic bytes"),
        (b"\0asm\x01\0\0\0".to_vec(), "core WebAssembly module"),
        (Vec::new(), "0 bytes"),
    ] {
        match host.load("junk", &bytes, None) {
            Err(PluginError::NotAComponent { reason, .. }) => {
                assert!(reason.contains(says), "{reason}")
            }
            other => panic!("expected NotAComponent, got {other:?}"),
        }
    }
    let mut truncated = common::bytes("trigger-bedridden-alone");
    truncated.truncate(truncated.len() / 2);
    assert!(matches!(
        host.load("truncated", &truncated, None),
        Err(PluginError::Compile { .. })
    ));
}

#[test]
fn a_tight_deadline_stops_a_real_trigger_too() {
    let limits = adaptask_plugin_host::Limits {
        fuel: 10,
        ..adaptask_plugin_host::Limits::TRIGGER
    };
    let bytes = common::bytes("trigger-bedridden-alone");
    let plugin = host()
        .load_with_limits("tight", &bytes, Some(World::Trigger), Some(limits))
        .expect("loads");
    let (world, knowledge) = memory::food_delivery("bedridden");
    let err = plugin
        .instantiate_trigger(world.services(knowledge))
        .and_then(|mut i| i.evaluate(&trigger_params()));
    assert!(
        matches!(err, Err(PluginError::DeadlineExceeded { fuel: 10, .. })),
        "{err:?}"
    );
}
