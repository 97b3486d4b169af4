//! [`McapFile`]: an MCAP file being written, with every channel of
//! [`crate::topics`] added and a sequence number per channel.

use std::collections::BTreeMap;
use std::fs::File;
use std::io::BufWriter;
use std::path::{Path, PathBuf};

use mcap::records::MessageHeader;
use mcap::{Compression, WriteOptions, Writer};
use serde::Serialize;

use crate::error::TraceError;
use crate::topics::{self, MESSAGE_ENCODING, SCHEMA_ENCODING, Topic};

/// An MCAP file being written (zstd chunks, JSON messages).
pub struct McapFile {
    path: PathBuf,
    writer: Writer<BufWriter<File>>,
    /// Topic → (channel id, next sequence number).
    channels: BTreeMap<&'static str, (u16, u32)>,
}

impl std::fmt::Debug for McapFile {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("McapFile")
            .field("path", &self.path)
            .finish_non_exhaustive()
    }
}

impl McapFile {
    /// Creates `path` and adds every channel.
    pub fn create(path: &Path) -> Result<Self, TraceError> {
        let io = |e: &dyn std::fmt::Display| TraceError::Io {
            path: path.to_path_buf(),
            reason: e.to_string(),
        };
        let file = File::create(path).map_err(|e| io(&e))?;
        let mut writer = WriteOptions::new()
            .compression(Some(Compression::Zstd))
            .library(concat!("adaptask ", env!("CARGO_PKG_VERSION")))
            .create(BufWriter::new(file))
            .map_err(|e| io(&e))?;
        let mut channels = BTreeMap::new();
        for topic in topics::ALL {
            let text = serde_json::to_vec(&(topic.json_schema)()).map_err(|e| io(&e))?;
            let schema = writer
                .add_schema(topic.schema, SCHEMA_ENCODING, &text)
                .map_err(|e| io(&e))?;
            let channel = writer
                .add_channel(schema, topic.name, MESSAGE_ENCODING, &BTreeMap::new())
                .map_err(|e| io(&e))?;
            channels.insert(topic.name, (channel, 0));
        }
        Ok(Self {
            path: path.to_path_buf(),
            writer,
            channels,
        })
    }

    /// The file.
    pub fn path(&self) -> &Path {
        &self.path
    }

    fn error(&self, e: &dyn std::fmt::Display) -> TraceError {
        TraceError::Io {
            path: self.path.clone(),
            reason: e.to_string(),
        }
    }

    /// Writes `message` as JSON on `topic` at `ns` nanoseconds of simulated time.
    pub fn write(
        &mut self,
        topic: &Topic,
        ns: u64,
        message: &impl Serialize,
    ) -> Result<(), TraceError> {
        let data = serde_json::to_vec(message).map_err(|e| self.error(&e))?;
        let Some((channel_id, sequence)) = self.channels.get_mut(topic.name) else {
            return Err(self.error(&format!("no channel {}", topic.name)));
        };
        let header = MessageHeader {
            channel_id: *channel_id,
            sequence: *sequence,
            log_time: ns,
            publish_time: ns,
        };
        *sequence += 1;
        self.writer
            .write_to_known_channel(&header, &data)
            .map_err(|e| self.error(&e))
    }

    /// Writes the summary and closes the file.
    pub fn finish(mut self) -> Result<(), TraceError> {
        self.writer.finish().map_err(|e| self.error(&e))?;
        Ok(())
    }
}
