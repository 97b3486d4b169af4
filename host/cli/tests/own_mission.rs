//! A user's own mission, end to end, with nothing but the `adaptask`
//! binary: the linen-delivery mission of `tests/data/linen-delivery` (its
//! own map, objects, actions, scenarios and two alternatives) is copied into
//! a temporary folder; `adaptask plugin new` scaffolds into its `plugins/` a
//! Python trigger, a Rust trigger and a Rust skill, whose one function the
//! test edits as a user would; then, with no build or deploy step,
//!
//! - `adaptask check` builds the three projects (one progress line each)
//!   and passes; a second `check` builds nothing;
//! - `adaptask run` completes every scenario (embedded, and one with
//!   `--processes`) with the choice the scenario expects, the Python trigger
//!   choosing the nurse and the Rust ones stowing the linen in the cupboard;
//! - a folder plugin that uses a shipped plugin's name, or that is used as
//!   the wrong world, is a located error.
//!
//! The Rust projects build with the shared `CARGO_TARGET_DIR` of the plugin
//! workflow test and componentize-py is installed once, both under
//! `target/`, so repeated runs are fast. Every run is bounded by the
//! mission's time bound (simulated) and the binary's watchdog.

use std::path::Path;
use std::process::{Command, Output};

mod common;
use common::{copy_folder, repo, text};

/// The `adaptask` binary with a private run and cache folder (`home`), the
/// scaffolded crates' shared target folder and the shared tools folder.
fn adaptask(home: &Path) -> Command {
    let mut command = Command::new(env!("CARGO_BIN_EXE_adaptask"));
    command
        .env("XDG_RUNTIME_DIR", home)
        .env("XDG_CACHE_HOME", home.join("cache"))
        .env("CARGO_TARGET_DIR", repo().join("target/plugin-workflow"))
        .env("ADAPTASK_TOOLS_DIR", repo().join("target/plugin-tools"))
        .env_remove("RUST_LOG");
    command
}

fn output(command: &mut Command, what: &str) -> Output {
    command.output().unwrap_or_else(|e| panic!("{what}: {e}"))
}

/// Runs a command to its end; panics with its output unless it succeeds.
fn succeed(command: &mut Command, what: &str) -> Output {
    let out = output(command, what);
    assert!(out.status.success(), "{what} failed:\n{}", text(&out));
    out
}

/// Replaces the function starting at `start` in `file` (through its closing
/// line: `}` at column 0 in Rust, the next top-level line in Python).
fn replace_function(file: &Path, start: &str, body: &str) {
    let mut source = std::fs::read_to_string(file).expect("the file to edit");
    let begin = source
        .find(start)
        .unwrap_or_else(|| panic!("no `{start}` in {}:\n{source}", file.display()));
    let rest = &source[begin..];
    let len = if file.extension().is_some_and(|e| e == "rs") {
        rest.find("\n}\n").expect("end of the Rust function") + 3
    } else {
        let mut offset = rest.find('\n').expect("a body") + 1;
        for line in rest[offset..].split_inclusive('\n') {
            if !line.trim().is_empty() && !line.starts_with(char::is_whitespace) {
                break;
            }
            offset += line.len();
        }
        offset
    };
    source.replace_range(begin..begin + len, body);
    std::fs::write(file, source).expect("edit");
}

const NURSE_ON_WARD: &str = r#"def decide(ctx: Context) -> Verdict:
    room = param(ctx, "room")
    nurses = perception.count_kind_in_room(room, "nurse")
    return Verdict(holds=nurses > 0, reason=f"{nurses} nurse(s) in {room}")

"#;

const CUPBOARD_FREE: &str = r#"fn decide(ctx: &Context) -> Result<Verdict, String> {
    let object = param(ctx, "object")?;
    let wanted = param(ctx, "state")?;
    let info = perception::object_state(object).ok_or_else(|| format!("no object `{object}`"))?;
    Ok(Verdict {
        holds: info.state == wanted,
        reason: format!("{object} is {}", info.state),
    })
}
"#;

/// The skill acts on the task's `object` with the task's `action` and
/// waits for the world's answer.
const LINEN_ACT: &str = r#"    fn tick(&self) -> Status {
        let (action, object) = match (self.param("action"), self.param("object")) {
            (Ok(action), Ok(object)) => (action.to_string(), object.to_string()),
            (Err(reason), _) | (_, Err(reason)) => return Status::Failure(reason),
        };
        if !self.started.replace(true) {
            if let CommandOutcome::Refused(reason) = adaptask::mission::actions::act(&action, &object) {
                return Status::Failure(format!("cannot {action} {object}: {reason}"));
            }
        }
        match perception::action() {
            ActionStatus::Done => Status::Success,
            ActionStatus::Failed(reason) => Status::Failure(format!("{action} {object}: {reason}")),
            ActionStatus::Idle | ActionStatus::InProgress => Status::Running,
        }
    }
