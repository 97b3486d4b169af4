//! Macros that turn the plain logic of `adaptask-plugin-logic` into components.
//!
//! Each plugin crate calls one macro, which generates the WIT bindings of its
//! world (from `wit/`, four levels up), implements the logic's environment
//! trait over the WIT imports and exports the `Guest` impl. The plugin crate
//! depends on `wit-bindgen` (the generated code names it).
//!
//! # Layout
//!
//! - [`trigger_plugin!`] — a trigger from `fn(&dyn TriggerEnv, &[Param]) -> Result<bool, String>`.
//! - [`skill_plugin!`] — a skill from a type implementing `SkillLogic`.

pub use adaptask_plugin_logic as logic;

/// Defines a trigger component whose `evaluate` calls `$logic`.
#[macro_export]
macro_rules! trigger_plugin {
    ($logic:path) => {
        wit_bindgen::generate!({ world: "trigger", path: "../../../../host/plugin-host/wit-0.1" });

        use adaptask::mission::{knowledge, perception, types};
        use $crate::logic::env as logic_env;

        struct Env;

        impl logic_env::TriggerEnv for Env {
            fn knowledge(&self, key: &str) -> Option<String> {
                knowledge::get(key)
            }
            fn humans_in_room(&self, room: &str) -> Result<Vec<logic_env::Human>, String> {
                Ok(perception::humans_in_room(room)?
                    .into_iter()
                    .map(|h| logic_env::Human {
                        id: h.id,
                        kind: match h.kind {
                            types::HumanKind::Patient => logic_env::HumanKind::Patient,
                            types::HumanKind::Nurse => logic_env::HumanKind::Nurse,
                            types::HumanKind::Visitor => logic_env::HumanKind::Visitor,
                            types::HumanKind::Staff => logic_env::HumanKind::Staff,
                            types::HumanKind::Other => logic_env::HumanKind::Other,
                        },
                        posture: match h.posture {
                            types::Posture::Standing => logic_env::Posture::Standing,
                            types::Posture::Sitting => logic_env::Posture::Sitting,
                            types::Posture::Lying => logic_env::Posture::Lying,
                            types::Posture::Walking => logic_env::Posture::Walking,
                            types::Posture::Unknown => logic_env::Posture::Unknown,
                        },
                        x: h.position.x,
                        y: h.position.y,
                    })
                    .collect())
            }
        }

        struct Plugin;

        impl Guest for Plugin {
            fn evaluate(params: Vec<types::Param>) -> Result<bool, String> {
                let params: Vec<logic_env::Param> =
                    params.into_iter().map(|p| (p.name, p.value)).collect();
                $logic(&Env, &params)
            }
        }

        export!(Plugin);
    };
}

/// Defines a skill component that runs the state machine `$skill`.
#[macro_export]
macro_rules! skill_plugin {
    ($skill:ty) => {
        wit_bindgen::generate!({ world: "skill", path: "../../../../host/plugin-host/wit-0.1" });

        use adaptask::mission::{
            clock, fleet, knowledge_write, logging, motion, perception, types,
        };
        use $crate::logic::env as logic_env;
        use $crate::logic::skills::slot::Slot;

        struct Env;

        fn outcome(o: types::CommandOutcome) -> logic_env::Outcome {
            match o {
                types::CommandOutcome::Accepted => logic_env::Outcome::Accepted,
                types::CommandOutcome::Refused(r) => logic_env::Outcome::Refused(r),
            }
        }

        impl logic_env::SkillEnv for Env {
            fn robot_id(&self) -> String {
                perception::robot_id()
            }
            fn object_state(&self, name: &str) -> Option<logic_env::ObjectInfo> {
                perception::object_state(name).map(|o| logic_env::ObjectInfo {
                    name: o.name,
                    state: o.state,
                    holder: o.holder,
                    x: o.position.x,
                    y: o.position.y,
                })
            }
            fn navigation(&self) -> logic_env::Navigation {
                match perception::navigation() {
                    types::NavigationStatus::Idle => logic_env::Navigation::Idle,
                    types::NavigationStatus::Moving => logic_env::Navigation::Moving,
                    types::NavigationStatus::Arrived => logic_env::Navigation::Arrived,
                    types::NavigationStatus::Failed(r) => logic_env::Navigation::Failed(r),
                }
            }
            fn action(&self) -> logic_env::Action {
                match perception::action() {
                    types::ActionStatus::Idle => logic_env::Action::Idle,
                    types::ActionStatus::InProgress => logic_env::Action::InProgress,
                    types::ActionStatus::Done => logic_env::Action::Done,
                    types::ActionStatus::Failed(r) => logic_env::Action::Failed(r),
                }
            }
            fn now(&self) -> f64 {
                clock::now()
            }
            fn go_to_place(&mut self, place: &str) -> logic_env::Outcome {
                outcome(motion::go_to_place(place))
            }
            fn stop(&mut self) {
                motion::stop()
            }
            fn pick(&mut self, object: &str) -> logic_env::Outcome {
                outcome(motion::pick(object))
            }
            fn place(&mut self, object: &str, place: &str) -> logic_env::Outcome {
                outcome(motion::place(object, place))
            }
            fn unfold(&mut self, object: &str, place: &str) -> logic_env::Outcome {
                outcome(motion::unfold(object, place))
            }
            fn call_robot(&mut self, role: &str, reason: &str) -> logic_env::Outcome {
                outcome(fleet::call_robot(role, reason))
            }
            fn set_knowledge(&mut self, key: &str, value: &str) {
                knowledge_write::set(key, value)
            }
            fn log(&mut self, message: &str) {
                logging::log(types::Level::Info, message)
            }
        }

        fn status(s: logic_env::Status) -> types::NodeStatus {
            match s {
                logic_env::Status::Running => types::NodeStatus::Running,
                logic_env::Status::Success => types::NodeStatus::Success,
                logic_env::Status::Failure => types::NodeStatus::Failure,
            }
        }

        static SLOT: std::sync::Mutex<Slot<$skill>> = std::sync::Mutex::new(Slot::new());

        fn slot() -> std::sync::MutexGuard<'static, Slot<$skill>> {
            SLOT.lock().unwrap_or_else(|poisoned| poisoned.into_inner())
        }

        struct Plugin;

        impl Guest for Plugin {
            fn start(params: Vec<types::Param>) -> types::NodeStatus {
                let params: Vec<logic_env::Param> =
                    params.into_iter().map(|p| (p.name, p.value)).collect();
                status(slot().start(&mut Env, &params))
            }
            fn tick() -> types::NodeStatus {
                status(slot().tick(&mut Env))
            }
            fn halt() {
                slot().halt(&mut Env)
            }
        }

        export!(Plugin);
    };
}
