//! The bus: every participant gets an [`Endpoint`] that sends a [`Message`]
//! to any [`Address`] and receives what is sent to its own.
//!
//! The shape is that of a keyed publish/subscribe transport (one topic per
//! address), so iceoryx2 (one host) and a network transport such as Zenoh
//! (key expressions `…/<address>`) implement it without any change in the
//! coordinator or robot code. Delivery is in order per sender and receiver;
//! a message to an address nobody has opened yet is reported, not kept
//! ([`BusError::NoReceiver`]): senders that may start first (a robot's hello)
//! repeat until answered.

use std::time::Duration;

use crate::codec::CodecError;
use crate::message::{Address, Message};

/// Why a bus operation failed.
#[derive(Debug, thiserror::Error)]
pub enum BusError {
    /// Nobody has opened the destination's endpoint (yet).
    #[error("nobody listens at `{0}` (yet)")]
    NoReceiver(Address),
    /// The endpoint of this address is already open.
    #[error("the endpoint of `{0}` is already open")]
    AddressInUse(Address),
    /// A received message could not be decoded.
    #[error("a message to `{address}` could not be decoded: {source}")]
    Decode {
        /// The receiving address.
        address: Address,
        /// What was wrong.
        #[source]
        source: CodecError,
    },
    /// The message is larger than the transport takes.
    #[error("a message of {bytes} bytes is larger than the bus takes ({max} bytes)")]
    TooLarge {
        /// Its encoded size.
        bytes: usize,
        /// The largest size.
        max: usize,
    },
    /// The backend failed.
    #[error("bus backend: {0}")]
    Backend(String),
}

/// A transport that opens endpoints.
pub trait Bus: Send + Sync {
    /// Opens the endpoint of `address`: from now on messages to it are kept
    /// until received.
    fn open(&self, address: &Address) -> Result<Box<dyn Endpoint>, BusError>;
}

/// One participant's end of the bus. An endpoint is used by one thread.
pub trait Endpoint {
    /// This endpoint's address.
    fn address(&self) -> &Address;
    /// Sends `message` to `to`.
    fn send(&mut self, to: &Address, message: &Message) -> Result<(), BusError>;
    /// The next message received, if any, without blocking.
    fn try_receive(&mut self) -> Result<Option<Message>, BusError>;
    /// The next message, blocking until one arrives or `timeout` passes
    /// (woken by the transport, never busy-polling).
    fn receive_timeout(&mut self, timeout: Duration) -> Result<Option<Message>, BusError>;
}
