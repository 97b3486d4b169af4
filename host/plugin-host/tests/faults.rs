//! Every fault plugin fails its own call with the exact error kind, and the
//! host, the other plugins and the faulty plugin's next call go on; the
//! fixtures that are no faults (`compat-*`, `probe-skill`: `fixtures`) load
//! and run.

mod common;
#[path = "faults/fixtures.rs"]
mod fixtures;

use fixtures::{compat_skill_0_2_0, compat_trigger_0_2_0, probe_skill};

use adaptask_plugin_host::{CallError, LoadError, Plugin, PluginKind};
use common::{ctx, food_delivery, host, load, trigger_params};

macro_rules! assert_test_exists {
    ($ident:ident, $name:literal) => {
        #[allow(unused_imports)]
        use self::$ident as _;
    };
}
adaptask_plugin_artifacts::foreach_fault!(assert_test_exists);

/// Calls the fault twice (a fresh instance after the first failure) and
/// checks that a real trigger still works on the same host.
fn run_fault(plugin: &std::sync::Arc<Plugin>) -> (CallError, CallError) {
    let (world, knowledge) = food_delivery("needs-help");
    let mut instance = plugin
        .instantiate_trigger(world.services(knowledge.clone()))
        .expect("instantiates");
    let first = instance
        .evaluate(&ctx(trigger_params()))
        .expect_err("the fault fails");
    let second = instance
        .evaluate(&ctx(trigger_params()))
        .expect_err("and fails again, on a fresh instance");
    let healthy = load("trigger-needs-help-alone", PluginKind::Trigger);
    let mut ok = healthy
        .instantiate_trigger(world.services(knowledge))
        .expect("instantiates");
    assert!(
        ok.evaluate(&ctx(trigger_params())).expect("decides").holds,
        "other plugins go on"
    );
    (first, second)
}

#[test]
fn fault_infinite_loop() {
    let (first, second) = run_fault(&load("fault-infinite-loop", PluginKind::Trigger));
    assert!(
        matches!(&first, CallError::DeadlineExceeded { fuel: 10_000_000, function, .. } if function == "evaluate"),
        "{first:?}"
    );
    assert_eq!(first, second);
}

#[test]
fn fault_memory_bomb() {
    let (first, second) = run_fault(&load("fault-memory-bomb", PluginKind::Trigger));
    match &first {
        CallError::MemoryLimit {
            limit_bytes,
            requested_bytes,
            ..
        } => {
            assert_eq!(*limit_bytes, 16 << 20);
            assert!(requested_bytes > limit_bytes);
        }
        other => panic!("expected MemoryLimit, got {other:?}"),
    }
    assert!(matches!(second, CallError::MemoryLimit { .. }));
}

#[test]
fn fault_trap() {
    let (first, _) = run_fault(&load("fault-trap", PluginKind::Trigger));
    match &first {
        CallError::Trap {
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
    let (first, _) = run_fault(&load("fault-capability", PluginKind::Trigger));
    match &first {
        CallError::TriggerFailed { reason, .. } => {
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
            Some(PluginKind::Trigger),
        )
        .expect_err("a trigger importing motion is rejected");
    match &err {
        LoadError::WorldMismatch { item, reason, .. } => {
            assert_eq!(item, "import `adaptask:mission/motion@0.2.2`");
            assert!(reason.contains("skill world"), "{reason}");
        }
        other => panic!("expected WorldMismatch, got {other:?}"),
    }
}

#[test]
fn fault_old_version() {
    let err = host()
        .load(
            "fault-old-version",
            &common::bytes("fault-old-version"),
            None,
        )
        .expect_err("a 0.1 plugin is refused");
    match &err {
        LoadError::Version {
            found,
            served,
            item,
            ..
        } => {
            assert_eq!((found.as_str(), served.as_str()), ("0.1.0", "0.2.2"));
            assert!(item.contains("adaptask:mission/"), "{item}");
        }
        other => panic!("expected Version, got {other:?}"),
    }
    let text = err.to_string();
    assert!(
        text.contains("adaptask:mission@0.1.0") && text.contains("adaptask:mission@0.2.2"),
        "{text}"
    );
}

#[test]
fn fault_newer_version() {
    let err = host()
        .load(
            "fault-newer-version",
            &common::bytes("fault-newer-version"),
            None,
        )
        .expect_err("a plugin of a later 0.2 patch is refused by a 0.2.2 host");
    assert!(
        matches!(&err, LoadError::Version { found, accepted, .. } if found == "0.2.3" && accepted == "0.2.0 to 0.2.2"),
        "{err:?}"
    );
}

#[test]
fn plugins_built_for_this_version_load() {
    // Every shipped plugin is built for adaptask:mission@0.2.2 and loads
    // without naming its kind.
    for name in ["trigger-bedridden-alone", "skill-navigate"] {
        host()
            .load(name, &common::bytes(name), None)
            .unwrap_or_else(|e| panic!("{e}"));
    }
}

#[test]
fn fault_initial_memory() {
    let err = host()
        .load(
            "fault-initial-memory",
            &common::bytes("fault-initial-memory"),
            None,
        )
        .expect_err("1 GiB of initial memory is refused");
    match &err {
        LoadError::InitialMemory {
            requested_bytes,
            limit_bytes,
            ..
        } => {
            assert_eq!(*requested_bytes, 1 << 30);
            assert_eq!(*limit_bytes, adaptask_plugin_host::MAX_MEMORY_BYTES);
        }
        other => panic!("expected InitialMemory, got {other:?}"),
    }
    let err = host()
        .load(
            "fault-initial-memory",
            &common::bytes("fault-initial-memory"),
            Some(PluginKind::Trigger),
        )
        .expect_err("and against a trigger's own cap");
    assert!(
        matches!(err, LoadError::InitialMemory { limit_bytes, .. } if limit_bytes == 16 << 20),
        "{err:?}"
    );
    assert!(
        err.to_string().contains("memory limit of 16777216 bytes"),
        "{err}"
    );
}

#[test]
fn fault_skill_fails() {
    let plugin = load("fault-skill-fails", PluginKind::Skill);
    let (world, knowledge) = food_delivery("bedridden");
    let mut skill = common::Skill::new(
        plugin
            .instantiate_skill(world.services(knowledge))
            .expect("instantiates"),
    );
    assert_eq!(skill.start(&[]).expect("ticks"), common::St::Failure);
    assert_eq!(skill.reason.as_deref(), Some("the gripper is broken"));
}

#[test]
fn fault_huge_output() {
    let (first, _) = run_fault(&load("fault-huge-output", PluginKind::Trigger));
    assert!(
        matches!(first, CallError::OutputTooLarge { bytes, limit_bytes, .. } if bytes == 4 << 20 && limit_bytes == 64 << 10),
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
            Err(LoadError::NotAComponent { reason, .. }) => {
                assert!(reason.contains(says), "{reason}")
            }
            other => panic!("expected NotAComponent, got {other:?}"),
        }
    }
    let mut truncated = common::bytes("trigger-bedridden-alone");
    truncated.truncate(truncated.len() / 2);
    assert!(matches!(
        host.load("truncated", &truncated, None),
        Err(LoadError::Compile { .. })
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
        .load_with_limits("tight", &bytes, Some(PluginKind::Trigger), Some(limits))
        .expect("loads");
    let (world, knowledge) = food_delivery("bedridden");
    let err = plugin
        .instantiate_trigger(world.services(knowledge))
        .and_then(|mut i| i.evaluate(&ctx(trigger_params())));
    assert!(
        matches!(err, Err(CallError::DeadlineExceeded { fuel: 10, .. })),
        "{err:?}"
    );
}
