//! The versioned binary codec: a 4-byte header (`b"AT"` + protocol version,
//! u16 little endian) followed by the postcard encoding of a [`Message`].
//! Decoding any byte string returns a message or an error, never panics.
//!
//! Allocation is bounded by the input: postcard checks the remaining length
//! before it takes a string or byte string, and serde preallocates at most
//! 1 MiB for a sequence whatever its length prefix says, so a forged prefix
//! (say 2⁴⁰ bytes) fails as [`CodecError::Malformed`] instead of reserving
//! memory. A valid message still takes memory in proportion to its size
//! (a `Vec<Step>` of minimal steps grows about 25× in memory).

use crate::message::Message;

/// The protocol version this build speaks (3 since the map carries its data
/// objects and actions, 4 since actions carry their conditions and drawn
/// durations, 5 since a heartbeat carries the robot's activity and a wait on
/// a human task its `timeout_s`, 6 since a heartbeat carries the robot's plan
/// position and what it holds, an assignment may resume a lost robot's plan,
/// and `Reassigned` tells the coalition a role's new robot, 7 since a
/// resumed coordinator asks running robots to `Rejoin`, 8 since an
/// assignment carries the skills' energy rates and the minimum battery, and
/// a robot below it reports `Unable`).
pub const PROTOCOL_VERSION: u32 = 8;

/// The first two bytes of every encoded message.
pub const MAGIC: [u8; 2] = *b"AT";

/// The length of the header: [`MAGIC`] + the version as u16 little endian.
pub const HEADER_LEN: usize = 4;

/// The largest encoded message the bus backends carry: room for a 32 MiB
/// plugin component plus its metadata.
pub const MAX_MESSAGE_BYTES: usize = 33 << 20;

/// The version as it travels in the header (checked at compile time to fit).
const WIRE_VERSION: u16 = {
    assert!(
        PROTOCOL_VERSION <= u16::MAX as u32,
        "the header carries the version as u16"
    );
    PROTOCOL_VERSION as u16
};

/// Why a byte string is not a message of this protocol version.
#[derive(Debug, Clone, PartialEq, Eq, thiserror::Error)]
pub enum CodecError {
    /// Fewer bytes than the 4-byte header.
    #[error("{len} bytes are too short for a message (the header alone is {HEADER_LEN} bytes)")]
    TooShort {
        /// How many bytes there were.
        len: usize,
    },
    /// The first two bytes are not `b"AT"`: not an adaptask message.
    #[error("not an adaptask message: it starts with {found:02x?}, expected {MAGIC:02x?} (\"AT\")")]
    BadMagic {
        /// The first two bytes found.
        found: [u8; 2],
    },
    /// The sender speaks another protocol version.
    #[error("the sender speaks protocol version {theirs}, this build speaks {ours}")]
    Version {
        /// The version this build speaks ([`PROTOCOL_VERSION`]).
        ours: u32,
        /// The version in the message's header.
        theirs: u32,
    },
    /// The header is right but the body is not a valid message.
    #[error("malformed message body: {0}")]
    Malformed(String),
}

/// Encodes `message`: the header, then its postcard encoding.
pub fn encode(message: &Message) -> Vec<u8> {
    let mut out = Vec::with_capacity(64);
    out.extend_from_slice(&MAGIC);
    out.extend_from_slice(&WIRE_VERSION.to_le_bytes());
    match postcard::to_extend(message, out) {
        Ok(out) => out,
        // Serializing into a Vec fails only for types postcard cannot
        // express (maps of unknown length, `serialize_any`); the message
        // types have none, and the round-trip tests cover every variant.
        Err(err) => unreachable!("postcard cannot encode a Message: {err}"),
    }
}

