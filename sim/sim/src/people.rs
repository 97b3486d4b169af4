//! People in motion: the timed moves of a person's schedule (enter, walk to
//! a place or point, leave) and a person getting out of bed to come to a
//! robot (an action's `approach`, [`crate::people_actions`]). People walk at [`WALK_SPEED`] along the
//! occupancy grid of their own footprint (walls and the other people who
//! stand still); they are kinematic rapier bodies, so they do not wait for
//! robots: robots stop for them and idle robots make way
//! ([`crate::make_way`]). A disabled robot does not make way: people plan
//! around it like a wall, and one who was to enter where it stands enters
//! beside it.

use adaptask_sim_ipc::HumanPosture;
use rapier2d::prelude::*;

use crate::grid::{Disc, Grid};
use crate::nav::{self, Control, Goal, Plan};
use crate::schedule::{MoveAction, enters_later};
use crate::world::{HUMAN_RADIUS, HumanSpec, World};

/// Walking speed of a person, m/s.
pub const WALK_SPEED: f64 = 0.8;
/// Turn rate of a walking person, rad/s.
const TURN_RATE: f64 = 4.0;
/// How far from the bed a person getting up looks for a free spot, metres.
const GET_UP_REACH: f64 = 2.5;

/// What happens when a walk ends.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum AfterWalk {
    /// The person stays where the walk ended.
    Stay,
    /// The person leaves the world.
    Leave,
    /// The person sits down where the walk ended (posture `by-table`).
    SitDown,
}

/// A walk in progress.
#[derive(Debug, Clone)]
pub(crate) struct Walk {
    pub(crate) plan: Plan,
    then: AfterWalk,
}

/// The moving state of one person (parallel to the world's people).
#[derive(Debug)]
pub(crate) struct Person {
    /// In the world: seen by perception, an obstacle (false before an
    /// `enter` and after a `leave`).
    pub(crate) present: bool,
    /// The next schedule entry to start.
    next: usize,
    pub(crate) walk: Option<Walk>,
    theta: f64,
    body: Option<RigidBodyHandle>,
}

impl Person {
    /// Whether the person stands (or sits, or lies) still in the world.
    pub(crate) fn resting(&self) -> bool {
        self.present && self.walk.is_none()
    }

    /// Whether the person's `enter` is due at `now` but not yet made (a
    /// robot stands where they appear).
    pub(crate) fn waiting_to_enter(&self, spec: &HumanSpec, now: f64) -> bool {
        !self.present
            && spec
                .schedule
                .get(self.next)
                .is_some_and(|m| m.action == MoveAction::Enter && now + 1e-9 >= m.at_s)
    }
}

fn insert_body(physics: &mut PhysicsWorld, x: f64, y: f64) -> RigidBodyHandle {
    physics
        .insert(
            RigidBodyBuilder::kinematic_position_based()
                .translation(Vector::new(x as f32, y as f32)),
            ColliderBuilder::ball(HUMAN_RADIUS as f32).friction(0.0),
        )
        .0
}

/// The moving state of every person at the start: present unless their
/// schedule makes them enter later; a rapier body for each present person
/// who is not in bed.
pub(crate) fn start(physics: &mut PhysicsWorld, humans: &[HumanSpec]) -> Vec<Person> {
    humans
        .iter()
        .map(|h| {
            let present = !enters_later(&h.schedule);
            let body = (present && h.posture != HumanPosture::InBed)
                .then(|| insert_body(physics, h.x, h.y));
            Person {
                present,
                next: 0,
                walk: None,
                theta: 0.0,
                body,
            }
        })
        .collect()
}

/// The occupancy grid a person plans on: walls, plus every other person who
/// is present, still and not in bed, plus the disabled robots, plus `extra` discs.
fn person_grid(world: &mut World, who: usize, extra: &[Disc]) -> Grid {
    let others: Vec<Disc> = world
        .humans
        .iter()
        .zip(&world.people)
        .enumerate()
        .filter(|(i, (h, p))| *i != who && p.resting() && h.posture != HumanPosture::InBed)
        .map(|(_, (h, _))| Disc {
            x: h.x,
            y: h.y,
            r: HUMAN_RADIUS,
        })
        .chain(world.disabled_discs())
        .chain(extra.iter().copied())
        .collect();
    let mut grid = world.walls_grid(HUMAN_RADIUS).clone();
    for d in others {
        grid.block_disc(d, HUMAN_RADIUS);
    }
    grid
}

