//! [`RobotConfig`]: what a robot knows of itself before it joins a mission.

use serde::{Deserialize, Serialize};

/// A robot's own description: sent in its hello.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RobotConfig {
    /// Robot id.
    pub id: String,
    /// Skills it has.
    pub skills: Vec<String>,
    /// Battery, percent.
    pub battery: f64,
    /// `ready`, `busy`, `charging` or `offline`.
    pub state: String,
    /// Evaluate every trigger at an adaptable task and report each answer,
    /// instead of stopping at the first that holds.
    pub explain: bool,
    /// Simulation steps between heartbeats.
    pub heartbeat_every: u64,
    /// Simulation steps between repeated hellos while unanswered.
    pub hello_every: u64,
    /// Errors in perceiving people (default: none).
    #[serde(default)]
    pub sensing: crate::sensing::SensingNoise,
}

impl RobotConfig {
    /// A robot with these skills, ready, full battery, default periods.
    pub fn new(id: impl Into<String>, skills: Vec<String>) -> Self {
        Self {
            id: id.into(),
            skills,
            battery: 100.0,
            state: "ready".into(),
            explain: false,
            heartbeat_every: 20,
            hello_every: 10,
            sensing: crate::sensing::SensingNoise::default(),
        }
    }
}
