//! One conformance suite for every [`Bus`] backend.
//!
//! Each `suite_*` function is written once, generic over the backend, and the
//! `conformance!` macro instantiates all of them for [`InProcessBus`],
//! [`IceoryxBus`] (a unique service prefix per test: iceoryx2 names are global
//! to the machine) and [`ZenohBus`] (a Zenoh router of the test's own on a
//! loopback port, every endpoint a client session of its own, as separate
//! hosts are). Knowledge of a peer that arrives or leaves travels over a
//! network, so the cases say "eventually" where a network cannot say "at
//! once" (a send right after the receiver left may still go out). Timeouts are watchdogs only: no case asserts a wall-clock
//! maximum. The iceoryx2 cases at the end re-execute this test binary as a
//! child process (`iceoryx_child`, selected by an environment variable).

use std::collections::BTreeMap;
use std::process::{Command, Stdio};
use std::sync::atomic::{AtomicUsize, Ordering};
use std::thread;
use std::time::{Duration, Instant, SystemTime, UNIX_EPOCH};

use adaptask_protocol::{
    Address, Bus, BusError, Endpoint, IceoryxBus, InProcessBus, MAX_MESSAGE_BYTES, Message,
    RobotToCoordinator,
};
use adaptask_zenoh::{SessionConfig, ZenohBus};

#[path = "conformance/messages.rs"]
mod messages;
use messages::*;

/// How long any case waits for something that should arrive.
const WATCHDOG: Duration = Duration::from_secs(60);

fn unique_prefix() -> String {
    static COUNTER: AtomicUsize = AtomicUsize::new(0);
    let nanos = SystemTime::now()
        .duration_since(UNIX_EPOCH)
        .map(|d| d.subsec_nanos())
        .unwrap_or(0);
    format!(
        "adaptask-conformance-{}-{nanos:x}-{}",
        std::process::id(),
        COUNTER.fetch_add(1, Ordering::Relaxed)
    )
}

fn robot(id: &str) -> Address {
    Address::robot(id)
}

fn open<B: Bus>(bus: &B, address: &Address) -> Box<dyn Endpoint> {
    bus.open(address)
        .unwrap_or_else(|err| panic!("open {address}: {err}"))
}

/// The next message, failing the test if none comes within the watchdog.
fn next(endpoint: &mut dyn Endpoint) -> Message {
    match endpoint.receive_timeout(WATCHDOG) {
        Ok(Some(message)) => message,
        Ok(None) => panic!("nothing reached {} within {WATCHDOG:?}", endpoint.address()),
        Err(err) => panic!("receive at {}: {err}", endpoint.address()),
    }
}

/// Sends `message` until the bus says nobody listens at `to` (the watchdog
/// fails the test): a receiver that went away is eventually reported.
fn eventually_no_receiver(endpoint: &mut dyn Endpoint, to: &Address, message: &Message) {
    let started = Instant::now();
    loop {
        match endpoint.send(to, message) {
            Err(BusError::NoReceiver(address)) => {
                assert_eq!(&address, to);
                return;
            }
            Ok(()) => {}
            Err(err) => panic!("send to {to}: {err}"),
        }
        assert!(started.elapsed() < WATCHDOG, "{to} still listens");
        thread::sleep(Duration::from_millis(10));
    }
}

/// Sends `message` until the bus takes it (a receiver that arrived is
/// eventually known); the watchdog fails the test.
fn eventually_send(endpoint: &mut dyn Endpoint, to: &Address, message: &Message) {
    let started = Instant::now();
    loop {
        match endpoint.send(to, message) {
            Ok(()) => return,
            Err(BusError::NoReceiver(_)) => {}
            Err(err) => panic!("send to {to}: {err}"),
        }
        assert!(started.elapsed() < WATCHDOG, "{to} never listened");
        thread::sleep(Duration::from_millis(10));
    }
}

