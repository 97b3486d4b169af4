//! A human task's `timeout_s`: how long robots wait for its `done_when`
//! event. Loaded into the task and copied into the robots' waits; every bad
//! value or place is reported at its `file:line:col`.

use std::path::PathBuf;

use adaptask_mission::model::TaskKind;
use adaptask_mission::{MissionFolder, StepKind, form, load, synthesize};

/// A mission folder under the system temp dir, removed when dropped.
struct Folder(PathBuf);

impl Folder {
    fn new(tag: &str, mission: &str) -> Self {
        let dir = std::env::temp_dir().join(format!(
            "adaptask-human-timeout-{tag}-{}",
            std::process::id()
        ));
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
            (
                "map.yaml",
                "places:\n  home: { x: 0, y: 0 }\nevents: [loaded]\n",
            ),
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

/// A mission: the human loads (line 10), then the robot works (line 11); the
/// extras are appended to those tasks and to the root (a new line 9).
fn mission(loader_extra: &str, worker_extra: &str, root_extra: &str) -> String {
    format!(
        "name: m
roles:
  robot: {{ managed: true }}
  human: {{ managed: false }}
root:
  task: all
  method: m_all
  order: sequential{root_extra}
  subtasks:
    - {{ task: load, role: human, done_when: loaded{loader_extra} }}
    - {{ task: work, role: robot, skill: work{worker_extra} }}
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

#[test]
fn a_human_tasks_timeout_reaches_the_robots_wait() {
    let folder = loaded("ok", &mission(", timeout_s: 45.5", "", "")).expect("loads");
    let mut timeout = None;
    folder.mission.root.walk(&mut |t| {
        if let TaskKind::Concrete {
            timeout_s: Some(t), ..
        } = &t.kind
        {
            timeout = Some(*t);
        }
    });
    assert_eq!(timeout, Some(45.5));
    let coalition = form(&folder).expect("a coalition");
    let plans = synthesize(&folder, &coalition);
    let main = &plans.robot("r1").expect("r1's plans").main;
    let wait = main
        .iter()
        .find(|s| s.kind == StepKind::Wait)
        .expect("a wait on the human task");
    assert_eq!(
        (wait.done_when.as_deref(), wait.timeout_s),
        (Some("loaded"), Some(45.5))
    );
    assert_eq!(
        wait.to_string(),
        "wait load <- environment (human, on loaded, timeout 45.5 s)"
    );
    // The plan's JSON names it; a wait without one has no such field.
    let json = serde_json::to_string(wait).expect("json");
    assert!(json.contains(r#""timeout_s":45.5"#), "{json}");
    let without = loaded("none", &mission("", "", "")).expect("loads");
    let plans = synthesize(&without, &form(&without).expect("a coalition"));
    let json = serde_json::to_string(&plans).expect("json");
    assert!(!json.contains("timeout_s"), "{json}");
}

#[test]
fn bad_timeouts_are_located_errors() {
    for (tag, value) in [("zero", "0"), ("negative", "-3"), ("overflowing", "1e999")] {
        let errors =
            loaded(tag, &mission(&format!(", timeout_s: {value}"), "", "")).expect_err("refused");
        let shown = if tag == "overflowing" { "inf" } else { value };
        let expected = format!(
            "mission.yaml:10:64: `timeout_s: {shown}` of task `load` must be a positive number of seconds (how long a robot waits for the task's `done_when` event before it fails the task); give one, or remove it to wait as long as the mission runs"
        );
        assert_eq!(errors.len(), 1, "{tag}: {errors:?}");
        assert!(errors[0].starts_with(&expected), "{tag}: {errors:?}");
    }
    // `.inf` and `.nan` are not numbers of a mission file at all.
    for value in [".inf", ".nan"] {
        let errors =
            loaded(value, &mission(&format!(", timeout_s: {value}"), "", "")).expect_err("refused");
        assert_eq!(
            errors,
            [format!(
                "mission.yaml:10:64: `{value}` is not a number; write a number such as `1.5`; see docs/mission-format.md for this file's format"
            )]
        );
    }
    let errors = loaded("text", &mission(", timeout_s: soon", "", "")).expect_err("refused");
    assert_eq!(errors.len(), 1, "{errors:?}");
    assert!(
        errors[0].starts_with("mission.yaml:10:") && errors[0].contains("soon"),
        "{errors:?}"
    );
}

#[test]
fn a_timeout_belongs_to_human_tasks_only() {
    let errors = loaded("managed", &mission("", ", timeout_s: 10", "")).expect_err("refused");
    assert_eq!(
        errors,
        [
            "mission.yaml:11:58: task `work` belongs to managed role `robot`: `timeout_s` bounds how long robots wait for a human task's `done_when` event, so it does not apply; remove it"
        ]
    );
    let errors = loaded("abstract", &mission("", "", "\n  timeout_s: 10")).expect_err("refused");
    assert_eq!(
        errors,
        [
            "mission.yaml:9:14: abstract task `all` cannot have `timeout_s`; remove it (see docs/mission-format.md, task kinds)"
        ]
    );
}
