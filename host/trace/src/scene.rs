//! The Foxglove messages of a run: the map as a `foxglove.SceneUpdate`
//! (rooms, walls, routes, places), the robots, people and objects of a
//! [`Snapshot`] as another, the robots' poses as `foxglove.FrameTransforms`,
//! a log line as `foxglove.Log`. Everything is in the `map` frame, z up,
//! coloured as the SVG picture colours it.

use std::collections::BTreeSet;

use adaptask_coordinator::{LogLevel, LogLine};
use adaptask_mission::map::Map;
use adaptask_sim::svg::{ROBOT_COLOURS, ROOM_COLOURS, person_colour};
use adaptask_sim::{HUMAN_RADIUS, Snapshot, WALL_HALF_THICKNESS, WALL_OVERHANG};
use serde_json::{Value, json};

use crate::topics::FRAME;

/// Nanoseconds of `seconds` of simulated time (negative ones count as 0).
pub fn nanos(seconds: f64) -> u64 {
    (seconds.max(0.0) * 1e9).round() as u64
}

/// A Foxglove time stamp.
fn stamp(ns: u64) -> Value {
    json!({ "sec": ns / 1_000_000_000, "nsec": ns % 1_000_000_000 })
}

/// `#rrggbb` (as the SVG colours) as a Foxglove colour of opacity `a`.
fn colour(hex: &str, a: f64) -> Value {
    let channel = |i: usize| {
        hex.get(i..i + 2)
            .and_then(|h| u8::from_str_radix(h, 16).ok())
            .map_or(0.5, |c| f64::from(c) / 255.0)
    };
    json!({ "r": channel(1), "g": channel(3), "b": channel(5), "a": a })
}

fn vector(x: f64, y: f64, z: f64) -> Value {
    json!({ "x": x, "y": y, "z": z })
}

/// A rotation by `yaw` about z.
fn yaw(theta: f64) -> Value {
    let (s, c) = (theta / 2.0).sin_cos();
    json!({ "x": 0.0, "y": 0.0, "z": s, "w": c })
}

fn pose(x: f64, y: f64, z: f64, theta: f64) -> Value {
    json!({ "position": vector(x, y, z), "orientation": yaw(theta) })
}

fn solid(at: Value, size: Value, colour: Value) -> Value {
    json!({ "pose": at, "size": size, "color": colour })
}

fn cylinder(x: f64, y: f64, diameter: f64, height: f64, colour: Value) -> Value {
    json!({
        "pose": pose(x, y, height / 2.0, 0.0),
        "size": vector(diameter, diameter, height),
        "bottom_scale": 1.0,
        "top_scale": 1.0,
        "color": colour,
    })
}

/// A label that faces the camera, `size` metres high.
fn label(x: f64, y: f64, z: f64, size: f64, text: &str) -> Value {
    json!({
        "pose": pose(x, y, z, 0.0),
        "billboard": true,
        "font_size": size,
        "scale_invariant": false,
        "color": colour("#222222", 1.0),
        "text": text,
    })
}

/// A scene entity with every field Foxglove's schema names (unused primitives empty).
struct Entity {
    id: String,
    ns: u64,
    metadata: Vec<(String, String)>,
    arrows: Vec<Value>,
    cubes: Vec<Value>,
    spheres: Vec<Value>,
    cylinders: Vec<Value>,
    lines: Vec<Value>,
    texts: Vec<Value>,
}

impl Entity {
    fn new(id: impl Into<String>, ns: u64) -> Self {
        Self {
            id: id.into(),
            ns,
            metadata: Vec::new(),
            arrows: Vec::new(),
            cubes: Vec::new(),
            spheres: Vec::new(),
            cylinders: Vec::new(),
            lines: Vec::new(),
            texts: Vec::new(),
        }
    }

    fn meta(mut self, key: &str, value: impl ToString) -> Self {
        self.metadata.push((key.to_string(), value.to_string()));
        self
    }