/// Opens `address` once the bus no longer knows an endpoint that was just
/// dropped there (the watchdog fails the test).
fn eventually_open<B: Bus>(bus: &B, address: &Address) -> Box<dyn Endpoint> {
    let started = Instant::now();
    loop {
        match bus.open(address) {
            Ok(endpoint) => return endpoint,
            Err(BusError::AddressInUse(_)) => {}
            Err(err) => panic!("open {address}: {err}"),
        }
        assert!(started.elapsed() < WATCHDOG, "{address} stays in use");
        thread::sleep(Duration::from_millis(10));
    }
}

fn send(endpoint: &mut dyn Endpoint, to: &Address, message: &Message) {
    endpoint
        .send(to, message)
        .unwrap_or_else(|err| panic!("send from {} to {to}: {err}", endpoint.address()));
}

// ---------------------------------------------------------------- the suite

fn suite_every_message_kind<B: Bus>(bus: &B) {
    let mut coordinator = open(bus, &Address::Coordinator);
    let mut r1 = open(bus, &robot("r1"));
    let mut r2 = open(bus, &robot("r2"));
    assert_eq!(coordinator.address(), &Address::Coordinator);
    assert_eq!(r1.address(), &robot("r1"));
    for message in coordinator_messages() {
        send(&mut *coordinator, &robot("r1"), &message);
        assert_eq!(next(&mut *r1), message);
    }
    for message in robot_messages() {
        send(&mut *r1, &Address::Coordinator, &message);
        assert_eq!(next(&mut *coordinator), message);
    }
    for message in peer_messages() {
        send(&mut *r1, &robot("r2"), &message);
        assert_eq!(next(&mut *r2), message);
    }
    // An endpoint may send to itself.
    send(&mut *r2, &robot("r2"), &heartbeat("r2", 1));
    assert_eq!(next(&mut *r2), heartbeat("r2", 1));
    // Nothing else arrived anywhere.
    for endpoint in [&mut coordinator, &mut r1, &mut r2] {
        assert_eq!(endpoint.try_receive().expect("try_receive"), None);
    }
}

fn suite_order_per_sender<B: Bus>(bus: &B) {
    let mut coordinator = open(bus, &Address::Coordinator);
    // A burst sent before anything is received (fits any backend's buffer).
    let mut r1 = open(bus, &robot("r1"));
    for step in 0..100 {
        send(&mut *r1, &Address::Coordinator, &heartbeat("r1", step));
    }
    for step in 0..100 {
        assert_eq!(next(&mut *coordinator), heartbeat("r1", step));
    }
    // A long stream from another thread while this one receives.
    thread::scope(|scope| {
        scope.spawn(|| {
            let mut r2 = open(bus, &robot("r2"));
            for step in 0..2000 {
                send(&mut *r2, &Address::Coordinator, &heartbeat("r2", step));
            }
        });
        for step in 0..2000 {
            assert_eq!(next(&mut *coordinator), heartbeat("r2", step));
        }
    });
}

fn suite_many_senders_one_receiver<B: Bus>(bus: &B) {
    const SENDERS: usize = 6;
    const EACH: u64 = 300;
    let mut coordinator = open(bus, &Address::Coordinator);
    thread::scope(|scope| {
        for k in 0..SENDERS {
            scope.spawn(move || {
                let id = format!("r{k}");
                let mut endpoint = open(bus, &robot(&id));
                for step in 0..EACH {
                    send(&mut *endpoint, &Address::Coordinator, &heartbeat(&id, step));
                }
            });
        }
        let mut expected: BTreeMap<String, u64> = BTreeMap::new();
        for _ in 0..SENDERS as u64 * EACH {
            let Message::RobotToCoordinator(RobotToCoordinator::Heartbeat { robot, report }) =
                next(&mut *coordinator)
            else {
                panic!("not a heartbeat");
            };
            let expect = expected.entry(robot.clone()).or_insert(0);
            assert_eq!(report.step, *expect, "order of {robot}");
            *expect += 1;
        }
        assert_eq!(expected.len(), SENDERS);
        assert!(expected.values().all(|&n| n == EACH));
    });
    assert_eq!(coordinator.try_receive().expect("try_receive"), None);
}

