//! Running a skill plugin against the stepping world: one tick per simulation step.

use adaptask_plugin_host::{NodeStatus, Param, PluginError, SkillInstance};

use crate::sim_services::{SharedWorld, lock};

/// How a skill run ended.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum SkillRun {
    /// The skill returned `success` or `failure` after this many steps.
    Finished(NodeStatus, u64),
    /// The watchdog ran out of steps while the skill was still `running`; it was halted.
    Watchdog(u64),
}

/// Starts `skill` with `params`, then alternates one world step and one tick
/// until it finishes or `max_steps` steps have passed.
pub fn run_skill(
    skill: &mut SkillInstance,
    params: &[Param],
    world: &SharedWorld,
    max_steps: u64,
) -> Result<SkillRun, PluginError> {
    let mut status = skill.start(params)?;
    let mut steps = 0;
    while status == NodeStatus::Running {
        if steps == max_steps {
            skill.halt()?;
            return Ok(SkillRun::Watchdog(steps));
        }
        lock(world).step();
        steps += 1;
        status = skill.tick()?;
    }
    Ok(SkillRun::Finished(status, steps))
}
