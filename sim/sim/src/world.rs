//! The world: rapier2d bodies for walls, robots and people, the robots'
//! navigation, the objects, and the fixed-step loop.

use std::collections::BTreeMap;

use adaptask_mission::map::Map;
use adaptask_sim_ipc::{
    CommandKind, Detail, EventKind, HumanKind, HumanPosture, HumanStatus, Name, NavStatus,
    RobotCommand, SimEvent, WorldState,
};
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use rapier2d::prelude::*;

use crate::error::SimError;
use crate::grid::{Disc, Grid};
use crate::make_way::Aside;
use crate::model::RobotModel;
use crate::nav::{self, Control, Neighbour, Plan};
use crate::people::Person;
use crate::schedule::ScheduledMove;
use crate::trace::Trace;

/// Default step length, seconds (20 Hz).
pub const DEFAULT_DT: f64 = 0.05;
/// Radius of a person's body, metres.
pub const HUMAN_RADIUS: f64 = 0.25;
/// Half the thickness of a wall's collider, metres.
pub const WALL_HALF_THICKNESS: f64 = 0.03;
/// How far a wall's collider reaches past each end of its segment, metres.
pub const WALL_OVERHANG: f64 = 0.02;
/// Trajectory samples are kept every this many steps.
pub(crate) const TRAJECTORY_EVERY: u64 = 10;

/// A robot to put into the world.
#[derive(Debug, Clone, PartialEq)]
pub struct RobotSpec {
    /// Robot id.
    pub id: String,
    /// Limits and equipment.
    pub model: RobotModel,
    /// Start x.
    pub x: f64,
    /// Start y.
    pub y: f64,
    /// Start heading.
    pub theta: f64,
}

/// A person to put into the world.
#[derive(Debug, Clone, PartialEq)]
pub struct HumanSpec {
    /// Person id.
    pub id: String,
    /// Kind.
    pub kind: HumanKind,
    /// Clinical state.
    pub status: HumanStatus,
    /// Posture.
    pub posture: HumanPosture,
    /// x.
    pub x: f64,
    /// y.
    pub y: f64,
    /// Timed moves (empty: the person stays put).
    pub schedule: Vec<ScheduledMove>,
}

/// Everything a world is made from.
#[derive(Debug, Clone)]
pub struct WorldSpec {
    /// The map.
    pub map: Map,
    /// Robots.
    pub robots: Vec<RobotSpec>,
    /// People.
    pub humans: Vec<HumanSpec>,
    /// Seed of the world's random choices.
    pub seed: u64,
    /// Step length, seconds.
    pub dt: f64,
}

pub(crate) struct Robot {
    pub(crate) id: String,
    pub(crate) model: RobotModel,
    pub(crate) body: RigidBodyHandle,
    pub(crate) x: f64,
    pub(crate) y: f64,
    pub(crate) theta: f64,
    pub(crate) v: f64,
    pub(crate) w: f64,
    pub(crate) status: NavStatus,
    pub(crate) plan: Option<Plan>,
    pub(crate) goal: [f64; 2],
    velocity: Option<(f64, f64)>,
    /// A move aside the world gives the robot while it is idle.
    pub(crate) aside: Option<Aside>,
    pub(crate) trajectory: Vec<[f64; 2]>,
    /// Its host is lost: it stands still as an obstacle ([`World::disable_robot`]).
    pub(crate) disabled: bool,
}

impl Robot {
    /// Whether a velocity command drives the robot.
    pub(crate) fn driven(&self) -> bool {
        self.velocity.is_some()
    }
}

/// The simulated world.
pub struct World {
    pub(crate) map: Map,
    dt: f64,
    pub(crate) step: u64,
    pub(crate) physics: PhysicsWorld,
    pub(crate) robots: Vec<Robot>,
    pub(crate) humans: Vec<HumanSpec>,
    /// The moving state of `humans`, index by index.
    pub(crate) people: Vec<Person>,
    grids: BTreeMap<u64, Grid>,
    pub(crate) events: Vec<SimEvent>,
    pub(crate) trace: Option<Trace>,
    /// The data objects (map.yaml `objects:`) and the actions in progress.
    pub(crate) objects: crate::objects::Objects,
    pub(crate) actions: crate::actions::Actions,
    /// Facts of the scenario's records (see [`World::set_knowledge`]).
    knowledge: BTreeMap<String, String>,
    /// The commands applied once, and their answers (a repeat is answered again).
    repeats: crate::repeats::Repeats,
}

