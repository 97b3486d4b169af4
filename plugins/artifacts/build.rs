//! Builds every guest plugin of `plugins/guests` with
//! `cargo build --target wasm32-wasip2 --release` in a target directory of its
//! own under OUT_DIR (sharing the outer target dir would deadlock on cargo's
//! lock), copies the components to `OUT_DIR/components/<plugin-name>.wasm`
//! and generates `OUT_DIR/plugins.rs`: the list of plugins and one
//! `foreach_*!` macro per kind.

use std::env;
use std::fmt::Write as _;
use std::fs;
use std::path::{Path, PathBuf};
use std::process::Command;

const TARGET: &str = "wasm32-wasip2";
/// Guest folders and the kind of plugin each holds.
const KINDS: [(&str, &str); 3] = [
    ("triggers", "Trigger"),
    ("skills", "Skill"),
    ("faults", "Fault"),
];

struct Guest {
    name: String,
    kind: &'static str,
    component: PathBuf,
}

fn main() {
    if let Err(message) = run() {
        eprintln!("error: {message}");
        std::process::exit(1);
    }
}

fn run() -> Result<(), String> {
    let manifest_dir = PathBuf::from(env_var("CARGO_MANIFEST_DIR")?);
    let plugins_dir = manifest_dir
        .parent()
        .ok_or("plugins/artifacts has no parent folder")?;
    let guests_dir = plugins_dir.join("guests");
    let wit_dir = plugins_dir
        .parent()
        .ok_or("plugins/ has no parent folder")?
        .join("wit");
    let out_dir = PathBuf::from(env_var("OUT_DIR")?);

    for path in [
        guests_dir.join("Cargo.toml"),
        guests_dir.join("Cargo.lock"),
        guests_dir.join("support"),
        guests_dir.join("triggers"),
        guests_dir.join("skills"),
        guests_dir.join("faults"),
        plugins_dir.join("logic"),
        wit_dir,
    ] {
        println!("cargo:rerun-if-changed={}", path.display());
    }
    println!("cargo:rerun-if-env-changed=CARGO_NET_OFFLINE");

    check_target_installed()?;
    let guests = discover(&guests_dir)?;
    let target_dir = out_dir.join("guests-target");
    build(&guests_dir, &target_dir)?;

    let components = out_dir.join("components");
    fs::create_dir_all(&components)
        .map_err(|e| format!("cannot create {}: {e}", components.display()))?;
    let built = target_dir.join(TARGET).join("release");
    let mut placed = Vec::new();
    for guest in guests {
        let from = built.join(format!("{}.wasm", guest.name.replace('-', "_")));
        let to = components.join(format!("{}.wasm", guest.name));
        fs::copy(&from, &to).map_err(|e| {
            format!(
                "plugin `{}` built no component at {}: {e}",
                guest.name,
                from.display()
            )
        })?;
        placed.push(Guest {
            component: to,
            ..guest
        });
    }
    let source = generate(&placed);
    let listing = out_dir.join("plugins.rs");
    fs::write(&listing, source).map_err(|e| format!("cannot write {}: {e}", listing.display()))
}

fn env_var(name: &str) -> Result<String, String> {
    env::var(name).map_err(|_| format!("cargo did not set {name}"))
}

/// Fails with the command to run when the wasm32-wasip2 standard library is missing.
fn check_target_installed() -> Result<(), String> {
    let rustc = env::var("RUSTC").unwrap_or_else(|_| "rustc".into());
    let output = Command::new(&rustc)
        .args(["--print", "sysroot"])
        .output()
        .map_err(|e| format!("cannot run `{rustc} --print sysroot`: {e}"))?;
    let sysroot = String::from_utf8_lossy(&output.stdout).trim().to_string();
    let std_dir = Path::new(&sysroot).join("lib/rustlib").join(TARGET);
    if std_dir.is_dir() {
        Ok(())
    } else {
        Err(format!(
            "the Rust target {TARGET} is not installed (no {}); the guest plugins need it: run `rustup target add {TARGET}`",
            std_dir.display()
        ))
    }
}

/// Every plugin crate under `guests/<kind folder>/*`, sorted by name.
fn discover(guests_dir: &Path) -> Result<Vec<Guest>, String> {
    let mut guests = Vec::new();
    for (folder, kind) in KINDS {
        let dir = guests_dir.join(folder);
        let entries =
            fs::read_dir(&dir).map_err(|e| format!("cannot list {}: {e}", dir.display()))?;
        for entry in entries {
            let entry = entry.map_err(|e| format!("cannot list {}: {e}", dir.display()))?;
            let manifest = entry.path().join("Cargo.toml");
            if !manifest.is_file() {
                continue;
            }
            guests.push(Guest {
                name: package_name(&manifest)?,
                kind,
                component: PathBuf::new(),
            });
        }
    }
    guests.sort_by(|a, b| a.name.cmp(&b.name));
    Ok(guests)
}

