//! `adaptask run --zenoh` as a user runs it: the coordinator on a Zenoh
//! router on loopback, the simulator and each robot as the services
//! `adaptask simulator` / `adaptask robot` (processes of their own, no lock
//! step): scenarios complete with their alternatives, a hot deploy is
//! selected, a killed and a frozen robot are seen as gone by their
//! liveliness, a second process claiming an admitted robot's id is refused,
//! and any Zenoh client (Python's `eclipse-zenoh` from PyPI) follows the
//! mission's status.
//!
//! Every wait is bounded by a watchdog; no test asserts how long anything took.

use std::path::{Path, PathBuf};
use std::process::Command;

mod common;
use common::running::{Running, adaptask};
use common::{repo, text};

fn mission() -> PathBuf {
    repo().join("missions/food-delivery")
}

/// `adaptask run --zenoh` of `scenario` at `speed` with `extra` arguments.
fn zenoh_run(dir: &Path, scenario: &str, speed: &str, extra: &[&str]) -> Command {
    let mut command = adaptask(dir);
    command
        .arg("run")
        .arg(mission())
        .args(["--zenoh", "--speed", speed, "--scenario", scenario])
        .args(extra);
    command
}

/// The pid in a `started the … process pid=N` line.
fn pid_of(line: &str) -> u32 {
    line.split("pid=")
        .nth(1)
        .and_then(|p| p.split_whitespace().next())
        .and_then(|p| p.parse().ok())
        .unwrap_or_else(|| panic!("no pid in `{line}`"))
}

fn signal(pid: u32, signal: &str) {
    let sent = Command::new("kill")
        .args([signal, &pid.to_string()])
        .status()
        .expect("kill runs");
    assert!(sent.success(), "kill {signal} {pid}");
}

#[test]
fn scenarios_complete_with_their_alternatives_over_zenoh_services() {
    let dir = tempfile::tempdir().expect("temp dir");
    for (scenario, expected) in [
        ("bedridden-alone", "bed_table_service"),
        ("self-sufficient", "tray_handover"),
        ("needs-help-alone", "assistant_places_meal"),
    ] {
        let out = zenoh_run(dir.path(), scenario, "20", &[])
            .output()
            .expect("adaptask run");
        let text = text(&out);
        assert!(out.status.success(), "{scenario}: {text}");
        assert!(
            text.contains("mission completed")
                && text.contains(&format!("deliver_meal → {expected}")),
            "{scenario}: {text}"
        );
        assert!(
            text.contains("(coordinator, simulator and robots as services, over Zenoh)")
                && text.contains("coordinator endpoint: tcp/127.0.0.1:"),
            "{scenario}: {text}"
        );
        // Every service ended with the mission: each robot said so.
        for robot in ["turtlebot1", "turtlebot2", "turtlebot3", "turtlebot4"] {
            assert!(
                text.contains(&format!("robot {robot} leaves mission food-delivery")),
                "{scenario}: {robot} left: {text}"
            );
        }
    }
}

#[test]
fn a_hot_deploy_is_selected_over_zenoh() {
    let dir = tempfile::tempdir().expect("temp dir");
    let command = zenoh_run(
        dir.path(),
        "bedridden-alone",
        "10",
        &["--without", "bed_table_service"],
    );
    let mut run = Running::start(command);
    run.wait_for("the coalition", |l| l.contains("coalition formed"));
    let out = adaptask(dir.path())
        .arg("deploy")
        .arg(mission().join("alternatives/bed_table_service.yaml"))
        .output()
        .expect("adaptask deploy");
    assert!(out.status.success(), "deploy: {}", text(&out));
    let (ok, text) = run.finish();
    assert!(ok, "{text}");
    assert!(
        text.contains("deliver_meal → bed_table_service"),
        "the deployed alternative is chosen: {text}"
    );
}

