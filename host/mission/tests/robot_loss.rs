//! mission.yaml's `on_robot_loss:` block: when a coalition robot is lost,
//! whether its role is replaced and who keeps it when the robot comes back.
//! Parsed with its defaults; every bad value is reported at its
//! `file:line:col`.

use std::path::PathBuf;

use adaptask_mission::{MissionFolder, Reconcile, RobotLossPolicy, load};

/// A mission folder under the system temp dir, removed when dropped.
struct Folder(PathBuf);

impl Folder {
    fn new(tag: &str, mission: &str) -> Self {
        let dir =
            std::env::temp_dir().join(format!("adaptask-robot-loss-{tag}-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir).expect("temp dir is writable");
        let files = [
            ("mission.yaml", mission),
            (
                "robots.yaml",
                "robots:\n  - { id: r1, model: m, max_speed: 1, skills: [work], battery: 100, pose: { place: home }, state: ready }\n",
            ),
            (
                "skills.yaml",
                "skills:\n  work: { plugin: skill-work, cost: { constant_s: 1 }, energy_per_s: 0.0 }\n",
            ),
            ("map.yaml", "places:\n  home: { x: 0, y: 0 }\n"),
        ];
        for (name, text) in files {
            std::fs::write(dir.join(name), text).expect("writes");
        }
        Folder(dir)
    }
}

impl Drop for Folder {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.0);
    }
}

/// A mission whose `on_robot_loss:` block, when given, starts on line 2
/// (its fields on lines 3, 4, ...).
fn mission(block: &str) -> String {
    format!(
        "name: m
{block}roles:
  robot: {{ managed: true }}
root:
  task: all
  method: m_all
  order: sequential
  subtasks:
    - {{ task: work, role: robot, skill: work }}
"
    )
}

fn loaded(tag: &str, text: &str) -> Result<MissionFolder, Vec<String>> {
    let folder = Folder::new(tag, text);
    let file = folder.0.join("mission.yaml").display().to_string();
    load(&folder.0).map_err(|errors| {
        errors
            .0
            .iter()
            .map(|e| e.to_string().replace(&file, "mission.yaml"))
            .collect()
    })
}

fn refused(tag: &str, block: &str) -> Vec<String> {
    loaded(tag, &mission(block)).expect_err("refused")
}

#[test]
fn without_the_block_there_is_no_policy() {
    let folder = loaded("absent", &mission("")).expect("loads");
    assert_eq!(folder.mission.on_robot_loss, None);
    // The mission's JSON is what it was before the block existed.
    let json = serde_json::to_string(&folder.mission).expect("json");
    assert!(!json.contains("on_robot_loss"), "{json}");
}

#[test]
fn a_block_with_only_lost_after_s_takes_the_defaults() {
    let folder =
        loaded("defaults", &mission("on_robot_loss:\n  lost_after_s: 2\n")).expect("loads");
    assert_eq!(
        folder.mission.on_robot_loss,
        Some(RobotLossPolicy {
            lost_after_s: 2.0,
            replace: true,
            reconcile: Reconcile::KeepReplacement,
        })
    );
    let json = serde_json::to_string(&folder.mission.on_robot_loss).expect("json");
    assert_eq!(
        json,
        r#"{"lost_after_s":2.0,"replace":true,"reconcile":"keep-replacement"}"#
    );
}

#[test]
fn every_field_of_the_block_is_read() {
    let folder = loaded(
        "full",
        &mission(
            "on_robot_loss:\n  lost_after_s: 0.5\n  replace: false\n  reconcile: keep-original\n",
        ),
    )
    .expect("loads");
    assert_eq!(
        folder.mission.on_robot_loss,
        Some(RobotLossPolicy {
            lost_after_s: 0.5,
            replace: false,
            reconcile: Reconcile::KeepOriginal,
        })
    );
    let folder = loaded(
        "flow",
        &mission("on_robot_loss: { lost_after_s: 3, reconcile: keep-replacement }\n"),
    )
    .expect("loads");
    assert_eq!(
        folder.mission.on_robot_loss,
        Some(RobotLossPolicy {
            lost_after_s: 3.0,
            replace: true,
            reconcile: Reconcile::KeepReplacement,
        })
    );
    assert_eq!(
        serde_json::to_string(&Reconcile::KeepOriginal).expect("json"),
        r#""keep-original""#
    );
}

