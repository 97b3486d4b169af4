//! The robot's view answers 0.2.1's perception from its copy of the world
//! state, sends `act` and matches its answer by sequence number, and passes
//! world events of data actions to the environment.

use adaptask_mission::map::{Map, Room};
use adaptask_plugin_host::services::{ActionStatus, CommandOutcome, Motion, Perception, Position};
use adaptask_sim_ipc::{
    CommandKind, EventKind, HumanKind, HumanState, Name, ObjectState, RobotState, SimEvent,
    WorldState,
};

use super::WorldView;
use crate::sensing::SensingNoise;

fn name(s: &str) -> Name {
    Name::new(s).expect("a short name")
}

/// Robots `carrier-1` at (1, 1) and `carrier-2` at (8, 1); a nurse at
/// (1.5, 1), a technician at (3, 1), a nurse at (8, 1.5); room `lab` is
/// x 0..4, y 0..2; `locked_drawer` has one instance per robot (closed for
/// carrier-1, open for carrier-2), `lab_status` is on the lab's board.
fn world() -> WorldState {
    let mut w = WorldState {
        step: 40,
        dt: 0.05,
        ..WorldState::default()
    };
    for (i, (id, x)) in [("carrier-1", 1.0), ("carrier-2", 8.0)].iter().enumerate() {
        w.robots[i] = RobotState {
            id: name(id),
            x: *x,
            y: 1.0,
            ..RobotState::default()
        };
    }
    w.robot_count = 2;
    let people = [
        ("nurse-1", HumanKind::Nurse, 1.5, 1.0),
        ("tech-1", HumanKind::Technician, 3.0, 1.0),
        ("nurse-2", HumanKind::Nurse, 8.0, 1.5),
    ];
    for (i, (id, kind, x, y)) in people.iter().enumerate() {
        w.humans[i] = HumanState {
            id: name(id),
            x: *x,
            y: *y,
            kind: kind.code(),
            ..HumanState::default()
        };
    }
    w.human_count = 3;
    let objects = [
        ("locked_drawer", "closed", "carrier-1", 1.0, 1.0),
        ("locked_drawer", "open", "carrier-2", 8.0, 1.0),
        ("lab_status", "arm-free", "lab", 2.0, 1.0),
    ];
    for (i, (object, state, holder, x, y)) in objects.iter().enumerate() {
        w.objects[i] = ObjectState {
            name: name(object),
            holder: name(holder),
            state: name(state),
            x: *x,
            y: *y,
            ..ObjectState::default()
        };
    }
    w.object_count = 3;
    w
}

fn view(id: &str) -> WorldView {
    let view = WorldView::new(id, SensingNoise::default());
    let mut map = Map::default();
    map.rooms.insert(
        "lab".into(),
        Room {
            min: [0.0, 0.0],
            max: [4.0, 2.0],
        },
    );
    view.set_map(map);
    view.receive(&world());
    view
}

fn event(kind: EventKind, seq: u64, robot: &str, detail: &str) -> SimEvent {
    SimEvent {
        step: 41,
        seq,
        robot: name(robot),
        detail: adaptask_sim_ipc::Detail::new(detail),
        kind: kind.code(),
        ..SimEvent::default()
    }
}

#[test]
fn counts_people_of_a_kind_by_the_sims_names() {
    let v = view("carrier-1");
    assert_eq!(v.count_kind_in_room("lab", "nurse"), Ok(1));
    assert_eq!(v.count_kind_in_room("lab", "technician"), Ok(1));
    assert_eq!(v.count_kind_in_room("lab", "resident"), Ok(0));
    assert_eq!(v.count_kind_in_room("lab", "no-such-kind"), Ok(0));
    let err = v.count_kind_in_room("attic", "nurse").expect_err("no room");
    assert!(err.contains("attic"), "{err}");
    let here = Position { x: 1.0, y: 1.0 };
    assert_eq!(v.count_kind_within(here, 1.0, "nurse"), 1);
    assert_eq!(v.count_kind_within(here, 10.0, "nurse"), 2);
    assert_eq!(v.count_kind_within(here, 1.0, "technician"), 0);
    assert_eq!(v.count_kind_within(here, 2.5, "technician"), 1);
}

#[test]
fn a_robot_perceives_its_own_instance_of_a_per_robot_object() {
    let one = view("carrier-1")
        .object_state("locked_drawer")
        .expect("seen");
    assert_eq!(
        (one.state.as_str(), one.holder.as_deref()),
        ("closed", Some("carrier-1"))
    );
    let two = view("carrier-2")
        .object_state("locked_drawer")
        .expect("seen");
    assert_eq!(
        (two.state.as_str(), two.holder.as_deref()),
        ("open", Some("carrier-2"))
    );
    assert_eq!(two.position, Position { x: 8.0, y: 1.0 });
    let board = view("carrier-2").object_state("lab_status").expect("seen");
    assert_eq!(
        (board.state.as_str(), board.holder.as_deref()),
        ("arm-free", Some("lab"))
    );
    assert_eq!(board.position, Position { x: 2.0, y: 1.0 });
    assert_eq!(view("carrier-1").object_state("ghost"), None);
}

