//! `skill-wait-tray`: wait until the object (parameter `object`) is on this
//! robot's tray (`loaded`) or is no longer on it (`empty`).
//!
//! Which condition comes from the parameter `until` (`loaded` | `empty`) or,
//! when absent, from the mission's skill name in the reserved parameter
//! `skill` (`wait_tray_loaded` | `wait_tray_empty`). An optional `timeout_s`
//! (simulation seconds) turns a wait that lasts too long into a failure.

use super::SkillLogic;
use crate::env::{Param, SkillEnv, Status};
use crate::params;

/// Which tray condition the skill waits for.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Until {
    /// The object is on this robot's tray.
    Loaded,
    /// The object is not on this robot's tray.
    Empty,
}

/// State of a tray wait.
#[derive(Debug, Clone, PartialEq)]
pub enum WaitTray {
    /// Waiting.
    Waiting {
        /// The object watched.
        object: String,
        /// The condition awaited.
        until: Until,
        /// Simulation time after which the wait fails.
        deadline: Option<f64>,
    },
    /// Finished with this status.
    Finished(Status),
}

fn condition(params: &[Param]) -> Result<Until, String> {
    match params::optional(params, "until").or(params::optional(params, "skill")) {
        Some("loaded") | Some("wait_tray_loaded") => Ok(Until::Loaded),
        Some("empty") | Some("wait_tray_empty") => Ok(Until::Empty),
        Some(other) => Err(format!(
            "cannot tell what to wait for from `{other}` (expected until = loaded | empty, or skill = wait_tray_loaded | wait_tray_empty)"
        )),
        None => Err("missing parameter `until` (loaded | empty) or `skill`".into()),
    }
}

fn parse_start(env: &dyn SkillEnv, params: &[Param]) -> Result<WaitTray, String> {
    let object = params::required(params, "object")?.to_string();
    let until = condition(params)?;
    let deadline = match params::optional(params, "timeout_s") {
        Some(t) => Some(
            env.now()
                + t.parse::<f64>()
                    .map_err(|_| format!("`timeout_s` is not a number: `{t}`"))?,
        ),
        None => None,
    };
    Ok(WaitTray::Waiting {
        object,
        until,
        deadline,
    })
}

impl SkillLogic for WaitTray {
    fn start(env: &mut dyn SkillEnv, params: &[Param]) -> (Self, Status) {
        match parse_start(env, params) {
            Ok(mut state) => {
                let status = state.tick(env);
                (state, status)
            }
            Err(e) => {
                env.log(&e);
                (Self::Finished(Status::Failure), Status::Failure)
            }
        }
    }

    fn tick(&mut self, env: &mut dyn SkillEnv) -> Status {
        let Self::Waiting {
            object,
            until,
            deadline,
        } = self
        else {
            let Self::Finished(s) = self else {
                unreachable!("two variants")
            };
            return *s;
        };
        let me = env.robot_id();
        let on_my_tray = env
            .object_state(object)
            .is_some_and(|o| o.state == "on-tray" && o.holder.as_deref() == Some(me.as_str()));
        let done = match until {
            Until::Loaded => on_my_tray,
            Until::Empty => !on_my_tray,
        };
        let status = if done {
            Status::Success
        } else if deadline.is_some_and(|d| env.now() > d) {
            env.log(&format!("timed out waiting for `{object}` ({until:?})"));
            Status::Failure
        } else {
            return Status::Running;
        };
        *self = Self::Finished(status);
        status
    }

    fn halt(&mut self, _env: &mut dyn SkillEnv) {
        *self = Self::Finished(Status::Failure);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::skills::test_env::{Robot, params};

    #[test]
    fn loaded_waits_for_the_object_on_own_tray() {
        let mut r = Robot::default();
        let p = params(&[("object", "meal"), ("skill", "wait_tray_loaded")]);
        let (mut s, st) = WaitTray::start(&mut r, &p);
        assert_eq!(st, Status::Running);
        r.put("meal", "on-tray", Some("other-robot"));
        assert_eq!(s.tick(&mut r), Status::Running);
        r.put("meal", "on-tray", Some("carrier-1"));
        assert_eq!(s.tick(&mut r), Status::Success);
    }

    #[test]
    fn empty_waits_until_the_object_leaves_the_tray() {
        let mut r = Robot::default();
        r.put("meal", "on-tray", Some("carrier-1"));
        let p = params(&[("object", "meal"), ("until", "empty")]);
        let (mut s, st) = WaitTray::start(&mut r, &p);
        assert_eq!(st, Status::Running);
        r.put("meal", "on-table", Some("patient_table"));
        assert_eq!(s.tick(&mut r), Status::Success);
    }

    #[test]
    fn times_out_and_rejects_unknown_conditions() {
        let mut r = Robot::default();
        let p = params(&[("object", "meal"), ("until", "loaded"), ("timeout_s", "5")]);
        let (mut s, _) = WaitTray::start(&mut r, &p);
        r.time = 4.0;
        assert_eq!(s.tick(&mut r), Status::Running);
        r.time = 6.0;
        assert_eq!(s.tick(&mut r), Status::Failure);

        let (_, st) = WaitTray::start(&mut r, &params(&[("object", "meal"), ("skill", "dance")]));
        assert_eq!(st, Status::Failure);
        assert!(r.logs.last().expect("logged").contains("dance"));
    }
}