fn suite_no_receiver<B: Bus>(bus: &B) {
    let mut coordinator = open(bus, &Address::Coordinator);
    match coordinator.send(&robot("nobody"), &cancel()) {
        Err(BusError::NoReceiver(address)) => assert_eq!(address, robot("nobody")),
        other => panic!("expected NoReceiver, got {other:?}"),
    }
    // A receiver that went away is reported too, after a successful send.
    let r1 = open(bus, &robot("r1"));
    send(&mut *coordinator, &robot("r1"), &cancel());
    drop(r1);
    eventually_no_receiver(&mut *coordinator, &robot("r1"), &cancel());
}

fn suite_peer_that_connects_late<B: Bus>(bus: &B) {
    let mut coordinator = open(bus, &Address::Coordinator);
    let (go, wait) = std::sync::mpsc::channel::<()>();
    thread::scope(|scope| {
        scope.spawn(move || {
            // Starts once the coordinator found nobody there, then says
            // hello until answered, as a robot does.
            wait.recv().expect("the go-ahead");
            let mut late = open(bus, &robot("late"));
            eventually_send(&mut *late, &Address::Coordinator, &hello("late"));
            assert_eq!(next(&mut *late), cancel());
        });
        match coordinator.send(&robot("late"), &cancel()) {
            Err(BusError::NoReceiver(_)) => {}
            other => panic!("expected NoReceiver before the robot started, got {other:?}"),
        }
        go.send(()).expect("the robot waits");
        assert_eq!(next(&mut *coordinator), hello("late"));
        send(&mut *coordinator, &robot("late"), &cancel());
    });
}

fn suite_peer_that_leaves_and_comes_back<B: Bus>(bus: &B) {
    let mut coordinator = open(bus, &Address::Coordinator);
    let mut r1 = open(bus, &robot("r1"));
    send(&mut *r1, &Address::Coordinator, &hello("r1"));
    assert_eq!(next(&mut *coordinator), hello("r1"));
    drop(r1);
    eventually_no_receiver(&mut *coordinator, &robot("r1"), &cancel());
    let mut back = eventually_open(bus, &robot("r1"));
    send(&mut *back, &Address::Coordinator, &heartbeat("r1", 7));
    assert_eq!(next(&mut *coordinator), heartbeat("r1", 7));
    // Once the coordinator knows it is back, messages arrive in order and
    // none of those sent while it was away.
    eventually_send(&mut *coordinator, &robot("r1"), &heartbeat("c", 0));
    for step in 1..20 {
        send(&mut *coordinator, &robot("r1"), &heartbeat("c", step));
    }
    for step in 0..20 {
        assert_eq!(next(&mut *back), heartbeat("c", step));
    }
    assert_eq!(back.try_receive().expect("try_receive"), None);
}

fn suite_address_in_use_and_reopen<B: Bus>(bus: &B) {
    let first = open(bus, &robot("r1"));
    match bus.open(&robot("r1")) {
        Err(BusError::AddressInUse(address)) => assert_eq!(address, robot("r1")),
        Err(err) => panic!("expected AddressInUse, got {err}"),
        Ok(_) => panic!("expected AddressInUse, the address opened twice"),
    }
    drop(first);
    let mut coordinator = open(bus, &Address::Coordinator);
    // Sent while nobody listens: reported, and not kept for a later endpoint.
    eventually_no_receiver(&mut *coordinator, &robot("r1"), &cancel());
    let mut again = eventually_open(bus, &robot("r1"));
    assert_eq!(again.try_receive().expect("try_receive"), None);
    eventually_send(&mut *coordinator, &robot("r1"), &cancel());
    assert_eq!(next(&mut *again), cancel());
    // Reopen while a sender has been talking to the old endpoint.
    drop(again);
    let mut third = eventually_open(bus, &robot("r1"));
    eventually_send(&mut *coordinator, &robot("r1"), &heartbeat("x", 3));
    assert_eq!(next(&mut *third), heartbeat("x", 3));
}