/// Starts a run, waits until turtlebot2 holds its plans, and returns the
/// run and turtlebot2's pid.
fn run_until_the_assistant_holds_its_plans(dir: &Path) -> (Running, u32) {
    let mut run = Running::start(zenoh_run(dir, "needs-help-alone", "5", &[]));
    let started = run.wait_for("the assistant robot's process", |l| {
        l.contains("started the robot turtlebot2 process")
    });
    run.wait_for("the assistant robot being ready", |l| {
        l.contains("turtlebot2: holds plan revision")
    });
    (run, pid_of(&started))
}

#[test]
fn a_killed_robot_is_seen_gone_by_its_liveliness() {
    let dir = tempfile::tempdir().expect("temp dir");
    let (run, pid) = run_until_the_assistant_holds_its_plans(dir.path());
    signal(pid, "-KILL");
    let (ok, text) = run.finish();
    assert!(!ok, "the mission must fail: {text}");
    let reason = text
        .lines()
        .find(|l| l.starts_with("mission failed:"))
        .unwrap_or_default();
    assert!(
        reason.contains(
            "robot `turtlebot2` lost: its Zenoh session ended (liveliness token withdrawn)"
        ) && reason.contains("; turtlebot2 (lost, last report at "),
        "the reason names the robot and how it was seen gone: {text}"
    );
}

#[test]
fn a_frozen_robot_is_lost_when_its_lease_ends() {
    let dir = tempfile::tempdir().expect("temp dir");
    let (run, pid) = run_until_the_assistant_holds_its_plans(dir.path());
    signal(pid, "-STOP");
    let (ok, text) = run.finish();
    // The run killed its children at the end; a stopped one needs SIGCONT
    // only to die, which SIGKILL does not: nothing is left behind.
    assert!(!ok, "the mission must fail: {text}");
    assert!(
        text.contains("mission failed: robot `turtlebot2` lost: its Zenoh session ended"),
        "a frozen robot's link lease ends, not only its heartbeats: {text}"
    );
}

#[test]
fn a_second_process_with_an_admitted_robots_id_is_refused() {
    let dir = tempfile::tempdir().expect("temp dir");
    let mut run = Running::start(zenoh_run(dir.path(), "self-sufficient", "10", &[]));
    let line = run.wait_for("the endpoint", |l| l.starts_with("coordinator endpoint: "));
    let endpoint = line
        .trim_start_matches("coordinator endpoint: ")
        .to_string();
    run.wait_for("turtlebot1 holding its plans", |l| {
        l.contains("turtlebot1: holds plan revision")
    });
    let out = adaptask(dir.path())
        .args(["robot", "--id", "turtlebot1", "--skills", "navigate"])
        .args(["--connect", &endpoint, "--connect-timeout-s", "20"])
        .output()
        .expect("adaptask robot");
    let refused = text(&out);
    assert!(!out.status.success(), "{refused}");
    assert!(
        refused.contains("another robot with this id is already in mission `food-delivery`"),
        "{refused}"
    );
    // The run goes on unharmed.
    let (ok, text) = run.finish();
    assert!(ok && text.contains("mission completed"), "{text}");
}

/// A Python with `eclipse-zenoh` from PyPI: `ADAPTASK_ZENOH_PYTHON`, else a
/// virtual environment made once under the target directory.
fn python_with_zenoh() -> Result<PathBuf, String> {
    if let Some(python) = std::env::var_os("ADAPTASK_ZENOH_PYTHON") {
        return Ok(PathBuf::from(python));
    }
    let venv = repo().join("target/test-eclipse-zenoh");
    let python = venv.join("bin/python");
    let probe = |python: &Path| {
        Command::new(python)
            .args(["-c", "import zenoh"])
            .status()
            .is_ok_and(|s| s.success())
    };
    if probe(&python) {
        return Ok(python);
    }
    let made = Command::new("python3")
        .args(["-m", "venv"])
        .arg(&venv)
        .status()
        .map_err(|e| format!("python3 -m venv: {e}"))?;
    if !made.success() {
        return Err("python3 -m venv failed".into());
    }
    let pip = Command::new(venv.join("bin/pip"))
        .args(["install", "--quiet", "--disable-pip-version-check"])
        .arg("eclipse-zenoh==1.10.2")
        .output()
        .map_err(|e| format!("pip: {e}"))?;
    if !pip.status.success() || !probe(&python) {
        return Err(format!("pip install eclipse-zenoh==1.10.2: {}", text(&pip)));
    }
    Ok(python)
}

