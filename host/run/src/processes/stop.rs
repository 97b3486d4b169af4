//! A child process of a run stops when its parent closes its standard input
//! (the parent ended the run, or died: even a SIGKILLed parent closes it).
//! The simulator's parent also writes the line `start` there once every
//! robot of the coalition holds its plans, so simulated time begins when
//! the robots can act (as in the embedded run).

use std::io::BufRead;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Arc, Condvar, Mutex, PoisonError};
use std::time::{Duration, Instant};

/// The line that starts the simulator's clock.
pub const START_LINE: &str = "start";

#[derive(Debug, Default)]
struct Signals {
    stop: AtomicBool,
    start: Mutex<bool>,
    changed: Condvar,
}

/// Set once standard input is closed; also tells whether the `start` line came.
#[derive(Debug, Clone, Default)]
pub struct StopFlag(Arc<Signals>);

impl StopFlag {
    /// Watches standard input on a thread of its own.
    pub fn on_stdin_close() -> Self {
        let flag = StopFlag::default();
        let signals = flag.0.clone();
        std::thread::spawn(move || {
            for line in std::io::stdin().lock().lines() {
                let Ok(line) = line else { break };
                if line.trim() == START_LINE {
                    *signals.start.lock().unwrap_or_else(PoisonError::into_inner) = true;
                    signals.changed.notify_all();
                }
            }
            signals.stop.store(true, Ordering::Relaxed);
            // Take the lock so that a waiter cannot miss the notification.
            drop(signals.start.lock().unwrap_or_else(PoisonError::into_inner));
            signals.changed.notify_all();
        });
        flag
    }

    /// Whether the process should stop.
    pub fn is_set(&self) -> bool {
        self.0.stop.load(Ordering::Relaxed)
    }

    /// Blocks until the `start` line came (true), or standard input closed
    /// or `timeout` passed (false).
    pub fn wait_start(&self, timeout: Duration) -> bool {
        let deadline = Instant::now() + timeout;
        let mut started = self.0.start.lock().unwrap_or_else(PoisonError::into_inner);
        while !*started && !self.is_set() {
            let Some(left) = deadline.checked_duration_since(Instant::now()) else {
                return false;
            };
            started = self
                .0
                .changed
                .wait_timeout(started, left)
                .unwrap_or_else(PoisonError::into_inner)
                .0;
        }
        *started
    }
}
