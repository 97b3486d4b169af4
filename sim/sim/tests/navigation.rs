//! Navigation over many seeded random start poses, and its clear failures.

mod common;

use adaptask_mission::map::{Map, Wall};
use adaptask_sim::{BLOCKED_STEPS, BURGER, HumanSpec, RobotSpec, WAFFLE, World, WorldSpec};
use adaptask_sim_ipc::{CommandKind, EventKind, NavStatus, RobotCommand};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

fn food_delivery_map() -> (Map, Vec<HumanSpec>) {
    let spec = adaptask_sim::world_spec(
        &common::mission_dir(),
        &common::scenario("needs-help-with-visitor.yaml"),
    )
    .expect("loads")
    .0;
    (spec.map, spec.humans)
}

fn one_robot(map: &Map, humans: &[HumanSpec], robot: RobotSpec, seed: u64) -> World {
    World::new(WorldSpec {
        map: map.clone(),
        robots: vec![robot],
        humans: humans.to_vec(),
        seed,
        dt: adaptask_sim::DEFAULT_DT,
    })
    .expect("world")
}

/// Steps until the robot's navigation ends; returns the final status and the steps taken.
fn drive(world: &mut World, budget: u64) -> (NavStatus, u64) {
    for step in 0..budget {
        let status = world.nav_status(0).expect("robot");
        if status != NavStatus::Moving {
            return (status, step);
        }
        world.step();
    }
    (world.nav_status(0).expect("robot"), budget)
}

#[test]
fn every_reachable_goal_is_reached_from_200_random_start_poses() {
    let (map, humans) = food_delivery_map();
    let (min, max) = adaptask_sim::map_bounds(&map);
    let places: Vec<(String, [f64; 2])> = map
        .places
        .iter()
        .map(|(n, p)| (n.clone(), [p.x, p.y]))
        .collect();
    let mut rng = ChaCha8Rng::seed_from_u64(2024);
    let mut reached = 0;
    let mut unreachable = 0;
    let mut cases = 0;
    while cases < 200 {
        let model = if rng.random_bool(0.5) { BURGER } else { WAFFLE };
        let (x, y) = (
            rng.random_range(min[0]..max[0]),
            rng.random_range(min[1]..max[1]),
        );
        let theta = rng.random_range(-std::f64::consts::PI..std::f64::consts::PI);
        let robot = RobotSpec {
            id: "r".into(),
            model,
            x,
            y,
            theta,
        };
        if adaptask_sim::start_pose_obstacle(&map, &humans, &[], &robot).is_some()
            || adaptask_sim::walls_enclose(&map, [x, y], model.radius)
        {
            continue; // the world refuses it as a start pose
        }
        let mut world = one_robot(&map, &humans, robot, cases);
        if !world.is_free_for(model.radius, x, y) {
            continue; // not a start pose inside the free space
        }
        cases += 1;
        let (name, goal) = &places[rng.random_range(0..places.len())];
        let path = world.plan_path(model.radius, [x, y], *goal);
        world.apply(&RobotCommand::new(
            1,
            "r",
            CommandKind::GoToPlace,
            name,
            0.0,
            0.0,
        ));
        let Some(path) = path else {
            assert_eq!(world.nav_status(0), Some(NavStatus::NoPath));
            unreachable += 1;
            continue;
        };
        let length: f64 = path
            .iter()
            .scan([x, y], |at, p| {
                let d = ((p[0] - at[0]).powi(2) + (p[1] - at[1]).powi(2)).sqrt();
                *at = *p;
                Some(d)
            })
            .sum();
        // Generous budget: three times the driving time plus turning time.
        let budget = (3.0 * length / model.max_speed / adaptask_sim::DEFAULT_DT) as u64 + 400;
        let (status, _) = drive(&mut world, budget);
        let (fx, fy, _) = world.pose(0).expect("pose");
        assert_eq!(
            status,
            NavStatus::Arrived,
            "case {cases}: {} from ({x:.2}, {y:.2}) to {name} stopped at ({fx:.2}, {fy:.2})",
            model.name
        );
        reached += 1;
    }
    assert_eq!(reached + unreachable, 200);
    assert!(
        reached >= 190,
        "only {reached} of 200 random start poses had a path"
    );
}

fn corridor() -> Map {
    let mut map = Map::default();
    for (from, to) in [
        ([0.0, 0.0], [10.0, 0.0]),
        ([0.0, 0.6], [10.0, 0.6]),
        ([0.0, 0.0], [0.0, 0.6]),
        ([10.0, 0.0], [10.0, 0.6]),
    ] {
        map.walls.push(Wall { from, to });
    }
    map
}

/// A robot held by a velocity command of its own (here: standing still) is
/// not idle and does not make way, so the corridor stays blocked.
#[test]
fn a_goal_behind_a_robot_held_in_place_fails_as_blocked_after_the_timeout() {
    let map = corridor();
    let mut world = World::new(WorldSpec {
        map,
        robots: vec![
            RobotSpec {
                id: "mover".into(),
                model: BURGER,
                x: 1.0,
                y: 0.3,
                theta: 0.0,
            },
            RobotSpec {
                id: "parked".into(),
                model: BURGER,
                x: 5.0,
                y: 0.3,
                theta: 0.0,
            },
        ],
        humans: Vec::new(),
        seed: 1,
        dt: adaptask_sim::DEFAULT_DT,
    })
    .expect("world");
    world.apply(&RobotCommand::new(
        1,
        "parked",
        CommandKind::Velocity,
        "",
        0.0,
        0.0,
    ));
    world.apply(&RobotCommand::new(
        7,
        "mover",
        CommandKind::GoToPoint,
        "",
        9.0,
        0.3,
    ));
    let (status, steps) = drive(&mut world, 4000);
    assert_eq!(status, NavStatus::Blocked);
    assert!(
        steps >= u64::from(BLOCKED_STEPS),
        "failed after {steps} steps"
    );
    let failure = world
        .drain_events()
        .into_iter()
        .find(|e| e.event_kind() == Some(EventKind::NavFailed))
        .expect("a failure event");
    assert_eq!((failure.seq, failure.detail.as_str()), (7, "blocked"));
    let (x, _, _) = world.pose(0).expect("pose");
    assert!(x < 4.9, "did not push through the parked robot: x = {x}");
}

