//! Perception for plugins: plain-Rust answers computed from a [`WorldState`]
//! (the IPC payload, so robot hosts in other processes answer the same way)
//! and the map's rooms.

use adaptask_mission::map::Map;
use adaptask_sim_ipc::{
    HumanKind, HumanPosture, HumanState, HumanStatus, NavStatus, ObjectKind, ObjectStatus,
    WorldState,
};

/// A robot's pose.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Pose {
    /// x, metres.
    pub x: f64,
    /// y, metres.
    pub y: f64,
    /// Heading, radians.
    pub theta: f64,
}

/// A person as perceived.
#[derive(Debug, Clone, PartialEq)]
pub struct PerceivedHuman {
    /// Id.
    pub id: String,
    /// Kind.
    pub kind: HumanKind,
    /// Clinical state (NotApplicable for non-patients).
    pub status: HumanStatus,
    /// Posture.
    pub posture: HumanPosture,
    /// x.
    pub x: f64,
    /// y.
    pub y: f64,
}

/// An object as perceived.
#[derive(Debug, Clone, PartialEq)]
pub struct PerceivedObject {
    /// Name (`meal`, `bed_table`).
    pub name: String,
    /// Kind.
    pub kind: ObjectKind,
    /// State.
    pub status: ObjectStatus,
    /// Robot or person holding it, if any.
    pub holder: Option<String>,
}

/// Errors of perception queries.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum PerceptionError {
    /// No robot with this id in the world state.
    #[error("no robot `{0}` in the world")]
    UnknownRobot(String),
    /// No room with this name on the map.
    #[error("no room `{0}` on the map")]
    UnknownRoom(String),
    /// No object with this name.
    #[error("no object `{0}` in the world")]
    UnknownObject(String),
}

fn perceived(h: &HumanState) -> PerceivedHuman {
    PerceivedHuman {
        id: h.id.as_str().to_string(),
        kind: HumanKind::from_code(h.kind).unwrap_or(HumanKind::Visitor),
        status: HumanStatus::from_code(h.status).unwrap_or(HumanStatus::NotApplicable),
        posture: HumanPosture::from_code(h.posture).unwrap_or(HumanPosture::Standing),
        x: h.x,
        y: h.y,
    }
}

/// The pose of robot `robot`.
pub fn own_pose(world: &WorldState, robot: &str) -> Result<Pose, PerceptionError> {
    world
        .robot(robot)
        .map(|r| Pose {
            x: r.x,
            y: r.y,
            theta: r.theta,
        })
        .ok_or_else(|| PerceptionError::UnknownRobot(robot.to_string()))
}

/// The people inside room `room`.
pub fn humans_in_room(
    world: &WorldState,
    map: &Map,
    room: &str,
) -> Result<Vec<PerceivedHuman>, PerceptionError> {
    let area = map
        .rooms
        .get(room)
        .ok_or_else(|| PerceptionError::UnknownRoom(room.to_string()))?;
    Ok(world
        .humans()
        .iter()
        .filter(|h| area.contains(h.x, h.y))
        .map(perceived)
        .collect())
}

/// The people within `radius` metres of (x, y).
pub fn humans_within(world: &WorldState, x: f64, y: f64, radius: f64) -> Vec<PerceivedHuman> {
    world
        .humans()
        .iter()
        .filter(|h| ((h.x - x).powi(2) + (h.y - y).powi(2)).sqrt() <= radius)
        .map(perceived)
        .collect()
}

/// The state of object `name`.
pub fn object_state(world: &WorldState, name: &str) -> Result<PerceivedObject, PerceptionError> {
    let o = world
        .objects()
        .iter()
        .find(|o| o.name.as_str() == name)
        .ok_or_else(|| PerceptionError::UnknownObject(name.to_string()))?;
    Ok(PerceivedObject {
        name: name.to_string(),
        kind: ObjectKind::from_code(o.kind).unwrap_or(ObjectKind::Meal),
        status: ObjectStatus::from_code(o.status).unwrap_or(ObjectStatus::InKitchen),
        holder: (!o.holder.is_empty()).then(|| o.holder.as_str().to_string()),
    })
}

/// The navigation status of robot `robot` (idle, moving, arrived, or a failure with its reason).
pub fn nav_status(world: &WorldState, robot: &str) -> Result<NavStatus, PerceptionError> {
    world
        .robot(robot)
        .map(|r| r.nav_status())
        .ok_or_else(|| PerceptionError::UnknownRobot(robot.to_string()))
}
