//! `skill-unfold-bed-table`: drive to the place (parameter `place`, e.g.
//! `bed_side`), then unfold the object there (parameter `object`, e.g. `bed_table`).

use super::ActionProgress;
use super::SkillLogic;
use super::at_place::{AtPlace, PlaceAction};
use crate::env::{Param, SkillEnv, Status};
use crate::params;

/// State of an unfold.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Unfold(pub AtPlace);

impl SkillLogic for Unfold {
    fn start(env: &mut dyn SkillEnv, params: &[Param]) -> (Self, Status) {
        let args = params::required(params, "object")
            .and_then(|o| Ok((o, params::required(params, "place")?)));
        let (state, status) = match args {
            Ok((object, place)) => AtPlace::start(
                env,
                PlaceAction::Unfold {
                    object: object.into(),
                    place: place.into(),
                },
            ),
            Err(e) => {
                let (progress, status) = ActionProgress::invalid(env, &e);
                (AtPlace::Acting(progress), status)
            }
        };
        (Self(state), status)
    }

    fn tick(&mut self, env: &mut dyn SkillEnv) -> Status {
        self.0.tick(env)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::env::{Action, Navigation};
    use crate::skills::test_env::{Robot, params};

    #[test]
    fn drives_to_the_bed_unfolds_then_succeeds() {
        let mut r = Robot {
            navigation: Some(Navigation::Arrived),
            ..Robot::default()
        };
        let p = params(&[("object", "bed_table"), ("place", "bed_side")]);
        let (mut s, st) = Unfold::start(&mut r, &p);
        assert_eq!(st, Status::Running);
        assert_eq!(r.commands, ["go bed_side", "unfold bed_table bed_side"]);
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

    #[test]
    fn missing_place_fails() {
        let mut r = Robot::default();
        let p = params(&[("object", "bed_table")]);
        assert_eq!(Unfold::start(&mut r, &p).1, Status::Failure);
        assert!(r.commands.is_empty());
    }
}
