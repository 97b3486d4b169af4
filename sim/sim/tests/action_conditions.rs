//! The action format's conditions, in a world built in code: `robot: { has }`
//! on the acting robot, and `duration_s: [min, max]` drawn from the seed.

use adaptask_mission::map::{Map, MapAction, MapObject, Place, RobotCondition};
use adaptask_sim::{BURGER, RobotSpec, WAFFLE, World, WorldSpec};
use adaptask_sim_ipc::{EventKind, RobotCommand};

fn world(seed: u64) -> World {
    let mut map = Map::default();
    map.places.insert("dock".into(), Place { x: 0.0, y: 0.0 });
    map.objects.insert(
        "crate".into(),
        MapObject {
            state: "shut".into(),
            holder: Some("dock".into()),
            per_robot: false,
            states: Vec::new(),
        },
    );
    map.actions.push(MapAction {
        name: "open".into(),
        object: "crate".into(),
        by: "robot".into(),
        from: vec!["shut".into()],
        to: Some("open".into()),
        duration_s: 1.0,
        duration_max_s: Some(2.0),
        robot: Some(RobotCondition {
            has: vec!["arm".into()],
            within_m: 1.5,
            ..RobotCondition::default()
        }),
        ..MapAction::default()
    });
    let robot = |id: &str, model, x| RobotSpec {
        id: id.into(),
        model,
        x,
        y: 0.0,
        theta: 0.0,
    };
    World::new(WorldSpec {
        map,
        robots: vec![robot("carrier", BURGER, 0.0), robot("arm", WAFFLE, 1.0)],
        humans: Vec::new(),
        seed,
        dt: adaptask_sim::DEFAULT_DT,
    })
    .expect("the world builds")
}

/// The step at which `robot`'s act `seq` was answered, and how.
fn answer(world: &mut World, robot: &str, seq: u64) -> (u64, EventKind, String) {
    world.apply(&RobotCommand::act(seq, robot, "open", "crate"));
    for _ in 0..100 {
        let found = world.drain_events().into_iter().find(|e| e.seq == seq);
        if let Some(e) = found {
            return (
                e.step,
                e.event_kind().expect("kind"),
                e.detail.as_str().into(),
            );
        }
        world.step();
    }
    panic!("no answer to {seq}");
}

#[test]
fn a_robot_without_the_equipment_is_refused_and_one_with_it_acts() {
    let mut w = world(1);
    assert_eq!(
        answer(&mut w, "carrier", 1),
        (0, EventKind::ActionFailed, "carrier has no arm".into())
    );
    let (step, kind, detail) = answer(&mut w, "arm", 2);
    assert_eq!((kind, detail.as_str()), (EventKind::ActionDone, "open"));
    assert_eq!(w.object("crate"), Some(("open", "dock")));
    // Drawn from 20..=40 steps, the starting step counting as the first.
    assert!((19..=39).contains(&step), "done at step {step}");
}

#[test]
fn the_drawn_duration_comes_from_the_seed() {
    let done = |seed| answer(&mut world(seed), "arm", 1).0;
    assert_eq!(done(5), done(5), "same seed, same draw");
    let steps: std::collections::BTreeSet<u64> = (0..20).map(done).collect();
    assert!(steps.len() > 1, "every seed drew {steps:?}");
    assert!(steps.iter().all(|s| (19..=39).contains(s)), "{steps:?}");
}
