//! The versioned registry: hot swap under load, rollback, failed deploys,
//! resident versions, and hot deploy from a watched directory.

mod common;

use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::mpsc::{Receiver, channel};
use std::time::Duration;

use adaptask_plugin_host::{
    CallError, LoadError, PluginKind, RESIDENT_VERSIONS, Registry, RegistryEvent, RollbackError,
};
use common::{bytes, host, trigger_params};

/// Watchdog for waits on other threads (never a measure of speed).
const WATCHDOG: Duration = Duration::from_secs(120);

fn registry() -> Arc<Registry> {
    Arc::new(Registry::new(host()))
}

/// One thread keeps evaluating trigger `alt` while the main thread deploys a
/// new version and then rolls back: every call returns the old or the new
/// version's verdict, never an error, and the verdicts change exactly at the
/// swap and at the rollback.
#[test]
fn hot_swap_while_another_thread_calls_never_fails_a_call() {
    let registry = registry();
    // A patient who needs help and is alone: v1 (needs-help-alone) says true,
    // v2 (bedridden-alone) says false.
    let v1 = registry
        .deploy("alt", &bytes("trigger-needs-help-alone"))
        .expect("v1 deploys");
    let (world, knowledge) = common::food_delivery("needs-help");
    let mut handle = registry.trigger("alt", world.services(knowledge));
    let stop = Arc::new(AtomicBool::new(false));
    let (progress_tx, progress) = channel::<&'static str>();
    let caller = {
        let stop = stop.clone();
        std::thread::spawn(move || {
            let mut verdicts = Vec::new();
            let mut run = 0usize;
            while !stop.load(Ordering::SeqCst) {
                let verdict = handle
                    .evaluate(&common::ctx(trigger_params()))
                    .map(|v| v.holds)
                    .expect("no call ever fails");
                run = if verdicts.last() == Some(&verdict) {
                    run + 1
                } else {
                    1
                };
                verdicts.push(verdict);
                // Tell the main thread each time 50 calls in a row ran on one version.
                if run == 50 {
                    let _ = progress_tx.send(if verdict { "v1" } else { "v2" });
                }
            }
            verdicts
        })
    };
    let wait_for = |rx: &Receiver<&'static str>, want: &str| loop {
        let got = rx.recv_timeout(WATCHDOG).expect("caller makes progress");
        if got == want {
            break;
        }
    };
    wait_for(&progress, "v1");
    let v2 = registry
        .deploy("alt", &bytes("trigger-bedridden-alone"))
        .expect("v2 deploys");
    assert_eq!((v1.version, v2.version), (1, 2));
    let listed = registry.list();
    assert_eq!(listed.len(), 1);
    let versions: Vec<(u32, bool)> = listed[0]
        .versions
        .iter()
        .map(|v| (v.version, v.current))
        .collect();
    assert_eq!(
        versions,
        [(1, false), (2, true)],
        "the previous version stays resident"
    );
    wait_for(&progress, "v2");
    assert_eq!(registry.rollback("alt").expect("rolls back"), 1);
    wait_for(&progress, "v1");
    stop.store(true, Ordering::SeqCst);
    let verdicts = caller.join().expect("caller thread ends cleanly");
    let changes = verdicts.windows(2).filter(|w| w[0] != w[1]).count();
    assert_eq!(
        changes, 2,
        "old → new at the deploy, new → old at the rollback"
    );
    assert_eq!(verdicts.first(), Some(&true));
    assert_eq!(verdicts.last(), Some(&true));
}

#[test]
fn a_failed_deploy_changes_nothing() {
    let registry = registry();
    let v1 = registry
        .deploy("alt", &bytes("trigger-bedridden-alone"))
        .expect("v1 deploys");
    let before = registry.list();
    let garbage = registry
        .deploy("alt", b"not wasm at all")
        .expect_err("garbage is rejected");
    assert!(
        matches!(garbage.load_error(), LoadError::NotAComponent { .. }),
        "{garbage:?}"
    );
    let wrong = registry
        .deploy("alt", &bytes("fault-wrong-world"))
        .expect_err("a trigger importing motion");
    assert!(
        matches!(wrong.load_error(), LoadError::WorldMismatch { .. }),
        "{wrong:?}"
    );
    let skill = registry
        .deploy("alt", &bytes("skill-navigate"))
        .expect_err("a skill cannot replace a trigger");
    assert!(
        matches!(skill.load_error(), LoadError::WorldMismatch { world, .. } if world == "trigger"),
        "{skill:?}"
    );
    assert_eq!(registry.list(), before);
    assert_eq!(
        registry.current("alt").map(|p| p.hash().to_string()),
        Some(v1.hash)
    );
    let (world, knowledge) = common::food_delivery("bedridden");
    assert_eq!(
        registry
            .trigger("alt", world.services(knowledge))
            .evaluate(&common::ctx(trigger_params()))
            .map(|v| v.holds),
        Ok(true)
    );
}

