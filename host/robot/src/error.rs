//! [`RobotError`]: what stops a robot host from ticking (not a mission
//! failure: those are reported to the coordinator and end the plan).

use adaptask_protocol::BusError;
use adaptask_sim_ipc::LinkError;

/// A failure of the robot host's transports.
#[derive(Debug, thiserror::Error)]
pub enum RobotError {
    /// The bus failed.
    #[error("robot `{robot}`: bus: {source}")]
    Bus {
        /// Robot id.
        robot: String,
        /// The bus error.
        #[source]
        source: BusError,
    },
    /// The simulation link failed.
    #[error("robot `{robot}`: simulation link: {source}")]
    Link {
        /// Robot id.
        robot: String,
        /// The link error.
        #[source]
        source: LinkError,
    },
}
