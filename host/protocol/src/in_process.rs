//! The in-process backend: every endpoint of one process, one inbox each.
//!
//! An inbox is a queue of *encoded* messages behind a mutex, with a condvar
//! its receiver waits on: messages go through the [`codec`] on
//! send and receive, so this bus behaves like the wire (a message that does
//! not decode surfaces as [`BusError::Decode`], one larger than
//! [`MAX_MESSAGE_BYTES`] is refused with [`BusError::TooLarge`]). Inboxes are
//! unbounded: unlike [`IceoryxBus`](crate::IceoryxBus), a send never waits
//! for the receiver.

use std::collections::{BTreeMap, VecDeque};
use std::fmt;
use std::sync::{Arc, Condvar, Mutex, MutexGuard, PoisonError};
use std::time::{Duration, Instant};

use crate::bus::{Bus, BusError, Endpoint};
use crate::codec::{self, MAX_MESSAGE_BYTES};
use crate::message::{Address, Message};

/// One endpoint's queue of encoded messages.
#[derive(Default)]
struct Inbox {
    state: Mutex<InboxState>,
    arrived: Condvar,
}

#[derive(Default)]
struct InboxState {
    /// False once the endpoint is dropped: later sends find no receiver.
    open: bool,
    queue: VecDeque<Vec<u8>>,
}

impl Inbox {
    fn lock(&self) -> MutexGuard<'_, InboxState> {
        // A panic while holding the lock leaves the queue consistent (every
        // operation is one push or pop), so a poisoned lock is still usable.
        self.state.lock().unwrap_or_else(PoisonError::into_inner)
    }
}

type Registry = Mutex<BTreeMap<Address, Arc<Inbox>>>;

fn lock_registry(registry: &Registry) -> MutexGuard<'_, BTreeMap<Address, Arc<Inbox>>> {
    registry.lock().unwrap_or_else(PoisonError::into_inner)
}

/// A bus within one process: cheap to clone (clones share the endpoints),
/// `Send + Sync`, so threads of one process open their endpoints on it.
#[derive(Clone, Default)]
pub struct InProcessBus {
    registry: Arc<Registry>,
}

impl InProcessBus {
    /// A bus with no endpoint open.
    pub fn new() -> Self {
        Self::default()
    }

    /// The addresses whose endpoints are open, in order.
    pub fn open_addresses(&self) -> Vec<Address> {
        lock_registry(&self.registry).keys().cloned().collect()
    }

    /// Drops, from every inbox, the messages sent but not yet received that
    /// `lost` matches; returns how many. A fault: a process that dies loses
    /// what its transport had not delivered yet (a killed coordinator's
    /// router takes its queues with it).
    pub fn drop_queued(&self, lost: impl Fn(&Message) -> bool) -> usize {
        let inboxes: Vec<Arc<Inbox>> = lock_registry(&self.registry).values().cloned().collect();
        let mut dropped = 0;
        for inbox in inboxes {
            let mut state = inbox.lock();
            let before = state.queue.len();
            state
                .queue
                .retain(|bytes| codec::decode(bytes).map_or(true, |message| !lost(&message)));
            dropped += before - state.queue.len();
        }
        dropped
    }
}

impl fmt::Debug for InProcessBus {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_struct("InProcessBus")
            .field("open", &self.open_addresses())
            .finish()
    }
}

impl Bus for InProcessBus {
    fn open(&self, address: &Address) -> Result<Box<dyn Endpoint>, BusError> {
        let mut registry = lock_registry(&self.registry);
        if registry.contains_key(address) {
            return Err(BusError::AddressInUse(address.clone()));
        }
        let inbox = Arc::new(Inbox::default());
        inbox.lock().open = true;
        registry.insert(address.clone(), Arc::clone(&inbox));
        Ok(Box::new(InProcessEndpoint {
            address: address.clone(),
            inbox,
            registry: Arc::clone(&self.registry),
        }))
    }
}

/// The endpoint of one address on an [`InProcessBus`].
struct InProcessEndpoint {
    address: Address,
    inbox: Arc<Inbox>,
    registry: Arc<Registry>,
}

impl InProcessEndpoint {
    fn decode(&self, bytes: &[u8]) -> Result<Message, BusError> {
        codec::decode(bytes).map_err(|source| BusError::Decode {
            address: self.address.clone(),
            source,
        })
    }
}

