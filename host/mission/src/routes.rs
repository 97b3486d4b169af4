//! The route graph of a map, indexed once: shortest route lengths (one
//! Dijkstra per source place, `pathfinding`'s `dijkstra_all`, cached, so a
//! whole coalition costs one run per distinct place) and connected components
//! (`pathfinding`'s `separate_components`) for the reachability checks.

use std::collections::HashMap;

use crate::map::Map;

/// Lengths are searched in whole nanometres (Dijkstra needs totally ordered
/// costs); the length reported is the exact `f64` sum along the path found.
const NM_PER_M: f64 = 1e9;

/// Shortest route lengths between places, computed lazily per source, and
/// which places are connected.
pub struct RouteLengths {
    index: HashMap<String, usize>,
    adjacency: Vec<Vec<(usize, f64)>>,
    component: Vec<usize>,
    cache: HashMap<usize, Vec<f64>>,
}

impl RouteLengths {
    /// Indexes the map's places and routes.
    pub fn new(map: &Map) -> Self {
        let index: HashMap<String, usize> = map
            .places
            .keys()
            .enumerate()
            .map(|(i, n)| (n.clone(), i))
            .collect();
        let positions: Vec<_> = map.places.values().copied().collect();
        let mut adjacency = vec![Vec::new(); index.len()];
        // Every place is a group of its own, every route joins two.
        let mut groups: Vec<Vec<usize>> = (0..index.len()).map(|i| vec![i]).collect();
        for route in &map.routes {
            if let (Some(&a), Some(&b)) = (index.get(&route.from), index.get(&route.to)) {
                let length = positions[a].distance(&positions[b]);
                adjacency[a].push((b, length));
                adjacency[b].push((a, length));
                groups.push(vec![a, b]);
            }
        }
        let (of_place, _) =
            pathfinding::undirected::connected_components::separate_components(&groups);
        let component = (0..index.len())
            .map(|i| of_place.get(&i).copied().unwrap_or(usize::MAX))
            .collect();
        RouteLengths {
            index,
            adjacency,
            component,
            cache: HashMap::new(),
        }
    }

    /// The index of a place.
    pub fn place(&self, name: &str) -> Option<usize> {
        self.index.get(name).copied()
    }

    /// Whether two places are connected by routes (false when either is unknown).
    pub fn connected(&self, a: &str, b: &str) -> bool {
        match (self.place(a), self.place(b)) {
            (Some(a), Some(b)) => self.component[a] == self.component[b],
            _ => false,
        }
    }

    /// Shortest route length between two places; `None` when unknown or disconnected.
    pub fn length(&mut self, from: usize, to: usize) -> Option<f64> {
        if from == to {
            return Some(0.0);
        }
        let adjacency = &self.adjacency;
        let lengths = self
            .cache
            .entry(from)
            .or_insert_with(|| shortest_from(adjacency, from));
        lengths.get(to).copied().filter(|l| l.is_finite())
    }
}

/// Route lengths from `start` to every place (infinite when unreachable).
fn shortest_from(adjacency: &[Vec<(usize, f64)>], start: usize) -> Vec<f64> {
    let parents = pathfinding::directed::dijkstra::dijkstra_all(&start, |&p| {
        adjacency[p]
            .iter()
            .map(|&(next, length)| (next, (length * NM_PER_M).round() as u64))
    });
    // Exact lengths along the tree: each place after its parent (walked up
    // to a known place, then filled back down).
    let mut best = vec![f64::INFINITY; adjacency.len()];
    best[start] = 0.0;
    let edge = |from: usize, to: usize| {
        adjacency[from]
            .iter()
            .filter(|(n, _)| *n == to)
            .map(|(_, l)| *l)
            .fold(f64::INFINITY, f64::min)
    };
    let mut places: Vec<usize> = parents.keys().copied().collect();
    places.sort_unstable();
    let mut chain = Vec::new();
    for place in places {
        let mut at = place;
        while !best[at].is_finite() {
            chain.push(at);
            match parents.get(&at) {
                Some(&(parent, _)) => at = parent,
                None => break,
            }
        }
        while let Some(p) = chain.pop() {
            if let Some(&(parent, _)) = parents.get(&p) {
                best[p] = best[parent] + edge(parent, p);
            }
        }
    }
    best
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::map::{Place, Route};

    fn map(places: &[(&str, f64, f64)], routes: &[(&str, &str)]) -> Map {
        Map {
            places: places
                .iter()
                .map(|&(n, x, y)| (n.to_string(), Place { x, y }))
                .collect(),
            routes: routes
                .iter()
                .map(|&(a, b)| Route {
                    from: a.into(),
                    to: b.into(),
                })
                .collect(),
            ..Map::default()
        }
    }

    #[test]
    fn shortest_lengths_and_components_come_from_one_graph() {
        // A route is as long as the straight line between its places: a–c is
        // 5 m, a–b–c 7 m; e sits on b (a zero-length route); d is an island.
        let m = map(
            &[
                ("a", 0.0, 0.0),
                ("b", 3.0, 0.0),
                ("c", 3.0, 4.0),
                ("d", 9.0, 9.0),
                ("e", 3.0, 0.0),
            ],
            &[("a", "b"), ("b", "c"), ("a", "c"), ("b", "e")],
        );
        let mut routes = RouteLengths::new(&m);
        let p = |n: &str| routes.place(n).expect("place");
        let (a, c, d, e) = (p("a"), p("c"), p("d"), p("e"));
        assert_eq!(routes.length(a, c), Some(5.0));
        assert_eq!(routes.length(c, e), Some(4.0));
        assert_eq!(routes.length(a, d), None);
        assert!(routes.connected("a", "e"));
        assert!(!routes.connected("a", "d"));
        assert!(!routes.connected("a", "nowhere"));
    }
}
