//! The in-memory services as the environment of the native plugin logic
//! (`adaptask-plugin-logic`): the very situation a component sees, so a test
//! can compare a component with its native logic and the benchmark can measure
//! the native baseline.

use adaptask_plugin_logic::env::{Human, HumanKind, Posture, TriggerEnv};

use crate::memory::{MemoryKnowledge, MemoryWorld};
use crate::services::{self, Knowledge, Perception};

/// A trigger environment reading `world` and `knowledge`.
#[derive(Debug, Clone, Copy)]
pub struct NativeTrigger<'a> {
    /// What perception answers from.
    pub world: &'a MemoryWorld,
    /// The knowledge base.
    pub knowledge: &'a MemoryKnowledge,
}

impl TriggerEnv for NativeTrigger<'_> {
    fn knowledge(&self, key: &str) -> Option<String> {
        self.knowledge.get(key)
    }

    fn humans_in_room(&self, room: &str) -> Result<Vec<Human>, String> {
        Ok(self
            .world
            .humans_in_room(room)?
            .into_iter()
            .map(|h| Human {
                id: h.id,
                kind: kind(h.kind),
                posture: posture(h.posture),
                x: h.position.x,
                y: h.position.y,
            })
            .collect())
    }
}

/// The host's human kind as the logic's (what a guest's bindings do).
fn kind(k: services::HumanKind) -> HumanKind {
    match k {
        services::HumanKind::Patient => HumanKind::Patient,
        services::HumanKind::Nurse => HumanKind::Nurse,
        services::HumanKind::Visitor => HumanKind::Visitor,
        services::HumanKind::Staff => HumanKind::Staff,
        services::HumanKind::Other => HumanKind::Other,
    }
}

/// The host's posture as the logic's.
fn posture(p: services::Posture) -> Posture {
    match p {
        services::Posture::Standing => Posture::Standing,
        services::Posture::Sitting => Posture::Sitting,
        services::Posture::Lying => Posture::Lying,
        services::Posture::Walking => Posture::Walking,
        services::Posture::Unknown => Posture::Unknown,
    }
}
