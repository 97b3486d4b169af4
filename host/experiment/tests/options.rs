//! The experiment's options beyond the paper, each on 8 seeded cases through
//! the product runtime: `--alternatives`, `--hot-deploy`, `--sensing-noise`,
//! the priority rule, the chart, and `--faults`.

use std::path::{Path, PathBuf};

use adaptask_experiment::{
    CaseOutcome, CaseSpec, Chart, ExperimentOptions, ExperimentTable, FailureKind, run_experiment,
    run_noise_sweep, write_cases,
};

fn mission() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../missions/food-delivery")
}

fn cases(dir: &Path) -> Vec<CaseSpec> {
    write_cases(&mission(), 8, 1, dir).expect("generated")
}

fn options() -> ExperimentOptions {
    ExperimentOptions {
        workers: Some(2),
        ..ExperimentOptions::default()
    }
}

fn run(cases: &[CaseSpec], options: &ExperimentOptions) -> ExperimentTable {
    let table = run_experiment(&mission(), cases, options).expect("the experiment runs");
    eprintln!("{}", table.render());
    table
}

fn count_selected(table: &ExperimentTable, name: &str) -> usize {
    table
        .cases
        .iter()
        .filter(|c| c.selected() == Some(name))
        .count()
}

#[test]
fn a_subset_of_alternatives_is_loaded_and_the_expectation_follows_it() {
    let dir = tempfile::tempdir().expect("temp dir");
    let cases = cases(dir.path());
    let all = run(&cases, &options());
    let bed_table = count_selected(&all, "bed_table_service");
    assert!(
        bed_table > 0,
        "seed 1's first 8 cases include a bedridden patient alone"
    );
    let subset = run(
        &cases,
        &ExperimentOptions {
            alternatives: Some(vec!["tray_handover".into(), "assistant_places_meal".into()]),
            ..options()
        },
    );
    assert_eq!(subset.loaded, ["assistant_places_meal", "tray_handover"]);
    assert!(
        subset
            .render()
            .starts_with("alternatives: assistant_places_meal, tray_handover\n"),
        "{}",
        subset.render()
    );
    assert_eq!(count_selected(&subset, "bed_table_service"), 0);
    assert_eq!(
        count_selected(&subset, "assistant_places_meal"),
        count_selected(&all, "assistant_places_meal") + bed_table,
        "without the bed table, the assistant serves the bedridden patient alone"
    );
    for case in &subset.cases {
        assert_eq!(case.outcome, CaseOutcome::Success, "{case:?}");
        assert!(
            case.decisions[0]
                .answers
                .iter()
                .all(|a| a.alternative != "bed_table_service"),
            "an alternative not loaded has no trigger: {case:?}"
        );
    }
    let error = run_experiment(
        &mission(),
        &cases,
        &ExperimentOptions {
            alternatives: Some(vec!["tray_handover".into(), "teleport".into()]),
            ..options()
        },
    )
    .expect_err("an unknown alternative is refused");
    let text = error.to_string();
    assert!(
        text.contains("teleport")
            && text.contains("bed_table_service, assistant_places_meal, tray_handover"),
        "the error names the unknown one and the known ones: {text}"
    );
}