impl Endpoint for InProcessEndpoint {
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
        let inbox = lock_registry(&self.registry)
            .get(to)
            .cloned()
            .ok_or_else(|| BusError::NoReceiver(to.clone()))?;
        let mut state = inbox.lock();
        // The receiver may have been dropped since the look-up.
        if !state.open {
            return Err(BusError::NoReceiver(to.clone()));
        }
        state.queue.push_back(bytes);
        drop(state);
        inbox.arrived.notify_one();
        Ok(())
    }

    fn try_receive(&mut self) -> Result<Option<Message>, BusError> {
        let next = self.inbox.lock().queue.pop_front();
        next.map(|bytes| self.decode(&bytes)).transpose()
    }

    fn receive_timeout(&mut self, timeout: Duration) -> Result<Option<Message>, BusError> {
        // `None`: a timeout too large to represent, i.e. wait for ever.
        let deadline = Instant::now().checked_add(timeout);
        let mut state = self.inbox.lock();
        let bytes = loop {
            if let Some(bytes) = state.queue.pop_front() {
                break bytes;
            }
            match deadline {
                None => {
                    state = self
                        .inbox
                        .arrived
                        .wait(state)
                        .unwrap_or_else(PoisonError::into_inner);
                }
                Some(deadline) => {
                    let left = deadline.saturating_duration_since(Instant::now());
                    if left.is_zero() {
                        return Ok(None);
                    }
                    state = self
                        .inbox
                        .arrived
                        .wait_timeout(state, left)
                        .unwrap_or_else(PoisonError::into_inner)
                        .0;
                }
            }
        };
        drop(state);
        self.decode(&bytes).map(Some)
    }
}

impl Drop for InProcessEndpoint {
    fn drop(&mut self) {
        let mut registry = lock_registry(&self.registry);
        self.inbox.lock().open = false;
        // Remove the entry only if it is still ours.
        if registry
            .get(&self.address)
            .is_some_and(|inbox| Arc::ptr_eq(inbox, &self.inbox))
        {
            registry.remove(&self.address);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::robot_to_coordinator::RobotToCoordinator;

    fn done(robot: &str) -> Message {
        Message::RobotToCoordinator(RobotToCoordinator::Done {
            robot: robot.into(),
        })
    }

    #[test]
    fn a_message_that_does_not_decode_surfaces_as_a_decode_error() {
        let bus = InProcessBus::new();
        let mut rx = bus.open(&Address::Coordinator).expect("open");
        // Put a foreign byte string straight into the inbox, as a peer of
        // another version would.
        let inbox = lock_registry(&bus.registry)
            .get(&Address::Coordinator)
            .cloned()
            .expect("inbox");
        let theirs = codec::PROTOCOL_VERSION + 1;
        let mut foreign = b"AT".to_vec();
        foreign.extend_from_slice(&(theirs as u16).to_le_bytes());
        inbox.lock().queue.push_back(foreign);
        match rx.try_receive() {
            Err(BusError::Decode { address, source }) => {
                assert_eq!(address, Address::Coordinator);
                assert_eq!(
                    source,
                    codec::CodecError::Version {
                        ours: codec::PROTOCOL_VERSION,
                        theirs
                    }
                );
            }
            other => panic!("expected a decode error, got {other:?}"),
        }
        // The bad message is consumed; the next one is fine.
        let mut tx = bus.open(&Address::robot("r1")).expect("open");
        tx.send(&Address::Coordinator, &done("r1")).expect("send");
        assert_eq!(rx.try_receive().expect("receive"), Some(done("r1")));
    }

    #[test]
    fn dropped_queued_messages_never_arrive_and_the_others_keep_their_order() {
        let bus = InProcessBus::new();
        let mut rx = bus.open(&Address::Coordinator).expect("open");
        let mut tx = bus.open(&Address::robot("r1")).expect("open");
        for robot in ["r1", "r2", "r3", "r2"] {
            tx.send(&Address::Coordinator, &done(robot)).expect("send");
        }
        let dropped = bus.drop_queued(|m| m == &done("r2"));
        assert_eq!(dropped, 2);
        assert_eq!(rx.try_receive().expect("receive"), Some(done("r1")));
        assert_eq!(rx.try_receive().expect("receive"), Some(done("r3")));
        assert_eq!(rx.try_receive().expect("receive"), None);
    }

    #[test]
    fn a_dropped_endpoint_leaves_the_registry() {
        let bus = InProcessBus::new();
        let rx = bus.open(&Address::robot("r1")).expect("open");
        assert_eq!(bus.open_addresses(), vec![Address::robot("r1")]);
        drop(rx);
        assert!(bus.open_addresses().is_empty());
        assert!(format!("{bus:?}").contains("InProcessBus"));
    }
}
