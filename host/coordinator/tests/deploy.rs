//! Hot deployment into a running mission: only the involved robots are
//! told, and a refused deploy changes nothing.

mod common;

use adaptask_coordinator::{DeployAction, DeployError, DeployRequest};
use adaptask_mission::StepKind;
use adaptask_protocol::{CoordinatorToRobot, PluginWorld};
use common::{Run, component, repo};

const BED_TABLE: &str = "missions/food-delivery/alternatives/bed_table_service.yaml";
const ASSISTANT: &str = "missions/food-delivery/alternatives/assistant_places_meal.yaml";

fn request(path: &str, plugins: &[&str]) -> DeployRequest {
    common::deploy_request(path, plugins)
}

/// The food-delivery mission started without bed_table_service (and its
/// trigger and skill components), every assignment taken.
fn without_bed_table() -> Run {
    let mut run = Run::formed(
        &["bed_table_service"],
        &["trigger-bedridden-alone", "skill-unfold-bed-table"],
    );
    run.assignments();
    run
}

#[test]
fn deploying_bed_table_service_tells_the_carrier_and_the_assistant_and_nobody_else() {
    let mut run = without_bed_table();
    let report = run
        .coordinator
        .deploy(request(
            BED_TABLE,
            &["trigger-bedridden-alone", "skill-unfold-bed-table"],
        ))
        .expect("deployed");
    assert_eq!(report.action, DeployAction::Added);
    assert_eq!(report.alternative, "bed_table_service");
    assert_eq!(
        report.selection,
        [
            "bed_table_service",
            "assistant_places_meal",
            "tray_handover"
        ]
    );
    assert!(report.recruited.is_empty());
    let updated: Vec<&str> = report.updated.iter().map(|u| u.robot.as_str()).collect();
    assert_eq!(updated, ["turtlebot1", "turtlebot2"]);
    assert!(report.updated.iter().all(|u| u.revision == 2));
    let plugins: Vec<(&str, u32, bool)> = report
        .plugins
        .iter()
        .map(|p| (p.name.as_str(), p.version, p.new))
        .collect();
    assert!(
        plugins.contains(&("trigger-bedridden-alone", 1, true)),
        "{plugins:?}"
    );
    assert!(
        plugins.contains(&("skill-unfold-bed-table", 1, true)),
        "{plugins:?}"
    );
    assert!(
        plugins.contains(&("skill-navigate", 1, false)),
        "{plugins:?}"
    );
    let text = report.to_string();
    assert!(
        text.starts_with("added alternative `bed_table_service`"),
        "{text}"
    );

    let mut inboxes = run.inboxes();
    let mut take = |id: &str| {
        inboxes
            .remove(id)
            .unwrap_or_else(|| panic!("{id} got nothing"))
    };
    let carrier = take("turtlebot1");
    let assistant = take("turtlebot2");
    let [
        CoordinatorToRobot::PlanUpdate {
            revision,
            alternatives,
            main,
            selections,
            triggers,
            plugins,
            coalition,
            ..
        },
    ] = carrier.as_slice()
    else {
        panic!("the carrier gets one plan update");
    };
    assert_eq!(*revision, 2);
    assert!(main.is_none());
    assert!(
        alternatives["bed_table_service"].is_some(),
        "the carrier's part (and the join)"
    );
    assert_eq!(
        selections["deliver_meal"],
        (
            vec![
                "bed_table_service".to_string(),
                "assistant_places_meal".to_string(),
                "tray_handover".to_string()
            ],
            Some("tray_handover".to_string())
        )
    );
    let trigger = triggers["bed_table_service"].as_ref().expect("new trigger");
    assert_eq!(trigger.plugin, "trigger-bedridden-alone");
    assert!(
        plugins
            .iter()
            .any(|p| p.name == "trigger-bedridden-alone" && p.world == PluginWorld::Trigger)
    );
    assert_eq!(coalition["assistant_robot"], "turtlebot2");

    let [
        CoordinatorToRobot::PlanUpdate {
            alternatives,
            triggers,
            selections,
            skills,
            plugins,
            ..
        },
    ] = assistant.as_slice()
    else {
        panic!("the assistant gets one plan update");
    };
    let plan = alternatives["bed_table_service"]
        .as_ref()
        .expect("its plan");
    assert!(
        plan.iter()
            .any(|s| s.skill.as_deref() == Some("unfold_bed_table"))
    );
    assert!(triggers.is_empty() && selections.is_empty());
    assert_eq!(skills["unfold_bed_table"], "skill-unfold-bed-table");
    assert!(plugins.iter().any(|p| p.name == "skill-unfold-bed-table"));
    assert!(inboxes.is_empty(), "nobody else gets anything: {inboxes:?}");

    // The new plugin can be fetched; the status shows it all.
    let sha = report
        .plugins
        .iter()
        .find(|p| p.name == "trigger-bedridden-alone")
        .map(|p| p.sha256.clone())
        .expect("sha");
    run.peer("turtlebot1").fetch(&sha);
    run.peer("turtlebot1").ready(2);
    run.tick();
    assert!(matches!(
        run.peer("turtlebot1").inbox().as_slice(),
        [CoordinatorToRobot::PluginOffer(offer)] if offer.plugin.sha256 == sha
    ));
    let status = run.coordinator.status();
    assert_eq!(
        status.adaptable[0].alternatives,
        [
            "bed_table_service",
            "assistant_places_meal",
            "tray_handover"
        ]
    );
    let carrier = status
        .robots
        .iter()
        .find(|r| r.robot == "turtlebot1")
        .expect("carrier");
    assert_eq!((carrier.revision, carrier.ready_revision), (2, Some(2)));
    assert!(
        status
            .plugins
            .iter()
            .any(|p| p.name == "trigger-bedridden-alone")
    );
    assert!(
        !run.coordinator.all_ready(),
        "turtlebot2 has not said ready yet"
    );
    run.peer("turtlebot2").ready(2);
    run.tick();
    assert!(run.coordinator.all_ready());
}

