//! `adaptask run --watch`: alternatives and plugins added to, changed in or
//! removed from the mission folder while the run goes on are deployed into
//! it (or retracted), through the same deploy path as `adaptask deploy`.
//!
//! Watched: `<mission>/alternatives/*.yaml`, `<mission>/plugins/*.wasm`
//! (components named by their file stem) and the published components of
//! the plugin projects in `plugins/` (`plugins/<project>/build/<name>.wasm`,
//! which `adaptask plugin build` publishes once it passed its check; the
//! watch never builds, so a run's ticks do not wait for a compiler). A
//! changed alternative is deployed (added, or updated when its name exists)
//! with every component of `plugins/`; a changed component redeploys the
//! alternatives whose trigger names it; a removed alternative file
//! retracts it. Events are debounced; publish files by writing a temporary
//! name and renaming.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::sync::mpsc::{Receiver, channel};
use std::time::Duration;

use adaptask_coordinator::{Coordinator, DeployRequest};
use notify_debouncer_full::notify::{EventKind, RecommendedWatcher, RecursiveMode};
use notify_debouncer_full::{DebounceEventResult, Debouncer, RecommendedCache, new_debouncer};

use crate::error::RunError;

/// Debounce window of file events.
pub const DEBOUNCE: Duration = Duration::from_millis(200);

/// What changed in the mission folder.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum FolderChange {
    /// An alternative file was created or changed.
    Alternative(PathBuf),
    /// An alternative file was removed.
    AlternativeRemoved(PathBuf),
    /// A plugin component was created or changed.
    Plugin(PathBuf),
}

/// Watches a mission folder while alive.
pub struct FolderWatch {
    mission_dir: PathBuf,
    changes: Receiver<FolderChange>,
    /// Alternative file → the alternative's name, for retracting removed files.
    names: BTreeMap<PathBuf, String>,
    _debouncer: Debouncer<RecommendedWatcher, RecommendedCache>,
}

impl std::fmt::Debug for FolderWatch {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("FolderWatch")
            .field("mission_dir", &self.mission_dir)
            .finish_non_exhaustive()
    }
}

fn classify(path: &Path, removed: bool) -> Option<FolderChange> {
    let parent = path.parent()?;
    let dir = parent.file_name()?.to_str()?;
    let ext = path.extension()?.to_str()?;
    // plugins/<project>/build/<name>.wasm: a project's published component.
    let in_project_build = dir == "build"
        && parent
            .parent()
            .and_then(Path::parent)
            .and_then(Path::file_name)
            .is_some_and(|n| n == adaptask_plugin_sdk::PLUGINS_DIR);
    if in_project_build && ext == "wasm" && !removed {
        return Some(FolderChange::Plugin(path.to_path_buf()));
    }
    match (dir, ext, removed) {
        ("alternatives", "yaml", false) => Some(FolderChange::Alternative(path.to_path_buf())),
        ("alternatives", "yaml", true) => {
            Some(FolderChange::AlternativeRemoved(path.to_path_buf()))
        }
        ("plugins", "wasm", false) => Some(FolderChange::Plugin(path.to_path_buf())),
        _ => None,
    }
}

/// The components of the mission folder's `plugins/` as they are now: its
/// `*.wasm` files and its projects' published components (none is built).
fn components(mission_dir: &Path) -> Vec<(String, Vec<u8>)> {
    adaptask_plugin_sdk::folder::published_components(mission_dir)
}

impl FolderWatch {
    /// Starts watching `mission_dir` (its `alternatives/` and, if it exists, `plugins/`).
    pub fn start(mission_dir: &Path, coordinator: &Coordinator) -> Result<Self, RunError> {
        let (tx, changes) = channel();
        let watch_error = |e: &dyn std::fmt::Display| {
            RunError::Process(format!("--watch {}: {e}", mission_dir.display()))
        };
        let mut debouncer = new_debouncer(DEBOUNCE, None, move |result: DebounceEventResult| {
            let Ok(events) = result else {
                return;
            };
            for event in events {
                let removed = matches!(event.kind, EventKind::Remove(_));
                let relevant =
                    removed || matches!(event.kind, EventKind::Create(_) | EventKind::Modify(_));
                if !relevant {
                    continue;
                }
                for path in &event.paths {
                    let removed = removed || !path.exists();
                    if let Some(change) = classify(path, removed) {
                        let _ = tx.send(change);
                    }
                }
            }
        })
        .map_err(|e| watch_error(&e))?;
        let mission_dir = std::path::absolute(mission_dir).map_err(|e| watch_error(&e))?;
        for (sub, mode) in [
            ("alternatives", RecursiveMode::NonRecursive),
            // Recursive: the projects' build/ folders.
            (adaptask_plugin_sdk::PLUGINS_DIR, RecursiveMode::Recursive),
        ] {
            let dir = mission_dir.join(sub);
            if dir.is_dir() {
                debouncer.watch(&dir, mode).map_err(|e| watch_error(&e))?;
            }
        }
        let names = coordinator
            .folder()
            .alternatives
            .iter()
            .filter_map(|a| {
                let file = std::path::absolute(&*a.loc.file).ok()?;
                Some((file, a.name.clone()))
            })
            .collect();
        tracing::info!(dir = %mission_dir.display(), "watching the mission folder for alternatives and plugins");
        Ok(Self {
            mission_dir,
            changes,
            names,
            _debouncer: debouncer,
        })
    }