/// Decodes a message encoded by [`encode`] of the same protocol version.
pub fn decode(bytes: &[u8]) -> Result<Message, CodecError> {
    let body = check_header(bytes)?;
    let (message, rest) = postcard::take_from_bytes::<Message>(body)
        .map_err(|err| CodecError::Malformed(err.to_string()))?;
    if !rest.is_empty() {
        return Err(CodecError::Malformed(format!(
            "{} bytes left over after the message",
            rest.len()
        )));
    }
    Ok(message)
}

/// Checks the header and returns the body after it.
fn check_header(bytes: &[u8]) -> Result<&[u8], CodecError> {
    let Some((header, body)) = bytes.split_first_chunk::<HEADER_LEN>() else {
        return Err(CodecError::TooShort { len: bytes.len() });
    };
    let found = [header[0], header[1]];
    if found != MAGIC {
        return Err(CodecError::BadMagic { found });
    }
    let theirs = u16::from_le_bytes([header[2], header[3]]);
    if theirs != WIRE_VERSION {
        return Err(CodecError::Version {
            ours: PROTOCOL_VERSION,
            theirs: u32::from(theirs),
        });
    }
    Ok(body)
}

#[cfg(test)]
mod tests {
    use std::collections::BTreeMap;

    use adaptask_mission::map::{
        Map, MapAction, MapObject, Near, NewHolder, Place, Room, Route, Wall,
    };
    use adaptask_mission::{Step, StepKind};
    use proptest::prelude::*;

    use super::*;
    use crate::coordinator_to_robot::{
        Assignment, CoordinatorToRobot, PluginOffer, PluginRef, PluginWorld, TriggerRef,
    };
    use crate::robot_to_coordinator::{
        Activity, Doing, Hello, Motion, RobotReport, RobotToCoordinator, TriggerAnswer,
        TriggerOutcome,
    };
    use crate::robot_to_robot::{RobotToRobot, SyncKey, Tree};

    fn map(pairs: &[(&str, &str)]) -> BTreeMap<String, String> {
        pairs
            .iter()
            .map(|(k, v)| (k.to_string(), v.to_string()))
            .collect()
    }

    fn step(kind: StepKind, name: &str) -> Step {
        Step {
            kind,
            name: name.to_string(),
            to: None,
            from: None,
            role: None,
            skill: None,
            params: BTreeMap::new(),
            alternatives: Vec::new(),
            default: None,
            done_when: None,
            timeout_s: None,
        }
    }

    /// A main plan with every kind of step and every optional field set somewhere.
    fn main_plan() -> Vec<Step> {
        vec![
            Step {
                skill: Some("navigate".into()),
                params: map(&[("room", "kitchen"), ("skill", "navigate")]),
                ..step(StepKind::Task, "go_to_kitchen")
            },
            Step {
                from: Some("environment".into()),
                role: Some("nurse".into()),
                done_when: Some("meal-loaded".into()),
                timeout_s: Some(90.5),
                ..step(StepKind::Wait, "load_meal")
            },
            Step {
                to: Some("r2".into()),
                ..step(StepKind::Send, "go_to_kitchen")
            },
            Step {
                alternatives: vec!["help_patient".into(), "leave_tray".into()],
                default: Some("leave_tray".into()),
                ..step(StepKind::Adaptable, "deliver")
            },
            step(StepKind::AdaptationWait, "deliver"),
        ]
    }

    fn plugin(name: &str, world: PluginWorld) -> PluginRef {
        PluginRef {
            name: name.to_string(),
            version: 3,
            sha256: "9f86d081884c7d659a2feaa0c55ad015a3bf4f1b2b0b822cd15d6c15b0f00a08".to_string(),
            world,
        }
    }

    fn trigger() -> TriggerRef {
        TriggerRef {
            plugin: "trigger-mobility".into(),
            params: map(&[("patient", "p1"), ("is", "needs-help")]),
        }
    }

