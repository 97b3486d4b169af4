//! What the `plugin check` tests share: running the command.

use std::process::Command;

/// Runs `adaptask plugin check <args>`: (success, stdout + stderr).
pub fn plugin_check(args: &[&str]) -> (bool, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_adaptask"))
        .args(["plugin", "check"])
        .args(args)
        .output()
        .expect("adaptask runs");
    let text = format!(
        "{}{}",
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr)
    );
    (out.status.success(), text)
}
