//! Replaying a recorded run: the commands of a trace applied at their steps.

use crate::error::SimError;
use crate::trace::read_commands;
use crate::world::World;

/// Re-runs `world` (freshly built from the same scenario and seed) for
/// `steps` steps, applying the commands recorded in `trace` at the steps they
/// were applied originally, and returns the new trace.
pub fn replay(mut world: World, trace: &str, steps: u64) -> Result<String, SimError> {
    let commands = read_commands(trace)?;
    let mut next = 0;
    for _ in 0..steps {
        while let Some(recorded) = commands.get(next) {
            if recorded.step != world.step_count() {
                break;
            }
            world.apply(&recorded.command);
            next += 1;
        }
        world.step();
    }
    Ok(world.trace_text().to_string())
}