    fn hospital() -> Map {
        Map {
            places: [
                ("kitchen".to_string(), Place { x: 1.0, y: 2.5 }),
                ("room_101".to_string(), Place { x: 8.25, y: -3.0 }),
            ]
            .into_iter()
            .collect(),
            routes: vec![Route {
                from: "kitchen".into(),
                to: "room_101".into(),
            }],
            events: vec!["meal-loaded".into()],
            walls: vec![Wall {
                from: [0.0, 0.0],
                to: [10.0, 0.0],
            }],
            rooms: [(
                "room_101".to_string(),
                Room {
                    min: [6.0, -5.0],
                    max: [10.0, -1.0],
                },
            )]
            .into_iter()
            .collect(),
            objects: [(
                "locked_drawer".to_string(),
                MapObject {
                    state: "closed".into(),
                    holder: None,
                    per_robot: true,
                    states: vec!["jammed".into()],
                },
            )]
            .into_iter()
            .collect(),
            actions: vec![MapAction {
                name: "open".into(),
                object: "locked_drawer".into(),
                by: "robot".into(),
                from: vec!["closed".into()],
                to: Some("open".into()),
                duration_s: 2.0,
                near: Some(Near::Place("kitchen".into())),
                requires: BTreeMap::new(),
                holder: Some(NewHolder::Nobody),
                event: Some("drawer-opened".into()),
                ..MapAction::default()
            }],
        }
    }

