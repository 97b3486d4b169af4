//! The on-disk cache of compiled components (AOT). An entry is keyed by the
//! SHA-256 of the component and a hash of the engine's compiler settings, and
//! carries a checksum of its own bytes: a corrupted entry, or one wasmtime
//! rejects as made by another engine, is recompiled and rewritten, never trusted.

use std::fs;
use std::hash::{Hash, Hasher};
use std::path::{Path, PathBuf};

use sha2::{Digest, Sha256};
use wasmtime::Engine;
use wasmtime::component::Component;

use crate::error::HostError;

/// Lower-case hex of bytes.
pub(crate) fn hex(bytes: &[u8]) -> String {
    bytes.iter().map(|b| format!("{b:02x}")).collect()
}

/// SHA-256 of `bytes`, hex.
pub(crate) fn content_hash(bytes: &[u8]) -> String {
    hex(&Sha256::digest(bytes))
}

/// 32 bytes derived from a content hash (the seed of a plugin's WASI randomness).
pub(crate) fn seed(hash: &str) -> [u8; 32] {
    Sha256::digest(hash.as_bytes()).into()
}

/// Feeds `Hash` output into SHA-256 (std's hashers are not stable across builds).
struct ShaHasher(Sha256);

impl Hasher for ShaHasher {
    fn finish(&self) -> u64 {
        let digest = self.0.clone().finalize();
        u64::from_le_bytes([
            digest[0], digest[1], digest[2], digest[3], digest[4], digest[5], digest[6], digest[7],
        ])
    }
    fn write(&mut self, bytes: &[u8]) {
        self.0.update(bytes);
    }
}

/// A cache directory for one engine configuration.
#[derive(Debug)]
pub(crate) struct Cache {
    dir: PathBuf,
    engine_key: String,
}

impl Cache {
    /// Opens (creating) `dir`; `settings` names host settings that change the code.
    pub(crate) fn open(dir: &Path, engine: &Engine, settings: &str) -> Result<Self, HostError> {
        fs::create_dir_all(dir).map_err(|source| HostError::Cache {
            dir: dir.to_path_buf(),
            source,
        })?;
        let mut hasher = ShaHasher(Sha256::new());
        engine.precompile_compatibility_hash().hash(&mut hasher);
        settings.hash(&mut hasher);
        let engine_key = hex(&hasher.0.finalize()[..8]);
        Ok(Self {
            dir: dir.to_path_buf(),
            engine_key,
        })
    }

    /// The entry file of a component.
    pub(crate) fn entry(&self, hash: &str) -> PathBuf {
        self.dir.join(format!("{hash}-{}.cwasm", self.engine_key))
    }

    /// The cached component, if a sound entry exists.
    pub(crate) fn load(&self, engine: &Engine, hash: &str) -> Option<Component> {
        let path = self.entry(hash);
        let data = fs::read(&path).ok()?;
        if data.len() < 32 || Sha256::digest(&data[32..]).as_slice() != &data[..32] {
            tracing::warn!(entry = %path.display(), "corrupted plugin cache entry; recompiling");
            return None;
        }
        // SAFETY: `deserialize` runs the machine code in the file. The entry was
        // written by `store` below (checksum verified above, so it is the bytes
        // this host serialized), under a key derived from the engine's
        // compatibility hash; wasmtime additionally checks its own version and
        // configuration header and errors out on any mismatch.
        #[allow(unsafe_code)]
        let loaded = unsafe { Component::deserialize(engine, &data[32..]) };
        match loaded {
            Ok(component) => Some(component),
            Err(e) => {
                tracing::warn!(entry = %path.display(), "stale plugin cache entry ({e}); recompiling");
                None
            }
        }
    }

    /// Writes the compiled component (temp file + rename, so readers never
    /// see half an entry). A failure is only worth a warning: the plugin runs
    /// from memory and is compiled again next time.
    pub(crate) fn store(&self, hash: &str, component: &Component) -> Result<(), String> {
        let code = component
            .serialize()
            .map_err(|e| format!("cannot serialize a compiled plugin: {e}"))?;
        let mut data = Sha256::digest(&code).to_vec();
        data.extend_from_slice(&code);
        let path = self.entry(hash);
        // Unique per process and per write: two threads of one process (the
        // experiment's workers) may store the same entry at once.
        static WRITES: std::sync::atomic::AtomicU64 = std::sync::atomic::AtomicU64::new(0);
        let write = WRITES.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
        let tmp = path.with_extension(format!("tmp{}-{write}", std::process::id()));
        fs::write(&tmp, &data)
            .and_then(|()| fs::rename(&tmp, &path))
            .map_err(|e| {
                format!(
                    "cannot write the plugin cache entry {}: {e}",
                    path.display()
                )
            })
    }
}