"#;

/// Scaffolds the mission's three plugins into `mission/plugins/` and edits
/// their one function.
fn scaffold_plugins(home: &Path, mission: &Path) {
    let plugins = mission.join("plugins");
    for (name, world, lang, dir) in [
        (
            "trigger-nurse-on-ward",
            "trigger",
            "python",
            "nurse-on-ward",
        ),
        ("trigger-cupboard-free", "trigger", "rust", "cupboard-free"),
        ("skill-linen-act", "skill", "rust", "linen-act"),
    ] {
        succeed(
            adaptask(home)
                .args([
                    "plugin", "new", name, "--world", world, "--lang", lang, "--out",
                ])
                .arg(plugins.join(dir)),
            "adaptask plugin new",
        );
    }
    replace_function(
        &plugins.join("nurse-on-ward/app.py"),
        "def decide(",
        NURSE_ON_WARD,
    );
    replace_function(
        &plugins.join("cupboard-free/src/lib.rs"),
        "fn decide(",
        CUPBOARD_FREE,
    );
    let skill = plugins.join("linen-act/src/lib.rs");
    // The template's `tick` drives to a place; the mission's acts on an object.
    let tick = std::fs::read_to_string(&skill)
        .expect("skill source")
        .find("    fn tick(&self) -> Status {")
        .expect("a tick");
    let source = std::fs::read_to_string(&skill).expect("skill source");
    let end = source[tick..].find("\n    }\n").expect("end of tick") + tick + 7;
    let mut edited = source.clone();
    edited.replace_range(tick..end, LINEN_ACT);
    let edited = edited.replace(
        "use adaptask::mission::types::{CommandOutcome, NavigationStatus, Param, Status};\nuse adaptask::mission::{motion, perception};",
        "use adaptask::mission::perception;\nuse adaptask::mission::types::{ActionStatus, CommandOutcome, Param, Status};",
    );
    let edited = edited.replace(
        "        if self.started.get() {\n            motion::stop();\n        }\n",
        "",
    );
    std::fs::write(&skill, edited).expect("edit the skill");
}

/// The lines of `out`'s stderr that announce a build.
fn build_lines(out: &Output) -> Vec<String> {
    String::from_utf8_lossy(&out.stderr)
        .lines()
        .filter(|l| l.starts_with("building the "))
        .map(str::to_string)
        .collect()
}

