//! The simulation link over Zenoh: [`ZenohSim`] (the simulator's end) and
//! [`ZenohRobot`] (a robot host's), the transports behind
//! `SimLink::remote` / `RobotLink::remote`.
//!
//! World states go out on `adaptask/<m>/simulator/world` as express puts
//! that congestion may drop (each is superseded by the next step), and
//! robots receive them through a ring of [`WORLD_RING`]: a slow robot skips
//! to the newest. Events and commands are reliable and held back rather
//! than dropped (bounded FIFOs). A command must come from the robot it
//! commands (its key names the sender); one that does not is dropped.

use std::collections::VecDeque;
use std::sync::Mutex;
use std::time::{Duration, Instant};

use adaptask_sim_ipc::bytes::{
    decode_command, decode_event, decode_world_into, encode_command, encode_event, encode_world,
};
use adaptask_sim_ipc::{
    LinkError, RobotCommand, RobotTransport, SimEvent, SimTransport, WorldState,
};
use zenoh::Wait as _;
use zenoh::handlers::{FifoChannel, FifoChannelHandler, RingChannel, RingChannelHandler};
use zenoh::pubsub::{Publisher, Subscriber};
use zenoh::qos::{CongestionControl, Priority};
use zenoh::sample::Sample;

use crate::error::ZenohError;
use crate::keys;

/// World states a robot end holds before older ones are dropped.
pub const WORLD_RING: usize = 2;
/// Commands or events held before the sender is held back.
pub const QUEUE: usize = 1024;

fn link_error(what: &'static str, e: impl std::fmt::Display) -> LinkError {
    LinkError::Transport {
        what,
        reason: format!("zenoh: {e}"),
    }
}

/// The simulator's end.
pub struct ZenohSim {
    world: Publisher<'static>,
    events: Publisher<'static>,
    commands: Subscriber<FifoChannelHandler<Sample>>,
    /// Commands taken while waiting, handed out by the next receive.
    held: Mutex<VecDeque<RobotCommand>>,
    buffer: Mutex<Vec<u8>>,
}

impl ZenohSim {
    /// Declares the simulator's publishers and its command subscriber.
    pub fn open(session: &zenoh::Session, mission: &str) -> Result<Self, ZenohError> {
        let world = session
            .declare_publisher(keys::world(mission))
            .congestion_control(CongestionControl::Drop)
            .priority(Priority::DataHigh)
            .express(true)
            .wait()
            .map_err(|e| ZenohError::declare("world publisher", e))?;
        let events = session
            .declare_publisher(keys::events(mission))
            .congestion_control(CongestionControl::Block)
            .wait()
            .map_err(|e| ZenohError::declare("event publisher", e))?;
        let commands = session
            .declare_subscriber(keys::all_commands(mission))
            .with(FifoChannel::new(QUEUE))
            .wait()
            .map_err(|e| ZenohError::declare("command subscriber", e))?;
        Ok(Self {
            world,
            events,
            commands,
            held: Mutex::new(VecDeque::new()),
            buffer: Mutex::new(Vec::with_capacity(16 << 10)),
        })
    }

    fn take(&self, sample: &Sample) -> Option<RobotCommand> {
        let key = sample.key_expr().as_str();
        let command = match decode_command(&sample.payload().to_bytes()) {
            Ok(command) => command,
            Err(e) => {
                tracing::warn!(key, "a command that does not decode: {e}");
                return None;
            }
        };
        if keys::commander(key) != Some(command.robot.as_str()) {
            tracing::warn!(
                key,
                robot = %command.robot,
                "a command for another robot than its sender: dropped"
            );
            return None;
        }
        Some(command)
    }

    fn matching(publisher: &Publisher<'static>) -> Result<usize, LinkError> {
        publisher
            .matching_status()
            .wait()
            .map(|m| usize::from(m.matching()))
            .map_err(|e| link_error("matching status", e))
    }
}

impl SimTransport for ZenohSim {
    fn publish_world(&self, state: &WorldState) -> Result<usize, LinkError> {
        let mut buffer = self
            .buffer
            .lock()
            .unwrap_or_else(std::sync::PoisonError::into_inner);
        buffer.clear();
        encode_world(state, &mut buffer);
        self.world
            .put(buffer.clone())
            .wait()
            .map_err(|e| link_error("put world state", e))?;
        Self::matching(&self.world)
    }

    fn publish_event(&self, event: &SimEvent) -> Result<usize, LinkError> {
        self.events
            .put(encode_event(event))
            .wait()
            .map_err(|e| link_error("put event", e))?;
        Self::matching(&self.events)
    }

    fn receive_commands(&self, out: &mut Vec<RobotCommand>) -> Result<(), LinkError> {
        out.extend(
            self.held
                .lock()
                .unwrap_or_else(std::sync::PoisonError::into_inner)
                .drain(..),
        );
        while let Some(sample) = self
            .commands
            .try_recv()
            .map_err(|e| link_error("receive command", e))?
        {
            out.extend(self.take(&sample));
        }
        Ok(())
    }