/// Starts a walk of person `who` to `to`; a person in bed first gets up to
/// the nearest free spot beside it. Returns false when there is no way.
fn walk_to(world: &mut World, who: usize, to: [f64; 2], then: AfterWalk, extra: &[Disc]) -> bool {
    let grid = person_grid(world, who, extra);
    let h = &world.humans[who];
    let mut from = [h.x, h.y];
    let mut path = Vec::new();
    if h.posture == HumanPosture::InBed || !grid.is_free(from[0], from[1]) {
        // Out of the bed (or a pocket) to the nearest spot connected to the goal.
        let connected = grid.reachable_from(to);
        let Some(spot) = connected.nearest_free_point(from[0], from[1], GET_UP_REACH) else {
            return false;
        };
        path.push(spot);
        from = spot;
    }
    let tolerance =
        world.tolerance_around_disabled(HUMAN_RADIUS, to, nav::GOAL_TOLERANCE + HUMAN_RADIUS);
    let Some(rest) = grid.plan(from, to, tolerance) else {
        return false;
    };
    path.extend(rest);
    let goal = path.last().copied().unwrap_or(to);
    tracing::debug!(step = world.step, person = %world.humans[who].id, to = ?goal, ?then, "person walks");
    if world.humans[who].posture == HumanPosture::InBed {
        world.humans[who].posture = HumanPosture::Standing;
    }
    let (x, y) = (world.humans[who].x, world.humans[who].y);
    let person = &mut world.people[who];
    if person.body.is_none() {
        person.body = Some(insert_body(&mut world.physics, x, y));
    }
    person.walk = Some(Walk {
        plan: Plan::new(
            Goal {
                x: goal[0],
                y: goal[1],
                seq: 0,
            },
            path,
        ),
        then,
    });
    true
}

fn leave(world: &mut World, who: usize) {
    tracing::debug!(step = world.step, person = %world.humans[who].id, "person leaves");
    let person = &mut world.people[who];
    person.present = false;
    person.walk = None;
    if let Some(body) = person.body.take() {
        world.physics.remove_body(body);
    }
}

/// Person `who` gets out of bed and walks to the free spot nearest to the
/// robot `robot`, where they sit down. Returns false
/// when there is no such spot or no way there.
pub(crate) fn get_up_to(world: &mut World, who: usize, robot: usize) -> bool {
    let r = &world.robots[robot];
    let (at, disc) = (
        [r.x, r.y],
        Disc {
            x: r.x,
            y: r.y,
            r: r.model.radius,
        },
    );
    let mut grid = person_grid(world, who, &[disc]);
    for (i, other) in world.robots.iter().enumerate() {
        if i != robot {
            grid.block_disc(
                Disc {
                    x: other.x,
                    y: other.y,
                    r: other.model.radius,
                },
                HUMAN_RADIUS,
            );
        }
    }
    let Some(spot) = grid.nearest_free_point(at[0], at[1], GET_UP_REACH) else {
        return false;
    };
    walk_to(world, who, spot, AfterWalk::SitDown, &[disc])
}

/// Starts the schedule entries that are due, then moves every walking person one step.
pub(crate) fn run(world: &mut World) {
    let now = world.time();
    for who in 0..world.people.len() {
        if world.people[who].walk.is_none() {
            start_due(world, who, now);
        }
        step_walk(world, who);
    }
}

fn start_due(world: &mut World, who: usize, now: f64) {
    let next = world.people[who].next;
    let Some(entry) = world.humans[who].schedule.get(next).copied() else {
        return;
    };
    if now + 1e-9 < entry.at_s {
        return;
    }
    match entry.action {
        MoveAction::Enter => {
            let Some([x, y]) = entry_spot(world, who) else {
                return;
            };
            let h = &mut world.humans[who];
            (h.x, h.y) = (x, y);
            tracing::debug!(step = world.step, person = %h.id, "person enters");
            let body =
                (h.posture != HumanPosture::InBed).then(|| insert_body(&mut world.physics, x, y));
            let person = &mut world.people[who];
            person.present = true;
            person.body = body;
        }
        MoveAction::GoTo { x, y } => {
            if world.people[who].present && !walk_to(world, who, [x, y], AfterWalk::Stay, &[]) {
                tracing::info!(step = world.step, person = %world.humans[who].id, to = ?[x, y], "person finds no way: stays");
            }
        }
        MoveAction::Leave { x, y } => {
            if world.people[who].present && !walk_to(world, who, [x, y], AfterWalk::Leave, &[]) {
                leave(world, who);
            }
        }
    }
    world.people[who].next += 1;
}