/// The Python client prints every status it receives, until one says the
/// mission ended.
const FOLLOW_STATUS: &str = r#"
import json, sys, time, zenoh
config = zenoh.Config()
config.insert_json5("mode", '"client"')
config.insert_json5("connect/endpoints", json.dumps([sys.argv[1]]))
config.insert_json5("scouting/multicast/enabled", "false")
with zenoh.open(config) as session:
    subscriber = session.declare_subscriber("adaptask/food-delivery/status")
    deadline = time.time() + 240
    while time.time() < deadline:
        sample = subscriber.try_recv()
        if sample is None:
            time.sleep(0.01)
            continue
        status = json.loads(sample.payload.to_string())
        print(status["state"], json.dumps(status.get("coalition", {}), sort_keys=True), flush=True)
        if status["state"] in ("completed", "failed"):
            break
"#;

#[test]
fn any_zenoh_client_follows_the_status_python_eclipse_zenoh() {
    let python = match python_with_zenoh() {
        Ok(python) => python,
        Err(reason) => {
            eprintln!("skipped: no Python with eclipse-zenoh: {reason}");
            return;
        }
    };
    let dir = tempfile::tempdir().expect("temp dir");
    let mut run = Running::start(zenoh_run(dir.path(), "self-sufficient", "10", &[]));
    let line = run.wait_for("the endpoint", |l| l.starts_with("coordinator endpoint: "));
    let endpoint = line
        .trim_start_matches("coordinator endpoint: ")
        .to_string();
    let mut follow = Command::new(&python);
    follow.args(["-c", FOLLOW_STATUS, &endpoint]);
    let follower = Running::start(follow);
    let (ok, text) = run.finish();
    assert!(ok, "{text}");
    let (followed, seen) = follower.finish();
    assert!(followed, "the Python client: {seen}");
    let states: Vec<&str> = seen
        .lines()
        .filter_map(|l| l.split_whitespace().next())
        .collect();
    assert!(
        states.contains(&"running") && states.last() == Some(&"completed"),
        "the client saw the mission run and complete: {seen}"
    );
    assert!(
        seen.contains(r#"{"assistant_robot": "turtlebot2", "carrier": "turtlebot1"}"#),
        "the client saw the coalition: {seen}"
    );
}

#[test]
fn an_operator_reads_the_status_over_zenoh_but_cannot_deploy_without_a_certificate() {
    let dir = tempfile::tempdir().expect("temp dir");
    let command = zenoh_run(
        dir.path(),
        "bedridden-alone",
        "10",
        &["--without", "bed_table_service"],
    );
    let mut run = Running::start(command);
    let line = run.wait_for("the endpoint", |l| l.starts_with("coordinator endpoint: "));
    let endpoint = line
        .trim_start_matches("coordinator endpoint: ")
        .to_string();
    run.wait_for("the coalition", |l| l.contains("coalition formed"));
    // Another run directory: the local socket is out of reach, Zenoh is not.
    let elsewhere = tempfile::tempdir().expect("temp dir");
    let out = adaptask(elsewhere.path())
        .args(["status", "--json", "--connect", &endpoint])
        .output()
        .expect("adaptask status");
    assert!(out.status.success(), "status over Zenoh: {}", text(&out));
    let status: serde_json::Value =
        serde_json::from_slice(&out.stdout).expect("status --json is JSON");
    assert_eq!(status["mission"], "food-delivery");
    assert_eq!(status["coalition"]["carrier"], "turtlebot1");
    let out = adaptask(elsewhere.path())
        .arg("deploy")
        .arg(mission().join("alternatives/bed_table_service.yaml"))
        .args(["--connect", &endpoint])
        .output()
        .expect("adaptask deploy");
    let refused = text(&out);
    assert!(!out.status.success(), "{refused}");
    assert!(
        refused.contains("deploy and retract over Zenoh need an operator certificate"),
        "{refused}"
    );
    let out = adaptask(elsewhere.path())
        .args(["retract", "tray_handover", "--connect", &endpoint])
        .output()
        .expect("adaptask retract");
    assert!(!out.status.success(), "{}", text(&out));
    // Nothing changed: without bed_table_service the bedridden patient is
    // served by the default alternative.
    let (ok, text) = run.finish();
    assert!(ok, "{text}");
    assert!(!text.contains("deliver_meal → bed_table_service"), "{text}");
}

/// The skills, battery and state flags of a food-delivery robot, as its robots.yaml lists them.
fn robot_flags(id: &str) -> Vec<&'static str> {
    match id {
        "turtlebot1" => vec![
            "--skills",
            "navigate,wait_tray_loaded,wait_tray_empty,call_robot,read_clinical_record,perceive_humans",
            "--battery",
            "95",
        ],
        "turtlebot2" => vec![
            "--skills",
            "navigate,pick_from_tray,place_on_table,unfold_bed_table,read_clinical_record,perceive_humans",
            "--battery",
            "90",
        ],
        "turtlebot3" => vec![
            "--skills",
            "navigate,wait_tray_loaded,wait_tray_empty,call_robot,read_clinical_record,perceive_humans",
            "--battery",
            "12",
        ],
        _ => vec![
            "--skills",
            "navigate,pick_from_tray,place_on_table",
            "--battery",
            "100",
            "--state",
            "charging",
        ],
    }
}

