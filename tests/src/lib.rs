//! End-to-end tests of adaptask that cross crates, and the little they share.
//!
//! Every mission run in these tests goes through the product runtime
//! (`adaptask-run`: the coordinator, the robot hosts and the simulator over
//! the in-process bus and link); nothing here executes plans itself.
//!
//! # Layout
//!
//! - this file — paths of the repository's missions and test data, the
//!   watchdog, and [`run_scenario`]; for the missions whose scenarios say
//!   what the run must choose (`expect:`), [`run_expecting`] (a run checked
//!   against it), [`verdict_mismatches`] (every trigger against the
//!   scenario's world), [`effect_mismatches`] (the data objects' states).
//! - `tests/food_delivery_runtime.rs` — every food-delivery scenario, hot
//!   deployment, refused deploys, faulty triggers, determinism.
//! - `tests/{vital_signs_monitoring,nursing_home_day,welcoming_visitors}_runtime.rs`
//!   — every scenario of those missions: completion, the expected
//!   alternatives, what they leave in the world, every trigger's verdict.
//! - `tests/{lab_sample_logistics,medicine_logistics}_runtime.rs` — the same
//!   for those missions: every scenario against its `expect:`, every
//!   trigger's verdict, where the sample or the medicine ends up.

use std::path::{Path, PathBuf};

use adaptask_run::{EmbeddedRun, RunConfig, RunReport};

/// Simulation steps (dt = 0.05 s) after which a run counts as stuck: a
/// watchdog, far above the ~6,000 steps the longest food-delivery scenario needs.
pub const WATCHDOG_STEPS: u64 = 40_000;

/// The repository's root.
pub fn repo() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("..")
}

/// `missions/<name>`.
pub fn mission_dir(name: &str) -> PathBuf {
    repo().join("missions").join(name)
}

/// `tests/data/<file>`.
pub fn data(file: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("data")
        .join(file)
}

/// The run configuration of `mission`'s scenario `scenario` (a file name in its `scenarios/`).
pub fn config(mission: &str, scenario: &str) -> RunConfig {
    let dir = mission_dir(mission);
    let mut config = RunConfig::new(&dir);
    config.scenario = Some(dir.join("scenarios").join(scenario));
    config
}

/// Runs `config` to its end in one process (lock step) and returns the report.
pub fn run_scenario(config: &RunConfig) -> (RunReport, EmbeddedRun) {
    let mut run = EmbeddedRun::new(config).expect("the run sets up");
    let report = run.run(WATCHDOG_STEPS).expect("the run steps");
    (report, run)
}

// ---------------------------------------------------------------------------
// Missions with scenario expectations (`expect:` in the scenario file): the
// helpers the data-driven missions' tests share.
// ---------------------------------------------------------------------------

/// The scenario files of `mission` (`missions/<mission>/scenarios/*.yaml`), by name.
pub fn scenario_names(mission: &str) -> Vec<String> {
    let dir = mission_dir(mission).join("scenarios");
    adaptask_run::scenario_files(&dir)
        .unwrap_or_else(|e| panic!("{}: {e}", dir.display()))
        .iter()
        .filter_map(|p| p.file_name().map(|n| n.to_string_lossy().into_owned()))
        .collect()
}

