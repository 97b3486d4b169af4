//! Robots whose host is lost: a disabled robot stays where it stopped,
//! ignores commands, never makes way, and the others plan around it; enabled
//! again it is an ordinary robot. All on the step clock.

mod common;

use adaptask_mission::map::{Map, Wall};
use adaptask_sim::{
    BLOCKED_STEPS, BURGER, DEFAULT_DT, HUMAN_RADIUS, HumanSpec, MoveAction, RobotSpec,
    ScheduledMove, WAFFLE, World, WorldSpec,
};
use adaptask_sim_ipc::{
    CommandKind, EventKind, HumanKind, HumanPosture, HumanStatus, NavStatus, RobotCommand,
};

/// The food-delivery map and the people of one of its scenarios (none of
/// them in the corridor).
fn hospital() -> (Map, Vec<HumanSpec>) {
    let spec = adaptask_sim::world_spec(
        &common::mission_dir(),
        &common::scenario("needs-help-with-visitor.yaml"),
    )
    .expect("loads")
    .0;
    (spec.map, spec.humans)
}

/// Where the disabled (or idle) waffle stands: mid-corridor, x in [3, 5].
const OBSTACLE: [f64; 2] = [4.0, -4.0];
/// The burger drives down the corridor from here ...
const START: [f64; 2] = [4.0, -1.5];
/// ... to here, straight through the waffle.
const GOAL: [f64; 2] = [4.0, -6.5];

/// A burger `mover` at [`START`] facing down the corridor, a waffle `parked`
/// at [`OBSTACLE`].
fn corridor_world(seed: u64) -> World {
    let (map, humans) = hospital();
    World::new(WorldSpec {
        map,
        robots: vec![
            RobotSpec {
                id: "mover".into(),
                model: BURGER,
                x: START[0],
                y: START[1],
                theta: -std::f64::consts::FRAC_PI_2,
            },
            RobotSpec {
                id: "parked".into(),
                model: WAFFLE,
                x: OBSTACLE[0],
                y: OBSTACLE[1],
                theta: 0.0,
            },
        ],
        humans,
        seed,
        dt: DEFAULT_DT,
    })
    .expect("world")
}

fn go_to(world: &mut World, seq: u64, robot: &str, at: [f64; 2]) {
    world.apply(&RobotCommand::new(
        seq,
        robot,
        CommandKind::GoToPoint,
        "",
        at[0],
        at[1],
    ));
}

fn dist(a: [f64; 2], b: [f64; 2]) -> f64 {
    ((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2)).sqrt()
}

fn position(world: &World, index: usize) -> [f64; 2] {
    let (x, y, _) = world.pose(index).expect("pose");
    [x, y]
}

/// What happened while robot `mover` drove: the steps until it stopped
/// moving (or the watchdog), the closest it came to `parked`, and how far
/// `parked` got from where it stood.
struct Drive {
    steps: u64,
    closest: f64,
    parked_moved: f64,
}

fn drive(world: &mut World, watchdog: u64) -> Drive {
    let parked_at = position(world, 1);
    let mut out = Drive {
        steps: watchdog,
        closest: f64::INFINITY,
        parked_moved: 0.0,
    };
    for step in 0..watchdog {
        if world.nav_status(0) != Some(NavStatus::Moving) {
            out.steps = step;
            break;
        }
        world.step();
        let (mover, parked) = (position(world, 0), position(world, 1));
        out.closest = out.closest.min(dist(mover, parked));
        out.parked_moved = out.parked_moved.max(dist(parked, parked_at));
    }
    out
}

/// Three times the straight driving time plus turning time, as the
/// navigation tests budget: far below the blocked timeout's detours.
fn watchdog() -> u64 {
    (3.0 * dist(START, GOAL) / BURGER.max_speed / DEFAULT_DT) as u64 + 400
}

