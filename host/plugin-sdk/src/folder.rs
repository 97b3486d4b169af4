//! A mission folder's own plugins: `<mission>/plugins/` holds components
//! (`*.wasm`, named by their file stem) and plugin projects (folders with an
//! `adaptask.toml`, Rust or Python, as `adaptask plugin new` makes them,
//! named by the manifest's `name`). A project whose component is missing or
//! older than its sources ([`stamp`](crate::stamp)) is built first, as
//! `adaptask plugin build` does; a current one is not rebuilt. Other files
//! and folders (a `README`, a Python library a project's `python_path`
//! names) are left alone.
//!
//! Problems are [`LoadErrors`] located where the plugin is named (a
//! project's `name`, else the component file), every one of them reported.

use std::path::{Path, PathBuf};
use std::sync::Arc;

use adaptask_mission::model::Loc;
use adaptask_mission::{ErrorKind, LoadError, LoadErrors};

use crate::compile::{self, BuildOptions};
use crate::error::SdkError;
use crate::manifest::{self, Lang};
use crate::stamp;

/// The folder of a mission that holds its plugins.
pub const PLUGINS_DIR: &str = "plugins";

/// The largest component file read from `plugins/` (a Python trigger is
/// about 18 MB).
pub const MAX_COMPONENT_BYTES: u64 = 256 << 20;

/// Where a plugin of the folder comes from.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Origin {
    /// A component file, `plugins/<name>.wasm`.
    Component,
    /// A plugin project, `plugins/<dir>/adaptask.toml`.
    Project {
        /// The language it is written in.
        lang: Lang,
        /// The world its manifest names.
        world: String,
    },
}

/// One plugin of a mission folder, with its component's bytes.
#[derive(Debug, Clone)]
pub struct FolderPlugin {
    /// Its name, as `skills.yaml` and alternatives name it.
    pub name: String,
    /// A component file or a project.
    pub origin: Origin,
    /// The component file or the project folder, below the mission folder.
    pub path: PathBuf,
    /// The component that is loaded.
    pub component: PathBuf,
    /// The component's bytes.
    pub bytes: Arc<[u8]>,
    /// The project's manifest says `overrides = true`: it replaces the
    /// shipped plugin of its name.
    pub overrides: bool,
    /// Where it is named.
    pub loc: Loc,
}

impl FolderPlugin {
    /// How to name it in a message: `plugins/x.wasm`, or the project's folder and language.
    pub fn describe(&self) -> String {
        match &self.origin {
            Origin::Component => format!("the component {}", self.path.display()),
            Origin::Project { lang, .. } => {
                format!("the {} project {}", lang.name(), self.path.display())
            }
        }
    }
}

/// Why a project is built before it is used.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum BuildReason {
    /// It has no component yet.
    NoComponent,
    /// Its sources changed since its component was built.
    SourcesChanged,
}

impl BuildReason {
    /// A few words for the progress line.
    pub fn describe(self) -> &'static str {
        match self {
            BuildReason::NoComponent => "no component yet",
            BuildReason::SourcesChanged => "its sources changed",
        }
    }
}

/// A build about to start, for the caller's progress line.
#[derive(Debug, Clone, Copy)]
pub struct BuildNotice<'a> {
    /// The plugin's name.
    pub name: &'a str,
    /// The project's language.
    pub lang: Lang,
    /// The project folder.
    pub dir: &'a Path,
    /// Why it is built.
    pub reason: BuildReason,
}

/// Everything found in `plugins/` before any build: a component or a project.
enum Entry {
    Component(PathBuf),
    Project(PathBuf),
}

