//! `experiment.yaml` for any mission: without it `scenarios` and
//! `experiment` refuse and say what to write; a bad one is refused with
//! every problem at `file:line:col`; the five missions beside food delivery
//! have one, and their generated scenarios build worlds.

use std::path::{Path, PathBuf};

use adaptask_experiment::{
    Expected, ExperimentError, ExperimentOptions, ExperimentSpec, generate, load_folder,
    read_cases_dir, run_experiment, write_cases,
};

fn missions() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../missions")
}

fn copy_dir(from: &Path, to: &Path) {
    std::fs::create_dir_all(to).expect("mkdir");
    for entry in std::fs::read_dir(from).expect("read dir") {
        let path = entry.expect("entry").path();
        let target = to.join(path.file_name().expect("name"));
        if path.is_dir() {
            copy_dir(&path, &target);
        } else {
            std::fs::copy(&path, &target).expect("copy");
        }
    }
}

/// A copy of mission `name` with `experiment` as its experiment.yaml (none: without one).
fn mission_copy(name: &str, experiment: Option<&str>) -> tempfile::TempDir {
    let dir = tempfile::tempdir().expect("temp dir");
    copy_dir(&missions().join(name), dir.path());
    let file = dir.path().join("experiment.yaml");
    match experiment {
        Some(text) => std::fs::write(&file, text).expect("written"),
        None => std::fs::remove_file(&file).expect("removed"),
    }
    dir
}

#[test]
fn without_experiment_yaml_every_entry_point_refuses_and_says_what_to_write() {
    let dir = mission_copy("lab-sample-logistics", None);
    let out = tempfile::tempdir().expect("temp dir");
    let errors = [
        generate(dir.path(), 4, 1).expect_err("no file"),
        write_cases(dir.path(), 4, 1, out.path()).expect_err("no file"),
        read_cases_dir(dir.path(), &dir.path().join("scenarios")).expect_err("no file"),
        run_experiment(dir.path(), &[], &ExperimentOptions::default()).expect_err("no file"),
    ];
    for error in errors {
        assert!(
            matches!(error, ExperimentError::NoExperimentFile { .. }),
            "{error:?}"
        );
        let text = error.to_string();
        for needle in [
            "has no experiment.yaml",
            &dir.path().join("experiment.yaml").display().to_string(),
            "`decisions`",
            "`rules`",
            "`observe`",
            "`factors`",
            "docs/experiment.md",
            "missions/food-delivery/experiment.yaml",
        ] {
            assert!(text.contains(needle), "`{needle}` missing from: {text}");
        }
    }
    assert_eq!(
        std::fs::read_dir(out.path()).expect("dir").count(),
        0,
        "nothing was written"
    );
}

const BAD: &str = "\
decisions:
  - task: deliver_food
    rules:
      - expect: tray_handover
  - task: deliver_meal
    rules:
      - when: { mobility: sleepy, company: alone }
        expect: [bed_table_service, teleport]
observe:
  mobility: { mobility_of: inpatient }
  company: { anyone_in: patient_ward, kinds: [visitor] }
areas:
  bed: { min: [-1.1, 3.0], max: [-0.1, 3.8] }
people:
  - id: inpatient
    kind: patient
    mobility: bedridden
    at: { area: sofa }
    colour: red
robots:
  turtlebot9: anywhere
objects:
  meal: cold
paper: { total: 40, completed: 33, failures_before: 3, failures_after: 3, adaptation_successes: 37, adaptation_failures: 0 }
";

#[test]
fn a_bad_experiment_yaml_is_refused_with_every_problem_located() {
    let dir = mission_copy("food-delivery", Some(BAD));
    let folder = load_folder(dir.path()).expect("the mission itself loads");
    let file = dir.path().join("experiment.yaml");
    let error = ExperimentSpec::load(dir.path(), &folder).expect_err("refused");
    let ExperimentError::ExperimentFile { path, problems } = &error else {
        panic!("{error:?}");
    };
    assert_eq!(path, &file);
    let text = error.to_string();
    let at = |line: usize, col: usize, what: &str| {
        let needle = format!("{}:{line}:{col}: {what}", file.display());
        assert!(text.contains(&needle), "`{needle}` missing from:\n{text}");
    };
    at(
        2,
        11,
        "unknown adaptable task `deliver_food` (known: deliver_meal)",
    );
    at(7, 27, "`mobility` never reads `sleepy`");
    at(
        8,
        37,
        "`teleport` is not an alternative of `deliver_meal` (its alternatives: bed_table_service, assistant_places_meal, tray_handover; or `none`)",
    );
    at(11, 25, "unknown room of map.yaml `patient_ward`");
    at(16, 11, "unknown kind of person `patient`");
    at(18, 17, "unknown area `sofa` (known: bed)");
    at(19, 5, "unknown field `colour` in a person");
    at(21, 3, "unknown robot of robots.yaml `turtlebot9`");
    at(23, 9, "object `meal` has no state `cold`");
    at(
        24,
        8,
        "`paper`: completed + failures_before + failures_after is 39, not the total 40",
    );
    // Every problem, in file order, and nothing generated from the file.
    assert!(
        problems
            .windows(2)
            .all(|w| (w[0].line, w[0].col) <= (w[1].line, w[1].col))
    );
    assert!(problems.len() >= 10, "{text}");
    assert!(generate(dir.path(), 2, 1).is_err());
}

