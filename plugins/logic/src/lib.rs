//! Plain-Rust logic of the guest plugins, unit-tested natively and reused by the guests.
//!
//! # Layout
//!
//! (filled in by the crate's owner)
