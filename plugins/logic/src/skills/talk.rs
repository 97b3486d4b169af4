//! Talking to someone: wait until a person (anyone) is within 2.5 m, talk
//! for `duration_s`, then store `said.<message>` = the time in the knowledge
//! base. Fails after `timeout_s` (default 60) with nobody near.
//!
//! `skill-speak` ([`Speak`], default `duration_s` 5) and `skill-converse`
//! ([`Converse`], default 10) are this skill with their defaults.

use super::SkillLogic;
use super::clock::{Timeout, stamp};
use super::presence::{Presence, Who};
use crate::env::{Param, SkillEnv, Status};
use crate::params;

/// How near the listener must be, in metres.
pub const LISTENER_RADIUS_M: f64 = 2.5;
/// How long a talk waits for a listener by default, in seconds.
pub const DEFAULT_TIMEOUT_S: f64 = 60.0;

/// Where a talk is.
#[derive(Debug, Clone, PartialEq)]
pub enum Talk {
    /// Waiting for someone within [`LISTENER_RADIUS_M`].
    Listening {
        /// What is said.
        message: String,
        /// How long to talk.
        duration: f64,
        /// The wait for a listener.
        presence: Presence,
    },
    /// Talking until the time given.
    Talking {
        /// What is said.
        message: String,
        /// Simulation time at which the talk ends.
        until: f64,
    },
    /// Finished with this status.
    Finished(Status),
}

impl Talk {
    /// Starts a talk from `message`, `duration_s` (default `default_duration_s`)
    /// and `timeout_s`; bad parameters fail at once, naming them.
    pub fn start(env: &mut dyn SkillEnv, p: &[Param], default_duration_s: f64) -> (Self, Status) {
        let parsed = params::required(p, "message").and_then(|m| {
            Ok((
                m.to_string(),
                params::seconds(p, "duration_s", default_duration_s)?,
                Timeout::from_params(env, p, DEFAULT_TIMEOUT_S)?,
            ))
        });
        let (message, duration, timeout) = match parsed {
            Ok(parsed) => parsed,
            Err(e) => {
                env.log(&e);
                return (Self::Finished(Status::Failure), Status::Failure);
            }
        };
        let purpose = format!(" to say `{message}`");
        let (presence, _) = Presence::start(env, Who::Anyone, LISTENER_RADIUS_M, timeout, &purpose);
        let mut state = Self::Listening {
            message,
            duration,
            presence,
        };
        let status = state.tick(env);
        (state, status)
    }

    /// Advances the talk: a listener starts it, the end stores the fact.
    pub fn tick(&mut self, env: &mut dyn SkillEnv) -> Status {
        match self {
            Self::Listening {
                message,
                duration,
                presence,
            } => match presence.tick(env) {
                Status::Running => Status::Running,
                Status::Failure => {
                    *self = Self::Finished(Status::Failure);
                    Status::Failure
                }
                Status::Success => {
                    *self = Self::Talking {
                        message: std::mem::take(message),
                        until: env.now() + *duration,
                    };
                    self.tick(env)
                }
            },
            Self::Talking { message, until } => {
                let now = env.now();
                if now < *until {
                    return Status::Running;
                }
                env.set_knowledge(&format!("said.{message}"), &stamp(now));
                *self = Self::Finished(Status::Success);
                Status::Success
            }
            Self::Finished(status) => *status,
        }
    }
}

/// `skill-speak`: a [`Talk`] of `duration_s` (default 5).
#[derive(Debug, Clone, PartialEq)]
pub struct Speak(pub Talk);

impl SkillLogic for Speak {
    fn start(env: &mut dyn SkillEnv, p: &[Param]) -> (Self, Status) {
        let (talk, status) = Talk::start(env, p, 5.0);
        (Self(talk), status)
    }
    fn tick(&mut self, env: &mut dyn SkillEnv) -> Status {
        self.0.tick(env)
    }
    fn halt(&mut self, _env: &mut dyn SkillEnv) {}
}

/// `skill-converse`: a [`Talk`] of `duration_s` (default 10).
#[derive(Debug, Clone, PartialEq)]
pub struct Converse(pub Talk);

impl SkillLogic for Converse {
    fn start(env: &mut dyn SkillEnv, p: &[Param]) -> (Self, Status) {
        let (talk, status) = Talk::start(env, p, 10.0);
        (Self(talk), status)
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

    fn listener(distance: f64) -> Person {
        Person {
            kind: "resident".into(),
            distance,
            room: None,
        }
    }

    #[test]
    fn speaks_for_five_seconds_once_someone_is_near() {
        let mut r = Robot::default();
        r.people.push(listener(4.0));
        let (mut s, st) = Speak::start(&mut r, &params(&[("message", "hello")]));
        assert_eq!(st, Status::Running);
        r.time = 1.0;
        r.people[0].distance = 2.0;
        assert_eq!(s.tick(&mut r), Status::Running, "starts talking at 1 s");
        r.time = 5.95;
        assert_eq!(s.tick(&mut r), Status::Running);
        assert!(r.facts.is_empty());
        r.time = 6.0;
        assert_eq!(s.tick(&mut r), Status::Success);
        assert_eq!(r.facts.get("said.hello").map(String::as_str), Some("6 s"));
    }

    #[test]
    fn converse_lasts_ten_seconds_unless_told_otherwise() {
        let mut r = Robot::default();
        r.people.push(listener(1.0));
        let (mut s, _) = Converse::start(&mut r, &params(&[("message", "how_are_you")]));
        r.time = 9.9;
        assert_eq!(s.tick(&mut r), Status::Running);
        r.time = 10.0;
        assert_eq!(s.tick(&mut r), Status::Success);

        let p = params(&[("message", "riddles"), ("duration_s", "0")]);
        assert_eq!(Converse::start(&mut r, &p).1, Status::Success);
        assert_eq!(
            r.facts.get("said.riddles").map(String::as_str),
            Some("10 s")
        );
    }

    #[test]
    fn fails_when_nobody_comes() {
        let mut r = Robot::default();
        let p = params(&[("message", "hello"), ("timeout_s", "30")]);
        let (mut s, _) = Speak::start(&mut r, &p);
        r.time = 30.0;
        assert_eq!(s.tick(&mut r), Status::Running);
        r.time = 30.05;
        assert_eq!(s.tick(&mut r), Status::Failure);
        assert_eq!(
            r.logs.last().map(String::as_str),
            Some("nobody within 2.5 m for 30 s to say `hello`")
        );
    }

    #[test]
    fn bad_parameters_fail_at_once() {
        let mut r = Robot::default();
        assert_eq!(Speak::start(&mut r, &[]).1, Status::Failure);
        assert!(r.logs.last().expect("logged").contains("`message`"));
        let p = params(&[("message", "hello"), ("duration_s", "long")]);
        assert_eq!(Speak::start(&mut r, &p).1, Status::Failure);
        assert!(r.logs.last().expect("logged").contains("`duration_s`"));
    }
}
