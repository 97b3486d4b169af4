//! Waiting until a person is near this robot: anyone, or a person of a kind
//! (the simulation's kind names, [`crate::people::KINDS`]), within a radius,
//! with a time limit.

use super::clock::{Timeout, secs};
use crate::env::{SkillEnv, Status};
use crate::people;

/// Who is awaited.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Who {
    /// Any person, of any kind.
    Anyone,
    /// A person of this kind.
    Kind(String),
}

impl Who {
    /// A person named by a kind; an error when `name` is not one of the
    /// simulation's kinds (perception counts people by kind: a person id is
    /// accepted when it is also a kind name, as `inpatient` or `visitor`).
    pub fn kind(param: &str, name: &str) -> Result<Self, String> {
        if people::is_kind(name) {
            Ok(Self::Kind(name.into()))
        } else {
            Err(format!(
                "`{param}` = `{name}` is not a kind of person ({}); perception finds people near the robot by kind",
                people::KINDS.join(", ")
            ))
        }
    }

    /// Whether such a person is within `radius` metres of the robot.
    pub fn is_within(&self, env: &dyn SkillEnv, radius: f64) -> bool {
        match self {
            Self::Anyone => people::KINDS
                .iter()
                .any(|k| env.count_kind_within(radius, k) > 0),
            Self::Kind(kind) => env.count_kind_within(radius, kind) > 0,
        }
    }

    fn describe(&self) -> String {
        match self {
            Self::Anyone => "nobody".into(),
            Self::Kind(kind) => format!("no {kind}"),
        }
    }
}

/// A wait for a person nearby.
#[derive(Debug, Clone, PartialEq)]
pub enum Presence {
    /// Waiting.
    Waiting {
        /// Who is awaited.
        who: Who,
        /// Within how many metres.
        radius: f64,
        /// The time limit.
        timeout: Timeout,
        /// Why, appended to the timeout's reason (e.g. ` to say \`hello\``), may be empty.
        purpose: String,
    },
    /// Finished with this status.
    Finished(Status),
}

impl Presence {
    /// Starts waiting (and checks at once); `purpose` ends the timeout's reason.
    pub fn start(
        env: &mut dyn SkillEnv,
        who: Who,
        radius: f64,
        timeout: Timeout,
        purpose: &str,
    ) -> (Self, Status) {
        let mut state = Self::Waiting {
            who,
            radius,
            timeout,
            purpose: purpose.into(),
        };
        let status = state.tick(env);
        (state, status)
    }

    /// Looks once; fails after the time limit ("no nurse within 2.5 m for 300 s").
    pub fn tick(&mut self, env: &mut dyn SkillEnv) -> Status {
        let Self::Waiting {
            who,
            radius,
            timeout,
            purpose,
        } = self
        else {
            let Self::Finished(status) = self else {
                unreachable!("two variants")
            };
            return *status;
        };
        let status = if who.is_within(env, *radius) {
            Status::Success
        } else if timeout.expired(env) {
            env.log(&format!(
                "{} within {} m for {} s{purpose}",
                who.describe(),
                secs(*radius),
                secs(timeout.seconds)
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
    use crate::skills::test_env::{Person, Robot};

    fn limit(seconds: f64) -> Timeout {
        Timeout {
            seconds,
            until: seconds,
        }
    }

    fn person(kind: &str, distance: f64) -> Person {
        Person {
            kind: kind.into(),
            distance,
            room: None,
        }
    }

    #[test]
    fn waits_for_a_person_of_the_kind_within_the_radius() {
        let mut r = Robot::default();
        r.people.push(person("visitor", 1.0));
        r.people.push(person("nurse", 3.0));
        let who = Who::kind("role", "nurse").expect("a kind");
        let (mut s, st) = Presence::start(&mut r, who, 2.5, limit(300.0), "");
        assert_eq!(
            st,
            Status::Running,
            "the nurse is too far, the visitor is no nurse"
        );
        r.people[1].distance = 2.5;
        assert_eq!(s.tick(&mut r), Status::Success);
    }

    #[test]
    fn anyone_is_any_kind() {
        let mut r = Robot::default();
        let (mut s, st) = Presence::start(&mut r, Who::Anyone, 2.5, limit(60.0), " to talk");
        assert_eq!(st, Status::Running);
        r.people.push(person("pharmacist", 0.5));
        assert_eq!(s.tick(&mut r), Status::Success);
    }

    #[test]
    fn times_out_naming_who_and_where() {
        let mut r = Robot::default();
        let who = Who::kind("role", "technician").expect("a kind");
        let (mut s, _) = Presence::start(&mut r, who, 2.5, limit(300.0), " to hand over");
        r.time = 300.05;
        assert_eq!(s.tick(&mut r), Status::Failure);
        assert_eq!(
            r.logs.last().map(String::as_str),
            Some("no technician within 2.5 m for 300 s to hand over")
        );
    }

    #[test]
    fn a_name_that_is_no_kind_is_an_error() {
        let err = Who::kind("object", "nurse_1").expect_err("an id, not a kind");
        assert!(
            err.contains("`object` = `nurse_1`") && err.contains("nurse"),
            "{err}"
        );
    }
}
