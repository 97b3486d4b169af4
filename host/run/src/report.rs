//! [`RunReport`]: how a run ended and what happened in it.

use std::collections::BTreeMap;
use std::time::Duration;

use adaptask_robot::Happening;
use serde::Serialize;

/// How a run ended.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct RunReport {
    /// Whether the mission completed.
    pub completed: bool,
    /// Why it did not, if it did not.
    pub failure: Option<String>,
    /// Simulation steps taken.
    pub steps: u64,
    /// Simulated seconds.
    pub sim_time_s: f64,
    /// Wall time of the run.
    #[serde(serialize_with = "millis")]
    pub wall: Duration,
    /// The alternative chosen at each adaptable task.
    pub choices: BTreeMap<String, String>,
    /// What each robot did, by robot id.
    pub happenings: BTreeMap<String, Vec<Happening>>,
    /// Robots called through the fleet interface, as (caller, role called).
    pub calls: Vec<(String, String)>,
}

fn millis<S: serde::Serializer>(d: &Duration, s: S) -> Result<S::Ok, S::Error> {
    s.serialize_f64(d.as_secs_f64() * 1e3)
}

impl RunReport {
    /// Simulated time over wall time.
    pub fn realtime_factor(&self) -> f64 {
        self.sim_time_s / self.wall.as_secs_f64().max(1e-9)
    }
}
