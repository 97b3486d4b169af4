//! Presence: every participant holds a liveliness token
//! (`adaptask/<m>/<p>/alive`; a bus endpoint declares its own), and
//! [`PresenceWatch`] reports arrivals and departures. A participant whose
//! process dies is gone as soon as its TCP link closes; one that is frozen
//! or cut off, when its link's lease runs out (`--lease-ms`).

use zenoh::Wait as _;
use zenoh::handlers::{FifoChannel, FifoChannelHandler};
use zenoh::liveliness::LivelinessToken;
use zenoh::pubsub::Subscriber;
use zenoh::sample::{Sample, SampleKind};

use crate::error::ZenohError;
use crate::keys;

/// An arrival or a departure.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Presence {
    /// The participant's token appeared.
    Arrived(String),
    /// The participant's token was withdrawn: it closed, died or was cut off.
    Left(String),
}

/// Declares participant `name`'s token (held until dropped).
pub fn declare(
    session: &zenoh::Session,
    mission: &str,
    name: &str,
) -> Result<LivelinessToken, ZenohError> {
    session
        .liveliness()
        .declare_token(keys::alive(mission, name))
        .wait()
        .map_err(|e| ZenohError::declare(format!("liveliness token of `{name}`"), e))
}

/// Watches every participant's token in a mission.
pub struct PresenceWatch {
    tokens: Subscriber<FifoChannelHandler<Sample>>,
}

impl std::fmt::Debug for PresenceWatch {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("PresenceWatch").finish_non_exhaustive()
    }
}

impl PresenceWatch {
    /// Subscribes to the tokens of `mission`; the ones already present are
    /// reported as arrivals by the first [`Self::poll`].
    pub fn open(session: &zenoh::Session, mission: &str) -> Result<Self, ZenohError> {
        let tokens = session
            .liveliness()
            .declare_subscriber(keys::everyone_alive(mission))
            .history(true)
            .with(FifoChannel::new(1024))
            .wait()
            .map_err(|e| ZenohError::declare("liveliness subscriber", e))?;
        Ok(Self { tokens })
    }

    /// The arrivals and departures since the last call, in order.
    pub fn poll(&self) -> Vec<Presence> {
        let mut out = Vec::new();
        while let Ok(Some(sample)) = self.tokens.try_recv() {
            let Some(name) = keys::alive_participant(sample.key_expr().as_str()) else {
                continue;
            };
            out.push(match sample.kind() {
                SampleKind::Put => Presence::Arrived(name.to_string()),
                SampleKind::Delete => Presence::Left(name.to_string()),
            });
        }
        out
    }

    /// Waits up to `timeout` for the next change.
    pub fn next(&self, timeout: std::time::Duration) -> Option<Presence> {
        loop {
            let sample = self.tokens.recv_timeout(timeout).ok().flatten()?;
            let Some(name) = keys::alive_participant(sample.key_expr().as_str()) else {
                continue;
            };
            return Some(match sample.kind() {
                SampleKind::Put => Presence::Arrived(name.to_string()),
                SampleKind::Delete => Presence::Left(name.to_string()),
            });
        }
    }
}

/// The participants of `mission` whose tokens are known now, by name.
pub fn present(
    session: &zenoh::Session,
    mission: &str,
    timeout: std::time::Duration,
) -> Result<Vec<String>, ZenohError> {
    let replies = session
        .liveliness()
        .get(keys::everyone_alive(mission))
        .timeout(timeout)
        .wait()
        .map_err(|e| ZenohError::declare("liveliness query", e))?;
    let mut out = Vec::new();
    while let Ok(reply) = replies.recv() {
        if let Ok(sample) = reply.result()
            && let Some(name) = keys::alive_participant(sample.key_expr().as_str())
        {
            out.push(name.to_string());
        }
    }
    out.sort();
    out.dedup();
    Ok(out)
}

/// The missions whose coordinator is reachable now (by their tokens), for
/// a participant that was given only the coordinator's endpoint.
pub fn missions(
    session: &zenoh::Session,
    timeout: std::time::Duration,
) -> Result<Vec<String>, ZenohError> {
    let key = format!("{}/*/{}/alive", keys::ROOT, keys::COORDINATOR);
    let replies = session
        .liveliness()
        .get(key)
        .timeout(timeout)
        .wait()
        .map_err(|e| ZenohError::declare("liveliness query", e))?;
    let mut out = Vec::new();
    while let Ok(reply) = replies.recv() {
        if let Ok(sample) = reply.result()
            && let Some(mission) = keys::mission_of(sample.key_expr().as_str())
        {
            out.push(mission.to_string());
        }
    }
    out.sort();
    out.dedup();
    Ok(out)
}
