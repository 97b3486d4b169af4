//! The out-of-tree plugin workflow as a user runs it, in Rust and in Python:
//! `adaptask plugin new` scaffolds a trigger in a temporary folder, the test
//! edits its one function (`decide`) to the food-delivery logic, `adaptask
//! plugin build` builds and checks it; then
//!
//! - every food-delivery scenario runs through the product runtime
//!   (`EmbeddedRun`) with the three alternatives redeployed to use the new
//!   trigger instead of the shipped ones, and chooses what the shipped
//!   triggers choose;
//! - `adaptask run` (without alternative 3) and `adaptask deploy --plugin`
//!   from a second process put it into a running mission, which selects it.
//!
//! The scaffolded crates build with a shared `CARGO_TARGET_DIR` and
//! componentize-py is installed once, both under `target/`, so repeated runs
//! are fast. Every wait is bounded by a watchdog.

use std::io::{BufRead, BufReader};
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::{Duration, Instant};

use adaptask_coordinator::DeployRequest;
use adaptask_robot::Happening;
use adaptask_run::{EmbeddedRun, RunConfig, RunReport};

const WATCHDOG: Duration = Duration::from_secs(300);
/// Simulation steps after which an embedded run counts as stuck.
const WATCHDOG_STEPS: u64 = 40_000;
/// The shipped trigger of each alternative, and the rule of the new trigger that replaces it.
const RULES: [(&str, &str); 3] = [
    ("trigger-self-care-or-company", "self-care-or-company"),
    ("trigger-needs-help-alone", "needs-help-alone"),
    ("trigger-bedridden-alone", "bedridden-alone"),
];

fn repo() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

fn mission() -> PathBuf {
    repo().join("missions/food-delivery")
}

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

/// Runs a command to its end; panics with its output unless it succeeds.
/// Returns its standard output.
fn succeed(command: &mut Command, what: &str) -> String {
    let out = command.output().unwrap_or_else(|e| panic!("{what}: {e}"));
    let stdout = String::from_utf8_lossy(&out.stdout).into_owned();
    assert!(
        out.status.success(),
        "{what} failed:\n{stdout}{}",
        String::from_utf8_lossy(&out.stderr)
    );
    stdout
}

/// Where the function starting with `start` lies in `source`: through its
/// closing `}` line (Rust), or up to the next top-level line (Python).
fn function_span(source: &str, start: &str, lang: &str) -> (usize, usize) {
    let begin = source
        .find(start)
        .unwrap_or_else(|| panic!("no `{start}` in the template:\n{source}"));
    let rest = &source[begin..];
    let len = match lang {
        "rust" => rest.find("\n}\n").expect("end of the Rust function") + 3,
        _ => {
            let mut offset = rest.find('\n').expect("a body") + 1;
            for line in rest[offset..].split_inclusive('\n') {
                if !line.trim().is_empty() && !line.starts_with(char::is_whitespace) {
                    break;
                }
                offset += line.len();
            }
            offset
        }
    };
    (begin, begin + len)
}

const RUST_DECIDE: &str = r#"fn decide(ctx: &Context) -> Result<Verdict, String> {
    let patient = param(ctx, "patient")?;
    let room = param(ctx, "room")?;
    // The rule of the alternative; the check's smoke call passes none.
    let rule = param(ctx, "rule").unwrap_or("bedridden-alone");
    let key = format!("{patient}.mobility");
    let mobility = adaptask::mission::knowledge::get(&key)
        .ok_or_else(|| format!("no clinical record `{key}`"))?;
    let others = perception::count_in_room(room, Some(patient))?;
    let alone = others == 0;
    let holds = match rule {
        "self-care-or-company" => mobility == "self-sufficient" || !alone,
        "needs-help-alone" => mobility != "self-sufficient" && alone,
        "bedridden-alone" => mobility == "bedridden" && alone,
        other => return Err(format!("unknown rule `{other}`")),
    };
    Ok(Verdict {
        holds,
        reason: format!("{patient} {mobility}, {others} other people in {room}"),
    })
}
"#;

const PYTHON_DECIDE: &str = r#"def decide(ctx: Context) -> Verdict:
    # The rule of the alternative; the check's smoke call passes none.
    rule = next((p.value for p in ctx.params if p.name == "rule"), "bedridden-alone")
    return food_delivery.verdict(ctx, rule)

"#;

