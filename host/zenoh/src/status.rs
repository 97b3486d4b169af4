//! The coordinator's status on `adaptask/<m>/status` (the JSON of
//! `status --json`), once a second and on every change, so that any Zenoh
//! client (Python's `eclipse-zenoh`, a ROS 2 bridge) can follow a mission;
//! the simulator's start signal; and [`MissionWatch`], which follows both.

use std::time::{Duration, Instant};

use zenoh::Wait as _;
use zenoh::handlers::{RingChannel, RingChannelHandler};
use zenoh::pubsub::{Publisher, Subscriber};
use zenoh::sample::Sample;

use crate::error::ZenohError;
use crate::keys;

/// How often the status is put when nothing changes.
pub const STATUS_EVERY: Duration = Duration::from_secs(1);
/// How often a change is looked for.
pub const CHANGE_CHECK_EVERY: Duration = Duration::from_millis(100);

/// Puts the status and, once the clock may start, the start signal.
pub struct StatusPublisher {
    status: Publisher<'static>,
    start: Publisher<'static>,
    started: bool,
    last_json: Option<serde_json::Value>,
    last_put: Option<Instant>,
    last_check: Option<Instant>,
}

impl std::fmt::Debug for StatusPublisher {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("StatusPublisher")
            .field("started", &self.started)
            .finish_non_exhaustive()
    }
}

/// The status without its clocks (which change every tick).
fn without_clocks(mut json: serde_json::Value) -> serde_json::Value {
    if let Some(map) = json.as_object_mut() {
        map.remove("time_s");
        map.remove("sim_time_s");
    }
    json
}

impl StatusPublisher {
    /// Declares the status and start publishers of `mission`.
    pub fn open(session: &zenoh::Session, mission: &str) -> Result<Self, ZenohError> {
        let status = session
            .declare_publisher(keys::status(mission))
            .wait()
            .map_err(|e| ZenohError::declare("status publisher", e))?;
        let start = session
            .declare_publisher(keys::start(mission))
            .wait()
            .map_err(|e| ZenohError::declare("start publisher", e))?;
        Ok(Self {
            status,
            start,
            started: false,
            last_json: None,
            last_put: None,
            last_check: None,
        })
    }

    /// Whether it is time to look at the status again (call
    /// [`Self::publish`] then): every [`CHANGE_CHECK_EVERY`].
    pub fn due(&self) -> bool {
        self.last_check
            .is_none_or(|at| at.elapsed() >= CHANGE_CHECK_EVERY)
    }

    /// From now on the start signal is put with every status.
    pub fn start_clock(&mut self) {
        self.started = true;
        self.last_put = None;
    }

    /// Puts `status` if it changed (clocks aside) or a second has passed;
    /// returns whether it was put.
    pub fn publish(&mut self, status: &impl serde::Serialize) -> Result<bool, ZenohError> {
        self.last_check = Some(Instant::now());
        let json =
            serde_json::to_value(status).map_err(|e| ZenohError::declare("status JSON", e))?;
        let bare = without_clocks(json.clone());
        let changed = self.last_json.as_ref() != Some(&bare);
        let stale = self.last_put.is_none_or(|at| at.elapsed() >= STATUS_EVERY);
        if !changed && !stale {
            return Ok(false);
        }
        self.status
            .put(json.to_string())
            .wait()
            .map_err(|e| ZenohError::declare("put status", e))?;
        if self.started {
            self.start
                .put("start")
                .wait()
                .map_err(|e| ZenohError::declare("put start", e))?;
        }
        self.last_json = Some(bare);
        self.last_put = Some(Instant::now());
        Ok(true)
    }
}

/// Follows a mission from outside the coordinator: its status and the start signal.
pub struct MissionWatch {
    status: Subscriber<RingChannelHandler<Sample>>,
    start: Subscriber<RingChannelHandler<Sample>>,
    latest: Option<serde_json::Value>,
    started: bool,
}

impl std::fmt::Debug for MissionWatch {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("MissionWatch")
            .field("started", &self.started)
            .finish_non_exhaustive()
    }
}

impl MissionWatch {
    /// Subscribes to the status and the start signal of `mission`.
    pub fn open(session: &zenoh::Session, mission: &str) -> Result<Self, ZenohError> {
        let status = session
            .declare_subscriber(keys::status(mission))
            .with(RingChannel::new(1))
            .wait()
            .map_err(|e| ZenohError::declare("status subscriber", e))?;
        let start = session
            .declare_subscriber(keys::start(mission))
            .with(RingChannel::new(1))
            .wait()
            .map_err(|e| ZenohError::declare("start subscriber", e))?;
        Ok(Self {
            status,
            start,
            latest: None,
            started: false,
        })
    }

    fn poll(&mut self) {
        while let Ok(Some(sample)) = self.status.try_recv() {
            let text = sample.payload().try_to_string().map(|t| t.into_owned());
            match text.map(|t| serde_json::from_str::<serde_json::Value>(&t)) {
                Ok(Ok(json)) => self.latest = Some(json),
                _ => tracing::warn!("a status that is not JSON"),
            }
        }
        if let Ok(Some(_)) = self.start.try_recv() {
            self.started = true;
        }
    }

    /// Whether the coordinator said the clock may start.
    pub fn started(&mut self) -> bool {
        self.poll();
        self.started
    }

    /// The newest status, if any came.
    pub fn status(&mut self) -> Option<&serde_json::Value> {
        self.poll();
        self.latest.as_ref()
    }

    /// The mission's outcome once it ended: `completed`, or `failed: <reason>`.
    pub fn ended(&mut self) -> Option<String> {
        let status = self.status()?;
        match status.get("state").and_then(|s| s.as_str()) {
            Some("completed") => Some("completed".into()),
            Some("failed") => Some(format!(
                "failed: {}",
                status.get("reason").and_then(|r| r.as_str()).unwrap_or("")
            )),
            _ => None,
        }
    }
}
