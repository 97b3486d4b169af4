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
//! - [`people`] — the kinds of people perception names.
//! - [`triggers`] — the three food-delivery trigger functions.
//! - [`rules`] — generic trigger rules (the record, people of a kind in a
//!   room, object states, knowledge flags) and the catalogue's trigger
//!   functions built from them ([`rules::plugins`]).
//! - [`skills`] — one state machine per skill plugin, behind
//!   [`skills::SkillLogic`], and the generic building blocks they share.

pub mod clinical;
pub mod env;
pub mod params;
pub mod people;
pub mod rules;
pub mod skills;
pub mod triggers;
