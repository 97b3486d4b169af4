//! Applying robot commands: navigation, velocity, stop, the meal's and bed
//! table's actions pick / place / unfold, and the data actions (`act`, see
//! [`crate::actions`]), each answered with an event.

use adaptask_sim_ipc::{CommandKind, EventKind, NavStatus, RobotCommand};

use crate::nav::dist;
use crate::world::{Meal, World};

/// Place where a robot stands to serve the patient table.
pub const TABLE_PLACE: &str = "patient_table";
/// Place where a robot stands beside the bed.
pub const BED_PLACE: &str = "bed_side";
/// Place where the kitchen assistant loads trays.
pub const KITCHEN_PLACE: &str = "kitchen";
/// How close a robot must be to the other robot (pick) or to the place (place / unfold), metres.
pub const ACTION_RANGE: f64 = 1.2;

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
        CommandKind::Pick | CommandKind::Place | CommandKind::Unfold => {
            match action(world, index, kind, command.target.as_str()) {
                Ok(()) => world.event(
                    EventKind::ActionDone,
                    index,
                    seq,
                    world.robots[index].status,
                    kind.as_str(),
                ),
                Err(reason) => {
                    tracing::debug!(robot, seq, action = kind.as_str(), reason, "action failed");
                    world.event(
                        EventKind::ActionFailed,
                        index,
                        seq,
                        world.robots[index].status,
                        reason,
                    );
                }
            }
        }
    }
}

fn near_place(world: &World, index: usize, place: &str) -> Result<(), &'static str> {
    let Some(p) = world.map.places.get(place) else {
        return Err("place missing from map");
    };
    let r = &world.robots[index];
    if dist([r.x, r.y], [p.x, p.y]) > ACTION_RANGE {
        return Err("too far");
    }
    Ok(())
}

fn action(
    world: &mut World,
    index: usize,
    kind: CommandKind,
    target: &str,
) -> Result<(), &'static str> {
    if !world.robots[index].model.has_arm {
        return Err("robot has no arm");
    }
    match kind {
        CommandKind::Pick => {
            let Some(other) = world.robot_index(target) else {
                return Err("unknown robot");
            };
            if world.meal != Meal::OnTray(other) {
                return Err("no meal on that tray");
            }
            let (a, b) = (&world.robots[index], &world.robots[other]);
            if dist([a.x, a.y], [b.x, b.y]) > ACTION_RANGE {
                return Err("too far");
            }
            world.meal = Meal::Held(index);
            Ok(())
        }
        CommandKind::Place => {
            if world.meal != Meal::Held(index) {
                return Err("not holding the meal");
            }
            match target {
                "table" => {
                    near_place(world, index, TABLE_PLACE)?;
                    world.meal = Meal::OnTable;
                    Ok(())
                }
                "bed_table" => {
                    near_place(world, index, BED_PLACE)?;
                    if !world.bed_table_unfolded {
                        return Err("bed table is folded");
                    }
                    world.meal = Meal::OnBedTable;
                    Ok(())
                }
                _ => Err("unknown target"),
            }
        }
        CommandKind::Unfold => {
            near_place(world, index, BED_PLACE)?;
            if world.bed_table_unfolded {
                return Err("already unfolded");
            }
            world.bed_table_unfolded = true;
            Ok(())
        }
        _ => Err("not an action"),
    }
}
