//! Deeply nested mission files are rejected with a located error, never a
//! stack overflow. Every load runs on a thread with a 2 MiB stack (the
//! default of a test thread; `adaptask check` runs on an 8 MiB main thread),
//! so the test does not depend on `RUST_MIN_STACK`.

use std::fmt::Write as _;
use std::path::PathBuf;

use adaptask_mission::{
    MAX_FLOW_DEPTH, MAX_TASK_DEPTH, MAX_YAML_DEPTH, check_plans, dot, form, load,
    parse_alternative, synthesize,
};

const STACK: usize = 2 * 1024 * 1024;

/// Runs `f` on a fresh thread with a 2 MiB stack.
fn on_small_stack<T: Send + 'static>(f: impl FnOnce() -> T + Send + 'static) -> T {
    std::thread::Builder::new()
        .stack_size(STACK)
        .spawn(f)
        .expect("spawns a thread")
        .join()
        .expect("the thread does not panic")
}

/// A mission folder under the system temp dir, removed when dropped.
struct Folder(PathBuf);

impl Folder {
    fn new(tag: &str, mission: &str) -> Self {
        let dir =
            std::env::temp_dir().join(format!("adaptask-nesting-{tag}-{}", std::process::id()));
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

    fn file(&self, name: &str) -> String {
        self.0.join(name).display().to_string()
    }
}

impl Drop for Folder {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.0);
    }
}

/// `mission.yaml` (or, with `alternative`, an alternative file) whose root
/// is a chain of `levels` tasks in block style, as a person would write it,
/// two columns of indentation per level; task `t<i>` is at level `i`, see
/// [`block_name_at`].
fn block_chain(levels: usize, alternative: bool) -> String {
    let mut out = String::with_capacity(levels * (8 * levels + 64));
    if alternative {
        out.push_str("name: deep\nrefines: adapt\npriority: 1\ntrigger: { plugin: t }\n");
        out.push_str("roles: { r: { managed: true } }\nroot:\n");
    } else {
        out.push_str("name: deep\nroles:\n  r: { managed: true }\nroot:\n");
    }
    for i in 1..=levels {
        let pad = " ".repeat(2 * i);
        if i == 1 {
            let _ = writeln!(out, "{pad}task: t1");
        } else {
            let _ = writeln!(out, "{}- task: t{i}", " ".repeat(2 * i - 2));
        }
        if i == levels {
            let _ = writeln!(out, "{pad}role: r\n{pad}skill: work");
        } else {
            let _ = writeln!(
                out,
                "{pad}method: m{i}\n{pad}order: sequential\n{pad}subtasks:"
            );
        }
    }
    out
}

/// The line and column of task `t<level>`'s name in [`block_chain`]: after
/// the header (4 lines for a mission, 6 for an alternative) each level has
/// 4 lines, and `- task: ` starts at column `2 level - 1`.
fn block_name_at(level: usize, alternative: bool) -> (usize, usize) {
    let header = if alternative { 6 } else { 4 };
    (header + 4 * (level - 1) + 1, 2 * level + 7)
}

fn expect_too_deep(report: &str, file: &str) {
    let (line, col) = block_name_at(MAX_TASK_DEPTH + 1, file == "deep.yaml");
    let expected = format!(
        "{file}:{line}:{col}: task `t{}` is nested {} levels deep, beyond the limit of {MAX_TASK_DEPTH} levels of tasks",
        MAX_TASK_DEPTH + 1,
        MAX_TASK_DEPTH + 1,
    );
    assert!(
        report.starts_with(&expected),
        "expected `{expected}...`, got:\n{report}"
    );
    assert_eq!(report.lines().count(), 1, "one error: {report}");
}

#[test]
fn a_tree_at_the_limit_loads_and_synthesizes_on_a_small_stack() {
    let folder = Folder::new("limit", &block_chain(MAX_TASK_DEPTH, false));
    let dir = folder.0.clone();
    let steps = on_small_stack(move || {
        let folder = load(&dir).unwrap_or_else(|e| panic!("{MAX_TASK_DEPTH} levels load:\n{e}"));
        let coalition = form(&folder).expect("a coalition");
        let plans = synthesize(&folder, &coalition);
        check_plans(&folder, &plans).expect("plans pass the checks");
        let _ = dot::ihtn(&folder);
        plans.robots[0].main.len()
    });
    assert_eq!(steps, 1);
}

#[test]
fn one_level_beyond_the_limit_is_a_located_error() {
    let folder = Folder::new("beyond", &block_chain(MAX_TASK_DEPTH + 1, false));
    let dir = folder.0.clone();
    let report = on_small_stack(move || load(&dir).expect_err("too deep").to_string());
    expect_too_deep(&report, &folder.file("mission.yaml"));
}

