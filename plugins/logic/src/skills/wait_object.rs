//! Waiting until a condition on a named object's perceived state or holder
//! holds, with a time limit. An object that is not perceived has no state
//! and no holder.

use super::clock::{Timeout, secs};
use crate::env::{ObjectInfo, SkillEnv, Status};

/// What to wait for.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Condition {
    /// The object's holder is this robot.
    HeldByMe,
    /// The object's holder is not this robot (or the object is not perceived).
    NotHeldByMe,
    /// The object is in this state.
    InState(String),
}

impl Condition {
    fn holds(&self, object: Option<&ObjectInfo>, me: &str) -> bool {
        let held_by_me = object.is_some_and(|o| o.holder.as_deref() == Some(me));
        match self {
            Self::HeldByMe => held_by_me,
            Self::NotHeldByMe => !held_by_me,
            Self::InState(state) => object.is_some_and(|o| &o.state == state),
        }
    }

    /// What is awaited, for the timeout's reason.
    fn describe(&self, object: &str, me: &str) -> String {
        match self {
            Self::HeldByMe => format!("`{object}` to be held by {me}"),
            Self::NotHeldByMe => format!("`{object}` to leave {me}"),
            Self::InState(state) => format!("`{object}` to be {state}"),
        }
    }
}

/// Describes what the object is now, for the timeout's reason.
fn now_is(object: Option<&ObjectInfo>) -> String {
    match object {
        None => "it is not perceived".into(),
        Some(o) => match &o.holder {
            Some(h) => format!("it is {}, held by {h}", o.state),
            None => format!("it is {}", o.state),
        },
    }
}

/// A wait on an object.
#[derive(Debug, Clone, PartialEq)]
pub enum WaitObject {
    /// Waiting.
    Waiting {
        /// The object watched.
        object: String,
        /// What is awaited.
        condition: Condition,
        /// The time limit.
        timeout: Timeout,
    },
    /// Finished with this status.
    Finished(Status),
}

impl WaitObject {
    /// Starts waiting (and checks at once: a condition that already holds succeeds).
    pub fn start(
        env: &mut dyn SkillEnv,
        object: &str,
        condition: Condition,
        timeout: Timeout,
    ) -> (Self, Status) {
        let mut state = Self::Waiting {
            object: object.into(),
            condition,
            timeout,
        };
        let status = state.tick(env);
        (state, status)
    }

    /// Checks the condition once; fails after the time limit, naming what
    /// was awaited and what the object is.
    pub fn tick(&mut self, env: &mut dyn SkillEnv) -> Status {
        let Self::Waiting {
            object,
            condition,
            timeout,
        } = self
        else {
            let Self::Finished(status) = self else {
                unreachable!("two variants")
            };
            return *status;
        };
        let me = env.robot_id();
        let seen = env.object_state(object);
        let status = if condition.holds(seen.as_ref(), &me) {
            Status::Success
        } else if timeout.expired(env) {
            env.log(&format!(
                "timed out after {} s waiting for {} ({})",
                secs(timeout.seconds),
                condition.describe(object, &me),
                now_is(seen.as_ref())
            ));
            Status::Failure
        } else {
            return Status::Running;
        };
        *self = Self::Finished(status);
        status
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::skills::test_env::Robot;

    fn limit(seconds: f64) -> Timeout {
        Timeout {
            seconds,
            until: seconds,
        }
    }

    #[test]
    fn held_by_me_and_not_held_by_me() {
        let mut r = Robot::default();
        r.put("prescription", "in-drawer", Some("pharmacy"));
        let (mut s, st) =
            WaitObject::start(&mut r, "prescription", Condition::HeldByMe, limit(60.0));
        assert_eq!(st, Status::Running);
        r.put("prescription", "in-drawer", Some("carrier-1"));
        assert_eq!(s.tick(&mut r), Status::Success);

        let (mut s, st) =
            WaitObject::start(&mut r, "prescription", Condition::NotHeldByMe, limit(60.0));
        assert_eq!(st, Status::Running);
        r.objects.clear();
        assert_eq!(
            s.tick(&mut r),
            Status::Success,
            "gone from the world = not held"
        );
    }

    #[test]
    fn in_state_succeeds_at_once_when_it_already_holds() {
        let mut r = Robot::default();
        r.put("prescription", "taken", None);
        let c = Condition::InState("taken".into());
        assert_eq!(
            WaitObject::start(&mut r, "prescription", c, limit(1.0)).1,
            Status::Success
        );
    }

    #[test]
    fn times_out_naming_what_it_awaited_and_saw() {
        let mut r = Robot::default();
        r.put("prescription", "dispensed", Some("inpatient"));
        let c = Condition::InState("taken".into());
        let (mut s, _) = WaitObject::start(&mut r, "prescription", c, limit(600.0));
        r.time = 600.0;
        assert_eq!(s.tick(&mut r), Status::Running);
        r.time = 600.05;
        assert_eq!(s.tick(&mut r), Status::Failure);
        assert_eq!(
            r.logs.last().map(String::as_str),
            Some(
                "timed out after 600 s waiting for `prescription` to be taken (it is dispensed, held by inpatient)"
            )
        );
        assert_eq!(s.tick(&mut r), Status::Failure);

        let (mut s, _) = WaitObject::start(&mut r, "glass", Condition::HeldByMe, limit(1.0));
        r.time = 700.0;
        assert_eq!(s.tick(&mut r), Status::Failure);
        assert!(
            r.logs
                .last()
                .expect("logged")
                .ends_with("(it is not perceived)")
        );
    }
}
