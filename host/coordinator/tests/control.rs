//! The control endpoint: a private socket, a deploy through `call()` to a
//! server on a tokio runtime, stale and live sockets, finding the run.

mod common;

use std::io::{BufRead, BufReader, Write};
use std::os::unix::fs::PermissionsExt;
use std::os::unix::net::{UnixListener, UnixStream};
use std::path::{Path, PathBuf};
use std::time::Duration;

use adaptask_coordinator::control::{call, find_socket_in};
use adaptask_coordinator::{
    ControlError, ControlReply, ControlRequest, ControlServer, DeployAction, MissionState,
};
use common::{Run, repo};

/// How long a test waits for the other side before it fails (a watchdog, never a sleep).
const WATCHDOG: Duration = Duration::from_secs(120);

fn runtime() -> tokio::runtime::Runtime {
    tokio::runtime::Builder::new_multi_thread()
        .worker_threads(1)
        .enable_all()
        .build()
        .expect("runtime")
}

fn mode(path: &Path) -> u32 {
    std::fs::metadata(path)
        .expect("metadata")
        .permissions()
        .mode()
        & 0o777
}

fn plugin_path(name: &str) -> PathBuf {
    adaptask_plugin_artifacts::by_name(name)
        .expect("component")
        .path()
        .to_path_buf()
}

#[test]
fn a_deploy_round_trips_through_the_private_socket() {
    let root = tempfile::tempdir().expect("tempdir");
    let dir = root.path().join("adaptask").join("food-delivery");
    let runtime = runtime();
    let _entered = runtime.enter();
    let (server, calls) = ControlServer::start(&dir).expect("started");
    assert_eq!(server.socket(), dir.join("control.sock"));
    assert_eq!(mode(server.socket()), 0o600);
    assert_eq!(mode(&dir), 0o700);

    let mut run = Run::formed(
        &["bed_table_service"],
        &["trigger-bedridden-alone", "skill-unfold-bed-table"],
    );
    run.assignments();
    let socket = server.socket().to_path_buf();
    let client = std::thread::spawn(move || {
        let deploy = call(
            &socket,
            &ControlRequest::Deploy {
                alternative: repo("missions/food-delivery/alternatives/bed_table_service.yaml"),
                plugins: vec![
                    plugin_path("trigger-bedridden-alone"),
                    plugin_path("skill-unfold-bed-table"),
                ],
            },
        );
        let status = call(&socket, &ControlRequest::Status);
        (deploy, status)
    });
    for _ in 0..2 {
        let (request, responder) = calls
            .next_timeout(WATCHDOG)
            .expect("a call within the watchdog");
        responder.reply(run.coordinator.answer(request));
    }
    let (deploy, status) = client.join().expect("client thread");
    match deploy.expect("deploy reply") {
        ControlReply::Changed(report) => {
            assert_eq!(report.action, DeployAction::Added);
            assert_eq!(report.alternative, "bed_table_service");
            assert!(
                report
                    .plugins
                    .iter()
                    .any(|p| p.name == "trigger-bedridden-alone" && p.new)
            );
        }
        other => panic!("{other:?}"),
    }
    match status.expect("status reply") {
        ControlReply::Status(status) => {
            assert_eq!(status.state, MissionState::Running);
            assert_eq!(status.adaptable[0].alternatives[0], "bed_table_service");
        }
        other => panic!("{other:?}"),
    }
    assert!(
        run.inboxes().contains_key("turtlebot1"),
        "the carrier got its update"
    );

    drop(server);
    assert!(!dir.join("control.sock").exists(), "socket removed");
    assert!(!dir.exists(), "run directory removed");
}

