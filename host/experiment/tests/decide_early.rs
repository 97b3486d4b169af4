//! `--decide-early` on a mission of its own: food delivery with two
//! alternatives whose triggers read only the clinical record (the
//! inpatient's mobility). The task is decided at synthesis time by the real
//! trigger components, the plans carry only the chosen alternative, the
//! robot runs it, and the choice is the one the robots make at run time.
//! A mission with a perception trigger is left to the robots.

use std::path::{Path, PathBuf};

use adaptask_protocol::TriggerOutcome;
use adaptask_robot::Happening;
use adaptask_run::{EmbeddedRun, RunConfig, RunReport};

fn food_delivery() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../missions/food-delivery")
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

/// Food delivery whose `deliver_meal` is decided from the record alone:
/// bed-table service for a patient who needs assistance, else (the default)
/// the tray handover for an independent one.
fn record_only_mission(dir: &Path) -> PathBuf {
    let mission = dir.join("food-delivery-record");
    copy_dir(&food_delivery(), &mission);
    let alternatives = mission.join("alternatives");
    std::fs::remove_file(alternatives.join("assistant_places_meal.yaml")).expect("removed");
    for (file, old, new) in [
        (
            "bed_table_service.yaml",
            "plugin: trigger-bedridden-alone",
            "plugin: trigger-resident-needs-assistance",
        ),
        (
            "tray_handover.yaml",
            "plugin: trigger-self-care-or-company",
            "plugin: trigger-independent-patient",
        ),
    ] {
        let path = alternatives.join(file);
        let text = std::fs::read_to_string(&path).expect("read");
        assert!(text.contains(old), "{file} lacks {old}");
        let text = text.replace(old, new).replace(
            "skills: [read_clinical_record, perceive_humans]",
            "skills: [read_clinical_record]",
        );
        std::fs::write(&path, text).expect("written");
    }
    mission
}

fn run(mission: &Path, scenario: &str, decide_early: bool) -> (EmbeddedRun, RunReport) {
    let mut config = RunConfig::new(mission);
    config.scenario = Some(mission.join("scenarios").join(scenario));
    config.decide_early = decide_early;
    let mut run = EmbeddedRun::new(&config).expect("set up");
    let report = run.run(40_000).expect("ran");
    (run, report)
}

/// The robot's decision at `deliver_meal`: the alternatives it weighed and its choice.
fn robot_decision(report: &RunReport) -> (Vec<String>, Option<String>) {
    report
        .happenings
        .values()
        .flatten()
        .find_map(|h| match h {
            Happening::Chose {
                task,
                answers,
                alternative,
                ..
            } if task == "deliver_meal" => Some((
                answers.iter().map(|a| a.alternative.clone()).collect(),
                alternative.clone(),
            )),
            _ => None,
        })
        .expect("deliver_meal decided")
}

#[test]
fn record_only_tasks_are_decided_at_synthesis_time_as_the_robots_decide_them() {
    let dir = tempfile::tempdir().expect("temp dir");
    let mission = record_only_mission(dir.path());
    let folder = adaptask_mission::load(&mission).expect("loads");
    let needs = adaptask_run::classify(&folder);
    assert_eq!(needs.len(), 1);
    assert!(needs[0].record_only, "{needs:?}");
    for (scenario, chosen, withheld, by_default) in [
        (
            "bedridden-alone.yaml",
            "bed_table_service",
            "tray_handover",
            false,
        ),
        (
            "self-sufficient.yaml",
            "tray_handover",
            "bed_table_service",
            false,
        ),
    ] {
        // At run time the robot weighs both alternatives.
        let (run_time, report) = run(&mission, scenario, false);
        assert!(run_time.early_decision().is_none());
        assert!(report.completed, "{scenario}: {:?}", report.failure);
        let (weighed, robot_chose) = robot_decision(&report);
        assert_eq!(
            weighed,
            ["bed_table_service", "tray_handover"],
            "{scenario}"
        );
        assert_eq!(robot_chose.as_deref(), Some(chosen), "{scenario}");

        // Decided early: the same choice, by the trigger components, before
        // the coalition; the robot's plan carries only that alternative.
        let (early, report) = run(&mission, scenario, true);
        let decision = early.early_decision().expect("decided early");
        assert!(decision.left_to_robots.is_empty());
        let choice = &decision.choices[0];
        assert_eq!(choice.task, "deliver_meal");
        assert_eq!(choice.chosen.as_deref(), Some(chosen), "{choice:?}");
        assert_eq!(choice.by_default, by_default);
        assert_eq!(choice.withheld, [withheld]);
        let held = choice
            .answers
            .iter()
            .find(|a| a.alternative == chosen)
            .expect("answered");
        assert_eq!(held.outcome, TriggerOutcome::Holds, "{choice:?}");
        assert!(held.reason.contains("inpatient"), "{:?}", held.reason);
        assert!(report.completed, "{scenario}: {:?}", report.failure);
        let (weighed, robot_chose) = robot_decision(&report);
        assert_eq!(weighed, [chosen], "{scenario}");
        assert_eq!(robot_chose.as_deref(), Some(chosen), "{scenario}");
    }
}

