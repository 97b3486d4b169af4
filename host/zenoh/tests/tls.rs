//! TLS and access control over loopback: real certificates made by
//! [`certs`] in a temporary directory, a router and clients opened with
//! [`SessionConfig`] on `quic/127.0.0.1:<free port>` (QUIC: TLS 1.3 with mutual authentication; see docs/runtime.md for why not `tls/`). Every wait for
//! something that should happen is bounded by a watchdog; what must not
//! happen is shown by a message that went out after it and arrived (the
//! same link keeps order), or by a short look that finds nothing; no case
//! asserts a wall-clock maximum.

use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

use adaptask_protocol::{
    Address, Bus, CoordinatorToRobot, Endpoint, Hello, Message, PROTOCOL_VERSION,
    RobotToCoordinator, RobotToRobot,
};
use adaptask_sim_ipc::{
    CommandKind, Detail, EventKind, Name, RobotCommand, RobotTransport, SimEvent, SimTransport,
    WorldState,
};
use adaptask_zenoh::certs::{self, CertError, Role};
use adaptask_zenoh::{
    MissionWatch, Presence, PresenceWatch, SessionConfig, StatusPublisher, TlsFiles, ZenohBus,
    ZenohRobot, ZenohSim, acl, presence,
};
use zenoh::Wait as _;
use zenoh::handlers::{FifoChannel, FifoChannelHandler};
use zenoh::pubsub::{Publisher, Subscriber};
use zenoh::sample::Sample;

/// How long any case waits for something that should happen.
const WATCHDOG: Duration = Duration::from_secs(60);
/// How long a participant that must be shut out keeps trying to connect.
const STRANGER_TIMEOUT: Duration = Duration::from_secs(3);
/// How long a case looks for something that must not be there.
const LOOK: Duration = Duration::from_secs(2);
/// The mission of every case.
const MISSION: &str = "m";

/// A mission CA with certificates for `names` (and the coordinator's).
fn mission_certs(root: &Path, dir: &str, names: &[&str]) -> PathBuf {
    let dir = root.join(dir);
    certs::init(&dir).expect("a mission CA");
    for name in std::iter::once(&"coordinator").chain(names) {
        certs::issue(&dir, name, Role::Participant).expect("a participant's certificate");
    }
    dir
}

/// The coordinator's router on a free loopback port, with `acl` if given.
fn router(certs_dir: &Path, acl: Option<serde_json::Value>) -> (zenoh::Session, String) {
    let port = adaptask_zenoh::config::free_loopback_port().expect("a free port");
    let endpoint = format!("quic/127.0.0.1:{port}");
    let mut config = SessionConfig::router(vec![endpoint.clone()]);
    config.tls =
        Some(certs::load(certs_dir, "coordinator", Role::Participant).expect("its certificate"));
    config.acl = acl;
    (config.open().expect("the router opens"), endpoint)
}

/// A client of `endpoint` holding `tls`.
fn client_with(
    endpoint: &str,
    tls: TlsFiles,
    timeout: Duration,
) -> Result<zenoh::Session, adaptask_zenoh::ZenohError> {
    let mut config = SessionConfig::client(vec![endpoint.to_string()]);
    config.tls = Some(tls);
    config.connect_timeout = timeout;
    config.open()
}

/// Participant `name`'s client, with its own checked certificate.
fn client(certs_dir: &Path, name: &str, endpoint: &str) -> zenoh::Session {
    let tls = certs::load(certs_dir, name, Role::Participant).expect("its certificate");
    client_with(endpoint, tls, WATCHDOG).expect("the client connects")
}

fn subscriber(session: &zenoh::Session, key: &str) -> Subscriber<FifoChannelHandler<Sample>> {
    session
        .declare_subscriber(key.to_string())
        .with(FifoChannel::new(256))
        .wait()
        .expect("a subscriber")
}

/// A publisher on `key` once a subscriber is known to it.
fn matched_publisher(session: &zenoh::Session, key: &str) -> Publisher<'static> {
    // Reliable and held back rather than dropped, as the product's puts are.
    let publisher = session
        .declare_publisher(key.to_string())
        .congestion_control(zenoh::qos::CongestionControl::Block)
        .wait()
        .expect("a publisher");
    let deadline = Instant::now() + WATCHDOG;
    while !publisher
        .matching_status()
        .wait()
        .expect("matching status")
        .matching()
    {
        assert!(
            Instant::now() < deadline,
            "no subscriber of {key} known within {WATCHDOG:?}"
        );
        std::thread::sleep(Duration::from_millis(20));
    }
    publisher
}

