//! Conformance suite: one test per plugin in plugins/guests (triggers and
//! skills). `foreach_trigger!` / `foreach_skill!` name every built plugin; a
//! plugin without a test of its name here fails to compile.

mod common;

use std::sync::Arc;

use adaptask_plugin_host::memory::{self, MemoryKnowledge, MemoryWorld};
use adaptask_plugin_host::native::NativeTrigger;
use adaptask_plugin_host::services::HumanKind;
use adaptask_plugin_host::services::Knowledge;
use adaptask_plugin_host::{NodeStatus, PluginError, World};
use adaptask_plugin_logic::env::{Param, TriggerEnv};

use adaptask_plugin_logic::triggers;
use common::{load, params, trigger_params};

macro_rules! assert_test_exists {
    ($ident:ident, $name:literal) => {
        #[allow(unused_imports)]
        use self::$ident as _;
    };
}
adaptask_plugin_artifacts::foreach_trigger!(assert_test_exists);
adaptask_plugin_artifacts::foreach_skill!(assert_test_exists);

type Logic = fn(&dyn TriggerEnv, &[Param]) -> Result<bool, String>;

/// Runs the trigger component over every food-delivery situation and checks
/// it against `expected` and against the native logic.
fn check_trigger(name: &str, logic: Logic, expected: [bool; 6]) {
    let plugin = load(name, World::Trigger);
    let situations = [
        ("self-sufficient", false),
        ("self-sufficient", true),
        ("needs-help", false),
        ("needs-help", true),
        ("bedridden", false),
        ("bedridden", true),
    ];
    for ((mobility, company), want) in situations.into_iter().zip(expected) {
        let (world, knowledge) = memory::food_delivery(mobility);
        if company {
            world.update(|s| {
                s.humans
                    .push(memory::human("visitor-1", HumanKind::Visitor, 10.0, 5.0))
            });
        }
        let mut instance = plugin
            .instantiate_trigger(world.services(knowledge.clone()))
            .expect("instantiates");
        let got = instance.evaluate(&trigger_params()).expect("evaluates");
        assert_eq!(got, want, "{name}: {mobility}, company {company}");
        let native = logic(
            &NativeTrigger {
                world: &world,
                knowledge: &knowledge,
            },
            &trigger_params(),
        );
        assert_eq!(
            native,
            Ok(got),
            "{name}: component and native logic disagree"
        );
    }
    // Without the clinical record the trigger cannot decide, and says why.
    let (world, _) = memory::food_delivery("bedridden");
    let empty = Arc::new(MemoryKnowledge::default());
    let mut instance = plugin
        .instantiate_trigger(world.services(empty))
        .expect("instantiates");
    match instance.evaluate(&trigger_params()) {
        Err(PluginError::TriggerFailed { reason, .. }) => {
            assert!(reason.contains("inpatient.mobility"), "{reason}")
        }
        other => panic!("{name}: expected TriggerFailed, got {other:?}"),
    }
    // An unknown room is reported, and the instance keeps working.
    let bad = params(&[("patient", "inpatient"), ("room", "attic")]);
    assert!(matches!(
        instance.evaluate(&bad),
        Err(PluginError::TriggerFailed { .. })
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

fn skill(
    name: &str,
) -> (
    adaptask_plugin_host::SkillInstance,
    Arc<MemoryWorld>,
    Arc<MemoryKnowledge>,
) {
    let plugin = load(name, World::Skill);
    let (world, knowledge) = memory::food_delivery("bedridden");
    let instance = plugin
        .instantiate_skill(world.services(knowledge.clone()))
        .expect("instantiates");
    (instance, world, knowledge)
}

#[test]
fn skill_navigate() {
    let (mut s, world, _) = skill("skill-navigate");
    assert_eq!(
        s.tick().expect("tick"),
        NodeStatus::Failure,
        "tick before start"
    );
    assert_eq!(
        s.start(&params(&[("place", "patient_room_door")]))
            .expect("start"),
        NodeStatus::Running
    );
    assert_eq!(s.tick().expect("tick"), NodeStatus::Running);
    world.settle(0.1);
    assert_eq!(s.tick().expect("tick"), NodeStatus::Success);
    assert_eq!(world.snapshot().pose.x, 10.0);
    assert_eq!(
        s.start(&params(&[("place", "mars")])).expect("start"),
        NodeStatus::Failure
    );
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
        NodeStatus::Success,
        "the meal is on the tray"
    );
    let empty = params(&[("object", "meal"), ("skill", "wait_tray_empty")]);
    assert_eq!(s.start(&empty).expect("start"), NodeStatus::Running);
    assert_eq!(s.tick().expect("tick"), NodeStatus::Running);
    world.update(|w| {
        let meal = w.objects.get_mut("meal").expect("meal");
        meal.state = "held".into();
        meal.holder = Some("assistant-1".into());
    });
    assert_eq!(s.tick().expect("tick"), NodeStatus::Success);
    let unknown = params(&[("object", "meal"), ("until", "sunset")]);
    assert_eq!(s.start(&unknown).expect("start"), NodeStatus::Failure);
}

#[test]
fn skill_call_robot() {
    let (mut s, world, knowledge) = skill("skill-call-robot");
    assert_eq!(
        s.start(&params(&[("role", "assistant_robot")]))
            .expect("start"),
        NodeStatus::Success
    );
    assert_eq!(world.snapshot().calls.len(), 1);
    assert_eq!(
        knowledge.get("call.assistant_robot").as_deref(),
        Some("carrier-1")
    );
    assert_eq!(
        s.start(&params(&[("role", "pilot")])).expect("start"),
        NodeStatus::Failure
    );
}

#[test]
fn skill_pick_place() {
    let (mut s, world, _) = skill("skill-pick-place");
    let pick = params(&[("object", "meal"), ("skill", "pick_from_tray")]);
    assert_eq!(s.start(&pick).expect("start"), NodeStatus::Running);
    assert_eq!(s.tick().expect("tick"), NodeStatus::Running);
    world.settle(0.1);
    assert_eq!(s.tick().expect("tick"), NodeStatus::Success);
    let place = params(&[
        ("object", "meal"),
        ("skill", "place_on_table"),
        ("place", "patient_table"),
    ]);
    // Drives to the table first, places on arrival.
    assert_eq!(s.start(&place).expect("start"), NodeStatus::Running);
    world.settle(0.1);
    assert_eq!(s.tick().expect("tick"), NodeStatus::Running);
    world.settle(0.1);
    assert_eq!(s.tick().expect("tick"), NodeStatus::Success);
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
    assert_eq!(s.start(&p).expect("start"), NodeStatus::Running);
    world.settle(0.1);
    assert_eq!(s.tick().expect("tick"), NodeStatus::Running);
    assert_eq!(world.snapshot().objects["bed_table"].state, "folded");
    world.settle(0.1);
    assert_eq!(s.tick().expect("tick"), NodeStatus::Success);
    assert_eq!(world.snapshot().objects["bed_table"].state, "unfolded");
    assert_eq!(
        s.start(&params(&[("object", "bed_table")])).expect("start"),
        NodeStatus::Failure
    );
}

#[test]
fn a_skill_is_not_a_trigger_and_a_trigger_is_not_a_skill() {
    let host = common::host();
    match host.load(
        "skill-navigate",
        &common::bytes("skill-navigate"),
        Some(World::Trigger),
    ) {
        Err(PluginError::WorldMismatch { item, .. }) => assert_eq!(item, "export `evaluate`"),
        other => panic!("expected WorldMismatch, got {other:?}"),
    }
    let trigger = load("trigger-bedridden-alone", World::Trigger);
    let (world, knowledge) = memory::food_delivery("bedridden");
    assert!(matches!(
        trigger.instantiate_skill(world.services(knowledge)),
        Err(PluginError::WrongKind { .. })
    ));
}