#[test]
fn disable_and_enable_say_whether_they_changed_anything() {
    let mut world = corridor_world(1);
    assert!(!world.is_disabled("parked"));
    assert!(world.disable_robot("parked"));
    assert!(world.is_disabled("parked"));
    assert!(!world.disable_robot("parked"), "already disabled");
    assert!(!world.is_disabled("mover"));
    assert!(!world.disable_robot("nobody"));
    assert!(!world.enable_robot("nobody"));
    assert!(!world.is_disabled("nobody"));
    assert!(world.enable_robot("parked"));
    assert!(!world.is_disabled("parked"));
    assert!(!world.enable_robot("parked"), "already enabled");
}

#[test]
fn a_disabled_robot_ignores_a_navigate_command_and_stays_put() {
    let mut world = corridor_world(2);
    let parked = world.robot_index("parked").expect("parked");
    let before = position(&world, parked);
    world.disable_robot("parked");
    world.apply(&RobotCommand::new(
        5,
        "parked",
        CommandKind::GoToPlace,
        "waypoint_a",
        0.0,
        0.0,
    ));
    go_to(&mut world, 6, "parked", [4.0, -7.0]);
    world.apply(&RobotCommand::new(
        7,
        "parked",
        CommandKind::Velocity,
        "",
        0.2,
        0.5,
    ));
    for _ in 0..400 {
        world.step();
    }
    assert_eq!(world.nav_status(parked), Some(NavStatus::Idle));
    let after = position(&world, parked);
    assert!(dist(before, after) < 1e-6, "moved: {before:?} -> {after:?}");
    let state = world.state();
    let slot = &state.robots[parked];
    assert_eq!((slot.v, slot.w), (0.0, 0.0));
    let answered: Vec<_> = world
        .drain_events()
        .iter()
        .filter(|e| e.robot.as_str() == "parked")
        .map(|e| (e.seq, e.event_kind()))
        .collect();
    assert!(
        answered.is_empty(),
        "dropped commands answered: {answered:?}"
    );
}

#[test]
fn disabling_a_navigating_robot_halts_it_at_once() {
    let mut world = corridor_world(3);
    go_to(&mut world, 1, "mover", GOAL);
    for _ in 0..100 {
        world.step();
    }
    assert_eq!(world.nav_status(0), Some(NavStatus::Moving));
    world.disable_robot("mover");
    assert_eq!(world.nav_status(0), Some(NavStatus::Idle));
    let halted = position(&world, 0);
    for _ in 0..200 {
        world.step();
    }
    let after = position(&world, 0);
    // One step of the velocity it had may still be integrated by the first step.
    assert!(dist(halted, after) < 0.02, "{halted:?} -> {after:?}");
    assert!(
        world
            .drain_events()
            .iter()
            .all(|e| e.event_kind() != Some(EventKind::Arrived))
    );
}

/// The burger's shortest route runs through the waffle's body; the waffle,
/// disabled, does not make way, and the burger plans around it and arrives.
#[test]
fn a_robot_goes_around_a_disabled_robot_on_its_shortest_route() {
    let mut world = corridor_world(4);
    let straight = world
        .plan_path(BURGER.radius, START, GOAL)
        .expect("a path without the disabled robot");
    assert!(
        straight.iter().all(|p| (p[0] - 4.0).abs() < 0.05),
        "the shortest route is the corridor's middle: {straight:?}"
    );
    world.disable_robot("parked");
    go_to(&mut world, 1, "mover", GOAL);
    assert_eq!(world.nav_status(0), Some(NavStatus::Moving));
    let watchdog = watchdog();
    let drive = drive(&mut world, watchdog);
    assert_eq!(
        world.nav_status(0),
        Some(NavStatus::Arrived),
        "after {} steps at {:?}",
        drive.steps,
        position(&world, 0)
    );
    // About the straight drive's time: planned around, not found by the
    // stall replanning nor waiting for the blocked timeout.
    assert!(
        drive.steps < u64::from(BLOCKED_STEPS),
        "{} steps",
        drive.steps
    );
    assert!(dist(position(&world, 0), GOAL) < 0.15);
    assert!(
        drive.closest >= BURGER.radius + WAFFLE.radius,
        "touched the disabled robot: {:.3}",
        drive.closest
    );
    assert!(
        drive.parked_moved < 1e-6,
        "the disabled robot moved {:.4} m",
        drive.parked_moved
    );
}

