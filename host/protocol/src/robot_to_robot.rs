//! Messages between robots: the sync of a send/wait pair and the chosen alternative.

use serde::{Deserialize, Serialize};

/// Which task tree a step belongs to: equal task names in the main tree and
/// in an alternative never match each other.
#[derive(Debug, Clone, PartialEq, Eq, PartialOrd, Ord, Hash, Serialize, Deserialize)]
pub enum Tree {
    /// The mission's main tree.
    Main,
    /// The tree of the named alternative.
    Alternative(String),
}

/// What a `send` says and a `wait` awaits: task `task` of tree `tree` of
/// mission `mission` is done, for robot `receiver`.
#[derive(Debug, Clone, PartialEq, Eq, PartialOrd, Ord, Hash, Serialize, Deserialize)]
pub struct SyncKey {
    /// The mission.
    pub mission: String,
    /// The tree the task belongs to.
    pub tree: Tree,
    /// The task that is done.
    pub task: String,
    /// The robot told.
    pub receiver: String,
}

/// A message from one robot to another.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub enum RobotToRobot {
    /// A `send` step: the awaited task is done.
    Sync(SyncKey),
    /// The robot with adaptable task `task` chose `alternative`.
    Choice {
        /// The mission.
        mission: String,
        /// The adaptable task.
        task: String,
        /// The alternative chosen.
        alternative: String,
        /// The robot that chose.
        from: String,
    },
}
