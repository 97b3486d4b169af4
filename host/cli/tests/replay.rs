//! `adaptask run --trace run.mcap` and `adaptask replay`, as a user runs
//! them: the food-delivery run (bedridden alone) recorded, the recording
//! summarised and redrawn — the same picture as the run's `--svg` — and
//! the errors: a file that is not MCAP, `--processes`, `--zenoh` or the
//! simulator service with a `.mcap` trace.

mod common;
use common::running::adaptask;
use common::{repo, text};

fn mission() -> std::path::PathBuf {
    repo().join("missions/food-delivery")
}

#[test]
fn replay_redraws_the_run_from_its_recording() {
    let dir = tempfile::tempdir().expect("temp dir");
    let (recording, own, redrawn) = (
        dir.path().join("run.mcap"),
        dir.path().join("run.svg"),
        dir.path().join("replay.svg"),
    );
    let out = adaptask(dir.path())
        .arg("run")
        .arg(mission())
        .args(["--scenario", "bedridden-alone"])
        .arg("--trace")
        .arg(&recording)
        .arg("--svg")
        .arg(&own)
        .output()
        .expect("adaptask run");
    let run_text = text(&out);
    assert!(out.status.success(), "{run_text}");
    assert!(
        run_text.contains(&format!("trace: {}", recording.display())),
        "{run_text}"
    );
    let steps: u64 = run_text
        .lines()
        .find(|l| l.starts_with("mission completed: "))
        .and_then(|l| l.split(" steps").next())
        .and_then(|head| head.rsplit(' ').next())
        .and_then(|n| n.parse().ok())
        .unwrap_or_else(|| panic!("the run says its steps: {run_text}"));

    let out = adaptask(dir.path())
        .arg("replay")
        .arg(&recording)
        .arg("--svg")
        .arg(&redrawn)
        .output()
        .expect("adaptask replay");
    let replay_text = text(&out);
    assert!(out.status.success(), "{replay_text}");
    assert!(
        replay_text.contains(&format!(
            "food-delivery — bedridden-alone.yaml, {steps} steps"
        )),
        "{replay_text}"
    );
    let world_line = replay_text
        .lines()
        .find(|l| l.trim_start().starts_with("/adaptask/world"))
        .unwrap_or_else(|| panic!("a world channel: {replay_text}"));
    assert!(
        world_line.contains(&format!(" {} messages", steps + 1)),
        "{world_line}"
    );
    assert!(
        replay_text.contains("deliver_meal → bed_table_service (by "),
        "{replay_text}"
    );
    let svg = std::fs::read_to_string(&redrawn).expect("the picture");
    assert!(svg.starts_with("<svg "), "an SVG");
    for robot in ["turtlebot1", "turtlebot2", "turtlebot3", "turtlebot4"] {
        assert!(svg.contains(&format!(">{robot} (")), "{robot} is drawn");
    }
    assert_eq!(
        svg,
        std::fs::read_to_string(&own).expect("the run's picture"),
        "the replay draws the run's own picture"
    );
}

#[test]
fn replay_names_a_file_that_is_not_a_recording() {
    let dir = tempfile::tempdir().expect("temp dir");
    let jsonl = dir.path().join("run.jsonl");
    std::fs::write(&jsonl, "{\"type\":\"header\"}\n").expect("writes");
    let out = adaptask(dir.path())
        .arg("replay")
        .arg(&jsonl)
        .output()
        .expect("adaptask replay");
    let text = text(&out);
    assert!(!out.status.success(), "{text}");
    assert!(
        text.contains(&format!(
            "error: {}: not a readable MCAP file",
            jsonl.display()
        )),
        "{text}"
    );
    assert!(!text.contains("panicked"), "{text}");
}

#[test]
fn only_the_embedded_run_writes_mcap() {
    let dir = tempfile::tempdir().expect("temp dir");
    for mode in ["--processes", "--zenoh"] {
        let trace = dir.path().join("run.mcap");
        let out = adaptask(dir.path())
            .arg("run")
            .arg(mission())
            .arg(mode)
            .arg("--trace")
            .arg(&trace)
            .output()
            .expect("adaptask run");
        let text = text(&out);
        assert!(!out.status.success(), "{mode}: {text}");
        assert!(
            text.contains("only the embedded run writes MCAP recordings"),
            "{mode}: {text}"
        );
        assert!(!trace.exists(), "{mode}: no file named .mcap");
    }
    // The simulator service of a distributed run writes JSON lines only.
    let trace = dir.path().join("sim.mcap");
    let out = adaptask(dir.path())
        .arg("simulator")
        .arg(mission())
        .arg("--scenario")
        .arg(mission().join("scenarios/bedridden-alone.yaml"))
        .args(["--connect", "tcp/127.0.0.1:1"])
        .arg("--trace")
        .arg(&trace)
        .output()
        .expect("adaptask simulator");
    let text = text(&out);
    assert!(!out.status.success(), "{text}");
    assert!(
        text.contains("the simulator writes a JSON-lines trace"),
        "{text}"
    );
    assert!(!trace.exists(), "no file named .mcap");
}
