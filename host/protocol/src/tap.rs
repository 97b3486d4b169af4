//! [`Tap`]: copies of the messages sent through the endpoints it wraps, for
//! a recorder to take (`adaptask run --trace run.mcap`).
//!
//! A tap is off until [`Tap::set_on`]: while off, a wrapped endpoint sends
//! as the endpoint it wraps and keeps nothing. Only sends that succeed are
//! kept, in the order they were made.

use std::sync::{Arc, Mutex, MutexGuard, PoisonError};
use std::time::Duration;

use crate::bus::{BusError, Endpoint};
use crate::message::{Address, Message};

/// One message a tapped endpoint sent.
#[derive(Debug, Clone, PartialEq)]
pub struct Tapped {
    /// The sender.
    pub from: Address,
    /// The receiver.
    pub to: Address,
    /// What was sent.
    pub message: Message,
}

#[derive(Debug, Default)]
struct TapState {
    on: bool,
    seen: Vec<Tapped>,
}

/// Shared by the endpoints it wraps: cheap to clone (clones share what was kept).
#[derive(Debug, Clone, Default)]
pub struct Tap {
    state: Arc<Mutex<TapState>>,
}

impl Tap {
    /// A tap that is off and has kept nothing.
    pub fn new() -> Self {
        Self::default()
    }

    fn lock(&self) -> MutexGuard<'_, TapState> {
        // Every operation is one push, drain or flag write: a poisoned lock is consistent.
        self.state.lock().unwrap_or_else(PoisonError::into_inner)
    }

    /// Starts (`true`) or stops (`false`) keeping the messages sent.
    pub fn set_on(&self, on: bool) {
        self.lock().on = on;
    }

    /// Whether the tap keeps the messages sent.
    pub fn is_on(&self) -> bool {
        self.lock().on
    }

    /// The messages kept since the last call, oldest first.
    pub fn take(&self) -> Vec<Tapped> {
        std::mem::take(&mut self.lock().seen)
    }

    /// `endpoint`, whose sends this tap sees.
    pub fn wrap(&self, endpoint: Box<dyn Endpoint>) -> Box<dyn Endpoint> {
        Box::new(TapEndpoint {
            inner: endpoint,
            tap: self.clone(),
        })
    }
}

/// An endpoint whose successful sends are copied into its tap.
struct TapEndpoint {
    inner: Box<dyn Endpoint>,
    tap: Tap,
}

impl Endpoint for TapEndpoint {
    fn address(&self) -> &Address {
        self.inner.address()
    }

    fn send(&mut self, to: &Address, message: &Message) -> Result<(), BusError> {
        self.inner.send(to, message)?;
        let mut state = self.tap.lock();
        if state.on {
            state.seen.push(Tapped {
                from: self.inner.address().clone(),
                to: to.clone(),
                message: message.clone(),
            });
        }
        Ok(())
    }

    fn try_receive(&mut self) -> Result<Option<Message>, BusError> {
        self.inner.try_receive()
    }

    fn receive_timeout(&mut self, timeout: Duration) -> Result<Option<Message>, BusError> {
        self.inner.receive_timeout(timeout)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::robot_to_robot::RobotToRobot;
    use crate::{Bus, InProcessBus};

    fn choice() -> Message {
        Message::RobotToRobot(RobotToRobot::Choice {
            mission: "m".into(),
            task: "t".into(),
            alternative: "x".into(),
            from: "a".into(),
        })
    }

    #[test]
    fn a_tap_keeps_the_sends_only_while_on_and_passes_them_on() {
        let bus = InProcessBus::new();
        let tap = Tap::new();
        let mut a = tap.wrap(bus.open(&Address::robot("a")).expect("open a"));
        let mut b = bus.open(&Address::robot("b")).expect("open b");
        a.send(&Address::robot("b"), &choice()).expect("send");
        assert!(tap.take().is_empty(), "off: nothing kept");
        tap.set_on(true);
        a.send(&Address::robot("b"), &choice()).expect("send");
        let kept = tap.take();
        assert_eq!(kept.len(), 1);
        assert_eq!(kept[0].from, Address::robot("a"));
        assert_eq!(kept[0].to, Address::robot("b"));
        assert_eq!(kept[0].message, choice());
        assert!(tap.take().is_empty(), "taken once");
        assert_eq!(b.try_receive().expect("receive"), Some(choice()));
        assert_eq!(b.try_receive().expect("receive"), Some(choice()));
    }
}
