//! `adaptask bench bus`: our Zenoh backends against raw Zenoh, between two
//! processes on loopback: this one holds the router (as the coordinator
//! does) and the peer is this binary (`adaptask bench bus --peer <kind>
//! …`), a client of it. Every figure is a ping-pong with both ends blocking
//! on their receive (with a timeout, never spinning).
//!
//! Figures (medians over every round trip measured):
//!
//! - `zenoh_raw_round_trip_64b_us` — raw Zenoh: a put of 64 bytes from the
//!   router's session, echoed by the peer's client session (publishers with
//!   the bus's QoS: reliable, blocking congestion control);
//! - `bus_zenoh_round_trip_64b_us` — the same through [`ZenohBus`]
//!   endpoints (coordinator on the router, robot on the client): a
//!   `Decide` out and the robot's `Deciding` back, each encoded in exactly
//!   64 bytes, with everything the bus does (codec, sender check, matching);
//!   its baseline is the raw figure;
//! - `bus_vs_raw_zenoh_ratio` — `bus / raw`;
//! - `world_state_zenoh_p50_us` — one world state (every slot of a
//!   [`WorldState`] filled: 128 robots, 16 people, 32 objects, hospital-long
//!   names) one way, half the round trip, through [`ZenohSim`] /
//!   [`ZenohRobot`] behind `SimLink::remote` / `RobotLink::remote` (encoded,
//!   published, decoded on each side), the peer publishing the state it
//!   received back on a second mission. Both ends are clients of the router,
//!   as the simulator and the robots are, so each way takes two hops. Its
//!   baseline is raw Zenoh carrying the same byte count the same way with
//!   the link's QoS (express, droppable, high priority);
//! - `world_state_zenoh_bytes` — that byte count, `encode_world`'s size of
//!   the state (14,287 bytes).
//!
//! Raw and ours alternate over [`ROUNDS`] rounds, each with a fresh peer,
//! so that a machine busy with something else weighs on both alike.

use std::io::Read as _;
use std::process::{Child, Command, Stdio};
use std::time::{Duration, Instant};

use adaptask_protocol::{
    Address, Bus as _, CoordinatorToRobot, Endpoint, Message, RobotToCoordinator,
};
use adaptask_sim_ipc::bytes::encode_world;
use adaptask_sim_ipc::{
    HumanKind, HumanPosture, HumanState, HumanStatus, MAX_HUMANS, MAX_OBJECTS, MAX_ROBOTS, Name,
    NavStatus, ObjectState, RobotLink, RobotState, SimLink, WorldState,
};
use adaptask_zenoh::{Session, SessionConfig, ZenohBus, ZenohRobot, ZenohSim};
use anyhow::{Context, anyhow, bail};
use zenoh::Wait as _;
use zenoh::handlers::FifoChannelHandler;
use zenoh::pubsub::{Publisher, Subscriber};
use zenoh::qos::{CongestionControl, Priority};
use zenoh::sample::Sample;

use super::Common;
use super::report::Figure;

/// Raw and ours alternate this many times, a fresh peer each time.
pub const ROUNDS: usize = 3;
/// A peer that hears nothing for this long exits; a handshake unanswered this long fails.
const WATCHDOG: Duration = Duration::from_secs(30);
/// A ping unanswered this long counts as lost (the next one is sent).
const LOST_AFTER: Duration = Duration::from_secs(1);
/// How often a handshake ping is repeated until the peer answers.
const HANDSHAKE_EVERY: Duration = Duration::from_millis(50);
/// The size of every 64-byte figure's message, each way.
const MESSAGE_BYTES: usize = 64;
/// The robot the bus peer plays.
const PEER_ROBOT: &str = "r1";
/// The task names the bus messages carry: this prefix, then the ping's
/// number, zero-padded to the length that makes the message 64 bytes.
const TASK_PREFIX: &str = "deliver_meal_";
/// Task lengths that make `Decide` and `Deciding { robot: "r1" }` 64 bytes.
const DECIDE_TASK: usize = 57;
const DECIDING_TASK: usize = 54;