/// A robot already under way when the robot on its path is disabled replans
/// around it at once instead of waiting for it.
#[test]
fn a_robot_under_way_replans_around_a_robot_disabled_on_its_path() {
    let mut world = corridor_world(5);
    // Held by a velocity command of its own, the waffle does not make way.
    world.apply(&RobotCommand::new(
        1,
        "parked",
        CommandKind::Velocity,
        "",
        0.0,
        0.0,
    ));
    go_to(&mut world, 2, "mover", GOAL);
    for _ in 0..40 {
        world.step();
    }
    assert_eq!(world.nav_status(0), Some(NavStatus::Moving));
    world.disable_robot("parked");
    let watchdog = watchdog();
    let drive = drive(&mut world, watchdog);
    assert_eq!(
        world.nav_status(0),
        Some(NavStatus::Arrived),
        "after {} steps at {:?}",
        drive.steps,
        position(&world, 0)
    );
    assert!(
        drive.steps < u64::from(BLOCKED_STEPS),
        "{} steps",
        drive.steps
    );
    assert!(drive.closest >= BURGER.radius + WAFFLE.radius);
    assert!(drive.parked_moved < 1e-6);
}

/// The same corridor run with the waffle idle and with it disabled: the
/// idle one moves aside (make way), the disabled one does not; the burger
/// arrives both times.
#[test]
fn a_disabled_robot_does_not_make_way_where_an_idle_one_does() {
    let mut idle = corridor_world(6);
    go_to(&mut idle, 1, "mover", GOAL);
    let made_way = drive(&mut idle, watchdog());
    assert_eq!(idle.nav_status(0), Some(NavStatus::Arrived));
    assert!(
        made_way.parked_moved > 0.1,
        "the idle robot did not make way: {:.3} m",
        made_way.parked_moved
    );

    let mut disabled = corridor_world(6);
    disabled.disable_robot("parked");
    go_to(&mut disabled, 1, "mover", GOAL);
    let around = drive(&mut disabled, watchdog());
    assert_eq!(disabled.nav_status(0), Some(NavStatus::Arrived));
    assert!(
        around.parked_moved < 1e-6,
        "the disabled robot made way: {:.4} m",
        around.parked_moved
    );
}

/// Enabled again, the robot takes commands (and arrives) and makes way.
#[test]
fn enabling_restores_commands_and_making_way() {
    let mut world = corridor_world(7);
    world.disable_robot("parked");
    go_to(&mut world, 1, "parked", [4.0, -2.5]);
    world.step();
    assert_eq!(world.nav_status(1), Some(NavStatus::Idle));
    assert!(world.enable_robot("parked"));
    go_to(&mut world, 2, "parked", [4.0, -2.5]);
    assert_eq!(world.nav_status(1), Some(NavStatus::Moving));
    for _ in 0..2000 {
        if world.nav_status(1) != Some(NavStatus::Moving) {
            break;
        }
        world.step();
    }
    assert_eq!(world.nav_status(1), Some(NavStatus::Arrived));
    assert!(dist(position(&world, 1), [4.0, -2.5]) < 0.15);
    let arrived: Vec<_> = world
        .drain_events()
        .iter()
        .filter(|e| e.event_kind() == Some(EventKind::Arrived))
        .map(|e| (e.robot.as_str().to_string(), e.seq))
        .collect();
    assert_eq!(arrived, [("parked".to_string(), 2)]);

    // Standing on the burger's way down the corridor, it makes way again.
    let parked_at = position(&world, 1);
    go_to(&mut world, 3, "mover", GOAL);
    let mut moved: f64 = 0.0;
    for _ in 0..watchdog() {
        if world.nav_status(0) != Some(NavStatus::Moving) {
            break;
        }
        world.step();
        moved = moved.max(dist(position(&world, 1), parked_at));
    }
    assert_eq!(world.nav_status(0), Some(NavStatus::Arrived));
    assert!(
        moved > 0.1,
        "the enabled robot did not make way: {moved:.3} m"
    );
}