#[test]
fn a_deploy_with_a_located_error_changes_nothing() {
    let mut run = without_bed_table();
    let before = run.coordinator.status();
    let mut bad = request(BED_TABLE, &[]);
    bad.yaml = bad
        .yaml
        .replace("refines: deliver_meal", "refines: deliver_mael");
    let error = run.coordinator.deploy(bad).expect_err("refused");
    let DeployError::Invalid { errors, .. } = &error else {
        panic!("{error}");
    };
    let text = error.to_string();
    let located = format!("{}:", repo(BED_TABLE).display());
    assert!(text.contains(&located), "{text}");
    assert!(errors.0.iter().all(|e| e.loc.line > 0), "{text}");
    assert_eq!(run.coordinator.status(), before);
    assert!(run.inboxes().is_empty());
}

#[test]
fn a_plugin_neither_deployed_nor_given_is_named() {
    let mut run = without_bed_table();
    let before = run.coordinator.status();
    let error = run
        .coordinator
        .deploy(request(BED_TABLE, &["skill-unfold-bed-table"]))
        .expect_err("refused");
    assert_eq!(
        error.to_string(),
        "plugin `trigger-bedridden-alone` is neither deployed nor given: pass --plugin trigger-bedridden-alone.wasm"
    );
    assert_eq!(
        run.coordinator.status(),
        before,
        "the skill given was not added either"
    );
    assert!(run.inboxes().is_empty());
}

#[test]
fn a_plugin_failing_its_conformance_check_is_refused() {
    let mut run = without_bed_table();
    let before = run.coordinator.status();
    let mut req = request(BED_TABLE, &["skill-unfold-bed-table"]);
    // A skill component given as the trigger.
    req.plugins.push((
        "trigger-bedridden-alone".to_string(),
        component("skill-unfold-bed-table"),
    ));
    let error = run.coordinator.deploy(req).expect_err("refused");
    assert!(
        matches!(&error, DeployError::Plugin { plugin, world, .. } if plugin == "trigger-bedridden-alone" && world == "trigger"),
        "{error}"
    );
    assert_eq!(run.coordinator.status(), before);
    assert!(run.inboxes().is_empty());
}

