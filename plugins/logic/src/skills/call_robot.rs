//! `skill-call-robot`: ask the robot playing the role named by the `role`
//! parameter to come; succeeds once the call is accepted. The call is also
//! recorded in the knowledge base under `call.<role>` = this robot's id.

use super::SkillLogic;
use crate::env::{Outcome, Param, SkillEnv, Status};
use crate::params;

/// State of a call (it finishes on start).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct CallRobot(pub Status);

impl SkillLogic for CallRobot {
    fn start(env: &mut dyn SkillEnv, params: &[Param]) -> (Self, Status) {
        let role = match params::required(params, "role") {
            Ok(r) => r,
            Err(e) => {
                env.log(&e);
                return (Self(Status::Failure), Status::Failure);
            }
        };
        let reason = params::optional(params, "reason").unwrap_or("assistance requested");
        let status = match env.call_robot(role, reason) {
            Outcome::Accepted => {
                let me = env.robot_id();
                env.set_knowledge(&format!("call.{role}"), &me);
                Status::Success
            }
            Outcome::Refused(why) => {
                env.log(&format!("call to `{role}` refused: {why}"));
                Status::Failure
            }
        };
        (Self(status), status)
    }

    fn tick(&mut self, _env: &mut dyn SkillEnv) -> Status {
        self.0
    }

    fn halt(&mut self, _env: &mut dyn SkillEnv) {}
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::skills::test_env::{Robot, params};

    #[test]
    fn accepted_call_succeeds_and_is_recorded() {
        let mut r = Robot::default();
        let (mut s, st) = CallRobot::start(&mut r, &params(&[("role", "assistant_robot")]));
        assert_eq!(st, Status::Success);
        assert_eq!(s.tick(&mut r), Status::Success);
        assert_eq!(
            r.facts.get("call.assistant_robot").map(String::as_str),
            Some("carrier-1")
        );
    }

    #[test]
    fn refused_or_roleless_call_fails() {
        let mut r = Robot {
            refuse: Some("no such role".into()),
            ..Robot::default()
        };
        assert_eq!(
            CallRobot::start(&mut r, &params(&[("role", "x")])).1,
            Status::Failure
        );
        assert_eq!(CallRobot::start(&mut r, &[]).1, Status::Failure);
    }
}