/// A disabled robot filling a corridor: a goal behind it has no path, at
/// once (not blocked after the timeout, waiting for it to make way).
#[test]
fn a_goal_behind_a_disabled_robot_filling_a_corridor_fails_at_once_with_no_path() {
    let mut map = Map::default();
    for (from, to) in [
        ([0.0, 0.0], [10.0, 0.0]),
        ([0.0, 0.6], [10.0, 0.6]),
        ([0.0, 0.0], [0.0, 0.6]),
        ([10.0, 0.0], [10.0, 0.6]),
    ] {
        map.walls.push(Wall { from, to });
    }
    let robot = |id: &str, x: f64| RobotSpec {
        id: id.into(),
        model: BURGER,
        x,
        y: 0.3,
        theta: 0.0,
    };
    let mut world = World::new(WorldSpec {
        map,
        robots: vec![robot("mover", 1.0), robot("parked", 5.0)],
        humans: Vec::new(),
        seed: 1,
        dt: DEFAULT_DT,
    })
    .expect("world");
    world.disable_robot("parked");
    go_to(&mut world, 7, "mover", [9.0, 0.3]);
    assert_eq!(world.nav_status(0), Some(NavStatus::NoPath));
    // A goal on the disabled robot ends beside it.
    go_to(&mut world, 8, "mover", [5.0, 0.3]);
    assert_eq!(world.nav_status(0), Some(NavStatus::Moving));
    for _ in 0..2000 {
        if world.nav_status(0) != Some(NavStatus::Moving) {
            break;
        }
        world.step();
    }
    assert_eq!(world.nav_status(0), Some(NavStatus::Arrived));
    let (x, _, _) = world.pose(0).expect("pose");
    assert!(
        (4.4..4.8).contains(&x),
        "stopped beside it, not on it: x = {x}"
    );
}

/// A trace records disable and enable; replaying it gives the same trace.
#[test]
fn disable_and_enable_are_traced_and_replay_identically() {
    let run = |world: &mut World| {
        for step in 0..900u64 {
            match step {
                0 => go_to(world, 1, "mover", GOAL),
                10 => {
                    world.disable_robot("parked");
                }
                20 => go_to(world, 2, "parked", [4.0, -7.0]),
                400 => {
                    world.enable_robot("parked");
                }
                401 => go_to(world, 3, "parked", [4.0, -2.0]),
                _ => {}
            }
            world.step();
        }
    };
    let mut first = corridor_world(9);
    first.record_trace("disabled", 9);
    run(&mut first);
    let text = first.trace_text().to_string();
    let marks: Vec<(String, u64, String)> = text
        .lines()
        .map(|l| serde_json::from_str::<serde_json::Value>(l).expect("JSON"))
        .filter(|v| v["type"] == "disable" || v["type"] == "enable")
        .map(|v| {
            (
                v["type"].as_str().unwrap_or("").to_string(),
                v["step"].as_u64().unwrap_or(u64::MAX),
                v["robot"].as_str().unwrap_or("").to_string(),
            )
        })
        .collect();
    assert_eq!(
        marks,
        [
            ("disable".to_string(), 10, "parked".to_string()),
            ("enable".to_string(), 400, "parked".to_string())
        ]
    );
    // The command sent while disabled was dropped, not recorded.
    let commands: Vec<(u64, u64)> = adaptask_sim::read_commands(&text)
        .expect("reads")
        .iter()
        .map(|c| (c.step, c.command.seq))
        .collect();
    assert_eq!(commands, [(0, 1), (401, 3)]);
    let mut again = corridor_world(9);
    again.record_trace("disabled", 9);
    run(&mut again);
    assert_eq!(again.trace_text(), text, "not deterministic");
    let mut fresh = corridor_world(9);
    fresh.record_trace("disabled", 9);
    let replayed = adaptask_sim::replay(fresh, &text, 900).expect("replays");
    assert_eq!(replayed, text, "the replay differs");
}

