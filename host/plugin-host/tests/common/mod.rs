//! Shared by the integration tests: one host per test process, plugin bytes,
//! the food-delivery sample world, the native logic's environment over it,
//! and a one-run-at-a-time skill driver.

#![allow(dead_code)]

use std::sync::{Arc, OnceLock};

use adaptask_plugin_host::memory::{MemoryKnowledge, MemoryWorld};
use adaptask_plugin_host::services::{Human, HumanKind, Knowledge, Perception, Position, Posture};
use adaptask_plugin_host::{
    CallError, HostConfig, Plugin, PluginHost, PluginKind, RunId, SkillInstance, Status,
    TriggerContext,
};
use adaptask_plugin_logic::clinical::{self, Mobility};
use adaptask_plugin_logic::env::TriggerEnv;

mod food_delivery;
pub use food_delivery::food_delivery;

/// The process's host (pooling, fuel, no disk cache).
pub fn host() -> Arc<PluginHost> {
    static HOST: OnceLock<Arc<PluginHost>> = OnceLock::new();
    HOST.get_or_init(|| Arc::new(PluginHost::new(HostConfig::default()).expect("host starts")))
        .clone()
}

/// The bytes of a built plugin.
pub fn bytes(name: &str) -> Vec<u8> {
    adaptask_plugin_artifacts::by_name(name)
        .unwrap_or_else(|| panic!("no plugin `{name}` was built"))
        .bytes()
        .expect("component bytes are embedded")
}

/// A built plugin, loaded and checked as a plugin of `kind`.
pub fn load(name: &str, kind: PluginKind) -> Arc<Plugin> {
    host()
        .load(name, &bytes(name), Some(kind))
        .unwrap_or_else(|e| panic!("{e}"))
}

/// The standard trigger parameters of the food-delivery alternatives.
pub fn trigger_params() -> Vec<(String, String)> {
    vec![
        ("patient".into(), "inpatient".into()),
        ("room".into(), "patient_room".into()),
    ]
}

/// A trigger context with these parameters.
pub fn ctx(params: Vec<(String, String)>) -> TriggerContext {
    TriggerContext {
        mission: "food-delivery".into(),
        adaptable_task: "deliver_meal".into(),
        alternative: "bed_table_service".into(),
        robot: "carrier-1".into(),
        params,
    }
}

/// Parameters from pairs.
pub fn params(pairs: &[(&str, &str)]) -> Vec<(String, String)> {
    pairs
        .iter()
        .map(|(n, v)| (n.to_string(), v.to_string()))
        .collect()
}

/// The in-memory services as the native logic's environment (what a
/// guest's bindings do over the WIT imports).
pub struct NativeTrigger<'a> {
    /// What perception answers from.
    pub world: &'a MemoryWorld,
    /// The knowledge base.
    pub knowledge: &'a MemoryKnowledge,
}

impl TriggerEnv for NativeTrigger<'_> {
    fn mobility(&self, patient: &str) -> Result<Mobility, String> {
        clinical::mobility(|k| self.knowledge.get(k), patient)
    }
    fn count_in_room(&self, room: &str, except: Option<&str>) -> Result<u32, String> {
        self.world.count_in_room(room, except)
    }
    fn knowledge(&self, key: &str) -> Option<String> {
        self.knowledge.get(key)
    }
    fn count_kind_in_room(&self, room: &str, kind: &str) -> Result<u32, String> {
        self.world.count_kind_in_room(room, kind)
    }
    fn object_state(&self, name: &str) -> Option<adaptask_plugin_logic::env::ObjectInfo> {
        self.world
            .object_state(name)
            .map(|o| adaptask_plugin_logic::env::ObjectInfo {
                name: o.name,
                state: o.state,
                holder: o.holder,
                x: o.position.x,
                y: o.position.y,
            })
    }
}

/// A skill status without its reason, for comparisons.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum St {
    /// Running.
    Running,
    /// Success.
    Success,
    /// Failure (the reason is in [`Skill::reason`]).
    Failure,
}

/// Drives one run at a time on a skill instance, like the robot's sequencer.
pub struct Skill {
    /// The instance.
    pub instance: SkillInstance,
    run: Option<RunId>,
    /// The reason of the last failure.
    pub reason: Option<String>,
}

impl Skill {
    /// A driver over `instance`.
    pub fn new(instance: SkillInstance) -> Self {
        Self {
            instance,
            run: None,
            reason: None,
        }
    }

    fn status(&mut self, s: Result<Status, CallError>) -> Result<St, CallError> {
        Ok(match s? {
            Status::Running => St::Running,
            Status::Success => {
                self.run = None;
                St::Success
            }
            Status::Failure(reason) => {
                self.run = None;
                self.reason = Some(reason);
                St::Failure
            }
        })
    }

    /// Starts a run (halting the one under way) and ticks it once.
    pub fn start(&mut self, params: &[(String, String)]) -> Result<St, CallError> {
        self.halt()?;
        let run = self.instance.start(params)?;
        self.run = Some(run);
        self.tick()
    }

    /// Ticks the run under way.
    pub fn tick(&mut self) -> Result<St, CallError> {
        let Some(run) = self.run else {
            return Err(CallError::NoRun {
                plugin: self.instance.plugin().name().to_string(),
            });
        };
        let s = self.instance.tick(run);
        self.status(s)
    }

    /// Halts the run under way, if any.
    pub fn halt(&mut self) -> Result<(), CallError> {
        match self.run.take() {
            Some(run) => self.instance.halt(run),
            None => Ok(()),
        }
    }
}

/// A human standing at a point.
pub fn human(id: &str, kind: HumanKind, x: f64, y: f64) -> Human {
    Human {
        id: id.into(),
        kind,
        posture: Posture::Standing,
        position: Position { x, y },
    }
}
