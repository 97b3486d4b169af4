//! Two OS processes share the world over iceoryx2: the simulator here, a robot
//! host child process that subscribes to the world state and sends commands
//! back; a SIGKILLed robot host is replaced by a new one that works.

mod common;

use std::time::Duration;

use adaptask_sim::Server;
use adaptask_sim_ipc::{
    CommandKind, EventKind, RobotCommand, ServiceNames, SimLink, in_process_pair,
};
use common::host::{prefix, spawn_host, tick_until_line};

#[test]
fn a_robot_host_in_another_process_drives_the_carrier_to_the_kitchen() {
    let names = ServiceNames::new(&prefix("drive"));
    let mut world = common::world("self-sufficient.yaml");
    let mut server = Server::new(SimLink::ipc(&names).expect("sim link"));
    let mut host = spawn_host(&prefix("drive"), &["--goal", "kitchen"]);
    assert_eq!(
        tick_until_line(&mut world, &mut server, &host, 200_000),
        "connected"
    );
    let result = tick_until_line(&mut world, &mut server, &host, 200_000);
    let index = world.robot_index("turtlebot1").expect("carrier");
    let (x, y, _) = world.pose(index).expect("pose");
    let words: Vec<&str> = result.split_whitespace().collect();
    assert_eq!(words.first(), Some(&"arrived"), "{result}");
    let seen_x: f64 = words[1].parse().expect("x");
    let kitchen = world.map().places["kitchen"];
    assert!(
        (seen_x - kitchen.x).abs() < 0.2
            && (x - kitchen.x).abs() < 0.2
            && (y - kitchen.y).abs() < 0.2
    );
    let status = host.child.wait().expect("host exits");
    assert!(status.success());
}

#[test]
fn a_sigkilled_robot_host_is_replaced_by_a_new_one() {
    let p = prefix("restart");
    let names = ServiceNames::new(&p);
    let mut world = common::world("self-sufficient.yaml");
    let mut server = Server::new(SimLink::ipc(&names).expect("sim link"));
    let mut first = spawn_host(&p, &["--idle"]);
    assert_eq!(
        tick_until_line(&mut world, &mut server, &first, 200_000),
        "connected"
    );
    first.child.kill().expect("SIGKILL"); // std sends SIGKILL on Unix
    first.child.wait().expect("reaped");
    // The simulator keeps publishing to the dead subscriber's stale port.
    for _ in 0..50 {
        server.tick(&mut world).expect("tick after the crash");
    }
    // Restart several times to exceed what stale ports would allow if never cleaned.
    for round in 0..20 {
        let mut again = spawn_host(&p, &["--idle"]);
        assert_eq!(
            tick_until_line(&mut world, &mut server, &again, 200_000),
            "connected",
            "round {round}"
        );
        again.child.kill().expect("SIGKILL");
        again.child.wait().expect("reaped");
    }
    let mut last = spawn_host(&p, &["--goal", "waypoint_a"]);
    assert_eq!(
        tick_until_line(&mut world, &mut server, &last, 200_000),
        "connected"
    );
    let result = tick_until_line(&mut world, &mut server, &last, 200_000);
    assert!(result.starts_with("arrived"), "{result}");
    assert!(last.child.wait().expect("exit").success());
}

#[test]
fn the_in_process_link_has_the_same_api() {
    let (sim, mut robot) = in_process_pair();
    let mut world = common::world("self-sufficient.yaml");
    let mut server = Server::new(sim);
    robot
        .send_command(RobotCommand::new(
            5,
            "turtlebot1",
            CommandKind::GoToPlace,
            "waypoint_a",
            0.0,
            0.0,
        ))
        .expect("send");
    let mut events = Vec::new();
    for _ in 0..5000 {
        server.tick(&mut world).expect("tick");
        robot.receive_events(&mut events).expect("events");
        if events
            .iter()
            .any(|e| e.seq == 5 && e.event_kind() == Some(EventKind::Arrived))
        {
            break;
        }
    }
    assert!(
        events
            .iter()
            .any(|e| e.seq == 5 && e.event_kind() == Some(EventKind::Arrived))
    );
    let state = robot
        .latest_world()
        .expect("receive")
        .expect("a world state");
    let me = state.robot("turtlebot1").expect("carrier");
    let a = world.map().places["waypoint_a"];
    assert!((me.x - a.x).abs() < 0.2 && (me.y - a.y).abs() < 0.2);
    assert!(state.step > 0);
    // The wake-up is a flag set by the tick: waiting after a tick returns at once, without one it times out.
    robot.wait_world(Duration::ZERO).expect("wait");
    assert!(!robot.wait_world(Duration::from_millis(1)).expect("wait"));
    server.tick(&mut world).expect("tick");
    assert!(robot.wait_world(Duration::from_secs(60)).expect("wait"));
}
