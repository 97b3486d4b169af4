//! Checking where robots and people start: a robot's footprint must not
//! touch a wall (the bed and the table are walls), a person standing or
//! sitting, or another robot's footprint; a person's disc must not touch a
//! wall; when the map has rooms, every centre must lie in one; and nobody
//! but a person in bed may stand where walls enclose them (inside the bed's
//! or the table's outline), from where they reach no place of the map.
//! The one check `run` (through [`World::new`](crate::World::new)) and
//! `check` (through [`crate::check_starts`]) make.

use std::collections::BTreeMap;

use adaptask_mission::map::Map;
use adaptask_sim_ipc::HumanPosture;

use crate::grid::Grid;
use crate::nav::{GOAL_TOLERANCE, dist};
use crate::schedule::enters_later;
use crate::world::{HUMAN_RADIUS, HumanSpec, RobotSpec, WALL_HALF_THICKNESS, WALL_OVERHANG};

/// What a start pose runs into.
#[derive(Debug, Clone, PartialEq)]
pub enum Obstacle {
    /// A coordinate is NaN or infinite.
    NotFinite,
    /// The map has rooms and the robot's centre lies in none of them.
    OutsideRooms,
    /// A wall of `map.yaml` (its collider: the segment, 0.03 m each side, 0.02 m past each end).
    Wall {
        /// One end.
        from: [f64; 2],
        /// The other end.
        to: [f64; 2],
    },
    /// A person who is not in bed (a disc of [`HUMAN_RADIUS`]).
    Person {
        /// The person's id.
        id: String,
        /// Where the person is.
        at: [f64; 2],
    },
    /// Another robot's footprint.
    Robot {
        /// The other robot's id.
        id: String,
        /// Where it starts.
        at: [f64; 2],
    },
    /// Walls enclose the spot: from it no place of the map can be reached
    /// (inside the bed's or the table's outline, or a closed room).
    Enclosed,
}

impl std::fmt::Display for Obstacle {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let point = |p: &[f64; 2]| format!("({:.2}, {:.2})", p[0], p[1]);
        match self {
            Self::NotFinite => write!(f, "a coordinate is not a finite number"),
            Self::OutsideRooms => write!(f, "its centre lies outside every room of the map"),
            Self::Wall { from, to } => write!(
                f,
                "its footprint hits the wall from {} to {}",
                point(from),
                point(to)
            ),
            Self::Person { id, at } => {
                write!(f, "its footprint overlaps person `{id}` at {}", point(at))
            }
            Self::Robot { id, at } => {
                write!(f, "its footprint overlaps robot `{id}` at {}", point(at))
            }
            Self::Enclosed => write!(
                f,
                "walls enclose the spot, so no place of the map can be reached from it (is it inside the bed's or the table's outline?); move it into the open"
            ),
        }
    }
}

/// Distance from `p` to a wall's collider (a box around the segment).
fn wall_distance(p: [f64; 2], from: [f64; 2], to: [f64; 2]) -> f64 {
    let (dx, dy) = (to[0] - from[0], to[1] - from[1]);
    let length = (dx * dx + dy * dy).sqrt();
    let (ux, uy) = if length > 0.0 {
        (dx / length, dy / length)
    } else {
        (1.0, 0.0)
    };
    let (cx, cy) = ((from[0] + to[0]) / 2.0, (from[1] + to[1]) / 2.0);
    let (rx, ry) = (p[0] - cx, p[1] - cy);
    let along = (rx * ux + ry * uy).abs() - (length / 2.0 + WALL_OVERHANG);
    let across = (ry * ux - rx * uy).abs() - WALL_HALF_THICKNESS;
    along.max(0.0).hypot(across.max(0.0))
}

