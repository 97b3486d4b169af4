//! A lost robot under the mission's `on_robot_loss` policy, in the embedded
//! (lock-step, deterministic) run: its host is dropped mid-mission, the
//! coordinator sees its heartbeats stop, and a spare takes its role.

use adaptask_coordinator::RobotPhase;
use adaptask_robot::Happening;
use adaptask_run::{EmbeddedRun, RunConfig};

mod common;
use common::{copy_dir, started};

/// Steps after which a test gives up (a watchdog, not a time limit).
const WATCHDOG: u64 = 60_000;

fn spare_run() -> EmbeddedRun {
    let mission =
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../missions/food-delivery");
    let mut config = RunConfig::new(&mission);
    config.scenario = Some(mission.join("scenarios/spare-robot-bedridden-alone.yaml"));
    EmbeddedRun::new(&config).expect("run")
}

fn step_until(run: &mut EmbeddedRun, what: &str, done: impl Fn(&EmbeddedRun) -> bool) {
    while !done(run) {
        assert!(run.steps() < WATCHDOG, "watchdog: never {what}");
        assert!(
            run.outcome().is_none(),
            "the mission ended before {what}: {:?}",
            run.outcome()
        );
        run.step().expect("step");
    }
}

fn phase_of(run: &mut EmbeddedRun, robot: &str) -> RobotPhase {
    run.coordinator()
        .status()
        .robots
        .iter()
        .find(|r| r.robot == robot)
        .map(|r| r.phase)
        .expect("robot in the status")
}

#[test]
fn the_spare_takes_over_the_assistant_lost_while_it_drives_and_the_mission_completes() {
    let mut run = spare_run();
    step_until(&mut run, "the assistant drives to the room", |run| {
        started(run, "turtlebot2", "navigate_to_room")
    });
    for _ in 0..40 {
        run.step().expect("step");
    }
    assert!(run.drop_robot("turtlebot2"));
    let report = run.run(WATCHDOG).expect("run");
    assert!(
        report.completed,
        "the mission completes: {:?}",
        report.failure
    );
    assert_eq!(
        report.choices.get("deliver_meal").map(String::as_str),
        Some("bed_table_service"),
        "the same choice"
    );
    let did = |robot: &str, task: &str| {
        report.happenings[robot]
            .iter()
            .any(|h| matches!(h, Happening::Finished { task: t, success: true, .. } if t == task))
    };
    assert!(
        did("turtlebot5", "put_on_bed_table"),
        "the spare served the meal"
    );
    assert!(
        !did("turtlebot2", "navigate_to_room"),
        "the lost robot never arrived"
    );
    for task in ["take_from_tray", "unfold_bed_table", "put_on_bed_table"] {
        let runs = report
            .happenings
            .values()
            .flatten()
            .filter(|h| matches!(h, Happening::Started { task: t, .. } if t == task))
            .count();
        assert_eq!(runs, 1, "`{task}` ran once");
    }
    assert_eq!(phase_of(&mut run, "turtlebot2"), RobotPhase::Lost);
    assert_eq!(phase_of(&mut run, "turtlebot5"), RobotPhase::Done);
    let status = run.coordinator().status();
    let roles: Vec<(Option<String>, String)> = status
        .robots
        .iter()
        .filter(|r| r.phase == RobotPhase::Done)
        .map(|r| (r.role.clone(), r.robot.clone()))
        .collect();
    assert!(
        roles.contains(&(Some("assistant_robot".into()), "turtlebot5".into())),
        "{roles:?}"
    );
}

#[test]
fn a_carrier_lost_while_it_holds_the_meal_fails_the_mission_with_that_reason() {
    let mut run = spare_run();
    step_until(&mut run, "the carrier holds the meal and drives", |run| {
        run.world()
            .object("meal")
            .is_some_and(|(_, holder)| holder == "turtlebot1")
            && started(run, "turtlebot1", "navigate_to_room")
    });
    assert!(run.drop_robot("turtlebot1"));
    let report = run.run(WATCHDOG).expect("run");
    let reason = report.failure.expect("the mission fails");
    assert!(
        reason.contains("turtlebot1 held meal"),
        "the reason names what it held: {reason}"
    );
    for robot in run.robots() {
        assert!(
            robot.phase().is_final(),
            "{} ends: {:?}",
            robot.id(),
            robot.phase()
        );
    }
}

