//! Building a plugin project into `<dir>/build/<name>.wasm`: a Rust crate with
//! `cargo build --target wasm32-wasip2 --release`, a Python app with
//! componentize-py (module `app`, bindings from the project's `wit/`, else
//! from the WIT this binary embeds).

use std::io::{BufRead, BufReader, Read as _};
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};

use super::embedded;
use super::manifest::{Lang, Manifest};
use super::python;
use super::stamp;
use crate::error::{Result, SdkError};

/// The cargo target plugins are built for.
pub const TARGET: &str = "wasm32-wasip2";

/// How a build runs.
#[derive(Debug, Clone, Copy, Default)]
pub struct BuildOptions<'a> {
    /// Python: where componentize-py is installed (see [`python`]).
    pub tools_dir: Option<&'a Path>,
    /// Keep the tools' output to show it only when they fail (the mission
    /// folder's builds); otherwise it streams to the terminal.
    pub quiet: bool,
}

/// A component just built, not yet published as `build/<name>.wasm`.
#[derive(Debug)]
pub struct Built {
    staged: PathBuf,
    component: PathBuf,
    stamp: stamp::Stamp,
}

impl Built {
    /// The freshly built component (a staging file beside the final one).
    pub fn staged(&self) -> &Path {
        &self.staged
    }

    /// Publishes it as `build/<name>.wasm` with its stamp; the component's path.
    pub fn publish(self) -> Result<PathBuf> {
        std::fs::rename(&self.staged, &self.component)
            .map_err(SdkError::io("publish", &self.component))?;
        self.stamp.write(&self.component)?;
        Ok(self.component)
    }

    /// Removes it, and the component and stamp of an earlier build, so no
    /// unchecked or stale component stays behind.
    pub fn discard(self) {
        let _ = std::fs::remove_file(&self.staged);
        let _ = std::fs::remove_file(&self.component);
        stamp::remove(&self.component);
    }
}

/// Builds the project in `dir` and publishes `build/<name>.wasm`; its path.
pub fn build(dir: &Path, manifest: &Manifest, options: BuildOptions<'_>) -> Result<PathBuf> {
    build_staged(dir, manifest, options)?.publish()
}

/// Builds the project in `dir` into a staging file beside `build/<name>.wasm`.
pub fn build_staged(dir: &Path, manifest: &Manifest, options: BuildOptions<'_>) -> Result<Built> {
    let absolute = std::path::absolute(dir).map_err(SdkError::io("resolve", dir))?;
    let dir = absolute.as_path();
    let out_dir = dir.join("build");
    std::fs::create_dir_all(&out_dir).map_err(SdkError::io("create", &out_dir))?;
    let component = out_dir.join(format!("{}.wasm", manifest.name));
    let staged = out_dir.join(format!(".{}.wasm.building", manifest.name));
    match manifest.lang {
        Lang::Rust => {
            let built = cargo_build(dir, options.quiet)?;
            std::fs::copy(&built, &staged)
                .map_err(SdkError::io("copy the component to", &staged))?;
        }
        Lang::Python => componentize(dir, manifest, options.tools_dir, &staged)?,
    }
    // The sources as they are after the build (cargo may have written Cargo.lock).
    let sources = stamp::sources_hash(dir, manifest)?;
    let bytes = std::fs::read(&staged).map_err(SdkError::io("read", &staged))?;
    Ok(Built {
        staged,
        component,
        stamp: stamp::Stamp::new(sources, &bytes),
    })
}