/// A missing field is named where the block starts: a block mapping starts
/// (for marked-yaml) at its first key's `:`, a flow mapping at its `{`.
#[test]
fn a_missing_lost_after_s_is_named_at_the_block() {
    assert_eq!(
        refused("missing", "on_robot_loss:\n  replace: true\n"),
        [
            "mission.yaml:3:10: missing field `lost_after_s`; see docs/mission-format.md for this file's format"
        ]
    );
    assert_eq!(
        refused("empty", "on_robot_loss: {}\n"),
        [
            "mission.yaml:2:16: missing field `lost_after_s`; see docs/mission-format.md for this file's format"
        ]
    );
}

#[test]
fn lost_after_s_must_be_positive_and_finite() {
    for (tag, value) in [("zero", "0"), ("negative", "-1.5")] {
        assert_eq!(
            refused(tag, &format!("on_robot_loss:\n  lost_after_s: {value}\n")),
            [format!(
                "mission.yaml:3:17: `lost_after_s: {value}` must be a positive number of seconds (how long a coalition robot may stay silent before it is lost)"
            )],
            "{tag}"
        );
    }
    assert_eq!(
        refused("overflowing", "on_robot_loss:\n  lost_after_s: 1e999\n"),
        [
            "mission.yaml:3:17: the number is infinite, or too large to be one (it overflows to infinity); write a finite number; see docs/mission-format.md for this file's format"
        ]
    );
    for value in [".inf", ".nan"] {
        assert_eq!(
            refused(value, &format!("on_robot_loss:\n  lost_after_s: {value}\n")),
            [format!(
                "mission.yaml:3:17: `{value}` is not a number; write a number such as `1.5`; see docs/mission-format.md for this file's format"
            )]
        );
    }
    assert_eq!(
        refused("quoted", "on_robot_loss:\n  lost_after_s: \"2\"\n"),
        [
            "mission.yaml:3:17: `2` is quoted, so it is text, but a number is expected here: remove the quotes; see docs/mission-format.md for this file's format"
        ]
    );
}

#[test]
fn reconcile_is_one_of_two_choices() {
    assert_eq!(
        refused(
            "reconcile",
            "on_robot_loss:\n  lost_after_s: 2\n  reconcile: keep-both\n"
        ),
        [
            "mission.yaml:4:14: unknown `reconcile: keep-both`; use `keep-replacement` (the replacement keeps the role) or `keep-original` (the returning robot takes it back)"
        ]
    );
}

#[test]
fn replace_is_a_boolean() {
    assert_eq!(
        refused(
            "replace",
            "on_robot_loss:\n  lost_after_s: 2\n  replace: yes\n"
        ),
        [
            "mission.yaml:4:12: `yes` is not a boolean; write `true` or `false` (without quotes); see docs/mission-format.md for this file's format"
        ]
    );
}

#[test]
fn unknown_fields_of_the_block_are_errors() {
    let errors = refused("unknown", "on_robot_loss:\n  lost_after_s: 2\n  retry: 3\n");
    assert_eq!(errors.len(), 1, "{errors:?}");
    assert!(
        errors[0].starts_with("mission.yaml:4:3: unknown field `retry`")
            && errors[0].contains("lost_after_s, replace, reconcile"),
        "{errors:?}"
    );
}

#[test]
fn bad_values_are_all_reported() {
    let errors = refused(
        "both",
        "on_robot_loss:\n  lost_after_s: 0\n  reconcile: later\n",
    );
    assert_eq!(errors.len(), 2, "{errors:?}");
    assert!(
        errors[0].starts_with("mission.yaml:3:17: `lost_after_s: 0`"),
        "{errors:?}"
    );
    assert!(
        errors[1].starts_with("mission.yaml:4:14: unknown `reconcile: later`"),
        "{errors:?}"
    );
}
