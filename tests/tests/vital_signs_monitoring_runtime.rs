//! End to end through the product runtime: the vital-signs-monitoring
//! mission (RoboMAX) runs in the simulated ward with the coordinator, a
//! robot host per robot and the real trigger and skill plugins, over the
//! in-process bus, in lock step. The clinical record of each scenario
//! (`knowledge:`) decides which vital signs are collected.

use adaptask_tests::{
    Verdicts, assert_every_scenario_listed_and_alternative_expected, assert_verdicts,
    effect_mismatches, robot_at, run_expecting, scenario_names,
};

const MISSION: &str = "vital-signs-monitoring";

/// The robot the coalition picks (vitals2's battery is below the minimum,
/// porter1 cannot measure).
const ROBOT: &str = "vitals1";

/// For every scenario, the alternatives whose trigger holds in its world and
/// those whose trigger errs (none here: an absent record is "no condition"):
/// the oracle of the trigger check, read off the scenario's clinical record
/// (`inpatient.conditions`), not from the triggers' code.
const VERDICTS: &[Verdicts<'static>] = &[
    ("diabetes-protocol.yaml", &["diabetes_protocol"], &[]),
    (
        "infectious-disease-protocol.yaml",
        &["infectious_disease_protocol", "diabetes_protocol"],
        &[],
    ),
    (
        "post-surgical-protocol.yaml",
        &["post_surgical_protocol", "diabetes_protocol"],
        &[],
    ),
    ("standard-protocol.yaml", &["standard_protocol"], &[]),
    ("standard-protocol-fallback.yaml", &[], &[]),
];

/// What the main plan leaves in the world whatever the alternative:
/// (object, holder of a per-robot instance, state).
const MAIN_EFFECTS: &[(&str, Option<&str>, &str)] = &[
    ("wristband", None, "scanned"),
    ("sleeve", None, "rolled-up"),
    ("vital_signs_chart", None, "check-done"),
];

/// What each alternative leaves in the world, including the signs it does
/// not take (still `due`) and the equipment it does not use.
fn effects(alternative: &str) -> &'static [(&'static str, Option<&'static str>, &'static str)] {
    match alternative {
        "infectious_disease_protocol" => &[
            ("heart_rate", None, "measured"),
            ("blood_pressure", None, "measured"),
            ("body_temperature", None, "measured"),
            ("blood_oxygenation", None, "measured"),
            ("blood_glucose", None, "due"),
            ("robot_hull", Some(ROBOT), "sterilized"),
        ],
        "post_surgical_protocol" => &[
            ("heart_rate", None, "measured"),
            ("blood_oxygenation", None, "measured"),
            ("blood_pressure", None, "due"),
            ("oximeter_clip", Some(ROBOT), "disinfected"),
            ("robot_hull", Some(ROBOT), "in-service"),
        ],
        "diabetes_protocol" => &[
            ("blood_glucose", None, "measured"),
            ("heart_rate", None, "due"),
            ("glucometer", Some(ROBOT), "disinfected"),
        ],
        "standard_protocol" => &[
            ("heart_rate", None, "measured"),
            ("body_temperature", None, "measured"),
            ("blood_oxygenation", None, "due"),
            ("glucometer", Some(ROBOT), "ready"),
        ],
        other => panic!("no effects listed for alternative `{other}`"),
    }
}

#[test]
fn every_scenario_completes_with_its_expected_alternative() {
    let mut wrong = Vec::new();
    for scenario in scenario_names(MISSION) {
        match run_expecting(MISSION, &scenario) {
            Err(e) => wrong.push(e),
            Ok((report, run)) => {
                let chosen = &report.choices["collect_vital_signs"];
                let world = run.world();
                for problem in effect_mismatches(world, MAIN_EFFECTS)
                    .into_iter()
                    .chain(effect_mismatches(world, effects(chosen)))
                {
                    wrong.push(format!("{scenario} ({chosen}): {problem}"));
                }
                if !robot_at(world, ROBOT, "nurse_station", 0.3) {
                    wrong.push(format!(
                        "{scenario}: {ROBOT} is not back at the nurse station"
                    ));
                }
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
