//! Embeds what `adaptask wit` and `adaptask plugin new` write: every file of
//! `wit/` (the WIT package this binary speaks) and of `plugins/templates/`
//! (the out-of-tree plugin projects), plus the guests' `wit-bindgen`
//! dependency line, so a scaffolded Rust plugin uses the bindings generator
//! the shipped guests use. Generates `OUT_DIR/embedded.rs`.

use std::fmt::Write as _;
use std::fs;
use std::path::{Path, PathBuf};

fn main() {
    if let Err(message) = run() {
        eprintln!("error: {message}");
        std::process::exit(1);
    }
}

fn run() -> Result<(), String> {
    let manifest_dir = PathBuf::from(var("CARGO_MANIFEST_DIR")?);
    let repo = manifest_dir.join("../..");
    let wit = repo.join("wit");
    let templates = repo.join("plugins/templates");
    let guests = repo.join("plugins/guests/Cargo.toml");
    for path in [&wit, &templates, &guests] {
        println!("cargo:rerun-if-changed={}", path.display());
    }

    let mut out = String::new();
    out.push_str("/// The files of the WIT package: (file name, text).\n");
    out.push_str("pub const WIT_FILES: &[(&str, &str)] = &[\n");
    for file in files(&wit)? {
        if file.extension().is_some_and(|e| e == "wit") {
            entry(&mut out, &wit, &file)?;
        }
    }
    out.push_str("];\n\n/// The template files: (path under plugins/templates, text).\n");
    out.push_str("pub const TEMPLATE_FILES: &[(&str, &str)] = &[\n");
    for file in files(&templates)? {
        entry(&mut out, &templates, &file)?;
    }
    out.push_str("];\n\n");
    let line = wit_bindgen_line(&guests)?;
    writeln!(
        out,
        "/// The guests' `wit-bindgen` dependency line (plugins/guests/Cargo.toml).\npub const WIT_BINDGEN_DEPENDENCY: &str = {line:?};"
    )
    .map_err(|e| e.to_string())?;
    let dest = PathBuf::from(var("OUT_DIR")?).join("embedded.rs");
    fs::write(&dest, out).map_err(|e| format!("cannot write {}: {e}", dest.display()))
}

fn var(name: &str) -> Result<String, String> {
    std::env::var(name).map_err(|_| format!("cargo did not set {name}"))
}

/// Every file below `dir`, sorted, recursively.
fn files(dir: &Path) -> Result<Vec<PathBuf>, String> {
    let mut found = Vec::new();
    let mut pending = vec![dir.to_path_buf()];
    while let Some(next) = pending.pop() {
        let entries =
            fs::read_dir(&next).map_err(|e| format!("cannot list {}: {e}", next.display()))?;
        for entry in entries {
            let path = entry.map_err(|e| e.to_string())?.path();
            if path.is_dir() {
                pending.push(path);
            } else {
                found.push(path);
            }
        }
    }
    found.sort();
    Ok(found)
}

/// One `(relative path, include_str!(absolute path))` line.
fn entry(out: &mut String, base: &Path, file: &Path) -> Result<(), String> {
    let relative = file
        .strip_prefix(base)
        .map_err(|e| e.to_string())?
        .to_string_lossy()
        .replace('\\', "/");
    let absolute = file
        .canonicalize()
        .map_err(|e| format!("cannot resolve {}: {e}", file.display()))?;
    writeln!(
        out,
        "    ({relative:?}, include_str!({:?})),",
        absolute.display().to_string()
    )
    .map_err(|e| e.to_string())
}

/// The `wit-bindgen = …` line of the guests' workspace dependencies.
fn wit_bindgen_line(manifest: &Path) -> Result<String, String> {
    let text = fs::read_to_string(manifest)
        .map_err(|e| format!("cannot read {}: {e}", manifest.display()))?;
    text.lines()
        .map(str::trim)
        .find(|l| l.starts_with("wit-bindgen ") || l.starts_with("wit-bindgen="))
        .map(str::to_string)
        .ok_or_else(|| format!("{} declares no wit-bindgen dependency", manifest.display()))
}
