//! The iceoryx2 backend: many processes on one host, through shared memory.
//!
//! # Services
//!
//! Each address `A` has two services, both named after [`Address::key`]:
//!
//! - `<prefix>/bus/<key>`: publish/subscribe of byte slices (`[u8]`). The
//!   endpoint of `A` owns its only subscriber; every endpoint that sends to
//!   `A` creates one publisher on first use and keeps it.
//! - `<prefix>/bus/<key>/wake`: an event service. The endpoint of `A` owns its
//!   only listener and [`receive_timeout`](Endpoint::receive_timeout) blocks
//!   on it; senders notify after a message (and every [`NOTIFY_EVERY`]
//!   fragments of a long one).
//!
//! Only one subscriber and one listener may exist per address, which is how
//! [`BusError::AddressInUse`] is detected across processes. A send to an
//! address whose services do not exist, or that no subscriber receives, is
//! [`BusError::NoReceiver`]: iceoryx2 keeps no history here, so nothing is
//! delivered to an endpoint opened later.
//!
//! # Fragments, memory and backpressure
//!
//! An encoded message travels as fragments of at most [`FRAGMENT_LEN`] bytes
//! (one flag byte, then up to `FRAGMENT_LEN - 1` message bytes); the receiver
//! reassembles them per publisher (iceoryx2 keeps each publisher's order).
//! Fragments keep memory fixed: iceoryx2 sizes every sample of a publisher's
//! pool for the largest message and zeroes the pool when the publisher is
//! created, so samples sized for a 32 MiB message would take 32 MiB × the
//! pool per sender–receiver pair. With 4 KiB fragments and a pool of
//! `BUFFER - 1` samples it is about 1 MiB per pair (a coordinator talking to
//! 32 robots: ~32 MiB on its side, as much again on theirs).
//!
//! Nothing is lost when the receiver is slow: a sender has at most
//! `BUFFER - 1` fragments (about 1 MiB) in flight to one receiver, so the
//! receiver's buffer of [`BUFFER`] never overflows; a sender whose pool is
//! all in flight waits — sleeping, not spinning, and waking the receiver —
//! until the receiver takes some. A sender that waited [`SEND_TIMEOUT`] gives
//! up with [`BusError::Backend`]. Consequence: a message larger than about
//! 1 MiB only goes through while its receiver is receiving (in another
//! thread or process); an endpoint cannot send itself one.
//!
//! # Closing an endpoint
//!
//! iceoryx2 drops what a publisher sent to a subscriber that has not
//! connected to it yet (a subscriber connects to new publishers when it
//! next receives) once the publisher goes. Dropping an endpoint therefore
//! waits, up to [`LINGER`], until each receiver has taken everything it was
//! sent (or is gone), so "send, then close" does not lose the last message
//! as long as the receiver is receiving. A receiver that does not receive
//! within [`LINGER`] may lose messages from a sender it never received from
//! before (the in-process bus keeps them).
//!
//! # Stale resources
//!
//! iceoryx2 removes the resources of dead nodes (processes that ended
//! without cleaning up, even by SIGKILL) when a node is created and when a
//! service is opened; [`IceoryxBus::open`] also runs that cleanup explicitly
//! first, and [`IceoryxBus::cleanup_stale`] runs it on demand.

use std::collections::BTreeMap;
use std::fmt::Debug;
use std::time::{Duration, Instant};

use iceoryx2::identifiers::UniquePublisherId;
use iceoryx2::port::listener::{Listener, ListenerWaitError};
use iceoryx2::port::notifier::Notifier;
use iceoryx2::port::publisher::Publisher;
use iceoryx2::port::subscriber::{Subscriber, SubscriberCreateError};
use iceoryx2::port::update_connections::UpdateConnections;
use iceoryx2::port::{BackpressureAction, BackpressureInfo, LoanError};
use iceoryx2::prelude::*;
use iceoryx2::service::builder::event::{EventOpenError, EventOpenOrCreateError};
use iceoryx2::service::builder::publish_subscribe::{
    PublishSubscribeOpenError, PublishSubscribeOpenOrCreateError,
};
use iceoryx2::service::port_factory::{event, publish_subscribe};

use crate::bus::{Bus, BusError, Endpoint};
use crate::codec::{self, MAX_MESSAGE_BYTES};
use crate::message::{Address, Message};

type Svc = ipc::Service;

