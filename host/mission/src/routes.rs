//! Route lengths through the map's route graph: one Dijkstra per source
//! place, cached, so a whole coalition costs one run per distinct place.

use std::cmp::Ordering;
use std::collections::{BinaryHeap, HashMap};

use crate::map::Map;

/// Shortest route lengths between places, computed lazily per source.
pub struct RouteLengths {
    index: HashMap<String, usize>,
    adjacency: Vec<Vec<(usize, f64)>>,
    cache: HashMap<usize, Vec<f64>>,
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
        for route in &map.routes {
            if let (Some(&a), Some(&b)) = (index.get(&route.from), index.get(&route.to)) {
                let length = positions[a].distance(&positions[b]);
                adjacency[a].push((b, length));
                adjacency[b].push((a, length));
            }
        }
        RouteLengths {
            index,
            adjacency,
            cache: HashMap::new(),
        }
    }

    /// The index of a place.
    pub fn place(&self, name: &str) -> Option<usize> {
        self.index.get(name).copied()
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
            .or_insert_with(|| dijkstra(adjacency, from));
        lengths.get(to).copied().filter(|l| l.is_finite())
    }
}

fn dijkstra(adjacency: &[Vec<(usize, f64)>], start: usize) -> Vec<f64> {
    let mut best = vec![f64::INFINITY; adjacency.len()];
    let mut frontier = BinaryHeap::new();
    best[start] = 0.0;
    frontier.push(Frontier {
        cost: 0.0,
        place: start,
    });
    while let Some(Frontier { cost, place }) = frontier.pop() {
        if cost > best[place] {
            continue;
        }
        for &(next, length) in &adjacency[place] {
            let candidate = cost + length;
            if candidate < best[next] {
                best[next] = candidate;
                frontier.push(Frontier {
                    cost: candidate,
                    place: next,
                });
            }
        }
    }
    best
}