/// The plugins of `mission_dir/plugins/` (none if there is no such folder),
/// sorted by path, each project built first if it is not current.
/// `notify` is told of each build before it starts.
pub fn load_folder_plugins(
    mission_dir: &Path,
    options: BuildOptions<'_>,
    notify: &mut dyn FnMut(&BuildNotice<'_>),
) -> Result<Vec<FolderPlugin>, LoadErrors> {
    let dir = mission_dir.join(PLUGINS_DIR);
    if !dir.is_dir() {
        return Ok(Vec::new());
    }
    let mut errors = Vec::new();
    let mut plugins: Vec<FolderPlugin> = Vec::new();
    for entry in entries(&dir).map_err(|e| one(file_loc(&dir), e))? {
        let loaded = match entry {
            Entry::Component(path) => component(&path),
            Entry::Project(path) => project(&path, options, notify),
        };
        match loaded {
            Ok(plugin) => {
                if let Some(first) = plugins.iter().find(|p| p.name == plugin.name) {
                    errors.push(LoadError {
                        loc: plugin.loc.clone(),
                        kind: ErrorKind::DuplicatePlugin {
                            name: plugin.name.clone(),
                            first: first.describe(),
                        },
                    });
                } else {
                    plugins.push(plugin);
                }
            }
            Err(error) => errors.push(error),
        }
    }
    if errors.is_empty() {
        Ok(plugins)
    } else {
        Err(LoadErrors(errors))
    }
}

/// The components of `mission_dir/plugins/` as they are, building nothing:
/// each `*.wasm` by its file stem, and each project's published
/// `build/<name>.wasm` (projects without one, and unreadable files, are
/// left out). What `run --watch` deploys with an alternative.
pub fn published_components(mission_dir: &Path) -> Vec<(String, Vec<u8>)> {
    let Ok(found) = entries(&mission_dir.join(PLUGINS_DIR)) else {
        return Vec::new();
    };
    found
        .into_iter()
        .filter_map(|entry| {
            let (name, file) = match entry {
                Entry::Component(path) => (path.file_stem()?.to_str()?.to_string(), path),
                Entry::Project(dir) => {
                    let manifest = manifest::read(&dir).ok()?;
                    let file = dir.join("build").join(format!("{}.wasm", manifest.name));
                    (manifest.name, file)
                }
            };
            let bytes = read_component(&file).ok()?;
            Some((name, bytes.to_vec()))
        })
        .collect()
}

/// The components and projects directly in `dir`, sorted by path.
fn entries(dir: &Path) -> Result<Vec<Entry>, String> {
    let read = std::fs::read_dir(dir).map_err(|e| format!("cannot read the folder: {e}"))?;
    let mut found = Vec::new();
    for entry in read {
        let path = entry
            .map_err(|e| format!("cannot read the folder: {e}"))?
            .path();
        if path.is_dir() {
            if path.join(manifest::FILE).is_file() {
                found.push(Entry::Project(path));
            }
        } else if path.extension().is_some_and(|x| x == "wasm") {
            found.push(Entry::Component(path));
        }
    }
    found.sort_by(|a, b| entry_path(a).cmp(entry_path(b)));
    Ok(found)
}

fn entry_path(entry: &Entry) -> &Path {
    match entry {
        Entry::Component(p) | Entry::Project(p) => p,
    }
}

/// A component file of `plugins/`.
fn component(path: &Path) -> Result<FolderPlugin, LoadError> {
    let loc = file_loc(path);
    let name = path
        .file_stem()
        .and_then(|s| s.to_str())
        .unwrap_or_default()
        .to_string();
    if let Err(message) = manifest::check_name(&name) {
        return Err(folder_error(
            loc,
            format!(
                "{message}; a component in plugins/ is named by its file stem: rename the file"
            ),
        ));
    }
    let bytes = read_component(path).map_err(|message| folder_error(loc.clone(), message))?;
    Ok(FolderPlugin {
        name,
        origin: Origin::Component,
        path: path.to_path_buf(),
        component: path.to_path_buf(),
        bytes,
        overrides: false,
        loc,
    })
}

/// A plugin project of `plugins/`, built first if its component is not current.
fn project(
    dir: &Path,
    options: BuildOptions<'_>,
    notify: &mut dyn FnMut(&BuildNotice<'_>),
) -> Result<FolderPlugin, LoadError> {
    let manifest_path = dir.join(manifest::FILE);
    let (manifest, (line, col)) = manifest::read_located(dir).map_err(|e| sdk_error(dir, e))?;
    let loc = Loc {
        file: manifest_path.to_string_lossy().into(),
        line,
        col,
    };
    if let Err(e) = crate::scaffold::kind_of(&manifest.world) {
        return Err(folder_error(loc, format!("`world`: {e}")));
    }
    let component = dir.join("build").join(format!("{}.wasm", manifest.name));
    let build_error = |e: SdkError| {
        folder_error(
            loc.clone(),
            format!(
                "building the {} plugin `{}` failed: {e}",
                manifest.lang.name(),
                manifest.name
            ),
        )
    };
    let reason = if !component.is_file() {
        Some(BuildReason::NoComponent)
    } else if !stamp::is_current(dir, &manifest, &component).map_err(build_error)? {
        Some(BuildReason::SourcesChanged)
    } else {
        None
    };
    if let Some(reason) = reason {
        // One build at a time per project (two `check`s of one mission).
        let build_dir = dir.join("build");
        std::fs::create_dir_all(&build_dir)
            .map_err(|e| build_error(SdkError::io("create", &build_dir)(e)))?;
        let lock_path = build_dir.join(".lock");
        let lock = std::fs::File::create(&lock_path)
            .map_err(|e| build_error(SdkError::io("create", &lock_path)(e)))?;
        lock.lock()
            .map_err(|e| build_error(SdkError::io("lock", &lock_path)(e)))?;
        // Another process may have built it while this one waited.
        if !stamp::is_current(dir, &manifest, &component).map_err(build_error)? {
            notify(&BuildNotice {
                name: &manifest.name,
                lang: manifest.lang,
                dir,
                reason,
            });
            let options = BuildOptions {
                quiet: true,
                ..options
            };
            compile::build(dir, &manifest, options).map_err(build_error)?;
        }
    }
    let bytes = read_component(&component).map_err(|message| folder_error(loc.clone(), message))?;
    Ok(FolderPlugin {
        name: manifest.name.clone(),
        origin: Origin::Project {
            lang: manifest.lang,
            world: manifest.world.clone(),
        },
        path: dir.to_path_buf(),
        component,
        bytes,
        overrides: manifest.overrides,
        loc,
    })
}

/// The bytes of a component file, within [`MAX_COMPONENT_BYTES`].
fn read_component(path: &Path) -> Result<Arc<[u8]>, String> {
    let size = std::fs::metadata(path)
        .map_err(|e| format!("cannot read {}: {e}", path.display()))?
        .len();
    if size > MAX_COMPONENT_BYTES {
        return Err(format!(
            "{} is {size} bytes; a plugin component may have at most {MAX_COMPONENT_BYTES}",
            path.display()
        ));
    }
    std::fs::read(path)
        .map(Arc::from)
        .map_err(|e| format!("cannot read {}: {e}", path.display()))
}

/// A project's manifest or build problem, located in its manifest.
fn sdk_error(dir: &Path, error: SdkError) -> LoadError {
    match error {
        SdkError::Manifest {
            path,
            line,
            col,
            message,
        } => folder_error(
            Loc {
                file: path.to_string_lossy().into(),
                line,
                col,
            },
            message,
        ),
        other => folder_error(file_loc(&dir.join(manifest::FILE)), other.to_string()),
    }
}

/// The location of a whole file (no line).
fn file_loc(path: &Path) -> Loc {
    Loc {
        file: path.to_string_lossy().into(),
        line: 0,
        col: 0,
    }
}

fn folder_error(loc: Loc, message: String) -> LoadError {
    LoadError {
        loc,
        kind: ErrorKind::FolderPlugin { message },
    }
}

fn one(loc: Loc, message: String) -> LoadErrors {
    LoadErrors(vec![folder_error(loc, message)])
}

#[cfg(test)]
mod tests {
    use super::*;

    const COMPONENT: &[u8] = b"\0asm\x0d\0\x01\0";

    fn mission() -> tempfile::TempDir {
        let dir = tempfile::tempdir().expect("temp dir");
        std::fs::create_dir_all(dir.path().join(PLUGINS_DIR)).expect("plugins/");
        dir
    }

    fn load(dir: &Path) -> Result<Vec<FolderPlugin>, LoadErrors> {
        load_folder_plugins(dir, BuildOptions::default(), &mut |_| {
            panic!("nothing to build")
        })
    }

    #[test]
    fn no_plugins_folder_is_no_plugins() {
        let dir = tempfile::tempdir().expect("temp dir");
        assert!(load(dir.path()).expect("loads").is_empty());
    }

    #[test]
    fn components_are_named_by_their_stem_and_other_files_are_ignored() {
        let dir = mission();
        let plugins = dir.path().join(PLUGINS_DIR);
        std::fs::write(plugins.join("trigger-b.wasm"), COMPONENT).expect("write");
        std::fs::write(plugins.join("skill-a.wasm"), COMPONENT).expect("write");
        std::fs::write(plugins.join("README.md"), "notes").expect("write");
        std::fs::create_dir_all(plugins.join("common")).expect("a library folder");
        let found = load(dir.path()).expect("loads");
        let names: Vec<&str> = found.iter().map(|p| p.name.as_str()).collect();
        assert_eq!(names, ["skill-a", "trigger-b"]);
        assert_eq!(&found[0].bytes[..], COMPONENT);
        assert_eq!(found[0].origin, Origin::Component);
    }

    #[test]
    fn a_current_project_is_not_rebuilt() {
        let dir = mission();
        let project = dir.path().join(PLUGINS_DIR).join("mine");
        std::fs::create_dir_all(project.join("build")).expect("project");
        std::fs::write(
            project.join(manifest::FILE),
            "name = \"trigger-mine\"\nworld = \"trigger\"\nlang = \"python\"\noverrides = true\n",
        )
        .expect("manifest");
        std::fs::write(project.join("app.py"), "x = 1").expect("app");
        let component = project.join("build/trigger-mine.wasm");
        std::fs::write(&component, COMPONENT).expect("component");
        let manifest = manifest::read(&project).expect("manifest");
        let sources = stamp::sources_hash(&project, &manifest).expect("hash");
        stamp::Stamp::new(sources, COMPONENT)
            .write(&component)
            .expect("stamp");
        let found = load(dir.path()).expect("loads without building");
        assert_eq!(found.len(), 1);
        assert_eq!(found[0].name, "trigger-mine");
        assert!(found[0].overrides);
        assert_eq!(found[0].loc.line, 1, "{}", found[0].loc);
        assert_eq!(found[0].loc.col, 8, "{}", found[0].loc);
    }

    #[test]
    fn two_plugins_of_one_name_are_located_at_the_second() {
        let dir = mission();
        let plugins = dir.path().join(PLUGINS_DIR);
        std::fs::write(plugins.join("trigger-x.wasm"), COMPONENT).expect("write");
        let project = plugins.join("zz");
        std::fs::create_dir_all(&project).expect("project");
        std::fs::write(
            project.join(manifest::FILE),
            "name = \"trigger-x\"\nworld = \"skill\"\nlang = \"rust\"\n",
        )
        .expect("manifest");
        // No Cargo.toml: the build fails, which is reported, not the duplicate.
        let errors = load_folder_plugins(dir.path(), BuildOptions::default(), &mut |_| {}).err();
        let text = errors.map(|e| e.to_string()).unwrap_or_default();
        assert!(text.contains("zz/adaptask.toml:1:8"), "{text}");
        assert!(text.contains("no Cargo.toml"), "{text}");
    }

    #[test]
    fn a_bad_manifest_and_a_bad_component_name_are_located() {
        let dir = mission();
        let plugins = dir.path().join(PLUGINS_DIR);
        std::fs::write(plugins.join("Bad_Name.wasm"), COMPONENT).expect("write");
        let project = plugins.join("p");
        std::fs::create_dir_all(&project).expect("project");
        std::fs::write(
            project.join(manifest::FILE),
            "name = \"p\"\nworld = \"planner\"\nlang = \"rust\"\n",
        )
        .expect("manifest");
        let text = load(dir.path()).expect_err("two problems").to_string();
        assert!(
            text.contains("Bad_Name.wasm: `Bad_Name` is not a plugin name"),
            "{text}"
        );
        assert!(text.contains("p/adaptask.toml:1:8: `world`"), "{text}");
        assert!(text.contains("not a world"), "{text}");
    }
}