/// The next sample, failing the case if none comes within the watchdog.
fn next(subscriber: &Subscriber<FifoChannelHandler<Sample>>) -> Sample {
    match subscriber.recv_timeout(WATCHDOG) {
        Ok(Some(sample)) => sample,
        other => panic!("nothing arrived within {WATCHDOG:?}: {other:?}"),
    }
}

fn text(sample: &Sample) -> String {
    sample
        .payload()
        .try_to_string()
        .map(|t| t.into_owned())
        .unwrap_or_default()
}

/// Whether a client that is not the mission's can do anything: it opened
/// and a put of its own reached the router's subscriber.
fn got_in(
    stranger: Result<zenoh::Session, adaptask_zenoh::ZenohError>,
    heard: &Subscriber<FifoChannelHandler<Sample>>,
    key: &str,
) -> bool {
    let Ok(session) = stranger else {
        return false;
    };
    if session.put(key.to_string(), "stranger").wait().is_err() {
        return false;
    }
    matches!(heard.recv_timeout(LOOK), Ok(Some(_)))
}

#[test]
fn a_participant_of_the_mission_ca_is_heard_and_strangers_are_not() {
    let root = tempfile::tempdir().expect("tempdir");
    let mine = mission_certs(root.path(), "mission", &["r1"]);
    let theirs = mission_certs(root.path(), "other", &["r1"]);
    let (router, endpoint) = router(&mine, None);
    let heard = subscriber(&router, "adaptask/m/**");

    // No certificate: a client that trusts the mission CA but has none to show.
    let mut config = SessionConfig::client(vec![endpoint.clone()]);
    config.tls = Some(certs::tls_files(&mine, "r1"));
    config.connect_timeout = STRANGER_TIMEOUT;
    let mut zenoh = config.zenoh_config().expect("a zenoh config");
    for key in [
        "transport/link/tls/connect_certificate",
        "transport/link/tls/connect_private_key",
    ] {
        zenoh.insert_json5(key, "null").expect("no certificate");
    }
    zenoh
        .insert_json5("transport/link/tls/enable_mtls", "false")
        .expect("no client authentication");
    let anonymous = zenoh::open(zenoh)
        .wait()
        .map_err(|e| adaptask_zenoh::ZenohError::Open(e.to_string()));
    assert!(
        !got_in(anonymous, &heard, "adaptask/m/anonymous/to/coordinator"),
        "a client without a certificate got in"
    );

    // Another CA's certificate, the mission CA trusted.
    let foreign = TlsFiles {
        ca: mine.join(certs::CA_CERTIFICATE),
        certificate: certs::certificate_path(&theirs, "r1"),
        key: certs::key_path(&theirs, "r1"),
    };
    assert!(
        !got_in(
            client_with(&endpoint, foreign, STRANGER_TIMEOUT),
            &heard,
            "adaptask/m/r1/to/coordinator"
        ),
        "a client with another CA's certificate got in"
    );

    // The mission's r1 is heard, and hears.
    let r1 = client(&mine, "r1", &endpoint);
    let publisher = matched_publisher(&r1, "adaptask/m/r1/to/coordinator");
    publisher.put("hello from r1").wait().expect("put");
    let sample = next(&heard);
    assert_eq!(sample.key_expr().as_str(), "adaptask/m/r1/to/coordinator");
    assert_eq!(text(&sample), "hello from r1");
    let inbox = subscriber(&r1, "adaptask/m/*/to/r1");
    // The router's own subscriber would match its publisher at once.
    heard.undeclare().wait().expect("undeclared");
    matched_publisher(&router, "adaptask/m/coordinator/to/r1")
        .put("hello r1")
        .wait()
        .expect("put");
    assert_eq!(text(&next(&inbox)), "hello r1");
}

