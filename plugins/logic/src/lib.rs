//! Plain-Rust logic of the guest plugins, unit-tested natively and reused by the guests.
//!
//! Every trigger and skill in `plugins/guests` is a thin `Guest` impl that
//! converts the WIT types and calls into this crate. The same functions run
//! natively as the baseline of `adaptask bench plugins` (`trigger_native_us`).
//!
//! # Layout
//!
//! - [`env`] — the plain types and the [`env::TriggerEnv`] / [`env::SkillEnv`]
//!   traits the logic reads the world through (the guests implement them over
//!   the WIT imports, tests over plain data).
//! - [`params`] — looking up named parameters with clear errors.
//! - [`clinical`] — the clinical-record key convention and mobility values.
//! - [`triggers`] — the three food-delivery trigger functions.
//! - [`skills`] — one state machine per skill plugin, behind [`skills::SkillLogic`].

pub mod clinical;
pub mod env;
pub mod params;
pub mod skills;
pub mod triggers;