/// `cargo build --target wasm32-wasip2 --release` of the crate in `dir`; the `.wasm` cargo reports.
fn cargo_build(dir: &Path, quiet: bool) -> Result<PathBuf> {
    let manifest_path = dir.join("Cargo.toml");
    if !manifest_path.is_file() {
        return Err(SdkError::Invalid(format!(
            "{} has no Cargo.toml: a Rust plugin is a cargo crate",
            dir.display()
        )));
    }
    let cargo = std::env::var_os("CARGO").unwrap_or_else(|| "cargo".into());
    let mut child = Command::new(cargo)
        .args(["build", "--release", "--target", TARGET])
        .arg("--message-format=json-render-diagnostics")
        .arg("--manifest-path")
        .arg(&manifest_path)
        // An outer build's build folder (e.g. adaptask's own, when its tests
        // build plugins) is locked by that build.
        .env_remove("CARGO_BUILD_BUILD_DIR")
        .stdout(Stdio::piped())
        .stderr(if quiet {
            Stdio::piped()
        } else {
            Stdio::inherit()
        })
        .spawn()
        .map_err(|e| SdkError::Tool {
            what: format!("cannot run cargo ({e}): is Rust installed (https://rustup.rs)?"),
            output: String::new(),
        })?;
    // Read stderr on a thread of its own, so neither pipe fills up and blocks cargo.
    let stderr = child.stderr.take().map(|mut pipe| {
        std::thread::spawn(move || {
            let mut text = String::new();
            let _ = pipe.read_to_string(&mut text);
            text
        })
    });
    let mut component = None;
    if let Some(stdout) = child.stdout.take() {
        for line in BufReader::new(stdout)
            .lines()
            .map_while(std::io::Result::ok)
        {
            if let Some(path) = wasm_artifact(&line) {
                component = Some(path);
            }
        }
    }
    let status = child
        .wait()
        .map_err(SdkError::io("wait for cargo building", dir))?;
    let output = stderr
        .and_then(|reader| reader.join().ok())
        .unwrap_or_default();
    if !status.success() {
        return Err(SdkError::Tool {
            what: format!(
                "cargo build failed for {} (if the target is missing: rustup target add {TARGET})",
                manifest_path.display()
            ),
            output,
        });
    }
    component.ok_or_else(|| {
        SdkError::Invalid(format!(
            "cargo built no .wasm for {}: the crate must be a `cdylib`",
            manifest_path.display()
        ))
    })
}

/// The `.wasm` file of a cdylib in one line of cargo's JSON messages.
fn wasm_artifact(line: &str) -> Option<PathBuf> {
    let message: serde_json::Value = serde_json::from_str(line).ok()?;
    if message["reason"] != "compiler-artifact" {
        return None;
    }
    let cdylib = message["target"]["kind"]
        .as_array()?
        .iter()
        .any(|k| k == "cdylib");
    if !cdylib {
        return None;
    }
    message["filenames"]
        .as_array()?
        .iter()
        .filter_map(|f| f.as_str())
        .find(|f| f.ends_with(".wasm"))
        .map(PathBuf::from)
}

/// componentize-py of the module `app` in `dir` into `component`.
fn componentize(
    dir: &Path,
    manifest: &Manifest,
    tools_dir: Option<&Path>,
    component: &Path,
) -> Result<()> {
    if !dir.join("app.py").is_file() {
        return Err(SdkError::Invalid(format!(
            "{} has no app.py: a Python plugin is the module `app`",
            dir.display()
        )));
    }
    let wit = dir.join("wit");
    let wit = if wit.is_dir() {
        wit
    } else {
        let embedded_wit = dir.join("build").join("wit");
        embedded::write_wit(&embedded_wit)?;
        embedded_wit
    };
    let exe = python::componentize_py(tools_dir)?;
    let mut command = Command::new(&exe);
    command.current_dir(dir).arg("-d").arg(&wit).args([
        "-w",
        &manifest.world,
        "componentize",
        "app",
        "-p",
        ".",
    ]);
    for extra in &manifest.python_path {
        command.arg("-p").arg(extra);
    }
    command.arg("-o").arg(component);
    python::run(
        &mut command,
        &format!("componentize-py failed for {}", dir.display()),
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_wasm_of_a_cdylib_is_found_in_cargo_messages() {
        let line = r#"{"reason":"compiler-artifact","target":{"kind":["cdylib"],"name":"my_trigger"},"filenames":["/t/wasm32-wasip2/release/my_trigger.wasm"]}"#;
        assert_eq!(
            wasm_artifact(line),
            Some(PathBuf::from("/t/wasm32-wasip2/release/my_trigger.wasm"))
        );
        let dependency = r#"{"reason":"compiler-artifact","target":{"kind":["lib"]},"filenames":["/t/libx.rlib"]}"#;
        assert_eq!(wasm_artifact(dependency), None);
        assert_eq!(wasm_artifact("Compiling x"), None);
    }
}