#[test]
fn act_is_sent_and_answered_by_its_sequence_number() {
    let v = view("carrier-1");
    assert_eq!(v.act("open", "locked_drawer"), CommandOutcome::Accepted);
    let sent = v.take_commands();
    assert_eq!(sent.len(), 1);
    let command = sent[0];
    assert_eq!(command.command_kind(), Some(CommandKind::Act));
    assert_eq!(
        (
            command.robot.as_str(),
            command.target.as_str(),
            command.object.as_str()
        ),
        ("carrier-1", "open", "locked_drawer")
    );
    assert_eq!(v.action(), ActionStatus::InProgress);
    // An answer to another command, or to another robot, is not this one's.
    v.absorb(&[
        event(EventKind::ActionDone, command.seq - 1, "carrier-1", ""),
        event(EventKind::ActionDone, command.seq, "carrier-2", ""),
    ]);
    assert_eq!(v.action(), ActionStatus::InProgress);
    v.absorb(&[event(EventKind::ActionDone, command.seq, "carrier-1", "")]);
    assert_eq!(v.action(), ActionStatus::Done);

    assert_eq!(v.act("open", "locked_drawer"), CommandOutcome::Accepted);
    let again = v.take_commands()[0];
    assert!(again.seq > command.seq, "a fresh sequence number");
    v.absorb(&[event(
        EventKind::ActionFailed,
        again.seq,
        "carrier-1",
        "drawer is open, not closed",
    )]);
    assert_eq!(
        v.action(),
        ActionStatus::Failed("drawer is open, not closed".into())
    );
}

#[test]
fn world_events_of_data_actions_reach_the_environment_of_every_robot() {
    let deposited = event(EventKind::Happened, 0, "carrier-2", "sample-deposited");
    let loaded = event(EventKind::Happened, 0, "carrier-1", "meal-loaded");
    for robot in ["carrier-1", "carrier-2"] {
        let environment = view(robot).absorb(&[deposited, loaded]);
        assert_eq!(environment, ["sample-deposited", "meal-loaded"], "{robot}");
    }
}

#[test]
fn the_motion_is_the_command_awaiting_its_answer() {
    use adaptask_protocol::Motion as Moves;
    let v = view("carrier-1");
    v.set_map(Map {
        places: [(
            "kitchen".to_string(),
            adaptask_mission::map::Place { x: 1.0, y: 1.0 },
        )]
        .into(),
        ..Map::default()
    });
    assert_eq!(v.motion(), Moves::None);
    assert_eq!(v.go_to_place("kitchen"), CommandOutcome::Accepted);
    let drive = v.take_commands()[0];
    assert_eq!(
        v.motion(),
        Moves::DrivesTo {
            place: "kitchen".into()
        }
    );
    assert_eq!(v.act("open", "locked_drawer"), CommandOutcome::Accepted);
    let act = v.take_commands()[0];
    assert_eq!(
        v.motion(),
        Moves::Acts {
            action: "open".into(),
            object: "locked_drawer".into()
        },
        "the action is awaited first"
    );
    v.absorb(&[event(EventKind::ActionDone, act.seq, "carrier-1", "")]);
    assert_eq!(
        v.motion(),
        Moves::DrivesTo {
            place: "kitchen".into()
        }
    );
    v.absorb(&[event(EventKind::Arrived, drive.seq, "carrier-1", "")]);
    assert_eq!(v.motion(), Moves::None);
    assert_eq!(
        v.go_to_point(Position { x: 2.5, y: -1.0 }),
        CommandOutcome::Accepted
    );
    assert_eq!(v.motion(), Moves::DrivesToPoint { x: 2.5, y: -1.0 });
    v.halt();
    assert_eq!(v.motion(), Moves::None, "stopped");
}

#[test]
fn an_unanswered_command_is_sent_again_with_its_number_until_answered() {
    let v = view("carrier-1");
    assert_eq!(v.act("open", "locked_drawer"), CommandOutcome::Accepted);
    let act = v.take_commands()[0];
    let every = (super::RESEND_S / 0.05).ceil() as u64;
    let at = |step: u64| WorldState { step, ..world() };
    // World step 40 when sent: not again before 40 + every.
    v.receive(&at(40 + every - 1));
    assert!(v.take_commands().is_empty(), "too early to send again");
    v.receive(&at(40 + every));
    assert_eq!(
        v.take_commands(),
        vec![act],
        "the same command, same number"
    );
    v.receive(&at(40 + every + 1));
    assert!(
        v.take_commands().is_empty(),
        "again only after another wait"
    );
    v.absorb(&[event(EventKind::ActionDone, act.seq, "carrier-1", "")]);
    v.receive(&at(40 + 3 * every));
    assert!(v.take_commands().is_empty(), "answered: never again");
    assert_eq!(v.action(), ActionStatus::Done);
}
