//! Skill plugins that wait on an object ([`super::wait_object`]):
//!
//! - [`WaitDrawer`] — `skill-wait-drawer`: `wait_drawer_loaded` waits until
//!   `object` is held by this robot, `wait_drawer_emptied` until it no longer is
//! - [`MonitorIntake`] — `skill-monitor-intake`: waits until `object` is in
//!   `state` (default `taken`)
//!
//! Both take `timeout_s` (default 600).

use super::SkillLogic;
use super::clock::Timeout;
use super::wait_object::{Condition, WaitObject};
use crate::env::{Param, SkillEnv, Status};
use crate::params;

/// How long these waits last by default, in seconds.
pub const DEFAULT_TIMEOUT_S: f64 = 600.0;

/// Starts a wait on the parameter `object` for `condition`, or fails naming
/// what is wrong with the parameters.
fn start_wait(
    env: &mut dyn SkillEnv,
    p: &[Param],
    condition: Result<Condition, String>,
) -> (WaitObject, Status) {
    let parsed = params::required(p, "object").and_then(|object| {
        Ok((
            object,
            condition?,
            Timeout::from_params(env, p, DEFAULT_TIMEOUT_S)?,
        ))
    });
    match parsed {
        Ok((object, condition, timeout)) => WaitObject::start(env, object, condition, timeout),
        Err(e) => {
            env.log(&e);
            (WaitObject::Finished(Status::Failure), Status::Failure)
        }
    }
}

/// Which drawer condition: the parameter `until` (`loaded` | `emptied`), else
/// the mission's skill name (`wait_drawer_loaded` | `wait_drawer_emptied`).
fn drawer_condition(p: &[Param]) -> Result<Condition, String> {
    match params::optional(p, "until").or(params::optional(p, "skill")) {
        Some("loaded") | Some("wait_drawer_loaded") => Ok(Condition::HeldByMe),
        Some("emptied") | Some("wait_drawer_emptied") => Ok(Condition::NotHeldByMe),
        Some(other) => Err(format!(
            "cannot tell what to wait for from `{other}` (expected until = loaded | emptied, or skill = wait_drawer_loaded | wait_drawer_emptied)"
        )),
        None => Err("missing parameter `until` (loaded | emptied) or `skill`".into()),
    }
}

/// `skill-wait-drawer`.
#[derive(Debug, Clone, PartialEq)]
pub struct WaitDrawer(pub WaitObject);

impl SkillLogic for WaitDrawer {
    fn start(env: &mut dyn SkillEnv, p: &[Param]) -> (Self, Status) {
        let (wait, status) = start_wait(env, p, drawer_condition(p));
        (Self(wait), status)
    }
    fn tick(&mut self, env: &mut dyn SkillEnv) -> Status {
        self.0.tick(env)
    }
    fn halt(&mut self, _env: &mut dyn SkillEnv) {}
}

/// `skill-monitor-intake`.
#[derive(Debug, Clone, PartialEq)]
pub struct MonitorIntake(pub WaitObject);

impl SkillLogic for MonitorIntake {
    fn start(env: &mut dyn SkillEnv, p: &[Param]) -> (Self, Status) {
        let state = params::optional(p, "state").unwrap_or("taken");
        let (wait, status) = start_wait(env, p, Ok(Condition::InState(state.into())));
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
    use crate::skills::test_env::{Robot, params};

    #[test]
    fn wait_drawer_loaded_then_emptied() {
        let mut r = Robot::default();
        r.put("prescription", "in-pharmacy", Some("pharmacy"));
        let loaded = params(&[("object", "prescription"), ("skill", "wait_drawer_loaded")]);
        let (mut s, st) = WaitDrawer::start(&mut r, &loaded);
        assert_eq!(st, Status::Running);
        r.put("prescription", "in-drawer", Some("carrier-1"));
        assert_eq!(s.tick(&mut r), Status::Success);

        let emptied = params(&[("object", "prescription"), ("skill", "wait_drawer_emptied")]);
        let (mut s, st) = WaitDrawer::start(&mut r, &emptied);
        assert_eq!(st, Status::Running);
        r.put("prescription", "with-nurse", Some("nurse"));
        assert_eq!(s.tick(&mut r), Status::Success);

        let until = params(&[("object", "prescription"), ("until", "emptied")]);
        assert_eq!(WaitDrawer::start(&mut r, &until).1, Status::Success);
    }

    #[test]
    fn wait_drawer_times_out_after_600_s_by_default() {
        let mut r = Robot::default();
        let p = params(&[("object", "prescription"), ("skill", "wait_drawer_loaded")]);
        let (mut s, _) = WaitDrawer::start(&mut r, &p);
        r.time = 600.0;
        assert_eq!(s.tick(&mut r), Status::Running);
        r.time = 600.05;
        assert_eq!(s.tick(&mut r), Status::Failure);
        assert!(r.logs.last().expect("logged").contains("600 s"));
    }

    #[test]
    fn wait_drawer_rejects_unknown_skills_and_missing_objects() {
        let mut r = Robot::default();
        let p = params(&[("object", "prescription"), ("skill", "wait_forever")]);
        assert_eq!(WaitDrawer::start(&mut r, &p).1, Status::Failure);
        assert!(r.logs.last().expect("logged").contains("wait_forever"));
        let p = params(&[("skill", "wait_drawer_loaded")]);
        assert_eq!(WaitDrawer::start(&mut r, &p).1, Status::Failure);
        assert!(r.logs.last().expect("logged").contains("`object`"));
    }

    #[test]
    fn monitor_intake_waits_for_the_state() {
        let mut r = Robot::default();
        r.put("prescription", "dispensed", Some("inpatient"));
        let p = params(&[("object", "prescription"), ("timeout_s", "60")]);
        let (mut s, st) = MonitorIntake::start(&mut r, &p);
        assert_eq!(st, Status::Running);
        r.put("prescription", "taken", Some("inpatient"));
        assert_eq!(s.tick(&mut r), Status::Success);

        let p = params(&[("object", "glass"), ("state", "empty"), ("timeout_s", "60")]);
        r.put("glass", "full", None);
        let (mut s, _) = MonitorIntake::start(&mut r, &p);
        r.time = 61.0;
        assert_eq!(s.tick(&mut r), Status::Failure);
        assert_eq!(
            r.logs.last().map(String::as_str),
            Some("timed out after 60 s waiting for `glass` to be empty (it is full)")
        );
    }
}
