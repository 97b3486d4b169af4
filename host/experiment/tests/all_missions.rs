//! The paper's Table 2 (`adaptask experiment --all-missions --decide-early`):
//! every mission folder whose scenarios state an `expect:` has every
//! alternative selected as expected and completed, food delivery's rows are
//! the ones its experiment.yaml rules give, the record-only classification comes
//! from the mission files, and the synthesis-time decision chooses as the
//! robots do at run time. Printed with `--nocapture`.

use std::path::{Path, PathBuf};

use adaptask_experiment::{
    AllMissionsOptions, Expected, MissionRow, SelectionTime, mission_folders, run_all_missions,
};

fn missions() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../missions")
}

/// Whether any scenario of the mission folder states an `expect:`.
fn has_expectations(dir: &Path) -> bool {
    adaptask_run::scenario_files(&dir.join("scenarios"))
        .unwrap_or_default()
        .iter()
        .any(|path| {
            adaptask_experiment::expect::read_expect(path).is_ok_and(|expect| !expect.is_empty())
        })
}

fn row<'a>(rows: &'a [MissionRow], name: &str) -> &'a MissionRow {
    rows.iter()
        .find(|m| m.name == name)
        .unwrap_or_else(|| panic!("no row for {name}"))
}

#[test]
fn record_only_classification_comes_from_the_mission_files() {
    let record_only = ["nursing-home-day", "vital-signs-monitoring"];
    let dirs = mission_folders(&missions()).expect("missions folder");
    let names: Vec<String> = dirs
        .iter()
        .filter_map(|d| d.file_name().map(|n| n.to_string_lossy().into_owned()))
        .collect();
    for expected in [
        "food-delivery",
        "lab-sample-logistics",
        "medicine-logistics",
        "nursing-home-day",
        "vital-signs-monitoring",
        "welcoming-visitors",
    ] {
        assert!(
            names.iter().any(|n| n == expected),
            "no {expected} in {names:?}"
        );
    }
    for (dir, name) in dirs.iter().zip(&names) {
        let folder = adaptask_mission::load(dir).unwrap_or_else(|e| panic!("{name}: {e}"));
        let needs = adaptask_run::classify(&folder);
        assert!(!needs.is_empty(), "{name} has no adaptable task");
        for task in &needs {
            let want = record_only.contains(&name.as_str());
            assert_eq!(
                task.record_only, want,
                "{name}: task {} (run-time needs: {:?})",
                task.task, task.run_time
            );
            // A run-time task names what its triggers need beyond the record.
            assert_eq!(task.run_time.is_empty(), want, "{name}: {task:?}");
        }
    }
    // Nursing home day has two adaptable tasks, both record-only.
    let folder = adaptask_mission::load(missions().join("nursing-home-day")).expect("loads");
    let tasks: Vec<String> = adaptask_run::classify(&folder)
        .into_iter()
        .map(|t| t.task)
        .collect();
    assert_eq!(tasks, ["health_check", "dispense_medication"]);
}

#[test]
fn table_2_every_alternative_selected_as_expected_and_completed() {
    let options = AllMissionsOptions {
        decide_early: true,
        ..AllMissionsOptions::default()
    };
    let table = run_all_missions(&missions(), &options).expect("table 2");
    println!("{}", table.render());
    assert!(table.decide_early);
    let mut checked = Vec::new();
    for dir in mission_folders(&missions()).expect("missions folder") {
        if !has_expectations(&dir) {
            continue;
        }
        let name = dir
            .file_name()
            .map(|n| n.to_string_lossy().into_owned())
            .unwrap_or_default();
        let m = row(&table.missions, &name);
        assert!(m.ok(), "{name} is not ok:\n{}", table.render());
        for task in &m.tasks {
            for alt in &task.alternatives {
                assert!(
                    !alt.expected_by.is_empty(),
                    "{name}: {} uncovered",
                    alt.name
                );
                for c in &alt.expected_by {
                    assert_eq!(c.selected, Some(Expected::Alternative(alt.name.clone())));
                    assert!(c.completed, "{name}/{}: {:?}", c.scenario, c.failure);
                }
            }
            // Record-only tasks were decided at synthesis time as at run time;
            // the others were left to the robots.
            for c in task.checks() {
                match &c.early {
                    Some(early) => {
                        assert!(task.needs.record_only, "{name}: {}", task.needs.task);
                        assert!(early.same, "{name}/{}: {early:?}", c.scenario);
                        assert_eq!(early.decided, c.selected, "{name}/{}", c.scenario);
                    }
                    None => assert!(!task.needs.record_only, "{name}/{}", c.scenario),
                }
            }
        }
        let want = if ["nursing-home-day", "vital-signs-monitoring"].contains(&name.as_str()) {
            SelectionTime::SynthesisTime
        } else {
            SelectionTime::RunTime
        };
        assert_eq!(m.selection, Some(want), "{name}");
        checked.push(name);
    }
    assert!(
        checked.iter().any(|n| n == "food-delivery"),
        "food delivery's scenarios state no expect: {checked:?}"
    );
    // Food delivery: the decision table's answer for each scenario.
    let food = row(&table.missions, "food-delivery");
    let task = &food.tasks[0];
    assert_eq!(task.needs.task, "deliver_meal");
    let by_alternative: Vec<(&str, Vec<&str>)> = task
        .alternatives
        .iter()
        .map(|a| {
            (
                a.name.as_str(),
                a.expected_by.iter().map(|c| c.scenario.as_str()).collect(),
            )
        })
        .collect();
    assert_eq!(
        by_alternative,
        [
            (
                "bed_table_service",
                vec!["bedridden-alone.yaml", "spare-robot-bedridden-alone.yaml"]
            ),
            ("assistant_places_meal", vec!["needs-help-alone.yaml"]),
            (
                "tray_handover",
                vec![
                    "bedridden-with-nurse.yaml",
                    "needs-help-with-visitor.yaml",
                    "self-sufficient.yaml"
                ]
            ),
        ]
    );
    assert!(task.none.is_empty() && task.unstated.is_empty());
    assert!(!table.render().contains("NOT COVERED"));
}
