//! Applying robot commands: navigation, velocity, stop and the data actions
//! (`act`, see [`crate::actions`]), each answered with an event.

use adaptask_sim_ipc::{CommandKind, EventKind, NavStatus, RobotCommand};

use crate::world::World;

pub(crate) fn apply(world: &mut World, command: &RobotCommand) {
    let robot = command.robot.as_str();
    let Some(index) = world.robot_index(robot) else {
        tracing::warn!(robot, seq = command.seq, "command rejected: unknown robot");
        world.event(
            EventKind::Rejected,
            usize::MAX,
            command.seq,
            NavStatus::Idle,
            "unknown robot",
        );
        return;
    };
    let Some(kind) = command.command_kind() else {
        tracing::warn!(
            robot,
            seq = command.seq,
            code = command.kind,
            "command rejected: unknown kind"
        );
        world.event(
            EventKind::Rejected,
            index,
            command.seq,
            NavStatus::Idle,
            "unknown command",
        );
        return;
    };
    let seq = command.seq;
    match kind {
        CommandKind::Hello => {
            world.event(EventKind::Hello, index, seq, world.robots[index].status, "");
        }
        // A lock-step acknowledgement is the server's business (`Server::wait_step_done`).
        CommandKind::StepDone => {}
        CommandKind::GoToPlace => {
            let place = command.target.as_str();
            match world.map.places.get(place).copied() {
                Some(p) => world.navigate(index, p.x, p.y, seq),
                None => {
                    tracing::warn!(robot, seq, place, "navigation failed: unknown place");
                    world.robots[index].status = NavStatus::UnknownPlace;
                    world.event(
                        EventKind::NavFailed,
                        index,
                        seq,
                        NavStatus::UnknownPlace,
                        "unknown place",
                    );
                }
            }
        }
        CommandKind::GoToPoint => world.navigate(index, command.x, command.y, seq),
        CommandKind::Velocity => {
            world.set_velocity(index, command.x, command.y);
            world.event(
                EventKind::ActionDone,
                index,
                seq,
                NavStatus::Teleoperated,
                kind.as_str(),
            );
        }
        CommandKind::Stop => {
            world.stop(index);
            world.event(
                EventKind::ActionDone,
                index,
                seq,
                NavStatus::Idle,
                kind.as_str(),
            );
        }
        // Data actions (map.yaml `actions:`): see `crate::actions`.
        CommandKind::Act => {
            world.start_act(index, seq, command.target.as_str(), command.object.as_str());
        }
    }
}