fn suite_receive_timeout_times_out<B: Bus>(bus: &B) {
    let mut r1 = open(bus, &robot("r1"));
    assert_eq!(r1.try_receive().expect("try_receive"), None);
    let timeout = Duration::from_millis(50);
    let start = Instant::now();
    assert_eq!(r1.receive_timeout(timeout).expect("receive"), None);
    assert!(
        start.elapsed() >= timeout,
        "returned after {:?}",
        start.elapsed()
    );
    assert_eq!(r1.receive_timeout(Duration::ZERO).expect("receive"), None);
}

fn suite_receive_timeout_wakes<B: Bus>(bus: &B) {
    let mut r1 = open(bus, &robot("r1"));
    thread::scope(|scope| {
        scope.spawn(|| {
            let mut coordinator = open(bus, &Address::Coordinator);
            thread::sleep(Duration::from_millis(100));
            send(&mut *coordinator, &robot("r1"), &cancel());
        });
        assert_eq!(next(&mut *r1), cancel());
    });
    // Woken twice in a row by two sends from another thread.
    thread::scope(|scope| {
        scope.spawn(|| {
            let mut r2 = open(bus, &robot("r2"));
            for step in 0..2 {
                thread::sleep(Duration::from_millis(20));
                send(&mut *r2, &robot("r1"), &heartbeat("r2", step));
            }
        });
        assert_eq!(next(&mut *r1), heartbeat("r2", 0));
        assert_eq!(next(&mut *r1), heartbeat("r2", 1));
    });
}

fn suite_send_then_close<B: Bus>(bus: &B) {
    let mut coordinator = open(bus, &Address::Coordinator);
    // Each round a fresh endpoint sends one message and is dropped at once,
    // while the receiver waits or, every other round, before the receiver
    // looks (a receiver that does not receive at all while the sender
    // closes is the one case where the backends differ: see `iceoryx`).
    for round in 0..20 {
        thread::scope(|scope| {
            scope.spawn(|| {
                let mut r1 = open(bus, &robot("r1"));
                send(&mut *r1, &Address::Coordinator, &heartbeat("r1", round));
            });
            if round % 2 == 1 {
                thread::sleep(Duration::from_millis(20));
            }
            assert_eq!(next(&mut *coordinator), heartbeat("r1", round));
        });
    }
}

fn suite_large_message<B: Bus>(bus: &B) {
    // As large as a Python plugin component (18 MB): far beyond one
    // transport fragment on every backend.
    let big = offer(18 << 20);
    let mut r1 = open(bus, &robot("r1"));
    thread::scope(|scope| {
        scope.spawn(|| {
            let mut coordinator = open(bus, &Address::Coordinator);
            send(&mut *coordinator, &robot("r1"), &big);
            // A small message right behind it keeps its place.
            send(&mut *coordinator, &robot("r1"), &cancel());
        });
        assert_eq!(next(&mut *r1), big);
        assert_eq!(next(&mut *r1), cancel());
    });
    let mut coordinator = open(bus, &Address::Coordinator);
    match coordinator.send(&robot("r1"), &offer(MAX_MESSAGE_BYTES)) {
        Err(BusError::TooLarge { bytes, max }) => {
            assert!(bytes > max);
            assert_eq!(max, MAX_MESSAGE_BYTES);
        }
        other => panic!("expected TooLarge, got {other:?}"),
    }
}