    /// One value of every message variant.
    fn every_message() -> Vec<Message> {
        let assignment = Assignment {
            mission: "deliver_meal".into(),
            revision: 7,
            role: "carrier".into(),
            main: main_plan(),
            alternatives: [
                ("help_patient".to_string(), main_plan()),
                ("leave_tray".to_string(), vec![]),
            ]
            .into_iter()
            .collect(),
            coalition: map(&[("carrier", "r1"), ("assistant", "r2")]),
            skills: map(&[("navigate", "skill-navigate")]),
            triggers: [("help_patient".to_string(), trigger())]
                .into_iter()
                .collect(),
            plugins: vec![
                plugin("skill-navigate", PluginWorld::Skill),
                plugin("trigger-mobility", PluginWorld::Trigger),
            ],
            knowledge: map(&[("p1.mobility", "needs-help")]),
            map: hospital(),
            resume: None,
            energy_per_s: [("navigate".to_string(), 0.02)].into_iter().collect(),
            min_battery_pct: Some(20.0),
        };
        let c2r = vec![
            CoordinatorToRobot::Refused {
                reason: "the robot speaks protocol version 2, this build speaks 1".into(),
            },
            CoordinatorToRobot::Assign(Assignment {
                main: vec![],
                alternatives: BTreeMap::new(),
                map: Map::default(),
                resume: None,
                ..assignment.clone()
            }),
            CoordinatorToRobot::Assign(assignment),
            CoordinatorToRobot::PlanUpdate {
                revision: 8,
                alternatives: [
                    ("help_patient".to_string(), Some(main_plan())),
                    ("leave_tray".to_string(), None),
                ]
                .into_iter()
                .collect(),
                main: Some(main_plan()),
                selections: [(
                    "deliver".to_string(),
                    (
                        vec!["help_patient".to_string()],
                        Some("leave_tray".to_string()),
                    ),
                )]
                .into_iter()
                .collect(),
                triggers: [
                    ("help_patient".to_string(), Some(trigger())),
                    ("old".to_string(), None),
                ]
                .into_iter()
                .collect(),
                skills: map(&[("unfold", "skill-unfold")]),
                plugins: vec![plugin("skill-unfold", PluginWorld::Skill)],
                coalition: map(&[("carrier", "r1")]),
            },
            CoordinatorToRobot::PlanUpdate {
                revision: 9,
                alternatives: BTreeMap::new(),
                main: None,
                selections: BTreeMap::new(),
                triggers: BTreeMap::new(),
                skills: BTreeMap::new(),
                plugins: vec![],
                coalition: BTreeMap::new(),
            },
            CoordinatorToRobot::PluginOffer(PluginOffer {
                plugin: plugin("skill-navigate", PluginWorld::Skill),
                bytes: (0..=255u8).cycle().take(10_000).collect(),
            }),
            CoordinatorToRobot::Release {
                reason: "not chosen".into(),
            },
            CoordinatorToRobot::Cancel {
                reason: "r2 failed".into(),
            },
        ];
        let r2c = vec![
            RobotToCoordinator::Hello(Hello {
                protocol_version: PROTOCOL_VERSION,
                robot: "r1".into(),
                skills: vec!["navigate".into(), "pick".into()],
                pose: (1.5, -2.25, 0.5),
                battery: 87.5,
                state: "ready".into(),
            }),
            RobotToCoordinator::Heartbeat {
                robot: "r1".into(),
                report: RobotReport {
                    step: 1234,
                    pose: (3.0, 4.0, -1.0),
                    current: "task go_to_kitchen".into(),
                    activity: Activity::default(),
                    position: crate::PlanPosition {
                        main: 2,
                        within: None,
                    },
                    holds: vec!["meal".into()],
                },
            },
            RobotToCoordinator::FetchPlugin {
                robot: "r1".into(),
                sha256: "ab".repeat(32),
            },
            RobotToCoordinator::Ready {
                robot: "r1".into(),
                revision: 7,
            },
            RobotToCoordinator::Deciding {
                robot: "r1".into(),
                task: "deliver".into(),
            },
            RobotToCoordinator::Decided {
                robot: "r1".into(),
                task: "deliver".into(),
                alternative: Some("help_patient".into()),
                answers: vec![
                    TriggerAnswer {
                        alternative: "a".into(),
                        outcome: TriggerOutcome::Holds,
                        reason: "2 people in patient_room".into(),
                    },
                    TriggerAnswer {
                        alternative: "b".into(),
                        outcome: TriggerOutcome::DoesNotHold,
                        reason: String::new(),
                    },
                    TriggerAnswer {
                        alternative: "c".into(),
                        outcome: TriggerOutcome::Error("out of fuel".into()),
                        reason: String::new(),
                    },
                    TriggerAnswer {
                        alternative: "d".into(),
                        outcome: TriggerOutcome::NotEvaluated,
                        reason: String::new(),
                    },
                ],
            },
            RobotToCoordinator::Decided {
                robot: "r1".into(),
                task: "deliver".into(),
                alternative: None,
                answers: vec![],
            },
            RobotToCoordinator::Done { robot: "r1".into() },
            RobotToCoordinator::Failed {
                robot: "r1".into(),
                reason: "no path to kitchen".into(),
            },
            RobotToCoordinator::Unable {
                robot: "r1".into(),
                reason: "battery 19.9 % is below the mission's 20 % minimum".into(),
                battery: 19.9,
            },
        ];
        let r2c: Vec<RobotToCoordinator> = r2c
            .into_iter()
            .chain(activities().into_iter().enumerate().map(|(i, activity)| {
                RobotToCoordinator::Heartbeat {
                    robot: "r2".into(),
                    report: RobotReport {
                        step: 2000 + i as u64,
                        pose: (0.5, 0.25, 3.0),
                        current: String::new(),
                        activity,
                        ..RobotReport::default()
                    },
                }
            }))
            .collect();
        let r2r = vec![
            RobotToRobot::Sync(SyncKey {
                mission: "deliver_meal".into(),
                tree: Tree::Main,
                task: "go_to_kitchen".into(),
                receiver: "r2".into(),
            }),
            RobotToRobot::Sync(SyncKey {
                mission: "deliver_meal".into(),
                tree: Tree::Alternative("help_patient".into()),
                task: "lift".into(),
                receiver: "r1".into(),
            }),
            RobotToRobot::Choice {
                mission: "deliver_meal".into(),
                task: "deliver".into(),
                alternative: "help_patient".into(),
                from: "r1".into(),
            },
        ];
        c2r.into_iter()
            .map(Message::CoordinatorToRobot)
            .chain(r2c.into_iter().map(Message::RobotToCoordinator))
            .chain(r2r.into_iter().map(Message::RobotToRobot))
            .collect()
    }