/// What scenario `scenario` of `mission` says the run must choose, by
/// adaptable task (`None`: "no applicable alternative"), read from its `expect:`.
pub fn expected_choices(
    mission: &str,
    scenario: &str,
) -> std::collections::BTreeMap<String, Option<String>> {
    let path = mission_dir(mission).join("scenarios").join(scenario);
    let file =
        adaptask_sim::load_scenario(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    file.scenario
        .expect
        .iter()
        .map(|(task, choice)| (task.clone(), choice.alternative().map(str::to_string)))
        .collect()
}

/// One decision of a run: the adaptable task, every trigger's answer in
/// selection order, and the alternative chosen (`None`: none applied).
#[derive(Debug, Clone, PartialEq)]
pub struct Decision {
    /// The robot that decided.
    pub robot: String,
    /// The adaptable task.
    pub task: String,
    /// The triggers' answers, in selection order.
    pub answers: Vec<adaptask_protocol::TriggerAnswer>,
    /// The alternative chosen.
    pub alternative: Option<String>,
}

/// Every decision the robots of a run reported, by robot id, then in order.
pub fn decisions(report: &RunReport) -> Vec<Decision> {
    report
        .happenings
        .iter()
        .flat_map(|(robot, happenings)| {
            happenings.iter().filter_map(move |h| match h {
                adaptask_robot::Happening::Chose {
                    task,
                    answers,
                    alternative,
                    ..
                } => Some(Decision {
                    robot: robot.clone(),
                    task: task.clone(),
                    answers: answers.clone(),
                    alternative: alternative.clone(),
                }),
                _ => None,
            })
        })
        .collect()
}

/// The state of data object `name` in the world now: the instance `holder`
/// holds when given (a per-robot object's instance is held by its robot),
/// else the first object of that name.
pub fn object_state(
    world: &adaptask_sim::World,
    name: &str,
    holder: Option<&str>,
) -> Option<String> {
    world
        .state()
        .objects()
        .iter()
        .filter(|o| o.name.as_str() == name)
        .find(|o| holder.is_none_or(|h| o.holder.as_str() == h))
        .map(|o| o.state.as_str().to_string())
}

/// Runs scenario `scenario` of `mission` to its end and checks what its
/// `expect:` says: the mission completed (or, when the scenario expects no
/// applicable alternative, failed for that reason), every adaptable task
/// chose its expected alternative, and at each decision the triggers before
/// the chosen one (higher priority) did not hold, the chosen one held (or,
/// when it ran as the default, nothing held), and none after it was
/// evaluated. The error names the scenario and carries the robots' happenings.
pub fn run_expecting(mission: &str, scenario: &str) -> Result<(RunReport, EmbeddedRun), String> {
    use adaptask_protocol::TriggerOutcome;
    let expected = expected_choices(mission, scenario);
    if expected.is_empty() {
        return Err(format!(
            "{mission}/{scenario}: the scenario has no `expect:`"
        ));
    }
    let (report, run) = run_scenario(&config(mission, scenario));
    let fail = |what: String| -> Result<(RunReport, EmbeddedRun), String> {
        Err(format!(
            "{mission}/{scenario}: {what}\nfailure: {:?}\nhappenings: {:#?}",
            report.failure, report.happenings
        ))
    };
    let expects_none = expected.values().any(Option::is_none);
    if expects_none {
        let failure = report.failure.clone().unwrap_or_default();
        if report.completed || !failure.contains("no applicable alternative") {
            return fail("expected to fail with \"no applicable alternative\"".into());
        }
    } else if report.failure.is_some() || !report.completed {
        return fail(format!(
            "did not complete (stopped after {} steps)",
            report.steps
        ));
    }
    let decided = decisions(&report);
    for (task, want) in &expected {
        let Some(decision) = decided.iter().find(|d| d.task == *task) else {
            return fail(format!("no robot decided `{task}`"));
        };
        if decision.alternative != *want {
            return fail(format!(
                "`{task}`: chose {:?}, the scenario expects {want:?}; answers: {:?}",
                decision.alternative, decision.answers
            ));
        }
        // Evaluated in selection order up to the first that holds, which is
        // the choice; when none holds, the default (or none) is chosen.
        let first_holding = decision
            .answers
            .iter()
            .position(|a| a.outcome == TriggerOutcome::Holds);
        // An erring trigger counts as not holding ([`verdict_mismatches`]
        // checks which may err).
        for (i, answer) in decision.answers.iter().enumerate() {
            let evaluated = first_holding.is_none_or(|h| i <= h);
            let ok = match &answer.outcome {
                TriggerOutcome::Holds => first_holding == Some(i),
                TriggerOutcome::DoesNotHold | TriggerOutcome::Error(_) => {
                    evaluated && first_holding != Some(i)
                }
                TriggerOutcome::NotEvaluated => !evaluated,
            };
            if !ok {
                return fail(format!(
                    "`{task}`: the trigger of `{}` answered {:?} (first holding: {first_holding:?}; answers: {:?})",
                    answer.alternative, answer.outcome, decision.answers
                ));
            }
        }
        if let Some(h) = first_holding
            && Some(&decision.answers[h].alternative) != want.as_ref()
        {
            return fail(format!(
                "`{task}`: the trigger of `{}` held first, yet {want:?} was chosen",
                decision.answers[h].alternative
            ));
        }
    }
    Ok((report, run))
}

/// Runs scenario `scenario` of `mission` with every trigger evaluated at
/// each adaptable task (`--explain`) until every task its `expect:` names is
/// decided, and returns each decision's answers: (alternative, outcome,
/// reason) in selection order, by adaptable task.
pub fn explained_verdicts(
    mission: &str,
    scenario: &str,
) -> std::collections::BTreeMap<String, Vec<(String, adaptask_protocol::TriggerOutcome, String)>> {
    let tasks = expected_choices(mission, scenario);
    let mut config = config(mission, scenario);
    config.explain = true;
    let mut run = EmbeddedRun::new(&config).expect("the run sets up");
    let decided = |run: &EmbeddedRun| {
        run.robots()
            .iter()
            .flat_map(|r| r.happenings())
            .filter_map(|h| match h {
                adaptask_robot::Happening::Chose { task, answers, .. } => Some((
                    task.clone(),
                    answers
                        .iter()
                        .map(|a| (a.alternative.clone(), a.outcome.clone(), a.reason.clone()))
                        .collect::<Vec<_>>(),
                )),
                _ => None,
            })
            .collect::<std::collections::BTreeMap<_, _>>()
    };
    loop {
        let verdicts = decided(&run);
        if tasks.keys().all(|t| verdicts.contains_key(t)) {
            return verdicts;
        }
        assert!(
            run.steps() < WATCHDOG_STEPS && run.outcome().is_none(),
            "{mission}/{scenario}: not every adaptable task was decided ({:?} of {:?}); outcome {:?}",
            verdicts.keys().collect::<Vec<_>>(),
            tasks.keys().collect::<Vec<_>>(),
            run.outcome()
        );
        run.step().expect("the run steps");
    }
}

/// The differences between the triggers' verdicts at every decision of
/// scenario `scenario` (all evaluated, [`explained_verdicts`]) and what they
/// must be: the alternatives in `holding` hold, those in `erring` answer an
/// error (e.g. a fact the record lacks), every other does not hold. Each
/// verdict must also carry a reason.
pub fn verdict_mismatches(
    mission: &str,
    scenario: &str,
    holding: &[&str],
    erring: &[&str],
) -> Vec<String> {
    use adaptask_protocol::TriggerOutcome;
    let mut wrong = Vec::new();
    for (task, answers) in explained_verdicts(mission, scenario) {
        for (alternative, outcome, reason) in answers {
            let name = alternative.as_str();
            let (ok, want) = if holding.contains(&name) {
                (outcome == TriggerOutcome::Holds, "holds")
            } else if erring.contains(&name) {
                (matches!(outcome, TriggerOutcome::Error(_)), "an error")
            } else {
                (outcome == TriggerOutcome::DoesNotHold, "does not hold")
            };
            let has_reason =
                !reason.trim().is_empty() || matches!(outcome, TriggerOutcome::Error(_));
            if !ok {
                wrong.push(format!(
                    "{scenario}: `{task}`: the trigger of `{alternative}` answered {outcome:?} ({reason:?}), expected: {want}"
                ));
            } else if !has_reason {
                wrong.push(format!(
                    "{scenario}: `{task}`: the trigger of `{alternative}` gave no reason"
                ));
            }
        }
    }
    wrong
}

/// One scenario's expected verdicts: (scenario file, alternatives whose
/// trigger holds, alternatives whose trigger answers an error).
pub type Verdicts<'a> = (&'a str, &'a [&'a str], &'a [&'a str]);

