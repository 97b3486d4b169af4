//! One simulator end, many robot ends: every end receives every world state
//! and every event, commands from all ends reach the simulator in arrival
//! order, and the newest world state is read in place — in process and over
//! iceoryx2.

use std::time::Duration;

use adaptask_sim_ipc::{
    CommandKind, EventKind, InProcessConnector, LinkError, RobotCommand, RobotLink, ServiceNames,
    SimEvent, SimLink, in_process_link,
};

fn event(seq: u64) -> SimEvent {
    SimEvent {
        seq,
        kind: EventKind::Arrived.code(),
        ..SimEvent::default()
    }
}

fn steps_seen(link: &mut RobotLink) -> Vec<u64> {
    let mut seen = Vec::new();
    link.receive_world(|w| seen.push(w.step)).expect("receive");
    seen
}

fn connect(connector: &InProcessConnector, n: usize) -> Vec<RobotLink> {
    (0..n).map(|_| connector.connect()).collect()
}

#[test]
fn every_robot_end_receives_every_world_state_and_event() {
    let (sim, connector) = in_process_link();
    let mut robots = connect(&connector, 3);
    assert_eq!(sim.publish_world(|w| w.step = 1).expect("publish"), 3);
    for robot in &mut robots {
        assert_eq!(steps_seen(robot), [1]);
        assert_eq!(steps_seen(robot), [] as [u64; 0], "fresh flag is per end");
    }
    // One end reads late: it still gets the state, the others nothing new.
    sim.publish_world(|w| w.step = 2).expect("publish");
    assert_eq!(steps_seen(&mut robots[1]), [2]);
    sim.publish_world(|w| w.step = 3).expect("publish");
    assert_eq!(steps_seen(&mut robots[0]), [3]);
    assert_eq!(steps_seen(&mut robots[1]), [3]);
    assert_eq!(steps_seen(&mut robots[2]), [3]);

    assert_eq!(sim.publish_event(event(7)).expect("event"), 3);
    assert_eq!(sim.publish_event(event(8)).expect("event"), 3);
    for robot in &mut robots {
        let mut events = Vec::new();
        robot.receive_events(&mut events).expect("events");
        assert_eq!(events.iter().map(|e| e.seq).collect::<Vec<_>>(), [7, 8]);
        events.clear();
        robot.receive_events(&mut events).expect("events");
        assert!(events.is_empty(), "each end drains only its own queue");
    }
}

#[test]
fn commands_from_every_end_reach_the_simulator_in_arrival_order() {
    let (sim, connector) = in_process_link();
    let robots = connect(&connector, 3);
    for round in 0..2u64 {
        for (i, robot) in robots.iter().enumerate() {
            let seq = round * 10 + i as u64;
            let command = RobotCommand::new(seq, &format!("r{i}"), CommandKind::Stop, "", 0.0, 0.0);
            assert_eq!(robot.send_command(command).expect("send"), 1);
        }
    }
    assert!(sim.wait_commands(Duration::ZERO).expect("wait"));
    let mut commands = Vec::new();
    sim.receive_commands(&mut commands).expect("receive");
    let seqs: Vec<u64> = commands.iter().map(|c| c.seq).collect();
    assert_eq!(seqs, [0, 1, 2, 10, 11, 12]);
    assert!(!sim.wait_commands(Duration::ZERO).expect("wait"));
}

#[test]
fn a_late_end_gets_the_newest_state_but_not_earlier_events() {
    let (sim, connector) = in_process_link();
    sim.publish_world(|w| w.step = 4).expect("publish");
    sim.publish_event(event(1)).expect("event");
    let mut late = connector.connect();
    assert_eq!(steps_seen(&mut late), [4]);
    let mut events = Vec::new();
    late.receive_events(&mut events).expect("events");
    assert!(events.is_empty());
    sim.publish_event(event(2)).expect("event");
    late.receive_events(&mut events).expect("events");
    assert_eq!(events.iter().map(|e| e.seq).collect::<Vec<_>>(), [2]);
}

#[test]
fn the_newest_state_is_shared_not_copied_per_robot_or_per_query() {
    let (sim, connector) = in_process_link();
    let mut robots = connect(&connector, 4);
    assert!(robots[0].newest_world().is_none());
    sim.publish_world(|w| w.step = 9).expect("publish");
    for robot in &mut robots {
        assert_eq!(
            robot.latest_world().expect("latest").map(|w| w.step),
            Some(9)
        );
    }
    let first: *const _ = robots[0].newest_world().expect("newest");
    for robot in &robots {
        let here: *const _ = robot.newest_world().expect("newest");
        assert!(std::ptr::eq(first, here), "one state shared by every end");
    }
    // Querying again neither receives nor copies: the same memory.
    for _ in 0..3 {
        let again: *const _ = robots[0].latest_world().expect("latest").expect("some");
        assert!(std::ptr::eq(first, again));
    }
}

