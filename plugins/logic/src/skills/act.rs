//! Data actions: start `act(verb, object)` (a `by: robot` action of the
//! mission's map) and wait for the world's answer through
//! [`SkillEnv::action`]: done is success, failed is failure with the world's
//! reason (e.g. "locked_drawer is open, not closed").
//!
//! [`ActSkill`] is a whole skill plugin of this kind: parameter `object`
//! (required) and `action` (the verb, overriding the plugin's default
//! [`Verb::VERB`]).

use std::marker::PhantomData;

use super::SkillLogic;
use crate::env::{Action, Outcome, Param, SkillEnv, Status};
use crate::params;

/// One data action under way.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Act {
    /// Accepted; waiting for the world's answer.
    Waiting {
        /// The action's name.
        verb: String,
        /// The object acted on.
        object: String,
    },
    /// Finished with this status.
    Finished(Status),
}

impl Act {
    /// Starts `act(verb, object)`; a refusal fails at once, naming both.
    pub fn start(env: &mut dyn SkillEnv, verb: &str, object: &str) -> (Self, Status) {
        match env.act(verb, object) {
            Outcome::Accepted => (
                Self::Waiting {
                    verb: verb.into(),
                    object: object.into(),
                },
                Status::Running,
            ),
            Outcome::Refused(reason) => {
                env.log(&format!("`{verb}` on `{object}` refused: {reason}"));
                (Self::Finished(Status::Failure), Status::Failure)
            }
        }
    }

    /// A skill that cannot act (bad parameters): logs why and fails.
    pub fn invalid(env: &mut dyn SkillEnv, reason: &str) -> (Self, Status) {
        env.log(reason);
        (Self::Finished(Status::Failure), Status::Failure)
    }

    /// Reads the action's progress once.
    pub fn tick(&mut self, env: &mut dyn SkillEnv) -> Status {
        let Self::Waiting { verb, object } = self else {
            let Self::Finished(status) = self else {
                unreachable!("two variants")
            };
            return *status;
        };
        let status = match env.action() {
            Action::Done => Status::Success,
            Action::Failed(reason) => {
                env.log(&format!("`{verb}` on `{object}` failed: {reason}"));
                Status::Failure
            }
            Action::Idle | Action::InProgress => return Status::Running,
        };
        *self = Self::Finished(status);
        status
    }
}

/// The verb of the parameter `action`, else `default`.
pub fn verb<'a>(p: &'a [Param], default: &'a str) -> &'a str {
    params::optional(p, "action").unwrap_or(default)
}

/// The default action of an [`ActSkill`] plugin.
pub trait Verb {
    /// The action's name in the map, e.g. `dispense`.
    const VERB: &'static str;
}

/// A skill plugin that is one data action on the object named by the
/// parameter `object`: `act(action or V::VERB, object)`.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct ActSkill<V: Verb> {
    act: Act,
    verb: PhantomData<V>,
}

impl<V: Verb> SkillLogic for ActSkill<V> {
    fn start(env: &mut dyn SkillEnv, p: &[Param]) -> (Self, Status) {
        let (act, status) = match params::required(p, "object") {
            Ok(object) => Act::start(env, verb(p, V::VERB), object),
            Err(e) => Act::invalid(env, &e),
        };
        (
            Self {
                act,
                verb: PhantomData,
            },
            status,
        )
    }

    fn tick(&mut self, env: &mut dyn SkillEnv) -> Status {
        self.act.tick(env)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::skills::test_env::{Robot, params};

    struct Scan;
    impl Verb for Scan {
        const VERB: &'static str = "scan";
    }

    #[test]
    fn acts_then_waits_for_done() {
        let mut r = Robot::default();
        let (mut s, st) = ActSkill::<Scan>::start(&mut r, &params(&[("object", "sample")]));
        assert_eq!(st, Status::Running);
        assert_eq!(r.commands, ["act scan sample"]);
        assert_eq!(s.tick(&mut r), Status::Running, "no answer yet");
        r.action = Some(Action::InProgress);
        assert_eq!(s.tick(&mut r), Status::Running);
        r.action = Some(Action::Done);
        assert_eq!(s.tick(&mut r), Status::Success);
        r.action = Some(Action::Failed("late".into()));
        assert_eq!(s.tick(&mut r), Status::Success, "finished stays finished");
    }

    #[test]
    fn the_action_parameter_overrides_the_verb() {
        let mut r = Robot::default();
        let p = params(&[("object", "sample"), ("action", "rescan")]);
        ActSkill::<Scan>::start(&mut r, &p);
        assert_eq!(r.commands, ["act rescan sample"]);
    }

    #[test]
    fn failure_carries_the_worlds_reason() {
        let mut r = Robot::default();
        let (mut s, _) = ActSkill::<Scan>::start(&mut r, &params(&[("object", "sample")]));
        r.action = Some(Action::Failed("sample is with-nurse, not in-drawer".into()));
        assert_eq!(s.tick(&mut r), Status::Failure);
        assert_eq!(
            r.logs.last().map(String::as_str),
            Some("`scan` on `sample` failed: sample is with-nurse, not in-drawer")
        );
    }

    #[test]
    fn refusal_or_missing_object_fails_at_once() {
        let mut r = Robot {
            refuse: Some("no such action".into()),
            ..Robot::default()
        };
        let (_, st) = ActSkill::<Scan>::start(&mut r, &params(&[("object", "sample")]));
        assert_eq!(st, Status::Failure);
        assert_eq!(
            r.logs.last().map(String::as_str),
            Some("`scan` on `sample` refused: no such action")
        );
        let mut r = Robot::default();
        let (mut s, st) = ActSkill::<Scan>::start(&mut r, &[]);
        assert_eq!((st, s.tick(&mut r)), (Status::Failure, Status::Failure));
        assert!(r.commands.is_empty());
        assert!(r.logs.last().expect("logged").contains("`object`"));
    }
}
