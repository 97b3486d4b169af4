//! End to end through the product runtime: the welcoming-visitors mission
//! (RoboMAX) runs in the simulated hospital entrance with the coordinator, a
//! robot host per robot and the real trigger and skill plugins, over the
//! in-process bus, in lock step. The choice comes from the administrative
//! database (`visitor.needs_help` in the scenario's `knowledge:`) and from
//! perception (the `entrance_post` object's state).

use adaptask_tests::{
    Verdicts, assert_every_scenario_listed_and_alternative_expected, assert_verdicts,
    effect_mismatches, robot_at, run_expecting, scenario_names,
};

const MISSION: &str = "welcoming-visitors";

/// The reception robot, and the escort robot the coalition recruits
/// (guide2's battery is below the minimum).
const RECEPTION: &str = "greeter1";
const ESCORT: &str = "guide1";

/// For every scenario, the alternatives whose trigger holds in its world and
/// those whose trigger errs (none: the post is perceived and an absent flag
/// means autonomous): the oracle of the trigger check, read off the
/// scenario, not from the triggers' code.
const VERDICTS: &[Verdicts<'static>] = &[
    ("accompany-person.yaml", &["accompany_person"], &[]),
    (
        "escort-robot-accompanies.yaml",
        &["escort_robot_accompanies"],
        &[],
    ),
    ("show-the-way-post-unstaffed.yaml", &[], &[]),
    ("show-the-way.yaml", &["show_the_way"], &[]),
];

/// What the main plan leaves in the world whatever the alternative:
/// (object, holder of a per-robot instance, state). The robot goes back to
/// its post only once the operator has received the visitor.
const MAIN_EFFECTS: &[(&str, Option<&str>, &str)] = &[
    ("arrival_notice", None, "sent"),
    ("visitor_badge", None, "received"),
];

/// What each alternative leaves in the world, including what it does not touch.
fn effects(alternative: &str) -> &'static [(&'static str, Option<&'static str>, &'static str)] {
    match alternative {
        "accompany_person" => &[
            ("leave_request", None, "approved"),
            ("screen", Some(RECEPTION), "idle"),
        ],
        "escort_robot_accompanies" => &[
            ("leave_request", None, "not-asked"),
            ("screen", Some(RECEPTION), "idle"),
        ],
        "show_the_way" => &[
            ("leave_request", None, "not-asked"),
            ("screen", Some(RECEPTION), "showing-route"),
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
                let chosen = &report.choices["assist_person"];
                let world = run.world();
                let mut problems = effect_mismatches(world, MAIN_EFFECTS);
                problems.extend(effect_mismatches(world, effects(chosen)));
                if !robot_at(world, RECEPTION, "entrance", 0.3) {
                    problems.push(format!("{RECEPTION} is not back at its post"));
                }
                let escorted = chosen == "escort_robot_accompanies";
                let called = report
                    .calls
                    .contains(&(RECEPTION.to_string(), "escort_robot".to_string()));
                if called != escorted {
                    problems.push(format!(
                        "escort robot called: {called}, expected {escorted}"
                    ));
                }
                if escorted && !robot_at(world, ESCORT, "escort_dock", 0.3) {
                    problems.push(format!("{ESCORT} is not back at its dock"));
                }
                wrong.extend(
                    problems
                        .into_iter()
                        .map(|p| format!("{scenario} ({chosen}): {p}")),
                );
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
