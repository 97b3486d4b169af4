//! The live log: readable lines of what happened, for `adaptask run` to print.
//!
//! There are two ways to show it; use one. Either take the lines with
//! [`crate::Coordinator::log`] and print them, or let a `tracing` subscriber
//! print the events: every line is also a `tracing` event (target
//! `adaptask_coordinator::log`, inside the `mission` span — field `mission` —
//! and, for a line about a robot, that robot's `robot` span — field `id`) at
//! `info` or `warn`, except progress seen in heartbeats (a robot's current
//! step), which is `debug` since the robot hosts log their own steps.

use std::collections::VecDeque;
use std::fmt;

use serde::{Deserialize, Serialize};

/// How important a line is.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum LogLevel {
    /// Progress: who does what, the triggers' answers, deploys, the outcome.
    Info,
    /// Something went wrong or was refused (the run may go on).
    Warn,
}

/// One line of the live log.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct LogLine {
    /// The run's clock (`now_s` of the tick) when it happened.
    pub time_s: f64,
    /// The robot it is about, if any.
    pub robot: Option<String>,
    /// Its importance.
    pub level: LogLevel,
    /// What happened.
    pub text: String,
}

impl fmt::Display for LogLine {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "[{:>8.2} s] ", self.time_s)?;
        if self.level == LogLevel::Warn {
            f.write_str("warning: ")?;
        }
        match &self.robot {
            Some(robot) => write!(f, "{robot}: {}", self.text),
            None => f.write_str(&self.text),
        }
    }
}

/// The most lines kept when nobody takes them (older ones are dropped).
pub const LOG_CAPACITY: usize = 10_000;

/// Lines not yet taken by [`LogBook::take`].
#[derive(Debug, Default)]
pub(crate) struct LogBook {
    lines: VecDeque<LogLine>,
}

impl LogBook {
    pub(crate) fn push(&mut self, time_s: f64, robot: Option<&str>, level: LogLevel, text: String) {
        if self.lines.len() == LOG_CAPACITY {
            self.lines.pop_front();
        }
        self.lines.push_back(LogLine {
            time_s,
            robot: robot.map(str::to_string),
            level,
            text,
        });
    }

    pub(crate) fn take(&mut self) -> Vec<LogLine> {
        self.lines.drain(..).collect()
    }
}
