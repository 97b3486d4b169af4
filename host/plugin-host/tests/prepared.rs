//! Triggers prepared for their contexts ahead of the decision: a
//! `bound-trigger` (every shipped Rust trigger) is bound once per context and
//! answers each binding with that binding's parameters; a `trigger` (the
//! 0.2.0 fixture) is passed the context it was prepared for; bindings are
//! capped, and a new version is bound again at its first evaluation.

mod common;

use std::sync::Arc;

use adaptask_plugin_host::{CallError, MAX_PREPARED, PluginKind, Registry, TriggerContext};
use common::{bytes, ctx, food_delivery, host, load, params};

fn in_room(room: &str) -> TriggerContext {
    ctx(params(&[("patient", "inpatient"), ("room", room)]))
}

#[test]
fn each_binding_answers_with_its_own_parameters() {
    let plugin = load("trigger-bedridden-alone", PluginKind::Trigger);
    let (world, knowledge) = food_delivery("bedridden");
    let mut instance = plugin
        .instantiate_trigger(world.services(knowledge))
        .expect("instantiates");
    let patient_room = in_room("patient_room");
    let kitchen = in_room("kitchen");
    instance.prepare(&patient_room).expect("binds");
    instance.prepare(&kitchen).expect("binds");
    instance
        .prepare(&patient_room)
        .expect("a second prepare does nothing");
    assert_eq!(instance.prepared(), 2);
    for _ in 0..3 {
        let verdict = instance.evaluate(&patient_room).expect("decides");
        assert!(verdict.holds, "{verdict:?}");
        assert_eq!(verdict.reason, "inpatient bedridden, alone in patient_room");
        match instance.evaluate(&kitchen) {
            Err(CallError::TriggerFailed { reason, .. }) => {
                assert_eq!(reason, "the map has no room `kitchen`")
            }
            other => panic!("the kitchen is no room of the sample world: {other:?}"),
        }
    }
    // A context it was not prepared for is prepared by the evaluation.
    let missing = ctx(params(&[("patient", "inpatient")]));
    match instance.evaluate(&missing) {
        Err(CallError::TriggerFailed { reason, .. }) => {
            assert!(reason.contains("`room`"), "{reason}")
        }
        other => panic!("a missing parameter fails the call: {other:?}"),
    }
    assert_eq!(instance.prepared(), 3);
}

#[test]
fn an_unbound_trigger_is_passed_the_context_it_was_prepared_for() {
    let plugin = load("compat-trigger-0-2-0", PluginKind::Trigger);
    let (world, knowledge) = food_delivery("bedridden");
    let mut instance = plugin
        .instantiate_trigger(world.services(knowledge))
        .expect("instantiates");
    instance
        .prepare(&in_room("patient_room"))
        .expect("prepares");
    assert!(
        instance
            .evaluate(&in_room("patient_room"))
            .expect("decides")
            .holds
    );
    assert!(instance.evaluate(&in_room("kitchen")).is_err());
    assert_eq!(instance.prepared(), 2);
}

#[test]
fn bindings_are_capped_and_the_oldest_go_first() {
    let plugin = load("trigger-bedridden-alone", PluginKind::Trigger);
    let (world, knowledge) = food_delivery("bedridden");
    let mut instance = plugin
        .instantiate_trigger(world.services(knowledge))
        .expect("instantiates");
    let contexts: Vec<TriggerContext> = (0..MAX_PREPARED + 8)
        .map(|n| TriggerContext {
            alternative: format!("alternative_{n}"),
            ..in_room("patient_room")
        })
        .collect();
    for ctx in &contexts {
        instance.prepare(ctx).expect("binds");
    }
    assert_eq!(instance.prepared(), MAX_PREPARED);
    // Evicted or kept, every context still decides the same.
    for ctx in contexts.iter().step_by(5) {
        assert!(instance.evaluate(ctx).expect("decides").holds);
    }
    assert_eq!(instance.prepared(), MAX_PREPARED);
}

#[test]
fn a_new_version_is_bound_again_at_its_first_evaluation() {
    let registry = Arc::new(Registry::new(host()));
    registry
        .deploy("alt", &bytes("trigger-bedridden-alone"))
        .expect("v1 deploys");
    let (world, knowledge) = food_delivery("needs-help");
    let mut handle = registry.trigger("alt", world.services(knowledge));
    let ctx = in_room("patient_room");
    handle.prepare(&ctx).expect("binds v1");
    assert!(!handle.evaluate(&ctx).expect("v1 decides").holds);
    registry
        .deploy("alt", &bytes("trigger-needs-help-alone"))
        .expect("v2 deploys");
    assert!(handle.evaluate(&ctx).expect("v2 decides").holds);
    assert_eq!(
        handle.plugin().map(|p| p.name().to_string()),
        Some("alt".into())
    );
}
