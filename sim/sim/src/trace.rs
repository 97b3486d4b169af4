//! The run trace as JSON lines, and replaying the commands recorded in one.
//!
//! Lines: one `header`, then `command` lines (at the step they were applied),
//! `disable` / `enable` lines (a robot whose host was lost or is back,
//! `{"type": "disable", "step": .., "robot": ..}`, at the step it happened),
//! `event` lines, and a `pose` line per robot every [`POSE_EVERY`] steps.

use adaptask_sim_ipc::{CommandKind, RobotCommand, SimEvent};
use serde_json::json;

use crate::error::SimError;
use crate::world::Robot;

/// Poses are written every this many steps.
pub const POSE_EVERY: u64 = 10;

/// A trace being written.
#[derive(Debug, Default, Clone)]
pub(crate) struct Trace {
    text: String,
}

impl Trace {
    fn line(&mut self, value: serde_json::Value) {
        self.text.push_str(&value.to_string());
        self.text.push('\n');
    }

    pub(crate) fn text(&self) -> &str {
        &self.text
    }

    pub(crate) fn header(&mut self, scenario: &str, seed: u64, dt: f64, robots: &[Robot]) {
        let ids: Vec<&str> = robots.iter().map(|r| r.id.as_str()).collect();
        self.line(
            json!({"type": "header", "scenario": scenario, "seed": seed, "dt": dt, "robots": ids}),
        );
    }

    pub(crate) fn command(&mut self, step: u64, c: &RobotCommand) {
        let kind = c
            .command_kind()
            .map(CommandKind::as_str)
            .unwrap_or("invalid");
        let mut line = json!({
            "type": "command", "step": step, "seq": c.seq, "robot": c.robot.as_str(),
            "kind": kind, "target": c.target.as_str(), "x": c.x, "y": c.y,
        });
        // Only `act` has an object, so the other commands trace as before.
        if c.command_kind() == Some(CommandKind::Act) {
            line["object"] = json!(c.object.as_str());
        }
        self.line(line);
    }

    /// Robot `robot` was disabled (`enabled` false) or enabled at `step`.
    pub(crate) fn availability(&mut self, step: u64, robot: &str, enabled: bool) {
        let kind = if enabled { "enable" } else { "disable" };
        self.line(json!({"type": kind, "step": step, "robot": robot}));
    }

    pub(crate) fn event(&mut self, e: &SimEvent) {
        let kind = e.event_kind().map(|k| k.as_str()).unwrap_or("invalid");
        let status = adaptask_sim_ipc::NavStatus::from_code(e.status)
            .map(|s| s.as_str())
            .unwrap_or("invalid");
        self.line(json!({
            "type": "event", "step": e.step, "seq": e.seq, "robot": e.robot.as_str(),
            "kind": kind, "status": status, "detail": e.detail.as_str(),
        }));
    }

    pub(crate) fn poses(&mut self, step: u64, robots: &[Robot]) {
        if !step.is_multiple_of(POSE_EVERY) {
            return;
        }
        for r in robots {
            self.line(json!({
                "type": "pose", "step": step, "robot": r.id, "x": r.x, "y": r.y,
                "theta": r.theta, "nav": r.status.as_str(),
            }));
        }
    }
}

/// A command read back from a trace, with the step it was applied at.
#[derive(Debug, Clone, PartialEq)]
pub struct RecordedCommand {
    /// Step at which it was applied (before that step ran).
    pub step: u64,
    /// The command.
    pub command: RobotCommand,
}

/// What a trace line gave the world, replayed at its step.
#[derive(Debug, Clone, PartialEq)]
pub(crate) enum Input {
    /// A command applied.
    Command(RobotCommand),
    /// A robot disabled ([`crate::World::disable_robot`]).
    Disable(String),
    /// A robot enabled again.
    Enable(String),
}

/// Every command of a trace, in order.
pub fn read_commands(trace: &str) -> Result<Vec<RecordedCommand>, SimError> {
    Ok(read_inputs(trace)?
        .into_iter()
        .filter_map(|(step, input)| match input {
            Input::Command(command) => Some(RecordedCommand { step, command }),
            Input::Disable(_) | Input::Enable(_) => None,
        })
        .collect())
}

/// Every command, disable and enable of a trace with its step, in order.
pub(crate) fn read_inputs(trace: &str) -> Result<Vec<(u64, Input)>, SimError> {
    let mut out = Vec::new();
    for (number, line) in trace.lines().enumerate() {
        let line_no = number + 1;
        let err = |message: String| SimError::Trace {
            line: line_no,
            message,
        };
        let value: serde_json::Value =
            serde_json::from_str(line).map_err(|e| err(format!("not JSON: {e}")))?;
        let text = |key: &str| {
            value[key]
                .as_str()
                .ok_or_else(|| err(format!("`{key}` missing")))
        };
        let availability = match value["type"].as_str() {
            Some("command") => None,
            Some("disable") => Some(Input::Disable(text("robot")?.to_string())),
            Some("enable") => Some(Input::Enable(text("robot")?.to_string())),
            _ => continue,
        };
        if let Some(input) = availability {
            let step = value["step"]
                .as_u64()
                .ok_or_else(|| err("`step` missing".into()))?;
            out.push((step, input));
            continue;
        }
        let number = |key: &str| {
            value[key]
                .as_f64()
                .ok_or_else(|| err(format!("`{key}` missing")))
        };
        let kind =
            CommandKind::parse(text("kind")?).ok_or_else(|| err("unknown command kind".into()))?;
        let step = value["step"]
            .as_u64()
            .ok_or_else(|| err("`step` missing".into()))?;
        let seq = value["seq"]
            .as_u64()
            .ok_or_else(|| err("`seq` missing".into()))?;
        let command = if kind == CommandKind::Act {
            RobotCommand::act(seq, text("robot")?, text("target")?, text("object")?)
        } else {
            RobotCommand::new(
                seq,
                text("robot")?,
                kind,
                text("target")?,
                number("x")?,
                number("y")?,
            )
        };
        out.push((step, Input::Command(command)));
    }
    Ok(out)
}
