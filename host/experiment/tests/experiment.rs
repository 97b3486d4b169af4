//! A small seeded experiment (8 cases) through the product runtime, and the
//! generator's promises: free start poses, consistent people, determinism.

use std::path::{Path, PathBuf};

use adaptask_experiment::{
    CaseOutcome, Company, Counts, ExperimentOptions, Mobility, generate, read_cases_dir,
    run_experiment, write_cases,
};

fn mission() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../missions/food-delivery")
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
    let cases = generate(&mission(), 60, 3).expect("generated");
    let mut expected: Vec<&str> = cases.iter().map(|c| c.spec.expected.as_str()).collect();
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
        let s = &case.spec;
        let posture = s.posture.as_str();
        match s.mobility {
            Mobility::Bedridden => assert_eq!(posture, "in-bed", "{}", case.yaml),
            Mobility::NeedsHelp => assert!(posture == "in-bed" || posture == "by-table"),
            // In bed, a self-sufficient patient gets up when the meal comes.
            Mobility::SelfSufficient => {}
        }
        assert_eq!(s.company == Company::Alone, s.companions == "none");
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
}

#[test]
fn the_shipped_scenarios_expect_what_the_runtime_tests_expect() {
    let cases = read_cases_dir(&mission(), &mission().join("scenarios")).expect("read");
    let expected: Vec<(&str, &str)> = cases
        .iter()
        .map(|c| (c.name.as_str(), c.expected.as_str()))
        .collect();
    assert_eq!(
        expected,
        [
            ("bedridden-alone.yaml", "bed_table_service"),
            ("bedridden-with-nurse.yaml", "tray_handover"),
            ("needs-help-alone.yaml", "assistant_places_meal"),
            ("needs-help-with-visitor.yaml", "tray_handover"),
            ("self-sufficient.yaml", "tray_handover"),
        ]
    );
}
