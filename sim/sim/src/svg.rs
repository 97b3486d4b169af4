//! Drawing a run as SVG: rooms, walls, routes, places, people, objects,
//! and each robot's trajectory with its start and final pose. [`draw`]
//! draws a [`Drawing`] — a map, trajectories and a final [`Snapshot`] —
//! which a [`World`] gives ([`render`]) and so does a recording
//! (`adaptask replay`).

use std::fmt::Write;

use adaptask_mission::map::Map;
use adaptask_sim_ipc::HumanKind;

use crate::grid::map_bounds;
use crate::snapshot::Snapshot;
use crate::world::{HUMAN_RADIUS, World};

/// Pixels per metre.
const SCALE: f64 = 60.0;
/// The robots' colours, in robot order (a seventh robot takes the first again).
pub const ROBOT_COLOURS: [&str; 6] = [
    "#d62728", "#1f77b4", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b",
];
/// The rooms' colours, in room order.
pub const ROOM_COLOURS: [&str; 5] = ["#fdf6e3", "#eef5fb", "#f1f8ee", "#fbeef3", "#f3f0fa"];

struct Frame {
    min: [f64; 2],
    max: [f64; 2],
}

/// Extra width, in pixels, so labels right of the map are not cut off.
const LABEL_ROOM: f64 = 90.0;

impl Frame {
    fn x(&self, x: f64) -> f64 {
        (x - self.min[0]) * SCALE
    }
    fn y(&self, y: f64) -> f64 {
        (self.max[1] - y) * SCALE
    }
}

fn escape(text: &str) -> String {
    text.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
}

/// What a picture of a run shows.
#[derive(Debug, Clone, Copy)]
pub struct Drawing<'a> {
    /// The map: rooms, walls, routes, places.
    pub map: &'a Map,
    /// Each robot's trajectory (id, points), in the order the robots are coloured.
    pub trajectories: &'a [(String, Vec<[f64; 2]>)],
    /// The world at the end: robots' poses, people, objects, the step.
    pub end: &'a Snapshot,
}

/// Renders the world's map, people, objects and robot trajectories.
pub fn render(world: &World, title: &str) -> String {
    let trajectories: Vec<(String, Vec<[f64; 2]>)> = world
        .trajectories()
        .into_iter()
        .map(|(id, points)| (id.to_string(), points))
        .collect();
    let end = world.snapshot();
    draw(
        &Drawing {
            map: world.map(),
            trajectories: &trajectories,
            end: &end,
        },
        title,
    )
}

/// The colour of a person of `kind` (a kind name; an unknown one is grey).
pub fn person_colour(kind: &str) -> &'static str {
    match HumanKind::parse(kind) {
        Some(HumanKind::Inpatient) => "#e377c2",
        Some(HumanKind::Visitor) => "#17becf",
        Some(HumanKind::Nurse) => "#bcbd22",
        Some(HumanKind::KitchenAssistant) => "#ff9896",
        Some(HumanKind::Resident) => "#e377c2",
        Some(
            HumanKind::Technician
            | HumanKind::Caregiver
            | HumanKind::Receptionist
            | HumanKind::EntranceManager
            | HumanKind::HealthcareOperator
            | HumanKind::Pharmacist,
        ) => "#9edae5",
        None => "#bbbbbb",
    }
}

