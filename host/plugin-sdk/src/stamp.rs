//! Whether a project's component is up to date: the SHA-256 of its sources
//! (every file of the project but its build output, plus the manifest's
//! `python_path` folders and the WIT package and tools it was built with),
//! kept beside the component as `build/<name>.wasm.stamp` with the
//! component's own SHA-256. A component is current when both still match,
//! so a second look at a project builds nothing, and a touched file whose
//! content did not change does not rebuild either.

use std::path::{Path, PathBuf};

use serde::{Deserialize, Serialize};
use sha2::{Digest, Sha256};

use crate::error::{Result, SdkError};
use crate::manifest::{Lang, Manifest};

/// Folders of a project that hold build output or tool state, never sources.
const NOT_SOURCES: &[&str] = &["build", "target", "__pycache__", ".git", ".venv", "venv"];

/// At most this many files are hashed per project: a plugin project holds a
/// few dozen; more means the folder is not one (e.g. a checkout put there).
const MAX_FILES: usize = 10_000;

/// The record of one build.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub struct Stamp {
    /// SHA-256 of the sources the component was built from.
    pub sources: String,
    /// SHA-256 of the component.
    pub component: String,
}

impl Stamp {
    /// The stamp of `component` built from sources hashing to `sources`.
    pub fn new(sources: String, component: &[u8]) -> Self {
        Stamp {
            sources,
            component: hex(&Sha256::digest(component)),
        }
    }

    /// Writes the stamp beside `component`.
    pub fn write(&self, component: &Path) -> Result<()> {
        let path = path_of(component);
        let text = serde_json::to_string(self).unwrap_or_default();
        std::fs::write(&path, text).map_err(SdkError::io("write", &path))
    }

    /// The stamp beside `component`, if there is a readable one.
    pub fn read(component: &Path) -> Option<Stamp> {
        let text = std::fs::read_to_string(path_of(component)).ok()?;
        serde_json::from_str(&text).ok()
    }
}

/// Removes the stamp beside `component`, if any.
pub fn remove(component: &Path) {
    let _ = std::fs::remove_file(path_of(component));
}

/// `build/<name>.wasm` → `build/<name>.wasm.stamp`.
fn path_of(component: &Path) -> PathBuf {
    let mut name = component.as_os_str().to_owned();
    name.push(".stamp");
    PathBuf::from(name)
}

/// Lower-case hex of `bytes`.
pub(crate) fn hex(bytes: &[u8]) -> String {
    use std::fmt::Write as _;
    bytes.iter().fold(String::with_capacity(64), |mut s, b| {
        let _ = write!(s, "{b:02x}");
        s
    })
}

/// SHA-256 of a project's sources: each file's path (relative, `/`) and
/// content, in path order, of the project and of its `python_path` folders,
/// then the WIT package and, for Python, the componentize-py version.
pub fn sources_hash(dir: &Path, manifest: &Manifest) -> Result<String> {
    let mut hasher = Sha256::new();
    let mut roots = vec![(String::from("."), dir.to_path_buf())];
    if manifest.lang == Lang::Python {
        for (i, extra) in manifest.python_path.iter().enumerate() {
            roots.push((format!("python_path[{i}]"), dir.join(extra)));
        }
    }
    let mut count = 0;
    for (label, root) in roots {
        for file in source_files(&root, &mut count)? {
            let relative = file
                .strip_prefix(&root)
                .unwrap_or(&file)
                .components()
                .map(|c| c.as_os_str().to_string_lossy().into_owned())
                .collect::<Vec<_>>()
                .join("/");
            let bytes = std::fs::read(&file).map_err(SdkError::io("read", &file))?;
            hasher.update(format!("{label}/{relative}\0{}\0", bytes.len()).as_bytes());
            hasher.update(&bytes);
        }
    }
    hasher.update(crate::embedded::package().as_bytes());
    if manifest.lang == Lang::Python {
        hasher.update(crate::python::COMPONENTIZE_PY_VERSION.as_bytes());
    }
    Ok(hex(&hasher.finalize()))
}

