//! The trigger plugins of the mission catalogue, one function each (the
//! guest `trigger-<name>` calls `<name>` with underscores). Parameters come
//! from the alternative's `trigger.params`; a missing required one is an
//! error naming it.

use super::{and, not, presence, record, state};
use crate::clinical::Mobility;
use crate::env::{Param, TriggerEnv, Verdict};
use crate::params;

/// The mobility values of a patient who needs help.
const NEEDS_HELP: [Mobility; 2] = [Mobility::NeedsHelp, Mobility::Bedridden];

/// `<patient>.conditions` lists `condition` (parameter, else `default`).
fn lists_condition(env: &dyn TriggerEnv, p: &[Param], default: &str) -> Result<Verdict, String> {
    let patient = params::required(p, "patient")?;
    let condition = params::optional(p, "condition").unwrap_or(default);
    Ok(record::lists(env, patient, condition))
}

/// `trigger-infectious-disease`: `<patient>.conditions` lists `condition`
/// (default `infectious_disease`).
pub fn infectious_disease(env: &dyn TriggerEnv, p: &[Param]) -> Result<Verdict, String> {
    lists_condition(env, p, "infectious_disease")
}

/// `trigger-post-surgical`: `<patient>.conditions` lists `condition`
/// (default `post_surgical`).
pub fn post_surgical(env: &dyn TriggerEnv, p: &[Param]) -> Result<Verdict, String> {
    lists_condition(env, p, "post_surgical")
}

/// `trigger-diabetes-history`: `<patient>.conditions` lists `condition`
/// (default `diabetes`).
pub fn diabetes_history(env: &dyn TriggerEnv, p: &[Param]) -> Result<Verdict, String> {
    lists_condition(env, p, "diabetes")
}

/// `trigger-cognitive-decline`: `<patient>.conditions` lists `condition`
/// (default `cognitive_decline`).
pub fn cognitive_decline(env: &dyn TriggerEnv, p: &[Param]) -> Result<Verdict, String> {
    lists_condition(env, p, "cognitive_decline")
}

/// `trigger-chronic-condition`: `<patient>.conditions` lists any of
/// `conditions` (comma-separated, at least one name).
pub fn chronic_condition(env: &dyn TriggerEnv, p: &[Param]) -> Result<Verdict, String> {
    let patient = params::required(p, "patient")?;
    let text = params::required(p, "conditions")?;
    let wanted: Vec<&str> = text
        .split(',')
        .map(str::trim)
        .filter(|c| !c.is_empty())
        .collect();
    if wanted.is_empty() {
        return Err(format!(
            "parameter `conditions` names no condition (comma-separated names): `{text}`"
        ));
    }
    Ok(record::lists_any(env, patient, &wanted))
}

/// `trigger-no-special-condition`: `<patient>.conditions` is absent or empty.
pub fn no_special_condition(env: &dyn TriggerEnv, p: &[Param]) -> Result<Verdict, String> {
    let patient = params::required(p, "patient")?;
    Ok(record::lists_nothing(env, patient))
}

/// `trigger-independent-patient`: `<patient>.mobility` is `self-sufficient`.
pub fn independent_patient(env: &dyn TriggerEnv, p: &[Param]) -> Result<Verdict, String> {
    let patient = params::required(p, "patient")?;
    record::mobility_is(env, patient, &[Mobility::SelfSufficient])
}

/// `trigger-independent-resident`: `<patient>.mobility` is `self-sufficient`.
pub fn independent_resident(env: &dyn TriggerEnv, p: &[Param]) -> Result<Verdict, String> {
    independent_patient(env, p)
}

/// `trigger-resident-needs-assistance`: `<patient>.mobility` is `needs-help`
/// or `bedridden`.
pub fn resident_needs_assistance(env: &dyn TriggerEnv, p: &[Param]) -> Result<Verdict, String> {
    let patient = params::required(p, "patient")?;
    record::mobility_is(env, patient, &NEEDS_HELP)
}