/// Renders a drawing: its map, people, objects and robot trajectories.
pub fn draw(drawing: &Drawing<'_>, title: &str) -> String {
    let map = drawing.map;
    let end = drawing.end;
    let (min, max) = map_bounds(map);
    let f = Frame { min, max };
    // Room on the right for the labels of robots near the east wall.
    let (width, height) = (
        (max[0] - min[0]) * SCALE + LABEL_ROOM,
        (max[1] - min[1]) * SCALE + 30.0,
    );
    let mut s = String::new();
    let _ = writeln!(
        s,
        r#"<svg xmlns="http://www.w3.org/2000/svg" width="{width:.0}" height="{height:.0}" viewBox="0 0 {width:.0} {height:.0}" font-family="sans-serif">"#
    );
    let _ = writeln!(s, r#"<rect width="100%" height="100%" fill="white"/>"#);
    for (i, (name, room)) in map.rooms.iter().enumerate() {
        let (x, y) = (f.x(room.min[0]), f.y(room.max[1]));
        let (w, h) = (
            (room.max[0] - room.min[0]) * SCALE,
            (room.max[1] - room.min[1]) * SCALE,
        );
        let _ = writeln!(
            s,
            r##"<rect x="{x:.1}" y="{y:.1}" width="{w:.1}" height="{h:.1}" fill="{}"/><text x="{:.1}" y="{:.1}" font-size="14" fill="#777">{}</text>"##,
            ROOM_COLOURS[i % ROOM_COLOURS.len()],
            x + 6.0,
            y + 18.0,
            escape(name)
        );
    }
    for route in &map.routes {
        if let (Some(a), Some(b)) = (map.places.get(&route.from), map.places.get(&route.to)) {
            let _ = writeln!(
                s,
                r##"<line x1="{:.1}" y1="{:.1}" x2="{:.1}" y2="{:.1}" stroke="#bbb" stroke-width="1.5" stroke-dasharray="6 4"/>"##,
                f.x(a.x),
                f.y(a.y),
                f.x(b.x),
                f.y(b.y)
            );
        }
    }
    for wall in &map.walls {
        let _ = writeln!(
            s,
            r##"<line x1="{:.1}" y1="{:.1}" x2="{:.1}" y2="{:.1}" stroke="#333" stroke-width="5" stroke-linecap="square"/>"##,
            f.x(wall.from[0]),
            f.y(wall.from[1]),
            f.x(wall.to[0]),
            f.y(wall.to[1])
        );
    }
    for (name, place) in &map.places {
        let _ = writeln!(
            s,
            r##"<circle cx="{:.1}" cy="{:.1}" r="4" fill="#555"/><text x="{:.1}" y="{:.1}" font-size="11" fill="#555">{}</text>"##,
            f.x(place.x),
            f.y(place.y),
            f.x(place.x) + 6.0,
            f.y(place.y) - 6.0,
            escape(name)
        );
    }
    draw_objects(end, &f, &mut s);
    for h in &end.people {
        let colour = person_colour(&h.kind);
        let label = if h.kind == HumanKind::Inpatient.as_str() {
            format!("{} ({}, {})", h.id, h.status, h.posture)
        } else {
            h.id.clone()
        };
        let _ = writeln!(
            s,
            r##"<circle cx="{:.1}" cy="{:.1}" r="{:.1}" fill="{colour}" fill-opacity="0.8" stroke="#333"/><text x="{:.1}" y="{:.1}" font-size="12">{}</text>"##,
            f.x(h.x),
            f.y(h.y),
            HUMAN_RADIUS * SCALE,
            f.x(h.x) + 16.0,
            f.y(h.y) + 4.0,
            escape(&label)
        );
    }
    for (i, (id, points)) in drawing.trajectories.iter().enumerate() {
        let colour = ROBOT_COLOURS[i % ROBOT_COLOURS.len()];
        let path: Vec<String> = points
            .iter()
            .map(|p| format!("{:.1},{:.1}", f.x(p[0]), f.y(p[1])))
            .collect();
        let _ = writeln!(
            s,
            r#"<polyline points="{}" fill="none" stroke="{colour}" stroke-width="2.5" stroke-opacity="0.8"/>"#,
            path.join(" ")
        );
        if let Some(first) = points.first() {
            let _ = writeln!(
                s,
                r#"<circle cx="{:.1}" cy="{:.1}" r="5" fill="none" stroke="{colour}" stroke-width="2"/>"#,
                f.x(first[0]),
                f.y(first[1])
            );
        }
        if let Some(robot) = end.robots.iter().find(|r| r.id == *id) {
            let (x, y, theta) = (robot.x, robot.y, robot.theta);
            let r = robot.radius_m * SCALE;
            let _ = writeln!(
                s,
                r##"<circle cx="{:.1}" cy="{:.1}" r="{r:.1}" fill="{colour}" stroke="#111"/><line x1="{:.1}" y1="{:.1}" x2="{:.1}" y2="{:.1}" stroke="#111" stroke-width="2"/><text x="{:.1}" y="{:.1}" font-size="12" font-weight="bold" fill="{colour}">{} ({})</text>"##,
                f.x(x),
                f.y(y),
                f.x(x),
                f.y(y),
                f.x(x) + (r + 6.0) / SCALE * SCALE * theta.cos(),
                f.y(y) - (r + 6.0) * theta.sin(),
                f.x(x) + r + 4.0,
                f.y(y) + r + 14.0,
                escape(id),
                robot.nav
            );
        }
    }
    let _ = writeln!(
        s,
        r##"<text x="8" y="{:.1}" font-size="13" fill="#222">{} — step {} ({:.1} s)</text>"##,
        height - 10.0,
        escape(title),
        end.step,
        end.time_s,
    );
    s.push_str("</svg>\n");
    s
}

/// The objects: a small square where each instance is, with its name and state.
fn draw_objects(end: &Snapshot, f: &Frame, s: &mut String) {
    for o in &end.objects {
        let (x, y) = (o.x, o.y);
        let _ = writeln!(
            s,
            r##"<rect x="{:.1}" y="{:.1}" width="9" height="9" fill="#8fd18f" stroke="#2f6b2f"/><text x="{:.1}" y="{:.1}" font-size="9" fill="#2f6b2f">{} ({})</text>"##,
            f.x(x) - 4.5,
            f.y(y) - 4.5,
            f.x(x) + 7.0,
            f.y(y) - 7.0,
            escape(&o.name),
            escape(&o.state)
        );
    }
}