fn suite_broadcast<B: Bus>(bus: &B) {
    const ROBOTS: usize = 8;
    let mut coordinator = open(bus, &Address::Coordinator);
    thread::scope(|scope| {
        for k in 0..ROBOTS {
            scope.spawn(move || {
                let id = format!("r{k}");
                let mut endpoint = open(bus, &robot(&id));
                send(&mut *endpoint, &Address::Coordinator, &hello(&id));
                assert_eq!(next(&mut *endpoint), cancel());
                let done = Message::RobotToCoordinator(RobotToCoordinator::Done { robot: id });
                send(&mut *endpoint, &Address::Coordinator, &done);
            });
        }
        let mut robots = Vec::new();
        for _ in 0..ROBOTS {
            match next(&mut *coordinator) {
                Message::RobotToCoordinator(RobotToCoordinator::Hello(hello)) => {
                    robots.push(hello.robot)
                }
                other => panic!("expected a hello, got {other:?}"),
            }
        }
        robots.sort();
        for id in &robots {
            send(&mut *coordinator, &robot(id), &cancel());
        }
        let mut done = Vec::new();
        for _ in 0..ROBOTS {
            match next(&mut *coordinator) {
                Message::RobotToCoordinator(RobotToCoordinator::Done { robot }) => done.push(robot),
                other => panic!("expected done, got {other:?}"),
            }
        }
        done.sort();
        assert_eq!(done, robots);
    });
}

macro_rules! conformance {
    ($backend:ident, $bus:expr) => {
        mod $backend {
            use super::*;

            #[test]
            fn every_message_kind() {
                suite_every_message_kind(&$bus);
            }
            #[test]
            fn order_per_sender() {
                suite_order_per_sender(&$bus);
            }
            #[test]
            fn many_senders_one_receiver() {
                suite_many_senders_one_receiver(&$bus);
            }
            #[test]
            fn no_receiver() {
                suite_no_receiver(&$bus);
            }
            #[test]
            fn address_in_use_and_reopen() {
                suite_address_in_use_and_reopen(&$bus);
            }
            #[test]
            fn receive_timeout_times_out() {
                suite_receive_timeout_times_out(&$bus);
            }
            #[test]
            fn receive_timeout_wakes() {
                suite_receive_timeout_wakes(&$bus);
            }
            #[test]
            fn send_then_close() {
                suite_send_then_close(&$bus);
            }
            #[test]
            fn large_message() {
                suite_large_message(&$bus);
            }
            #[test]
            fn broadcast() {
                suite_broadcast(&$bus);
            }
            #[test]
            fn peer_that_connects_late() {
                suite_peer_that_connects_late(&$bus);
            }
            #[test]
            fn peer_that_leaves_and_comes_back() {
                suite_peer_that_leaves_and_comes_back(&$bus);
            }
        }
    };
}

conformance!(in_process, InProcessBus::new());
conformance!(iceoryx, IceoryxBus::new(&unique_prefix()));
conformance!(zenoh, ZenohOnLoopback::start());

/// A Zenoh router of the test's own on a free loopback port, and a bus whose
/// every endpoint is a client session of its own.
struct ZenohOnLoopback {
    bus: ZenohBus,
    _router: adaptask_zenoh::Session,
}

impl ZenohOnLoopback {
    fn start() -> Self {
        let port = adaptask_zenoh::config::free_loopback_port().expect("a free port");
        let endpoint = format!("tcp/127.0.0.1:{port}");
        let router = SessionConfig::router(vec![endpoint.clone()])
            .open()
            .expect("the router opens");
        let bus = ZenohBus::per_endpoint(SessionConfig::client(vec![endpoint]), "conformance")
            .without_sender_checks();
        Self {
            bus,
            _router: router,
        }
    }
}

impl Bus for ZenohOnLoopback {
    fn open(&self, address: &Address) -> Result<Box<dyn Endpoint>, BusError> {
        self.bus.open(address)
    }
}

// ------------------------------------------------ iceoryx2 across processes

