//! End-to-end and cross-crate tests of adaptask.
//!
//! # Layout
//!
//! (filled in by the crate's owner)