/// r1 puts under r2's segment, then under its own: whether each reached
/// the router (the own one always does; the forged one, put first on the
/// same link, would have arrived before it).
fn forged_and_own(acl: Option<serde_json::Value>) -> (bool, bool) {
    let root = tempfile::tempdir().expect("tempdir");
    let dir = mission_certs(root.path(), "mission", &["r1", "r2"]);
    let (router, endpoint) = router(&dir, acl);
    let heard = subscriber(&router, "adaptask/m/**");
    let r1 = client(&dir, "r1", &endpoint);
    let forged = matched_publisher(&r1, "adaptask/m/r2/to/coordinator");
    let own = matched_publisher(&r1, "adaptask/m/r1/to/coordinator");
    forged.put("forged").wait().expect("put");
    own.put("own").wait().expect("put");
    let mut forged_arrived = false;
    loop {
        let sample = next(&heard);
        match text(&sample).as_str() {
            "forged" => forged_arrived = true,
            "own" => return (forged_arrived, true),
            other => panic!("an unexpected message {other:?}"),
        }
    }
}

#[test]
fn under_access_control_a_robot_puts_only_under_its_own_name() {
    // Without access control the forged put goes through: the case can tell.
    assert_eq!(forged_and_own(None), (true, true));
    let acl = acl::mission_acl(MISSION, &["r1".into(), "r2".into()], &[]).expect("an ACL");
    assert_eq!(forged_and_own(Some(acl)), (false, true));
}

fn hello(robot: &str) -> Message {
    Message::RobotToCoordinator(RobotToCoordinator::Hello(Hello {
        protocol_version: PROTOCOL_VERSION,
        robot: robot.to_string(),
        skills: vec!["navigate".into()],
        pose: (0.0, 0.0, 0.0),
        battery: 90.0,
        state: "ready".into(),
    }))
}

fn receive(endpoint: &mut dyn Endpoint) -> Message {
    match endpoint.receive_timeout(WATCHDOG) {
        Ok(Some(message)) => message,
        other => panic!(
            "nothing reached {} within {WATCHDOG:?}: {other:?}",
            endpoint.address()
        ),
    }
}

/// Waits (up to the watchdog) until `done` holds, calling it every 20 ms.
fn eventually(what: &str, mut done: impl FnMut() -> bool) {
    let deadline = Instant::now() + WATCHDOG;
    while !done() {
        assert!(Instant::now() < deadline, "{what}: not within {WATCHDOG:?}");
        std::thread::sleep(Duration::from_millis(20));
    }
}

