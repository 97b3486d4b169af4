//! The simulator's perception answers as the plugin host's types: how a
//! robot (and `adaptask plugin check --mission`) presents people and objects
//! to plugins.

use adaptask_plugin_host::services::{
    Human, HumanKind as PluginHumanKind, ObjectInfo, Position, Posture,
};
use adaptask_sim::perception::{self, PerceivedHuman};
use adaptask_sim_ipc::{HumanKind, HumanPosture, WorldState};

/// A perceived person, with the hospital interface's kind and posture
/// (residents are patients; every kind of staff is `staff`).
pub fn human(h: PerceivedHuman) -> Human {
    Human {
        id: h.id,
        kind: match h.kind {
            HumanKind::Inpatient | HumanKind::Resident => PluginHumanKind::Patient,
            HumanKind::Visitor => PluginHumanKind::Visitor,
            HumanKind::Nurse => PluginHumanKind::Nurse,
            HumanKind::KitchenAssistant
            | HumanKind::Technician
            | HumanKind::Caregiver
            | HumanKind::Receptionist
            | HumanKind::EntranceManager
            | HumanKind::HealthcareOperator
            | HumanKind::Pharmacist => PluginHumanKind::Staff,
        },
        posture: match h.posture {
            HumanPosture::Standing => Posture::Standing,
            HumanPosture::InBed => Posture::Lying,
            HumanPosture::ByTable => Posture::Sitting,
        },
        position: Position { x: h.x, y: h.y },
    }
}

/// Object `name` as robot `robot` perceives it in `state` (its own instance
/// of a per-robot object), where the world state puts it. `None` when
/// nothing of that name is seen.
pub fn object_info(state: &WorldState, robot: &str, name: &str) -> Option<ObjectInfo> {
    let object = perception::object_state_for(state, robot, name).ok()?;
    Some(ObjectInfo {
        name: object.name,
        state: object.state,
        holder: object.holder,
        position: Position {
            x: object.x,
            y: object.y,
        },
    })
}
