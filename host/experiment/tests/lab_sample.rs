//! Table 1 of a mission other than food delivery, from its own
//! `experiment.yaml`: the 8 cases of seed 16 of lab-sample logistics
//! (`adaptask experiment missions/lab-sample-logistics --cases 8 --seed
//! 16`), whose cases select each of the three alternatives and one of which
//! fails after the adaptation: the transporter chose the lab's assistant
//! robot (no technician at the desk), then a technician who came in later
//! took the sample out of the drawer before the rover could pick it.

use std::path::{Path, PathBuf};

use adaptask_experiment::{Counts, ExperimentOptions, PriorityCounts, run_experiment, write_cases};

fn mission() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../missions/lab-sample-logistics")
}

#[test]
fn the_8_cases_of_seed_16_give_their_table() {
    let dir = tempfile::tempdir().expect("temp dir");
    let cases = write_cases(&mission(), 8, 16, dir.path()).expect("generated");
    let table = run_experiment(&mission(), &cases, &ExperimentOptions::default()).expect("runs");
    println!("{}", table.render());
    assert_eq!(table.tasks, ["unload_sample"]);
    assert_eq!(table.observations, ["lab_status", "technician"]);
    assert_eq!(
        table.counts(),
        Counts {
            total: 8,
            completed: 7,
            failures_before: 0,
            failures_after: 1,
            adaptation_successes: 8,
            adaptation_failures: 0,
        },
        "{}",
        table.csv()
    );
    // The arm is free and a technician is at the desk: both triggers hold,
    // and the arm's priority decides; the same for a technician and a free
    // assistant robot.
    assert_eq!(
        table.priority(),
        PriorityCounts {
            several_held: 2,
            decided_by_priority: 2,
        }
    );
    // Each case: what the transporter saw when it decided, what was
    // expected, what it selected, and whether the mission completed.
    let rows: Vec<(String, String, String, bool)> = table
        .cases
        .iter()
        .map(|c| {
            (
                c.case.observed.join(" "),
                c.case.expected[0].to_string(),
                c.selected().unwrap_or("-").to_string(),
                c.completed,
            )
        })
        .collect();
    let expected = [
        ("arm-free absent", "lab_arm_unloads", true),
        (
            "busy-assistant-free absent",
            "assistant_robot_unloads",
            false,
        ),
        ("arm-free absent", "lab_arm_unloads", true),
        ("arm-free absent", "lab_arm_unloads", true),
        ("arm-busy present", "technician_unloads", true),
        ("arm-free present", "lab_arm_unloads", true),
        (
            "busy-assistant-free absent",
            "assistant_robot_unloads",
            true,
        ),
        ("busy-assistant-free present", "technician_unloads", true),
    ];
    let expected: Vec<(String, String, String, bool)> = expected
        .iter()
        .map(|(seen, alt, done)| (seen.to_string(), alt.to_string(), alt.to_string(), *done))
        .collect();
    assert_eq!(rows, expected);
    let failure = table.cases[1].failure.as_deref().unwrap_or_default();
    assert!(
        failure.contains("task `assistant_picks_sample` failed")
            && failure.contains("sample is with-technician, not in-drawer"),
        "{failure}"
    );
}