#[test]
fn a_mission_with_its_own_plugins_checks_and_runs_with_no_other_step() {
    let home = tempfile::tempdir().expect("temp dir");
    let mission = home.path().join("linen-delivery");
    copy_folder(&repo().join("host/cli/tests/data/linen-delivery"), &mission);
    scaffold_plugins(home.path(), &mission);

    let first = succeed(
        adaptask(home.path()).arg("check").arg(&mission),
        "the first check",
    );
    let built = build_lines(&first);
    assert_eq!(built.len(), 3, "one line per build:\n{}", text(&first));
    for name in [
        "trigger-nurse-on-ward",
        "trigger-cupboard-free",
        "skill-linen-act",
    ] {
        assert!(
            built.iter().any(|l| l.contains(&format!("`{name}`"))),
            "{name} built:\n{built:?}"
        );
    }
    assert!(
        built.iter().any(|l| l.contains("a Python build takes")),
        "{built:?}"
    );
    let summary = String::from_utf8_lossy(&first.stdout);
    assert!(summary.starts_with("ok: linen-delivery"), "{summary}");
    assert!(summary.contains("3 plugins of its own"), "{summary}");
    let second = succeed(
        adaptask(home.path()).arg("check").arg(&mission),
        "the second check",
    );
    assert_eq!(
        build_lines(&second),
        Vec::<String>::new(),
        "nothing rebuilt"
    );

    for (scenario, chosen, processes) in [
        ("nurse-on-ward", "give_to_nurse", false),
        ("cupboard-free", "stow_in_cupboard", false),
        ("cupboard-free", "stow_in_cupboard", true),
    ] {
        let mut command = adaptask(home.path());
        command
            .arg("run")
            .arg(&mission)
            .arg("--scenario")
            .arg(mission.join(format!("scenarios/{scenario}.yaml")));
        if processes {
            command.arg("--processes");
        }
        let out = succeed(&mut command, &format!("run {scenario}"));
        let stdout = String::from_utf8_lossy(&out.stdout);
        assert!(
            stdout.contains(&format!("chosen: hand_over_linen → {chosen}")),
            "{scenario} (processes: {processes}):\n{stdout}"
        );
        assert_eq!(build_lines(&out), Vec::<String>::new(), "run built nothing");
    }

    // The mission's own experiment.yaml, with its own plugins: the table,
    // the CSV and the chart, every case as expected.
    let out_dir = home.path().join("experiment-out");
    std::fs::create_dir_all(&out_dir).expect("out dir");
    let out = succeed(
        adaptask(home.path())
            .arg("experiment")
            .arg(&mission)
            .args(["--cases", "8", "--seed", "1", "--quiet"])
            .arg("--csv")
            .arg(out_dir.join("results.csv"))
            .arg("--chart")
            .arg(out_dir.join("chart.svg")),
        "experiment",
    );
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(
        stdout.contains("8 cases of seed 1") && stdout.contains("completed"),
        "{stdout}"
    );
    assert_eq!(
        build_lines(&out),
        Vec::<String>::new(),
        "experiment built nothing"
    );
    let csv = std::fs::read_to_string(out_dir.join("results.csv")).expect("csv");
    assert_eq!(csv.lines().count(), 9, "{csv}");
    for alternative in ["give_to_nurse", "stow_in_cupboard"] {
        assert!(csv.contains(alternative), "{alternative} in:\n{csv}");
    }
    assert!(out_dir.join("chart.svg").is_file() && out_dir.join("chart.png").is_file());

    // An edit is a rebuild of that project only, at the next command.
    let app = mission.join("plugins/cupboard-free/src/lib.rs");
    let source = std::fs::read_to_string(&app).expect("source");
    std::fs::write(&app, source.replace("is {}", "is now {}")).expect("edit");
    let after_edit = succeed(
        adaptask(home.path()).arg("check").arg(&mission),
        "check after an edit",
    );
    let rebuilt = build_lines(&after_edit);
    assert_eq!(rebuilt.len(), 1, "{rebuilt:?}");
    assert!(
        rebuilt[0].contains("`trigger-cupboard-free`") && rebuilt[0].contains("sources changed"),
        "{rebuilt:?}"
    );
}

#[test]
fn folder_plugins_that_clash_or_misfit_are_located() {
    let home = tempfile::tempdir().expect("temp dir");
    let mission = home.path().join("food-delivery");
    copy_folder(&repo().join("missions/food-delivery"), &mission);
    let plugins = mission.join("plugins");
    std::fs::create_dir_all(&plugins).expect("plugins/");
    let trigger = adaptask_plugin_artifacts::by_name("trigger-bedridden-alone").expect("shipped");

    // A component with a shipped plugin's name.
    std::fs::write(plugins.join("skill-navigate.wasm"), trigger.embedded).expect("write");
    let out = output(
        adaptask(home.path()).arg("check").arg(&mission),
        "check of a clash",
    );
    assert!(!out.status.success());
    let message = text(&out);
    assert!(
        message.contains("plugins/skill-navigate.wasm: plugin `skill-navigate` of the mission folder has the name of the shipped skill plugin `skill-navigate`"),
        "{message}"
    );
    std::fs::remove_file(plugins.join("skill-navigate.wasm")).expect("remove");

    // A trigger component named as a skill's plugin: located at the use.
    std::fs::write(plugins.join("skill-unfold-table.wasm"), trigger.embedded).expect("write");
    let skills = mission.join("skills.yaml");
    let yaml = std::fs::read_to_string(&skills).expect("skills.yaml");
    let renamed = yaml.replacen(
        "plugin: skill-unfold-bed-table",
        "plugin: skill-unfold-table",
        1,
    );
    assert_ne!(renamed, yaml);
    std::fs::write(&skills, renamed).expect("write skills.yaml");
    let out = output(
        adaptask(home.path()).arg("check").arg(&mission),
        "check of a misfit",
    );
    assert!(!out.status.success());
    let message = text(&out);
    assert!(message.contains("skills.yaml:"), "{message}");
    assert!(
        message.contains("plugin `skill-unfold-table` (skill `unfold_bed_table`) must be a skill plugin: the component"),
        "{message}"
    );
    assert!(message.contains("does not load as one"), "{message}");
}
