//! Conformance suite: one test per plugin in plugins/guests (triggers and
//! skills). `foreach_trigger!` / `foreach_skill!` name every built plugin; a
//! plugin without a test of its name here fails to compile.

#[path = "conformance/catalogue/mod.rs"]
mod catalogue;
mod common;

#[allow(unused_imports)]
use catalogue::*;

use std::sync::Arc;

use adaptask_plugin_host::memory::{MemoryKnowledge, MemoryWorld};
use adaptask_plugin_host::services::HumanKind;
use adaptask_plugin_host::services::Knowledge;
use adaptask_plugin_host::{CallError, LoadError, PluginKind};
use adaptask_plugin_logic::env::{Param, TriggerEnv, Verdict};

use adaptask_plugin_logic::triggers;
use common::{NativeTrigger, Skill, St, ctx, food_delivery, load, params, trigger_params};

macro_rules! assert_test_exists {
    ($ident:ident, $name:literal) => {
        #[allow(unused_imports)]
        use self::$ident as _;
    };
}
adaptask_plugin_artifacts::foreach_trigger!(assert_test_exists);
adaptask_plugin_artifacts::foreach_skill!(assert_test_exists);

type Logic = fn(&dyn TriggerEnv, &[Param]) -> Result<Verdict, String>;

/// Runs the trigger component over every food-delivery situation and checks
/// it against `expected` and against the native logic.
fn check_trigger(name: &str, logic: Logic, expected: [bool; 6]) {
    let plugin = load(name, PluginKind::Trigger);
    let situations = [
        ("self-sufficient", false),
        ("self-sufficient", true),
        ("needs-help", false),
        ("needs-help", true),
        ("bedridden", false),
        ("bedridden", true),
    ];
    for ((mobility, company), want) in situations.into_iter().zip(expected) {
        let (world, knowledge) = food_delivery(mobility);
        if company {
            world.update(|s| {
                s.humans
                    .push(common::human("visitor-1", HumanKind::Visitor, 10.0, 5.0))
            });
        }
        let mut instance = plugin
            .instantiate_trigger(world.services(knowledge.clone()))
            .expect("instantiates");
        let got = instance
            .evaluate(&ctx(trigger_params()))
            .expect("evaluates");
        assert_eq!(got.holds, want, "{name}: {mobility}, company {company}");
        assert!(got.reason.contains(mobility), "{name}: {}", got.reason);
        let native = logic(
            &NativeTrigger {
                world: &world,
                knowledge: &knowledge,
            },
            &trigger_params(),
        );
        assert_eq!(
            native,
            Ok(Verdict {
                holds: got.holds,
                reason: got.reason
            }),
            "{name}: component and native logic disagree"
        );
    }
    // Without the clinical record the trigger cannot decide, and says why.
    let (world, _) = food_delivery("bedridden");
    let empty = Arc::new(MemoryKnowledge::default());
    let mut instance = plugin
        .instantiate_trigger(world.services(empty))
        .expect("instantiates");
    match instance.evaluate(&ctx(trigger_params())) {
        Err(CallError::TriggerFailed { reason, .. }) => {
            assert!(reason.contains("inpatient.mobility"), "{reason}")
        }
        other => panic!("{name}: expected TriggerFailed, got {other:?}"),
    }
    // An unknown room is reported, and the instance keeps working.
    let bad = params(&[("patient", "inpatient"), ("room", "attic")]);
    assert!(matches!(
        instance.evaluate(&ctx(bad)),
        Err(CallError::TriggerFailed { .. })
    ));
}

#[test]
fn trigger_self_care_or_company() {
    check_trigger(
        "trigger-self-care-or-company",
        triggers::self_care_or_company,
        [true, true, false, true, false, true],
    );
}

#[test]
fn trigger_needs_help_alone() {
    check_trigger(
        "trigger-needs-help-alone",
        triggers::needs_help_alone,
        [false, false, true, false, true, false],
    );
}

#[test]
fn trigger_bedridden_alone() {
    check_trigger(
        "trigger-bedridden-alone",
        triggers::bedridden_alone,
        [false, false, false, false, true, false],
    );
}

fn skill(name: &str) -> (Skill, Arc<MemoryWorld>, Arc<MemoryKnowledge>) {
    let plugin = load(name, PluginKind::Skill);
    let (world, knowledge) = food_delivery("bedridden");
    let instance = plugin
        .instantiate_skill(world.services(knowledge.clone()))
        .expect("instantiates");
    (Skill::new(instance), world, knowledge)
}

#[test]
fn skill_navigate() {
    let (mut s, world, _) = skill("skill-navigate");
    assert!(
        matches!(s.tick(), Err(CallError::NoRun { .. })),
        "tick before start"
    );
    assert_eq!(
        s.start(&params(&[("place", "patient_room_door")]))
            .expect("start"),
        St::Running
    );
    assert_eq!(s.tick().expect("tick"), St::Running);
    world.settle(0.1);
    assert_eq!(s.tick().expect("tick"), St::Success);
    assert_eq!(world.snapshot().pose.x, 10.0);
    assert_eq!(
        s.start(&params(&[("place", "mars")])).expect("start"),
        St::Failure
    );
    let reason = s.reason.clone().expect("a failure carries its reason");
    assert!(reason.contains("mars"), "{reason}");
    s.start(&params(&[("place", "kitchen")])).expect("start");
    s.halt().expect("halt");
    assert_eq!(world.snapshot().goal, None, "halt stops the robot");
}

