//! `fault-skill-fails`: a skill whose every run fails on its first tick with
//! the reason "the gripper is broken", which `plugin check` must flag.

wit_bindgen::generate!({ world: "skill", path: "../../../../wit" });

use exports::adaptask::mission::skill_run::{Guest, GuestRun};

struct Run;

impl GuestRun for Run {
    fn new(_params: Vec<adaptask::mission::types::Param>) -> Self {
        Run
    }
    fn tick(&self) -> adaptask::mission::types::Status {
        adaptask::mission::types::Status::Failure("the gripper is broken".into())
    }
    fn halt(&self) {}
}

struct Plugin;

impl Guest for Plugin {
    type Run = Run;
}

export!(Plugin);