    fn json(self) -> Value {
        let metadata: Vec<Value> = self
            .metadata
            .into_iter()
            .map(|(key, value)| json!({ "key": key, "value": value }))
            .collect();
        json!({
            "timestamp": stamp(self.ns),
            "frame_id": FRAME,
            "id": self.id,
            "lifetime": { "sec": 0, "nsec": 0 },
            "frame_locked": false,
            "metadata": metadata,
            "arrows": self.arrows,
            "cubes": self.cubes,
            "spheres": self.spheres,
            "cylinders": self.cylinders,
            "lines": self.lines,
            "triangles": [],
            "texts": self.texts,
            "models": [],
        })
    }
}

fn update(entities: Vec<Entity>, deletions: Vec<Value>) -> Value {
    let entities: Vec<Value> = entities.into_iter().map(Entity::json).collect();
    json!({ "deletions": deletions, "entities": entities })
}

/// The map at time 0: a floor tile and a name per room, the walls as
/// boxes, the routes as lines, the places as dots with their names.
pub fn map_scene(map: &Map) -> Value {
    let mut entities = Vec::new();
    for (i, (name, room)) in map.rooms.iter().enumerate() {
        let mut e = Entity::new(format!("room/{name}"), 0);
        let (w, h) = (room.max[0] - room.min[0], room.max[1] - room.min[1]);
        let (cx, cy) = (room.min[0] + w / 2.0, room.min[1] + h / 2.0);
        e.cubes.push(solid(
            pose(cx, cy, -0.01, 0.0),
            vector(w, h, 0.02),
            colour(ROOM_COLOURS[i % ROOM_COLOURS.len()], 1.0),
        ));
        e.texts
            .push(label(room.min[0] + 0.6, room.max[1] - 0.3, 0.05, 0.3, name));
        entities.push(e);
    }
    let mut walls = Entity::new("walls", 0);
    for wall in &map.walls {
        let (dx, dy) = (wall.to[0] - wall.from[0], wall.to[1] - wall.from[1]);
        let length = dx.hypot(dy) + 2.0 * WALL_OVERHANG;
        walls.cubes.push(solid(
            pose(
                (wall.from[0] + wall.to[0]) / 2.0,
                (wall.from[1] + wall.to[1]) / 2.0,
                0.5,
                dy.atan2(dx),
            ),
            vector(length, 2.0 * WALL_HALF_THICKNESS, 1.0),
            colour("#333333", 1.0),
        ));
    }
    entities.push(walls);
    let mut routes = Entity::new("routes", 0);
    let ends: Vec<Value> = map
        .routes
        .iter()
        .filter_map(|r| Some((map.places.get(&r.from)?, map.places.get(&r.to)?)))
        .flat_map(|(a, b)| [vector(a.x, a.y, 0.01), vector(b.x, b.y, 0.01)])
        .collect();
    routes.lines.push(json!({
        "type": 2,
        "pose": pose(0.0, 0.0, 0.0, 0.0),
        "thickness": 0.03,
        "scale_invariant": false,
        "points": ends,
        "color": colour("#bbbbbb", 1.0),
        "colors": [],
        "indices": [],
    }));
    entities.push(routes);
    let mut places = Entity::new("places", 0);
    for (name, place) in &map.places {
        places.spheres.push(solid(
            pose(place.x, place.y, 0.05, 0.0),
            vector(0.12, 0.12, 0.12),
            colour("#555555", 1.0),
        ));
        places
            .texts
            .push(label(place.x, place.y + 0.25, 0.1, 0.18, name));
    }
    entities.push(places);
    update(entities, Vec::new())
}

/// The robots, people and objects of successive snapshots; a person who
/// left since the previous one is deleted.
#[derive(Debug, Default)]
pub struct SceneState {
    shown_people: BTreeSet<String>,
}

