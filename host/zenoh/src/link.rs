//! The simulation link over Zenoh: [`ZenohSim`] (the simulator's end) and
//! [`ZenohRobot`] (a robot host's), the transports behind
//! `SimLink::remote` / `RobotLink::remote`.
//!
//! World states go out on `adaptask/<m>/simulator/world` as express puts
//! that congestion may drop (each is superseded by the next step), and
//! robots keep only the newest one not yet taken (a ring of one): a slow
//! robot skips to the newest. A robot end also wakes when a bus message
//! reaches the robot (`adaptask/<m>/*/to/<robot>`), so a robot waiting for
//! the next world state handles a `Decide` or a sync at once. Events and
//! commands are reliable and held back rather than dropped (bounded FIFOs).
//! A command must come from the robot it commands (its key names the
//! sender); one that does not is dropped.

use std::collections::VecDeque;
use std::sync::{Arc, Condvar, Mutex, PoisonError};
use std::time::{Duration, Instant};

use adaptask_sim_ipc::bytes::{
    decode_command, decode_event, decode_world_into, encode_command, encode_event, encode_world,
};
use adaptask_sim_ipc::{
    LinkError, RobotCommand, RobotTransport, SimEvent, SimTransport, WorldState,
};
use zenoh::Wait as _;
use zenoh::handlers::{FifoChannel, FifoChannelHandler};
use zenoh::pubsub::{Publisher, Subscriber};
use zenoh::qos::{CongestionControl, Priority};
use zenoh::sample::Sample;

use crate::error::ZenohError;
use crate::keys;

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
    /// How many robots matched the world publisher at the last put (logged when it changes).
    world_matching: std::sync::atomic::AtomicUsize,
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
            world_matching: std::sync::atomic::AtomicUsize::new(0),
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
        let matching = Self::matching(&self.world)?;
        let before = self
            .world_matching
            .swap(matching, std::sync::atomic::Ordering::Relaxed);
        if (before > 0) != (matching > 0) {
            tracing::info!(
                "world states {}",
                if matching > 0 {
                    "reach the robots' subscriptions"
                } else {
                    "reach no robot's subscription"
                }
            );
        }
        Ok(matching)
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

/// What a robot end's callbacks hand over: the newest world state not yet
/// taken, and whether a bus message arrived since the last wait.
#[derive(Default)]
struct Arrivals {
    world: Option<Sample>,
    message: bool,
    /// World states replaced by a newer one before the robot took them.
    skipped: u64,
    /// `skipped` when last logged.
    logged: u64,
}

#[derive(Default)]
struct Mailbox {
    arrivals: Mutex<Arrivals>,
    changed: Condvar,
}

impl Mailbox {
    fn lock(&self) -> std::sync::MutexGuard<'_, Arrivals> {
        self.arrivals.lock().unwrap_or_else(PoisonError::into_inner)
    }
}

/// A robot host's end.
pub struct ZenohRobot {
    robot: String,
    mailbox: Arc<Mailbox>,
    _world: Subscriber<()>,
    _wake: Subscriber<()>,
    newest: Option<Box<WorldState>>,
    events: Subscriber<FifoChannelHandler<Sample>>,
    commands: Publisher<'static>,
    /// When the last world state was taken, and whether its absence since was reported.
    last_world: (Instant, bool),
}

/// A robot whose world states stop this long says so.
const WORLD_STALL: Duration = Duration::from_secs(2);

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
        let mailbox = Arc::new(Mailbox::default());
        let on_world = Arc::clone(&mailbox);
        let world = session
            .declare_subscriber(keys::world(mission))
            .callback(move |sample| {
                let mut arrivals = on_world.lock();
                if arrivals.world.replace(sample).is_some() {
                    arrivals.skipped += 1;
                }
                drop(arrivals);
                on_world.changed.notify_all();
            })
            .wait()
            .map_err(|e| ZenohError::declare("world subscriber", e))?;
        let on_message = Arc::clone(&mailbox);
        let wake = session
            .declare_subscriber(keys::inbox(mission, robot))
            .callback(move |_sample| {
                on_message.lock().message = true;
                on_message.changed.notify_all();
            })
            .wait()
            .map_err(|e| ZenohError::declare("bus wake-up subscriber", e))?;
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
            mailbox,
            _world: world,
            _wake: wake,
            newest: None,
            events,
            commands,
            last_world: (Instant::now(), false),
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
        let sample = {
            let mut arrivals = self.mailbox.lock();
            if arrivals.skipped >= arrivals.logged + 100 {
                tracing::debug!(robot = %self.robot, skipped = arrivals.skipped, "world states skipped (a slow robot takes the newest)");
                arrivals.logged = arrivals.skipped;
            }
            arrivals.world.take()
        };
        let Some(sample) = sample else {
            let (since, reported) = self.last_world;
            if !reported && self.newest.is_some() && since.elapsed() >= WORLD_STALL {
                tracing::warn!(
                    robot = %self.robot,
                    "no world state from the simulator for {:.1} s",
                    since.elapsed().as_secs_f64()
                );
                self.last_world.1 = true;
            }
            return Ok(0);
        };
        let (since, reported) = std::mem::replace(&mut self.last_world, (Instant::now(), false));
        if reported {
            tracing::info!(
                robot = %self.robot,
                "world states again after {:.1} s",
                since.elapsed().as_secs_f64()
            );
        }
        if !self.absorb(&sample) {
            return Ok(0);
        }
        if let Some(state) = self.newest.as_deref() {
            visit(state);
        }
        Ok(1)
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

    /// Blocks until a world state or a bus message for this robot arrives
    /// (or `timeout` passes); returns whether a world state is there.
    fn wait_world(&mut self, timeout: Duration) -> Result<bool, LinkError> {
        let deadline = Instant::now() + timeout;
        let mut arrivals = self.mailbox.lock();
        while arrivals.world.is_none() && !arrivals.message {
            let left = deadline.saturating_duration_since(Instant::now());
            if left.is_zero() {
                break;
            }
            arrivals = self
                .mailbox
                .changed
                .wait_timeout(arrivals, left)
                .unwrap_or_else(PoisonError::into_inner)
                .0;
        }
        arrivals.message = false;
        Ok(arrivals.world.is_some())
    }
}
