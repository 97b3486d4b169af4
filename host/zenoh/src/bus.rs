//! [`ZenohBus`]: the [`Bus`] over Zenoh. An endpoint of address `a` holds
//! `a`'s liveliness token, subscribes to `adaptask/<m>/*/to/<a>` (a bounded
//! FIFO: a full one holds the sender back, nothing is dropped) and puts on
//! `adaptask/<m>/<a>/to/<b>` (reliable, blocking congestion control, one
//! publisher per destination, so order per sender and receiver holds).
//!
//! Every message is checked against the sender its key names: a robot's
//! message must name that robot, a coordinator's must come from
//! `coordinator`. One that does not is dropped with a warning. With access
//! control pinning each certificate to its own keys, a participant cannot
//! speak for another.
//!
//! Knowledge of other participants travels over the network, so it is not
//! instant: a send to an address whose subscriber this session has not
//! learned of yet waits up to the *grace* ([`ZenohBus::with_grace`]) before
//! it reports [`BusError::NoReceiver`], and an address whose token is still
//! known is given the grace to go before [`BusError::AddressInUse`].

use std::collections::BTreeMap;
use std::time::{Duration, Instant};

use adaptask_protocol::codec::{self, MAX_MESSAGE_BYTES};
use adaptask_protocol::{Address, Bus, BusError, Endpoint, Message};
use zenoh::Wait as _;
use zenoh::handlers::{FifoChannel, FifoChannelHandler};
use zenoh::liveliness::LivelinessToken;
use zenoh::matching::MatchingStatus;
use zenoh::pubsub::{Publisher, Subscriber};
use zenoh::qos::CongestionControl;
use zenoh::sample::Sample;

use crate::config::SessionConfig;
use crate::keys;

/// Messages an endpoint's subscriber holds before the sender is held back.
pub const INBOX: usize = 1024;
/// The default grace for the network to learn of a participant.
pub const DEFAULT_GRACE: Duration = Duration::from_millis(500);

/// Where endpoints get their session.
#[derive(Clone)]
enum Sessions {
    /// Every endpoint on one session (a process with one Zenoh session).
    Shared(zenoh::Session),
    /// A session of its own per endpoint (each a separate node, as
    /// separate processes are).
    PerEndpoint(SessionConfig),
}

/// The bus over Zenoh for one mission.
#[derive(Clone)]
pub struct ZenohBus {
    sessions: Sessions,
    mission: String,
    grace: Duration,
    verify_senders: bool,
}

impl std::fmt::Debug for ZenohBus {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("ZenohBus")
            .field("mission", &self.mission)
            .field("grace", &self.grace)
            .finish_non_exhaustive()
    }
}

impl ZenohBus {
    /// Endpoints of `mission` on `session`.
    pub fn new(session: zenoh::Session, mission: &str) -> Self {
        Self {
            sessions: Sessions::Shared(session),
            mission: mission.to_string(),
            grace: DEFAULT_GRACE,
            verify_senders: true,
        }
    }

    /// Endpoints of `mission`, each on a session of its own opened from `config`.
    pub fn per_endpoint(config: SessionConfig, mission: &str) -> Self {
        Self {
            sessions: Sessions::PerEndpoint(config),
            mission: mission.to_string(),
            grace: DEFAULT_GRACE,
            verify_senders: true,
        }
    }

    /// The same bus with another grace.
    pub fn with_grace(mut self, grace: Duration) -> Self {
        self.grace = grace;
        self
    }

    /// The same bus, delivering messages whatever sender they name (on by
    /// default: only for tests of the transport itself).
    pub fn without_sender_checks(mut self) -> Self {
        self.verify_senders = false;
        self
    }

    /// The mission.
    pub fn mission(&self) -> &str {
        &self.mission
    }
}

fn backend(what: &str, e: impl std::fmt::Display) -> BusError {
    BusError::Backend(format!("zenoh {what}: {e}"))
}

/// Whether participant `name`'s token is known to `session` now.
fn token_known(session: &zenoh::Session, key: &str) -> Result<bool, BusError> {
    let replies = session
        .liveliness()
        .get(key)
        .timeout(Duration::from_millis(200))
        .wait()
        .map_err(|e| backend("liveliness query", e))?;
    while let Ok(reply) = replies.recv() {
        if reply.result().is_ok() {
            return Ok(true);
        }
    }
    Ok(false)
}

impl Bus for ZenohBus {
    fn open(&self, address: &Address) -> Result<Box<dyn Endpoint>, BusError> {
        let me = keys::participant(address);
        if !keys::valid_segment(me) {
            return Err(BusError::Backend(format!(
                "`{me}` cannot be a participant's name on Zenoh (no `/ * $ ? #` or spaces)"
            )));
        }
        let session = match &self.sessions {
            Sessions::Shared(session) => session.clone(),
            Sessions::PerEndpoint(config) => config
                .open()
                .map_err(|e| BusError::Backend(e.to_string()))?,
        };
        let alive = keys::alive(&self.mission, me);
        let deadline = Instant::now() + self.grace;
        while token_known(&session, &alive)? {
            if Instant::now() >= deadline {
                return Err(BusError::AddressInUse(address.clone()));
            }
            std::thread::sleep(Duration::from_millis(20));
        }
        let inbox = session
            .declare_subscriber(keys::inbox(&self.mission, me))
            .with(FifoChannel::new(INBOX))
            .wait()
            .map_err(|e| backend("subscriber", e))?;
        let token = session
            .liveliness()
            .declare_token(alive)
            .wait()
            .map_err(|e| backend("liveliness token", e))?;
        Ok(Box::new(ZenohEndpoint {
            address: address.clone(),
            me: me.to_string(),
            mission: self.mission.clone(),
            grace: self.grace,
            verify_senders: self.verify_senders,
            publishers: BTreeMap::new(),
            inbox,
            _token: token,
            session,
        }))
    }
}

