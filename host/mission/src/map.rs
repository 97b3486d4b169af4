//! The environment descriptor: named places, the route graph between them,
//! and the optional wall / room geometry the simulation builds its world from.
//!
//! This is the in-memory form of a mission folder's `map.yaml`; parsing and
//! located validation live with the rest of the mission-folder loader.

use std::cmp::Ordering;
use std::collections::{BTreeMap, BinaryHeap};

use serde::{Deserialize, Serialize};

/// A map: places, routes, and (optionally) walls and rooms.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct Map {
    /// Named places, world frame, metres.
    pub places: BTreeMap<String, Place>,
    /// Undirected routes between places; a route's length is the straight-line
    /// distance between its two places.
    pub routes: Vec<Route>,
    /// Wall segments (for the simulation).
    pub walls: Vec<Wall>,
    /// Named rectangular rooms (for the simulation and for "humans in room" perception).
    pub rooms: BTreeMap<String, Room>,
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

/// A shortest route through the route graph.
#[derive(Debug, Clone, PartialEq)]
pub struct Path {
    /// Places visited, first = start, last = goal.
    pub places: Vec<String>,
    /// Total length in metres.
    pub length: f64,
}

#[derive(PartialEq)]
struct Frontier {
    cost: f64,
    place: usize,
}

impl Eq for Frontier {}

impl Ord for Frontier {
    fn cmp(&self, other: &Self) -> Ordering {
        other
            .cost
            .total_cmp(&self.cost)
            .then_with(|| other.place.cmp(&self.place))
    }
}

impl PartialOrd for Frontier {
    fn partial_cmp(&self, other: &Self) -> Option<Ordering> {
        Some(self.cmp(other))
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

    /// Shortest route between two places (Dijkstra over the route graph), or
    /// `None` when either place is unknown or no route connects them.
    pub fn shortest_path(&self, from: &str, to: &str) -> Option<Path> {
        let names: Vec<&String> = self.places.keys().collect();
        let index = |name: &str| names.iter().position(|n| n.as_str() == name);
        let (start, goal) = (index(from)?, index(to)?);
        let mut adjacency: Vec<Vec<(usize, f64)>> = vec![Vec::new(); names.len()];
        for route in &self.routes {
            let (Some(a), Some(b)) = (index(&route.from), index(&route.to)) else {
                continue;
            };
            let length = self.places[names[a]].distance(&self.places[names[b]]);
            adjacency[a].push((b, length));
            adjacency[b].push((a, length));
        }
        let mut best = vec![f64::INFINITY; names.len()];
        let mut previous = vec![usize::MAX; names.len()];
        let mut frontier = BinaryHeap::new();
        best[start] = 0.0;
        frontier.push(Frontier {
            cost: 0.0,
            place: start,
        });
        while let Some(Frontier { cost, place }) = frontier.pop() {
            if place == goal {
                break;
            }
            if cost > best[place] {
                continue;
            }
            for &(next, length) in &adjacency[place] {
                let candidate = cost + length;
                if candidate < best[next] {
                    best[next] = candidate;
                    previous[next] = place;
                    frontier.push(Frontier {
                        cost: candidate,
                        place: next,
                    });
                }
            }
        }
        if !best[goal].is_finite() {
            return None;
        }
        let mut places = vec![names[goal].clone()];
        let mut at = goal;
        while at != start {
            at = previous[at];
            places.push(names[at].clone());
        }
        places.reverse();
        Some(Path {
            places,
            length: best[goal],
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn map() -> Map {
        let mut m = Map::default();
        for (n, x, y) in [
            ("h", 0.0, 0.0),
            ("a", 3.0, 0.0),
            ("b", 3.0, 4.0),
            ("c", 9.0, 9.0),
        ] {
            m.places.insert(n.into(), Place { x, y });
        }
        for (a, b) in [("h", "a"), ("a", "b"), ("h", "b")] {
            m.routes.push(Route {
                from: a.into(),
                to: b.into(),
            });
        }
        m
    }

    #[test]
    fn shortest_path_prefers_the_direct_route() {
        let p = map().shortest_path("h", "b").expect("connected");
        assert_eq!(p.places, ["h", "b"]);
        assert!((p.length - 5.0).abs() < 1e-9);
    }

    #[test]
    fn disconnected_place_has_no_path() {
        assert_eq!(map().shortest_path("h", "c"), None);
        assert_eq!(map().shortest_path("h", "nowhere"), None);
    }
}
