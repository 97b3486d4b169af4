//! `skill-unfold-bed-table`: unfold the object (parameter `object`, e.g.
//! `bed_table`) at the place (parameter `place`, e.g. `bed_side`).

use super::{ActionProgress, SkillLogic};
use crate::env::{Param, SkillEnv, Status};
use crate::params;

/// State of an unfold.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Unfold(pub ActionProgress);

impl SkillLogic for Unfold {
    fn start(env: &mut dyn SkillEnv, params: &[Param]) -> (Self, Status) {
        let args = params::required(params, "object")
            .and_then(|o| Ok((o, params::required(params, "place")?)));
        let (progress, status) = match args {
            Ok((object, place)) => {
                let outcome = env.unfold(object, place);
                ActionProgress::issued(env, &format!("unfold `{object}` at `{place}`"), outcome)
            }
            Err(e) => ActionProgress::invalid(env, &e),
        };
        (Self(progress), status)
    }

    fn tick(&mut self, env: &mut dyn SkillEnv) -> Status {
        self.0.tick(env)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::env::Action;
    use crate::skills::test_env::{Robot, params};

    #[test]
    fn unfolds_then_succeeds() {
        let mut r = Robot::default();
        let p = params(&[("object", "bed_table"), ("place", "bed_side")]);
        let (mut s, st) = Unfold::start(&mut r, &p);
        assert_eq!(
            (st, r.commands.clone()),
            (
                Status::Running,
                vec!["unfold bed_table bed_side".to_string()]
            )
        );
        r.action = Some(Action::Done);
        assert_eq!(s.tick(&mut r), Status::Success);
    }

    #[test]
    fn refused_unfold_fails() {
        let mut r = Robot {
            refuse: Some("no arm".into()),
            ..Robot::default()
        };
        let p = params(&[("object", "bed_table"), ("place", "bed_side")]);
        assert_eq!(Unfold::start(&mut r, &p).1, Status::Failure);
    }
}