/// Arguments of `adaptask bench bus`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// Options shared by every suite.
    #[command(flatten)]
    pub common: Common,
    /// Round trips measured per figure, split over the rounds (a tenth more warm up first).
    #[arg(long, default_value_t = 3000)]
    pub samples: usize,
    /// Internal: run as the peer (`raw-message`, `bus`, `raw-world`, `link`) of another bench process.
    #[arg(long, hide = true)]
    pub peer: Option<String>,
    /// Internal: the router's endpoint.
    #[arg(long, hide = true)]
    pub endpoint: Option<String>,
    /// Internal: the mission (key prefix) the peer answers on.
    #[arg(long, hide = true)]
    pub key: Option<String>,
}

/// What a peer echoes, and how.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Kind {
    /// Raw Zenoh with the bus's QoS.
    RawMessage,
    /// [`ZenohBus`] endpoints.
    Bus,
    /// Raw Zenoh with the world link's QoS.
    RawWorld,
    /// [`ZenohSim`] / [`ZenohRobot`].
    Link,
}

impl Kind {
    const ALL: [Kind; 4] = [Kind::RawMessage, Kind::Bus, Kind::RawWorld, Kind::Link];

    fn as_str(self) -> &'static str {
        match self {
            Kind::RawMessage => "raw-message",
            Kind::Bus => "bus",
            Kind::RawWorld => "raw-world",
            Kind::Link => "link",
        }
    }

    fn parse(text: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|k| k.as_str() == text)
    }
}

/// Median of the samples (sorted in place).
fn median(samples: &mut [f64]) -> f64 {
    samples.sort_by(f64::total_cmp);
    samples.get(samples.len() / 2).copied().unwrap_or(f64::NAN)
}

fn zenoh_error(what: &str) -> impl FnOnce(zenoh::Error) -> anyhow::Error + '_ {
    move |e| anyhow!("zenoh {what}: {e}")
}

/// `TASK_PREFIX` and `seq`, zero-padded to `len` bytes.
fn task(seq: u64, len: usize) -> String {
    let width = len.saturating_sub(TASK_PREFIX.len());
    format!("{TASK_PREFIX}{seq:0width$}")
}

/// The number in a task name made by [`task`].
fn seq_of(task: &str) -> Option<u64> {
    task.strip_prefix(TASK_PREFIX)?.parse().ok()
}

/// The coordinator's ping: `Decide`, 64 bytes encoded.
fn ping_message(seq: u64) -> Message {
    Message::CoordinatorToRobot(CoordinatorToRobot::Decide {
        task: task(seq, DECIDE_TASK),
    })
}

/// The robot's answer: `Deciding`, 64 bytes encoded.
fn pong_message(seq: u64) -> Message {
    Message::RobotToCoordinator(RobotToCoordinator::Deciding {
        robot: PEER_ROBOT.into(),
        task: task(seq, DECIDING_TASK),
    })
}

fn name(text: &str) -> anyhow::Result<Name> {
    Name::new(text).with_context(|| format!("`{text}` is too long for a name"))
}

/// A world state with every slot filled by valid entries.
fn full_world() -> anyhow::Result<Box<WorldState>> {
    let mut state = Box::<WorldState>::default();
    state.step = 1;
    state.dt = adaptask_sim::DEFAULT_DT;
    let robot_id = |i: usize| format!("hospital_ward_b_turtlebot_{i:03}");
    for (i, robot) in state.robots.iter_mut().enumerate() {
        let at = i as f64 * 0.25;
        *robot = RobotState {
            id: name(&robot_id(i))?,
            x: at,
            y: -at,
            theta: 0.5,
            v: 0.22,
            w: 0.1,
            goal_x: at + 3.0,
            goal_y: 2.0,
            nav: NavStatus::Moving.code(),
            ..RobotState::default()
        };
    }
    for (i, human) in state.humans.iter_mut().enumerate() {
        *human = HumanState {
            id: name(&format!("inpatient_room_{i:02}"))?,
            x: i as f64,
            y: 3.4,
            kind: HumanKind::Inpatient.code(),
            status: HumanStatus::Bedridden.code(),
            posture: HumanPosture::InBed.code(),
            ..HumanState::default()
        };
    }
    for (i, object) in state.objects.iter_mut().enumerate() {
        *object = ObjectState {
            name: name(&format!("meal_tray_ward_b_{i:02}"))?,
            holder: name(&robot_id(i))?,
            state: name("on_bed_table")?,
            x: i as f64 * 0.5,
            y: 1.0,
            ..ObjectState::default()
        };
    }
    state.robot_count = MAX_ROBOTS as u32;
    state.human_count = MAX_HUMANS as u32;
    state.object_count = MAX_OBJECTS as u32;
    Ok(state)
}