impl std::fmt::Debug for World {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("World")
            .field("step", &self.step)
            .field(
                "robots",
                &self
                    .robots
                    .iter()
                    .map(|r| r.id.as_str())
                    .collect::<Vec<_>>(),
            )
            .finish_non_exhaustive()
    }
}

fn name(text: &str) -> Name {
    Name::new(text).unwrap_or_default()
}

impl World {
    /// Builds the world. Fails when there are more robots or people than a
    /// world state carries, a name does not fit it, a robot's start pose runs
    /// into a wall, a person or another robot ([`SimError::StartPose`]) or a
    /// person's start position into a wall ([`SimError::PersonStart`]), or
    /// someone starts outside the rooms or enclosed by walls; unlocated here
    /// ([`crate::world_spec`] locates them in the files).
    pub fn new(spec: WorldSpec) -> Result<Self, SimError> {
        crate::start::check_spec(&spec, &crate::start::StartLocs::default())?;
        let mut physics = PhysicsWorld {
            gravity: Vector::ZERO,
            ..PhysicsWorld::default()
        };
        physics.integration_parameters.dt = spec.dt as f32;
        for wall in &spec.map.walls {
            let (a, b) = (wall.from, wall.to);
            let (dx, dy) = (b[0] - a[0], b[1] - a[1]);
            let half = ((dx * dx + dy * dy).sqrt() / 2.0) as f32;
            let collider =
                ColliderBuilder::cuboid(half + WALL_OVERHANG as f32, WALL_HALF_THICKNESS as f32)
                    .translation(Vector::new(
                        ((a[0] + b[0]) / 2.0) as f32,
                        ((a[1] + b[1]) / 2.0) as f32,
                    ))
                    .rotation(dy.atan2(dx) as f32)
                    .friction(0.0);
            physics.insert_collider(collider, None);
        }
        let objects = crate::objects::Objects::new(&spec.map, &spec.robots, &spec.humans)?;
        let people = crate::people::start(&mut physics, &spec.humans);
        let mut robots = Vec::with_capacity(spec.robots.len());
        for r in &spec.robots {
            let (body, _) = physics.insert(
                RigidBodyBuilder::dynamic()
                    .translation(Vector::new(r.x as f32, r.y as f32))
                    .lock_rotations(),
                ColliderBuilder::ball(r.model.radius as f32).friction(0.0),
            );
            robots.push(Robot {
                id: r.id.clone(),
                model: r.model,
                body,
                x: r.x,
                y: r.y,
                theta: r.theta,
                v: 0.0,
                w: 0.0,
                status: NavStatus::Idle,
                plan: None,
                goal: [r.x, r.y],
                velocity: None,
                aside: None,
                trajectory: vec![[r.x, r.y]],
                disabled: false,
            });
        }
        // The world's one seeded generator: the drawn durations of actions.
        let mut rng = ChaCha8Rng::seed_from_u64(spec.seed);
        let actions = crate::actions::Actions::new(&spec.map.actions, spec.dt, &mut rng);
        tracing::debug!(
            robots = robots.len(),
            people = spec.humans.len(),
            walls = spec.map.walls.len(),
            seed = spec.seed,
            dt = spec.dt,
            "world built"
        );
        Ok(Self {
            map: spec.map,
            dt: spec.dt,
            step: 0,
            physics,
            robots,
            humans: spec.humans,
            people,
            grids: BTreeMap::new(),
            events: Vec::new(),
            trace: None,
            objects,
            actions,
            knowledge: BTreeMap::new(),
            repeats: crate::repeats::Repeats::default(),
        })
    }