#[test]
fn a_published_state_starts_from_default() {
    let (sim, connector) = in_process_link();
    let mut robot = connector.connect();
    sim.publish_world(|w| {
        w.step = 1;
        w.robot_count = 2;
    })
    .expect("publish");
    sim.publish_world(|w| w.step = 2).expect("publish");
    sim.publish_world(|w| w.step = 3).expect("publish");
    let world = robot.latest_world().expect("latest").expect("some");
    assert_eq!((world.step, world.robot_count), (3, 0));
}

#[test]
fn each_end_is_woken_by_every_tick_and_waits_on_its_own_flag() {
    let (sim, connector) = in_process_link();
    let mut robots = connect(&connector, 2);
    assert_eq!(sim.wake().expect("wake"), 2);
    assert!(robots[0].wait_world(Duration::ZERO).expect("wait"));
    assert!(
        robots[1].wait_world(Duration::ZERO).expect("wait"),
        "the first end's wait does not consume the second's wake-up"
    );
    assert!(
        !robots[0]
            .wait_world(Duration::from_millis(1))
            .expect("wait")
    );
}

#[test]
fn robots_in_threads_block_until_the_simulator_wakes_them() {
    let (sim, connector) = in_process_link();
    let (ready_send, ready) = std::sync::mpsc::channel();
    let threads: Vec<_> = (0..3)
        .map(|i| {
            let connector = connector.clone();
            let ready_send = ready_send.clone();
            std::thread::spawn(move || {
                let mut link = connector.connect();
                ready_send.send(()).expect("ready");
                // Watchdog only: the wake-up normally comes at once.
                while link
                    .latest_world()
                    .expect("latest")
                    .is_none_or(|w| w.step < 5)
                {
                    link.wait_world(Duration::from_secs(60)).expect("wait");
                }
                link.step_done(&format!("r{i}"), 5).expect("ack");
            })
        })
        .collect();
    for _ in 0..3 {
        ready.recv().expect("a robot connected");
    }
    sim.publish_world(|w| w.step = 5).expect("publish");
    sim.wake().expect("wake");
    for thread in threads {
        thread.join().expect("robot thread");
    }
    let mut acks = Vec::new();
    sim.receive_commands(&mut acks).expect("receive");
    assert_eq!(acks.len(), 3);
    assert!(
        acks.iter()
            .all(|c| c.command_kind() == Some(CommandKind::StepDone) && c.seq == 5)
    );
}

#[test]
fn dropped_ends_are_no_longer_counted_and_a_dropped_simulator_is_reported() {
    let (sim, connector) = in_process_link();
    let mut robots = connect(&connector, 3);
    robots.pop();
    assert_eq!(connector.connected(), 2);
    assert_eq!(sim.publish_world(|w| w.step = 1).expect("publish"), 2);
    drop(sim);
    let command = RobotCommand::new(1, "r0", CommandKind::Stop, "", 0.0, 0.0);
    assert!(matches!(
        robots[0].send_command(command),
        Err(LinkError::PeerGone)
    ));
}

#[test]
fn an_unread_event_queue_keeps_the_newest_256() {
    let (sim, connector) = in_process_link();
    let mut robot = connector.connect();
    for seq in 0..300 {
        sim.publish_event(event(seq)).expect("event");
    }
    let mut events = Vec::new();
    robot.receive_events(&mut events).expect("events");
    assert_eq!(events.len(), 256);
    assert_eq!(events.first().map(|e| e.seq), Some(44));
    assert_eq!(events.last().map(|e| e.seq), Some(299));
}

#[test]
fn over_iceoryx2_every_subscriber_gets_the_state_and_keeps_the_newest_in_shared_memory() {
    let names = ServiceNames::new(&format!("test-many-{}", std::process::id()));
    let sim = SimLink::ipc(&names).expect("sim link");
    let mut robots: Vec<RobotLink> = (0..3)
        .map(|_| RobotLink::ipc(&names).expect("robot link"))
        .collect();
    for step in 1..=20u64 {
        assert_eq!(sim.publish_world(|w| w.step = step).expect("publish"), 3);
        for robot in &mut robots {
            assert_eq!(steps_seen(robot), [step]);
            // Read in place as often as wanted, without receiving.
            for _ in 0..3 {
                assert_eq!(robot.newest_world().map(|w| w.step), Some(step));
            }
        }
    }
    // Holding the newest sample does not stop the publisher (safe overflow):
    // a reader that falls behind sees the 2 newest and then keeps the last.
    for step in 21..=40u64 {
        sim.publish_world(|w| w.step = step).expect("publish");
    }
    for robot in &mut robots {
        assert_eq!(steps_seen(robot), [39, 40]);
        assert_eq!(
            robot.latest_world().expect("latest").map(|w| w.step),
            Some(40)
        );
    }
}
