//! A robot process killed mid-mission under food-delivery's
//! `on_robot_loss` policy, as the README shows it: the spare assistant
//! robot of `spare-robot-bedridden-alone` takes over and the mission completes
//! with the same choice. Every wait is bounded by a watchdog.

use std::path::{Path, PathBuf};
use std::process::Command;

mod common;
use common::repo;
use common::running::{Running, adaptask};

fn mission() -> PathBuf {
    repo().join("missions/food-delivery")
}

/// `adaptask status --json` of the run in `runtime_dir`.
fn status_json(runtime_dir: &Path) -> serde_json::Value {
    let out = adaptask(runtime_dir)
        .args(["status", "--json"])
        .output()
        .expect("adaptask status");
    serde_json::from_slice(&out.stdout).unwrap_or(serde_json::Value::Null)
}

/// The pid in a driver's line `… started the robot <id> process … pid=N`.
fn pid_in(line: &str) -> u32 {
    line.split("pid=")
        .nth(1)
        .and_then(|p| p.split_whitespace().next())
        .and_then(|p| p.parse().ok())
        .unwrap_or_else(|| panic!("no pid in `{line}`"))
}

#[test]
fn the_spare_takes_over_from_a_killed_assistant_process_and_the_mission_completes() {
    let dir = tempfile::tempdir().expect("temp dir");
    let mut command = adaptask(dir.path());
    command
        .arg("run")
        .arg(mission())
        .arg("--processes")
        .args(["--speed", "4"])
        .arg("--scenario")
        .arg(mission().join("scenarios/spare-robot-bedridden-alone.yaml"));
    let mut run = Running::start(command);
    let started = run.wait_for("the assistant robot's process", |l| {
        l.contains("started the robot turtlebot2 process")
    });
    let pid = pid_in(&started);
    // It drives to the room in its part of bed_table_service: ask the
    // control endpoint until its report says so (a watchdog of tries).
    let driving = (0..4000).any(|_| {
        let status = status_json(dir.path());
        let known = status["robots"].as_array().is_some_and(|robots| {
            robots.iter().any(|r| {
                r["robot"] == "turtlebot2"
                    && r["current"]
                        .as_str()
                        .is_some_and(|c| c.contains("task navigate_to_room (running)"))
            })
        });
        if !known {
            std::thread::sleep(std::time::Duration::from_millis(25));
        }
        known
    });
    assert!(driving, "turtlebot2 never reported driving to the room");
    let killed = Command::new("kill")
        .args(["-9", &pid.to_string()])
        .status()
        .expect("kill runs");
    assert!(killed.success());
    let (ok, text) = run.finish();
    assert!(ok, "the mission completes: {text}");
    assert!(
        text.contains("turtlebot2: lost: no heartbeat for")
            && text.contains("takes role `assistant_robot` of `turtlebot2`"),
        "the spare takes the lost robot's role: {text}"
    );
    assert!(
        text.contains("mission completed") && text.contains("deliver_meal → bed_table_service"),
        "the same choice: {text}"
    );
    let stale = adaptask_protocol::IceoryxBus::cleanup_stale().expect("cleanup");
    assert_eq!(stale.cleaned, 0, "stale shared memory was left behind");
}
