//! The paper's Table 1 at its own size, and a regression guard on it: the
//! 40 cases of seed 1 (`adaptask experiment missions/food-delivery --cases
//! 40 --seed 1`) are the cases the built-in food-delivery generator made
//! before the generator read `experiment.yaml` (issue 15), and their table
//! and per-case CSV (everything but the wall times) are the ones it gave.
//! Printed with `--nocapture`.

use std::path::{Path, PathBuf};

use adaptask_experiment::{CaseSpec, Counts, ExperimentOptions, run_experiment, write_cases};

fn mission() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../missions/food-delivery")
}

fn data(name: &str) -> String {
    let path = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("tests/data")
        .join(name);
    std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

/// FNV-1a over the bytes, a stable fingerprint of the generated files.
fn fnv1a(bytes: impl IntoIterator<Item = u8>) -> u64 {
    bytes.into_iter().fold(0xcbf2_9ce4_8422_2325, |h, b| {
        (h ^ u64::from(b)).wrapping_mul(0x0100_0000_01b3)
    })
}

/// The fingerprint of the cases' scenario files, in case order.
fn scenario_fingerprint(cases: &[CaseSpec]) -> u64 {
    fnv1a(
        cases
            .iter()
            .flat_map(|case| std::fs::read(&case.path).expect("scenario file")),
    )
}

#[test]
fn table_1_of_seed_1_is_the_table_it_was() {
    let dir = tempfile::tempdir().expect("temp dir");
    let cases = write_cases(&mission(), 40, 1, dir.path()).expect("generated");
    // The scenario files and cases.csv, byte for byte.
    assert_eq!(
        scenario_fingerprint(&cases),
        0x9266_a1d4_91f2_106b,
        "the 40 scenario files of seed 1 changed"
    );
    let cases_csv = std::fs::read_to_string(dir.path().join("cases.csv")).expect("cases.csv");
    assert_eq!(cases_csv, data("food-delivery-seed-1-cases.csv"));
    let table = run_experiment(&mission(), &cases, &ExperimentOptions::default()).expect("runs");
    println!("{}", table.render());
    if let Some(path) = std::env::var_os("ADAPTASK_TABLE_1_SVG") {
        std::fs::write(path, table.svg_chart().expect("drawn")).expect("chart written");
    }
    // Every case completes with its expected alternative (the paper: 33
    // completed, 3 failures before and 4 after the adaptation, 37 correct
    // selections, 0 wrong).
    assert_eq!(
        table.counts(),
        Counts {
            total: 40,
            completed: 40,
            failures_before: 0,
            failures_after: 0,
            adaptation_successes: 40,
            adaptation_failures: 0,
        },
        "{}",
        table.csv()
    );
    // The table without its wall-time line, and the CSV without its wall-time column.
    let text: String = table
        .render()
        .lines()
        .filter(|l| !l.contains(" wall"))
        .map(|l| format!("{l}\n"))
        .collect();
    assert_eq!(text, data("food-delivery-seed-1.txt"));
    let csv: String = table
        .csv()
        .lines()
        .map(|l| format!("{}\n", l.rsplit_once(',').map_or(l, |(rest, _)| rest)))
        .collect();
    let expected = data("food-delivery-seed-1.csv");
    for (ours, theirs) in csv.lines().zip(expected.lines()) {
        assert_eq!(ours, theirs);
    }
    assert_eq!(csv, expected);
}

/// Seed 7 too: the 40 scenario files and `cases.csv` fingerprinted here
/// are byte for byte those the built-in generator of commit 69379af wrote
/// (`adaptask scenarios missions/food-delivery --cases 40 --seed 7`, both
/// binaries, 22 December 2026), and its table was the same: 40 completed,
/// 8 decisions with two triggers holding, all decided by priority.
#[test]
fn table_1_of_seed_7_is_the_table_it_was() {
    let dir = tempfile::tempdir().expect("temp dir");
    let cases = write_cases(&mission(), 40, 7, dir.path()).expect("generated");
    assert_eq!(
        scenario_fingerprint(&cases),
        0x5f63_a6de_c1bb_3e71,
        "the 40 scenario files of seed 7 changed"
    );
    let cases_csv = std::fs::read(dir.path().join("cases.csv")).expect("cases.csv");
    assert_eq!(
        fnv1a(cases_csv),
        0x50f4_6efd_46e5_3998,
        "cases.csv of seed 7 changed"
    );
    let table = run_experiment(&mission(), &cases, &ExperimentOptions::default()).expect("runs");
    assert_eq!(
        table.counts(),
        Counts {
            total: 40,
            completed: 40,
            failures_before: 0,
            failures_after: 0,
            adaptation_successes: 40,
            adaptation_failures: 0,
        },
        "{}",
        table.csv()
    );
    let priority = table.priority();
    assert_eq!(
        (priority.several_held, priority.decided_by_priority),
        (8, 8)
    );
}