fn encoded_size(state: &WorldState) -> usize {
    let mut bytes = Vec::new();
    encode_world(state, &mut bytes);
    bytes.len()
}

/// The number in a raw payload's first 8 bytes.
fn raw_seq(bytes: &[u8]) -> Option<u64> {
    Some(u64::from_le_bytes(bytes.get(..8)?.try_into().ok()?))
}

fn raw_key(key: &str, way: &str) -> String {
    format!("adaptask-bench/{key}/{way}")
}

/// The second mission, on which the link peer publishes back.
fn pong_mission(key: &str) -> String {
    format!("{key}-pong")
}

/// A raw publisher with the QoS of the path it is the baseline of.
fn raw_publisher(session: &Session, key: String, kind: Kind) -> anyhow::Result<Publisher<'static>> {
    let builder = session.declare_publisher(key);
    let builder = match kind {
        Kind::RawWorld => builder
            .congestion_control(CongestionControl::Drop)
            .priority(Priority::DataHigh)
            .express(true),
        _ => builder.congestion_control(CongestionControl::Block),
    };
    builder.wait().map_err(zenoh_error("publisher"))
}

fn raw_subscriber(
    session: &Session,
    key: String,
) -> anyhow::Result<Subscriber<FifoChannelHandler<Sample>>> {
    session
        .declare_subscriber(key)
        .wait()
        .map_err(zenoh_error("subscriber"))
}

/// Runs as the peer `kind`: a client of `endpoint` echoing every ping on
/// `key`, until its standard input closes (or nothing comes for [`WATCHDOG`]).
fn peer(kind: &str, endpoint: &str, key: &str) -> anyhow::Result<()> {
    let kind = Kind::parse(kind).with_context(|| format!("unknown peer kind `{kind}`"))?;
    std::thread::spawn(|| {
        let _ = std::io::stdin().lock().read_to_end(&mut Vec::new());
        std::process::exit(0);
    });
    let session = SessionConfig::client(vec![endpoint.to_string()]).open()?;
    match kind {
        Kind::RawMessage | Kind::RawWorld => {
            let pings = raw_subscriber(&session, raw_key(key, "ping"))?;
            let pongs = raw_publisher(&session, raw_key(key, "pong"), kind)?;
            loop {
                let sample = pings
                    .recv_timeout(WATCHDOG)
                    .map_err(zenoh_error("receive"))?
                    .with_context(|| format!("no ping for {WATCHDOG:?}"))?;
                pongs
                    .put(sample.payload().clone())
                    .wait()
                    .map_err(zenoh_error("put"))?;
            }
        }
        Kind::Bus => {
            let mut robot = ZenohBus::new(session, key).open(&Address::robot(PEER_ROBOT))?;
            loop {
                let message = robot
                    .receive_timeout(WATCHDOG)?
                    .with_context(|| format!("no ping for {WATCHDOG:?}"))?;
                if let Message::CoordinatorToRobot(CoordinatorToRobot::Decide { task }) = message
                    && let Some(seq) = seq_of(&task)
                {
                    robot.send(&Address::Coordinator, &pong_message(seq))?;
                }
            }
        }
        Kind::Link => {
            let pong = SimLink::remote(Box::new(ZenohSim::open(&session, &pong_mission(key))?));
            let transport = ZenohRobot::open(&session, key, PEER_ROBOT, WATCHDOG)?;
            let mut ping = RobotLink::remote(Box::new(transport));
            loop {
                if !ping.wait_world(WATCHDOG)? {
                    bail!("no world state for {WATCHDOG:?}");
                }
                if ping.receive_world(|_| {})? == 0 {
                    continue;
                }
                if let Some(state) = ping.newest_world() {
                    pong.publish_world(|out| out.copy_from(state))?;
                }
            }
        }
    }
}

