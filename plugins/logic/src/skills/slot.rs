//! Holds the started skill between the guest's `start`, `tick` and `halt` calls.

use super::SkillLogic;
use crate::env::{Param, SkillEnv, Status};

/// The skill a guest instance is running, if any.
#[derive(Debug)]
pub struct Slot<S>(Option<S>);

impl<S> Default for Slot<S> {
    fn default() -> Self {
        Self(None)
    }
}

impl<S> Slot<S> {
    /// An empty slot (usable in a `static`).
    pub const fn new() -> Self {
        Self(None)
    }
}

impl<S: SkillLogic> Slot<S> {
    /// Starts (or restarts) the skill.
    pub fn start(&mut self, env: &mut dyn SkillEnv, params: &[Param]) -> Status {
        let (state, status) = S::start(env, params);
        self.0 = Some(state);
        status
    }

    /// Ticks the started skill; a tick before any start is a failure.
    pub fn tick(&mut self, env: &mut dyn SkillEnv) -> Status {
        match &mut self.0 {
            Some(state) => state.tick(env),
            None => {
                env.log("tick before start");
                Status::Failure
            }
        }
    }

    /// Halts the started skill and forgets it.
    pub fn halt(&mut self, env: &mut dyn SkillEnv) {
        if let Some(mut state) = self.0.take() {
            state.halt(env);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::skills::navigate::Navigate;
    use crate::skills::test_env::{Robot, params};

    #[test]
    fn tick_before_start_fails_and_halt_forgets() {
        let mut r = Robot::default();
        let mut slot = Slot::<Navigate>::default();
        assert_eq!(slot.tick(&mut r), Status::Failure);
        assert_eq!(
            slot.start(&mut r, &params(&[("place", "a")])),
            Status::Running
        );
        slot.halt(&mut r);
        assert_eq!(slot.tick(&mut r), Status::Failure);
    }
}