/// `trigger-needs-help-no-nurse`: `<patient>.mobility` is `needs-help` or
/// `bedridden`, and no `nurse` is in `room`.
pub fn needs_help_no_nurse(env: &dyn TriggerEnv, p: &[Param]) -> Result<Verdict, String> {
    let patient = params::required(p, "patient")?;
    let room = params::required(p, "room")?;
    and(record::mobility_is(env, patient, &NEEDS_HELP), || {
        not(presence::kind_in_room(env, room, "nurse"))
    })
}

/// `trigger-nurse-present`: at least one `nurse` is in `room`.
pub fn nurse_present(env: &dyn TriggerEnv, p: &[Param]) -> Result<Verdict, String> {
    presence::kind_in_room(env, params::required(p, "room")?, "nurse")
}

/// `trigger-technician-present`: at least one `technician` is in `room`.
pub fn technician_present(env: &dyn TriggerEnv, p: &[Param]) -> Result<Verdict, String> {
    presence::kind_in_room(env, params::required(p, "room")?, "technician")
}

/// Object `object` (default `lab_status`) is in `state` (parameter, else `default`).
fn lab_in_state(env: &dyn TriggerEnv, p: &[Param], default: &str) -> Result<Verdict, String> {
    let object = params::optional(p, "object").unwrap_or("lab_status");
    let wanted = params::optional(p, "state").unwrap_or(default);
    state::object_in_state(env, object, wanted)
}

/// `trigger-lab-arm-available`: object `object` (default `lab_status`) is in
/// `state` (default `arm-free`).
pub fn lab_arm_available(env: &dyn TriggerEnv, p: &[Param]) -> Result<Verdict, String> {
    lab_in_state(env, p, "arm-free")
}

/// `trigger-lab-busy-assistant-free`: object `object` (default `lab_status`)
/// is in `state` (default `busy-assistant-free`).
pub fn lab_busy_assistant_free(env: &dyn TriggerEnv, p: &[Param]) -> Result<Verdict, String> {
    lab_in_state(env, p, "busy-assistant-free")
}

/// The knowledge key `<object>.needs_help`.
fn needs_help_key(p: &[Param]) -> Result<String, String> {
    Ok(format!("{}.needs_help", params::required(p, "object")?))
}

/// `trigger-person-autonomous`: `<object>.needs_help` is not `true`.
pub fn person_autonomous(env: &dyn TriggerEnv, p: &[Param]) -> Result<Verdict, String> {
    not(Ok(state::flag(env, &needs_help_key(p)?)))
}

/// `<object>.needs_help` is `true` and object `post` (default `entrance_post`) is in `post_state`.
fn needs_help_post(env: &dyn TriggerEnv, p: &[Param], post_state: &str) -> Result<Verdict, String> {
    let key = needs_help_key(p)?;
    let post = params::optional(p, "post").unwrap_or("entrance_post");
    and(Ok(state::flag(env, &key)), || {
        state::object_in_state(env, post, post_state)
    })
}

/// `trigger-needs-help-post-free`: `<object>.needs_help` is `true` and object
/// `post` (default `entrance_post`) is `free`.
pub fn needs_help_post_free(env: &dyn TriggerEnv, p: &[Param]) -> Result<Verdict, String> {
    needs_help_post(env, p, "free")
}

