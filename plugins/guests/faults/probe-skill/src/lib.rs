//! `probe-skill`: a skill of the core `skill` world of `wit/`
//! (`adaptask:mission@0.2.2`) that calls what 0.2.1 added, for the host's
//! tests. On its first tick it counts the people of `kind` (default
//! `inpatient`) in `room` (default `patient_room`) and within `radius` metres
//! (default 2.5) of the robot, stores the counts as the facts
//! `probe.in_room` / `probe.within`, and, given `verb` and `object`, calls
//! `actions.act(verb, object)`; then it follows `perception.action` to
//! success or to a failure with the world's reason. Without `verb` it
//! succeeds at once.

wit_bindgen::generate!({ world: "skill", path: "../../../../wit" });

use std::cell::Cell;

use adaptask::mission::types::{ActionStatus, CommandOutcome, Param, Position, Status};
use adaptask::mission::{actions, knowledge_write, perception};
use exports::adaptask::mission::skill_run::{Guest, GuestRun};

struct Run {
    params: Vec<Param>,
    acting: Cell<bool>,
}

impl Run {
    fn param<'a>(&'a self, name: &str, default: Option<&'a str>) -> Option<&'a str> {
        self.params
            .iter()
            .find(|p| p.name == name)
            .map(|p| p.value.as_str())
            .or(default)
    }

    /// Counts, stores the counts, and starts the action if there is one.
    fn start(&self) -> Status {
        let room = self.param("room", Some("patient_room")).unwrap_or_default();
        let kind = self.param("kind", Some("inpatient")).unwrap_or_default();
        let radius = match self
            .param("radius", Some("2.5"))
            .unwrap_or_default()
            .parse()
        {
            Ok(r) => r,
            Err(_) => return Status::Failure("`radius` is not a number of metres".into()),
        };
        let in_room = match perception::count_kind_in_room(room, kind) {
            Ok(n) => n,
            Err(reason) => return Status::Failure(reason),
        };
        let pose = perception::own_pose();
        let center = Position {
            x: pose.x,
            y: pose.y,
        };
        let within = perception::count_kind_within(center, radius, kind);
        knowledge_write::set("probe.in_room", &in_room.to_string());
        knowledge_write::set("probe.within", &within.to_string());
        let Some(verb) = self.param("verb", None) else {
            return Status::Success;
        };
        let object = self.param("object", Some("")).unwrap_or_default();
        match actions::act(verb, object) {
            CommandOutcome::Accepted => {
                self.acting.set(true);
                Status::Running
            }
            CommandOutcome::Refused(reason) => Status::Failure(reason),
        }
    }
}

impl GuestRun for Run {
    fn new(params: Vec<Param>) -> Self {
        Run {
            params,
            acting: Cell::new(false),
        }
    }
    fn tick(&self) -> Status {
        if !self.acting.get() {
            return self.start();
        }
        match perception::action() {
            ActionStatus::Done => Status::Success,
            ActionStatus::Failed(reason) => Status::Failure(reason),
            ActionStatus::Idle | ActionStatus::InProgress => Status::Running,
        }
    }
    fn halt(&self) {}
}

struct Plugin;

impl Guest for Plugin {
    type Run = Run;
}

export!(Plugin);
