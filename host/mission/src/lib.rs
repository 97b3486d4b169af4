//! Adaptable iHTN missions: the model, mission-folder parsing and validation,
//! coalition formation and local-plan synthesis.
//!
//! # Layout
//!
//! - [`map`] — the environment descriptor (places, routes, walls, rooms).
//!
//! This crate depends on no runtime crate (no wasmtime, tokio, iceoryx2, rapier).

pub mod map;
