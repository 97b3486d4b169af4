//! `skill-navigate`: go to the place named by the `place` parameter; success
//! on arrival, failure when navigation fails or the goal is refused.

use super::SkillLogic;
use crate::env::{Navigation, Outcome, Param, SkillEnv, Status};
use crate::params;

/// State of a navigation.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Navigate {
    /// The goal was accepted; waiting for arrival.
    Moving,
    /// Finished with this status.
    Finished(Status),
}

impl SkillLogic for Navigate {
    fn start(env: &mut dyn SkillEnv, params: &[Param]) -> (Self, Status) {
        let place = match params::required(params, "place") {
            Ok(p) => p,
            Err(e) => {
                env.log(&e);
                return (Self::Finished(Status::Failure), Status::Failure);
            }
        };
        match env.go_to_place(place) {
            Outcome::Accepted => (Self::Moving, Status::Running),
            Outcome::Refused(reason) => {
                env.log(&format!("navigation to `{place}` refused: {reason}"));
                (Self::Finished(Status::Failure), Status::Failure)
            }
        }
    }

    fn tick(&mut self, env: &mut dyn SkillEnv) -> Status {
        if let Self::Finished(s) = self {
            return *s;
        }
        let status = match env.navigation() {
            Navigation::Arrived => Status::Success,
            Navigation::Failed(reason) => {
                env.log(&format!("navigation failed: {reason}"));
                Status::Failure
            }
            Navigation::Idle | Navigation::Moving => return Status::Running,
        };
        *self = Self::Finished(status);
        status
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::skills::test_env::{Robot, params};

    #[test]
    fn runs_until_arrival() {
        let mut r = Robot::default();
        let (mut s, st) = Navigate::start(&mut r, &params(&[("place", "kitchen")]));
        assert_eq!(st, Status::Running);
        assert_eq!(r.commands, ["go kitchen"]);
        r.navigation = Some(Navigation::Moving);
        assert_eq!(s.tick(&mut r), Status::Running);
        r.navigation = Some(Navigation::Arrived);
        assert_eq!(s.tick(&mut r), Status::Success);
    }

    #[test]
    fn fails_on_navigation_failure_refusal_or_missing_place() {
        let mut r = Robot::default();
        let (mut s, _) = Navigate::start(&mut r, &params(&[("place", "kitchen")]));
        r.navigation = Some(Navigation::Failed("blocked".into()));
        assert_eq!(s.tick(&mut r), Status::Failure);

        let mut r = Robot {
            refuse: Some("battery low".into()),
            ..Robot::default()
        };
        let (_, st) = Navigate::start(&mut r, &params(&[("place", "kitchen")]));
        assert_eq!(st, Status::Failure);
        assert!(r.logs[0].contains("battery low"));

        let mut r = Robot::default();
        let (_, st) = Navigate::start(&mut r, &[]);
        assert_eq!(st, Status::Failure);
        assert!(r.commands.is_empty());
    }

    #[test]
    fn halt_stops_the_robot() {
        let mut r = Robot::default();
        let (mut s, _) = Navigate::start(&mut r, &params(&[("place", "kitchen")]));
        s.halt(&mut r);
        assert_eq!(r.commands, ["go kitchen", "stop"]);
    }
}