/// The services of docs/runtime.md started by hand, one command each, over
/// QUIC with the mission's certificates: a robot without a certificate and
/// one with a certificate of another CA do not get in, the operator's
/// deploy over Zenoh is selected, the mission completes.
#[test]
fn services_with_certificates_admit_only_the_mission_and_an_operators_deploy_is_selected() {
    let dir = tempfile::tempdir().expect("temp dir");
    let certs = dir.path().join("certs");
    let stranger = dir.path().join("stranger");
    let ok = |out: std::process::Output| {
        assert!(out.status.success(), "{}", text(&out));
    };
    ok(adaptask(dir.path())
        .args(["certs", "init"])
        .arg(&certs)
        .output()
        .expect("certs init"));
    for name in [
        "coordinator",
        "simulator",
        "turtlebot1",
        "turtlebot2",
        "turtlebot3",
        "turtlebot4",
    ] {
        ok(adaptask(dir.path())
            .args(["certs", "issue"])
            .arg(&certs)
            .args(["--name", name])
            .output()
            .expect("certs issue"));
    }
    ok(adaptask(dir.path())
        .args(["certs", "issue"])
        .arg(&certs)
        .args(["--name", "alice", "--operator"])
        .output()
        .expect("certs issue"));
    ok(adaptask(dir.path())
        .args(["certs", "init"])
        .arg(&stranger)
        .output()
        .expect("certs init"));
    ok(adaptask(dir.path())
        .args(["certs", "issue"])
        .arg(&stranger)
        .args(["--name", "turtlebot1"])
        .output()
        .expect("certs issue"));
    let port = std::net::TcpListener::bind("127.0.0.1:0")
        .and_then(|l| l.local_addr())
        .expect("a free port")
        .port();
    let endpoint = format!("quic/127.0.0.1:{port}");
    let mut coordinator = adaptask(dir.path());
    coordinator
        .arg("coordinator")
        .arg(mission())
        .args(["--listen", &endpoint, "--certs"])
        .arg(&certs)
        .args(["--operator", "alice", "--scenario", "bedridden-alone"])
        .args(["--without", "bed_table_service"]);
    let mut run = Running::start(coordinator);
    run.wait_for("the router", |l| l.contains("listening on"));
    let mut simulator = adaptask(dir.path());
    simulator
        .arg("simulator")
        .arg(mission())
        .args(["--scenario", "bedridden-alone", "--speed", "10"])
        .args(["--connect", &endpoint, "--certs"])
        .arg(&certs);
    let mut services = vec![Running::start(simulator)];
    for id in ["turtlebot1", "turtlebot2", "turtlebot3", "turtlebot4"] {
        let mut robot = adaptask(dir.path());
        robot
            .args(["robot", "--id", id])
            .args(robot_flags(id))
            .args(["--connect", &endpoint, "--certs"])
            .arg(&certs);
        services.push(Running::start(robot));
    }
    run.wait_for("the coalition", |l| l.contains("coalition formed"));
    // No certificate: refused before it connects.
    let out = adaptask(dir.path())
        .args(["robot", "--id", "turtlebot1", "--skills", "navigate"])
        .args(["--connect", &endpoint, "--connect-timeout-s", "5"])
        .output()
        .expect("adaptask robot");
    assert!(!out.status.success(), "{}", text(&out));
    assert!(text(&out).contains("needs --certs DIR"), "{}", text(&out));
    // Another CA's certificate: the router's handshake refuses it.
    let out = adaptask(dir.path())
        .args(["robot", "--id", "turtlebot1", "--skills", "navigate"])
        .args([
            "--connect",
            &endpoint,
            "--connect-timeout-s",
            "5",
            "--certs",
        ])
        .arg(&stranger)
        .output()
        .expect("adaptask robot");
    assert!(!out.status.success(), "{}", text(&out));
    // The operator deploys from elsewhere (another run directory: not the local socket).
    let elsewhere = tempfile::tempdir().expect("temp dir");
    let out = adaptask(elsewhere.path())
        .arg("deploy")
        .arg(mission().join("alternatives/bed_table_service.yaml"))
        .args(["--connect", &endpoint, "--name", "alice", "--certs"])
        .arg(&certs)
        .output()
        .expect("adaptask deploy");
    let deployed = text(&out);
    assert!(
        out.status.success() && deployed.contains("bed_table_service"),
        "deploy ({:?}): {deployed}",
        out.status
    );
    let (ok, text) = run.finish();
    assert!(ok, "{text}");
    assert!(
        text.contains("mission completed") && text.contains("deliver_meal → bed_table_service"),
        "the operator's alternative is chosen: {text}"
    );
    for service in services {
        let (ok, seen) = service.finish();
        assert!(ok, "a service failed: {seen}");
    }
}

