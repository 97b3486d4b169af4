//! Sample messages for the conformance suite: one of every kind each
//! direction of the protocol has, and the builders of a few of them.

use std::collections::BTreeMap;

use adaptask_mission::{Step, StepKind};
use adaptask_protocol::{
    Activity, Assignment, CoordinatorToRobot, Doing, Hello, Message, PROTOCOL_VERSION, PluginOffer,
    PluginRef, PluginWorld, RobotReport, RobotToCoordinator, RobotToRobot, SyncKey, Tree,
    TriggerAnswer, TriggerOutcome, TriggerRef,
};

pub fn heartbeat(robot: &str, step: u64) -> Message {
    Message::RobotToCoordinator(RobotToCoordinator::Heartbeat {
        robot: robot.to_string(),
        report: RobotReport {
            step,
            pose: (1.0, 2.0, 0.5),
            current: format!("task step_{step}"),
            activity: Activity {
                doing: Doing::WaitsForRobot {
                    robot: "r0".into(),
                    task: format!("step_{step}"),
                },
                task: Some("next".into()),
                alternative: None,
                since_step: step / 2,
            },
            position: adaptask_protocol::PlanPosition {
                main: 3,
                within: Some(adaptask_protocol::AlternativePosition {
                    task: "adapt".into(),
                    alternative: "alt".into(),
                    next: 1,
                }),
            },
            holds: vec!["meal".into()],
        },
    })
}

pub fn hello(robot: &str) -> Message {
    Message::RobotToCoordinator(RobotToCoordinator::Hello(Hello {
        protocol_version: PROTOCOL_VERSION,
        robot: robot.to_string(),
        skills: vec!["navigate".into(), "pick".into()],
        pose: (0.5, -1.25, 3.0),
        battery: 92.5,
        state: "ready".into(),
    }))
}

/// A running robot's answer to a resumed coordinator.
pub fn rejoined(robot: &str) -> Message {
    let (
        Message::RobotToCoordinator(RobotToCoordinator::Hello(hello)),
        Message::RobotToCoordinator(RobotToCoordinator::Heartbeat { report, .. }),
    ) = (self::hello(robot), heartbeat(robot, 9))
    else {
        unreachable!("hello and heartbeat build those variants")
    };
    Message::RobotToCoordinator(RobotToCoordinator::Rejoined(Box::new(
        adaptask_protocol::Rejoin {
            hello,
            mission: "deliver_meal".into(),
            role: Some("carrier".into()),
            revision: 3,
            ready: true,
            report,
            choices: [("deliver".to_string(), "help".to_string())]
                .into_iter()
                .collect(),
            deciding: Some("deliver".into()),
            done: false,
            failed: None,
        },
    )))
}

pub fn cancel() -> Message {
    Message::CoordinatorToRobot(CoordinatorToRobot::Cancel {
        reason: "mission cancelled".into(),
    })
}

pub fn plugin_ref(name: &str, world: PluginWorld) -> PluginRef {
    PluginRef {
        name: name.into(),
        version: 2,
        sha256: "0f".repeat(32),
        world,
    }
}

pub fn offer(len: usize) -> Message {
    Message::CoordinatorToRobot(CoordinatorToRobot::PluginOffer(PluginOffer {
        plugin: plugin_ref("skill-navigate", PluginWorld::Skill),
        bytes: (0..len).map(|i| (i * 31 % 251) as u8).collect(),
    }))
}

pub fn plan() -> Vec<Step> {
    let step = |kind, name: &str| Step {
        kind,
        name: name.into(),
        to: None,
        from: None,
        role: None,
        skill: None,
        params: BTreeMap::new(),
        alternatives: vec![],
        default: None,
        done_when: None,
        timeout_s: None,
    };
    vec![
        Step {
            skill: Some("navigate".into()),
            params: [("room".to_string(), "kitchen".to_string())]
                .into_iter()
                .collect(),
            ..step(StepKind::Task, "go_to_kitchen")
        },
        Step {
            to: Some("r2".into()),
            ..step(StepKind::Send, "go_to_kitchen")
        },
        Step {
            from: Some("environment".into()),
            role: Some("nurse".into()),
            done_when: Some("meal-loaded".into()),
            ..step(StepKind::Wait, "load_meal")
        },
        Step {
            alternatives: vec!["help".into(), "leave".into()],
            default: Some("leave".into()),
            ..step(StepKind::Adaptable, "deliver")
        },
        step(StepKind::AdaptationWait, "deliver"),
    ]
}

pub fn strings(pairs: &[(&str, &str)]) -> BTreeMap<String, String> {
    pairs
        .iter()
        .map(|(k, v)| (k.to_string(), v.to_string()))
        .collect()
}