#[test]
fn a_hot_deployed_alternative_is_accepted_selected_and_changes_no_outcome() {
    let dir = tempfile::tempdir().expect("temp dir");
    let cases = cases(dir.path());
    let loaded = run(&cases, &options());
    let hot = run(
        &cases,
        &ExperimentOptions {
            hot_deploy: Some("bed_table_service".into()),
            ..options()
        },
    );
    assert_eq!(hot.loaded, ["assistant_places_meal", "tray_handover"]);
    let deploys = hot.deploys().expect("a hot deployment was asked for");
    assert_eq!(deploys.attempted, 8);
    assert_eq!(deploys.accepted, 8);
    assert_eq!(
        deploys.selected,
        count_selected(&loaded, "bed_table_service")
    );
    assert!(deploys.selected > 0);
    assert!(
        hot.render()
            .contains("hot deployments: 8 made, 8 accepted,")
    );
    for (h, l) in hot.cases.iter().zip(&loaded.cases) {
        let deploy = h.deploy.as_ref().expect("deployed");
        assert!(deploy.accepted && deploy.refusal.is_none(), "{h:?}");
        assert!(
            deploy.at_s > 0.0 && deploy.at_s < h.sim_time_s,
            "{deploy:?}"
        );
        assert_eq!(h.outcome, CaseOutcome::Success, "{h:?}");
        assert_eq!((h.selected(), h.completed), (l.selected(), l.completed));
        assert_eq!(h.decisions, l.decisions, "{}", h.case.name);
    }
    let csv = hot.csv();
    assert!(
        csv.lines()
            .next()
            .expect("header")
            .contains(",deployed at s,deploy,")
    );
    assert_eq!(csv.matches(",accepted,").count(), 8, "{csv}");
}

#[test]
fn when_several_triggers_hold_the_priority_rule_decides() {
    let dir = tempfile::tempdir().expect("temp dir");
    let table = run(&cases(dir.path()), &options());
    let p = table.priority();
    // A bedridden patient alone satisfies both the bed-table and the assistant trigger.
    assert_eq!(p.several_held, count_selected(&table, "bed_table_service"));
    assert_eq!(p.decided_by_priority, p.several_held);
    assert!(table.render().contains(&format!(
        "cases with two triggers holding: {}, decided by priority: {}",
        p.several_held, p.several_held
    )));
}

#[test]
fn sensing_noise_0_changes_nothing_and_noise_1_makes_wrong_selections() {
    let dir = tempfile::tempdir().expect("temp dir");
    let cases = cases(dir.path());
    let plain = run(&cases, &options());
    let sweep = run_noise_sweep(&mission(), &cases, &options(), &[0.0, 1.0]).expect("runs");
    let (zero, one) = (&sweep.tables[0], &sweep.tables[1]);
    for (z, p) in zero.cases.iter().zip(&plain.cases) {
        assert_eq!(
            (&z.decisions, z.outcome, z.sim_time_s),
            (&p.decisions, p.outcome, p.sim_time_s)
        );
    }
    // With P = 1 every patient seems accompanied: the tray handover is chosen.
    let wrong: Vec<_> = one
        .cases
        .iter()
        .filter(|c| c.correct_selection() == Some(false))
        .collect();
    assert!(!wrong.is_empty(), "{}", one.render());
    for case in &one.cases {
        assert_eq!(case.selected(), Some("tray_handover"), "{case:?}");
    }
    for case in &wrong {
        assert_eq!(
            case.failure_kind,
            Some(FailureKind::WrongAlternative),
            "{case:?}"
        );
    }
    let rows = sweep.csv();
    assert_eq!(rows.lines().count(), 1 + 16);
    assert_eq!(
        rows.lines()
            .filter(|l| l.contains(",wrong alternative,"))
            .count(),
        wrong.len(),
        "{rows}"
    );
    let accuracy = sweep.accuracy();
    assert_eq!(accuracy[0].fraction(), 1.0);
    assert_eq!(accuracy[1].correct, 8 - wrong.len());
    // The chart with the accuracy panel, as a PNG that decodes.
    let png = Chart::new(zero)
        .with_accuracy(accuracy)
        .png()
        .expect("drawn");
    let file = dir.path().join("experiment.png");
    std::fs::write(&file, &png).expect("written");
    let decoder = png::Decoder::new(std::io::BufReader::new(
        std::fs::File::open(&file).expect("opened"),
    ));
    let reader = decoder.read_info().expect("a PNG");
    assert_eq!(reader.info().width, 1640);
}

#[test]
fn a_sensing_noise_outside_0_to_1_is_refused() {
    let dir = tempfile::tempdir().expect("temp dir");
    let error = run_experiment(
        &mission(),
        &cases(dir.path()),
        &ExperimentOptions {
            sensing_noise: 1.5,
            ..options()
        },
    )
    .expect_err("refused");
    assert!(error.to_string().contains("not a probability"), "{error}");
}