/// `adaptask status --json` of the coordinator whose control socket is in
/// run directory `dir`.
fn status_json(dir: &Path) -> serde_json::Value {
    let out = adaptask(dir)
        .args(["status", "--json"])
        .output()
        .expect("adaptask status");
    assert!(out.status.success(), "status: {}", text(&out));
    serde_json::from_slice(&out.stdout).expect("status --json is JSON")
}

/// The coordinator as a service of its own (`adaptask coordinator`, plain
/// TCP on loopback) journaling into `state`, resuming from it if asked.
fn coordinator_service(dir: &Path, endpoint: &str, state: &Path, resume: bool) -> Running {
    let mut coordinator = adaptask(dir);
    coordinator
        .arg("coordinator")
        .arg(mission())
        .args(["--listen", endpoint, "--insecure"])
        .args([
            "--scenario",
            "bedridden-alone",
            "--without",
            "bed_table_service",
        ])
        .arg("--state")
        .arg(state);
    if resume {
        coordinator.arg("--resume");
    }
    Running::start(coordinator)
}

/// SIGKILLs the coordinator service mid-mission, after an operator's
/// deploy was answered and while the carrier drives; a new one resumes
/// from the journal on the same endpoint. The simulator and the robots,
/// processes of their own, go on meanwhile and rejoin it: the mission
/// completes with the deployed alternative, nothing assigned again, and
/// `status` shows the same deploys and coalition as before the kill.
///
/// The kill comes as the carrier starts to drive, so its navigation command
/// dies with the router: the robot sends an unanswered command again and
/// the simulator applies it once (this was why the test used to fail).
#[test]
fn a_killed_coordinator_resumes_from_its_journal_and_its_robots_rejoin() {
    let dir = tempfile::tempdir().expect("temp dir");
    let state = dir.path().join("state");
    let port = std::net::TcpListener::bind("127.0.0.1:0")
        .and_then(|l| l.local_addr())
        .expect("a free port")
        .port();
    let endpoint = format!("tcp/127.0.0.1:{port}");
    let mut first = coordinator_service(dir.path(), &endpoint, &state, false);
    first.wait_for("the router", |l| l.contains("listening on"));
    let mut simulator = adaptask(dir.path());
    simulator
        .arg("simulator")
        .arg(mission())
        .args(["--scenario", "bedridden-alone", "--speed", "5"])
        .args(["--connect", &endpoint, "--insecure"]);
    let simulator = Running::start(simulator);
    let mut robots = Vec::new();
    for id in ["turtlebot1", "turtlebot2", "turtlebot3", "turtlebot4"] {
        let mut robot = adaptask(dir.path());
        robot
            .args(["robot", "--id", id])
            .args(robot_flags(id))
            .args(["--connect", &endpoint, "--insecure"]);
        robots.push(Running::start(robot));
    }
    first.wait_for("every robot ready", |l| {
        l.contains("turtlebot1: holds plan revision")
    });
    let out = adaptask(dir.path())
        .arg("deploy")
        .arg(mission().join("alternatives/bed_table_service.yaml"))
        .output()
        .expect("adaptask deploy");
    assert!(out.status.success(), "deploy: {}", text(&out));
    let before = status_json(dir.path());
    // The carrier drives to the room: kill the coordinator (SIGKILL).
    robots[0].wait_for("the carrier driving to the room", |l| {
        l.contains("starts task=navigate_to_room")
    });
    first.child.kill().expect("SIGKILL");
    let _ = first.finish();
    let mut resumed = coordinator_service(dir.path(), &endpoint, &state, true);
    let ended = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
        let line = resumed.wait_for("the robots rejoining", |l| l.contains("reconciled: "));
        // Still running: the same deploys and coalition as before the kill.
        let after = status_json(dir.path());
        for field in ["coalition", "adaptable", "plugins"] {
            let pick = |status: &serde_json::Value| {
                let mut value = status[field].clone();
                // What was decided since is not what is compared.
                for task in value.as_array_mut().into_iter().flatten() {
                    for volatile in ["decided", "choice", "answers"] {
                        task.as_object_mut().map(|t| t.remove(volatile));
                    }
                }
                value
            };
            assert_eq!(
                pick(&after),
                pick(&before),
                "`{field}` of `status --json` after the resume"
            );
        }
        resumed.wait_for("the outcome", |l| l.starts_with("mission "));
        line
    }));
    if ended.is_err() {
        let others: Vec<String> = std::iter::once(simulator)
            .chain(robots)
            .map(Running::kill_and_output)
            .collect();
        panic!("no outcome; the others:\n{}", others.join("\n=====\n"));
    }
    let (ok, log) = resumed.finish();
    assert!(ok, "the resumed coordinator's mission completes:\n{log}");
    let reconciled = ended.expect("checked above");
    assert!(
        reconciled.contains("turtlebot1") && reconciled.contains("turtlebot2"),
        "both coalition robots rejoined: {reconciled}"
    );
    for wanted in [
        "1 deploy and 0 retracts applied; the mission goes on with",
        "turtlebot1: rejoined as `carrier`",
        "turtlebot2: rejoined as `assistant_robot`",
        "deliver_meal → bed_table_service",
    ] {
        assert!(log.contains(wanted), "`{wanted}` in:\n{log}");
    }
    assert!(
        !log.contains("assigned: "),
        "nothing is assigned again:\n{log}"
    );
    let (ok, seen) = simulator.finish();
    assert!(
        ok && seen.contains("the coordinator left; the world goes on"),
        "the simulator rode out the restart:\n{seen}"
    );
    for robot in robots {
        let (ok, seen) = robot.finish();
        assert!(ok, "a robot failed:\n{seen}");
    }
}
