//! The catalogue's trigger components against their native logic.

use adaptask_plugin_host::{CallError, PluginKind};
use adaptask_plugin_logic::env::{Param, TriggerEnv, Verdict};
use adaptask_plugin_logic::rules::plugins as rules;

use super::World;
use crate::common::{NativeTrigger, ctx, load, params};

type Logic = fn(&dyn TriggerEnv, &[Param]) -> Result<Verdict, String>;

/// A world, the trigger's parameters and whether it should hold there.
type Case = (World, &'static [(&'static str, &'static str)], bool);

/// The component's verdict in each world equals the native logic's, and
/// `holds` is as expected.
fn check_trigger(name: &str, logic: Logic, cases: Vec<Case>) {
    let plugin = load(name, PluginKind::Trigger);
    for (i, (world, p, holds)) in cases.into_iter().enumerate() {
        let (world, knowledge) = world.build();
        let mut instance = plugin
            .instantiate_trigger(world.services(knowledge.clone()))
            .expect("instantiates");
        let got = instance.evaluate(&ctx(params(p))).expect("evaluates");
        assert_eq!(got.holds, holds, "{name} case {i}: {}", got.reason);
        let native = logic(
            &NativeTrigger {
                world: &world,
                knowledge: &knowledge,
            },
            &params(p),
        );
        assert_eq!(
            native,
            Ok(Verdict {
                holds: got.holds,
                reason: got.reason,
            }),
            "{name} case {i}: component and native logic disagree"
        );
    }
}

/// The component cannot decide (`err`, naming `what`).
fn check_trigger_err(name: &str, world: World, p: &[(&str, &str)], what: &str) {
    let plugin = load(name, PluginKind::Trigger);
    let (world, knowledge) = world.build();
    let mut instance = plugin
        .instantiate_trigger(world.services(knowledge))
        .expect("instantiates");
    match instance.evaluate(&ctx(params(p))) {
        Err(CallError::TriggerFailed { reason, .. }) => {
            assert!(reason.contains(what), "{name}: {reason}")
        }
        other => panic!("{name}: expected TriggerFailed naming {what}, got {other:?}"),
    }
}

fn conditions_cases(condition: &str) -> Vec<Case> {
    let listed = format!("asthma,{condition}");
    vec![
        (
            World::new().fact("inpatient.conditions", &listed),
            &[("patient", "inpatient")],
            true,
        ),
        (
            World::new().fact("inpatient.conditions", "asthma"),
            &[("patient", "inpatient")],
            false,
        ),
        (World::new(), &[("patient", "inpatient")], false),
    ]
}

#[test]
pub fn trigger_infectious_disease() {
    check_trigger(
        "trigger-infectious-disease",
        rules::infectious_disease,
        conditions_cases("infectious_disease"),
    );
}

#[test]
pub fn trigger_post_surgical() {
    check_trigger(
        "trigger-post-surgical",
        rules::post_surgical,
        conditions_cases("post_surgical"),
    );
}

#[test]
pub fn trigger_diabetes_history() {
    let mut cases = conditions_cases("diabetes");
    let named: &[(&str, &str)] = &[("patient", "inpatient"), ("condition", "asthma")];
    cases.push((
        World::new().fact("inpatient.conditions", "asthma"),
        named,
        true,
    ));
    check_trigger("trigger-diabetes-history", rules::diabetes_history, cases);
}

#[test]
pub fn trigger_cognitive_decline() {
    check_trigger(
        "trigger-cognitive-decline",
        rules::cognitive_decline,
        conditions_cases("cognitive_decline"),
    );
}

#[test]
pub fn trigger_chronic_condition() {
    let p: &[(&str, &str)] = &[
        ("patient", "resident"),
        ("conditions", "heart_failure,diabetes"),
    ];
    check_trigger(
        "trigger-chronic-condition",
        rules::chronic_condition,
        vec![
            (
                World::new().fact("resident.conditions", "diabetes"),
                p,
                true,
            ),
            (World::new().fact("resident.conditions", "asthma"), p, false),
            (World::new(), p, false),
        ],
    );
    check_trigger_err(
        "trigger-chronic-condition",
        World::new(),
        &[("patient", "resident")],
        "conditions",
    );
}

#[test]
pub fn trigger_no_special_condition() {
    let p: &[(&str, &str)] = &[("patient", "resident")];
    check_trigger(
        "trigger-no-special-condition",
        rules::no_special_condition,
        vec![
            (World::new(), p, true),
            (World::new().fact("resident.conditions", ""), p, true),
            (
                World::new().fact("resident.conditions", "diabetes"),
                p,
                false,
            ),
        ],
    );
}

fn mobility_cases(expected: [bool; 3]) -> Vec<Case> {
    ["self-sufficient", "needs-help", "bedridden"]
        .into_iter()
        .zip(expected)
        .map(|(m, holds)| {
            let p: &[(&str, &str)] = &[("patient", "resident")];
            (World::new().fact("resident.mobility", m), p, holds)
        })
        .collect()
}

#[test]
pub fn trigger_independent_patient() {
    check_trigger(
        "trigger-independent-patient",
        rules::independent_patient,
        mobility_cases([true, false, false]),
    );
    check_trigger_err(
        "trigger-independent-patient",
        World::new(),
        &[("patient", "resident")],
        "resident.mobility",
    );
}

#[test]
pub fn trigger_independent_resident() {
    check_trigger(
        "trigger-independent-resident",
        rules::independent_resident,
        mobility_cases([true, false, false]),
    );
}

#[test]
pub fn trigger_resident_needs_assistance() {
    check_trigger(
        "trigger-resident-needs-assistance",
        rules::resident_needs_assistance,
        mobility_cases([false, true, true]),
    );
}

#[test]
pub fn trigger_needs_help_no_nurse() {
    let p: &[(&str, &str)] = &[("patient", "inpatient"), ("room", "patient_room")];
    let bedridden = || {
        World::new()
            .fact("inpatient.mobility", "bedridden")
            .in_room("inpatient", "inpatient", "patient_room")
    };
    check_trigger(
        "trigger-needs-help-no-nurse",
        rules::needs_help_no_nurse,
        vec![
            (bedridden(), p, true),
            (
                bedridden().in_room("visitor", "visitor", "patient_room"),
                p,
                true,
            ),
            (
                bedridden().in_room("nurse", "nurse", "patient_room"),
                p,
                false,
            ),
            (bedridden().in_room("nurse", "nurse", "laboratory"), p, true),
            (
                World::new().fact("inpatient.mobility", "self-sufficient"),
                p,
                false,
            ),
        ],
    );
    let attic: &[(&str, &str)] = &[("patient", "inpatient"), ("room", "attic")];
    check_trigger_err("trigger-needs-help-no-nurse", bedridden(), attic, "attic");
}

#[test]
pub fn trigger_nurse_present() {
    let p: &[(&str, &str)] = &[("room", "patient_room")];
    check_trigger(
        "trigger-nurse-present",
        rules::nurse_present,
        vec![
            (
                World::new().in_room("nurse", "nurse", "patient_room"),
                p,
                true,
            ),
            (
                World::new().in_room("visitor", "visitor", "patient_room"),
                p,
                false,
            ),
            (
                World::new().in_room("nurse", "nurse", "laboratory"),
                p,
                false,
            ),
        ],
    );
}

#[test]
pub fn trigger_technician_present() {
    let p: &[(&str, &str)] = &[("room", "laboratory")];
    check_trigger(
        "trigger-technician-present",
        rules::technician_present,
        vec![
            (
                World::new().in_room("technician", "technician", "laboratory"),
                p,
                true,
            ),
            (
                World::new().in_room("nurse", "nurse", "laboratory"),
                p,
                false,
            ),
        ],
    );
}

#[test]
pub fn trigger_lab_arm_available() {
    let lab = |state| World::new().object("lab_status", state, Some("laboratory"));
    let p: &[(&str, &str)] = &[("object", "lab_status"), ("state", "arm-free")];
    check_trigger(
        "trigger-lab-arm-available",
        rules::lab_arm_available,
        vec![
            (lab("arm-free"), p, true),
            (lab("arm-busy"), p, false),
            (lab("arm-free"), &[], true),
        ],
    );
    check_trigger_err("trigger-lab-arm-available", World::new(), &[], "lab_status");
}

#[test]
pub fn trigger_lab_busy_assistant_free() {
    let lab = |state| World::new().object("lab_status", state, Some("laboratory"));
    let p: &[(&str, &str)] = &[("object", "lab_status"), ("state", "busy-assistant-free")];
    check_trigger(
        "trigger-lab-busy-assistant-free",
        rules::lab_busy_assistant_free,
        vec![
            (lab("busy-assistant-free"), p, true),
            (lab("arm-free"), p, false),
            (lab("busy-assistant-free"), &[], true),
        ],
    );
}

#[test]
pub fn trigger_person_autonomous() {
    let p: &[(&str, &str)] = &[("object", "visitor")];
    check_trigger(
        "trigger-person-autonomous",
        rules::person_autonomous,
        vec![
            (World::new(), p, true),
            (World::new().fact("visitor.needs_help", "false"), p, true),
            (World::new().fact("visitor.needs_help", "true"), p, false),
        ],
    );
}

fn post_cases(wanted: &str) -> Vec<Case> {
    let p: &[(&str, &str)] = &[("object", "visitor"), ("post", "entrance_post")];
    let other = if wanted == "free" { "busy" } else { "free" };
    let help = |post: &str| {
        World::new().fact("visitor.needs_help", "true").object(
            "entrance_post",
            post,
            Some("entrance"),
        )
    };
    vec![
        (help(wanted), p, true),
        (help(other), p, false),
        (
            World::new()
                .fact("visitor.needs_help", "false")
                .object("entrance_post", wanted, None),
            p,
            false,
        ),
    ]
}

#[test]
pub fn trigger_needs_help_post_free() {
    check_trigger(
        "trigger-needs-help-post-free",
        rules::needs_help_post_free,
        post_cases("free"),
    );
}

#[test]
pub fn trigger_needs_help_post_busy() {
    check_trigger(
        "trigger-needs-help-post-busy",
        rules::needs_help_post_busy,
        post_cases("busy"),
    );
}