    fn wait_commands(&self, timeout: Duration) -> Result<bool, LinkError> {
        let sample = self
            .commands
            .recv_timeout(timeout)
            .map_err(|e| link_error("wait for commands", e))?;
        let Some(sample) = sample else {
            return Ok(false);
        };
        if let Some(command) = self.take(&sample) {
            self.held
                .lock()
                .unwrap_or_else(std::sync::PoisonError::into_inner)
                .push_back(command);
        }
        Ok(true)
    }
}

/// A robot host's end.
pub struct ZenohRobot {
    robot: String,
    world: Subscriber<RingChannelHandler<Sample>>,
    /// A world sample taken by `wait_world`, handed out by the next receive.
    pending: Option<Sample>,
    newest: Option<Box<WorldState>>,
    events: Subscriber<FifoChannelHandler<Sample>>,
    commands: Publisher<'static>,
}

impl ZenohRobot {
    /// Declares robot `robot`'s subscribers and command publisher, then waits
    /// up to `timeout` until the simulator subscribes to its commands (so
    /// that none is lost to a simulator that is not there yet).
    pub fn open(
        session: &zenoh::Session,
        mission: &str,
        robot: &str,
        timeout: Duration,
    ) -> Result<Self, ZenohError> {
        let world = session
            .declare_subscriber(keys::world(mission))
            .with(RingChannel::new(WORLD_RING))
            .wait()
            .map_err(|e| ZenohError::declare("world subscriber", e))?;
        let events = session
            .declare_subscriber(keys::events(mission))
            .with(FifoChannel::new(QUEUE))
            .wait()
            .map_err(|e| ZenohError::declare("event subscriber", e))?;
        let commands = session
            .declare_publisher(keys::commands(mission, robot))
            .congestion_control(CongestionControl::Block)
            .wait()
            .map_err(|e| ZenohError::declare("command publisher", e))?;
        let deadline = Instant::now() + timeout;
        loop {
            let matching = commands
                .matching_status()
                .wait()
                .map_err(|e| ZenohError::declare("command matching status", e))?
                .matching();
            if matching {
                break;
            }
            if Instant::now() >= deadline {
                return Err(ZenohError::Open(format!(
                    "no simulator of mission `{mission}` within {} s",
                    timeout.as_secs()
                )));
            }
            std::thread::sleep(Duration::from_millis(20));
        }
        Ok(Self {
            robot: robot.to_string(),
            world,
            pending: None,
            newest: None,
            events,
            commands,
        })
    }

    fn absorb(&mut self, sample: &Sample) -> bool {
        let state = self.newest.get_or_insert_with(Box::default);
        match decode_world_into(&sample.payload().to_bytes(), state) {
            Ok(()) => true,
            Err(e) => {
                tracing::warn!(robot = %self.robot, "a world state that does not decode: {e}");
                self.newest = None;
                false
            }
        }
    }
}

impl RobotTransport for ZenohRobot {
    fn receive_world(&mut self, visit: &mut dyn FnMut(&WorldState)) -> Result<usize, LinkError> {
        let mut count = 0;
        let mut next = self.pending.take();
        loop {
            let sample = match next.take() {
                Some(sample) => sample,
                None => match self
                    .world
                    .try_recv()
                    .map_err(|e| link_error("receive world state", e))?
                {
                    Some(sample) => sample,
                    None => break,
                },
            };
            if self.absorb(&sample) {
                if let Some(state) = self.newest.as_deref() {
                    visit(state);
                }
                count += 1;
            }
        }
        Ok(count)
    }

    fn newest(&self) -> Option<&WorldState> {
        self.newest.as_deref()
    }

    fn receive_events(&mut self, out: &mut Vec<SimEvent>) -> Result<(), LinkError> {
        while let Some(sample) = self
            .events
            .try_recv()
            .map_err(|e| link_error("receive event", e))?
        {
            match decode_event(&sample.payload().to_bytes()) {
                Ok(event) => out.push(event),
                Err(e) => tracing::warn!(robot = %self.robot, "an event that does not decode: {e}"),
            }
        }
        Ok(())
    }

    fn send_command(&self, command: &RobotCommand) -> Result<usize, LinkError> {
        self.commands
            .put(encode_command(command))
            .wait()
            .map_err(|e| link_error("put command", e))?;
        Ok(1)
    }

    fn wait_world(&mut self, timeout: Duration) -> Result<bool, LinkError> {
        if self.pending.is_some() {
            return Ok(true);
        }
        self.pending = self
            .world
            .recv_timeout(timeout)
            .map_err(|e| link_error("wait for world state", e))?;
        Ok(self.pending.is_some())
    }
}