impl SceneState {
    /// The `/scene` update for `snapshot`.
    pub fn update(&mut self, snapshot: &Snapshot) -> Value {
        let ns = nanos(snapshot.time_s);
        let mut entities = Vec::new();
        for (i, r) in snapshot.robots.iter().enumerate() {
            let hex = ROBOT_COLOURS[i % ROBOT_COLOURS.len()];
            let mut e = Entity::new(format!("robot/{}", r.id), ns)
                .meta("nav", &r.nav)
                .meta("model", &r.model)
                .meta("v", format!("{:.3}", r.v))
                .meta("w", format!("{:.3}", r.w))
                .meta("disabled", r.disabled);
            e.cylinders.push(cylinder(
                r.x,
                r.y,
                2.0 * r.radius_m,
                0.2,
                colour(hex, if r.disabled { 0.4 } else { 1.0 }),
            ));
            e.arrows.push(json!({
                "pose": pose(r.x, r.y, 0.21, r.theta),
                "shaft_length": r.radius_m,
                "shaft_diameter": 0.03,
                "head_length": 0.08,
                "head_diameter": 0.08,
                "color": colour("#111111", 1.0),
            }));
            e.texts
                .push(label(r.x, r.y, 0.45, 0.2, &format!("{} ({})", r.id, r.nav)));
            entities.push(e);
        }
        let mut shown = BTreeSet::new();
        for h in snapshot.people.iter().filter(|h| h.present) {
            let lying = h.posture == "in-bed";
            let mut e = Entity::new(format!("person/{}", h.id), ns)
                .meta("kind", &h.kind)
                .meta("status", &h.status)
                .meta("posture", &h.posture);
            e.cylinders.push(cylinder(
                h.x,
                h.y,
                2.0 * HUMAN_RADIUS,
                if lying { 0.5 } else { 1.6 },
                colour(person_colour(&h.kind), 0.8),
            ));
            let text = match h.kind.as_str() {
                "inpatient" => format!("{} ({}, {})", h.id, h.status, h.posture),
                _ => h.id.clone(),
            };
            e.texts.push(label(h.x, h.y, 1.9, 0.2, &text));
            entities.push(e);
            shown.insert(h.id.clone());
        }
        let deletions = self
            .shown_people
            .difference(&shown)
            .map(|id| json!({ "timestamp": stamp(ns), "type": 0, "id": format!("person/{id}") }))
            .collect();
        self.shown_people = shown;
        for (i, o) in snapshot.objects.iter().enumerate() {
            let mut e = Entity::new(format!("object/{i}/{}", o.name), ns)
                .meta("state", &o.state)
                .meta("holder", &o.holder);
            e.cubes.push(solid(
                pose(o.x, o.y, 0.3, 0.0),
                vector(0.15, 0.15, 0.15),
                colour("#8fd18f", 1.0),
            ));
            e.texts.push(label(
                o.x,
                o.y,
                0.6,
                0.15,
                &format!("{} ({})", o.name, o.state),
            ));
            entities.push(e);
        }
        update(entities, deletions)
    }
}

/// Every robot's pose as a transform from `map` to a frame named by its id.
pub fn transforms(snapshot: &Snapshot) -> Value {
    let ns = nanos(snapshot.time_s);
    let transforms: Vec<Value> = snapshot
        .robots
        .iter()
        .map(|r| {
            json!({
                "timestamp": stamp(ns),
                "parent_frame_id": FRAME,
                "child_frame_id": r.id,
                "translation": vector(r.x, r.y, 0.0),
                "rotation": yaw(r.theta),
            })
        })
        .collect();
    json!({ "transforms": transforms })
}

/// A coordinator's log line as a `foxglove.Log` (the robot it is about as its name).
pub fn log_line(line: &LogLine) -> Value {
    // foxglove.LogLevel: INFO 2, WARNING 3.
    let level = match line.level {
        LogLevel::Info => 2,
        LogLevel::Warn => 3,
    };
    json!({
        "timestamp": stamp(nanos(line.time_s)),
        "level": level,
        "message": line.text,
        "name": line.robot.as_deref().unwrap_or("coordinator"),
        "file": "",
        "line": 0,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn stamps_split_seconds_and_colours_read_hex() {
        assert_eq!(nanos(1.25), 1_250_000_000);
        assert_eq!(
            stamp(1_250_000_000),
            json!({ "sec": 1, "nsec": 250_000_000 })
        );
        assert_eq!(
            colour("#ff0000", 1.0),
            json!({ "r": 1.0, "g": 0.0, "b": 0.0, "a": 1.0 })
        );
    }
}