/// A publisher towards one address and what it knows of its subscribers.
struct Outbox {
    // Dropped before its publisher (Zenoh complains otherwise).
    matching: zenoh::matching::MatchingListener<FifoChannelHandler<MatchingStatus>>,
    publisher: Publisher<'static>,
    matched: bool,
}

impl Outbox {
    /// Whether a subscriber is known, waiting up to `grace` for one.
    fn receiver_known(&mut self, grace: Duration) -> bool {
        while let Ok(Some(status)) = self.matching.try_recv() {
            self.matched = status.matching();
        }
        let deadline = Instant::now() + grace;
        while !self.matched {
            let left = deadline.saturating_duration_since(Instant::now());
            if left.is_zero() {
                return false;
            }
            match self.matching.recv_timeout(left) {
                Ok(Some(status)) => self.matched = status.matching(),
                _ => return false,
            }
        }
        true
    }
}

/// One address's end of a [`ZenohBus`].
struct ZenohEndpoint {
    address: Address,
    me: String,
    mission: String,
    grace: Duration,
    verify_senders: bool,
    publishers: BTreeMap<Address, Outbox>,
    inbox: Subscriber<FifoChannelHandler<Sample>>,
    _token: LivelinessToken,
    /// Last: fields drop in order, and the subscriber, token and publishers
    /// must go before the session (an endpoint's own session closes when
    /// this, its last handle, drops).
    session: zenoh::Session,
}

impl ZenohEndpoint {
    fn outbox(&mut self, to: &Address) -> Result<&mut Outbox, BusError> {
        if !self.publishers.contains_key(to) {
            let key = keys::message(&self.mission, &self.me, keys::participant(to));
            let publisher = self
                .session
                .declare_publisher(key)
                .congestion_control(CongestionControl::Block)
                .wait()
                .map_err(|e| backend("publisher", e))?;
            let matching = publisher
                .matching_listener()
                .with(FifoChannel::new(16))
                .wait()
                .map_err(|e| backend("matching listener", e))?;
            let matched = publisher
                .matching_status()
                .wait()
                .map_err(|e| backend("matching status", e))?
                .matching();
            self.publishers.insert(
                to.clone(),
                Outbox {
                    matching,
                    publisher,
                    matched,
                },
            );
        }
        self.publishers
            .get_mut(to)
            .ok_or_else(|| BusError::Backend("publisher vanished".into()))
    }

    /// The message of a sample, if its sender may send it.
    fn accept(&self, sample: &Sample) -> Result<Option<Message>, BusError> {
        let bytes = sample.payload().to_bytes();
        let message = codec::decode(&bytes).map_err(|source| BusError::Decode {
            address: self.address.clone(),
            source,
        })?;
        if !self.verify_senders {
            return Ok(Some(message));
        }
        let key = sample.key_expr().as_str();
        let Some(sender) = keys::sender(key) else {
            tracing::warn!(key, "a bus message on a key that names no sender: dropped");
            return Ok(None);
        };
        let claimed = match &message {
            Message::CoordinatorToRobot(_) => Some(keys::COORDINATOR),
            Message::RobotToCoordinator(m) => Some(m.robot()),
            Message::RobotToRobot(adaptask_protocol::RobotToRobot::Choice { from, .. }) => {
                Some(from.as_str())
            }
            Message::RobotToRobot(_) => None,
        };
        let impostor = match claimed {
            Some(claimed) => claimed != sender,
            None => sender == keys::COORDINATOR,
        };
        if impostor {
            tracing::warn!(
                sender,
                claimed = claimed.unwrap_or("a robot"),
                "a message that speaks for another participant: dropped"
            );
            return Ok(None);
        }
        Ok(Some(message))
    }
}

impl Endpoint for ZenohEndpoint {
    fn address(&self) -> &Address {
        &self.address
    }

    fn send(&mut self, to: &Address, message: &Message) -> Result<(), BusError> {
        let bytes = codec::encode(message);
        if bytes.len() > MAX_MESSAGE_BYTES {
            return Err(BusError::TooLarge {
                bytes: bytes.len(),
                max: MAX_MESSAGE_BYTES,
            });
        }
        let grace = self.grace;
        let outbox = self.outbox(to)?;
        if !outbox.receiver_known(grace) {
            return Err(BusError::NoReceiver(to.clone()));
        }
        outbox
            .publisher
            .put(bytes)
            .wait()
            .map_err(|e| backend("put", e))
    }

    fn try_receive(&mut self) -> Result<Option<Message>, BusError> {
        loop {
            let sample = self.inbox.try_recv().map_err(|e| backend("receive", e))?;
            let Some(sample) = sample else {
                return Ok(None);
            };
            if let Some(message) = self.accept(&sample)? {
                return Ok(Some(message));
            }
        }
    }

    fn receive_timeout(&mut self, timeout: Duration) -> Result<Option<Message>, BusError> {
        let deadline = Instant::now().checked_add(timeout);
        loop {
            let left = match deadline {
                Some(deadline) => deadline.saturating_duration_since(Instant::now()),
                None => Duration::from_secs(3600),
            };
            let sample = self
                .inbox
                .recv_timeout(left)
                .map_err(|e| backend("receive", e))?;
            let Some(sample) = sample else {
                if deadline.is_some() {
                    return Ok(None);
                }
                continue;
            };
            if let Some(message) = self.accept(&sample)? {
                return Ok(Some(message));
            }
        }
    }
}