#[test]
fn refusals_and_bad_requests_come_back_as_errors() {
    let root = tempfile::tempdir().expect("tempdir");
    let dir = root.path().join("m");
    let runtime = runtime();
    let _entered = runtime.enter();
    let (server, calls) = ControlServer::start(&dir).expect("started");
    let socket = server.socket().to_path_buf();

    // Not JSON: the server answers without asking the driver.
    let mut raw = UnixStream::connect(&socket).expect("connect");
    raw.set_read_timeout(Some(WATCHDOG)).expect("watchdog");
    raw.write_all(b"deploy everything\n").expect("write");
    let mut line = String::new();
    BufReader::new(raw).read_line(&mut line).expect("reply");
    let reply: ControlReply = serde_json::from_str(&line).expect("a reply");
    assert!(
        matches!(&reply, ControlReply::Error { message } if message.starts_with("not a control request")),
        "{reply:?}"
    );

    // A relative path and a missing file are refused by the server.
    let relative = call(
        &socket,
        &ControlRequest::Deploy {
            alternative: PathBuf::from("alt.yaml"),
            plugins: vec![],
        },
    )
    .expect("reply");
    assert!(
        matches!(&relative, ControlReply::Error { message } if message.contains("absolute")),
        "{relative:?}"
    );
    let missing = call(
        &socket,
        &ControlRequest::Deploy {
            alternative: root.path().join("nope.yaml"),
            plugins: vec![],
        },
    )
    .expect("reply");
    assert!(
        matches!(&missing, ControlReply::Error { message } if message.contains("nope.yaml")),
        "{missing:?}"
    );

    // A refusal by the coordinator.
    let mut run = Run::formed(&[], &[]);
    let client = std::thread::spawn(move || {
        call(
            &socket,
            &ControlRequest::Retract {
                alternative: "no_such_alternative".into(),
            },
        )
    });
    let (request, responder) = calls.next_timeout(WATCHDOG).expect("a call");
    responder.reply(run.coordinator.answer(request));
    let reply = client.join().expect("client").expect("reply");
    assert!(
        matches!(&reply, ControlReply::Error { message } if message.contains("no_such_alternative")),
        "{reply:?}"
    );
}

#[test]
fn a_stale_socket_is_replaced_and_a_live_one_refused() {
    let root = tempfile::tempdir().expect("tempdir");
    let dir = root.path().join("food-delivery");
    std::fs::create_dir(&dir).expect("dir");
    // A socket left behind by a run that died: nobody listens.
    drop(UnixListener::bind(dir.join("control.sock")).expect("bind"));
    assert!(dir.join("control.sock").exists());

    let runtime = runtime();
    let _entered = runtime.enter();
    let (server, _calls) = ControlServer::start(&dir).expect("stale socket replaced");
    let error = ControlServer::start(&dir).expect_err("a live run holds it");
    assert!(
        matches!(error, ControlError::AlreadyRunning { .. }),
        "{error}"
    );
    assert_eq!(
        error.to_string(),
        format!(
            "a run of mission food-delivery is already going (socket {})",
            server.socket().display()
        )
    );
    // The refused start did not touch the live socket.
    assert!(adaptask_coordinator::control::client::is_live(
        server.socket()
    ));
}

#[test]
fn the_run_to_call_is_found_by_name_or_as_the_only_one() {
    let root = tempfile::tempdir().expect("tempdir");
    let error = find_socket_in(root.path(), None).expect_err("none");
    assert!(matches!(error, ControlError::NoMission { .. }), "{error}");

    let runtime = runtime();
    let _entered = runtime.enter();
    let (first, _c1) = ControlServer::start(&root.path().join("food-delivery")).expect("first");
    assert_eq!(
        find_socket_in(root.path(), None).expect("the only one"),
        first.socket()
    );
    let (second, _c2) = ControlServer::start(&root.path().join("lab-samples")).expect("second");
    let error = find_socket_in(root.path(), None).expect_err("two");
    assert_eq!(
        error.to_string(),
        "several missions are running (food-delivery, lab-samples); pick one with --mission NAME"
    );
    assert_eq!(
        find_socket_in(root.path(), Some("lab-samples")).expect("by name"),
        second.socket()
    );
    let error = find_socket_in(root.path(), Some("other")).expect_err("not running");
    assert!(
        error.to_string().contains("no run of mission other"),
        "{error}"
    );

    // A directory with a dead socket does not count.
    drop(second);
    assert_eq!(
        find_socket_in(root.path(), None).expect("one left"),
        first.socket()
    );
}

#[test]
fn starting_outside_a_tokio_runtime_is_an_error() {
    let root = tempfile::tempdir().expect("tempdir");
    let error = ControlServer::start(&root.path().join("m")).expect_err("no runtime");
    assert!(matches!(error, ControlError::NoRuntime), "{error}");
}