/// Selects the child's mode (`echo` or `hold`); unset in a normal run.
const CHILD_MODE: &str = "ADAPTASK_PROTOCOL_TEST_CHILD";
/// The service prefix the child uses.
const CHILD_PREFIX: &str = "ADAPTASK_PROTOCOL_TEST_PREFIX";
/// The child's robot id.
const CHILD_ROBOT: &str = "child";

/// Starts this test binary again, running only `iceoryx_child` in `mode`.
fn spawn_child(mode: &str, prefix: &str) -> std::process::Child {
    let exe = std::env::current_exe().expect("current_exe");
    Command::new(exe)
        .args([
            "--exact",
            "iceoryx_child",
            "--nocapture",
            "--test-threads",
            "1",
        ])
        .env(CHILD_MODE, mode)
        .env(CHILD_PREFIX, prefix)
        .stdin(Stdio::null())
        .spawn()
        .expect("spawn the child test process")
}

/// The child's side. In a normal run (no `CHILD_MODE`) it does nothing.
/// `echo`: says hello, then sends every message back until a cancel.
/// `hold`: says hello, then waits to be killed.
#[test]
fn iceoryx_child() {
    let Ok(mode) = std::env::var(CHILD_MODE) else {
        return;
    };
    let prefix = std::env::var(CHILD_PREFIX).expect("the parent sets the prefix");
    let bus = IceoryxBus::new(&prefix);
    let mut endpoint = open(&bus, &robot(CHILD_ROBOT));
    send(&mut *endpoint, &Address::Coordinator, &hello(CHILD_ROBOT));
    match mode.as_str() {
        "echo" => loop {
            let message = next(&mut *endpoint);
            send(&mut *endpoint, &Address::Coordinator, &message);
            if message == cancel() {
                break;
            }
        },
        "hold" => {
            thread::sleep(WATCHDOG);
            panic!("the parent did not kill this child within {WATCHDOG:?}");
        }
        other => panic!("unknown child mode {other}"),
    }
}

#[test]
fn iceoryx_cross_process_echo() {
    let prefix = unique_prefix();
    let bus = IceoryxBus::new(&prefix);
    let mut coordinator = open(&bus, &Address::Coordinator);
    let mut child = spawn_child("echo", &prefix);
    assert_eq!(next(&mut *coordinator), hello(CHILD_ROBOT));
    let mut messages = coordinator_messages();
    messages.extend(robot_messages());
    messages.extend(peer_messages());
    messages.push(offer(8 << 20));
    messages.push(cancel());
    for message in &messages {
        send(&mut *coordinator, &robot(CHILD_ROBOT), message);
        assert_eq!(&next(&mut *coordinator), message);
    }
    let status = child.wait().expect("wait for the child");
    assert!(status.success(), "child: {status}");
    // The child's endpoint is gone with it.
    assert!(matches!(
        coordinator.send(&robot(CHILD_ROBOT), &cancel()),
        Err(BusError::NoReceiver(_))
    ));
}

#[test]
fn iceoryx_endpoint_of_a_killed_process_is_reclaimed() {
    let prefix = unique_prefix();
    let bus = IceoryxBus::new(&prefix);
    let mut coordinator = open(&bus, &Address::Coordinator);
    let mut child = spawn_child("hold", &prefix);
    assert_eq!(next(&mut *coordinator), hello(CHILD_ROBOT));
    assert!(matches!(
        bus.open(&robot(CHILD_ROBOT)),
        Err(BusError::AddressInUse(_))
    ));
    child.kill().expect("SIGKILL the child");
    child.wait().expect("reap the child");
    // Opening cleans up the dead process's node: the address is free again.
    let mut reopened = open(&bus, &robot(CHILD_ROBOT));
    send(&mut *coordinator, &robot(CHILD_ROBOT), &cancel());
    assert_eq!(next(&mut *reopened), cancel());
    // Nothing of the killed child is left to clean up.
    IceoryxBus::cleanup_stale().expect("cleanup");
}
