//! `adaptask run`, `deploy` and `status` as processes, as a user runs them:
//! every food-delivery scenario over iceoryx2 with the simulator and each
//! robot as an OS process; people on a schedule who wait for the robots'
//! plans; a robot process killed with SIGKILL; a deploy
//! from a second command into a running mission.
//!
//! Every wait is bounded by a watchdog; no test asserts how long anything
//! took. Each test has its own run directory (`XDG_RUNTIME_DIR`), so the
//! control sockets of parallel tests never meet.

use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};

mod common;
use common::running::{Running, adaptask};
use common::{repo, text};

fn mission() -> PathBuf {
    repo().join("missions/food-delivery")
}

fn scenario(name: &str) -> PathBuf {
    mission().join("scenarios").join(name)
}

#[test]
fn every_scenario_completes_with_its_alternative_over_iceoryx2_processes() {
    let dir = tempfile::tempdir().expect("temp dir");
    for (file, expected) in [
        ("self-sufficient.yaml", "tray_handover"),
        ("needs-help-alone.yaml", "assistant_places_meal"),
        ("bedridden-alone.yaml", "bed_table_service"),
        ("needs-help-with-visitor.yaml", "tray_handover"),
        ("bedridden-with-nurse.yaml", "tray_handover"),
    ] {
        let out = adaptask(dir.path())
            .arg("run")
            .arg(mission())
            .arg("--processes")
            .arg("--scenario")
            .arg(scenario(file))
            .output()
            .expect("adaptask run");
        let text = text(&out);
        assert!(out.status.success(), "{file}: {text}");
        assert!(
            text.contains("mission completed")
                && text.contains(&format!("deliver_meal → {expected}")),
            "{file}: {text}"
        );
        assert!(
            text.contains("(simulator and robots as processes, over iceoryx2)"),
            "{file} ran as processes: {text}"
        );
    }
}

/// People on a schedule (the visitor walks off 10 s in) must not run ahead
/// of the robots: the simulator's clock starts once the coalition holds its
/// plans, as in the embedded run.
#[test]
fn scheduled_people_wait_for_the_robots_over_iceoryx2_processes() {
    let dir = tempfile::tempdir().expect("temp dir");
    let folder = repo().join("missions/welcoming-visitors");
    for (file, expected) in [
        ("accompany-person.yaml", "assist_person → accompany_person"),
        (
            "escort-robot-accompanies.yaml",
            "assist_person → escort_robot_accompanies",
        ),
    ] {
        let out = adaptask(dir.path())
            .arg("run")
            .arg(&folder)
            .arg("--processes")
            .arg("--scenario")
            .arg(folder.join("scenarios").join(file))
            .output()
            .expect("adaptask run");
        let text = text(&out);
        assert!(out.status.success(), "{file}: {text}");
        assert!(
            text.contains("mission completed") && text.contains(expected),
            "{file}: {text}"
        );
    }
}

#[test]
fn a_killed_robot_process_fails_the_mission_by_heartbeat_timeout() {
    let dir = tempfile::tempdir().expect("temp dir");
    let mut command = adaptask(dir.path());
    command
        .arg("run")
        .arg(mission())
        .arg("--processes")
        // The default 5 wall seconds: a shorter timeout can name a robot
        // that a loaded machine (CI on 2 cores) merely starved.
        .args(["--speed", "10", "--heartbeat-timeout-s", "5"])
        .arg("--scenario")
        .arg(scenario("needs-help-alone.yaml"));
    let mut run = Running::start(command);
    let started = run.wait_for("the assistant robot's process", |l| {
        l.contains("started the robot turtlebot2 process")
    });
    let pid: u32 = started
        .split("pid=")
        .nth(1)
        .and_then(|p| p.split_whitespace().next())
        .and_then(|p| p.parse().ok())
        .unwrap_or_else(|| panic!("no pid in `{started}`"));
    run.wait_for("the assistant robot being ready", |l| {
        l.contains("turtlebot2: holds plan revision")
    });
    // Its first report of the wait reaches the coordinator a heartbeat
    // later: ask the control endpoint until it has (a watchdog of tries).
    let waits = "waits in deliver_meal for turtlebot1's choice of an alternative";
    let reported = (0..400).any(|_| {
        let status = status_json(dir.path(), &[]);
        let known = status["robots"].as_array().is_some_and(|robots| {
            robots.iter().any(|r| {
                r["robot"] == "turtlebot2"
                    && r["activity"].as_str().is_some_and(|a| a.contains(waits))
            })
        });
        if !known {
            std::thread::sleep(std::time::Duration::from_millis(25));
        }
        known
    });
    assert!(reported, "turtlebot2 never reported its wait");
    let killed = Command::new("kill")
        .args(["-9", &pid.to_string()])
        .status()
        .expect("kill runs");
    assert!(killed.success());
    let (ok, text) = run.finish();
    assert!(!ok, "the mission must fail: {text}");
    assert!(
        text.contains("mission failed: robot `turtlebot2` lost"),
        "the reason names the lost robot: {text}"
    );
    // ... and every coalition robot's state, the lost one's as last reported.
    let reason = text
        .lines()
        .find(|l| l.starts_with("mission failed: robot `turtlebot2` lost"))
        .unwrap_or_default();
    assert!(
        reason.contains(": turtlebot1 ")
            && reason.contains("; turtlebot2 (lost, last report at ")
            && reason
                .contains("waits in deliver_meal for turtlebot1's choice of an alternative since "),
        "the reason names every coalition robot's state: {reason}"
    );
    // The run cleaned up after the killed process: no dead node is left.
    let stale = adaptask_protocol::IceoryxBus::cleanup_stale().expect("cleanup");
    assert_eq!(stale.cleaned, 0, "stale shared memory was left behind");
}