/// The largest sample: one flag byte + up to `FRAGMENT_LEN - 1` message bytes.
pub const FRAGMENT_LEN: usize = 4096;
/// Fragments a receiver buffers per sender before the sender waits.
pub const BUFFER: usize = 256;
/// Samples in each publisher's pool: a sender has at most this many
/// fragments in flight to one receiver (fewer than [`BUFFER`] + the pool's
/// own loan, so the buffer never overflows).
const POOL: usize = BUFFER - 1;
/// A sender notifies the receiver at least every this many fragments (and
/// after the last), so a receiver wakes before a long message has the whole
/// pool in flight.
pub const NOTIFY_EVERY: usize = BUFFER / 4;
/// Most endpoints that send to one address (publishers / notifiers per
/// service): the coordinator and ~32 robots, with room for restarts.
pub const MAX_SENDERS: usize = 64;
/// How long a send waits for a receiver whose buffer is full.
pub const SEND_TIMEOUT: Duration = Duration::from_secs(30);
/// The pause between two tries to deliver into a full buffer.
const RETRY_PAUSE: Duration = Duration::from_micros(100);
/// How long dropping an endpoint waits for its receivers to take what it sent.
pub const LINGER: Duration = Duration::from_secs(5);
/// The pause between two checks while lingering.
const FLUSH_PAUSE: Duration = Duration::from_millis(1);
/// The longest single wait on the listener (a longer timeout loops).
const MAX_WAIT: Duration = Duration::from_secs(3600);
/// Nodes (endpoints) that may have one service open at the same time.
const MAX_NODES: usize = MAX_SENDERS + 8;

/// Flag: the first fragment of a message.
const FIRST: u8 = 0b01;
/// Flag: the last fragment of a message.
const LAST: u8 = 0b10;

fn backend(what: &str, err: impl Debug) -> BusError {
    BusError::Backend(format!("iceoryx2: {what}: {err:?}"))
}

/// How many dead nodes a cleanup removed.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct StaleCleanup {
    /// Dead nodes whose resources were removed.
    pub cleaned: u64,
    /// Dead nodes that could not be removed (no permission, or another
    /// process is removing them).
    pub failed: u64,
}

/// The iceoryx2 bus: `Send + Sync`, it only holds the service-name prefix;
/// each [`open`](Bus::open) creates its own iceoryx2 node. Service names
/// are global to the machine: runs (and tests) that must not meet use
/// different prefixes.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct IceoryxBus {
    prefix: String,
}

impl IceoryxBus {
    /// A bus whose services are named `<prefix>/bus/…`.
    pub fn new(prefix: &str) -> Self {
        Self {
            prefix: prefix.to_string(),
        }
    }

    /// The service-name prefix.
    pub fn prefix(&self) -> &str {
        &self.prefix
    }

    /// Removes the shared memory and service registrations of every dead
    /// iceoryx2 node on this machine (processes that were killed). Opening
    /// an endpoint does this too.
    pub fn cleanup_stale() -> Result<StaleCleanup, BusError> {
        let node = node()?;
        Ok(cleanup(&node))
    }

    fn data_name(&self, address: &Address) -> Result<ServiceName, BusError> {
        service_name(&format!("{}/bus/{}", self.prefix, address.key()))
    }

    fn wake_name(&self, address: &Address) -> Result<ServiceName, BusError> {
        service_name(&format!("{}/bus/{}/wake", self.prefix, address.key()))
    }
}

fn cleanup(node: &Node<Svc>) -> StaleCleanup {
    let state = node.try_cleanup_dead_nodes();
    if state.cleanups > 0 || state.failed_cleanups > 0 {
        tracing::info!(
            cleaned = state.cleanups,
            failed = state.failed_cleanups,
            "removed the iceoryx2 resources of dead processes"
        );
    }
    StaleCleanup {
        cleaned: state.cleanups,
        failed: state.failed_cleanups,
    }
}

fn service_name(name: &str) -> Result<ServiceName, BusError> {
    ServiceName::new(name).map_err(|err| backend(&format!("service name `{name}`"), err))
}

fn node() -> Result<Node<Svc>, BusError> {
    // iceoryx2 warns on every start that it runs without a config file; keep
    // its log to errors unless IOX2_LOG_LEVEL says otherwise.
    set_log_level_from_env_or(LogLevel::Error);
    NodeBuilder::new()
        .signal_handling_mode(SignalHandlingMode::Disabled)
        .create::<Svc>()
        .map_err(|err| backend("create node", err))
}

type DataBuilder = iceoryx2::service::builder::publish_subscribe::Builder<[u8], (), Svc>;
type EventBuilder = iceoryx2::service::builder::event::Builder<Svc>;

