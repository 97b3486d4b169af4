//! What the trace tests share: a recorded run of food delivery, and a
//! check of a JSON value against the JSON schema its channel embeds.
#![allow(dead_code)]

use std::path::{Path, PathBuf};

use adaptask_run::{EmbeddedRun, RunConfig, RunReport};
use serde_json::Value;

/// Steps after which a run gives up (a watchdog, not a time limit).
pub const WATCHDOG: u64 = 60_000;

/// The run of food delivery in `scenario` (a file of its `scenarios/`).
pub fn config(scenario: &str) -> RunConfig {
    let mission = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../missions/food-delivery");
    let mut config = RunConfig::new(&mission);
    config.scenario = Some(mission.join("scenarios").join(scenario));
    config
}

/// The title `adaptask run` gives the food-delivery run of `scenario`.
pub fn title(scenario: &str) -> String {
    format!("food-delivery — {scenario}")
}

/// Runs `scenario` to its end recording it into `path`: the report and the run.
pub fn recorded(scenario: &str, path: &Path) -> (RunReport, EmbeddedRun) {
    let mut run = EmbeddedRun::new(&config(scenario)).expect("the run is set up");
    adaptask_trace::record(&mut run, path, &title(scenario)).expect("the recording starts");
    let report = run.run(WATCHDOG).expect("the run goes on");
    run.end_observing().expect("the recording ends");
    (report, run)
}

/// A recording of the bedridden-alone run in a temporary folder (kept with the path).
pub fn bedridden_alone() -> (tempfile::TempDir, PathBuf, RunReport, EmbeddedRun) {
    let dir = tempfile::tempdir().expect("a temporary folder");
    let path = dir.path().join("run.mcap");
    let (report, run) = recorded("bedridden-alone.yaml", &path);
    (dir, path, report, run)
}

/// Checks `value` against `schema` as far as Foxglove reads it: every field
/// of an object is one the schema names, with the schema's type (or one of
/// its `oneOf` constants); with `complete`, every field the schema names is
/// there. Returns every problem, with its JSON pointer.
pub fn check(value: &Value, schema: &Value, complete: bool) -> Vec<String> {
    let mut problems = Vec::new();
    walk(value, schema, complete, "", &mut problems);
    problems
}

fn type_matches(value: &Value, kind: &str) -> bool {
    match kind {
        "object" => value.is_object(),
        "array" => value.is_array(),
        "string" => value.is_string(),
        "boolean" => value.is_boolean(),
        "integer" => value.is_u64() || value.is_i64(),
        "number" => value.is_number(),
        "null" => value.is_null(),
        _ => false,
    }
}

fn walk(value: &Value, schema: &Value, complete: bool, at: &str, problems: &mut Vec<String>) {
    if let Some(options) = schema.get("oneOf").and_then(Value::as_array) {
        if !options.iter().any(|o| o.get("const") == Some(value)) {
            problems.push(format!("{at}: {value} is none of the schema's constants"));
        }
        return;
    }
    let kinds: Vec<&str> = match schema.get("type") {
        Some(Value::String(kind)) => vec![kind.as_str()],
        Some(Value::Array(kinds)) => kinds.iter().filter_map(Value::as_str).collect(),
        _ => Vec::new(),
    };
    if !kinds.is_empty() && !kinds.iter().any(|k| type_matches(value, k)) {
        problems.push(format!("{at}: {value} is not of type {kinds:?}"));
        return;
    }
    match value {
        Value::Object(fields) => {
            let Some(properties) = schema.get("properties").and_then(Value::as_object) else {
                return;
            };
            for (name, field) in fields {
                match properties.get(name) {
                    Some(sub) => walk(field, sub, complete, &format!("{at}/{name}"), problems),
                    None => problems.push(format!("{at}/{name}: not in the schema")),
                }
            }
            if complete {
                for name in properties.keys().filter(|n| !fields.contains_key(*n)) {
                    problems.push(format!("{at}/{name}: missing"));
                }
            }
        }
        Value::Array(items) => {
            if let Some(item) = schema.get("items") {
                for (i, v) in items.iter().enumerate() {
                    walk(v, item, complete, &format!("{at}/{i}"), problems);
                }
            }
        }
        _ => {}
    }
}
