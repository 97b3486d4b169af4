//! End to end through the product runtime: the nursing-home-day mission
//! (RoboMAX) runs in the simulated home with the coordinator, a robot host
//! per robot and the real trigger and skill plugins, over the in-process
//! bus, in lock step. It has two adaptable tasks, both decided from the
//! resident's record (`resident.conditions` in the scenario's `knowledge:`,
//! `resident.mobility` from the resident's `mobility:`).

use adaptask_tests::{
    Verdicts, assert_every_scenario_listed_and_alternative_expected, assert_verdicts,
    effect_mismatches, robot_at, run_expecting, scenario_names,
};

const MISSION: &str = "nursing-home-day";

/// The care robot (the UV cleaner has none of its skills).
const ROBOT: &str = "carebot1";

/// For every scenario, the alternatives (of either adaptable task) whose
/// trigger holds in its world, and those whose trigger errs (a mobility the
/// record lacks): the oracle of the trigger check, read off the scenario's
/// record, not from the triggers' code.
const VERDICTS: &[Verdicts<'static>] = &[
    (
        "chronic-condition-questionnaire.yaml",
        &["chronic_condition_questionnaire", "pills_with_water"],
        &[],
    ),
    (
        "cognitive-screening.yaml",
        &[
            "cognitive_screening",
            "chronic_condition_questionnaire",
            "nurse_administers",
        ],
        &[],
    ),
    (
        "default-alternatives.yaml",
        &[],
        &["nurse_administers", "pills_with_water"],
    ),
    (
        "nurse-administers.yaml",
        &["chronic_condition_questionnaire", "nurse_administers"],
        &[],
    ),
    (
        "pills-with-water.yaml",
        &["status_conversation", "pills_with_water"],
        &[],
    ),
    (
        "status-conversation.yaml",
        &["status_conversation", "nurse_administers"],
        &[],
    ),
];

/// What the main plan leaves in the world whatever the alternatives:
/// (object, holder of a per-robot instance, state). The caregiver's review
/// (10 s) is over long before the robot is back at its dock.
const MAIN_EFFECTS: &[(&str, Option<&str>, &str)] = &[("medication_log", None, "reviewed")];

/// What each alternative leaves in the world, including what it does not touch.
fn effects(alternative: &str) -> &'static [(&'static str, Option<&'static str>, &'static str)] {
    match alternative {
        "cognitive_screening" => &[
            ("picture_set", Some(ROBOT), "shown"),
            ("screening_result", None, "sent"),
        ],
        "chronic_condition_questionnaire" | "status_conversation" => &[
            ("picture_set", Some(ROBOT), "stored"),
            ("screening_result", None, "unsent"),
        ],
        "pills_with_water" => &[
            ("daily_pills", Some(ROBOT), "taken"),
            ("glass", Some(ROBOT), "full"),
            ("nurse_call", None, "idle"),
        ],
        "nurse_administers" => &[
            ("daily_pills", Some(ROBOT), "given"),
            ("glass", Some(ROBOT), "full"),
            ("nurse_call", None, "ringing"),
        ],
        other => panic!("no effects listed for alternative `{other}`"),
    }
}

#[test]
fn every_scenario_completes_with_its_expected_alternatives() {
    let mut wrong = Vec::new();
    for scenario in scenario_names(MISSION) {
        match run_expecting(MISSION, &scenario) {
            Err(e) => wrong.push(e),
            Ok((report, run)) => {
                let world = run.world();
                let mut problems = effect_mismatches(world, MAIN_EFFECTS);
                for task in ["health_check", "dispense_medication"] {
                    problems.extend(effect_mismatches(world, effects(&report.choices[task])));
                }
                if !robot_at(world, ROBOT, "robot_dock", 0.3) {
                    problems.push(format!("{ROBOT} is not back at its dock"));
                }
                wrong.extend(problems.into_iter().map(|p| format!("{scenario}: {p}")));
            }
        }
    }
    assert!(wrong.is_empty(), "{}", wrong.join("\n\n"));
}

#[test]
fn the_trigger_plugins_give_each_scenario_its_verdicts() {
    assert_verdicts(MISSION, VERDICTS);
}

#[test]
fn every_scenario_has_a_verdict_table_and_every_alternative_a_scenario() {
    assert_every_scenario_listed_and_alternative_expected(MISSION, VERDICTS);
}
