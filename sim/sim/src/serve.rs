//! Running a world behind a [`SimLink`]: each tick applies the commands
//! received, steps, publishes the world state in place and the events, and
//! wakes the robot hosts.

use adaptask_sim_ipc::{RobotCommand, SimLink};

use crate::error::SimError;
use crate::world::World;

/// Drives a world over a link.
pub struct Server {
    link: SimLink,
    inbox: Vec<RobotCommand>,
}

impl Server {
    /// Serves over `link`.
    pub fn new(link: SimLink) -> Self {
        Self {
            link,
            inbox: Vec::new(),
        }
    }

    /// The link.
    pub fn link(&self) -> &SimLink {
        &self.link
    }

    /// One tick: commands in, step, world state and events out, wake-up.
    pub fn tick(&mut self, world: &mut World) -> Result<(), SimError> {
        self.inbox.clear();
        self.link.receive_commands(&mut self.inbox)?;
        for command in &self.inbox {
            world.apply(command);
        }
        world.step();
        self.link.publish_world(|state| world.write_state(state))?;
        for event in world.drain_events() {
            self.link.publish_event(event)?;
        }
        self.link.wake()?;
        Ok(())
    }
}
