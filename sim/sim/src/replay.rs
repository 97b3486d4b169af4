//! Replaying a recorded run: the commands of a trace applied at their
//! steps, and its robots disabled and enabled at theirs.

use crate::error::SimError;
use crate::trace::{Input, read_inputs};
use crate::world::World;

/// Re-runs `world` (freshly built from the same scenario and seed) for
/// `steps` steps, applying the commands recorded in `trace` at the steps they
/// were applied originally (and disabling and enabling robots as recorded),
/// and returns the new trace.
pub fn replay(mut world: World, trace: &str, steps: u64) -> Result<String, SimError> {
    let inputs = read_inputs(trace)?;
    let mut next = 0;
    for _ in 0..steps {
        while let Some((step, input)) = inputs.get(next) {
            if *step != world.step_count() {
                break;
            }
            match input {
                Input::Command(command) => world.apply(command),
                Input::Disable(robot) => {
                    world.disable_robot(robot);
                }
                Input::Enable(robot) => {
                    world.enable_robot(robot);
                }
            }
            next += 1;
        }
        world.step();
    }
    Ok(world.trace_text().to_string())
}