#[test]
fn a_goal_outside_the_walls_fails_at_once_with_no_path() {
    let mut world = World::new(WorldSpec {
        map: corridor(),
        robots: vec![RobotSpec {
            id: "r".into(),
            model: WAFFLE,
            x: 1.0,
            y: 0.3,
            theta: 0.0,
        }],
        humans: Vec::new(),
        seed: 1,
        dt: adaptask_sim::DEFAULT_DT,
    })
    .expect("world");
    world.apply(&RobotCommand::new(
        3,
        "r",
        CommandKind::GoToPoint,
        "",
        5.0,
        5.0,
    ));
    assert_eq!(world.nav_status(0), Some(NavStatus::NoPath));
    world.apply(&RobotCommand::new(
        4,
        "r",
        CommandKind::GoToPlace,
        "nowhere",
        0.0,
        0.0,
    ));
    assert_eq!(world.nav_status(0), Some(NavStatus::UnknownPlace));
    let kinds: Vec<_> = world
        .drain_events()
        .iter()
        .map(|e| (e.seq, e.event_kind()))
        .collect();
    assert_eq!(
        kinds,
        [
            (3, Some(EventKind::NavFailed)),
            (4, Some(EventKind::NavFailed))
        ]
    );
}

#[test]
fn two_robots_crossing_in_the_corridor_both_arrive() {
    let (map, humans) = food_delivery_map();
    let mut world = World::new(WorldSpec {
        map,
        robots: vec![
            RobotSpec {
                id: "north".into(),
                model: WAFFLE,
                x: 4.0,
                y: 1.0,
                theta: -1.57,
            },
            RobotSpec {
                id: "south".into(),
                model: BURGER,
                x: 4.0,
                y: -6.0,
                theta: 1.57,
            },
        ],
        humans,
        seed: 5,
        dt: adaptask_sim::DEFAULT_DT,
    })
    .expect("world");
    world.apply(&RobotCommand::new(
        1,
        "north",
        CommandKind::GoToPlace,
        "waypoint_b",
        0.0,
        0.0,
    ));
    world.apply(&RobotCommand::new(
        2,
        "south",
        CommandKind::GoToPlace,
        "patient_room_door",
        0.0,
        0.0,
    ));
    for _ in 0..3000 {
        world.step();
    }
    assert_eq!(world.nav_status(0), Some(NavStatus::Arrived));
    assert_eq!(world.nav_status(1), Some(NavStatus::Arrived));
}

#[test]
fn velocity_commands_drive_within_the_model_limits_until_stopped() {
    let mut world = World::new(WorldSpec {
        map: corridor(),
        robots: vec![RobotSpec {
            id: "r".into(),
            model: BURGER,
            x: 1.0,
            y: 0.3,
            theta: 0.0,
        }],
        humans: Vec::new(),
        seed: 1,
        dt: adaptask_sim::DEFAULT_DT,
    })
    .expect("world");
    // Ask for 1 m/s: the burger is clamped to 0.22 m/s.
    world.apply(&RobotCommand::new(
        1,
        "r",
        CommandKind::Velocity,
        "",
        1.0,
        0.0,
    ));
    assert_eq!(world.nav_status(0), Some(NavStatus::Teleoperated));
    for _ in 0..100 {
        world.step(); // 5 s
    }
    let (x, _, _) = world.pose(0).expect("pose");
    assert!((x - (1.0 + 0.22 * 5.0)).abs() < 0.05, "x = {x}");
    world.apply(&RobotCommand::new(2, "r", CommandKind::Stop, "", 0.0, 0.0));
    for _ in 0..20 {
        world.step();
    }
    let (after, _, _) = world.pose(0).expect("pose");
    assert!(
        (after - x).abs() < 0.02,
        "kept moving after stop: {x} -> {after}"
    );
    let results: Vec<_> = world
        .drain_events()
        .iter()
        .map(|e| (e.seq, e.event_kind(), e.detail.as_str().to_string()))
        .collect();
    assert_eq!(
        results,
        [
            (1, Some(EventKind::ActionDone), "velocity".to_string()),
            (2, Some(EventKind::ActionDone), "stop".to_string())
        ]
    );
}

#[test]
fn ids_that_do_not_fit_the_world_state_are_rejected() {
    let long = "a-robot-id-that-is-much-too-long-for-ipc";
    let err = World::new(WorldSpec {
        map: corridor(),
        robots: vec![RobotSpec {
            id: long.into(),
            model: BURGER,
            x: 1.0,
            y: 0.3,
            theta: 0.0,
        }],
        humans: Vec::new(),
        seed: 1,
        dt: adaptask_sim::DEFAULT_DT,
    })
    .expect_err("too long");
    assert!(err.to_string().contains(long));
}
