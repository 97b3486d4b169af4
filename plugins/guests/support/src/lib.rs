//! Macros that turn the plain logic of `adaptask-plugin-logic` into components.
//!
//! Each plugin crate calls one macro, which generates the WIT bindings of its
//! world (from `wit/`, four levels up: `adaptask:mission@0.2.2`), implements the logic's environment
//! trait over the WIT imports and exports the `Guest` impl. The plugin crate
//! depends on `wit-bindgen` (the generated code names it).
//!
//! # Layout
//!
//! - [`trigger_plugin!`] — a `hospital-bound-trigger` from
//!   `fn(&dyn TriggerEnv, &[Param]) -> Result<Verdict, String>`.
//! - [`arena`] — the bump allocator trigger components use (their calls free
//!   everything they allocate).
//! - [`skill_plugin!`] — a `hospital-skill` from a type implementing `SkillLogic`:
//!   one state machine per `run`; a failing run's reason is the last line the
//!   logic logged (every failure path of the logic logs why).

pub mod arena;

pub use adaptask_plugin_logic as logic;

/// Defines a trigger component of the `hospital-bound-trigger` world: each
/// `binding` keeps its context's parameters, and its `evaluate` calls
/// `$logic` with them (the context crosses into the component once, when the
/// robot binds the trigger, not at every decision).
#[macro_export]
macro_rules! trigger_plugin {
    ($logic:path) => {
        wit_bindgen::generate!({ world: "hospital-bound-trigger", path: "../../../../wit" });

        #[global_allocator]
        static ALLOCATOR: $crate::arena::Arena = $crate::arena::Arena::new();

        use adaptask::mission::{hospital, knowledge, perception, types};
        use exports::adaptask::mission::trigger_binding;
        use $crate::logic::clinical::Mobility;
        use $crate::logic::env as logic_env;

        struct Env;

        impl logic_env::TriggerEnv for Env {
            fn mobility(&self, patient: &str) -> Result<Mobility, String> {
                Ok(match hospital::patient_mobility(patient)? {
                    hospital::Mobility::SelfSufficient => Mobility::SelfSufficient,
                    hospital::Mobility::NeedsHelp => Mobility::NeedsHelp,
                    hospital::Mobility::Bedridden => Mobility::Bedridden,
                })
            }
            fn count_in_room(&self, room: &str, except: Option<&str>) -> Result<u32, String> {
                perception::count_in_room(room, except)
            }
            fn knowledge(&self, key: &str) -> Option<String> {
                knowledge::get(key)
            }
            fn count_kind_in_room(&self, room: &str, kind: &str) -> Result<u32, String> {
                perception::count_kind_in_room(room, kind)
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
        }

        /// A trigger bound to one context: its parameters.
        struct Binding {
            params: Vec<logic_env::Param>,
        }

        impl trigger_binding::GuestBinding for Binding {
            fn new(ctx: types::Context) -> Self {
                Binding {
                    params: ctx.params.into_iter().map(|p| (p.name, p.value)).collect(),
                }
            }
            fn evaluate(&self) -> Result<types::Verdict, String> {
                $logic(&Env, &self.params).map(|v| types::Verdict {
                    holds: v.holds,
                    reason: v.reason,
                })
            }
        }

        struct Plugin;

        impl trigger_binding::Guest for Plugin {
            type Binding = Binding;
        }

        export!(Plugin);
    };
}

/// Defines a skill component whose `run` resource runs the state machine `$skill`.
#[macro_export]
macro_rules! skill_plugin {
    ($skill:ty) => {
        wit_bindgen::generate!({ world: "hospital-skill", path: "../../../../wit" });

        use adaptask::mission::{
            actions, fleet, hospital_actions, knowledge, knowledge_write, logging, motion,
            perception, types,
        };
        use exports::adaptask::mission::skill_run;
        use $crate::logic::env as logic_env;
        use $crate::logic::skills::SkillLogic as _;

        /// The WIT imports as the logic's environment; keeps the last line
        /// logged, which is the reason of a failure.
        #[derive(Default)]
        struct Env {
            last_log: Option<String>,
        }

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
                // WASI's wall clock shows simulation time since the run began.
                std::time::SystemTime::UNIX_EPOCH
                    .elapsed()
                    .map(|d| d.as_secs_f64())
                    .unwrap_or_default()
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
                outcome(hospital_actions::unfold_bed_table(object, place))
            }
            fn act(&mut self, action: &str, object: &str) -> logic_env::Outcome {
                outcome(actions::act(action, object))
            }
            fn knowledge(&self, key: &str) -> Option<String> {
                knowledge::get(key)
            }
            fn count_kind_within(&self, radius: f64, kind: &str) -> u32 {
                let pose = perception::own_pose();
                let center = types::Position {
                    x: pose.x,
                    y: pose.y,
                };
                perception::count_kind_within(center, radius, kind)
            }
            fn count_kind_in_room(&self, room: &str, kind: &str) -> Result<u32, String> {
                perception::count_kind_in_room(room, kind)
            }
            fn call_robot(&mut self, role: &str, reason: &str) -> logic_env::Outcome {
                outcome(fleet::call_robot(role, reason))
            }
            fn set_knowledge(&mut self, key: &str, value: &str) {
                knowledge_write::set(key, value)
            }
            fn log(&mut self, message: &str) {
                logging::log(types::Level::Info, message);
                self.last_log = Some(message.to_string());
            }
        }

        /// Where one run is.
        enum State {
            /// Constructed; the first tick starts the logic.
            New(Vec<logic_env::Param>),
            /// Started.
            Started($skill),
            /// Halted.
            Halted,
        }

        struct Run {
            state: std::cell::RefCell<State>,
            env: std::cell::RefCell<Env>,
        }

        impl Run {
            fn status(&self, s: logic_env::Status) -> types::Status {
                match s {
                    logic_env::Status::Running => types::Status::Running,
                    logic_env::Status::Success => types::Status::Success,
                    logic_env::Status::Failure => types::Status::Failure(
                        self.env
                            .borrow_mut()
                            .last_log
                            .take()
                            .unwrap_or_else(|| "the skill failed".to_string()),
                    ),
                }
            }
        }

        impl skill_run::GuestRun for Run {
            fn new(params: Vec<types::Param>) -> Self {
                Run {
                    state: std::cell::RefCell::new(State::New(
                        params.into_iter().map(|p| (p.name, p.value)).collect(),
                    )),
                    env: std::cell::RefCell::new(Env::default()),
                }
            }
            fn tick(&self) -> types::Status {
                let mut state = self.state.borrow_mut();
                let status = match &mut *state {
                    State::New(params) => {
                        let (started, status) =
                            <$skill>::start(&mut *self.env.borrow_mut(), params);
                        *state = State::Started(started);
                        status
                    }
                    State::Started(skill) => skill.tick(&mut *self.env.borrow_mut()),
                    State::Halted => {
                        return types::Status::Failure("the run was halted".to_string());
                    }
                };
                drop(state);
                self.status(status)
            }
            fn halt(&self) {
                let mut state = self.state.borrow_mut();
                if let State::Started(skill) = &mut *state {
                    skill.halt(&mut *self.env.borrow_mut());
                }
                *state = State::Halted;
            }
        }

        struct Plugin;

        impl skill_run::Guest for Plugin {
            type Run = Run;
        }

        export!(Plugin);
    };
}
