//! The recording's channels: topic, schema name and schema of each, and the encodings.
//!
//! Every channel carries JSON (`message_encoding` `json`) described by a
//! JSON schema (`jsonschema`): Foxglove's well-known schemas for what its
//! panels draw, adaptask's own for the rest.

use serde_json::Value;

use crate::{foxglove, records};

/// The message encoding of every channel.
pub const MESSAGE_ENCODING: &str = "json";
/// The schema encoding of every schema.
pub const SCHEMA_ENCODING: &str = "jsonschema";
/// The frame everything is placed in.
pub const FRAME: &str = "map";

/// One channel of a recording.
#[derive(Debug, Clone, Copy)]
pub struct Topic {
    /// The topic.
    pub name: &'static str,
    /// The schema's name.
    pub schema: &'static str,
    /// The schema (a JSON schema).
    pub json_schema: fn() -> Value,
}

/// The mission (name, title, step length, map), once at time 0.
pub const MISSION: Topic = Topic {
    name: "/adaptask/mission",
    schema: "adaptask.Mission",
    json_schema: records::mission_schema,
};
/// The world at every step, from step 0 ([`adaptask_sim::Snapshot`]).
pub const WORLD: Topic = Topic {
    name: "/adaptask/world",
    schema: "adaptask.Snapshot",
    json_schema: records::snapshot_schema,
};
/// Every message sent on the bus between the coordinator and the robots.
pub const BUS: Topic = Topic {
    name: "/adaptask/bus",
    schema: "adaptask.BusMessage",
    json_schema: records::bus_schema,
};
/// Every decision of an adaptable task, with every trigger's answer.
pub const DECISIONS: Topic = Topic {
    name: "/adaptask/decisions",
    schema: "adaptask.Decision",
    json_schema: records::decision_schema,
};
/// The coordinator's live log.
pub const LOG: Topic = Topic {
    name: "/log",
    schema: "foxglove.Log",
    json_schema: foxglove::log,
};
/// The map — rooms, walls, routes, places — once at time 0.
pub const MAP_SCENE: Topic = Topic {
    name: "/map",
    schema: "foxglove.SceneUpdate",
    json_schema: foxglove::scene_update,
};
/// Robots, people and objects at every step.
pub const SCENE: Topic = Topic {
    name: "/scene",
    schema: "foxglove.SceneUpdate",
    json_schema: foxglove::scene_update,
};
/// Every robot's pose (`map` → robot id) at every step.
pub const TF: Topic = Topic {
    name: "/tf",
    schema: "foxglove.FrameTransforms",
    json_schema: foxglove::frame_transforms,
};

/// Every channel, in the order they are added.
pub const ALL: [Topic; 8] = [MISSION, WORLD, BUS, DECISIONS, LOG, MAP_SCENE, SCENE, TF];
