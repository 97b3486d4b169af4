//! How a mission ends: completed, a failed robot, a lost robot, no
//! applicable alternative, the time bound, a user cancel.

mod common;

use adaptask_coordinator::{MissionState, Outcome};
use adaptask_protocol::{
    Activity, CoordinatorToRobot, Doing, Motion, TriggerAnswer, TriggerOutcome,
};
use common::{DT_S, HEARTBEAT_TIMEOUT_S, Run};

fn cancelled(messages: &[CoordinatorToRobot]) -> bool {
    messages
        .iter()
        .any(|m| matches!(m, CoordinatorToRobot::Cancel { .. }))
}

fn failure(run: &Run) -> String {
    match run.coordinator.outcome() {
        Some(Outcome::Failed { reason }) => reason.clone(),
        other => panic!("expected a failure, got {other:?}"),
    }
}

#[test]
fn every_coalition_robot_done_completes_the_mission() {
    let mut run = Run::formed(&[], &[]);
    run.assignments();
    run.peer("turtlebot1").deciding("deliver_meal");
    run.peer("turtlebot1").decided(
        "deliver_meal",
        Some("bed_table_service"),
        vec![TriggerAnswer {
            alternative: "bed_table_service".into(),
            outcome: TriggerOutcome::Holds,
            reason: "inpatient bedridden, alone in patient_room".into(),
        }],
    );
    run.peer("turtlebot2").done();
    run.tick();
    assert_eq!(run.coordinator.outcome(), None);
    run.peer("turtlebot1").done();
    run.tick();
    assert_eq!(run.coordinator.outcome(), Some(&Outcome::Completed));
    let status = run.coordinator.status();
    assert_eq!(status.state, MissionState::Completed);
    assert_eq!(
        status.adaptable[0].choice.as_deref(),
        Some("bed_table_service")
    );
    assert_eq!(status.adaptable[0].answers[0].outcome, "holds");
    assert_eq!(
        status.adaptable[0].answers[0].reason,
        "inpatient bedridden, alone in patient_room"
    );
    // The released robots are told the mission is over; the done ones are left alone.
    let inboxes = run.inboxes();
    assert!(cancelled(&inboxes["turtlebot3"]) && cancelled(&inboxes["turtlebot4"]));
    assert_eq!(
        inboxes["turtlebot1"],
        [CoordinatorToRobot::Decide {
            task: "deliver_meal".into()
        }],
        "only the go-ahead to decide"
    );
    assert!(!inboxes.contains_key("turtlebot2"));
    let log: Vec<String> = run
        .coordinator
        .log()
        .iter()
        .map(ToString::to_string)
        .collect();
    assert!(
        log.iter()
            .any(|l| l.contains("trigger of `bed_table_service` holds")),
        "{log:#?}"
    );
    assert!(
        log.iter().any(|l| l.contains("chose `bed_table_service`")),
        "{log:#?}"
    );
    assert!(
        log.iter().any(|l| l.ends_with("mission completed")),
        "{log:#?}"
    );
}

#[test]
fn a_failed_robot_cancels_the_others_and_fails_the_mission() {
    let mut run = Run::formed(&[], &[]);
    run.assignments();
    run.peer("turtlebot2")
        .failed("navigation blocked for 600 steps");
    run.tick();
    assert_eq!(
        failure(&run),
        "robot `turtlebot2`: navigation blocked for 600 steps"
    );
    let inboxes = run.inboxes();
    assert!(cancelled(&inboxes["turtlebot1"]), "{inboxes:?}");
    assert!(
        !inboxes.contains_key("turtlebot2"),
        "the failed robot is not cancelled"
    );
    // Later news changes nothing.
    run.peer("turtlebot1").done();
    run.tick();
    assert!(failure(&run).contains("turtlebot2"));
}

#[test]
fn a_silent_coalition_robot_is_lost_after_the_heartbeat_timeout() {
    let mut run = Run::formed(&[], &[]);
    run.assignments();
    let steps = (HEARTBEAT_TIMEOUT_S / DT_S) as u64;
    let driving = Activity {
        doing: Doing::Runs {
            skill: "navigate".into(),
            motion: Motion::DrivesTo {
                place: "kitchen".into(),
            },
        },
        task: Some("navigate_to_kitchen".into()),
        alternative: None,
        since_step: 0,
    };
    let choosing = Activity {
        doing: Doing::WaitsForChoice {
            task: "deliver_meal".into(),
        },
        task: Some("deliver_meal".into()),
        alternative: None,
        since_step: 17,
    };
    for step in 0..steps - 2 {
        run.peer("turtlebot1")
            .heartbeat_doing(step, "task navigate_to_kitchen", driving.clone());
        run.peer("turtlebot2").heartbeat_doing(
            step,
            "adaptation-wait deliver_meal",
            choosing.clone(),
        );
        run.tick();
    }
    assert_eq!(run.coordinator.outcome(), None);
    // turtlebot2 goes silent; released robots are not watched.
    for step in steps - 2..2 * steps + 4 {
        run.peer("turtlebot1")
            .heartbeat_doing(step, "task navigate_to_kitchen", driving.clone());
        run.tick();
        if run.coordinator.outcome().is_some() {
            break;
        }
    }
    let reason = failure(&run);
    assert!(
        reason.starts_with("robot `turtlebot2` lost: no heartbeat for"),
        "{reason}"
    );
    // Every coalition robot's state, the lost one's as last reported (step 37).
    let (_, states) = reason.split_once(" s: ").expect("the robots' states");
    let clauses: Vec<&str> = states.split("; ").collect();
    assert_eq!(clauses.len(), 2, "{reason}");
    assert!(
        clauses[0].starts_with("turtlebot1 runs navigate_to_kitchen (navigate) since ")
            && clauses[0].ends_with(" s, driving to kitchen"),
        "{reason}"
    );
    assert_eq!(
        clauses[1],
        "turtlebot2 (lost, last report at 1.9 s) waits in deliver_meal for turtlebot1's choice of an alternative since 0.9 s"
    );
    assert!(cancelled(&run.peer("turtlebot1").inbox()));
}

