//! Knowledge-base skills that finish on their first tick: writing a log
//! entry, copying a fact or an object's state to a well-known key, checking
//! a fact.
//!
//! - [`LogEvent`] — `skill-log-event`: `log.<object>` (or `log.<object>.<place>`) = the time
//! - [`QueryAdminDb`] — `skill-query-admin-db`: `<object>.destination` → `mission.destination`
//! - [`QueryLabStatus`] — `skill-query-lab-status`: state of `object` (default `lab_status`) → `lab.status`
//! - [`CheckAvailability`] — `skill-check-availability`: `<object>.available` is `true`

use super::SkillLogic;
use super::clock::stamp;
use crate::env::{Param, SkillEnv, Status};
use crate::params;

/// The status of a skill that did (`Ok`) or could not do (`Err`, logged) its job.
fn finish(env: &mut dyn SkillEnv, done: Result<(), String>) -> Status {
    match done {
        Ok(()) => Status::Success,
        Err(reason) => {
            env.log(&reason);
            Status::Failure
        }
    }
}

/// Defines a skill that runs `$body` on start and keeps its status.
macro_rules! instant_skill {
    ($(#[$doc:meta])* $name:ident, $body:expr) => {
        $(#[$doc])*
        #[derive(Debug, Clone, Copy, PartialEq, Eq)]
        pub struct $name(pub Status);

        impl SkillLogic for $name {
            fn start(env: &mut dyn SkillEnv, p: &[Param]) -> (Self, Status) {
                let body: fn(&mut dyn SkillEnv, &[Param]) -> Result<(), String> = $body;
                let done = body(env, p);
                let status = finish(env, done);
                (Self(status), status)
            }
            fn tick(&mut self, _env: &mut dyn SkillEnv) -> Status {
                self.0
            }
            fn halt(&mut self, _env: &mut dyn SkillEnv) {}
        }
    };
}

instant_skill!(
    /// `skill-log-event`: stores `log.<object>` (or `log.<object>.<place>`
    /// when `place` is given) = the time, e.g. `12.5 s`.
    LogEvent,
    |env, p| {
        let object = params::required(p, "object")?;
        let key = match params::optional(p, "place") {
            Some(place) => format!("log.{object}.{place}"),
            None => format!("log.{object}"),
        };
        let now = stamp(env.now());
        env.set_knowledge(&key, &now);
        Ok(())
    }
);

instant_skill!(
    /// `skill-query-admin-db`: copies `<object>.destination` to
    /// `mission.destination`; fails naming the key when it is absent.
    QueryAdminDb,
    |env, p| {
        let key = format!("{}.destination", params::required(p, "object")?);
        let destination = env
            .knowledge(&key)
            .ok_or_else(|| format!("the knowledge base has no `{key}`"))?;
        env.set_knowledge("mission.destination", &destination);
        Ok(())
    }
);

instant_skill!(
    /// `skill-query-lab-status`: stores the state of object `object` (default
    /// `lab_status`) as `lab.status`; fails when the object is not perceived.
    QueryLabStatus,
    |env, p| {
        let object = params::optional(p, "object").unwrap_or("lab_status");
        let info = env
            .object_state(object)
            .ok_or_else(|| format!("object `{object}` is not perceived"))?;
        env.set_knowledge("lab.status", &info.state);
        Ok(())
    }
);

instant_skill!(
    /// `skill-check-availability`: succeeds when `<object>.available` is
    /// `true`, fails otherwise naming the key and what it holds.
    CheckAvailability,
    |env, p| {
        let key = format!("{}.available", params::required(p, "object")?);
        match env.knowledge(&key) {
            Some(v) if v == "true" => Ok(()),
            Some(v) => Err(format!("`{key}` is `{v}`, not `true`")),
            None => Err(format!("the knowledge base has no `{key}`")),
        }
    }
);

#[cfg(test)]
mod tests {
    use super::*;
    use crate::skills::test_env::{Robot, params};

    fn fact<'a>(r: &'a Robot, key: &str) -> Option<&'a str> {
        r.facts.get(key).map(String::as_str)
    }

    #[test]
    fn log_event_stores_the_time_by_object_and_place() {
        let mut r = Robot {
            time: 12.5,
            ..Robot::default()
        };
        let (mut s, st) = LogEvent::start(&mut r, &params(&[("object", "sample")]));
        assert_eq!((st, s.tick(&mut r)), (Status::Success, Status::Success));
        assert_eq!(fact(&r, "log.sample"), Some("12.5 s"));
        let p = params(&[("object", "sample"), ("place", "laboratory")]);
        assert_eq!(LogEvent::start(&mut r, &p).1, Status::Success);
        assert_eq!(fact(&r, "log.sample.laboratory"), Some("12.5 s"));
        assert_eq!(LogEvent::start(&mut r, &[]).1, Status::Failure);
        assert!(r.logs.last().expect("logged").contains("`object`"));
    }

    #[test]
    fn query_admin_db_copies_the_destination_or_names_the_key() {
        let mut r = Robot::default();
        r.facts
            .insert("visitor.destination".into(), "cardiology_ward".into());
        let p = params(&[("object", "visitor")]);
        assert_eq!(QueryAdminDb::start(&mut r, &p).1, Status::Success);
        assert_eq!(fact(&r, "mission.destination"), Some("cardiology_ward"));
        let p = params(&[("object", "courier")]);
        assert_eq!(QueryAdminDb::start(&mut r, &p).1, Status::Failure);
        assert_eq!(
            r.logs.last().map(String::as_str),
            Some("the knowledge base has no `courier.destination`")
        );
    }

    #[test]
    fn query_lab_status_copies_the_boards_state() {
        let mut r = Robot::default();
        r.put("lab_status", "arm-busy", Some("laboratory"));
        assert_eq!(QueryLabStatus::start(&mut r, &[]).1, Status::Success);
        assert_eq!(fact(&r, "lab.status"), Some("arm-busy"));
        r.put("board", "arm-free", None);
        let p = params(&[("object", "board")]);
        assert_eq!(QueryLabStatus::start(&mut r, &p).1, Status::Success);
        assert_eq!(fact(&r, "lab.status"), Some("arm-free"));
        let p = params(&[("object", "screen")]);
        assert_eq!(QueryLabStatus::start(&mut r, &p).1, Status::Failure);
        assert!(r.logs.last().expect("logged").contains("`screen`"));
    }

    #[test]
    fn check_availability_wants_true() {
        let mut r = Robot::default();
        r.facts.insert("nurse.available".into(), "true".into());
        r.facts.insert("doctor.available".into(), "false".into());
        let ok = params(&[("object", "nurse")]);
        assert_eq!(CheckAvailability::start(&mut r, &ok).1, Status::Success);
        let no = params(&[("object", "doctor")]);
        assert_eq!(CheckAvailability::start(&mut r, &no).1, Status::Failure);
        assert_eq!(
            r.logs.last().map(String::as_str),
            Some("`doctor.available` is `false`, not `true`")
        );
        let none = params(&[("object", "pharmacist")]);
        assert_eq!(CheckAvailability::start(&mut r, &none).1, Status::Failure);
        assert!(
            r.logs
                .last()
                .expect("logged")
                .contains("`pharmacist.available`")
        );
    }
}