/// Scaffolds `name` in `lang`, gives it the food-delivery logic (in Python:
/// the shipped `plugins/python/common/food_delivery.py`), builds and checks
/// it; returns the component's path.
fn scaffold_and_build(home: &Path, name: &str, lang: &str) -> PathBuf {
    let dir = home.join(name);
    let created = succeed(
        adaptask(home)
            .args([
                "plugin", "new", name, "--world", "trigger", "--lang", lang, "--out",
            ])
            .arg(&dir),
        "adaptask plugin new",
    );
    assert!(created.contains("edit:"), "{created}");
    let readme = std::fs::read_to_string(dir.join("README.md")).expect("README");
    assert_eq!(readme.lines().count(), 3, "edit, build, deploy:\n{readme}");
    let (file, start, body) = match lang {
        "rust" => ("src/lib.rs", "fn decide(", RUST_DECIDE),
        _ => ("app.py", "def decide(", PYTHON_DECIDE),
    };
    let path = dir.join(file);
    let mut source = std::fs::read_to_string(&path).expect("the file to edit");
    let (begin, end) = function_span(&source, start, lang);
    source.replace_range(begin..end, body);
    if lang == "python" {
        // Modules are imported at the top: the build snapshots them.
        source = format!("import food_delivery\n{source}");
    }
    std::fs::write(&path, source).expect("edit");
    if lang == "python" {
        std::fs::copy(
            repo().join("plugins/python/common/food_delivery.py"),
            dir.join("food_delivery.py"),
        )
        .expect("the shipped logic");
    }
    let built = succeed(
        adaptask(home).args(["plugin", "build"]).arg(&dir),
        "adaptask plugin build",
    );
    assert!(built.contains("OK:"), "the check passed:\n{built}");
    let component = dir.join("build").join(format!("{name}.wasm"));
    // The check compiled it into the run's AOT cache: runs load it from there.
    let host = adaptask_plugin_host::PluginHost::new(adaptask_plugin_host::HostConfig {
        cache_dir: Some(home.join("cache/adaptask/aot")),
        ..Default::default()
    })
    .expect("plugin host");
    let bytes = std::fs::read(&component).expect("component");
    let entry = host.cache_entry(&bytes).expect("a cache entry path");
    assert!(entry.is_file(), "{} was not cached", entry.display());
    assert_eq!(
        built.lines().last().map(str::trim),
        Some(component.to_str().expect("utf-8 path")),
        "the last line is the component's path:\n{built}"
    );
    component
}

/// The alternative file `file` of the mission, its trigger replaced by
/// `plugin` with the shipped trigger's rule (or `rule`, if given).
fn rewritten(file: &str, plugin: &str, rule: Option<&str>) -> (PathBuf, String) {
    let path = mission().join("alternatives").join(file);
    let yaml = std::fs::read_to_string(&path).expect("alternative file");
    let (shipped, shipped_rule) = RULES
        .iter()
        .find(|(shipped, _)| yaml.contains(&format!("plugin: {shipped}\n")))
        .unwrap_or_else(|| panic!("{file} names no shipped trigger"));
    let old = format!("plugin: {shipped}\n  params: {{ patient: inpatient, room: patient_room }}");
    assert!(
        yaml.contains(&old),
        "{file}: the trigger block changed:\n{yaml}"
    );
    let rule = rule.unwrap_or(shipped_rule);
    let new = format!(
        "plugin: {plugin}\n  params: {{ patient: inpatient, room: patient_room, rule: {rule} }}"
    );
    (path, yaml.replace(&old, &new))
}

fn config(scenario: &Path, cache: &Path) -> RunConfig {
    let mut config = RunConfig::new(mission());
    config.scenario = Some(scenario.to_path_buf());
    config.cache_dir = Some(cache.to_path_buf());
    config
}

fn run_to_end(mut run: EmbeddedRun, what: &str) -> RunReport {
    let report = run.run(WATCHDOG_STEPS).expect("the run steps");
    assert_eq!(report.failure, None, "{what}: {:#?}", report.happenings);
    assert!(report.completed, "{what}: stopped by the watchdog");
    report
}

