//! Skill plugins that wait for a person near the robot ([`super::presence`]),
//! within 2.5 m:
//!
//! - [`RecognizeFace`] — `skill-recognize-face`: `object` names the person
//!   (a kind of person; see [`Who::kind`]); `timeout_s` default 120
//! - [`AuthenticatePerson`] — `skill-authenticate-person`: `role` is a kind of
//!   person; `timeout_s` default 300

use super::SkillLogic;
use super::clock::Timeout;
use super::presence::{Presence, Who};
use crate::env::{Param, SkillEnv, Status};
use crate::params;

/// How near the person must be, in metres.
pub const RADIUS_M: f64 = 2.5;

/// Waits for the person named by the parameter `param`.
fn start_meeting(
    env: &mut dyn SkillEnv,
    p: &[Param],
    param: &str,
    default_timeout_s: f64,
    purpose: &str,
) -> (Presence, Status) {
    let parsed = params::required(p, param).and_then(|name| {
        Ok((
            Who::kind(param, name)?,
            Timeout::from_params(env, p, default_timeout_s)?,
        ))
    });
    match parsed {
        Ok((who, timeout)) => Presence::start(env, who, RADIUS_M, timeout, purpose),
        Err(e) => {
            env.log(&e);
            (Presence::Finished(Status::Failure), Status::Failure)
        }
    }
}

/// `skill-recognize-face`.
#[derive(Debug, Clone, PartialEq)]
pub struct RecognizeFace(pub Presence);

impl SkillLogic for RecognizeFace {
    fn start(env: &mut dyn SkillEnv, p: &[Param]) -> (Self, Status) {
        let (wait, status) = start_meeting(env, p, "object", 120.0, " to recognise");
        (Self(wait), status)
    }
    fn tick(&mut self, env: &mut dyn SkillEnv) -> Status {
        self.0.tick(env)
    }
    fn halt(&mut self, _env: &mut dyn SkillEnv) {}
}

/// `skill-authenticate-person`.
#[derive(Debug, Clone, PartialEq)]
pub struct AuthenticatePerson(pub Presence);

impl SkillLogic for AuthenticatePerson {
    fn start(env: &mut dyn SkillEnv, p: &[Param]) -> (Self, Status) {
        let (wait, status) = start_meeting(env, p, "role", 300.0, " to authenticate");
        (Self(wait), status)
    }
    fn tick(&mut self, env: &mut dyn SkillEnv) -> Status {
        self.0.tick(env)
    }
    fn halt(&mut self, _env: &mut dyn SkillEnv) {}
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::skills::test_env::{Person, Robot, params};

    fn person(kind: &str, distance: f64) -> Person {
        Person {
            kind: kind.into(),
            distance,
            room: None,
        }
    }

    #[test]
    fn recognize_face_waits_for_the_person_within_reach() {
        let mut r = Robot::default();
        r.people.push(person("inpatient", 3.0));
        let (mut s, st) = RecognizeFace::start(&mut r, &params(&[("object", "inpatient")]));
        assert_eq!(st, Status::Running);
        r.people[0].distance = 1.2;
        assert_eq!(s.tick(&mut r), Status::Success);
    }

    #[test]
    fn recognize_face_times_out_after_120_s() {
        let mut r = Robot::default();
        let (mut s, _) = RecognizeFace::start(&mut r, &params(&[("object", "visitor")]));
        r.time = 120.0;
        assert_eq!(s.tick(&mut r), Status::Running);
        r.time = 120.05;
        assert_eq!(s.tick(&mut r), Status::Failure);
        assert_eq!(
            r.logs.last().map(String::as_str),
            Some("no visitor within 2.5 m for 120 s to recognise")
        );
    }

    #[test]
    fn authenticate_person_by_role_with_its_timeout() {
        let mut r = Robot::default();
        r.people.push(person("nurse", 2.0));
        let (_, st) = AuthenticatePerson::start(&mut r, &params(&[("role", "nurse")]));
        assert_eq!(st, Status::Success);

        let p = params(&[("role", "technician")]);
        let (mut s, _) = AuthenticatePerson::start(&mut r, &p);
        r.time = 300.0;
        assert_eq!(s.tick(&mut r), Status::Running);
        r.time = 300.05;
        assert_eq!(s.tick(&mut r), Status::Failure);
        assert!(r.logs.last().expect("logged").contains("no technician"));
    }

    #[test]
    fn bad_names_fail_at_once() {
        let mut r = Robot::default();
        assert_eq!(AuthenticatePerson::start(&mut r, &[]).1, Status::Failure);
        assert!(r.logs.last().expect("logged").contains("`role`"));
        let p = params(&[("object", "the_patient")]);
        assert_eq!(RecognizeFace::start(&mut r, &p).1, Status::Failure);
        assert!(r.logs.last().expect("logged").contains("`the_patient`"));
    }
}
