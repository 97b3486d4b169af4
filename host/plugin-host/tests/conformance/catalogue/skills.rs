//! The catalogue's skill components in the in-memory world.

use std::sync::Arc;

use adaptask_plugin_host::PluginKind;
use adaptask_plugin_host::memory::{MemoryKnowledge, MemoryWorld};
use adaptask_plugin_host::services::Knowledge;

use super::{World, at};
use crate::common::{Skill, St, load, params};

/// A skill instance over `world`.
fn skill(name: &str, world: World) -> (Skill, Arc<MemoryWorld>, Arc<MemoryKnowledge>) {
    let plugin = load(name, PluginKind::Skill);
    let (world, knowledge) = world.build();
    let instance = plugin
        .instantiate_skill(world.services(knowledge.clone()))
        .expect("instantiates");
    (Skill::new(instance), world, knowledge)
}

fn state_of(world: &MemoryWorld, object: &str) -> String {
    world.snapshot().objects[object].state.clone()
}

/// An act skill: runs `act(verb, thing)` to success, and fails with the
/// world's reason when the action does not apply.
fn check_act(name: &str, verb: &str) {
    let w = World::new()
        .object("thing", "ready", None)
        .action(verb, "thing", &["ready"], "acted");
    let (mut s, world, _) = skill(name, w);
    let p = params(&[("object", "thing")]);
    assert_eq!(s.start(&p).expect("start"), St::Running, "{name}");
    world.settle(0.05);
    assert_eq!(s.tick().expect("tick"), St::Success, "{name}");
    assert_eq!(state_of(&world, "thing"), "acted", "{name}");
    assert_eq!(s.start(&p).expect("start"), St::Running, "{name}");
    world.settle(0.05);
    assert_eq!(s.tick().expect("tick"), St::Failure, "{name}");
    let reason = s.reason.clone().expect("a reason");
    assert!(
        reason.contains("not ready") && reason.contains(verb),
        "{name}: {reason}"
    );
    assert_eq!(
        s.start(&[]).expect("start"),
        St::Failure,
        "{name} without object"
    );
}

#[test]
pub fn skill_dispense_pills() {
    check_act("skill-dispense-pills", "dispense");
}
#[test]
pub fn skill_scan_barcode() {
    check_act("skill-scan-barcode", "scan");
}
#[test]
pub fn skill_load_analyzer() {
    check_act("skill-load-analyzer", "load");
}
#[test]
pub fn skill_pour_water() {
    check_act("skill-pour-water", "pour");
}
#[test]
pub fn skill_disinfect_actuators() {
    check_act("skill-disinfect-actuators", "disinfect");
}
#[test]
pub fn skill_sterilize() {
    check_act("skill-sterilize", "sterilize");
}
#[test]
pub fn skill_uv_disinfect() {
    check_act("skill-uv-disinfect", "uv_disinfect");
}
#[test]
pub fn skill_record_activity() {
    check_act("skill-record-activity", "record");
}
#[test]
pub fn skill_update_record() {
    check_act("skill-update-record", "update");
}
#[test]
pub fn skill_send_alert() {
    check_act("skill-send-alert", "alert");
}
#[test]
pub fn skill_send_notification() {
    check_act("skill-send-notification", "notify");
}
#[test]
pub fn skill_show_pictures() {
    check_act("skill-show-pictures", "show");
}
#[test]
pub fn skill_display_route() {
    check_act("skill-display-route", "display");
}

#[test]
pub fn skill_measure_vital_sign() {
    check_act("skill-measure-vital-sign", "measure");
    let w = World::new().object("heart_rate", "due", None).action(
        "measure",
        "heart_rate",
        &[],
        "measured",
    );
    let (mut s, world, knowledge) = skill("skill-measure-vital-sign", w);
    s.start(&params(&[("object", "heart_rate")]))
        .expect("start");
    world.settle(0.05);
    assert_eq!(s.tick().expect("tick"), St::Success);
    assert_eq!(
        knowledge.get("vitals.heart_rate").as_deref(),
        Some("measured at 0.05 s")
    );
}