#[test]
fn a_syntax_error_and_a_missing_field_are_located_too() {
    let dir = mission_copy(
        "food-delivery",
        Some("decisions:\n  - task: deliver_meal\n    rules: [\n"),
    );
    let folder = load_folder(dir.path()).expect("loads");
    let text = ExperimentSpec::load(dir.path(), &folder)
        .expect_err("refused")
        .to_string();
    assert!(text.contains("experiment.yaml:4:"), "{text}");
    let dir = mission_copy("food-delivery", Some("observe: {}\n"));
    let text = ExperimentSpec::load(dir.path(), &folder)
        .expect_err("refused")
        .to_string();
    assert!(text.contains("no `decisions`"), "{text}");
}

#[test]
fn a_check_that_free_false_turns_off_is_refused_where_written() {
    let text = "\
decisions:
  - task: deliver_meal
    rules:
      - expect: tray_handover
people:
  - id: inpatient
    kind: inpatient
    mobility: bedridden
    at: { position: { x: 1.0, y: 2.0 }, free: false, reachable_from: patient_room_door }
";
    let dir = mission_copy("food-delivery", Some(text));
    let folder = load_folder(dir.path()).expect("loads");
    let error = ExperimentSpec::load(dir.path(), &folder)
        .expect_err("refused")
        .to_string();
    let needle = "experiment.yaml:9:70: person `inpatient`'s spot: `reachable_from` is not checked with `free: false`; drop one of the two";
    assert!(error.contains(needle), "`{needle}` missing from:\n{error}");
}

/// Every mission beside food delivery, its decisions and its observations.
const OTHERS: [(&str, &[&str], &[&str]); 5] = [
    (
        "lab-sample-logistics",
        &["unload_sample"],
        &["lab_status", "technician"],
    ),
    (
        "medicine-logistics",
        &["dispense_medicine"],
        &["mobility", "posture", "nurse"],
    ),
    (
        "nursing-home-day",
        &["health_check", "dispense_medication"],
        &["conditions", "mobility"],
    ),
    (
        "vital-signs-monitoring",
        &["collect_vital_signs"],
        &["conditions", "mobility"],
    ),
    (
        "welcoming-visitors",
        &["assist_person"],
        &["needs_help", "post", "manager"],
    ),
];

#[test]
fn every_other_mission_writes_scenarios_that_build_worlds() {
    for (name, tasks, observations) in OTHERS {
        let mission = missions().join(name);
        let folder = load_folder(&mission).expect("mission loads");
        let spec =
            ExperimentSpec::load(&mission, &folder).unwrap_or_else(|e| panic!("{name}: {e}"));
        let decisions: Vec<&str> = spec.decisions.iter().map(|d| d.task.as_str()).collect();
        assert_eq!(decisions, tasks, "{name}");
        let names: Vec<&str> = spec.observations.iter().map(|o| o.name.as_str()).collect();
        assert_eq!(names, observations, "{name}");
        // write_cases builds every file into a world (adaptask_run::build_world).
        let out = tempfile::tempdir().expect("temp dir");
        let cases =
            write_cases(&mission, 12, 5, out.path()).unwrap_or_else(|e| panic!("{name}: {e}"));
        assert_eq!(cases.len(), 12);
        let csv = std::fs::read_to_string(out.path().join("cases.csv")).expect("cases.csv");
        let header = csv.lines().next().expect("header");
        let mut expected_header = vec!["case".to_string()];
        expected_header.extend(observations.iter().map(|o| o.to_string()));
        match tasks {
            [_] => expected_header.push("expected".into()),
            many => expected_header.extend(many.iter().map(|t| format!("expected {t}"))),
        }
        assert_eq!(header, expected_header.join(","), "{name}");
        assert_eq!(csv.lines().count(), 13);
        // What is written reads back the same.
        assert_eq!(
            read_cases_dir(&mission, out.path()).expect("read back"),
            cases,
            "{name}"
        );
        for case in &cases {
            assert_eq!(case.expected.len(), tasks.len());
            assert!(
                case.expected
                    .iter()
                    .all(|e| matches!(e, Expected::Alternative(_))),
                "{name}: {case:?}"
            );
            let text = std::fs::read_to_string(&case.path).expect("file");
            assert!(
                text.starts_with("# Generated by `adaptask scenarios`"),
                "{text}"
            );
        }
    }
}
