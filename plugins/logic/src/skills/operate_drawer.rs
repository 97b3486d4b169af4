//! `skill-operate-drawer`: a toggle. `act(open, object)` when the object is
//! `closed`, else `act(close, object)`; the parameter `action` names the verb
//! instead.

use super::SkillLogic;
use super::act::Act;
use crate::env::{Param, SkillEnv, Status};
use crate::params;

/// State of a drawer operation.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct OperateDrawer(pub Act);

/// The verb: the parameter `action`, else open a closed drawer and close any other.
fn toggle(env: &dyn SkillEnv, p: &[Param], object: &str) -> Result<String, String> {
    if let Some(verb) = params::optional(p, "action") {
        return Ok(verb.into());
    }
    let info = env.object_state(object).ok_or_else(|| {
        format!("object `{object}` is not perceived, so it cannot be opened or closed")
    })?;
    Ok(if info.state == "closed" {
        "open"
    } else {
        "close"
    }
    .into())
}

impl SkillLogic for OperateDrawer {
    fn start(env: &mut dyn SkillEnv, p: &[Param]) -> (Self, Status) {
        let command =
            params::required(p, "object").and_then(|object| Ok((object, toggle(env, p, object)?)));
        let (act, status) = match command {
            Ok((object, verb)) => Act::start(env, &verb, object),
            Err(e) => Act::invalid(env, &e),
        };
        (Self(act), status)
    }
    fn tick(&mut self, env: &mut dyn SkillEnv) -> Status {
        self.0.tick(env)
    }
    fn halt(&mut self, _env: &mut dyn SkillEnv) {}
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::env::Action;
    use crate::skills::test_env::{Robot, params};

    #[test]
    fn opens_a_closed_drawer_and_closes_an_open_one() {
        let mut r = Robot::default();
        let p = params(&[("object", "locked_drawer")]);
        r.put("locked_drawer", "closed", Some("carrier-1"));
        let (mut s, st) = OperateDrawer::start(&mut r, &p);
        assert_eq!(st, Status::Running);
        r.action = Some(Action::Done);
        assert_eq!(s.tick(&mut r), Status::Success);
        r.put("locked_drawer", "open", Some("carrier-1"));
        OperateDrawer::start(&mut r, &p);
        r.put("locked_drawer", "unlocked", Some("carrier-1"));
        OperateDrawer::start(&mut r, &p);
        assert_eq!(
            r.commands,
            [
                "act open locked_drawer",
                "act close locked_drawer",
                "act close locked_drawer"
            ]
        );
    }

    #[test]
    fn the_action_parameter_wins() {
        let mut r = Robot::default();
        let p = params(&[("object", "locked_drawer"), ("action", "unlock")]);
        OperateDrawer::start(&mut r, &p);
        assert_eq!(r.commands, ["act unlock locked_drawer"]);
    }

    #[test]
    fn an_unseen_drawer_or_a_failed_act_fails() {
        let mut r = Robot::default();
        let (_, st) = OperateDrawer::start(&mut r, &params(&[("object", "locked_drawer")]));
        assert_eq!(st, Status::Failure);
        assert!(r.commands.is_empty());
        assert!(r.logs.last().expect("logged").contains("not perceived"));

        r.put("locked_drawer", "closed", None);
        let (mut s, _) = OperateDrawer::start(&mut r, &params(&[("object", "locked_drawer")]));
        r.action = Some(Action::Failed("the robot is moving".into()));
        assert_eq!(s.tick(&mut r), Status::Failure);
        assert_eq!(
            r.logs.last().map(String::as_str),
            Some("`open` on `locked_drawer` failed: the robot is moving")
        );
    }
}