#[test]
fn a_lost_robot_without_a_qualified_spare_fails_the_mission_naming_every_robot() {
    let mission =
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../missions/food-delivery");
    let mut config = RunConfig::new(&mission);
    config.scenario = Some(mission.join("scenarios/bedridden-alone.yaml"));
    let mut run = EmbeddedRun::new(&config).expect("run");
    step_until(&mut run, "the assistant drives to the room", |run| {
        started(run, "turtlebot2", "navigate_to_room")
    });
    assert!(run.drop_robot("turtlebot2"));
    let report = run.run(WATCHDOG).expect("run");
    let reason = report.failure.expect("the mission fails");
    assert!(
        reason.contains("robot `turtlebot2` lost: no heartbeat")
            && reason.contains("no robot can take role `assistant_robot`")
            && reason.contains("turtlebot4: not ready"),
        "{reason}"
    );
}

/// Freezes the assistant while it drives, steps until the spare has its
/// role, thaws it, and runs the mission to its end.
fn lost_and_back(run: &mut EmbeddedRun) -> adaptask_run::RunReport {
    step_until(run, "the assistant drives to the room", |run| {
        started(run, "turtlebot2", "navigate_to_room")
    });
    assert!(run.freeze_robot("turtlebot2", true));
    while run
        .coordinator()
        .plans()
        .and_then(|p| p.coalition.get("assistant_robot"))
        .is_none_or(|robot| robot != "turtlebot5")
    {
        assert!(
            run.steps() < WATCHDOG,
            "watchdog: the spare never took the role"
        );
        assert!(
            run.outcome().is_none(),
            "the mission ended: {:?}",
            run.outcome()
        );
        run.step().expect("step");
    }
    for _ in 0..100 {
        run.step().expect("step");
    }
    assert!(run.freeze_robot("turtlebot2", false));
    run.run(WATCHDOG).expect("run")
}

/// How often each robot started `task`.
fn starts(report: &adaptask_run::RunReport, task: &str) -> Vec<String> {
    report
        .happenings
        .iter()
        .flat_map(|(robot, happened)| {
            happened
                .iter()
                .filter(move |h| matches!(h, Happening::Started { task: t, .. } if t == task))
                .map(move |_| robot.clone())
        })
        .collect()
}

#[test]
fn a_lost_robot_that_comes_back_is_released_and_the_replacement_keeps_the_role() {
    let mut run = spare_run();
    let report = lost_and_back(&mut run);
    assert!(report.completed, "{:?}", report.failure);
    assert_eq!(phase_of(&mut run, "turtlebot2"), RobotPhase::Released);
    assert_eq!(phase_of(&mut run, "turtlebot5"), RobotPhase::Done);
    for task in ["take_from_tray", "unfold_bed_table", "put_on_bed_table"] {
        assert_eq!(
            starts(&report, task),
            ["turtlebot5"],
            "`{task}` ran once, by the spare"
        );
    }
}

#[test]
fn with_keep_original_the_robot_that_comes_back_takes_its_role_again() {
    let source =
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../missions/food-delivery");
    let dir = tempfile::tempdir().expect("temp dir");
    let mission = dir.path().join("food-delivery");
    copy_dir(&source, &mission);
    let file = mission.join("mission.yaml");
    let text = std::fs::read_to_string(&file).expect("mission.yaml");
    let changed = text.replace("reconcile: keep-replacement", "reconcile: keep-original");
    assert_ne!(text, changed, "the policy is in mission.yaml");
    std::fs::write(&file, changed).expect("write");
    let mut config = RunConfig::new(&mission);
    config.scenario = Some(mission.join("scenarios/spare-robot-bedridden-alone.yaml"));
    let mut run = EmbeddedRun::new(&config).expect("run");
    let report = lost_and_back(&mut run);
    assert!(report.completed, "{:?}", report.failure);
    assert_eq!(phase_of(&mut run, "turtlebot2"), RobotPhase::Done);
    assert_eq!(phase_of(&mut run, "turtlebot5"), RobotPhase::Released);
    for task in ["take_from_tray", "unfold_bed_table", "put_on_bed_table"] {
        assert_eq!(
            starts(&report, task),
            ["turtlebot2"],
            "`{task}` ran once, by the original"
        );
    }
}