    /// Every kind of activity and motion, every optional field set somewhere.
    fn activities() -> Vec<Activity> {
        let at = |doing, task: Option<&str>| Activity {
            doing,
            task: task.map(str::to_string),
            alternative: Some("help_patient".into()),
            since_step: 77,
        };
        vec![
            at(Doing::Nothing, None),
            at(Doing::FetchesPlugins { missing: 3 }, None),
            at(
                Doing::Runs {
                    skill: "navigate".into(),
                    motion: Motion::None,
                },
                Some("go_to_kitchen"),
            ),
            at(
                Doing::Runs {
                    skill: "navigate".into(),
                    motion: Motion::DrivesTo {
                        place: "kitchen".into(),
                    },
                },
                Some("go_to_kitchen"),
            ),
            at(
                Doing::Runs {
                    skill: "approach".into(),
                    motion: Motion::DrivesToPoint { x: 1.5, y: -2.0 },
                },
                Some("approach"),
            ),
            at(
                Doing::Runs {
                    skill: "pick".into(),
                    motion: Motion::Acts {
                        action: "pick".into(),
                        object: "meal".into(),
                    },
                },
                Some("pick_meal"),
            ),
            at(
                Doing::WaitsForRobot {
                    robot: "r1".into(),
                    task: "go_to_kitchen".into(),
                },
                Some("lift"),
            ),
            at(
                Doing::WaitsForEvent {
                    task: "load_meal".into(),
                    role: Some("nurse".into()),
                    event: "meal-loaded".into(),
                    timeout_s: Some(30.0),
                },
                Some("wait_load"),
            ),
            at(
                Doing::WaitsForEvent {
                    task: "load_meal".into(),
                    role: None,
                    event: "meal-loaded".into(),
                    timeout_s: None,
                },
                None,
            ),
            at(
                Doing::WaitsForChoice {
                    task: "deliver".into(),
                },
                Some("deliver"),
            ),
            at(
                Doing::WaitsForDecide {
                    task: "deliver".into(),
                },
                Some("deliver"),
            ),
            at(
                Doing::Sends {
                    to: "r2".into(),
                    task: "go_to_kitchen".into(),
                },
                Some("return"),
            ),
        ]
    }

    #[test]
    fn every_variant_round_trips() {
        for message in every_message() {
            let bytes = encode(&message);
            assert_eq!(bytes[..4], header()[..]);
            assert_eq!(decode(&bytes), Ok(message));
        }
    }

    #[test]
    fn header_errors_name_what_is_wrong() {
        assert_eq!(decode(b"AT\x01"), Err(CodecError::TooShort { len: 3 }));
        assert_eq!(decode(b""), Err(CodecError::TooShort { len: 0 }));
        assert_eq!(
            decode(b"XY\x01\x00\x00"),
            Err(CodecError::BadMagic { found: *b"XY" })
        );
        let ours = PROTOCOL_VERSION;
        let theirs = ours + 1;
        let mut bytes = encode(&every_message()[0]);
        bytes[2..4].copy_from_slice(&(theirs as u16).to_le_bytes());
        let err = decode(&bytes).expect_err("another version");
        assert_eq!(err, CodecError::Version { ours, theirs });
        assert_eq!(
            err.to_string(),
            format!("the sender speaks protocol version {theirs}, this build speaks {ours}")
        );
        let mut bytes = encode(&every_message()[0]);
        bytes.push(0);
        assert!(matches!(decode(&bytes), Err(CodecError::Malformed(m)) if m.contains("left over")));
        assert!(matches!(decode(&header()), Err(CodecError::Malformed(_))));
    }

    /// The 4-byte header this build writes: `AT` and the protocol version.
    fn header() -> Vec<u8> {
        let mut bytes = b"AT".to_vec();
        bytes.extend_from_slice(&(PROTOCOL_VERSION as u16).to_le_bytes());
        bytes
    }

