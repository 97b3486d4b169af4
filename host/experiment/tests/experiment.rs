//! Food delivery's experiment: a small seeded experiment (8 cases) through
//! the product runtime, and the generator's promises: free start poses,
//! consistent people, determinism.

use std::path::{Path, PathBuf};

use adaptask_experiment::{
    CaseOutcome, Counts, Expected, ExperimentOptions, ExperimentSpec, generate, load_folder,
    read_cases_dir, run_experiment, write_cases,
};

fn mission() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../missions/food-delivery")
}

fn spec() -> ExperimentSpec {
    let folder = load_folder(&mission()).expect("mission loads");
    ExperimentSpec::load(&mission(), &folder).expect("experiment.yaml loads")
}

#[test]
fn the_same_seed_gives_byte_identical_files_and_another_seed_others() {
    let a = tempfile::tempdir().expect("temp dir");
    let b = tempfile::tempdir().expect("temp dir");
    write_cases(&mission(), 12, 7, a.path()).expect("generated");
    write_cases(&mission(), 12, 7, b.path()).expect("generated");
    let mut names: Vec<_> = std::fs::read_dir(a.path())
        .expect("dir")
        .map(|e| e.expect("entry").file_name())
        .collect();
    names.sort();
    assert_eq!(names.len(), 13, "12 cases and cases.csv");
    for name in &names {
        let x = std::fs::read(a.path().join(name)).expect("file");
        let y = std::fs::read(b.path().join(name)).expect("file");
        assert_eq!(x, y, "{name:?} differs between two runs of one seed");
    }
    let other = generate(&mission(), 12, 8).expect("generated");
    let same = generate(&mission(), 12, 7).expect("generated");
    assert_ne!(other, same);
    // Case i depends only on the seed and i.
    assert_eq!(
        generate(&mission(), 3, 7).expect("generated")[..],
        same[..3]
    );
}

#[test]
fn generated_cases_are_consistent_and_cover_every_alternative() {
    let spec = spec();
    let column = |name: &str| spec.observation(name).expect("an observation");
    let (mobility, posture, companions, company) = (
        column("mobility"),
        column("posture"),
        column("companions"),
        column("company"),
    );
    let cases = generate(&mission(), 60, 3).expect("generated");
    let mut expected: Vec<String> = cases
        .iter()
        .map(|c| c.spec.expected[0].to_string())
        .collect();
    expected.sort_unstable();
    expected.dedup();
    assert_eq!(
        expected,
        [
            "assistant_places_meal",
            "bed_table_service",
            "tray_handover"
        ]
    );
    for case in &cases {
        let o = &case.spec.observed;
        match o[mobility].as_str() {
            "bedridden" => assert_eq!(o[posture], "in-bed", "{}", case.yaml),
            "needs-help" => assert!(o[posture] == "in-bed" || o[posture] == "by-table"),
            // In bed, a self-sufficient patient gets up when the meal comes.
            "self-sufficient" => {}
            other => panic!("mobility {other}"),
        }
        assert_eq!(o[company] == "alone", o[companions] == "none", "{o:?}");
        assert!(case.yaml.contains(&format!(
            "description: {} inpatient {}, ",
            o[mobility], o[posture]
        )));
    }
    // Read back from the files, the conditions are the world's.
    let dir = tempfile::tempdir().expect("temp dir");
    let written = write_cases(&mission(), 20, 3, dir.path()).expect("written");
    let read = read_cases_dir(&mission(), dir.path()).expect("read back");
    assert_eq!(written, read);
    let csv = std::fs::read_to_string(dir.path().join("cases.csv")).expect("cases.csv");
    assert_eq!(csv.lines().count(), 21);
    assert!(csv.starts_with("case,mobility,posture,companions,company,expected\n"));
}

#[test]
fn a_small_seeded_experiment_completes_every_case_with_its_expected_alternative() {
    let dir = tempfile::tempdir().expect("temp dir");
    let cases = write_cases(&mission(), 8, 1, dir.path()).expect("generated");
    let table = run_experiment(
        &mission(),
        &cases,
        &ExperimentOptions {
            workers: Some(2),
            ..ExperimentOptions::default()
        },
    )
    .expect("the experiment runs");
    eprintln!("{}", table.render());
    let c = table.counts();
    assert_eq!(c.completed + c.failures_before + c.failures_after, c.total);
    assert_eq!(
        c.adaptation_successes + c.adaptation_failures + c.failures_before,
        c.total
    );
    assert_eq!(
        c,
        Counts {
            total: 8,
            completed: 8,
            failures_before: 0,
            failures_after: 0,
            adaptation_successes: 8,
            adaptation_failures: 0,
        }
    );
    for case in &table.cases {
        assert_eq!(
            case.outcome,
            CaseOutcome::Success,
            "{}: {:?}",
            case.case.name,
            case
        );
    }
    assert_eq!(table.csv().lines().count(), 9);
    // The time split covers every case.
    assert!(table.timings.loading > std::time::Duration::ZERO);
    assert!(table.timings.running > table.timings.loading);
}

#[test]
fn the_shipped_scenarios_expect_what_the_runtime_tests_expect() {
    let cases = read_cases_dir(&mission(), &mission().join("scenarios")).expect("read");
    let expected: Vec<(&str, Expected)> = cases
        .iter()
        .map(|c| (c.name.as_str(), c.expected[0].clone()))
        .collect();
    let alt = |n: &str| Expected::Alternative(n.into());
    assert_eq!(
        expected,
        [
            ("bedridden-alone.yaml", alt("bed_table_service")),
            ("bedridden-with-nurse.yaml", alt("tray_handover")),
            ("needs-help-alone.yaml", alt("assistant_places_meal")),
            ("needs-help-with-visitor.yaml", alt("tray_handover")),
            ("self-sufficient.yaml", alt("tray_handover")),
            ("spare-robot-bedridden-alone.yaml", alt("bed_table_service")),
        ]
    );
    // Each agrees with the scenario's own `expect:`.
    for case in &cases {
        let expect = adaptask_experiment::expect::read_expect(&case.path).expect("parses");
        assert_eq!(
            expect.get("deliver_meal"),
            Some(&case.expected[0]),
            "{}",
            case.name
        );
    }
}