fn data_service(node: &Node<Svc>, name: &ServiceName) -> DataBuilder {
    node.service_builder(name)
        .publish_subscribe::<[u8]>()
        .history_size(0)
        .subscriber_max_buffer_size(BUFFER)
        .subscriber_max_borrowed_samples(2)
        .enable_safe_overflow(false)
        .max_subscribers(1)
        .max_publishers(MAX_SENDERS)
        .max_nodes(MAX_NODES)
}

fn event_service(node: &Node<Svc>, name: &ServiceName) -> EventBuilder {
    node.service_builder(name)
        .event()
        .max_listeners(1)
        .max_notifiers(MAX_SENDERS)
        .max_nodes(MAX_NODES)
}

impl Bus for IceoryxBus {
    fn open(&self, address: &Address) -> Result<Box<dyn Endpoint>, BusError> {
        let node = node()?;
        cleanup(&node);
        let in_use = || BusError::AddressInUse(address.clone());
        // The listener first: once the subscriber exists, senders deliver,
        // and their wake-ups must find the listener.
        let listener = event_service(&node, &self.wake_name(address)?)
            .open_or_create()
            .map_err(|err: EventOpenOrCreateError| backend("open the wake service", err))?
            .listener_builder()
            .create()
            .map_err(|err| match err {
                iceoryx2::port::listener::ListenerCreateError::ExceedsMaxSupportedListeners => {
                    in_use()
                }
                err => backend("create the listener", err),
            })?;
        let subscriber = data_service(&node, &self.data_name(address)?)
            .open_or_create()
            .map_err(|err: PublishSubscribeOpenOrCreateError| {
                backend("open the message service", err)
            })?
            .subscriber_builder()
            .buffer_size(BUFFER)
            .create()
            .map_err(|err| match err {
                SubscriberCreateError::ExceedsMaxSupportedSubscribers => in_use(),
                err => backend("create the subscriber", err),
            })?;
        Ok(Box::new(IceoryxEndpoint {
            address: address.clone(),
            bus: self.clone(),
            subscriber,
            listener,
            peers: BTreeMap::new(),
            partial: BTreeMap::new(),
            scratch: Vec::with_capacity(FRAGMENT_LEN),
            node,
        }))
    }
}

/// The ports an endpoint sends to one other address with.
struct Peer {
    /// The receiver's message service (to count its subscribers).
    data: publish_subscribe::PortFactory<Svc, [u8], ()>,
    publisher: Publisher<Svc, [u8], ()>,
    notifier: Notifier<Svc>,
}

impl Peer {
    fn notify(&self, to: &Address) -> Result<(), BusError> {
        self.notifier
            .notify()
            .map(drop)
            .map_err(|err| backend(&format!("wake `{to}`"), err))
    }

    /// Whether the receiver has released every sample this publisher sent:
    /// then the whole pool can be loaned at once (the loans go back to the
    /// pool when dropped).
    fn all_taken(&self) -> bool {
        let mut loans = Vec::with_capacity(POOL);
        for _ in 0..POOL {
            match self.publisher.loan_slice_uninit(1) {
                Ok(loan) => loans.push(loan),
                Err(_) => return false,
            }
        }
        true
    }

    /// Waits until `deadline` for the receiver to take what was sent:
    /// samples of a publisher the subscriber never connected to are lost
    /// when the publisher goes.
    fn flush(&self, to: &Address, deadline: Instant) {
        loop {
            // Reclaims the samples of a receiver that went away.
            if let Err(err) = self.publisher.update_connections() {
                tracing::debug!(%to, ?err, "update connections while flushing");
            }
            if self.data.dynamic_config().number_of_subscribers() == 0 || self.all_taken() {
                return;
            }
            if Instant::now() >= deadline {
                tracing::warn!(%to, "closing an endpoint whose last messages to `{to}` were not taken within {LINGER:?}: they may be lost");
                return;
            }
            if let Err(err) = self.notify(to) {
                tracing::debug!(%to, %err, "wake while flushing");
            }
            std::thread::sleep(FLUSH_PAUSE);
        }
    }
}

/// The endpoint of one address on an [`IceoryxBus`].
struct IceoryxEndpoint {
    address: Address,
    bus: IceoryxBus,
    subscriber: Subscriber<Svc, [u8], ()>,
    listener: Listener<Svc>,
    peers: BTreeMap<Address, Peer>,
    /// Messages being reassembled, by the publisher sending them.
    partial: BTreeMap<UniquePublisherId, Vec<u8>>,
    /// One fragment being written.
    scratch: Vec<u8>,
    // Dropped last: the ports above belong to it.
    node: Node<Svc>,
}