/// An embedded run of `scenario` whose three alternatives are redeployed,
/// once the coalition runs, to use `plugin` (with `rules`: file → rule; the
/// shipped trigger's rule for the others).
fn redeployed(
    scenario: &Path,
    cache: &Path,
    plugin: &str,
    bytes: &[u8],
    rules: &[(&str, &str)],
) -> EmbeddedRun {
    let mut run = EmbeddedRun::new(&config(scenario, cache)).expect("run");
    // Deploys are taken once the coalition runs: wait for the first task.
    while !run
        .robots()
        .iter()
        .flat_map(|r| r.happenings())
        .any(|h| matches!(h, Happening::Started { .. }))
    {
        assert!(run.steps() < WATCHDOG_STEPS, "nobody started");
        run.step().expect("the run steps");
    }
    for file in [
        "tray_handover.yaml",
        "assistant_places_meal.yaml",
        "bed_table_service.yaml",
    ] {
        let rule = rules.iter().find(|(f, _)| *f == file).map(|(_, r)| *r);
        let (path, yaml) = rewritten(file, plugin, rule);
        run.coordinator()
            .deploy(DeployRequest {
                path,
                yaml,
                plugins: vec![(plugin.to_string(), bytes.to_vec())],
            })
            .unwrap_or_else(|e| panic!("redeploying {file} with {plugin}: {e}"));
    }
    run
}

/// Every scenario with the shipped triggers, then with `component` in their
/// place: same choices. A control run shows that `component` decides: given
/// another rule, alternative 3 no longer holds for a lone bedridden patient.
fn same_choices_as_the_shipped_triggers(home: &Path, component: &Path, plugin: &str) {
    let bytes = std::fs::read(component).expect("component");
    let cache = home.join("cache/adaptask/aot");
    let scenarios = adaptask_run::scenario_files(&mission().join("scenarios")).expect("scenarios");
    assert!(scenarios.len() >= 5, "{scenarios:?}");
    for scenario in &scenarios {
        let name = scenario.file_name().unwrap_or_default().to_string_lossy();
        let shipped = run_to_end(
            EmbeddedRun::new(&config(scenario, &cache)).expect("run"),
            &format!("{name}, shipped triggers"),
        );
        let run = redeployed(scenario, &cache, plugin, &bytes, &[]);
        let scaffolded = run_to_end(run, &format!("{name}, {plugin}"));
        assert_eq!(scaffolded.choices, shipped.choices, "{name} with {plugin}");
        assert!(!shipped.choices.is_empty(), "{name}: a choice was made");
    }
    let scenario = mission().join("scenarios/bedridden-alone.yaml");
    let rules = [("bed_table_service.yaml", "self-care-or-company")];
    let control = run_to_end(
        redeployed(&scenario, &cache, plugin, &bytes, &rules),
        "control",
    );
    assert_eq!(
        control.choices.get("deliver_meal").map(String::as_str),
        Some("assistant_places_meal"),
        "{plugin} decides with the rule it is given"
    );
}

/// `adaptask run` without alternative 3 in a bedridden-alone scenario;
/// `adaptask deploy` of alternative 3 using `component` from a second
/// process; the run selects it.
fn deployed_into_a_running_mission(home: &Path, component: &Path, plugin: &str) {
    let (_, yaml) = rewritten("bed_table_service.yaml", plugin, None);
    let alternative = home.join("bed_table_service.yaml");
    std::fs::write(&alternative, yaml).expect("alternative file");
    let mut child = adaptask(home)
        .arg("run")
        .arg(mission())
        .args([
            "--without",
            "bed_table_service",
            "--speed",
            "20",
            "--scenario",
        ])
        .arg(mission().join("scenarios/bedridden-alone.yaml"))
        .stdout(Stdio::piped())
        .stderr(Stdio::inherit())
        .spawn()
        .expect("adaptask run starts");
    let pid = child.id();
    let done = Arc::new(AtomicBool::new(false));
    let watchdog = {
        let done = done.clone();
        std::thread::spawn(move || {
            let deadline = Instant::now() + WATCHDOG;
            while !done.load(Ordering::Relaxed) && Instant::now() < deadline {
                std::thread::park_timeout(Duration::from_millis(200));
            }
            if !done.load(Ordering::Relaxed) {
                // The run hangs: kill it, which ends its output and fails the test below.
                let _ = Command::new("kill").arg(pid.to_string()).status();
            }
        })
    };
    let mut lines = BufReader::new(child.stdout.take().expect("stdout")).lines();
    let mut seen = Vec::new();
    for line in lines.by_ref() {
        let line = line.expect("run output");
        seen.push(line.clone());
        if line.contains("coalition formed") {
            break;
        }
    }
    let deployed = succeed(
        adaptask(home)
            .arg("deploy")
            .arg(&alternative)
            .arg("--plugin")
            .arg(component),
        "adaptask deploy",
    );
    assert!(deployed.contains("bed_table_service"), "deploy: {deployed}");
    seen.extend(lines.map_while(Result::ok));
    let status = child.wait().expect("the run exits");
    done.store(true, Ordering::Relaxed);
    watchdog.thread().unpark();
    let _ = watchdog.join();
    let log = seen.join("\n");
    assert!(status.success(), "the run failed:\n{log}");
    assert!(
        log.contains("deliver_meal → bed_table_service"),
        "the deployed trigger chose alternative 3:\n{log}"
    );
}