#[test]
fn a_deploy_after_the_task_is_being_decided_is_refused_and_changes_nothing() {
    let mut run = without_bed_table();
    run.peer("turtlebot1").deciding("deliver_meal");
    run.tick();
    run.coordinator.log();
    // The go-ahead to evaluate the triggers.
    assert_eq!(
        run.peer("turtlebot1").inbox(),
        [CoordinatorToRobot::Decide {
            task: "deliver_meal".into()
        }]
    );
    let before = run.coordinator.status();
    assert!(before.adaptable[0].decided);
    let error = run
        .coordinator
        .deploy(request(
            BED_TABLE,
            &["trigger-bedridden-alone", "skill-unfold-bed-table"],
        ))
        .expect_err("refused");
    assert!(
        matches!(
            error,
            DeployError::Refused(adaptask_mission::IncrementalError::AlreadyDecided { .. })
        ),
        "{error}"
    );
    assert!(
        error.to_string().contains("already been decided"),
        "{error}"
    );
    assert_eq!(run.coordinator.status(), before);
    let inboxes = run.inboxes();
    assert!(inboxes.is_empty(), "{inboxes:?}");
    let warned = run.coordinator.log();
    assert!(
        warned.iter().any(|l| l.text.contains("refused")),
        "{warned:?}"
    );
}

#[test]
fn a_new_role_recruits_a_robot_that_said_hello() {
    // Only the tray handover: the coalition is the carrier alone.
    let mut run = Run::formed(&["bed_table_service", "assistant_places_meal"], &[]);
    let assigned = run.assignments();
    assert_eq!(assigned.keys().collect::<Vec<_>>(), ["turtlebot1"]);
    let report = run
        .coordinator
        .deploy(request(ASSISTANT, &[]))
        .expect("deployed");
    assert_eq!(report.recruited.len(), 1);
    assert_eq!(report.recruited[0].role, "assistant_robot");
    assert_eq!(report.recruited[0].robot, "turtlebot2");
    let mut inboxes = run.inboxes();
    let recruit = match inboxes.remove("turtlebot2").as_deref() {
        Some([CoordinatorToRobot::Assign(a)]) => a.clone(),
        other => panic!("the recruit gets an assignment: {other:?}"),
    };
    assert_eq!(recruit.role, "assistant_robot");
    assert_eq!(recruit.revision, 1);
    assert_eq!(recruit.main.len(), 1);
    assert_eq!(recruit.main[0].kind, StepKind::AdaptationWait);
    assert!(recruit.alternatives.contains_key("assistant_places_meal"));
    match inboxes.remove("turtlebot1").as_deref() {
        Some(
            [
                CoordinatorToRobot::PlanUpdate {
                    coalition,
                    triggers,
                    ..
                },
            ],
        ) => {
            assert_eq!(
                coalition["assistant_robot"], "turtlebot2",
                "so the carrier tells the recruit its choice"
            );
            assert!(triggers["assistant_places_meal"].is_some());
        }
        other => panic!("the carrier gets an update: {other:?}"),
    }
    assert!(inboxes.is_empty(), "{inboxes:?}");
    // The recruit is watched from now on, and must finish for the mission to complete.
    run.peer("turtlebot1").done();
    run.tick();
    assert_eq!(run.coordinator.outcome(), None);
    run.peer("turtlebot2").done();
    run.tick();
    assert_eq!(
        run.coordinator.outcome(),
        Some(&adaptask_coordinator::Outcome::Completed)
    );
}

