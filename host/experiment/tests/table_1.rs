//! The paper's Table 1 at its own size: 40 seeded cases (`adaptask experiment
//! missions/food-delivery --cases 40 --seed 1`), printed with `--nocapture`.

use std::path::{Path, PathBuf};

use adaptask_experiment::{Counts, ExperimentOptions, run_experiment, write_cases};

fn mission() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../missions/food-delivery")
}

#[test]
fn table_1_with_40_cases() {
    let dir = tempfile::tempdir().expect("temp dir");
    let cases = write_cases(&mission(), 40, 1, dir.path()).expect("generated");
    let table = run_experiment(&mission(), &cases, &ExperimentOptions::default()).expect("runs");
    println!("{}", table.render());
    if let Some(path) = std::env::var_os("ADAPTASK_TABLE_1_SVG") {
        std::fs::write(path, table.svg_chart().expect("drawn")).expect("chart written");
    }
    // Measured: every case completes with its expected alternative (the
    // paper: 33 completed, 3 failures before and 4 after the adaptation,
    // 37 correct selections, 0 wrong).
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
    // Each trigger column carries the trigger's verdict and its own reason.
    let csv = table.csv();
    assert!(
        csv.lines()
            .skip(1)
            .all(|row| row.contains("holds: ") && row.contains("patient_room")),
        "{csv}"
    );
}