/// Every source file below `root`, sorted (build output and tool folders left out).
fn source_files(root: &Path, count: &mut usize) -> Result<Vec<PathBuf>> {
    let mut found = Vec::new();
    let mut pending = vec![root.to_path_buf()];
    while let Some(dir) = pending.pop() {
        let entries = std::fs::read_dir(&dir).map_err(SdkError::io("read", &dir))?;
        for entry in entries {
            let entry = entry.map_err(SdkError::io("read", &dir))?;
            let path = entry.path();
            let file_type = entry.file_type().map_err(SdkError::io("read", &path))?;
            if file_type.is_dir() {
                let name = entry.file_name();
                if !NOT_SOURCES.iter().any(|n| name == *n) {
                    pending.push(path);
                }
            } else if file_type.is_file() || file_type.is_symlink() && path.is_file() {
                *count += 1;
                if *count > MAX_FILES {
                    return Err(SdkError::Invalid(format!(
                        "{} holds more than {MAX_FILES} files: a plugin project holds its sources only",
                        root.display()
                    )));
                }
                found.push(path);
            }
        }
    }
    found.sort();
    Ok(found)
}

/// Whether `component` exists and was built from the sources as they are now.
pub fn is_current(dir: &Path, manifest: &Manifest, component: &Path) -> Result<bool> {
    let Some(stamp) = Stamp::read(component) else {
        return Ok(false);
    };
    let Ok(bytes) = std::fs::read(component) else {
        return Ok(false);
    };
    if hex(&Sha256::digest(&bytes)) != stamp.component {
        return Ok(false);
    }
    Ok(sources_hash(dir, manifest)? == stamp.sources)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn manifest() -> Manifest {
        Manifest {
            name: "t".into(),
            world: "trigger".into(),
            lang: Lang::Rust,
            python_path: Vec::new(),
            overrides: false,
        }
    }

    #[test]
    fn the_hash_follows_content_not_build_output() {
        let dir = tempfile::tempdir().expect("temp dir");
        std::fs::create_dir_all(dir.path().join("src")).expect("src");
        std::fs::create_dir_all(dir.path().join("target/release")).expect("target");
        std::fs::write(dir.path().join("src/lib.rs"), "fn a() {}").expect("write");
        let first = sources_hash(dir.path(), &manifest()).expect("hash");
        std::fs::write(dir.path().join("target/release/x"), "output").expect("write");
        assert_eq!(sources_hash(dir.path(), &manifest()).expect("hash"), first);
        std::fs::write(dir.path().join("src/lib.rs"), "fn a() {}").expect("rewrite");
        assert_eq!(sources_hash(dir.path(), &manifest()).expect("hash"), first);
        std::fs::write(dir.path().join("src/lib.rs"), "fn b() {}").expect("change");
        assert_ne!(sources_hash(dir.path(), &manifest()).expect("hash"), first);
    }

    #[test]
    fn a_component_is_current_only_with_its_stamp_and_sources() {
        let dir = tempfile::tempdir().expect("temp dir");
        std::fs::write(dir.path().join("app.py"), "x = 1").expect("write");
        std::fs::create_dir_all(dir.path().join("build")).expect("build");
        let component = dir.path().join("build/t.wasm");
        assert!(!is_current(dir.path(), &manifest(), &component).expect("check"));
        std::fs::write(&component, b"\0asm").expect("component");
        assert!(!is_current(dir.path(), &manifest(), &component).expect("no stamp"));
        let sources = sources_hash(dir.path(), &manifest()).expect("hash");
        Stamp::new(sources, b"\0asm")
            .write(&component)
            .expect("stamp");
        assert!(is_current(dir.path(), &manifest(), &component).expect("current"));
        std::fs::write(&component, b"\0asm2").expect("another component");
        assert!(!is_current(dir.path(), &manifest(), &component).expect("replaced"));
        std::fs::write(&component, b"\0asm").expect("component back");
        std::fs::write(dir.path().join("app.py"), "x = 2").expect("edit");
        assert!(!is_current(dir.path(), &manifest(), &component).expect("edited"));
    }
}