/// A peer process; closing its standard input stops it.
struct Peer(Child);

impl Peer {
    fn spawn(kind: Kind, endpoint: &str, key: &str) -> anyhow::Result<Self> {
        let exe = std::env::current_exe().context("locate the adaptask binary")?;
        let child = Command::new(exe)
            .args(["bench", "bus", "--peer", kind.as_str()])
            .args(["--endpoint", endpoint, "--key", key])
            .stdin(Stdio::piped())
            .stdout(Stdio::null())
            .stderr(Stdio::inherit())
            .spawn()
            .with_context(|| format!("spawn the {} peer", kind.as_str()))?;
        Ok(Self(child))
    }

    /// Fails if the peer has exited.
    fn check(&mut self) -> anyhow::Result<()> {
        match self.0.try_wait()? {
            Some(status) => bail!("the bench peer exited ({status})"),
            None => Ok(()),
        }
    }

    /// Closes its standard input and waits for it to exit (killing it after 5 s).
    fn stop(mut self) {
        drop(self.0.stdin.take());
        let deadline = Instant::now() + Duration::from_secs(5);
        while Instant::now() < deadline {
            if !matches!(self.0.try_wait(), Ok(None)) {
                return;
            }
            std::thread::sleep(Duration::from_millis(10));
        }
    }
}

impl Drop for Peer {
    fn drop(&mut self) {
        if matches!(self.0.try_wait(), Ok(None)) {
            let _ = self.0.kill();
            let _ = self.0.wait();
        }
    }
}

/// One end of a ping-pong.
trait Pinger {
    /// Sends ping `seq`.
    fn send(&mut self, seq: u64) -> anyhow::Result<()>;
    /// Blocks up to `timeout` for the next pong; its number, `None` if none came.
    fn receive(&mut self, timeout: Duration) -> anyhow::Result<Option<u64>>;
}

/// Raw Zenoh: a publisher and a subscriber.
struct RawPinger {
    pings: Publisher<'static>,
    pongs: Subscriber<FifoChannelHandler<Sample>>,
    payload: Vec<u8>,
}

impl Pinger for RawPinger {
    fn send(&mut self, seq: u64) -> anyhow::Result<()> {
        self.payload[..8].copy_from_slice(&seq.to_le_bytes());
        self.pings
            .put(self.payload.clone())
            .wait()
            .map_err(zenoh_error("put"))
    }

    fn receive(&mut self, timeout: Duration) -> anyhow::Result<Option<u64>> {
        let sample = self
            .pongs
            .recv_timeout(timeout)
            .map_err(zenoh_error("receive"))?;
        Ok(sample.and_then(|s| raw_seq(&s.payload().to_bytes())))
    }
}

/// The coordinator's bus endpoint.
struct BusPinger {
    endpoint: Box<dyn Endpoint>,
    robot: Address,
}

impl Pinger for BusPinger {
    fn send(&mut self, seq: u64) -> anyhow::Result<()> {
        match self.endpoint.send(&self.robot, &ping_message(seq)) {
            // The peer's endpoint is not known yet: the handshake sends again.
            Err(adaptask_protocol::BusError::NoReceiver(_)) => Ok(()),
            other => Ok(other?),
        }
    }

    fn receive(&mut self, timeout: Duration) -> anyhow::Result<Option<u64>> {
        let message = self.endpoint.receive_timeout(timeout)?;
        Ok(match message {
            Some(Message::RobotToCoordinator(RobotToCoordinator::Deciding { task, .. })) => {
                Some(seq_of(&task).unwrap_or(u64::MAX))
            }
            Some(_) => Some(u64::MAX),
            None => None,
        })
    }
}

/// The simulator's end towards the peer, and a robot's end from it.
struct LinkPinger<'a> {
    ping: SimLink,
    pong: RobotLink,
    state: &'a WorldState,
}

impl Pinger for LinkPinger<'_> {
    fn send(&mut self, seq: u64) -> anyhow::Result<()> {
        self.ping.publish_world(|w| {
            w.copy_from(self.state);
            w.step = seq;
        })?;
        Ok(())
    }

    fn receive(&mut self, timeout: Duration) -> anyhow::Result<Option<u64>> {
        if !self.pong.wait_world(timeout)? || self.pong.receive_world(|_| {})? == 0 {
            return Ok(None);
        }
        Ok(self.pong.newest_world().map(|w| w.step))
    }
}

