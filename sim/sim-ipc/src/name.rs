//! A fixed-size identifier that can live in shared memory.

use iceoryx2::prelude::ZeroCopySend;

/// Capacity of a [`Name`] in bytes.
pub const NAME_CAPACITY: usize = 31;

/// A UTF-8 identifier of at most 31 bytes (robot id, person id, place name),
/// stored inline so that payloads stay `#[repr(C)]` and fixed-size.
#[repr(C)]
#[derive(Clone, Copy, PartialEq, Eq, Hash, ZeroCopySend)]
pub struct Name {
    len: u8,
    bytes: [u8; NAME_CAPACITY],
}

impl Default for Name {
    fn default() -> Self {
        Self::EMPTY
    }
}

impl Name {
    /// The empty name.
    pub const EMPTY: Name = Name {
        len: 0,
        bytes: [0; NAME_CAPACITY],
    };

    /// The name, or `None` when `text` is longer than 31 bytes.
    pub fn new(text: &str) -> Option<Self> {
        if text.len() > NAME_CAPACITY {
            return None;
        }
        let mut bytes = [0; NAME_CAPACITY];
        bytes[..text.len()].copy_from_slice(text.as_bytes());
        Some(Self {
            len: text.len() as u8,
            bytes,
        })
    }

    /// The text (empty if the bytes were corrupted into invalid UTF-8).
    pub fn as_str(&self) -> &str {
        let len = usize::from(self.len).min(NAME_CAPACITY);
        std::str::from_utf8(&self.bytes[..len]).unwrap_or("")
    }

    /// Whether the name is empty.
    pub fn is_empty(&self) -> bool {
        self.len == 0
    }
}

impl std::fmt::Debug for Name {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{:?}", self.as_str())
    }
}

impl std::fmt::Display for Name {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.as_str())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn round_trips_and_rejects_long_text() {
        let name = Name::new("turtlebot1").expect("short");
        assert_eq!(name.as_str(), "turtlebot1");
        assert!(Name::new(&"x".repeat(32)).is_none());
        assert!(Name::default().is_empty());
    }
}
