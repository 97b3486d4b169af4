//! Deterministic rapier2d simulation of the hospital world.
//!
//! # Layout
//!
//! (filled in by the crate's owner)