/// The `name = "..."` of a guest's `[package]`.
fn package_name(manifest: &Path) -> Result<String, String> {
    let text = fs::read_to_string(manifest)
        .map_err(|e| format!("cannot read {}: {e}", manifest.display()))?;
    text.lines()
        .filter_map(|line| line.trim().strip_prefix("name"))
        .filter_map(|rest| rest.trim().strip_prefix('='))
        .map(|value| value.trim().trim_matches('"').to_string())
        .next()
        .ok_or_else(|| format!("{}: no `name = \"...\"` line", manifest.display()))
}

/// A cargo command on the guest workspace, with the host build's variables
/// that must not leak into it removed.
fn guest_cargo(guests_dir: &Path, target_dir: &Path) -> Command {
    let cargo = env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    let mut command = Command::new(cargo);
    command
        .current_dir(guests_dir)
        .env("CARGO_TARGET_DIR", target_dir)
        // A host build-dir would be the guests' too: cargo would then wait on
        // the lock the host build holds.
        .env_remove("CARGO_BUILD_BUILD_DIR")
        .env_remove("CARGO_ENCODED_RUSTFLAGS")
        // `cargo clippy` on the host sets these; the guests are built, not linted.
        .env_remove("RUSTC_WORKSPACE_WRAPPER")
        .env_remove("CLIPPY_ARGS")
        .env_remove("CLIPPY_CONF_DIR")
        .env_remove("RUSTFLAGS")
        .env_remove("CARGO_BUILD_TARGET")
        .env_remove("CARGO_PROFILE_RELEASE_INCREMENTAL")
        .env_remove("CARGO_PROFILE_RELEASE_DEBUG");
    command
}

fn offline_requested() -> bool {
    env::var("CARGO_NET_OFFLINE").is_ok_and(|v| v == "true" || v == "1")
}

/// Builds the guests, always `--locked` (their Cargo.lock is part of the
/// repository). Cargo tells a build script neither `--offline` nor
/// `--locked`, so the guests build `--offline` whenever their dependencies
/// are already in the local registry (`cargo fetch --offline` succeeds) or
/// `CARGO_NET_OFFLINE` is set, and reach the network only otherwise.
fn build(guests_dir: &Path, target_dir: &Path) -> Result<(), String> {
    let fetched = guest_cargo(guests_dir, target_dir)
        .args(["fetch", "--locked", "--offline", "--quiet"])
        .stderr(std::process::Stdio::null())
        .status()
        .is_ok_and(|s| s.success());
    if !fetched && offline_requested() {
        return Err(format!(
            "the guest plugins' dependencies are not in the local registry and CARGO_NET_OFFLINE is set: run `cargo fetch --locked --manifest-path {}` once with network",
            guests_dir.join("Cargo.toml").display()
        ));
    }
    let mut args = vec!["build", "--release", "--locked", "--target", TARGET];
    if fetched {
        args.push("--offline");
    }
    let status = guest_cargo(guests_dir, target_dir)
        .args(&args)
        .status()
        .map_err(|e| format!("cannot run cargo: {e}"))?;
    if status.success() {
        Ok(())
    } else {
        Err(format!(
            "building the guest plugins failed ({status}); reproduce with `cargo {} --manifest-path {}`",
            args.join(" "),
            guests_dir.join("Cargo.toml").display()
        ))
    }
}

fn generate(guests: &[Guest]) -> String {
    let mut src = String::from(
        "/// Every plugin built from plugins/guests, sorted by name.\npub const PLUGINS: &[Plugin] = &[\n",
    );
    for g in guests {
        let _ = writeln!(
            src,
            "    Plugin {{ name: {:?}, kind: Kind::{}, path: {:?}, embedded: include_bytes!({:?}) }},",
            g.name,
            g.kind,
            g.component.display().to_string(),
            g.component.display().to_string()
        );
    }
    src.push_str("];\n\n");
    for (_, kind) in KINDS {
        let lower = kind.to_lowercase();
        let _ = writeln!(
            src,
            "/// Calls `$mac!(ident, \"plugin-name\")` for every {lower} plugin.\n#[macro_export]\nmacro_rules! foreach_{lower} {{\n    ($mac:ident) => {{"
        );
        for g in guests.iter().filter(|g| g.kind == kind) {
            let _ = writeln!(
                src,
                "        $mac!({}, {:?});",
                g.name.replace('-', "_"),
                g.name
            );
        }
        src.push_str("    };\n}\n\n");
    }
    src
}