    /// Starts recording a JSON-lines trace (header line first).
    pub fn record_trace(&mut self, scenario: &str, seed: u64) {
        let mut trace = Trace::default();
        trace.header(scenario, seed, self.dt, &self.robots);
        self.trace = Some(trace);
    }

    /// The trace recorded so far (empty when not recording).
    pub fn trace_text(&self) -> &str {
        self.trace.as_ref().map(Trace::text).unwrap_or("")
    }

    /// The map.
    pub fn map(&self) -> &Map {
        &self.map
    }

    /// The step counter (the clock).
    pub fn step_count(&self) -> u64 {
        self.step
    }

    /// Step length, seconds.
    pub fn dt(&self) -> f64 {
        self.dt
    }

    /// Simulated time, seconds.
    pub fn time(&self) -> f64 {
        self.step as f64 * self.dt
    }

    /// Robot ids in order.
    pub fn robot_ids(&self) -> impl Iterator<Item = &str> {
        self.robots.iter().map(|r| r.id.as_str())
    }

    /// Index of a robot by id.
    pub fn robot_index(&self, id: &str) -> Option<usize> {
        self.robots.iter().position(|r| r.id == id)
    }

    /// The sampled trajectory of each robot (id, points), every 10 steps plus the current pose.
    pub fn trajectories(&self) -> Vec<(&str, Vec<[f64; 2]>)> {
        self.robots
            .iter()
            .map(|r| {
                let mut points = r.trajectory.clone();
                points.push([r.x, r.y]);
                (r.id.as_str(), points)
            })
            .collect()
    }

    /// Whether a robot of footprint `radius` fits at (x, y) according to the
    /// occupancy grid (walls, rooms and people, inflated).
    pub fn is_free_for(&mut self, radius: f64, x: f64, y: f64) -> bool {
        self.grid(radius).is_free(x, y)
    }

    /// Plans a path for a robot of footprint `radius` (None = no path),
    /// around the disabled robots; a goal under a disabled robot's footprint
    /// ends at the free spot nearest to it.
    pub fn plan_path(
        &mut self,
        radius: f64,
        from: [f64; 2],
        to: [f64; 2],
    ) -> Option<Vec<[f64; 2]>> {
        let tolerance = self.tolerance_around_disabled(radius, to, nav::GOAL_TOLERANCE);
        self.grid(radius).plan(from, to, tolerance)
    }

    /// Every person of the world, present or not, where they are now.
    pub fn humans(&self) -> &[HumanSpec] {
        &self.humans
    }

    /// The facts of the scenario's records (`knowledge:`), which join the
    /// clinical records every robot is sent.
    pub fn knowledge(&self) -> &BTreeMap<String, String> {
        &self.knowledge
    }

    /// Sets the facts of [`World::knowledge`].
    pub fn set_knowledge(&mut self, facts: BTreeMap<String, String>) {
        self.knowledge = facts;
    }

    /// The people present in the world now, where they are now (the ones
    /// perception sees).
    pub fn present_humans(&self) -> impl Iterator<Item = &HumanSpec> {
        self.humans
            .iter()
            .zip(&self.people)
            .filter(|(_, p)| p.present)
            .map(|(h, _)| h)
    }

    /// The occupancy grid of the walls alone for a footprint (cached).
    pub(crate) fn walls_grid(&mut self, radius: f64) -> &Grid {
        let map = &self.map;
        self.grids
            .entry(radius.to_bits())
            .or_insert_with(|| Grid::build(map, radius, &[]))
    }

    /// The occupancy grid for a footprint: the walls, every person who
    /// is present, still and not in bed, and every disabled robot.
    pub(crate) fn grid(&mut self, radius: f64) -> Grid {
        let discs: Vec<Disc> = self
            .humans
            .iter()
            .zip(&self.people)
            .filter(|(h, p)| p.resting() && h.posture != HumanPosture::InBed)
            .map(|(h, _)| Disc {
                x: h.x,
                y: h.y,
                r: HUMAN_RADIUS,
            })
            .chain(self.disabled_discs())
            .collect();
        let mut grid = self.walls_grid(radius).clone();
        for d in discs {
            grid.block_disc(d, radius);
        }
        grid
    }

