//! [`WorldWatch`]: a participant that only watches the world states the
//! simulator publishes (the coordinator's dashboard), keeping the newest.

use std::sync::{Arc, Mutex, PoisonError};

use adaptask_sim_ipc::WorldState;
use adaptask_sim_ipc::bytes::decode_world_into;
use zenoh::Wait as _;
use zenoh::pubsub::Subscriber;
use zenoh::sample::Sample;

use crate::error::ZenohError;
use crate::keys;

/// Subscribes to `adaptask/<m>/simulator/world`; sends nothing.
pub struct WorldWatch {
    arrived: Arc<Mutex<Option<Sample>>>,
    _subscriber: Subscriber<()>,
    newest: Option<Box<WorldState>>,
}

impl WorldWatch {
    /// Declares the subscriber on `session` for mission `mission`.
    pub fn open(session: &zenoh::Session, mission: &str) -> Result<WorldWatch, ZenohError> {
        let arrived = Arc::new(Mutex::new(None));
        let on_world = Arc::clone(&arrived);
        let subscriber = session
            .declare_subscriber(keys::world(mission))
            .callback(move |sample| {
                *on_world.lock().unwrap_or_else(PoisonError::into_inner) = Some(sample);
            })
            .wait()
            .map_err(|e| ZenohError::declare("world watcher", e))?;
        Ok(WorldWatch {
            arrived,
            _subscriber: subscriber,
            newest: None,
        })
    }

    /// The newest world state received so far (one that does not decode is skipped).
    pub fn newest(&mut self) -> Option<&WorldState> {
        let sample = self
            .arrived
            .lock()
            .unwrap_or_else(PoisonError::into_inner)
            .take();
        if let Some(sample) = sample {
            let mut state = self.newest.take().unwrap_or_default();
            match decode_world_into(&sample.payload().to_bytes(), &mut state) {
                Ok(()) => self.newest = Some(state),
                Err(e) => tracing::debug!("a world state that does not decode: {e}"),
            }
        }
        self.newest.as_deref()
    }
}
