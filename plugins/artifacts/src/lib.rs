//! Builds the guest plugins in plugins/guests to wasm32-wasip2 components and exposes their paths.
//!
//! # Layout
//!
//! (filled in by the crate's owner)