#[test]
fn a_mission_runs_under_its_access_control() {
    let root = tempfile::tempdir().expect("tempdir");
    let dir = mission_certs(
        root.path(),
        "mission",
        &["r1", "r2", "simulator", "intruder"],
    );
    let acl = acl::mission_acl(MISSION, &["r1".into(), "r2".into()], &[]).expect("an ACL");
    let (router, endpoint) = router(&dir, Some(acl));
    let grace = WATCHDOG;
    let mut coordinator = ZenohBus::new(router.clone(), MISSION)
        .with_grace(grace)
        .open(&Address::Coordinator)
        .expect("the coordinator's endpoint");
    let arrivals = PresenceWatch::open(&router, MISSION).expect("presence");
    let mut status = StatusPublisher::open(&router, MISSION).expect("status");

    let r1 = client(&dir, "r1", &endpoint);
    let r2 = client(&dir, "r2", &endpoint);
    let simulator = client(&dir, "simulator", &endpoint);

    // A robot finds the mission by the coordinator's token.
    let mut found = Vec::new();
    eventually("r1 finds the mission", || {
        found = presence::missions(&r1, Duration::from_millis(300)).expect("missions");
        !found.is_empty()
    });
    assert_eq!(found, vec![MISSION.to_string()]);

    let mut e1 = ZenohBus::new(r1.clone(), MISSION)
        .with_grace(grace)
        .open(&Address::robot("r1"))
        .expect("r1's endpoint");
    let mut e2 = ZenohBus::new(r2.clone(), MISSION)
        .with_grace(grace)
        .open(&Address::robot("r2"))
        .expect("r2's endpoint");
    let mut seen = Vec::new();
    eventually("the coordinator sees r1 and r2", || {
        while let Some(change) = arrivals.next(Duration::from_millis(20)) {
            if let Presence::Arrived(name) = change {
                seen.push(name);
            }
        }
        seen.contains(&"r1".to_string()) && seen.contains(&"r2".to_string())
    });

    // The bus: robot to coordinator, coordinator to robot, robot to robot.
    e1.send(&Address::Coordinator, &hello("r1"))
        .expect("r1 → coordinator");
    assert_eq!(receive(coordinator.as_mut()), hello("r1"));
    let cancel = Message::CoordinatorToRobot(CoordinatorToRobot::Cancel {
        reason: "test".into(),
    });
    coordinator
        .send(&Address::robot("r1"), &cancel)
        .expect("coordinator → r1");
    assert_eq!(receive(e1.as_mut()), cancel);
    let choice = Message::RobotToRobot(RobotToRobot::Choice {
        mission: MISSION.into(),
        task: "t".into(),
        alternative: "a".into(),
        from: "r1".into(),
    });
    e1.send(&Address::robot("r2"), &choice).expect("r1 → r2");
    assert_eq!(receive(e2.as_mut()), choice);

    // The simulation link: commands, events and world states.
    let sim = ZenohSim::open(&simulator, MISSION).expect("the simulator's end");
    let mut link = ZenohRobot::open(&r1, MISSION, "r1", WATCHDOG).expect("r1's link");
    link.send_command(&RobotCommand::new(
        7,
        "r1",
        CommandKind::Hello,
        "",
        0.0,
        0.0,
    ))
    .expect("a command");
    let mut commands = Vec::new();
    eventually("the simulator gets r1's command", || {
        sim.wait_commands(Duration::from_millis(20)).expect("wait");
        sim.receive_commands(&mut commands).expect("commands");
        !commands.is_empty()
    });
    assert_eq!(commands[0].seq, 7);
    let event = SimEvent {
        step: 1,
        seq: 7,
        robot: Name::new("r1").expect("a name"),
        detail: Detail::new("hi"),
        kind: EventKind::Hello.code(),
        ..SimEvent::default()
    };
    sim.publish_event(&event).expect("an event");
    let mut events = Vec::new();
    eventually("r1 gets the event", || {
        link.receive_events(&mut events).expect("events");
        !events.is_empty()
    });
    assert_eq!(events[0].seq, 7);
    eventually("r1 gets a world state", || {
        sim.publish_world(&WorldState::default())
            .expect("a world state");
        link.wait_world(Duration::from_millis(20)).expect("wait")
    });

    // The status reaches a robot.
    let mut watch = MissionWatch::open(&r2, MISSION).expect("a watch");
    eventually("r2 gets the status", || {
        status.start_clock();
        status
            .publish(&serde_json::json!({ "state": "running" }))
            .expect("publish");
        watch.started() && watch.status().is_some()
    });

    // A certificate of the mission CA that names no participant: it sees
    // no one, and no one sees it.
    let intruder = client(&dir, "intruder", &endpoint);
    let _token = presence::declare(&intruder, MISSION, "intruder").expect("a token");
    // (A session may know its own token.)
    let sees = presence::present(&intruder, MISSION, LOOK).expect("a query");
    assert!(
        sees.iter().all(|name| name == "intruder"),
        "the intruder sees participants: {sees:?}"
    );
    assert!(
        presence::present(&r1, MISSION, LOOK)
            .expect("a query")
            .contains(&"coordinator".to_string()),
        "r1 sees the coordinator"
    );
    assert!(
        !presence::present(&router, MISSION, LOOK)
            .expect("a query")
            .contains(&"intruder".to_string()),
        "the coordinator sees the intruder"
    );
    let forged = intruder
        .declare_publisher("adaptask/m/r1/to/coordinator")
        .wait();
    let forged = forged.expect("a publisher");
    forged
        .put(adaptask_protocol::codec::encode(&hello("r1")))
        .wait()
        .expect("put");
    e1.send(&Address::Coordinator, &hello("r1"))
        .expect("r1 → coordinator");
    assert_eq!(receive(coordinator.as_mut()), hello("r1"));
    assert!(
        matches!(coordinator.receive_timeout(LOOK), Ok(None)),
        "the intruder's message arrived"
    );
}

