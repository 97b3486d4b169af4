//! adaptask's own channels: what their messages hold (serde types, JSON)
//! and their JSON schemas.

use adaptask_coordinator::AnswerStatus;
use adaptask_mission::map::Map;
use adaptask_protocol::{CoordinatorToRobot, Message, Tapped};
use serde::{Deserialize, Serialize};
use serde_json::{Value, json};

/// `/adaptask/mission`: what the run was, once at time 0.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct MissionRecord {
    /// The mission's name.
    pub mission: String,
    /// The run's title (mission and scenario), as pictures of it are titled.
    pub title: String,
    /// Simulation step length, seconds.
    pub dt_s: f64,
    /// The mission's map.
    pub map: Map,
}

/// `/adaptask/bus`: one message sent on the bus.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct BusRecord {
    /// The sender (`coordinator` or a robot id).
    pub from: String,
    /// The receiver.
    pub to: String,
    /// The message's kind: its direction and variant (`RobotToCoordinator.Hello`).
    pub kind: String,
    /// The message (serde's JSON form); a plugin offer's component bytes
    /// are left out, their length is kept as `bytes_len`.
    pub message: Value,
}

/// `/adaptask/decisions`: one adaptable task decided.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct DecisionRecord {
    /// When the coordinator knew it (simulated seconds).
    pub time_s: f64,
    /// The adaptable task.
    pub task: String,
    /// The robot that decided (empty when decided at synthesis time).
    pub robot: String,
    /// The alternative chosen (`None`: no applicable alternative).
    pub choice: Option<String>,
    /// Decided at synthesis time (`--decide-early`).
    pub early: bool,
    /// Every trigger's answer, in selection order.
    pub answers: Vec<AnswerStatus>,
}

impl BusRecord {
    /// The record of a message seen on the bus.
    pub fn of(sent: &Tapped) -> Result<Self, serde_json::Error> {
        let mut message = serde_json::to_value(&sent.message)?;
        if let Message::CoordinatorToRobot(CoordinatorToRobot::PluginOffer(offer)) = &sent.message
            && let Some(fields) = message
                .pointer_mut("/CoordinatorToRobot/PluginOffer")
                .and_then(Value::as_object_mut)
        {
            fields.remove("bytes");
            fields.insert("bytes_len".into(), json!(offer.bytes.len()));
        }
        Ok(Self {
            from: sent.from.to_string(),
            to: sent.to.to_string(),
            kind: kind(&message),
            message,
        })
    }
}

/// `Direction.Variant` of a message's JSON form (serde's external tagging).
fn kind(message: &Value) -> String {
    let mut parts = Vec::new();
    let mut at = message;
    while parts.len() < 2 {
        match at {
            Value::Object(fields) if fields.len() == 1 => {
                let Some((name, inner)) = fields.iter().next() else {
                    break;
                };
                parts.push(name.clone());
                at = inner;
            }
            Value::String(name) => {
                parts.push(name.clone());
                break;
            }
            _ => break,
        }
    }
    parts.join(".")
}

fn string() -> Value {
    json!({ "type": "string" })
}

fn number() -> Value {
    json!({ "type": "number" })
}

fn object(title: &str, properties: Value) -> Value {
    json!({ "title": title, "type": "object", "properties": properties })
}

fn array_of(items: Value) -> Value {
    json!({ "type": "array", "items": items })
}

/// The schema of `/adaptask/mission`.
pub fn mission_schema() -> Value {
    object(
        "adaptask.Mission",
        json!({
            "mission": string(),
            "title": string(),
            "dt_s": number(),
            "map": { "type": "object", "description": "The mission's map.yaml: places, routes, walls, rooms, objects" },
        }),
    )
}

/// The schema of `/adaptask/world`.
pub fn snapshot_schema() -> Value {
    let xy = json!({ "type": "array", "items": number(), "minItems": 2, "maxItems": 2 });
    object(
        "adaptask.Snapshot",
        json!({
            "step": { "type": "integer", "minimum": 0 },
            "time_s": number(),
            "robots": array_of(object("adaptask.RobotSnapshot", json!({
                "id": string(), "model": string(), "radius_m": number(),
                "x": number(), "y": number(), "theta": number(), "v": number(), "w": number(),
                "goal": xy, "nav": string(), "disabled": { "type": "boolean" },
            }))),
            "people": array_of(object("adaptask.PersonSnapshot", json!({
                "id": string(), "kind": string(), "status": string(), "posture": string(),
                "x": number(), "y": number(), "present": { "type": "boolean" },
            }))),
            "objects": array_of(object("adaptask.ObjectSnapshot", json!({
                "name": string(), "state": string(), "holder": string(), "x": number(), "y": number(),
            }))),
        }),
    )
}

/// The schema of `/adaptask/bus`.
pub fn bus_schema() -> Value {
    object(
        "adaptask.BusMessage",
        json!({
            "from": string(),
            "to": string(),
            "kind": string(),
            "message": { "type": "object", "description": "The protocol message (adaptask-protocol's serde form)" },
        }),
    )
}

/// The schema of `/adaptask/decisions`.
pub fn decision_schema() -> Value {
    object(
        "adaptask.Decision",
        json!({
            "time_s": number(),
            "task": string(),
            "robot": string(),
            "choice": { "type": ["string", "null"] },
            "early": { "type": "boolean" },
            "answers": array_of(object("adaptask.TriggerAnswer", json!({
                "alternative": string(), "outcome": string(), "reason": string(),
            }))),
        }),
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use adaptask_protocol::{Address, PluginRef, PluginWorld, RobotToCoordinator};

    #[test]
    fn a_bus_record_names_the_kind_and_leaves_plugin_bytes_out() {
        let done = BusRecord::of(&Tapped {
            from: Address::robot("r1"),
            to: Address::Coordinator,
            message: Message::RobotToCoordinator(RobotToCoordinator::Done { robot: "r1".into() }),
        })
        .expect("record");
        assert_eq!(done.kind, "RobotToCoordinator.Done");
        assert_eq!(
            (done.from.as_str(), done.to.as_str()),
            ("r1", "coordinator")
        );
        let offer = BusRecord::of(&Tapped {
            from: Address::Coordinator,
            to: Address::robot("r1"),
            message: Message::CoordinatorToRobot(CoordinatorToRobot::PluginOffer(
                adaptask_protocol::PluginOffer {
                    plugin: PluginRef {
                        name: "p".into(),
                        version: 1,
                        sha256: "00".into(),
                        world: PluginWorld::Skill,
                    },
                    bytes: vec![0; 1000],
                },
            )),
        })
        .expect("record");
        assert_eq!(offer.kind, "CoordinatorToRobot.PluginOffer");
        let fields = &offer.message["CoordinatorToRobot"]["PluginOffer"];
        assert_eq!(fields["bytes_len"], json!(1000));
        assert!(fields.get("bytes").is_none(), "{fields}");
    }
}
