//! `check_plugins`: every plugin a mission folder names exists or is built in,
//! and no task runs a built-in trigger capability.

use std::path::PathBuf;

use adaptask_mission::model::TaskKind;
use adaptask_mission::{ErrorKind, KnownPlugins, PluginUse, check_plugins, load};

fn food_delivery() -> adaptask_mission::MissionFolder {
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../missions/food-delivery");
    load(&dir).expect("food delivery loads")
}

/// The lookup of `names`: `trigger-…` names are triggers, the rest skills.
fn known(names: &[&str]) -> KnownPlugins {
    let (triggers, skills): (Vec<&str>, Vec<&str>) = names
        .iter()
        .copied()
        .partition(|n| n.starts_with("trigger-"));
    KnownPlugins {
        triggers: triggers.iter().map(|n| n.to_string()).collect(),
        skills: skills.iter().map(|n| n.to_string()).collect(),
    }
}

const SHIPPED: &[&str] = &[
    "skill-navigate",
    "skill-wait-tray",
    "skill-call-robot",
    "skill-pick-place",
    "skill-unfold-bed-table",
    "trigger-self-care-or-company",
    "trigger-needs-help-alone",
    "trigger-bedridden-alone",
];

#[test]
fn food_delivery_names_only_shipped_or_built_in_plugins() {
    let folder = food_delivery();
    check_plugins(&folder, &known(SHIPPED)).expect("every plugin exists");
}

#[test]
fn a_missing_skill_and_trigger_plugin_are_each_located_at_their_name() {
    let folder = food_delivery();
    let available: Vec<&str> = SHIPPED
        .iter()
        .copied()
        .filter(|n| *n != "skill-unfold-bed-table" && *n != "trigger-needs-help-alone")
        .collect();
    let errors = check_plugins(&folder, &known(&available)).expect_err("two plugins are missing");
    let text = errors.to_string();
    assert_eq!(errors.0.len(), 2, "{text}");
    let skill = errors
        .0
        .iter()
        .find(|e| matches!(&e.kind, ErrorKind::UnknownPlugin { plugin, .. } if plugin == "skill-unfold-bed-table"))
        .expect("the skill's plugin is reported");
    assert!(skill.loc.file.ends_with("skills.yaml"), "{text}");
    assert!(skill.loc.line > 0 && skill.loc.col > 0, "{text}");
    assert!(text.contains("skill `unfold_bed_table`"), "{text}");
    assert!(
        text.contains("builtin-perception"),
        "the known names include the built-ins: {text}"
    );
    let trigger = errors
        .0
        .iter()
        .find(|e| matches!(&e.kind, ErrorKind::UnknownPlugin { plugin, .. } if plugin == "trigger-needs-help-alone"))
        .expect("the trigger's plugin is reported");
    assert!(
        trigger.loc.file.ends_with("assistant_places_meal.yaml"),
        "{text}"
    );
    assert!(
        text.contains("the trigger of alternative `assistant_places_meal`"),
        "{text}"
    );
}

#[test]
fn a_task_running_a_built_in_capability_is_refused_at_its_skill() {
    fn first_concrete(task: &mut adaptask_mission::model::Task) -> Option<String> {
        match &mut task.kind {
            TaskKind::Concrete {
                skill: Some(skill), ..
            } => {
                *skill = "read_clinical_record".into();
                Some(task.name.clone())
            }
            TaskKind::Abstract { subtasks, .. } => subtasks.iter_mut().find_map(first_concrete),
            _ => None,
        }
    }
    let mut folder = food_delivery();
    let task = first_concrete(&mut folder.mission.root).expect("the mission has a robot task");
    let errors =
        check_plugins(&folder, &known(SHIPPED)).expect_err("a task cannot run builtin-knowledge");
    assert!(
        errors.0.iter().any(|e| matches!(
            &e.kind,
            ErrorKind::BuiltinRunAsTask { task: t, plugin, .. } if *t == task && plugin == "builtin-knowledge"
        )),
        "{errors}"
    );
}

#[test]
fn a_plugin_of_the_wrong_world_is_located_at_its_use() {
    let folder = food_delivery();
    // The bed table's skill plugin is known, but as a trigger.
    let mut plugins = known(SHIPPED);
    plugins.skills.retain(|n| n != "skill-unfold-bed-table");
    plugins.triggers.push("skill-unfold-bed-table".into());
    let errors = check_plugins(&folder, &plugins).expect_err("a trigger used as a skill");
    assert_eq!(errors.0.len(), 1, "{errors}");
    let error = &errors.0[0];
    assert!(error.loc.file.ends_with("skills.yaml"), "{errors}");
    assert!(
        matches!(&error.kind, ErrorKind::PluginMisfit { plugin, expected, .. }
            if plugin == "skill-unfold-bed-table" && *expected == PluginUse::Skill),
        "{errors}"
    );
    let text = errors.to_string();
    assert!(text.contains("must be a skill plugin"), "{text}");
    assert!(text.contains("is a trigger plugin"), "{text}");
}
