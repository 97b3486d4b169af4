//! [`Recording`]: an MCAP recording read back with the `mcap` crate — its
//! channels and their counts, the mission and map, the decisions, and the
//! world's snapshots gathered into trajectories and the final state.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use adaptask_sim::{Snapshot, Trajectories};
use serde::de::DeserializeOwned;

use crate::error::TraceError;
use crate::records::{DecisionRecord, MissionRecord};
use crate::topics;

/// One channel of a recording and how many messages it has.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct ChannelSummary {
    /// Its schema's name (empty: none).
    pub schema: String,
    /// Its schema's encoding.
    pub schema_encoding: String,
    /// Its messages' encoding.
    pub message_encoding: String,
    /// Its messages.
    pub messages: u64,
}

/// A recording read back.
#[derive(Debug, Clone)]
pub struct Recording {
    /// The file.
    pub path: PathBuf,
    /// Every channel by topic.
    pub channels: BTreeMap<String, ChannelSummary>,
    /// The mission and its map.
    pub mission: MissionRecord,
    /// The decisions, in order.
    pub decisions: Vec<DecisionRecord>,
    /// Each robot's trajectory, sampled as the world samples it.
    pub trajectories: Vec<(String, Vec<[f64; 2]>)>,
    /// The world at the last step recorded.
    pub end: Snapshot,
}

fn parse<T: DeserializeOwned>(
    path: &Path,
    topic: &str,
    index: u64,
    data: &[u8],
) -> Result<T, TraceError> {
    serde_json::from_slice(data).map_err(|e| TraceError::BadMessage {
        path: path.to_path_buf(),
        topic: topic.to_string(),
        index,
        reason: e.to_string(),
    })
}

impl Recording {
    /// Reads the recording at `path`.
    pub fn read(path: &Path) -> Result<Self, TraceError> {
        let bytes = std::fs::read(path).map_err(|e| TraceError::Io {
            path: path.to_path_buf(),
            reason: format!("cannot read it: {e}"),
        })?;
        let not_mcap = |e: mcap::McapError| TraceError::NotMcap {
            path: path.to_path_buf(),
            reason: e.to_string(),
        };
        let mut channels: BTreeMap<String, ChannelSummary> = BTreeMap::new();
        let mut mission = None;
        let mut decisions = Vec::new();
        let mut trajectories = Trajectories::new();
        let mut end: Option<Snapshot> = None;
        for message in mcap::MessageStream::new(&bytes).map_err(not_mcap)? {
            let message = message.map_err(not_mcap)?;
            let channel = &message.channel;
            let summary = channels
                .entry(channel.topic.clone())
                .or_insert_with(|| ChannelSummary {
                    schema: channel
                        .schema
                        .as_ref()
                        .map(|s| s.name.clone())
                        .unwrap_or_default(),
                    schema_encoding: channel
                        .schema
                        .as_ref()
                        .map(|s| s.encoding.clone())
                        .unwrap_or_default(),
                    message_encoding: channel.message_encoding.clone(),
                    messages: 0,
                });
            let index = summary.messages;
            summary.messages += 1;
            let topic = channel.topic.as_str();
            if topic == topics::MISSION.name && mission.is_none() {
                mission = Some(parse::<MissionRecord>(path, topic, index, &message.data)?);
            } else if topic == topics::DECISIONS.name {
                decisions.push(parse::<DecisionRecord>(path, topic, index, &message.data)?);
            } else if topic == topics::WORLD.name {
                let snapshot: Snapshot = parse(path, topic, index, &message.data)?;
                trajectories.add(&snapshot);
                end = Some(snapshot);
            }
        }
        let missing = |topic: &topics::Topic| TraceError::Missing {
            path: path.to_path_buf(),
            topic: topic.name.to_string(),
        };
        let mission = mission.ok_or_else(|| missing(&topics::MISSION))?;
        let end = end.ok_or_else(|| missing(&topics::WORLD))?;
        Ok(Self {
            path: path.to_path_buf(),
            channels,
            mission,
            decisions,
            trajectories: trajectories.finish(),
            end,
        })
    }

    /// How many messages `topic` has (0 when it has none or no channel).
    pub fn count(&self, topic: &str) -> u64 {
        self.channels.get(topic).map_or(0, |c| c.messages)
    }

    /// The run drawn as SVG, as `adaptask run --svg` draws it.
    pub fn svg(&self) -> String {
        adaptask_sim::svg::draw(
            &adaptask_sim::svg::Drawing {
                map: &self.mission.map,
                trajectories: &self.trajectories,
                end: &self.end,
            },
            &self.mission.title,
        )
    }
}
