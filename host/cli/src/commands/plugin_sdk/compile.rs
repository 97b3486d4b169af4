//! Building a plugin project into `<dir>/build/<name>.wasm`: a Rust crate with
//! `cargo build --target wasm32-wasip2 --release`, a Python app with
//! componentize-py (module `app`, bindings from the project's `wit/`, else
//! from the WIT this binary embeds).

use std::io::{BufRead, BufReader};
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};

use anyhow::{Context as _, bail};

use super::embedded;
use super::manifest::{Lang, Manifest};
use super::python;

/// The cargo target plugins are built for.
pub const TARGET: &str = "wasm32-wasip2";

/// Builds the project in `dir`; returns the component's path.
pub fn build(dir: &Path, manifest: &Manifest, tools_dir: Option<&Path>) -> anyhow::Result<PathBuf> {
    let absolute =
        std::path::absolute(dir).with_context(|| format!("cannot resolve {}", dir.display()))?;
    let dir = absolute.as_path();
    let out_dir = dir.join("build");
    std::fs::create_dir_all(&out_dir)
        .with_context(|| format!("cannot create {}", out_dir.display()))?;
    let component = out_dir.join(format!("{}.wasm", manifest.name));
    match manifest.lang {
        Lang::Rust => {
            let built = cargo_build(dir)?;
            std::fs::copy(&built, &component).with_context(|| {
                format!("cannot copy {} to {}", built.display(), component.display())
            })?;
        }
        Lang::Python => componentize(dir, manifest, tools_dir, &component)?,
    }
    Ok(component)
}

/// `cargo build --target wasm32-wasip2 --release` of the crate in `dir`; the `.wasm` cargo reports.
fn cargo_build(dir: &Path) -> anyhow::Result<PathBuf> {
    let manifest_path = dir.join("Cargo.toml");
    if !manifest_path.is_file() {
        bail!(
            "{} has no Cargo.toml: a Rust plugin is a cargo crate",
            dir.display()
        );
    }
    let cargo = std::env::var_os("CARGO").unwrap_or_else(|| "cargo".into());
    let mut child = Command::new(cargo)
        .args(["build", "--release", "--target", TARGET])
        .arg("--message-format=json-render-diagnostics")
        .arg("--manifest-path")
        .arg(&manifest_path)
        .stdout(Stdio::piped())
        .stderr(Stdio::inherit())
        .spawn()
        .context("cannot run cargo: is Rust installed (https://rustup.rs)?")?;
    let stdout = child.stdout.take().context("cargo's output")?;
    let mut component = None;
    for line in BufReader::new(stdout).lines() {
        let line = line.context("reading cargo's output")?;
        if let Some(path) = wasm_artifact(&line) {
            component = Some(path);
        }
    }
    let status = child.wait().context("waiting for cargo")?;
    if !status.success() {
        bail!(
            "cargo build failed for {} (if the target is missing: rustup target add {TARGET})",
            manifest_path.display()
        );
    }
    component.with_context(|| {
        format!(
            "cargo built no .wasm for {}: the crate must be a `cdylib`",
            manifest_path.display()
        )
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
) -> anyhow::Result<()> {
    if !dir.join("app.py").is_file() {
        bail!(
            "{} has no app.py: a Python plugin is the module `app`",
            dir.display()
        );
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