/// `adaptask status --json` (with `extra` arguments) of the run in `runtime_dir`.
fn status_json(runtime_dir: &Path, extra: &[&str]) -> serde_json::Value {
    let out = adaptask(runtime_dir)
        .args(["status", "--json"])
        .args(extra)
        .output()
        .expect("adaptask status");
    serde_json::from_slice(&out.stdout)
        .unwrap_or_else(|e| panic!("status --json: {e}: {}", text(&out)))
}

/// The names in a status's `plugins`.
fn plugin_names(status: &serde_json::Value) -> Vec<String> {
    status["plugins"]
        .as_array()
        .map(|plugins| {
            plugins
                .iter()
                .filter_map(|p| p["name"].as_str().map(str::to_string))
                .collect()
        })
        .unwrap_or_default()
}

/// `--explain` names every coalition robot's activity every
/// `--explain-every` simulated seconds, embedded and across processes.
#[test]
fn explain_names_every_robots_activity_periodically() {
    let dir = tempfile::tempdir().expect("temp dir");
    for processes in [false, true] {
        let mut command = adaptask(dir.path());
        command
            .arg("run")
            .arg(mission())
            .args(["--explain", "--explain-every", "20"])
            .arg("--scenario")
            .arg(scenario("self-sufficient.yaml"));
        if processes {
            command.arg("--processes");
        }
        let out = command.output().expect("adaptask run");
        let text = text(&out);
        assert!(out.status.success(), "{text}");
        let explained: Vec<&str> = text.lines().filter(|l| l.contains(" explain: ")).collect();
        for robot in ["turtlebot1", "turtlebot2"] {
            assert!(
                explained
                    .iter()
                    .any(|l| l.contains(&format!(" explain: {robot} "))),
                "processes {processes}: {robot} is explained: {text}"
            );
        }
        assert!(
            explained
                .iter()
                .any(|l| l
                    .contains("explain: turtlebot1 runs navigate_to_kitchen (navigate) since ")),
            "processes {processes}: {text}"
        );
    }
    let out = adaptask(dir.path())
        .arg("run")
        .arg(mission())
        .args(["--explain", "--explain-every", "0"])
        .output()
        .expect("adaptask run");
    assert!(!out.status.success());
    assert!(
        text(&out).contains("`0` is not a positive number of seconds"),
        "{}",
        text(&out)
    );
}

#[test]
fn a_deploy_from_another_command_is_selected_in_the_running_mission() {
    let dir = tempfile::tempdir().expect("temp dir");
    let mut command = adaptask(dir.path());
    command
        .arg("run")
        .arg(mission())
        .args(["--without", "bed_table_service", "--speed", "20"])
        .arg("--scenario")
        .arg(scenario("bedridden-alone.yaml"));
    let mut run = Running::start(command);
    run.wait_for("the control endpoint", |l| {
        l.starts_with("control endpoint:")
    });
    run.wait_for("the coalition", |l| l.contains("coalition formed"));
    // The plugins the mission uses, not the whole catalog (unless --all).
    let used = plugin_names(&status_json(dir.path(), &[]));
    assert!(used.contains(&"skill-navigate".to_string()), "{used:?}");
    assert!(
        !used.contains(&"skill-unfold-bed-table".to_string())
            && !used.contains(&"trigger-bedridden-alone".to_string()),
        "started without bed_table_service: {used:?}"
    );
    let all = plugin_names(&status_json(dir.path(), &["--all"]));
    assert!(
        all.len() > used.len() && all.contains(&"skill-unfold-bed-table".to_string()),
        "--all lists the catalog: {all:?}"
    );
    let out = adaptask(dir.path())
        .arg("status")
        .output()
        .expect("adaptask status");
    let shown = text(&out);
    assert!(
        shown.contains(&format!(
            "({} more in the catalog, which the mission does not use: adaptask status --all)",
            all.len() - used.len()
        )),
        "{shown}"
    );
    // `adaptask status --all | head -0`: the reader is gone before the
    // first line; the command ends quietly and with success.
    let (reader, writer) = std::io::pipe().expect("pipe");
    drop(reader);
    let out = adaptask(dir.path())
        .args(["status", "--all"])
        .stdout(writer)
        .stderr(Stdio::piped())
        .output()
        .expect("adaptask status");
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(
        out.status.success() && stderr.is_empty(),
        "status into a closed pipe: {:?}: {stderr}",
        out.status
    );
    let out = adaptask(dir.path())
        .arg("deploy")
        .arg(mission().join("alternatives/bed_table_service.yaml"))
        .output()
        .expect("adaptask deploy");
    let deployed = text(&out);
    assert!(out.status.success(), "deploy: {deployed}");
    assert!(deployed.contains("bed_table_service"), "deploy: {deployed}");
    let out = adaptask(dir.path())
        .args(["status", "--json"])
        .output()
        .expect("adaptask status");
    let status: serde_json::Value = serde_json::from_slice(&out.stdout)
        .unwrap_or_else(|e| panic!("status --json: {e}: {}", text(&out)));
    let alternatives = &status["adaptable"][0]["alternatives"];
    assert_eq!(alternatives[0], "bed_table_service", "{status}");
    // The deployed alternative's plugins are used now.
    let used = plugin_names(&status);
    assert!(
        used.contains(&"skill-unfold-bed-table".to_string())
            && used.contains(&"trigger-bedridden-alone".to_string()),
        "{used:?}"
    );
    let (ok, text) = run.finish();
    assert!(ok, "{text}");
    assert!(text.contains("deliver_meal → bed_table_service"), "{text}");
}
