//! Plugin projects and a mission folder's own plugins.
//!
//! `adaptask plugin new` scaffolds a Rust or Python project from the
//! templates and the WIT this crate embeds; `adaptask plugin build` builds it
//! into `<project>/build/<name>.wasm` (cargo, or componentize-py at its
//! pinned version) with a stamp of the sources it was built from. A mission
//! folder's `plugins/` holds components and such projects
//! ([`load_folder_plugins`]): `check`, `plan`, `run` and `experiment` load
//! them beside the shipped plugins, building a project first when its
//! component is missing or older than its sources.
//!
//! # Layout
//!
//! - [`error`] — [`SdkError`].
//! - [`embedded`] — the WIT package and the templates the binary carries.
//! - [`manifest`] — `adaptask.toml`: name, world, language, `overrides`.
//! - [`scaffold`] — `plugin new`.
//! - [`compile`] — `plugin build`: cargo or componentize-py, staged then published.
//! - [`python`] — componentize-py at its pinned version, installed once.
//! - [`stamp`] — whether a component is current: the hash of its sources.
//! - [`folder`] — the plugins of a mission folder's `plugins/`.

pub mod compile;
pub mod embedded;
pub mod error;
pub mod folder;
pub mod manifest;
pub mod python;
pub mod scaffold;
pub mod stamp;

pub use compile::{BuildOptions, Built, build, build_staged};
pub use error::SdkError;
pub use folder::{
    BuildNotice, BuildReason, FolderPlugin, Origin, PLUGINS_DIR, load_folder_plugins,
};
pub use manifest::{Lang, Manifest};
