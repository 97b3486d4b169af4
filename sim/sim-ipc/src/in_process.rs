//! The in-process backend: one simulator end and any number of robot ends in
//! one process, with the semantics of the iceoryx2 services but no shared
//! memory.
//!
//! - World state: the newest published state is an `Arc<WorldState>`; each
//!   robot end remembers which version it saw last (its own "fresh" flag) and
//!   shares the state instead of copying it. A robot end that connects late
//!   gets the newest state (like iceoryx2's history of 1).
//! - Events: every robot end has its own queue of at most [`QUEUE`] events
//!   (the oldest is dropped beyond, like iceoryx2's safe overflow); events
//!   published before an end connected are not delivered to it.
//! - Commands: one queue at the simulator, in arrival order, from every end.
//! - Wake-ups: a flag per robot end and one for the simulator, each behind a
//!   condition variable.

use std::collections::{BTreeMap, VecDeque};
use std::sync::{Arc, Condvar, Mutex, MutexGuard};
use std::time::Duration;

use crate::error::LinkError;
use crate::payload::{RobotCommand, SimEvent, WorldState};

/// Buffered events per robot end before the oldest is dropped (as in `ipc`).
pub(crate) const QUEUE: usize = 256;

/// What one robot end has not read yet.
struct RobotEnd {
    /// Version of the newest world state this end has visited.
    seen: u64,
    events: VecDeque<SimEvent>,
    woken: bool,
}

#[derive(Default)]
struct State {
    /// The newest world state, and its version (0 = nothing published yet).
    world: Option<Arc<WorldState>>,
    version: u64,
    /// The state before the newest one, reused for the next publish when no
    /// robot end holds it any more (so a steady run allocates nothing).
    spare: Option<Arc<WorldState>>,
    robots: BTreeMap<u64, RobotEnd>,
    next_end: u64,
    commands: VecDeque<RobotCommand>,
    commands_woken: bool,
    sim_gone: bool,
}

struct Hub {
    state: Mutex<State>,
    world_ready: Condvar,
    commands_ready: Condvar,
}

impl Hub {
    fn lock(&self) -> MutexGuard<'_, State> {
        // A panic while holding the lock leaves plain data behind: keep going.
        self.state
            .lock()
            .unwrap_or_else(|poisoned| poisoned.into_inner())
    }
}

/// The simulator's end.
pub(crate) struct InProcessSim {
    hub: Arc<Hub>,
}

/// Makes robot ends of one in-process link.
#[derive(Clone)]
pub(crate) struct Connector {
    hub: Arc<Hub>,
}

/// One robot host's end.
pub(crate) struct InProcessRobot {
    hub: Arc<Hub>,
    end: u64,
    /// The newest world state this end received, shared with the hub.
    latest: Option<Arc<WorldState>>,
}

/// A simulator end and the connector for its robot ends.
pub(crate) fn link() -> (InProcessSim, Connector) {
    let hub = Arc::new(Hub {
        state: Mutex::new(State::default()),
        world_ready: Condvar::new(),
        commands_ready: Condvar::new(),
    });
    (
        InProcessSim {
            hub: Arc::clone(&hub),
        },
        Connector { hub },
    )
}

impl Connector {
    pub(crate) fn connect(&self) -> InProcessRobot {
        let mut state = self.hub.lock();
        let end = state.next_end;
        state.next_end += 1;
        state.robots.insert(
            end,
            RobotEnd {
                seen: 0,
                events: VecDeque::new(),
                woken: false,
            },
        );
        InProcessRobot {
            hub: Arc::clone(&self.hub),
            end,
            latest: None,
        }
    }

    pub(crate) fn connected(&self) -> usize {
        self.hub.lock().robots.len()
    }
}

impl InProcessSim {
    /// `fill` writes a default state (as an iceoryx2 loan does), outside the lock.
    pub(crate) fn publish_world(&self, fill: impl FnOnce(&mut WorldState)) -> usize {
        let mut buffer = self.hub.lock().spare.take().unwrap_or_default();
        match Arc::get_mut(&mut buffer) {
            Some(world) => world.reset(),
            // A robot end still holds it: take a fresh one.
            None => buffer = Arc::default(),
        }
        fill(Arc::make_mut(&mut buffer)); // unique here: no copy
        let mut state = self.hub.lock();
        state.spare = state.world.replace(buffer);
        state.version += 1;
        state.robots.len()
    }

    pub(crate) fn publish_event(&self, event: SimEvent) -> usize {
        let mut state = self.hub.lock();
        for end in state.robots.values_mut() {
            if end.events.len() == QUEUE {
                end.events.pop_front();
            }
            end.events.push_back(event);
        }
        state.robots.len()
    }

    pub(crate) fn wake(&self) -> usize {
        let mut state = self.hub.lock();
        for end in state.robots.values_mut() {
            end.woken = true;
        }
        self.hub.world_ready.notify_all();
        state.robots.len()
    }

    pub(crate) fn receive_commands(&self, out: &mut Vec<RobotCommand>) {
        out.extend(self.hub.lock().commands.drain(..));
    }

    pub(crate) fn wait_commands(&self, timeout: Duration) -> bool {
        let state = self.hub.lock();
        let (mut state, _) = self
            .hub
            .commands_ready
            .wait_timeout_while(state, timeout, |s| !s.commands_woken)
            .unwrap_or_else(|poisoned| poisoned.into_inner());
        std::mem::take(&mut state.commands_woken)
    }
}

impl Drop for InProcessSim {
    fn drop(&mut self) {
        self.hub.lock().sim_gone = true;
    }
}

impl InProcessRobot {
    pub(crate) fn receive_world(&mut self, visit: impl FnOnce(&WorldState)) -> usize {
        let fresh = {
            let mut guard = self.hub.lock();
            let state = &mut *guard;
            match state.robots.get_mut(&self.end) {
                Some(end) if end.seen < state.version => {
                    end.seen = state.version;
                    state.world.clone()
                }
                _ => None,
            }
        };
        match fresh {
            Some(world) => {
                visit(&world);
                self.latest = Some(world);
                1
            }
            None => 0,
        }
    }

    pub(crate) fn newest(&self) -> Option<&WorldState> {
        self.latest.as_deref()
    }

    pub(crate) fn receive_events(&self, out: &mut Vec<SimEvent>) {
        if let Some(end) = self.hub.lock().robots.get_mut(&self.end) {
            out.extend(end.events.drain(..));
        }
    }

    pub(crate) fn send_command(&self, command: RobotCommand) -> Result<usize, LinkError> {
        let mut state = self.hub.lock();
        if state.sim_gone {
            return Err(LinkError::PeerGone);
        }
        state.commands.push_back(command);
        state.commands_woken = true;
        self.hub.commands_ready.notify_all();
        Ok(1)
    }

    pub(crate) fn wait_world(&self, timeout: Duration) -> bool {
        let state = self.hub.lock();
        let (mut state, _) = self
            .hub
            .world_ready
            .wait_timeout_while(state, timeout, |s| {
                s.robots.get(&self.end).is_some_and(|end| !end.woken)
            })
            .unwrap_or_else(|poisoned| poisoned.into_inner());
        state
            .robots
            .get_mut(&self.end)
            .is_some_and(|end| std::mem::take(&mut end.woken))
    }
}

impl Drop for InProcessRobot {
    fn drop(&mut self) {
        self.hub.lock().robots.remove(&self.end);
    }
}
