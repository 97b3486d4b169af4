//! Perception for plugins: plain-Rust answers computed from a [`WorldState`]
//! (the IPC payload, so robot hosts in other processes answer the same way)
//! and the map's rooms: people (all, or of one kind by the kind's name), the
//! objects (the mission's data objects, a per-robot object as the
//! perceiving robot's own instance), poses.

use adaptask_mission::map::Map;
use adaptask_sim_ipc::{
    HumanKind, HumanPosture, HumanState, HumanStatus, NavStatus, ObjectState, WorldState,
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
    /// Name (map.yaml `objects:`, e.g. `locked_drawer`).
    pub name: String,
    /// Its state, e.g. `in-drawer`.
    pub state: String,
    /// Robot, person or place holding it, if any.
    pub holder: Option<String>,
    /// Where the payload puts it (its holder's position, its place's
    /// coordinates, or where it was left), x in metres.
    pub x: f64,
    /// y in metres.
    pub y: f64,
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

/// How many people of the kind named `kind` (e.g. `nurse`, see
/// [`HumanKind::as_str`]) are inside room `room`; an unknown kind counts nobody.
pub fn count_kind_in_room(
    world: &WorldState,
    map: &Map,
    room: &str,
    kind: &str,
) -> Result<u32, PerceptionError> {
    let area = map
        .rooms
        .get(room)
        .ok_or_else(|| PerceptionError::UnknownRoom(room.to_string()))?;
    Ok(count(
        world
            .humans()
            .iter()
            .filter(|h| area.contains(h.x, h.y) && of_kind(h, kind)),
    ))
}

/// How many people of the kind named `kind` are within `radius` metres of
/// (x, y); an unknown kind counts nobody.
pub fn count_kind_within(world: &WorldState, x: f64, y: f64, radius: f64, kind: &str) -> u32 {
    count(
        world.humans().iter().filter(|h| {
            ((h.x - x).powi(2) + (h.y - y).powi(2)).sqrt() <= radius && of_kind(h, kind)
        }),
    )
}

fn of_kind(h: &HumanState, kind: &str) -> bool {
    HumanKind::parse(kind).is_some_and(|k| k.code() == h.kind)
}

fn count<'a>(people: impl Iterator<Item = &'a HumanState>) -> u32 {
    u32::try_from(people.count()).unwrap_or(u32::MAX)
}

/// The state of object `name`: its first entry in the world state (for a
/// per-robot object, whichever robot's instance comes first; robots perceive
/// their own with [`object_state_for`]).
pub fn object_state(world: &WorldState, name: &str) -> Result<PerceivedObject, PerceptionError> {
    let o = world
        .objects()
        .iter()
        .find(|o| o.name.as_str() == name)
        .ok_or_else(|| PerceptionError::UnknownObject(name.to_string()))?;
    Ok(perceived_object(o))
}

/// The state of object `name` as robot `robot` perceives it: when several
/// entries share the name (a `per_robot` object has one instance per robot,
/// held by that robot), the one `robot` holds; otherwise the only one.
pub fn object_state_for(
    world: &WorldState,
    robot: &str,
    name: &str,
) -> Result<PerceivedObject, PerceptionError> {
    let mut named = world.objects().iter().filter(|o| o.name.as_str() == name);
    let first = named
        .next()
        .ok_or_else(|| PerceptionError::UnknownObject(name.to_string()))?;
    let own = std::iter::once(first)
        .chain(named)
        .find(|o| o.holder.as_str() == robot)
        .unwrap_or(first);
    Ok(perceived_object(own))
}

fn perceived_object(o: &ObjectState) -> PerceivedObject {
    PerceivedObject {
        name: o.name.as_str().to_string(),
        state: o.state.as_str().to_string(),
        holder: (!o.holder.is_empty()).then(|| o.holder.as_str().to_string()),
        x: o.x,
        y: o.y,
    }
}

/// The navigation status of robot `robot` (idle, moving, arrived, or a failure with its reason).
pub fn nav_status(world: &WorldState, robot: &str) -> Result<NavStatus, PerceptionError> {
    world
        .robot(robot)
        .map(|r| r.nav_status())
        .ok_or_else(|| PerceptionError::UnknownRobot(robot.to_string()))
}

#[cfg(test)]
mod tests {
    use super::*;
    use adaptask_sim_ipc::Name;

    fn object(name: &str, holder: &str, state: &str) -> ObjectState {
        ObjectState {
            name: Name::new(name).expect("short"),
            holder: Name::new(holder).expect("short"),
            state: Name::new(state).expect("short"),
            ..ObjectState::default()
        }
    }

    #[test]
    fn objects_read_their_state_text_and_robots_their_own_instance() {
        let mut world = WorldState::default();
        world.objects[0] = object("jug", "r1", "on-shelf");
        world.objects[1] = object("glass", "r1", "empty");
        world.objects[2] = object("glass", "r2", "full");
        world.object_count = 3;
        let jug = object_state(&world, "jug").expect("jug");
        assert_eq!(
            (jug.state.as_str(), jug.holder.as_deref()),
            ("on-shelf", Some("r1"))
        );
        assert_eq!(object_state(&world, "glass").expect("glass").state, "empty");
        let own = object_state_for(&world, "r2", "glass").expect("r2's glass");
        assert_eq!(
            (own.state.as_str(), own.holder.as_deref()),
            ("full", Some("r2"))
        );
        let other = object_state_for(&world, "r3", "glass").expect("a glass");
        assert_eq!(
            other.state, "empty",
            "a robot with no instance sees the first"
        );
        assert_eq!(
            object_state_for(&world, "r1", "cup"),
            Err(PerceptionError::UnknownObject("cup".into()))
        );
    }
}
