//! Several robots at once: idle robots make way, two robots sent to one
//! place both arrive, over many seeded random starts (on, next to and away
//! from the places of the map).

mod common;

use std::collections::BTreeSet;

use adaptask_mission::map::Map;
use adaptask_sim::{
    DEFAULT_DT, HumanSpec, RobotModel, RobotSpec, World, WorldSpec, start_pose_obstacle,
    walls_enclose,
};
use adaptask_sim_ipc::{CommandKind, EventKind, NavStatus, RobotCommand};
use rand::{Rng, SeedableRng};
use rand_chacha::ChaCha8Rng;

/// The food-delivery map and the people of one of its scenarios.
fn hospital() -> (Map, Vec<HumanSpec>, Vec<(String, RobotModel)>) {
    let spec = adaptask_sim::world_spec(
        &common::mission_dir(),
        &common::scenario("needs-help-with-visitor.yaml"),
    )
    .expect("loads")
    .0;
    let robots = spec
        .robots
        .iter()
        .map(|r| (r.id.clone(), r.model))
        .collect();
    (spec.map, spec.humans, robots)
}

fn world_of(map: &Map, humans: &[HumanSpec], robots: Vec<RobotSpec>, seed: u64) -> World {
    World::new(WorldSpec {
        map: map.clone(),
        robots,
        humans: humans.to_vec(),
        seed,
        dt: DEFAULT_DT,
    })
    .expect("world")
}

/// A start pose: half on or within 0.4 m of a place, half anywhere in a room.
fn start_pose(
    rng: &mut ChaCha8Rng,
    map: &Map,
    humans: &[HumanSpec],
    placed: &[RobotSpec],
    id: &str,
    model: RobotModel,
    empty: &mut World,
) -> RobotSpec {
    let places: Vec<[f64; 2]> = map.places.values().map(|p| [p.x, p.y]).collect();
    let rooms: Vec<_> = map.rooms.values().copied().collect();
    loop {
        let (x, y) = if rng.random_bool(0.5) {
            let p = places[rng.random_range(0..places.len())];
            let (d, a) = (
                rng.random_range(0.0..0.4),
                rng.random_range(0.0..std::f64::consts::TAU),
            );
            (p[0] + d * a.cos(), p[1] + d * a.sin())
        } else {
            let room = rooms[rng.random_range(0..rooms.len())];
            (
                rng.random_range(room.min[0]..room.max[0]),
                rng.random_range(room.min[1]..room.max[1]),
            )
        };
        let robot = RobotSpec {
            id: id.into(),
            model,
            x,
            y,
            theta: rng.random_range(-3.1..3.1),
        };
        if start_pose_obstacle(map, humans, placed, &robot).is_none()
            && empty.is_free_for(model.radius, x, y)
            && !walls_enclose(map, [x, y], model.radius)
        {
            return robot;
        }
    }
}

/// One seeded case: every robot of robots.yaml at a random start, two or
/// three of them sent to places (two to the same place in half the cases,
/// the second a few seconds later in some), the others idle. Returns the
/// failures (`robot → place: status`) of robots whose goal has a path in
/// the world without robots.
fn case(
    seed: u64,
    map: &Map,
    humans: &[HumanSpec],
    models: &[(String, RobotModel)],
) -> Vec<String> {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let mut empty = world_of(map, humans, Vec::new(), seed);
    let mut robots: Vec<RobotSpec> = Vec::new();
    for (id, model) in models {
        let robot = start_pose(&mut rng, map, humans, &robots, id, *model, &mut empty);
        robots.push(robot);
    }
    let places: Vec<(String, [f64; 2])> = map
        .places
        .iter()
        .map(|(n, p)| (n.clone(), [p.x, p.y]))
        .collect();
    let movers = rng.random_range(2..=3usize);
    let mut order: Vec<usize> = (0..robots.len()).collect();
    for i in (1..order.len()).rev() {
        order.swap(i, rng.random_range(0..=i));
    }
    let same_place = rng.random_bool(0.5);
    let mut goals: Vec<(usize, String, u64)> = Vec::new();
    for (k, &r) in order.iter().take(movers).enumerate() {
        let spec = &robots[r];
        // A goal with a path from the start in the world without robots.
        let reachable: Vec<&(String, [f64; 2])> = places
            .iter()
            .filter(|(_, p)| {
                empty
                    .plan_path(spec.model.radius, [spec.x, spec.y], *p)
                    .is_some()
            })
            .collect();
        if reachable.is_empty() {
            continue; // a start in a pocket: no goal has a path
        }
        let place = match goals.first() {
            Some((_, first, _))
                if same_place && k == 1 && reachable.iter().any(|(n, _)| n == first) =>
            {
                first.clone()
            }
            _ => reachable[rng.random_range(0..reachable.len())].0.clone(),
        };
        let delay = if k == 0 { 0 } else { rng.random_range(0..200) };
        goals.push((r, place, delay));
    }
    let mut world = world_of(map, humans, robots.clone(), seed);
    let ids: Vec<String> = robots.iter().map(|r| r.id.clone()).collect();
    let mut events = Vec::new();
    let watchdog = 12_000; // 600 s of simulated time
    for step in 0..watchdog {
        for (k, (r, place, delay)) in goals.iter().enumerate() {
            if *delay == step {
                world.apply(&RobotCommand::new(
                    k as u64 + 1,
                    &ids[*r],
                    CommandKind::GoToPlace,
                    place,
                    0.0,
                    0.0,
                ));
            }
        }
        let settled = goals
            .iter()
            .all(|(r, _, delay)| *delay < step && world.nav_status(*r) != Some(NavStatus::Moving));
        if settled {
            break;
        }
        world.step();
        events.extend(world.drain_events());
    }
    let commanded: BTreeSet<&str> = goals.iter().map(|(r, _, _)| ids[*r].as_str()).collect();
    let mut failures = Vec::new();
    for event in &events {
        let nav = matches!(
            event.event_kind(),
            Some(EventKind::Arrived | EventKind::NavFailed)
        );
        if nav && !commanded.contains(event.robot.as_str()) {
            failures.push(format!(
                "seed {seed}: idle robot `{}` got a navigation event",
                event.robot.as_str()
            ));
        }
    }
    for (r, place, _) in &goals {
        let status = world.nav_status(*r).expect("robot");
        if status != NavStatus::Arrived {
            let s = &robots[*r];
            failures.push(format!(
                "seed {seed}: {} ({}) from ({:.2}, {:.2}) to {place}: {}; goals {:?}; starts {:?}",
                s.id,
                s.model.name,
                s.x,
                s.y,
                status.as_str(),
                goals,
                robots
                    .iter()
                    .map(|r| (
                        r.id.as_str(),
                        (r.x * 100.0).round() / 100.0,
                        (r.y * 100.0).round() / 100.0
                    ))
                    .collect::<Vec<_>>()
            ));
        }
    }
    failures
}

#[test]
fn idle_robots_make_way_over_200_seeded_starts() {
    let (map, humans, models) = hospital();
    let failures: Vec<String> = (0..200)
        .flat_map(|seed| case(seed, &map, &humans, &models))
        .collect();
    assert!(
        failures.is_empty(),
        "{} failures:\n{}",
        failures.len(),
        failures.join("\n")
    );
}
