//! `adaptask plugin check` accepts every real plugin and rejects every fault
//! plugin with its own plain reason.

use std::process::Command;

use adaptask_plugin_artifacts::{Kind, PLUGINS};

/// What the check must say about each fault plugin; `None` for the
/// fixtures that are no faults (built for 0.2.0, or probing 0.2.1), which
/// must pass.
fn expected_reason(fault: &str) -> Option<&'static str> {
    if matches!(
        fault,
        "compat-trigger-0-2-0" | "compat-skill-0-2-0" | "probe-skill"
    ) {
        return None;
    }
    Some(match fault {
        "fault-infinite-loop" => "exceeded its deadline",
        "fault-memory-bomb" => "exceeded its memory limit",
        "fault-trap" => "fault-trap panics on purpose",
        "fault-capability" => "sandbox held",
        "fault-wrong-world" => {
            "import `adaptask:mission/motion@0.2.1`: is not offered to trigger plugins"
        }
        "fault-old-version" => "built for adaptask:mission@0.1.0",
        "fault-newer-version" => "built for adaptask:mission@0.2.2",
        "fault-initial-memory" => "asks for 1073741824 bytes of initial memory",
        "fault-skill-fails" => "the skill's run failed in the sample world: the gripper is broken",
        "fault-huge-output" => "more than its limit",
        other => panic!("no expectation for fault plugin `{other}`: add one here"),
    })
}

fn check(path: &str, world: Option<&str>) -> (bool, String) {
    let mut cmd = Command::new(env!("CARGO_BIN_EXE_adaptask"));
    cmd.args(["plugin", "check", path]);
    if let Some(w) = world {
        cmd.args(["--world", w]);
    }
    let out = cmd.output().expect("adaptask runs");
    let text = format!(
        "{}{}",
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr)
    );
    (out.status.success(), text)
}

#[test]
fn accepts_real_plugins_and_rejects_each_fault_plainly() {
    for plugin in PLUGINS {
        let (ok, text) = check(plugin.path, None);
        match plugin.kind {
            Kind::Trigger | Kind::Skill => {
                assert!(ok, "{} should pass:\n{text}", plugin.name);
                assert!(text.contains("OK: "), "{text}");
            }
            Kind::Fault => {
                let Some(reason) = expected_reason(plugin.name) else {
                    assert!(ok, "fixture {} should pass:\n{text}", plugin.name);
                    assert!(text.contains("OK: "), "{text}");
                    continue;
                };
                assert!(!ok, "{} should fail:\n{text}", plugin.name);
                assert!(text.contains("FAIL: "), "{text}");
                assert!(
                    text.contains(reason),
                    "{}: expected `{reason}` in\n{text}",
                    plugin.name
                );
            }
        }
    }
}

#[test]
fn names_the_missing_export_when_checked_against_the_wrong_world() {
    let skill = adaptask_plugin_artifacts::by_name("skill-navigate").expect("built");
    let (ok, text) = check(skill.path, Some("trigger"));
    assert!(!ok);
    assert!(text.contains("the function `evaluate`"), "{text}");
}

#[test]
fn rejects_a_file_that_is_not_a_component() {
    let dir = std::env::temp_dir().join(format!("adaptask-plugin-check-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    let file = dir.join("notes.wasm");
    std::fs::write(&file, "just some text").expect("writes");
    let (ok, text) = check(file.to_str().expect("utf-8 path"), None);
    let _ = std::fs::remove_dir_all(&dir);
    assert!(!ok);
    assert!(text.contains("not a WebAssembly component"), "{text}");
    assert!(text.contains("wasm32-wasip2"), "{text}");
}
