//! `skill-pick-place`: pick the object (parameter `object`) from the tray of
//! the robot holding it, or drive to a place (parameter `place`) and put the
//! object down there.
//!
//! The action comes from the parameter `action` (`pick` | `place`) or, when
//! absent, from the reserved `skill` parameter (`pick_from_tray` | `place_on_table`).

use super::at_place::{AtPlace, PlaceAction};
use super::{ActionProgress, SkillLogic};
use crate::env::{Param, SkillEnv, Status};
use crate::params;

/// State of a pick or place.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct PickPlace(pub AtPlace);

fn command(env: &mut dyn SkillEnv, params: &[Param]) -> Result<(AtPlace, Status), String> {
    let object = params::required(params, "object")?;
    match params::optional(params, "action").or(params::optional(params, "skill")) {
        Some("pick") | Some("pick_from_tray") => {
            let outcome = env.pick(object);
            let (progress, status) =
                ActionProgress::issued(env, &format!("pick `{object}`"), outcome);
            Ok((AtPlace::Acting(progress), status))
        }
        Some("place") | Some("place_on_table") => {
            let place = params::required(params, "place")?;
            Ok(AtPlace::start(
                env,
                PlaceAction::Place {
                    object: object.into(),
                    place: place.into(),
                },
            ))
        }
        Some(other) => Err(format!(
            "unknown action `{other}` (expected action = pick | place, or skill = pick_from_tray | place_on_table)"
        )),
        None => Err("missing parameter `action` (pick | place) or `skill`".into()),
    }
}

impl SkillLogic for PickPlace {
    fn start(env: &mut dyn SkillEnv, params: &[Param]) -> (Self, Status) {
        let (state, status) = command(env, params).unwrap_or_else(|e| {
            let (progress, status) = ActionProgress::invalid(env, &e);
            (AtPlace::Acting(progress), status)
        });
        (Self(state), status)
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
    fn pick_by_skill_name_then_done() {
        let mut r = Robot::default();
        let (mut s, st) = PickPlace::start(
            &mut r,
            &params(&[("object", "meal"), ("skill", "pick_from_tray")]),
        );
        assert_eq!(st, Status::Running);
        assert_eq!(r.commands, ["pick meal"]);
        r.action = Some(Action::InProgress);
        assert_eq!(s.tick(&mut r), Status::Running);
        r.action = Some(Action::Done);
        assert_eq!(s.tick(&mut r), Status::Success);
        assert_eq!(s.tick(&mut r), Status::Success);
    }

    #[test]
    fn place_needs_a_place_and_reports_failure() {
        let mut r = Robot::default();
        let p = params(&[
            ("object", "meal"),
            ("action", "place"),
            ("place", "patient_table"),
        ]);
        r.navigation = Some(crate::env::Navigation::Arrived);
        let (mut s, _) = PickPlace::start(&mut r, &p);
        assert_eq!(r.commands, ["go patient_table", "place meal patient_table"]);
        r.action = Some(Action::Failed("dropped".into()));
        assert_eq!(s.tick(&mut r), Status::Failure);

        let (_, st) = PickPlace::start(&mut r, &params(&[("object", "meal"), ("action", "place")]));
        assert_eq!(st, Status::Failure);
        assert!(r.logs.last().expect("logged").contains("`place`"));
    }
}
