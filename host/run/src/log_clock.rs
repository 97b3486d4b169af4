//! The simulated time that the live log stamps its lines with: the drivers
//! of a run (and the child processes of a multi-process run) set it as the
//! simulation advances; a log formatter reads it.

use std::sync::atomic::{AtomicU64, Ordering};

static SIM_TIME_BITS: AtomicU64 = AtomicU64::new(0);

/// Sets the simulated time the next log lines are stamped with.
pub fn set_sim_time(seconds: f64) {
    SIM_TIME_BITS.store(seconds.to_bits(), Ordering::Relaxed);
}

/// The simulated time log lines are stamped with.
pub fn sim_time() -> f64 {
    f64::from_bits(SIM_TIME_BITS.load(Ordering::Relaxed))
}
