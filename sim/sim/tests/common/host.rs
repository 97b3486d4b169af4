//! A robot host child process (`adaptask-sim-robot-host`) and ticking a
//! world until it prints a line.

use std::io::{BufRead, BufReader};
use std::process::{Child, ChildStdout, Command, Stdio};
use std::sync::mpsc;
use std::time::Duration;

use adaptask_sim::{Server, World};

pub fn prefix(test: &str) -> String {
    format!("test-{test}-{}", std::process::id())
}

pub struct Host {
    pub child: Child,
    pub lines: mpsc::Receiver<String>,
}

pub fn spawn_host(prefix: &str, args: &[&str]) -> Host {
    let mut child = Command::new(env!("CARGO_BIN_EXE_adaptask-sim-robot-host"))
        .arg(prefix)
        .arg("turtlebot1")
        .args(args)
        .stdout(Stdio::piped())
        .stderr(Stdio::inherit())
        .spawn()
        .expect("spawn robot host");
    let stdout: ChildStdout = child.stdout.take().expect("stdout");
    let (send, lines) = mpsc::channel();
    std::thread::spawn(move || {
        for line in BufReader::new(stdout).lines().map_while(Result::ok) {
            if send.send(line).is_err() {
                break;
            }
        }
    });
    Host { child, lines }
}

/// Ticks the world (20 Hz of simulated time, as fast as the host answers)
/// until the host prints a line, waiting on command wake-ups between ticks.
pub fn tick_until_line(
    world: &mut World,
    server: &mut Server,
    host: &Host,
    max_ticks: u64,
) -> String {
    for _ in 0..max_ticks {
        server.tick(world).expect("tick");
        if let Ok(line) = host.lines.try_recv() {
            return line;
        }
        // Sleep on the command event, not a busy loop.
        server
            .link()
            .wait_commands(Duration::from_millis(1))
            .expect("wait");
    }
    panic!("the robot host printed nothing within {max_ticks} ticks");
}