#[test]
fn no_applicable_alternative_fails_the_mission() {
    let mut run = Run::formed(&[], &[]);
    run.assignments();
    run.peer("turtlebot1").deciding("deliver_meal");
    run.peer("turtlebot1").decided(
        "deliver_meal",
        None,
        vec![TriggerAnswer {
            alternative: "bed_table_service".into(),
            outcome: TriggerOutcome::Error("trapped".into()),
            reason: String::new(),
        }],
    );
    run.tick();
    assert_eq!(
        failure(&run),
        "no applicable alternative for `deliver_meal`"
    );
    assert!(cancelled(&run.peer("turtlebot2").inbox()));
    let status = run.coordinator.status();
    assert_eq!(status.adaptable[0].answers[0].outcome, "error: trapped");
}

#[test]
fn exceeding_the_time_bound_fails_the_mission() {
    let mut run = Run::formed(&[], &[]);
    run.assignments();
    // 1800 s at 0.05 s per step.
    let loading = Activity {
        doing: Doing::WaitsForEvent {
            task: "place_on_tray".into(),
            role: Some("kitchen_assistant".into()),
            event: "meal-loaded".into(),
            timeout_s: None,
        },
        task: Some("wait_load".into()),
        alternative: None,
        since_step: 35_958,
    };
    let choosing = Activity {
        doing: Doing::WaitsForChoice {
            task: "deliver_meal".into(),
        },
        task: Some("deliver_meal".into()),
        alternative: None,
        since_step: 100,
    };
    run.peer("turtlebot1")
        .heartbeat_doing(35_990, "wait place_on_tray", loading.clone());
    run.peer("turtlebot2")
        .heartbeat_doing(35_990, "adaptation-wait deliver_meal", choosing);
    run.tick();
    assert_eq!(run.coordinator.outcome(), None, "within the bound");
    run.peer("turtlebot1")
        .heartbeat_doing(36_020, "wait place_on_tray", loading);
    run.tick();
    // Each coalition robot's wait, "since" the step it began at.
    assert_eq!(
        failure(&run),
        "time bound of 1800 s exceeded (a robot reported step 36020, 1801.00 s): \
         turtlebot1 waits in wait_load for event meal-loaded since 1797.9 s (kitchen_assistant's place_on_tray); \
         turtlebot2 waits in deliver_meal for turtlebot1's choice of an alternative since 5.0 s"
    );
}

#[test]
fn a_user_cancel_stops_every_robot() {
    let mut run = Run::formed(&[], &[]);
    run.assignments();
    run.coordinator.cancel("interrupted (Ctrl-C)");
    assert_eq!(failure(&run), "cancelled: interrupted (Ctrl-C)");
    let inboxes = run.inboxes();
    for id in common::ROBOTS {
        assert!(cancelled(&inboxes[id]), "{id}: {inboxes:?}");
    }
}

#[test]
fn heartbeats_show_in_status_and_log() {
    let mut run = Run::formed(&[], &[]);
    run.assignments();
    run.coordinator.log();
    run.peer("turtlebot1")
        .heartbeat(40, "task navigate_to_kitchen [navigate place=kitchen]");
    run.peer("turtlebot1")
        .heartbeat(41, "task navigate_to_kitchen [navigate place=kitchen]");
    run.tick();
    let status = run.coordinator.status();
    let carrier = status
        .robots
        .iter()
        .find(|r| r.robot == "turtlebot1")
        .expect("carrier");
    assert_eq!(carrier.step, 41);
    assert_eq!(
        carrier.current,
        "task navigate_to_kitchen [navigate place=kitchen]"
    );
    assert!((status.sim_time_s - 41.0 * DT_S).abs() < 1e-9);
    let log = run.coordinator.log();
    assert_eq!(
        log.iter()
            .filter(|l| l.text.contains("navigate_to_kitchen"))
            .count(),
        1,
        "a step is logged when it changes: {log:?}"
    );
    let json = serde_json::to_string(&status).expect("json");
    assert!(json.contains(r#""state":"running""#), "{json}");
    let back: adaptask_coordinator::Status = serde_json::from_str(&json).expect("round trip");
    assert_eq!(back, status);
    let text = status.to_string();
    assert!(text.starts_with("mission food-delivery: running"), "{text}");
    assert!(text.contains("carrier → turtlebot1"), "{text}");
}
