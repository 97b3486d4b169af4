//! One state machine per skill plugin. A skill is started with its task's
//! parameters, then ticked until it returns success or failure (behaviour-tree
//! action-node semantics); `halt` stops it early.
//!
//! Building blocks, shared by several plugins:
//!
//! - [`at_place`] — drive to a place, then do an object action there
//! - [`act`] — start a data action `act(verb, object)` and wait for the world's answer
//! - [`wait_object`] — wait until an object's state or holder is as wanted, with a time limit
//! - [`presence`] — wait until a person (anyone, or of a kind) is within a radius
//! - [`talk`] — wait for a listener, talk for a while, note it
//! - [`clock`] — timeouts and time stamps in simulation time
//!
//! Plugins (the guest `skill-<name>` runs the type named here):
//!
//! - [`navigate`] — `skill-navigate`
//! - [`wait_tray`] — `skill-wait-tray` (`wait_tray_loaded` / `wait_tray_empty`)
//! - [`pick_place`] — `skill-pick-place` (the meal: `pick_from_tray` /
//!   `place_on_table`; a data object: `act(pick | place, object)`)
//! - [`unfold`] — `skill-unfold-bed-table`
//! - [`call_robot`] — `skill-call-robot`
//! - [`operate_drawer`] — `skill-operate-drawer` (open when closed, else close)
//! - [`waits`] — `skill-wait-drawer`, `skill-monitor-intake`
//! - [`meet`] — `skill-recognize-face`, `skill-authenticate-person`
//! - [`talk`] — `skill-speak`, `skill-converse`
//! - [`record`] — `skill-log-event`, `skill-query-admin-db`,
//!   `skill-query-lab-status`, `skill-check-availability`
//! - [`actions`] — the one-action plugins (`skill-dispense-pills`, ...) and
//!   `skill-measure-vital-sign`
//!
//! Every failure path logs its reason last: the guest reports the last line
//! logged as the run's failure reason.

pub mod act;
pub mod actions;
pub mod at_place;
pub mod call_robot;
pub mod clock;
pub mod meet;
pub mod navigate;
pub mod operate_drawer;
pub mod pick_place;
pub mod presence;
pub mod record;
pub mod talk;
pub mod unfold;
pub mod wait_object;
pub mod wait_tray;
pub mod waits;

use crate::env::{Action, Outcome, Param, SkillEnv, Status};

/// A skill's behaviour: what happens on start, on each tick and on halt.
pub trait SkillLogic: Sized {
    /// Starts the skill; returns its state and the status after starting.
    fn start(env: &mut dyn SkillEnv, params: &[Param]) -> (Self, Status);
    /// Advances the skill by one tick.
    fn tick(&mut self, env: &mut dyn SkillEnv) -> Status;
    /// Stops the skill early.
    fn halt(&mut self, env: &mut dyn SkillEnv) {
        env.stop();
    }
}

/// A skill that issues one object action (pick, place, unfold) and then waits
/// for the action status to report done or failed.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum ActionProgress {
    /// The command was accepted; waiting for the action to finish.
    Waiting,
    /// The skill finished with this status.
    Finished(Status),
}

impl ActionProgress {
    /// The state after a command was issued, logging a refusal.
    pub fn issued(env: &mut dyn SkillEnv, what: &str, outcome: Outcome) -> (Self, Status) {
        match outcome {
            Outcome::Accepted => (Self::Waiting, Status::Running),
            Outcome::Refused(reason) => {
                env.log(&format!("{what} refused: {reason}"));
                (Self::Finished(Status::Failure), Status::Failure)
            }
        }
    }

    /// A skill that cannot start (bad parameters): logs why and fails.
    pub fn invalid(env: &mut dyn SkillEnv, reason: &str) -> (Self, Status) {
        env.log(reason);
        (Self::Finished(Status::Failure), Status::Failure)
    }

    /// Reads the action status once.
    pub fn tick(&mut self, env: &mut dyn SkillEnv) -> Status {
        if let Self::Finished(status) = self {
            return *status;
        }
        let status = match env.action() {
            Action::Done => Status::Success,
            Action::Failed(reason) => {
                env.log(&format!("action failed: {reason}"));
                Status::Failure
            }
            Action::Idle | Action::InProgress => return Status::Running,
        };
        *self = Self::Finished(status);
        status
    }
}

#[cfg(test)]
pub(crate) mod test_env;
