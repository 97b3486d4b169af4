//! Hot deploy from a directory: every `<name>.wasm` created or renamed into
//! the directory is deployed as plugin `<name>`. Publish files by writing a
//! temporary name (not ending in `.wasm`) and renaming; events are debounced.
//! A file that fails to deploy (garbage, wrong world) keeps the old version.

use std::path::{Path, PathBuf};
use std::sync::Arc;
use std::time::Duration;

use notify_debouncer_full::notify::{EventKind, RecommendedWatcher, RecursiveMode};
use notify_debouncer_full::{DebounceEventResult, Debouncer, RecommendedCache, new_debouncer};

use crate::error::WatchError;
use crate::registry::Registry;

/// Debounce window of file events.
pub const DEBOUNCE: Duration = Duration::from_millis(100);

/// Watches a plugin directory while alive.
pub struct DirectoryWatcher {
    dir: PathBuf,
    _debouncer: Debouncer<RecommendedWatcher, RecommendedCache>,
}

impl std::fmt::Debug for DirectoryWatcher {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("DirectoryWatcher")
            .field("dir", &self.dir)
            .finish_non_exhaustive()
    }
}

/// The plugin name of a published component file, if it is one.
fn plugin_name(path: &Path) -> Option<&str> {
    if path.extension()? != "wasm" {
        return None;
    }
    path.file_stem()?.to_str()
}

fn deploy_file(registry: &Registry, path: &Path) {
    let Some(name) = plugin_name(path) else {
        return;
    };
    match std::fs::read(path) {
        Ok(bytes) => {
            // Outcome is logged and published by `deploy`.
            let _ = registry.deploy(name, &bytes);
        }
        Err(e) => tracing::debug!(file = %path.display(), "not deployed: {e}"),
    }
}

impl Registry {
    /// Deploys every `*.wasm` already in `dir`, then every one published later,
    /// until the returned watcher is dropped.
    pub fn watch(self: &Arc<Self>, dir: &Path) -> Result<DirectoryWatcher, WatchError> {
        let watch = |source| WatchError::Watch {
            dir: dir.to_path_buf(),
            source,
        };
        let registry = self.clone();
        let mut debouncer =
            new_debouncer(
                DEBOUNCE,
                None,
                move |result: DebounceEventResult| match result {
                    Ok(events) => {
                        for event in events {
                            let relevant =
                                matches!(event.kind, EventKind::Create(_) | EventKind::Modify(_));
                            if relevant {
                                for path in &event.paths {
                                    deploy_file(&registry, path);
                                }
                            }
                        }
                    }
                    Err(errors) => {
                        for e in errors {
                            tracing::warn!("plugin directory watch error: {e}");
                        }
                    }
                },
            )
            .map_err(watch)?;
        debouncer
            .watch(dir, RecursiveMode::NonRecursive)
            .map_err(watch)?;
        let mut existing: Vec<PathBuf> = std::fs::read_dir(dir)
            .map_err(|source| WatchError::Read {
                dir: dir.to_path_buf(),
                source,
            })?
            .filter_map(|e| e.ok().map(|e| e.path()))
            .filter(|p| plugin_name(p).is_some())
            .collect();
        existing.sort();
        for path in existing {
            deploy_file(self, &path);
        }
        Ok(DirectoryWatcher {
            dir: dir.to_path_buf(),
            _debouncer: debouncer,
        })
    }
}
