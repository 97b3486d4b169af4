//! Idle robots make way. A robot without a navigation goal or velocity of
//! its own (never commanded, arrived, stopped, failed) whose footprint lies
//! on the remaining path or the goal of a navigating robot or a walking
//! person, or where a person is due to enter, moves aside to the nearest free spot off every such path, and goes
//! back to where it stood once that spot is clear again. These moves are the
//! world's own: no command sequence number, no event, the robot's navigation
//! status unchanged, so a robot host still sees its robot idle.
//!
//! A disabled robot ([`World::disable_robot`]) never makes way; it is in
//! the occupancy grid instead, and the others plan around it.
//!
//! A robot sent to a place that another robot already reached on its own
//! command (same goal, standing on it) is given, instead, the nearest free
//! spot beside it; it arrives there as usual (`arrived` with its own
//! command's sequence number).

use crate::grid::{Disc, Grid, segment_distance};
use crate::nav::{self, Control, Neighbour, Plan};
use crate::world::{HUMAN_RADIUS, Robot, World};

/// Within this margin (beyond the two footprints) of a path, an idle robot is in the way, metres.
const IN_WAY: f64 = 0.05;
/// An aside spot keeps this margin (beyond the two footprints) from every path, metres.
const CLEAR: f64 = 0.25;
/// Extra margin around the path of a robot that has made no progress for
/// [`STALLED_STEPS`]: it stops for what is near its course, not only on it, metres.
const STALLED_EXTRA: f64 = 0.35;
/// Steps without progress after which a navigating robot's path claims [`STALLED_EXTRA`] more.
const STALLED_STEPS: u32 = 30;
/// How far (path length) an idle robot looks for an aside spot, metres.
const ASIDE_REACH: f64 = 5.0;
/// Steps a robot's former spot must stay clear before it goes back.
const RETURN_AFTER: u32 = 20;
/// Goals closer than this are the same place, metres.
const SAME_GOAL: f64 = 0.05;
/// How far from its goal a later robot looks for a spot beside the holder, metres.
const BESIDE_REACH: f64 = 2.0;

/// A move aside (or back) that the world gives an idle robot.
#[derive(Debug, Clone)]
pub(crate) struct Aside {
    /// Where the robot is driving (None: parked aside).
    pub(crate) plan: Option<Plan>,
    /// Where it stood before it made way.
    home: [f64; 2],
    /// Whether it is on its way back to `home`.
    returning: bool,
    /// Steps `home` has been clear.
    clear_for: u32,
}

impl Aside {
    /// The spot this move ends at.
    fn target(&self) -> Option<[f64; 2]> {
        self.plan
            .as_ref()
            .map(|p| [p.goal.x, p.goal.y])
            .filter(|_| !self.returning)
    }
}

/// A path someone is about to drive or walk along.
struct Claim {
    /// The robot it belongs to (None: a person).
    robot: Option<usize>,
    /// From the current position along the remaining waypoints to the goal.
    points: Vec<[f64; 2]>,
    radius: f64,
    /// Whether it is a move aside (which no robot makes way for).
    aside: bool,
    /// Margin added to the footprints: [`STALLED_EXTRA`] for a stalled robot.
    extra: f64,
}

impl Claim {
    fn distance(&self, p: [f64; 2]) -> f64 {
        match self.points.as_slice() {
            [] => f64::INFINITY,
            [only] => nav::dist(p, *only),
            points => points
                .windows(2)
                .map(|w| segment_distance(p, w[0], w[1]))
                .fold(f64::INFINITY, f64::min),
        }
    }
}

fn remaining(at: [f64; 2], plan: &Plan) -> Vec<[f64; 2]> {
    let mut points = vec![at];
    points.extend_from_slice(&plan.path[plan.index.min(plan.path.len())..]);
    points
}

