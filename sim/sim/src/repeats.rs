//! Commands received again: a robot host sends a navigation or an action
//! again when no answer came (its command or the answer may have been lost,
//! e.g. with a Zenoh router that restarted), so the simulator applies each
//! command once and answers a repeat with the answer it gave, if any.
//!
//! Commands are told apart by their robot and sequence number. A robot's
//! link [`CommandKind::Hello`] starts it afresh (a restarted robot host
//! numbers its commands from the start again).

use std::collections::{BTreeMap, VecDeque};

use adaptask_sim_ipc::{CommandKind, RobotCommand, SimEvent};

/// How many of a robot's latest commands are remembered.
const REMEMBERED: usize = 64;

/// One robot's latest answered-once commands and their answers.
#[derive(Debug, Default)]
struct Seen {
    /// Sequence numbers applied, oldest first.
    order: VecDeque<u64>,
    /// Sequence number → the events that answered it so far.
    answers: BTreeMap<u64, Vec<SimEvent>>,
}

/// The commands applied, per robot.
#[derive(Debug, Default)]
pub(crate) struct Repeats {
    robots: BTreeMap<String, Seen>,
}

/// Whether a command of `kind` is applied once and answered (the ones a
/// robot host sends again).
fn once(kind: Option<CommandKind>) -> bool {
    matches!(
        kind,
        Some(CommandKind::GoToPlace | CommandKind::GoToPoint | CommandKind::Act)
    )
}

impl Repeats {
    /// Notes `command`; if it was applied before, the answers it got (empty:
    /// still going on), and it must not be applied again.
    pub(crate) fn repeat(&mut self, command: &RobotCommand) -> Option<Vec<SimEvent>> {
        let robot = command.robot.as_str();
        let kind = command.command_kind();
        if kind == Some(CommandKind::Hello) {
            self.robots.remove(robot);
            return None;
        }
        if !once(kind) {
            return None;
        }
        let seen = self.robots.entry(robot.to_string()).or_default();
        if let Some(answers) = seen.answers.get(&command.seq) {
            return Some(answers.clone());
        }
        seen.order.push_back(command.seq);
        seen.answers.insert(command.seq, Vec::new());
        if seen.order.len() > REMEMBERED
            && let Some(oldest) = seen.order.pop_front()
        {
            seen.answers.remove(&oldest);
        }
        None
    }

    /// Notes an event the simulator produced, as the answer of its command.
    pub(crate) fn answered(&mut self, event: &SimEvent) {
        if let Some(answers) = self
            .robots
            .get_mut(event.robot.as_str())
            .and_then(|seen| seen.answers.get_mut(&event.seq))
        {
            answers.push(*event);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use adaptask_sim_ipc::{Detail, EventKind, Name};

    fn arrived(robot: &str, seq: u64) -> SimEvent {
        SimEvent {
            step: 7,
            seq,
            robot: Name::new(robot).expect("a name"),
            detail: Detail::new(""),
            kind: EventKind::Arrived.code(),
            status: 0,
            reserved: [0; 6],
        }
    }

    #[test]
    fn a_repeat_is_not_applied_again_and_gets_the_answer_given() {
        let mut repeats = Repeats::default();
        let go = RobotCommand::new(1000, "r1", CommandKind::GoToPlace, "kitchen", 0.0, 0.0);
        assert_eq!(repeats.repeat(&go), None, "the first time it applies");
        assert_eq!(
            repeats.repeat(&go),
            Some(Vec::new()),
            "going on: no answer yet"
        );
        repeats.answered(&arrived("r1", 1000));
        assert_eq!(repeats.repeat(&go), Some(vec![arrived("r1", 1000)]));
        // Another robot's command of the same number is its own.
        let theirs = RobotCommand::new(1000, "r2", CommandKind::GoToPlace, "kitchen", 0.0, 0.0);
        assert_eq!(repeats.repeat(&theirs), None);
    }

    #[test]
    fn a_hello_starts_a_robot_afresh_and_velocities_always_apply() {
        let mut repeats = Repeats::default();
        let go = RobotCommand::new(1000, "r1", CommandKind::GoToPlace, "kitchen", 0.0, 0.0);
        assert_eq!(repeats.repeat(&go), None);
        let hello = RobotCommand::new(1, "r1", CommandKind::Hello, "", 0.0, 0.0);
        assert_eq!(repeats.repeat(&hello), None);
        assert_eq!(
            repeats.repeat(&go),
            None,
            "a restarted host's first command"
        );
        let drive = RobotCommand::new(1001, "r1", CommandKind::Velocity, "", 0.1, 0.0);
        assert_eq!(repeats.repeat(&drive), None);
        assert_eq!(repeats.repeat(&drive), None);
    }

    #[test]
    fn only_the_latest_commands_are_remembered() {
        let mut repeats = Repeats::default();
        for seq in 0..(REMEMBERED as u64 + 10) {
            let act = RobotCommand::act(seq, "r1", "pick", "meal");
            assert_eq!(repeats.repeat(&act), None);
        }
        assert_eq!(repeats.robots["r1"].answers.len(), REMEMBERED);
    }
}