/// Where person `who` enters now: where they are due to appear once no
/// robot stands there; when only disabled robots do (they never make way),
/// the free spot nearest to it that no robot stands on. None: wait.
fn entry_spot(world: &mut World, who: usize) -> Option<[f64; 2]> {
    let at = [world.humans[who].x, world.humans[who].y];
    let on = |world: &World, p: [f64; 2]| {
        world
            .robots
            .iter()
            .filter(move |r| nav::dist([r.x, r.y], p) < r.model.radius + HUMAN_RADIUS)
            .map(|r| r.disabled)
            .collect::<Vec<bool>>()
    };
    let here = on(world, at);
    if here.is_empty() {
        return Some(at);
    }
    if here.iter().any(|disabled| !disabled) {
        return None; // an ordinary robot makes way
    }
    let spot = person_grid(world, who, &[]).nearest_free_point(at[0], at[1], GET_UP_REACH)?;
    if !on(world, spot).is_empty() {
        return None;
    }
    tracing::debug!(step = world.step, person = %world.humans[who].id, from = ?at, to = ?spot, "a disabled robot stands where the person enters: beside it");
    Some(spot)
}

/// Walking people whose remaining path passes `disc` (a robot just
/// disabled) replan around it; one who finds no way stops where they are
/// (or leaves, when leaving).
pub(crate) fn reroute_around(world: &mut World, disc: Disc) {
    for who in 0..world.people.len() {
        let Some(walk) = world.people[who].walk.as_ref() else {
            continue;
        };
        let at = [world.humans[who].x, world.humans[who].y];
        let reach = disc.r + HUMAN_RADIUS + crate::grid::CLEARANCE;
        if crate::disable::path_distance([disc.x, disc.y], at, &walk.plan) >= reach {
            continue;
        }
        let (goal, then) = ([walk.plan.goal.x, walk.plan.goal.y], walk.then);
        let tolerance =
            world.tolerance_around_disabled(HUMAN_RADIUS, goal, nav::GOAL_TOLERANCE + HUMAN_RADIUS);
        let path = person_grid(world, who, &[]).plan(at, goal, tolerance);
        let step = world.step;
        match (path, world.people[who].walk.as_mut()) {
            (Some(path), Some(walk)) => {
                tracing::debug!(step, person = %world.humans[who].id, "person replans around a disabled robot");
                walk.plan.path = path;
                walk.plan.index = 0;
                walk.plan.best_remaining = f64::INFINITY;
                walk.plan.stalled = 0;
            }
            _ => {
                tracing::info!(step, person = %world.humans[who].id, "person finds no way around a disabled robot: stops");
                world.people[who].walk = None;
                if then == AfterWalk::Leave {
                    leave(world, who);
                }
            }
        }
    }
}

fn step_walk(world: &mut World, who: usize) {
    let theta = world.people[who].theta;
    let Some(walk) = world.people[who].walk.as_mut() else {
        return;
    };
    let h = &world.humans[who];
    let pose = (h.x, h.y, theta);
    let decision = nav::control(
        &mut walk.plan,
        pose,
        HUMAN_RADIUS,
        (WALK_SPEED, TURN_RATE),
        &[],
    );
    let then = walk.then;
    let dt = world.dt();
    match decision {
        Control::Arrived => {
            world.people[who].walk = None;
            match then {
                AfterWalk::Stay => {}
                AfterWalk::Leave => leave(world, who),
                AfterWalk::SitDown => world.humans[who].posture = HumanPosture::ByTable,
            }
        }
        Control::Drive(v, w) => {
            let person = &mut world.people[who];
            person.theta = nav::wrap(theta + w * dt);
            let (s, c) = person.theta.sin_cos();
            let h = &mut world.humans[who];
            h.x += v * c * dt;
            h.y += v * s * dt;
            if let Some(body) = person.body.and_then(|b| world.physics.bodies.get_mut(b)) {
                body.set_next_kinematic_translation(Vector::new(h.x as f32, h.y as f32));
            }
        }
    }
}