fn claims(world: &World) -> Vec<Claim> {
    let mut out = Vec::new();
    for (i, r) in world.robots.iter().enumerate() {
        let (plan, aside) = match (&r.plan, &r.aside) {
            (Some(plan), _) => (plan, false),
            (
                None,
                Some(Aside {
                    plan: Some(plan), ..
                }),
            ) => (plan, true),
            _ => continue,
        };
        let stalled = !aside && plan.stalled >= STALLED_STEPS;
        out.push(Claim {
            robot: Some(i),
            points: remaining([r.x, r.y], plan),
            radius: r.model.radius,
            aside,
            extra: if stalled { STALLED_EXTRA } else { 0.0 },
        });
    }
    let now = world.time();
    for (h, p) in world.humans.iter().zip(&world.people) {
        let points = match &p.walk {
            Some(walk) => remaining([h.x, h.y], &walk.plan),
            None if p.waiting_to_enter(h, now) => vec![[h.x, h.y]],
            None => continue,
        };
        out.push(Claim {
            robot: None,
            points,
            radius: HUMAN_RADIUS,
            aside: false,
            extra: 0.0,
        });
    }
    out
}

/// Whether robot `j` is idle: no goal or velocity of its own, and not
/// disabled (a disabled robot never makes way: others plan around it).
fn idle(world: &World, j: usize) -> bool {
    let r = &world.robots[j];
    r.plan.is_none() && !r.driven() && !r.disabled
}

/// Whether idle robot `j` holds the goal of robot `i`: it reached the same
/// place on its own command and stands on it.
fn holds_goal_of(world: &World, j: usize, i: usize) -> bool {
    let (a, b) = (&world.robots[i], &world.robots[j]);
    let Some(plan) = &a.plan else {
        return false;
    };
    let goal = [plan.goal.x, plan.goal.y];
    b.aside.is_none()
        && !b.disabled
        && b.status == adaptask_sim_ipc::NavStatus::Arrived
        && nav::dist(b.goal, a.goal) < SAME_GOAL
        && nav::dist([b.x, b.y], goal) < a.model.radius + b.model.radius + IN_WAY
}

/// One step of making way: later robots stop beside a held goal, idle
/// robots in the way move aside, and robots aside go back when clear.
pub(crate) fn run(world: &mut World) {
    for i in 0..world.robots.len() {
        beside_held_goal(world, i);
    }
    let claims = claims(world);
    for j in 0..world.robots.len() {
        if !idle(world, j) {
            continue;
        }
        let r = &world.robots[j];
        let (at, radius) = ([r.x, r.y], r.model.radius);
        let moving_aside = r.aside.as_ref().is_some_and(|a| a.plan.is_some());
        let target = r.aside.as_ref().and_then(Aside::target);
        // Moves aside are planned around the other robots, so they never
        // push another robot aside (two idle robots would take turns).
        let relevant = |c: &&Claim| c.robot != Some(j) && !c.aside;
        let blocking = |p: [f64; 2], margin: f64| {
            claims
                .iter()
                .filter(relevant)
                .any(|c| c.distance(p) < c.radius + radius + margin)
        };
        let in_way = if moving_aside {
            // Only a target that has itself come into the way is given up.
            target.is_some_and(|t| blocking(t, IN_WAY))
        } else {
            claims.iter().filter(relevant).any(|c| {
                c.distance(at) < c.radius + radius + IN_WAY + c.extra
                    && !c.robot.is_some_and(|i| holds_goal_of(world, j, i))
            })
        };
        if in_way {
            move_aside(world, j, &claims);
        } else {
            go_back_when_clear(world, j, &claims);
        }
    }
}

/// The grid robot `j` drives on: walls and still people, and every other
/// robot but those of `except` as a disc of its footprint.
fn grid_without(world: &mut World, j: usize, except: Option<usize>) -> Grid {
    let radius = world.robots[j].model.radius;
    let mut grid = world.grid(radius);
    for (k, r) in world.robots.iter().enumerate() {
        if k != j && Some(k) != except {
            grid.block_disc(
                Disc {
                    x: r.x,
                    y: r.y,
                    r: r.model.radius - crate::grid::CLEARANCE,
                },
                radius,
            );
        }
    }
    grid
}