impl IceoryxEndpoint {
    /// The ports to `to`, created on first use; `NoReceiver` if `to`'s
    /// services do not exist (nobody opened it).
    fn peer(&mut self, to: &Address) -> Result<&mut Peer, BusError> {
        if !self.peers.contains_key(to) {
            let peer = self.connect(to)?;
            self.peers.insert(to.clone(), peer);
        }
        self.peers
            .get_mut(to)
            .ok_or_else(|| BusError::NoReceiver(to.clone()))
    }

    fn connect(&self, to: &Address) -> Result<Peer, BusError> {
        let no_receiver = || BusError::NoReceiver(to.clone());
        let data = data_service(&self.node, &self.bus.data_name(to)?)
            .open()
            .map_err(|err| match err {
                PublishSubscribeOpenError::DoesNotExist
                | PublishSubscribeOpenError::HangsInCreation
                | PublishSubscribeOpenError::IsMarkedForDestruction => no_receiver(),
                err => backend(&format!("open the message service of `{to}`"), err),
            })?;
        let wake: event::PortFactory<Svc> = event_service(&self.node, &self.bus.wake_name(to)?)
            .open()
            .map_err(|err| match err {
                EventOpenError::DoesNotExist
                | EventOpenError::HangsInCreation
                | EventOpenError::IsMarkedForDestruction => no_receiver(),
                err => backend(&format!("open the wake service of `{to}`"), err),
            })?;
        let publisher = publisher(&data, to)?;
        let notifier = wake
            .notifier_builder()
            .create()
            .map_err(|err| backend(&format!("create a notifier to `{to}`"), err))?;
        Ok(Peer {
            data,
            publisher,
            notifier,
        })
    }

    /// Takes samples until a message is complete or none is left.
    fn poll(&mut self) -> Result<Option<Message>, BusError> {
        loop {
            let Some(sample) = self
                .subscriber
                .receive()
                .map_err(|err| backend("receive", err))?
            else {
                return Ok(None);
            };
            let publisher = sample.header().publisher_id();
            let Some((&flags, body)) = sample.payload().split_first() else {
                tracing::warn!(to = %self.address, "empty sample on the bus, ignored");
                continue;
            };
            let complete = if flags & FIRST != 0 {
                if self.partial.remove(&publisher).is_some() {
                    tracing::warn!(to = %self.address, "a sender started a message before finishing the last one; dropped the unfinished one");
                }
                if flags & LAST != 0 {
                    return self.decode(body).map(Some);
                }
                self.partial.insert(publisher, body.to_vec());
                None
            } else {
                let Some(buffer) = self.partial.get_mut(&publisher) else {
                    // The tail of a message begun before this endpoint was opened.
                    continue;
                };
                if buffer.len() + body.len() > MAX_MESSAGE_BYTES {
                    let bytes = buffer.len() + body.len();
                    self.partial.remove(&publisher);
                    return Err(BusError::TooLarge {
                        bytes,
                        max: MAX_MESSAGE_BYTES,
                    });
                }
                buffer.extend_from_slice(body);
                if flags & LAST != 0 {
                    self.partial.remove(&publisher)
                } else {
                    None
                }
            };
            drop(sample);
            if let Some(bytes) = complete {
                return self.decode(&bytes).map(Some);
            }
        }
    }

    fn decode(&self, bytes: &[u8]) -> Result<Message, BusError> {
        codec::decode(bytes).map_err(|source| BusError::Decode {
            address: self.address.clone(),
            source,
        })
    }
}

fn publisher(
    data: &publish_subscribe::PortFactory<Svc, [u8], ()>,
    to: &Address,
) -> Result<Publisher<Svc, [u8], ()>, BusError> {
    data.publisher_builder()
        .initial_max_slice_len(FRAGMENT_LEN)
        .allocation_strategy(AllocationStrategy::Static)
        // A pool of exactly POOL samples, all of which may be loaned at
        // once (`Peer::all_taken`): the receiver's buffer never overflows
        // and the pool tells when the receiver has taken everything.
        .max_loaned_samples(POOL)
        .override_sample_preallocation(|_| POOL)
        .backpressure_strategy(BackpressureStrategy::RetryUntilDelivered)
        .set_backpressure_handler(|info: &BackpressureInfo| {
            if info.elapsed_time >= SEND_TIMEOUT {
                BackpressureAction::DiscardDataAndFail
            } else {
                std::thread::sleep(RETRY_PAUSE);
                BackpressureAction::Retry
            }
        })
        .create()
        .map_err(|err| backend(&format!("create a publisher to `{to}`"), err))
}

