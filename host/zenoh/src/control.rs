//! The control endpoint over Zenoh, for an operator on another host:
//! deploy, retract and status as a query on
//! `adaptask/<m>/<operator>/control`, answered by the coordinator's
//! queryable on `adaptask/<m>/*/control`. The operator is the key's
//! participant segment (access control pins a certificate to its own
//! segment). A deploy carries the files' contents, not their paths: the
//! operator's files are on the operator's host. Requests travel as postcard
//! ([`RemoteRequest`]); the reply is the JSON that the local socket answers.

use std::time::Duration;

use serde::{Deserialize, Serialize};
use zenoh::Wait as _;
use zenoh::handlers::{FifoChannel, FifoChannelHandler};
use zenoh::query::{Query, Queryable};

use crate::error::ZenohError;
use crate::keys;

/// What an operator asks of a running mission.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub enum RemoteRequest {
    /// Deploy (add or update) an alternative with plugins.
    Deploy {
        /// The alternative file's name on the operator's host (errors are located in it).
        path: String,
        /// Its text.
        yaml: String,
        /// Plugins: name (the file stem) → component bytes.
        plugins: Vec<(String, Vec<u8>)>,
    },
    /// Retract the alternative of this name.
    Retract {
        /// Its name.
        alternative: String,
    },
    /// The mission's status.
    Status,
}

impl RemoteRequest {
    /// Whether it changes the mission (needs an operator).
    pub fn changes(&self) -> bool {
        !matches!(self, RemoteRequest::Status)
    }
}

/// The operator's key for `mission`.
pub fn key(mission: &str, operator: &str) -> String {
    format!("{}/{mission}/{operator}/control", keys::ROOT)
}

/// One received request: who sent it, what it asks, and how to answer.
pub struct Incoming {
    /// The sender (the key's participant segment).
    pub operator: String,
    /// The request, or why it could not be read.
    pub request: Result<RemoteRequest, String>,
    query: Query,
}

impl std::fmt::Debug for Incoming {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Incoming")
            .field("operator", &self.operator)
            .finish_non_exhaustive()
    }
}

impl Incoming {
    /// Answers with `json` (the control endpoint's reply).
    pub fn reply(self, json: String) -> Result<(), ZenohError> {
        self.query
            .reply(self.query.key_expr().clone(), json)
            .wait()
            .map_err(|e| ZenohError::declare("control reply", e))
    }
}

/// The coordinator's side: the queryable.
pub struct ControlQueryable {
    queryable: Queryable<FifoChannelHandler<Query>>,
}

impl std::fmt::Debug for ControlQueryable {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("ControlQueryable").finish_non_exhaustive()
    }
}

impl ControlQueryable {
    /// Declares the queryable of `mission`.
    pub fn open(session: &zenoh::Session, mission: &str) -> Result<Self, ZenohError> {
        let queryable = session
            .declare_queryable(format!("{}/{mission}/*/control", keys::ROOT))
            .with(FifoChannel::new(64))
            .wait()
            .map_err(|e| ZenohError::declare("control queryable", e))?;
        Ok(Self { queryable })
    }

    /// The next request, if one came.
    pub fn try_next(&self) -> Option<Incoming> {
        let query = self.queryable.try_recv().ok().flatten()?;
        let key = query.key_expr().as_str().to_string();
        let operator = key.split('/').nth(2).unwrap_or_default().to_string();
        let request = match query.payload() {
            None => Err("a control query without a request".to_string()),
            Some(bytes) => postcard::from_bytes::<RemoteRequest>(&bytes.to_bytes())
                .map_err(|e| format!("not a control request: {e}")),
        };
        Some(Incoming {
            operator,
            request,
            query,
        })
    }
}

/// The operator's side: sends `request` as `operator` and returns the
/// reply's JSON text, waiting up to `timeout`.
pub fn call(
    session: &zenoh::Session,
    mission: &str,
    operator: &str,
    request: &RemoteRequest,
    timeout: Duration,
) -> Result<String, ZenohError> {
    let payload =
        postcard::to_stdvec(request).map_err(|e| ZenohError::declare("control request", e))?;
    let replies = session
        .get(key(mission, operator))
        .payload(payload)
        .timeout(timeout)
        .wait()
        .map_err(|e| ZenohError::declare("control query", e))?;
    match replies.recv() {
        Ok(reply) => match reply.result() {
            Ok(sample) => sample
                .payload()
                .try_to_string()
                .map(|text| text.into_owned())
                .map_err(|e| ZenohError::declare("control reply", e)),
            Err(error) => Err(ZenohError::declare(
                "control reply",
                error.payload().try_to_string().unwrap_or_default(),
            )),
        },
        Err(_) => Err(ZenohError::Open(format!(
            "the coordinator of mission `{mission}` did not answer within {} s (is it running, and does your certificate allow control?)",
            timeout.as_secs()
        ))),
    }
}