#[test]
fn an_operator_queries_only_its_own_control_key() {
    use adaptask_zenoh::control::{self, ControlQueryable, RemoteRequest};
    use std::sync::Mutex;
    use std::sync::atomic::{AtomicBool, Ordering};

    let root = tempfile::tempdir().expect("tempdir");
    let dir = mission_certs(root.path(), "mission", &["r1"]);
    certs::issue(&dir, "alice", Role::Operator).expect("an operator's certificate");
    let acl = acl::mission_acl(MISSION, &["r1".into()], &["alice".into()]).expect("an ACL");
    let (router, endpoint) = router(&dir, Some(acl));
    let queryable = ControlQueryable::open(&router, MISSION).expect("the control queryable");
    let _coordinator = presence::declare(&router, MISSION, "coordinator").expect("a token");
    let alice = {
        let tls = certs::load(&dir, "alice", Role::Operator).expect("alice's certificate");
        client_with(&endpoint, tls, WATCHDOG).expect("alice connects")
    };
    let r1 = client(&dir, "r1", &endpoint);
    let mut found = Vec::new();
    eventually("alice finds the mission", || {
        found = presence::missions(&alice, Duration::from_millis(300)).expect("missions");
        !found.is_empty()
    });
    assert_eq!(found, vec![MISSION.to_string()]);
    let asked = Mutex::new(Vec::new());
    let stop = AtomicBool::new(false);
    std::thread::scope(|scope| {
        scope.spawn(|| {
            while !stop.load(Ordering::Relaxed) {
                match queryable.try_next() {
                    Some(incoming) => {
                        let who = incoming.operator.clone();
                        asked.lock().expect("lock").push(who.clone());
                        incoming
                            .reply(format!("{{\"operator\":\"{who}\"}}"))
                            .expect("a reply");
                    }
                    None => std::thread::sleep(Duration::from_millis(5)),
                }
            }
        });
        let mut reply = Err(adaptask_zenoh::ZenohError::Open("not yet".into()));
        eventually("alice's status request is answered", || {
            reply = control::call(
                &alice,
                MISSION,
                "alice",
                &RemoteRequest::Status,
                Duration::from_secs(1),
            );
            reply.is_ok()
        });
        assert_eq!(reply.expect("a reply"), r#"{"operator":"alice"}"#);
        let as_bob = control::call(&alice, MISSION, "bob", &RemoteRequest::Status, LOOK);
        assert!(as_bob.is_err(), "alice spoke as bob: {as_bob:?}");
        let robot = control::call(&r1, MISSION, "r1", &RemoteRequest::Status, LOOK);
        assert!(robot.is_err(), "a robot used the control key: {robot:?}");
        stop.store(true, Ordering::Relaxed);
    });
    // (alice may have asked more than once before the first answer.)
    let asked = asked.into_inner().expect("lock");
    assert!(
        !asked.is_empty() && asked.iter().all(|who| who == "alice"),
        "the coordinator was asked by {asked:?}"
    );
}

#[test]
fn certificates_are_never_overwritten_and_each_names_its_holder() {
    let root = tempfile::tempdir().expect("tempdir");
    let dir = root.path().join("certs");
    certs::init(&dir).expect("a CA");
    let ca = std::fs::read(dir.join(certs::CA_CERTIFICATE)).expect("ca.pem");
    assert!(matches!(certs::init(&dir), Err(CertError::Exists { .. })));
    assert_eq!(
        std::fs::read(dir.join(certs::CA_CERTIFICATE)).expect("ca.pem"),
        ca
    );

    certs::issue(&dir, "turtlebot1", Role::Participant).expect("issued");
    certs::issue(&dir, "turtlebot2", Role::Participant).expect("issued");
    let err = certs::issue(&dir, "turtlebot1", Role::Participant).expect_err("again");
    assert!(matches!(err, CertError::Exists { .. }), "{err}");

    // turtlebot1 started with turtlebot2's certificate and key.
    let host = root.path().join("turtlebot1-host");
    std::fs::create_dir(&host).expect("a host directory");
    std::fs::copy(dir.join(certs::CA_CERTIFICATE), host.join("ca.pem")).expect("copy");
    std::fs::copy(dir.join("turtlebot2.pem"), host.join("turtlebot1.pem")).expect("copy");
    std::fs::copy(dir.join("turtlebot2.key"), host.join("turtlebot1.key")).expect("copy");
    let err = certs::load(&host, "turtlebot1", Role::Participant).expect_err("not its own");
    let message = err.to_string();
    assert!(
        matches!(err, CertError::WrongName { .. })
            && message.contains("`turtlebot1`")
            && message.contains("`turtlebot2`"),
        "{message}"
    );
    // Its own files load.
    std::fs::remove_file(host.join("turtlebot1.pem")).expect("remove");
    std::fs::remove_file(host.join("turtlebot1.key")).expect("remove");
    std::fs::copy(dir.join("turtlebot1.pem"), host.join("turtlebot1.pem")).expect("copy");
    std::fs::copy(dir.join("turtlebot1.key"), host.join("turtlebot1.key")).expect("copy");
    certs::load(&host, "turtlebot1", Role::Participant).expect("its own certificate");
}