/// Asserts [`verdict_mismatches`] is empty for every scenario of `table`.
pub fn assert_verdicts(mission: &str, table: &[Verdicts<'_>]) {
    let wrong: Vec<String> = table
        .iter()
        .flat_map(|(scenario, holding, erring)| {
            verdict_mismatches(mission, scenario, holding, erring)
        })
        .collect();
    assert!(wrong.is_empty(), "{}", wrong.join("\n"));
}

/// Asserts that `table` lists exactly the scenarios of `mission` and that
/// every alternative of `mission` is expected by one of them.
pub fn assert_every_scenario_listed_and_alternative_expected(
    mission: &str,
    table: &[Verdicts<'_>],
) {
    let listed: Vec<&str> = table.iter().map(|(s, _, _)| *s).collect();
    assert_scenarios_listed_and_alternatives_expected(mission, &listed);
}

/// Asserts that `listed` names exactly the scenarios of `mission` (in any
/// order) and that every alternative of `mission` is expected by one of them.
pub fn assert_scenarios_listed_and_alternatives_expected(mission: &str, listed: &[&str]) {
    let mut listed: Vec<String> = listed.iter().map(|s| s.to_string()).collect();
    listed.sort();
    assert_eq!(scenario_names(mission), listed);
    assert_eq!(alternatives_never_expected(mission), Vec::<String>::new());
}

/// The differences between the world's data objects now and `effects`:
/// (object, holder of the instance for a per-robot object, state it must be in).
pub fn effect_mismatches(
    world: &adaptask_sim::World,
    effects: &[(&str, Option<&str>, &str)],
) -> Vec<String> {
    effects
        .iter()
        .filter_map(|(name, holder, want)| {
            let now = object_state(world, name, *holder);
            (now.as_deref() != Some(*want)).then(|| {
                format!(
                    "object `{name}`{} is {now:?}, expected `{want}`",
                    holder.map(|h| format!(" of {h}")).unwrap_or_default()
                )
            })
        })
        .collect()
}

/// Whether robot `robot` stands within `tolerance` metres of place `place` now.
pub fn robot_at(world: &adaptask_sim::World, robot: &str, place: &str, tolerance: f64) -> bool {
    let Some(target) = world.map().places.get(place) else {
        return false;
    };
    world
        .robot_index(robot)
        .and_then(|i| world.pose(i))
        .is_some_and(|(x, y, _)| (x - target.x).hypot(y - target.y) <= tolerance)
}

/// The alternatives of `mission` that no scenario's `expect:` names: each
/// alternative needs a scenario of its own.
pub fn alternatives_never_expected(mission: &str) -> Vec<String> {
    let folder =
        adaptask_mission::load(mission_dir(mission)).unwrap_or_else(|e| panic!("{mission}: {e}"));
    let expected: Vec<String> = scenario_names(mission)
        .iter()
        .flat_map(|s| expected_choices(mission, s).into_values().flatten())
        .collect();
    folder
        .alternatives
        .iter()
        .map(|a| a.name.clone())
        .filter(|name| !expected.contains(name))
        .collect()
}