impl Endpoint for IceoryxEndpoint {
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
        let mut scratch = std::mem::take(&mut self.scratch);
        let result = self
            .peer(to)
            .and_then(|peer| send_fragments(peer, to, &bytes, &mut scratch));
        self.scratch = scratch;
        result
    }

    fn try_receive(&mut self) -> Result<Option<Message>, BusError> {
        self.poll()
    }

    fn receive_timeout(&mut self, timeout: Duration) -> Result<Option<Message>, BusError> {
        // `None`: a timeout too large to represent, i.e. wait for ever.
        let deadline = Instant::now().checked_add(timeout);
        loop {
            if let Some(message) = self.poll()? {
                return Ok(Some(message));
            }
            let wait = match deadline {
                None => MAX_WAIT,
                Some(deadline) => {
                    let left = deadline.saturating_duration_since(Instant::now());
                    if left.is_zero() {
                        return Ok(None);
                    }
                    left.min(MAX_WAIT)
                }
            };
            match self.listener.timed_wait(|_| {}, wait) {
                Ok(_) | Err(ListenerWaitError::InterruptSignal) => {}
                Err(err) => return Err(backend("wait for messages", err)),
            }
        }
    }
}

impl Drop for IceoryxEndpoint {
    fn drop(&mut self) {
        let deadline = Instant::now() + LINGER;
        for (to, peer) in &self.peers {
            // Messages to oneself go with the endpoint.
            if *to != self.address {
                peer.flush(to, deadline);
            }
        }
    }
}

/// Sends `bytes` to `to` as fragments, notifying the receiver as it goes.
fn send_fragments(
    peer: &mut Peer,
    to: &Address,
    bytes: &[u8],
    scratch: &mut Vec<u8>,
) -> Result<(), BusError> {
    let count = bytes.len().div_ceil(FRAGMENT_LEN - 1);
    for (i, chunk) in bytes.chunks(FRAGMENT_LEN - 1).enumerate() {
        let mut flags = 0;
        if i == 0 {
            flags |= FIRST;
        }
        if i + 1 == count {
            flags |= LAST;
        }
        scratch.clear();
        scratch.push(flags);
        scratch.extend_from_slice(chunk);
        send_fragment(peer, to, scratch)?;
        if i + 1 == count || (i + 1) % NOTIFY_EVERY == 0 {
            peer.notify(to)?;
        }
    }
    Ok(())
}

/// Sends one fragment, waiting while the receiver holds every sample of
/// this publisher's pool or has not connected to it yet (iceoryx2 counts 0
/// receivers both when nobody subscribes and when the subscriber exists but
/// has not connected, which it does on its next receive, while its buffer is
/// full). 0 receivers and no subscriber is `NoReceiver`.
fn send_fragment(peer: &mut Peer, to: &Address, fragment: &[u8]) -> Result<(), BusError> {
    let mut waiting_since: Option<Instant> = None;
    loop {
        match peer.publisher.loan_slice_uninit(fragment.len()) {
            Ok(sample) => {
                let delivered =
                    sample
                        .write_from_slice(fragment)
                        .send()
                        .map_err(|err| match err {
                            iceoryx2::port::SendError::UnableToDeliver => full_too_long(to),
                            err => backend(&format!("send to `{to}`"), err),
                        })?;
                if delivered > 0 {
                    return Ok(());
                }
            }
            // Every sample of the pool is in flight: wait for the receiver.
            Err(LoanError::OutOfMemory) => {
                // Reclaims the samples of a receiver that went away.
                peer.publisher
                    .update_connections()
                    .map_err(|err| backend(&format!("connect to `{to}`"), err))?;
            }
            Err(err) => return Err(backend(&format!("loan a sample to `{to}`"), err)),
        }
        if peer.data.dynamic_config().number_of_subscribers() == 0 {
            return Err(BusError::NoReceiver(to.clone()));
        }
        let since = *waiting_since.get_or_insert_with(Instant::now);
        if since.elapsed() >= SEND_TIMEOUT {
            return Err(full_too_long(to));
        }
        peer.notify(to)?;
        std::thread::sleep(RETRY_PAUSE);
    }
}

fn full_too_long(to: &Address) -> BusError {
    BusError::Backend(format!(
        "`{to}` took no message for {SEND_TIMEOUT:?}: its buffer stayed full"
    ))
}