/// Where the robots other than `j` stand or are bound for (the goal of
/// their navigation or of their move aside), with their footprints.
fn occupied(world: &World, j: usize) -> Vec<([f64; 2], f64)> {
    world
        .robots
        .iter()
        .enumerate()
        .filter(|(k, _)| *k != j)
        .flat_map(|(_, o)| {
            let bound = match (&o.plan, &o.aside) {
                (Some(plan), _) => Some([plan.goal.x, plan.goal.y]),
                (None, Some(aside)) => aside.target(),
                (None, None) => None,
            };
            std::iter::once([o.x, o.y])
                .chain(bound)
                .map(|p| (p, o.model.radius))
        })
        .collect()
}

fn move_aside(world: &mut World, j: usize, claims: &[Claim]) {
    let grid = grid_without(world, j, None);
    let r = &world.robots[j];
    let (at, radius) = ([r.x, r.y], r.model.radius);
    let others = occupied(world, j);
    let accept = |p: [f64; 2]| {
        claims
            .iter()
            .filter(|c| c.robot != Some(j))
            .all(|c| c.distance(p) >= c.radius + radius + CLEAR + c.extra)
            && others
                .iter()
                .all(|(o, r)| nav::dist(p, *o) >= r + radius + IN_WAY)
    };
    let Some(path) = grid.escape(at, ASIDE_REACH, accept) else {
        tracing::debug!(step = world.step, robot = %world.robots[j].id, "in the way, but no spot to make way to");
        return;
    };
    let goal = path.last().copied().unwrap_or(at);
    tracing::debug!(step = world.step, robot = %world.robots[j].id, from = ?at, to = ?goal, "making way");
    let robot = &mut world.robots[j];
    let home = match &robot.aside {
        Some(a) => a.home,
        None => at,
    };
    robot.aside = Some(Aside {
        plan: Some(Plan::new(
            nav::Goal {
                x: goal[0],
                y: goal[1],
                seq: 0,
            },
            path,
        )),
        home,
        returning: false,
        clear_for: 0,
    });
}

fn go_back_when_clear(world: &mut World, j: usize, claims: &[Claim]) {
    let Some(aside) = world.robots[j].aside.as_ref() else {
        return;
    };
    if aside.plan.is_some() {
        return;
    }
    let (home, radius) = (aside.home, world.robots[j].model.radius);
    let clear = claims
        .iter()
        .filter(|c| c.robot != Some(j))
        .all(|c| c.distance(home) >= c.radius + radius + CLEAR)
        && world.robots.iter().enumerate().all(|(k, o)| {
            k == j || nav::dist(home, [o.x, o.y]) >= o.model.radius + radius + IN_WAY
        })
        && world
            .humans
            .iter()
            .zip(&world.people)
            .all(|(h, p)| !p.present || nav::dist(home, [h.x, h.y]) >= HUMAN_RADIUS + radius);
    let clear_for = if clear { aside.clear_for + 1 } else { 0 };
    if clear_for < RETURN_AFTER {
        if let Some(a) = world.robots[j].aside.as_mut() {
            a.clear_for = clear_for;
        }
        return;
    }
    let from = [world.robots[j].x, world.robots[j].y];
    let path = grid_without(world, j, None).plan(from, home, nav::GOAL_TOLERANCE);
    let robot = &mut world.robots[j];
    match path {
        Some(path) => {
            tracing::debug!(step = world.step, robot = %robot.id, to = ?home, "going back after making way");
            robot.aside = Some(Aside {
                plan: Some(Plan::new(
                    nav::Goal {
                        x: home[0],
                        y: home[1],
                        seq: 0,
                    },
                    path,
                )),
                home,
                returning: true,
                clear_for: 0,
            });
        }
        None => robot.aside = None,
    }
}