/// What `robot`'s footprint at its start pose runs into, given the map, the
/// people and the robots `placed` before it; `None` when it is free.
/// Touching (distance equal to the sum of the radii) is allowed.
pub fn start_pose_obstacle(
    map: &Map,
    humans: &[HumanSpec],
    placed: &[RobotSpec],
    robot: &RobotSpec,
) -> Option<Obstacle> {
    let (p, radius) = ([robot.x, robot.y], robot.model.radius);
    if !(robot.x.is_finite() && robot.y.is_finite() && robot.theta.is_finite()) {
        return Some(Obstacle::NotFinite);
    }
    if !map.rooms.is_empty() && !map.rooms.values().any(|r| r.contains(p[0], p[1])) {
        return Some(Obstacle::OutsideRooms);
    }
    if let Some(wall) = map
        .walls
        .iter()
        .find(|w| wall_distance(p, w.from, w.to) < radius)
    {
        return Some(Obstacle::Wall {
            from: wall.from,
            to: wall.to,
        });
    }
    if let Some(person) = humans
        .iter()
        .filter(|h| h.posture != HumanPosture::InBed)
        .find(|h| dist(p, [h.x, h.y]) < radius + HUMAN_RADIUS)
    {
        return Some(Obstacle::Person {
            id: person.id.clone(),
            at: [person.x, person.y],
        });
    }
    placed
        .iter()
        .find(|other| dist(p, [other.x, other.y]) < radius + other.model.radius)
        .map(|other| Obstacle::Robot {
            id: other.id.clone(),
            at: [other.x, other.y],
        })
}

/// What a person's disc at their start position runs into, given the map;
/// `None` when it is free. (Whether walls enclose it is [`Reach`]'s part.)
pub fn person_start_obstacle(map: &Map, human: &HumanSpec) -> Option<Obstacle> {
    let p = [human.x, human.y];
    if !(p[0].is_finite() && p[1].is_finite()) {
        return Some(Obstacle::NotFinite);
    }
    if !map.rooms.is_empty() && !map.rooms.values().any(|r| r.contains(p[0], p[1])) {
        return Some(Obstacle::OutsideRooms);
    }
    map.walls
        .iter()
        .find(|w| wall_distance(p, w.from, w.to) < HUMAN_RADIUS)
        .map(|wall| Obstacle::Wall {
            from: wall.from,
            to: wall.to,
        })
}

/// Whether walls enclose a disc of `radius` at `p`: it can reach no place
/// of the map (a map without places encloses nothing). The check a world
/// makes of every start pose, for a caller that draws poses of its own.
pub fn walls_enclose(map: &Map, p: [f64; 2], radius: f64) -> bool {
    Reach::new(map).encloses(p, radius)
}

/// Whether spots reach a place of the map, over the walls' occupancy grid
/// of each footprint radius (built once per radius).
pub(crate) struct Reach<'a> {
    map: &'a Map,
    /// Per footprint radius (its bits): the walls' grid and the cells near
    /// the places (the goal of [`Grid::reaches_any`]).
    grids: BTreeMap<u64, (Grid, Vec<bool>)>,
}

impl<'a> Reach<'a> {
    pub(crate) fn new(map: &'a Map) -> Self {
        Self {
            map,
            grids: BTreeMap::new(),
        }
    }

    /// Whether walls enclose `p` for a disc of `radius`: no place of the map
    /// (within the navigation's goal tolerance) can be reached from it. A
    /// map without places encloses nothing.
    pub(crate) fn encloses(&mut self, p: [f64; 2], radius: f64) -> bool {
        if self.map.places.is_empty() {
            return false;
        }
        let map = self.map;
        let (grid, goal) = self.grids.entry(radius.to_bits()).or_insert_with(|| {
            let grid = Grid::build(map, radius, &[]);
            let places = map.places.values().map(|place| [place.x, place.y]);
            let goal = grid.goal_mask(places, GOAL_TOLERANCE + radius);
            (grid, goal)
        });
        !grid.reaches_any(p, goal)
    }
}

/// Who starts badly, by index, and what they run into.
#[derive(Debug, Clone, PartialEq)]
pub(crate) enum BadStart {
    /// A robot of the spec.
    Robot(usize, Obstacle),
    /// A person of the spec.
    Person(usize, Obstacle),
}