#[test]
fn three_thousand_levels_are_an_error_not_a_stack_overflow() {
    // In flow style (in block style 3,000 levels are 36 MB of indentation,
    // beyond the 1 MiB file limit that refuses them first): about 180 kB,
    // 6,000 nested flow collections. The YAML scanner reads ahead through
    // them and stops at its limit before any task's event is read: that is
    // the one error, where the 256th collection opens.
    let mut tree = "{task: t3000, role: r, skill: work}".to_string();
    for i in (1..3_000).rev() {
        tree = format!("{{task: t{i}, method: m{i}, order: sequential, subtasks: [{tree}]}}");
    }
    let mission = format!("name: deep\nroles:\n  r: {{ managed: true }}\nroot: {tree}\n");
    assert!(mission.len() < 1 << 20, "{} bytes", mission.len());
    let line = mission.lines().nth(3).expect("line 4");
    let col = line
        .char_indices()
        .filter(|(_, c)| matches!(c, '[' | '{'))
        .nth(MAX_FLOW_DEPTH)
        .map(|(i, _)| i + 1)
        .expect("the 256th bracket");
    let folder = Folder::new("3000", &mission);
    let dir = folder.0.clone();
    let report = on_small_stack(move || load(&dir).expect_err("too deep").to_string());
    let expected = format!(
        "{}:4:{col}: YAML flow collections (`[...]`, `{{...}}`) nested more than {MAX_FLOW_DEPTH} levels deep",
        folder.file("mission.yaml"),
    );
    assert!(report.starts_with(&expected), "{expected}\n{report}");
    assert_eq!(report.lines().count(), 1, "one error: {report}");
}

#[test]
fn an_alternative_beyond_the_limit_is_a_located_error() {
    let text = block_chain(MAX_TASK_DEPTH + 1, true);
    let base = Folder::new("alternative", &block_chain(2, false));
    let base_dir = base.0.clone();
    let report = on_small_stack(move || {
        let folder = load(&base_dir).expect("the small mission loads");
        parse_alternative("deep.yaml", &text, &folder)
            .expect_err("too deep")
            .to_string()
    });
    expect_too_deep(&report, "deep.yaml");
}

#[test]
fn ten_thousand_levels_are_an_error_not_a_stack_overflow() {
    // A task tree of 10,000 levels in block style is 400 MB of indentation
    // (two columns per level); nested sequences reach the same recursive
    // YAML loader with one line: `- - - ...` inside a task's `params`.
    let mission = format!(
        "name: deep\nroles:\n  r: {{ managed: true }}\nroot:\n  task: t1\n  role: r\n  skill: work\n  params:\n    p:\n    {}x\n",
        "- ".repeat(10_000)
    );
    let folder = Folder::new("10000", &mission);
    let dir = folder.0.clone();
    let report = on_small_stack(move || load(&dir).expect_err("too deep").to_string());
    // Levels: the top-level mapping 1, `root` 2, `params` 3; the k-th `- `
    // (from column 5) opens level k + 3: level MAX + 1 is the (MAX - 2)th.
    let col = 5 + 2 * (MAX_YAML_DEPTH - 3);
    let expected = format!(
        "{}:10:{col}: YAML nested more than {MAX_YAML_DEPTH} levels deep",
        folder.file("mission.yaml")
    );
    assert!(report.starts_with(&expected), "{expected}\n{report}");
}

#[test]
fn flow_style_nesting_is_limited_the_same_way() {
    let mut tree = format!("{{task: t{}, role: r, skill: work}}", MAX_TASK_DEPTH + 1);
    for i in (1..=MAX_TASK_DEPTH).rev() {
        tree = format!("{{task: t{i}, method: m{i}, order: sequential, subtasks: [{tree}]}}");
    }
    let mission = format!("name: deep\nroles:\n  r: {{ managed: true }}\nroot: {tree}\n");
    let col = mission
        .lines()
        .nth(3)
        .and_then(|l| l.find(&format!("t{}", MAX_TASK_DEPTH + 1)))
        .expect("the deepest task is on line 4")
        + 1;
    let folder = Folder::new("flow", &mission);
    let dir = folder.0.clone();
    let report = on_small_stack(move || load(&dir).expect_err("too deep").to_string());
    let expected = format!(
        "{}:4:{col}: task `t{}` is nested",
        folder.file("mission.yaml"),
        MAX_TASK_DEPTH + 1
    );
    assert!(report.starts_with(&expected), "{expected}\n{report}");
}

#[test]
fn deep_yaml_outside_a_task_tree_is_an_error_too() {
    // Ten thousand nested sequences on one line, in map.yaml.
    let map = format!(
        "places:\n  home: {{ x: 0, y: 0 }}\nroutes:\n  {}[home, home]\n",
        "- ".repeat(10_000)
    );
    let folder = Folder::new("yaml", &block_chain(2, false));
    std::fs::write(folder.0.join("map.yaml"), map).expect("writes");
    let dir = folder.0.clone();
    let report = on_small_stack(move || load(&dir).expect_err("too deep").to_string());
    // The top-level mapping is level 1; the k-th `- ` (from column 3) opens
    // level k + 1: level MAX + 1 is the MAX-th one.
    let col = 3 + 2 * (MAX_YAML_DEPTH - 1);
    let expected = format!(
        "{}:4:{col}: YAML nested more than {MAX_YAML_DEPTH} levels deep",
        folder.file("map.yaml")
    );
    assert!(report.starts_with(&expected), "{expected}\n{report}");
}