/// Waits for pong `seq`, skipping older ones; whether it came within `timeout`.
fn await_pong(pinger: &mut dyn Pinger, seq: u64, timeout: Duration) -> anyhow::Result<bool> {
    let deadline = Instant::now() + timeout;
    loop {
        let left = deadline.saturating_duration_since(Instant::now());
        if left.is_zero() {
            return Ok(false);
        }
        match pinger.receive(left)? {
            Some(got) if got == seq => return Ok(true),
            Some(_) => {}
            None => return Ok(false),
        }
    }
}

/// Round trips in µs: a handshake (ping 0 repeated until it comes back),
/// `samples / 10` warm-up round trips, then `samples` measured ones.
/// A ping lost on the way is not measured; the count is logged.
fn round_trips(
    pinger: &mut dyn Pinger,
    peer: &mut Peer,
    samples: usize,
    what: &str,
) -> anyhow::Result<Vec<f64>> {
    let started = Instant::now();
    loop {
        peer.check()?;
        pinger.send(0)?;
        if await_pong(pinger, 0, HANDSHAKE_EVERY)? {
            break;
        }
        if started.elapsed() > WATCHDOG {
            bail!("the {what} peer did not answer within {WATCHDOG:?}");
        }
    }
    let warmup = samples / 10;
    let mut micros = Vec::with_capacity(samples);
    let mut lost = 0;
    for seq in 1..=(samples + warmup) as u64 {
        let t0 = Instant::now();
        pinger.send(seq)?;
        if !await_pong(pinger, seq, LOST_AFTER)? {
            lost += 1;
            peer.check()?;
            if lost > samples / 10 + 10 {
                bail!("{what}: {lost} pings lost");
            }
            continue;
        }
        if seq as usize > warmup {
            micros.push(t0.elapsed().as_secs_f64() * 1e6);
        }
    }
    if lost > 0 {
        tracing::warn!("{what}: {lost} of {} pings lost", samples + warmup);
    }
    Ok(micros)
}

/// This process's sessions: the router the peers connect to, and a client
/// of it (the world's sending end).
struct Sessions {
    endpoint: String,
    router: Session,
    client: Session,
    next_key: usize,
}

impl Sessions {
    fn open() -> anyhow::Result<Self> {
        let port = adaptask_zenoh::config::free_loopback_port()?;
        let endpoint = format!("tcp/127.0.0.1:{port}");
        let router = SessionConfig::router(vec![endpoint.clone()]).open()?;
        let client = SessionConfig::client(vec![endpoint.clone()]).open()?;
        Ok(Self {
            endpoint,
            router,
            client,
            next_key: 0,
        })
    }

    /// A key (mission) of its own for each measurement.
    fn key(&mut self) -> String {
        self.next_key += 1;
        format!("bench-bus-{}-{}", std::process::id(), self.next_key)
    }

    /// Round trips of `kind` with a fresh peer; `world` is the link's payload.
    fn measure(
        &mut self,
        kind: Kind,
        samples: usize,
        world: &WorldState,
    ) -> anyhow::Result<Vec<f64>> {
        let key = self.key();
        let what = kind.as_str();
        match kind {
            Kind::RawMessage | Kind::RawWorld => {
                let (session, payload) = match kind {
                    Kind::RawMessage => (&self.router, vec![0; MESSAGE_BYTES]),
                    _ => {
                        let mut bytes = Vec::new();
                        encode_world(world, &mut bytes);
                        (&self.client, bytes)
                    }
                };
                let mut pinger = RawPinger {
                    pings: raw_publisher(session, raw_key(&key, "ping"), kind)?,
                    pongs: raw_subscriber(session, raw_key(&key, "pong"))?,
                    payload,
                };
                let mut peer = Peer::spawn(kind, &self.endpoint, &key)?;
                let result = round_trips(&mut pinger, &mut peer, samples, what);
                peer.stop();
                result
            }
            Kind::Bus => {
                let endpoint =
                    ZenohBus::new(self.router.clone(), &key).open(&Address::Coordinator)?;
                let mut pinger = BusPinger {
                    endpoint,
                    robot: Address::robot(PEER_ROBOT),
                };
                let mut peer = Peer::spawn(kind, &self.endpoint, &key)?;
                let result = round_trips(&mut pinger, &mut peer, samples, what);
                peer.stop();
                result
            }
            Kind::Link => {
                let ping = SimLink::remote(Box::new(ZenohSim::open(&self.client, &key)?));
                let mut peer = Peer::spawn(kind, &self.endpoint, &key)?;
                let result = (|| {
                    let transport =
                        ZenohRobot::open(&self.client, &pong_mission(&key), "bench", WATCHDOG)?;
                    let mut pinger = LinkPinger {
                        ping,
                        pong: RobotLink::remote(Box::new(transport)),
                        state: world,
                    };
                    round_trips(&mut pinger, &mut peer, samples, what)
                })();
                peer.stop();
                result
            }
        }
    }
}