#[test]
fn robot_losses_are_injected_seeded_and_tabulated() {
    use adaptask_experiment::faults::Faults;
    let dir = tempfile::tempdir().expect("temp dir");
    let cases = write_cases(&mission(), 12, 5, dir.path()).expect("generated");
    let faulted = ExperimentOptions {
        faults: Faults::parse("robot-loss=1").expect("faults"),
        fault_seed: 5,
        ..options()
    };
    let table = run(&cases, &faulted);
    let again = run(&cases, &faulted);
    let records = |t: &ExperimentTable| -> Vec<Vec<String>> {
        t.cases
            .iter()
            .map(|c| c.faults.iter().map(ToString::to_string).collect())
            .collect()
    };
    assert_eq!(records(&table), records(&again), "the faults are seeded");
    assert!(
        table.cases.iter().all(|c| c.faults.len() == 1),
        "P = 1 plans a fault in every case"
    );
    let injected: Vec<_> = table
        .cases
        .iter()
        .filter(|c| c.faults.iter().any(|f| f.injected()))
        .collect();
    assert!(
        !injected.is_empty(),
        "some fault came before its case ended"
    );
    for case in injected.iter().filter(|c| !c.completed) {
        let failure = case.failure.as_deref().unwrap_or_default();
        let robot = case.faults[0].robot.clone().unwrap_or_default();
        assert!(
            failure.contains(&format!("robot `{robot}` lost")),
            "a faulted case's failure names the fault: {failure}"
        );
    }
    for case in injected.iter().filter(|c| c.completed) {
        assert!(
            case.faults[0].replaced_by.is_some(),
            "a faulted case that completed had the role taken over"
        );
    }
    let text = table.render();
    assert!(
        text.contains("faults (robot-loss P = 1): 12 planned")
            && text.contains("robot-loss injected")
            && text.contains("recovered (role taken over)")
            && text.contains("completed despite the fault"),
        "{text}"
    );
    assert!(table.csv_header().trim_end().ends_with(",faults"));
    for bad in [
        "robot-loss=2",
        "robot-loss",
        "meteor=0.1",
        "coordinator-restart=-0.2",
    ] {
        assert!(Faults::parse(bad).is_err(), "`{bad}` is refused");
    }
}

#[test]
fn coordinator_restarts_are_injected_seeded_and_every_robot_rejoins() {
    use adaptask_experiment::faults::{FaultKind, Faults};
    let dir = tempfile::tempdir().expect("temp dir");
    let cases = write_cases(&mission(), 12, 7, dir.path()).expect("generated");
    let faulted = ExperimentOptions {
        faults: Faults::parse("coordinator-restart=1").expect("faults"),
        fault_seed: 7,
        ..options()
    };
    let table = run(&cases, &faulted);
    let undisturbed = run(&cases, &options());
    let injected: Vec<_> = table
        .cases
        .iter()
        .filter(|c| c.faults.iter().any(|f| f.injected()))
        .collect();
    assert!(
        !injected.is_empty(),
        "some restart came before its case ended"
    );
    for case in &table.cases {
        assert_eq!(case.faults.len(), 1, "P = 1 plans a restart in every case");
        assert_eq!(case.faults[0].kind, FaultKind::CoordinatorRestart);
        let same = undisturbed
            .cases
            .iter()
            .find(|u| u.case.name == case.case.name)
            .expect("the same case undisturbed");
        assert_eq!(
            (case.completed, &case.decisions),
            (same.completed, &same.decisions),
            "{}: a restart changes neither the outcome nor the choice ({})",
            case.case.name,
            case.faults[0]
        );
        if case.faults[0].injected() {
            assert!(
                case.faults[0].rejoined,
                "{}: every robot rejoined ({})",
                case.case.name, case.faults[0]
            );
        }
    }
    let text = table.render();
    assert!(
        text.contains("faults (coordinator-restart P = 1): 12 planned")
            && text.contains("coordinator-restart injected")
            && text.contains("recovered (every robot rejoined)"),
        "{text}"
    );
}