/// When robot `i` drives to a place another robot reached on its own
/// command and stands on, its goal becomes the nearest free spot beside it.
fn beside_held_goal(world: &mut World, i: usize) {
    let Some(plan) = world.robots[i].plan.as_ref() else {
        return;
    };
    let Some(holder) = (0..world.robots.len()).find(|&j| j != i && holds_goal_of(world, j, i))
    else {
        return;
    };
    let goal = [plan.goal.x, plan.goal.y];
    // Search outwards from the goal through the holder's footprint.
    let around = grid_without(world, i, Some(holder));
    let grid = grid_without(world, i, None);
    let r = &world.robots[i];
    let (from, radius) = ([r.x, r.y], r.model.radius);
    let others = occupied(world, i);
    let reachable = grid.reachable_from(from);
    let spot = around
        .escape(goal, BESIDE_REACH, |p| {
            reachable.is_free(p[0], p[1])
                && others
                    .iter()
                    .all(|(o, r)| nav::dist(p, *o) >= r + radius + IN_WAY)
        })
        .and_then(|path| path.last().copied());
    let Some(spot) = spot else {
        return;
    };
    let Some(path) = grid.plan(from, spot, nav::GOAL_TOLERANCE) else {
        return;
    };
    tracing::debug!(
        step = world.step,
        robot = %world.robots[i].id,
        holder = %world.robots[holder].id,
        to = ?spot,
        "goal taken: stopping beside it"
    );
    if let Some(plan) = world.robots[i].plan.as_mut() {
        plan.goal.x = spot[0];
        plan.goal.y = spot[1];
        plan.path = path;
        plan.index = 0;
        plan.best_remaining = f64::INFINITY;
        plan.stalled = 0;
    }
}

/// Whether the robot is driving a move aside (or back).
pub(crate) fn moving_aside(robot: &Robot) -> bool {
    robot.aside.as_ref().is_some_and(|a| a.plan.is_some())
}

/// One control step of a move aside: like navigation (stopping for what is
/// ahead, replanning around it), but answered by no event; a move that
/// makes no progress for half the blocked time ends where the robot is.
pub(crate) fn drive(world: &mut World, index: usize, neighbours: &[Neighbour]) {
    let robot = &mut world.robots[index];
    let Some(aside) = robot.aside.as_mut() else {
        return;
    };
    let Some(plan) = aside.plan.as_mut() else {
        return;
    };
    let decision = nav::control(
        plan,
        (robot.x, robot.y, robot.theta),
        robot.model.radius,
        (robot.model.max_speed, robot.model.max_turn),
        neighbours,
    );
    let (stalled, goal) = (plan.stalled, [plan.goal.x, plan.goal.y]);
    match decision {
        Control::Arrived => {
            robot.v = 0.0;
            robot.w = 0.0;
            if aside.returning {
                robot.aside = None;
            } else {
                aside.plan = None;
            }
        }
        Control::Drive(v, w) => {
            robot.v = v;
            robot.w = w;
            if stalled >= nav::BLOCKED_STEPS / 2 {
                tracing::debug!(step = world.step, robot = %robot.id, "making way: no progress, stopping here");
                robot.v = 0.0;
                robot.w = 0.0;
                if aside.returning {
                    robot.aside = None;
                } else {
                    aside.plan = None;
                }
            } else if stalled > 0 && stalled.is_multiple_of(nav::REPLAN_STEPS) {
                let (radius, from) = (robot.model.radius, [robot.x, robot.y]);
                if let Some(path) = world.path_around(radius, from, goal, neighbours)
                    && let Some(plan) = world.robots[index]
                        .aside
                        .as_mut()
                        .and_then(|a| a.plan.as_mut())
                {
                    plan.path = path;
                    plan.index = 0;
                }
            }
        }
    }
}