#[test]
fn retracting_tells_the_involved_robots_and_updating_replaces() {
    let mut run = Run::formed(&[], &[]);
    run.assignments();
    let report = run
        .coordinator
        .retract("bed_table_service")
        .expect("retracted");
    assert_eq!(report.action, DeployAction::Retracted);
    assert_eq!(report.selection, ["assistant_places_meal", "tray_handover"]);
    let mut inboxes = run.inboxes();
    match inboxes.remove("turtlebot1").as_deref() {
        Some(
            [
                CoordinatorToRobot::PlanUpdate {
                    alternatives,
                    triggers,
                    ..
                },
            ],
        ) => {
            assert_eq!(alternatives.get("bed_table_service"), Some(&None));
            assert_eq!(triggers.get("bed_table_service"), Some(&None));
        }
        other => panic!("{other:?}"),
    }
    match inboxes.remove("turtlebot2").as_deref() {
        Some([CoordinatorToRobot::PlanUpdate { alternatives, .. }]) => {
            assert_eq!(alternatives.get("bed_table_service"), Some(&None));
        }
        other => panic!("{other:?}"),
    }
    assert!(inboxes.is_empty());
    let error = run
        .coordinator
        .retract("bed_table_service")
        .expect_err("gone");
    assert!(
        error
            .to_string()
            .contains("no alternative `bed_table_service`"),
        "{error}"
    );

    // Deploy it again, then update its priority: only the carrier's selection changes.
    run.coordinator
        .deploy(request(BED_TABLE, &[]))
        .expect("added back");
    run.inboxes();
    let mut lower = request(BED_TABLE, &[]);
    lower.yaml = lower.yaml.replace("priority: 30", "priority: 5");
    let report = run.coordinator.deploy(lower).expect("updated");
    assert_eq!(report.action, DeployAction::Updated);
    assert_eq!(
        report.selection,
        [
            "assistant_places_meal",
            "tray_handover",
            "bed_table_service"
        ]
    );
    let inboxes = run.inboxes();
    assert_eq!(inboxes.keys().collect::<Vec<_>>(), ["turtlebot1"]);
    match inboxes["turtlebot1"].as_slice() {
        [
            CoordinatorToRobot::PlanUpdate {
                selections,
                triggers,
                alternatives,
                ..
            },
        ] => {
            assert!(selections.contains_key("deliver_meal"));
            assert!(triggers.is_empty(), "the trigger did not change");
            assert!(alternatives.is_empty(), "the plans did not change");
        }
        other => panic!("{other:?}"),
    }
}

#[test]
fn nothing_can_be_deployed_before_the_coalition_forms() {
    let mut run = Run::new(
        common::food_delivery(&["bed_table_service"]),
        common::catalog_without(&[]),
        &common::ROBOTS,
    );
    let error = run
        .coordinator
        .deploy(request(BED_TABLE, &[]))
        .expect_err("forming");
    assert!(error.to_string().contains("still forming"), "{error}");
}

/// The names of the plugins `status` lists.
fn listed(run: &Run) -> Vec<String> {
    run.coordinator
        .status()
        .plugins
        .iter()
        .map(|p| p.name.clone())
        .collect()
}

#[test]
fn status_lists_the_plugins_the_mission_uses_and_those_deployed_since() {
    let mut run = without_bed_table();
    let status = run.coordinator.status();
    // Skills of the mission's and the alternatives' tasks, the alternatives' triggers.
    assert_eq!(
        listed(&run),
        [
            "skill-call-robot",
            "skill-navigate",
            "skill-pick-place",
            "skill-wait-tray",
            "trigger-needs-help-alone",
            "trigger-self-care-or-company",
        ]
    );
    // The catalog holds every plugin the run started with.
    assert!(
        status.catalog.len() > status.plugins.len() + 10,
        "{status:?}"
    );
    assert!(
        status
            .catalog
            .iter()
            .all(|p| p.name != "skill-unfold-bed-table"),
        "started without it"
    );
    let text = status.to_string();
    let more = status.catalog.len() - status.plugins.len();
    assert!(
        text.contains(&format!(
            "({more} more in the catalog, which the mission does not use: adaptask status --all)"
        )),
        "{text}"
    );
    // A deploy brings its alternative's plugins, the given files among them.
    run.coordinator
        .deploy(request(
            BED_TABLE,
            &["trigger-bedridden-alone", "skill-unfold-bed-table"],
        ))
        .expect("deployed");
    let now = listed(&run);
    for name in ["trigger-bedridden-alone", "skill-unfold-bed-table"] {
        assert!(now.iter().any(|n| n == name), "{name}: {now:?}");
    }
    // Retracted, the alternative no longer uses them; the files deployed stay listed.
    run.coordinator
        .retract("bed_table_service")
        .expect("retracted");
    assert_eq!(listed(&run), now);
    // The JSON keeps `plugins` and adds `catalog`.
    let json = serde_json::to_value(run.coordinator.status()).expect("json");
    assert_eq!(json["plugins"].as_array().map(Vec::len), Some(now.len()));
    assert!(
        json["catalog"]
            .as_array()
            .is_some_and(|c| c.len() > now.len())
    );
}
