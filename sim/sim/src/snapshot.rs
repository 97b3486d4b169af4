//! [`Snapshot`]: the world at one step — every robot, person and object —
//! as recordings keep it (`adaptask run --trace run.mcap`) and pictures draw
//! it ([`crate::svg`]); [`Trajectories`]: robots' paths gathered from
//! snapshots the way the world samples them.

use std::collections::BTreeMap;

use serde::{Deserialize, Serialize};

use crate::world::{TRAJECTORY_EVERY, World};

/// The world at one step.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Snapshot {
    /// The step counter (the clock).
    pub step: u64,
    /// Simulated time, seconds (step × dt).
    pub time_s: f64,
    /// Every robot, in world order.
    pub robots: Vec<RobotSnapshot>,
    /// Every person, present or not.
    pub people: Vec<PersonSnapshot>,
    /// Every data-object instance, in world-state order.
    pub objects: Vec<ObjectSnapshot>,
}

/// One robot at one step.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RobotSnapshot {
    /// Robot id.
    pub id: String,
    /// Its model (`burger`, `waffle`).
    pub model: String,
    /// Footprint radius, metres.
    pub radius_m: f64,
    /// x, metres.
    pub x: f64,
    /// y, metres.
    pub y: f64,
    /// Heading, radians.
    pub theta: f64,
    /// Linear speed, m/s.
    pub v: f64,
    /// Turn rate, rad/s.
    pub w: f64,
    /// Its navigation goal (x, y).
    pub goal: [f64; 2],
    /// Navigation status (`idle`, `moving`, `arrived`, …).
    pub nav: String,
    /// Its host is lost or frozen: an inert obstacle.
    pub disabled: bool,
}

/// One person at one step.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct PersonSnapshot {
    /// Person id.
    pub id: String,
    /// Kind (`inpatient`, `nurse`, …).
    pub kind: String,
    /// Clinical state (`bedridden`, …; `n/a`).
    pub status: String,
    /// Posture (`standing`, `in-bed`, `by-table`).
    pub posture: String,
    /// x, metres.
    pub x: f64,
    /// y, metres.
    pub y: f64,
    /// In the world now (perception sees only present people).
    pub present: bool,
}

/// One data-object instance at one step.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ObjectSnapshot {
    /// The object's name in map.yaml.
    pub name: String,
    /// Its state.
    pub state: String,
    /// Who or what holds it (a robot, person or place; empty: nothing).
    pub holder: String,
    /// x, metres (its holder's, or where it was left).
    pub x: f64,
    /// y, metres.
    pub y: f64,
}

impl World {
    /// The world now.
    pub fn snapshot(&self) -> Snapshot {
        let present: Vec<&str> = self.present_humans().map(|h| h.id.as_str()).collect();
        Snapshot {
            step: self.step_count(),
            time_s: self.time(),
            robots: self
                .robots
                .iter()
                .map(|r| RobotSnapshot {
                    id: r.id.clone(),
                    model: r.model.name.to_string(),
                    radius_m: r.model.radius,
                    x: r.x,
                    y: r.y,
                    theta: r.theta,
                    v: r.v,
                    w: r.w,
                    goal: r.goal,
                    nav: r.status.to_string(),
                    disabled: r.disabled,
                })
                .collect(),
            people: self
                .humans
                .iter()
                .map(|h| PersonSnapshot {
                    id: h.id.clone(),
                    kind: h.kind.to_string(),
                    status: h.status.to_string(),
                    posture: h.posture.to_string(),
                    x: h.x,
                    y: h.y,
                    present: present.contains(&h.id.as_str()),
                })
                .collect(),
            objects: self
                .data_objects()
                .into_iter()
                .enumerate()
                .map(|(i, (name, state, holder))| {
                    let [x, y] = self.object_position(i);
                    ObjectSnapshot {
                        name: name.to_string(),
                        state: state.to_string(),
                        holder: holder.to_string(),
                        x,
                        y,
                    }
                })
                .collect(),
        }
    }
}

/// Robots' trajectories gathered from snapshots in step order, sampled as
/// [`World::trajectories`] samples them: the first position seen, one every
/// 10 steps, and the last.
#[derive(Debug, Clone, Default)]
pub struct Trajectories {
    /// Robot ids in the order first seen.
    order: Vec<String>,
    points: BTreeMap<String, Vec<[f64; 2]>>,
    last: BTreeMap<String, [f64; 2]>,
}

impl Trajectories {
    /// No robot seen yet.
    pub fn new() -> Self {
        Self::default()
    }

    /// Takes in the robots' positions of the next snapshot.
    pub fn add(&mut self, snapshot: &Snapshot) {
        for r in &snapshot.robots {
            let at = [r.x, r.y];
            match self.points.get_mut(&r.id) {
                None => {
                    self.order.push(r.id.clone());
                    self.points.insert(r.id.clone(), vec![at]);
                }
                Some(points) if snapshot.step.is_multiple_of(TRAJECTORY_EVERY) => points.push(at),
                Some(_) => {}
            }
            self.last.insert(r.id.clone(), at);
        }
    }

    /// Each robot's trajectory (id, points), ending where it was last seen.
    pub fn finish(mut self) -> Vec<(String, Vec<[f64; 2]>)> {
        self.order
            .into_iter()
            .map(|id| {
                let mut points = self.points.remove(&id).unwrap_or_default();
                if let Some(last) = self.last.get(&id) {
                    points.push(*last);
                }
                (id, points)
            })
            .collect()
    }
}
