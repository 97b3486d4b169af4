//! Running a world behind a [`SimLink`]: each tick applies the commands
//! received, steps, publishes the world state in place and the events, and
//! wakes the robot hosts. A lock-stepped run also waits, between ticks, until
//! every robot host acknowledged the step ([`Server::wait_step_done`]).

use std::collections::{BTreeMap, VecDeque};
use std::time::{Duration, Instant};

use adaptask_sim_ipc::{CommandKind, RobotCommand, SimLink};

use crate::error::SimError;
use crate::world::World;

/// Drives a world over a link.
pub struct Server {
    link: SimLink,
    /// Scratch buffer for one receive.
    inbox: Vec<RobotCommand>,
    /// Commands received while waiting for acknowledgements, in arrival
    /// order, applied at the next tick.
    held: VecDeque<RobotCommand>,
    /// The newest step each robot acknowledged ([`CommandKind::StepDone`]).
    acked: BTreeMap<String, u64>,
}

impl std::fmt::Debug for Server {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Server")
            .field("held", &self.held.len())
            .field("acked", &self.acked)
            .finish_non_exhaustive()
    }
}

impl Server {
    /// Serves over `link`.
    pub fn new(link: SimLink) -> Self {
        Self {
            link,
            inbox: Vec::new(),
            held: VecDeque::new(),
            acked: BTreeMap::new(),
        }
    }

    /// The link.
    pub fn link(&self) -> &SimLink {
        &self.link
    }

    /// One tick: commands in (those held by [`Self::wait_step_done`] first,
    /// then the newly received, in arrival order), step, world state and
    /// events out, wake-up.
    pub fn tick(&mut self, world: &mut World) -> Result<(), SimError> {
        let span = tracing::trace_span!("tick", step = world.step_count());
        let _entered = span.enter();
        self.receive()?;
        let held = self.held.len();
        for command in self.held.drain(..) {
            world.apply(&command);
        }
        world.step();
        self.link.publish_world(|state| world.write_state(state))?;
        let events = world.drain_events();
        for event in &events {
            self.link.publish_event(*event)?;
        }
        self.link.wake()?;
        tracing::trace!(commands = held, events = events.len(), "ticked");
        Ok(())
    }

    /// Lock-step: blocks until every robot in `robots` acknowledged `step`
    /// (a [`CommandKind::StepDone`] with `seq >= step`, see
    /// `RobotLink::step_done`) or `timeout` passes, sleeping on the command
    /// wake-up between receives (no busy polling). Acknowledgements that came
    /// earlier (even during a tick) count. Every other command that arrives
    /// meanwhile is kept, in arrival order, for the next [`Self::tick`].
    ///
    /// Returns the robots that did not answer in time (empty when all did),
    /// in the order given.
    pub fn wait_step_done(
        &mut self,
        step: u64,
        robots: &[&str],
        timeout: Duration,
    ) -> Result<Vec<String>, SimError> {
        let deadline = Instant::now() + timeout;
        loop {
            self.receive()?;
            let missing: Vec<String> = robots
                .iter()
                .filter(|robot| self.acked_step(robot).is_none_or(|acked| acked < step))
                .map(|robot| robot.to_string())
                .collect();
            let now = Instant::now();
            if missing.is_empty() {
                return Ok(missing);
            }
            if now >= deadline {
                tracing::warn!(
                    step,
                    ?missing,
                    "robots did not acknowledge the step in time"
                );
                return Ok(missing);
            }
            self.link.wait_commands(deadline - now)?;
        }
    }

    /// The newest step `robot` acknowledged, if any.
    pub fn acked_step(&self, robot: &str) -> Option<u64> {
        self.acked.get(robot).copied()
    }

    /// Receives commands: acknowledgements are noted, the rest held for the next tick.
    fn receive(&mut self) -> Result<(), SimError> {
        self.inbox.clear();
        self.link.receive_commands(&mut self.inbox)?;
        for command in self.inbox.drain(..) {
            if command.command_kind() == Some(CommandKind::StepDone) {
                let robot = command.robot.as_str();
                match self.acked.get_mut(robot) {
                    Some(acked) => *acked = (*acked).max(command.seq),
                    None => {
                        self.acked.insert(robot.to_string(), command.seq);
                    }
                }
            } else {
                self.held.push_back(command);
            }
        }
        Ok(())
    }
}
