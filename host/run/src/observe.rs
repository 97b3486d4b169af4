//! [`StepObserver`]: something that watches an [`EmbeddedRun`] step by step
//! — a recorder (`adaptask run --trace run.mcap`) — given the run after
//! every step and the bus messages sent during it.

use adaptask_protocol::Tapped;

use crate::embedded::EmbeddedRun;

/// Watches an embedded run ([`EmbeddedRun::observe`]).
pub trait StepObserver {
    /// After every step: the run as it stands, and the messages sent on its
    /// bus during the step (sender, receiver, message), in order. An error
    /// stops the run's step with [`crate::RunError::Observer`].
    fn stepped(&mut self, run: &mut EmbeddedRun, sent: &[Tapped]) -> Result<(), String>;

    /// The run is done with the observer ([`EmbeddedRun::end_observing`]):
    /// it takes what is left and closes what it writes.
    fn end(&mut self, run: &mut EmbeddedRun) -> Result<(), String>;
}
