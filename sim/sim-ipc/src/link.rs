//! [`SimLink`] and [`RobotLink`]: one API over the iceoryx2 and in-process backends.

use std::time::{Duration, Instant};

use crate::error::LinkError;
use crate::in_process::{self, Connector, InProcessRobot, InProcessSim};
use crate::ipc::{IpcRobot, IpcSim};
use crate::payload::{CommandKind, EventKind, RobotCommand, SimEvent, WorldState};
use crate::remote::{RobotTransport, SimTransport};
use crate::services::ServiceNames;

enum SimBackend {
    Ipc(Box<IpcSim>),
    InProcess(InProcessSim),
    Remote {
        transport: Box<dyn SimTransport>,
        /// The state `publish_world` fills before it is handed over.
        scratch: std::sync::Mutex<Box<WorldState>>,
    },
}

enum RobotBackend {
    Ipc(Box<IpcRobot>),
    InProcess(InProcessRobot),
    Remote(Box<dyn RobotTransport>),
}

/// The simulator's end of a link: publishes world state and events, receives commands.
pub struct SimLink {
    backend: SimBackend,
}

/// A robot host's end: receives world state and events, sends commands.
///
/// Each end has its own "fresh world" flag and its own event queue: every
/// end connected to a simulator receives every world state and every event.
pub struct RobotLink {
    backend: RobotBackend,
    /// Events received during [`RobotLink::hello`] that belong to the caller.
    pending: Vec<SimEvent>,
}

/// Hands out robot ends of one in-process link ([`in_process_link`]); clone
/// it to connect robots from several places.
#[derive(Clone)]
pub struct InProcessConnector {
    inner: Connector,
}

impl std::fmt::Debug for InProcessConnector {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("InProcessConnector")
            .field("connected", &self.inner.connected())
            .finish()
    }
}

impl InProcessConnector {
    /// A new robot end: it receives the newest world state published so far
    /// (if any), then every later one, and every event published from now on.
    pub fn connect(&self) -> RobotLink {
        RobotLink {
            backend: RobotBackend::InProcess(self.inner.connect()),
            pending: Vec::new(),
        }
    }

    /// How many robot ends are connected (not dropped yet).
    pub fn connected(&self) -> usize {
        self.inner.connected()
    }
}

/// One simulator end in this process and a connector for any number of robot
/// ends (no shared memory): the embedded runtime's link, with the semantics
/// of the iceoryx2 services (see [`RobotLink`]).
pub fn in_process_link() -> (SimLink, InProcessConnector) {
    let (sim, connector) = in_process::link();
    (
        SimLink {
            backend: SimBackend::InProcess(sim),
        },
        InProcessConnector { inner: connector },
    )
}

/// A simulator end with one connected robot end, in process (no shared memory).
pub fn in_process_pair() -> (SimLink, RobotLink) {
    let (sim, connector) = in_process_link();
    let robot = connector.connect();
    (sim, robot)
}

impl SimLink {
    /// Opens (or creates) the iceoryx2 services named by `names`.
    pub fn ipc(names: &ServiceNames) -> Result<Self, LinkError> {
        Ok(Self {
            backend: SimBackend::Ipc(Box::new(IpcSim::open(names)?)),
        })
    }

    /// A link over a transport of another crate (Zenoh, between hosts).
    pub fn remote(transport: Box<dyn SimTransport>) -> Self {
        Self {
            backend: SimBackend::Remote {
                transport,
                scratch: std::sync::Mutex::new(Box::default()),
            },
        }
    }

    /// Loans a world-state sample, lets `fill` write it in place and sends it.
    /// `fill` starts from a default state (iceoryx2's loan; the in-process
    /// backend resets a recycled buffer). Returns how many robot ends received it.
    pub fn publish_world(&self, fill: impl FnOnce(&mut WorldState)) -> Result<usize, LinkError> {
        match &self.backend {
            SimBackend::Ipc(ipc) => ipc.publish_world(fill),
            SimBackend::InProcess(local) => Ok(local.publish_world(fill)),
            SimBackend::Remote { transport, scratch } => {
                let mut state = scratch
                    .lock()
                    .unwrap_or_else(std::sync::PoisonError::into_inner);
                state.reset();
                fill(&mut state);
                transport.publish_world(&state)
            }
        }
    }

    /// Sends an event to every robot end; returns how many received it.
    pub fn publish_event(&self, event: SimEvent) -> Result<usize, LinkError> {
        match &self.backend {
            SimBackend::Ipc(ipc) => ipc.publish_event(event),
            SimBackend::InProcess(local) => Ok(local.publish_event(event)),
            SimBackend::Remote { transport, .. } => transport.publish_event(&event),
        }
    }

    /// Wakes robot hosts waiting in [`RobotLink::wait_world`].
    pub fn wake(&self) -> Result<usize, LinkError> {
        match &self.backend {
            SimBackend::Ipc(ipc) => ipc.wake(),
            SimBackend::InProcess(local) => Ok(local.wake()),
            // A remote robot end wakes on the world state itself.
            SimBackend::Remote { .. } => Ok(0),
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
            SimBackend::Remote { transport, .. } => transport.receive_commands(out),
        }
    }