    pub(crate) fn event(
        &mut self,
        kind: EventKind,
        robot: usize,
        seq: u64,
        status: NavStatus,
        detail: &str,
    ) {
        let event = SimEvent {
            step: self.step,
            seq,
            robot: name(self.robots.get(robot).map(|r| r.id.as_str()).unwrap_or("")),
            detail: Detail::new(detail),
            kind: kind.code(),
            status: status.code(),
            reserved: [0; 6],
        };
        if let Some(trace) = self.trace.as_mut() {
            trace.event(&event);
        }
        self.repeats.answered(&event);
        self.events.push(event);
    }

    /// Takes the events produced since the last call.
    pub fn drain_events(&mut self) -> Vec<SimEvent> {
        std::mem::take(&mut self.events)
    }

    /// Applies a command now (it is recorded in the trace at the current step).
    /// A [`CommandKind::StepDone`] acknowledgement changes nothing and is not
    /// recorded, so a lock-stepped run traces like a free one.
    ///
    /// A command to a disabled robot ([`World::disable_robot`]) is dropped
    /// (not recorded either).
    pub fn apply(&mut self, command: &RobotCommand) {
        if command.command_kind() == Some(CommandKind::StepDone) {
            return;
        }
        if self.is_disabled(command.robot.as_str()) {
            tracing::debug!(
                step = self.step,
                robot = %command.robot,
                kind = command.command_kind().map_or("invalid", CommandKind::as_str),
                seq = command.seq,
                "command dropped: the robot is disabled"
            );
            return;
        }
        let known = self.robot_index(command.robot.as_str()).is_some();
        // Only the world's robots are remembered (an unknown one is rejected).
        if let Some(answers) = known.then(|| self.repeats.repeat(command)).flatten() {
            // Sent again (no answer reached the robot): applied once, answered again.
            tracing::debug!(
                step = self.step,
                robot = %command.robot,
                seq = command.seq,
                answers = answers.len(),
                "command repeated"
            );
            let step = self.step;
            self.events
                .extend(answers.into_iter().map(|event| SimEvent { step, ..event }));
            return;
        }
        tracing::debug!(
            step = self.step,
            robot = %command.robot,
            kind = command.command_kind().map_or("invalid", CommandKind::as_str),
            seq = command.seq,
            target = %command.target,
            x = command.x,
            y = command.y,
            "apply command"
        );
        if let Some(trace) = self.trace.as_mut() {
            trace.command(self.step, command);
        }
        crate::commands::apply(self, command);
    }

    /// Starts navigation of robot `index` to (x, y): plans at once and reports `NoPath` as an event.
    pub(crate) fn navigate(&mut self, index: usize, x: f64, y: f64, seq: u64) {
        let (radius, from) = {
            let r = &self.robots[index];
            (r.model.radius, [r.x, r.y])
        };
        self.robots[index].velocity = None;
        self.robots[index].aside = None;
        self.robots[index].goal = [x, y];
        match self.plan_path(radius, from, [x, y]) {
            Some(path) => {
                let robot = &mut self.robots[index];
                robot.plan = Some(Plan::new(nav::Goal { x, y, seq }, path));
                robot.status = NavStatus::Moving;
            }
            None => {
                let robot = &mut self.robots[index];
                tracing::info!(
                    step = self.step,
                    robot = %robot.id,
                    from = ?from,
                    goal = ?[x, y],
                    seq,
                    "navigation failed: no path"
                );
                robot.plan = None;
                robot.status = NavStatus::NoPath;
                robot.v = 0.0;
                robot.w = 0.0;
                self.event(
                    EventKind::NavFailed,
                    index,
                    seq,
                    NavStatus::NoPath,
                    "no path",
                );
            }
        }
    }

    pub(crate) fn set_velocity(&mut self, index: usize, v: f64, w: f64) {
        let robot = &mut self.robots[index];
        robot.plan = None;
        robot.aside = None;
        let v = v.clamp(-robot.model.max_speed, robot.model.max_speed);
        let w = w.clamp(-robot.model.max_turn, robot.model.max_turn);
        robot.velocity = Some((v, w));
        robot.status = NavStatus::Teleoperated;
    }

