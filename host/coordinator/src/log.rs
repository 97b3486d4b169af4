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

/// The newest [`LOG_CAPACITY`] lines, numbered from 0: [`LogBook::take`]
/// hands out those it has not handed out yet, [`LogBook::from`] those from
/// a number on (for readers of their own, such as the dashboard).
#[derive(Debug, Default)]
pub(crate) struct LogBook {
    lines: VecDeque<LogLine>,
    /// The number of `lines[0]`.
    first: u64,
    /// The number of the next line [`LogBook::take`] hands out.
    taken: u64,
}

impl LogBook {
    pub(crate) fn push(&mut self, time_s: f64, robot: Option<&str>, level: LogLevel, text: String) {
        if self.lines.len() == LOG_CAPACITY {
            self.lines.pop_front();
            self.first += 1;
        }
        self.lines.push_back(LogLine {
            time_s,
            robot: robot.map(str::to_string),
            level,
            text,
        });
    }

    /// The number the next line will have.
    fn end(&self) -> u64 {
        self.first + self.lines.len() as u64
    }

    pub(crate) fn take(&mut self) -> Vec<LogLine> {
        let (lines, end) = self.from(self.taken);
        self.taken = end;
        lines
    }

    /// The lines numbered `seq` and after (those still kept), and the
    /// number after the last.
    pub(crate) fn from(&self, seq: u64) -> (Vec<LogLine>, u64) {
        let skip = seq.saturating_sub(self.first) as usize;
        (self.lines.iter().skip(skip).cloned().collect(), self.end())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn take_and_from_read_the_same_lines_independently() {
        let mut book = LogBook::default();
        for i in 0..3 {
            book.push(i as f64, None, LogLevel::Info, format!("line {i}"));
        }
        assert_eq!(book.take().len(), 3);
        assert!(book.take().is_empty());
        let (lines, next) = book.from(1);
        assert_eq!((lines.len(), next), (2, 3));
        assert_eq!(lines[0].text, "line 1");
        for i in 3..LOG_CAPACITY as u64 + 5 {
            book.push(i as f64, None, LogLevel::Info, format!("line {i}"));
        }
        // The oldest were dropped: a reader far behind gets what is kept.
        let (lines, next) = book.from(0);
        assert_eq!(lines.len(), LOG_CAPACITY);
        assert_eq!(lines[0].text, "line 5");
        assert_eq!(next, LOG_CAPACITY as u64 + 5);
        assert_eq!(book.take().len(), LOG_CAPACITY);
    }
}
