//! A participant's process in the namespace tests: its stdout and stderr
//! lines, stamped as they arrive, read by watchdog-bounded waits.

use std::io::{BufRead as _, BufReader, Read};
use std::process::{Child, Command, ExitStatus, Stdio};
use std::sync::mpsc::{Receiver, RecvTimeoutError};
use std::time::{Duration, Instant};

/// A participant's process: its stdout and stderr lines, stamped as they arrive.
pub struct Process {
    /// Who it is (`coordinator`, `simulator`, a robot id, `proxy`).
    pub name: String,
    /// The child.
    pub child: Child,
    lines: Receiver<(Instant, String)>,
    /// The lines read so far and when each arrived.
    pub seen: Vec<(Instant, String)>,
}

impl Process {
    pub fn start(name: &str, mut command: Command) -> Self {
        let mut child = command
            .stdin(Stdio::piped())
            .stdout(Stdio::piped())
            .stderr(Stdio::piped())
            .spawn()
            .unwrap_or_else(|e| panic!("{name}: cannot start: {e}"));
        let (tx, lines) = std::sync::mpsc::channel();
        let stdout: Box<dyn Read + Send> = Box::new(child.stdout.take().expect("stdout"));
        let stderr: Box<dyn Read + Send> = Box::new(child.stderr.take().expect("stderr"));
        for stream in [stdout, stderr] {
            let tx = tx.clone();
            std::thread::spawn(move || {
                for line in BufReader::new(stream).lines().map_while(Result::ok) {
                    if tx.send((Instant::now(), line)).is_err() {
                        break;
                    }
                }
            });
        }
        Self {
            name: name.to_string(),
            child,
            lines,
            seen: Vec::new(),
        }
    }

    /// The next line satisfying `wanted` and when it arrived; `Err` says
    /// why none came (the watchdog, or the end of the output).
    pub fn wait_for(
        &mut self,
        what: &str,
        watchdog: Duration,
        wanted: impl Fn(&str) -> bool,
    ) -> Result<(Instant, String), String> {
        let deadline = Instant::now() + watchdog;
        loop {
            let left = deadline.saturating_duration_since(Instant::now());
            match self.lines.recv_timeout(left) {
                Ok((at, line)) => {
                    self.seen.push((at, line.clone()));
                    if wanted(&line) {
                        return Ok((at, line));
                    }
                }
                Err(RecvTimeoutError::Timeout) => {
                    return Err(format!(
                        "watchdog: {what} never came from the {}",
                        self.name
                    ));
                }
                Err(RecvTimeoutError::Disconnected) => {
                    return Err(format!("the {} ended before {what}", self.name));
                }
            }
        }
    }

    /// Reads what is there without waiting.
    pub fn drain(&mut self) {
        while let Ok(line) = self.lines.try_recv() {
            self.seen.push(line);
        }
    }

    /// Reads to the end of the output and waits for the exit, until `deadline`.
    pub fn finish(&mut self, deadline: Instant) -> Result<ExitStatus, String> {
        loop {
            let left = deadline.saturating_duration_since(Instant::now());
            match self.lines.recv_timeout(left) {
                Ok(line) => self.seen.push(line),
                Err(RecvTimeoutError::Disconnected) => break,
                Err(RecvTimeoutError::Timeout) => {
                    return Err(format!("watchdog: the {} did not end", self.name));
                }
            }
        }
        self.child
            .wait()
            .map_err(|e| format!("waiting for the {}: {e}", self.name))
    }

    /// Its output so far, the last `lines` lines.
    pub fn tail(&mut self, lines: usize) -> String {
        self.drain();
        let from = self.seen.len().saturating_sub(lines);
        format!(
            "--- {} ({} lines, the last {}):\n{}",
            self.name,
            self.seen.len(),
            self.seen.len() - from,
            self.text(from)
        )
    }

    /// Its output from line `from` on.
    pub fn text(&self, from: usize) -> String {
        let lines: Vec<&str> = self.seen[from..].iter().map(|(_, l)| l.as_str()).collect();
        lines.join("\n")
    }

    /// When the first line containing `needle` arrived.
    pub fn arrival(&self, needle: &str) -> Option<Instant> {
        self.seen
            .iter()
            .find(|(_, line)| line.contains(needle))
            .map(|(at, _)| *at)
    }
}

impl Drop for Process {
    fn drop(&mut self) {
        if matches!(self.child.try_wait(), Ok(None)) {
            let _ = self.child.kill();
            let _ = self.child.wait();
        }
    }
}