    /// The prefix of a PluginOffer up to (not including) the length of its bytes.
    fn offer_prefix() -> Vec<u8> {
        let offer = Message::CoordinatorToRobot(CoordinatorToRobot::PluginOffer(PluginOffer {
            plugin: plugin("p", PluginWorld::Skill),
            bytes: vec![],
        }));
        let mut bytes = encode(&offer);
        // An empty Vec encodes as the single varint byte 0, last.
        assert_eq!(bytes.pop(), Some(0));
        bytes
    }

    fn varint(mut value: u64, out: &mut Vec<u8>) {
        loop {
            let byte = (value & 0x7f) as u8;
            value >>= 7;
            if value == 0 {
                out.push(byte);
                return;
            }
            out.push(byte | 0x80);
        }
    }

    /// Forged length prefixes (up to 2⁶³) fail cleanly: had postcard or serde
    /// reserved the claimed length, the test process would abort
    /// (capacity overflow or out of memory on a 2⁴⁰-byte reservation).
    #[test]
    fn forged_length_prefixes_do_not_allocate() {
        for claimed in [1u64 << 20, 1 << 32, 1 << 40, (1 << 63) - 1] {
            // the component's bytes
            let mut bytes = offer_prefix();
            varint(claimed, &mut bytes);
            bytes.extend_from_slice(&[1, 2, 3]);
            assert!(
                matches!(decode(&bytes), Err(CodecError::Malformed(_))),
                "{claimed}"
            );
            // a string (the robot id of a Done)
            let mut bytes = header();
            bytes.extend_from_slice(&[1, 6]); // RobotToCoordinator::Done
            varint(claimed, &mut bytes);
            bytes.extend_from_slice(b"r1");
            assert!(
                matches!(decode(&bytes), Err(CodecError::Malformed(_))),
                "{claimed}"
            );
            // a sequence of steps (an Assign's main plan): mission, revision, role, then main
            let mut bytes = header();
            bytes.extend_from_slice(&[0, 1, 0, 7, 0]); // CoordinatorToRobot::Assign, "", 7, ""
            varint(claimed, &mut bytes);
            bytes.extend_from_slice(&[0, 0, 0, 0, 0, 0, 0, 0, 0, 0]);
            assert!(
                matches!(decode(&bytes), Err(CodecError::Malformed(_))),
                "{claimed}"
            );
        }
    }

    fn valid_encodings() -> Vec<Vec<u8>> {
        every_message().iter().map(encode).collect()
    }

    proptest! {
        #[test]
        fn decode_never_panics(bytes in proptest::collection::vec(any::<u8>(), 0..512)) {
            let _ = decode(&bytes);
        }

        #[test]
        fn decode_never_panics_after_a_valid_header(body in proptest::collection::vec(any::<u8>(), 0..512)) {
            let mut bytes = header();
            bytes.extend_from_slice(&body);
            if let Ok(message) = decode(&bytes) {
                // whatever decodes re-encodes to a message that decodes the same
                prop_assert_eq!(decode(&encode(&message)), Ok(message));
            }
        }

        #[test]
        fn truncations_fail_cleanly(which in 0usize..23, cut in any::<prop::sample::Index>()) {
            let encodings = valid_encodings();
            let bytes = &encodings[which % encodings.len()];
            let len = cut.index(bytes.len());
            prop_assert!(decode(&bytes[..len]).is_err());
        }

        #[test]
        fn bit_flips_never_panic(
            which in 0usize..23,
            flips in proptest::collection::vec((any::<prop::sample::Index>(), 0u8..8), 1..8),
        ) {
            let encodings = valid_encodings();
            let mut bytes = encodings[which % encodings.len()].clone();
            for (at, bit) in flips {
                let i = at.index(bytes.len());
                bytes[i] ^= 1 << bit;
            }
            let _ = decode(&bytes);
        }
    }
}
