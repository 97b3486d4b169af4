//! What the page draws, as JSON: [`WorldView`] (robots, people and objects
//! of one world state) and [`mission_view`] (the iHTN, the alternatives and
//! the map).

use adaptask_mission::MissionFolder;
use adaptask_sim_ipc::{HumanKind, HumanPosture, HumanStatus, NavStatus, WorldState};
use serde::Serialize;

/// One robot's pose and navigation state.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct RobotView {
    /// Robot id.
    pub id: String,
    /// Position, metres.
    pub x: f64,
    /// Position, metres.
    pub y: f64,
    /// Heading, radians.
    pub theta: f64,
    /// `idle`, `driving`, `arrived`, … ([`NavStatus`]).
    pub nav: String,
}

/// One person.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct HumanView {
    /// Person id.
    pub id: String,
    /// Position, metres.
    pub x: f64,
    /// Position, metres.
    pub y: f64,
    /// `patient`, `nurse`, ….
    pub kind: String,
    /// Present, absent, ….
    pub status: String,
    /// Lying, sitting, ….
    pub posture: String,
}

/// One object of the world.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ObjectView {
    /// Object name.
    pub name: String,
    /// Its state (`on-tray`, `on-table`, …).
    pub state: String,
    /// Who holds it (a robot or person id), empty when nobody does.
    pub holder: String,
    /// Position, metres.
    pub x: f64,
    /// Position, metres.
    pub y: f64,
}

/// One world state, as the page draws it.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct WorldView {
    /// The simulation step.
    pub step: u64,
    /// Simulated time, seconds.
    pub time_s: f64,
    /// Robots.
    pub robots: Vec<RobotView>,
    /// People.
    pub humans: Vec<HumanView>,
    /// Objects.
    pub objects: Vec<ObjectView>,
}

fn code_name<T>(code: u8, decode: fn(u8) -> Option<T>, name: fn(T) -> &'static str) -> String {
    decode(code).map_or_else(|| format!("code {code}"), |v| name(v).to_string())
}

impl WorldView {
    /// The view of `state`.
    pub fn of(state: &WorldState) -> WorldView {
        WorldView {
            step: state.step,
            time_s: state.step as f64 * state.dt,
            robots: state
                .robots()
                .iter()
                .map(|r| RobotView {
                    id: r.id.as_str().to_string(),
                    x: r.x,
                    y: r.y,
                    theta: r.theta,
                    nav: code_name(r.nav, NavStatus::from_code, NavStatus::as_str),
                })
                .collect(),
            humans: state
                .humans()
                .iter()
                .map(|h| HumanView {
                    id: h.id.as_str().to_string(),
                    x: h.x,
                    y: h.y,
                    kind: code_name(h.kind, HumanKind::from_code, HumanKind::as_str),
                    status: code_name(h.status, HumanStatus::from_code, HumanStatus::as_str),
                    posture: code_name(h.posture, HumanPosture::from_code, HumanPosture::as_str),
                })
                .collect(),
            objects: state
                .objects()
                .iter()
                .map(|o| ObjectView {
                    name: o.name.as_str().to_string(),
                    state: o.state.as_str().to_string(),
                    holder: o.holder.as_str().to_string(),
                    x: o.x,
                    y: o.y,
                })
                .collect(),
        }
    }
}

/// The mission as the page draws it: its name, task tree, alternatives
/// (each with the task it refines and its sub-mission) and map.
pub fn mission_view(folder: &MissionFolder) -> serde_json::Value {
    serde_json::json!({
        "name": folder.mission.name,
        "root": folder.mission.root,
        "alternatives": folder.alternatives.iter().map(|a| serde_json::json!({
            "name": a.name,
            "refines": a.refines,
            "priority": a.priority,
            "default": a.default,
            "root": a.root,
        })).collect::<Vec<_>>(),
        "map": folder.map,
    })
}

/// What changes the mission view: the alternatives' names and sub-missions.
pub(crate) fn mission_key(folder: &MissionFolder) -> String {
    folder
        .alternatives
        .iter()
        .map(|a| format!("{}>{}:{}", a.refines, a.name, a.priority))
        .collect::<Vec<_>>()
        .join(",")
}