#[test]
fn a_robot_whose_battery_falls_below_the_minimum_says_so_and_the_spare_takes_over() {
    // A copy of the mission whose skills.yaml underrates the assistant's
    // skills (navigation one second whatever the route, picking, placing
    // and unfolding 0.1 s): the estimates draw too little, the robots draw
    // what their skills really take.
    let source =
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../missions/food-delivery");
    let dir = tempfile::tempdir().expect("temp dir");
    let mission = dir.path().join("food-delivery");
    copy_dir(&source, &mission);
    let replace_in = |file: &str, from: &str, to: &str| {
        let path = mission.join(file);
        let text = std::fs::read_to_string(&path).expect("a mission file");
        let changed = text.replacen(from, to, 1);
        assert_ne!(text, changed, "`{from}` is in {file}");
        std::fs::write(&path, changed).expect("write");
    };
    replace_in("skills.yaml", "cost: navigation", "cost: { constant_s: 1 }");
    for seconds in [15, 25, 20] {
        replace_in(
            "skills.yaml",
            &format!("cost: {{ constant_s: {seconds} }}"),
            "cost: { constant_s: 0.1 }",
        );
    }
    let config = || {
        let mut config = RunConfig::new(&mission);
        config.scenario = Some(mission.join("scenarios/spare-robot-bedridden-alone.yaml"));
        config
    };
    // What the assistant's estimate draws.
    let mut first = EmbeddedRun::new(&config()).expect("run");
    let coalition = loop {
        if let Some(coalition) = first.coordinator().coalition().cloned() {
            break coalition;
        }
        assert!(first.steps() < WATCHDOG, "watchdog: never formed");
        first.step().expect("step");
    };
    let assistant = &coalition.assignments["assistant_robot"];
    assert_eq!(assistant.robot, "turtlebot2");
    // turtlebot2 starts with just enough for its estimate: it is chosen,
    // and its first real drive takes it below the minimum.
    let low = format!(
        "battery: {:.2}",
        20.0 + assistant.estimate.energy_pct + 0.05
    );
    replace_in("robots.yaml", "battery: 90", &low);
    let mut run = EmbeddedRun::new(&config()).expect("run");
    let report = run.run(WATCHDOG).expect("run");
    let battery = run
        .robots()
        .iter()
        .find(|r| r.id() == "turtlebot2")
        .map(|r| r.battery())
        .expect("turtlebot2's host");
    let log: Vec<String> = run
        .coordinator()
        .log()
        .iter()
        .map(|l| format!("{}: {}", l.robot.as_deref().unwrap_or("-"), l.text))
        .collect();
    let log = log.join("\n");
    assert!(
        log.contains("coalition formed: assistant_robot → turtlebot2"),
        "turtlebot2 qualifies by its estimate:\n{log}"
    );
    assert!(
        log.contains("turtlebot2: lost: it reported that it cannot go on: battery")
            && log.contains("below the mission's 20 % minimum; finding a replacement"),
        "turtlebot2 ({battery} % at the end, estimate {:?}) says it cannot go on:\n{log}",
        assistant.estimate
    );
    assert!(report.completed, "{:?}\n{log}", report.failure);
    assert_eq!(phase_of(&mut run, "turtlebot5"), RobotPhase::Done, "{log}");
    assert_eq!(
        phase_of(&mut run, "turtlebot2"),
        RobotPhase::Released,
        "it stays idle where it stopped:\n{log}"
    );
    assert!(battery < 20.0, "{battery}");
}
