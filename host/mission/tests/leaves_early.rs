//! `leaves_early`: an alternative may let the adaptable task's role go on
//! without waiting at the alternative's end (the join) for the other roles.

use std::path::PathBuf;

use adaptask_mission::{
    ErrorKind, StepKind, check_plans, form, load, parse_alternative, synthesize,
};

fn lab() -> adaptask_mission::MissionFolder {
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../missions/lab-sample-logistics");
    load(&dir).expect("lab-sample logistics loads")
}

/// The last step of the transporter's plan for `assistant_robot_unloads`.
fn transporter_alternative_end(folder: &adaptask_mission::MissionFolder) -> (StepKind, String) {
    let coalition = form(folder).expect("a coalition");
    let plans = synthesize(folder, &coalition);
    check_plans(folder, &plans).expect("plans pass the checks");
    let transporter = coalition.robot_of("transporter").expect("a transporter");
    let robot = plans
        .robots
        .iter()
        .find(|r| r.robot == transporter)
        .expect("the transporter has plans");
    let steps = &robot.alternatives["assistant_robot_unloads"];
    let last = steps.last().expect("a non-empty plan");
    (last.kind, last.name.clone())
}

#[test]
fn the_transporter_leaves_after_its_own_last_task() {
    let folder = lab();
    let alt = folder
        .alternative("assistant_robot_unloads")
        .expect("the alternative");
    assert_eq!(alt.leaves_early, ["transporter"]);
    assert_eq!(
        transporter_alternative_end(&folder),
        (StepKind::Task, "close_drawer_after_assistant".to_string())
    );
}

#[test]
fn without_leaves_early_the_transporter_waits_for_the_assistant() {
    let mut folder = lab();
    for alt in &mut folder.alternatives {
        alt.leaves_early.clear();
    }
    let (kind, task) = transporter_alternative_end(&folder);
    assert_eq!(
        kind,
        StepKind::Wait,
        "the join waits for the assistant ({task})"
    );
}

#[test]
fn leaves_early_on_another_role_is_a_located_error() {
    let folder = lab();
    let text = std::fs::read_to_string(
        PathBuf::from(env!("CARGO_MANIFEST_DIR"))
            .join("../../missions/lab-sample-logistics/alternatives/assistant_robot_unloads.yaml"),
    )
    .expect("readable")
    .replace(
        "leaves_early: [transporter]",
        "leaves_early: [lab_assistant]",
    );
    let errors = parse_alternative("bad.yaml", &text, &folder).expect_err("refused");
    let error = errors
        .0
        .iter()
        .find(|e| matches!(e.kind, ErrorKind::LeavesEarlyNotAdaptableRole { .. }))
        .unwrap_or_else(|| panic!("the role is refused: {errors}"));
    assert_eq!(&*error.loc.file, "bad.yaml");
    let line = text
        .lines()
        .position(|l| l.starts_with("leaves_early"))
        .expect("the line")
        + 1;
    assert_eq!(error.loc.line, line, "{errors}");
    assert!(error.to_string().contains("only `transporter`"), "{errors}");
}
