//! An object action done at a place: drive to the place first, then act and
//! wait for the action to finish. `place_on_table` and `unfold_bed_table` use
//! it, so a mission task such as "put the meal on the table" includes the
//! approach, as in the paper's alternatives.

use super::ActionProgress;
use crate::env::{Navigation, Outcome, SkillEnv, Status};

/// The object action to do on arrival.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum PlaceAction {
    /// Place `object` on the surface at `place`.
    Place {
        /// The object held.
        object: String,
        /// Where to put it.
        place: String,
    },
    /// Unfold `object` at `place`.
    Unfold {
        /// The object to unfold.
        object: String,
        /// Where it is.
        place: String,
    },
}

impl PlaceAction {
    fn place(&self) -> &str {
        match self {
            Self::Place { place, .. } | Self::Unfold { place, .. } => place,
        }
    }

    fn issue(&self, env: &mut dyn SkillEnv) -> (String, Outcome) {
        match self {
            Self::Place { object, place } => (
                format!("place `{object}` on `{place}`"),
                env.place(object, place),
            ),
            Self::Unfold { object, place } => (
                format!("unfold `{object}` at `{place}`"),
                env.unfold(object, place),
            ),
        }
    }
}

/// Progress of an action at a place.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum AtPlace {
    /// Driving to the action's place.
    Approaching(PlaceAction),
    /// The action was issued (or the skill finished).
    Acting(ActionProgress),
}

impl AtPlace {
    /// Sends the robot to the action's place.
    pub fn start(env: &mut dyn SkillEnv, action: PlaceAction) -> (Self, Status) {
        match env.go_to_place(action.place()) {
            Outcome::Accepted => {
                let mut state = Self::Approaching(action);
                let status = state.tick(env);
                (state, status)
            }
            refused => {
                let what = format!("go to `{}`", action.place());
                let (progress, status) = ActionProgress::issued(env, &what, refused);
                (Self::Acting(progress), status)
            }
        }
    }

    /// On arrival issues the action; then follows it.
    pub fn tick(&mut self, env: &mut dyn SkillEnv) -> Status {
        match self {
            Self::Approaching(action) => match env.navigation() {
                Navigation::Arrived => {
                    let (what, outcome) = action.issue(env);
                    let (progress, status) = ActionProgress::issued(env, &what, outcome);
                    *self = Self::Acting(progress);
                    status
                }
                Navigation::Failed(reason) => {
                    env.log(&format!("cannot reach `{}`: {reason}", action.place()));
                    *self = Self::Acting(ActionProgress::Finished(Status::Failure));
                    Status::Failure
                }
                Navigation::Idle | Navigation::Moving => Status::Running,
            },
            Self::Acting(progress) => progress.tick(env),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::env::Action;
    use crate::skills::test_env::Robot;

    fn unfold() -> PlaceAction {
        PlaceAction::Unfold {
            object: "bed_table".into(),
            place: "bed_side".into(),
        }
    }

    #[test]
    fn drives_first_then_acts_on_arrival() {
        let mut r = Robot {
            navigation: Some(Navigation::Moving),
            ..Robot::default()
        };
        let (mut s, st) = AtPlace::start(&mut r, unfold());
        assert_eq!(
            (st, r.commands.clone()),
            (Status::Running, vec!["go bed_side".to_string()])
        );
        assert_eq!(s.tick(&mut r), Status::Running);
        r.navigation = Some(Navigation::Arrived);
        assert_eq!(s.tick(&mut r), Status::Running);
        assert_eq!(r.commands, ["go bed_side", "unfold bed_table bed_side"]);
        r.action = Some(Action::Done);
        assert_eq!(s.tick(&mut r), Status::Success);
    }

    #[test]
    fn an_unreachable_place_fails_without_acting() {
        let mut r = Robot {
            navigation: Some(Navigation::Failed("no path".into())),
            ..Robot::default()
        };
        let (_, st) = AtPlace::start(&mut r, unfold());
        assert_eq!(st, Status::Failure);
        assert_eq!(r.commands, ["go bed_side"]);
        assert!(r.logs.last().expect("logged").contains("no path"));
    }
}
