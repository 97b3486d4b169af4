//! [`PluginCatalog`]: the component bytes the coordinator can hand out, by
//! name and by content hash, with a version number per distinct content.

use std::collections::BTreeMap;
use std::sync::Arc;

use serde::{Deserialize, Serialize};
use sha2::{Digest, Sha256};

/// One version of a plugin in the catalog.
#[derive(Debug, Clone, PartialEq, Eq, PartialOrd, Ord, Serialize, Deserialize)]
pub struct CatalogEntry {
    /// Plugin name (as `skills.yaml` or an alternative's trigger names it).
    pub name: String,
    /// 1, 2, … : raised each time the name gets different bytes.
    pub version: u32,
    /// SHA-256 of the component, lower-case hex.
    pub sha256: String,
}

/// Plugin name → its versions (component bytes), newest last.
///
/// Versions are never dropped: a robot that holds an older version can still
/// fetch it by hash. Cloning is cheap (the bytes are shared).
#[derive(Debug, Clone, Default)]
pub struct PluginCatalog {
    by_name: BTreeMap<String, Vec<CatalogEntry>>,
    /// SHA-256 → bytes.
    bytes: BTreeMap<String, Arc<[u8]>>,
}

/// SHA-256 of `bytes`, lower-case hex.
pub fn sha256_hex(bytes: &[u8]) -> String {
    use std::fmt::Write;
    let digest = Sha256::digest(bytes);
    let mut hex = String::with_capacity(64);
    for byte in digest {
        // Writing to a String cannot fail.
        let _ = write!(hex, "{byte:02x}");
    }
    hex
}

impl PluginCatalog {
    /// An empty catalog.
    pub fn new() -> Self {
        Self::default()
    }

    /// Adds `bytes` under `name`. The same bytes as the newest version are a
    /// no-op (that version is returned); other bytes become the next version.
    pub fn add(&mut self, name: &str, bytes: impl Into<Arc<[u8]>>) -> CatalogEntry {
        let bytes: Arc<[u8]> = bytes.into();
        let sha256 = sha256_hex(&bytes);
        let versions = self.by_name.entry(name.to_string()).or_default();
        if let Some(latest) = versions.last()
            && latest.sha256 == sha256
        {
            return latest.clone();
        }
        let entry = CatalogEntry {
            name: name.to_string(),
            version: versions.last().map_or(1, |v| v.version + 1),
            sha256: sha256.clone(),
        };
        versions.push(entry.clone());
        self.bytes.entry(sha256).or_insert(bytes);
        entry
    }

    /// The newest version of `name`.
    pub fn latest(&self, name: &str) -> Option<&CatalogEntry> {
        self.by_name.get(name).and_then(|v| v.last())
    }

    /// The newest version of `name` and its bytes.
    pub fn get(&self, name: &str) -> Option<(&CatalogEntry, &[u8])> {
        let entry = self.latest(name)?;
        Some((entry, self.bytes.get(&entry.sha256)?))
    }

    /// The bytes whose SHA-256 is `sha256` (lower-case hex).
    pub fn bytes_of(&self, sha256: &str) -> Option<&[u8]> {
        self.bytes.get(sha256).map(|b| &b[..])
    }

    /// The newest entry with content `sha256`, and its bytes.
    pub fn by_sha256(&self, sha256: &str) -> Option<(&CatalogEntry, &[u8])> {
        let bytes = self.bytes.get(sha256)?;
        let entry = self
            .by_name
            .values()
            .flatten()
            .filter(|e| e.sha256 == sha256)
            .max_by_key(|e| e.version)?;
        Some((entry, bytes))
    }

    /// Every version of `name`, oldest first (empty if unknown).
    pub fn versions(&self, name: &str) -> &[CatalogEntry] {
        self.by_name.get(name).map_or(&[], Vec::as_slice)
    }

    /// The newest version of every plugin, by name.
    pub fn latest_all(&self) -> impl Iterator<Item = &CatalogEntry> {
        self.by_name.values().filter_map(|v| v.last())
    }

    /// Whether the catalog holds no plugin.
    pub fn is_empty(&self) -> bool {
        self.by_name.is_empty()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn versions_rise_on_new_content_only() {
        let mut catalog = PluginCatalog::new();
        let v1 = catalog.add("p", b"one".to_vec());
        assert_eq!(v1.version, 1);
        assert_eq!(catalog.add("p", b"one".to_vec()), v1);
        let v2 = catalog.add("p", b"two".to_vec());
        assert_eq!(v2.version, 2);
        assert_eq!(catalog.latest("p"), Some(&v2));
        assert_eq!(catalog.versions("p").len(), 2);
        assert_eq!(catalog.bytes_of(&v1.sha256), Some(&b"one"[..]));
        assert_eq!(
            catalog.by_sha256(&v2.sha256).map(|(e, _)| e.version),
            Some(2)
        );
        // Back to the first bytes: a new version with the old hash.
        let v3 = catalog.add("p", b"one".to_vec());
        assert_eq!((v3.version, &v3.sha256), (3, &v1.sha256));
        assert_eq!(
            catalog.by_sha256(&v1.sha256).map(|(e, _)| e.version),
            Some(3)
        );
    }

    #[test]
    fn sha256_is_lower_case_hex() {
        assert_eq!(
            sha256_hex(b"abc"),
            "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad"
        );
    }
}