    /// Blocks until a robot host signals new commands or `timeout` passes;
    /// returns whether it was woken.
    pub fn wait_commands(&self, timeout: Duration) -> Result<bool, LinkError> {
        match &self.backend {
            SimBackend::Ipc(ipc) => ipc.wait_commands(timeout),
            SimBackend::InProcess(local) => Ok(local.wait_commands(timeout)),
            SimBackend::Remote { transport, .. } => transport.wait_commands(timeout),
        }
    }
}

impl RobotLink {
    /// Opens (or creates) the iceoryx2 services named by `names`.
    pub fn ipc(names: &ServiceNames) -> Result<Self, LinkError> {
        Ok(Self {
            backend: RobotBackend::Ipc(Box::new(IpcRobot::open(names)?)),
            pending: Vec::new(),
        })
    }

    /// A link over a transport of another crate (Zenoh, between hosts).
    pub fn remote(transport: Box<dyn RobotTransport>) -> Self {
        Self {
            backend: RobotBackend::Remote(transport),
            pending: Vec::new(),
        }
    }

    /// Calls `visit` on every world state received since the last call, in
    /// place (no copy); returns how many there were. iceoryx2 buffers at most
    /// the 2 newest; the in-process backend hands over only the newest. The
    /// newest one stays readable through [`Self::newest_world`].
    pub fn receive_world(&mut self, visit: impl FnMut(&WorldState)) -> Result<usize, LinkError> {
        match &mut self.backend {
            RobotBackend::Ipc(ipc) => ipc.receive_world(visit),
            RobotBackend::InProcess(local) => Ok(local.receive_world(visit)),
            RobotBackend::Remote(remote) => {
                let mut visit = visit;
                remote.receive_world(&mut visit)
            }
        }
    }

    /// Receives pending world states and returns the newest one seen so far.
    /// Nothing is copied: see [`Self::newest_world`].
    pub fn latest_world(&mut self) -> Result<Option<&WorldState>, LinkError> {
        self.receive_world(|_| {})?;
        Ok(self.newest_world())
    }

    /// The newest world state received so far (by [`Self::receive_world`] or
    /// [`Self::latest_world`]), read in place without receiving: over
    /// iceoryx2 it is the sample in shared memory, which the link keeps
    /// borrowed until a newer one arrives; in process it is the simulator's
    /// shared state. Neither copies, however often it is called.
    pub fn newest_world(&self) -> Option<&WorldState> {
        match &self.backend {
            RobotBackend::Ipc(ipc) => ipc.newest(),
            RobotBackend::InProcess(local) => local.newest(),
            RobotBackend::Remote(remote) => remote.newest(),
        }
    }

    /// Appends every event received since the last call to `out`.
    pub fn receive_events(&mut self, out: &mut Vec<SimEvent>) -> Result<(), LinkError> {
        out.append(&mut self.pending);
        match &mut self.backend {
            RobotBackend::Ipc(ipc) => ipc.receive_events(out),
            RobotBackend::InProcess(local) => {
                local.receive_events(out);
                Ok(())
            }
            RobotBackend::Remote(remote) => remote.receive_events(out),
        }
    }

    /// Sends a command and wakes the simulator; returns how many simulators
    /// received it (0 when none is connected yet — see [`Self::hello`]).
    pub fn send_command(&self, command: RobotCommand) -> Result<usize, LinkError> {
        match &self.backend {
            RobotBackend::Ipc(ipc) => ipc.send_command(command),
            RobotBackend::InProcess(local) => local.send_command(command),
            RobotBackend::Remote(remote) => remote.send_command(&command),
        }
    }

    /// Lock-step acknowledgement: tells the simulator that `robot` has
    /// processed the world state of `step` ([`CommandKind::StepDone`]; see
    /// `adaptask_sim::Server::wait_step_done`).
    pub fn step_done(&self, robot: &str, step: u64) -> Result<usize, LinkError> {
        self.send_command(RobotCommand::step_done(robot, step))
    }

    /// Blocks until the simulator publishes (or `timeout` passes); returns whether it was woken.
    pub fn wait_world(&mut self, timeout: Duration) -> Result<bool, LinkError> {
        match &mut self.backend {
            RobotBackend::Ipc(ipc) => ipc.wait_world(timeout),
            RobotBackend::InProcess(local) => Ok(local.wait_world(timeout)),
            RobotBackend::Remote(remote) => remote.wait_world(timeout),
        }
    }

    /// Handshake: sends [`CommandKind::Hello`] for `robot` until the simulator
    /// answers with [`EventKind::Hello`], so that later commands are not lost
    /// to a connection that is not established yet. Waits on world wake-ups
    /// between attempts, never busy-spins.
    pub fn hello(&mut self, robot: &str, seq: u64, timeout: Duration) -> Result<(), LinkError> {
        let started = Instant::now();
        let mut events = Vec::new();
        while started.elapsed() < timeout {
            let command = RobotCommand::new(seq, robot, CommandKind::Hello, "", 0.0, 0.0);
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
