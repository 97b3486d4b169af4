//! Sandboxed WebAssembly plugin runtime (wasmtime): triggers and skills.
//!
//! # Layout
//!
//! (filled in by the crate's owner)