    /// Applies every change seen since the last call to the running mission;
    /// returns how many there were.
    pub fn apply(&mut self, coordinator: &mut Coordinator) -> usize {
        let mut applied = 0;
        while let Ok(change) = self.changes.try_recv() {
            self.apply_one(coordinator, change);
            applied += 1;
        }
        applied
    }

    fn deploy(&mut self, coordinator: &mut Coordinator, path: &Path) {
        let yaml = match std::fs::read_to_string(path) {
            Ok(yaml) => yaml,
            Err(e) => {
                tracing::warn!("--watch: cannot read {}: {e}", path.display());
                return;
            }
        };
        let request = DeployRequest {
            path: path.to_path_buf(),
            yaml,
            plugins: components(&self.mission_dir),
        };
        match coordinator.deploy(request) {
            Ok(report) => {
                tracing::info!("--watch deployed {}: {report}", path.display());
                self.names
                    .insert(path.to_path_buf(), report.alternative.clone());
            }
            Err(e) => tracing::warn!("--watch: {} not deployed: {e}", path.display()),
        }
    }

    fn apply_one(&mut self, coordinator: &mut Coordinator, change: FolderChange) {
        match change {
            FolderChange::Alternative(path) => self.deploy(coordinator, &path),
            FolderChange::AlternativeRemoved(path) => {
                let Some(name) = self.names.remove(&path) else {
                    return;
                };
                match coordinator.retract(&name) {
                    Ok(report) => tracing::info!("--watch retracted `{name}`: {report}"),
                    Err(e) => tracing::warn!("--watch: `{name}` not retracted: {e}"),
                }
            }
            FolderChange::Plugin(path) => {
                let Some(stem) = path.file_stem().and_then(|s| s.to_str()) else {
                    return;
                };
                let users: Vec<PathBuf> = self
                    .names
                    .iter()
                    .filter(|(_, name)| {
                        coordinator
                            .folder()
                            .alternative(name)
                            .is_some_and(|a| a.trigger.plugin == stem)
                    })
                    .map(|(file, _)| file.clone())
                    .collect();
                for file in users {
                    self.deploy(coordinator, &file);
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn only_alternatives_and_components_count() {
        let alt = Path::new("/m/alternatives/a.yaml");
        assert_eq!(
            classify(alt, false),
            Some(FolderChange::Alternative(alt.into()))
        );
        assert_eq!(
            classify(alt, true),
            Some(FolderChange::AlternativeRemoved(alt.into()))
        );
        let wasm = Path::new("/m/plugins/t.wasm");
        assert_eq!(
            classify(wasm, false),
            Some(FolderChange::Plugin(wasm.into()))
        );
        assert_eq!(
            classify(Path::new("/m/alternatives/a.yaml.tmp"), false),
            None
        );
        assert_eq!(classify(Path::new("/m/mission.yaml"), false), None);
        let published = Path::new("/m/plugins/mine/build/trigger-mine.wasm");
        assert_eq!(
            classify(published, false),
            Some(FolderChange::Plugin(published.into()))
        );
        for ignored in [
            "/m/plugins/mine/build/.trigger-mine.wasm.building",
            "/m/plugins/mine/build/trigger-mine.wasm.stamp",
            "/m/plugins/mine/target/wasm32-wasip2/release/trigger_mine.wasm",
            "/m/plugins/mine/app.py",
        ] {
            assert_eq!(classify(Path::new(ignored), false), None, "{ignored}");
        }
    }
}
