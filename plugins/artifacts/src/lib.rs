//! Builds the guest plugins in plugins/guests to wasm32-wasip2 components and exposes their paths.
//!
//! `build.rs` runs `cargo build --target wasm32-wasip2 --release` on the guest
//! workspace (its own target directory under OUT_DIR) whenever a guest, the
//! plugin logic or the WIT changes, and generates the list below. Test suites
//! use the `foreach_trigger!`, `foreach_skill!` and `foreach_fault!` macros to
//! get one test per plugin: a plugin added without its test fails the build.
//!
//! # Layout
//!
//! - `build.rs` — builds the guests, copies `OUT_DIR/components/<name>.wasm`,
//!   writes `OUT_DIR/plugins.rs`, which embeds every component's bytes.
//! - this file — [`Plugin`], [`Kind`], [`PLUGINS`], [`by_name`] and the
//!   generated `foreach_*!` macros.

use std::path::Path;

/// What a plugin is for.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Kind {
    /// A trigger function (world `trigger`), from `plugins/guests/triggers`.
    Trigger,
    /// A skill (world `skill`), from `plugins/guests/skills`.
    Skill,
    /// A misbehaving plugin for the fault tests, from `plugins/guests/faults`.
    Fault,
}

/// One built component.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Plugin {
    /// The plugin's name, e.g. `trigger-bedridden-alone`.
    pub name: &'static str,
    /// What the plugin is for.
    pub kind: Kind,
    /// Absolute path of the component file (`<name>.wasm`) where it was
    /// built; gone after `cargo install` or a `cargo clean`.
    pub path: &'static str,
    /// The component's bytes, embedded in the binary at build time.
    pub embedded: &'static [u8],
}

impl Plugin {
    /// The component file's path.
    pub fn path(&self) -> &'static Path {
        Path::new(self.path)
    }

    /// The component's bytes (embedded, so an installed binary has them
    /// without the build directory).
    pub fn bytes(&self) -> std::io::Result<Vec<u8>> {
        Ok(self.embedded.to_vec())
    }
}

include!(concat!(env!("OUT_DIR"), "/plugins.rs"));

/// The plugin called `name`.
pub fn by_name(name: &str) -> Option<&'static Plugin> {
    PLUGINS.iter().find(|p| p.name == name)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_plugin_is_a_component_file() {
        assert!(PLUGINS.len() >= 14, "{PLUGINS:?}");
        for plugin in PLUGINS {
            let bytes = plugin.bytes().expect("component bytes are embedded");
            // A component (not a core module): magic, then version 0x0d, layer 0x01.
            assert_eq!(&bytes[..8], b"\0asm\x0d\0\x01\0", "{}", plugin.name);
        }
        assert_eq!(by_name("skill-navigate").map(|p| p.kind), Some(Kind::Skill));
    }
}
