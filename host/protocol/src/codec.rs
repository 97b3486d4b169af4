//! The versioned binary codec: a 4-byte header (`b"AT"` + protocol version,
//! u16 little endian) followed by the postcard encoding of a [`Message`].
//! Decoding any byte string returns a message or an error, never panics.

use crate::message::Message;

/// The protocol version this build speaks.
pub const PROTOCOL_VERSION: u32 = 1;
