//! iceoryx2 service names of one simulation, derived from a prefix.

/// The service names one simulation uses. iceoryx2 names are global to the
/// machine, so every simulation (and every test) needs its own prefix.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct ServiceNames {
    /// World state, published every tick.
    pub world: String,
    /// Event service the simulator notifies after publishing world state or events.
    pub world_ready: String,
    /// Commands from robot hosts.
    pub commands: String,
    /// Event service robot hosts notify after sending commands.
    pub commands_ready: String,
    /// Results and failures (arrived, no path, action done, ...).
    pub events: String,
}

impl ServiceNames {
    /// Names under `adaptask/<prefix>/...`.
    pub fn new(prefix: &str) -> Self {
        let base = format!("adaptask/{prefix}");
        Self {
            world: format!("{base}/world"),
            world_ready: format!("{base}/world/ready"),
            commands: format!("{base}/commands"),
            commands_ready: format!("{base}/commands/ready"),
            events: format!("{base}/events"),
        }
    }
}
