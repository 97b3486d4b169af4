//! The fixtures of `plugins/guests/faults` that are no faults: plugins built
//! for `adaptask:mission@0.2.0`, which this 0.2.2 host still loads and runs,
//! and `probe-skill`, which calls what 0.2.1 added through a real component.

use adaptask_plugin_host::PluginKind;
use adaptask_plugin_host::memory::DataAction;
use adaptask_plugin_host::services::{HumanKind, Knowledge, ObjectInfo, Position};

use crate::common::{self, Skill, St, ctx, food_delivery, host, human, params, trigger_params};

/// Whether the component's bytes name `item` (import and export names are
/// stored as text), to show which version a fixture was built for.
fn names(bytes: &[u8], item: &str) -> bool {
    bytes.windows(item.len()).any(|w| w == item.as_bytes())
}

#[test]
pub fn compat_trigger_0_2_0() {
    let bytes = common::bytes("compat-trigger-0-2-0");
    assert!(names(&bytes, "adaptask:mission/knowledge@0.2.0"));
    assert!(!names(&bytes, "adaptask:mission/perception@0.2.2"));
    let plugin = host()
        .load("compat-trigger-0-2-0", &bytes, None)
        .unwrap_or_else(|e| panic!("a 0.2.0 trigger loads on a 0.2.2 host: {e}"));
    assert_eq!(plugin.kind(), PluginKind::Trigger);
    for (mobility, nurse, holds) in [
        ("bedridden", false, true),
        ("bedridden", true, false),
        ("needs-help", false, false),
    ] {
        let (world, knowledge) = food_delivery(mobility);
        if nurse {
            world.update(|s| s.humans.push(human("nurse-1", HumanKind::Nurse, 10.0, 5.0)));
        }
        let mut trigger = plugin
            .instantiate_trigger(world.services(knowledge))
            .expect("instantiates");
        let verdict = trigger.evaluate(&ctx(trigger_params())).expect("decides");
        assert_eq!(verdict.holds, holds, "{mobility}, nurse {nurse}");
        let others = u32::from(nurse);
        assert_eq!(
            verdict.reason,
            format!("inpatient {mobility}, {others} other people in patient_room")
        );
    }
}

#[test]
pub fn compat_skill_0_2_0() {
    let bytes = common::bytes("compat-skill-0-2-0");
    assert!(names(&bytes, "adaptask:mission/skill-run@0.2.0"));
    assert!(!names(&bytes, "adaptask:mission/skill-run@0.2.2"));
    let plugin = host()
        .load("compat-skill-0-2-0", &bytes, None)
        .unwrap_or_else(|e| panic!("a 0.2.0 skill loads on a 0.2.2 host: {e}"));
    assert_eq!(plugin.kind(), PluginKind::Skill);
    let (world, knowledge) = food_delivery("bedridden");
    let mut s = Skill::new(
        plugin
            .instantiate_skill(world.services(knowledge))
            .expect("instantiates"),
    );
    let go = params(&[("place", "patient_table")]);
    assert_eq!(s.start(&go).expect("start"), St::Running);
    assert_eq!(s.tick().expect("tick"), St::Running);
    world.settle(0.1);
    assert_eq!(s.tick().expect("tick"), St::Success);
    assert_eq!(world.snapshot().pose.x, 12.0);
    assert_eq!(
        s.start(&params(&[("place", "mars")])).expect("start"),
        St::Failure
    );
    let reason = s.reason.clone().expect("a reason");
    assert!(reason.contains("no place `mars`"), "{reason}");
}

