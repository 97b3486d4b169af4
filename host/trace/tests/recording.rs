//! A real embedded run of food delivery (bedridden alone) recorded into an
//! MCAP file and read back with the `mcap` crate: its schemas, channels and
//! message counts against the run's own, every Foxglove message against
//! the schema its channel embeds, and the picture redrawn from it against
//! the run's own picture.

use std::collections::BTreeMap;

use adaptask_run::EmbeddedRun;
use adaptask_trace::{Recording, topics};
use serde_json::Value;

mod common;
use common::{WATCHDOG, bedridden_alone, check, config, title};

/// A topic's schema name, schema encoding, message encoding and schema.
type SchemaSeen = (String, String, String, Value);

/// Every message of the file by topic (the `mcap` crate's reader).
type ByTopic = BTreeMap<String, Vec<Value>>;

/// Every message of the file by topic, and each topic's schema.
fn messages(path: &std::path::Path) -> (ByTopic, BTreeMap<String, SchemaSeen>) {
    let bytes = std::fs::read(path).expect("the recording reads");
    let mut by_topic: BTreeMap<String, Vec<Value>> = BTreeMap::new();
    let mut schemas = BTreeMap::new();
    for message in mcap::MessageStream::new(&bytes).expect("an MCAP file") {
        let message = message.expect("a message");
        let channel = &message.channel;
        let schema = channel.schema.as_ref().expect("every channel has a schema");
        schemas.entry(channel.topic.clone()).or_insert_with(|| {
            (
                schema.name.clone(),
                schema.encoding.clone(),
                channel.message_encoding.clone(),
                serde_json::from_slice(&schema.data).expect("the schema is JSON"),
            )
        });
        by_topic
            .entry(channel.topic.clone())
            .or_default()
            .push(serde_json::from_slice(&message.data).expect("the message is JSON"));
    }
    (by_topic, schemas)
}

#[test]
fn a_recorded_run_has_every_channel_with_the_runs_counts() {
    // The same run unrecorded, its log taken step by step: what the recording must hold.
    let mut plain = EmbeddedRun::new(&config("bedridden-alone.yaml")).expect("the run is set up");
    let mut log_lines = plain.coordinator().log().len();
    while plain.outcome().is_none() && plain.steps() < WATCHDOG {
        plain.step().expect("a step");
        log_lines += plain.coordinator().log().len();
    }
    let plain_report = plain.finish().expect("the run ends");
    log_lines += plain.coordinator().log().len();

    let (_dir, path, report, run) = bedridden_alone();
    assert!(report.completed, "{report:?}");
    assert_eq!(
        report.steps, plain_report.steps,
        "recording does not change the run"
    );
    assert_eq!(report.choices, plain_report.choices);
    let (by_topic, schemas) = messages(&path);
    let count = |topic: &topics::Topic| by_topic.get(topic.name).map_or(0, Vec::len);

    for topic in topics::ALL {
        let (name, encoding, message_encoding, _) = schemas
            .get(topic.name)
            .unwrap_or_else(|| panic!("{} has messages", topic.name));
        assert_eq!(name, topic.schema, "{}", topic.name);
        assert_eq!(encoding, "jsonschema", "{}", topic.name);
        assert_eq!(message_encoding, "json", "{}", topic.name);
    }
    assert_eq!(
        schemas.len(),
        topics::ALL.len(),
        "no other channel: {:?}",
        schemas.keys()
    );
    assert_eq!(schemas["/scene"].0, "foxglove.SceneUpdate");
    assert_eq!(schemas["/log"].0, "foxglove.Log");
    assert_eq!(schemas["/tf"].0, "foxglove.FrameTransforms");

    // The world at step 0 and after every step.
    let steps = report.steps as usize;
    assert_eq!(run.world().step_count(), report.steps);
    assert_eq!(count(&topics::WORLD), steps + 1);
    assert_eq!(count(&topics::SCENE), steps + 1);
    assert_eq!(count(&topics::TF), steps + 1);
    assert_eq!(count(&topics::MISSION), 1);
    assert_eq!(count(&topics::MAP_SCENE), 1);
    assert!(log_lines > 0);
    assert_eq!(count(&topics::LOG), log_lines, "every log line");
    let world = &by_topic["/adaptask/world"];
    for (i, snapshot) in world.iter().enumerate() {
        assert_eq!(
            snapshot["step"],
            Value::from(i),
            "world message {i} is step {i}"
        );
    }

    // The decision, with every trigger's answer.
    let decisions = &by_topic["/adaptask/decisions"];
    assert_eq!(decisions.len(), 1, "{decisions:?}");
    assert_eq!(decisions[0]["task"], "deliver_meal");
    assert_eq!(decisions[0]["choice"], "bed_table_service");
    assert_eq!(report.choices["deliver_meal"], "bed_table_service");
    let answers = decisions[0]["answers"].as_array().expect("answers");
    assert!(
        answers
            .iter()
            .any(|a| a["alternative"] == "bed_table_service" && a["outcome"] == "holds"),
        "{answers:?}"
    );

    // The bus: every robot says hello and is done; the coordinator assigns.
    let bus = &by_topic["/adaptask/bus"];
    let kinds: Vec<(&str, &str)> = bus
        .iter()
        .map(|m| {
            (
                m["from"].as_str().unwrap_or(""),
                m["kind"].as_str().unwrap_or(""),
            )
        })
        .collect();
    for robot in ["turtlebot1", "turtlebot2", "turtlebot3", "turtlebot4"] {
        assert!(
            kinds.contains(&(robot, "RobotToCoordinator.Hello")),
            "{robot} hello"
        );
    }
    assert!(kinds.contains(&("coordinator", "CoordinatorToRobot.Assign")));
    assert!(
        kinds
            .iter()
            .any(|(_, k)| *k == "RobotToCoordinator.Decided")
    );
    assert!(kinds.iter().any(|(_, k)| *k == "RobotToCoordinator.Done"));

    // The file's summary agrees with what was read.
    let bytes = std::fs::read(&path).expect("reads");
    let summary = mcap::Summary::read(&bytes)
        .expect("a summary")
        .expect("there is one");
    let stats = summary.stats.expect("statistics");
    let total: usize = by_topic.values().map(Vec::len).sum();
    assert_eq!(stats.message_count, total as u64);

    // The crate's own reader says the same.
    let recording = Recording::read(&path).expect("the recording reads back");
    for (topic, messages) in &by_topic {
        assert_eq!(recording.count(topic), messages.len() as u64, "{topic}");
    }
    assert_eq!(recording.end.step, report.steps);
    assert_eq!(recording.mission.title, title("bedridden-alone.yaml"));
    assert_eq!(recording.decisions.len(), 1);
}

