//! Helpers shared by the integration tests.
#![allow(missing_docs)]
#![allow(dead_code)]

pub mod host;

use std::path::PathBuf;

use adaptask_sim::{GoalScript, World};

pub fn mission_dir() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../missions/food-delivery")
}

pub fn scenario(name: &str) -> PathBuf {
    mission_dir().join("scenarios").join(name)
}

pub fn world(name: &str) -> World {
    adaptask_sim::load_world(&mission_dir(), &scenario(name)).expect("scenario loads")
}

/// The carrier's run of the main mission: home → kitchen → patient table, 5 s dwell.
pub fn carrier_run(world: &mut World, steps: u64) -> GoalScript {
    let mut script = GoalScript::new(100);
    script.push("turtlebot1", "kitchen");
    script.push("turtlebot1", "patient_table");
    for _ in 0..steps {
        script.tick(world);
        world.step();
    }
    script
}
