//! A child process of a run stops when its parent closes its standard input
//! (the parent ended the run, or died: even a SIGKILLed parent closes it).

use std::io::Read;
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};

/// Set once standard input is closed.
#[derive(Debug, Clone, Default)]
pub struct StopFlag(Arc<AtomicBool>);

impl StopFlag {
    /// Watches standard input on a thread of its own.
    pub fn on_stdin_close() -> Self {
        let flag = StopFlag::default();
        let set = flag.clone();
        std::thread::spawn(move || {
            let mut buf = [0u8; 64];
            let mut stdin = std::io::stdin();
            while matches!(stdin.read(&mut buf), Ok(n) if n > 0) {}
            set.0.store(true, Ordering::Relaxed);
        });
        flag
    }

    /// Whether the process should stop.
    pub fn is_set(&self) -> bool {
        self.0.load(Ordering::Relaxed)
    }
}
