//! The run's side of the dashboard: the driver hands each tick to a
//! [`Publisher`], which keeps the newest frame (status and world state,
//! serialized once, at most every [`FRAME_PERIOD`] of wall time) and the
//! log lines for the server's clients to take.

use std::collections::VecDeque;
use std::sync::{Arc, Mutex, PoisonError};
use std::time::{Duration, Instant};

use adaptask_coordinator::{Coordinator, LogLine};
use adaptask_sim_ipc::WorldState;
use serde::Serialize;
use tokio::sync::watch;

use crate::view::{WorldView, mission_key, mission_view};

/// The shortest wall time between two frames (20 a second).
pub const FRAME_PERIOD: Duration = Duration::from_millis(50);

/// The most log lines kept for clients that connect later.
pub const LOG_KEPT: usize = 5_000;

/// One log line with its sequence number (clients ask for lines after one).
#[derive(Debug, Clone, Serialize)]
pub struct NumberedLine {
    /// Its sequence number, from 1.
    pub seq: u64,
    /// The line.
    #[serde(flatten)]
    pub line: LogLine,
    /// The line as the terminal shows it.
    pub text_line: String,
}

/// What the server serves, as the driver last published it.
#[derive(Debug, Default)]
pub(crate) struct Board {
    /// The newest frame: `{"status", "world", "mission_rev", "ended"}`.
    pub frame: Arc<String>,
    /// The newest status alone (`GET /api/status`).
    pub status: Arc<String>,
    /// The mission view (`GET /api/mission`) and its revision.
    pub mission: Arc<String>,
    pub mission_rev: u64,
    /// The newest log lines.
    pub log: VecDeque<NumberedLine>,
    /// The outcome once the run ended (deploys are refused then).
    pub ended: Option<String>,
}

/// The board shared by the publisher and the server, and a counter that
/// wakes the server's streams when a frame is published.
#[derive(Debug)]
pub(crate) struct Shared {
    pub board: Mutex<Board>,
    pub published: watch::Sender<u64>,
}

impl Shared {
    pub(crate) fn new() -> Arc<Shared> {
        Arc::new(Shared {
            board: Mutex::new(Board::default()),
            published: watch::Sender::new(0),
        })
    }

    pub(crate) fn board(&self) -> std::sync::MutexGuard<'_, Board> {
        self.board.lock().unwrap_or_else(PoisonError::into_inner)
    }
}

/// The driver's end: call [`Publisher::publish`] every tick.
#[derive(Debug)]
pub struct Publisher {
    shared: Arc<Shared>,
    last: Option<Instant>,
    mission_key: Option<String>,
    next_seq: u64,
    frames: u64,
    /// Whether a frame was published since the coordinator knew the outcome.
    outcome_shown: bool,
    /// The newest world state's view (kept when a tick brings none).
    world: Option<WorldView>,
    /// The number of the next coordinator log line to take.
    log_cursor: u64,
}

#[derive(Serialize)]
struct Frame<'a> {
    status: &'a adaptask_coordinator::Status,
    world: Option<WorldView>,
    mission_rev: u64,
    ended: Option<&'a str>,
}

impl Publisher {
    pub(crate) fn new(shared: Arc<Shared>) -> Publisher {
        Publisher {
            shared,
            last: None,
            mission_key: None,
            next_seq: 1,
            frames: 0,
            outcome_shown: false,
            world: None,
            log_cursor: 0,
        }
    }

    /// Whether the next [`Publisher::publish`] publishes a frame (the
    /// driver reads the world state only then).
    pub fn due(&self) -> bool {
        self.last.is_none_or(|t| t.elapsed() >= FRAME_PERIOD)
    }

    /// Takes the coordinator's new log lines and, if [`FRAME_PERIOD`] has
    /// passed since the last frame (or the mission just ended), publishes
    /// a frame of its status and of the newest world state (`world`, or
    /// the last one given when `None`; none for a driver without a world).
    pub fn publish(&mut self, coordinator: &mut Coordinator, world: Option<&WorldState>) {
        let lines = self.take_log(coordinator);
        let ended = coordinator.outcome().is_some();
        if !lines.is_empty() {
            self.log(lines);
        }
        if self.due() || (ended && !self.outcome_shown) {
            self.outcome_shown = ended;
            self.frame(coordinator, world, None);
        }
    }

    /// Publishes the last frame: the run ended with `outcome` (as the
    /// terminal prints it); from now on deploys and retracts are refused.
    pub fn finish(
        &mut self,
        coordinator: &mut Coordinator,
        world: Option<&WorldState>,
        outcome: &str,
    ) {
        let lines = self.take_log(coordinator);
        self.log(lines);
        self.frame(coordinator, world, Some(outcome));
    }

    /// How many frames were published.
    pub fn frames(&self) -> u64 {
        self.frames
    }

    /// The coordinator's log lines since the last call (the coordinator's
    /// own [`Coordinator::log`] is left to others, e.g. a recording).
    fn take_log(&mut self, coordinator: &Coordinator) -> Vec<LogLine> {
        let (lines, next) = coordinator.log_from(self.log_cursor);
        self.log_cursor = next;
        lines
    }

    fn log(&mut self, lines: Vec<LogLine>) {
        let mut board = self.shared.board();
        for line in lines {
            if board.log.len() == LOG_KEPT {
                board.log.pop_front();
            }
            board.log.push_back(NumberedLine {
                seq: self.next_seq,
                text_line: line.to_string(),
                line,
            });
            self.next_seq += 1;
        }
    }

    fn frame(
        &mut self,
        coordinator: &mut Coordinator,
        world: Option<&WorldState>,
        ended: Option<&str>,
    ) {
        self.last = Some(Instant::now());
        if let Some(world) = world {
            self.world = Some(WorldView::of(world));
        }
        let status = coordinator.status();
        let key = mission_key(coordinator.folder());
        let mission = (self.mission_key.as_ref() != Some(&key))
            .then(|| serde_json::to_string(&mission_view(coordinator.folder())));
        self.mission_key = Some(key);
        let mut board = self.shared.board();
        if let Some(Ok(mission)) = mission {
            board.mission = Arc::new(mission);
            board.mission_rev += 1;
        }
        let ended = ended.map(str::to_string).or_else(|| board.ended.clone());
        let frame = Frame {
            status: &status,
            world: self.world.clone(),
            mission_rev: board.mission_rev,
            ended: ended.as_deref(),
        };
        match (
            serde_json::to_string(&frame),
            serde_json::to_string(&status),
        ) {
            (Ok(frame), Ok(status)) => {
                board.frame = Arc::new(frame);
                board.status = Arc::new(status);
            }
            (Err(e), _) | (_, Err(e)) => {
                tracing::warn!("dashboard: a frame does not serialize: {e}")
            }
        }
        board.ended = ended;
        drop(board);
        self.frames += 1;
        self.shared.published.send_replace(self.frames);
    }
}