#[test]
pub fn skill_operate_drawer() {
    let w = World::new()
        .object("locked_drawer", "closed", Some("carrier-1"))
        .action("open", "locked_drawer", &["closed"], "open")
        .action("close", "locked_drawer", &["open"], "closed");
    let (mut s, world, _) = skill("skill-operate-drawer", w);
    let p = params(&[("object", "locked_drawer")]);
    for want in ["open", "closed"] {
        assert_eq!(s.start(&p).expect("start"), St::Running);
        world.settle(0.05);
        assert_eq!(s.tick().expect("tick"), St::Success);
        assert_eq!(state_of(&world, "locked_drawer"), want);
    }
    assert_eq!(
        s.start(&params(&[("object", "ghost")])).expect("start"),
        St::Failure
    );
}

#[test]
pub fn skill_pick_place_data_objects() {
    // skill-pick-place's own test is in conformance.rs; this one is its data path.
    let w = World::new()
        .object("sample", "in-drawer", Some("carrier-1"))
        .action("pick", "sample", &["in-drawer"], "held");
    let (mut s, world, _) = skill("skill-pick-place", w);
    let p = params(&[("object", "sample"), ("skill", "pick_sample")]);
    assert_eq!(s.start(&p).expect("start"), St::Running);
    world.settle(0.05);
    assert_eq!(s.tick().expect("tick"), St::Success);
    assert_eq!(state_of(&world, "sample"), "held");
    assert_eq!(world.snapshot().goal, None, "no navigation");
}

#[test]
pub fn skill_wait_drawer() {
    let w = World::new().object("prescription", "in-pharmacy", Some("pharmacy"));
    let (mut s, world, _) = skill("skill-wait-drawer", w);
    let loaded = params(&[("object", "prescription"), ("skill", "wait_drawer_loaded")]);
    assert_eq!(s.start(&loaded).expect("start"), St::Running);
    world.update(|w| {
        w.objects.get_mut("prescription").expect("object").holder = Some("carrier-1".into())
    });
    assert_eq!(s.tick().expect("tick"), St::Success);
    let emptied = params(&[
        ("object", "prescription"),
        ("skill", "wait_drawer_emptied"),
        ("timeout_s", "1"),
    ]);
    assert_eq!(s.start(&emptied).expect("start"), St::Running);
    world.update(|w| w.time = 1.05);
    assert_eq!(s.tick().expect("tick"), St::Failure);
    assert!(s.reason.clone().expect("a reason").contains("prescription"));
}

#[test]
pub fn skill_monitor_intake() {
    let w = World::new().object("prescription", "dispensed", Some("inpatient"));
    let (mut s, world, _) = skill("skill-monitor-intake", w);
    assert_eq!(
        s.start(&params(&[("object", "prescription")]))
            .expect("start"),
        St::Running
    );
    world.update(|w| w.objects.get_mut("prescription").expect("object").state = "taken".into());
    assert_eq!(s.tick().expect("tick"), St::Success);
}

#[test]
pub fn skill_recognize_face() {
    let (mut s, world, _) = skill(
        "skill-recognize-face",
        World::new().person("inpatient", "inpatient", 4.0, 0.0),
    );
    assert_eq!(
        s.start(&params(&[("object", "inpatient")])).expect("start"),
        St::Running
    );
    world.update(|w| w.humans[0].position = at(2.0, 0.0));
    assert_eq!(s.tick().expect("tick"), St::Success);
    assert_eq!(
        s.start(&params(&[("object", "somebody")])).expect("start"),
        St::Failure
    );
}