/// `trigger-needs-help-post-busy`: `<object>.needs_help` is `true` and object
/// `post` (default `entrance_post`) is `busy`.
pub fn needs_help_post_busy(env: &dyn TriggerEnv, p: &[Param]) -> Result<Verdict, String> {
    needs_help_post(env, p, "busy")
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rules::test_env::Facts;
    use crate::skills::test_env::params;

    type Trigger = fn(&dyn TriggerEnv, &[Param]) -> Result<Verdict, String>;

    fn holds(t: Trigger, env: &Facts, p: &[(&str, &str)]) -> bool {
        t(env, &params(p)).expect("decides").holds
    }

    fn reason(t: Trigger, env: &Facts, p: &[(&str, &str)]) -> String {
        t(env, &params(p)).expect("decides").reason
    }

    #[test]
    fn condition_triggers_read_the_named_or_default_condition() {
        let env = Facts::new().fact(
            "inpatient.conditions",
            "infectious_disease,post_surgical,diabetes,cognitive_decline",
        );
        let none = Facts::new().fact("inpatient.conditions", "asthma");
        let cases: [(Trigger, &str); 4] = [
            (infectious_disease, "infectious_disease"),
            (post_surgical, "post_surgical"),
            (diabetes_history, "diabetes"),
            (cognitive_decline, "cognitive_decline"),
        ];
        for (t, condition) in cases {
            let named = [("patient", "inpatient"), ("condition", condition)];
            assert!(holds(t, &env, &named), "{condition}");
            assert!(
                holds(t, &env, &[("patient", "inpatient")]),
                "default {condition}"
            );
            assert!(!holds(t, &none, &named), "{condition} absent");
            assert_eq!(
                reason(t, &env, &named),
                format!("inpatient.conditions lists {condition}")
            );
        }
        let other = [("patient", "inpatient"), ("condition", "asthma")];
        assert!(holds(diabetes_history, &none, &other), "the parameter wins");
        let err = infectious_disease(&env, &[]).expect_err("no patient");
        assert!(err.contains("`patient`"), "{err}");
    }

    #[test]
    fn chronic_condition_any_of_a_list() {
        let env = Facts::new().fact("resident.conditions", "diabetes");
        let p = [
            ("patient", "resident"),
            ("conditions", "heart_failure, diabetes"),
        ];
        assert!(holds(chronic_condition, &env, &p));
        let p = [("patient", "resident"), ("conditions", "heart_failure")];
        assert!(!holds(chronic_condition, &env, &p));
        let err = chronic_condition(
            &env,
            &params(&[("patient", "resident"), ("conditions", " , ")]),
        )
        .expect_err("no names");
        assert!(err.contains("`conditions`"), "{err}");
        let err = chronic_condition(&env, &params(&[("patient", "resident")])).expect_err("none");
        assert!(err.contains("`conditions`"), "{err}");
    }

    #[test]
    fn no_special_condition_when_absent_or_empty() {
        let p = [("patient", "resident")];
        assert!(holds(no_special_condition, &Facts::new(), &p));
        let empty = Facts::new().fact("resident.conditions", "");
        assert!(holds(no_special_condition, &empty, &p));
        let some = Facts::new().fact("resident.conditions", "diabetes");
        assert!(!holds(no_special_condition, &some, &p));
        assert_eq!(
            reason(no_special_condition, &some, &p),
            "resident.conditions lists diabetes"
        );
    }

    /// (mobility) → (independent, needs assistance)
    #[test]
    fn mobility_triggers() {
        let cases = [
            ("self-sufficient", true, false),
            ("needs-help", false, true),
            ("bedridden", false, true),
        ];
        let p = [("patient", "resident")];
        for (mobility, independent, assisted) in cases {
            let env = Facts::new().fact("resident.mobility", mobility);
            assert_eq!(
                holds(independent_patient, &env, &p),
                independent,
                "{mobility}"
            );
            assert_eq!(
                holds(independent_resident, &env, &p),
                independent,
                "{mobility}"
            );
            assert_eq!(
                holds(resident_needs_assistance, &env, &p),
                assisted,
                "{mobility}"
            );
            assert_eq!(
                reason(resident_needs_assistance, &env, &p),
                format!("resident.mobility is {mobility}")
            );
        }
        let err = independent_resident(&Facts::new(), &params(&p)).expect_err("no record");
        assert!(err.contains("resident.mobility"), "{err}");
    }

    #[test]
    fn needs_help_no_nurse_is_a_conjunction() {
        let p = [("patient", "inpatient"), ("room", "patient_room")];
        let bedridden = Facts::new()
            .fact("inpatient.mobility", "bedridden")
            .person("patient_room", "inpatient", "inpatient")
            .person("patient_room", "visitor_1", "visitor");
        assert!(holds(needs_help_no_nurse, &bedridden, &p));
        assert_eq!(
            reason(needs_help_no_nurse, &bedridden, &p),
            "inpatient.mobility is bedridden, no nurse in patient_room"
        );
        let with_nurse = bedridden.clone().person("patient_room", "nurse_1", "nurse");
        assert!(!holds(needs_help_no_nurse, &with_nurse, &p));
        assert_eq!(
            reason(needs_help_no_nurse, &with_nurse, &p),
            "inpatient.mobility is bedridden, 1 nurse in patient_room"
        );
        let independent = Facts::new().fact("inpatient.mobility", "self-sufficient");
        assert!(!holds(needs_help_no_nurse, &independent, &p));
        let bad_room = [("patient", "inpatient"), ("room", "attic")];
        assert_eq!(
            needs_help_no_nurse(&bedridden, &params(&bad_room)),
            Err("no room `attic`".into())
        );
    }

    #[test]
    fn presence_triggers_count_their_kind() {
        let env = Facts::new()
            .person("laboratory", "tech_1", "technician")
            .person("patient_room", "visitor_1", "visitor");
        assert!(holds(technician_present, &env, &[("room", "laboratory")]));
        assert!(!holds(
            technician_present,
            &env,
            &[("room", "patient_room")]
        ));
        assert!(!holds(nurse_present, &env, &[("room", "patient_room")]));
        let nurse = env.person("patient_room", "nurse_1", "nurse");
        assert!(holds(nurse_present, &nurse, &[("room", "patient_room")]));
        let err = nurse_present(&nurse, &[]).expect_err("no room");
        assert!(err.contains("`room`"), "{err}");
    }

    #[test]
    fn lab_triggers_read_the_status_object() {
        let free = Facts::new().object("lab_status", "arm-free");
        let busy = Facts::new().object("lab_status", "busy-assistant-free");
        assert!(holds(lab_arm_available, &free, &[]));
        assert!(!holds(lab_arm_available, &busy, &[]));
        assert!(holds(lab_busy_assistant_free, &busy, &[]));
        assert!(!holds(lab_busy_assistant_free, &free, &[]));
        assert_eq!(
            reason(lab_arm_available, &busy, &[]),
            "lab_status is busy-assistant-free, not arm-free"
        );
        let board = Facts::new().object("board", "ready");
        let p = [("object", "board"), ("state", "ready")];
        assert!(
            holds(lab_arm_available, &board, &p),
            "object and state as parameters"
        );
        let err = lab_arm_available(&board, &[]).expect_err("no lab_status");
        assert!(err.contains("lab_status"), "{err}");
    }

    #[test]
    fn visitor_triggers() {
        let p = [("object", "visitor")];
        let helped = Facts::new()
            .fact("visitor.needs_help", "true")
            .object("entrance_post", "free");
        assert!(!holds(person_autonomous, &helped, &p));
        assert!(
            holds(person_autonomous, &Facts::new(), &p),
            "absent = autonomous"
        );
        let no = Facts::new().fact("visitor.needs_help", "false");
        assert!(holds(person_autonomous, &no, &p));
        assert_eq!(
            reason(person_autonomous, &no, &p),
            "visitor.needs_help is false"
        );

        assert!(holds(needs_help_post_free, &helped, &p));
        assert!(!holds(needs_help_post_busy, &helped, &p));
        assert_eq!(
            reason(needs_help_post_free, &helped, &p),
            "visitor.needs_help is true, entrance_post is free"
        );
        let busy = helped.clone().object("entrance_post", "busy");
        assert!(holds(needs_help_post_busy, &busy, &p));
        assert!(!holds(needs_help_post_free, &busy, &p));
        assert!(
            !holds(needs_help_post_busy, &no, &p),
            "no help needed, no post read"
        );
        let desk = Facts::new()
            .fact("visitor.needs_help", "true")
            .object("desk", "busy");
        let with_post = [("object", "visitor"), ("post", "desk")];
        assert!(holds(needs_help_post_busy, &desk, &with_post));
        let err = needs_help_post_busy(&desk, &params(&p)).expect_err("no entrance_post");
        assert!(err.contains("entrance_post"), "{err}");
        let err = person_autonomous(&desk, &[]).expect_err("no object");
        assert!(err.contains("`object`"), "{err}");
    }
}