#[test]
fn redeploying_the_same_bytes_is_a_no_op_and_rollback_needs_a_previous_version() {
    let registry = registry();
    assert_eq!(
        registry.rollback("alt"),
        Err(RollbackError::UnknownPlugin("alt".into()))
    );
    registry
        .deploy("alt", &bytes("trigger-bedridden-alone"))
        .expect("deploys");
    let again = registry
        .deploy("alt", &bytes("trigger-bedridden-alone"))
        .expect("deploys");
    assert_eq!((again.version, again.changed), (1, false));
    assert_eq!(
        registry.rollback("alt"),
        Err(RollbackError::NothingToRollBack("alt".into()))
    );
}

#[test]
fn only_the_latest_versions_stay_resident() {
    let registry = registry();
    let names = [
        "trigger-bedridden-alone",
        "trigger-needs-help-alone",
        "trigger-self-care-or-company",
        "fault-trap",
        "fault-huge-output",
    ];
    for name in names {
        registry.deploy("alt", &bytes(name)).expect("deploys");
    }
    let versions: Vec<u32> = registry.list()[0]
        .versions
        .iter()
        .map(|v| v.version)
        .collect();
    assert_eq!(versions.len(), RESIDENT_VERSIONS);
    assert_eq!(versions, [2, 3, 4, 5]);
    assert_eq!(
        registry.current("alt").map(|p| p.kind()),
        Some(PluginKind::Trigger)
    );
}

#[test]
fn skills_run_on_the_version_they_started_with() {
    let registry = registry();
    registry
        .deploy("nav", &bytes("skill-navigate"))
        .expect("deploys");
    let (world, knowledge) = common::food_delivery("bedridden");
    let mut skill = registry.skill("nav", world.services(knowledge));
    let place = common::params(&[("place", "kitchen")]);
    assert_eq!(
        skill.start(&place),
        Ok(adaptask_plugin_host::Status::Running)
    );
    world.settle(0.1);
    assert_eq!(skill.tick(), Ok(adaptask_plugin_host::Status::Success));
}

fn publish(dir: &std::path::Path, name: &str, contents: &[u8]) {
    let tmp = dir.join(format!("{name}.wasm.partial"));
    std::fs::write(&tmp, contents).expect("writes the temp file");
    std::fs::rename(&tmp, dir.join(format!("{name}.wasm"))).expect("renames into place");
}

fn next_about(
    events: &Receiver<RegistryEvent>,
    keep: impl Fn(&RegistryEvent) -> bool,
) -> RegistryEvent {
    loop {
        let event = events.recv_timeout(WATCHDOG).expect("the watcher reacts");
        if keep(&event) {
            return event;
        }
    }
}

#[test]
fn a_watched_directory_hot_deploys_and_garbage_keeps_the_old_version() {
    let dir = tempfile::tempdir().expect("temp dir");
    let registry = registry();
    let events = registry.subscribe();
    publish(dir.path(), "alt", &bytes("trigger-needs-help-alone"));
    let _watcher = registry.watch(dir.path()).expect("watches");
    let changed = |e: &RegistryEvent| !matches!(e, RegistryEvent::Deployed(d) if !d.changed);
    // Files present when watching starts are deployed at once.
    assert!(matches!(next_about(&events, changed), RegistryEvent::Deployed(d) if d.version == 1));

    publish(dir.path(), "alt", b"\0asm garbage");
    match next_about(&events, changed) {
        RegistryEvent::Rejected { name, error } => {
            assert_eq!(name, "alt");
            assert!(
                matches!(
                    error.load_error(),
                    LoadError::NotAComponent { .. } | LoadError::Compile { .. }
                ),
                "{error:?}"
            );
        }
        other => panic!("expected a rejection, got {other:?}"),
    }
    assert_eq!(
        registry.current_version("alt"),
        Some(1),
        "garbage keeps the old version"
    );

    publish(dir.path(), "alt", &bytes("trigger-bedridden-alone"));
    let v2 = next_about(&events, changed);
    assert!(
        matches!(&v2, RegistryEvent::Deployed(d) if d.version == 2 && d.name == "alt"),
        "{v2:?}"
    );
    let (world, knowledge) = common::food_delivery("needs-help");
    assert_eq!(
        registry
            .trigger("alt", world.services(knowledge))
            .evaluate(&common::ctx(trigger_params()))
            .map(|v| v.holds),
        Ok(false)
    );
}

#[test]
fn limits_are_per_plugin_version() {
    let registry = registry();
    let wasm = bytes("trigger-bedridden-alone");
    registry.deploy("alt", &wasm).expect("deploys");
    let tight = adaptask_plugin_host::Limits {
        fuel: 100,
        ..adaptask_plugin_host::Limits::TRIGGER
    };
    let v2 = registry
        .deploy_with_limits("alt", &wasm, tight)
        .expect("deploys");
    assert!(v2.changed, "same bytes with other limits are a new version");
    let (world, knowledge) = common::food_delivery("bedridden");
    let mut handle = registry.trigger("alt", world.services(knowledge));
    assert!(matches!(
        handle
            .evaluate(&common::ctx(trigger_params()))
            .map(|v| v.holds),
        Err(CallError::DeadlineExceeded { fuel: 100, .. })
    ));
    registry.rollback("alt").expect("rolls back");
    assert_eq!(
        handle
            .evaluate(&common::ctx(trigger_params()))
            .map(|v| v.holds),
        Ok(true)
    );
}