fn visitor(at: [f64; 2], schedule: Vec<ScheduledMove>) -> HumanSpec {
    HumanSpec {
        id: "visitor".into(),
        kind: HumanKind::Visitor,
        status: HumanStatus::NotApplicable,
        posture: HumanPosture::Standing,
        x: at[0],
        y: at[1],
        schedule,
    }
}

/// The hospital map with the waffle `parked` at `robot` and one person.
fn world_with_person(robot: [f64; 2], person: HumanSpec) -> World {
    World::new(WorldSpec {
        map: hospital().0,
        robots: vec![RobotSpec {
            id: "parked".into(),
            model: WAFFLE,
            x: robot[0],
            y: robot[1],
            theta: 0.0,
        }],
        humans: vec![person],
        seed: 11,
        dt: DEFAULT_DT,
    })
    .expect("world")
}

/// A person walking down the corridor when the robot on their way is
/// disabled replans around it (people are kinematic: they would walk
/// through it otherwise).
#[test]
fn a_walking_person_replans_around_a_robot_disabled_on_their_way() {
    let schedule = vec![ScheduledMove {
        at_s: 0.0,
        action: MoveAction::GoTo {
            x: GOAL[0],
            y: GOAL[1],
        },
    }];
    let mut world = world_with_person(OBSTACLE, visitor(START, schedule));
    for _ in 0..10 {
        world.step();
    }
    assert!(world.disable_robot("parked"));
    let mut closest = f64::INFINITY;
    for _ in 0..400 {
        world.step();
        let h = &world.humans()[0];
        closest = closest.min(dist([h.x, h.y], OBSTACLE));
    }
    let h = &world.humans()[0];
    assert!(
        dist([h.x, h.y], GOAL) < 0.15,
        "the visitor stopped at ({:.2}, {:.2})",
        h.x,
        h.y
    );
    assert!(
        closest >= HUMAN_RADIUS + WAFFLE.radius,
        "walked into the disabled robot: {closest:.3}"
    );
    assert!(dist(position(&world, 0), OBSTACLE) < 1e-6);
}

/// A person due to enter where a disabled robot stands (it does not make
/// way) enters beside it instead of waiting for ever.
#[test]
fn a_person_due_to_enter_where_a_disabled_robot_stands_enters_beside_it() {
    let schedule = vec![ScheduledMove {
        at_s: 15.0,
        action: MoveAction::Enter,
    }];
    let mut world = world_with_person([4.0, -2.5], visitor(OBSTACLE, schedule));
    go_to(&mut world, 1, "parked", OBSTACLE);
    for _ in 0..1000 {
        if world.nav_status(0) != Some(NavStatus::Moving) {
            break;
        }
        world.step();
    }
    assert_eq!(world.nav_status(0), Some(NavStatus::Arrived));
    assert!(world.time() < 14.0, "arrived at {} s", world.time());
    assert_eq!(world.present_humans().count(), 0, "not entered yet");
    world.disable_robot("parked");
    while world.time() < 15.5 {
        world.step();
    }
    let entered: Vec<[f64; 2]> = world.present_humans().map(|h| [h.x, h.y]).collect();
    assert_eq!(entered.len(), 1, "the visitor entered");
    let parked = position(&world, 0);
    assert!(
        dist(entered[0], parked) >= HUMAN_RADIUS + WAFFLE.radius,
        "entered on the robot: {:?} / {parked:?}",
        entered[0]
    );
    assert!(dist(entered[0], OBSTACLE) < 1.0, "{:?}", entered[0]);
}
