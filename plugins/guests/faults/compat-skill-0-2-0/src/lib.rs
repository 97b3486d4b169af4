//! `compat-skill-0-2-0`: a skill built for `adaptask:mission@0.2.0` (the
//! 0.2.0 shapes it uses, pinned inline here), which a 0.2.2 host must still
//! load and run: it exports `skill-run@0.2.0`. It drives to the place named
//! by its `place` parameter and succeeds on arrival.

wit_bindgen::generate!({
    inline: r#"
        package adaptask:mission@0.2.0;
        interface types {
            record param { name: string, value: string }
            variant navigation-status { idle, moving, arrived, failed(string) }
            variant command-outcome { accepted, refused(string) }
            variant status { running, success, failure(string) }
        }
        interface perception {
            use types.{navigation-status};
            navigation: func() -> navigation-status;
        }
        interface motion {
            use types.{command-outcome};
            go-to-place: func(place: string) -> command-outcome;
            stop: func();
        }
        interface skill-run {
            use types.{param, status};
            resource run {
                constructor(params: list<param>);
                tick: func() -> status;
                halt: func();
            }
        }
        world skill {
            import perception;
            import motion;
            export skill-run;
        }
    "#,
});

use std::cell::Cell;

use adaptask::mission::types::{CommandOutcome, NavigationStatus, Param, Status};
use adaptask::mission::{motion, perception};
use exports::adaptask::mission::skill_run::{Guest, GuestRun};

struct Run {
    place: Option<String>,
    started: Cell<bool>,
}

impl GuestRun for Run {
    fn new(params: Vec<Param>) -> Self {
        Run {
            place: params
                .into_iter()
                .find(|p| p.name == "place")
                .map(|p| p.value),
            started: Cell::new(false),
        }
    }
    fn tick(&self) -> Status {
        let Some(place) = &self.place else {
            return Status::Failure("missing parameter `place`".into());
        };
        if !self.started.replace(true) {
            if let CommandOutcome::Refused(reason) = motion::go_to_place(place) {
                return Status::Failure(format!("navigation to {place} refused: {reason}"));
            }
            return Status::Running;
        }
        match perception::navigation() {
            NavigationStatus::Arrived => Status::Success,
            NavigationStatus::Failed(reason) => {
                Status::Failure(format!("navigation to {place} failed: {reason}"))
            }
            NavigationStatus::Idle | NavigationStatus::Moving => Status::Running,
        }
    }
    fn halt(&self) {
        motion::stop();
    }
}

struct Plugin;

impl Guest for Plugin {
    type Run = Run;
}

export!(Plugin);