fn workflow(lang: &str) {
    let home = tempfile::tempdir().expect("temp dir");
    let plugin = format!("food-rules-{lang}");
    let component = scaffold_and_build(home.path(), &plugin, lang);
    same_choices_as_the_shipped_triggers(home.path(), &component, &plugin);
    deployed_into_a_running_mission(home.path(), &component, &plugin);
}

#[test]
fn a_rust_trigger_scaffolded_out_of_tree_chooses_like_the_shipped_ones_and_deploys() {
    workflow("rust");
}

#[test]
fn a_python_trigger_scaffolded_out_of_tree_chooses_like_the_shipped_ones_and_deploys() {
    workflow("python");
}

#[test]
fn the_shipped_python_triggers_build_and_decide_as_the_rust_ones_in_the_check() {
    // The check's smoke calls: the patient alone, for each mobility.
    let expected = [
        ("trigger-self-care-or-company", [true, false, false]),
        ("trigger-needs-help-alone", [false, true, true]),
        ("trigger-bedridden-alone", [false, false, true]),
    ];
    let home = tempfile::tempdir().expect("temp dir");
    let copy = home.path().join("python");
    for (dir, _) in &expected {
        for sub in ["common", dir] {
            std::fs::create_dir_all(copy.join(sub)).expect("mkdir");
            for entry in std::fs::read_dir(repo().join("plugins/python").join(sub)).expect("dir") {
                let path = entry.expect("entry").path();
                if path.is_file() {
                    std::fs::copy(&path, copy.join(sub).join(path.file_name().expect("name")))
                        .expect("copy");
                }
            }
        }
    }
    for (dir, verdicts) in expected {
        let built = succeed(
            adaptask(home.path())
                .args(["plugin", "build"])
                .arg(copy.join(dir)),
            "adaptask plugin build",
        );
        assert!(built.contains("OK:"), "{dir}: {built}");
        for (mobility, holds) in ["self-sufficient", "needs-help", "bedridden"]
            .iter()
            .zip(verdicts)
        {
            assert!(
                built.contains(&format!("with {mobility} patient alone → {holds}")),
                "{dir}, {mobility}: {built}"
            );
        }
    }
}

#[test]
fn wit_writes_the_package_the_binary_speaks() {
    let home = tempfile::tempdir().expect("temp dir");
    let out = home.path().join("wit");
    let printed = succeed(
        adaptask(home.path()).args(["wit", "--out"]).arg(&out),
        "adaptask wit",
    );
    assert!(printed.contains("adaptask:mission@"), "{printed}");
    for entry in std::fs::read_dir(repo().join("wit")).expect("wit/") {
        let path = entry.expect("entry").path();
        let name = path.file_name().expect("name");
        assert_eq!(
            std::fs::read_to_string(out.join(name)).expect("written"),
            std::fs::read_to_string(&path).expect("source"),
            "{}",
            name.to_string_lossy()
        );
    }
}

#[test]
fn the_skill_templates_build_and_pass_the_check_as_scaffolded() {
    let home = tempfile::tempdir().expect("temp dir");
    for lang in ["rust", "python"] {
        let name = format!("my-skill-{lang}");
        let dir = home.path().join(&name);
        let created = succeed(
            adaptask(home.path())
                .args([
                    "plugin", "new", &name, "--world", "skill", "--lang", lang, "--out",
                ])
                .arg(&dir),
            "adaptask plugin new",
        );
        let readme = std::fs::read_to_string(dir.join("README.md")).expect("README");
        assert_eq!(readme.lines().count(), 3, "edit, build, deploy:\n{readme}");
        let edit = if lang == "rust" {
            "src/lib.rs"
        } else {
            "skill_run.py"
        };
        assert!(created.contains(edit), "{created}");
        let built = succeed(
            adaptask(home.path()).args(["plugin", "build"]).arg(&dir),
            "adaptask plugin build",
        );
        assert!(built.contains("OK:"), "{lang}: {built}");
    }
}