#[test]
fn every_foxglove_message_fits_the_schema_its_channel_embeds() {
    let (_dir, path, _, _) = bedridden_alone();
    let (by_topic, schemas) = messages(&path);
    // The check finds a misnamed field, a wrong type and a missing field.
    let scene_schema = &schemas["/scene"].3;
    let mut wrong = by_topic["/scene"][0].clone();
    wrong["entities"][0]["frameid"] = wrong["entities"][0]["frame_id"].take();
    wrong["entities"][0]["cylinders"][0]["size"]["x"] = Value::from("wide");
    if let Some(fields) = wrong["entities"][0].as_object_mut() {
        fields.remove("frame_id");
    }
    let problems = check(&wrong, scene_schema, true);
    assert_eq!(problems.len(), 3, "{problems:#?}");
    for topic in ["/map", "/scene", "/tf", "/log"] {
        let schema = &schemas[topic].3;
        for (i, message) in by_topic[topic].iter().enumerate() {
            // Foxglove's panels read every field: a SceneUpdate's entities carry them all.
            let problems = check(message, schema, true);
            assert!(problems.is_empty(), "{topic} message {i}: {problems:#?}");
        }
    }
    // The map scene draws every room, the walls and the places.
    let map = &by_topic["/map"][0];
    let ids: Vec<&str> = map["entities"]
        .as_array()
        .expect("entities")
        .iter()
        .filter_map(|e| e["id"].as_str())
        .collect();
    for id in ["room/patient_room", "walls", "routes", "places"] {
        assert!(ids.contains(&id), "{id} in {ids:?}");
    }
    let first_scene = &by_topic["/scene"][0]["entities"];
    let robots = first_scene
        .as_array()
        .expect("entities")
        .iter()
        .filter(|e| e["id"].as_str().is_some_and(|id| id.starts_with("robot/")))
        .count();
    assert_eq!(robots, 4, "every robot at step 0");
    // Our own channels fit theirs too (every field known).
    for topic in [
        "/adaptask/world",
        "/adaptask/bus",
        "/adaptask/decisions",
        "/adaptask/mission",
    ] {
        for (i, message) in by_topic[topic].iter().enumerate() {
            let problems = check(message, &schemas[topic].3, true);
            assert!(problems.is_empty(), "{topic} message {i}: {problems:#?}");
        }
    }
}

#[test]
fn the_picture_redrawn_from_a_recording_is_the_runs_own() {
    let (_dir, path, _, run) = bedridden_alone();
    let recording = Recording::read(&path).expect("the recording reads back");
    let own = adaptask_sim::svg::render(run.world(), &title("bedridden-alone.yaml"));
    assert_eq!(recording.svg(), own);
    assert!(own.contains("turtlebot3 ("), "the robots are drawn");
}