/// The food-delivery world with the robot at the patient table, `nurse-1`
/// beside it, `tech-1` (a technician) in the room, `nurse-2` in the kitchen,
/// and a `locked_drawer` (closed) with the actions `open` (closed → open)
/// and `close` (open → closed).
fn probe_world() -> (
    std::sync::Arc<adaptask_plugin_host::memory::MemoryWorld>,
    std::sync::Arc<adaptask_plugin_host::memory::MemoryKnowledge>,
    Skill,
) {
    let (world, knowledge) = food_delivery("needs-help");
    world.update(|s| {
        s.pose.x = 12.0;
        s.pose.y = 6.0;
        s.humans.push(human("nurse-1", HumanKind::Nurse, 12.5, 6.0));
        s.humans.push(human("tech-1", HumanKind::Staff, 10.0, 5.0));
        s.humans.push(human("nurse-2", HumanKind::Nurse, 1.0, 1.0));
        s.kinds.insert("tech-1".into(), "technician".into());
        s.objects.insert(
            "locked_drawer".into(),
            ObjectInfo {
                name: "locked_drawer".into(),
                state: "closed".into(),
                holder: Some("carrier-1".into()),
                position: Position { x: 12.0, y: 6.0 },
            },
        );
        for (name, from, to) in [("open", "closed", "open"), ("close", "open", "closed")] {
            s.actions.push(DataAction {
                name: name.into(),
                object: "locked_drawer".into(),
                from: vec![from.into()],
                to: to.into(),
            });
        }
    });
    let plugin = common::load("probe-skill", PluginKind::Skill);
    let skill = Skill::new(
        plugin
            .instantiate_skill(world.services(knowledge.clone()))
            .expect("instantiates"),
    );
    (world, knowledge, skill)
}

#[test]
pub fn probe_skill() {
    let (world, knowledge, mut s) = probe_world();
    let counts = |knowledge: &adaptask_plugin_host::memory::MemoryKnowledge| {
        (
            knowledge.get("probe.in_room"),
            knowledge.get("probe.within"),
        )
    };
    let some = |n: u32| Some(n.to_string());

    // perception.count-kind-in-room and count-kind-within, by the sim's kind names.
    for (kind, radius, in_room, within) in [
        ("nurse", "1", 1, 1),
        ("nurse", "20", 1, 2),
        ("technician", "1", 1, 0),
        ("technician", "3", 1, 1),
        ("inpatient", "2.5", 1, 1),
        ("staff", "20", 0, 0),
        ("pilot", "20", 0, 0),
    ] {
        let p = params(&[("room", "patient_room"), ("kind", kind), ("radius", radius)]);
        assert_eq!(s.start(&p).expect("start"), St::Success, "{kind}");
        assert_eq!(
            counts(&knowledge),
            (some(in_room), some(within)),
            "{kind} within {radius} m"
        );
    }
    assert_eq!(
        s.start(&params(&[("room", "attic")])).expect("start"),
        St::Failure
    );
    let reason = s.reason.clone().expect("a reason");
    assert!(reason.contains("attic"), "{reason}");

    // actions.act: accepted, in progress until the world applies it, done;
    // the world's reason when it cannot apply.
    let open = params(&[("verb", "open"), ("object", "locked_drawer")]);
    assert_eq!(s.start(&open).expect("start"), St::Running);
    assert_eq!(s.tick().expect("tick"), St::Running, "in progress");
    world.settle(0.05);
    assert_eq!(s.tick().expect("tick"), St::Success);
    let state = |w: &adaptask_plugin_host::memory::MemoryWorld| {
        w.snapshot().objects["locked_drawer"].state.clone()
    };
    assert_eq!(state(&world), "open");
    assert_eq!(s.start(&open).expect("start"), St::Running);
    world.settle(0.05);
    assert_eq!(s.tick().expect("tick"), St::Failure);
    assert_eq!(
        s.reason.as_deref(),
        Some("locked_drawer is open, not closed")
    );
    let close = params(&[("verb", "close"), ("object", "locked_drawer")]);
    assert_eq!(s.start(&close).expect("start"), St::Running);
    world.settle(0.05);
    assert_eq!(s.tick().expect("tick"), St::Success);
    assert_eq!(state(&world), "closed");
    for (verb, object, reason) in [
        ("fly", "locked_drawer", "no action `fly` on `locked_drawer`"),
        ("open", "ghost", "no object `ghost` in the world"),
    ] {
        let p = params(&[("verb", verb), ("object", object)]);
        let status = s.start(&p).expect("start");
        world.settle(0.05);
        let status = if status == St::Running {
            s.tick().expect("tick")
        } else {
            status
        };
        assert_eq!(status, St::Failure, "{verb} {object}");
        assert_eq!(s.reason.as_deref(), Some(reason));
    }
}
