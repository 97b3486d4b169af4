//! MCAP recordings of a run (`adaptask run --trace run.mcap`) that open in
//! Foxglove, and reading them back (`adaptask replay run.mcap`).
//!
//! A recording is written with the `mcap` crate (zstd chunks). Every
//! channel is JSON with a JSON schema: Foxglove's well-known schemas —
//! `foxglove.SceneUpdate` for the map (`/map`) and for the robots, people
//! and objects (`/scene`), `foxglove.FrameTransforms` for the robots' poses
//! (`/tf`), `foxglove.Log` for the coordinator's log (`/log`) — and
//! adaptask's own for the mission and its map (`/adaptask/mission`), the
//! world at every step (`/adaptask/world`), the bus messages between the
//! coordinator and the robots (`/adaptask/bus`) and the decisions with every
//! trigger's answer (`/adaptask/decisions`). Time stamps are the
//! simulation's clock (step × dt, from 0); everything is in the `map` frame.
//!
//! # Layout
//!
//! - [`topics`] — the channels: topic, schema name, encodings.
//! - `foxglove` — Foxglove's schemas as JSON schemas.
//! - [`records`] — adaptask's own channels' messages and schemas.
//! - `scene` — the Foxglove messages of a map, a snapshot, a log line.
//! - `writer` — [`McapFile`]: an MCAP file being written, one channel per topic.
//! - `recorder` — [`Recorder`] / [`record`]: an embedded run recorded step by step.
//! - `reader` — [`Recording`]: a recording read back, and drawn ([`Recording::svg`]).
//! - `error` — [`TraceError`].

mod error;
mod foxglove;
mod reader;
mod recorder;
pub mod records;
mod scene;
pub mod topics;
mod writer;

use std::path::Path;

pub use error::TraceError;
pub use reader::{ChannelSummary, Recording};
pub use recorder::{Recorder, record};
pub use writer::McapFile;

/// Whether `--trace path` asks for an MCAP recording: its extension is `mcap`.
pub fn is_mcap(path: &Path) -> bool {
    path.extension()
        .is_some_and(|e| e.eq_ignore_ascii_case("mcap"))
}