/// The first robot whose start pose runs into something (each checked
/// against the map, the people present at the start and the robots before
/// it, then for walls enclosing it), else the first person whose start
/// position does (everyone, also who enters later: that is where they
/// appear; a person in bed lies inside the bed's outline, so only their disc
/// is checked).
pub(crate) fn first_bad_start(
    map: &Map,
    humans: &[HumanSpec],
    robots: &[RobotSpec],
) -> Option<BadStart> {
    let present: Vec<HumanSpec> = humans
        .iter()
        .filter(|h| !enters_later(&h.schedule))
        .cloned()
        .collect();
    let mut reach = Reach::new(map);
    for (i, robot) in robots.iter().enumerate() {
        if let Some(obstacle) = start_pose_obstacle(map, &present, &robots[..i], robot) {
            return Some(BadStart::Robot(i, obstacle));
        }
        if reach.encloses([robot.x, robot.y], robot.model.radius) {
            return Some(BadStart::Robot(i, Obstacle::Enclosed));
        }
    }
    for (i, human) in humans.iter().enumerate() {
        if let Some(obstacle) = person_start_obstacle(map, human) {
            return Some(BadStart::Person(i, obstacle));
        }
        if human.posture != HumanPosture::InBed && reach.encloses([human.x, human.y], HUMAN_RADIUS)
        {
            return Some(BadStart::Person(i, Obstacle::Enclosed));
        }
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn wall_distance_covers_the_collider_box() {
        let (a, b) = ([0.0, 0.0], [2.0, 0.0]);
        assert!((wall_distance([1.0, 1.0], a, b) - (1.0 - WALL_HALF_THICKNESS)).abs() < 1e-12);
        assert_eq!(wall_distance([1.0, 0.01], a, b), 0.0);
        let past_end = wall_distance([2.5, 0.0], a, b);
        assert!((past_end - (0.5 - WALL_OVERHANG)).abs() < 1e-12);
        // A vertical wall, and a degenerate one.
        assert!((wall_distance([0.5, 1.0], [0.0, 0.0], [0.0, 2.0]) - 0.47).abs() < 1e-12);
        assert!(wall_distance([0.0, 0.0], [0.0, 0.0], [0.0, 0.0]) == 0.0);
    }

    #[test]
    fn enclosure_stops_early_with_the_flood_fills_answer() {
        use adaptask_mission::map::{Place, Wall};
        // A 10 x 6 m room with a closed 2 x 2 m box in it and two places.
        let mut map = Map::default();
        let square = |map: &mut Map, [x0, y0]: [f64; 2], [x1, y1]: [f64; 2]| {
            for (from, to) in [
                ([x0, y0], [x1, y0]),
                ([x1, y0], [x1, y1]),
                ([x1, y1], [x0, y1]),
                ([x0, y1], [x0, y0]),
            ] {
                map.walls.push(Wall { from, to });
            }
        };
        square(&mut map, [0.0, 0.0], [10.0, 6.0]);
        square(&mut map, [6.0, 2.0], [8.0, 4.0]);
        map.places.insert("a".into(), Place { x: 1.0, y: 1.0 });
        map.places.insert("b".into(), Place { x: 4.0, y: 5.0 });
        let mut reach = Reach::new(&map);
        let (mut inside, mut outside) = (0, 0);
        for radius in [0.105, 0.22] {
            let grid = Grid::build(&map, radius, &[]);
            for i in 0..50 {
                for j in 0..30 {
                    let p = [0.1 + i as f64 * 0.2, 0.1 + j as f64 * 0.2];
                    let reached = grid.reachable_from(p);
                    let flood = !map.places.values().any(|q| {
                        reached
                            .nearest_free_point(q.x, q.y, GOAL_TOLERANCE + radius)
                            .is_some()
                    });
                    assert_eq!(reach.encloses(p, radius), flood, "{p:?} radius {radius}");
                    if flood { inside += 1 } else { outside += 1 }
                }
            }
        }
        assert!(
            inside > 0 && outside > 0,
            "{inside} enclosed, {outside} not"
        );
    }
}
