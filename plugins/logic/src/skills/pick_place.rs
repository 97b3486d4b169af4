//! `skill-pick-place`.
//!
//! The meal (parameter `object` = `meal`): pick it from the tray of the robot
//! holding it, or drive to a place (parameter `place`) and put it down there,
//! with the WIT's `pick` / `place` (the robot host takes the map's actions
//! `pick` and `place…` near that place for them).
//! The action comes from the parameter `action` (`pick` | `place`) or, when
//! absent, from the reserved `skill` parameter (`pick_from_tray` | `place_on_table`).
//!
//! Any other object is a data object of the map: `act(pick, object)` when the
//! mission's skill name starts with `pick` (`pick_sample`), `act(place,
//! object)` when it starts with `place` (`place_in_drawer`); the parameter
//! `action` names the verb instead. No navigation: the task before it brings
//! the robot where the map's action wants it.

use super::act::Act;
use super::at_place::{AtPlace, PlaceAction};
use super::{ActionProgress, SkillLogic};
use crate::env::{Param, SkillEnv, Status};
use crate::params;

/// The object picked and placed with the WIT's `pick` / `place` (food delivery's meal).
pub const MEAL: &str = "meal";

/// State of a pick or place.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum PickPlace {
    /// The meal: the built-in pick and place.
    Meal(AtPlace),
    /// A data object: `act(verb, object)`.
    Data(Act),
}

/// The verb for a data object: `action`, else from the skill name's start.
fn data_verb(params: &[Param]) -> Result<&str, String> {
    if let Some(verb) = params::optional(params, "action") {
        return Ok(verb);
    }
    match params::optional(params, "skill") {
        Some(skill) if skill.starts_with("pick") => Ok("pick"),
        Some(skill) if skill.starts_with("place") => Ok("place"),
        Some(other) => Err(format!(
            "cannot tell pick from place by the skill `{other}` (a skill name starting with pick or place, or parameter action)"
        )),
        None => Err("missing parameter `action` or `skill`".into()),
    }
}

fn meal_command(env: &mut dyn SkillEnv, params: &[Param]) -> Result<(AtPlace, Status), String> {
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
        match params::optional(params, "object") {
            Some(object) if object != MEAL => {
                let (act, status) = match data_verb(params) {
                    Ok(verb) => Act::start(env, verb, object),
                    Err(e) => Act::invalid(env, &e),
                };
                (Self::Data(act), status)
            }
            _ => {
                let (state, status) = meal_command(env, params).unwrap_or_else(|e| {
                    let (progress, status) = ActionProgress::invalid(env, &e);
                    (AtPlace::Acting(progress), status)
                });
                (Self::Meal(state), status)
            }
        }
    }

    fn tick(&mut self, env: &mut dyn SkillEnv) -> Status {
        match self {
            Self::Meal(state) => state.tick(env),
            Self::Data(act) => act.tick(env),
        }
    }

    fn halt(&mut self, env: &mut dyn SkillEnv) {
        if let Self::Meal(_) = self {
            env.stop();
        }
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

    #[test]
    fn data_objects_act_by_the_skill_name() {
        let mut r = Robot::default();
        let pick = params(&[("object", "sample"), ("skill", "pick_sample")]);
        let (mut s, st) = PickPlace::start(&mut r, &pick);
        assert_eq!(st, Status::Running);
        r.action = Some(Action::Done);
        assert_eq!(s.tick(&mut r), Status::Success);
        let place = params(&[("object", "prescription"), ("skill", "place_in_drawer")]);
        PickPlace::start(&mut r, &place);
        let take = params(&[
            ("object", "prescription"),
            ("skill", "pick_medicine"),
            ("action", "take"),
        ]);
        PickPlace::start(&mut r, &take);
        assert_eq!(
            r.commands,
            [
                "act pick sample",
                "act place prescription",
                "act take prescription"
            ],
            "no navigation for data objects"
        );
    }

    #[test]
    fn data_objects_need_a_pick_or_place_skill_and_report_the_worlds_reason() {
        let mut r = Robot::default();
        let p = params(&[("object", "sample"), ("skill", "grab_sample")]);
        assert_eq!(PickPlace::start(&mut r, &p).1, Status::Failure);
        assert!(r.logs.last().expect("logged").contains("grab_sample"));
        assert!(r.commands.is_empty());

        let p = params(&[("object", "sample"), ("skill", "pick_sample")]);
        let (mut s, _) = PickPlace::start(&mut r, &p);
        r.action = Some(Action::Failed("locked_drawer is closed, not open".into()));
        assert_eq!(s.tick(&mut r), Status::Failure);
        assert_eq!(
            r.logs.last().map(String::as_str),
            Some("`pick` on `sample` failed: locked_drawer is closed, not open")
        );
        s.halt(&mut r);
        assert!(!r.commands.contains(&"stop".to_string()), "nothing to stop");
    }
}