#[test]
pub fn skill_authenticate_person() {
    let w = World::new()
        .person("visitor", "visitor", 1.0, 0.0)
        .person("nurse", "nurse", 5.0, 0.0);
    let (mut s, world, _) = skill("skill-authenticate-person", w);
    let p = params(&[("role", "nurse"), ("timeout_s", "1")]);
    assert_eq!(
        s.start(&p).expect("start"),
        St::Running,
        "the visitor is no nurse"
    );
    world.update(|w| w.time = 1.05);
    assert_eq!(s.tick().expect("tick"), St::Failure);
    assert!(
        s.reason
            .clone()
            .expect("a reason")
            .contains("no nurse within 2.5 m")
    );
    world.update(|w| w.humans[1].position = at(2.4, 0.0));
    assert_eq!(s.start(&p).expect("start"), St::Success);
}

fn check_talk(name: &str, default_s: f64) {
    let (mut s, world, knowledge) =
        skill(name, World::new().person("resident", "resident", 1.0, 0.0));
    assert_eq!(
        s.start(&params(&[("message", "hello")])).expect("start"),
        St::Running
    );
    world.update(|w| w.time = default_s - 0.05);
    assert_eq!(s.tick().expect("tick"), St::Running, "{name}");
    assert!(knowledge.get("said.hello").is_none(), "{name}");
    world.update(|w| w.time = default_s);
    assert_eq!(s.tick().expect("tick"), St::Success, "{name}");
    assert_eq!(
        knowledge.get("said.hello"),
        Some(format!("{default_s} s")),
        "{name}"
    );
    world.update(|w| {
        w.humans.clear();
        w.time = 100.0;
    });
    let p = params(&[("message", "bye"), ("timeout_s", "0.5")]);
    assert_eq!(s.start(&p).expect("start"), St::Running);
    world.update(|w| w.time = 100.55);
    assert_eq!(s.tick().expect("tick"), St::Failure, "{name}");
    let reason = s.reason.clone().expect("a reason");
    assert!(
        reason.contains("nobody within 2.5 m for 0.5 s to say `bye`"),
        "{reason}"
    );
}

#[test]
pub fn skill_speak() {
    check_talk("skill-speak", 5.0);
}

#[test]
pub fn skill_converse() {
    check_talk("skill-converse", 10.0);
}

#[test]
pub fn skill_log_event() {
    let (mut s, world, knowledge) = skill("skill-log-event", World::new());
    world.update(|w| w.time = 12.5);
    let p = params(&[("object", "sample"), ("place", "laboratory")]);
    assert_eq!(s.start(&p).expect("start"), St::Success);
    assert_eq!(
        knowledge.get("log.sample.laboratory").as_deref(),
        Some("12.5 s")
    );
}

#[test]
pub fn skill_query_admin_db() {
    let w = World::new().fact("visitor.destination", "cardiology_ward");
    let (mut s, _, knowledge) = skill("skill-query-admin-db", w);
    assert_eq!(
        s.start(&params(&[("object", "visitor")])).expect("start"),
        St::Success
    );
    assert_eq!(
        knowledge.get("mission.destination").as_deref(),
        Some("cardiology_ward")
    );
    assert_eq!(
        s.start(&params(&[("object", "nobody")])).expect("start"),
        St::Failure
    );
    assert!(
        s.reason
            .clone()
            .expect("a reason")
            .contains("nobody.destination")
    );
}

#[test]
pub fn skill_query_lab_status() {
    let w = World::new().object("lab_status", "arm-busy", Some("laboratory"));
    let (mut s, _, knowledge) = skill("skill-query-lab-status", w);
    assert_eq!(s.start(&[]).expect("start"), St::Success);
    assert_eq!(knowledge.get("lab.status").as_deref(), Some("arm-busy"));
}

#[test]
pub fn skill_check_availability() {
    let w = World::new()
        .fact("nurse.available", "true")
        .fact("doctor.available", "false");
    let (mut s, _, _) = skill("skill-check-availability", w);
    assert_eq!(
        s.start(&params(&[("object", "nurse")])).expect("start"),
        St::Success
    );
    assert_eq!(
        s.start(&params(&[("object", "doctor")])).expect("start"),
        St::Failure
    );
    assert!(
        s.reason
            .clone()
            .expect("a reason")
            .contains("doctor.available")
    );
}
