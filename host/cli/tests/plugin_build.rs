//! `adaptask plugin build` exits 0 exactly when it leaves a component that
//! passed its check: a trigger that traps leaves none (and removes the one
//! an earlier build left); without `--mission`, a trigger whose params are
//! not the sample world's passes with a warning naming `--mission`; with
//! `--mission`, it is checked with the params of the alternative that names
//! it, in that mission's world.
//!
//! The scaffolded crate builds with the shared `CARGO_TARGET_DIR` of the
//! plugin workflow test, so repeated runs are fast.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn repo() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

fn adaptask(home: &Path) -> Command {
    let mut command = Command::new(env!("CARGO_BIN_EXE_adaptask"));
    command
        .env("XDG_RUNTIME_DIR", home)
        .env("XDG_CACHE_HOME", home.join("cache"))
        .env("CARGO_TARGET_DIR", repo().join("target/plugin-workflow"))
        .env_remove("RUST_LOG");
    command
}

fn run(command: &mut Command) -> (Output, String) {
    let out = command.output().expect("adaptask runs");
    let text = format!(
        "{}{}",
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr)
    );
    (out, text)
}

/// Replaces the body of `fn decide` in the project's `src/lib.rs`.
fn set_decide(project: &Path, body: &str) {
    let path = project.join("src/lib.rs");
    let mut source = std::fs::read_to_string(&path).expect("lib.rs");
    let begin = source.find("fn decide(").expect("decide");
    let end = begin + source[begin..].find("\n}\n").expect("its end") + 3;
    source.replace_range(
        begin..end,
        &format!("fn decide(ctx: &Context) -> Result<Verdict, String> {{\n{body}\n}}\n"),
    );
    std::fs::write(&path, source).expect("edit");
}

#[test]
fn only_a_checked_component_is_left_and_foreign_params_are_a_warning() {
    let home = tempfile::tempdir().expect("temp dir");
    let project = home.path().join("cupboard-free");
    let component = project.join("build/trigger-cupboard-free.wasm");
    let (out, text) = run(adaptask(home.path())
        .args([
            "plugin",
            "new",
            "trigger-cupboard-free",
            "--world",
            "trigger",
            "--out",
        ])
        .arg(&project));
    assert!(out.status.success(), "{text}");

    // The linen mission's trigger: its params are not the sample world's.
    set_decide(
        &project,
        r#"    let object = param(ctx, "object")?;
    let wanted = param(ctx, "state")?;
    let info = perception::object_state(object).ok_or_else(|| format!("no object `{object}`"))?;
    Ok(Verdict { holds: info.state == wanted, reason: format!("{object} is {}", info.state) })"#,
    );
    let (out, text) = run(adaptask(home.path())
        .args(["plugin", "build"])
        .arg(&project));
    assert!(out.status.success(), "a warning, not a failure:\n{text}");
    assert!(
        text.contains("warning: the trigger answered err("),
        "{text}"
    );
    assert!(text.contains("--mission"), "{text}");
    assert!(component.is_file(), "published:\n{text}");
    assert!(
        project
            .join("build/trigger-cupboard-free.wasm.stamp")
            .is_file(),
        "with its stamp"
    );

    // In the mission whose alternative names it: its own params and world.
    let mission = repo().join("host/cli/tests/data/linen-delivery");
    let (out, text) = run(adaptask(home.path())
        .args(["plugin", "build"])
        .arg(&project)
        .arg("--mission")
        .arg(&mission));
    assert!(out.status.success(), "{text}");
    assert!(
        text.contains("for alternative `stow_in_cupboard` of `hand_over_linen`, robot `linenbot` → true (cupboard is free)"),
        "{text}"
    );
    assert!(!text.contains("warning:"), "{text}");

    // A trap fails the check: no component is left, not even the earlier one.
    set_decide(&project, r#"    panic!("boom: {}", ctx.alternative)"#);
    let (out, text) = run(adaptask(home.path())
        .args(["plugin", "build"])
        .arg(&project));
    assert!(!out.status.success(), "{text}");
    assert!(text.contains("FAIL:"), "{text}");
    assert!(text.contains("no component was published"), "{text}");
    assert!(!component.exists(), "nothing unchecked is left:\n{text}");
    let leftovers: Vec<_> = std::fs::read_dir(project.join("build"))
        .expect("build/")
        .filter_map(|e| e.ok())
        .map(|e| e.file_name().to_string_lossy().into_owned())
        .filter(|n| n.contains(".wasm"))
        .collect();
    assert!(leftovers.is_empty(), "{leftovers:?}");
}
