//! iceoryx2 service names and zero-copy payloads shared by the simulator and robot hosts.
//!
//! # Layout
//!
//! (filled in by the crate's owner)
