//! A fixed-size line of text that can live in shared memory: an event's
//! reason or other party.

use iceoryx2::prelude::ZeroCopySend;

/// Capacity of a [`Detail`] in bytes.
pub const DETAIL_CAPACITY: usize = 119;

/// A UTF-8 text of at most [`DETAIL_CAPACITY`] bytes (an event's reason, e.g.
/// `locked_drawer is open, not closed`, or the other party), stored inline so
/// that payloads stay `#[repr(C)]` and fixed-size. Longer text is cut at a
/// character boundary.
#[repr(C)]
#[derive(Clone, Copy, PartialEq, Eq, Hash, ZeroCopySend)]
pub struct Detail {
    len: u8,
    bytes: [u8; DETAIL_CAPACITY],
}

impl Default for Detail {
    fn default() -> Self {
        Self::EMPTY
    }
}

impl Detail {
    /// The empty text.
    pub const EMPTY: Detail = Detail {
        len: 0,
        bytes: [0; DETAIL_CAPACITY],
    };

    /// `text`, cut at the last character boundary within [`DETAIL_CAPACITY`]
    /// bytes when it is longer.
    pub fn new(text: &str) -> Self {
        let mut end = text.len().min(DETAIL_CAPACITY);
        while !text.is_char_boundary(end) {
            end -= 1;
        }
        let mut bytes = [0; DETAIL_CAPACITY];
        bytes[..end].copy_from_slice(&text.as_bytes()[..end]);
        Self {
            len: end as u8,
            bytes,
        }
    }

    /// The text (empty if the bytes were corrupted into invalid UTF-8).
    pub fn as_str(&self) -> &str {
        let len = usize::from(self.len).min(DETAIL_CAPACITY);
        std::str::from_utf8(&self.bytes[..len]).unwrap_or("")
    }

    /// Whether the text is empty.
    pub fn is_empty(&self) -> bool {
        self.len == 0
    }
}

impl std::fmt::Debug for Detail {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{:?}", self.as_str())
    }
}

impl std::fmt::Display for Detail {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.as_str())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn round_trips_and_cuts_long_text_at_a_character_boundary() {
        let reason = "locked_drawer is open, not closed";
        assert_eq!(Detail::new(reason).as_str(), reason);
        assert_eq!(
            Detail::new(&"x".repeat(200)).as_str().len(),
            DETAIL_CAPACITY
        );
        // 'ü' is two bytes: a cut never splits it.
        let text = format!("{}ü", "x".repeat(DETAIL_CAPACITY - 1));
        assert_eq!(Detail::new(&text).as_str(), "x".repeat(DETAIL_CAPACITY - 1));
        assert!(Detail::default().is_empty());
    }
}
