//! Deterministic rapier2d simulation of the hospital world.
//!
//! A [`World`] is built from a mission folder (loaded by `adaptask-mission`:
//! its map and robots) plus a scenario file ([`load_world`]). It steps with a fixed `dt`, uses the
//! step counter as its clock and a seeded ChaCha generator for every random
//! choice, so the same scenario and seed give a byte-identical trace
//! ([`World::trace_text`]) and a recorded run replays identically
//! ([`replay`]). [`Server`] runs it behind an `adaptask-sim-ipc` link (and
//! can wait for every robot host to acknowledge a step before the next);
//! [`perception`] answers the plugins' questions from the world state.
//!
//! # Layout
//!
//! - `error` — [`SimError`].
//! - `files` — YAML parsing with located errors (the mission loader's `yaml` layer), start poses.
//! - `scenario` — the scenario file format (see `docs/scenario-format.md`).
//! - `scenario_data` — the scenario's data-object overrides and `expect:`, checked against the folder.
//! - `setup` — mission folder + scenario → [`WorldSpec`] → [`World`] ([`world_spec_in`] on a loaded folder).
//! - `start` — the start checks `run` and `check` share: capacity, names, placement, located; [`check_starts`] for a whole folder.
//! - `placement` — start poses that run into walls, people or other robots ([`start_pose_obstacle`]), people in walls ([`person_start_obstacle`]), spots walls enclose.
//! - `model` — TurtleBot3 burger / waffle limits.
//! - `world` — rapier bodies, robots, people, objects, the fixed step, the world state.
//! - `grid` — occupancy grid from the walls (inflated by the footprint) and A*.
//! - `nav` — local control along a path: arrival, yielding, stall detection.
//! - `commands` — navigation / velocity / stop / act commands.
//! - `repeats` — a command sent again is applied once and answered again.
//! - `objects` — the data objects of map.yaml: instances (per robot or shared), holders, positions.
//! - `actions` — the data actions: robots' `act` commands, the conditions, the robot at hand.
//! - `people_actions` — people's data actions by themselves: timers, who acts, `approach`.
//! - `schedule` — people's timed moves (enter, walk, leave), checked with located errors.
//! - `people` — people walking: schedules, a person getting up to come to a robot.
//! - `make_way` — idle robots moving aside; a later robot stopping beside a held goal.
//! - `disable` — robots whose host is lost: halted, inert obstacles the others plan around ([`World::disable_robot`]).
//! - `trace` — the JSON-lines trace and reading commands back from it.
//! - `replay` — re-running the commands of a trace.
//! - `goals` — a per-robot goal script (used by `adaptask sim --goal`).
//! - `serve` — [`Server`]: a world behind a [`adaptask_sim_ipc::SimLink`], free-running or lock-stepped ([`Server::wait_step_done`]).
//! - `perception` — own pose, humans in a room / radius, object states, navigation status.
//! - `snapshot` — [`Snapshot`]: the world at one step, as recordings keep it and pictures draw it; [`Trajectories`] from snapshots.
//! - `svg` — drawing a run: [`svg::draw`] of a [`svg::Drawing`] (map, trajectories, final snapshot), [`svg::render`] of a world.

mod actions;
mod commands;
mod disable;
mod error;
mod files;
mod goals;
mod grid;
mod make_way;
mod model;
mod nav;
mod objects;
mod people;
mod people_actions;
pub mod perception;
mod placement;
mod repeats;
mod replay;
mod scenario;
mod scenario_data;
mod schedule;
mod serve;
mod setup;
mod snapshot;
mod start;
pub mod svg;
mod trace;
mod world;

pub use actions::ACT_RANGE;
pub use error::{BadPersonStart, BadStartPose, SimError};
pub use files::PoseSpec;
pub use goals::{GoalOutcome, GoalScript};
pub use grid::{Disc, Grid, map_bounds};
pub use model::{BURGER, RobotModel, WAFFLE};
pub use nav::{ARRIVAL_TOLERANCE, BLOCKED_STEPS, GOAL_TOLERANCE};
pub use people::WALK_SPEED;
pub use placement::{Obstacle, person_start_obstacle, start_pose_obstacle, walls_enclose};
pub use replay::replay;
pub use scenario::{
    Expected, MobilityField, ObjectOverride, ObjectsSpec, PersonKind, Scenario, ScenarioFile,
    load_scenario, mobility_field, parse_scenario,
};
pub use schedule::{MoveAction, MoveSpec, ScheduledMove, TargetSpec, settled_humans};
pub use serve::Server;
pub use setup::{load_world, world_spec, world_spec_in};
pub use snapshot::{ObjectSnapshot, PersonSnapshot, RobotSnapshot, Snapshot, Trajectories};
pub use start::{check_starts, scenario_files};
pub use trace::{RecordedCommand, read_commands};
pub use world::{
    DEFAULT_DT, HUMAN_RADIUS, HumanSpec, RobotSpec, WALL_HALF_THICKNESS, WALL_OVERHANG, World,
    WorldSpec,
};