#[test]
fn tasks_that_need_perception_are_left_to_the_robots() {
    let mut config = RunConfig::new(food_delivery());
    config.scenario = Some(food_delivery().join("scenarios/bedridden-alone.yaml"));
    config.decide_early = true;
    let mut run = EmbeddedRun::new(&config).expect("set up");
    let decision = run.early_decision().expect("asked").clone();
    assert!(decision.choices.is_empty(), "{decision:?}");
    assert_eq!(decision.left_to_robots, ["deliver_meal"]);
    let report = run.run(40_000).expect("ran");
    assert!(report.completed, "{:?}", report.failure);
    let (weighed, chose) = robot_decision(&report);
    assert_eq!(weighed.len(), 3, "{weighed:?}");
    assert_eq!(chose.as_deref(), Some("bed_table_service"));
}

#[test]
fn nothing_applicable_early_withholds_every_alternative_and_fails_as_at_run_time() {
    let dir = tempfile::tempdir().expect("temp dir");
    let mission = record_only_mission(dir.path());
    // Both triggers ask about a patient with no record, and there is no default.
    for file in ["bed_table_service.yaml", "tray_handover.yaml"] {
        let path = mission.join("alternatives").join(file);
        let text = std::fs::read_to_string(&path).expect("read");
        let text = text
            .replace("patient: inpatient", "patient: nobody")
            .replace("default: true", "default: false");
        std::fs::write(&path, text).expect("written");
    }
    for decide_early in [false, true] {
        let (run, report) = run(&mission, "self-sufficient.yaml", decide_early);
        assert!(!report.completed);
        let failure = report.failure.clone().unwrap_or_default();
        assert!(
            failure.contains("no applicable alternative"),
            "decide early {decide_early}: {failure}"
        );
        let (weighed, chose) = robot_decision(&report);
        assert_eq!(chose, None);
        if decide_early {
            let choice = &run.early_decision().expect("decided").choices[0];
            assert_eq!(choice.chosen, None, "{choice:?}");
            assert!(!choice.by_default);
            assert_eq!(choice.withheld, ["bed_table_service", "tray_handover"]);
            assert!(weighed.is_empty(), "{weighed:?}");
        } else {
            assert_eq!(weighed.len(), 2);
        }
    }
}

/// Deploys a copy of `bed_table_service` (named `bed_table_service_v2`) into
/// the running mission at the first step after the coalition formed.
fn deploy_copy_once_running(run: &mut EmbeddedRun, mission: &Path) -> Result<(), String> {
    let path = mission.join("alternatives").join("bed_table_service.yaml");
    let yaml = std::fs::read_to_string(&path)
        .expect("read")
        .replace("name: bed_table_service", "name: bed_table_service_v2");
    for _ in 0..10_000 {
        run.step().expect("steps");
        let request = adaptask_coordinator::DeployRequest {
            path: path.with_file_name("bed_table_service_v2.yaml"),
            yaml: yaml.clone(),
            plugins: Vec::new(),
        };
        match run.coordinator().deploy(request) {
            Err(adaptask_coordinator::DeployError::NotRunning { .. }) => continue,
            Ok(_) => return Ok(()),
            Err(error) => return Err(error.to_string()),
        }
    }
    panic!("the coalition never formed");
}

#[test]
fn a_deploy_into_a_task_decided_early_is_refused_and_changes_nothing() {
    let dir = tempfile::tempdir().expect("temp dir");
    let mission = record_only_mission(dir.path());
    let mut config = RunConfig::new(&mission);
    config.scenario = Some(mission.join("scenarios").join("bedridden-alone.yaml"));

    // At run time the task is open until its robot reaches it: accepted.
    let mut open = EmbeddedRun::new(&config).expect("set up");
    deploy_copy_once_running(&mut open, &mission).expect("accepted while undecided");

    config.decide_early = true;
    let mut early = EmbeddedRun::new(&config).expect("set up");
    let error = deploy_copy_once_running(&mut early, &mission).expect_err("refused");
    assert!(
        error.contains("`deliver_meal`, which was decided at synthesis time (--decide-early)"),
        "{error}"
    );
    let report = early.run(40_000).expect("ran");
    assert!(report.completed, "{:?}", report.failure);
    let (weighed, chose) = robot_decision(&report);
    assert_eq!(weighed, ["bed_table_service"], "nothing was added");
    assert_eq!(chose.as_deref(), Some("bed_table_service"));
}