/// Every message kind, coordinator → robot.
pub fn coordinator_messages() -> Vec<Message> {
    let trigger = TriggerRef {
        plugin: "trigger-mobility".into(),
        params: strings(&[("patient", "p1")]),
    };
    vec![
        CoordinatorToRobot::Refused {
            reason: "the robot speaks protocol version 2, this build speaks 1".into(),
        },
        CoordinatorToRobot::Assign(Assignment {
            mission: "deliver_meal".into(),
            revision: 1,
            role: "carrier".into(),
            main: plan(),
            alternatives: [("help".to_string(), plan())].into_iter().collect(),
            coalition: strings(&[("carrier", "r1")]),
            skills: strings(&[("navigate", "skill-navigate")]),
            triggers: [("help".to_string(), trigger.clone())]
                .into_iter()
                .collect(),
            plugins: vec![plugin_ref("trigger-mobility", PluginWorld::Trigger)],
            knowledge: strings(&[("p1.mobility", "needs-help")]),
            map: Default::default(),
            resume: None,
            energy_per_s: [("navigate".to_string(), 0.02)].into_iter().collect(),
            min_battery_pct: Some(20.0),
        }),
        CoordinatorToRobot::PlanUpdate {
            revision: 2,
            alternatives: [
                ("help".to_string(), None),
                ("leave".to_string(), Some(plan())),
            ]
            .into_iter()
            .collect(),
            main: Some(plan()),
            selections: [("deliver".to_string(), (vec!["leave".to_string()], None))]
                .into_iter()
                .collect(),
            triggers: [("leave".to_string(), Some(trigger))].into_iter().collect(),
            skills: BTreeMap::new(),
            plugins: vec![],
            coalition: strings(&[("carrier", "r1")]),
        },
        CoordinatorToRobot::PluginOffer(PluginOffer {
            plugin: plugin_ref("skill-navigate", PluginWorld::Skill),
            bytes: vec![0, 97, 115, 109],
        }),
        CoordinatorToRobot::Release {
            reason: "not chosen".into(),
        },
        CoordinatorToRobot::Rejoin {
            mission: "deliver_meal".into(),
        },
        CoordinatorToRobot::Cancel {
            reason: "r2 failed".into(),
        },
    ]
    .into_iter()
    .map(Message::CoordinatorToRobot)
    .collect()
}

/// Every message kind, robot → coordinator.
pub fn robot_messages() -> Vec<Message> {
    let mut messages = vec![hello("r1"), heartbeat("r1", 7), rejoined("r1")];
    messages.extend(
        [
            RobotToCoordinator::FetchPlugin {
                robot: "r1".into(),
                sha256: "0f".repeat(32),
            },
            RobotToCoordinator::Ready {
                robot: "r1".into(),
                revision: 2,
            },
            RobotToCoordinator::Deciding {
                robot: "r1".into(),
                task: "deliver".into(),
            },
            RobotToCoordinator::Decided {
                robot: "r1".into(),
                task: "deliver".into(),
                alternative: Some("help".into()),
                answers: vec![
                    TriggerAnswer {
                        alternative: "help".into(),
                        outcome: TriggerOutcome::Holds,
                        reason: "1 other person in patient_room".into(),
                    },
                    TriggerAnswer {
                        alternative: "leave".into(),
                        outcome: TriggerOutcome::NotEvaluated,
                        reason: String::new(),
                    },
                    TriggerAnswer {
                        alternative: "x".into(),
                        outcome: TriggerOutcome::DoesNotHold,
                        reason: "alone".into(),
                    },
                    TriggerAnswer {
                        alternative: "y".into(),
                        outcome: TriggerOutcome::Error("trap".into()),
                        reason: String::new(),
                    },
                ],
            },
            RobotToCoordinator::Done { robot: "r1".into() },
            RobotToCoordinator::Failed {
                robot: "r1".into(),
                reason: "blocked".into(),
            },
            RobotToCoordinator::Unable {
                robot: "r1".into(),
                reason: "battery 19.9 % is below the mission's 20 % minimum".into(),
                battery: 19.9,
            },
        ]
        .into_iter()
        .map(Message::RobotToCoordinator),
    );
    messages
}

/// Every message kind, robot → robot.
pub fn peer_messages() -> Vec<Message> {
    vec![
        RobotToRobot::Sync(SyncKey {
            mission: "deliver_meal".into(),
            tree: Tree::Main,
            task: "go_to_kitchen".into(),
            receiver: "r2".into(),
        }),
        RobotToRobot::Sync(SyncKey {
            mission: "deliver_meal".into(),
            tree: Tree::Alternative("help".into()),
            task: "lift".into(),
            receiver: "r2".into(),
        }),
        RobotToRobot::Choice {
            mission: "deliver_meal".into(),
            task: "deliver".into(),
            alternative: "help".into(),
            from: "r1".into(),
        },
    ]
    .into_iter()
    .map(Message::RobotToRobot)
    .collect()
}