    pub(crate) fn stop(&mut self, index: usize) {
        let robot = &mut self.robots[index];
        robot.plan = None;
        robot.velocity = None;
        robot.aside = None;
        robot.v = 0.0;
        robot.w = 0.0;
        robot.status = NavStatus::Idle;
    }

    /// Advances the world by one fixed step.
    pub fn step(&mut self) {
        crate::people::run(self);
        crate::make_way::run(self);
        self.control_robots();
        for robot in &self.robots {
            if let Some(body) = self.physics.bodies.get_mut(robot.body) {
                let (s, c) = robot.theta.sin_cos();
                body.set_linvel(
                    Vector::new((robot.v * c) as f32, (robot.v * s) as f32),
                    true,
                );
            }
        }
        self.physics.step();
        self.step += 1;
        for robot in &mut self.robots {
            if let Some(body) = self.physics.bodies.get(robot.body) {
                let t = body.translation();
                robot.x = f64::from(t.x);
                robot.y = f64::from(t.y);
            }
            robot.theta = nav::wrap(robot.theta + robot.w * self.dt);
            if self.step.is_multiple_of(TRAJECTORY_EVERY) {
                robot.trajectory.push([robot.x, robot.y]);
            }
        }
        self.run_actions();
        if let Some(trace) = self.trace.as_mut() {
            trace.poses(self.step, &self.robots);
        }
    }

    /// The robots (but the disabled ones, which are in the grid like walls)
    /// and present people (not in bed) within 1.5 m of robot `index`.
    fn neighbours(&self, index: usize) -> Vec<Neighbour> {
        let here = [self.robots[index].x, self.robots[index].y];
        self.robots
            .iter()
            .enumerate()
            .filter(|(j, r)| *j != index && !r.disabled)
            .map(|(_, r)| Neighbour {
                at: [r.x, r.y],
                radius: r.model.radius,
            })
            .chain(
                self.humans
                    .iter()
                    .zip(&self.people)
                    .filter(|(h, p)| p.present && h.posture != HumanPosture::InBed)
                    .map(|(h, _)| Neighbour {
                        at: [h.x, h.y],
                        radius: HUMAN_RADIUS,
                    }),
            )
            .filter(|n| nav::dist(n.at, here) < 1.5)
            .collect()
    }

    fn control_robots(&mut self) {
        for index in 0..self.robots.len() {
            if self.robots[index].disabled {
                self.robots[index].v = 0.0;
                self.robots[index].w = 0.0;
                continue;
            }
            if let Some((v, w)) = self.robots[index].velocity {
                self.robots[index].v = v;
                self.robots[index].w = w;
                continue;
            }
            if self.robots[index].plan.is_none() {
                if crate::make_way::moving_aside(&self.robots[index]) {
                    let neighbours = self.neighbours(index);
                    crate::make_way::drive(self, index, &neighbours);
                } else {
                    self.robots[index].v = 0.0;
                    self.robots[index].w = 0.0;
                }
                continue;
            }
            let neighbours = self.neighbours(index);
            let robot = &mut self.robots[index];
            let Some(plan) = robot.plan.as_mut() else {
                continue;
            };
            let decision = nav::control(
                plan,
                (robot.x, robot.y, robot.theta),
                robot.model.radius,
                (robot.model.max_speed, robot.model.max_turn),
                &neighbours,
            );
            let stalled = plan.stalled;
            let seq = plan.goal.seq;
            match decision {
                Control::Arrived => {
                    tracing::debug!(step = self.step, robot = %robot.id, seq, "arrived");
                    robot.plan = None;
                    robot.v = 0.0;
                    robot.w = 0.0;
                    robot.status = NavStatus::Arrived;
                    self.event(EventKind::Arrived, index, seq, NavStatus::Arrived, "");
                }
                Control::Drive(v, w) => {
                    robot.v = v;
                    robot.w = w;
                    if stalled >= nav::BLOCKED_STEPS {
                        tracing::warn!(
                            step = self.step,
                            robot = %robot.id,
                            at = ?[robot.x, robot.y],
                            goal = ?robot.goal,
                            seq,
                            stalled_steps = stalled,
                            "navigation failed: blocked"
                        );
                        robot.plan = None;
                        robot.v = 0.0;
                        robot.w = 0.0;
                        robot.status = NavStatus::Blocked;
                        self.event(
                            EventKind::NavFailed,
                            index,
                            seq,
                            NavStatus::Blocked,
                            "blocked",
                        );
                    } else if stalled > 0 && stalled.is_multiple_of(nav::REPLAN_STEPS) {
                        tracing::debug!(
                            step = self.step,
                            robot = %robot.id,
                            stalled_steps = stalled,
                            "no progress: replanning around neighbours"
                        );
                        self.replan_around_neighbours(index, &neighbours);
                    }
                }
            }
        }
    }