#[test]
fn skill_wait_tray() {
    let (mut s, world, _) = skill("skill-wait-tray");
    let loaded = params(&[("object", "meal"), ("skill", "wait_tray_loaded")]);
    assert_eq!(
        s.start(&loaded).expect("start"),
        St::Success,
        "the meal is on the tray"
    );
    let empty = params(&[("object", "meal"), ("skill", "wait_tray_empty")]);
    assert_eq!(s.start(&empty).expect("start"), St::Running);
    assert_eq!(s.tick().expect("tick"), St::Running);
    world.update(|w| {
        let meal = w.objects.get_mut("meal").expect("meal");
        meal.state = "held".into();
        meal.holder = Some("assistant-1".into());
    });
    assert_eq!(s.tick().expect("tick"), St::Success);
    let unknown = params(&[("object", "meal"), ("until", "sunset")]);
    assert_eq!(s.start(&unknown).expect("start"), St::Failure);
}

#[test]
fn skill_call_robot() {
    let (mut s, world, knowledge) = skill("skill-call-robot");
    assert_eq!(
        s.start(&params(&[("role", "assistant_robot")]))
            .expect("start"),
        St::Success
    );
    assert_eq!(world.snapshot().calls.len(), 1);
    assert_eq!(
        knowledge.get("call.assistant_robot").as_deref(),
        Some("carrier-1")
    );
    assert_eq!(
        s.start(&params(&[("role", "pilot")])).expect("start"),
        St::Failure
    );
}

#[test]
fn skill_pick_place() {
    let (mut s, world, _) = skill("skill-pick-place");
    let pick = params(&[("object", "meal"), ("skill", "pick_from_tray")]);
    assert_eq!(s.start(&pick).expect("start"), St::Running);
    assert_eq!(s.tick().expect("tick"), St::Running);
    world.settle(0.1);
    assert_eq!(s.tick().expect("tick"), St::Success);
    let place = params(&[
        ("object", "meal"),
        ("skill", "place_on_table"),
        ("place", "patient_table"),
    ]);
    // Drives to the table first, places on arrival.
    assert_eq!(s.start(&place).expect("start"), St::Running);
    world.settle(0.1);
    assert_eq!(s.tick().expect("tick"), St::Running);
    world.settle(0.1);
    assert_eq!(s.tick().expect("tick"), St::Success);
    let table = world.snapshot().places["patient_table"];
    let pose = world.snapshot().pose;
    assert_eq!((pose.x, pose.y), (table.x, table.y));
    let meal = world.snapshot().objects["meal"].clone();
    assert_eq!(
        (meal.state.as_str(), meal.holder.as_deref()),
        ("on-table", Some("patient_table"))
    );
}

#[test]
fn skill_unfold_bed_table() {
    let (mut s, world, _) = skill("skill-unfold-bed-table");
    let p = params(&[("object", "bed_table"), ("place", "bed_side")]);
    // Drives to the bed first, unfolds on arrival.
    assert_eq!(s.start(&p).expect("start"), St::Running);
    world.settle(0.1);
    assert_eq!(s.tick().expect("tick"), St::Running);
    assert_eq!(world.snapshot().objects["bed_table"].state, "folded");
    world.settle(0.1);
    assert_eq!(s.tick().expect("tick"), St::Success);
    assert_eq!(world.snapshot().objects["bed_table"].state, "unfolded");
    assert_eq!(
        s.start(&params(&[("object", "bed_table")])).expect("start"),
        St::Failure
    );
}

#[test]
fn a_skill_is_not_a_trigger_and_a_trigger_is_not_a_skill() {
    let host = common::host();
    match host.load(
        "skill-navigate",
        &common::bytes("skill-navigate"),
        Some(PluginKind::Trigger),
    ) {
        Err(LoadError::WorldMismatch { item, reason, .. }) => {
            assert_eq!(item, "exports");
            assert!(reason.contains("`evaluate`"), "{reason}");
        }
        other => panic!("expected WorldMismatch, got {other:?}"),
    }
    let trigger = load("trigger-bedridden-alone", PluginKind::Trigger);
    let (world, knowledge) = food_delivery("bedridden");
    assert!(matches!(
        trigger.instantiate_skill(world.services(knowledge)),
        Err(CallError::WrongKind { .. })
    ));
}

#[test]
fn one_skill_instance_serves_several_runs() {
    let (s, world, _) = skill("skill-navigate");
    let mut instance = s.instance;
    let to_door = instance
        .start(&params(&[("place", "patient_room_door")]))
        .expect("first run");
    let to_mars = instance
        .start(&params(&[("place", "mars")]))
        .expect("second run");
    assert_eq!(instance.runs(), 2);
    assert_eq!(
        instance.tick(to_door).expect("tick"),
        adaptask_plugin_host::Status::Running
    );
    match instance.tick(to_mars).expect("tick") {
        adaptask_plugin_host::Status::Failure(reason) => {
            assert!(reason.contains("mars"), "{reason}")
        }
        other => panic!("expected a failure, got {other:?}"),
    }
    assert_eq!(instance.runs(), 1, "a finished run is dropped");
    world.settle(0.1);
    // The first run reaches its own goal; the failed run did not disturb it.
    assert_eq!(
        instance.tick(to_door).expect("tick"),
        adaptask_plugin_host::Status::Success
    );
    assert_eq!(instance.runs(), 0);
}
