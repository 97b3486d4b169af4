//! [`SimLink`] and [`RobotLink`]: one API over the iceoryx2 and in-process backends.

use std::time::{Duration, Instant};

use crate::error::LinkError;
use crate::in_process::{self, InProcessRobot, InProcessSim};
use crate::ipc::{IpcRobot, IpcSim};
use crate::payload::{EventKind, RobotCommand, SimEvent, WorldState};
use crate::services::ServiceNames;

enum SimBackend {
    Ipc(Box<IpcSim>),
    InProcess(InProcessSim),
}

enum RobotBackend {
    Ipc(Box<IpcRobot>),
    InProcess(InProcessRobot),
}

/// The simulator's end of a link: publishes world state and events, receives commands.
pub struct SimLink {
    backend: SimBackend,
}

/// A robot host's end: receives world state and events, sends commands.
pub struct RobotLink {
    backend: RobotBackend,
    latest: Option<Box<WorldState>>,
    /// Events received during [`RobotLink::hello`] that belong to the caller.
    pending: Vec<SimEvent>,
}

/// A connected in-process pair (no shared memory).
pub fn in_process_pair() -> (SimLink, RobotLink) {
    let (sim, robot) = in_process::pair();
    (
        SimLink {
            backend: SimBackend::InProcess(sim),
        },
        RobotLink {
            backend: RobotBackend::InProcess(robot),
            latest: None,
            pending: Vec::new(),
        },
    )
}

impl SimLink {
    /// Opens (or creates) the iceoryx2 services named by `names`.
    pub fn ipc(names: &ServiceNames) -> Result<Self, LinkError> {
        Ok(Self {
            backend: SimBackend::Ipc(Box::new(IpcSim::open(names)?)),
        })
    }

    /// Loans a world-state sample, lets `fill` write it in place and sends it.
    /// Returns how many subscribers received it.
    pub fn publish_world(&self, fill: impl FnOnce(&mut WorldState)) -> Result<usize, LinkError> {
        match &self.backend {
            SimBackend::Ipc(ipc) => ipc.publish_world(fill),
            SimBackend::InProcess(local) => Ok(local.publish_world(fill)),
        }
    }

    /// Sends an event; returns how many subscribers received it.
    pub fn publish_event(&self, event: SimEvent) -> Result<usize, LinkError> {
        match &self.backend {
            SimBackend::Ipc(ipc) => ipc.publish_event(event),
            SimBackend::InProcess(local) => Ok(local.publish_event(event)),
        }
    }

    /// Wakes robot hosts waiting in [`RobotLink::wait_world`].
    pub fn wake(&self) -> Result<usize, LinkError> {
        match &self.backend {
            SimBackend::Ipc(ipc) => ipc.wake(),
            SimBackend::InProcess(local) => Ok(local.wake()),
        }
    }

    /// Appends every command received since the last call to `out`.
    pub fn receive_commands(&self, out: &mut Vec<RobotCommand>) -> Result<(), LinkError> {
        match &self.backend {
            SimBackend::Ipc(ipc) => ipc.receive_commands(out),
            SimBackend::InProcess(local) => {
                local.receive_commands(out);
                Ok(())
            }
        }
    }

    /// Blocks until a robot host signals new commands or `timeout` passes;
    /// returns whether it was woken.
    pub fn wait_commands(&self, timeout: Duration) -> Result<bool, LinkError> {
        match &self.backend {
            SimBackend::Ipc(ipc) => ipc.wait_commands(timeout),
            SimBackend::InProcess(local) => Ok(local.wait_commands(timeout)),
        }
    }
}

impl RobotLink {
    /// Opens (or creates) the iceoryx2 services named by `names`.
    pub fn ipc(names: &ServiceNames) -> Result<Self, LinkError> {
        Ok(Self {
            backend: RobotBackend::Ipc(Box::new(IpcRobot::open(names)?)),
            latest: None,
            pending: Vec::new(),
        })
    }

    /// Calls `visit` on every world state received since the last call, in
    /// place (no copy); returns how many there were.
    pub fn receive_world(&mut self, visit: impl FnMut(&WorldState)) -> Result<usize, LinkError> {
        match &self.backend {
            RobotBackend::Ipc(ipc) => ipc.receive_world(visit),
            RobotBackend::InProcess(local) => Ok(local.receive_world(visit)),
        }
    }

    /// Receives pending world states and returns the newest one seen so far.
    pub fn latest_world(&mut self) -> Result<Option<&WorldState>, LinkError> {
        let mut newest = self.latest.take();
        self.receive_world(|world| match newest.as_mut() {
            Some(slot) => **slot = *world,
            None => newest = Some(Box::new(*world)),
        })?;
        self.latest = newest;
        Ok(self.latest.as_deref())
    }

    /// Appends every event received since the last call to `out`.
    pub fn receive_events(&mut self, out: &mut Vec<SimEvent>) -> Result<(), LinkError> {
        out.append(&mut self.pending);
        match &self.backend {
            RobotBackend::Ipc(ipc) => ipc.receive_events(out),
            RobotBackend::InProcess(local) => {
                local.receive_events(out);
                Ok(())
            }
        }
    }

    /// Sends a command and wakes the simulator; returns how many simulators
    /// received it (0 when none is connected yet — see [`Self::hello`]).
    pub fn send_command(&self, command: RobotCommand) -> Result<usize, LinkError> {
        match &self.backend {
            RobotBackend::Ipc(ipc) => ipc.send_command(command),
            RobotBackend::InProcess(local) => local.send_command(command),
        }
    }

    /// Blocks until the simulator publishes (or `timeout` passes); returns whether it was woken.
    pub fn wait_world(&self, timeout: Duration) -> Result<bool, LinkError> {
        match &self.backend {
            RobotBackend::Ipc(ipc) => ipc.wait_world(timeout),
            RobotBackend::InProcess(local) => Ok(local.wait_world(timeout)),
        }
    }

    /// Handshake: sends [`crate::CommandKind::Hello`] for `robot` until the simulator
    /// answers with [`EventKind::Hello`], so that later commands are not lost
    /// to a connection that is not established yet. Waits on world wake-ups
    /// between attempts, never busy-spins.
    pub fn hello(&mut self, robot: &str, seq: u64, timeout: Duration) -> Result<(), LinkError> {
        let started = Instant::now();
        let mut events = Vec::new();
        while started.elapsed() < timeout {
            let command = RobotCommand::new(seq, robot, crate::CommandKind::Hello, "", 0.0, 0.0);
            self.send_command(command)?;
            self.wait_world(Duration::from_millis(20))?;
            self.receive_events(&mut events)?;
            let answered = events
                .iter()
                .any(|e| e.seq == seq && e.event_kind() == Some(EventKind::Hello));
            events.retain(|e| e.event_kind() != Some(EventKind::Hello));
            if answered {
                self.pending = events;
                return Ok(());
            }
        }
        self.pending = events;
        Err(LinkError::Timeout {
            what: "the simulator's hello",
            millis: timeout.as_millis(),
        })
    }
}
