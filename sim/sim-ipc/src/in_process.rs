//! The in-process backend: the same operations over a mutex and two condition
//! variables, with no shared memory (for tests and the embedded default).

use std::collections::VecDeque;
use std::sync::{Arc, Condvar, Mutex, MutexGuard};
use std::time::Duration;

use crate::error::LinkError;
use crate::payload::{RobotCommand, SimEvent, WorldState};

#[derive(Default)]
struct Shared {
    /// Latest world state and whether the robot side has not read it yet.
    world: Option<(Box<WorldState>, bool)>,
    world_woken: bool,
    commands: VecDeque<RobotCommand>,
    commands_woken: bool,
    events: VecDeque<SimEvent>,
}

struct Channel {
    shared: Mutex<Shared>,
    world_ready: Condvar,
    commands_ready: Condvar,
}

impl Channel {
    fn lock(&self) -> MutexGuard<'_, Shared> {
        // A panic while holding the lock leaves plain data behind: keep going.
        self.shared
            .lock()
            .unwrap_or_else(|poisoned| poisoned.into_inner())
    }
}

/// The simulator's end.
pub(crate) struct InProcessSim {
    channel: Arc<Channel>,
}

/// The robot host's end.
pub(crate) struct InProcessRobot {
    channel: Arc<Channel>,
}

/// A connected pair of ends.
pub(crate) fn pair() -> (InProcessSim, InProcessRobot) {
    let channel = Arc::new(Channel {
        shared: Mutex::new(Shared::default()),
        world_ready: Condvar::new(),
        commands_ready: Condvar::new(),
    });
    (
        InProcessSim {
            channel: Arc::clone(&channel),
        },
        InProcessRobot { channel },
    )
}

fn peer_count(channel: &Arc<Channel>) -> usize {
    Arc::strong_count(channel) - 1
}

impl InProcessSim {
    pub(crate) fn publish_world(&self, fill: impl FnOnce(&mut WorldState)) -> usize {
        let mut shared = self.channel.lock();
        let mut world = match shared.world.take() {
            Some((world, _)) => world,
            None => Box::default(),
        };
        fill(&mut world);
        shared.world = Some((world, true));
        peer_count(&self.channel)
    }

    pub(crate) fn publish_event(&self, event: SimEvent) -> usize {
        self.channel.lock().events.push_back(event);
        peer_count(&self.channel)
    }

    pub(crate) fn wake(&self) -> usize {
        self.channel.lock().world_woken = true;
        self.channel.world_ready.notify_all();
        peer_count(&self.channel)
    }

    pub(crate) fn receive_commands(&self, out: &mut Vec<RobotCommand>) {
        out.extend(self.channel.lock().commands.drain(..));
    }

    pub(crate) fn wait_commands(&self, timeout: Duration) -> bool {
        let shared = self.channel.lock();
        let (mut shared, _) = self
            .channel
            .commands_ready
            .wait_timeout_while(shared, timeout, |s| !s.commands_woken)
            .unwrap_or_else(|poisoned| poisoned.into_inner());
        std::mem::take(&mut shared.commands_woken)
    }
}

impl InProcessRobot {
    pub(crate) fn receive_world(&self, mut visit: impl FnMut(&WorldState)) -> usize {
        let mut shared = self.channel.lock();
        match shared.world.as_mut() {
            Some((world, fresh)) if *fresh => {
                *fresh = false;
                visit(world);
                1
            }
            _ => 0,
        }
    }

    pub(crate) fn receive_events(&self, out: &mut Vec<SimEvent>) {
        out.extend(self.channel.lock().events.drain(..));
    }

    pub(crate) fn send_command(&self, command: RobotCommand) -> Result<usize, LinkError> {
        if peer_count(&self.channel) == 0 {
            return Err(LinkError::PeerGone);
        }
        let mut shared = self.channel.lock();
        shared.commands.push_back(command);
        shared.commands_woken = true;
        self.channel.commands_ready.notify_all();
        Ok(1)
    }

    pub(crate) fn wait_world(&self, timeout: Duration) -> bool {
        let shared = self.channel.lock();
        let (mut shared, _) = self
            .channel
            .world_ready
            .wait_timeout_while(shared, timeout, |s| !s.world_woken)
            .unwrap_or_else(|poisoned| poisoned.into_inner());
        std::mem::take(&mut shared.world_woken)
    }
}
