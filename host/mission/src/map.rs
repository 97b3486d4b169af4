//! The environment descriptor: named places, the route graph between them,
//! the world's observable events, the optional wall / room geometry the
//! simulation builds its world from, and the data objects and actions of the
//! simulated world ([`crate::world_data`]).
//!
//! This is the in-memory form of a mission folder's `map.yaml`; parsing and
//! located validation live with the rest of the mission-folder loader, route
//! lengths in [`crate::routes`].

use std::collections::BTreeMap;

use serde::{Deserialize, Serialize};

pub use crate::world_data::{
    MapAction, MapObject, Near, NewHolder, PersonCondition, RobotCondition,
};

/// A map: places, routes, and (optionally) walls and rooms.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct Map {
    /// Named places, world frame, metres.
    pub places: BTreeMap<String, Place>,
    /// Undirected routes between places; a route's length is the straight-line
    /// distance between its two places.
    pub routes: Vec<Route>,
    /// The world's observable events (kebab-case, e.g. `meal-loaded`), in
    /// file order; a human task's `done_when` must name one of them. Empty
    /// when map.yaml declares none (then any kebab-case name is accepted).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub events: Vec<String>,
    /// Wall segments (for the simulation).
    pub walls: Vec<Wall>,
    /// Named rectangular rooms (for the simulation and for "humans in room" perception).
    pub rooms: BTreeMap<String, Room>,
    /// The mission's data objects by name (see [`crate::world_data`]).
    #[serde(default, skip_serializing_if = "BTreeMap::is_empty")]
    pub objects: BTreeMap<String, MapObject>,
    /// The actions robots and people take on the objects, in file order.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub actions: Vec<MapAction>,
}

/// A named place.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Place {
    /// x in metres.
    pub x: f64,
    /// y in metres.
    pub y: f64,
}

/// An undirected route between two places.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub struct Route {
    /// One end.
    pub from: String,
    /// The other end.
    pub to: String,
}

/// A straight wall segment.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Wall {
    /// Start point (x, y) in metres.
    pub from: [f64; 2],
    /// End point (x, y) in metres.
    pub to: [f64; 2],
}

/// An axis-aligned rectangular room.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Room {
    /// Lower-left corner (x, y) in metres.
    pub min: [f64; 2],
    /// Upper-right corner (x, y) in metres.
    pub max: [f64; 2],
}

impl Room {
    /// Whether the point lies inside the room (borders included).
    pub fn contains(&self, x: f64, y: f64) -> bool {
        x >= self.min[0] && x <= self.max[0] && y >= self.min[1] && y <= self.max[1]
    }
}

impl Place {
    /// Straight-line distance to another place.
    pub fn distance(&self, other: &Place) -> f64 {
        ((self.x - other.x).powi(2) + (self.y - other.y).powi(2)).sqrt()
    }
}

impl Map {
    /// The room a point lies in, if any (first by name when rooms overlap).
    pub fn room_at(&self, x: f64, y: f64) -> Option<&str> {
        self.rooms
            .iter()
            .find(|(_, room)| room.contains(x, y))
            .map(|(name, _)| name.as_str())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn room_at_finds_the_room_holding_a_point() {
        let mut m = Map::default();
        m.rooms.insert(
            "kitchen".into(),
            Room {
                min: [0.0, 0.0],
                max: [2.0, 2.0],
            },
        );
        assert_eq!(m.room_at(1.0, 2.0), Some("kitchen"));
        assert_eq!(m.room_at(3.0, 1.0), None);
    }

    #[test]
    fn distance_is_euclidean() {
        let a = Place { x: 0.0, y: 0.0 };
        assert!((a.distance(&Place { x: 3.0, y: 4.0 }) - 5.0).abs() < 1e-12);
    }
}
