//! The coordinator's router killed (SIGKILL) and started again on the same
//! endpoint, under the simulator's and a robot's client sessions: the
//! robot's world states, the simulator's commands and the robot's bus
//! wake-ups flow again once the clients have reconnected (issue 17).
//!
//! The router runs in a child process (this test binary again, in
//! `router_child`), so that it dies as a killed coordinator dies: no close
//! message, its TCP connections cut. Every wait is bounded by a watchdog.

use std::process::{Child, Command};
use std::time::{Duration, Instant};

use adaptask_sim_ipc::{CommandKind, RobotCommand, RobotTransport, SimTransport, WorldState};
use adaptask_zenoh::{SessionConfig, ZenohRobot, ZenohSim};

const WATCHDOG: Duration = Duration::from_secs(60);
const MISSION: &str = "m";
const CHILD: &str = "ADAPTASK_TEST_ROUTER_ENDPOINT";

/// Not a case of its own: the router, when this binary is started as the
/// child of `a_restarted_router_carries_world_states_commands_and_wake_ups_again`.
#[test]
fn router_child() {
    let Ok(endpoint) = std::env::var(CHILD) else {
        return;
    };
    let _router = SessionConfig::router(vec![endpoint])
        .open()
        .expect("the router opens");
    println!("router up");
    loop {
        std::thread::park();
    }
}

struct Router(Child);

impl Router {
    fn start(endpoint: &str) -> Self {
        let child = Command::new(std::env::current_exe().expect("this test binary"))
            .args(["--exact", "router_child", "--nocapture", "--test-threads=1"])
            .env(CHILD, endpoint)
            .stdout(std::process::Stdio::null())
            .spawn()
            .expect("the router's process starts");
        Self(child)
    }

    fn kill(&mut self) {
        let _ = self.0.kill();
        let _ = self.0.wait();
    }
}

impl Drop for Router {
    fn drop(&mut self) {
        self.kill();
    }
}

fn client(endpoint: &str) -> zenoh::Session {
    SessionConfig::client(vec![endpoint.to_string()])
        .open()
        .expect("the client connects")
}

fn state(step: u64) -> WorldState {
    WorldState {
        step,
        ..WorldState::default()
    }
}

/// Publishes world states from step `from` on until the robot sees one of
/// them; the step it saw.
fn world_reaches(sim: &ZenohSim, robot: &mut ZenohRobot, from: u64) -> u64 {
    let deadline = Instant::now() + WATCHDOG;
    let mut step = from;
    loop {
        assert!(
            Instant::now() < deadline,
            "no world state of step {from} or later reached the robot within {WATCHDOG:?}"
        );
        sim.publish_world(&state(step)).expect("a world put");
        step += 1;
        if robot.wait_world(Duration::from_millis(20)).expect("a wait") {
            let mut seen = 0;
            robot
                .receive_world(&mut |w| seen = w.step)
                .expect("a receive");
            if seen >= from {
                return seen;
            }
        }
    }
}

fn command_reaches(sim: &ZenohSim, robot: &ZenohRobot) {
    let deadline = Instant::now() + WATCHDOG;
    let command = RobotCommand::new(1, "r1", CommandKind::Stop, "", 0.0, 0.0);
    loop {
        assert!(
            Instant::now() < deadline,
            "no command reached the simulator within {WATCHDOG:?}"
        );
        robot.send_command(&command).expect("a command put");
        if sim
            .wait_commands(Duration::from_millis(50))
            .expect("a wait")
        {
            let mut out = Vec::new();
            sim.receive_commands(&mut out).expect("a receive");
            if out.iter().any(|c| c.robot.as_str() == "r1") {
                return;
            }
        }
    }
}

#[test]
fn a_restarted_router_carries_world_states_commands_and_wake_ups_again() {
    if std::env::var(CHILD).is_ok() {
        return;
    }
    let port = adaptask_zenoh::config::free_loopback_port().expect("a free port");
    let endpoint = format!("tcp/127.0.0.1:{port}");
    let mut router = Router::start(&endpoint);
    let sim_session = client(&endpoint);
    let robot_session = client(&endpoint);
    let sim = ZenohSim::open(&sim_session, MISSION).expect("the simulator's end");
    let mut robot =
        ZenohRobot::open(&robot_session, MISSION, "r1", WATCHDOG).expect("the robot's end");
    let before = world_reaches(&sim, &mut robot, 0);
    command_reaches(&sim, &robot);

    router.kill();
    // Both clients see the router gone (the lease is 1 s) and keep trying.
    std::thread::sleep(Duration::from_millis(1500));
    for _ in 0..10 {
        sim.publish_world(&state(before + 1))
            .expect("a put while the router is away is not an error");
    }
    let mut router = Router::start(&endpoint);

    let after = world_reaches(&sim, &mut robot, before + 1000);
    assert!(after >= before + 1000);
    command_reaches(&sim, &robot);
    router.kill();
}