/// Measures the suite and returns its figures.
pub fn run(args: Args) -> anyhow::Result<Vec<Figure>> {
    if let Some(kind) = &args.peer {
        let endpoint = args
            .endpoint
            .as_deref()
            .context("--peer needs --endpoint")?;
        let key = args.key.as_deref().context("--peer needs --key")?;
        peer(kind, endpoint, key)?;
        return Ok(Vec::new());
    }
    let per_round = args.samples.max(ROUNDS) / ROUNDS;
    let world = full_world()?;
    let mut sessions = Sessions::open()?;
    let mut measured: [Vec<f64>; 4] = Default::default();
    for _ in 0..ROUNDS {
        for (kind, into) in Kind::ALL.into_iter().zip(measured.iter_mut()) {
            into.extend(sessions.measure(kind, per_round, &world)?);
        }
    }
    let [raw_message, bus, raw_world, link] = measured.map(|mut m| median(&mut m));
    Ok(vec![
        Figure::new("zenoh_raw_round_trip_64b_us", raw_message, "us"),
        Figure::with_baseline("bus_zenoh_round_trip_64b_us", bus, "us", raw_message),
        Figure::new("bus_vs_raw_zenoh_ratio", bus / raw_message, "x"),
        Figure::with_baseline(
            "world_state_zenoh_p50_us",
            link / 2.0,
            "us",
            raw_world / 2.0,
        ),
        Figure::new(
            "world_state_zenoh_bytes",
            encoded_size(&world) as f64,
            "bytes",
        ),
    ])
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_bus_messages_are_64_bytes_and_carry_their_number() {
        for seq in [0, 1, 123_456, u64::MAX - 1] {
            for message in [ping_message(seq), pong_message(seq)] {
                assert_eq!(adaptask_protocol::encode(&message).len(), MESSAGE_BYTES);
            }
            assert_eq!(seq_of(&task(seq, DECIDE_TASK)), Some(seq));
            assert_eq!(seq_of(&task(seq, DECIDING_TASK)), Some(seq));
        }
    }

    #[test]
    fn the_world_state_is_full_valid_and_about_14_kb() {
        let state = full_world().expect("a full world");
        let mut bytes = Vec::new();
        encode_world(&state, &mut bytes);
        assert_eq!(bytes.len(), 14_287, "the module documentation says so");
        let mut back = Box::<WorldState>::default();
        adaptask_sim_ipc::bytes::decode_world_into(&bytes, &mut back).expect("decodes");
        assert_eq!(back.robots().len(), MAX_ROBOTS);
        assert_eq!(back.humans().len(), MAX_HUMANS);
        assert_eq!(back.objects().len(), MAX_OBJECTS);
        assert!(
            back.robots()
                .iter()
                .all(|r| r.nav_status() == NavStatus::Moving)
        );
    }

    #[test]
    fn raw_payloads_carry_their_number() {
        let mut payload = vec![0; MESSAGE_BYTES];
        payload[..8].copy_from_slice(&42u64.to_le_bytes());
        assert_eq!(raw_seq(&payload), Some(42));
        assert_eq!(raw_seq(&[1, 2]), None);
    }
}