    /// Replans with nearby robots and people as temporary obstacles; keeps the old path if that fails.
    fn replan_around_neighbours(&mut self, index: usize, neighbours: &[Neighbour]) {
        let (radius, from) = {
            let r = &self.robots[index];
            (r.model.radius, [r.x, r.y])
        };
        let Some(plan) = self.robots[index].plan.as_ref() else {
            return;
        };
        let goal = [plan.goal.x, plan.goal.y];
        if let Some(path) = self.path_around(radius, from, goal, neighbours)
            && let Some(plan) = self.robots[index].plan.as_mut()
        {
            plan.path = path;
            plan.index = 0;
        }
    }

    /// A path for footprint `radius` with `neighbours` as temporary
    /// obstacles (and the disabled robots, as in [`World::plan_path`]).
    pub(crate) fn path_around(
        &mut self,
        radius: f64,
        from: [f64; 2],
        goal: [f64; 2],
        neighbours: &[Neighbour],
    ) -> Option<Vec<[f64; 2]>> {
        let tolerance = self.tolerance_around_disabled(radius, goal, nav::GOAL_TOLERANCE);
        let mut grid = self.grid(radius);
        for n in neighbours {
            grid.block_disc(
                Disc {
                    x: n.at[0],
                    y: n.at[1],
                    r: n.radius,
                },
                radius,
            );
        }
        grid.plan(from, goal, tolerance)
    }

    /// Writes the world state (the IPC payload) in place.
    pub fn write_state(&self, out: &mut WorldState) {
        out.step = self.step;
        out.dt = self.dt;
        out.robot_count = self.robots.len() as u32;
        for (slot, r) in out.robots.iter_mut().zip(&self.robots) {
            slot.id = name(&r.id);
            slot.x = r.x;
            slot.y = r.y;
            slot.theta = r.theta;
            slot.v = r.v;
            slot.w = r.w;
            slot.goal_x = r.goal[0];
            slot.goal_y = r.goal[1];
            slot.nav = r.status.code();
        }
        let present: Vec<&HumanSpec> = self.present_humans().collect();
        out.human_count = present.len() as u32;
        for (slot, h) in out.humans.iter_mut().zip(present) {
            slot.id = name(&h.id);
            slot.x = h.x;
            slot.y = h.y;
            slot.kind = h.kind.code();
            slot.status = h.status.code();
            slot.posture = h.posture.code();
        }
        out.object_count = self.write_data_objects(&mut out.objects);
    }

    /// The world state as a fresh value.
    pub fn state(&self) -> Box<WorldState> {
        let mut state = Box::<WorldState>::default();
        self.write_state(&mut state);
        state
    }

    /// Navigation status of a robot.
    pub fn nav_status(&self, index: usize) -> Option<NavStatus> {
        self.robots.get(index).map(|r| r.status)
    }

    /// Pose (x, y, theta) of a robot.
    pub fn pose(&self, index: usize) -> Option<(f64, f64, f64)> {
        self.robots.get(index).map(|r| (r.x, r.y, r.theta))
    }
}
