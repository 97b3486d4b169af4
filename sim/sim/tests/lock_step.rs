//! Lock-step: the simulator steps again only after every robot host has
//! acknowledged the step, over iceoryx2 with a robot host in another process
//! and in process with robot threads; commands sent before an
//! acknowledgement are applied at the next tick, in arrival order.

mod common;

use std::time::Duration;

use adaptask_sim::{RecordedCommand, Server, World, read_commands};
use adaptask_sim_ipc::{CommandKind, RobotCommand, ServiceNames, SimLink, in_process_link};
use common::host::{prefix, spawn_host, tick_until_line};

/// A watchdog only: an acknowledgement normally arrives within microseconds.
const WATCHDOG: Duration = Duration::from_secs(30);

fn velocity_commands(world: &World) -> Vec<RecordedCommand> {
    read_commands(world.trace_text())
        .expect("trace")
        .into_iter()
        .filter(|c| c.command.command_kind() == Some(CommandKind::Velocity))
        .collect()
}

/// Ticks `steps` times, each time waiting for every robot's acknowledgement.
fn run_lock_step(world: &mut World, server: &mut Server, robots: &[&str], steps: u64) {
    for _ in 0..steps {
        server.tick(world).expect("tick");
        let step = world.step_count();
        let missing = server.wait_step_done(step, robots, WATCHDOG).expect("wait");
        assert!(
            missing.is_empty(),
            "step {step}: no answer from {missing:?}"
        );
        for robot in robots {
            assert!(server.acked_step(robot) >= Some(step));
        }
    }
}

#[test]
fn a_robot_host_in_another_process_acknowledges_200_steps() {
    let p = prefix("lockstep");
    let mut world = common::world("self-sufficient.yaml");
    let mut server = Server::new(SimLink::ipc(&ServiceNames::new(&p)).expect("sim link"));
    let mut host = spawn_host(&p, &["--lock-step"]);
    assert_eq!(
        tick_until_line(&mut world, &mut server, &host, 200_000),
        "connected"
    );
    let start = world.step_count();
    run_lock_step(&mut world, &mut server, &["turtlebot1"], 200);
    assert_eq!(world.step_count(), start + 200);
    // The host sent a velocity command (seq = the step it saw) before
    // acknowledging each step that is a multiple of 50: the simulator held it
    // and applied it at the very next tick, i.e. at that step.
    let lock_stepped: Vec<(u64, u64)> = velocity_commands(&world)
        .iter()
        .filter(|c| c.command.seq > start)
        .map(|c| (c.command.seq, c.step))
        .collect();
    let expected: Vec<(u64, u64)> = (start + 1..start + 200)
        .filter(|s| s.is_multiple_of(50))
        .map(|s| (s, s))
        .collect();
    assert_eq!(lock_stepped, expected);
    host.child.kill().expect("stop the host");
    host.child.wait().expect("reaped");
}

#[test]
fn robot_threads_in_process_each_acknowledge_every_step() {
    let mut world = common::world("self-sufficient.yaml");
    let ids: Vec<String> = world.robot_ids().map(str::to_string).collect();
    let (sim, connector) = in_process_link();
    let mut server = Server::new(sim);
    let threads: Vec<_> = ids
        .iter()
        .cloned()
        .map(|id| {
            let connector = connector.clone();
            std::thread::spawn(move || {
                // A link is not `Send` (iceoryx2 ports are single-threaded):
                // connect in the thread. The simulator waits for this robot's
                // first acknowledgement, so connecting late loses no step.
                let mut link = connector.connect();
                let mut last = 0;
                while last < 200 {
                    // Read first, then sleep: a state published before this
                    // end connected comes with no wake-up (as over iceoryx2).
                    let step = link.latest_world().expect("world").map_or(0, |w| w.step);
                    if step == last {
                        link.wait_world(WATCHDOG).expect("wait");
                        continue;
                    }
                    assert_eq!(step, last + 1, "{id} saw every step, one at a time");
                    if id == "turtlebot1" && step.is_multiple_of(50) {
                        let command =
                            RobotCommand::new(step, &id, CommandKind::Velocity, "", 0.05, 0.0);
                        link.send_command(command).expect("send");
                    }
                    link.step_done(&id, step).expect("ack");
                    last = step;
                }
            })
        })
        .collect::<Vec<_>>();
    let robots: Vec<&str> = ids.iter().map(String::as_str).collect();
    run_lock_step(&mut world, &mut server, &robots, 200);
    for thread in threads {
        thread.join().expect("robot thread");
    }
    let applied: Vec<(u64, u64)> = velocity_commands(&world)
        .iter()
        .map(|c| (c.command.seq, c.step))
        .collect();
    assert_eq!(applied, [(50, 50), (100, 100), (150, 150)]);
}

#[test]
fn robots_that_do_not_answer_are_named_and_other_commands_wait_for_the_next_tick() {
    let mut world = common::world("self-sufficient.yaml");
    let (sim, connector) = in_process_link();
    let mut server = Server::new(sim);
    let link = connector.connect();
    server.tick(&mut world).expect("tick");
    let stop = |seq| RobotCommand::new(seq, "turtlebot1", CommandKind::Stop, "", 0.0, 0.0);
    link.send_command(stop(1)).expect("send");
    link.step_done("turtlebot1", 1).expect("ack");
    link.send_command(stop(2)).expect("send");
    let missing = server
        .wait_step_done(
            1,
            &["turtlebot2", "turtlebot1", "turtlebot3"],
            Duration::from_millis(20),
        )
        .expect("wait");
    assert_eq!(missing, ["turtlebot2", "turtlebot3"]);
    // A stale acknowledgement does not count for a later step.
    let missing = server
        .wait_step_done(2, &["turtlebot1"], Duration::ZERO)
        .expect("wait");
    assert_eq!(missing, ["turtlebot1"]);
    server.tick(&mut world).expect("tick");
    let applied: Vec<(u64, u64)> = read_commands(world.trace_text())
        .expect("trace")
        .iter()
        .map(|c| (c.command.seq, c.step))
        .collect();
    assert_eq!(
        applied,
        [(1, 1), (2, 1)],
        "held in arrival order, acks not traced"
    );
}
